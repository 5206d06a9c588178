//! A mip pyramid with guaranteed means: every level's texels, from the bake's
//! `N x N` texels down to `1 x 1`.
//!
//! A texel of level `L + 1` covers the four texels `(2i, 2j)`, `(2i + 1, 2j)`,
//! `(2i, 2j + 1)`, `(2i + 1, 2j + 1)` of level `L`, each a quarter of its area, so
//!
//! - its exact mean is the average of their exact means (the integral over the
//!   union of equal areas), and the average of their mean bounds, summed and
//!   divided in outward-rounded interval arithmetic, bounds it;
//! - every value it takes is a value of one of them: the hull of their
//!   enclosures encloses it;
//! - its value is the average of their values: the box filter a renderer applies
//!   to build a mip level, so the pyramid's levels are exactly the box-filtered
//!   texture, now with a guaranteed bound on each level's mean.
//!
//! This is [`Texel::merge`] of the four children. The finest level is the bake
//! itself, flat or hierarchical: where the hierarchy accepted a coarse block, its
//! texels are that block's form restricted to each of them, and their merge has
//! the block's own centre and error term, so a coarse level gets what an
//! evaluation of the block would give (`x0 +- (|xu| + |xv| + err)` for the
//! enclosure, `x0 +- err` for the mean) without any shader evaluation, and the
//! tighter hull of the finer forms wherever the finest level needed finer
//! evaluations. The coarse levels cost no evaluation, only the merges and their
//! soundness check.

use rayon::prelude::*;
use serde::Serialize;

use super::{edge, inside, rng::SplitMix, Ctx, Tally, Texel};

/// One level of the pyramid: `size x size` texels, row-major, row `j` along `t`.
#[derive(Clone, Debug, PartialEq)]
pub struct MipLevel {
    /// Texels per side.
    pub size: u32,
    /// The texels.
    pub texels: Vec<Texel>,
}

impl MipLevel {
    /// Texel `(i, j)`.
    pub fn texel(&self, i: u32, j: u32) -> &Texel {
        &self.texels[(j * self.size + i) as usize]
    }

    /// The next coarser level, each texel the merge of its four children; `None`
    /// when the side is odd or 1 (a pyramid needs a power-of-two side).
    ///
    /// ```
    /// use affine_shaders::bake::mips::MipLevel;
    /// use affine_shaders::Texel;
    ///
    /// let fine = MipLevel {
    ///     size: 2,
    ///     texels: vec![Texel::exact([0.0; 3]), Texel::exact([1.0; 3]), Texel::exact([0.5; 3]), Texel::exact([0.5; 3])],
    /// };
    /// let coarse = fine.coarser().unwrap();
    /// assert_eq!(coarse.size, 1);
    /// let t = coarse.texel(0, 0);
    /// assert_eq!((t.lo[0], t.hi[0], t.mean[0]), (0.0, 1.0, 0.5));
    /// assert!(t.mean_lo[0] <= 0.5 && 0.5 <= t.mean_hi[0]);
    /// assert!(coarse.coarser().is_none());
    /// ```
    pub fn coarser(&self) -> Option<MipLevel> {
        if self.size % 2 != 0 {
            return None;
        }
        let n = self.size / 2;
        let texels = (0..n * n)
            .map(|k| {
                let (i, j) = (k % n, k / n);
                Texel::merge(&[
                    *self.texel(2 * i, 2 * j),
                    *self.texel(2 * i + 1, 2 * j),
                    *self.texel(2 * i, 2 * j + 1),
                    *self.texel(2 * i + 1, 2 * j + 1),
                ])
            })
            .collect();
        Some(MipLevel { size: n, texels })
    }
}

