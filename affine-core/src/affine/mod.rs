//! [`Affine`]: affine forms `x0 + x1 e1 + ... + xn en`, noise symbols `ei` in `[-1, 1]`.
//!
//! Affine arithmetic (Comba and Stolfi; de Figueiredo and Stolfi,
//! *Self-validated numerical methods and applications*, 1997) keeps first-order
//! correlations between quantities: two forms that share a symbol move
//! together, so `x - x` is exactly `0` and `x * (1 - x)` is much tighter
//! than its interval counterpart. This is the number system of the paper's
//! section 2.
//!
//! # Representation
//! - `x0` and every coefficient `xi` are finite f64; terms are kept sparse,
//!   sorted by [`Symbol`] id, with no zero coefficient and no repeated symbol.
//!   They are stored inline for up to 16 terms (no heap allocation); the
//!   number of terms is capped by [`max_terms`] (default 16, see
//!   [`set_max_terms`]): past the cap the smallest terms are condensed into
//!   one fresh symbol whose coefficient is the sum of their magnitudes.
//! - The *entire* form stands for "any real": the result of an operation whose
//!   true range is unbounded or not representable (`1/x` over a range holding
//!   0, `exp` overflowing, `tan` over a pole, ...). Its
//!   [`bounds`](Affine::bounds) are `[-inf, inf]`; it propagates through
//!   every operation whose result is unbounded on unbounded input, and
//!   bounded functions of it (`sin`, `atan`, `step`, `clamp`, ...) return
//!   their whole range.
//! - A [`Decoration`] says whether some operation saw part of its input
//!   outside its domain (IEEE 1788's rule, as [`Interval`] does): `sqrt` of a
//!   form reaching below 0 approximates `sqrt` over the part at or above 0
//!   and sets [`Decoration::OutsideDomain`]; a form entirely outside gives
//!   the entire form, decorated. No coefficient or bound is ever NaN.
//!
//! # Rigour
//! Every coefficient is computed in round-to-nearest, and the rounding error
//! of each (bounded by `u |c|` with `u = 2^-53` plus the underflow floor, or
//! recovered exactly by TwoSum for sums) is accumulated, rounded up, into the
//! coefficient of the operation's new noise symbol together with the
//! approximation error. [`Affine::bounds`] rounds outward. Every point value
//! of a transcendental function is correctly rounded ([`crate::correct`])
//! and stepped one float outward
//! ([`round::CR_ULPS`](crate::round::CR_ULPS)). So `bounds()` encloses the
//! exact real result, not just the algebra.
//!
//! # Approximations (the files of this module)
//! - `arith.rs`: sums, scaling, the product (the paper's
//!   formula with the tighter quadratic-term estimate), the dedicated square.
//! - `approx.rs`: the machinery for non-affine functions: Chebyshev
//!   (minimax) linear approximations for convex or concave pieces, the
//!   min-range approximation where Chebyshev widens the range too much (near
//!   a pole, infinite slope), piecewise schemes with rigorous remainders for
//!   functions that change convexity, and the range fallback.
//! - `elementary.rs` (`recip sqrt inversesqrt exp ln log pow powf`),
//!   `trig.rs` (`sin cos tan asin acos atan atan2`), `nonsmooth.rs`
//!   (`abs sign floor ceil round fract modulo min max clamp step smoothstep`),
//!   `select.rs` (`decide`, [`Affine::blend`], [`Affine::join`], `select`).
//!
//! - `range.rs`: *mixed mode*, the interval kept beside the form (as libaa's
//!   option): every operation also runs on the operands' bounds where that may
//!   cut into the result's own bounds (products and squares through their
//!   quadratic term, linear operations on values whose range already cuts
//!   in, joins through the hull), every Chebyshev or min-range line is clipped
//!   to the exact image it was fitted to, and the noise to the box's interval
//!   range. [`Affine::bounds`] is the intersection, and every approximation
//!   takes it as its domain, so a value is never looser than its range says.
//!   The form itself (its terms, what correlates values) is unchanged; the
//!   range only reports, and narrows domains.
//!
//! ```
//! use affine_core::{Affine, Scalar};
//! let x = Affine::from_range(1.0, 3.0);
//! // x (4 - x) over [1, 3] is [3, 4]; intervals give [1, 3] * [1, 3] = [1, 9].
//! let y = &x * &(4.0f64 - &x);
//! let b = y.bounds();
//! assert!(b.lo() <= 3.0 && b.hi() >= 4.0 && b.width() < 1.0 + 1e-12);
//! assert!({ let b = (&x - &x).bounds(); b.lo() == b.hi() });
//! ```

