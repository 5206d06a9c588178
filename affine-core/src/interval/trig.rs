//! Trigonometric functions: `sin cos tan asin acos atan atan2`.
//!
//! `sin`, `cos` and `tan` are monotone between their critical points (the
//! extrema `pi/2 + k pi` of `sin`, `k pi` of `cos`, the poles `pi/2 + k pi` of
//! `tan`). Whether `[a, b]` holds one is decided in units of pi with pi
//! itself only known as `PI_LO < pi < PI_HI`: the enclosure `[a/pi, b/pi]` is
//! widened over both bounds and every rounding, so the test can answer "maybe"
//! for a point that is not there (the result is then wider, still sound) but
//! never "no" for one that is. Without a critical point the bounds are the
//! correctly rounded values ([`crate::correct`]) at the endpoints stepped one
//! float outward; with one, the extremum
//! (`+-1`) itself. The enclosure of `x/pi` is about `6e-16 |x/pi|` wide, so
//! this coarse test says "maybe" for an endpoint within that of a critical
//! point; for endpoints up to [`EXACT_LIMIT`] in magnitude a "maybe" is then
//! settled by comparing each endpoint with the candidate points `m pi`
//! through a triple-double pi ([`cmp_with_pi_multiple`], about 2^-100
//! relative), so that e.g. `tan` of the float nearest `pi/2` (below it) is
//! the finite value it is and not the entire line. Beyond that limit the
//! coarse test stands: from `|x| ~ 1e14` a range within ~0.1 of a critical
//! point counts as holding it, and for huge arguments (beyond ~2^53 pi) it
//! always says "maybe": the result is then `[-1, 1]`. A point input needs no
//! test at all: its result is the value there, at any magnitude.

use super::bound::{ENTIRE_OD, HALF_PI_HI, PI_HI, PI_LO};
use super::{Decoration, Interval};
use crate::correct;
use crate::counter::{count, Op};
use crate::round::{cr_down, cr_up, down, up};

/// Bounds of `v / pi` for a finite `v`, over `pi` in `[PI_LO, PI_HI]`.
#[inline]
fn div_pi(v: f64) -> (f64, f64) {
    if v >= 0.0 {
        (down(v / PI_HI), up(v / PI_LO))
    } else {
        (down(v / PI_LO), up(v / PI_HI))
    }
}

/// Whether `[lo, hi]` (in units of pi, already widened) may hold a point
/// `off + period * k` for an integer `k`: `ceil((lo - off)/period) <=
/// floor((hi - off)/period)`, each step rounded outward so that the test
/// errs only towards "yes".
#[inline]
fn may_hold(lo: f64, hi: f64, off: f64, period: f64) -> bool {
    let kmin = down(down(lo - off) / period).ceil();
    let kmax = up(up(hi - off) / period).floor();
    kmin <= kmax
}

/// How far from 0 the exact critical-point test ([`cmp_with_pi_multiple`])
/// is used: the candidates `m` then stay below 2^30, where its error bound
/// holds with a wide margin.
const EXACT_LIMIT: f64 = 1e9;

/// pi as a sum of three floats: `pi = PI_0 + PI_1 + PI_2 + d`, `|d| < 2^-162`
/// (`PI_0` is [`PI_LO`]; each term is the float nearest to what is left).
const PI_0: f64 = PI_LO;
const PI_1: f64 = f64::from_bits(0x3CA1_A626_3314_5C07); // 0x1.1a62633145c07p-53
const PI_2: f64 = -f64::from_bits(0x392F_1976_B7ED_8FBC); // -0x1.f1976b7ed8fbcp-109

