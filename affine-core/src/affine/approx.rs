//! Linear approximations of univariate functions with rigorous error bounds:
//! Chebyshev (minimax), min-range, piecewise-convex remainders, and the range
//! fallback.
//!
//! # The scheme
//! A non-affine `f(x)` over the range `[a, b]` of `x` becomes
//! `alpha x + zeta + delta e_new` (the paper's section 2.1). Every choice of
//! the float `alpha` is sound as long as `zeta +- delta` encloses
//! `g(t) = f(t) - alpha t` over `[a, b]`; the choices differ only in
//! tightness. So the slope is chosen by a heuristic (in round-to-nearest) and
//! then `g`'s range is bounded rigorously:
//!
//! - `[a, b]` is split into *pieces* on which `f` is convex or concave (cut at
//!   inflection points; where an inflection point is not a float, a one-ulp
//!   *sliver* around it is bounded by the mean value theorem with a bound on
//!   `|f'|`).
//! - On a convex piece `[l, h]`, `g` is convex: its maximum is at `l` or `h`
//!   (evaluated with correctly rounded values stepped outward), and its minimum is at least the
//!   tangent bound `g(c) + min over t in [l, h] of g'(c) (t - c)` at any point
//!   `c` (a convex function lies above its tangents). Taking `c` at the point
//!   where `f'(c) = alpha` (`g'(c) ~ 0`, found in closed form per function)
//!   makes this the true minimum up to rounding; an imprecise `c` costs only
//!   tightness. Concave pieces are the mirror image.
//!
//! Slopes tried:
//! - **Chebyshev**: `alpha` = the secant slope `(f(b) - f(a)) / (b - a)`. For a
//!   convex or concave `f` this is the minimax line (the alternation theorem:
//!   the error peaks at `a`, `b` and the tangent point `x*`), so `zeta` is the
//!   average of `g(a) = g(b)` and `g(x*)` and `delta` half their difference.
//!   Paper's example: `1/x` on `[0.5, 2]`: `alpha = -1/(ab) = -1`,
//!   `x* = sqrt(ab) = 1`, `g(a) = 2.5`, `g(x*) = 2`, so `zeta = 2.25`,
//!   `delta = 0.25`. For functions that change convexity the secant slope
//!   with the piecewise bound of `g` is a sound near-minimax choice.
//! - **Min-range** (monotone `f` on one piece): `alpha` = the endpoint slope of
//!   smaller magnitude, which makes `g` monotone like `f`, so the result's range
//!   is `f`'s own range. Chebyshev is unsafe where the slope is extreme (near a
//!   pole of `1/x`, at the infinite slope of `sqrt` at 0): its range can be
//!   nearly twice `f`'s and reach through 0.
//! - **Range**: `alpha = 0`, `zeta +- delta` = an interval enclosure of `f`:
//!   no correlation, but never wider than `f`'s range.
//!
//! Choice: the Chebyshev line unless the width of its range
//! (`|alpha| (b - a) + 2 delta`) exceeds [`WIDTH_SLACK`] times the width of
//! `f`'s range; then min-range where it applies, else the range.

use smallvec::SmallVec;

use super::eft::{add_hi, add_lo, mul_lh, sub_hi, sub_lo};
use super::form::affine_approx;
use super::form::Form;
use crate::interval::Decoration;
use crate::round::{mul_down, mul_up};

/// How much wider than the function's range an approximation's range may be
/// before the correlation it keeps is judged not worth it. With 1.5, `1/x` on
/// `[0.5, 2]` (ratio 4/3) keeps the paper's Chebyshev line while `1/x` on
/// `[0.25, 4]` (ratio 1.6) switches to min-range.
pub(crate) const WIDTH_SLACK: f64 = 1.5;

/// The curvature of `f` on a piece.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Shape {
    /// `f'' >= 0`.
    Convex,
    /// `f'' <= 0`.
    Concave,
    /// A tiny interval around an inexact inflection point: bounded through
    /// [`Curve::slope_bound`].
    Sliver,
}

