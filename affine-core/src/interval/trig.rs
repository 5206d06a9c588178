//! Trigonometric functions: `sin cos tan asin acos atan atan2`.
//!
//! `sin`, `cos` and `tan` are monotone between their critical points (the
//! extrema `pi/2 + k pi` of `sin`, `k pi` of `cos`, the poles `pi/2 + k pi` of
//! `tan`). Whether `[a, b]` holds one is decided in units of pi with pi
//! itself only known as `PI_LO < pi < PI_HI`: the enclosure `[a/pi, b/pi]` is
//! widened over both bounds and every rounding, so the test can answer "maybe"
//! for a point that is not there (the result is then wider, still sound) but
//! never "no" for one that is. Without a critical point the bounds are the
//! libm values at the endpoints widened by `LIBM_ULPS`; with one, the extremum
//! (`+-1`) itself. For huge arguments (beyond ~2^53 pi) the test always says
//! "maybe" and the result is `[-1, 1]`.

use super::bound::{HALF_PI_HI, PI_HI, PI_LO, ENTIRE_OD};
use super::{Decoration, Interval};
use crate::counter::{count, Op};
use crate::round::{down, libm_down, libm_up, up};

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
        let s = v.sin();
        (libm_down(s).max(-1.0), libm_up(s).min(1.0))
    }
}

/// `cos` with `[-1, 1]` clipping; `cos(0) = 1` exactly.
#[inline]
fn cos_bounds(v: f64) -> (f64, f64) {
    if v == 0.0 {
        (1.0, 1.0)
    } else {
        let c = v.cos();
        (libm_down(c).max(-1.0), libm_up(c).min(1.0))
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
    let lo = if x.lo == 0.0 { 0.0 } else { libm_down(x.lo.tan()) };
    let hi = if x.hi == 0.0 { 0.0 } else { libm_up(x.hi.tan()) };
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
    let Some((a, b, dec)) = clip_unit(x) else { return ENTIRE_OD };
    let lo = if a == 0.0 { 0.0 } else { libm_down(a.asin()).max(-HALF_PI_HI) };
    let hi = if b == 0.0 { 0.0 } else { libm_up(b.asin()).min(HALF_PI_HI) };
    Interval::raw(lo, hi, dec)
}

/// `acos` on `[-1, 1]`: decreasing, values in `[0, pi]`; `acos(1) = 0` exactly.
#[inline]
pub(super) fn acos(x: Interval) -> Interval {
    let Some((a, b, dec)) = clip_unit(x) else { return ENTIRE_OD };
    let lo = if b == 1.0 { 0.0 } else { libm_down(b.acos()).max(0.0) };
    let hi = if a == 1.0 { 0.0 } else { libm_up(a.acos()).min(PI_HI) };
    Interval::raw(lo, hi, dec)
}

/// `atan`: increasing, values in `(-pi/2, pi/2)`, `atan(+-inf) = +-pi/2`.
#[inline]
pub(super) fn atan(x: Interval) -> Interval {
    let lo = if x.lo == 0.0 { 0.0 } else { libm_down(x.lo.atan()).max(-HALF_PI_HI) };
    let hi = if x.hi == 0.0 { 0.0 } else { libm_up(x.hi.atan()).min(HALF_PI_HI) };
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
/// origin is outside the domain: the result is decorated, and a box that is
/// only the origin gives the entire line. A box with the origin on its left
/// edge (`x >= 0`) still sees only the corners other than the origin.
pub(super) fn atan2(y: Interval, x: Interval) -> Interval {
    let dec = y.dec.combine(x.dec);
    let y0 = y.lo <= 0.0 && 0.0 <= y.hi;
    let x0 = x.lo <= 0.0 && 0.0 <= x.hi;
    let full = Interval::raw(-PI_HI, PI_HI, dec);
    let dec = if y0 && x0 {
        if y.lo == 0.0 && y.hi == 0.0 && x.lo == 0.0 && x.hi == 0.0 {
            return ENTIRE_OD;
        }
        if x.lo < 0.0 {
            return full.with_decoration(Decoration::OutsideDomain);
        }
        Decoration::OutsideDomain
    } else if y0 && x.hi < 0.0 {
        return full;
    } else {
        dec
    };
    // Here no corner has y = 0 with x < 0 (that needs y0 and x.lo < 0), so
    // the sign of a zero y never selects -pi.
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for (cy, cx) in [(y.lo, x.lo), (y.lo, x.hi), (y.hi, x.lo), (y.hi, x.hi)] {
        if cy == 0.0 && cx == 0.0 {
            continue;
        }
        if cy == 0.0 && cx > 0.0 {
            lo = lo.min(0.0);
            hi = hi.max(0.0);
        } else {
            let r = cy.atan2(cx);
            lo = lo.min(libm_down(r).max(-PI_HI));
            hi = hi.max(libm_up(r).min(PI_HI));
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
    /// one holding the origin is decorated `OutsideDomain`.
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
    /// assert!(o.contains(FRAC_PI_2) && o.contains(-FRAC_PI_2) && o.hi() < 1.571);
    /// ```
    #[inline]
    pub fn atan2(self, x: Interval) -> Interval {
        count(Op::Interval);
        atan2(self, x)
    }
}
