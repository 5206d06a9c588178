//! `+ - * /` and unary `-`: [`Interval`] with `Interval`, `f32` and `f64` on
//! either side, and the compound assignments.
//!
//! Every endpoint is computed in round-to-nearest and stepped one float
//! outward (the branch-free equivalents of `crate::round::down`/`up` in
//! `bound`), except results that are known to be exact zeros. Lower
//! endpoints are never `+inf` and upper ones never `-inf`, which is what
//! keeps `inf - inf` out of every sum below.
//!
//! A scalar operand is a point; a non-finite one is lifted as described in
//! the [`interval`](super) module docs (`+inf` stands for the reals above
//! `f64::MAX`, NaN for the entire line decorated `OutsideDomain`).
//!
//! ```
//! use affine_core::{Decoration, Interval};
//! let x = Interval::new(1.0, 2.0);
//! let y = Interval::new(-3.0, 4.0);
//! assert!((x * y).contains(-6.0) && (x * y).contains(8.0));
//! assert!((x + 1.0f32).contains(3.0) && (2.0f64 - x).contains(0.0));
//! // Division by a range holding 0 is decorated.
//! assert_eq!((x / y).decoration(), Decoration::OutsideDomain);
//! ```

use core::convert::identity;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use super::bound::{
    down_fin, hi_of, lift, lo_of, quot_hi, quot_lo, sum_hi, sum_lo, up_fin, ENTIRE_OD,
};
use super::{Decoration, Interval};
use crate::counter::{count, Op};

/// `[a, b] + [c, d] = [a + c, b + d]`; each endpoint steps outward only
/// when its sum was inexact ([`sum_lo`], [`sum_hi`]: TwoSum), so exactly
/// representable results stay exact.
#[inline]
pub(super) fn add(x: Interval, y: Interval) -> Interval {
    Interval::raw(sum_lo(x.lo, y.lo), sum_hi(x.hi, y.hi), x.dec.combine(y.dec))
}

/// `[a, b] - [c, d] = [a - d, b - c]` (negation is exact), exact when
/// representable as for [`add`].
#[inline]
pub(super) fn sub(x: Interval, y: Interval) -> Interval {
    Interval::raw(
        sum_lo(x.lo, -y.hi),
        sum_hi(x.hi, -y.lo),
        x.dec.combine(y.dec),
    )
}

/// `-[a, b] = [-b, -a]`, exact.
#[inline]
pub(super) fn neg(x: Interval) -> Interval {
    Interval::raw(-x.hi, -x.lo, x.dec)
}

/// `[a, b] * [c, d]`: the hull of the four endpoint products.
///
/// The product is bilinear, so its extremes over the box are at corners.
/// Rounding is monotone, so the rounded minimum is the minimum of the rounded
/// products and one step down bounds it. Two things leave this fast path for
/// the cold one, which bounds each corner exactly: a non-finite corner (a
/// NaN `0 * inf`, which IEEE 1788 counts as `0 * (arbitrarily large real) =
/// 0`, or an infinite one; the sum of the corners is then not finite, nor
/// when it overflows, which only costs time), and a zero extreme (exact, or
/// an underflow whose sign tells the exact side). So the fast path steps
/// finite non-zero extremes only ([`down_fin`], [`up_fin`]: no infinity
/// test), and compares with plain `<`/`>` (one `minsd`/`maxsd` each), which
/// is right once NaN is excluded. Always inlined: the fast path is a few
/// dozen instructions, and a call (24-byte operands and result through
/// memory) cost a fifth of it.
#[inline(always)]
pub(super) fn mul(x: Interval, y: Interval) -> Interval {
    let (p1, p2, p3, p4) = (x.lo * y.lo, x.lo * y.hi, x.hi * y.lo, x.hi * y.hi);
    let dec = x.dec.combine(y.dec);
    if !((p1 + p2) + (p3 + p4)).is_finite() {
        return Interval::raw(mul_lo_slow(x, y), mul_hi_slow(x, y), dec);
    }
    let min = |a: f64, b: f64| if a < b { a } else { b };
    let max = |a: f64, b: f64| if a > b { a } else { b };
    let m = min(min(p1, p2), min(p3, p4));
    let mm = max(max(p1, p2), max(p3, p4));
    let lo = if m != 0.0 {
        down_fin(m)
    } else {
        mul_lo_slow(x, y)
    };
    let hi = if mm != 0.0 {
        up_fin(mm)
    } else {
        mul_hi_slow(x, y)
    };
    Interval::raw(lo, hi, dec)
}

