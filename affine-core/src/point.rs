//! Point samples: [`Scalar`] for `f32` and `f64` with RenderMan semantics.
//!
//! These are the reference semantics every range type must enclose. Each
//! operation is the plain IEEE 754 one unless its doc below says otherwise;
//! the non-obvious rules, in one place:
//!
//! | operation | point rule |
//! |---|---|
//! | `modulo(x, m)` | floor modulo `x - m*floor(x/m)`, in `[0, m)` for `m > 0` (in `(m, 0]` for `m < 0`); NaN for `m = 0`, infinite `m` or infinite/NaN `x` |
//! | `fract(x)` | `modulo(x, 1)`: `x - floor(x)`, kept below 1 |
//! | `step(e, x)` | `1` if `x >= e`, else `0` (so `0` when either is NaN) |
//! | `smoothstep(e0, e1, x)` | `0` if `x < e0`, else `1` if `x >= e1`, else `3t^2 - 2t^3` with `t = (x-e0)/(e1-e0)`; for `e0 >= e1` this is a step at `e0` |
//! | `mix(a, b, t)` | `a + t*(b - a)` |
//! | `sign(x)` | `-1`, `0` or `1`; NaN stays NaN, `-0` stays `-0` |
//! | `round(x)` | halves away from zero (`round(-2.5) = -3`) |
//! | `log(x, b)` | `ln(x) / ln(b)` |
//! | `pow`, `powf` | IEEE `pow` (integer exponents accept negative bases) |
//! | `min`, `max` | IEEE `minNum`/`maxNum`: a NaN operand is ignored (Rust's `f64::min`) |
//! | `clamp(x, lo, hi)` | `min(max(x, lo), hi)`: never panics; `hi` wins when `lo > hi`; NaN gives `lo` |
//! | `decide(m)` | `True` if `m >= 1`, `False` if `m <= 0`, `Unknown` otherwise (NaN included) |
//! | `select(m, a, b)` | `a` if decided `True`, `b` if `False`, else the blend `a*m + b*(1-m)` |
//! | `bounds()` | the point interval; NaN gives the entire line, `+inf` gives `[MAX, +inf]`, `-inf` gives `[-inf, -MAX]` |
//!
//! Masks made by `step` are exactly `0` or `1`, so on points `select` always
//! picks a branch; the blend only serves hand-made fractional masks.

use crate::{Interval, Scalar, Truth};

