//! Error-free transforms and exact-aware directed rounding.
//!
//! [`crate::round`] steps one float outward after every operation, which is
//! always sound but widens exact results (`0.5 + 0.25`, `x - x`, `1 / 2`).
//! Here the exact rounding error of `+ - * / sqrt` is recovered (Knuth's
//! TwoSum; the FMA residual for `*`, `/` and `sqrt`), so a bound moves one
//! float outward only when the rounding actually went the wrong way. Exact
//! results stay exact; everything else is as tight as one directed rounding.
//!
//! These are used on the cold paths (constructors, bounds, point evaluation of
//! the approximated functions); the hot coefficient loops bound products by
//! `u |p|` instead, which needs no FMA.

/// `f64::next_up` with one branch-free path for every input: `x + 0.0`
/// turns `-0` into `+0`; then, in the integer image of the bits, positive
/// floats step away from zero and negative ones towards it (`(b >> 63) | 1`
/// is `+1` or `-1`), which is the next float up for every finite `x` and for
/// `-inf`, zeros and subnormals included. `+inf` and NaN are returned
/// unchanged (one comparison). Bit for bit the result of `f64::next_up`
/// (test `fast_steps_match_std`), without its separate NaN, infinity and
/// zero branches.
#[inline(always)]
pub(crate) fn up(x: f64) -> f64 {
    let r = x + 0.0;
    let b = r.to_bits() as i64;
    let n = f64::from_bits(b.wrapping_add((b >> 63) | 1) as u64);
    if r < f64::INFINITY {
        n
    } else {
        r
    }
}

/// `f64::next_down`, as `-up(-x)` (the float line is symmetric).
#[inline(always)]
pub(crate) fn down(x: f64) -> f64 {
    -up(-x)
}

/// Upper bound of the exact `a * b`: one step up from the rounded product.
#[inline(always)]
pub(crate) fn mul_up(a: f64, b: f64) -> f64 {
    up(a * b)
}

/// Lower bound of the exact `a * b`: one step down from the rounded product.
#[inline(always)]
pub(crate) fn mul_down(a: f64, b: f64) -> f64 {
    down(a * b)
}

/// Below this magnitude (2^-969) an FMA residual may underflow, so the
/// exact-error tricks are not used and the result is stepped both ways.
const TINY: f64 = 2.004_168_360_008_973e-292;

/// `a + b = s + e` exactly (TwoSum, 6 flops, no branch). With an overflowing
/// `s` the error is NaN, which callers treat as "not finite".
#[inline(always)]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// Lower bound of `a + b`: the rounded sum, stepped down only if it rounded up.
#[inline]
pub(crate) fn add_lo(a: f64, b: f64) -> f64 {
    let (s, e) = two_sum(a, b);
    if e < 0.0 || e.is_nan() {
        down(s)
    } else {
        s
    }
}

/// Upper bound of `a + b`: the rounded sum, stepped up only if it rounded down.
#[inline]
pub(crate) fn add_hi(a: f64, b: f64) -> f64 {
    let (s, e) = two_sum(a, b);
    if e > 0.0 || e.is_nan() {
        up(s)
    } else {
        s
    }
}

/// Lower bound of `a - b`.
#[inline]
pub(crate) fn sub_lo(a: f64, b: f64) -> f64 {
    add_lo(a, -b)
}

/// Upper bound of `a - b`.
#[inline]
pub(crate) fn sub_hi(a: f64, b: f64) -> f64 {
    add_hi(a, -b)
}

/// `[lo, hi]` around the exact `a * b` (the FMA residual gives the sign of
/// the error; a subnormal or overflowing product is stepped both ways).
#[inline]
pub(crate) fn mul_lh(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    // Below 2^-969 the residual may itself underflow and lose its sign.
    if !p.is_finite() || p.abs() < TINY {
        if p == 0.0 && (a == 0.0 || b == 0.0) {
            return (p, p);
        }
        return (down(p), up(p));
    }
    let e = a.mul_add(b, -p); // a*b - p, exact for normal p
    if e > 0.0 {
        (p, up(p))
    } else if e < 0.0 {
        (down(p), p)
    } else {
        (p, p)
    }
}

