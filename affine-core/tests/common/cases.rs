//! How each range type is fed inputs and checked against its point oracle.
//!
//! A [`Case`] is a range type together with the point type that is its oracle
//! (f64 for `Interval` and `Affine`, `Deriv<f64>` for `Deriv<_>`, `Grad<f64>`
//! for `Grad<_>`). `input(lo, hi)` makes a fresh, independent input over a
//! range; `point(x, ...)` makes the matching point input; `check` says whether
//! every finite component of a point result lies in the matching enclosure.

use affine_core::{Affine, Decoration, Deriv, Grad, Interval, Scalar};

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
    /// `Ok` when every finite component of `p` lies inside the matching enclosure.
    fn check(&self, p: &Self::Point, strict_infinities: bool) -> Result<(), String>;
    /// The decoration of the main value.
    fn decoration(&self) -> Decoration {
        self.bounds().decoration()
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
/// NaN oracle values (outside the domain) are not checked here. An infinite
/// oracle value from a single operation on finite inputs means the exact
/// result overflowed (or sits at a pole), so the enclosure must reach that
/// infinity; through a chain of operations an infinity may be an artefact of
/// the oracle's own overflow and is skipped.
pub fn encloses(iv: Interval, x: f64, strict_infinities: bool) -> Result<(), String> {
    if iv.lo().is_nan() || iv.hi().is_nan() || iv.lo() > iv.hi() {
        return Err(format!("malformed enclosure {iv:?}"));
    }
    if x.is_nan() {
        return Ok(());
    }
    if x.is_infinite() {
        let reached = if x > 0.0 { iv.hi() == f64::INFINITY } else { iv.lo() == f64::NEG_INFINITY };
        return if reached || !strict_infinities {
            Ok(())
        } else {
            Err(format!("{x} not reached by {iv:?}"))
        };
    }
    if iv.contains(x) {
        Ok(())
    } else {
        Err(format!("{x:e} outside {iv:?}"))
    }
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
    fn input(lo: f64, hi: f64) -> Self {
        Interval::new(lo, hi)
    }
    fn point(lo: f64, hi: f64, t: f64) -> f64 {
        at(lo, hi, t)
    }
    fn check(&self, p: &f64, strict: bool) -> Result<(), String> {
        encloses(*self, *p, strict)
    }
}

impl Case for Affine {
    type Point = f64;
    const NAME: &'static str = "Affine";
    fn input(lo: f64, hi: f64) -> Self {
        Affine::from_range(lo, hi)
    }
    fn point(lo: f64, hi: f64, t: f64) -> f64 {
        at(lo, hi, t)
    }
    fn check(&self, p: &f64, strict: bool) -> Result<(), String> {
        encloses(self.bounds(), *p, strict)
    }
}

/// Divided-difference triples: each of the three components is an independent
/// input over its own (shifted) range, checked against `Deriv<f64>` sampled at
/// the same relative position in each range.
impl<S: Case<Point = f64>> Case for Deriv<S> {
    type Point = Deriv<f64>;
    const NAME: &'static str = "Deriv";
    fn input(lo: f64, hi: f64) -> Self {
        let (ulo, uhi) = shifted(lo, hi, 1.0);
        let (vlo, vhi) = shifted(lo, hi, -1.0);
        Deriv::new(S::input(lo, hi), S::input(ulo, uhi), S::input(vlo, vhi))
    }
    fn point(lo: f64, hi: f64, t: f64) -> Deriv<f64> {
        let (ulo, uhi) = shifted(lo, hi, 1.0);
        let (vlo, vhi) = shifted(lo, hi, -1.0);
        Deriv::new(at(lo, hi, t), at(ulo, uhi, t), at(vlo, vhi, t))
    }
    fn check(&self, p: &Deriv<f64>, strict: bool) -> Result<(), String> {
        self.f.check(&p.f, strict).map_err(|e| format!("f: {e}"))?;
        self.fu.check(&p.fu, strict).map_err(|e| format!("fu: {e}"))?;
        self.fv.check(&p.fv, strict).map_err(|e| format!("fv: {e}"))
    }
}

/// Automatic differentiation: the input is the variable `u` (d/du = 1,
/// d/dv = 0); every component must enclose `Grad<f64>` at the sampled point.
/// Derivatives of a single operation may be infinite at poles and domain
/// edges, so infinities are checked only on the value.
impl<S: Case<Point = f64>> Case for Grad<S> {
    type Point = Grad<f64>;
    const NAME: &'static str = "Grad";
    fn input(lo: f64, hi: f64) -> Self {
        Grad::variable_u(S::input(lo, hi))
    }
    fn point(lo: f64, hi: f64, t: f64) -> Grad<f64> {
        Grad::variable_u(at(lo, hi, t))
    }
    fn check(&self, p: &Grad<f64>, strict: bool) -> Result<(), String> {
        self.v.check(&p.v, strict).map_err(|e| format!("value: {e}"))?;
        self.du.check(&p.du, false).map_err(|e| format!("d/du: {e}"))?;
        self.dv.check(&p.dv, false).map_err(|e| format!("d/dv: {e}"))
    }
}