/// `a * b = p + e` exactly (no overflow or underflow in the uses here).
#[inline]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// The sign of `v - m pi` for a finite `v` and a multiple `m` of 1/2 with
/// `|m| <= 2^30`, or `None` when the two are too close to tell apart
/// (`m pi` is irrational for `m != 0`, so it never equals `v`).
///
/// `m pi = h0 + l0 + h1 + l1 + m PI_2 + m d`, with `m PI_0 = h0 + l0` and
/// `m PI_1 = h1 + l1` exact (TwoProd); `v - h0 = s + e` exactly (TwoSum).
/// So `v - m pi = s + (e - l0 - h1 - l1 - h2) - (m PI_2 - h2) - m d`, with
/// `h2 = fl(m PI_2)`. The five small terms are summed in four roundings
/// (error below `2^-50` of their magnitudes' sum), `m PI_2` is off by at most
/// `2^-53 |h2|` and `|m d| < 2^-132`. The sign of `fl(s + t)` is that of
/// `s + t` (a sum rounds to zero only when it is zero), which is that of
/// `v - m pi` once `|fl(s + t)|` exceeds twice the error bound.
fn cmp_with_pi_multiple(v: f64, m: f64) -> Option<core::cmp::Ordering> {
    use core::cmp::Ordering;
    debug_assert!(v.is_finite() && m.abs() <= (1u64 << 30) as f64 && (2.0 * m).fract() == 0.0);
    if m == 0.0 {
        return v.partial_cmp(&0.0);
    }
    let (h0, l0) = two_prod(m, PI_0);
    let (h1, l1) = two_prod(m, PI_1);
    let h2 = m * PI_2;
    let (s, e) = crate::round::two_sum(v, -h0);
    let t = (((e - l0) - h1) - l1) - h2;
    let small = e.abs() + l0.abs() + h1.abs() + l1.abs() + h2.abs();
    let err = small * (1.0 / (1u64 << 50) as f64)
        + h2.abs() * (1.0 / (1u64 << 53) as f64)
        + 1.0 / (1u64 << 60) as f64 / (1u64 << 60) as f64 / 4096.0; // 2^-132 >= |m d|
    let d = s + t;
    if d > 2.0 * err {
        Some(Ordering::Greater)
    } else if d < -2.0 * err {
        Some(Ordering::Less)
    } else {
        None
    }
}

/// Whether `[lo, hi]` (finite) holds a point `(off + period k) pi` for an
/// integer `k`, decided exactly: `Some(false)` only when none is in it,
/// `None` when an endpoint is too close to a candidate to tell or too far out.
fn holds_exactly(lo: f64, hi: f64, off: f64, period: f64) -> Option<bool> {
    use core::cmp::Ordering;
    if !(lo.abs() <= EXACT_LIMIT && hi.abs() <= EXACT_LIMIT) {
        return None;
    }
    // Every candidate with lo <= m pi <= hi has k in this range (the
    // quotients are accurate to far better than the margin of 1).
    let k0 = ((lo / PI_LO - off) / period).floor() - 1.0;
    let k1 = ((hi / PI_LO - off) / period).ceil() + 1.0;
    let mut k = k0;
    while k <= k1 {
        let m = off + period * k;
        let below_lo = cmp_with_pi_multiple(lo, m)? == Ordering::Greater; // lo > m pi
        let above_hi = cmp_with_pi_multiple(hi, m)? == Ordering::Less; // hi < m pi
        if !below_lo && !above_hi {
            return Some(true);
        }
        k += 1.0;
    }
    Some(false)
}

/// [`may_hold`] on `x`'s enclosure in units of pi (`al`, `bh`), with a
/// "maybe" settled by [`holds_exactly`] where it can.
#[inline]
fn holds(x: Interval, al: f64, bh: f64, off: f64, period: f64) -> bool {
    may_hold(al, bh, off, period) && holds_exactly(x.lo, x.hi, off, period) != Some(false)
}

/// The `[a/pi, b/pi]` enclosure of `x`, or `None` when `x` is unbounded or
/// at least `2 PI_LO` wide (then every critical point may be inside).
#[inline]
fn in_pi_units(x: Interval) -> Option<(f64, f64)> {
    if x.lo.is_finite() && x.hi.is_finite() && x.hi - x.lo < 2.0 * PI_LO {
        Some((div_pi(x.lo).0, div_pi(x.hi).1))
    } else {
        None
    }
}

/// `sin` with `[-1, 1]` clipping; `sin(0) = 0` exactly.
#[inline]
fn sin_bounds(v: f64) -> (f64, f64) {
    if v == 0.0 {
        (0.0, 0.0)
    } else {
        let s = correct::sin(v);
        (cr_down(s).max(-1.0), cr_up(s).min(1.0))
    }
}

/// `cos` with `[-1, 1]` clipping; `cos(0) = 1` exactly.
#[inline]
fn cos_bounds(v: f64) -> (f64, f64) {
    if v == 0.0 {
        (1.0, 1.0)
    } else {
        let c = correct::cos(v);
        (cr_down(c).max(-1.0), cr_up(c).min(1.0))
    }
}

