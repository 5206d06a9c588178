//! Figure 4 of the paper: blue marble (turbulence), sampled at the texel rate.
//!
//! Bakes `bluemarble` on the figures' scene (affine, flat mode) into `out/` and prints its
//! within_5 / within_1 beside the paper's, and the evaluations hierarchical mode
//! (threshold 0.01) would need. The size is the first argument (default 512):
//!
//! ```text
//! cargo run --release --example fig4_bluemarble -- 128
//! ```

fn main() -> std::process::ExitCode {
    affine_shaders::paper::figures::run_example(2, std::env::args().skip(1))
}
