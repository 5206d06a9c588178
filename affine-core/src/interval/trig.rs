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
//! the test gets coarse from `|x| ~ 1e14` (a range within ~0.1 of a critical
//! point counts as holding it) and for huge arguments (beyond ~2^53 pi)
//! always says "maybe": the result is then `[-1, 1]`.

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
    let Some((al, bh)) = in_pi_units(x) else {
        return Interval::raw(-1.0, 1.0, x.dec);
    };
    let has_max = may_hold(al, bh, max_off, 2.0);
    let has_min = may_hold(al, bh, max_off + 1.0, 2.0);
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
    let ok = x.lo.is_finite() && x.hi.is_finite() && x.hi - x.lo < PI_LO;
    if !ok {
        return ENTIRE_OD;
    }
    let (al, bh) = (div_pi(x.lo).0, div_pi(x.hi).1);
    if may_hold(al, bh, 0.5, 1.0) {
        return ENTIRE_OD;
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
/// Away from the origin and from the branch cut (the half-line `y = 0,
/// x < 0`, where the angle jumps from `pi` to `-pi`), the angle is continuous
/// on the box and the box is convex and misses the origin, so it sees an arc
/// shorter than pi whose ends are at corners (as limits when a coordinate is
/// infinite, which libm's `atan2(y, +-inf)` and `atan2(+-inf, x)` give): the
/// hull of the corner angles. A box that touches the cut gives `[-pi, pi]`
/// (both sides of the jump; `-0.0` points give `-pi` in IEEE 754). The
/// origin is outside the domain: a box holding it gives `[-pi, pi]`,
/// decorated (which also holds the `0`, `pi` or `-pi` libm returns there),
/// and a box that is only the origin gives the entire line.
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
    } else if y0 && x.hi < 0.0 {
        return full;
    }
    // Here no corner has y = 0 with x <= 0, so the sign of a zero y never
    // selects -pi, and no corner is the origin.
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for (cy, cx) in [(y.lo, x.lo), (y.lo, x.hi), (y.hi, x.lo), (y.hi, x.hi)] {
        if cy == 0.0 {
            lo = lo.min(0.0);
            hi = hi.max(0.0);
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
    /// A box touching the branch cut (`self = 0`, `x < 0`) gives `[-pi, pi]`;
    /// so does one holding the origin, decorated `OutsideDomain`.
    ///
    /// ```
    /// use affine_core::{Decoration, Interval};
    /// use std::f64::consts::{FRAC_PI_2, PI};
    /// let q1 = Interval::new(0.0, 1.0).atan2(Interval::new(1.0, 2.0));
    /// assert_eq!(q1.lo(), 0.0);
    /// assert!(q1.contains(1f64.atan2(1.0)) && q1.hi() < FRAC_PI_2);
    /// let cut = Interval::new(-1.0, 1.0).atan2(Interval::new(-2.0, -1.0));
    /// assert!(cut.contains(PI) && cut.contains(-PI));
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
        // reference, which the result must flag.
        let p = |y: f64, x: f64| {
            if y == 0.0 && x == 0.0 {
                f64::NAN
            } else {
                y.atan2(x)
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
        assert_eq!(iv(1e300, 1e300).sin(), iv(-1.0, 1.0));
        assert_eq!(Interval::entire().cos(), iv(-1.0, 1.0));
        // 1e12 is still resolved: a point gives a tight enclosure.
        let f = iv(1e12, 1e12).sin();
        assert!(f.width() < 1e-15 && f.contains(1e12f64.sin()), "{f:?}");
        assert_eq!(iv(0.0, 1.0).sin().decoration(), Decoration::Defined);
    }

    #[test]
    fn tangent_poles() {
        let t = iv(1.0, 2.0).tan();
        assert!(t.is_entire() && t.decoration() == OD);
        let t = iv(-1.0, 1.0).tan();
        assert!(
            t.is_bounded() && t.contains(1.0f64.tan()) && t.decoration() == Decoration::Defined
        );
        // The f64 nearest pi/2 is below it: its tangent is finite, but the
        // test cannot tell it from the pole: conservative, entire.
        assert!(iv(FRAC_PI_2, FRAC_PI_2).tan().is_entire());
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
        let r = q(iv(0.0, 1.0), iv(-2.0, -1.0));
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
                    assert_in(r, b.atan2(a), 0.0, &|| format!("atan2({y:?}, {x:?}) at ({b:e}, {a:e})"));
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
