//! Noise over an [`Interval`] box (the paper's section 3.2, tightened).
//!
//! Per axis the input's bounds decide which lattice cells it touches
//! ([`cell`](super::cell)). For each touched cell (all of them, up to
//! [`MAX_CELLS`](super::cell::MAX_CELLS); the paper stops at two per axis) the
//! part of the box in the cell gets the intersection of two rigorous
//! enclosures of the raw noise, computed in outward-rounded arithmetic
//! ([`rig::R`](super::rig::R)):
//!
//! 1. the *natural extension* of the formula: the fade over a sub-range of
//!    `[0, 1]` is exact at its endpoints (monotone), and each lerp uses the
//!    exact range of `(1-u) a + u b` over independent `u, a, b`; good for wide
//!    boxes;
//! 2. the *mean-value form* `n(c) + sum_k J_k (t_k - c_k)` with `c` the box
//!    centre, `n(c)` a rigorous point value and `J` the natural extension of
//!    the analytic gradient over the box; its overestimate is quadratic in the
//!    box width, so it wins on texel-sized boxes (only the one that can win
//!    is computed for very narrow or wide parts, see `enclose_cell`).
//!
//! The cells' enclosures are hulled. Past `MAX_CELLS` cells, or for an
//! unbounded box, the result is the proved full range `[-1, 1]` of `snoise`.
//! Every enclosure is finally clamped to `[-1, 1]`, which the proved bound
//! allows. The result carries the worst decoration of the inputs.
//!
//! [`Interval`]: affine_core::Interval

use affine_core::{Decoration, Interval};

use super::bound::{INV_BOUND, RAW_BOUND, RAW_GRAD_BOUND};
use super::cell::{box_cells, for_each_cell, for_each_cell_until, local};
use super::cellnoise::{cell_value, CELL_MAX};
use super::perlin::{raw_grad_in_cell, raw_hess_in_cell, raw_in_cell, Lattice};
use super::rig::R;
use super::{Noise, NoiseGradient};

/// The raw-noise enclosure of one cell part `t` (local coordinates in `[0, 1]`).
///
/// Which of the two forms is computed depends on the widest side `w` of the
/// part (measured on 3-D boxes: the mean-value form is never worse below
/// `w = 0.01` and the natural extension never worse above `w = 0.3`; between,
/// both are computed and intersected):
///
/// | w | natural | mean value | intersection |
/// |---|---|---|---|
/// | 0.001 | 3.7e-3 | 1.8e-3 | 1.8e-3 |
/// | 0.05 | 0.192 | 0.130 | 0.130 |
/// | 0.1 | 0.392 | 0.354 | 0.339 |
/// | 0.2 | 0.839 | 1.19 | 0.838 |
/// | 0.5 | 2.28 | 6.93 | 2.28 |
#[inline]
pub(crate) fn enclose_cell<const D: usize>(w: &[[usize; 2]; D], t: &[R; D]) -> R {
    let wmax = t.iter().map(|x| x.hi - x.lo).fold(0.0, f64::max);
    if wmax == 0.0 || wmax > 0.25 {
        return raw_in_cell::<R, D>(w, t);
    }
    let mut c = [R::point(0.0); D];
    for k in 0..D {
        c[k] = R::point(t[k].mid());
    }
    let nc = raw_in_cell::<R, D>(w, &c);
    // The natural gradient: its Hessian-based tightening (`enclose_grad_cell`)
    // narrows this value enclosure by only ~2 % at ten times the cost. Its
    // value is the natural extension itself (the same corner terms and lerps).
    let (natural, j) = raw_grad_in_cell::<R, D>(w, t);
    let mut mv = nc;
    for k in 0..D {
        mv = mv + j[k] * (t[k] - c[k]);
    }
    if wmax < 0.02 {
        return mv;
    }
    natural.meet(mv)
}

