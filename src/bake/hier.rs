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
/// restricted to it), and split into up to four otherwise.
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
    let accepted = match ctx.method {
        Method::Affine => {
            let (ci, su, sv) = ctx.affine(i, j);
            let ok = ci.iter().all(|c| c.bounds().width() < e);
            if ok {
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
            ok
        }
        Method::Interval => {
            let ci = ctx.interval(i, j);
            let ok = ci.iter().all(|c| c.width() < e);
            if ok {
                let t = interval_texel(ci);
                for jj in j[0]..j[1] {
                    for ii in i[0]..i[1] {
                        put(ii, jj, t);
                    }
                }
            }
            ok
        }
        // Validated away: hierarchical mode needs a guaranteed method.
        Method::Point | Method::MonteCarlo(_) => false,
    };
    if accepted {
        return;
    }
    let im = (i[0] + i[1]).div_ceil(2);
    let jm = (j[0] + j[1]).div_ceil(2);
    for (ia, ib) in [(i[0], im), (im, i[1])] {
        for (ja, jb) in [(j[0], jm), (jm, j[1])] {
            if ia < ib && ja < jb {
                cell(ctx, tile, [ia, ib], [ja, jb], e, out, evals);
            }
        }
    }
}