/// The range of a `[-1, 1]`-valued periodic function over `x`, given its
/// maxima at `max_off + 2k` and minima at `max_off + 1 + 2k` (units of pi).
#[inline]
fn periodic(x: Interval, max_off: f64, f: fn(f64) -> (f64, f64)) -> Interval {
    if x.lo == x.hi && x.lo.is_finite() {
        // A point: its value, whatever its magnitude (no extremum to find).
        let (lo, hi) = f(x.lo);
        return Interval::raw(lo, hi, x.dec);
    }
    let Some((al, bh)) = in_pi_units(x) else {
        return Interval::raw(-1.0, 1.0, x.dec);
    };
    let has_max = holds(x, al, bh, max_off, 2.0);
    let has_min = holds(x, al, bh, max_off + 1.0, 2.0);
    if has_max && has_min {
        return Interval::raw(-1.0, 1.0, x.dec);
    }
    let fa = f(x.lo);
    let fb = if x.hi == x.lo { fa } else { f(x.hi) };
    let lo = if has_min { -1.0 } else { fa.0.min(fb.0) };
    let hi = if has_max { 1.0 } else { fa.1.max(fb.1) };
    Interval::raw(lo, hi, x.dec)
}

/// `sin`: maxima at `pi/2 + 2k pi`, minima at `-pi/2 + 2k pi`.
#[inline]
pub(super) fn sin(x: Interval) -> Interval {
    periodic(x, 0.5, sin_bounds)
}

/// `cos`: maxima at `2k pi`, minima at `pi + 2k pi`.
#[inline]
pub(super) fn cos(x: Interval) -> Interval {
    periodic(x, 0.0, cos_bounds)
}

/// `tan`: increasing between its poles at `pi/2 + k pi`. A range that may
/// hold a pole (or is at least pi wide, or unbounded) gives the entire line,
/// decorated: the pole is outside the domain.
#[inline]
pub(super) fn tan(x: Interval) -> Interval {
    // Any width works below (the pole tests count candidates); a range
    // more than pi wide always holds a pole.
    let ok = x.lo.is_finite() && x.hi.is_finite() && x.hi - x.lo < PI_HI;
    if !ok {
        return ENTIRE_OD;
    }
    // No float is a pole, so a point needs no pole test.
    if x.lo != x.hi {
        let (al, bh) = (div_pi(x.lo).0, div_pi(x.hi).1);
        if holds(x, al, bh, 0.5, 1.0) {
            return ENTIRE_OD;
        }
    }
    let lo = if x.lo == 0.0 {
        0.0
    } else {
        cr_down(correct::tan(x.lo))
    };
    let hi = if x.hi == 0.0 {
        0.0
    } else {
        cr_up(correct::tan(x.hi))
    };
    Interval::raw(lo, hi, x.dec)
}

/// `x` clipped to `[-1, 1]`, with the decoration that says whether it had to
/// be; `None` if nothing is left.
#[inline]
fn clip_unit(x: Interval) -> Option<(f64, f64, Decoration)> {
    if x.hi < -1.0 || x.lo > 1.0 {
        None
    } else if x.lo < -1.0 || x.hi > 1.0 {
        Some((x.lo.max(-1.0), x.hi.min(1.0), Decoration::OutsideDomain))
    } else {
        Some((x.lo, x.hi, x.dec))
    }
}

/// `asin` on `[-1, 1]`: increasing, values in `[-pi/2, pi/2]`.
#[inline]
pub(super) fn asin(x: Interval) -> Interval {
    let Some((a, b, dec)) = clip_unit(x) else {
        return ENTIRE_OD;
    };
    let lo = if a == 0.0 {
        0.0
    } else {
        cr_down(correct::asin(a)).max(-HALF_PI_HI)
    };
    let hi = if b == 0.0 {
        0.0
    } else {
        cr_up(correct::asin(b)).min(HALF_PI_HI)
    };
    Interval::raw(lo, hi, dec)
}

/// `acos` on `[-1, 1]`: decreasing, values in `[0, pi]`; `acos(1) = 0` exactly.
#[inline]
pub(super) fn acos(x: Interval) -> Interval {
    let Some((a, b, dec)) = clip_unit(x) else {
        return ENTIRE_OD;
    };
    let lo = if b == 1.0 {
        0.0
    } else {
        cr_down(correct::acos(b)).max(0.0)
    };
    let hi = if a == 1.0 {
        0.0
    } else {
        cr_up(correct::acos(a)).min(PI_HI)
    };
    Interval::raw(lo, hi, dec)
}

/// `atan`: increasing, values in `(-pi/2, pi/2)`, `atan(+-inf) = +-pi/2`.
#[inline]
pub(super) fn atan(x: Interval) -> Interval {
    let lo = if x.lo == 0.0 {
        0.0
    } else {
        cr_down(correct::atan(x.lo)).max(-HALF_PI_HI)
    };
    let hi = if x.hi == 0.0 {
        0.0
    } else {
        cr_up(correct::atan(x.hi)).min(HALF_PI_HI)
    };
    Interval::raw(lo, hi, x.dec)
}

