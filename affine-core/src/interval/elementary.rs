//! Powers, roots, exponentials and logarithms: `sqr recip sqrt inversesqrt
//! exp ln log pow powf`.
//!
//! Each function is monotone on the pieces of its domain, so each bound is
//! the function at one endpoint: `sqrt` is rounded to nearest and stepped
//! once, and so are the correctly rounded values of [`crate::correct`]
//! (`exp ln log2 log10 pow`), so each bound is at most one float beyond the
//! tight one. A few points where IEEE 754 and C's libm are exact stay exact
//! (`exp(0) = 1`, `ln(1) = 0`, `0^e`, `1^e`, `x^0`), so that e.g.
//! `ln([1, 2])` starts at 0 and a later `sqrt` sees no negative input.
//!
//! Domains follow IEEE 1788 (set-based): the part of the input outside the
//! domain is dropped and the result decorated
//! [`OutsideDomain`](crate::Decoration::OutsideDomain); an input entirely
//! outside gives the entire line with that decoration.

use super::arith::{div, div_by_zero};
use super::bound::{hi_of, lo_of, quot_hi, quot_lo, ENTIRE_OD};
use super::set::hull;
use super::{Decoration, Interval};
use crate::correct;
use crate::counter::{count, Op};
use crate::round::{cr_down, cr_up};

const INF: f64 = f64::INFINITY;
const OD: Decoration = Decoration::OutsideDomain;

/// `x^2`: `[a^2, b^2]` for `a >= 0`, `[b^2, a^2]` for `b <= 0`, and
/// `[0, max(a^2, b^2)]` across 0 (the dependency `x * x` forgets).
#[inline]
pub(super) fn sqr(x: Interval) -> Interval {
    let (a, b) = (x.lo, x.hi);
    if a >= 0.0 {
        Interval::raw(lo_of(a * a, a == 0.0), hi_of(b * b, b == 0.0), x.dec)
    } else if b <= 0.0 {
        Interval::raw(lo_of(b * b, b == 0.0), hi_of(a * a, a == 0.0), x.dec)
    } else {
        let m = (-a).max(b);
        Interval::raw(0.0, hi_of(m * m, false), x.dec)
    }
}

/// `1 / x`: decreasing on each side of 0, so `[1/b, 1/a]` when 0 is not in
/// `x`; otherwise the half-lines of [`div_by_zero`], decorated.
#[inline]
pub(super) fn recip(x: Interval) -> Interval {
    if x.lo > 0.0 || x.hi < 0.0 {
        Interval::raw(quot_lo(1.0, x.hi), quot_hi(1.0, x.lo), x.dec)
    } else {
        div_by_zero(Interval::point(1.0), x)
    }
}

/// `sqrt` on `[0, inf)`: increasing; IEEE 754 rounds it correctly, and
/// `sqrt` of a positive float is never zero, so only `sqrt(0)` is exact-zero.
#[inline]
pub(super) fn sqrt(x: Interval) -> Interval {
    if x.hi < 0.0 {
        return ENTIRE_OD;
    }
    let (a, dec) = if x.lo < 0.0 { (0.0, OD) } else { (x.lo, x.dec) };
    Interval::raw(lo_of(a.sqrt(), true), hi_of(x.hi.sqrt(), true), dec)
}

/// `1 / sqrt(x)` on `(0, inf)`: decreasing, `[1/sqrt(b), 1/sqrt(a)]`, each
/// through a rounded square root bounded first (two roundings).
#[inline]
pub(super) fn inversesqrt(x: Interval) -> Interval {
    if x.hi <= 0.0 {
        return ENTIRE_OD;
    }
    // 1/sqrt(b) >= 1/up(sqrt(b)); sqrt(inf) = inf gives the limit 0.
    let lo = quot_lo(1.0, hi_of(x.hi.sqrt(), true));
    if x.lo <= 0.0 {
        Interval::raw(lo, INF, OD)
    } else {
        // sqrt(a) of a positive a is at least 2.2e-162, so down() stays positive.
        Interval::raw(lo, quot_hi(1.0, lo_of(x.lo.sqrt(), true)), x.dec)
    }
}

#[inline]
fn exp_lo(v: f64) -> f64 {
    if v == 0.0 {
        1.0
    } else {
        // exp > 0: an underflow to 0 keeps the bound 0.
        cr_down(correct::exp(v)).max(0.0)
    }
}

