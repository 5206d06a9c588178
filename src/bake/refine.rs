//! Sub-texel refinement: a cell whose enclosure misses the bake's limit is
//! re-evaluated as `2 x 2` sub-cells, those that still miss it as `2 x 2` again,
//! down to `R x R` sub-cells (`R = BakeOptions::refine`, 2, 4 or 8), all with the
//! cell's own derivative step (`du = dv = 1 / size`), so the shaded function is the
//! same as the cell's and only the regions shrink.
//!
//! The cell then holds, per channel, the hull of its sub-cells' enclosures and the
//! average of their mean bounds (the sub-cells have equal areas: [`Texel::merge`]),
//! each intersected with the cell's own bound (both are sound). Affine enclosures
//! shrink with the region (the part along the inputs linearly, the nonlinear error
//! quadratically) down to the cell's true variation, so this is the route that
//! approaches the sampled floor ([`super::floor`]); its cost is the sub-cells'
//! evaluations, which the statistics count.
//!
//! The sizes are chosen per cell from its errors: a part is split only while some
//! channel misses the limit, and a split that does not narrow any missing channel
//! of its part by at least a tenth ends the descent there (an edge of the pattern
//! or a true variation above the limit: smaller parts cannot pass either). A cell
//! whose `f64` values at a 3 x 3 grid already spread over the limit (and over five
//! times it) in every channel that misses it is not refined at all: no enclosure
//! of it can pass (`may_pass`; measured at 512^2 on blue marble with `--refine 4`,
//! the same `within_*` from 0.72 of the evaluations; bump at 256^2 0.30).

use super::{Ctx, Evals, Texel};

/// How much a split must narrow a missing channel to go on splitting.
const PROGRESS: f64 = 0.9;

/// `t`, the texel of the region `a x b` that took `evals`, refined as the module
/// docs say (unchanged when the bake does not refine or `t` passes).
pub(crate) fn refined(
    ctx: &Ctx<'_>,
    a: [f64; 2],
    b: [f64; 2],
    t: Texel,
    evals: Evals,
) -> (Texel, Evals) {
    let mut total = evals;
    if ctx.refine < 2 || !may_pass(ctx, a, b, &t, ctx.refine_limit) {
        return (t, total);
    }
    let t = descend(ctx, a, b, t, ctx.refine, &mut total);
    (t, total)
}

/// Whether channel `c` of `t` misses the limit (an unbounded channel does).
fn misses(t: &Texel, c: usize, limit: f64) -> bool {
    let e = t.hi[c] - t.lo[c];
    e >= limit || e.is_nan()
}

/// Point samples per side of the grid [`may_pass`] takes over a region.
const SAMPLE_SIDE: u32 = 3;

/// Whether some channel of the cell's texel `t` that misses the limit (or five
/// times it) may pass it on smaller parts: whether the `f64` values at a
/// [`SAMPLE_SIDE`]^2 grid over the cell (corners included) spread less than
/// that limit in such a channel. The parts' hull contains those values, so
/// where they spread over it in every missing channel no refinement can pass
/// it, and the cell is not refined at all (this steers only the cost: what is
/// stored is `t`, sound as it is). Only the whole cell is tested: a part that
/// cannot pass a limit on its own still narrows the hull when refined.
fn may_pass(ctx: &Ctx<'_>, a: [f64; 2], b: [f64; 2], t: &Texel, limit: f64) -> bool {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    let n = SAMPLE_SIDE - 1;
    for y in 0..=n {
        for x in 0..=n {
            let u = a[0] + (a[1] - a[0]) * x as f64 / n as f64;
            let v = b[0] + (b[1] - b[0]) * y as f64 / n as f64;
            let p = ctx.point_f64(u, v);
            for c in 0..3 {
                lo[c] = lo[c].min(p[c]);
                hi[c] = hi[c].max(p[c]);
            }
        }
    }
    // A NaN sample (min/max skip it) leaves the spread as it is: still a lower
    // bound of any enclosure's width. Both figures' limits count (the limit
    // and five times it, `within_1` and `within_5` at the default threshold):
    // parts that cannot pass the limit may still pass five times it.
    [limit, 5.0 * limit].into_iter().any(|l| {
        (0..3).any(|c| {
            misses(t, c, l) && {
                let spread = hi[c] - lo[c];
                spread < l || spread.is_nan()
            }
        })
    })
}

fn descend(
    ctx: &Ctx<'_>,
    a: [f64; 2],
    b: [f64; 2],
    t: Texel,
    sides: u32,
    evals: &mut Evals,
) -> Texel {
    let limit = ctx.refine_limit;
    if sides < 2 || !(0..3).any(|c| misses(&t, c, limit)) {
        return t;
    }
    let (am, bm) = (0.5 * (a[0] + a[1]), 0.5 * (b[0] + b[1]));
    let quads = [
        ([a[0], am], [b[0], bm]),
        ([am, a[1]], [b[0], bm]),
        ([a[0], am], [bm, b[1]]),
        ([am, a[1]], [bm, b[1]]),
    ];
    let mut parts = quads.map(|(qa, qb)| {
        let (p, e) = ctx.region_counted(qa, qb);
        evals.add(Evals {
            refine: e.total,
            ..e
        });
        p
    });
    let split = Texel::tighter(&t, &Texel::merge(&parts));
    let progress = (0..3).any(|c| {
        misses(&t, c, limit) && {
            let (before, after) = (t.hi[c] - t.lo[c], split.hi[c] - split.lo[c]);
            after < PROGRESS * before || (!before.is_finite() && after.is_finite())
        }
    });
    if !progress {
        return split;
    }
    for (p, (qa, qb)) in parts.iter_mut().zip(quads) {
        *p = descend(ctx, qa, qb, *p, sides / 2, evals);
    }
    Texel::tighter(&t, &Texel::merge(&parts))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bake::BakeOptions;
    use crate::Scene;

    /// A texel that misses both limits in every channel.
    fn wide() -> Texel {
        let mut t = Texel::exact([0.5; 3]);
        t.lo = [0.0; 3];
        t.hi = [1.0; 3];
        t
    }

    #[test]
    fn cells_whose_samples_spread_past_the_limits_are_not_refined() {
        let scene = Scene::default();
        let shader = (shaders_stdlib::shaders::find("checker")
            .expect("checker")
            .make)();
        let options = BakeOptions {
            refine: 4,
            ..BakeOptions::default()
        };
        let ctx = Ctx::new(&scene, shader.as_ref(), &options);
        // Over a quarter of the sphere the checks alternate: no part can pass.
        assert!(!may_pass(&ctx, [0.0, 0.25], [0.25, 0.5], &wide(), 0.01));
        // Over a tiny square the colour barely moves: parts may pass.
        let (a, b) = ([0.3, 0.3 + 1e-7], [0.4, 0.4 + 1e-7]);
        assert!(may_pass(&ctx, a, b, &wide(), 0.01));
        // A texel that passes both limits needs nothing.
        let t = Texel::exact([0.5; 3]);
        assert!(!may_pass(&ctx, a, b, &t, 0.01));
    }
}