use core::fmt;

use crate::interval::{Decoration, Interval, IntervalError};

pub(crate) mod approx;
pub(crate) mod arith;
pub(crate) mod eft;
pub(crate) mod elementary;
pub(crate) mod form;
pub(crate) mod nonsmooth;
mod ops;
pub(crate) mod range;
pub(crate) mod scalar_impl;
pub(crate) mod select;
mod symbols;
mod taylor;
pub(crate) mod terms;
pub(crate) mod trig;

#[cfg(test)]
mod testkit;

pub use symbols::{fresh_symbol, Symbol};
pub use terms::{max_terms, set_max_terms, DEFAULT_MAX_TERMS};

use eft::{add_hi, sub_hi, sub_lo};
use range::Range;
use terms::{Term, Terms};

/// An affine form `x0 + sum xi*ei` over noise symbols `ei` in `[-1, 1]`, or the
/// *entire* form (any real), with a [`Decoration`].
///
/// See the [module documentation](self) for the representation and the
/// rounding rules. Arithmetic comes through the operators (`+ - * /` between
/// forms by value or by reference, with `f32` and `f64` on either side, unary
/// `-`) and the [`Scalar`](crate::Scalar) trait.
pub struct Affine {
    /// The centre `x0` (finite; 0 for the entire form).
    pub(crate) x0: f64,
    /// The noise terms, sorted by symbol, no zero coefficient.
    pub(crate) terms: Terms,
    /// Whether this is the entire form.
    pub(crate) entire: bool,
    /// Whether every operation so far saw only inputs inside its domain.
    pub(crate) dec: Decoration,
    /// The value's range beside the form (mixed mode, `range.rs`): the same
    /// operations on intervals, kept only where it cuts into the form's own
    /// bounds (entire otherwise, and for the entire form). [`Affine::bounds`]
    /// is the intersection, and nonlinear approximations take it as their
    /// domain.
    pub(crate) range: Range,
}

impl Clone for Affine {
    #[inline]
    fn clone(&self) -> Affine {
        // Built in place by an out-of-line call, which saves copying the
        // whole 280-byte form out of a local on return.
        let mut out = core::mem::MaybeUninit::<Affine>::uninit();
        terms::clone_into(&mut out, self);
        // SAFETY: `clone_into` always initialises `out` (its first statement).
        unsafe { out.assume_init() }
    }
}

impl Affine {
    /// The exact constant `c`: no noise terms.
    ///
    /// A non-finite `c` (NaN or infinite) is not a real number: it gives the
    /// entire form decorated [`Decoration::OutsideDomain`].
    ///
    /// ```
    /// use affine_core::Affine;
    /// let c = Affine::constant(0.5);
    /// assert_eq!((c.bounds().lo(), c.bounds().hi()), (0.5, 0.5));
    /// assert!(Affine::constant(f64::NAN).is_entire());
    /// ```
    #[inline]
    pub fn constant(c: f64) -> Affine {
        if c.is_finite() {
            Affine {
                x0: c,
                terms: Terms::new(),
                entire: false,
                dec: Decoration::Defined,
                range: Range::ENTIRE,
            }
        } else {
            Affine::entire_with(Decoration::OutsideDomain)
        }
    }