#[inline]
fn exp_hi(v: f64) -> f64 {
    if v == 0.0 {
        1.0
    } else {
        cr_up(correct::exp(v))
    }
}

/// `exp`: increasing, `[exp(a), exp(b)]`, `exp(-inf) = 0`.
#[inline]
pub(super) fn exp(x: Interval) -> Interval {
    Interval::raw(exp_lo(x.lo), exp_hi(x.hi), x.dec)
}

/// A lower bound of `f(v)` for a correctly rounded logarithm `f` (exact at 1).
#[inline]
fn log_lo(f: fn(f64) -> f64, v: f64) -> f64 {
    if v == 1.0 {
        0.0
    } else {
        cr_down(f(v))
    }
}

/// An upper bound of `f(v)` for a correctly rounded logarithm `f` (exact at 1).
#[inline]
fn log_hi(f: fn(f64) -> f64, v: f64) -> f64 {
    if v == 1.0 {
        0.0
    } else {
        cr_up(f(v))
    }
}

/// An increasing logarithm `f` on `(0, inf)`: `[f(a), f(b)]`; a range
/// reaching 0 or below gives `[-inf, f(b)]`, decorated.
#[inline]
fn log_increasing(x: Interval, f: fn(f64) -> f64) -> Interval {
    if x.hi <= 0.0 {
        return ENTIRE_OD;
    }
    let hi = log_hi(f, x.hi);
    if x.lo <= 0.0 {
        Interval::raw(f64::NEG_INFINITY, hi, OD)
    } else {
        Interval::raw(log_lo(f, x.lo), hi, x.dec)
    }
}

/// `ln` on `(0, inf)`: increasing, `[ln a, ln b]`; a range reaching 0 or
/// below gives `[-inf, ln b]`, decorated.
#[inline]
pub(super) fn ln(x: Interval) -> Interval {
    log_increasing(x, correct::ln)
}

/// `log_base(x)`: bases 2 and 10 through their own correctly rounded
/// functions (one float from the tight bounds, and `log2(2^k) = k` within
/// one float), any other base as `ln(x) / ln(base)`. A base that is not a
/// positive finite number other than 1 has no logarithm: the entire line,
/// decorated.
pub(super) fn log(x: Interval, base: f64) -> Interval {
    if !(base > 0.0 && base.is_finite()) || base == 1.0 {
        return ENTIRE_OD;
    }
    if base == 2.0 {
        return log_increasing(x, correct::log2);
    } else if base == 10.0 {
        return log_increasing(x, correct::log10);
    }
    // |ln(base)| >= 5.9e-8 for a base != 1 in f32 or f64 near 1 (>= 1.1e-16),
    // far more than the one-float widening: the enclosure of ln(base) has one sign.
    let f = correct::ln;
    let lb = Interval::raw(log_lo(f, base), log_hi(f, base), Decoration::Defined);
    div(ln(x), lb)
}

/// Bounds of the exact `b^e` from the correctly rounded `pow`, for `b >= 0`,
/// or `b < 0` with an integer `e`.
///
/// Exact cases (C99 Annex F): `x^0 = 1`, `1^y = 1`, `x^1 = x`, and a base
/// of 0 or infinity gives exactly 0, 1 or infinity, which are also the
/// limits the interval bounds need (`0^-1 = inf`, `inf^-1 = 0`). Otherwise
/// the result is stepped one float outward; its sign is exact (positive for
/// `b > 0`, `(-1)^e` for `b < 0`), so it never crosses zero.
#[inline]
fn pow_bounds(b: f64, e: f64) -> (f64, f64) {
    let r = correct::pow(b, e);
    if e == 0.0 || e == 1.0 || b == 1.0 || b == 0.0 || b.is_infinite() {
        return (r, r);
    }
    let (lo, hi) = (cr_down(r), cr_up(r));
    if r.is_sign_positive() {
        (lo.max(0.0), hi)
    } else {
        (lo, hi.min(0.0))
    }
}

/// `x^e` for a uniform `e` (see [`Interval::powf`]).
pub(super) fn powf(x: Interval, e: f64) -> Interval {
    if !e.is_finite() {
        return ENTIRE_OD;
    }
    // Special exponents with their own, tighter or exactly matching, enclosures.
    if e == 0.0 {
        return Interval::raw(1.0, 1.0, x.dec);
    } else if e == 1.0 {
        return x;
    } else if e == 2.0 {
        return sqr(x);
    } else if e == 0.5 {
        return sqrt(x);
    } else if e == -1.0 {
        return recip(x);
    } else if e == -0.5 {
        return inversesqrt(x);
    }
    if e == e.trunc() {
        powi(x, e)
    } else {
        powr(x, e)
    }
}

