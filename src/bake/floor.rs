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
//!
//! The floor needs only point samples: [`variation_floor`] computes it for a
//! shader, a size and a rate without a bake (the sweeps of
//! `examples/floor_sensitivity.rs`); [`sampled_floor`] computes the same numbers
//! for a bake's own size, rate and seed and counts the bake's enclosures on the
//! same cells.
//!
//! ```
//! use affine_shaders::bake::floor::variation_floor;
//! use affine_shaders::Scene;
//! use shaders_stdlib::shaders::find;
//!
//! let matte = (find("matte").unwrap().make)();
//! let (f5, f1) = variation_floor(&Scene::default(), matte.as_ref(), 64, 1, 1, 32, 3);
//! assert!((0.0..=1.0).contains(&f1) && f1 <= f5 && f5 <= 1.0);
//! ```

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

/// Calls `visit(i, j, widths)` for each of `cells` random sample cells `(i, j)` of
/// a `size x size` texture at `rate` sample cells per texel side (drawn from
/// `seed`, the same cells for the same arguments), with `widths` the sampled
/// variation (max - min) of each colour channel on a `k x k` grid of `f64` point
/// samples (corners included, `k >= 2`) and the derivative step `1 / size`.
fn sample_cells(
    scene: &Scene,
    shader: &dyn DynShader,
    (size, rate, seed): (u32, u32, u64),
    cells: u32,
    k: u32,
    mut visit: impl FnMut(u32, u32, [f64; 3]),
) {
    let k = k.max(2);
    let m = size * rate;
    let du = 1.0 / size as f32;
    let mut rng = SplitMix::new(seed, 0, 0xf1004);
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
        visit(i, j, [0, 1, 2].map(|c| hi[c] - lo[c]));
    }
}

/// The floor alone, without a bake: of the colour values of `cells` random sample
/// cells of a `size x size` texture of `shader` at `rate` sample cells per texel
/// side (the cells [`sampled_floor`] draws for a bake with this size, rate and
/// seed), the fractions `(below 5 %, below 1 %)` whose sampled variation on a
/// `k x k` grid of `f64` point samples (corners included, `k >= 2`) is below the
/// limit. Equal, bit for bit, to the `floor_5`, `floor_1` of [`sampled_floor`] on
/// such a bake.
pub fn variation_floor(
    scene: &Scene,
    shader: &dyn DynShader,
    size: u32,
    rate: u32,
    seed: u64,
    cells: u32,
    k: u32,
) -> (f64, f64) {
    let (mut f5, mut f1) = (0u64, 0u64);
    sample_cells(scene, shader, (size, rate, seed), cells, k, |_, _, w| {
        for w in w {
            f5 += (w < 0.05) as u64;
            f1 += (w < 0.01) as u64;
        }
    });
    let n = (3 * cells.max(1)) as f64;
    (f5 as f64 / n, f1 as f64 / n)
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
    let o = &bake.options;
    let (mut f5, mut f1, mut o5, mut o1) = (0u64, 0u64, 0u64, 0u64);
    sample_cells(
        scene,
        shader,
        (o.size, o.rate, o.seed),
        cells,
        k,
        |i, j, w| {
            let ours = bake.cell(i, j).error();
            for c in 0..3 {
                f5 += (w[c] < 0.05) as u64;
                f1 += (w[c] < 0.01) as u64;
                o5 += (ours[c] < 0.05) as u64;
                o1 += (ours[c] < 0.01) as u64;
            }
        },
    );
    let n = (3 * cells.max(1)) as f64;
    Floor {
        cells,
        samples_per_cell: k.max(2) * k.max(2),
        floor_5: f5 as f64 / n,
        floor_1: f1 as f64 / n,
        ours_5: o5 as f64 / n,
        ours_1: o1 as f64 / n,
    }
}
