//! [`Raa`]: a fixed-size affine form, `x0 + xu eu + xv ev + err e_x`, `Copy`
//! and without heap or thread-local state.
//!
//! The *reduced affine arithmetic* of Knoll et al. (2009) specialised to a
//! bake's two inputs: the symbols `eu`, `ev` of the parameters `u` and `v` of
//! the region have fixed slots, so every value keeps its first-order
//! correlation with the point of the surface, and everything else (the
//! approximation errors of nonlinear operations, rounding, inputs that are
//! not `u` or `v`) is one non-negative error term `err` whose symbol `e_x` is
//! private to the value: two values' error terms are treated as independent,
//! which is always sound (their true correlation is one of the cases
//! covered) but loses the cancellation `x - x = 0` of the error part.
//!
//! Against the sparse [`Affine`](crate::Affine) (up to 16 symbols, a fresh
//! one minted by every inexact operation) it gives up the correlations
//! between intermediate approximation errors; in exchange every operation is
//! a handful of flops on five words, and no symbol is ever minted. A bake
//! uses both: this carrier on every texel, the sparse form where this one
//! misses the threshold (the *cascade* of `affine_shaders::bake`).
//!
//! # Rigour
//! Exactly as [`Affine`](crate::Affine): every coefficient is computed in
//! round-to-nearest and its rounding error (the TwoSum remainder of sums,
//! `u |p| + eta` for products and quotients) is added, rounded up, to `err`;
//! the approximations of nonlinear functions are the same code as the sparse
//! form's (`affine/approx.rs` and its users, generic over the form), so the
//! same Chebyshev, min-range and range choices, the same domains and
//! decorations. The bounds `x0 -+ (|xu| + |xv| + err)` are rounded outward.
//! A result that would not be finite is the entire form; nothing is ever NaN.
//! An operation that is exact adds nothing: a point stays a point where its
//! result is exact (`1 / 2`, `0.5 * 3`), so that later operations take its
//! cheaper paths (a quotient by a point is a scaling, not a product with a
//! reciprocal's enclosure).
//!
//! # Mixed mode
//! As [`Affine`](crate::Affine) (`affine/range.rs`): beside the form, an
//! interval range where the same operations on intervals cut into the form's
//! bounds (products of wide values, squares, the exact images of the
//! approximated functions, the noise of a box); [`Raa::bounds`] is the
//! intersection and every approximation's domain. It matters most where the
//! error term grows past the inputs' part (turbulence's sums of `abs`):
//! measured in BENCHMARKS.md, "Mixed mode".
//!
//! ```
//! use affine_core::{Raa, Scalar};
//! let u = Raa::from_range_u(0.25, 0.5);
//! let v = Raa::from_range_v(0.0, 1.0);
//! // u - u is exactly 0: the input slots cancel.
//! assert_eq!((u - u).bounds().width(), 0.0);
//! // u (1 - u) over [0.25, 0.5] is [0.1875, 0.25]; intervals give [0.125, 0.375].
//! let b = (u * u.rsub_f32(1.0)).bounds();
//! assert!(b.lo() <= 0.1875 && b.hi() >= 0.25 && b.width() < 0.1);
//! // An uncorrelated value only has the error term.
//! let w = Raa::from_range(2.0, 3.0);
//! assert_eq!((w.coeff_u(), w.coeff_v(), w.err()), (0.0, 0.0, 0.5));
//! # let _ = v;
//! ```

use core::fmt;

use crate::affine::eft::{add_hi, sub_hi, sub_lo};
use crate::affine::form::Form;
use crate::interval::{Decoration, Interval, IntervalError};

mod arith;
mod ops;
mod scalar_impl;

use crate::affine::range::Range;

/// Which input slot a range enters: the region's `u` or `v` parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Slot {
    /// The `eu` slot.
    U,
    /// The `ev` slot.
    V,
}

/// A fixed-size affine form `x0 + xu eu + xv ev + err e_x` (see the
/// [module documentation](self)), or the entire form, with a [`Decoration`].
#[derive(Clone, Copy, PartialEq)]
pub struct Raa {
    /// The centre (finite; 0 for the entire form).
    pub(crate) x0: f64,
    /// The coefficient of the `u` input's symbol.
    pub(crate) u: f64,
    /// The coefficient of the `v` input's symbol.
    pub(crate) v: f64,
    /// The accumulated error: non-negative, the coefficient of a symbol private to this value.
    pub(crate) err: f64,
    /// Whether this is the entire form.
    pub(crate) entire: bool,
    /// Whether every operation so far saw only inputs inside its domain.
    pub(crate) dec: Decoration,
    /// The value's range beside the form (mixed mode, `range.rs`): the same
    /// operations on intervals, kept only where it cuts into the form's own
    /// bounds (entire otherwise, and for the entire form). [`Raa::bounds`]
    /// is the intersection, and nonlinear approximations take it as their
    /// domain.
    pub(crate) range: Range,
}