/// `x^n` for an integer `n` (an f64 holding one; every f64 of magnitude at
/// least 2^53 is an even integer, and `%` is exact, so the parity is right).
///
/// `n > 0` odd: increasing. `n > 0` even: decreasing for `x <= 0`,
/// increasing for `x >= 0`, 0 at 0. `n < 0`: the reciprocal of `x^|n|`,
/// domain `x != 0`; it blows up at 0: to `+inf` from the right, and from the
/// left to `-inf` (odd) or `+inf` (even).
fn powi(x: Interval, n: f64) -> Interval {
    let odd = n % 2.0 != 0.0;
    let (a, b) = (x.lo, x.hi);
    if n > 0.0 {
        if odd || a >= 0.0 {
            Interval::raw(pow_bounds(a, n).0, pow_bounds(b, n).1, x.dec)
        } else if b <= 0.0 {
            Interval::raw(pow_bounds(b, n).0, pow_bounds(a, n).1, x.dec)
        } else {
            Interval::raw(0.0, pow_bounds((-a).max(b), n).1, x.dec)
        }
    } else if a > 0.0 || (b < 0.0 && odd) {
        // Decreasing on each side of 0.
        Interval::raw(pow_bounds(b, n).0, pow_bounds(a, n).1, x.dec)
    } else if b < 0.0 {
        // Even, negative side: increasing.
        Interval::raw(pow_bounds(a, n).0, pow_bounds(b, n).1, x.dec)
    } else if a == 0.0 && b == 0.0 {
        ENTIRE_OD
    } else if a == 0.0 {
        Interval::raw(pow_bounds(b, n).0, INF, OD)
    } else if b == 0.0 {
        if odd {
            Interval::raw(f64::NEG_INFINITY, pow_bounds(a, n).1, OD)
        } else {
            Interval::raw(pow_bounds(a, n).0, INF, OD)
        }
    } else if odd {
        ENTIRE_OD
    } else {
        Interval::raw(pow_bounds((-a).max(b), n).0, INF, OD)
    }
}

/// `x^e` for a non-integer `e`: domain `x >= 0` for `e > 0` (increasing),
/// `x > 0` for `e < 0` (decreasing).
fn powr(x: Interval, e: f64) -> Interval {
    if e > 0.0 {
        if x.hi < 0.0 {
            return ENTIRE_OD;
        }
        let (a, dec) = if x.lo < 0.0 { (0.0, OD) } else { (x.lo, x.dec) };
        Interval::raw(pow_bounds(a, e).0, pow_bounds(x.hi, e).1, dec)
    } else {
        if x.hi <= 0.0 {
            return ENTIRE_OD;
        }
        let lo = pow_bounds(x.hi, e).0;
        if x.lo <= 0.0 {
            Interval::raw(lo, INF, OD)
        } else {
            Interval::raw(lo, pow_bounds(x.lo, e).1, x.dec)
        }
    }
}

/// `x^y` for a varying exponent (see [`Interval::pow`]).
///
/// On `x > 0`, `x^y = exp(y ln x)` and `y ln x` is bilinear in `(y, ln x)`,
/// so the extremes over the box are at its four corners; at `x = 0` the
/// corners take the limits `0^y` for `y > 0`, `+inf` for `y < 0` and
/// `0^0 = 1` (the limit of `x^0`), which is IEEE 1788's `0 * inf = 0` in the
/// product `y ln x`. C's `pow` (and [`correct::pow`]) gives all of these
/// exactly.
///
/// Negative bases are outside IEEE 1788's domain (decorated), but C's `pow`,
/// which the point types use, still gives `x^n` for integer `n`: the
/// enclosure also holds those values ([`neg_base_pow`]), so that every point
/// sample lies inside it, and `0^0 = 1` likewise.
pub(super) fn pow(x: Interval, y: Interval) -> Interval {
    let dec = x.dec.combine(y.dec);
    if y.lo == y.hi {
        // A point exponent (always finite): the uniform rules' enclosure,
        // which also holds C's values for negative bases and integer
        // exponents; the decoration still follows pow's domain.
        let r = powf(x, y.lo);
        let outside = x.lo < 0.0 || (x.lo <= 0.0 && y.lo <= 0.0);
        let dec = if outside { OD } else { dec };
        return r.with_decoration(r.dec.combine(dec));
    }
    let pos = if x.hi >= 0.0 {
        nonneg_base_pow(x, y, dec)
    } else {
        None
    };
    let neg = if x.lo < 0.0 { neg_base_pow(x, y) } else { None };
    match (pos, neg) {
        (Some(p), None) => p,
        (Some(p), Some(n)) => hull(p, n).with_decoration(OD),
        (None, Some(n)) => n.with_decoration(OD),
        (None, None) => ENTIRE_OD,
    }
}