macro_rules! impl_point {
    ($t:ident) => {
        impl Scalar for $t {
            #[inline]
            fn cst(x: f32) -> Self {
                x as $t
            }

            /// The point interval (exact: every `f32`/`f64` is an f64).
            ///
            /// Interval endpoints are never NaN and `Interval::point` wants a
            /// finite value, so the non-finite points map to the smallest
            /// intervals that still say what they are: NaN to the entire line,
            /// `+inf` to `[f64::MAX, +inf]`, `-inf` to `[-inf, -f64::MAX]`.
            /// A finite value is always contained in its bounds.
            #[inline]
            fn bounds(&self) -> Interval {
                let x = *self as f64;
                if x.is_nan() {
                    Interval::entire()
                } else if x == f64::INFINITY {
                    Interval::new(f64::MAX, f64::INFINITY)
                } else if x == f64::NEG_INFINITY {
                    Interval::new(f64::NEG_INFINITY, -f64::MAX)
                } else {
                    Interval::point(x)
                }
            }

            /// The value itself.
            #[inline]
            fn center(&self) -> f64 {
                *self as f64
            }

            #[inline]
            fn add_f32(&self, c: f32) -> Self {
                *self + c as $t
            }
            #[inline]
            fn sub_f32(&self, c: f32) -> Self {
                *self - c as $t
            }
            #[inline]
            fn rsub_f32(&self, c: f32) -> Self {
                c as $t - *self
            }
            #[inline]
            fn mul_f32(&self, c: f32) -> Self {
                *self * c as $t
            }
            #[inline]
            fn div_f32(&self, c: f32) -> Self {
                *self / c as $t
            }
            #[inline]
            fn rdiv_f32(&self, c: f32) -> Self {
                c as $t / *self
            }

            #[inline]
            fn sqr(&self) -> Self {
                *self * *self
            }
            /// Points stay as computed.
            #[inline]
            fn known_within(&self, _lo: f32, _hi: f32) -> Self {
                *self
            }
            /// `f32`: `x * x * ... * x`, multiplied left to right as the source
            /// wrote it, up to 8 factors. `f64` (the type the soundness checks and
            /// the test oracles sample in) and more factors: `powf`, one rounding
            /// of libm's instead of one per product.
            #[inline]
            fn powi(&self, n: u32) -> Self {
                if n > 8 || core::mem::size_of::<$t>() == 8 {
                    return $t::powf(*self, n as $t);
                }
                (1..n.max(1)).fold(if n == 0 { 1.0 } else { *self }, |p, _| p * *self)
            }
            #[inline]
            fn recip(&self) -> Self {
                1.0 / *self
            }
            #[inline]
            fn sqrt(&self) -> Self {
                $t::sqrt(*self)
            }
            #[inline]
            fn inversesqrt(&self) -> Self {
                1.0 / $t::sqrt(*self)
            }
            #[inline]
            fn exp(&self) -> Self {
                $t::exp(*self)
            }
            #[inline]
            fn ln(&self) -> Self {
                $t::ln(*self)
            }
            /// `ln(x) / ln(base)`.
            /// `log2` and `log10` for bases 2 and 10 (one libm call, within
            /// an ulp), `ln(x) / ln(base)` for the others.
            #[inline]
            fn log(&self, base: f32) -> Self {
                if base == 2.0 {
                    $t::log2(*self)
                } else if base == 10.0 {
                    $t::log10(*self)
                } else {
                    $t::ln(*self) / $t::ln(base as $t)
                }
            }
            #[inline]
            fn pow(&self, e: &Self) -> Self {
                $t::powf(*self, *e)
            }
            #[inline]
            fn powf(&self, e: f32) -> Self {
                $t::powf(*self, e as $t)
            }
            #[inline]
            fn sin(&self) -> Self {
                $t::sin(*self)
            }
            #[inline]
            fn cos(&self) -> Self {
                $t::cos(*self)
            }
            #[inline]
            fn tan(&self) -> Self {
                $t::tan(*self)
            }
            #[inline]
            fn asin(&self) -> Self {
                $t::asin(*self)
            }
            #[inline]
            fn acos(&self) -> Self {
                $t::acos(*self)
            }
            #[inline]
            fn atan(&self) -> Self {
                $t::atan(*self)
            }
            /// IEEE `atan2`, except that `-0` is the same real as `+0` (as on
            /// the range types), so the result lies in `(-pi, pi]` as
            /// [`Scalar::atan2`] documents: `atan2(-0, x < 0)` is `pi`, not
            /// IEEE's `-pi`. (`y + 0.0` maps `-0` to `+0` and nothing else.)
            #[inline]
            fn atan2(&self, x: &Self) -> Self {
                $t::atan2(*self + 0.0, *x)
            }
            #[inline]
            fn abs(&self) -> Self {
                $t::abs(*self)
            }
            /// `1` above zero, `-1` below, the input itself otherwise (so `±0`
            /// and NaN pass through).
            #[inline]
            fn sign(&self) -> Self {
                let x = *self;
                if x > 0.0 {
                    1.0
                } else if x < 0.0 {
                    -1.0
                } else {
                    x
                }
            }
            #[inline]
            fn floor(&self) -> Self {
                $t::floor(*self)
            }
            #[inline]
            fn ceil(&self) -> Self {
                $t::ceil(*self)
            }
            /// Halves away from zero, as Rust's `round`.
            #[inline]
            fn round(&self) -> Self {
                $t::round(*self)
            }
            /// `x - floor(x)`, in `[0, 1)`: computed as [`Scalar::modulo`] by 1,
            /// which keeps `fract(-1e-20)` just below 1 instead of rounding to 1.
            #[inline]
            fn fract(&self) -> Self {
                floor_mod(*self, 1.0)
            }
            /// Floor modulo `x - m*floor(x/m)`, in `[0, m)` for `m > 0` (kept
            /// strictly below `m` under rounding); NaN for `m = 0` or infinite `m`.
            #[inline]
            fn modulo(&self, m: f32) -> Self {
                floor_mod(*self, m as $t)
            }
            #[inline]
            fn min(&self, o: &Self) -> Self {
                $t::min(*self, *o)
            }
            #[inline]
            fn max(&self, o: &Self) -> Self {
                $t::max(*self, *o)
            }
            /// `min(max(x, lo), hi)` (unlike Rust's `clamp`: no panic when
            /// `lo > hi`, where the result is `hi`; a NaN `x` gives `lo`).
            #[inline]
            fn clamp(&self, lo: f32, hi: f32) -> Self {
                $t::min($t::max(*self, lo as $t), hi as $t)
            }
            #[inline]
            fn step(edge: &Self, x: &Self) -> Self {
                if *x >= *edge {
                    1.0
                } else {
                    0.0
                }
            }
            /// RenderMan's test order: `0` below `e0`, then `1` at or above
            /// `e1`, the Hermite cubic `t^2 (3 - 2t)` in between. When
            /// `e0 >= e1` nothing is "in between" and the result is
            /// `step(e0, x)`.
            #[inline]
            fn smoothstep(e0: &Self, e1: &Self, x: &Self) -> Self {
                let (e0, e1, x) = (*e0, *e1, *x);
                if x < e0 {
                    0.0
                } else if x >= e1 {
                    1.0
                } else {
                    // Here e0 <= x < e1, so 0 <= t <= 1 even after rounding
                    // (the subtractions are monotone).
                    let t = (x - e0) / (e1 - e0);
                    t * t * (3.0 - 2.0 * t)
                }
            }
            #[inline]
            fn mix(a: &Self, b: &Self, t: &Self) -> Self {
                *a + *t * (*b - *a)
            }
            #[inline]
            fn decide(&self) -> Truth {
                let m = *self;
                if m >= 1.0 {
                    Truth::True
                } else if m <= 0.0 {
                    Truth::False
                } else {
                    Truth::Unknown
                }
            }
            /// The branch the mask decides; for a fractional (or NaN) mask,
            /// the paper's blend `then*m + otherwise*(1-m)`.
            #[inline]
            fn select(mask: &Self, then: &Self, otherwise: &Self) -> Self {
                match mask.decide() {
                    Truth::True => *then,
                    Truth::False => *otherwise,
                    Truth::Unknown => *then * *mask + *otherwise * (1.0 - *mask),
                }
            }
        }
    };
}

