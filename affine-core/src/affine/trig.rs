//! `sin cos tan asin acos atan atan2`.
//!
//! These change convexity inside their ranges, so the range is cut at the
//! inflection points into convex and concave pieces (see `approx.rs`); the
//! inflection points of `sin`, `cos`, `tan` (multiples of `pi/2` or `pi`) are
//! not floats, so each is bracketed by a one-ulp sliver bounded with
//! `|f'| <= 1` (for `tan`, by `sec^2` at the sliver's ends). Those of `asin`,
//! `acos`, `atan` are at 0, a float.
//!
//! Every multiple of `pi` is computed from the enclosure
//! `[PI_LO, PI_HI]` (`PI_LO` is `f64::consts::PI`, just below pi) with
//! directed rounding, so the piece structure and the extremum tests are
//! conservative: an uncertain extremum counts as inside.

use std::f64::consts::PI;

use super::approx::{approximate, split, widen, Curve, Piece, Pieces, Shape};
use super::eft::{add_hi, add_lo, div_lh, mul_lh, sqrt_lh, sub_hi, sub_lo};
use super::elementary::recip;
use super::form::Form;
use super::form::{mul, neg, shift_interval};
use crate::correct;
use crate::interval::Decoration;
use crate::round::{add_down, add_up, div_down, div_up, mul_down, mul_up};

/// A float just below pi.
const PI_LO: f64 = PI;
/// The float just above pi.
const PI_HI: f64 = 3.1415926535897936;
/// A float just below pi/2, and the one above.
const HALF_PI_LO: f64 = PI / 2.0;
const HALF_PI_HI: f64 = PI_HI / 2.0;

/// An enclosure of `x / pi`.
fn div_pi(x: f64) -> (f64, f64) {
    if x == 0.0 {
        (0.0, 0.0)
    } else if x > 0.0 {
        (div_down(x, PI_HI), div_up(x, PI_LO))
    } else {
        (div_down(x, PI_LO), div_up(x, PI_HI))
    }
}

/// An enclosure of `m * pi`.
fn mul_pi(m: f64) -> (f64, f64) {
    if m == 0.0 {
        (0.0, 0.0)
    } else if m > 0.0 {
        (mul_down(m, PI_LO), mul_up(m, PI_HI))
    } else {
        (mul_down(m, PI_HI), mul_up(m, PI_LO))
    }
}

/// `sin(x + phase * pi)` with phase 0 (`sin`) or 1/2 (`cos`). In the variable
/// `y = x + phase pi`, segment `j` is `(j pi, (j+1) pi)`, where `sin y` has the
/// sign `(-1)^j`: concave for even `j`, convex for odd. On segment `j` the
/// tangent point of slope `alpha` solves `cos y = alpha`: `y* = j pi +
/// acos(alpha)` for even `j` (cos decreasing there), `(j+1) pi - acos(alpha)`
/// for odd `j`.
struct Sinusoid {
    phase: f64,
}

impl Sinusoid {
    fn is_cos(&self) -> bool {
        self.phase != 0.0
    }

    /// An enclosure of `t = x / pi + phase` (inflections at integer `t`).
    fn t(&self, x: f64) -> (f64, f64) {
        let (l, h) = div_pi(x);
        if self.phase == 0.0 {
            (l, h)
        } else {
            (add_down(l, self.phase), add_up(h, self.phase))
        }
    }
}