/// `pow` over the part of `x` at or above 0 (`x.hi >= 0`), or `None` when
/// none of it is in the domain.
fn nonneg_base_pow(x: Interval, y: Interval, dec: Decoration) -> Option<Interval> {
    let mut dec = if x.lo < 0.0 { OD } else { dec };
    // +0.0, not -0.0: pow(-0.0, odd negative) would be -inf.
    let a = if x.lo <= 0.0 { 0.0 } else { x.lo };
    let b = x.hi;
    if b == 0.0 {
        // Only x = 0 is left, in the domain for y > 0 only, where 0^y = 0;
        // C's 0^0 = 1 and 0^-y = +inf join when y reaches 0 or below.
        return if y.hi <= 0.0 {
            None
        } else if y.lo < 0.0 {
            Some(Interval::raw(0.0, INF, OD))
        } else if y.lo == 0.0 {
            Some(Interval::raw(0.0, 1.0, OD))
        } else {
            Some(Interval::raw(0.0, 0.0, dec))
        };
    }
    if a == 0.0 && y.lo <= 0.0 {
        dec = OD;
    }
    let c = [
        pow_bounds(a, y.lo),
        pow_bounds(a, y.hi),
        pow_bounds(b, y.lo),
        pow_bounds(b, y.hi),
    ];
    let lo = c[0].0.min(c[1].0).min(c[2].0.min(c[3].0));
    let hi = c[0].1.max(c[1].1).max(c[2].1.max(c[3].1));
    Some(Interval::raw(lo, hi, dec))
}

/// The values C's `pow` gives for the negative part of `x` (`x.lo < 0`):
/// `x^n` at the integers `n` in `y`, `None` if there are none. One integer:
/// [`powi`]'s enclosure. Several: both parities occur, so the hull is
/// `[-M, M]` with `M` the largest `|x|^n`, which is at a corner of
/// `|x| x [n_min, n_max]` because `|x|^n` is monotone in each (an infinite
/// `n` stands for the limit of large integers).
fn neg_base_pow(x: Interval, y: Interval) -> Option<Interval> {
    let xn = Interval::raw(x.lo, x.hi.min(0.0), x.dec);
    let (n0, n1) = (y.lo.ceil(), y.hi.floor());
    if n0 > n1 {
        None
    } else if n0 == n1 {
        Some(powf(xn, n0))
    } else {
        // |x| over the negative part; +0.0 for the small end (pow(-0.0, -1) = -inf).
        let (big, small) = (-xn.lo, if xn.hi < 0.0 { -xn.hi } else { 0.0 });
        let m = pow_bounds(big, n0)
            .1
            .max(pow_bounds(big, n1).1)
            .max(pow_bounds(small, n0).1.max(pow_bounds(small, n1).1));
        Some(Interval::raw(-m, m, OD))
    }
}

impl Interval {
    /// `x * x` as the tight square: across 0 the lower bound is 0.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let x = Interval::new(-1.0, 2.0);
    /// assert_eq!(x.sqr().lo(), 0.0); // x * x would give -2
    /// assert!(x.sqr().contains(4.0) && x.sqr().hi() <= 4.0 + 1e-15);
    /// ```
    #[inline]
    pub fn sqr(self) -> Interval {
        count(Op::Interval);
        sqr(self)
    }

    /// `1 / x`. A range holding 0 gives the half-line(s) over the rest
    /// (`1/[0, 2] = [0.5, inf]`, `1/[-1, 1]` the entire line), decorated
    /// `OutsideDomain`.
    ///
    /// ```
    /// use affine_core::{Decoration, Interval};
    /// let r = Interval::new(2.0, 4.0).recip();
    /// assert!(r.contains(0.25) && r.contains(0.5) && r.width() < 0.26);
    /// let h = Interval::new(0.0, 2.0).recip();
    /// assert!(h.contains(0.5) && h.hi() == f64::INFINITY);
    /// assert_eq!(h.decoration(), Decoration::OutsideDomain);
    /// ```
    #[inline]
    pub fn recip(self) -> Interval {
        count(Op::Interval);
        recip(self)
    }