/// `atan2(y, x)`, the angle of `(x, y)` in `(-pi, pi]`.
///
/// The angle is continuous on the plane minus the origin and the branch cut
/// (the half-line `y < 0` side of `y = 0, x < 0`): with `atan2(0, x < 0) =
/// pi` for either zero, as the point types compute it, it is continuous on
/// the closed upper half-plane minus the origin too. A box that misses the
/// origin and does not cross the cut is convex and sees an arc shorter than
/// pi whose ends are at corners (as limits when a coordinate is infinite,
/// which `atan2(y, +-inf)` and `atan2(+-inf, x)` give): the hull of the corner
/// angles (`pi` itself, between `PI_LO` and `PI_HI`, at a corner on the
/// negative x-axis). A box whose `y` range holds values below 0 and 0 itself
/// with `x < 0` touches both sides of the jump: `[-pi, pi]`. The origin is
/// outside the domain: a box holding it gives `[-pi, pi]`, decorated (which
/// also holds the `0` and `pi` the point types return there, and the `-pi`
/// of IEEE 754's `atan2(-0, -0)`), and a box that is only the origin gives the
/// entire line.
pub(super) fn atan2(y: Interval, x: Interval) -> Interval {
    let dec = y.dec.combine(x.dec);
    let y0 = y.lo <= 0.0 && 0.0 <= y.hi;
    let x0 = x.lo <= 0.0 && 0.0 <= x.hi;
    let full = Interval::raw(-PI_HI, PI_HI, dec);
    if y0 && x0 {
        if y.lo == 0.0 && y.hi == 0.0 && x.lo == 0.0 && x.hi == 0.0 {
            return ENTIRE_OD;
        }
        return full.with_decoration(Decoration::OutsideDomain);
    } else if y0 && x.hi < 0.0 && y.lo < 0.0 {
        return full;
    }
    // Here no corner is the origin, and a corner with y = 0 has x > 0
    // (angle 0) or, when y starts at 0, x < 0 (angle pi, from either zero).
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for (cy, cx) in [(y.lo, x.lo), (y.lo, x.hi), (y.hi, x.lo), (y.hi, x.hi)] {
        if cy == 0.0 && cx > 0.0 {
            lo = lo.min(0.0);
            hi = hi.max(0.0);
        } else if cy == 0.0 {
            lo = lo.min(PI_LO);
            hi = hi.max(PI_HI);
        } else {
            let r = correct::atan2(cy, cx);
            lo = lo.min(cr_down(r).max(-PI_HI));
            hi = hi.max(cr_up(r).min(PI_HI));
        }
    }
    Interval::raw(lo, hi, dec)
}

impl Interval {
    /// Sine (radians), in `[-1, 1]`; rigorous about pi's representation.
    ///
    /// ```
    /// use affine_core::Interval;
    /// use std::f64::consts::PI;
    /// let r = Interval::new(0.0, PI).sin();
    /// assert_eq!(r.hi(), 1.0);
    /// assert!(r.lo() <= 0.0 && r.lo() > -1e-15);
    /// assert_eq!(Interval::new(0.0, 7.0).sin(), Interval::new(-1.0, 1.0));
    /// ```
    #[inline]
    pub fn sin(self) -> Interval {
        count(Op::Interval);
        sin(self)
    }

    /// Cosine (radians), in `[-1, 1]`.
    ///
    /// ```
    /// use affine_core::Interval;
    /// use std::f64::consts::PI;
    /// let r = Interval::new(-0.5, PI).cos();
    /// assert_eq!((r.lo(), r.hi()), (-1.0, 1.0));
    /// let m = Interval::new(0.1, 0.2).cos(); // monotone: the endpoint values
    /// assert!(m.contains(0.2f64.cos()) && m.contains(0.1f64.cos()) && m.width() < 0.015);
    /// ```
    #[inline]
    pub fn cos(self) -> Interval {
        count(Op::Interval);
        cos(self)
    }

    /// Tangent (radians); a range that may hold a pole gives the entire line,
    /// decorated `OutsideDomain`.
    ///
    /// ```
    /// use affine_core::{Decoration, Interval};
    /// let r = Interval::new(-0.5, 0.5).tan();
    /// assert!(r.contains(0.5f64.tan()) && r.contains(-(0.5f64.tan())));
    /// let p = Interval::new(1.0, 2.0).tan(); // pi/2 is inside
    /// assert_eq!((p.hi(), p.decoration()), (f64::INFINITY, Decoration::OutsideDomain));
    /// ```
    #[inline]
    pub fn tan(self) -> Interval {
        count(Op::Interval);
        tan(self)
    }

