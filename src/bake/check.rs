//! The built-in soundness check: random `f64` point samples against the enclosures.

use super::{edge, inside, rng::SplitMix, Ctx, Texel, Tile};

/// Checks `k` random `f64` point samples per cell against the cells of `tile`
/// (row-major over the tile): `(colour values checked, colour values inside)`.
/// Each cell's samples are seeded by the cell's coordinates alone, so a tile
/// gives the same counts in a whole bake and in a shard.
pub(crate) fn check(ctx: &Ctx<'_>, tile: &Tile, cells: &[Texel], k: u32) -> (u64, u64) {
    let m = ctx.m;
    let (mut checked, mut ok) = (0u64, 0u64);
    if k == 0 {
        return (checked, ok);
    }
    let mut cell = cells.iter();
    for j in tile.j[0]..tile.j[1] {
        for i in tile.i[0]..tile.i[1] {
            let t = cell.next().expect("one texel per cell of the tile");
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
}