    /// The entire form: any real number. Its bounds are `[-inf, inf]`.
    #[inline]
    pub fn entire() -> Affine {
        Affine::entire_with(Decoration::Defined)
    }

    /// The constant 0 with decoration `dec`, to be filled in place.
    #[inline(always)]
    pub(crate) fn empty(dec: Decoration) -> Affine {
        Affine {
            x0: 0.0,
            terms: Terms::new(),
            entire: false,
            dec,
            range: Range::ENTIRE,
        }
    }

    /// The entire form with decoration `dec`.
    #[inline]
    pub(crate) fn entire_with(dec: Decoration) -> Affine {
        Affine {
            x0: 0.0,
            terms: Terms::new(),
            entire: true,
            dec,
            range: Range::ENTIRE,
        }
    }

    /// A new input ranging over `[lo, hi]`: `mid + rad*e` with one fresh noise
    /// symbol `e`, so that every real in `[lo, hi]` is the value of the form for
    /// some `e` in `[-1, 1]`. The centre is the rounded midpoint and the radius
    /// is rounded up only where the halves are inexact, so the form's bounds
    /// are exactly `[lo, hi]` whenever that is representable (e.g. `[0, 0.3]`
    /// keeps its lower bound `0`, which matters at domain edges).
    ///
    /// `lo == hi` gives the constant (no symbol); an infinite endpoint gives
    /// the entire form.
    ///
    /// ```
    /// use affine_core::{Affine, Scalar};
    /// let x = Affine::from_range(0.0, 0.3);
    /// assert_eq!(x.len(), 1);
    /// assert_eq!((x.bounds().lo(), x.bounds().hi()), (0.0, 0.3));
    /// ```
    ///
    /// # Panics
    /// If an endpoint is NaN, if `lo > hi`, or if `lo = +inf` or `hi = -inf`
    /// (the same rule as [`Interval::new`]); [`Affine::try_from_range`]
    /// returns the error instead.
    #[track_caller]
    pub fn from_range(lo: f64, hi: f64) -> Affine {
        match Affine::try_from_range(lo, hi) {
            Ok(x) => x,
            Err(e) => panic!("Affine::from_range({lo}, {hi}): {e}"),
        }
    }

    /// [`Affine::from_range`], or why `[lo, hi]` is not a range of reals.
    ///
    /// ```
    /// use affine_core::{Affine, IntervalError};
    /// assert_eq!(Affine::try_from_range(1.0, 0.0).err(), Some(IntervalError::Reversed));
    /// ```
    pub fn try_from_range(lo: f64, hi: f64) -> Result<Affine, IntervalError> {
        let iv = Interval::try_new(lo, hi)?;
        Ok(Affine::from_bounds(iv.lo(), iv.hi(), Decoration::Defined))
    }

    /// The form `mid + rad*e` (fresh `e`) enclosing the interval, with the
    /// interval's decoration. An unbounded interval gives the entire form.
    ///
    /// ```
    /// use affine_core::{Affine, Interval, Scalar};
    /// let x = Affine::from_interval(Interval::new(-1.0, 2.0));
    /// assert_eq!((x.bounds().lo(), x.bounds().hi()), (-1.0, 2.0));
    /// ```
    pub fn from_interval(iv: Interval) -> Affine {
        Affine::from_bounds(iv.lo(), iv.hi(), iv.decoration())
    }

    /// `[lo, hi]` as a form with one fresh symbol (`lo <= hi`, not NaN).
    pub(crate) fn from_bounds(lo: f64, hi: f64, dec: Decoration) -> Affine {
        debug_assert!(lo <= hi, "from_bounds({lo}, {hi})");
        if !(lo.is_finite() && hi.is_finite()) {
            return Affine::entire_with(dec);
        }
        if lo == hi {
            return Affine {
                x0: lo,
                terms: Terms::new(),
                entire: false,
                dec,
                range: Range::ENTIRE,
            };
        }
        let mid = 0.5 * lo + 0.5 * hi;
        let rad = sub_hi(hi, mid).max(sub_hi(mid, lo));
        let mut terms = Terms::new();
        terms.push((fresh_symbol(), rad));
        Affine {
            x0: mid,
            terms,
            entire: false,
            dec,
            range: Range::ENTIRE,
        }
    }

