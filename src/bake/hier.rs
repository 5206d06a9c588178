//! Hierarchical mode: coarse cells first, subdivided only where the error is too big.

use super::{affine_texel, edge, interval_texel, Ctx, Method, Texel, Tile};

/// Bakes one tile hierarchically with threshold `e`: returns its cells (row-major)
/// and the evaluations made.
pub(crate) fn tile(ctx: &Ctx<'_>, tile: &Tile, e: f64) -> (Vec<Texel>, u64) {
    let w = tile.i[1] - tile.i[0];
    let h = tile.j[1] - tile.j[0];
    let mut out = vec![Texel::exact([0.0; 3]); (w * h) as usize];
    let mut evals = 0;
    cell(ctx, tile, tile.i, tile.j, e, &mut out, &mut evals);
    (out, evals)
}

/// Cells `[i0, i1) x [j0, j1)` of `tile`: one sample cell is evaluated as in flat
/// mode; a larger one is evaluated over its whole area, accepted when every
/// channel's error is below `e` (each sample cell then gets the coarse result
/// restricted to it), and split otherwise (into four, or finer where the error
/// says the next level would fail too).
fn cell(
    ctx: &Ctx<'_>,
    tile: &Tile,
    i: [u32; 2],
    j: [u32; 2],
    e: f64,
    out: &mut [Texel],
    evals: &mut u64,
) {
    let w = tile.i[1] - tile.i[0];
    let mut put = |ii: u32, jj: u32, t: Texel| {
        out[((jj - tile.j[0]) * w + (ii - tile.i[0])) as usize] = t;
    };
    *evals += 1;
    if i[1] - i[0] == 1 && j[1] - j[0] == 1 {
        put(i[0], j[0], ctx.cell(i[0], j[0]));
        return;
    }
    // The largest channel error of the cell (infinite when unbounded).
    let error = match ctx.method {
        Method::Affine => {
            let (ci, su, sv) = ctx.affine(i, j);
            let err = ci.iter().map(|c| c.bounds().width()).fold(0.0, f64::max);
            if err < e {
                for jj in j[0]..j[1] {
                    for ii in i[0]..i[1] {
                        let a = [edge(ii, ctx.m), edge(ii + 1, ctx.m)];
                        let b = [edge(jj, ctx.m), edge(jj + 1, ctx.m)];
                        put(
                            ii,
                            jj,
                            affine_texel([&ci[0], &ci[1], &ci[2]], &su, &sv, a, b),
                        );
                    }
                }
            }
            err
        }
        Method::Interval => {
            let ci = ctx.interval(i, j);
            let err = ci.iter().map(|c| c.width()).fold(0.0, f64::max);
            if err < e {
                let t = interval_texel(ci);
                for jj in j[0]..j[1] {
                    for ii in i[0]..i[1] {
                        put(ii, jj, t);
                    }
                }
            }
            err
        }
        // Validated away: hierarchical mode needs a guaranteed method.
        Method::Point | Method::MonteCarlo(_) => f64::INFINITY,
    };
    let accepted = error < e;
    if accepted {
        return;
    }
    // Split into k x k parts, k a power of two: the first k whose predicted error
    // (errors shrink about linearly with the cell's side where the shader is smooth)
    // is below twice the threshold, so levels that would surely fail are skipped.
    // Unbounded or NaN errors go straight down to single cells. Only the cost
    // depends on this guess, never a result: every accepted cell passed its test.
    let side = (i[1] - i[0]).max(j[1] - j[0]);
    let mut k = 2u32;
    while k < side && !(error.is_finite() && error / (k as f64) < 2.0 * e) {
        k *= 2;
    }
    let k = k.min(side);
    let cuts = |r: [u32; 2]| -> Vec<u32> {
        let n = r[1] - r[0];
        let mut c: Vec<u32> = (0..=k).map(|q| r[0] + (n * q).div_ceil(k)).collect();
        c.dedup();
        c
    };
    let (ci, cj) = (cuts(i), cuts(j));
    for wj in cj.windows(2) {
        for wi in ci.windows(2) {
            cell(ctx, tile, [wi[0], wi[1]], [wj[0], wj[1]], e, out, evals);
        }
    }
}
