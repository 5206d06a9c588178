//! Piecewise functions: `abs sign floor ceil round fract modulo min max
//! clamp step smoothstep`.
//!
//! The monotone ones (`floor ceil round min max clamp`) map endpoints to
//! endpoints, exactly: `floor` and friends are exact on floats. Where a
//! function jumps inside the range the result is the hull of the pieces
//! (`fract` over a range that spans an integer is `[0, 1]`, `step` over a
//! range that straddles its edge is `[0, 1]`): sound, because the true value
//! is one of the pieces.

use super::arith::mul_f64;
use super::bound::{diff_bounds, hi_of, lift, lo_of, quot_hi, quot_lo, ENTIRE_OD};
use super::Interval;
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
/// Within one integer cell (`floor a = floor b = k`) it is `x - k`, exact for
/// `x >= 0` (Sterbenz), rounded outward otherwise (for negative `x` the
/// difference can round, `-1e-20 + 1` even to 1), and clipped to `[0, 1]`. Across a cell boundary it takes values from
/// 0 up to arbitrarily close to 1: the hull `[0, 1]`.
#[inline]
pub(super) fn fract(x: Interval) -> Interval {
    let k = x.lo.floor();
    if k == x.hi.floor() && k.is_finite() {
        Interval::raw(
            diff_bounds(x.lo, k).0.max(0.0),
            diff_bounds(x.hi, k).1.min(1.0),
            x.dec,
        )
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
        let mk = if pow2 && scaled_exact(k, p) {
            Interval::point(p)
        } else {
            mul_f64(Interval::point(k), m)
        };
        let (lo, hi) = (diff_bounds(x.lo, mk.hi).0, diff_bounds(x.hi, mk.lo).1);
        Interval::raw(lo.max(rlo), hi.min(rhi), x.dec)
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
/// rounding; `inf/inf` (a limit that depends on the path) takes the clamp.
#[inline]
fn ramp(e0: Interval, e1: Interval, x: Interval) -> (f64, f64) {
    // n / d with n, d bounded by exact-where-possible differences; n >= d
    // means t >= 1 (so exactly 1 after the clamp), d = 1 needs no division.
    let nl = diff_bounds(x.lo, e0.hi).0;
    let dh = diff_bounds(e1.hi, e0.hi).1;
    let tl = if nl <= 0.0 {
        0.0
    } else if nl >= dh {
        1.0
    } else if dh == 1.0 {
        nl
    } else {
        quot_lo(nl, dh).min(1.0)
    };
    let nh = diff_bounds(x.hi, e0.lo).1;
    let dl = diff_bounds(e1.lo, e0.lo).0;
    let th = if nh <= 0.0 {
        0.0
    } else if nh >= dl {
        1.0
    } else if dl == 1.0 {
        nh
    } else {
        // f64::min would also skip a NaN quotient, leaving the sound bound 1.
        quot_hi(nh, dl).min(1.0)
    };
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

/// `smoothstep(e0, e1, x)` in RenderMan's test order, as the point types
/// compute it: `0` where `x < e0`, else `1` where `x >= e1`, else the
/// Hermite step `h(t) = 3t^2 - 2t^3` of `t = (x - e0)/(e1 - e0)`.
///
/// - Certain cases first: `x < e0` everywhere gives 0; `x >= e0` and
///   `x >= e1` everywhere give 1.
/// - `e0 < e1` everywhere: this is `h(clamp(t, 0, 1))`, and `h` increases on
///   `[0, 1]`, so the result is `[h(t_lo), h(t_hi)]` over the ramp bounds of
///   [`ramp`].
/// - Otherwise `e0 >= e1` somewhere, where nothing is in between and the
///   result is `step(e0, x)`: the hull `[0, 1]`.
///
/// Defined everywhere (the tests come before the division).
pub(super) fn smoothstep(e0: Interval, e1: Interval, x: Interval) -> Interval {
    let dec = e0.dec.combine(e1.dec).combine(x.dec);
    if x.hi < e0.lo {
        Interval::raw(0.0, 0.0, dec)
    } else if x.lo >= e0.hi && x.lo >= e1.hi {
        Interval::raw(1.0, 1.0, dec)
    } else if e0.hi < e1.lo {
        let (tl, th) = ramp(e0, e1, x);
        Interval::raw(hermite_lo(tl), hermite_hi(th), dec)
    } else {
        Interval::raw(0.0, 1.0, dec)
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

    /// The Hermite step from `e0` to `e1` in RenderMan's test order: `0`
    /// where `x < e0`, else `1` where `x >= e1`, else `3t^2 - 2t^3` with `t =
    /// (x - e0)/(e1 - e0)` (the clamped cubic). When `e0 >= e1` nothing lies
    /// in between and it is `step(e0, x)`, as on points.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let (e0, e1) = (Interval::point(0.0), Interval::point(1.0));
    /// let s = Interval::smoothstep(e0, e1, Interval::new(0.5, 2.0));
    /// assert!(s.contains(0.5) && s.hi() == 1.0 && s.lo() > 0.49);
    /// // Reversed edges: step(e0, x).
    /// assert_eq!(Interval::smoothstep(e1, e0, Interval::new(2.0, 3.0)), Interval::point(1.0));
    /// assert_eq!(Interval::smoothstep(e1, e0, Interval::new(0.5, 2.0)), Interval::new(0.0, 1.0));
    /// ```
    #[inline]
    pub fn smoothstep(e0: Interval, e1: Interval, x: Interval) -> Interval {
        count(Op::Interval);
        smoothstep(e0, e1, x)
    }
}

#[cfg(test)]
mod tests {
    use super::super::testutil::{
        assert_in, assert_sane, check_binary, check_unary, few, samples, spicy, spicy_small,
    };
    use super::*;

    use crate::Decoration;

    const OD: Decoration = Decoration::OutsideDomain;

    fn iv(a: f64, b: f64) -> Interval {
        Interval::new(a, b)
    }

    fn sign_ref(a: f64) -> f64 {
        if a > 0.0 {
            1.0
        } else if a < 0.0 {
            -1.0
        } else {
            0.0
        }
    }

    /// Floor modulo with one rounding: `%` is exact in IEEE 754.
    fn mod_ref(a: f64, m: f64) -> f64 {
        let r = a % m;
        if r != 0.0 && (r < 0.0) != (m < 0.0) {
            r + m
        } else {
            r
        }
    }

    #[test]
    fn unary_ops_contain_every_sample() {
        check_unary("abs", Interval::abs, f64::abs);
        check_unary("sign", Interval::sign, sign_ref);
        check_unary("floor", Interval::floor, f64::floor);
        check_unary("ceil", Interval::ceil, f64::ceil);
        check_unary("round", Interval::round, f64::round);
        check_unary("fract", Interval::fract, |a| a - a.floor());
    }

    #[test]
    fn modulo_contains_every_sample() {
        for m in [
            1.0f32, 0.3, 2.5, 0.125, 1e-3, 7.0, 1e20, -1.0, -0.7, -2.0, 1e-38, -1e-38,
        ] {
            let mw = f64::from(m);
            check_unary(&format!("modulo({m})"), |x| x.modulo(m), |a| mod_ref(a, mw));
        }
        for m in [0.0f32, -0.0, f32::INFINITY, f32::NAN] {
            for x in spicy() {
                let r = x.modulo(m);
                assert!(r.is_entire() && r.decoration() == OD, "modulo({x:?}, {m})");
            }
        }
    }

    #[test]
    fn binary_ops_contain_every_sample() {
        let r = spicy();
        check_binary("min", &r, &r, 8, Interval::min, f64::min);
        check_binary("max", &r, &r, 8, Interval::max, f64::max);
        check_binary("step", &r, &r, 8, Interval::step, |e, x| {
            if x >= e {
                1.0
            } else {
                0.0
            }
        });
    }

    #[test]
    fn clamp_contains_every_sample() {
        let lims = [
            (0.0f32, 1.0f32),
            (-1.0, 1.0),
            (1.0, 0.0),
            (0.5, 0.5),
            (f32::NEG_INFINITY, 0.0),
            (0.0, f32::INFINITY),
        ];
        for (lo, hi) in lims {
            let (l, h) = (f64::from(lo), f64::from(hi));
            check_unary(
                &format!("clamp({lo}, {hi})"),
                |x| x.clamp(lo, hi),
                |a| a.max(l).min(h),
            );
        }
        // NaN limits clamp nothing, as f32::max/min ignore NaN.
        for x in spicy() {
            assert_eq!(x.clamp(f32::NAN, f32::NAN), x);
            assert_eq!(x.clamp(f32::NAN, 1.0), x.min(Interval::point(1.0)));
        }
    }

    #[test]
    fn smoothstep_contains_every_sample() {
        let r = |a: f64, b: f64| Interval::new(a, b);
        let edges = [
            r(0.0, 0.0),
            r(1.0, 1.0),
            r(0.5, 0.5),
            r(-1.0, -1.0),
            r(1e-12, 1e-12),
            r(0.0, 0.1),
            r(0.9, 1.0),
            r(-2.0, -1.0),
            r(0.0, 1.0),
            r(0.5, 2.0),
            r(1e300, 1e300),
            r(f64::NEG_INFINITY, -5.0),
            r(5.0, f64::INFINITY),
        ];
        let xs = spicy();
        // The point types' definition (RenderMan's test order).
        let reference = |e0: f64, e1: f64, x: f64| {
            if x < e0 {
                0.0
            } else if x >= e1 {
                1.0
            } else {
                let t = (x - e0) / (e1 - e0);
                t * t * (3.0 - 2.0 * t)
            }
        };
        for &e0 in &edges {
            for &e1 in &edges {
                for &x in &xs {
                    let s = Interval::smoothstep(e0, e1, x);
                    let what = || format!("smoothstep({e0:?}, {e1:?}, {x:?})");
                    assert_sane(s, &what);
                    assert!(s.lo() >= 0.0 && s.hi() <= 1.0, "{}: {s:?}", what());
                    for a in few(e0) {
                        for b in few(e1) {
                            for c in samples(x, 8) {
                                let v = reference(a, b, c);
                                // The reference rounds about six times.
                                let tol = 16.0 * f64::EPSILON * v.abs();
                                assert_in(s, v, tol, &|| {
                                    format!("{} at ({a:e}, {b:e}, {c:e})", what())
                                });
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn jumps_give_the_hull_of_the_pieces() {
        assert_eq!(iv(0.5, 1.5).fract(), iv(0.0, 1.0));
        assert_eq!(iv(0.5, 1.0).fract(), iv(0.0, 1.0));
        assert_eq!(iv(-0.25, 0.25).modulo(1.0), iv(0.0, 1.0));
        assert_eq!(iv(2.0, 2.5).fract(), iv(0.0, 0.5));
        assert_eq!(iv(-0.75, -0.25).fract(), iv(0.25, 0.75));
        assert_eq!(iv(-0.5, 2.0).floor(), iv(-1.0, 2.0));
        assert_eq!(iv(1.5, 2.5).round(), iv(2.0, 3.0));
        assert_eq!(iv(-2.5, -1.5).round(), iv(-3.0, -2.0));
        assert_eq!(Interval::entire().fract(), iv(0.0, 1.0));
        assert_eq!(Interval::entire().floor(), Interval::entire());
        // A tiny negative x: fract is 1 - 1e-20, which rounds to 1.
        let f = iv(-1e-20, -1e-20).fract();
        assert!(f.contains(1.0) && f.lo() < 1.0 && f.hi() == 1.0);
        // fract and modulo are defined everywhere.
        assert_eq!(iv(-3.0, 3.0).fract().decoration(), Decoration::Defined);
    }

    #[test]
    fn modulo_is_tight_inside_one_period() {
        assert_eq!(iv(5.25, 5.5).modulo(1.0), iv(0.25, 0.5));
        assert_eq!(iv(-1.75, -1.5).modulo(1.0), iv(0.25, 0.5));
        assert_eq!(iv(0.5, 0.75).modulo(-1.0), iv(-0.5, -0.25));
        assert_eq!(iv(4.5, 4.75).modulo(2.0), iv(0.5, 0.75));
        let m = iv(0.35, 0.38).modulo(0.3f32);
        let m3 = f64::from(0.3f32);
        assert!(m.contains(0.35 - m3) && m.contains(0.38 - m3) && m.width() < 0.03 + 1e-15);
        // Huge: an integer, so the result is near 0 (all of [0, 1] is still sound).
        let h = iv(1e300, 1e300).modulo(1.0);
        assert!(h.contains(0.0) && h.lo() == 0.0);
    }

    #[test]
    fn step_is_a_mask() {
        let e = iv(0.5, 0.5);
        assert_eq!(Interval::step(e, iv(0.5, 0.5)), iv(1.0, 1.0));
        assert_eq!(
            Interval::step(e, iv(0.5f64.next_down(), 0.5f64.next_down())),
            iv(0.0, 0.0)
        );
        assert_eq!(Interval::step(iv(0.0, 1.0), iv(0.5, 2.0)), iv(0.0, 1.0));
        assert_eq!(Interval::step(iv(0.0, 1.0), iv(1.0, 2.0)), iv(1.0, 1.0));
        assert_eq!(
            Interval::step(iv(0.0, 1.0), Interval::entire()),
            iv(0.0, 1.0)
        );
    }

    #[test]
    fn smoothstep_is_tight() {
        let (e0, e1) = (iv(0.0, 0.0), iv(1.0, 1.0));
        assert_eq!(Interval::smoothstep(e0, e1, iv(-1.0, 0.0)), iv(0.0, 0.0));
        assert_eq!(Interval::smoothstep(e0, e1, iv(1.0, 5.0)), iv(1.0, 1.0));
        assert_eq!(Interval::smoothstep(e0, e1, iv(-1.0, 2.0)), iv(0.0, 1.0));
        let s = Interval::smoothstep(e0, e1, iv(0.5, 0.5));
        assert!(s.contains(0.5) && s.width() < 1e-15);
        // Reversed or equal edges: step(e0, x), as on points.
        assert_eq!(Interval::smoothstep(e1, e0, iv(0.25, 0.25)), iv(0.0, 0.0));
        assert_eq!(Interval::smoothstep(e1, e0, iv(1.0, 1.0)), iv(1.0, 1.0));
        assert_eq!(Interval::smoothstep(e1, e1, iv(1.0, 2.0)), iv(1.0, 1.0));
        assert_eq!(Interval::smoothstep(e1, e1, iv(0.0, 2.0)), iv(0.0, 1.0));
        // Edges that may cross: the hull, still defined.
        let d = Interval::smoothstep(iv(0.0, 1.0), iv(0.5, 2.0), iv(0.7, 0.7));
        assert_eq!(
            (d.lo(), d.hi(), d.decoration()),
            (0.0, 1.0, Decoration::Defined)
        );
        // Certain cases win even with overlapping edges.
        assert_eq!(
            Interval::smoothstep(iv(0.0, 1.0), iv(0.5, 2.0), iv(-1.0, -0.5)),
            iv(0.0, 0.0)
        );
        assert_eq!(
            Interval::smoothstep(iv(0.0, 1.0), iv(0.5, 2.0), iv(2.0, 3.0)),
            iv(1.0, 1.0)
        );
        assert_eq!(
            Interval::smoothstep(e0, e1, iv(0.2, 0.4)).decoration(),
            Decoration::Defined
        );
    }

    #[test]
    fn sign_and_abs() {
        assert_eq!(iv(-0.0, 0.0).sign(), iv(0.0, 0.0));
        assert_eq!(iv(-2.0, 0.0).sign(), iv(-1.0, 0.0));
        assert_eq!(Interval::entire().abs(), iv(0.0, f64::INFINITY));
        for x in spicy_small() {
            assert!(x.abs().lo() >= 0.0);
        }
    }
}
