//! How each range type is fed inputs and checked against its point oracle.
//!
//! A [`Case`] is a range type together with the point type that is its oracle
//! (f64 for `Interval` and `Affine`, `Deriv<f64>` for `Deriv<_>`, `Grad<f64>`
//! for `Grad<_>`). `input(lo, hi)` makes a fresh, independent input over a
//! range; `point(lo, hi, t)` makes the matching point input; `check` says
//! whether every finite component of a point result lies in the matching
//! enclosure.

use affine_core::{Affine, Decoration, Deriv, Grad, Interval, Raa, Scalar, Slot};

/// What `check` may skip or forgive at one sample.
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    /// Per component (value, then the two others): whether its input lay inside
    /// the operation's domain. Components outside are not checked.
    pub in_domain: [bool; 3],
    /// Whether an infinite oracle value must be reached by the enclosure (true
    /// for one operation on finite inputs: the exact result overflowed).
    pub strict_infinities: bool,
    /// The oracle's own rounding error allowed, relative to `|value| + scale`
    /// (0 for single correctly-rounded or libm operations).
    pub relative: f64,
    /// The magnitude of the inputs, for `relative`.
    pub scale: f64,
}

impl Tolerance {
    /// Every component checked, infinities strict, no oracle error.
    pub fn strict() -> Tolerance {
        Tolerance {
            in_domain: [true; 3],
            strict_infinities: true,
            relative: 0.0,
            scale: 0.0,
        }
    }
}

/// A range type and its point oracle.
pub trait Case: Scalar {
    /// The point type whose values this type's enclosures must contain.
    type Point: Scalar;
    /// A short name for messages.
    const NAME: &'static str;
    /// A fresh independent input spanning `[lo, hi]`.
    fn input(lo: f64, hi: f64) -> Self;
    /// The point input at position `t` in `[0, 1]` of the same range.
    fn point(lo: f64, hi: f64, t: f64) -> Self::Point;
    /// The f64 input of each component at position `t` (for domain checks).
    fn component_inputs(lo: f64, hi: f64, t: f64) -> [f64; 3] {
        let x = at(lo, hi, t);
        [x; 3]
    }
    /// `Ok` when every checked component of `p` lies inside the matching enclosure.
    fn check(&self, p: &Self::Point, tol: &Tolerance) -> Result<(), String>;
    /// The type of [`Case::exact`].
    type Exact: Scalar;
    /// The same point as [`Case::point`], as outward-rounded point intervals:
    /// evaluated on it, a computation gives a rigorous enclosure of its exact
    /// value at the point, however ill-conditioned (where the f64 oracle may
    /// be off by far more than its last bits).
    fn exact(lo: f64, hi: f64, t: f64) -> Self::Exact;
    /// `Err` when some checked component of `self` is disjoint from the
    /// matching component of a rigorous point enclosure `q` (beyond the slack
    /// of `tol`): then no rounding of the oracle explains a failed
    /// [`Case::check`], the enclosure has missed the exact value.
    fn confirm(&self, q: &Self::Exact, tol: &Tolerance) -> Result<(), String>;
    /// The decoration of the main value.
    fn decoration(&self) -> Decoration {
        self.bounds().decoration()
    }
    /// The enclosure of every component (the value, then a derivative
    /// carrier's other two), for checks that no bound is NaN.
    fn all_bounds(&self) -> Vec<Interval> {
        vec![self.bounds()]
    }
}

/// The value at position `t` of `[lo, hi]`, kept inside the range.
pub fn at(lo: f64, hi: f64, t: f64) -> f64 {
    if t <= 0.0 {
        lo
    } else if t >= 1.0 {
        hi
    } else {
        (lo * (1.0 - t) + hi * t).clamp(lo, hi)
    }
}

/// Whether the enclosure `iv` is well formed and contains the oracle value `x`.
///
/// NaN oracle values are not checked here (the caller checks decorations).
/// An infinite oracle value is checked only when `strict` (see [`Tolerance`]).
pub fn encloses(iv: Interval, x: f64, strict: bool, slack: f64) -> Result<(), String> {
    if iv.lo().is_nan() || iv.hi().is_nan() || iv.lo() > iv.hi() {
        return Err(format!("malformed enclosure {iv:?}"));
    }
    if x.is_nan() {
        return Ok(());
    }
    if x.is_infinite() {
        let reached = if x > 0.0 {
            iv.hi() == f64::INFINITY
        } else {
            iv.lo() == f64::NEG_INFINITY
        };
        return if reached || !strict {
            Ok(())
        } else {
            Err(format!("{x} not reached by {iv:?}"))
        };
    }
    if iv.contains(x) || (slack > 0.0 && iv.lo() - slack <= x && x <= iv.hi() + slack) {
        Ok(())
    } else {
        Err(format!("{x:e} outside {iv:?}"))
    }
}

