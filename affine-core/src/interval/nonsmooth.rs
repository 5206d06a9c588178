//! Piecewise functions: `abs sign floor ceil round fract modulo min max
//! clamp step smoothstep`.
//!
//! The monotone ones (`floor ceil round min max clamp`) map endpoints to
//! endpoints, exactly: `floor` and friends are exact on floats. Where a
//! function jumps inside the range the result is the hull of the pieces
//! (`fract` over a range that spans an integer is `[0, 1]`, `step` over a
//! range that straddles its edge is `[0, 1]`): sound, because the true value
//! is one of the pieces.

use super::arith::{mul_f64, sub};
use super::bound::{hi_of, lift, lo_of, quot_hi, quot_lo, ENTIRE_OD};
use super::{Decoration, Interval};
use crate::counter::{count, Op};

/// `|x|`: `x` for `x >= 0`, `-x` for `x <= 0`, `[0, max(-a, b)]` across 0.
#[inline]
pub(super) fn abs(x: Interval) -> Interval {
    if x.lo >= 0.0 {
        x
    } else if x.hi <= 0.0 {
        Interval::raw(-x.hi, -x.lo, x.dec)
    } else {
        Interval::raw(0.0, (-x.lo).max(x.hi), x.dec)
    }
}

/// `sign`: the hull of the signs taken (`-1`, `0`, `1`).
#[inline]
pub(super) fn sign(x: Interval) -> Interval {
    let s = |v: f64| {
        if v > 0.0 {
            1.0
        } else if v < 0.0 {
            -1.0
        } else {
            0.0
        }
    };
    Interval::raw(s(x.lo), s(x.hi), x.dec)
}

/// `floor`, non-decreasing and exact on floats.
#[inline]
pub(super) fn floor(x: Interval) -> Interval {
    Interval::raw(x.lo.floor(), x.hi.floor(), x.dec)
}

/// `ceil`, non-decreasing and exact on floats.
#[inline]
pub(super) fn ceil(x: Interval) -> Interval {
    Interval::raw(x.lo.ceil(), x.hi.ceil(), x.dec)
}

/// `round` (halves away from zero, `f64::round`), non-decreasing and exact.
#[inline]
pub(super) fn round(x: Interval) -> Interval {
    Interval::raw(x.lo.round(), x.hi.round(), x.dec)
}

/// `fract(x) = x - floor(x)`, in `[0, 1)`.
///
/// Within one integer cell (`floor a = floor b = k`) it is `x - k`, rounded
/// outward (for negative `x` the difference can round, `-1e-20 + 1` even to
/// 1) and clipped to `[0, 1]`. Across a cell boundary it takes values from
/// 0 up to arbitrarily close to 1: the hull `[0, 1]`.
#[inline]
pub(super) fn fract(x: Interval) -> Interval {
    let k = x.lo.floor();
    if k == x.hi.floor() && k.is_finite() {
        Interval::raw(lo_of(x.lo - k, true).max(0.0), hi_of(x.hi - k, true).min(1.0), x.dec)
    } else {
        Interval::raw(0.0, 1.0, x.dec)
    }
}

/// Whether `m` is a normal power of two, so that `v / m` and `v * m` are
/// exact unless they leave the normal range.
#[inline]
fn is_pow2(m: f64) -> bool {
    let a = m.abs();
    a >= f64::MIN_POSITIVE && a.is_finite() && a.to_bits() & ((1u64 << 52) - 1) == 0
}

/// Whether `r`, the rounded `v` scaled by a power of two, is exact.
#[inline]
fn scaled_exact(v: f64, r: f64) -> bool {
    v.is_infinite() || (r == 0.0 && v == 0.0) || (r.is_finite() && r.abs() >= f64::MIN_POSITIVE)
}

