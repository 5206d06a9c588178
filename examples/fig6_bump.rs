//! Figure 6 of the paper: the sine-wave bump sphere (calculatenormal).
//!
//! Bakes `bump` on the figures' scene (affine, flat mode) into `out/` and prints its
//! within_5 / within_1 beside the paper's, and the evaluations hierarchical mode
//! (threshold 0.01) would need. The size is the first argument (default 512):
//!
//! ```text
//! cargo run --release --example fig6_bump -- 128
//! ```

fn main() -> std::process::ExitCode {
    affine_shaders::paper::figures::run_example(4, std::env::args().skip(1))
}