/// The raw-noise gradient enclosure of one cell part: the natural extension
/// of the analytic gradient, intersected (for parts narrower than a quarter
/// cell) with its mean-value form `grad n(c) + H (t - c)`, `H` the natural
/// extension of the Hessian ([`raw_hess_in_cell`]) over the part.
#[inline]
pub fn enclose_grad_cell<const D: usize>(w: &[[usize; 2]; D], t: &[R; D]) -> [R; D] {
    let wmax = t.iter().map(|x| x.hi - x.lo).fold(0.0, f64::max);
    let (_, natural) = raw_grad_in_cell::<R, D>(w, t);
    if wmax == 0.0 || wmax > 0.25 {
        return natural;
    }
    let mut c = [R::point(0.0); D];
    for k in 0..D {
        c[k] = R::point(t[k].mid());
    }
    let (_, gc) = raw_grad_in_cell::<R, D>(w, &c);
    let (_, _, h) = raw_hess_in_cell::<R, D>(w, t);
    let mut out = natural;
    for j in 0..D {
        let mut mv = gc[j];
        for l in 0..D {
            mv = mv + h[j][l] * (t[l] - c[l]);
        }
        out[j] = natural[j].meet(mv);
    }
    out
}

/// Rigorous enclosures of the raw noise over the box `[lo, hi]` (per axis):
/// the hull over the touched cells, or `None` when there are too many. Once
/// the hull covers the proved range `[-RAW_BOUND, RAW_BOUND]` the remaining
/// cells cannot narrow anything and that range is returned (on wide boxes the
/// natural extension of one whole cell alone usually covers it).
pub fn raw_box<const D: usize>(lo: &[f64; D], hi: &[f64; D], lattice: &Lattice<D>) -> Option<R> {
    let cells = box_cells(lo, hi)?;
    let bound = RAW_BOUND[D - 1];
    let mut acc: Option<R> = None;
    for_each_cell_until(&cells, |i| {
        let w = lattice.cell(i);
        let mut t = [R::point(0.0); D];
        for k in 0..D {
            t[k] = local(lo[k], hi[k], i[k]);
        }
        let e = enclose_cell(&w, &t);
        let a = acc.map_or(e, |a| a.hull(e));
        acc = Some(a);
        a.lo <= -bound && a.hi >= bound
    });
    acc.map(|a| a.meet(R::new(-bound, bound)))
}

/// Rigorous enclosures of the raw-noise gradient over the box, hulled over the
/// touched cells; the proved global bound past `MAX_CELLS` cells. `tight`
/// intersects each cell's natural extension with its Hessian mean-value form
/// ([`enclose_grad_cell`]; about 2x narrower on texel-sized boxes, several
/// times the cost); the affine mean-value noise, whose use is near cell
/// borders where the Hessian is small, takes the natural one.
pub fn raw_grad_box<const D: usize>(
    lo: &[f64; D],
    hi: &[f64; D],
    lattice: &Lattice<D>,
    tight: bool,
) -> [R; D] {
    let g = RAW_GRAD_BOUND[D - 1];
    let Some(cells) = box_cells(lo, hi) else {
        return [R::new(-g, g); D];
    };
    let mut acc: Option<[R; D]> = None;
    // As in `raw_box`: once every component's hull covers the global bound
    // the remaining cells change nothing.
    for_each_cell_until(&cells, |i| {
        let w = lattice.cell(i);
        let mut t = [R::point(0.0); D];
        for k in 0..D {
            t[k] = local(lo[k], hi[k], i[k]);
        }
        let j = if tight {
            enclose_grad_cell(&w, &t)
        } else {
            raw_grad_in_cell::<R, D>(&w, &t).1
        };
        let a = match acc {
            None => j,
            Some(mut a) => {
                for k in 0..D {
                    a[k] = a[k].hull(j[k]);
                }
                a
            }
        };
        acc = Some(a);
        a.iter().all(|x| x.lo <= -g && x.hi >= g)
    });
    let mut out = acc.unwrap_or([R::new(-g, g); D]);
    // Intersect with the global bound (both are sound).
    for o in out.iter_mut() {
        *o = o.meet(R::new(-g, g));
    }
    out
}

/// The enclosure of `snoise` over the box, as an `R` inside `[-1, 1]`.
pub fn snoise_box<const D: usize>(lo: &[f64; D], hi: &[f64; D], lattice: &Lattice<D>) -> R {
    match raw_box(lo, hi, lattice) {
        Some(r) => r.scale(INV_BOUND[D - 1]).clamp(-1.0, 1.0),
        None => R::new(-1.0, 1.0),
    }
}