impl Raa {
    /// The exact constant `c`; a non-finite `c` gives the entire form decorated
    /// [`Decoration::OutsideDomain`].
    #[inline]
    pub fn constant(c: f64) -> Raa {
        if c.is_finite() {
            Raa::parts(c, 0.0, 0.0, 0.0, Decoration::Defined)
        } else {
            Raa::entire_with(Decoration::OutsideDomain)
        }
    }

    /// The entire form: any real number.
    #[inline]
    pub fn entire() -> Raa {
        Raa::entire_with(Decoration::Defined)
    }

    #[inline(always)]
    pub(crate) fn entire_with(dec: Decoration) -> Raa {
        Raa {
            x0: 0.0,
            u: 0.0,
            v: 0.0,
            err: 0.0,
            entire: true,
            dec,
            range: Range::ENTIRE,
        }
    }

    /// The form with these parts, or the entire form if one is not finite
    /// (an overflow or a NaN from an infinite intermediate).
    #[inline(always)]
    pub(crate) fn parts(x0: f64, u: f64, v: f64, err: f64, dec: Decoration) -> Raa {
        Raa::parts_within(x0, u, v, err, dec, Range::ENTIRE)
    }

    /// As [`Raa::parts`], with the value known to lie in `known` as well
    /// (mixed mode): kept as the range where it cuts into the form's own
    /// bounds, otherwise the range stays entire (nothing beyond the form).
    #[inline(always)]
    pub(crate) fn parts_within(
        x0: f64,
        u: f64,
        v: f64,
        err: f64,
        dec: Decoration,
        known: Range,
    ) -> Raa {
        debug_assert!(err >= 0.0 || err.is_nan(), "negative error {err}");
        if x0.is_finite() && u.is_finite() && v.is_finite() && err.is_finite() {
            let mut x = Raa {
                x0,
                u,
                v,
                err,
                entire: false,
                dec,
                range: Range::ENTIRE,
            };
            if !known.is_entire() {
                let (lo, hi) = x.own_lo_hi();
                if known.worth_keeping(lo, hi) {
                    x.range = known.meet(Range::new(lo, hi));
                }
            }
            x
        } else {
            Raa::entire_with(dec)
        }
    }

    /// The form `x0 + u eu + v ev +- |err|` exactly as given, for code that
    /// builds its own forms (the noise's merged pieces): its rounding is the
    /// caller's to bound. The entire form where a part is not finite.
    ///
    /// ```
    /// use affine_core::{Raa, Scalar};
    /// let x = Raa::from_parts(1.0, 0.5, -0.25, 0.125);
    /// assert_eq!((x.center(), x.coeff_u(), x.coeff_v(), x.err()), (1.0, 0.5, -0.25, 0.125));
    /// assert_eq!((x.bounds().lo(), x.bounds().hi()), (0.125, 1.875));
    /// assert!(Raa::from_parts(f64::NAN, 0.0, 0.0, 0.0).is_entire());
    /// ```
    pub fn from_parts(x0: f64, u: f64, v: f64, err: f64) -> Raa {
        Raa::parts(x0, u, v, err.abs(), Decoration::Defined)
    }

    /// `[lo, hi]` as `mid + rad e` in `slot` (`None`: the error term), or the
    /// entire form for an infinite end. `lo <= hi`, not NaN.
    pub(crate) fn from_bounds_in(lo: f64, hi: f64, dec: Decoration, slot: Option<Slot>) -> Raa {
        debug_assert!(lo <= hi, "from_bounds({lo}, {hi})");
        if !(lo.is_finite() && hi.is_finite()) {
            return Raa::entire_with(dec);
        }
        if lo == hi {
            return Raa::parts(lo, 0.0, 0.0, 0.0, dec);
        }
        // mid is rounded; rad bounds the distance to both ends, so
        // mid +- rad still covers [lo, hi] (and is exactly it when representable).
        let mid = 0.5 * lo + 0.5 * hi;
        let rad = sub_hi(hi, mid).max(sub_hi(mid, lo));
        match slot {
            Some(Slot::U) => Raa::parts(mid, rad, 0.0, 0.0, dec),
            Some(Slot::V) => Raa::parts(mid, 0.0, rad, 0.0, dec),
            None => Raa::parts(mid, 0.0, 0.0, rad, dec),
        }
    }

    /// The input `u` over `[lo, hi]`: `mid + rad eu`.
    ///
    /// # Panics
    /// As [`Interval::new`]: a NaN end, `lo > hi`, `lo = +inf` or `hi = -inf`.
    #[track_caller]
    pub fn from_range_u(lo: f64, hi: f64) -> Raa {
        Raa::input(Slot::U, lo, hi)
    }

