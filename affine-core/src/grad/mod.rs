//! [`Grad`]: forward-mode automatic differentiation in the two surface
//! parameters, the paper's proposed alternative to divided differences
//! (section 3.3: `ln` of `(f, f_u, f_v)` is `(ln f, f_u/f, f_v/f)`).
//!
//! A `Grad<S>` is `(f, ∂f/∂u, ∂f/∂v)`; every operation applies the chain rule
//! with `S`'s own operations. Over a range type each chain-rule expression is
//! a sound enclosure of the true partial at every point of the range (it is
//! built from sound operations on enclosures of the inputs), so the partials
//! of a `Grad<Interval>` or `Grad<Affine>` enclose the true partials over the
//! whole region; dependency effects can only widen them.
//!
//! # Non-smooth operations
//! - `step`, `floor`, `ceil`, `round`, `sign`: zero derivative (the jumps
//!   are ignored, as RenderMan's point derivatives would see them almost
//!   everywhere).
//! - `abs`: `sign(f) * f'` (so `0` at `f = 0`; over a range holding 0 the
//!   enclosure covers both one-sided derivatives).
//! - `fract`, `modulo`: `f'`, the derivative of `x - m*floor(x/m)` ignoring
//!   the jumps.
//! - `min`, `max`, `clamp`: the derivative of the operand that is selected,
//!   chosen with [`Scalar::select`] on a `step` mask of the operands, so over
//!   a range where either operand can win the result encloses both.
//! - `smoothstep`: the Hermite derivative inside `[e0, e1)`, zero outside,
//!   by the same masked selection.
//!
//! ```
//! use affine_core::{Grad, Scalar};
//! let u = Grad::variable_u(2.0f64);
//! let f = u.sqr().ln(); // ln(u^2): d/du = 2/u
//! assert_eq!(f.du, 1.0);
//! assert_eq!(f.dv, 0.0);
//! ```

use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::counter::{count, Op};
use crate::deriv::Differential;
use crate::{Interval, Scalar, Truth};

/// A value with its partial derivatives in the surface parameters `u` and `v`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grad<S> {
    /// The value at the shading point.
    pub f: S,
    /// `∂f/∂u`.
    pub du: S,
    /// `∂f/∂v`.
    pub dv: S,
}

impl<S> Grad<S> {
    /// The value `f` with partials `du = ∂f/∂u`, `dv = ∂f/∂v`.
    #[inline]
    pub fn new(f: S, du: S, dv: S) -> Self {
        Grad { f, du, dv }
    }
}

impl<S: Scalar> Grad<S> {
    /// A value with zero partials.
    #[inline]
    pub fn constant(x: S) -> Self {
        Grad {
            f: x,
            du: S::cst(0.0),
            dv: S::cst(0.0),
        }
    }

    /// The parameter `u` itself at the value `x`: partials `(1, 0)`.
    #[inline]
    pub fn variable_u(x: S) -> Self {
        Grad {
            f: x,
            du: S::cst(1.0),
            dv: S::cst(0.0),
        }
    }

    /// The parameter `v` itself at the value `x`: partials `(0, 1)`.
    #[inline]
    pub fn variable_v(x: S) -> Self {
        Grad {
            f: x,
            du: S::cst(0.0),
            dv: S::cst(1.0),
        }
    }

    /// The value at the shading point.
    #[inline]
    pub fn value(&self) -> S {
        self.f.clone()
    }

    /// The result of a function with value `f` and derivative `k` at
    /// `self.f`: `(f, k * du, k * dv)` (the chain rule).
    #[inline]
    fn chain(&self, f: S, k: S) -> Self {
        count(Op::Grad);
        Grad {
            f,
            du: self.du.clone() * k.clone(),
            dv: self.dv.clone() * k,
        }
    }

    /// A result with zero partials (piecewise-constant functions).
    #[inline]
    fn flat(f: S) -> Self {
        count(Op::Grad);
        Grad::constant(f)
    }
}

impl<S: Scalar> Differential<S> for Grad<S> {
    #[inline]
    fn constant(x: S) -> Self {
        Grad::constant(x)
    }
    #[inline]
    fn value(&self) -> S {
        self.f.clone()
    }
    /// The exact partial `∂f/∂u` (the step is not needed).
    #[inline]
    fn du(&self, _du: &S) -> S {
        self.du.clone()
    }
    /// The exact partial `∂f/∂v` (the step is not needed).
    #[inline]
    fn dv(&self, _dv: &S) -> S {
        self.dv.clone()
    }
}