    /// Square root; domain `[0, inf)`.
    ///
    /// ```
    /// use affine_core::{Decoration, Interval};
    /// let r = Interval::new(4.0, 9.0).sqrt();
    /// assert!(r.contains(2.0) && r.contains(3.0));
    /// let c = Interval::new(-1.0, 4.0).sqrt(); // the negative part is dropped
    /// assert_eq!((c.lo(), c.decoration()), (0.0, Decoration::OutsideDomain));
    /// assert!(Interval::new(-2.0, -1.0).sqrt().hi().is_infinite());
    /// ```
    #[inline]
    pub fn sqrt(self) -> Interval {
        count(Op::Interval);
        sqrt(self)
    }

    /// `1 / sqrt(x)`; domain `(0, inf)`.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let r = Interval::new(0.25, 4.0).inversesqrt();
    /// assert!(r.contains(0.5) && r.contains(2.0) && r.width() < 1.5 + 1e-12);
    /// assert_eq!(Interval::new(0.0, 4.0).inversesqrt().hi(), f64::INFINITY);
    /// ```
    #[inline]
    pub fn inversesqrt(self) -> Interval {
        count(Op::Interval);
        inversesqrt(self)
    }

    /// Natural exponential; overflows to `[.., inf]`, `exp(-inf) = 0`.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let r = Interval::new(0.0, 1.0).exp();
    /// assert_eq!(r.lo(), 1.0);
    /// assert!(r.contains(std::f64::consts::E) && r.hi() < 2.7182818284591);
    /// ```
    #[inline]
    pub fn exp(self) -> Interval {
        count(Op::Interval);
        exp(self)
    }

    /// Natural logarithm; domain `(0, inf)`, so a range reaching 0 gives `-inf`.
    ///
    /// ```
    /// use affine_core::{Decoration, Interval};
    /// let r = Interval::new(1.0, std::f64::consts::E).ln();
    /// assert_eq!(r.lo(), 0.0);
    /// assert!(r.contains(1.0) && r.hi() < 1.0 + 1e-15);
    /// let z = Interval::new(0.0, 1.0).ln();
    /// assert_eq!((z.lo(), z.decoration()), (f64::NEG_INFINITY, Decoration::OutsideDomain));
    /// ```
    #[inline]
    pub fn ln(self) -> Interval {
        count(Op::Interval);
        ln(self)
    }

    /// Logarithm to a uniform `base`: `log2` and `log10` for bases 2 and 10
    /// (correctly rounded, one float from the tight bounds), `ln x / ln base`
    /// otherwise. A base that is not a positive finite number other than 1
    /// gives the entire line, decorated.
    ///
    /// ```
    /// use affine_core::{Decoration, Interval};
    /// let r = Interval::new(8.0, 1024.0).log(2.0f32);
    /// assert!(r.contains(3.0) && r.contains(10.0) && r.width() < 7.0 + 1e-12);
    /// assert_eq!(Interval::new(1.0, 2.0).log(1.0).decoration(), Decoration::OutsideDomain);
    /// ```
    #[inline]
    pub fn log(self, base: impl Into<f64>) -> Interval {
        count(Op::Interval);
        log(self, base.into())
    }

    /// `x^y` for a varying exponent (IEEE 1788 `pow`): domain `x > 0`, plus
    /// `x = 0` with `y > 0`; the rest is decorated `OutsideDomain`. The
    /// finite values C's `pow` (and so the point types) gives outside that
    /// domain are still enclosed: `0^0 = 1`, and `x^n` for `x < 0` and the
    /// integers `n` in `y` (a point exponent gets [`Interval::powf`]'s
    /// enclosure, with pow's decoration).
    ///
    /// ```
    /// use affine_core::{Decoration, Interval};
    /// let r = Interval::new(2.0, 3.0).pow(Interval::new(1.0, 2.0));
    /// assert!(r.contains(2.0) && r.contains(9.0) && r.width() < 7.0 + 1e-12);
    /// // [0, 2]^[-1, 1]: 0^y is undefined for y <= 0, and x^-1 blows up near 0.
    /// let z = Interval::new(0.0, 2.0).pow(Interval::new(-1.0, 1.0));
    /// assert_eq!((z.lo(), z.hi(), z.decoration()), (0.0, f64::INFINITY, Decoration::OutsideDomain));
    /// ```
    #[inline]
    pub fn pow(self, y: Interval) -> Interval {
        count(Op::Interval);
        pow(self, y)
    }

