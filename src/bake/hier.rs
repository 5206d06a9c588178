//! Hierarchical mode: coarse cells first, subdivided only where the error is too big.
//!
//! A block of sample cells is evaluated once over its whole area. Each of its
//! cells would get the block's form *restricted* to the cell (tighter than the
//! block's own enclosure: the input symbols' part shrinks with the cell), so
//! every cell whose restricted texel passes the threshold takes it, which is
//! exactly what that cell then stores; only the others go on.
//!
//! A cell's restricted width is its part along the inputs (about the cell's own
//! variation, nearly independent of the block) plus twice the radius of the
//! other terms, the linearisation error, which grows quadratically with the
//! block's side. A failing cell whose input part alone misses the threshold
//! cannot pass at any level: it is evaluated on its own at once (every
//! hierarchy must evaluate those). For the others, with `lin` their largest
//! input part and `rest` the block's error part, a block `k` times smaller is
//! predicted to give `lin + rest / k^2`: the block is split `k x k` with the
//! smallest power of two `k` that brings this below the threshold (but never
//! from 4 cells or more straight to single cells: the 2 x 2 blocks pay; only
//! where not even single cells are predicted to pass does the block go to
//! them at once: eroded's 2 x 2 blocks, whose error part is that wide, passed
//! nothing and cost an eighth of its flat bake's evaluations), and
//! only the sub-blocks holding a cell that still needs a value are evaluated.
//! Where a tile's `2 x 2` blocks keep handing nothing ([`FUTILE_PAIRS`] in a
//! row: eroded's wide octaves, whose error part does not shrink with the
//! block), its next ones go to single cells at once. Only the
//! cost depends on the prediction, never a result: every stored texel passed
//! its test or is the cell's own flat evaluation.

use affine_core::Interval;

use super::texel::{Linear, SubRect};
use super::{edge, interval_texel, Ctx, Evals, InputSymbol, Method, Texel, Tile};

/// Bakes one tile hierarchically with threshold `e`: returns its cells (row-major)
/// and the evaluations made.
pub(crate) fn tile(ctx: &Ctx<'_>, tile: &Tile, e: f64) -> (Vec<Texel>, Evals) {
    let w = tile.i[1] - tile.i[0];
    let h = tile.j[1] - tile.j[0];
    let mut out = Tiled {
        tile: *tile,
        texels: vec![Texel::exact([0.0; 3]); (w * h) as usize],
        done: vec![false; (w * h) as usize],
        futile_pairs: 0,
    };
    let mut evals = Evals::default();
    block(ctx, tile.i, tile.j, e, &mut out, &mut evals);
    (out.texels, evals)
}

/// A tile's texels and which of them have their value.
struct Tiled {
    tile: Tile,
    texels: Vec<Texel>,
    done: Vec<bool>,
    /// How many `2 x 2` blocks in a row (in the tile's order) handed none of
    /// their cells a value, or were skipped and none of their cells passes on
    /// its own ([`FUTILE_PAIRS`]).
    futile_pairs: u32,
}

impl Tiled {
    fn index(&self, i: u32, j: u32) -> usize {
        ((j - self.tile.j[0]) * (self.tile.i[1] - self.tile.i[0]) + (i - self.tile.i[0])) as usize
    }
    fn put(&mut self, i: u32, j: u32, t: Texel) {
        let k = self.index(i, j);
        self.texels[k] = t;
        self.done[k] = true;
    }
    fn done(&self, i: u32, j: u32) -> bool {
        self.done[self.index(i, j)]
    }
}

/// A block's evaluation as its cells would store it.
struct Coarse {
    /// The cells' texels, row-major over the block.
    texels: Vec<Texel>,
    /// Per cell (row-major), the largest input part of its width over the channels.
    lin: Vec<f64>,
    /// The largest error part of a cell's width (twice the other terms' radius).
    rest: f64,
    /// Whether `rest` shrinks linearly with the side (intervals) rather than quadratically.
    linear: bool,
}

/// The restricted texels of a block from the three channels' parts.
fn restricted(
    ctx: &Ctx<'_>,
    i: [u32; 2],
    j: [u32; 2],
    parts: [Option<(Linear, Interval)>; 3],
    su: &InputSymbol,
    sv: &InputSymbol,
) -> Coarse {
    let mut out = Coarse {
        texels: Vec::with_capacity(((i[1] - i[0]) * (j[1] - j[0])) as usize),
        lin: Vec::with_capacity(((i[1] - i[0]) * (j[1] - j[0])) as usize),
        rest: 0.0,
        linear: false,
    };
    for p in parts.iter() {
        out.rest = out.rest.max(p.map_or(f64::INFINITY, |(l, _)| 2.0 * l.rest));
    }
    for jj in j[0]..j[1] {
        for ii in i[0]..i[1] {
            let a = [edge(ii, ctx.m), edge(ii + 1, ctx.m)];
            let b = [edge(jj, ctx.m), edge(jj + 1, ctx.m)];
            let sub = SubRect::of(su, sv, a, b);
            let mut t = Texel::exact([0.0; 3]);
            let mut lin = 0.0f64;
            for (c, p) in parts.iter().enumerate() {
                let (est, range, mean) = match p {
                    Some((l, bounds)) => {
                        let r = l.restrict(&sub, *bounds);
                        lin = lin.max(r.1.width() - 2.0 * l.rest);
                        r
                    }
                    None => {
                        lin = f64::INFINITY;
                        (0.0, Interval::entire(), Interval::entire())
                    }
                };
                t.set(c, est, range, mean);
            }
            out.texels.push(t);
            out.lin.push(lin);
        }
    }
    out
}