impl Curve for Sinusoid {
    fn eval(&self, x: f64) -> (f64, f64) {
        if x == 0.0 {
            return if self.is_cos() {
                (1.0, 1.0)
            } else {
                (0.0, 0.0)
            };
        }
        let v = if self.is_cos() {
            correct::cos(x)
        } else {
            correct::sin(x)
        };
        let (l, h) = widen(v);
        (l.max(-1.0), h.min(1.0))
    }
    fn deriv(&self, x: f64) -> (f64, f64) {
        if self.is_cos() {
            let (l, h) = Sinusoid { phase: 0.0 }.eval(x);
            (-h, -l)
        } else {
            Sinusoid { phase: 0.5 }.eval(x)
        }
    }
    fn tangent(&self, alpha: f64, piece: &Piece) -> f64 {
        let mid = 0.5 * piece.lo + 0.5 * piece.hi;
        let j = (mid / PI + self.phase).floor();
        let c = alpha.acos();
        let y = if j.rem_euclid(2.0) == 0.0 {
            j * PI + c
        } else {
            (j + 1.0) * PI - c
        };
        y - self.phase * PI
    }
    fn slope_bound(&self, _: f64, _: f64) -> f64 {
        1.0
    }
}

/// Whether some `t = 2m + offset` (`m` integer) may lie in `[tl, th]`.
fn hits(tl: f64, th: f64, offset: f64) -> bool {
    let lo = mul_down(sub_lo(tl, offset), 0.5);
    let hi = mul_up(sub_hi(th, offset), 0.5);
    lo.ceil() <= hi.floor()
}

/// `sin` (phase 0) or `cos` (phase 1/2) of `x`: texel-sized ranges by a
/// second-order Taylor bound (`taylor.rs`), the others by pieces.
fn sinusoid<F: Form>(x: &F, phase: f64) -> F {
    super::taylor::sinusoid(x, phase != 0.0).unwrap_or_else(|| by_pieces(x, phase))
}

/// `sin(x)` by pieces (the Taylor path's reference in its tests).
#[cfg(test)]
pub(crate) fn sin_by_pieces<F: Form>(x: &F) -> F {
    by_pieces(x, 0.0)
}

/// `cos(x)` by pieces.
#[cfg(test)]
pub(crate) fn cos_by_pieces<F: Form>(x: &F) -> F {
    by_pieces(x, 0.5)
}

/// `sin` or `cos` of `x` cut into convex and concave pieces (the module docs).
fn by_pieces<F: Form>(x: &F, phase: f64) -> F {
    let curve = Sinusoid { phase };
    if x.is_entire() {
        return F::from_bounds(-1.0, 1.0, x.dec());
    }
    if x.is_point() {
        let (l, h) = curve.eval(x.center());
        return F::from_bounds(l, h, x.dec());
    }
    let (a, b) = x.lo_hi();
    let (ta, _) = curve.t(a);
    let (_, tb) = curve.t(b);
    if sub_hi(tb, ta).is_nan() || sub_hi(tb, ta) >= 2.0 {
        return F::from_bounds(-1.0, 1.0, x.dec());
    }
    // Inflections at integer t, i.e. x = (k - phase) pi.
    let mut cuts: smallvec::SmallVec<[(f64, f64); 4]> = smallvec::SmallVec::new();
    let (k0, k1) = (ta.ceil(), tb.floor());
    let mut k = k0;
    while k <= k1 {
        cuts.push(mul_pi(k - phase));
        k += 1.0;
    }
    // The segment before the first cut is j = k0 - 1 (or floor(ta) with no cut).
    let j = if cuts.is_empty() {
        ta.floor()
    } else {
        k0 - 1.0
    };
    let first = if j.rem_euclid(2.0) == 0.0 {
        Shape::Concave
    } else {
        Shape::Convex
    };
    let pieces: Pieces = split(&curve, a, b, first, &cuts);
    // Range: maxima of sin(pi t) at t = 2m + 1/2, minima at t = 2m - 1/2.
    let (fa, fb) = (pieces[0].f_lo, pieces[pieces.len() - 1].f_hi);
    let hi = if hits(ta, tb, 0.5) {
        1.0
    } else {
        fa.1.max(fb.1)
    };
    let lo = if hits(ta, tb, -0.5) {
        -1.0
    } else {
        fa.0.min(fb.0)
    };
    approximate(x, &curve, &pieces, Some((lo, hi)), x.dec())
}