impl<S: Scalar> Add for Grad<S> {
    type Output = Grad<S>;
    #[inline]
    fn add(self, o: Grad<S>) -> Grad<S> {
        count(Op::Grad);
        Grad {
            f: self.f + o.f,
            du: self.du + o.du,
            dv: self.dv + o.dv,
        }
    }
}

impl<S: Scalar> Sub for Grad<S> {
    type Output = Grad<S>;
    #[inline]
    fn sub(self, o: Grad<S>) -> Grad<S> {
        count(Op::Grad);
        Grad {
            f: self.f - o.f,
            du: self.du - o.du,
            dv: self.dv - o.dv,
        }
    }
}

impl<S: Scalar> Mul for Grad<S> {
    type Output = Grad<S>;
    /// `(fg)' = f'g + fg'`.
    #[inline]
    fn mul(self, o: Grad<S>) -> Grad<S> {
        count(Op::Grad);
        Grad {
            du: self.du * o.f.clone() + self.f.clone() * o.du,
            dv: self.dv * o.f.clone() + self.f.clone() * o.dv,
            f: self.f * o.f,
        }
    }
}

impl<S: Scalar> Div for Grad<S> {
    type Output = Grad<S>;
    /// `q = f/g`, `q' = (f' - q g')/g`.
    #[inline]
    fn div(self, o: Grad<S>) -> Grad<S> {
        count(Op::Grad);
        let q = self.f / o.f.clone();
        Grad {
            du: (self.du - q.clone() * o.du) / o.f.clone(),
            dv: (self.dv - q.clone() * o.dv) / o.f,
            f: q,
        }
    }
}

impl<S: Scalar> Neg for Grad<S> {
    type Output = Grad<S>;
    #[inline]
    fn neg(self) -> Grad<S> {
        count(Op::Grad);
        Grad {
            f: -self.f,
            du: -self.du,
            dv: -self.dv,
        }
    }
}

macro_rules! grad_f32_op {
    ($tr:ident, $m:ident, $via:ident) => {
        /// Arithmetic with a uniform constant (the same as the
        /// [`Scalar`] method of the matching name).
        impl<S: Scalar> $tr<f32> for Grad<S> {
            type Output = Grad<S>;
            #[inline]
            fn $m(self, c: f32) -> Grad<S> {
                Scalar::$via(&self, c)
            }
        }
    };
}
grad_f32_op!(Add, add, add_f32);
grad_f32_op!(Sub, sub, sub_f32);
grad_f32_op!(Mul, mul, mul_f32);
grad_f32_op!(Div, div, div_f32);

/// Whether a partial is exactly zero over its whole range (a uniform exponent,
/// say), which lets `pow` skip the `ln` term that is undefined at a zero base.
#[inline]
fn is_zero<S: Scalar>(x: &S) -> bool {
    let b = x.bounds();
    b.lo() == 0.0 && b.hi() == 0.0
}

impl<S: Scalar> Scalar for Grad<S> {
    const CORRELATED: bool = S::CORRELATED;

    #[inline]
    fn cst(x: f32) -> Self {
        Grad::constant(S::cst(x))
    }

    /// The bounds of the value `f`.
    #[inline]
    fn bounds(&self) -> Interval {
        self.f.bounds()
    }

    /// The centre of the value `f`.
    #[inline]
    fn center(&self) -> f64 {
        self.f.center()
    }

    #[inline]
    fn add_f32(&self, c: f32) -> Self {
        count(Op::Grad);
        Grad {
            f: self.f.add_f32(c),
            du: self.du.clone(),
            dv: self.dv.clone(),
        }
    }
    #[inline]
    fn sub_f32(&self, c: f32) -> Self {
        count(Op::Grad);
        Grad {
            f: self.f.sub_f32(c),
            du: self.du.clone(),
            dv: self.dv.clone(),
        }
    }
    #[inline]
    fn rsub_f32(&self, c: f32) -> Self {
        count(Op::Grad);
        Grad {
            f: self.f.rsub_f32(c),
            du: -self.du.clone(),
            dv: -self.dv.clone(),
        }
    }
    #[inline]
    fn mul_f32(&self, c: f32) -> Self {
        count(Op::Grad);
        Grad {
            f: self.f.mul_f32(c),
            du: self.du.mul_f32(c),
            dv: self.dv.mul_f32(c),
        }
    }
    #[inline]
    fn div_f32(&self, c: f32) -> Self {
        count(Op::Grad);
        Grad {
            f: self.f.div_f32(c),
            du: self.du.div_f32(c),
            dv: self.dv.div_f32(c),
        }
    }
    /// `c/f`, derivative `-c f'/f^2 = -(c/f) f'/f`.
    #[inline]
    fn rdiv_f32(&self, c: f32) -> Self {
        let q = self.f.rdiv_f32(c);
        let k = -(q.clone() / self.f.clone());
        self.chain(q, k)
    }