/// A piece `[lo, hi]` of the range with its shape and the enclosures of `f`
/// at both ends.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Piece {
    pub(crate) lo: f64,
    pub(crate) hi: f64,
    pub(crate) shape: Shape,
    /// The enclosure of `f(lo)`.
    pub(crate) f_lo: (f64, f64),
    /// The enclosure of `f(hi)`.
    pub(crate) f_hi: (f64, f64),
}

/// The pieces of a range (few: at most a handful of inflections).
pub(crate) type Pieces = SmallVec<[Piece; 8]>;

/// A univariate function with rigorous point enclosures.
pub(crate) trait Curve {
    /// An enclosure `(lo, hi)` of `f(x)` (x finite, inside the domain).
    fn eval(&self, x: f64) -> (f64, f64);
    /// An enclosure of `f'(x)` (may be infinite at a domain edge).
    fn deriv(&self, x: f64) -> (f64, f64);
    /// A point of `piece` where `f' = alpha`, approximately; NaN if none is
    /// known. Any value is sound: it only steers the tangent bound.
    fn tangent(&self, alpha: f64, piece: &Piece) -> f64;
    /// An upper bound of `|f'|` over `[lo, hi]` (used on slivers only).
    fn slope_bound(&self, _lo: f64, _hi: f64) -> f64 {
        f64::INFINITY
    }
}

/// The enclosure of the exact value of a correctly rounded result of
/// [`crate::correct`]: one float outward on each side
/// ([`crate::round::CR_ULPS`]); a NaN gives the whole line, which makes any
/// use of it fail safe.
#[inline]
pub(crate) fn widen(v: f64) -> (f64, f64) {
    if v.is_nan() {
        (f64::NEG_INFINITY, f64::INFINITY)
    } else {
        (crate::round::cr_down(v), crate::round::cr_up(v))
    }
}

impl Piece {
    /// The piece `[lo, hi]` of `curve` with the given shape.
    pub(crate) fn new(curve: &impl Curve, lo: f64, hi: f64, shape: Shape) -> Piece {
        let f_lo = curve.eval(lo);
        let f_hi = if hi == lo { f_lo } else { curve.eval(hi) };
        Piece {
            lo,
            hi,
            shape,
            f_lo,
            f_hi,
        }
    }
}

/// Splits `[a, b]` at the given inflection brackets (`[p_lo, p_hi]`, each
/// containing one inflection point, in increasing order) into pieces that
/// alternate in shape, starting with `first`. Brackets of width zero (an
/// exact inflection) make no sliver.
pub(crate) fn split(
    curve: &impl Curve,
    a: f64,
    b: f64,
    first: Shape,
    cuts: &[(f64, f64)],
) -> Pieces {
    let mut out = Pieces::new();
    let mut shape = first;
    let mut start = a;
    for &(pl, ph) in cuts {
        let pl = pl.clamp(a, b);
        let ph = ph.clamp(a, b);
        if pl > start {
            out.push(Piece::new(curve, start, pl, shape));
        }
        let sl = pl.max(start);
        if ph > sl {
            out.push(Piece::new(curve, sl, ph, Shape::Sliver));
        }
        start = ph.max(start);
        shape = match shape {
            Shape::Convex => Shape::Concave,
            _ => Shape::Convex,
        };
    }
    if b > start || out.is_empty() {
        out.push(Piece::new(curve, start, b, shape));
    }
    out
}

/// Lower bound of `g(t) = f(t) - alpha t` given an enclosure `f` of `f(t)`.
#[inline]
fn g_lo(f: (f64, f64), alpha: f64, t: f64) -> f64 {
    sub_lo(f.0, mul_lh(alpha, t).1)
}

/// Upper bound of `g(t)`.
#[inline]
fn g_hi(f: (f64, f64), alpha: f64, t: f64) -> f64 {
    sub_hi(f.1, mul_lh(alpha, t).0)
}