    /// A form built from explicit terms, for code that manages its own symbols
    /// (several inputs sharing one symbol, tests). Terms may come in any order;
    /// repeated symbols are summed, with the rounding error of the sums in a
    /// fresh symbol; zero coefficients are dropped. A non-finite centre or
    /// coefficient gives the entire form decorated `OutsideDomain`. The term cap
    /// applies.
    ///
    /// ```
    /// use affine_core::{Affine, Scalar};
    /// use affine_core::affine::fresh_symbol;
    /// let e = fresh_symbol();
    /// let u = Affine::from_terms(0.5, [(e, 0.25)]);
    /// let v = Affine::from_terms(1.0, [(e, -0.5)]); // v = 2 - 2u, exactly
    /// assert!({ let b = (v + u.clone() * 2.0f64).bounds(); b.lo() == b.hi() });
    /// ```
    pub fn from_terms(center: f64, terms: impl IntoIterator<Item = (Symbol, f64)>) -> Affine {
        let mut raw: smallvec::SmallVec<[Term; 2 * terms::INLINE + 1]> =
            terms.into_iter().collect();
        if !center.is_finite() || raw.iter().any(|t| !t.1.is_finite()) {
            return Affine::entire_with(Decoration::OutsideDomain);
        }
        raw.sort_unstable_by_key(|t| t.0);
        let mut acc = terms::ErrAcc::default();
        let mut out: smallvec::SmallVec<[Term; 2 * terms::INLINE + 1]> = smallvec::SmallVec::new();
        for (s, c) in raw {
            match out.last_mut() {
                Some(last) if last.0 == s => {
                    let (sum, e) = eft::two_sum(last.1, c);
                    acc.exact(e);
                    last.1 = sum;
                }
                _ => out.push((s, c)),
            }
        }
        out.retain(|t| t.1 != 0.0);
        terms::finish_wide(center, out, acc.total(), Decoration::Defined)
    }

    /// The centre `x0`: the mean of the form over its noise symbols (0 for the
    /// entire form). A representative value, not a bound.
    #[inline]
    pub fn center(&self) -> f64 {
        self.x0
    }

    /// The radius `sum |xi|`, rounded up (infinite for the entire form).
    ///
    /// ```
    /// use affine_core::Affine;
    /// assert_eq!(Affine::from_range(1.0, 2.0).radius(), 0.5);
    /// ```
    #[inline]
    pub fn radius(&self) -> f64 {
        if self.entire {
            return f64::INFINITY;
        }
        match self.terms.as_slice() {
            [] => 0.0,
            [(_, c)] => c.abs(),
            [first, rest @ ..] => radius_sum(first.1.abs(), rest),
        }
    }

    /// The noise terms `(symbol, coefficient)`, sorted by symbol id; no
    /// coefficient is zero.
    #[inline]
    pub fn terms(&self) -> &[(Symbol, f64)] {
        &self.terms
    }

    /// The number of noise terms.
    #[inline]
    pub fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether the form has no noise terms (a constant, or the entire form).
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// Whether this is the entire form (any real; bounds `[-inf, inf]`).
    #[inline]
    pub fn is_entire(&self) -> bool {
        self.entire
    }

    /// The decoration: whether every operation so far saw only inputs inside
    /// its domain.
    #[inline]
    pub fn decoration(&self) -> Decoration {
        self.dec
    }

    /// This form with its decoration set to `dec`.
    #[inline]
    pub fn with_decoration(mut self, dec: Decoration) -> Affine {
        self.dec = dec;
        self
    }

