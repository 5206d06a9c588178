//! The sampled spread of a region: what no enclosure can get under.
//!
//! The `f64` colour values at a [`SAMPLE_SIDE`] x [`SAMPLE_SIDE`] grid over a
//! region (corners included) are values of the region's true range, so per
//! channel their spread `max - min` is a lower bound of every sound
//! enclosure's width. Where it already reaches a limit, no costlier evaluation
//! of the region (the cascade's sparse stage, sub-texel refinement) can bring
//! the channel under that limit, and the bake skips it. This steers only the
//! cost: what is stored is always a sound enclosure from the stages that ran.
//!
//! Both of a bake's limits count: `limit` and `5 limit` (`within_1` and
//! `within_5` at the default threshold); a channel over the first may still
//! get under the second.

use super::{Ctx, Texel};

/// Point samples per side of the grid over a region.
const SAMPLE_SIDE: u32 = 3;

/// Per channel the lowest and highest sampled value of a region.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Spread {
    lo: [f64; 3],
    hi: [f64; 3],
}

impl Spread {
    /// The spread of the region `a x b` (with the bake's derivative step).
    pub(crate) fn of(ctx: &Ctx<'_>, a: [f64; 2], b: [f64; 2]) -> Spread {
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        let n = SAMPLE_SIDE - 1;
        for y in 0..=n {
            for x in 0..=n {
                let u = a[0] + (a[1] - a[0]) * x as f64 / n as f64;
                let v = b[0] + (b[1] - b[0]) * y as f64 / n as f64;
                let p = ctx.point_f64(u, v);
                for c in 0..3 {
                    // A NaN sample (min/max skip it) leaves the spread as it
                    // is: still a lower bound of any enclosure's width.
                    lo[c] = lo[c].min(p[c]);
                    hi[c] = hi[c].max(p[c]);
                }
            }
        }
        Spread { lo, hi }
    }

    /// Whether an enclosure of channel `c` may be narrower than `limit` (a NaN
    /// spread, from infinite samples, says nothing: it may).
    pub(crate) fn below(&self, c: usize, limit: f64) -> bool {
        let spread = self.hi[c] - self.lo[c];
        spread < limit || spread.is_nan()
    }

    /// Whether some channel that `t` has at `limit` or wider (or `5 limit`)
    /// may get under that limit on a costlier evaluation.
    pub(crate) fn may_pass(&self, t: &Texel, limit: f64) -> bool {
        [limit, 5.0 * limit]
            .into_iter()
            .any(|l| (0..3).any(|c| misses(t, c, l) && self.below(c, l)))
    }
}

/// A region's spread, sampled the first time a stage asks for it (most cells
/// of a bake never need it) and then shared by the stages that do.
pub(crate) struct LazySpread {
    a: [f64; 2],
    b: [f64; 2],
    value: Option<Spread>,
}

impl LazySpread {
    /// The spread of `a x b`, not yet sampled.
    pub(crate) fn new(a: [f64; 2], b: [f64; 2]) -> LazySpread {
        LazySpread { a, b, value: None }
    }

    /// The spread, sampled now if it was not before.
    pub(crate) fn get(&mut self, ctx: &Ctx<'_>) -> &Spread {
        let (a, b) = (self.a, self.b);
        self.value.get_or_insert_with(|| Spread::of(ctx, a, b))
    }
}

/// Whether channel `c` of `t` misses `limit` (an unbounded channel does).
pub(crate) fn misses(t: &Texel, c: usize, limit: f64) -> bool {
    let e = t.hi[c] - t.lo[c];
    e >= limit || e.is_nan()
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
    fn regions_whose_samples_spread_past_the_limits_cannot_pass() {
        let scene = Scene::default();
        let shader = (shaders_stdlib::shaders::find("checker")
            .expect("checker")
            .make)();
        let options = BakeOptions::default();
        let ctx = Ctx::new(&scene, shader.as_ref(), &options);
        // Over a quarter of the sphere the checks alternate: nothing can pass.
        let s = Spread::of(&ctx, [0.0, 0.25], [0.25, 0.5]);
        assert!(!s.may_pass(&wide(), 0.01));
        // Over a tiny square the colour barely moves: it may pass.
        let s = Spread::of(&ctx, [0.3, 0.3 + 1e-7], [0.4, 0.4 + 1e-7]);
        assert!(s.may_pass(&wide(), 0.01));
        // A texel that passes both limits needs nothing.
        assert!(!s.may_pass(&Texel::exact([0.5; 3]), 0.01));
    }
}
