//! Rounding helpers shared by the interval families: outward bounds of one
//! correctly rounded result that keep exact zeros exact, the bounds of pi,
//! and the lift of a uniform constant.
//!
//! Every basic operation is rounded to nearest, so the exact result lies
//! within one float of the computed `r`: `down(r)` / `up(r)` bound it. A zero
//! result needs care, because stepping it would turn `[0, 1] * [0, 1]` into
//! `[-5e-324, 1]` and make a later `sqrt` report a domain error:
//! - a sum or difference that rounds to zero is exactly zero (sums of floats
//!   are multiples of the smallest subnormal, which is representable);
//! - a product or quotient that rounds to zero either is exactly zero (an
//!   operand is zero, or a divisor is infinite, which stands for the limit)
//!   or underflowed, and then the sign of the rounded zero is the sign of the
//!   exact result (IEEE 754 keeps the sign of an underflowed result), so one
//!   side of zero is still exact and only the other needs the smallest
//!   subnormal.

use super::{Decoration, Interval};
use crate::round::MIN_SUBNORMAL;

/// The largest double below pi (`core::f64::consts::PI` rounds down).
pub(super) const PI_LO: f64 = core::f64::consts::PI;
/// The smallest double above pi.
pub(super) const PI_HI: f64 = f64::from_bits(0x4009_21FB_5444_2D19);
/// An upper bound of pi/2 (halving is exact).
pub(super) const HALF_PI_HI: f64 = PI_HI / 2.0;

/// The entire line, decorated: the result of an input entirely outside the domain.
pub(super) const ENTIRE_OD: Interval = Interval {
    lo: f64::NEG_INFINITY,
    hi: f64::INFINITY,
    dec: Decoration::OutsideDomain,
};

/// `next_up(r)` for a non-zero, non-NaN `r`, branch-free: in the integer
/// image of the bits, one step away from zero for positive `r` and towards
/// it for negative (`(b >> 63) | 1` is `+1` or `-1`); `+inf` stays. Same
/// result as `f64::next_up` (and so `crate::round::up`), without its
/// NaN/zero branches, which the callers have already excluded.
#[inline(always)]
pub(super) fn up_nz(r: f64) -> f64 {
    let b = r.to_bits() as i64;
    let n = f64::from_bits(b.wrapping_add((b >> 63) | 1) as u64);
    if r == f64::INFINITY {
        r
    } else {
        n
    }
}

/// `next_down(r)` for a non-zero, non-NaN `r`; `-inf` stays. See [`up_nz`].
#[inline(always)]
pub(super) fn down_nz(r: f64) -> f64 {
    let b = r.to_bits() as i64;
    let n = f64::from_bits(b.wrapping_sub((b >> 63) | 1) as u64);
    if r == f64::NEG_INFINITY {
        r
    } else {
        n
    }
}

/// `next_up(r)` for a finite non-zero `r` ([`up_nz`] without the `+inf`
/// test; `up_fin(f64::MAX)` is `+inf`, right).
#[inline(always)]
pub(super) fn up_fin(r: f64) -> f64 {
    let b = r.to_bits() as i64;
    f64::from_bits(b.wrapping_add((b >> 63) | 1) as u64)
}

/// `next_down(r)` for a finite non-zero `r`; see [`up_fin`].
#[inline(always)]
pub(super) fn down_fin(r: f64) -> f64 {
    let b = r.to_bits() as i64;
    f64::from_bits(b.wrapping_sub((b >> 63) | 1) as u64)
}

/// A lower bound of the exact value of one rounded `*`, `/` or sum whose
/// rounded result is `r` (not NaN). `exact0`: the exact value is known to be
/// zero when `r` is (an operand was zero, or the operation was a sum).
#[inline]
pub(super) fn lo_of(r: f64, exact0: bool) -> f64 {
    if r != 0.0 {
        down_nz(r)
    } else if exact0 || r.is_sign_positive() {
        0.0
    } else {
        -MIN_SUBNORMAL
    }
}

/// An upper bound of the exact value of one rounded `*`, `/` or sum whose
/// rounded result is `r` (not NaN); see [`lo_of`].
#[inline]
pub(super) fn hi_of(r: f64, exact0: bool) -> f64 {
    if r != 0.0 {
        up_nz(r)
    } else if exact0 || r.is_sign_negative() {
        0.0
    } else {
        MIN_SUBNORMAL
    }
}