    /// The guaranteed enclosure `[x0 - r, x0 + r]`, rounded outward (only where
    /// the subtraction or addition is inexact), with the form's decoration.
    ///
    /// ```
    /// use affine_core::Affine;
    /// let b = Affine::from_range(-1.0, 0.5).bounds();
    /// assert_eq!((b.lo(), b.hi()), (-1.0, 0.5));
    /// assert_eq!(Affine::entire().bounds().hi(), f64::INFINITY);
    /// ```
    #[inline]
    pub fn bounds(&self) -> Interval {
        if self.entire {
            return Interval::entire().with_decoration(self.dec);
        }
        let (lo, hi) = self.lo_hi();
        Interval::raw(lo, hi, self.dec)
    }

    /// `(lo, hi)` of [`Affine::bounds`] without building the interval: the
    /// form's own bounds, cut by the range where it is narrower.
    #[inline]
    pub(crate) fn lo_hi(&self) -> (f64, f64) {
        if self.entire {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let (lo, hi) = self.own_lo_hi();
        (lo.max(self.range.lo), hi.min(self.range.hi))
    }

    /// The form's own bounds `x0 -+ radius`, rounded outward.
    #[inline]
    pub(crate) fn own_lo_hi(&self) -> (f64, f64) {
        if self.entire {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let r = self.radius();
        (sub_lo(self.x0, r), add_hi(self.x0, r))
    }

    /// The bounds as a [`Range`], for the interval half of an operation.
    #[inline]
    pub(crate) fn known(&self) -> Range {
        let (lo, hi) = self.lo_hi();
        Range::new(lo, hi)
    }

    /// Whether the range cuts into the form's own bounds (mixed mode has
    /// something to add to linear operations on this value).
    #[inline]
    pub(crate) fn clipped(&self) -> bool {
        !self.range.is_entire()
    }

    /// `op` of the bounds where the range cuts in (a linear operation's
    /// interval half), otherwise entire: on unclipped values the form's own
    /// result is at least as tight.
    #[inline]
    pub(crate) fn linear_range(&self, op: impl FnOnce(Range) -> Range) -> Range {
        if self.clipped() {
            op(self.known())
        } else {
            Range::ENTIRE
        }
    }

    /// This form with range `known` (mixed mode: an operation's interval
    /// half), kept where it cuts into the form's own bounds. Whatever range
    /// the form came with is dropped: the kernels of `arith.rs` may return a
    /// modified copy of an operand, whose range described the operand.
    #[inline]
    pub(crate) fn cut(mut self, known: Range) -> Affine {
        self.range = Range::ENTIRE;
        if self.entire || known.is_entire() {
            return self;
        }
        let (lo, hi) = self.own_lo_hi();
        if known.worth_keeping(lo, hi) {
            self.range = known.meet(Range::new(lo, hi));
        }
        self
    }

    /// The same form, known to lie in `iv` as well (an enclosure of the same
    /// value found another way, say on intervals): its bounds become the
    /// intersection. The caller guarantees the value lies in `iv`.
    ///
    /// ```
    /// use affine_core::{Affine, Interval, Scalar};
    /// let x = Affine::from_range(0.0, 1.0).clip(Interval::new(0.25, 2.0));
    /// assert_eq!((x.bounds().lo(), x.bounds().hi()), (0.25, 1.0));
    /// ```
    pub fn clip(self, iv: Interval) -> Affine {
        let known = self.range.meet(Range::new(iv.lo(), iv.hi()));
        self.cut(known)
    }
}

/// An upper bound of `r0 + sum |c|` over `rest`, exact when every partial
/// sum is: the sum in round-to-nearest `s` with the TwoSum error `e_k` of each
/// addition (the exact sum is `s + sum e_k`), and `E = sum |e_k|` summed in
/// round-to-nearest, which is at least `(sum |e_k|) / (1 + gamma_n)`, so
/// `s + up(E (1 + 2^-20))` rounded up bounds the exact radius for every
/// `n < 2^31` terms. No branch per term; one rounding step at the end instead
/// of one per inexact addition. An overflow gives `+inf`.
#[inline]
fn radius_sum(r0: f64, rest: &[terms::Term]) -> f64 {
    let (mut s, mut e) = (r0, 0.0f64);
    for t in rest {
        let (s2, err) = eft::two_sum(s, t.1.abs());
        s = s2;
        e += err.abs();
    }
    if s == f64::INFINITY {
        f64::INFINITY
    } else if e == 0.0 {
        s
    } else {
        add_hi(s, eft::up(e * (1.0 + 1.0 / 1048576.0)))
    }
}

impl fmt::Debug for Affine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.entire {
            write!(f, "Affine(entire)")?;
        } else {
            write!(f, "Affine({:?}", self.x0)?;
            for (s, c) in self.terms.iter() {
                let sign = if c.is_sign_negative() { '-' } else { '+' };
                write!(f, " {sign} {:?}*e{}", c.abs(), s.id())?;
            }
            write!(f, ")")?;
        }
        if self.dec != Decoration::Defined {
            write!(f, "_{:?}", self.dec)?;
        }
        Ok(())
    }
}