    /// Arc sine; domain `[-1, 1]`: the rest of the input is dropped and the
    /// result decorated.
    ///
    /// ```
    /// use affine_core::{Decoration, Interval};
    /// use std::f64::consts::FRAC_PI_2;
    /// let r = Interval::new(0.0, 2.0).asin();
    /// assert_eq!(r.lo(), 0.0);
    /// assert!(r.contains(FRAC_PI_2) && r.decoration() == Decoration::OutsideDomain);
    /// ```
    #[inline]
    pub fn asin(self) -> Interval {
        count(Op::Interval);
        asin(self)
    }

    /// Arc cosine; domain `[-1, 1]`, values in `[0, pi]`.
    ///
    /// ```
    /// use affine_core::Interval;
    /// use std::f64::consts::PI;
    /// let r = Interval::new(-1.0, 1.0).acos();
    /// assert_eq!(r.lo(), 0.0);
    /// assert!(r.contains(PI) && r.hi() < PI + 1e-15);
    /// ```
    #[inline]
    pub fn acos(self) -> Interval {
        count(Op::Interval);
        acos(self)
    }

    /// Arc tangent, values in `[-pi/2, pi/2]`.
    ///
    /// ```
    /// use affine_core::Interval;
    /// use std::f64::consts::FRAC_PI_4;
    /// let r = Interval::new(0.0, 1.0).atan();
    /// assert_eq!(r.lo(), 0.0);
    /// assert!(r.contains(FRAC_PI_4) && r.hi() < FRAC_PI_4 + 1e-15);
    /// ```
    #[inline]
    pub fn atan(self) -> Interval {
        count(Op::Interval);
        atan(self)
    }

    /// `atan2(self, x)`: the angle of the point `(x, self)`, in `[-pi, pi]`.
    /// A box crossing the branch cut (`self` holding 0 and values below it,
    /// `x < 0`) gives `[-pi, pi]`; one whose `self` starts at 0 ends at `pi`
    /// (`atan2(+-0, x < 0) = pi`, as on the point types); one holding the
    /// origin gives `[-pi, pi]`, decorated `OutsideDomain`.
    ///
    /// ```
    /// use affine_core::{Decoration, Interval};
    /// use std::f64::consts::{FRAC_PI_2, PI};
    /// let q1 = Interval::new(0.0, 1.0).atan2(Interval::new(1.0, 2.0));
    /// assert_eq!(q1.lo(), 0.0);
    /// assert!(q1.contains(1f64.atan2(1.0)) && q1.hi() < FRAC_PI_2);
    /// let cut = Interval::new(-1.0, 1.0).atan2(Interval::new(-2.0, -1.0));
    /// assert!(cut.contains(PI) && cut.contains(-PI));
    /// let up = Interval::new(0.0, 1.0).atan2(Interval::new(-2.0, -1.0));
    /// assert!(up.contains(PI) && up.lo() > 2.0);
    /// let o = Interval::new(-1.0, 1.0).atan2(Interval::new(0.0, 1.0));
    /// assert_eq!(o.decoration(), Decoration::OutsideDomain);
    /// assert!(o.contains(FRAC_PI_2) && o.contains(-FRAC_PI_2) && o.contains(PI));
    /// let q4 = Interval::new(-2.0, -1.0).atan2(Interval::new(-1.0, 1.0));
    /// assert!(q4.contains(-FRAC_PI_2) && q4.lo() > -3.0 * FRAC_PI_2 / 2.0 - 1e-12 && q4.hi() < -0.46);
    /// ```
    #[inline]
    pub fn atan2(self, x: Interval) -> Interval {
        count(Op::Interval);
        atan2(self, x)
    }
}

#[cfg(test)]
mod tests {
    use super::super::testutil::{
        assert_in, assert_sane, check_binary, check_unary, point_in, spicy,
    };
    use super::*;
    use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    use proptest::prelude::*;

    const OD: Decoration = Decoration::OutsideDomain;

    fn iv(a: f64, b: f64) -> Interval {
        Interval::new(a, b)
    }

    /// Extra ranges around the critical points, at several magnitudes.
    fn trig_ranges() -> Vec<Interval> {
        let mut v = spicy();
        for k in [
            -7.0, -3.0, -2.0, -1.0, 1.0, 2.0, 3.0, 4.0, 5.0, 1e3, 1e6, 1e12,
        ] {
            let c = k * FRAC_PI_2;
            for w in [0.0, 1e-15, 1e-9, 1e-3, 0.5, 3.0] {
                v.push(iv(c - w, c + w));
                v.push(iv(c, c + w));
                v.push(iv(c - w, c));
            }
            v.push(iv(c.next_down(), c.next_down()));
            v.push(iv(c.next_up(), c.next_up()));
        }
        v
    }

