//! [`Interval`]: `[lo, hi]` with f64 endpoints and outward rounding on every operation.
//!
//! The enclosure of every operation contains the exact real result of the
//! operation applied to every real in the input (not just the float result).
//! Endpoints may be infinite (`[-inf, x]`, `[x, inf]`, the entire line) but are
//! never NaN, and `lo <= hi` always holds: there is no empty interval. An input
//! entirely outside an operation's domain yields the entire line with the
//! [`Decoration::OutsideDomain`] flag (see the crate docs).
//!
//! # Rounding
//! Endpoints are computed in round-to-nearest and stepped one float outward
//! (no rounding-mode switches); so are the correctly rounded values of the
//! transcendental functions (`exp ln log2 log10 pow sin cos tan asin acos
//! atan atan2`, from [`crate::correct`]), so every endpoint of a monotone
//! function's result is at most one float beyond the tight one.
//! Results known to be exact stay exact: a sum that rounds to zero, a
//! product with a zero factor, `exp(0) = 1`, `ln(1) = 0`, `sin(0) = 0`, ...
//! So `[0, 1] * [0, 1]` is `[0, 1 + ulp]`, and a later `sqrt` sees no negative
//! part. An enclosure also holds the value the point types compute, where
//! that differs from the exact one by rounding: single operations get this
//! from the outward step (for the transcendental ones wherever the platform
//! libm the points call is faithful, as glibc is), [`Interval::mix`] widens
//! by a bound on its formula's three roundings.
//!
//! # Domains and decorations
//! IEEE 1788's set-based rule: the enclosure covers the function over the
//! in-domain part of the input, and the result is decorated
//! [`Decoration::OutsideDomain`] when part of the input was outside (`sqrt`
//! below 0, `ln` at or below 0, `1/x` and `x/y` at 0, `asin`/`acos` beyond
//! +-1, `tan` at a pole, `atan2` at the origin, `pow` off its domain,
//! `modulo` by 0). Decorations propagate: every result carries the worst of
//! its inputs'. `+0` and `-0` are the same real (`1/[-1, 0]` is `[-inf, -1]`
//! whatever the sign of the zero). Infinite endpoints never produce NaN:
//! `0 * inf` inside a product counts as 0, quotients by an infinite endpoint
//! are their limit 0, and `inf - inf` cannot arise because a lower endpoint
//! is never `+inf` nor an upper one `-inf`.
//!
//! # Scalars
//! `Interval op f32`, `f32 op Interval`, and the same with `f64`, for `+ - *
//! /` and the compound assignments. A scalar is an exact point; a non-finite
//! one is not a real number and is lifted as a range: `+inf` (what an
//! overflow produces) as `[f64::MAX, +inf]`, `-inf` as `[-inf, -f64::MAX]`,
//! NaN as the entire line decorated `OutsideDomain` ([`Scalar::cst`] does the
//! same). Both impls exist, so an unsuffixed literal (`x * 2.0`) is
//! ambiguous where the result's type is needed at once: write `2.0f64`.
//!
//! # Families
//! One module per family, each documenting the derivation of its bounds:
//! arithmetic, powers/exponentials/logarithms, trigonometry, piecewise
//! functions (`abs sign floor ceil round fract modulo min max clamp step
//! smoothstep`), blending (`mix decide select`), set operations and
//! comparison predicates ([`Interval::hull`], [`Interval::intersect`],
//! [`Interval::overlap`], ...; there is no `PartialOrd`), and the
//! [`Scalar`] impl, which forwards to the inherent methods.
//!
//! [`Scalar`]: crate::Scalar
//! [`Scalar::cst`]: crate::Scalar::cst

use core::fmt;

mod arith;
mod blend;
mod bound;
mod elementary;
mod nonsmooth;
mod scalar_impl;
mod set;
#[cfg(test)]
mod testutil;
mod trig;

pub use set::Overlap;

/// Whether every input of the computation that produced a value was inside the
/// domains of the operations applied to it (IEEE 1788's decoration, reduced to
/// the one question shaders need answered).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub enum Decoration {
    /// Every operation saw only inputs inside its domain.
    #[default]
    Defined,
    /// Some operation saw part of its input outside its domain (`sqrt` of a
    /// range reaching below 0, `1/x` over a range holding 0, ...): the
    /// enclosure covers the in-domain part only.
    OutsideDomain,
}

impl Decoration {
    /// The decoration of a result computed from two decorated inputs: the worse one.
    #[inline]
    pub fn combine(self, other: Decoration) -> Decoration {
        self.max(other)
    }
}

