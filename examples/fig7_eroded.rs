//! Figure 7 of the paper: the eroded shader (high-frequency noise and derivatives).
//!
//! Bakes `eroded` on the figures' scene (affine, flat mode) into `out/` and prints its
//! within_5 / within_1 beside the paper's, and the evaluations hierarchical mode
//! (threshold 0.01) would need. The size is the first argument (default 512):
//!
//! ```text
//! cargo run --release --example fig7_eroded -- 128
//! ```

fn main() -> std::process::ExitCode {
    affine_shaders::paper::figures::run_example(5, std::env::args().skip(1))
}