/// One corner product with IEEE 1788's `0 * inf = 0`.
#[inline]
fn corner_lo(a: f64, b: f64) -> f64 {
    if a == 0.0 || b == 0.0 {
        0.0
    } else {
        lo_of(a * b, false)
    }
}

#[inline]
fn corner_hi(a: f64, b: f64) -> f64 {
    if a == 0.0 || b == 0.0 {
        0.0
    } else {
        hi_of(a * b, false)
    }
}

#[cold]
#[inline(never)]
fn mul_lo_slow(x: Interval, y: Interval) -> f64 {
    corner_lo(x.lo, y.lo)
        .min(corner_lo(x.lo, y.hi))
        .min(corner_lo(x.hi, y.lo).min(corner_lo(x.hi, y.hi)))
}

#[cold]
#[inline(never)]
fn mul_hi_slow(x: Interval, y: Interval) -> f64 {
    corner_hi(x.lo, y.lo)
        .max(corner_hi(x.lo, y.hi))
        .max(corner_hi(x.hi, y.lo).max(corner_hi(x.hi, y.hi)))
}

/// `[a, b] / [c, d]`.
///
/// For `0 < c`: `n / y` is increasing in `n`, and for a fixed `n` decreasing
/// in `y` when `n >= 0`, increasing when `n < 0`. So the minimum is `a / d`
/// if `a >= 0`, else `a / c`; the maximum `b / c` if `b >= 0`, else `b / d`.
/// For `d < 0` the roles mirror. A quotient by an infinite endpoint is its
/// limit 0, and no case divides an infinite numerator by an infinite
/// denominator. A denominator holding 0 goes to [`div_by_zero`].
#[inline]
pub(super) fn div(x: Interval, y: Interval) -> Interval {
    let dec = x.dec.combine(y.dec);
    if y.lo > 0.0 {
        let dl = if x.lo >= 0.0 { y.hi } else { y.lo };
        let dh = if x.hi >= 0.0 { y.lo } else { y.hi };
        Interval::raw(quot_lo(x.lo, dl), quot_hi(x.hi, dh), dec)
    } else if y.hi < 0.0 {
        let dl = if x.hi >= 0.0 { y.hi } else { y.lo };
        let dh = if x.lo >= 0.0 { y.lo } else { y.hi };
        Interval::raw(quot_lo(x.hi, dl), quot_hi(x.lo, dh), dec)
    } else {
        div_by_zero(x, y)
    }
}