impl_point!(f32);
impl_point!(f64);

/// Floor modulo `x - m*floor(x/m)` with its range kept exact.
///
/// Computed as `r = x % m` (IEEE `fmod` is exact) moved into the sign of `m`
/// by adding `m`; that addition is the only rounding, and it can give exactly
/// `m` when `r` is a tiny value of the other sign (`mod(-1e-20, 1)`), so the
/// result is then stepped to the float just inside `m`. The result lies in
/// `[0, m)` for `m > 0` and `(m, 0]` for `m < 0`, within half an ulp of `m`
/// of the exact value. `m = 0`, an infinite `m`, and an infinite or NaN `x`
/// give NaN (the formula's own `0 * inf` / `inf - inf`).
#[inline]
fn floor_mod<T: FloorMod>(x: T, m: T) -> T {
    T::floor_mod(x, m)
}

/// The float types [`floor_mod`] works on.
trait FloorMod: Copy {
    fn floor_mod(x: Self, m: Self) -> Self;
}

macro_rules! impl_floor_mod {
    ($t:ident) => {
        impl FloorMod for $t {
            #[inline]
            fn floor_mod(x: $t, m: $t) -> $t {
                if !m.is_finite() || m == 0.0 {
                    return $t::NAN;
                }
                // Exact; NaN for infinite or NaN x; has the sign of x. For the
                // common `m = 1`, `x - trunc(x)` is the same exact value (the
                // fraction bits of x) without a call to fmod.
                let r = if m == 1.0 { x - x.trunc() } else { x % m };
                if r == 0.0 {
                    // Normalize -0 to +0 (the formula's `x - m*floor(x/m)` gives +0).
                    return 0.0;
                }
                if (r < 0.0) == (m < 0.0) {
                    // Same sign as m (or NaN): already in range.
                    return r;
                }
                let s = r + m;
                if m > 0.0 {
                    if s >= m {
                        m.next_down()
                    } else {
                        s
                    }
                } else if s <= m {
                    m.next_up()
                } else {
                    s
                }
            }
        }
    };
}