/// `sin(x)`.
pub(crate) fn sin<F: Form>(x: &F) -> F {
    sinusoid(x, 0.0)
}

/// `cos(x)`.
pub(crate) fn cos<F: Form>(x: &F) -> F {
    sinusoid(x, 0.5)
}

/// `(sin(x), cos(x))`: the same forms as [`sin`] and [`cos`], from one
/// `sincos` of the range's middle where both take the Taylor line.
pub(crate) fn sin_cos<F: Form>(x: &F) -> (F, F) {
    super::taylor::sinusoid_pair(x).unwrap_or_else(|| (sin(x), cos(x)))
}

/// `tan`: increasing on each branch `((k - 1/2) pi, (k + 1/2) pi)`, concave
/// below `k pi`, convex above; `f' = 1 + tan^2`, so the tangent point of slope
/// `alpha >= 1` is `k pi +- atan(sqrt(alpha - 1))`.
struct Tan;

impl Tan {
    fn branch(x: f64) -> f64 {
        (x / PI).round()
    }
}

impl Curve for Tan {
    fn eval(&self, x: f64) -> (f64, f64) {
        if x == 0.0 {
            return (0.0, 0.0);
        }
        widen(correct::tan(x))
    }
    fn deriv(&self, x: f64) -> (f64, f64) {
        let (l, h) = self.eval(x);
        let (sl, sh) = if l >= 0.0 {
            (mul_lh(l, l).0, mul_lh(h, h).1)
        } else if h <= 0.0 {
            (mul_lh(h, h).0, mul_lh(l, l).1)
        } else {
            (0.0, mul_lh(l, l).1.max(mul_lh(h, h).1))
        };
        (add_lo(1.0, sl), add_hi(1.0, sh))
    }
    fn tangent(&self, alpha: f64, piece: &Piece) -> f64 {
        let k = Tan::branch(0.5 * piece.lo + 0.5 * piece.hi);
        let s = (alpha - 1.0).sqrt().atan();
        if piece.shape == Shape::Convex {
            k * PI + s
        } else {
            k * PI - s
        }
    }
    fn slope_bound(&self, lo: f64, hi: f64) -> f64 {
        // sec^2 is convex with its minimum at k pi: its max on a sliver is at an end.
        self.deriv(lo).1.max(self.deriv(hi).1)
    }
}

/// `tan(x)`; entire (decorated) over a range that may hold a pole.
pub(crate) fn tan<F: Form>(x: &F) -> F {
    if x.is_entire() {
        return F::entire_with(Decoration::OutsideDomain);
    }
    if x.is_point() {
        let (l, h) = Tan.eval(x.center());
        return F::from_bounds(l, h, x.dec());
    }
    let (a, b) = x.lo_hi();
    // Poles at t = x/pi - 1/2 integer.
    let ta = sub_lo(div_pi(a).0, 0.5);
    let tb = sub_hi(div_pi(b).1, 0.5);
    if sub_hi(tb, ta).is_nan() || sub_hi(tb, ta) >= 1.0 || ta.ceil() <= tb.floor() {
        return F::entire_with(Decoration::OutsideDomain);
    }
    // The branch: t in (k - 1, k), inflection at x = k pi.
    let k = ta.floor() + 1.0;
    let pieces = split(&Tan, a, b, Shape::Concave, &[mul_pi(k)]);
    approximate(x, &Tan, &pieces, None, x.dec())
}

/// `asin` (`sign = 1`) or `acos` (`sign = -1`) on `[-1, 1]`: `asin` is concave
/// below 0 and convex above, `acos = pi/2 - asin` the reverse; `f' = +-1/sqrt(1 - x^2)`,
/// so the tangent point of slope `alpha` is `+-sqrt(1 - 1/alpha^2)`.
struct ArcSin {
    sign: f64,
}