    fn check_over(name: &str, f: impl Fn(Interval) -> Interval, p: impl Fn(f64) -> f64) {
        for x in trig_ranges() {
            let r = f(x);
            assert_sane(r, &|| format!("{name}({x:?})"));
            for s in super::super::testutil::samples(x, 80) {
                assert_in(r, p(s), 0.0, &|| format!("{name}({x:?}) at {s:e}"));
            }
        }
    }

    #[test]
    fn unary_ops_contain_every_sample() {
        check_unary("sin", Interval::sin, f64::sin);
        check_unary("cos", Interval::cos, f64::cos);
        check_unary("tan", Interval::tan, f64::tan);
        check_unary("asin", Interval::asin, f64::asin);
        check_unary("acos", Interval::acos, f64::acos);
        check_unary("atan", Interval::atan, f64::atan);
        check_over("sin", Interval::sin, f64::sin);
        check_over("cos", Interval::cos, f64::cos);
        check_over("tan", Interval::tan, f64::tan);
    }

    #[test]
    fn atan2_contains_every_sample() {
        let r = spicy();
        // The origin has no angle (libm returns 0 or +-pi there): a NaN
        // reference, which the result must flag. Elsewhere the point types'
        // angle, in (-pi, pi]: -0 is +0.
        let p = |y: f64, x: f64| {
            if y == 0.0 && x == 0.0 {
                f64::NAN
            } else {
                (y + 0.0).atan2(x)
            }
        };
        check_binary("atan2", &r, &r, 10, Interval::atan2, p);
        // And libm's values at the origin are inside too.
        for y in [iv(-1.0, 0.0), iv(0.0, 1.0), iv(-0.0, 0.0)] {
            for x in [iv(-1.0, 0.0), iv(0.0, 1.0), iv(-0.0, 0.0)] {
                let a = y.atan2(x);
                for (sy, sx) in [(0.0, 0.0), (-0.0, 0.0), (0.0, -0.0), (-0.0, -0.0)] {
                    assert!(
                        a.contains(f64::atan2(sy, sx)),
                        "atan2({y:?}, {x:?}) at ({sy}, {sx})"
                    );
                }
            }
        }
    }

    #[test]
    fn sine_and_cosine_are_tight() {
        let s = iv(0.0, PI).sin();
        assert_eq!(s.hi(), 1.0);
        assert!(s.lo() <= 0.0 && s.lo() > -1e-300);
        let c = iv(0.0, 0.0).cos();
        assert_eq!(c, iv(1.0, 1.0));
        assert_eq!(iv(0.0, 0.0).sin(), iv(0.0, 0.0));
        let m = iv(0.1, 0.2).sin();
        assert!(m.width() < 0.2f64.sin() - 0.1f64.sin() + 1e-15);
        // Monotone pieces on both sides of the maximum keep the lower bound.
        let p = iv(1.0, 2.0).sin();
        assert_eq!(p.hi(), 1.0);
        assert!((p.lo() - 1.0f64.sin()).abs() < 1e-15);
        let q = iv(3.0, 3.5).cos();
        assert_eq!(q.lo(), -1.0);
        assert!((q.hi() - 3.5f64.cos()).abs() < 1e-15);
        // Wide or far ranges.
        assert_eq!(iv(0.0, 6.3).sin(), iv(-1.0, 1.0));
        // A point is its value at any magnitude; a huge range is [-1, 1].
        let h = iv(1e300, 1e300).sin();
        assert!(h.contains(1e300f64.sin()) && h.width() < 1e-15, "{h:?}");
        assert_eq!(iv(1e300, 1e300f64.next_up()).sin(), iv(-1.0, 1.0));
        assert_eq!(Interval::entire().cos(), iv(-1.0, 1.0));
        // 1e12 is still resolved: a point gives a tight enclosure.
        let f = iv(1e12, 1e12).sin();
        assert!(f.width() < 1e-15 && f.contains(1e12f64.sin()), "{f:?}");
        assert_eq!(iv(0.0, 1.0).sin().decoration(), Decoration::Defined);
    }