impl_floor_mod!(f32);
impl_floor_mod!(f64);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_modulo_is_floor_mod() {
        assert_eq!(Scalar::modulo(&-0.25f64, 1.0), 0.75);
        assert_eq!(Scalar::modulo(&-3.0f64, 2.0), 1.0);
        assert_eq!(Scalar::modulo(&5.5f64, 2.0), 1.5);
        assert_eq!(Scalar::modulo(&-1.0f32, 0.25), 0.0);
        assert_eq!(Scalar::modulo(&4.0f64, 2.0), 0.0);
        // Negative modulus: result in (m, 0].
        assert_eq!(Scalar::modulo(&1.0f64, -3.0), -2.0);
        assert_eq!(Scalar::modulo(&-1.0f64, -3.0), -1.0);
        // Agreement with the textbook formula away from rounding trouble.
        for i in -200..200 {
            let x = i as f64 * 0.37 + 0.011;
            for m in [0.5f32, 1.0, 3.0, 7.25] {
                let m64 = m as f64;
                let want = x - m64 * (x / m64).floor();
                let got = Scalar::modulo(&x, m);
                assert!(
                    (got - want).abs() < 1e-12,
                    "mod({x}, {m}) = {got}, want {want}"
                );
                assert!((0.0..m64).contains(&got));
            }
        }
    }

    #[test]
    fn modulo_by_one_uses_the_exact_remainder() {
        // The `m = 1` path rests on `x - trunc(x) == x % 1` exactly (bit for bit but
        // for the sign of a zero, which `floor_mod` normalizes): checked over every
        // binade from subnormals to integers, both signs, on both types.
        let mut x = f32::from_bits(1);
        while x.is_finite() {
            for y in [x, -x, x * 1.37, -x * 0.71, x.next_up(), -x.next_down()] {
                assert_eq!(y - y.trunc(), y % 1.0, "{y}");
                let y = y as f64 * (1.0 + 1e-12);
                assert_eq!(y - y.trunc(), y % 1.0, "{y}");
            }
            x *= 1.9;
        }
        for y in [f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
            assert!((y - y.trunc()).is_nan() && Scalar::modulo(&y, 1.0).is_nan());
        }
    }

    #[test]
    fn point_modulo_stays_below_m() {
        // The textbook formula rounds these to m itself.
        let tiny = -1e-20f64;
        assert_eq!(tiny - (tiny / 1.0).floor(), 1.0);
        let r = Scalar::modulo(&tiny, 1.0);
        assert!(r < 1.0 && r > 0.99);
        let r32 = Scalar::modulo(&-1e-20f32, 3.0);
        assert!(r32 < 3.0 && r32 > 2.99);
        assert!(Scalar::fract(&-1e-30f64) < 1.0);
        assert!(Scalar::modulo(&1e-20f64, -1.0) > -1.0);
    }

    #[test]
    fn point_modulo_degenerate() {
        assert!(Scalar::modulo(&1.0f64, 0.0).is_nan());
        assert!(Scalar::modulo(&1.0f32, f32::INFINITY).is_nan());
        assert!(Scalar::modulo(&f64::INFINITY, 1.0).is_nan());
        assert!(Scalar::modulo(&f64::NAN, 1.0).is_nan());
        assert_eq!(Scalar::modulo(&-0.0f64, 1.0).to_bits(), 0.0f64.to_bits());
    }

    #[test]
    fn point_fract_and_round() {
        assert_eq!(Scalar::fract(&-1.25f64), 0.75);
        assert_eq!(Scalar::fract(&2.5f32), 0.5);
        assert_eq!(Scalar::round(&-2.5f64), -3.0);
        assert_eq!(Scalar::round(&2.5f32), 3.0);
        assert_eq!(Scalar::round(&-0.4f64), -0.0);
        assert_eq!(Scalar::floor(&-0.5f64), -1.0);
        assert_eq!(Scalar::ceil(&-0.5f64), -0.0);
    }

    #[test]
    fn point_step_at_equality() {
        assert_eq!(f64::step(&1.0, &1.0), 1.0);
        assert_eq!(f64::step(&1.0, &0.999), 0.0);
        assert_eq!(f32::step(&-2.0, &5.0), 1.0);
        assert_eq!(f64::step(&f64::NAN, &1.0), 0.0);
        assert_eq!(f64::step(&0.0, &f64::NAN), 0.0);
    }

    #[test]
    fn point_smoothstep() {
        assert_eq!(f64::smoothstep(&1.0, &3.0, &1.0), 0.0);
        assert_eq!(f64::smoothstep(&1.0, &3.0, &3.0), 1.0);
        assert_eq!(f64::smoothstep(&1.0, &3.0, &2.0), 0.5);
        assert_eq!(f64::smoothstep(&1.0, &3.0, &-7.0), 0.0);
        assert_eq!(f64::smoothstep(&1.0, &3.0, &9.0), 1.0);
        let t: f64 = 0.25;
        assert!((f64::smoothstep(&0.0, &1.0, &t) - (3.0 * t * t - 2.0 * t * t * t)).abs() < 1e-15);
        // Monotone and in [0, 1] on a dense grid.
        let mut prev = 0.0;
        for i in 0..=1000 {
            let x = -0.5 + i as f64 * 0.002;
            let s = f64::smoothstep(&0.0, &1.0, &x);
            assert!((0.0..=1.0).contains(&s) && s >= prev);
            prev = s;
        }
        // e0 >= e1: a step at e0.
        assert_eq!(f64::smoothstep(&2.0, &2.0, &2.0), 1.0);
        assert_eq!(f64::smoothstep(&2.0, &2.0, &1.9), 0.0);
        assert_eq!(f64::smoothstep(&3.0, &1.0, &2.0), 0.0);
        assert_eq!(f64::smoothstep(&3.0, &1.0, &3.0), 1.0);
        assert_eq!(f32::smoothstep(&3.0, &1.0, &0.0), 0.0);
    }

    #[test]
    fn point_sign_mix_clamp_log() {
        assert_eq!(Scalar::sign(&-3.0f64), -1.0);
        assert_eq!(Scalar::sign(&3.0f32), 1.0);
        assert_eq!(Scalar::sign(&0.0f64), 0.0);
        assert!(Scalar::sign(&f64::NAN).is_nan());
        assert_eq!(f64::mix(&2.0, &4.0, &0.25), 2.5);
        assert_eq!(f32::mix(&2.0, &4.0, &1.0), 4.0);
        assert_eq!(Scalar::clamp(&5.0f64, 0.0, 1.0), 1.0);
        assert_eq!(Scalar::clamp(&-5.0f64, 0.0, 1.0), 0.0);
        assert_eq!(Scalar::clamp(&0.5f32, 0.0, 1.0), 0.5);
        assert_eq!(Scalar::clamp(&0.5f64, 2.0, 1.0), 1.0);
        assert_eq!(Scalar::clamp(&f64::NAN, 0.0, 1.0), 0.0);
        assert!((Scalar::log(&8.0f64, 2.0) - 3.0).abs() < 1e-15);
        assert!((Scalar::log(&1000.0f32, 10.0) - 3.0).abs() < 1e-6);
        assert_eq!(Scalar::powf(&-2.0f64, 3.0), -8.0);
        assert_eq!(Scalar::pow(&2.0f64, &10.0), 1024.0);
        assert_eq!(Scalar::inversesqrt(&4.0f64), 0.5);
        assert_eq!(Scalar::recip(&4.0f32), 0.25);
        assert_eq!(Scalar::sqr(&-3.0f64), 9.0);
    }

    #[test]
    fn point_f32_ops_are_plain() {
        let x = 3.0f64;
        assert_eq!(x.add_f32(0.5), 3.5);
        assert_eq!(x.sub_f32(0.5), 2.5);
        assert_eq!(x.rsub_f32(0.5), -2.5);
        assert_eq!(x.mul_f32(0.5), 1.5);
        assert_eq!(x.div_f32(0.5), 6.0);
        assert_eq!(x.rdiv_f32(6.0), 2.0);
        assert_eq!(<f32 as Scalar>::cst(0.1), 0.1f32);
        assert_eq!(<f64 as Scalar>::cst(0.1), 0.1f32 as f64);
    }

    #[test]
    fn point_decide_and_select() {
        assert_eq!(1.0f64.decide(), Truth::True);
        assert_eq!(1.5f64.decide(), Truth::True);
        assert_eq!(0.0f32.decide(), Truth::False);
        assert_eq!((-0.5f64).decide(), Truth::False);
        assert_eq!(0.5f64.decide(), Truth::Unknown);
        assert_eq!(f64::NAN.decide(), Truth::Unknown);
        assert_eq!(
            f64::select(&1.0, &f64::NAN, &2.0).to_bits(),
            f64::NAN.to_bits()
        );
        assert_eq!(f64::select(&0.0, &f64::NAN, &2.0), 2.0);
        assert_eq!(f64::select(&1.0, &3.0, &f64::INFINITY), 3.0);
        assert_eq!(f64::select(&0.25, &4.0, &8.0), 7.0);
        let m = f32::step(&0.0, &1.0);
        assert_eq!(f32::select(&m, &1.0, &2.0), 1.0);
    }

    #[test]
    fn point_bounds_and_center() {
        let b = 0.1f32.bounds();
        assert_eq!((b.lo(), b.hi()), (0.1f32 as f64, 0.1f32 as f64));
        assert!(b.contains(0.1f32 as f64));
        assert_eq!(2.5f64.center(), 2.5);
        let e = f64::NAN.bounds();
        assert_eq!((e.lo(), e.hi()), (f64::NEG_INFINITY, f64::INFINITY));
        let p = f32::INFINITY.bounds();
        assert_eq!((p.lo(), p.hi()), (f64::MAX, f64::INFINITY));
        let n = f64::NEG_INFINITY.bounds();
        assert_eq!((n.lo(), n.hi()), (f64::NEG_INFINITY, -f64::MAX));
        for x in [0.0f64, -0.0, 1e-310, -1e300, f64::MAX, f64::MIN_POSITIVE] {
            assert!(x.bounds().contains(x));
        }
    }
}

