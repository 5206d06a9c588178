//! `+ - * /` and unary `-`: [`Interval`] with `Interval`, `f32` and `f64` on
//! either side, and the compound assignments.
//!
//! Every endpoint is computed in round-to-nearest and stepped one float
//! outward (`crate::round::down`/`up`), except results that are known to be
//! exact zeros (see `bound`). Lower endpoints are never `+inf` and upper ones
//! never `-inf`, which is what keeps `inf - inf` out of every sum below.
//!
//! A scalar operand is a point; a non-finite one is lifted as described in
//! the [`Interval`] docs (`+inf` stands for the reals above `f64::MAX`, NaN
//! for the entire line decorated `OutsideDomain`).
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

use super::bound::{hi_of, lift, lo_of, quot_hi, quot_lo, ENTIRE_OD};
use super::{Decoration, Interval};
use crate::counter::{count, Op};
use crate::round::{down, up};

/// `[a, b] + [c, d] = [a + c, b + d]`. A sum that rounds to zero is exact.
#[inline]
pub(super) fn add(x: Interval, y: Interval) -> Interval {
    Interval::raw(lo_of(x.lo + y.lo, true), hi_of(x.hi + y.hi, true), x.dec.combine(y.dec))
}

/// `[a, b] - [c, d] = [a - d, b - c]`.
#[inline]
pub(super) fn sub(x: Interval, y: Interval) -> Interval {
    Interval::raw(lo_of(x.lo - y.hi, true), hi_of(x.hi - y.lo, true), x.dec.combine(y.dec))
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
/// products and one step down bounds it. A corner `0 * inf` is NaN in IEEE
/// 754 but stands for `0 * (arbitrarily large real) = 0` (IEEE 1788);
/// `f64::min`/`max` skip NaN, which is right because such a corner always
/// comes with a `0 * finite` corner or with `+-inf` corners that cover 0. A
/// zero extreme (exact, or an underflow) or an all-NaN set (`[0, 0] *
/// entire`) takes the cold path, which bounds each corner exactly.
#[inline]
pub(super) fn mul(x: Interval, y: Interval) -> Interval {
    let (p1, p2, p3, p4) = (x.lo * y.lo, x.lo * y.hi, x.hi * y.lo, x.hi * y.hi);
    let m = p1.min(p2).min(p3.min(p4));
    let mm = p1.max(p2).max(p3.max(p4));
    // `abs() > 0` is false for zeros and NaN.
    let lo = if m.abs() > 0.0 { down(m) } else { mul_lo_slow(x, y) };
    let hi = if mm.abs() > 0.0 { up(mm) } else { mul_hi_slow(x, y) };
    Interval::raw(lo, hi, x.dec.combine(y.dec))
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
    corner_lo(x.lo, y.lo).min(corner_lo(x.lo, y.hi)).min(corner_lo(x.hi, y.lo).min(corner_lo(x.hi, y.hi)))
}

#[cold]
#[inline(never)]
fn mul_hi_slow(x: Interval, y: Interval) -> f64 {
    corner_hi(x.lo, y.lo).max(corner_hi(x.lo, y.hi)).max(corner_hi(x.hi, y.lo).max(corner_hi(x.hi, y.hi)))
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
        Interval::raw(lo_of(x.lo + c, true), hi_of(x.hi + c, true), x.dec)
    } else {
        add(x, lift(c))
    }
}

/// `x - c` for a scalar `c`.
#[inline]
pub(super) fn sub_f64(x: Interval, c: f64) -> Interval {
    if c.is_finite() {
        Interval::raw(lo_of(x.lo - c, true), hi_of(x.hi - c, true), x.dec)
    } else {
        sub(x, lift(c))
    }
}

/// `c - x` for a scalar `c`.
#[inline]
pub(super) fn rsub_f64(c: f64, x: Interval) -> Interval {
    if c.is_finite() {
        Interval::raw(lo_of(c - x.hi, true), hi_of(c - x.lo, true), x.dec)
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
            Interval::raw(lo_of(x.lo * c, x.lo == 0.0), hi_of(x.hi * c, x.hi == 0.0), x.dec)
        } else if c < 0.0 {
            Interval::raw(lo_of(x.hi * c, x.hi == 0.0), hi_of(x.lo * c, x.lo == 0.0), x.dec)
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