    /// The input `v` over `[lo, hi]`: `mid + rad ev`.
    ///
    /// # Panics
    /// As [`Raa::from_range_u`].
    #[track_caller]
    pub fn from_range_v(lo: f64, hi: f64) -> Raa {
        Raa::input(Slot::V, lo, hi)
    }

    /// The input of `slot` over `[lo, hi]`.
    ///
    /// # Panics
    /// As [`Raa::from_range_u`]; [`Raa::try_input`] returns the error instead.
    #[track_caller]
    pub fn input(slot: Slot, lo: f64, hi: f64) -> Raa {
        match Raa::try_input(Some(slot), lo, hi) {
            Ok(x) => x,
            Err(e) => panic!("Raa::input({slot:?}, {lo}, {hi}): {e}"),
        }
    }

    /// `[lo, hi]` in `slot` (`None`: uncorrelated, in the error term), or why
    /// `[lo, hi]` is not a range of reals.
    ///
    /// ```
    /// use affine_core::{IntervalError, Raa};
    /// assert_eq!(Raa::try_input(None, 1.0, 0.0).err(), Some(IntervalError::Reversed));
    /// ```
    pub fn try_input(slot: Option<Slot>, lo: f64, hi: f64) -> Result<Raa, IntervalError> {
        let iv = Interval::try_new(lo, hi)?;
        Ok(Raa::from_bounds_in(
            iv.lo(),
            iv.hi(),
            Decoration::Defined,
            slot,
        ))
    }

    /// A value over `[lo, hi]` correlated with nothing (the error term only).
    ///
    /// # Panics
    /// As [`Raa::from_range_u`].
    #[track_caller]
    pub fn from_range(lo: f64, hi: f64) -> Raa {
        match Raa::try_input(None, lo, hi) {
            Ok(x) => x,
            Err(e) => panic!("Raa::from_range({lo}, {hi}): {e}"),
        }
    }

    /// The interval as an uncorrelated form, with its decoration.
    pub fn from_interval(iv: Interval) -> Raa {
        Raa::from_bounds_in(iv.lo(), iv.hi(), iv.decoration(), None)
    }

    /// The centre `x0` (0 for the entire form).
    #[inline]
    pub fn center(&self) -> f64 {
        self.x0
    }

    /// The coefficient of the `u` input's symbol.
    #[inline]
    pub fn coeff_u(&self) -> f64 {
        self.u
    }

    /// The coefficient of the `v` input's symbol.
    #[inline]
    pub fn coeff_v(&self) -> f64 {
        self.v
    }

    /// The error term: the part correlated with neither input.
    #[inline]
    pub fn err(&self) -> f64 {
        self.err
    }

    /// Whether this is the entire form.
    #[inline]
    pub fn is_entire(&self) -> bool {
        self.entire
    }

    /// Whether the form is a constant (no term) or entire.
    #[inline]
    pub fn is_point(&self) -> bool {
        self.u == 0.0 && self.v == 0.0 && self.err == 0.0
    }

    /// The decoration.
    #[inline]
    pub fn decoration(&self) -> Decoration {
        self.dec
    }

    /// This form with decoration `dec`.
    #[inline]
    pub fn with_decoration(mut self, dec: Decoration) -> Raa {
        self.dec = dec;
        self
    }

    /// The radius `|xu| + |xv| + err`, rounded up (infinite for the entire form).
    #[inline]
    pub fn radius(&self) -> f64 {
        if self.entire {
            return f64::INFINITY;
        }
        add_hi(add_hi(self.u.abs(), self.v.abs()), self.err)
    }

    /// The guaranteed enclosure `[x0 - r, x0 + r]`, rounded outward.
    #[inline]
    pub fn bounds(&self) -> Interval {
        if self.entire {
            return Interval::entire().with_decoration(self.dec);
        }
        let (lo, hi) = self.lo_hi();
        Interval::raw(lo, hi, self.dec)
    }