fn check_component<S: Scalar>(r: &S, p: f64, k: usize, tol: &Tolerance) -> Result<(), String> {
    if !tol.in_domain[k] {
        return Ok(());
    }
    let slack = tol.relative * (p.abs() + tol.scale);
    encloses(r.bounds(), p, tol.strict_infinities, slack)
}

/// `Err` when the enclosure of `r` and the rigorous point enclosure `q` are
/// disjoint by more than the slack of `tol` (see [`Case::confirm`]).
fn confirm_component<S: Scalar, Q: Scalar>(
    r: &S,
    q: &Q,
    k: usize,
    tol: &Tolerance,
) -> Result<(), String> {
    if !tol.in_domain[k] {
        return Ok(());
    }
    let (r, q) = (r.bounds(), q.bounds());
    // The exact computation at this point left some operation's domain (the
    // f64 oracle's rounding kept it inside, e.g. `(-(y + 3)) + 3` rounds a
    // tiny negative `-y` to 0 before `pow`): not a value the enclosure owes.
    if q.decoration() == Decoration::OutsideDomain {
        return Ok(());
    }
    let slack = tol.relative * (magnitude_of(q) + tol.scale);
    if r.hi() + slack < q.lo() || q.hi() + slack < r.lo() {
        Err(format!(
            "{r:?} is disjoint from the exact point enclosure {q:?}"
        ))
    } else {
        Ok(())
    }
}

/// The largest finite endpoint magnitude of `q` (0 if none is finite).
fn magnitude_of(q: Interval) -> f64 {
    [q.lo(), q.hi()]
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(0.0, |m, v| m.max(v.abs()))
}

/// A shift between the three points of a divided-difference triple.
fn shift(lo: f64, hi: f64) -> f64 {
    1e-3 * (1.0 + lo.abs().max(hi.abs()).min(1e6))
}

fn shifted(lo: f64, hi: f64, k: f64) -> (f64, f64) {
    let d = shift(lo, hi) * k;
    let (a, b) = (lo + d, hi + d);
    if a.is_finite() && b.is_finite() && a <= b {
        (a, b)
    } else {
        (lo, hi)
    }
}

impl Case for Interval {
    type Point = f64;
    const NAME: &'static str = "Interval";
    type Exact = Interval;
    fn exact(lo: f64, hi: f64, t: f64) -> Interval {
        Interval::point(at(lo, hi, t))
    }
    fn confirm(&self, q: &Interval, tol: &Tolerance) -> Result<(), String> {
        confirm_component(self, q, 0, tol)
    }
    fn input(lo: f64, hi: f64) -> Self {
        Interval::new(lo, hi)
    }
    fn point(lo: f64, hi: f64, t: f64) -> f64 {
        at(lo, hi, t)
    }
    fn check(&self, p: &f64, tol: &Tolerance) -> Result<(), String> {
        check_component(self, *p, 0, tol)
    }
}

impl Case for Affine {
    type Point = f64;
    const NAME: &'static str = "Affine";
    type Exact = Interval;
    fn exact(lo: f64, hi: f64, t: f64) -> Interval {
        Interval::point(at(lo, hi, t))
    }
    fn confirm(&self, q: &Interval, tol: &Tolerance) -> Result<(), String> {
        confirm_component(self, q, 0, tol)
    }
    fn input(lo: f64, hi: f64) -> Self {
        Affine::from_range(lo, hi)
    }
    fn point(lo: f64, hi: f64, t: f64) -> f64 {
        at(lo, hi, t)
    }
    fn check(&self, p: &f64, tol: &Tolerance) -> Result<(), String> {
        check_component(self, *p, 0, tol)
    }
}

std::thread_local! {
    static RAA_INPUTS: core::cell::Cell<usize> = const { core::cell::Cell::new(0) };
}

/// The fixed-size form: successive inputs take the `u` slot, the `v` slot,
/// then seven uncorrelated ones (the error term), cyclically, so that any nine
/// consecutive inputs (a ternary operation on divided-difference triples)
/// are independent and both slots' arithmetic is exercised.
impl Case for Raa {
    type Point = f64;
    const NAME: &'static str = "Raa";
    type Exact = Interval;
    fn exact(lo: f64, hi: f64, t: f64) -> Interval {
        Interval::point(at(lo, hi, t))
    }
    fn confirm(&self, q: &Interval, tol: &Tolerance) -> Result<(), String> {
        confirm_component(self, q, 0, tol)
    }
    fn input(lo: f64, hi: f64) -> Self {
        let k = RAA_INPUTS.with(|c| {
            let k = c.get();
            c.set((k + 1) % 9);
            k
        });
        let slot = match k {
            0 => Some(Slot::U),
            1 => Some(Slot::V),
            _ => None,
        };
        Raa::try_input(slot, lo, hi).expect("a valid range")
    }
    fn point(lo: f64, hi: f64, t: f64) -> f64 {
        at(lo, hi, t)
    }
    fn check(&self, p: &f64, tol: &Tolerance) -> Result<(), String> {
        check_component(self, *p, 0, tol)
    }
}

