//! What the cascade's later stages gain on this shader, measured on a pilot
//! sample of the bake's cells before the bake runs: how much of the `raa` error
//! term its sparse stage leaves, and, for the shaders that go to the sparse
//! form directly, whether its interval stage brings any channel under a limit.
//!
//! # The sparse stage's remainder
//!
//! The cascade sends a channel that the `raa` stage leaves at or above a limit
//! to the sparse stage where the form's part along the inputs, `w - 2 err`,
//! would pass (`second_stage_may_pass`): it supposes the sparse form could
//! remove the whole error term `err`. How much of it the sparse form really
//! removes depends on the shader. Measured at 128^2 on every cell that took the
//! sparse stage, as the fraction it left,
//!
//! ```text
//! rho = (w_sparse / 0.9 - (w - 2 err)) / (2 err)
//! ```
//!
//! (the `0.9` is the gate's margin for the coefficients along the inputs; a
//! gate assuming `rho` sends the channel exactly where `w_sparse` passes),
//! the least `rho` of any channel was 0.47 on granite (10065 sparse evaluations
//! for 366 channels brought under a limit), 1.00 on screen and 1.06 on brick,
//! but 0 on checker and 0.03 to 0.06 on blue marble and wood, whose error
//! terms the sparse form removes nearly whole on some cells. (Checker's is
//! 1.00 since `raa` scales a point by a constant exactly: its error terms at
//! the checks' edges are gone from the `raa` stage itself.)
//!
//! So the cascade evaluates a fixed pseudo-random sample of the cells (one in
//! [`SHARE`]) on both stages first, and where the least `rho` of the sample is
//! at least [`LEAST_TRUSTED`], its gate then supposes that the sparse stage
//! leaves at least that least `rho` less [`MARGIN`] of the error term. The
//! sample is the same for every thread count and shard, so the bake stays
//! deterministic. Only the cost is steered: a channel
//! whose sparse stage is skipped keeps the `raa` and interval stages' sound
//! enclosure, and only a cell that would have left less of its error than any
//! pilot cell can lose a limit it would have passed.
//!
//! # The interval stage of divided-difference shaders
//!
//! Shaders whose derivatives are divided differences take the sparse form on
//! every cell, then intervals where it misses a limit. On `bump` and `stripes`
//! the intervals matter (at 128^2 without them `within_5` 0.574 -> 0.569 and
//! 0.638 -> 0.602), on `eroded` they change no `within_*` figure (at 256^2 none
//! of 63344 interval evaluations brought a channel under a limit, 0.92x the
//! time without them). The pilot evaluates its cells on both stages, and where
//! at least [`MIN_SAMPLES`] of them took the interval stage and none of those
//! came under a limit by it, the bake skips the stage on whole cells.

use std::time::Instant;

use rayon::prelude::*;

use super::rng::SplitMix;
use super::{edge, Ctx, Evals, Texel};

/// One cell in `SHARE` is a pilot cell, picked by a hash of its position (a
/// regular lattice would alias with a periodic pattern: on `checker` one fell
/// inside the checks only, where the sparse stage gains least).
const SHARE: u64 = 64;

/// The hash's seed: the same pilot for every bake of the same cells.
const PILOT_SEED: u64 = 0x9110_7ce1;

/// The fewest pilot cells worth evaluating: a smaller bake (under about 32^2
/// cells) takes no pilot, and the gate supposes the whole error term removable.
const MIN_CELLS: usize = 16;

/// The fewest pilot channels the estimate is made from; with fewer, the gate
/// keeps supposing the sparse form removes the whole error term (`0`).
const MIN_SAMPLES: usize = 16;

/// Below this least `rho` of the pilot the gate takes none: the sparse form
/// removes nearly all of the error on some cells, and cells outside the
/// pilot may have it removed whole (blue marble and wood, least `rho` 0.03
/// and 0.06 over all their cells at 128^2).
const LEAST_TRUSTED: f64 = 0.3;