/// Bounds of `d * s` over `d` in `[dl, dh]`, `s` in `[sl, sh]` (corner
/// products rounded outward; a zero factor contributes zero even against an
/// infinite one).
fn prod_range(dl: f64, dh: f64, sl: f64, sh: f64) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for d in [dl, dh] {
        for s in [sl, sh] {
            let (pl, ph) = if d == 0.0 || s == 0.0 {
                (0.0, 0.0)
            } else {
                (mul_down(d, s), mul_up(d, s))
            };
            lo = lo.min(pl);
            hi = hi.max(ph);
        }
    }
    (lo, hi)
}

/// The tangent bound at `c`: `g(c) + g'(c) (t - c)` over `t` in the piece, as
/// `(lower, upper)` bounds of that line's extremes.
fn tangent_bounds(curve: &impl Curve, piece: &Piece, alpha: f64, c: f64) -> (f64, f64) {
    let f = if c == piece.lo {
        piece.f_lo
    } else if c == piece.hi {
        piece.f_hi
    } else {
        curve.eval(c)
    };
    let d = curve.deriv(c);
    let (dl, dh) = (sub_lo(d.0, alpha), sub_hi(d.1, alpha));
    let (sl, sh) = (sub_lo(piece.lo, c), sub_hi(piece.hi, c));
    let (pl, ph) = prod_range(dl, dh, sl, sh);
    (add_lo(g_lo(f, alpha, c), pl), add_hi(g_hi(f, alpha, c), ph))
}

/// The tangent points to try on a piece: the curve's own, or both ends.
fn tangent_points(curve: &impl Curve, piece: &Piece, alpha: f64) -> SmallVec<[f64; 2]> {
    let c = curve.tangent(alpha, piece);
    if c.is_finite() && piece.lo <= c && c <= piece.hi {
        SmallVec::from_slice(&[c])
    } else if c.is_finite() && c < piece.lo {
        SmallVec::from_slice(&[piece.lo])
    } else if c.is_finite() && c > piece.hi {
        SmallVec::from_slice(&[piece.hi])
    } else {
        SmallVec::from_slice(&[piece.lo, piece.hi])
    }
}

/// Rigorous `(min, max)` of `g = f - alpha t` over one piece.
fn g_range(curve: &impl Curve, piece: &Piece, alpha: f64) -> (f64, f64) {
    let ends_lo = g_lo(piece.f_lo, alpha, piece.lo).min(g_lo(piece.f_hi, alpha, piece.hi));
    let ends_hi = g_hi(piece.f_lo, alpha, piece.lo).max(g_hi(piece.f_hi, alpha, piece.hi));
    match piece.shape {
        Shape::Convex => {
            // Convex g: the max at an end, the min above every tangent.
            let lo = tangent_points(curve, piece, alpha)
                .iter()
                .map(|&c| tangent_bounds(curve, piece, alpha, c).0)
                .fold(f64::NEG_INFINITY, f64::max);
            (lo.min(ends_lo), ends_hi)
        }
        Shape::Concave => {
            // Concave g: the min at an end, the max below every tangent.
            let hi = tangent_points(curve, piece, alpha)
                .iter()
                .map(|&c| tangent_bounds(curve, piece, alpha, c).1)
                .fold(f64::INFINITY, f64::min);
            (ends_lo, hi.max(ends_hi))
        }
        Shape::Sliver => {
            // |g(t) - g(lo)| <= (sup |f'| + |alpha|) (hi - lo).
            let m = add_hi(curve.slope_bound(piece.lo, piece.hi), alpha.abs());
            let spread = mul_up(m, sub_hi(piece.hi, piece.lo));
            let spread = if spread.is_nan() {
                f64::INFINITY
            } else {
                spread
            };
            (sub_lo(ends_lo, spread), add_hi(ends_hi, spread))
        }
    }
}

/// A linear approximation `alpha t + zeta +- delta`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Approx {
    pub(crate) alpha: f64,
    pub(crate) zeta: f64,
    pub(crate) delta: f64,
}

impl Approx {
    /// The width of the range of the approximation over `[a, b]`.
    pub(crate) fn width(&self, a: f64, b: f64) -> f64 {
        let slope = if self.alpha == 0.0 {
            0.0
        } else {
            mul_up(self.alpha.abs(), sub_hi(b, a))
        };
        add_hi(slope, mul_up(self.delta, 2.0))
    }
}