/// Divided-difference triples: each of the three components is an independent
/// input over its own (shifted) range, checked against `Deriv<f64>` sampled at
/// the same relative position in each range.
impl<S: Case<Point = f64>> Case for Deriv<S> {
    type Point = Deriv<f64>;
    const NAME: &'static str = "Deriv";
    type Exact = Deriv<Interval>;
    fn exact(lo: f64, hi: f64, t: f64) -> Deriv<Interval> {
        let [f, fu, fv] = Self::component_inputs(lo, hi, t);
        Deriv::new(Interval::point(f), Interval::point(fu), Interval::point(fv))
    }
    fn all_bounds(&self) -> Vec<Interval> {
        vec![self.f.bounds(), self.fu.bounds(), self.fv.bounds()]
    }
    fn confirm(&self, q: &Deriv<Interval>, tol: &Tolerance) -> Result<(), String> {
        confirm_component(&self.f, &q.f, 0, tol).map_err(|e| format!("f: {e}"))?;
        confirm_component(&self.fu, &q.fu, 1, tol).map_err(|e| format!("fu: {e}"))?;
        confirm_component(&self.fv, &q.fv, 2, tol).map_err(|e| format!("fv: {e}"))
    }
    fn input(lo: f64, hi: f64) -> Self {
        let (ulo, uhi) = shifted(lo, hi, 1.0);
        let (vlo, vhi) = shifted(lo, hi, -1.0);
        Deriv::new(S::input(lo, hi), S::input(ulo, uhi), S::input(vlo, vhi))
    }
    fn point(lo: f64, hi: f64, t: f64) -> Deriv<f64> {
        let [f, fu, fv] = Self::component_inputs(lo, hi, t);
        Deriv::new(f, fu, fv)
    }
    fn component_inputs(lo: f64, hi: f64, t: f64) -> [f64; 3] {
        let (ulo, uhi) = shifted(lo, hi, 1.0);
        let (vlo, vhi) = shifted(lo, hi, -1.0);
        [at(lo, hi, t), at(ulo, uhi, t), at(vlo, vhi, t)]
    }
    fn check(&self, p: &Deriv<f64>, tol: &Tolerance) -> Result<(), String> {
        check_component(&self.f, p.f, 0, tol).map_err(|e| format!("f: {e}"))?;
        check_component(&self.fu, p.fu, 1, tol).map_err(|e| format!("fu: {e}"))?;
        check_component(&self.fv, p.fv, 2, tol).map_err(|e| format!("fv: {e}"))
    }
}

/// Automatic differentiation: the input is the variable `u` (d/du = 1,
/// d/dv = 0); every component must enclose `Grad<f64>` at the sampled point.
/// The chain rule makes the oracle's partials composite computations, so they
/// get a few ulps of slack; infinities are checked only on the value.
impl<S: Case<Point = f64>> Case for Grad<S> {
    type Point = Grad<f64>;
    const NAME: &'static str = "Grad";
    type Exact = Grad<Interval>;
    fn exact(lo: f64, hi: f64, t: f64) -> Grad<Interval> {
        Grad::variable_u(Interval::point(at(lo, hi, t)))
    }
    fn all_bounds(&self) -> Vec<Interval> {
        vec![self.f.bounds(), self.du.bounds(), self.dv.bounds()]
    }
    fn confirm(&self, q: &Grad<Interval>, tol: &Tolerance) -> Result<(), String> {
        let partial = Tolerance {
            relative: tol.relative.max(64.0 * f64::EPSILON),
            in_domain: [tol.in_domain[0]; 3],
            ..*tol
        };
        confirm_component(&self.f, &q.f, 0, tol).map_err(|e| format!("value: {e}"))?;
        confirm_component(&self.du, &q.du, 1, &partial).map_err(|e| format!("d/du: {e}"))?;
        confirm_component(&self.dv, &q.dv, 2, &partial).map_err(|e| format!("d/dv: {e}"))
    }
    fn input(lo: f64, hi: f64) -> Self {
        Grad::variable_u(S::input(lo, hi))
    }
    fn point(lo: f64, hi: f64, t: f64) -> Grad<f64> {
        Grad::variable_u(at(lo, hi, t))
    }
    fn check(&self, p: &Grad<f64>, tol: &Tolerance) -> Result<(), String> {
        check_component(&self.f, p.f, 0, tol).map_err(|e| format!("value: {e}"))?;
        let partial = Tolerance {
            strict_infinities: false,
            relative: tol.relative.max(64.0 * f64::EPSILON),
            in_domain: [tol.in_domain[0]; 3],
            ..*tol
        };
        check_component(&self.du, p.du, 1, &partial).map_err(|e| format!("d/du: {e}"))?;
        check_component(&self.dv, p.dv, 2, &partial).map_err(|e| format!("d/dv: {e}"))
    }
}
