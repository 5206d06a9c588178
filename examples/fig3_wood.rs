//! Figure 3 of the paper: the wood shader (noise at a fixed frequency).
//!
//! Bakes `wood` on the figures' scene (affine, flat mode) into `out/` and prints its
//! within_5 / within_1 beside the paper's, and the evaluations hierarchical mode
//! (threshold 0.01) would need. The size is the first argument (default 512):
//!
//! ```text
//! cargo run --release --example fig3_wood -- 128
//! ```

use affine_shaders::figures::{bake_figure, FIGURES};
use affine_shaders::Scene;

fn main() {
    let size = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(512);
    let fig = FIGURES[1];
    let out = std::path::Path::new("out");
    let (flat, hier, files) =
        match bake_figure(&Scene::default(), &fig, size, out, Some(0.01), true) {
            Ok(r) => r,
            Err(e) => {
                eprintln!("error: {e}");
                std::process::exit(1);
            }
        };
    for f in files {
        println!("wrote {}", f.display());
    }
    let s = &flat.stats;
    println!(
        "figure {} ({}) at {size}x{size}: within_5 {:.3} (paper {:.2}), within_1 {:.3} (paper {:.2}), sound {:?}",
        fig.number, fig.remark, s.within_5, fig.paper.0, s.within_1, fig.paper.1, s.sound
    );
    if let Some(h) = hier {
        println!(
            "hierarchical (threshold 0.01): {} evaluations instead of {}",
            h.stats.evaluations, h.stats.flat_evaluations
        );
    }
}
