//! Figure 5 of the paper: a cross-section of blue marble, `u` in `[0, 0.25]` at
//! `v = 0.3`, with the affine enclosures at the texel rate and at twice the rate
//! drawn around the true curve (`out/bluemarble_section.png` and `.csv`). The
//! texture size (which sets the texel) is the first argument (default 512):
//!
//! ```text
//! cargo run --release --example fig5_section
//! ```

use affine_shaders::figures::section_plot;
use affine_shaders::Scene;

fn main() {
    let size = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(512);
    match section_plot(&Scene::default(), size, std::path::Path::new("out")) {
        Ok((files, one, two)) => {
            for f in files {
                println!("wrote {}", f.display());
            }
            println!("mean enclosure width of Ci.b: {one:.4} at 1x rate, {two:.4} at 2x rate");
        }
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}