    #[test]
    fn pi_in_three_floats() {
        // The floats nearest pi - PI_0 and pi - PI_0 - PI_1 (computed at 400 bits).
        assert_eq!(PI_1, 1.2246467991473532e-16);
        assert_eq!(PI_2, -2.9947698097183397e-33);
        assert!(PI_1.abs() < PI_0 * f64::EPSILON && PI_2.abs() < PI_1 * f64::EPSILON);
    }

    #[test]
    fn exact_comparison_with_multiples_of_pi() {
        use core::cmp::Ordering::{Greater, Less};
        // The floats around pi/2 and pi lie on known sides of them.
        assert_eq!(cmp_with_pi_multiple(FRAC_PI_2, 0.5), Some(Less));
        assert_eq!(
            cmp_with_pi_multiple(FRAC_PI_2.next_up(), 0.5),
            Some(Greater)
        );
        assert_eq!(cmp_with_pi_multiple(PI, 1.0), Some(Less));
        assert_eq!(cmp_with_pi_multiple(PI.next_up(), 1.0), Some(Greater));
        assert_eq!(cmp_with_pi_multiple(-PI, -1.0), Some(Greater));
        // Far from the multiple: the plain comparison.
        assert_eq!(cmp_with_pi_multiple(1.0, 0.5), Some(Less));
        assert_eq!(cmp_with_pi_multiple(1e9, -3.5), Some(Greater));
        assert_eq!(
            cmp_with_pi_multiple(0.0, 0.0),
            Some(core::cmp::Ordering::Equal)
        );
        // Large multiples: 7e8 pi and the floats around it.
        let m = 7e8;
        let c = m * PI; // within an ulp of m pi
        for v in [
            c.next_down().next_down(),
            c.next_down(),
            c,
            c.next_up(),
            c.next_up().next_up(),
        ] {
            let side = cmp_with_pi_multiple(v, m).expect("decided");
            // pi = PI + PI_1 + ..., so m pi = m PI + m PI_1 + ...: compare v - m PI with m PI_1.
            let (h, l) = two_prod(m, PI_0);
            let (s, e) = crate::round::two_sum(v, -h);
            let gap = (s + (e - l)) - m * PI_1;
            assert_eq!(side, if gap > 0.0 { Greater } else { Less }, "{v:e}");
        }
        // The exact test on ranges: poles of tan at pi/2 + k pi.
        assert_eq!(holds_exactly(0.0, FRAC_PI_2, 0.5, 1.0), Some(false));
        assert_eq!(
            holds_exactly(0.0, FRAC_PI_2.next_up(), 0.5, 1.0),
            Some(true)
        );
        assert_eq!(holds_exactly(-FRAC_PI_2, FRAC_PI_2, 0.5, 1.0), Some(false));
        assert_eq!(holds_exactly(2e9, 2e9 + 1.0, 0.5, 1.0), None);
    }

    #[test]
    fn tangent_poles() {
        let t = iv(1.0, 2.0).tan();
        assert!(t.is_entire() && t.decoration() == OD);
        let t = iv(-1.0, 1.0).tan();
        assert!(
            t.is_bounded() && t.contains(1.0f64.tan()) && t.decoration() == Decoration::Defined
        );
        // The f64 nearest pi/2 is below it: its tangent is finite, and the
        // exact pole test says so (1.633e16, as IEEE 1788's test vectors).
        let t = iv(FRAC_PI_2, FRAC_PI_2).tan();
        assert!(t.is_bounded() && t.contains(1.633123935319537e16) && t.lo() > 1.6e16);
        assert!(iv(0.0, FRAC_PI_2.next_up()).tan().is_entire());
        assert!(iv(-FRAC_PI_2, FRAC_PI_2).tan().is_bounded());
        assert!(iv(2.0, 4.0).tan().is_bounded());
        assert!(iv(0.0, 4.0).tan().is_entire());
    }

    #[test]
    fn inverse_functions_clip_their_domain() {
        let d = |r: Interval| (r.lo(), r.hi(), r.decoration());
        let inf = f64::INFINITY;
        let a = iv(-1.0, 1.0).asin();
        assert!(a.contains(FRAC_PI_2) && a.contains(-FRAC_PI_2) && a.hi() < FRAC_PI_2 + 1e-15);
        assert_eq!(a.decoration(), Decoration::Defined);
        assert_eq!(d(iv(-2.0, -1.5).asin()), (-inf, inf, OD));
        assert_eq!(d(iv(1.5, 2.0).acos()), (-inf, inf, OD));
        let c = iv(0.5, 3.0).acos();
        assert_eq!((c.lo(), c.decoration()), (0.0, OD));
        assert!(c.contains(core::f64::consts::FRAC_PI_3));
        assert_eq!(iv(1.0, 1.0).acos(), iv(0.0, 0.0));
        let t = Interval::entire().atan();
        assert!(t.contains(FRAC_PI_2) && t.contains(-FRAC_PI_2) && t.hi() <= FRAC_PI_2 + 1e-15);
        assert_eq!(iv(0.0, 0.0).atan(), iv(0.0, 0.0));
    }

