//! Outward rounding: the few primitives every rigorous operation is built from.
//!
//! The basic operations `+ - * / sqrt` are correctly rounded to nearest in
//! IEEE 754, so the exact real result lies within one ulp of the computed one:
//! stepping one float down (up) gives a valid lower (upper) bound.
//!
//! The transcendental functions (`exp ln log2 log10 pow sin cos tan asin acos
//! atan atan2`) come from [`crate::correct`], which is correctly rounded too
//! (CORE-MATH): its results are stepped [`CR_ULPS`] = 1 float outward
//! ([`cr_down`], [`cr_up`]), like the basic operations. No bound relies on
//! the platform's libm any more. [`libm_down`] and [`libm_up`] remain for a
//! function `correct` does not cover (none is used today): they assume the
//! libm's error is below [`LIBM_ULPS`] ulps (glibc documents at most one
//! for the functions above) and widen by [`LIBM_ULPS`].

/// How many floats a correctly rounded result ([`crate::correct`]) is widened
/// outward on each side: the exact value is within half an ulp of it.
pub const CR_ULPS: u32 = 1;

/// How many floats a platform libm result is widened outward on each side.
pub const LIBM_ULPS: u32 = 2;

/// A lower bound of the exact value `x` approximates with round-to-nearest error.
#[inline]
pub fn down(x: f64) -> f64 {
    x.next_down()
}

/// An upper bound of the exact value `x` approximates with round-to-nearest error.
#[inline]
pub fn up(x: f64) -> f64 {
    x.next_up()
}

/// [`up`] without `next_up`'s branches and integer moves, for the hot loops of
/// ranges that never reach `-inf` (there it gives NaN where [`up`] gives
/// `-f64::MAX`; `+inf` and NaN stay): `x + (|x| 2^-52 + 2^-1074)` in round to
/// nearest, at most three floats above `x` and never below `next_up(x)`.
///
/// Why: the gap from `x` to the next float above is at most `|x| 2^-52`
/// (`2^-1074` for zero, subnormal and the least normal binade). The step
/// `d = fl(fl(|x| 2^-52) + 2^-1074)` is at least that gap: where the gap is
/// `2^-1074`, adding it (representable) keeps `d` there; elsewhere the gap is
/// a power of two below `|x| 2^-52`, so its rounding cannot fall under it.
/// `x + d` is then at least `next_up(x)`, representable, and rounding to
/// nearest is monotone.
#[inline(always)]
pub fn up_finite(x: f64) -> f64 {
    x + (x.abs() * f64::EPSILON + MIN_SUBNORMAL)
}

/// [`down`] as [`up_finite`] mirrored, for ranges that never reach `+inf`.
#[inline(always)]
pub fn down_finite(x: f64) -> f64 {
    x - (x.abs() * f64::EPSILON + MIN_SUBNORMAL)
}

/// The outward-rounded sums, differences, products and quotients on
/// [`up_finite`] and [`down_finite`], for code whose operands are finite and
/// whose bounds are checked finite before use (an overflow on the way gives
/// an infinity or a NaN, never a finite bound that is too tight). The noise's
/// rigorous interval and the Taylor lines use them.
pub mod finite {
    use super::{down_finite, up_finite};

    /// A lower bound of `a + b`.
    #[inline(always)]
    pub fn add_down(a: f64, b: f64) -> f64 {
        down_finite(a + b)
    }
    /// An upper bound of `a + b`.
    #[inline(always)]
    pub fn add_up(a: f64, b: f64) -> f64 {
        up_finite(a + b)
    }
    /// A lower bound of `a - b`.
    #[inline(always)]
    pub fn sub_down(a: f64, b: f64) -> f64 {
        down_finite(a - b)
    }
    /// An upper bound of `a - b`.
    #[inline(always)]
    pub fn sub_up(a: f64, b: f64) -> f64 {
        up_finite(a - b)
    }
    /// A lower bound of `a * b`.
    #[inline(always)]
    pub fn mul_down(a: f64, b: f64) -> f64 {
        down_finite(a * b)
    }
    /// An upper bound of `a * b`.
    #[inline(always)]
    pub fn mul_up(a: f64, b: f64) -> f64 {
        up_finite(a * b)
    }
    /// A lower bound of `a / b`.
    #[inline(always)]
    pub fn div_down(a: f64, b: f64) -> f64 {
        down_finite(a / b)
    }
    /// An upper bound of `a / b`.
    #[inline(always)]
    pub fn div_up(a: f64, b: f64) -> f64 {
        up_finite(a / b)
    }
}

/// A lower bound of the exact value of a correctly rounded result of
/// [`crate::correct`] (one float down: [`CR_ULPS`]). `+inf` (an overflow)
/// gives `f64::MAX`, `-inf` stays.
#[inline]
pub fn cr_down(x: f64) -> f64 {
    x.next_down()
}

/// An upper bound of the exact value of a correctly rounded result of
/// [`crate::correct`] (one float up: [`CR_ULPS`]).
#[inline]
pub fn cr_up(x: f64) -> f64 {
    x.next_up()
}

/// A lower bound of a platform libm result (widened by [`LIBM_ULPS`]), for a
/// function [`crate::correct`] does not cover.
#[inline]
pub fn libm_down(x: f64) -> f64 {
    x.next_down().next_down()
}

/// An upper bound of a platform libm result (widened by [`LIBM_ULPS`]), for a
/// function [`crate::correct`] does not cover.
#[inline]
pub fn libm_up(x: f64) -> f64 {
    x.next_up().next_up()
}