/// `[lo, hi]` around the exact `a / b` (`b != 0`).
#[inline]
pub(crate) fn div_lh(a: f64, b: f64) -> (f64, f64) {
    let q = a / b;
    // The residual is about 2^-53 |a|: it is exact only while that stays normal.
    if !q.is_finite() || q.abs() < TINY || a.abs() < TINY {
        if q == 0.0 && a == 0.0 {
            return (q, q);
        }
        return (down(q), up(q));
    }
    // r = a - q*b exactly (q is the rounded quotient, so the residual fits).
    let r = -(q.mul_add(b, -a));
    if r == 0.0 {
        (q, q)
    } else if (r > 0.0) == (b > 0.0) {
        // a/b - q = r/b > 0: the exact quotient is above q.
        (q, up(q))
    } else {
        (down(q), q)
    }
}

/// `[lo, hi]` around the exact `sqrt(x)` (`x >= 0`).
#[inline]
pub(crate) fn sqrt_lh(x: f64) -> (f64, f64) {
    let s = x.sqrt();
    if s == 0.0 {
        return (0.0, 0.0);
    }
    if !(1e-140..=1e150).contains(&s) {
        return (down(s).max(0.0), up(s));
    }
    let r = (-s).mul_add(s, x); // x - s^2, exact
    if r > 0.0 {
        (s, up(s))
    } else if r < 0.0 {
        (down(s), s)
    } else {
        (s, s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use test_rng::{Random, XorShift64};

    #[test]
    fn exact_results_are_not_widened() {
        assert_eq!(add_lo(0.5, 0.25), 0.75);
        assert_eq!(add_hi(0.5, 0.25), 0.75);
        assert_eq!(sub_lo(3.0, 3.0), 0.0);
        assert_eq!(mul_lh(3.0, 0.5), (1.5, 1.5));
        assert_eq!(div_lh(1.0, 4.0), (0.25, 0.25));
        assert_eq!(sqrt_lh(9.0), (3.0, 3.0));
    }

    #[test]
    fn inexact_results_are_bracketed() {
        // 0.1 + 0.2: the exact sum of the two floats lies strictly between.
        let (lo, hi) = (add_lo(0.1, 0.2), add_hi(0.1, 0.2));
        assert!(lo < hi && hi == lo.next_up());
        let (lo, hi) = div_lh(1.0, 3.0);
        assert!(lo < hi && 3.0 * lo <= 1.0 && 3.0 * hi >= 1.0);
        // sqrt(2): lo^2 <= 2 <= hi^2 checked with the exact residual.
        let (lo, hi) = sqrt_lh(2.0);
        assert!(lo.mul_add(lo, -2.0) <= 0.0 && hi.mul_add(hi, -2.0) >= 0.0);
        let (lo, hi) = mul_lh(0.1, 0.1);
        assert!(lo < hi);
        assert!(0.1f64.mul_add(0.1, -lo) >= 0.0 && 0.1f64.mul_add(0.1, -hi) <= 0.0);
    }

    #[test]
    fn fast_steps_match_std() {
        let mut vals = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            -0.1,
            f64::MAX,
            -f64::MAX,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            f64::from_bits(1),
            -f64::from_bits(1),
            f64::from_bits(2),
            -f64::from_bits(2),
            f64::MIN_POSITIVE.next_down(),
            -3e-310,
            1e300,
            2.0,
            -2.0,
            0.5,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        let mut r = XorShift64::new(0x9E37_79B9_7F4A_7C15);
        for _ in 0..10_000 {
            let v = f64::from_bits(r.next_u64());
            if !v.is_nan() {
                vals.push(v);
            }
        }
        for v in vals {
            assert_eq!(up(v).to_bits(), v.next_up().to_bits(), "up({v:e})");
            assert_eq!(down(v).to_bits(), v.next_down().to_bits(), "down({v:e})");
        }
        assert!(up(f64::NAN).is_nan() && down(f64::NAN).is_nan());
        assert!(up(-f64::NAN).is_nan() && down(-f64::NAN).is_nan());
    }

    #[test]
    fn two_sum_is_exact() {
        let (s, e) = two_sum(1.0, 1e-30);
        assert_eq!((s, e), (1.0, 1e-30));
        let (s, e) = two_sum(f64::MAX, f64::MAX);
        assert!(s.is_infinite() && e.is_nan());
    }

    #[test]
    fn tiny_and_huge_values_are_bracketed() {
        let t = f64::from_bits(3); // subnormal
        let (lo, hi) = mul_lh(t, 0.5);
        // The exact product is 1.5 ulps of the smallest subnormal.
        assert!(lo <= f64::from_bits(1) && hi >= f64::from_bits(2));
        let (lo, hi) = mul_lh(1e300, 1e300);
        assert!(lo == f64::MAX && hi == f64::INFINITY);
        let (lo, hi) = sqrt_lh(1e-320);
        assert!(lo * lo <= 1e-320 && lo < hi);
    }
}