    /// `x^e` for a uniform exponent `e`. Integer exponents accept every base
    /// (`x^0 = 1`, even powers are non-negative, odd powers keep the sign;
    /// negative ones exclude `x = 0`). Other exponents need `x >= 0` (`x > 0`
    /// when `e < 0`). A non-finite `e` gives the entire line, decorated.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let c = Interval::new(-2.0, 1.0).powf(3.0);
    /// assert!(c.contains(-8.0) && c.contains(1.0) && c.width() < 9.0 + 1e-12);
    /// let e = Interval::new(-2.0, 1.0).powf(4.0f32);
    /// assert_eq!(e.lo(), 0.0);
    /// assert!(e.contains(16.0));
    /// let r = Interval::new(-1.0, 4.0).powf(1.5); // the negative part is dropped
    /// assert!(r.lo() == 0.0 && r.contains(8.0));
    /// ```
    #[inline]
    pub fn powf(self, e: impl Into<f64>) -> Interval {
        count(Op::Interval);
        powf(self, e.into())
    }
}

#[cfg(test)]
mod tests {
    use super::super::testutil::{
        assert_in, assert_sane, check_binary, check_unary, point_in, samples, spicy,
    };
    use super::*;
    use proptest::prelude::*;

    fn iv(a: f64, b: f64) -> Interval {
        Interval::new(a, b)
    }

    #[test]
    fn unary_ops_contain_every_sample() {
        check_unary("sqr", Interval::sqr, |a| a * a);
        check_unary("recip", Interval::recip, |a| 1.0 / a);
        check_unary("sqrt", Interval::sqrt, f64::sqrt);
        check_unary("inversesqrt", Interval::inversesqrt, |a| 1.0 / a.sqrt());
        check_unary("exp", Interval::exp, f64::exp);
        check_unary("ln", Interval::ln, f64::ln);
    }

    #[test]
    fn log_contains_every_sample() {
        for base in [
            2.0f32,
            10.0,
            0.5,
            core::f32::consts::E,
            1.0 + f32::EPSILON,
            1e-30,
            3e38,
        ] {
            let lb = f64::from(base).ln();
            check_unary(&format!("log{base}"), |x| x.log(base), |a| a.ln() / lb);
        }
        for base in [1.0f32, 0.0, -2.0, f32::INFINITY, f32::NAN] {
            for x in spicy() {
                assert!(
                    x.log(base).is_entire() && x.log(base).decoration() == OD,
                    "log{base}"
                );
            }
        }
    }

    #[test]
    fn powf_contains_every_sample() {
        let es = [
            0.0f32, 1.0, 2.0, 3.0, 4.0, 7.0, -1.0, -2.0, -3.0, -4.0, 0.5, -0.5, 1.5, 2.5, -2.5,
            1e-3, 0.1, 33.0, -33.0, 1e10, 16777217.0, 3e38, -3e38,
        ];
        for e in es {
            let ew = f64::from(e);
            check_unary(&format!("powf({e})"), |x| x.powf(e), |a| a.powf(ew));
        }
        for e in [f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
            assert!(iv(1.0, 2.0).powf(e).is_entire());
        }
    }

    #[test]
    fn pow_contains_every_sample() {
        let r = spicy();
        let ys: Vec<Interval> = r
            .iter()
            .copied()
            .chain([
                iv(-2.0, 3.0),
                iv(0.5, 1.5),
                iv(-0.5, 0.5),
                iv(2.0, 2.0),
                iv(-3.0, -3.0),
                iv(0.5, 0.5),
            ])
            .collect();
        check_binary("pow", &r, &ys, 10, Interval::pow, f64::powf);
    }

    #[test]
    fn square_is_tight() {
        let s = iv(-1.0, 2.0).sqr();
        assert_eq!((s.lo(), s.hi().next_down()), (0.0, 4.0));
        let s = iv(-3.0, -2.0).sqr();
        assert_eq!((s.lo().next_up(), s.hi().next_down()), (4.0, 9.0));
        assert_eq!(iv(0.0, 0.0).sqr(), iv(0.0, 0.0));
        assert_eq!(Interval::entire().sqr(), iv(0.0, f64::INFINITY));
        assert_eq!(iv(-1.0, 2.0).sqr().decoration(), Decoration::Defined);
    }

