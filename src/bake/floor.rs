//! The sampled floor of a bake's error statistics: how small the enclosures could
//! be at best.
//!
//! Any sound enclosure of a cell holds every value the shader takes over the cell,
//! so its width is at least the cell's *true variation* (max - min of the colour
//! over the cell). Dense point sampling underestimates that variation, so the
//! fraction of sampled variations below 5 % (1 %) is an upper estimate of what any
//! sound method, ours or the paper's, can reach on `within_5` (`within_1`). The
//! figures table prints it beside ours and the paper's: where the paper's numbers
//! exceed the floor, its error measure cannot have been the range of a sound
//! enclosure at this scene's scale.
//!
//! The floor is estimated on a random subset of cells (the same subset for every
//! run with the same seed); ours is counted on the same subset, so
//! `ours <= floor` holds up to the sampling's underestimate.

use shaders_stdlib::DynShader;

use super::rng::SplitMix;
use super::{edge, Bake};
use crate::Scene;

/// The floor and our fractions on the same sampled cells.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Floor {
    /// The cells sampled.
    pub cells: u32,
    /// Point samples per cell (a `k x k` grid with the corners).
    pub samples_per_cell: u32,
    /// Fraction of the sampled colour values whose sampled variation is below 5 %.
    pub floor_5: f64,
    /// Likewise below 1 %.
    pub floor_1: f64,
    /// Fraction of the same cells' colour values whose enclosure is below 5 %.
    pub ours_5: f64,
    /// Likewise below 1 %.
    pub ours_1: f64,
}

/// Samples `cells` random cells of `bake` (drawn with the bake's seed) on a
/// `k x k` grid of `f64` point samples each (corners included, `k >= 2`), with the
/// bake's derivative step, and compares their sampled variation with the baked
/// enclosures of the same cells.
pub fn sampled_floor(
    scene: &Scene,
    shader: &dyn DynShader,
    bake: &Bake,
    cells: u32,
    k: u32,
) -> Floor {
    let k = k.max(2);
    let m = bake.cells_per_side();
    let du = 1.0 / bake.options.size as f32;
    let mut rng = SplitMix::new(bake.options.seed, 0, 0xf1004);
    let (mut f5, mut f1, mut o5, mut o1) = (0u64, 0u64, 0u64, 0u64);
    for _ in 0..cells {
        let (i, j) = (
            (rng.unit() * m as f64) as u32 % m,
            (rng.unit() * m as f64) as u32 % m,
        );
        let (u0, u1) = (edge(i, m), edge(i + 1, m));
        let (v0, v1) = (edge(j, m), edge(j + 1, m));
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for a in 0..k {
            for b in 0..k {
                let u = u0 + (u1 - u0) * a as f64 / (k - 1) as f64;
                let v = v0 + (v1 - v0) * b as f64 / (k - 1) as f64;
                let ci = scene.shade_dyn::<f64>(shader, &u, &v, du, du).ci;
                for (c, x) in [ci.r, ci.g, ci.b].into_iter().enumerate() {
                    lo[c] = lo[c].min(x);
                    hi[c] = hi[c].max(x);
                }
            }
        }
        let ours = bake.cell(i, j).error();
        for c in 0..3 {
            let w = hi[c] - lo[c];
            f5 += (w < 0.05) as u64;
            f1 += (w < 0.01) as u64;
            o5 += (ours[c] < 0.05) as u64;
            o1 += (ours[c] < 0.01) as u64;
        }
    }
    let n = (3 * cells.max(1)) as f64;
    Floor {
        cells,
        samples_per_cell: k * k,
        floor_5: f5 as f64 / n,
        floor_1: f1 as f64 / n,
        ours_5: o5 as f64 / n,
        ours_1: o1 as f64 / n,
    }
}