/// The block on the sparse affine form.
fn coarse_affine(ctx: &Ctx<'_>, i: [u32; 2], j: [u32; 2]) -> Coarse {
    let (ci, su, sv) = ctx.affine(i, j);
    let parts = [0, 1, 2].map(|c| {
        (!ci[c].is_entire()).then(|| (Linear::of_affine(&ci[c], &su, &sv), ci[c].bounds()))
    });
    restricted(ctx, i, j, parts, &su, &sv)
}

/// Evaluates the block `[i0, i1) x [j0, j1)` on the method's coarse carrier
/// (the cascade's first stage, `raa`, for a cascade; `affine` for a cascade
/// that skips it).
fn coarse(ctx: &Ctx<'_>, i: [u32; 2], j: [u32; 2]) -> Coarse {
    match ctx.method {
        Method::Cascade if ctx.cascade_sparse_only => coarse_affine(ctx, i, j),
        Method::Affine => coarse_affine(ctx, i, j),
        Method::Raa | Method::Cascade => {
            let (ci, su, sv) = ctx.raa(i, j);
            let parts = [0, 1, 2]
                .map(|c| (!ci[c].is_entire()).then(|| (Linear::of_raa(&ci[c]), ci[c].bounds())));
            restricted(ctx, i, j, parts, &su, &sv)
        }
        Method::Interval => {
            let t = interval_texel(ctx.interval(i, j));
            let n = ((i[1] - i[0]) * (j[1] - j[0])) as usize;
            // No restriction: the whole width shrinks about linearly with the side.
            Coarse {
                texels: vec![t; n],
                lin: vec![0.0; n],
                rest: t.max_error(),
                linear: true,
            }
        }
        // Validated away: hierarchical mode needs a guaranteed method.
        Method::Point | Method::MonteCarlo(_) => Coarse {
            texels: Vec::new(),
            lin: Vec::new(),
            rest: f64::INFINITY,
            linear: false,
        },
    }
}

/// The cell `(i, j)` evaluated on its own, as in flat mode.
fn leaf(ctx: &Ctx<'_>, i: u32, j: u32, out: &mut Tiled, evals: &mut Evals) {
    let (t, e) = ctx.cell_counted(i, j);
    evals.add(e);
    out.put(i, j, t);
}

/// After this many `2 x 2` blocks in a row that handed no cell a value, a
/// tile's next `2 x 2` blocks go to single cells at once, until one of those
/// cells passes on its own (its block might then have paid too, so the next
/// one is tried). Measured at 512^2, threshold 0.01, evaluations before ->
/// after (BENCHMARKS.md, "The hierarchy stops trying futile `2 x 2` blocks"):
/// eroded 564731 -> 513134, blue marble 302451 -> 291969, screen 188942 ->
/// 189100 (its strip edges, where the blocks fail, lie beside cells that
/// pass); 8 in a row saved less on eroded and blue marble.
const FUTILE_PAIRS: u32 = 4;

/// The cells of `[i0, i1) x [j0, j1)` that have no value yet, each on its own;
/// whether one of them passes the threshold `e` alone.
fn leaves(
    ctx: &Ctx<'_>,
    i: [u32; 2],
    j: [u32; 2],
    e: f64,
    out: &mut Tiled,
    evals: &mut Evals,
) -> bool {
    let mut passes = false;
    for jj in j[0]..j[1] {
        for ii in i[0]..i[1] {
            if !out.done(ii, jj) {
                leaf(ctx, ii, jj, out, evals);
                passes |= out.texels[out.index(ii, jj)].max_error() < e;
            }
        }
    }
    passes
}

