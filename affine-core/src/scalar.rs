//! The [`Scalar`] trait: the one number interface every shader is generic over.
//!
//! A shader written once runs on `f32`/`f64` points, on [`Interval`]s, on
//! [`Affine`](crate::Affine) forms and on derivative carriers
//! ([`Deriv`](crate::Deriv), [`Grad`](crate::Grad)) over any of them. Every
//! implementation gives the same result on points; the range types give a
//! guaranteed enclosure of every value the operation can take over their input.
//!
//! # Conventions (RenderMan semantics)
//! - `modulo(x, m)` is the floor modulo `x - m * floor(x / m)`, in `[0, m)` for `m > 0`.
//! - `step(edge, x)` is `1` where `x >= edge` and `0` elsewhere (argument order as in RenderMan).
//! - `smoothstep(e0, e1, x)` is the clamped Hermite cubic `3t^2 - 2t^3`, `t = (x - e0)/(e1 - e0)`.
//! - `mix(a, b, t) = a + t * (b - a)`.
//! - `sign(x)` is `-1`, `0` or `1`; `round` rounds half away from zero; `fract(x) = x - floor(x)`.
//!
//! # Domains, infinities and NaN
//! The range types follow IEEE 1788's set-based rule: the enclosure covers the
//! function over the part of the input that lies inside its domain, and a
//! decoration records that some of the input was outside (see
//! [`Decoration`](crate::Decoration)). An input entirely outside the domain
//! gives the entire line with that decoration. A range result is never NaN and
//! never a finite enclosure that excludes a possible value. Point types keep
//! IEEE semantics (`sqrt(-1)` is NaN on `f32`).
//!
//! # No ordering
//! There is deliberately no `PartialOrd` bound: an interval cannot honestly be
//! ordered. A comparison of varying values is a *mask* value built with
//! [`Scalar::step`], and [`Scalar::decide`] says whether a mask is certainly
//! true, certainly false, or unknown over the range.

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::Interval;

/// The answer of [`Scalar::decide`] for a mask value in `[0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Truth {
    /// The mask is 1 everywhere over the range: only the `then` branch can happen.
    True,
    /// The mask is 0 everywhere over the range: only the `else` branch can happen.
    False,
    /// The mask takes both values (or something in between): both branches can happen.
    Unknown,
}