    /// `(f^2)' = 2 f f'`.
    #[inline]
    fn sqr(&self) -> Self {
        self.chain(self.f.sqr(), self.f.mul_f32(2.0))
    }
    /// `(1/f)' = -f'/f^2 = -r^2 f'` with `r = 1/f`.
    #[inline]
    fn recip(&self) -> Self {
        let r = self.f.recip();
        let k = -r.sqr();
        self.chain(r, k)
    }
    /// `(sqrt f)' = f' / (2 sqrt f)`.
    #[inline]
    fn sqrt(&self) -> Self {
        let s = self.f.sqrt();
        let k = s.mul_f32(2.0).recip();
        self.chain(s, k)
    }
    /// `(f^-1/2)' = -f'/2 f^-3/2 = -r^3/2 f'` with `r = f^-1/2`.
    #[inline]
    fn inversesqrt(&self) -> Self {
        let r = self.f.inversesqrt();
        let k = (r.sqr() * r.clone()).mul_f32(-0.5);
        self.chain(r, k)
    }
    /// `(e^f)' = e^f f'`.
    #[inline]
    fn exp(&self) -> Self {
        let e = self.f.exp();
        self.chain(e.clone(), e)
    }
    /// `(ln f)' = f'/f`.
    #[inline]
    fn ln(&self) -> Self {
        self.chain(self.f.ln(), self.f.recip())
    }
    /// `(log_b f)' = f'/(f ln b)`, with `ln b` computed in `S` (so a range
    /// type encloses it rigorously rather than trusting a rounded constant).
    #[inline]
    fn log(&self, base: f32) -> Self {
        let k = (self.f.clone() * S::cst(base).ln()).recip();
        self.chain(self.f.log(base), k)
    }
    /// `z = f^e`: `z' = e f^(e-1) f' + z ln(f) e'`.
    ///
    /// The second term is dropped when `e'` is certainly zero (a uniform
    /// exponent), so a zero base keeps a finite derivative there; with a
    /// varying exponent a point at `f = 0` gets a NaN derivative (the
    /// `0 * ln 0` of the formula).
    #[inline]
    fn pow(&self, e: &Self) -> Self {
        count(Op::Grad);
        let z = self.f.pow(&e.f);
        let k = e.f.clone() * self.f.pow(&e.f.sub_f32(1.0));
        let mut du = self.du.clone() * k.clone();
        let mut dv = self.dv.clone() * k;
        let (zero_u, zero_v) = (is_zero(&e.du), is_zero(&e.dv));
        if !(zero_u && zero_v) {
            let zl = z.clone() * self.f.ln();
            if !zero_u {
                du = du + zl.clone() * e.du.clone();
            }
            if !zero_v {
                dv = dv + zl * e.dv.clone();
            }
        }
        Grad { f: z, du, dv }
    }
    /// `(f^e)' = e f^(e-1) f'` for a uniform `e`.
    ///
    /// `e - 1` is used as an `f32` exponent only when it is exact in `f32`
    /// (always, except for tiny `e`); otherwise the derivative is formed as
    /// `e * f^e / f`, which needs no rounded constant.
    #[inline]
    fn powf(&self, e: f32) -> Self {
        let z = self.f.powf(e);
        if e == 0.0 {
            // f^0 = 1 everywhere (IEEE pow(x, 0) = 1 even at 0): flat, with
            // no 0 * f^-1 to turn into NaN at a zero base.
            return Grad::flat(z);
        }
        let em1 = e as f64 - 1.0;
        let k = if (em1 as f32) as f64 == em1 {
            self.f.powf(em1 as f32).mul_f32(e)
        } else {
            z.mul_f32(e) / self.f.clone()
        };
        self.chain(z, k)
    }
    /// `(sin f)' = cos(f) f'`.
    #[inline]
    fn sin(&self) -> Self {
        let (s, c) = self.f.sin_cos();
        self.chain(s, c)
    }
    /// `(cos f)' = -sin(f) f'`.
    #[inline]
    fn cos(&self) -> Self {
        let (s, c) = self.f.sin_cos();
        self.chain(c, -s)
    }
    /// Both from one `sin_cos` of the value.
    #[inline]
    fn sin_cos(&self) -> (Self, Self) {
        let (s, c) = self.f.sin_cos();
        (self.chain(s.clone(), c.clone()), self.chain(c, -s))
    }
    /// `(tan f)' = (1 + tan^2 f) f'`.
    #[inline]
    fn tan(&self) -> Self {
        let t = self.f.tan();
        let k = t.sqr().add_f32(1.0);
        self.chain(t, k)
    }
    /// `(asin f)' = f' / sqrt(1 - f^2)`.
    #[inline]
    fn asin(&self) -> Self {
        let k = self.f.sqr().rsub_f32(1.0).inversesqrt();
        self.chain(self.f.asin(), k)
    }
    /// `(acos f)' = -f' / sqrt(1 - f^2)`.
    #[inline]
    fn acos(&self) -> Self {
        let k = -self.f.sqr().rsub_f32(1.0).inversesqrt();
        self.chain(self.f.acos(), k)
    }
    /// `(atan f)' = f' / (1 + f^2)`.
    #[inline]
    fn atan(&self) -> Self {
        let k = self.f.sqr().add_f32(1.0).recip();
        self.chain(self.f.atan(), k)
    }
    /// `θ = atan2(y, x)`: `θ' = (x y' - y x') / (x^2 + y^2)`.
    #[inline]
    fn atan2(&self, x: &Self) -> Self {
        count(Op::Grad);
        let y = self;
        let r2 = (x.f.sqr() + y.f.sqr()).recip();
        Grad {
            f: y.f.atan2(&x.f),
            du: (x.f.clone() * y.du.clone() - y.f.clone() * x.du.clone()) * r2.clone(),
            dv: (x.f.clone() * y.dv.clone() - y.f.clone() * x.dv.clone()) * r2,
        }
    }
    /// `|f|' = sign(f) f'`.
    #[inline]
    fn abs(&self) -> Self {
        self.chain(self.f.abs(), self.f.sign())
    }
    /// Zero derivative.
    #[inline]
    fn sign(&self) -> Self {
        Grad::flat(self.f.sign())
    }
    /// Zero derivative.
    #[inline]
    fn floor(&self) -> Self {
        Grad::flat(self.f.floor())
    }
    /// Zero derivative.
    #[inline]
    fn ceil(&self) -> Self {
        Grad::flat(self.f.ceil())
    }
    /// Zero derivative.
    #[inline]
    fn round(&self) -> Self {
        Grad::flat(self.f.round())
    }
    /// `f'` (the jumps of `x - floor(x)` are ignored).
    #[inline]
    fn fract(&self) -> Self {
        count(Op::Grad);
        Grad {
            f: self.f.fract(),
            du: self.du.clone(),
            dv: self.dv.clone(),
        }
    }
    /// `f'` (the jumps of `x - m*floor(x/m)` are ignored).
    #[inline]
    fn modulo(&self, m: f32) -> Self {
        count(Op::Grad);
        Grad {
            f: self.f.modulo(m),
            du: self.du.clone(),
            dv: self.dv.clone(),
        }
    }
    /// The partials of the smaller operand: with `m = step(o, self)` (1 where
    /// `self >= o`, so `o` is the minimum), `select(m, o', self')`.
    #[inline]
    fn min(&self, o: &Self) -> Self {
        count(Op::Grad);
        let m = S::step(&o.f, &self.f);
        Grad {
            f: self.f.min(&o.f),
            du: S::select(&m, &o.du, &self.du),
            dv: S::select(&m, &o.dv, &self.dv),
        }
    }
    /// The partials of the larger operand: with `m = step(o, self)` (1 where
    /// `self >= o`), `select(m, self', o')`.
    #[inline]
    fn max(&self, o: &Self) -> Self {
        count(Op::Grad);
        let m = S::step(&o.f, &self.f);
        Grad {
            f: self.f.max(&o.f),
            du: S::select(&m, &self.du, &o.du),
            dv: S::select(&m, &self.dv, &o.dv),
        }
    }
    /// `f'` where `lo <= f <= hi`, zero outside: two nested selects on
    /// `step(lo, f)` and `step(f, hi)`.
    /// The value shrinks to `[lo, hi]`; the partials stay (the knowledge is
    /// about the value, not about how it changes).
    #[inline]
    fn known_within(&self, lo: f32, hi: f32) -> Self {
        Grad {
            f: self.f.known_within(lo, hi),
            du: self.du.clone(),
            dv: self.dv.clone(),
        }
    }