/// Lower bound of the exact `a + b` (not `+inf + -inf`), exact whenever the
/// sum is representable: Knuth's TwoSum gives the error `e` of `s = fl(a +
/// b)` exactly (`a + b = s + e`, round to nearest, no overflow), so `s` is
/// already a lower bound when `e >= 0`, and one step down is when `e < 0`.
/// An overflow or an infinite operand makes `e` NaN, which also steps:
/// `down(+inf) = MAX` below an overflowed sum, `-inf` stays. A sum that rounds
/// to zero is exact (`e = 0`), so `down_nz` only ever sees a non-zero `s`.
/// Five flops more than `lo_of(a + b)`, for `[1, 2] - [1, 2] = [-1, 1]`
/// exactly instead of one ulp wider on each side.
#[inline(always)]
pub(super) fn sum_lo(a: f64, b: f64) -> f64 {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    if e >= 0.0 {
        s
    } else {
        down_nz(s)
    }
}

/// Upper bound of the exact `a + b`, exact whenever the sum is representable;
/// see [`sum_lo`].
#[inline(always)]
pub(super) fn sum_hi(a: f64, b: f64) -> f64 {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    if e <= 0.0 {
        s
    } else {
        up_nz(s)
    }
}

/// Lower bound of the exact `n / d` (`d` not zero, not both infinite).
/// A zero quotient is exact when `n` is zero or `d` infinite (the limit).
#[inline]
pub(super) fn quot_lo(n: f64, d: f64) -> f64 {
    lo_of(n / d, n == 0.0 || d.is_infinite())
}

/// Upper bound of the exact `n / d`; see [`quot_lo`].
#[inline]
pub(super) fn quot_hi(n: f64, d: f64) -> f64 {
    hi_of(n / d, n == 0.0 || d.is_infinite())
}

/// Bounds of the exact `a - b`, tight to the rounding direction: Knuth's
/// TwoSum gives the exact error `err` of `s = fl(a - b)` (round to nearest,
/// no overflow), so `err = 0` is exact, `err > 0` means the exact value is
/// above `s`, `err < 0` below. An overflow (or an infinite input) makes
/// `err` NaN and falls back to stepping both ways. Six flops: used off the
/// hot path, where exact differences are the common case (`x - floor(x)`,
/// `x - e0` in smoothstep); the hot `-` steps every non-zero result.
#[inline]
pub(super) fn diff_bounds(a: f64, b: f64) -> (f64, f64) {
    let c = -b;
    let s = a + c;
    let bb = s - a;
    let err = (a - (s - bb)) + (c - bb);
    // err != 0 implies s != 0 (a zero difference is exact).
    if err == 0.0 {
        (s, s)
    } else if err > 0.0 {
        (s, up_nz(s))
    } else if err < 0.0 {
        (down_nz(s), s)
    } else {
        (lo_of(s, true), hi_of(s, true))
    }
}

/// A uniform constant as an interval. A finite `c` is the point `[c, c]`. A
/// non-finite one is not a real number: `+inf` (what an overflow produces)
/// stands for the reals above `f64::MAX`, giving `[MAX, +inf]`, `-inf` gives
/// `[-inf, -MAX]`, and NaN gives the entire line decorated `OutsideDomain`.
#[inline]
pub(super) fn lift(c: f64) -> Interval {
    if c.is_finite() {
        Interval {
            lo: c,
            hi: c,
            dec: Decoration::Defined,
        }
    } else {
        lift_nonfinite(c)
    }
}

