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
//! of it can pass ([`super::spread`]; measured at 512^2 on blue marble with `--refine 4`,
//! the same `within_*` from 0.72 of the evaluations; bump at 256^2 0.30).

use super::spread::{misses, LazySpread};
use super::{Ctx, Evals, Texel};

/// How much a split must narrow a missing channel to go on splitting.
const PROGRESS: f64 = 0.9;

/// `t`, the texel of the region `a x b` that took `evals`, refined as the module
/// docs say (unchanged when the bake does not refine or `t` passes); `spread`
/// is the region's ([`super::spread`]).
pub(crate) fn refined(
    ctx: &Ctx<'_>,
    a: [f64; 2],
    b: [f64; 2],
    t: Texel,
    evals: Evals,
    spread: &mut LazySpread,
) -> (Texel, Evals) {
    let mut total = evals;
    if ctx.refine < 2 || !spread.get(ctx).may_pass(&t, ctx.refine_limit) {
        return (t, total);
    }
    let t = descend(ctx, a, b, t, ctx.refine, &mut total);
    (t, total)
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