/// `x / y` with `0` in `y`: `y = 0` is outside the domain, so the result is
/// always decorated. Over the rest of `y` (IEEE 1788, set-based):
/// - `y = [0, 0]`: nothing is left, the entire line;
/// - `x = [0, 0]`: `0 / y = 0`;
/// - `y = [0, d]`: `x >= 0` gives `[a / d, +inf]`, `x <= 0` gives
///   `[-inf, b / d]`, an `x` on both sides of 0 the entire line;
/// - `y = [c, 0]`: mirrored, `x >= 0` gives `[-inf, a / c]`, `x <= 0`
///   gives `[b / c, +inf]`;
/// - `c < 0 < d`: the two half-lines meet, the entire line.
///
/// `+0` and `-0` are the same real here: the point `y = 0` itself is outside
/// the domain, whatever infinity IEEE 754 divides to there.
#[cold]
#[inline(never)]
pub(super) fn div_by_zero(x: Interval, y: Interval) -> Interval {
    const INF: f64 = f64::INFINITY;
    // Every result is OutsideDomain, the worst decoration, whatever x and y carried.
    let od = Decoration::OutsideDomain;
    if y.lo == 0.0 && y.hi == 0.0 {
        ENTIRE_OD
    } else if x.lo == 0.0 && x.hi == 0.0 {
        Interval::raw(0.0, 0.0, od)
    } else if y.lo == 0.0 {
        if x.lo >= 0.0 {
            Interval::raw(quot_lo(x.lo, y.hi), INF, od)
        } else if x.hi <= 0.0 {
            Interval::raw(-INF, quot_hi(x.hi, y.hi), od)
        } else {
            ENTIRE_OD
        }
    } else if y.hi == 0.0 {
        if x.lo >= 0.0 {
            Interval::raw(-INF, quot_hi(x.lo, y.lo), od)
        } else if x.hi <= 0.0 {
            Interval::raw(quot_lo(x.hi, y.lo), INF, od)
        } else {
            ENTIRE_OD
        }
    } else {
        ENTIRE_OD
    }
}

/// `x + c` for a scalar `c`.
#[inline]
pub(super) fn add_f64(x: Interval, c: f64) -> Interval {
    if c.is_finite() {
        Interval::raw(sum_lo(x.lo, c), sum_hi(x.hi, c), x.dec)
    } else {
        add(x, lift(c))
    }
}

/// `x - c` for a scalar `c`.
#[inline]
pub(super) fn sub_f64(x: Interval, c: f64) -> Interval {
    if c.is_finite() {
        Interval::raw(sum_lo(x.lo, -c), sum_hi(x.hi, -c), x.dec)
    } else {
        sub(x, lift(c))
    }
}

/// `c - x` for a scalar `c`.
#[inline]
pub(super) fn rsub_f64(c: f64, x: Interval) -> Interval {
    if c.is_finite() {
        Interval::raw(sum_lo(c, -x.hi), sum_hi(c, -x.lo), x.dec)
    } else {
        sub(lift(c), x)
    }
}

/// `x * c` for a scalar `c`: `[a c, b c]` for `c > 0`, `[b c, a c]` for
/// `c < 0`, and exactly 0 for `c = 0` (`0 * inf = 0`).
#[inline]
pub(super) fn mul_f64(x: Interval, c: f64) -> Interval {
    if c.is_finite() {
        if c > 0.0 {
            Interval::raw(
                lo_of(x.lo * c, x.lo == 0.0),
                hi_of(x.hi * c, x.hi == 0.0),
                x.dec,
            )
        } else if c < 0.0 {
            Interval::raw(
                lo_of(x.hi * c, x.hi == 0.0),
                hi_of(x.lo * c, x.lo == 0.0),
                x.dec,
            )
        } else {
            Interval::raw(0.0, 0.0, x.dec)
        }
    } else {
        mul(x, lift(c))
    }
}

/// `x / c` for a scalar `c`; `c = 0` gives the entire line, decorated.
#[inline]
pub(super) fn div_f64(x: Interval, c: f64) -> Interval {
    if c.is_finite() && c != 0.0 {
        if c > 0.0 {
            Interval::raw(quot_lo(x.lo, c), quot_hi(x.hi, c), x.dec)
        } else {
            Interval::raw(quot_lo(x.hi, c), quot_hi(x.lo, c), x.dec)
        }
    } else {
        div(x, lift(c))
    }
}

/// `c / x` for a scalar `c`.
#[inline]
pub(super) fn rdiv_f64(c: f64, x: Interval) -> Interval {
    div(lift(c), x)
}

impl Neg for Interval {
    type Output = Interval;
    #[inline]
    fn neg(self) -> Interval {
        count(Op::Interval);
        neg(self)
    }
}

