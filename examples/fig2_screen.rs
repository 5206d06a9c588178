//! Figure 2 of the paper: the screen shader with illumination.
//!
//! Bakes `screen` on the figures' scene (affine, flat mode) into `out/` and prints its
//! within_5 / within_1 beside the paper's, and the evaluations hierarchical mode
//! (threshold 0.01) would need. The size is the first argument (default 512):
//!
//! ```text
//! cargo run --release --example fig2_screen -- 128
//! ```

fn main() -> std::process::ExitCode {
    affine_shaders::paper::figures::run_example(0, std::env::args().skip(1))
}