#[cold]
fn lift_nonfinite(c: f64) -> Interval {
    if c == f64::INFINITY {
        Interval::raw(f64::MAX, f64::INFINITY, Decoration::Defined)
    } else if c == f64::NEG_INFINITY {
        Interval::raw(f64::NEG_INFINITY, -f64::MAX, Decoration::Defined)
    } else {
        ENTIRE_OD
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pi_bounds_bracket_pi() {
        // pi = 3.14159265358979323846...; PI_LO = 3.141592653589793115..., PI_HI = ...3560...
        assert!(PI_LO < PI_HI && PI_LO.next_up() == PI_HI);
        assert_eq!(format!("{:.20}", PI_LO), "3.14159265358979311600");
        assert_eq!(format!("{:.20}", PI_HI), "3.14159265358979356009");
        assert_eq!(HALF_PI_HI * 2.0, PI_HI);
    }

    #[test]
    fn zero_results_keep_their_exact_side() {
        // 1e-200 * 1e-200 underflows to +0: the exact product is positive.
        let r = 1e-200 * 1e-200;
        assert_eq!(lo_of(r, false), 0.0);
        assert!(hi_of(r, false) > 0.0);
        let r = -1e-200 * 1e-200;
        assert!(lo_of(r, false) < 0.0);
        assert_eq!(hi_of(r, false), 0.0);
        // An exact zero stays exact on both sides.
        assert_eq!((lo_of(0.0, true), hi_of(-0.0, true)), (0.0, 0.0));
        assert_eq!(
            (quot_lo(5.0, f64::INFINITY), quot_hi(-5.0, f64::INFINITY)),
            (0.0, 0.0)
        );
        assert!(quot_hi(1e-300, 1e300) > 0.0);
    }

    #[test]
    fn differences_round_only_the_way_they_must() {
        assert_eq!(diff_bounds(-0.25, -1.0), (0.75, 0.75));
        assert_eq!(diff_bounds(5.5, 5.0), (0.5, 0.5));
        // 1 - 1e-20 rounds up to 1: the exact value is below.
        assert_eq!(diff_bounds(1.0, 1e-20), (1.0f64.next_down(), 1.0));
        let (l, h) = diff_bounds(0.1, -0.2);
        assert!(l < h && l.next_up() == h);
        assert_eq!(diff_bounds(f64::MAX, -f64::MAX), (f64::MAX, f64::INFINITY));
        assert_eq!(
            diff_bounds(f64::NEG_INFINITY, 1.0),
            (f64::NEG_INFINITY, -f64::MAX)
        );
    }

    #[test]
    fn branch_free_steps_match_std() {
        let vals = [
            1.0,
            -1.0,
            0.1,
            -0.1,
            f64::MAX,
            -f64::MAX,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            MIN_SUBNORMAL,
            -MIN_SUBNORMAL,
            2.0 * MIN_SUBNORMAL,
            1e300,
            -3e-310,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        for v in vals {
            assert_eq!(up_nz(v).to_bits(), v.next_up().to_bits(), "up({v:e})");
            assert_eq!(down_nz(v).to_bits(), v.next_down().to_bits(), "down({v:e})");
            if v.is_finite() {
                assert_eq!(up_fin(v).to_bits(), v.next_up().to_bits(), "up({v:e})");
                assert_eq!(
                    down_fin(v).to_bits(),
                    v.next_down().to_bits(),
                    "down({v:e})"
                );
            }
        }
    }

    #[test]
    fn sums_step_only_when_inexact() {
        assert_eq!((sum_lo(1.0, -2.0), sum_hi(2.0, -1.0)), (-1.0, 1.0));
        assert_eq!((sum_lo(0.5, 0.25), sum_hi(0.5, 0.25)), (0.75, 0.75));
        assert_eq!((sum_lo(1.0, -1.0), sum_hi(-1.0, 1.0)), (0.0, 0.0));
        // 0.1 + 0.2 is not a double: the bounds bracket it one ulp apart.
        let (l, h) = (sum_lo(0.1, 0.2), sum_hi(0.1, 0.2));
        assert!(l < h && l.next_up() == h);
        // 1 + 2^-60 rounds down to 1: only the upper bound moves.
        let t = 2f64.powi(-60);
        assert_eq!((sum_lo(1.0, t), sum_hi(1.0, t)), (1.0, 1.0f64.next_up()));
        assert_eq!(
            (sum_lo(1.0, -t), sum_hi(1.0, -t)),
            (1.0f64.next_down(), 1.0)
        );
        // Overflow and infinite operands.
        assert_eq!(sum_lo(f64::MAX, f64::MAX), f64::MAX);
        assert_eq!(sum_hi(f64::MAX, f64::MAX), f64::INFINITY);
        assert_eq!(sum_lo(-f64::MAX, -f64::MAX), f64::NEG_INFINITY);
        assert_eq!(sum_hi(-f64::MAX, -f64::MAX), -f64::MAX);
        assert_eq!(sum_lo(f64::NEG_INFINITY, 1.0), f64::NEG_INFINITY);
        assert_eq!(sum_hi(f64::INFINITY, 1.0), f64::INFINITY);
        assert_eq!(sum_hi(f64::NEG_INFINITY, 1.0), -f64::MAX);
        assert_eq!(sum_lo(f64::INFINITY, -1.0), f64::MAX);
        // Subnormal sums are exact.
        let m = MIN_SUBNORMAL;
        assert_eq!((sum_lo(m, m), sum_hi(m, -3.0 * m)), (2.0 * m, -2.0 * m));
    }

    #[test]
    fn lifted_constants() {
        assert_eq!(lift(2.0), Interval::point(2.0));
        assert_eq!(lift(f64::INFINITY).lo(), f64::MAX);
        assert_eq!(lift(f64::NEG_INFINITY).hi(), -f64::MAX);
        let n = lift(f64::NAN);
        assert!(n.lo() == f64::NEG_INFINITY && n.hi() == f64::INFINITY);
        assert_eq!(n.decoration(), Decoration::OutsideDomain);
    }
}