/// Floor modulo by a uniform `m`: `x - m floor(x / m)`, in `[0, m)` for
/// `m > 0` and `(m, 0]` for `m < 0`.
///
/// An enclosure `[ql, qh]` of `x / m` (exact when `m` is a power of two) has
/// `floor ql = floor qh = k` only if every `x` has `floor(x/m) = k`; then the
/// result is `x - m k`, rounded outward and clipped to the range. Otherwise
/// `x` spans a multiple of `m` and the result is the hull of the range.
/// `m = 0` (or a non-finite `m`) has no modulo: the entire line, decorated
/// `OutsideDomain` (points give NaN there).
pub(super) fn modulo(x: Interval, m: f64) -> Interval {
    if !(m.is_finite() && m != 0.0) {
        return ENTIRE_OD;
    }
    let (nl, nh) = if m > 0.0 { (x.lo, x.hi) } else { (x.hi, x.lo) };
    let pow2 = is_pow2(m);
    let q = |n: f64, lo: bool| {
        let r = n / m;
        if pow2 && scaled_exact(n, r) {
            r
        } else if lo {
            quot_lo(n, m)
        } else {
            quot_hi(n, m)
        }
    };
    let k = q(nl, true).floor();
    let (rlo, rhi) = if m > 0.0 { (0.0, m) } else { (m, 0.0) };
    if k.is_finite() && k == q(nh, false).floor() {
        let p = k * m;
        let mk = if pow2 && scaled_exact(k, p) { Interval::point(p) } else { mul_f64(Interval::point(k), m) };
        let r = sub(x, mk);
        Interval::raw(r.lo.max(rlo), r.hi.min(rhi), x.dec)
    } else {
        Interval::raw(rlo, rhi, x.dec)
    }
}

/// `min(x, y) = [min(a, c), min(b, d)]`.
#[inline]
pub(super) fn min(x: Interval, y: Interval) -> Interval {
    Interval::raw(x.lo.min(y.lo), x.hi.min(y.hi), x.dec.combine(y.dec))
}

/// `max(x, y) = [max(a, c), max(b, d)]`.
#[inline]
pub(super) fn max(x: Interval, y: Interval) -> Interval {
    Interval::raw(x.lo.max(y.lo), x.hi.max(y.hi), x.dec.combine(y.dec))
}

/// `min(max(x, lo), hi)`, literally (so `lo > hi` gives `hi`, as on points).
/// A NaN limit clamps nothing (like `f32::max(x, NaN) = x`); an infinite one
/// is lifted like any constant.
#[inline]
pub(super) fn clamp(x: Interval, lo: f64, hi: f64) -> Interval {
    let mut r = x;
    if !lo.is_nan() {
        r = max(r, lift(lo));
    }
    if !hi.is_nan() {
        r = min(r, lift(hi));
    }
    r
}

/// `step(edge, x)`: 1 where `x >= edge`. Certainly 1 when `x.lo >= edge.hi`,
/// certainly 0 when `x.hi < edge.lo`, otherwise both: `[0, 1]`.
#[inline]
pub(super) fn step(edge: Interval, x: Interval) -> Interval {
    let dec = edge.dec.combine(x.dec);
    if x.lo >= edge.hi {
        Interval::raw(1.0, 1.0, dec)
    } else if x.hi < edge.lo {
        Interval::raw(0.0, 0.0, dec)
    } else {
        Interval::raw(0.0, 1.0, dec)
    }
}

/// Bounds of the clamped ramp `t = clamp((x - e0)/(e1 - e0), 0, 1)` where
/// `e0 < e1` everywhere. Inside the ramp `dt/dx > 0`, `dt/de0 = (x - e1)/(e1 -
/// e0)^2 <= 0` and `dt/de1 = -(x - e0)/(e1 - e0)^2 <= 0`, and the clamp keeps
/// these signs, so the least `t` is at `(x.lo, e0.hi, e1.hi)` and the
/// greatest at `(x.hi, e0.lo, e1.lo)`. Each is bounded with outward
/// rounding; an undetermined limit (`inf/inf`) falls back to the clamp.
#[inline]
fn ramp(e0: Interval, e1: Interval, x: Interval) -> (f64, f64) {
    let n = lo_of(x.lo - e0.hi, true);
    let tl = if n <= 0.0 { 0.0 } else { quot_lo(n, hi_of(e1.hi - e0.hi, true)).min(1.0) };
    let n = hi_of(x.hi - e0.lo, true);
    // f64::min skips a NaN quotient, leaving the sound bound 1.
    let th = if n <= 0.0 { 0.0 } else { quot_hi(n, lo_of(e1.lo - e0.lo, true)).min(1.0) };
    (tl, th)
}

/// A lower bound of the Hermite step `h(t) = t^2 (3 - 2t)` for `t` in
/// `[0, 1]` (both factors are non-negative, so rounding each down works).
#[inline]
fn hermite_lo(t: f64) -> f64 {
    if t <= 0.0 {
        0.0
    } else if t >= 1.0 {
        1.0
    } else {
        lo_of(lo_of(t * t, false) * lo_of(3.0 - 2.0 * t, false), false).max(0.0)
    }
}