macro_rules! interval_ops {
    ($($Trait:ident $method:ident $Assign:ident $assign:ident => $f:ident;)*) => {$(
        impl $Trait for Interval {
            type Output = Interval;
            #[inline]
            fn $method(self, rhs: Interval) -> Interval {
                count(Op::Interval);
                $f(self, rhs)
            }
        }
        impl $Assign for Interval {
            #[inline]
            fn $assign(&mut self, rhs: Interval) {
                count(Op::Interval);
                *self = $f(*self, rhs);
            }
        }
    )*};
}

interval_ops! {
    Add add AddAssign add_assign => add;
    Sub sub SubAssign sub_assign => sub;
    Mul mul MulAssign mul_assign => mul;
    Div div DivAssign div_assign => div;
}

macro_rules! scalar_ops {
    ($t:ty, $widen:path) => {
        impl Add<$t> for Interval {
            type Output = Interval;
            #[inline]
            fn add(self, c: $t) -> Interval {
                count(Op::Interval);
                add_f64(self, $widen(c))
            }
        }
        impl Add<Interval> for $t {
            type Output = Interval;
            #[inline]
            fn add(self, x: Interval) -> Interval {
                count(Op::Interval);
                add_f64(x, $widen(self))
            }
        }
        impl Sub<$t> for Interval {
            type Output = Interval;
            #[inline]
            fn sub(self, c: $t) -> Interval {
                count(Op::Interval);
                sub_f64(self, $widen(c))
            }
        }
        impl Sub<Interval> for $t {
            type Output = Interval;
            #[inline]
            fn sub(self, x: Interval) -> Interval {
                count(Op::Interval);
                rsub_f64($widen(self), x)
            }
        }
        impl Mul<$t> for Interval {
            type Output = Interval;
            #[inline]
            fn mul(self, c: $t) -> Interval {
                count(Op::Interval);
                mul_f64(self, $widen(c))
            }
        }
        impl Mul<Interval> for $t {
            type Output = Interval;
            #[inline]
            fn mul(self, x: Interval) -> Interval {
                count(Op::Interval);
                mul_f64(x, $widen(self))
            }
        }
        impl Div<$t> for Interval {
            type Output = Interval;
            #[inline]
            fn div(self, c: $t) -> Interval {
                count(Op::Interval);
                div_f64(self, $widen(c))
            }
        }
        impl Div<Interval> for $t {
            type Output = Interval;
            #[inline]
            fn div(self, x: Interval) -> Interval {
                count(Op::Interval);
                rdiv_f64($widen(self), x)
            }
        }
        impl AddAssign<$t> for Interval {
            #[inline]
            fn add_assign(&mut self, c: $t) {
                count(Op::Interval);
                *self = add_f64(*self, $widen(c));
            }
        }
        impl SubAssign<$t> for Interval {
            #[inline]
            fn sub_assign(&mut self, c: $t) {
                count(Op::Interval);
                *self = sub_f64(*self, $widen(c));
            }
        }
        impl MulAssign<$t> for Interval {
            #[inline]
            fn mul_assign(&mut self, c: $t) {
                count(Op::Interval);
                *self = mul_f64(*self, $widen(c));
            }
        }
        impl DivAssign<$t> for Interval {
            #[inline]
            fn div_assign(&mut self, c: $t) {
                count(Op::Interval);
                *self = div_f64(*self, $widen(c));
            }
        }
    };
}

scalar_ops!(f32, f64::from);
scalar_ops!(f64, identity);

#[cfg(test)]
pub(super) mod tests {
    use super::super::testutil::{assert_in, assert_sane, check_binary, point_in, samples, spicy};
    use super::*;
    use proptest::prelude::*;

    const INF: f64 = f64::INFINITY;
    const OD: Decoration = Decoration::OutsideDomain;

    fn iv(a: f64, b: f64) -> Interval {
        Interval::new(a, b)
    }

    #[test]
    fn binary_ops_contain_every_sample() {
        let r = spicy();
        check_binary("add", &r, &r, 10, |x, y| x + y, |a, b| a + b);
        check_binary("sub", &r, &r, 10, |x, y| x - y, |a, b| a - b);
        check_binary("mul", &r, &r, 10, |x, y| x * y, |a, b| a * b);
        check_binary("div", &r, &r, 10, |x, y| x / y, |a, b| a / b);
    }