/// The approximation with slope `alpha` over the pieces (None if unbounded).
pub(crate) fn with_slope(curve: &impl Curve, pieces: &[Piece], alpha: f64) -> Option<Approx> {
    if !alpha.is_finite() {
        return None;
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for p in pieces {
        let (l, h) = g_range(curve, p, alpha);
        lo = lo.min(l);
        hi = hi.max(h);
    }
    approx_from_g(alpha, lo, hi)
}

/// `zeta = mid`, `delta = half-width` of `g`'s range `[lo, hi]`, rigorously.
pub(crate) fn approx_from_g(alpha: f64, lo: f64, hi: f64) -> Option<Approx> {
    if !(lo.is_finite() && hi.is_finite()) || lo > hi {
        return None;
    }
    let zeta = 0.5 * lo + 0.5 * hi;
    let delta = sub_hi(hi, zeta).max(sub_hi(zeta, lo));
    delta.is_finite().then_some(Approx { alpha, zeta, delta })
}

/// The secant slope over the pieces' full span (Chebyshev's slope).
fn secant(pieces: &[Piece]) -> f64 {
    let (first, last) = (&pieces[0], &pieces[pieces.len() - 1]);
    let fa = 0.5 * first.f_lo.0 + 0.5 * first.f_lo.1;
    let fb = 0.5 * last.f_hi.0 + 0.5 * last.f_hi.1;
    (fb - fa) / (last.hi - first.lo)
}

/// The Chebyshev approximation (secant slope).
pub(crate) fn chebyshev(curve: &impl Curve, pieces: &[Piece]) -> Option<Approx> {
    with_slope(curve, pieces, secant(pieces))
}

/// The min-range approximation for a monotone `f` on a single piece: the
/// endpoint slope of smaller magnitude.
pub(crate) fn min_range(curve: &impl Curve, piece: &Piece) -> Option<Approx> {
    let (dl, dh) = (curve.deriv(piece.lo), curve.deriv(piece.hi));
    let (ml, mh) = (0.5 * dl.0 + 0.5 * dl.1, 0.5 * dh.0 + 0.5 * dh.1);
    let alpha = if !ml.is_finite() {
        mh
    } else if !mh.is_finite() || ml.abs() <= mh.abs() {
        ml
    } else {
        mh
    };
    with_slope(curve, core::slice::from_ref(piece), alpha)
}

/// Approximates `f(x)` for `x` with bounds `[a, b]` split into `pieces`:
/// Chebyshev, min-range or the range (see the module docs). `range` is a
/// rigorous enclosure of `f` over `[a, b]` (`None`: monotone, taken from the
/// ends). The result has decoration `dec`.
pub(crate) fn approximate<F: Form>(
    x: &F,
    curve: &impl Curve,
    pieces: &[Piece],
    range: Option<(f64, f64)>,
    dec: Decoration,
) -> F {
    let (a, b) = (pieces[0].lo, pieces[pieces.len() - 1].hi);
    let (rlo, rhi) = range.unwrap_or_else(|| {
        let (p, q) = (pieces[0].f_lo, pieces[pieces.len() - 1].f_hi);
        (p.0.min(q.0), p.1.max(q.1))
    });
    if !(rlo.is_finite() && rhi.is_finite()) {
        return F::entire_with(dec);
    }
    if x.is_point() || a == b {
        return F::from_bounds(rlo, rhi, dec);
    }
    let range_w = sub_hi(rhi, rlo);
    let fits = |ap: &Approx| ap.width(a, b) <= WIDTH_SLACK * range_w;
    // Mixed mode: the line's result also lies in the image `[rlo, rhi]`.
    if let Some(ap) = chebyshev(curve, pieces).filter(fits) {
        return affine_approx(x, ap.alpha, ap.zeta, ap.delta, dec).clip_to(rlo, rhi);
    }
    if range.is_none() && pieces.len() == 1 {
        if let Some(ap) = min_range(curve, &pieces[0]).filter(fits) {
            return affine_approx(x, ap.alpha, ap.zeta, ap.delta, dec).clip_to(rlo, rhi);
        }
    }
    F::from_bounds(rlo, rhi, dec)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `1/x` on positive reals, for the paper's example.
    struct Inv;
    impl Curve for Inv {
        fn eval(&self, x: f64) -> (f64, f64) {
            super::super::eft::div_lh(1.0, x)
        }
        fn deriv(&self, x: f64) -> (f64, f64) {
            let (l, h) = mul_lh(x, x);
            (
                -super::super::eft::div_lh(1.0, l).1,
                -super::super::eft::div_lh(1.0, h).0,
            )
        }
        fn tangent(&self, alpha: f64, _: &Piece) -> f64 {
            (-1.0 / alpha).sqrt()
        }
    }

    #[test]
    fn paper_example_one_over_x() {
        // 1/x on [0.5, 2]: alpha = -1, x* = 1, zeta = 2.25, delta = 0.25.
        let p = Piece::new(&Inv, 0.5, 2.0, Shape::Convex);
        assert_eq!(secant(&[p]), -1.0);
        assert_eq!(Inv.tangent(-1.0, &p), 1.0);
        let ap = chebyshev(&Inv, &[p]).unwrap();
        assert_eq!(ap.alpha, -1.0);
        assert!((ap.zeta - 2.25).abs() < 1e-15, "{ap:?}");
        assert!(ap.delta >= 0.25 && ap.delta < 0.25 + 1e-15, "{ap:?}");
        // The maximum error is reached at a, x* and b: there the line is off by delta.
        for (t, f) in [(0.5, 2.0), (1.0, 1.0), (2.0, 0.5)] {
            let line = ap.alpha * t + ap.zeta;
            assert!(((f - line).abs() - 0.25).abs() < 1e-15);
        }
    }

    #[test]
    fn min_range_keeps_the_range() {
        // 1/x on [0.1, 10]: Chebyshev's range [-8, 10] would cross 0.
        let p = Piece::new(&Inv, 0.1, 10.0, Shape::Convex);
        let ch = chebyshev(&Inv, &[p]).unwrap();
        assert!(ch.width(0.1, 10.0) > 17.9);
        let mr = min_range(&Inv, &p).unwrap();
        let lo = mr.alpha * 10.0 + mr.zeta - mr.delta;
        let hi = mr.alpha * 0.1 + mr.zeta + mr.delta;
        assert!(
            (0.0999999..=0.1).contains(&lo) && (10.0..10.00001).contains(&hi),
            "{mr:?}"
        );
    }

    #[test]
    fn tangent_bound_survives_a_bad_tangent_point() {
        struct Bad;
        impl Curve for Bad {
            fn eval(&self, x: f64) -> (f64, f64) {
                Inv.eval(x)
            }
            fn deriv(&self, x: f64) -> (f64, f64) {
                Inv.deriv(x)
            }
            fn tangent(&self, _: f64, _: &Piece) -> f64 {
                f64::NAN
            }
        }
        let p = Piece::new(&Bad, 0.5, 2.0, Shape::Convex);
        let ap = chebyshev(&Bad, &[p]).unwrap();
        // Still sound: g(1) = 2 lies within zeta +- delta.
        assert!(ap.zeta - ap.delta <= 2.0 && 2.5 <= ap.zeta + ap.delta);
    }

    #[test]
    fn split_alternates_and_covers() {
        let ps = split(
            &Inv,
            1.0,
            5.0,
            Shape::Convex,
            &[(2.0, 2.0), (3.0, 3.0 + 1e-9), (9.0, 9.5)],
        );
        let shapes: Vec<_> = ps.iter().map(|p| p.shape).collect();
        assert_eq!(
            shapes,
            [Shape::Convex, Shape::Concave, Shape::Sliver, Shape::Convex]
        );
        assert_eq!(ps[0].lo, 1.0);
        assert_eq!(ps[ps.len() - 1].hi, 5.0);
        assert!(ps.windows(2).all(|w| w[0].hi == w[1].lo));
    }
}