/// Lower bound of `a + b`.
#[inline]
pub fn add_down(a: f64, b: f64) -> f64 {
    down(a + b)
}
/// Upper bound of `a + b`.
#[inline]
pub fn add_up(a: f64, b: f64) -> f64 {
    up(a + b)
}
/// Lower bound of `a - b`.
#[inline]
pub fn sub_down(a: f64, b: f64) -> f64 {
    down(a - b)
}
/// Upper bound of `a - b`.
#[inline]
pub fn sub_up(a: f64, b: f64) -> f64 {
    up(a - b)
}
/// The rounding error of `a + b`: `s = fl(a + b)` and `e` with `a + b = s + e`
/// exactly (Knuth's TwoSum; valid when `s` is finite).
#[inline]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// Upper bound of `a - b` that is exact whenever the difference is representable
/// (one step up only when the rounded difference fell below the exact one).
#[inline]
pub fn sub_up_tight(a: f64, b: f64) -> f64 {
    let (s, e) = two_sum(a, -b);
    if !s.is_finite() {
        return up(s);
    }
    if e > 0.0 {
        up(s)
    } else {
        s
    }
}

/// Lower bound of `a * b`.
#[inline]
pub fn mul_down(a: f64, b: f64) -> f64 {
    down(a * b)
}
/// Upper bound of `a * b`.
#[inline]
pub fn mul_up(a: f64, b: f64) -> f64 {
    up(a * b)
}
/// Lower bound of `a / b`.
#[inline]
pub fn div_down(a: f64, b: f64) -> f64 {
    down(a / b)
}
/// Upper bound of `a / b`.
#[inline]
pub fn div_up(a: f64, b: f64) -> f64 {
    up(a / b)
}

/// Half an ulp of relative error for round-to-nearest binary64 (`2^-53`).
pub const UNIT_ROUNDOFF: f64 = f64::EPSILON / 2.0;

/// The smallest positive subnormal: the absolute error floor of one rounding
/// (underflow can lose up to this much even when the relative bound fails).
pub const MIN_SUBNORMAL: f64 = f64::from_bits(1);

/// An upper bound on the rounding error of one round-to-nearest operation whose
/// computed result is `r`: `|r| * 2^-53` plus the underflow floor, rounded up.
#[inline]
pub fn rounding_error(r: f64) -> f64 {
    up(r.abs() * UNIT_ROUNDOFF + MIN_SUBNORMAL)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_bracket_the_exact_sum() {
        // 0.1 + 0.2 is not representable; the true value lies between the steps.
        let r = 0.1 + 0.2;
        assert!(add_down(0.1, 0.2) < r && r < add_up(0.1, 0.2));
    }

    #[test]
    fn overflow_keeps_a_valid_lower_bound() {
        assert_eq!(add_down(f64::MAX, f64::MAX), f64::MAX);
        assert_eq!(add_up(f64::MAX, f64::MAX), f64::INFINITY);
    }

    #[test]
    fn tight_difference_is_exact_when_representable() {
        assert_eq!(sub_up_tight(0.0, 0.0), 0.0);
        assert_eq!(sub_up_tight(3.0, 1.0), 2.0);
        // 1 - 1e-17 rounds to 1, which is above the exact difference: no step needed
        assert_eq!(sub_up_tight(1.0, 1e-17), 1.0);
        // 1 + 1e-17 rounds to 1, below the exact sum: one step up
        assert_eq!(sub_up_tight(1.0, -1e-17), 1.0f64.next_up());
        assert_eq!(sub_up_tight(f64::MAX, -f64::MAX), f64::INFINITY);
    }

    #[test]
    fn finite_steps_reach_past_the_next_float_and_stay_close() {
        let mut xs = vec![
            0.0,
            -0.0,
            MIN_SUBNORMAL,
            f64::MIN_POSITIVE,
            f64::MIN_POSITIVE * 0.75,
            f64::MIN_POSITIVE * 2.0,
            1.0,
            0.1,
            3.0,
            2.0f64.powi(-1021),
            2.0f64.powi(-970),
            2.0f64.powi(-1000) * 1.3,
            1e300,
            f64::MAX / 4.0,
        ];
        // Powers of two and their neighbours, where the gap changes.
        for e in -1074..1020 {
            let p = 2.0f64.powi(e);
            xs.extend([p, p.next_up(), p.next_down(), 1.5 * p]);
        }
        let n = xs.len();
        for i in 0..n {
            xs.push(-xs[i]);
        }
        for x in xs {
            let (u, d) = (up_finite(x), down_finite(x));
            assert!(u >= x.next_up(), "up {x:e}: {u:e}");
            assert!(d <= x.next_down(), "down {x:e}: {d:e}");
            assert!(
                u <= x.next_up().next_up().next_up(),
                "up {x:e} too far: {u:e}"
            );
            assert!(
                d >= x.next_down().next_down().next_down(),
                "down {x:e} too far: {d:e}"
            );
        }
        assert_eq!(up_finite(f64::INFINITY), f64::INFINITY);
        assert_eq!(down_finite(f64::NEG_INFINITY), f64::NEG_INFINITY);
        assert!(up_finite(f64::NAN).is_nan());
    }

    #[test]
    fn rounding_error_is_positive_even_at_zero() {
        assert!(rounding_error(0.0) > 0.0);
        assert!(rounding_error(1.0) >= UNIT_ROUNDOFF);
    }
}
