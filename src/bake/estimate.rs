//! The texel value a user sees: the best estimate of the cell's mean the bake has.
//!
//! A guaranteed bake bounds each cell's mean in `[mean_lo, mean_hi]`. Where that
//! bound is narrow the affine centre (or the interval midpoint) is as good an
//! estimate as any. Where it is wide, the centre of a wide form says little
//! about the mean (it can lie anywhere in the bound, and an unbounded channel
//! has no centre at all), so the value is instead the average of
//! [`ESTIMATE_SIDE`]^2 stratified `f32` point samples (one jittered sample in each
//! cell of an `ESTIMATE_SIDE x ESTIMATE_SIDE` grid over the cell), clamped into the
//! guaranteed mean bound. The bounds are untouched: only `Texel::mean` changes.

use super::{edge, rng::SplitMix, Ctx, Texel, Tile};

/// The width of the mean bound from which a channel's value comes from point
/// samples instead of the centre: one 8-bit display step (the centre lies in
/// the bound, so below it the centre is within a step of the true mean).
pub const ESTIMATE_WIDTH: f64 = 1.0 / 256.0;

/// Point samples per side of the stratified estimate (16 samples per cell).
pub const ESTIMATE_SIDE: u32 = 4;

/// Replaces the mean of every channel whose mean bound is at least
/// [`ESTIMATE_WIDTH`] wide (or unbounded) by the clamped stratified estimate,
/// in the cells of `tile` (row-major over the tile); returns the point samples
/// taken. Each cell's samples are seeded by the cell's coordinates alone, so a
/// tile gives the same values in a whole bake and in a shard.
pub(crate) fn refine_means(ctx: &Ctx<'_>, tile: &Tile, cells: &mut [Texel]) -> u64 {
    let mut samples = 0;
    let mut k = 0;
    for j in tile.j[0]..tile.j[1] {
        for i in tile.i[0]..tile.i[1] {
            let t = &mut cells[k];
            k += 1;
            let wide = [0, 1, 2].map(|c| {
                let w = t.mean_hi[c] - t.mean_lo[c];
                w >= ESTIMATE_WIDTH || w.is_nan()
            });
            if !wide.contains(&true) {
                continue;
            }
            let avg = stratified(ctx, i, j);
            for c in (0..3).filter(|&c| wide[c]) {
                t.mean[c] = clamp_into(avg[c], t.mean_lo[c], t.mean_hi[c]);
            }
            samples += (ESTIMATE_SIDE * ESTIMATE_SIDE) as u64;
        }
    }
    samples
}

/// The average colour of the stratified `f32` samples of cell `(i, j)`.
fn stratified(ctx: &Ctx<'_>, i: u32, j: u32) -> [f64; 3] {
    let m = ctx.m;
    let (a0, a1) = (edge(i, m), edge(i + 1, m));
    let (b0, b1) = (edge(j, m), edge(j + 1, m));
    let q = ESTIMATE_SIDE;
    let mut rng = SplitMix::new(ctx.seed, (j as u64) << 32 | i as u64, 3);
    let mut sum = [0.0; 3];
    for y in 0..q {
        for x in 0..q {
            let u = a0 + (a1 - a0) * (x as f64 + rng.unit()) / q as f64;
            let v = b0 + (b1 - b0) * (y as f64 + rng.unit()) / q as f64;
            let p = ctx.point(u, v);
            for c in 0..3 {
                sum[c] += p[c];
            }
        }
    }
    sum.map(|s| s / (q * q) as f64)
}

/// `x` clamped into `[lo, hi]` where that is a bound; a NaN estimate (a shader
/// that is NaN at the samples) takes the bound's middle, or 0 when unbounded.
fn clamp_into(x: f64, lo: f64, hi: f64) -> f64 {
    let x = if x.is_nan() {
        if lo.is_finite() && hi.is_finite() {
            0.5 * (lo + hi)
        } else {
            0.0
        }
    } else {
        x
    };
    x.max(lo).min(hi)
}

#[cfg(test)]
mod tests {
    use super::clamp_into;

    #[test]
    fn estimates_stay_inside_the_bound() {
        assert_eq!(clamp_into(2.0, 0.0, 1.0), 1.0);
        assert_eq!(clamp_into(-1.0, 0.0, 1.0), 0.0);
        assert_eq!(clamp_into(0.25, 0.0, 1.0), 0.25);
        assert_eq!(clamp_into(f64::NAN, 0.0, 1.0), 0.5);
        assert_eq!(clamp_into(f64::NAN, f64::NEG_INFINITY, f64::INFINITY), 0.0);
        assert_eq!(clamp_into(0.7, f64::NEG_INFINITY, f64::INFINITY), 0.7);
    }
}