impl Curve for ArcSin {
    fn eval(&self, x: f64) -> (f64, f64) {
        if self.sign > 0.0 {
            if x == 0.0 {
                return (0.0, 0.0);
            }
            widen(correct::asin(x))
        } else {
            let (l, h) = widen(correct::acos(x));
            (l.max(0.0), h)
        }
    }
    fn deriv(&self, x: f64) -> (f64, f64) {
        let (x2l, x2h) = mul_lh(x, x);
        let (ul, uh) = (sub_lo(1.0, x2h).max(0.0), sub_hi(1.0, x2l).max(0.0));
        let (sl, sh) = (sqrt_lh(ul).0, sqrt_lh(uh).1);
        let (dl, dh) = (div_lh(1.0, sh).0, div_lh(1.0, sl).1);
        if self.sign > 0.0 {
            (dl, dh)
        } else {
            (-dh, -dl)
        }
    }
    fn tangent(&self, alpha: f64, piece: &Piece) -> f64 {
        let t = (1.0 - 1.0 / (alpha * alpha)).sqrt();
        if piece.hi <= 0.0 {
            -t
        } else {
            t
        }
    }
}

/// `asin` or `acos` of `x` over its part in `[-1, 1]`.
fn arcsin<F: Form>(x: &F, sign: f64) -> F {
    let curve = ArcSin { sign };
    let full = if sign > 0.0 {
        (-HALF_PI_HI, HALF_PI_HI)
    } else {
        (0.0, PI_HI)
    };
    if x.is_entire() {
        return F::from_bounds(full.0, full.1, Decoration::OutsideDomain);
    }
    let (a, b) = x.lo_hi();
    if b < -1.0 || a > 1.0 {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let dec = if a < -1.0 || b > 1.0 {
        Decoration::OutsideDomain
    } else {
        x.dec()
    };
    let (a, b) = (a.max(-1.0), b.min(1.0));
    if x.is_point() || a == b {
        let (l, h) = curve.eval(a);
        return F::from_bounds(l, h, dec);
    }
    let below = if sign > 0.0 {
        Shape::Concave
    } else {
        Shape::Convex
    };
    let pieces = if a >= 0.0 {
        split(&curve, a, b, flip(below), &[])
    } else if b <= 0.0 {
        split(&curve, a, b, below, &[])
    } else {
        split(&curve, a, b, below, &[(0.0, 0.0)])
    };
    approximate(x, &curve, &pieces, None, dec)
}

fn flip(s: Shape) -> Shape {
    if s == Shape::Convex {
        Shape::Concave
    } else {
        Shape::Convex
    }
}

/// `asin(x)`.
pub(crate) fn asin<F: Form>(x: &F) -> F {
    arcsin(x, 1.0)
}

/// `acos(x)`.
pub(crate) fn acos<F: Form>(x: &F) -> F {
    arcsin(x, -1.0)
}

/// `atan`: convex below 0, concave above; `f' = 1/(1 + x^2)`, so the tangent
/// point of slope `alpha` in `(0, 1]` is `+-sqrt(1/alpha - 1)`.
struct Atan;

impl Curve for Atan {
    fn eval(&self, x: f64) -> (f64, f64) {
        if x == 0.0 {
            return (0.0, 0.0);
        }
        let (l, h) = widen(correct::atan(x));
        (l.max(-HALF_PI_HI), h.min(HALF_PI_HI))
    }
    fn deriv(&self, x: f64) -> (f64, f64) {
        let (x2l, x2h) = mul_lh(x, x);
        (
            div_lh(1.0, add_hi(1.0, x2h)).0,
            div_lh(1.0, add_lo(1.0, x2l)).1,
        )
    }
    fn tangent(&self, alpha: f64, piece: &Piece) -> f64 {
        let t = (1.0 / alpha - 1.0).sqrt();
        if piece.hi <= 0.0 {
            -t
        } else {
            t
        }
    }
}

/// `atan(x)`.
pub(crate) fn atan<F: Form>(x: &F) -> F {
    if x.is_entire() {
        return F::from_bounds(-HALF_PI_HI, HALF_PI_HI, x.dec());
    }
    if x.is_point() {
        let (l, h) = Atan.eval(x.center());
        return F::from_bounds(l, h, x.dec());
    }
    let (a, b) = x.lo_hi();
    let pieces = if a >= 0.0 {
        split(&Atan, a, b, Shape::Concave, &[])
    } else if b <= 0.0 {
        split(&Atan, a, b, Shape::Convex, &[])
    } else {
        split(&Atan, a, b, Shape::Convex, &[(0.0, 0.0)])
    };
    approximate(x, &Atan, &pieces, None, x.dec())
}

/// `atan2(y, x)`, the angle of the point `(x, y)` in `(-pi, pi]`:
/// `atan(y/x)` for `x > 0`; `+-pi/2 - atan(x/y)` for `y` of one sign;
/// `pi + atan(y/x)` for `x < 0 <= y`. Where the box crosses the branch cut
/// (`x < 0`, `y` of both signs) the result is `[-pi, pi]`; where it holds the
/// origin (`atan2(0, 0)` is undefined) it is `[-pi, pi]` decorated.
pub(crate) fn atan2<F: Form>(y: &F, x: &F) -> F {
    let dec = y.dec().combine(x.dec());
    let full = |d: Decoration| F::from_bounds(-PI_HI, PI_HI, d);
    if x.is_entire() || y.is_entire() {
        return full(Decoration::OutsideDomain);
    }
    let (xl, xh) = x.lo_hi();
    let (yl, yh) = y.lo_hi();
    let with = |r: F| {
        let d = dec.combine(r.dec());
        r.with_decoration(d)
    };
    if xl > 0.0 {
        with(atan(&mul(y, &recip(x))))
    } else if yl > 0.0 {
        with(shift_interval(
            &neg(&atan(&mul(x, &recip(y)))),
            HALF_PI_LO,
            HALF_PI_HI,
        ))
    } else if yh < 0.0 {
        with(shift_interval(
            &neg(&atan(&mul(x, &recip(y)))),
            -HALF_PI_HI,
            -HALF_PI_LO,
        ))
    } else if xh < 0.0 {
        if yl >= 0.0 {
            with(shift_interval(&atan(&mul(y, &recip(x))), PI_LO, PI_HI))
        } else {
            full(dec)
        }
    } else {
        full(Decoration::OutsideDomain)
    }
}

#[cfg(test)]
mod tests {
    use super::super::arith::{add, sqr};
    use super::super::testkit::*;
    use super::*;
    use crate::affine::Affine;
    use crate::Interval;

    fn each_range(mut f: impl FnMut(&Affine)) {
        for r in spicy_ranges() {
            f(&Affine::from_range(r.0, r.1));
        }
        for r in [
            (-10.0, 10.0),
            (0.0, 7.0),
            (4.0, 5.0),
            (-4.0, -3.5),
            (6.2, 6.4),
            (1e6, 1e6 + 3.0),
        ] {
            f(&Affine::from_range(r.0, r.1));
        }
    }

    #[test]
    fn pi_bounds() {
        assert!(PI_LO < PI_HI && PI_HI == PI_LO.next_up());
        // pi = 3.14159265358979323846...: PI_LO = 3.141592653589793116 is below.
        assert!(PI_LO.to_string().starts_with("3.141592653589793"));
    }

    #[test]
    fn sin_cos_contain_samples() {
        let mut rng = Rng::new(21);
        each_range(|x| {
            check_unary(x, &sin(x), f64::sin, 0);
            check_unary(x, &cos(x), f64::cos, 0);
            validate(&[x], &sin(x), |v| v[0].sin(), &mut rng, 1e-9);
            validate(&[x], &cos(x), |v| v[0].cos(), &mut rng, 1e-9);
        });
    }

    #[test]
    fn sin_cos_many_random_ranges() {
        let mut rng = Rng::new(22);
        for _ in 0..3000 {
            let c = rng.uniform(-20.0, 20.0);
            let w = 10f64.powf(rng.uniform(-9.0, 1.0));
            let x = Affine::from_range(c, c + w);
            check_unary(&x, &sin(&x), f64::sin, 0);
            check_unary(&x, &cos(&x), f64::cos, 0);
        }
    }

    /// `sin_cos` gives the forms `sin` and `cos` give, on the sparse form and
    /// on `Raa`, Taylor ranges and pieces alike (the pair shares one `sincos`).
    #[test]
    fn sin_cos_is_sin_and_cos() {
        use crate::Raa;
        let mut rng = Rng::new(23);
        for k in 0..3000 {
            let c = rng.uniform(-20.0, 20.0);
            // Radii from 1e-9 to 1: both sides of the Taylor path's 1/32.
            let w = 10f64.powf(rng.uniform(-9.0, 0.0));
            let x = Affine::from_range(c, c + w);
            let (s, co) = sin_cos(&x);
            assert_eq!(s.bounds(), sin(&x).bounds(), "{k}: sin of [{c}, +{w}]");
            assert_eq!(co.bounds(), cos(&x).bounds(), "{k}: cos of [{c}, +{w}]");
            assert_eq!(
                (s.center(), co.center()),
                (sin(&x).center(), cos(&x).center())
            );
            check_unary(&x, &s, f64::sin, 0);
            check_unary(&x, &co, f64::cos, 0);
            let y = Raa::from_range_u(c, c + w);
            let (s, co) = sin_cos(&y);
            let (s1, c1) = (sin(&y), cos(&y));
            assert_eq!((s.lo_hi(), s.center()), (s1.lo_hi(), s1.center()));
            assert_eq!((co.lo_hi(), co.center()), (c1.lo_hi(), c1.center()));
            assert_eq!((s.err(), co.err()), (s1.err(), c1.err()));
        }
    }

    #[test]
    fn sin_squared_plus_cos_squared_is_tight() {
        // Not on ranges centred on an extremum of sin or cos (e.g. [-0.5, 0.5]):
        // there the Chebyshev slope of cos is 0, no correlation is left to
        // exploit, and the form is about as wide as the intervals.
        for &(a, b) in &[
            (0.1, 0.3),
            (1.0, 1.2),
            (-0.3, 0.6),
            (2.0, 2.5),
            (3.0, 3.3),
            (0.5, 1.5),
            (-2.0, -1.0),
        ] {
            let x = Affine::from_range(a, b);
            let one = add(&sqr(&sin(&x)), &sqr(&cos(&x)));
            let ob = one.bounds();
            assert!(ob.contains(1.0), "{ob:?}");
            // The interval version by hand: sin and cos ranges, squared, added.
            let sr = range_of(a, b, f64::sin);
            let cr = range_of(a, b, f64::cos);
            let sq = |i: Interval| {
                let (l, h) = (i.lo(), i.hi());
                if l <= 0.0 && h >= 0.0 {
                    Interval::new(0.0, (l * l).max(h * h))
                } else {
                    Interval::new((l * l).min(h * h), (l * l).max(h * h))
                }
            };
            let (s2, c2) = (sq(sr), sq(cr));
            let iv = Interval::new(s2.lo() + c2.lo(), s2.hi() + c2.hi());
            assert!(
                ob.width() < iv.width(),
                "[{a}, {b}]: affine {ob:?} vs interval {iv:?}"
            );
        }
    }

    /// The exact range of a function by dense sampling (for width comparisons).
    fn range_of(a: f64, b: f64, f: fn(f64) -> f64) -> Interval {
        let v: Vec<f64> = (0..=1000)
            .map(|i| f(a + (b - a) * i as f64 / 1000.0))
            .collect();
        Interval::new(
            v.iter().copied().fold(f64::INFINITY, f64::min),
            v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        )
    }

    #[test]
    fn sin_keeps_correlation_on_small_ranges() {
        let x = Affine::from_range(0.0, 0.1);
        let s = sin(&x);
        // sin(x) - x is O(x^3): tiny compared with x's width.
        let d = super::super::arith::sub(&s, &x);
        assert!(d.bounds().width() < 1e-3, "{:?}", d.bounds());
    }

    #[test]
    fn tan_contains_samples() {
        let mut rng = Rng::new(23);
        each_range(|x| {
            check_unary(x, &tan(x), f64::tan, 0);
            validate(&[x], &tan(x), |v| v[0].tan(), &mut rng, 1e-9);
        });
        assert!(tan(&Affine::from_range(1.5, 1.6)).is_entire());
        assert!(
            tan(&Affine::from_range(HALF_PI_LO - 1e-9, HALF_PI_LO))
                .bounds()
                .hi()
                > 1e8
        );
        for _ in 0..2000 {
            let c = rng.uniform(-10.0, 10.0);
            let w = 10f64.powf(rng.uniform(-9.0, 0.5));
            let x = Affine::from_range(c, c + w);
            check_unary(&x, &tan(&x), f64::tan, 0);
        }
    }

    #[test]
    fn arc_functions_contain_samples() {
        let mut rng = Rng::new(24);
        each_range(|x| {
            check_unary(x, &asin(x), f64::asin, 0);
            check_unary(x, &acos(x), f64::acos, 0);
            check_unary(x, &atan(x), f64::atan, 0);
            validate(&[x], &asin(x), |v| v[0].asin(), &mut rng, 1e-9);
            validate(&[x], &acos(x), |v| v[0].acos(), &mut rng, 1e-9);
            validate(&[x], &atan(x), |v| v[0].atan(), &mut rng, 1e-9);
        });
        for _ in 0..2000 {
            let c = rng.uniform(-1.2, 1.2);
            let w = 10f64.powf(rng.uniform(-9.0, 0.3));
            let x = Affine::from_range(c, c + w);
            check_unary(&x, &asin(&x), f64::asin, 0);
            check_unary(&x, &acos(&x), f64::acos, 0);
            check_unary(&x, &atan(&x), f64::atan, 0);
        }
        assert_eq!(
            asin(&Affine::from_range(0.5, 1.5)).decoration(),
            Decoration::OutsideDomain
        );
        assert_eq!(
            asin(&Affine::from_range(-1.0, 1.0)).decoration(),
            Decoration::Defined
        );
        assert!(asin(&Affine::from_range(1.5, 2.0)).is_entire());
        let a = atan(&Affine::entire());
        assert!(a.bounds().hi() < 1.571 && a.bounds().lo() > -1.571);
    }

    #[test]
    fn atan2_contains_samples() {
        let r = [
            (-1.0, 1.0),
            (0.5, 2.0),
            (-2.0, -0.5),
            (0.0, 1.0),
            (-1.0, 0.0),
            (-3.0, 3.0),
            (1e-3, 2e-3),
            (0.0, 0.0),
        ];
        let reference = |y: f64, x: f64| if y == 0.0 && x < 0.0 { PI } else { y.atan2(x) };
        let mut rng = Rng::new(25);
        for &(a, b) in &r {
            for &(c, d) in &r {
                let y = Affine::from_range(a, b);
                let x = Affine::from_range(c, d);
                let z = atan2(&y, &x);
                check_binary(&y, &x, &z, reference, 0);
                validate(&[&y, &x], &z, |v| reference(v[0], v[1]), &mut rng, 1e-9);
            }
        }
        assert_eq!(
            atan2(
                &Affine::from_range(-1.0, 1.0),
                &Affine::from_range(-1.0, 1.0)
            )
            .decoration(),
            Decoration::OutsideDomain
        );
    }
}