    #[test]
    fn negation_contains_every_sample() {
        super::super::testutil::check_unary("neg", |x| -x, |a| -a);
    }

    /// Scalar operands on both sides, f32 and f64, finite and not.
    #[test]
    fn scalar_ops_contain_every_sample() {
        let cs = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            3.0,
            -2.5,
            1e-300,
            -1e-300,
            1e300,
            5e-324,
            f64::MAX,
            INF,
            -INF,
            f64::NAN,
        ];
        for x in spicy() {
            for &c in &cs {
                type Case = (&'static str, Interval, fn(f64, f64) -> f64);
                let ops: [Case; 8] = [
                    ("x+c", x + c, |a, c| a + c),
                    ("c+x", c + x, |a, c| c + a),
                    ("x-c", x - c, |a, c| a - c),
                    ("c-x", c - x, |a, c| c - a),
                    ("x*c", x * c, |a, c| a * c),
                    ("c*x", c * x, |a, c| c * a),
                    ("x/c", x / c, |a, c| a / c),
                    ("c/x", c / x, |a, c| c / a),
                ];
                for (name, r, p) in ops {
                    let what = || format!("{name} with x = {x:?}, c = {c:e}");
                    assert_sane(r, &what);
                    for s in samples(x, 20) {
                        // An infinite constant is no real (it is lifted to [MAX, inf]
                        // or [-inf, -MAX]); a NaN one must flag its NaN results.
                        let v = p(s, c);
                        if !c.is_infinite() {
                            assert_in(r, v, 0.0, &|| format!("{} at {s:e}", what()));
                        }
                    }
                }
                let c32 = c as f32;
                let (w, r32) = (f64::from(c32), x * c32 + c32 - c32 / x);
                assert_sane(r32, &|| format!("f32 ops with {x:?}, {c32:e}"));
                if w.is_finite() {
                    for s in samples(x, 10) {
                        assert_in(r32, s * w + w - w / s, 0.0, &|| {
                            format!("x*c+c-c/x at {s:e}, c = {w:e}")
                        });
                    }
                }
            }
        }
    }

    #[test]
    fn compound_assignment_matches_the_operators() {
        let (x, y) = (iv(1.0, 2.0), iv(-3.0, 0.5));
        let mut z = x;
        z += y;
        z -= 1.0f32;
        z *= y;
        z /= 2.0f64;
        assert_eq!(z, (x + y - 1.0f32) * y / 2.0f64);
    }

    #[test]
    fn exact_zeros_stay_exact() {
        assert_eq!((iv(-1.0, 1.0) + iv(1.0, 2.0)).lo(), 0.0);
        assert_eq!((iv(0.0, 1.0) * iv(0.0, 1.0)).lo(), 0.0);
        assert_eq!((iv(0.0, 1.0) / iv(1.0, 3.0)).lo(), 0.0);
        assert_eq!((iv(-1.0, 0.0) * 3.0f64).hi(), 0.0);
        // Exactly representable sums and differences are not widened.
        let d = iv(2.0, 3.0) - iv(2.0, 3.0);
        assert_eq!((d.lo(), d.hi()), (-1.0, 1.0));
        let d = iv(1.0, 2.0) - iv(1.0, 2.0);
        assert_eq!(d.width(), 2.0);
        assert_eq!(iv(0.5, 1.0) + iv(0.25, 2.0), iv(0.75, 3.0));
        assert_eq!(iv(1.0, 2.0) + 1.0f32, iv(2.0, 3.0));
        assert_eq!(3.0f64 - iv(1.0, 2.0), iv(1.0, 2.0));
        assert_eq!(iv(1.0, 2.0) - 0.5f64, iv(0.5, 1.5));
        // An inexact one still steps outward.
        let s = iv(0.1, 0.1) + iv(0.2, 0.2);
        assert!(s.lo() < s.hi() && s.lo().next_up() == s.hi());
        // A product that underflows is bounded away from the wrong side only.
        let p = iv(1e-200, 1e-200) * iv(1e-200, 1e-200);
        assert!(p.lo() == 0.0 && p.hi() > 0.0);
        let n = iv(-1e-200, -1e-200) * iv(1e-200, 1e-200);
        assert!(n.lo() < 0.0 && n.hi() == 0.0);
    }