    #[test]
    fn atan2_quadrants() {
        let q = |y: Interval, x: Interval| y.atan2(x);
        let near = |v: f64, w: f64| (v - w).abs() < 1e-15;
        // Each open quadrant: the corners.
        let r = q(iv(1.0, 2.0), iv(1.0, 2.0));
        assert!(near(r.lo(), 0.5f64.atan()) && near(r.hi(), 2.0f64.atan()));
        let r = q(iv(1.0, 2.0), iv(-2.0, -1.0));
        assert!(near(r.lo(), 2.0f64.atan2(-1.0)) && near(r.hi(), 1.0f64.atan2(-2.0)));
        let r = q(iv(-2.0, -1.0), iv(-2.0, -1.0));
        assert!(near(r.lo(), (-1.0f64).atan2(-2.0)) && near(r.hi(), (-2.0f64).atan2(-1.0)));
        let r = q(iv(-2.0, -1.0), iv(1.0, 2.0));
        assert!(near(r.lo(), (-2.0f64).atan2(1.0)) && near(r.hi(), (-1.0f64).atan2(2.0)));
        // Across the positive x-axis: continuous.
        let r = q(iv(-1.0, 1.0), iv(1.0, 2.0));
        assert!(near(r.lo(), -FRAC_PI_4) && near(r.hi(), FRAC_PI_4));
        // Across the negative x-axis (the cut): [-pi, pi].
        let r = q(iv(-1.0, 1.0), iv(-2.0, -1.0));
        assert!(r.contains(PI) && r.contains(-PI) && r.decoration() == Decoration::Defined);
        let r = q(iv(0.0, 1.0), iv(-2.0, -1.0)); // from above: up to pi
        assert!(r.contains(PI) && r.hi() < PI + 1e-15);
        assert!((r.lo() - 1.0f64.atan2(-1.0)).abs() < 1e-15);
        let r = q(iv(-0.0, 0.0), iv(-2.0, -1.0)); // on the cut: pi alone
        assert!(r.contains(PI) && r.width() < 1e-15);
        let r = q(iv(-1.0, 0.0), iv(-2.0, -1.0)); // both sides of the jump
        assert!(r.contains(PI) && r.contains(-PI));
        // Infinite boxes.
        let r = q(iv(1.0, f64::INFINITY), Interval::entire());
        assert!(r.lo() <= 0.0 && r.hi() >= PI && r.hi() <= PI + 1e-15);
        let r = q(Interval::entire(), iv(1.0, f64::INFINITY));
        assert!(near(r.lo(), -FRAC_PI_2) && near(r.hi(), FRAC_PI_2));
        // The origin.
        assert!(q(iv(0.0, 0.0), iv(0.0, 0.0)).is_entire());
        assert_eq!(q(iv(0.0, 1.0), iv(0.0, 1.0)).decoration(), OD);
    }

    proptest! {
        #[test]
        fn atan2_is_sound_on_random_boxes(
            y in super::super::arith::tests::arb_interval(),
            x in super::super::arith::tests::arb_interval(),
            us in proptest::collection::vec((0.0..=1.0f64, 0.0..=1.0f64), 16),
        ) {
            let r = y.atan2(x);
            assert_sane(r, &|| format!("atan2({y:?}, {x:?})"));
            for (u, v) in us {
                let (b, a) = (point_in(y, u), point_in(x, v));
                if !(a == 0.0 && b == 0.0) {
                    assert_in(r, (b + 0.0).atan2(a), 0.0, &|| format!("atan2({y:?}, {x:?}) at ({b:e}, {a:e})"));
                }
            }
        }

        #[test]
        fn sin_cos_are_sound_on_random_ranges(a in -1e4..1e4f64, w in 0.0..8.0f64, us in proptest::collection::vec(0.0..=1.0f64, 32)) {
            let x = Interval::new(a, a + w);
            let (s, c) = (x.sin(), x.cos());
            for u in us {
                let p = point_in(x, u);
                assert_in(s, p.sin(), 0.0, &|| format!("sin({x:?}) at {p:e}"));
                assert_in(c, p.cos(), 0.0, &|| format!("cos({x:?}) at {p:e}"));
            }
        }
    }
}
