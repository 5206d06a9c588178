//! Correctly rounded point values of the transcendental functions, the only
//! source of them in every rigorous operation of this crate.
//!
//! Each function returns the f64 nearest to the exact real result
//! (round-to-nearest, ties to even, correct in every case: no error bound to
//! trust beyond "half an ulp"). The exact value therefore lies strictly
//! between the floats on either side of the result (or is the result), so one
//! step outward ([`round::cr_down`](crate::round::cr_down) and
//! [`round::cr_up`](crate::round::cr_up)) gives valid bounds, at most one
//! float beyond the tight, rounded-outward ones. IEEE 754 special values
//! (C99 Annex F: `exp(-inf) = 0`, `pow(0, -1) = inf`, `pow(-0, -1) = -inf`,
//! `atan2(+-0, -0) = +-pi`, `sin(+-inf) = NaN`, ...) are those of C's libm.
//!
//! # Why CORE-MATH
//! The functions come from the CORE-MATH project (Inria: Sibidanov,
//! Zimmermann, Glondu and others) through the `core-math` crate (its C
//! sources, vendored by `core-math-sys`, compiled by the `cc` crate with the
//! system C compiler; gcc is on every machine of the project and in CI). Its
//! binary64 functions are designed for correct rounding: a fast path with an
//! analysed error bound, a rounding test, and an accurate path whose error is
//! below the distance of the hardest cases to a rounding boundary; the
//! analyses are written down beside the code, parts of them machine-checked
//! (Gappa proofs in `log`; `pow` follows Lauter and Lefèvre's correctly
//! rounded power, published with full proofs), and the hard cases come from
//! worst-case searches (argument reduction of `sin`/`tan` for every exponent,
//! exhaustive searches for `asin`/`acos` on their accurate ranges). The
//! alternative evaluated, `pxfm` (pure Rust, many functions ported from the
//! same algorithms), documents its accuracy as the largest error found
//! against MPFR ("ULP 0.5" for `sin cos tan atan`, "Max found ULP 0.5" for
//! `asin acos`, nothing for `pow`) and claims correct rounding only for `exp
//! log log2 log10 atan2`: for most of the functions needed, a measurement,
//! not a guarantee. Both agreed with a 256-bit mpmath
//! reference on 100 000 random inputs per function (exp log sin cos tan asin acos
//! atan atan2 pow), where glibc was off by one ulp on 24 to 213 of them; the
//! guarantee decided. The cost: a clean build compiles 83 C files (the f32
//! functions too), about 17 s of CPU in debug and 30 s in release (25 s and
//! 46 s of wall time for the crate alone on this project's 2-core machine,
//! `pxfm`: 5 s and 14 s), and `sin`, `tan` take about twice glibc's time,
//! `exp`, `log`, `pow` 1.1 to 1.4 times.
//!
//! `core-math-sys` passes `-march=native` to the C compiler unless the
//! environment variable `TARGET_CPU` names another CPU: a build is tuned to
//! its machine (the results are the same everywhere, correct rounding does not
//! depend on the instructions used).
//!
//! The point types (`f32`, `f64`) keep the platform's libm: they are the fast
//! path, and the enclosures still hold their values wherever the libm is
//! faithful (error below one ulp, as glibc is on every function used here),
//! since a faithful result is one of the two floats around the exact value.

/// `e^x`.
#[inline]
pub fn exp(x: f64) -> f64 {
    core_math::exp(x)
}

/// The natural logarithm (`NaN` below 0, `-inf` at 0).
#[inline]
pub fn ln(x: f64) -> f64 {
    core_math::log(x)
}

/// The base-2 logarithm.
#[inline]
pub fn log2(x: f64) -> f64 {
    core_math::log2(x)
}

/// The base-10 logarithm.
#[inline]
pub fn log10(x: f64) -> f64 {
    core_math::log10(x)
}

/// `x^y` with C's special cases (`x^0 = 1`, `1^y = 1`, `NaN` for a negative
/// `x` and a non-integer `y`, `(-x)^n = +-x^n` for an integer `n`).
#[inline]
pub fn pow(x: f64, y: f64) -> f64 {
    core_math::pow(x, y)
}

/// Sine (radians), correctly rounded for every finite argument (the argument
/// reduction uses as many bits of pi as the largest f64 needs).
#[inline]
pub fn sin(x: f64) -> f64 {
    core_math::sin(x)
}

/// Cosine (radians).
#[inline]
pub fn cos(x: f64) -> f64 {
    core_math::cos(x)
}

/// Sine and cosine of one argument, each correctly rounded (one argument
/// reduction for both: about the cost of one of them).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    core_math::sincos(x)
}

/// Tangent (radians).
#[inline]
pub fn tan(x: f64) -> f64 {
    core_math::tan(x)
}

/// Arc sine, in `[-pi/2, pi/2]` (`NaN` outside `[-1, 1]`).
#[inline]
pub fn asin(x: f64) -> f64 {
    core_math::asin(x)
}

/// Arc cosine, in `[0, pi]` (`NaN` outside `[-1, 1]`).
#[inline]
pub fn acos(x: f64) -> f64 {
    core_math::acos(x)
}

/// Arc tangent, in `[-pi/2, pi/2]`.
#[inline]
pub fn atan(x: f64) -> f64 {
    core_math::atan(x)
}

/// The angle of the point `(x, y)`, in `[-pi, pi]` (C's signed-zero rules).
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    core_math::atan2(y, x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values whose correct rounding is known independently (exact results,
    /// or the float nearest a constant Rust already rounds correctly).
    #[test]
    fn known_values() {
        use core::f64::consts::{E, FRAC_PI_2, FRAC_PI_4, LN_2, PI};
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(exp(1.0), E);
        assert_eq!(ln(2.0), LN_2);
        assert_eq!(ln(1.0), 0.0);
        assert_eq!(log2(1024.0), 10.0);
        assert_eq!(log10(1e22), 22.0);
        assert_eq!(pow(2.0, 10.0), 1024.0);
        assert_eq!(pow(-2.0, 3.0), -8.0);
        assert_eq!(pow(0.0, -1.0), f64::INFINITY);
        assert!(pow(-2.0, 0.5).is_nan());
        assert_eq!(atan(1.0), FRAC_PI_4);
        assert_eq!(asin(1.0), FRAC_PI_2);
        assert_eq!(acos(-1.0), PI);
        assert_eq!(atan2(0.0, -1.0), PI);
        assert_eq!(atan2(-0.0, -1.0), -PI);
        assert_eq!(sin(0.0), 0.0);
        assert_eq!(cos(0.0), 1.0);
        assert!(sin(f64::INFINITY).is_nan() && tan(f64::NAN).is_nan());
    }

    /// The joint sine and cosine are the separate ones, bit for bit (both are
    /// correctly rounded), on small, large and special arguments.
    #[test]
    fn sin_cos_is_sin_and_cos() {
        let mut x = 1.0e-300f64;
        let mut n = 0;
        while x < 1.0e300 {
            for y in [x, -x, x * 1.0000001, 0.5 * x + 0.7] {
                let (s, c) = sin_cos(y);
                assert_eq!(
                    (s.to_bits(), c.to_bits()),
                    (sin(y).to_bits(), cos(y).to_bits()),
                    "{y}"
                );
                n += 1;
            }
            x *= 1.37;
        }
        assert!(n > 4000);
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
    }
}