/// Taken off the pilot's least `rho`: cells outside the pilot may go lower.
const MARGIN: f64 = 0.1;

/// What the pilot measured, and what it cost.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Pilot {
    /// The fraction of a channel's error term the gate supposes the sparse
    /// stage leaves at least (`0` where the pilot has too few channels that
    /// took the sparse stage, or found one left with less than
    /// [`LEAST_TRUSTED`]).
    pub remainder: f64,
    /// Whether a divided-difference shader's cascade skips its interval stage
    /// on whole cells (no pilot cell came under a limit by it).
    pub skip_interval: bool,
    /// The pilot cells' evaluations (counted in the bake's statistics).
    pub evals: Evals,
    /// Their wall time, seconds (counted in the bake's).
    pub seconds: f64,
}

/// The pilot of `ctx`'s cells.
pub(crate) fn measure(ctx: &Ctx<'_>) -> Pilot {
    let start = Instant::now();
    let cells = pilot_cells(ctx.m);
    if cells.len() < MIN_CELLS {
        return Pilot::default();
    }
    let mut pilot = if ctx.cascade_sparse_only {
        measure_interval(ctx, &cells)
    } else {
        measure_remainder(ctx, &cells)
    };
    pilot.seconds = start.elapsed().as_secs_f64();
    pilot
}

/// The pilot cells of a bake of `m x m` cells: one in [`SHARE`], by a hash of
/// the position.
fn pilot_cells(m: u32) -> Vec<(u32, u32)> {
    (0..m)
        .flat_map(|j| (0..m).map(move |i| (i, j)))
        .filter(|&(i, j)| {
            let index = (j as u64) << 32 | i as u64;
            SplitMix::new(PILOT_SEED, index, 0).next_u64() % SHARE == 0
        })
        .collect()
}