/// The statistics of one level (the `levels` list of `SHADER_stats.json`), with
/// the definitions of [`Stats`](super::Stats) over the level's texels.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LevelStats {
    /// The level: 0 is the bake's `N x N`, the last `1 x 1`.
    pub level: u32,
    /// Texels per side.
    pub size: u32,
    /// Fraction of colour values with error `< 0.05`.
    pub within_5: f64,
    /// Fraction of colour values with error `< 0.01`.
    pub within_1: f64,
    /// Fraction of checked point samples inside their texel's enclosure (level 0:
    /// the bake's own check; coarser levels: their own samples); `null` when none.
    pub sound: Option<f64>,
    /// How many colour values the level's check compared.
    pub checked: u64,
    /// Mean enclosure width over the bounded colour values.
    pub mean_error: f64,
    /// Mean width of the bound on the texel mean over the bounded colour values.
    pub mean_bound_width: f64,
    /// Colour values whose enclosure is unbounded.
    pub unbounded: u64,
    /// Shader evaluations done for this level (level 0: the bake's; the coarser
    /// levels are merges of finer ones and take none).
    pub evaluations: u64,
}

impl LevelStats {
    fn of(level: u32, l: &MipLevel, (checked, ok): (u64, u64), evaluations: u64) -> LevelStats {
        let t = Tally::of(&l.texels);
        LevelStats {
            level,
            size: l.size,
            within_5: t.within_5(),
            within_1: t.within_1(),
            sound: (checked > 0).then(|| ok as f64 / checked as f64),
            checked,
            mean_error: t.mean_error(),
            mean_bound_width: t.mean_bound_width(),
            unbounded: t.unbounded,
            evaluations,
        }
    }
}

/// Whether a bake of side `n` can have a pyramid: `n` a power of two.
pub fn pyramid_size_ok(n: u32) -> bool {
    n.is_power_of_two()
}

/// The pyramid over `finest` (`n x n` texels, `n` a power of two) and its level
/// statistics. Level 0 takes `finest_check` (checked, inside) and `evaluations`
/// from the bake; each coarser level is checked with `k` random `f64` point
/// samples per texel of its own.
pub(crate) fn pyramid(
    ctx: &Ctx<'_>,
    finest: MipLevel,
    finest_check: (u64, u64),
    evaluations: u64,
    k: u32,
) -> (Vec<MipLevel>, Vec<LevelStats>) {
    let mut stats = vec![LevelStats::of(0, &finest, finest_check, evaluations)];
    let mut levels = vec![finest];
    while let Some(next) = levels[levels.len() - 1].coarser() {
        let level = levels.len() as u32;
        stats.push(LevelStats::of(
            level,
            &next,
            check_level(ctx, &next, level, k),
            0,
        ));
        levels.push(next);
    }
    (levels, stats)
}

/// `k` random `f64` point samples per texel of `l` against its enclosures:
/// `(colour values checked, inside)`. Each texel's samples come from its own
/// stream (seed, texel, level), so the result does not depend on the threads.
fn check_level(ctx: &Ctx<'_>, l: &MipLevel, level: u32, k: u32) -> (u64, u64) {
    if k == 0 {
        return (0, 0);
    }
    let n = l.size;
    (0..n * n)
        .into_par_iter()
        .map(|idx| {
            let (i, j) = (idx % n, idx / n);
            let t = l.texel(i, j);
            let mut rng = SplitMix::new(ctx.seed, (j as u64) << 32 | i as u64, 16 + level as u64);
            let (a0, a1) = (edge(i, n), edge(i + 1, n));
            let (b0, b1) = (edge(j, n), edge(j + 1, n));
            let (mut checked, mut ok) = (0u64, 0u64);
            for _ in 0..k {
                let u = a0 + (a1 - a0) * rng.unit();
                let v = b0 + (b1 - b0) * rng.unit();
                for (c, x) in ctx.point_f64(u, v).into_iter().enumerate() {
                    checked += 1;
                    ok += inside(x, t.lo[c], t.hi[c]) as u64;
                }
            }
            (checked, ok)
        })
        .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
}