    #[test]
    fn exact_points_stay_exact() {
        assert_eq!(iv(0.0, 0.0).exp(), iv(1.0, 1.0));
        assert_eq!(iv(1.0, 1.0).ln(), iv(0.0, 0.0));
        assert_eq!(iv(0.0, 0.0).sqrt(), iv(0.0, 0.0));
        assert_eq!(iv(1.0, 1.0).log(10.0), iv(0.0, 0.0));
        assert_eq!(iv(1.0, 4.0).ln().lo(), 0.0);
        assert_eq!(iv(f64::NEG_INFINITY, 0.0).exp(), iv(0.0, 1.0));
        assert_eq!(iv(3.0, 5.0).powf(0.0), iv(1.0, 1.0));
        assert_eq!(iv(0.0, 0.0).powf(2.5), iv(0.0, 0.0));
        assert_eq!(iv(1.0, 1.0).pow(iv(-5.0, 5.0)), iv(1.0, 1.0));
    }

    #[test]
    fn domains_are_clipped_and_decorated() {
        let d = |r: Interval| (r.lo(), r.hi(), r.decoration());
        let inf = f64::INFINITY;
        assert_eq!(d(iv(-1.0, 4.0).sqrt()).0, 0.0);
        assert_eq!(d(iv(-1.0, 4.0).sqrt()).2, OD);
        assert_eq!(d(iv(-2.0, -1.0).sqrt()), (-inf, inf, OD));
        assert_eq!(d(iv(0.0, 1.0).sqrt()).2, Decoration::Defined);
        assert_eq!(d(iv(-1.0, 0.0).sqrt()), (0.0, 0.0, OD));
        assert_eq!(d(iv(0.0, 1.0).ln()).0, -inf);
        assert_eq!(d(iv(0.0, 1.0).ln()).2, OD);
        assert_eq!(d(iv(-1.0, 0.0).ln()), (-inf, inf, OD));
        assert_eq!(d(iv(0.0, 4.0).inversesqrt()).1, inf);
        assert_eq!(d(iv(-4.0, 0.0).inversesqrt()), (-inf, inf, OD));
        assert_eq!(d(iv(0.0, 0.0).recip()), (-inf, inf, OD));
        assert_eq!(d(iv(0.0, 2.0).recip()), (0.5f64.next_down(), inf, OD));
        assert_eq!(d(iv(-2.0, 0.0).recip()), (-inf, (-0.5f64).next_up(), OD));
        // -0 and +0 are the same real.
        assert_eq!(d(iv(-2.0, -0.0).recip()), d(iv(-2.0, 0.0).recip()));
        assert_eq!(
            d(iv(-0.0, 4.0).inversesqrt()),
            d(iv(0.0, 4.0).inversesqrt())
        );
        assert_eq!(d(iv(2.0, 4.0).recip()).2, Decoration::Defined);
    }

    #[test]
    fn integer_powers_handle_signs() {
        let d = |r: Interval| (r.lo(), r.hi(), r.decoration());
        let inf = f64::INFINITY;
        let c = iv(-2.0, -1.0).powf(3.0);
        assert!(c.contains(-8.0) && c.contains(-1.0) && c.hi() < 0.0 && c.lo() > -8.0001);
        let r = iv(-2.0, -1.0).powf(-1.0);
        assert!(r.contains(-1.0) && r.contains(-0.5) && r.hi() < 0.0);
        let e = iv(-2.0, -1.0).powf(-2.0);
        assert!(e.contains(0.25) && e.contains(1.0) && e.lo() > 0.24);
        let (lo, hi, dec) = d(iv(-2.0, 1.0).powf(-2.0));
        assert!(lo <= 0.25 && lo > 0.24 && hi == inf && dec == OD);
        assert_eq!(d(iv(-1.0, 1.0).powf(-3.0)), (-inf, inf, OD));
        assert_eq!(d(iv(0.0, 0.0).powf(-3.0)), (-inf, inf, OD));
        let (lo, hi, dec) = d(iv(-2.0, 0.0).powf(-3.0));
        assert!(lo == -inf && hi < -0.124 && dec == OD);
        let (lo, hi, dec) = d(iv(0.0, 2.0).powf(-3.0));
        assert!(lo > 0.124 && lo <= 0.125 && hi == inf && dec == OD);
        // A point exponent in pow: powf's values, pow's domain.
        assert_eq!(
            iv(-2.0, 3.0).pow(iv(0.0, 0.0)),
            iv(1.0, 1.0).with_decoration(OD)
        );
        assert_eq!(iv(0.5, 3.0).pow(iv(0.0, 0.0)), iv(1.0, 1.0));
        // 1e10 is even: the base's sign disappears.
        let b = iv(-1.5, -1.0).powf(1e10);
        assert!(b.lo() > 0.99 && b.hi() == inf && b.decoration() == Decoration::Defined);
        // Non-integer exponents drop negative bases.
        assert_eq!(d(iv(-8.0, -1.0).powf(1.0 / 3.0)), (-inf, inf, OD));
        let (lo, _, dec) = d(iv(-8.0, 8.0).powf(0.25));
        assert!(lo == 0.0 && dec == OD);
    }