/// `f` of every pilot cell's region, in parallel, with a context per worker.
fn over_cells<T: Send>(
    ctx: &Ctx<'_>,
    cells: &[(u32, u32)],
    f: impl Fn(&Ctx<'_>, [f64; 2], [f64; 2]) -> T + Sync,
) -> Vec<T> {
    cells
        .par_iter()
        .map_init(
            || ctx.for_worker(),
            |ctx, &(i, j)| {
                let a = [edge(i, ctx.m), edge(i + 1, ctx.m)];
                let b = [edge(j, ctx.m), edge(j + 1, ctx.m)];
                f(ctx, a, b)
            },
        )
        .collect()
}

/// The sparse stage's remainder from the `raa` cascade's pilot cells.
fn measure_remainder(ctx: &Ctx<'_>, cells: &[(u32, u32)]) -> Pilot {
    let measured = over_cells(ctx, cells, |ctx, a, b| {
        let (stages, evals) = ctx.both_stages(a, b);
        let rhos = stages
            .map(|(fast, errs, sparse)| remainders(ctx, &fast, errs, &sparse))
            .unwrap_or_default();
        (rhos, evals)
    });
    let mut evals = Evals::default();
    let mut rhos = Vec::new();
    for (r, e) in measured {
        rhos.extend(r);
        evals.add(e);
    }
    let least = rhos.iter().copied().fold(f64::INFINITY, f64::min);
    let remainder = if rhos.len() < MIN_SAMPLES || least < LEAST_TRUSTED {
        0.0
    } else {
        least - MARGIN
    };
    Pilot {
        remainder,
        evals,
        ..Pilot::default()
    }
}

/// Whether the interval stage of a divided-difference shader's cascade
/// brought a pilot cell under a limit.
fn measure_interval(ctx: &Ctx<'_>, cells: &[(u32, u32)]) -> Pilot {
    let measured = over_cells(ctx, cells, |ctx, a, b| ctx.sparse_then_interval(a, b));
    let (mut evals, mut runs, mut passes) = (Evals::default(), 0, 0);
    let limits = [ctx.cascade_threshold, 5.0 * ctx.cascade_threshold];
    for (sparse, tight, e) in measured {
        evals.add(e);
        if let Some(tight) = tight {
            runs += 1;
            let passed = |t: &Texel, c: usize, l: f64| t.hi[c] - t.lo[c] < l;
            passes += limits
                .iter()
                .any(|&l| (0..3).any(|c| !passed(&sparse, c, l) && passed(&tight, c, l)))
                as usize;
        }
    }
    Pilot {
        skip_interval: runs >= MIN_SAMPLES && passes == 0,
        evals,
        ..Pilot::default()
    }
}

/// Each bounded channel's `rho` of a cell that missed the smaller limit on the
/// first stages (`fast`, with the `raa` error terms `errs`) and took the sparse
/// stage (`sparse`, intersected with `fast`).
fn remainders(ctx: &Ctx<'_>, fast: &Texel, errs: [f64; 3], sparse: &Texel) -> Vec<f64> {
    (0..3)
        .filter_map(|c| {
            let (w, err) = (fast.hi[c] - fast.lo[c], errs[c]);
            let ws = sparse.hi[c] - sparse.lo[c];
            let bounded = w.is_finite() && ws.is_finite() && err > 0.0;
            (bounded && w >= ctx.cascade_threshold)
                .then(|| (ws / 0.9 - (w - 2.0 * err)) / (2.0 * err))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bake::{BakeOptions, Method};
    use crate::Scene;

    /// The pilot of `name` baked at `size`^2 on the cascade.
    fn pilot_of(name: &str, size: u32) -> Pilot {
        let scene = Scene::default();
        let shader = (shaders_stdlib::shaders::find(name).expect(name).make)();
        let options = BakeOptions {
            size,
            method: Method::Cascade,
            ..BakeOptions::default()
        };
        Ctx::new(&scene, shader.as_ref(), &options).pilot
    }

    /// The pilot's remainder for `name` at `size`^2.
    fn remainder(name: &str, size: u32) -> f64 {
        pilot_of(name, size).remainder
    }

    #[test]
    fn the_gate_takes_a_remainder_only_where_the_sparse_stage_leaves_much_error() {
        // Granite's sparse stage leaves about half its error term or more on
        // every cell: the gate takes that.
        let granite = remainder("granite", 96);
        assert!(
            (LEAST_TRUSTED - MARGIN..1.0).contains(&granite),
            "{granite}"
        );
        // Checker's leaves all of it since a point scaled by a constant stays
        // exact on `raa` (over every cell at 96^2 the least `rho` is 1.002;
        // before, the sparse stage removed the whole term at the checks' edges).
        let checker = remainder("checker", 96);
        assert!(
            (LEAST_TRUSTED - MARGIN..1.0).contains(&checker),
            "{checker}"
        );
        // Blue marble's removes nearly all of it on some cells (the least `rho`
        // over every cell at 96^2 is 0.08): there the gate supposes it could
        // remove it all, as without a pilot.
        assert_eq!(remainder("bluemarble", 96), 0.0);
        // Shaders whose derivatives are divided differences have no `raa`
        // stage to gate.
        assert_eq!(remainder("bump", 96), 0.0);
    }

    /// Whether the pilot of `name` at `size`^2 skips the interval stage.
    fn skips_interval(name: &str, size: u32) -> bool {
        pilot_of(name, size).skip_interval
    }

    #[test]
    fn divided_difference_shaders_skip_the_interval_stage_only_where_it_never_passes() {
        // Eroded's interval stage brings nothing under a limit; bump's and
        // stripes' bring many channels there.
        assert!(skips_interval("eroded", 96));
        assert!(!skips_interval("bump", 96));
        assert!(!skips_interval("stripes", 96));
        // The other shaders have a `raa` stage, whose interval stage stays.
        assert!(!skips_interval("granite", 96));
    }

    #[test]
    fn the_pilot_is_the_same_on_every_call() {
        assert_eq!(
            remainder("granite", 64).to_bits(),
            remainder("granite", 64).to_bits()
        );
    }
}