    #[test]
    fn products_are_tight_to_an_ulp() {
        let p = iv(1.0, 2.0) * iv(3.0, 4.0);
        assert!(p.contains(3.0) && p.contains(8.0));
        assert_eq!((p.lo().next_up(), p.hi().next_down()), (3.0, 8.0));
        let q = iv(-2.0, 3.0) * iv(-5.0, 4.0);
        assert_eq!((q.lo().next_up(), q.hi().next_down()), (-15.0, 12.0));
    }

    #[test]
    fn infinities_never_make_nan() {
        let e = Interval::entire();
        let z = iv(0.0, 0.0);
        assert_eq!(z * e, z);
        assert_eq!(e * z, z);
        assert_eq!(iv(0.0, 1.0) * iv(1.0, INF), iv(0.0, INF));
        assert_eq!(iv(-1.0, 0.0) * iv(1.0, INF), iv(-INF, 0.0));
        assert!((e * e).is_entire() && (e - e).is_entire() && (e + e).is_entire());
        assert!((iv(1.0, INF) - iv(1.0, INF)).is_entire());
        assert_eq!(iv(1.0, INF) / iv(1.0, INF), iv(0.0, INF));
        assert_eq!(iv(-INF, -1.0) * iv(-INF, -1.0), iv(1.0f64.next_down(), INF));
        assert_eq!(z * 0.0, z);
        assert_eq!(e * 0.0f32, z);
        assert!((e / 2.0f64).is_entire());
    }

    #[test]
    fn division_by_ranges_holding_zero() {
        let d = |x: Interval, y: Interval| {
            let r = x / y;
            (r.lo(), r.hi(), r.decoration())
        };
        assert_eq!(d(iv(1.0, 2.0), iv(0.0, 1.0)), (1.0f64.next_down(), INF, OD));
        assert_eq!(
            d(iv(-2.0, -1.0), iv(0.0, 1.0)),
            (-INF, (-1.0f64).next_up(), OD)
        );
        let z = -0.0;
        assert_eq!(
            d(iv(1.0, 2.0), iv(-1.0, 0.0)),
            (-INF, (-1.0f64).next_up(), OD)
        );
        assert_eq!(
            d(iv(-2.0, -1.0), iv(-1.0, 0.0)),
            (1.0f64.next_down(), INF, OD)
        );
        // The sign of a zero endpoint does not matter: both are the real 0.
        assert_eq!(d(iv(1.0, 2.0), iv(-1.0, z)), d(iv(1.0, 2.0), iv(-1.0, 0.0)));
        assert_eq!(d(iv(1.0, 2.0), iv(z, 1.0)), d(iv(1.0, 2.0), iv(0.0, 1.0)));
        assert_eq!(d(iv(0.0, 2.0), iv(0.0, 1.0)), (0.0, INF, OD));
        assert_eq!(d(iv(-1.0, 2.0), iv(0.0, 1.0)), (-INF, INF, OD));
        assert_eq!(d(iv(1.0, 2.0), iv(-1.0, 1.0)), (-INF, INF, OD));
        assert_eq!(d(iv(0.0, 0.0), iv(-1.0, 1.0)), (0.0, 0.0, OD));
        assert_eq!(d(iv(1.0, 2.0), iv(0.0, 0.0)), (-INF, INF, OD));
        assert_eq!(d(iv(1.0, 2.0), iv(-0.0, 0.0)), (-INF, INF, OD));
        assert_eq!((iv(1.0, 2.0) / 0.0f64).decoration(), OD);
        // A divisor away from zero is not decorated.
        assert_eq!(
            (iv(-1.0, 1.0) / iv(2.0, 4.0)).decoration(),
            Decoration::Defined
        );
        let q = iv(-1.0, 1.0) / iv(-4.0, -2.0);
        assert_eq!((q.lo().next_up(), q.hi().next_down()), (-0.5, 0.5));
    }