/// An upper bound of `h(t)`; see [`hermite_lo`].
#[inline]
fn hermite_hi(t: f64) -> f64 {
    if t <= 0.0 {
        0.0
    } else if t >= 1.0 {
        1.0
    } else {
        hi_of(hi_of(t * t, false) * hi_of(3.0 - 2.0 * t, false), false).min(1.0)
    }
}

/// `smoothstep(e0, e1, x) = h(clamp((x - e0)/(e1 - e0), 0, 1))`, `h(t) =
/// 3t^2 - 2t^3`, increasing on `[0, 1]`, so the result is `[h(t_lo),
/// h(t_hi)]` over the bounds of the ramp.
///
/// - `e0 < e1` everywhere: the ramp of [`ramp`].
/// - `e0 > e1` everywhere: the formula runs backwards; with `s` the ramp
///   from `e1` to `e0`, `t = 1 - s` and `h(1 - s) = 1 - h(s)`, so the result
///   is `1 - smoothstep(e1, e0, x)`.
/// - `e0` and `e1` overlap, so `e0 = e1` is possible: the formula divides by
///   zero there (points give a NaN or a jump). The result is `[0, 1]`,
///   decorated `OutsideDomain`.
pub(super) fn smoothstep(e0: Interval, e1: Interval, x: Interval) -> Interval {
    let dec = e0.dec.combine(e1.dec).combine(x.dec);
    if e0.hi < e1.lo {
        let (tl, th) = ramp(e0, e1, x);
        Interval::raw(hermite_lo(tl), hermite_hi(th), dec)
    } else if e0.lo > e1.hi {
        let (sl, sh) = ramp(e1, e0, x);
        let (hl, hh) = (hermite_lo(sl), hermite_hi(sh));
        Interval::raw(lo_of(1.0 - hh, true).max(0.0), hi_of(1.0 - hl, true).min(1.0), dec)
    } else {
        Interval::raw(0.0, 1.0, Decoration::OutsideDomain)
    }
}

impl Interval {
    /// Absolute value.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert_eq!(Interval::new(-3.0, 2.0).abs(), Interval::new(0.0, 3.0));
    /// assert_eq!(Interval::new(-3.0, -2.0).abs(), Interval::new(2.0, 3.0));
    /// ```
    #[inline]
    pub fn abs(self) -> Interval {
        count(Op::Interval);
        abs(self)
    }

    /// The sign, `-1`, `0` or `1`, as the hull of those taken.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert_eq!(Interval::new(0.5, 2.0).sign(), Interval::point(1.0));
    /// assert_eq!(Interval::new(0.0, 2.0).sign(), Interval::new(0.0, 1.0));
    /// assert_eq!(Interval::new(-1.0, 2.0).sign(), Interval::new(-1.0, 1.0));
    /// ```
    #[inline]
    pub fn sign(self) -> Interval {
        count(Op::Interval);
        sign(self)
    }

    /// Largest integer not above.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert_eq!(Interval::new(-0.5, 2.0).floor(), Interval::new(-1.0, 2.0));
    /// ```
    #[inline]
    pub fn floor(self) -> Interval {
        count(Op::Interval);
        floor(self)
    }

    /// Smallest integer not below.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert_eq!(Interval::new(-0.5, 2.0).ceil(), Interval::new(0.0, 2.0));
    /// ```
    #[inline]
    pub fn ceil(self) -> Interval {
        count(Op::Interval);
        ceil(self)
    }

    /// Nearest integer, halves away from zero.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert_eq!(Interval::new(-2.5, 2.5).round(), Interval::new(-3.0, 3.0));
    /// assert_eq!(Interval::new(0.2, 0.4).round(), Interval::point(0.0));
    /// ```
    #[inline]
    pub fn round(self) -> Interval {
        count(Op::Interval);
        round(self)
    }

    /// `x - floor(x)`, in `[0, 1)`: `[0, 1]` over a range that spans an integer.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let f = Interval::new(2.25, 2.75).fract();
    /// assert!(f.contains(0.25) && f.contains(0.75) && f.width() < 0.5 + 1e-15);
    /// assert_eq!(Interval::new(0.5, 1.5).fract(), Interval::new(0.0, 1.0));
    /// ```
    #[inline]
    pub fn fract(self) -> Interval {
        count(Op::Interval);
        fract(self)
    }