/// The point oracle for range types (test-only): evaluate one generic
/// operation on range inputs and on f64 points sampled inside them, and check
/// that every finite point result lies in the range result's bounds.
#[cfg(test)]
pub(crate) mod oracle {
    use crate::Scalar;
    use test_rng::{Random, XorShift64};

    /// Relative slack for the f64 reference's own rounding: the point
    /// evaluation is itself rounded (a few ulps over a chain), while the
    /// range result encloses the exact real value.
    const SLACK: f64 = 1e-12;

    /// Corners of the input box (up to 8 inputs), its centre, and
    /// pseudo-random interior points, deterministic.
    pub(crate) fn sample_points(ranges: &[(f64, f64)], random: usize) -> Vec<Vec<f64>> {
        let n = ranges.len();
        let mut out = Vec::new();
        if n <= 8 {
            for mask in 0u32..(1 << n) {
                out.push(
                    ranges
                        .iter()
                        .enumerate()
                        .map(|(i, &(lo, hi))| if mask & (1 << i) != 0 { hi } else { lo })
                        .collect(),
                );
            }
        }
        out.push(ranges.iter().map(|&(lo, hi)| 0.5 * (lo + hi)).collect());
        let mut rng = XorShift64::new(0x9e37_79b9_7f4a_7c15);
        for _ in 0..random {
            out.push(
                ranges
                    .iter()
                    .map(|&(lo, hi)| {
                        let t = rng.next_f64();
                        (lo + t * (hi - lo)).clamp(lo, hi)
                    })
                    .collect(),
            );
        }
        out
    }