/// Why [`Interval::try_new`] refused its endpoints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IntervalError {
    /// An endpoint was NaN.
    NaN,
    /// `lo > hi`.
    Reversed,
    /// `lo == +inf` or `hi == -inf`: no real number lies in such an interval.
    NoReal,
}

impl fmt::Display for IntervalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IntervalError::NaN => write!(f, "interval endpoint is NaN"),
            IntervalError::Reversed => write!(f, "interval lower endpoint is above the upper"),
            IntervalError::NoReal => {
                write!(f, "interval holds no real number (lo = +inf or hi = -inf)")
            }
        }
    }
}

impl std::error::Error for IntervalError {}

/// A closed interval `[lo, hi]` of reals with f64 endpoints.
#[derive(Clone, Copy, PartialEq)]
pub struct Interval {
    pub(crate) lo: f64,
    pub(crate) hi: f64,
    pub(crate) dec: Decoration,
}

impl Interval {
    /// The interval `[lo, hi]`.
    ///
    /// # Panics
    /// If an endpoint is NaN, if `lo > hi`, or if the interval holds no real
    /// (`lo = +inf` or `hi = -inf`). Use [`Interval::try_new`] to get a `Result`.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let x = Interval::new(1.0, 2.0);
    /// assert_eq!((x.lo(), x.hi()), (1.0, 2.0));
    /// ```
    #[track_caller]
    pub fn new(lo: f64, hi: f64) -> Interval {
        match Interval::try_new(lo, hi) {
            Ok(x) => x,
            Err(e) => panic!("Interval::new({lo}, {hi}): {e}"),
        }
    }

    /// The interval `[lo, hi]`, or why those endpoints make none.
    ///
    /// ```
    /// use affine_core::{Interval, IntervalError};
    /// assert_eq!(Interval::try_new(2.0, 1.0), Err(IntervalError::Reversed));
    /// assert!(Interval::try_new(f64::NEG_INFINITY, 0.0).is_ok());
    /// ```
    pub fn try_new(lo: f64, hi: f64) -> Result<Interval, IntervalError> {
        if lo.is_nan() || hi.is_nan() {
            Err(IntervalError::NaN)
        } else if lo > hi {
            Err(IntervalError::Reversed)
        } else if lo == f64::INFINITY || hi == f64::NEG_INFINITY {
            Err(IntervalError::NoReal)
        } else {
            Ok(Interval {
                lo,
                hi,
                dec: Decoration::Defined,
            })
        }
    }

    /// The degenerate interval `[x, x]`.
    ///
    /// # Panics
    /// If `x` is NaN or infinite.
    #[track_caller]
    pub fn point(x: f64) -> Interval {
        assert!(
            x.is_finite(),
            "Interval::point({x}): the point must be finite"
        );
        Interval {
            lo: x,
            hi: x,
            dec: Decoration::Defined,
        }
    }

    /// The whole real line `[-inf, inf]`.
    pub const fn entire() -> Interval {
        Interval {
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
            dec: Decoration::Defined,
        }
    }

    /// Internal constructor for results already known to satisfy the invariants.
    #[inline]
    pub(crate) fn raw(lo: f64, hi: f64, dec: Decoration) -> Interval {
        debug_assert!(!(lo.is_nan() || hi.is_nan()) && lo <= hi, "raw({lo}, {hi})");
        Interval { lo, hi, dec }
    }

    /// The lower endpoint.
    #[inline]
    pub fn lo(&self) -> f64 {
        self.lo
    }

    /// The upper endpoint.
    #[inline]
    pub fn hi(&self) -> f64 {
        self.hi
    }

    /// `hi - lo`, rounded up (infinite for unbounded intervals).
    #[inline]
    pub fn width(&self) -> f64 {
        crate::round::sub_up_tight(self.hi, self.lo).max(0.0)
    }

    /// Whether the real `x` lies in `[lo, hi]` (false for NaN).
    #[inline]
    pub fn contains(&self, x: f64) -> bool {
        self.lo <= x && x <= self.hi
    }

    /// The decoration: whether every input so far was inside its operation's domain.
    #[inline]
    pub fn decoration(&self) -> Decoration {
        self.dec
    }

    /// This interval with the decoration set to `dec`.
    #[inline]
    pub fn with_decoration(self, dec: Decoration) -> Interval {
        Interval { dec, ..self }
    }
}

impl fmt::Debug for Interval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{:?}, {:?}]", self.lo, self.hi)?;
        if self.dec != Decoration::Defined {
            write!(f, "_{:?}", self.dec)?;
        }
        Ok(())
    }
}

impl fmt::Display for Interval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(p) = f.precision() {
            write!(f, "[{:.*}, {:.*}]", p, self.lo, p, self.hi)
        } else {
            write!(f, "[{}, {}]", self.lo, self.hi)
        }
    }
}