    /// Floor modulo by a uniform `m`: `x - m floor(x / m)`, in `[0, m)` for
    /// `m > 0`, `(m, 0]` for `m < 0`. Over a range that spans a multiple of
    /// `m` the result is `[0, m]` (or `[m, 0]`). `m = 0` or a non-finite `m`
    /// gives the entire line, decorated `OutsideDomain`.
    ///
    /// ```
    /// use affine_core::{Decoration, Interval};
    /// assert_eq!(Interval::new(5.25, 5.5).modulo(1.0), Interval::new(0.25, 0.5));
    /// assert_eq!(Interval::new(0.5, 1.5).modulo(1.0f32), Interval::new(0.0, 1.0));
    /// let n = Interval::new(0.5, 0.75).modulo(-1.0); // in (-1, 0]
    /// assert_eq!(n, Interval::new(-0.5, -0.25));
    /// assert_eq!(Interval::new(1.0, 2.0).modulo(0.0).decoration(), Decoration::OutsideDomain);
    /// ```
    #[inline]
    pub fn modulo(self, m: impl Into<f64>) -> Interval {
        count(Op::Interval);
        modulo(self, m.into())
    }

    /// The smaller of two values, endpoint by endpoint.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let m = Interval::new(0.0, 3.0).min(Interval::new(1.0, 2.0));
    /// assert_eq!(m, Interval::new(0.0, 2.0));
    /// ```
    #[inline]
    pub fn min(self, other: Interval) -> Interval {
        count(Op::Interval);
        min(self, other)
    }

    /// The larger of two values, endpoint by endpoint.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let m = Interval::new(0.0, 3.0).max(Interval::new(1.0, 2.0));
    /// assert_eq!(m, Interval::new(1.0, 3.0));
    /// ```
    #[inline]
    pub fn max(self, other: Interval) -> Interval {
        count(Op::Interval);
        max(self, other)
    }

    /// `min(max(x, lo), hi)` for uniform limits (so `lo > hi` gives `hi`); a
    /// NaN limit clamps nothing.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert_eq!(Interval::new(-2.0, 0.5).clamp(0.0, 1.0), Interval::new(0.0, 0.5));
    /// assert_eq!(Interval::new(-2.0, 5.0).clamp(0.0f32, 1.0f32), Interval::new(0.0, 1.0));
    /// ```
    #[inline]
    pub fn clamp(self, lo: impl Into<f64>, hi: impl Into<f64>) -> Interval {
        count(Op::Interval);
        clamp(self, lo.into(), hi.into())
    }

    /// The comparison mask `x >= edge`: `[1, 1]` where it certainly holds,
    /// `[0, 0]` where it certainly fails, `[0, 1]` otherwise (RenderMan's
    /// argument order).
    ///
    /// ```
    /// use affine_core::Interval;
    /// let e = Interval::point(0.5);
    /// assert_eq!(Interval::step(e, Interval::new(0.5, 1.0)), Interval::point(1.0));
    /// assert_eq!(Interval::step(e, Interval::new(0.0, 0.25)), Interval::point(0.0));
    /// assert_eq!(Interval::step(e, Interval::new(0.0, 1.0)), Interval::new(0.0, 1.0));
    /// ```
    #[inline]
    pub fn step(edge: Interval, x: Interval) -> Interval {
        count(Op::Interval);
        step(edge, x)
    }

    /// The clamped Hermite step `3t^2 - 2t^3`, `t = clamp((x - e0)/(e1 - e0),
    /// 0, 1)`. Reversed edges (`e0 > e1`) run the ramp backwards, as the
    /// formula does; edges that may coincide give `[0, 1]` decorated
    /// `OutsideDomain`.
    ///
    /// ```
    /// use affine_core::{Decoration, Interval};
    /// let (e0, e1) = (Interval::point(0.0), Interval::point(1.0));
    /// let s = Interval::smoothstep(e0, e1, Interval::new(0.5, 2.0));
    /// assert!(s.contains(0.5) && s.hi() == 1.0 && s.lo() > 0.49);
    /// let r = Interval::smoothstep(e1, e0, Interval::new(-1.0, 0.5));
    /// assert!(r.contains(0.5) && r.hi() == 1.0);
    /// let d = Interval::smoothstep(e0, e0, Interval::point(1.0));
    /// assert_eq!(d.decoration(), Decoration::OutsideDomain);
    /// ```
    #[inline]
    pub fn smoothstep(e0: Interval, e1: Interval, x: Interval) -> Interval {
        count(Op::Interval);
        smoothstep(e0, e1, x)
    }
}