    /// Check `range_op` over inputs made by `make(lo, hi)` (one independent
    /// input per range) against `point_op` at sampled points. Every output
    /// component's bounds must be finite (so the check cannot pass by
    /// returning the entire line) and contain every finite point result.
    pub(crate) fn check<S: Scalar>(
        name: &str,
        ranges: &[(f64, f64)],
        make: impl Fn(f64, f64) -> S,
        range_op: fn(&[S]) -> Vec<S>,
        point_op: fn(&[f64]) -> Vec<f64>,
    ) {
        let inputs: Vec<S> = ranges.iter().map(|&(lo, hi)| make(lo, hi)).collect();
        let outs: Vec<_> = range_op(&inputs).iter().map(|o| o.bounds()).collect();
        for (k, b) in outs.iter().enumerate() {
            assert!(
                b.lo().is_finite() && b.hi().is_finite(),
                "{name}[{k}] over {}: unbounded result {b:?}",
                core::any::type_name::<S>()
            );
        }
        let mut checked = 0;
        for p in sample_points(ranges, 400) {
            let want = point_op(&p);
            assert_eq!(want.len(), outs.len(), "{name}: output count");
            for (k, (w, b)) in want.iter().zip(&outs).enumerate() {
                if !w.is_finite() {
                    continue;
                }
                let tol = SLACK * w.abs().max(1.0);
                assert!(
                    b.lo() - tol <= *w && *w <= b.hi() + tol,
                    "{name}[{k}] over {}: point {p:?} gives {w}, outside {b:?}",
                    core::any::type_name::<S>()
                );
                checked += 1;
            }
        }
        assert!(checked > 0, "{name}: no finite point result to check");
    }
}

