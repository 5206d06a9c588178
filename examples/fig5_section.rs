//! Figure 5 of the paper: a cross-section of blue marble, `u` in `[0, 0.25]` at
//! `v = 0.3`, with the affine enclosures at the texel rate and at twice the rate
//! drawn around the true curve (`out/bluemarble_section.png` and `.csv`). The
//! texture size (which sets the texel) is the first argument (default 512):
//!
//! ```text
//! cargo run --release --example fig5_section
//! ```

use std::process::ExitCode;

use affine_shaders::paper::figures::{section_plot, size_argument};
use affine_shaders::Scene;

fn main() -> ExitCode {
    let size = match size_argument(std::env::args().nth(1)) {
        Ok(n) => n,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    match section_plot(&Scene::default(), size, std::path::Path::new("out")) {
        Ok((files, one, two)) => {
            for f in files {
                println!("wrote {}", f.display());
            }
            println!("mean enclosure width of Ci.b: {one:.4} at 1x rate, {two:.4} at 2x rate");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