    #[test]
    fn pow_corner_cases() {
        let d = |r: Interval| (r.lo(), r.hi(), r.decoration());
        let inf = f64::INFINITY;
        // A point exponent gets powf's enclosure (negative bases with
        // integer exponents), decorated by pow's domain.
        let c = iv(-2.0, -1.0).pow(iv(3.0, 3.0));
        assert!(c.contains(-8.0) && c.hi() < 0.0 && c.decoration() == OD);
        // 0^y needs y > 0.
        assert_eq!(
            d(iv(0.0, 0.0).pow(iv(1.0, 2.0))),
            (0.0, 0.0, Decoration::Defined)
        );
        // C's 0^0 = 1 and 0^-1 = inf are kept, so point samples are inside.
        assert_eq!(d(iv(0.0, 0.0).pow(iv(-1.0, 2.0))), (0.0, inf, OD));
        assert_eq!(d(iv(0.0, 0.0).pow(iv(0.0, 2.0))), (0.0, 1.0, OD));
        // Negative bases: C gives x^n at the integers n in y.
        let n = iv(-2.0, -1.0).pow(iv(-1.5, -0.5));
        assert!(n.contains(-1.0) && n.contains(-0.5) && n.hi() < 0.0 && n.decoration() == OD);
        let n = iv(-2.0, -1.0).pow(iv(0.5, 2.5));
        assert!(n.contains(-2.0) && n.contains(4.0) && n.decoration() == OD);
        assert_eq!(d(iv(0.0, 0.0).pow(iv(-2.0, -1.0))), (-inf, inf, OD));
        assert_eq!(d(iv(0.0, 1.0).pow(iv(-2.0, -1.0))), (1.0, inf, OD));
        let n = iv(-3.0, -1.0).pow(iv(1.0, 2.0));
        assert!(n.contains(-3.0) && n.contains(9.0) && n.hi() < 9.001 && n.decoration() == OD);
        assert_eq!(d(iv(-3.0, -1.0).pow(iv(1.25, 1.75))), (-inf, inf, OD));
        let (lo, hi, dec) = d(iv(0.5, 2.0).pow(iv(-1.0, 1.0)));
        assert!(lo < 0.5 && lo > 0.4999 && hi > 2.0 && hi < 2.0001 && dec == Decoration::Defined);
        assert_eq!(d(iv(2.0, inf).pow(iv(1.0, inf))).1, inf);
        assert_eq!(d(iv(0.0, 0.5).pow(iv(1.0, inf))).0, 0.0);
    }

    fn arb_small_interval() -> impl Strategy<Value = Interval> {
        prop_oneof![
            super::super::arith::tests::arb_interval(),
            (-50.0..50.0f64, 0.0..20.0f64).prop_map(|(a, w)| Interval::new(a, a + w)),
        ]
    }

    proptest! {
        #[test]
        fn pow_is_sound_on_random_intervals(
            x in arb_small_interval(), y in arb_small_interval(),
            us in proptest::collection::vec((0.0..=1.0f64, 0.0..=1.0f64), 16),
        ) {
            let r = x.pow(y);
            assert_sane(r, &|| format!("pow({x:?}, {y:?})"));
            for (u, v) in us {
                let (a, b) = (point_in(x, u), point_in(y, v));
                assert_in(r, a.powf(b), 0.0, &|| format!("pow({x:?}, {y:?}) at ({a:e}, {b:e})"));
            }
            for a in samples(x, 4) {
                assert_in(r, a.powf(y.lo()), 0.0, &|| format!("pow({x:?}, {y:?}) at ({a:e}, lo)"));
                assert_in(r, a.powf(y.hi()), 0.0, &|| format!("pow({x:?}, {y:?}) at ({a:e}, hi)"));
            }
        }
    }

    const OD: Decoration = Decoration::OutsideDomain;
}