    /// The bounds: the form's own, cut by the range where it is narrower.
    #[inline]
    pub(crate) fn lo_hi(&self) -> (f64, f64) {
        if self.entire {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let (lo, hi) = self.own_lo_hi();
        (lo.max(self.range.lo), hi.min(self.range.hi))
    }

    /// The form's own bounds `x0 -+ radius`, rounded outward.
    #[inline(always)]
    pub(crate) fn own_lo_hi(&self) -> (f64, f64) {
        if self.entire {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let r = self.radius();
        (sub_lo(self.x0, r), add_hi(self.x0, r))
    }

    /// The bounds as a [`Range`], for the interval half of an operation.
    #[inline(always)]
    pub(crate) fn known(&self) -> Range {
        let (lo, hi) = self.lo_hi();
        Range::new(lo, hi)
    }

    /// Whether the range cuts into the form's own bounds (mixed mode has
    /// something to add to linear operations on this value).
    #[inline(always)]
    pub(crate) fn clipped(&self) -> bool {
        !self.range.is_entire()
    }

    /// `op` of the bounds where the range cuts in (a linear operation's
    /// interval half), otherwise entire: on unclipped values the form's own
    /// result is at least as tight.
    #[inline(always)]
    pub(crate) fn linear_range(&self, op: impl FnOnce(Range) -> Range) -> Range {
        if self.clipped() {
            op(self.known())
        } else {
            Range::ENTIRE
        }
    }

    /// The same form, known to lie in `iv` as well (an enclosure of the same
    /// value found another way, say on intervals): its bounds become the
    /// intersection. The caller guarantees the value lies in `iv`.
    ///
    /// ```
    /// use affine_core::{Interval, Raa, Scalar};
    /// let x = Raa::from_range_u(0.0, 1.0).clip(Interval::new(0.25, 2.0));
    /// assert_eq!((x.bounds().lo(), x.bounds().hi()), (0.25, 1.0));
    /// ```
    #[inline]
    pub fn clip(self, iv: Interval) -> Raa {
        self.clip_range(Range::new(iv.lo(), iv.hi()))
    }

    /// [`Raa::clip`] to a [`Range`].
    #[inline]
    pub(crate) fn clip_range(mut self, known: Range) -> Raa {
        if self.entire {
            return self;
        }
        // The common case (a unit vector's components against `[-1, 1]`): the
        // form lies inside `known`, so there is nothing to cut. Decided in round
        // to nearest, without the outward steps: where a rounding makes it
        // wrong, the form is kept as it is, which is sound, and the cut it
        // skips is a few floats (under KEEP_FRACTION of the width, so kept as
        // well, unless the form is itself only a few floats wide).
        let r = self.u.abs() + self.v.abs() + self.err;
        if self.x0 - r > known.lo && self.x0 + r < known.hi {
            return self;
        }
        let (lo, hi) = self.own_lo_hi();
        if known.worth_keeping(lo, hi) {
            let own = Range::new(lo, hi).meet(self.range);
            self.range = own.meet(known);
        }
        self
    }
}

impl Raa {
    /// The affine approximation `alpha * self + zeta +- delta` of some function
    /// `f`, for callers that derive their own: the caller guarantees
    /// `|f(t) - (alpha t + zeta)| <= delta` for every real `t` in
    /// `self.bounds()`. Non-finite arguments give the entire form.
    ///
    /// ```
    /// use affine_core::{Raa, Scalar};
    /// let x = Raa::from_range_u(-1.0, 1.0);
    /// let a = x.affine_approx(0.0, 0.5, 0.5); // |t| as 0.5 +- 0.5
    /// let b = a.bounds(); // [0, 1] up to the error term's relative slack of 2^-46
    /// assert!(b.lo() <= 0.0 && b.lo() > -1e-13 && b.hi() >= 1.0 && b.hi() < 1.0 + 1e-13);
    /// ```
    pub fn affine_approx(&self, alpha: f64, zeta: f64, delta: f64) -> Raa {
        crate::counter::count(crate::counter::Op::AffineNonlinear);
        Form::affine_approx(self, alpha, zeta, delta.abs(), self.dec)
    }

    /// A form that encloses `a` and `b` for every value of the slots: their
    /// midpoint, with the largest deviation from it in the error term.
    ///
    /// ```
    /// use affine_core::{Raa, Scalar};
    /// let u = Raa::from_range_u(0.0, 1.0);
    /// let j = Raa::join(&u, &u.add_f32(0.5));
    /// assert!(j.bounds().contains(0.0) && j.bounds().contains(1.5));
    /// ```
    pub fn join(a: &Raa, b: &Raa) -> Raa {
        Form::join(a, b)
    }
}

impl fmt::Debug for Raa {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.entire {
            write!(f, "Raa(entire)")?;
        } else {
            write!(
                f,
                "Raa({:?} {:+?}*eu {:+?}*ev +- {:?})",
                self.x0, self.u, self.v, self.err
            )?;
        }
        if self.dec != Decoration::Defined {
            write!(f, "_{:?}", self.dec)?;
        }
        Ok(())
    }
}

impl fmt::Display for Raa {
    /// Shows the bounds, like [`Interval`]'s `Display`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.bounds(), f)
    }
}

impl Default for Raa {
    /// The constant 0.
    fn default() -> Raa {
        Raa::constant(0.0)
    }
}

impl From<f64> for Raa {
    /// [`Raa::constant`].
    fn from(c: f64) -> Raa {
        Raa::constant(c)
    }
}

impl From<Interval> for Raa {
    /// [`Raa::from_interval`].
    fn from(iv: Interval) -> Raa {
        Raa::from_interval(iv)
    }
}

#[cfg(test)]
mod tests;
