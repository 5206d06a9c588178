//! [`Form`]: the primitives every approximation of this module is written in,
//! so that one implementation of `exp`, `sin`, `min`, `step`, ... serves both
//! affine carriers: the sparse [`Affine`] and the fixed-size
//! [`Raa`](crate::Raa).
//!
//! A non-affine function is approximated from the *bounds* of its argument
//! (`approx.rs`: the slope `alpha`, offset `zeta` and error `delta` depend
//! only on `[a, b]`), then applied by [`Form::affine_approx`]; bivariate ones
//! (`min`, `max`) by [`Form::combo`]; merges by [`Form::join`]. Only these
//! primitives and the sums and products below depend on how the noise terms
//! are stored, and each carrier implements them with its own rigorous
//! rounding.

use crate::interval::Decoration;

use super::Affine;

/// The representation-dependent primitives of an affine carrier. Every method
/// is sound in the sense of the module docs of [`Affine`]: the result encloses
/// the real result for every value of the noise symbols.
pub(crate) trait Form: Clone + Sized {
    /// The exact constant `c` (a non-finite `c`: entire, `OutsideDomain`).
    fn constant(c: f64) -> Self;
    /// The entire form (any real) with decoration `dec`.
    fn entire_with(dec: Decoration) -> Self;
    /// A form ranging over `[lo, hi]` with no correlation to any other
    /// (`lo <= hi`; an infinite end gives the entire form).
    fn from_bounds(lo: f64, hi: f64, dec: Decoration) -> Self;
    /// Whether this is the entire form.
    fn is_entire(&self) -> bool;
    /// Whether the form has no noise terms (a constant or the entire form).
    fn is_point(&self) -> bool;
    /// The decoration.
    fn dec(&self) -> Decoration;
    /// The same form with decoration `dec`.
    fn with_decoration(self, dec: Decoration) -> Self;
    /// The centre `x0`.
    fn center(&self) -> f64;
    /// The outward-rounded bounds `(lo, hi)`.
    fn lo_hi(&self) -> (f64, f64);

    /// `-x` (exact).
    fn neg(x: &Self) -> Self;
    /// `x + y`.
    fn add(x: &Self, y: &Self) -> Self;
    /// `x - y`.
    fn sub(x: &Self, y: &Self) -> Self;
    /// `x + c` for a real `c`.
    fn shift(x: &Self, c: f64) -> Self;
    /// `x + [lo, hi]` for a constant known as an enclosure.
    fn shift_interval(x: &Self, lo: f64, hi: f64) -> Self;
    /// `c x` for a real `c`.
    fn scale(x: &Self, c: f64) -> Self;
    /// `x / c` for a real `c`.
    fn div_scalar(x: &Self, c: f64) -> Self;
    /// `x y`.
    fn mul(x: &Self, y: &Self) -> Self;
    /// `x^2`.
    fn sqr(x: &Self) -> Self;
    /// `alpha x + zeta +- delta` (the caller guarantees
    /// `|f(t) - alpha t - zeta| <= delta` over the range of `x`).
    fn affine_approx(x: &Self, alpha: f64, zeta: f64, delta: f64, dec: Decoration) -> Self;
    /// `ax x + ay y + zeta +- delta`.
    #[allow(clippy::too_many_arguments)] // reason: the two linear coefficients, the offset and the error are the approximation
    fn combo(x: &Self, ax: f64, y: &Self, ay: f64, zeta: f64, delta: f64, dec: Decoration) -> Self;
    /// A form that encloses `a` and `b` for every value of the symbols.
    fn join(a: &Self, b: &Self) -> Self;
    /// The same form, known to lie in `[lo, hi]` as well (the caller's
    /// guarantee, e.g. the exact image of the function it approximated):
    /// mixed mode keeps it as the range where it cuts into the bounds.
    fn clip_to(self, lo: f64, hi: f64) -> Self;
}