    #[test]
    fn decorations_propagate() {
        let bad = iv(1.0, 4.0).with_decoration(OD);
        let good = iv(1.0, 2.0);
        for r in [
            bad + good,
            good - bad,
            bad * good,
            good / bad,
            -bad,
            bad + 1.0,
            2.0f32 * bad,
            1.0 / bad,
        ] {
            assert_eq!(r.decoration(), OD);
        }
        assert_eq!(
            (good * good + good / good).decoration(),
            Decoration::Defined
        );
        assert_eq!((good + f64::NAN).decoration(), OD);
    }

    #[test]
    fn one_count_per_operation() {
        let (x, y) = (iv(1.0, 2.0), iv(3.0, 4.0));
        let (_, n) = crate::counter::measure(|| x * y + x / 2.0f32 - -y);
        assert_eq!(n.interval_ops, if crate::counter::ENABLED { 5 } else { 0 });
    }

    /// Not a timing test: a long chain of the hot operations stays sound
    /// and only widens by the rounding it must (one ulp per endpoint per op).
    #[test]
    fn hot_path_chain_stays_sound_and_narrow() {
        assert!(core::mem::size_of::<Interval>() <= 24);
        // x -> c x + 0.25 with c near 1/2 contracts, so the width settles at a
        // few ulps of rounding instead of growing.
        let mut x = Interval::new(0.25, 0.75);
        let mut p = 0.5f64;
        for i in 0..10_000 {
            let c = 0.5 + f64::from(i % 7) * 1e-3;
            x = x * Interval::point(c) + Interval::point(0.125) + x * 0.125f64 - x / 8.0f32;
            p = p * c + 0.125 + p * 0.125 - p / 8.0;
            assert!(x.contains(p));
        }
        assert!(x.width() < 1e-14, "{x:?} around {p}");
    }

    fn arb_f64() -> impl Strategy<Value = f64> {
        prop_oneof![
            3 => -10.0..10.0f64,
            2 => proptest::num::f64::NORMAL | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO,
            1 => prop_oneof![
                Just(0.0), Just(-0.0), Just(1.0), Just(-1.0), Just(INF), Just(-INF),
                Just(f64::MAX), Just(-f64::MAX), Just(5e-324), Just(1e-300), Just(1e300),
            ],
        ]
    }

    pub(in super::super) fn arb_interval() -> impl Strategy<Value = Interval> {
        (arb_f64(), arb_f64()).prop_filter_map("no real in it", |(a, b)| {
            Interval::try_new(a.min(b), a.max(b)).ok()
        })
    }

    proptest! {
        #[test]
        fn binary_ops_are_sound_on_random_intervals(
            x in arb_interval(), y in arb_interval(),
            us in proptest::collection::vec((0.0..=1.0f64, 0.0..=1.0f64), 16),
        ) {
            let rs = [(x + y, 0), (x - y, 1), (x * y, 2), (x / y, 3)];
            for &(r, _) in &rs {
                assert_sane(r, &|| format!("{x:?} op {y:?}"));
            }
            let mut pts: Vec<(f64, f64)> = us.iter().map(|&(u, v)| (point_in(x, u), point_in(y, v))).collect();
            pts.push((point_in(x, 0.0), point_in(y, 1.0)));
            pts.push((point_in(x, 1.0), point_in(y, 0.0)));
            for (a, b) in pts {
                for &(r, k) in &rs {
                    let v = [a + b, a - b, a * b, a / b][k];
                    assert_in(r, v, 0.0, &|| format!("op {k} on {x:?}, {y:?} at ({a:e}, {b:e})"));
                }
            }
        }
    }
}
