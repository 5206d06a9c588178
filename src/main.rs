//! The affine-shaders command line: see [`affine_shaders::cli`].
//!
//! Without arguments it bakes every figure of the paper into `./out` at 512 x 512
//! and prints the statistics table beside the paper's numbers.

fn main() -> std::process::ExitCode {
    affine_shaders::cli::main(std::env::args().skip(1))
}
