//! [`AffineCarrier`]: what the two affine forms, [`Affine`] and [`Raa`], offer
//! beyond [`Scalar`], so that code written on top of affine arithmetic (the
//! noise's in-cell formula, the spline's cubic) serves both.

use crate::{Affine, Interval, Raa, Scalar};

/// An affine form: a [`Scalar`] that can take a caller's own linear
/// approximation and merge two values into one that encloses both.
pub trait AffineCarrier: Scalar {
    /// `alpha * self + zeta +- delta` for a function `f` with
    /// `|f(t) - (alpha t + zeta)| <= delta` for every `t` in `self.bounds()`
    /// (the caller's guarantee); the rounding goes into the new error.
    /// Non-finite arguments give the entire form.
    fn affine_approx(&self, alpha: f64, zeta: f64, delta: f64) -> Self;
    /// The interval as a form correlated with nothing, with its decoration.
    fn from_interval(iv: Interval) -> Self;
    /// `self + c` for a real constant (an f64: integers past 2^24 stay exact).
    fn shift(&self, c: f64) -> Self;
    /// A form enclosing `a` and `b` for every value of the symbols (their
    /// common part kept, the largest deviation in a new error term).
    fn join(a: &Self, b: &Self) -> Self;
    /// The part of the radius that is correlated with neither input of a
    /// region (what survives in `f - f` of two evaluations): the error term
    /// of [`Raa`]; for [`Affine`] the terms on symbols none of `inputs` has.
    fn uncorrelated_radius(&self, inputs: &[Self]) -> f64;
}

impl AffineCarrier for Affine {
    #[inline]
    fn affine_approx(&self, alpha: f64, zeta: f64, delta: f64) -> Affine {
        Affine::affine_approx(self, alpha, zeta, delta)
    }
    #[inline]
    fn from_interval(iv: Interval) -> Affine {
        Affine::from_interval(iv)
    }
    #[inline]
    fn shift(&self, c: f64) -> Affine {
        self + c
    }
    #[inline]
    fn join(a: &Affine, b: &Affine) -> Affine {
        Affine::join(a, b)
    }
    fn uncorrelated_radius(&self, inputs: &[Affine]) -> f64 {
        let mut r = 0.0;
        for &(s, c) in self.terms() {
            if !inputs.iter().any(|x| x.terms().iter().any(|t| t.0 == s)) {
                r = crate::round::add_up(r, c.abs());
            }
        }
        r
    }
}

impl AffineCarrier for Raa {
    #[inline]
    fn affine_approx(&self, alpha: f64, zeta: f64, delta: f64) -> Raa {
        Raa::affine_approx(self, alpha, zeta, delta)
    }
    #[inline]
    fn from_interval(iv: Interval) -> Raa {
        Raa::from_interval(iv)
    }
    #[inline]
    fn shift(&self, c: f64) -> Raa {
        *self + c
    }
    #[inline]
    fn join(a: &Raa, b: &Raa) -> Raa {
        Raa::join(a, b)
    }
    #[inline]
    fn uncorrelated_radius(&self, _inputs: &[Raa]) -> f64 {
        if self.is_entire() {
            f64::INFINITY
        } else {
            self.err()
        }
    }
}
