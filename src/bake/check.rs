//! The built-in soundness check: random `f64` point samples against the enclosures.

use rayon::prelude::*;

use super::{edge, inside, rng::SplitMix, tiles, Ctx, Texel};

/// Checks `k` random `f64` point samples per cell against `cells` (row-major,
/// `ctx.m` per side): `(colour values checked, colour values inside)`.
pub(crate) fn check(ctx: &Ctx<'_>, cells: &[Texel], k: u32) -> (u64, u64) {
    if k == 0 {
        return (0, 0);
    }
    let m = ctx.m;
    tiles(m)
        .par_iter()
        .map(|tile| {
            let (mut checked, mut ok) = (0u64, 0u64);
            for j in tile.j[0]..tile.j[1] {
                for i in tile.i[0]..tile.i[1] {
                    let t = &cells[(j * m + i) as usize];
                    let mut rng = SplitMix::new(ctx.seed, (j as u64) << 32 | i as u64, 2);
                    let (a0, a1) = (edge(i, m), edge(i + 1, m));
                    let (b0, b1) = (edge(j, m), edge(j + 1, m));
                    for _ in 0..k {
                        let u = a0 + (a1 - a0) * rng.unit();
                        let v = b0 + (b1 - b0) * rng.unit();
                        let x = ctx.point_f64(u, v);
                        for (c, xc) in x.into_iter().enumerate() {
                            checked += 1;
                            ok += inside(xc, t.lo[c], t.hi[c]) as u64;
                        }
                    }
                }
            }
            (checked, ok)
        })
        .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1))
}
