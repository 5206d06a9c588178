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
        self.chain(self.f.sin(), self.f.cos())
    }
    /// `(cos f)' = -sin(f) f'`.
    #[inline]
    fn cos(&self) -> Self {
        self.chain(self.f.cos(), -self.f.sin())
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
mod tests {
    use super::*;

    /// Check an operation's value and partials at `u` against the analytic
    /// derivative and against central finite differences of the f64 function.
    fn check(
        name: &str,
        op: impl Fn(&Grad<f64>) -> Grad<f64>,
        f: impl Fn(f64) -> f64,
        df: impl Fn(f64) -> f64,
        us: &[f64],
    ) {
        for &u in us {
            // A chain through u: x = u (du = 1) and also x = 3u - v (du = 3, dv = -1)
            // to exercise both partials.
            let g = op(&Grad::variable_u(u));
            assert!(
                (g.f - f(u)).abs() <= 1e-14 * f(u).abs().max(1.0),
                "{name}({u}) value {} vs {}",
                g.f,
                f(u)
            );
            let want = df(u);
            assert!(
                (g.du - want).abs() <= 1e-12 * want.abs().max(1.0),
                "{name}'({u}) = {} vs analytic {want}",
                g.du
            );
            assert_eq!(g.dv, 0.0, "{name} dv");
            let h = 1e-6 * u.abs().max(1.0);
            let fd = (f(u + h) - f(u - h)) / (2.0 * h);
            assert!(
                (g.du - fd).abs() <= 1e-6 * want.abs().max(1.0),
                "{name}'({u}) = {} vs finite difference {fd}",
                g.du
            );
            let x = Grad::new(u, 3.0, -1.0);
            let g2 = op(&x);
            assert!(
                (g2.du - 3.0 * want).abs() <= 3e-12 * want.abs().max(1.0),
                "{name} chain du"
            );
            assert!(
                (g2.dv + want).abs() <= 1e-12 * want.abs().max(1.0),
                "{name} chain dv"
            );
        }
    }

    const ANY: [f64; 6] = [-2.3, -0.7, -0.1, 0.3, 0.9, 2.6];
    const POS: [f64; 5] = [0.05, 0.4, 1.0, 2.5, 7.0];
    const UNIT: [f64; 5] = [-0.9, -0.4, 0.05, 0.5, 0.85];

    #[test]
    fn grad_unary_smooth_ops() {
        check("sqr", |x| x.sqr(), |x| x * x, |x| 2.0 * x, &ANY);
        check(
            "recip",
            |x| x.recip(),
            |x| 1.0 / x,
            |x| -1.0 / (x * x),
            &POS,
        );
        check("sqrt", |x| x.sqrt(), f64::sqrt, |x| 0.5 / x.sqrt(), &POS);
        check(
            "inversesqrt",
            |x| x.inversesqrt(),
            |x| 1.0 / x.sqrt(),
            |x| -0.5 * x.powf(-1.5),
            &POS,
        );
        check("exp", |x| x.exp(), f64::exp, f64::exp, &ANY);
        check("ln", |x| x.ln(), f64::ln, |x| 1.0 / x, &POS);
        check(
            "log",
            |x| x.log(10.0),
            f64::log10,
            |x| 1.0 / (x * 10f64.ln()),
            &POS,
        );
        check(
            "powf",
            |x| x.powf(2.5),
            |x| x.powf(2.5),
            |x| 2.5 * x.powf(1.5),
            &POS,
        );
        check(
            "powf_int_neg_base",
            |x| x.powf(3.0),
            |x| x.powi(3),
            |x| 3.0 * x * x,
            &ANY,
        );
        check(
            "powf_tiny",
            |x| x.powf(1e-9),
            |x| x.powf(1e-9f32 as f64),
            |x| 1e-9f32 as f64 * x.powf(1e-9f32 as f64 - 1.0),
            &POS,
        );
        check("sin", |x| x.sin(), f64::sin, f64::cos, &ANY);
        check("cos", |x| x.cos(), f64::cos, |x| -x.sin(), &ANY);
        check(
            "tan",
            |x| x.tan(),
            f64::tan,
            |x| 1.0 / (x.cos() * x.cos()),
            &UNIT,
        );
        check(
            "asin",
            |x| x.asin(),
            f64::asin,
            |x| 1.0 / (1.0 - x * x).sqrt(),
            &UNIT,
        );
        check(
            "acos",
            |x| x.acos(),
            f64::acos,
            |x| -1.0 / (1.0 - x * x).sqrt(),
            &UNIT,
        );
        check(
            "atan",
            |x| x.atan(),
            f64::atan,
            |x| 1.0 / (1.0 + x * x),
            &ANY,
        );
        check("neg", |x| -*x, |x| -x, |_| -1.0, &ANY);
        check("add_f32", |x| x.add_f32(1.5), |x| x + 1.5, |_| 1.0, &ANY);
        check("sub_f32", |x| x.sub_f32(1.5), |x| x - 1.5, |_| 1.0, &ANY);
        check("rsub_f32", |x| x.rsub_f32(1.5), |x| 1.5 - x, |_| -1.0, &ANY);
        check("mul_f32", |x| x.mul_f32(1.5), |x| x * 1.5, |_| 1.5, &ANY);
        check("div_f32", |x| x.div_f32(4.0), |x| x / 4.0, |_| 0.25, &ANY);
        check(
            "rdiv_f32",
            |x| x.rdiv_f32(3.0),
            |x| 3.0 / x,
            |x| -3.0 / (x * x),
            &POS,
        );
        check(
            "ops_f32",
            |x| (*x * 2.0 + 1.0 - 0.5) / 4.0,
            |x| (x * 2.0 + 0.5) / 4.0,
            |_| 0.5,
            &ANY,
        );
    }

    #[test]
    fn grad_binary_smooth_ops() {
        // Each binary op with both operands depending on u: a = u^2 + 1, b = sin(u) + 2.
        let a = |u: f64| u * u + 1.0;
        let b = |u: f64| u.sin() + 2.0;
        let da = |u: f64| 2.0 * u;
        let db = |u: f64| u.cos();
        let ga = |x: &Grad<f64>| x.sqr().add_f32(1.0);
        let gb = |x: &Grad<f64>| x.sin().add_f32(2.0);
        check(
            "add",
            |x| ga(x) + gb(x),
            |u| a(u) + b(u),
            |u| da(u) + db(u),
            &ANY,
        );
        check(
            "sub",
            |x| ga(x) - gb(x),
            |u| a(u) - b(u),
            |u| da(u) - db(u),
            &ANY,
        );
        check(
            "mul",
            |x| ga(x) * gb(x),
            |u| a(u) * b(u),
            |u| da(u) * b(u) + a(u) * db(u),
            &ANY,
        );
        check(
            "div",
            |x| ga(x) / gb(x),
            |u| a(u) / b(u),
            |u| (da(u) * b(u) - a(u) * db(u)) / (b(u) * b(u)),
            &ANY,
        );
        check(
            "pow",
            |x| ga(x).pow(&gb(x)),
            |u| a(u).powf(b(u)),
            |u| a(u).powf(b(u)) * (db(u) * a(u).ln() + b(u) * da(u) / a(u)),
            &ANY,
        );
        check(
            "atan2",
            |x| gb(x).atan2(&(*x - Grad::cst(0.5))),
            |u| b(u).atan2(u - 0.5),
            |u| ((u - 0.5) * db(u) - b(u)) / ((u - 0.5) * (u - 0.5) + b(u) * b(u)),
            &ANY,
        );
        check(
            "mix",
            |x| Grad::mix(&ga(x), &gb(x), &x.sin()),
            |u| a(u) + u.sin() * (b(u) - a(u)),
            |u| da(u) + u.cos() * (b(u) - a(u)) + u.sin() * (db(u) - da(u)),
            &ANY,
        );
        // smoothstep with moving edges e0 = u - 1, e1 = 2u + 2 around x = u/2:
        // inside the ramp for -4/3 < u <= 2.
        let inside = [-1.2, -0.5, -0.1, 0.3, 0.9, 1.9];
        check(
            "smoothstep",
            |x| Grad::smoothstep(&(*x - Grad::cst(1.0)), &(*x * 2.0 + 2.0), &(*x * 0.5)),
            |u| {
                let t = (0.5 * u - (u - 1.0)) / ((2.0 * u + 2.0) - (u - 1.0));
                3.0 * t * t - 2.0 * t * t * t
            },
            |u| {
                let (n, d) = (1.0 - 0.5 * u, u + 3.0);
                let t = n / d;
                let dt = (-0.5 * d - n) / (d * d);
                6.0 * t * (1.0 - t) * dt
            },
            &inside,
        );
        check(
            "smoothstep_fixed",
            |x| Grad::smoothstep(&Grad::cst(-1.0), &Grad::cst(2.0), x),
            |u| f64::smoothstep(&-1.0, &2.0, &u),
            |u| {
                let t = (u + 1.0) / 3.0;
                if (0.0..1.0).contains(&t) {
                    2.0 * t * (1.0 - t)
                } else {
                    0.0
                }
            },
            &[-2.3, -0.7, -0.1, 0.3, 0.9, 2.6, 5.0],
        );
    }

    #[test]
    fn grad_chains() {
        // f = exp(sin(u^2)) * sqrt(1 + u^2) / atan(u + 3)
        check(
            "chain",
            |x| x.sqr().sin().exp() * x.sqr().add_f32(1.0).sqrt() / x.add_f32(3.0).atan(),
            |u| (u * u).sin().exp() * (1.0 + u * u).sqrt() / (u + 3.0).atan(),
            |u| {
                let (a, b, c) = ((u * u).sin().exp(), (1.0 + u * u).sqrt(), (u + 3.0).atan());
                let da = a * (u * u).cos() * 2.0 * u;
                let db = u / b;
                let dc = 1.0 / (1.0 + (u + 3.0) * (u + 3.0));
                (da * b + a * db) / c - a * b * dc / (c * c)
            },
            &ANY,
        );
        // f = ln(cos(u)^2 + 2) ^ 1.5 + asin(u/3)
        check(
            "chain2",
            |x| x.cos().sqr().add_f32(2.0).ln().powf(1.5) + x.div_f32(3.0).asin(),
            |u| (u.cos().powi(2) + 2.0).ln().powf(1.5) + (u / 3.0).asin(),
            |u| {
                let g = u.cos().powi(2) + 2.0;
                1.5 * g.ln().sqrt() * (-2.0 * u.cos() * u.sin()) / g + 1.0 / (9.0 - u * u).sqrt()
            },
            &ANY,
        );
    }

    #[test]
    fn grad_two_variables() {
        // f(u, v) = u^2 v + sin(u v) at (0.7, 1.3).
        let (u0, v0) = (0.7f64, 1.3f64);
        let u = Grad::variable_u(u0);
        let v = Grad::variable_v(v0);
        let r = u.sqr() * v + (u * v).sin();
        assert!((r.du - (2.0 * u0 * v0 + v0 * (u0 * v0).cos())).abs() < 1e-14);
        assert!((r.dv - (u0 * u0 + u0 * (u0 * v0).cos())).abs() < 1e-14);
        assert_eq!(Differential::du(&r, &0.1), r.du);
        assert_eq!(Differential::dv(&r, &0.1), r.dv);
        assert_eq!(Differential::value(&r), r.f);
        // Divided differences of the same function approach the Grad partials.
        let h = 1e-7;
        let du = crate::Deriv::new(u0, u0 + h, u0);
        let dv = crate::Deriv::new(v0, v0, v0 + h);
        let d = du.sqr() * dv + (du * dv).sin();
        assert!((d.du(&h) - r.du).abs() < 1e-5);
        assert!((d.dv(&h) - r.dv).abs() < 1e-5);
    }

    #[test]
    fn grad_non_smooth_conventions() {
        let x = Grad::new(-1.25f64, 2.0, -3.0);
        for g in [
            x.floor(),
            x.ceil(),
            x.round(),
            x.sign(),
            Grad::step(&Grad::cst(0.0), &x),
        ] {
            assert_eq!((g.du, g.dv), (0.0, 0.0));
        }
        assert_eq!(x.floor().f, -2.0);
        assert_eq!(x.round().f, -1.0);
        let a = x.abs();
        assert_eq!((a.f, a.du, a.dv), (1.25, -2.0, 3.0));
        let f = x.fract();
        assert_eq!((f.f, f.du, f.dv), (0.75, 2.0, -3.0));
        let m = x.modulo(0.5);
        assert_eq!((m.f, m.du, m.dv), (0.25, 2.0, -3.0));
        let y = Grad::new(0.5f64, 7.0, 8.0);
        let mn = x.min(&y);
        assert_eq!((mn.f, mn.du, mn.dv), (-1.25, 2.0, -3.0));
        let mx = x.max(&y);
        assert_eq!((mx.f, mx.du, mx.dv), (0.5, 7.0, 8.0));
        let mn2 = y.min(&x);
        assert_eq!((mn2.f, mn2.du, mn2.dv), (-1.25, 2.0, -3.0));
        let mx2 = y.max(&x);
        assert_eq!((mx2.f, mx2.du, mx2.dv), (0.5, 7.0, 8.0));
        let c_in = x.clamp(-2.0, 0.0);
        assert_eq!((c_in.f, c_in.du, c_in.dv), (-1.25, 2.0, -3.0));
        let c_lo = x.clamp(-1.0, 0.0);
        assert_eq!((c_lo.f, c_lo.du, c_lo.dv), (-1.0, 0.0, 0.0));
        let c_hi = x.clamp(-3.0, -2.0);
        assert_eq!((c_hi.f, c_hi.du, c_hi.dv), (-2.0, 0.0, 0.0));
        // smoothstep outside its ramp and on a degenerate ramp is flat.
        let s = Grad::smoothstep(&Grad::cst(0.0), &Grad::cst(1.0), &x);
        assert_eq!((s.f, s.du, s.dv), (0.0, 0.0, 0.0));
        let s = Grad::smoothstep(&Grad::cst(-1.25), &Grad::cst(-1.25), &x);
        assert_eq!((s.f, s.du, s.dv), (1.0, 0.0, 0.0));
        let s = Grad::smoothstep(&Grad::cst(0.0), &Grad::cst(-2.0), &x);
        assert_eq!((s.f, s.du, s.dv), (0.0, 0.0, 0.0));
        // pow with a uniform exponent at a zero base stays finite.
        let z = Grad::variable_u(0.0f64).pow(&Grad::cst(2.0));
        assert_eq!((z.f, z.du), (0.0, 0.0));
        let z = Grad::variable_u(0.0f64).powf(1.0);
        assert_eq!((z.f, z.du), (0.0, 1.0));
        let z = Grad::variable_u(0.0f64).powf(0.0);
        assert_eq!((z.f, z.du, z.dv), (1.0, 0.0, 0.0));
    }

    #[test]
    fn grad_decide_select_constant() {
        let m = Grad::new(1.0f64, 5.0, 5.0);
        assert_eq!(m.decide(), Truth::True);
        assert_eq!(Grad::new(0.0f64, 1.0, 1.0).decide(), Truth::False);
        assert_eq!(Grad::new(0.5f64, 0.0, 0.0).decide(), Truth::Unknown);
        let a = Grad::new(1.0f64, 2.0, 3.0);
        let b = Grad::new(4.0f64, 5.0, 6.0);
        assert_eq!(Grad::select(&m, &a, &b), a);
        assert_eq!(Grad::select(&Grad::cst(0.0), &a, &b), b);
        let c = <Grad<f32> as Scalar>::cst(2.0);
        assert_eq!((c.f, c.du, c.dv), (2.0, 0.0, 0.0));
        assert_eq!(a.bounds(), 1.0f64.bounds());
        assert_eq!(a.center(), 1.0);
        let vu = Grad::variable_u(3.0f32);
        assert_eq!((vu.du, vu.dv), (1.0, 0.0));
        let vv = Grad::variable_v(3.0f32);
        assert_eq!((vv.du, vv.dv), (0.0, 1.0));
    }

    #[cfg(feature = "op-counter")]
    #[test]
    fn grad_ops_are_counted() {
        let x = Grad::variable_u(1.0f64);
        let (_, n) = crate::counter::measure(|| (x * x).sin() + x);
        assert_eq!(n.grad_ops, 3);
    }
}

/// Containment of Grad values and partials over Interval and Affine regions:
/// the partials of a range Grad must enclose the f64 partials at every
/// sampled point.
#[cfg(test)]
mod range_tests {
    use super::Grad;
    use crate::point::range_case;
    use crate::Scalar;

    /// Value and both partials.
    fn out<S: Scalar>(g: &Grad<S>) -> Vec<S> {
        vec![g.f.clone(), g.du.clone(), g.dv.clone()]
    }

    #[test]
    fn grad_range_smooth() {
        range_case!("grad smooth", [(0.3, 0.34), (1.2, 1.25)], |x| {
            let (u, v) = (
                Grad::variable_u(x[0].clone()),
                Grad::variable_v(x[1].clone()),
            );
            let w = u.clone() * v.clone();
            let chain = (u.sqr() * v.clone()).sin() * (-u.clone()).exp() / v.sqr().add_f32(1.0)
                + u.sqrt() * v.ln();
            [
                w.sqr(),
                w.recip(),
                w.sqrt(),
                w.inversesqrt(),
                w.exp(),
                w.ln(),
                w.log(10.0),
                w.powf(2.5),
                w.powf(-1.0),
                w.sin(),
                w.cos(),
                w.tan(),
                w.asin(),
                w.acos(),
                w.atan(),
                w.rdiv_f32(2.0),
                w.rsub_f32(2.0),
                w.div_f32(3.0),
                u.clone() + v.clone(),
                u.clone() - v.clone(),
                u.clone() / v.clone(),
                u.pow(&v),
                v.pow(&u),
                u.atan2(&v),
                v.atan2(&(u.clone() - Grad::cst(0.5))),
                Grad::mix(&u, &v, &u),
                Grad::smoothstep(&u, &v, &v.mul_f32(0.8)),
                chain,
            ]
            .iter()
            .flat_map(out)
            .collect()
        });
    }

    #[test]
    fn grad_range_non_smooth() {
        // u - 0.32 changes sign inside the region, so every switch below
        // happens inside it: both sides' partials must be enclosed.
        range_case!("grad non-smooth", [(0.3, 0.34), (1.2, 1.25)], |x| {
            let (u, v) = (
                Grad::variable_u(x[0].clone()),
                Grad::variable_v(x[1].clone()),
            );
            let d = u.sub_f32(0.32) * v.clone();
            let other = u.rsub_f32(0.64) * v.sqr();
            [
                d.abs(),
                d.sign(),
                d.mul_f32(10.0).floor(),
                d.mul_f32(10.0).fract(),
                d.modulo(0.01),
                u.min(&other.div_f32(1.5)),
                u.max(&other.div_f32(1.5)),
                d.clamp(-0.01, 0.01),
                d.clamp(0.0, 1.0),
                Grad::step(&Grad::cst(0.0), &d),
                Grad::smoothstep(&Grad::cst(-0.01), &Grad::cst(0.01), &d),
                Grad::select(&Grad::step(&Grad::cst(0.0), &d), &u.sin(), &v.cos()),
            ]
            .iter()
            .flat_map(out)
            .collect()
        });
    }

    #[test]
    fn grad_range_vectors() {
        // A Vec3 of Grads: the normal of a sphere patch, P = (cos u sin v, sin u sin v, cos v),
        // N = dP/du x dP/dv, normalized.
        range_case!("grad vec3", [(0.3, 0.34), (1.2, 1.25)], |x| {
            let (u, v) = (
                Grad::variable_u(x[0].clone()),
                Grad::variable_v(x[1].clone()),
            );
            let p = crate::Vec3::new(u.cos() * v.sin(), u.sin() * v.sin(), v.cos());
            let dpdu = p.map(|c| Grad::constant(c.du.clone()));
            let dpdv = p.map(|c| Grad::constant(c.dv.clone()));
            let n = dpdu.cross(&dpdv).normalize();
            let mut o: Vec<S> = n.to_array().iter().map(|c| c.f.clone()).collect();
            o.extend(p.to_array().iter().flat_map(out));
            o
        });
    }
}