    #[inline]
    fn clamp(&self, lo: f32, hi: f32) -> Self {
        count(Op::Grad);
        let above_lo = S::step(&S::cst(lo), &self.f);
        let below_hi = S::step(&self.f, &S::cst(hi));
        let zero = S::cst(0.0);
        let pick = |d: &S| S::select(&above_lo, &S::select(&below_hi, d, &zero), &zero);
        Grad {
            f: self.f.clamp(lo, hi),
            du: pick(&self.du),
            dv: pick(&self.dv),
        }
    }
    /// Zero derivative.
    #[inline]
    fn step(edge: &Self, x: &Self) -> Self {
        Grad::flat(S::step(&edge.f, &x.f))
    }
    /// Inside `e0 <= x < e1`, with `w = e1 - e0` and `t = (x - e0)/w`:
    /// `s' = 6 t (1 - t) t'`, `t' = (x' - e0' - t (e1' - e0'))/w`; zero
    /// outside (selected on `step(e0, x)` and `step(e1, x)`, matching the
    /// point rule's test order, so `e0 >= e1` is a flat step). `t` is
    /// clamped to `[0, 1]` (a no-op inside) to keep range enclosures tight.
    #[inline]
    fn smoothstep(e0: &Self, e1: &Self, x: &Self) -> Self {
        count(Op::Grad);
        let w = e1.f.clone() - e0.f.clone();
        let t = ((x.f.clone() - e0.f.clone()) / w.clone()).clamp(0.0, 1.0);
        let ds_dt = (t.clone() * t.rsub_f32(1.0)).mul_f32(6.0);
        let dt = |dx: &S, de0: &S, de1: &S| {
            (dx.clone() - de0.clone() - t.clone() * (de1.clone() - de0.clone())) / w.clone()
        };
        let inside_u = ds_dt.clone() * dt(&x.du, &e0.du, &e1.du);
        let inside_v = ds_dt * dt(&x.dv, &e0.dv, &e1.dv);
        let past_e0 = S::step(&e0.f, &x.f);
        let past_e1 = S::step(&e1.f, &x.f);
        let zero = S::cst(0.0);
        let pick = |d: &S| S::select(&past_e0, &S::select(&past_e1, &zero, d), &zero);
        Grad {
            f: S::smoothstep(&e0.f, &e1.f, &x.f),
            du: pick(&inside_u),
            dv: pick(&inside_v),
        }
    }
    /// `(a + t(b - a))' = a' + t'(b - a) + t(b' - a')`.
    #[inline]
    fn mix(a: &Self, b: &Self, t: &Self) -> Self {
        count(Op::Grad);
        let ba = b.f.clone() - a.f.clone();
        let d = |da: &S, db: &S, dt: &S| {
            da.clone() + dt.clone() * ba.clone() + t.f.clone() * (db.clone() - da.clone())
        };
        Grad {
            f: S::mix(&a.f, &b.f, &t.f),
            du: d(&a.du, &b.du, &t.du),
            dv: d(&a.dv, &b.dv, &t.dv),
        }
    }
    /// The decision of the value's mask (the partials of a mask say nothing
    /// about which branch runs).
    #[inline]
    fn decide(&self) -> Truth {
        self.f.decide()
    }
    /// Each component merged with the value's mask:
    /// `(select(m, a, b), select(m, a', b'), ...)`: the derivative of the
    /// branch taken (the jump of the condition itself is ignored, as in
    /// `step`); over a range where both can run, an enclosure of both.
    #[inline]
    fn select(mask: &Self, then: &Self, otherwise: &Self) -> Self {
        count(Op::Grad);
        Grad {
            f: S::select(&mask.f, &then.f, &otherwise.f),
            du: S::select(&mask.f, &then.du, &otherwise.du),
            dv: S::select(&mask.f, &then.dv, &otherwise.dv),
        }
    }
}

#[cfg(test)]
mod tests;

/// Containment of Grad values and partials over Interval and Affine regions:
/// the partials of a range Grad must enclose the f64 partials at every
/// sampled point.
#[cfg(test)]
mod range_tests;