/// A number a shader can be evaluated on.
///
/// Constants enter through [`Scalar::cst`]; arithmetic with uniform `f32`
/// values has its own methods ([`Scalar::add_f32`], [`Scalar::mul_f32`], ...)
/// because the orphan rule forbids `impl Mul<f32> for f64`, so `Mul<f32>` cannot
/// be a supertrait. The concrete types also offer `x * 2.0f32` directly.
///
/// All methods take `&self` so that generic code never has to move a value it
/// still needs.
pub trait Scalar:
    Clone
    + Debug
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// Whether values share error symbols, so that a difference of two values
    /// computed from the same inputs cancels their common errors (the sparse
    /// affine form; not points, intervals or the fixed-size form, whose error is
    /// one uncorrelated term). [`Deriv`](crate::Deriv) then computes its shifted
    /// components by difference identities (`deriv/shift.rs`).
    const CORRELATED: bool = false;

    /// An exact constant: no noise symbols, no width, zero derivatives.
    fn cst(x: f32) -> Self;

    /// A guaranteed enclosure of every value this can take (for derivative
    /// carriers: of the main value). Points give a point interval; a NaN point
    /// gives the entire interval.
    fn bounds(&self) -> Interval;

    /// A representative value: the point itself, the interval midpoint, the
    /// affine centre (the mean over the noise symbols). Not a bound.
    fn center(&self) -> f64;

    /// `self + o` by reference: carriers that are not `Copy` (the sparse form,
    /// the derivative carriers over it) compute it without copying either
    /// operand; the default copies both into the operator.
    #[inline]
    fn add_ref(&self, o: &Self) -> Self {
        self.clone() + o.clone()
    }
    /// `self - o` by reference (as [`Scalar::add_ref`]).
    #[inline]
    fn sub_ref(&self, o: &Self) -> Self {
        self.clone() - o.clone()
    }
    /// `self * o` by reference (as [`Scalar::add_ref`]).
    #[inline]
    fn mul_ref(&self, o: &Self) -> Self {
        self.clone() * o.clone()
    }
    /// `self / o` by reference (as [`Scalar::add_ref`]).
    #[inline]
    fn div_ref(&self, o: &Self) -> Self {
        self.clone() / o.clone()
    }

    /// `self + c` for a uniform constant.
    fn add_f32(&self, c: f32) -> Self {
        self.clone() + Self::cst(c)
    }
    /// `self - c` for a uniform constant.
    fn sub_f32(&self, c: f32) -> Self {
        self.clone() - Self::cst(c)
    }
    /// `c - self` for a uniform constant.
    fn rsub_f32(&self, c: f32) -> Self {
        Self::cst(c) - self.clone()
    }
    /// `self * c` for a uniform constant.
    fn mul_f32(&self, c: f32) -> Self {
        self.clone() * Self::cst(c)
    }
    /// `self / c` for a uniform constant.
    fn div_f32(&self, c: f32) -> Self {
        self.clone() / Self::cst(c)
    }
    /// `c / self` for a uniform constant.
    fn rdiv_f32(&self, c: f32) -> Self {
        Self::cst(c) / self.clone()
    }

    /// `self * self`, tighter than the product on range types.
    fn sqr(&self) -> Self;
    /// `1 / self`; entire over a range that contains 0.
    fn recip(&self) -> Self;
    /// Square root; domain `[0, inf)`.
    fn sqrt(&self) -> Self;
    /// `1 / sqrt(self)`; domain `(0, inf)`.
    fn inversesqrt(&self) -> Self;
    /// Natural exponential.
    fn exp(&self) -> Self;
    /// Natural logarithm; domain `(0, inf)`.
    fn ln(&self) -> Self;
    /// Logarithm to a uniform base (RenderMan's two-argument `log`).
    fn log(&self, base: f32) -> Self;
    /// `self ^ e` for a varying exponent; domain `self > 0`, plus `self = 0` with `e > 0`
    /// (and `e = 0` anywhere: `x^0 = 1`).
    fn pow(&self, e: &Self) -> Self;
    /// `self ^ e` for a uniform exponent; integer exponents accept negative bases.
    fn powf(&self, e: f32) -> Self;
    /// `self ^ n` for a small power (what the shading language's `x * x * x`
    /// becomes): one approximation of the power on range types ([`Scalar::powf`]),
    /// the products themselves on points.
    fn powi(&self, n: u32) -> Self {
        self.powf(n as f32)
    }
    /// Sine (radians).
    fn sin(&self) -> Self;
    /// Cosine (radians).
    fn cos(&self) -> Self;
    /// `(sin, cos)` of the same value: what `sin` and `cos` give, for
    /// carriers that share the work of the two (one `sincos` of a form's
    /// centre).
    fn sin_cos(&self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
    /// Tangent (radians); entire over a range that contains a pole.
    fn tan(&self) -> Self;
    /// Arc sine; domain `[-1, 1]`.
    fn asin(&self) -> Self;
    /// Arc cosine; domain `[-1, 1]`.
    fn acos(&self) -> Self;
    /// Arc tangent.
    fn atan(&self) -> Self;
    /// `atan2(self, x)`: the angle of the point `(x, self)`, in `(-pi, pi]`.
    fn atan2(&self, x: &Self) -> Self;
    /// Absolute value.
    fn abs(&self) -> Self;
    /// `-1`, `0` or `1`.
    fn sign(&self) -> Self;
    /// Largest integer not above.
    fn floor(&self) -> Self;
    /// Smallest integer not below.
    fn ceil(&self) -> Self;
    /// Nearest integer, halves away from zero.
    fn round(&self) -> Self;
    /// `self - floor(self)`, in `[0, 1)`.
    fn fract(&self) -> Self;
    /// Floor modulo by a uniform `m`: `self - m * floor(self / m)`.
    fn modulo(&self, m: f32) -> Self;
    /// The smaller of two values.
    fn min(&self, o: &Self) -> Self;
    /// The larger of two values.
    fn max(&self, o: &Self) -> Self;
    /// `min(max(self, lo), hi)` for uniform limits.
    fn clamp(&self, lo: f32, hi: f32) -> Self;
    /// `self`, known by the caller to stand for real values in `[lo, hi]` (a
    /// unit vector's component, say): range types drop what lies outside (the
    /// enclosure of the real values meets `[lo, hi]`, so `clamp` is the identity
    /// on them), points stay as computed (a rounding just past the limit, or the
    /// NaN of an undefined point, is theirs to keep).
    fn known_within(&self, lo: f32, hi: f32) -> Self {
        self.clamp(lo, hi)
    }
    /// `1` where `x >= edge`, else `0` (RenderMan argument order). The mask of comparisons.
    fn step(edge: &Self, x: &Self) -> Self;
    /// The clamped Hermite step from `e0` to `e1`.
    fn smoothstep(e0: &Self, e1: &Self, x: &Self) -> Self;
    /// `a + t * (b - a)`.
    fn mix(a: &Self, b: &Self, t: &Self) -> Self;

    /// For a mask in `[0, 1]`: [`Truth::True`] if it is 1 over the whole range,
    /// [`Truth::False`] if it is 0, [`Truth::Unknown`] otherwise.
    fn decide(&self) -> Truth;

    /// Merge the two branches of a conditional whose mask is not certain:
    /// a value that encloses `then` where the condition holds and `otherwise`
    /// where it does not. Each type uses its tightest sound merge (the paper's
    /// blend `mask*then + (1-mask)*otherwise`, or a hull of the branches).
    /// On points the mask is exactly 0 or 1 and this picks the branch.
    fn select(mask: &Self, then: &Self, otherwise: &Self) -> Self;
}