/// The range of `cellnoise` over the box: the hull of the touched cells'
/// values (exact), `[0, CELL_MAX]` past `MAX_CELLS` cells.
pub fn cellnoise_box<const D: usize>(lo: &[f64; D], hi: &[f64; D]) -> R {
    // Cell noise jumps at integers, so a range ending exactly on an integer
    // does touch the next cell: count the cells of the half-open convention.
    // Widening the top by a hair makes `box_cells` keep the cell of `hi`.
    let hi2 = hi.map(f64::next_up);
    let Some(cells) = box_cells(lo, &hi2) else {
        return R::new(0.0, CELL_MAX);
    };
    let mut acc: Option<R> = None;
    for_each_cell(&cells, |i| {
        let v = R::point(cell_value(i));
        acc = Some(acc.map_or(v, |a| a.hull(v)));
    });
    acc.unwrap_or(R::new(0.0, CELL_MAX))
}

fn split<const D: usize>(p: &[Interval; D]) -> ([f64; D], [f64; D], Decoration) {
    let mut lo = [0.0; D];
    let mut hi = [0.0; D];
    let mut dec = Decoration::Defined;
    for k in 0..D {
        lo[k] = p[k].lo();
        hi[k] = p[k].hi();
        dec = dec.combine(p[k].decoration());
    }
    (lo, hi, dec)
}

fn to_interval(r: R, dec: Decoration) -> Interval {
    Interval::new(r.lo, r.hi).with_decoration(dec)
}

impl Noise for Interval {
    fn snoise_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> Self {
        let (lo, hi, dec) = split(p);
        to_interval(snoise_box(&lo, &hi, lattice), dec)
    }

    fn cellnoise_on<const D: usize>(p: &[Self; D]) -> Self {
        let (lo, hi, dec) = split(p);
        to_interval(cellnoise_box(&lo, &hi), dec)
    }
}

impl NoiseGradient for Interval {
    fn snoise_grad_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> (Self, [Self; D]) {
        let (lo, hi, dec) = split(p);
        let v = to_interval(snoise_box(&lo, &hi, lattice), dec);
        let g = raw_grad_box(&lo, &hi, lattice, true);
        let mut out = [Interval::point(0.0); D];
        for k in 0..D {
            out[k] = to_interval(g[k].scale(INV_BOUND[D - 1]), dec);
        }
        (v, out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use test_rng::{Random, XorShift64};

    /// Every cell's enclosure hulled, with no early exit, inside the bound.
    fn full_hull<const D: usize>(lo: &[f64; D], hi: &[f64; D], lattice: &Lattice<D>) -> R {
        let cells = box_cells(lo, hi).expect("few cells");
        let mut acc: Option<R> = None;
        for_each_cell(&cells, |i| {
            let t: [R; D] = core::array::from_fn(|k| local(lo[k], hi[k], i[k]));
            let e = enclose_cell(&lattice.cell(i), &t);
            acc = Some(acc.map_or(e, |a| a.hull(e)));
        });
        let b = RAW_BOUND[D - 1];
        acc.expect("one cell at least").meet(R::new(-b, b))
    }

    /// The early exit returns what the hull of every cell would, from narrow
    /// boxes (one cell) to boxes of up to four cells per axis.
    #[test]
    fn stopping_at_the_bound_changes_no_box() {
        let mut rng = XorShift64::new(0x5eed_0b0c);
        let lattice = Lattice::<3>::shifted([3, 1, 4]);
        let mut stopped = 0;
        for n in 0..600 {
            let side = [0.01, 0.3, 1.2, 2.7][n % 4];
            let lo: [f64; 3] = core::array::from_fn(|_| rng.range(-20.0, 20.0));
            let hi: [f64; 3] = core::array::from_fn(|k| lo[k] + side * rng.range(0.5, 1.0));
            let got = raw_box(&lo, &hi, &lattice).expect("few cells");
            let want = full_hull(&lo, &hi, &lattice);
            assert_eq!((got.lo, got.hi), (want.lo, want.hi), "box {lo:?} {hi:?}");
            let b = RAW_BOUND[2];
            stopped += usize::from(got.lo == -b && got.hi == b);
        }
        // The wide boxes do reach the bound (the exit is exercised).
        assert!(stopped > 100, "{stopped}");
    }
}