/// [`Form::neg`].
#[inline]
pub(crate) fn neg<F: Form>(x: &F) -> F {
    F::neg(x)
}
/// [`Form::add`].
#[inline]
pub(crate) fn add<F: Form>(x: &F, y: &F) -> F {
    F::add(x, y)
}
/// [`Form::sub`].
#[inline]
pub(crate) fn sub<F: Form>(x: &F, y: &F) -> F {
    F::sub(x, y)
}
/// [`Form::shift`].
#[inline]
pub(crate) fn shift<F: Form>(x: &F, c: f64) -> F {
    F::shift(x, c)
}
/// [`Form::shift_interval`].
#[inline]
pub(crate) fn shift_interval<F: Form>(x: &F, lo: f64, hi: f64) -> F {
    F::shift_interval(x, lo, hi)
}
/// [`Form::scale`].
#[inline]
pub(crate) fn scale<F: Form>(x: &F, c: f64) -> F {
    F::scale(x, c)
}
/// [`Form::div_scalar`].
#[inline]
pub(crate) fn div_scalar<F: Form>(x: &F, c: f64) -> F {
    F::div_scalar(x, c)
}
/// [`Form::mul`].
#[inline]
pub(crate) fn mul<F: Form>(x: &F, y: &F) -> F {
    F::mul(x, y)
}
/// [`Form::sqr`].
#[inline]
pub(crate) fn sqr<F: Form>(x: &F) -> F {
    F::sqr(x)
}
/// [`Form::affine_approx`].
#[inline]
pub(crate) fn affine_approx<F: Form>(
    x: &F,
    alpha: f64,
    zeta: f64,
    delta: f64,
    dec: Decoration,
) -> F {
    F::affine_approx(x, alpha, zeta, delta, dec)
}
/// [`Form::combo`].
#[inline]
#[allow(clippy::too_many_arguments)] // reason: as Form::combo
pub(crate) fn combo<F: Form>(
    x: &F,
    ax: f64,
    y: &F,
    ay: f64,
    zeta: f64,
    delta: f64,
    dec: Decoration,
) -> F {
    F::combo(x, ax, y, ay, zeta, delta, dec)
}
/// [`Form::join`].
#[inline]
pub(crate) fn join<F: Form>(a: &F, b: &F) -> F {
    F::join(a, b)
}
/// `a + t (b - a)`.
#[inline]
pub(crate) fn mix<F: Form>(a: &F, b: &F, t: &F) -> F {
    add(a, &mul(t, &sub(b, a)))
}

impl Form for Affine {
    #[inline]
    fn constant(c: f64) -> Affine {
        Affine::constant(c)
    }
    #[inline]
    fn entire_with(dec: Decoration) -> Affine {
        Affine::entire_with(dec)
    }
    #[inline]
    fn from_bounds(lo: f64, hi: f64, dec: Decoration) -> Affine {
        Affine::from_bounds(lo, hi, dec)
    }
    #[inline]
    fn is_entire(&self) -> bool {
        self.entire
    }
    #[inline]
    fn is_point(&self) -> bool {
        self.terms.is_empty()
    }
    #[inline]
    fn dec(&self) -> Decoration {
        self.dec
    }
    #[inline]
    fn with_decoration(self, dec: Decoration) -> Affine {
        Affine::with_decoration(self, dec)
    }
    #[inline]
    fn center(&self) -> f64 {
        self.x0
    }
    #[inline]
    fn lo_hi(&self) -> (f64, f64) {
        Affine::lo_hi(self)
    }
    #[inline]
    fn neg(x: &Affine) -> Affine {
        super::arith::neg(x)
    }
    #[inline]
    fn add(x: &Affine, y: &Affine) -> Affine {
        super::arith::add(x, y)
    }
    #[inline]
    fn sub(x: &Affine, y: &Affine) -> Affine {
        super::arith::sub(x, y)
    }
    #[inline]
    fn shift(x: &Affine, c: f64) -> Affine {
        super::arith::shift(x, c)
    }
    #[inline]
    fn shift_interval(x: &Affine, lo: f64, hi: f64) -> Affine {
        super::arith::shift_interval(x, lo, hi)
    }
    #[inline]
    fn scale(x: &Affine, c: f64) -> Affine {
        super::arith::scale(x, c)
    }
    #[inline]
    fn div_scalar(x: &Affine, c: f64) -> Affine {
        super::arith::div_scalar(x, c)
    }
    #[inline]
    fn mul(x: &Affine, y: &Affine) -> Affine {
        super::arith::mul(x, y)
    }
    #[inline]
    fn sqr(x: &Affine) -> Affine {
        super::arith::sqr(x)
    }
    #[inline]
    fn affine_approx(x: &Affine, alpha: f64, zeta: f64, delta: f64, dec: Decoration) -> Affine {
        super::arith::affine_approx(x, alpha, zeta, delta, dec)
    }
    #[inline]
    fn combo(
        x: &Affine,
        ax: f64,
        y: &Affine,
        ay: f64,
        zeta: f64,
        delta: f64,
        dec: Decoration,
    ) -> Affine {
        super::arith::combo(x, ax, y, ay, zeta, delta, dec)
    }
    #[inline]
    fn join(a: &Affine, b: &Affine) -> Affine {
        super::select::join_sparse(a, b)
    }
    #[inline]
    fn clip_to(self, lo: f64, hi: f64) -> Affine {
        let known = self.range.meet(super::range::Range::new(lo, hi));
        self.cut(known)
    }
}