/// The cells of the block `[i0, i1) x [j0, j1)` that have no value yet (see
/// the module docs).
fn block(ctx: &Ctx<'_>, i: [u32; 2], j: [u32; 2], e: f64, out: &mut Tiled, evals: &mut Evals) {
    if i[1] - i[0] == 1 && j[1] - j[0] == 1 {
        leaf(ctx, i[0], j[0], out, evals);
        return;
    }
    let sparse_only = ctx.method == Method::Cascade && ctx.cascade_sparse_only;
    evals.add(Evals {
        total: 1,
        fallback: sparse_only as u64,
        ..Evals::default()
    });
    let coarse = coarse(ctx, i, j);
    let bw = i[1] - i[0];
    // Cells that pass take the restricted texel; the others wait, grouped by
    // whether a smaller block can help them.
    let mut lin_refine = 0.0f64;
    let mut refine = false;
    let mut handed = false;
    for (k, t) in coarse.texels.iter().enumerate() {
        let (ii, jj) = (i[0] + k as u32 % bw, j[0] + k as u32 / bw);
        if out.done(ii, jj) {
            continue;
        }
        let lin = coarse.lin[k];
        if t.max_error() < e {
            out.put(ii, jj, *t);
            handed = true;
        } else if lin >= e || lin.is_nan() {
            leaf(ctx, ii, jj, out, evals);
        } else {
            refine = true;
            lin_refine = lin_refine.max(lin);
        }
    }
    if bw.max(j[1] - j[0]) == 2 {
        out.futile_pairs = if handed { 0 } else { out.futile_pairs + 1 };
    }
    if coarse.texels.is_empty() {
        // (Validated away: no coarse carrier. Every cell on its own.)
        leaves(ctx, i, j, e, out, evals);
        return;
    }
    if !refine {
        return;
    }
    let side = (i[1] - i[0]).max(j[1] - j[0]);
    // Measured (wood, screen, matte at 512^2): going from a block of 4 or more
    // straight to single cells skips the 2 x 2 blocks that still pass.
    // Where no level is predicted to pass (the error part too big even for
    // single cells), the sub-blocks cannot pay: single cells at once.
    let k = split_factor(lin_refine, coarse.rest, coarse.linear, e, side)
        .map_or(side, |k| k.min((side / 2).max(2)));
    let cuts = |r: [u32; 2]| -> Vec<u32> {
        let n = r[1] - r[0];
        let mut c: Vec<u32> = (0..=k).map(|q| r[0] + (n * q).div_ceil(k)).collect();
        c.dedup();
        c
    };
    let (ci, cj) = (cuts(i), cuts(j));
    for wj in cj.windows(2) {
        for wi in ci.windows(2) {
            let pending = (wj[0]..wj[1]).any(|jj| (wi[0]..wi[1]).any(|ii| !out.done(ii, jj)));
            if !pending {
                continue;
            }
            let pair = (wi[1] - wi[0]).max(wj[1] - wj[0]) == 2;
            if pair && out.futile_pairs >= FUTILE_PAIRS {
                let passes = leaves(ctx, [wi[0], wi[1]], [wj[0], wj[1]], e, out, evals);
                out.futile_pairs = if passes { 0 } else { out.futile_pairs + 1 };
            } else {
                block(ctx, [wi[0], wi[1]], [wj[0], wj[1]], e, out, evals);
            }
        }
    }
}

/// The split of a rejected block of `side` cells: the smallest power of two
/// `k >= 2` with `lin + rest / k^2 < e` (`rest / k` when the error part grows
/// `linear`ly), or `None` when not even single cells (`k = side`) are
/// predicted to pass (see the module docs).
fn split_factor(lin: f64, rest: f64, linear: bool, e: f64, side: u32) -> Option<u32> {
    if !(lin.is_finite() && rest.is_finite()) || lin >= e {
        return None;
    }
    let shrink = |k: u32| {
        if linear {
            k as f64
        } else {
            k as f64 * k as f64
        }
    };
    let mut k = 2u32;
    while k < side && lin + rest / shrink(k) >= e {
        k *= 2;
    }
    let k = k.min(side);
    (lin + rest / shrink(k) < e).then_some(k)
}

#[cfg(test)]
mod tests {
    use super::split_factor;

    #[test]
    fn the_split_follows_the_quadratic_error() {
        // 1/4 of the threshold left for an error part of 4e: k^2 > 16, k = 8.
        assert_eq!(split_factor(0.0075, 0.04, false, 0.01, 16), Some(8));
        assert_eq!(split_factor(0.0, 0.015, false, 0.01, 16), Some(2));
        // Linear growth (intervals): 0.04 / k < 0.01 needs k = 8.
        assert_eq!(split_factor(0.0, 0.04, true, 0.01, 16), Some(8));
        // The input part alone misses: no level passes.
        assert_eq!(split_factor(0.02, 0.0, false, 0.01, 16), None);
        assert_eq!(split_factor(f64::INFINITY, 0.0, false, 0.01, 16), None);
        // Single cells of a 4-block are predicted to pass 1.0 / 16 >= 0.01: no.
        assert_eq!(split_factor(0.0, 1.0, false, 0.01, 4), None);
        assert_eq!(split_factor(0.0, 0.1, false, 0.01, 4), Some(4));
    }
}
