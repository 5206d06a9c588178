//! Figure 4 of the paper: blue marble sampled at twice the rate (2 x 2 cells per texel).
//!
//! Bakes `bluemarble` on the figures' scene (affine, flat mode) into `out/` and prints its
//! within_5 / within_1 beside the paper's, and the evaluations hierarchical mode
//! (threshold 0.01) would need. The size is the first argument (default 512):
//!
//! ```text
//! cargo run --release --example fig4_bluemarble_2x -- 128
//! ```

fn main() -> std::process::ExitCode {
    affine_shaders::paper::figures::run_example(3, std::env::args().skip(1))
}