impl fmt::Display for Affine {
    /// Shows the bounds, like [`Interval`]'s `Display` (precision is honoured).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.bounds(), f)
    }
}

impl Default for Affine {
    /// The constant 0.
    fn default() -> Affine {
        Affine::constant(0.0)
    }
}

impl From<f64> for Affine {
    /// [`Affine::constant`].
    fn from(c: f64) -> Affine {
        Affine::constant(c)
    }
}

impl From<Interval> for Affine {
    /// [`Affine::from_interval`].
    fn from(iv: Interval) -> Affine {
        Affine::from_interval(iv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_range_is_exact_when_representable() {
        for &(lo, hi) in &[
            (0.0, 0.3),
            (-1.0, 1.0),
            (0.1, 0.2),
            (1e-300, 3e-300),
            (-5.0, -4.0),
            (0.0, f64::MAX),
        ] {
            let x = Affine::from_range(lo, hi);
            let b = x.bounds();
            assert!(b.lo() <= lo && b.hi() >= hi, "[{lo}, {hi}] -> {b:?}");
            assert!(
                b.lo() >= lo.next_down() && b.hi() <= hi.next_up(),
                "[{lo}, {hi}] -> {b:?}"
            );
        }
        let x = Affine::from_range(0.0, 0.3);
        assert_eq!(x.bounds().lo(), 0.0);
    }

    #[test]
    fn degenerate_and_unbounded_ranges() {
        let c = Affine::from_range(2.0, 2.0);
        assert!(c.is_empty() && c.center() == 2.0);
        assert!(Affine::from_range(f64::NEG_INFINITY, 0.0).is_entire());
        assert!(Affine::try_from_range(f64::NAN, 0.0).is_err());
        let z = Affine::from_range(-0.0, 0.0);
        assert!({
            let b = z.bounds();
            b.lo() == b.hi()
        });
    }

    #[test]
    fn from_terms_merges_and_sorts() {
        let (a, b) = (fresh_symbol(), fresh_symbol());
        let x = Affine::from_terms(1.0, [(b, 1.0), (a, 2.0), (b, -1.0), (a, 0.5)]);
        assert_eq!(x.terms(), &[(a, 2.5)]);
        assert!(Affine::from_terms(1.0, [(a, f64::INFINITY)]).is_entire());
    }

    #[test]
    fn entire_bounds_and_debug() {
        let e = Affine::entire();
        assert_eq!(e.bounds().lo(), f64::NEG_INFINITY);
        assert!(format!("{e:?}").contains("entire"));
        let x = Affine::from_range(0.0, 1.0);
        assert!(format!("{x:?}").contains("0.5"));
        assert_eq!(format!("{x:.1}"), "[0.0, 1.0]");
    }
}