/// Run one generic operation (a `fn op<S: Scalar>(x: &[S]) -> Vec<S>` body)
/// over [`Interval`](crate::Interval) and [`Affine`](crate::Affine) inputs
/// spanning the given ranges, checked against f64 points (test-only).
#[cfg(test)]
macro_rules! range_case {
    ($name:expr, [$($r:expr),* $(,)?], |$x:ident| $body:expr) => {{
        fn op<S: $crate::Scalar>($x: &[S]) -> Vec<S> {
            $body
        }
        let ranges = [$($r),*];
        $crate::point::oracle::check::<$crate::Interval>(
            $name,
            &ranges,
            $crate::Interval::new,
            op::<$crate::Interval>,
            op::<f64>,
        );
        $crate::point::oracle::check::<$crate::Affine>(
            $name,
            &ranges,
            $crate::Affine::from_range,
            op::<$crate::Affine>,
            op::<f64>,
        );
    }};
}
#[cfg(test)]
pub(crate) use range_case;

/// The oracle itself must be able to fail.
#[cfg(test)]
mod oracle_tests {
    #[test]
    #[should_panic(expected = "outside")]
    fn point_oracle_catches_an_unsound_result() {
        // A constant at the centre does not enclose the other points.
        range_case!("unsound", [(0.3, 0.34)], |x| vec![S::cst(
            x[0].center() as f32
        )]);
    }

    #[test]
    #[should_panic(expected = "unbounded")]
    fn point_oracle_rejects_unbounded_results() {
        range_case!("entire", [(-0.3, 0.34)], |x| vec![x[0].recip()]);
    }

    #[test]
    fn point_oracle_samples_corners_and_inside() {
        let pts = super::oracle::sample_points(&[(0.0, 1.0), (2.0, 3.0)], 10);
        assert_eq!(pts.len(), 4 + 1 + 10);
        assert!(pts.contains(&vec![0.0, 3.0]) && pts.contains(&vec![1.0, 2.0]));
        assert!(pts
            .iter()
            .all(|p| (0.0..=1.0).contains(&p[0]) && (2.0..=3.0).contains(&p[1])));
    }
}
