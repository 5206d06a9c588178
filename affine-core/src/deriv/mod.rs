//! [`Deriv`]: RenderMan's divided-difference triple (paper section 3.3).
//!
//! A shader expression that feeds `Du`, `Dv`, `calculatenormal` or `area` is
//! evaluated three times at once: at the shading point `(u, v)`, at
//! `(u + du, v)` and at `(u, v + dv)`. The triple `(f, fu, fv)` carries the
//! three values, every operation applies to each of them, and the derivatives
//! are the divided differences `Du(f) = (fu - f)/du`, `Dv(f) = (fv - f)/dv`.
//!
//! Over a range type `S` each component is a sound enclosure of the expression
//! at its own point, so the divided differences computed from them (with `S`'s
//! sound operations) enclose the true divided differences over the region.
//!
//! ```
//! use affine_core::{Deriv, Scalar};
//! // f(u) = u^2 at u = 3 with du = 0.5: the triple is (9, 12.25, 9).
//! let u = Deriv::new(3.0f64, 3.5, 3.0);
//! let f = u.sqr();
//! assert_eq!(f.du(&0.5), (12.25 - 9.0) / 0.5);
//! assert_eq!(f.dv(&0.5), 0.0);
//! ```

mod shift;

use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::counter::{count, Op};
use crate::{Interval, Scalar, Truth};

/// What the derivative built-ins (`Du`, `Dv`, `calculatenormal`, `area`,
/// RenderMan's `Deriv`) need from a derivative carrier; implemented by
/// [`Deriv`] (divided differences) and [`Grad`](crate::Grad) (exact partials),
/// so the same generic code serves both.
pub trait Differential<S: Scalar>: Scalar {
    /// A value with zero derivatives (a uniform or a derivative-free varying value).
    fn constant(x: S) -> Self;
    /// The value at the shading point `(u, v)`.
    fn value(&self) -> S;
    /// The derivative in `u` for a parameter step `du`: the divided difference
    /// `(f(u + du) - f(u))/du` for [`Deriv`], the exact partial for
    /// [`Grad`](crate::Grad) (which ignores `du`).
    fn du(&self, du: &S) -> S;
    /// The derivative in `v` for a parameter step `dv` (see [`Differential::du`]).
    fn dv(&self, dv: &S) -> S;
}

/// The divided-difference triple: a value at `(u, v)`, `(u + du, v)` and `(u, v + dv)`.
///
/// Every operator and [`Scalar`] method applies to the three components
/// independently (each is the same expression evaluated at its own point);
/// `bounds` and `center` are those of the main value `f`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deriv<S> {
    /// The value at the shading point `(u, v)`.
    pub f: S,
    /// The value at `(u + du, v)`.
    pub fu: S,
    /// The value at `(u, v + dv)`.
    pub fv: S,
}

impl<S> Deriv<S> {
    /// The triple `(f at (u,v), f at (u+du,v), f at (u,v+dv))`.
    #[inline]
    pub fn new(f: S, fu: S, fv: S) -> Self {
        Deriv { f, fu, fv }
    }

    /// Apply `g` to each of the three evaluations (the way to lift any
    /// function of `S` to the triple).
    #[inline]
    pub fn map<T>(&self, mut g: impl FnMut(&S) -> T) -> Deriv<T> {
        Deriv {
            f: g(&self.f),
            fu: g(&self.fu),
            fv: g(&self.fv),
        }
    }
}

impl<S: Scalar> Deriv<S> {
    /// A value that is the same at all three points (zero derivatives).
    #[inline]
    pub fn constant(x: S) -> Self {
        Deriv {
            f: x.clone(),
            fu: x.clone(),
            fv: x,
        }
    }

    /// The value at the shading point.
    #[inline]
    pub fn value(&self) -> S {
        self.f.clone()
    }

    /// RenderMan's `Du`: `(fu - f)/du`.
    #[inline]
    pub fn du(&self, du: &S) -> S {
        count(Op::Deriv);
        self.fu.sub_ref(&self.f).div_ref(du)
    }

    /// RenderMan's `Dv`: `(fv - f)/dv`.
    #[inline]
    pub fn dv(&self, dv: &S) -> S {
        count(Op::Deriv);
        self.fv.sub_ref(&self.f).div_ref(dv)
    }
}

impl<S: Scalar> Deriv<S> {
    /// `g` of each component, the shifted ones `y + correction(x, xs, y, d, r)`
    /// (see `shift.rs`; `d = xs - x`, `r()` the direct `g(xs)`).
    #[inline]
    fn lift(
        &self,
        g: impl Fn(&S) -> S,
        correction: impl Fn(&S, &S, &S, &S, &dyn Fn() -> S) -> S,
    ) -> Self {
        count(Op::Deriv);
        let y = g(&self.f);
        let at = |xs: &S| {
            shift::shifted(&self.f, xs, &y, &g, |d, r| {
                y.add_ref(&correction(&self.f, xs, &y, d, r))
            })
        };
        let fu = at(&self.fu);
        let fv = at(&self.fv);
        Deriv { f: y, fu, fv }
    }
}

impl<S: Scalar> Differential<S> for Deriv<S> {
    #[inline]
    fn constant(x: S) -> Self {
        Deriv::constant(x)
    }
    #[inline]
    fn value(&self) -> S {
        Deriv::value(self)
    }
    #[inline]
    fn du(&self, du: &S) -> S {
        Deriv::du(self, du)
    }
    #[inline]
    fn dv(&self, dv: &S) -> S {
        Deriv::dv(self, dv)
    }
}

/// `Add` and `Sub` per component, by reference (`add_ref`, `sub_ref`), and the
/// operators by value through them.
macro_rules! deriv_binop {
    ($tr:ident, $m:ident, $by_ref:ident, $scalar_ref:ident, $doc:literal) => {
        impl<S: Scalar> Deriv<S> {
            #[doc = $doc]
            #[inline]
            fn $by_ref(&self, o: &Deriv<S>) -> Deriv<S> {
                count(Op::Deriv);
                Deriv {
                    f: self.f.$scalar_ref(&o.f),
                    fu: self.fu.$scalar_ref(&o.fu),
                    fv: self.fv.$scalar_ref(&o.fv),
                }
            }
        }
        impl<S: Scalar> $tr for Deriv<S> {
            type Output = Deriv<S>;
            #[inline]
            fn $m(self, o: Deriv<S>) -> Deriv<S> {
                self.$by_ref(&o)
            }
        }
    };
}
deriv_binop!(
    Add,
    add,
    add_by_ref,
    add_ref,
    "`self + o` by reference, per component."
);
deriv_binop!(
    Sub,
    sub,
    sub_by_ref,
    sub_ref,
    "`self - o` by reference, per component."
);

impl<S: Scalar> Deriv<S> {
    /// `self * o` by reference: the shifted components by difference identity
    /// on correlated carriers (`deriv/shift.rs`).
    #[inline]
    fn mul_by_ref(&self, o: &Deriv<S>) -> Deriv<S> {
        count(Op::Deriv);
        let y = self.f.mul_ref(&o.f);
        let fu = shift::product(&self.f, &o.f, &self.fu, &o.fu, &y);
        let fv = shift::product(&self.f, &o.f, &self.fv, &o.fv, &y);
        Deriv { f: y, fu, fv }
    }

    /// `self / o` by reference (as [`Deriv::mul_by_ref`]).
    #[inline]
    fn div_by_ref(&self, o: &Deriv<S>) -> Deriv<S> {
        count(Op::Deriv);
        let y = self.f.div_ref(&o.f);
        let fu = shift::quotient(&self.f, &o.f, &self.fu, &o.fu, &y);
        let fv = shift::quotient(&self.f, &o.f, &self.fv, &o.fv, &y);
        Deriv { f: y, fu, fv }
    }
}

impl<S: Scalar> Mul for Deriv<S> {
    type Output = Deriv<S>;
    /// The product per component, the shifted ones by difference identity on
    /// correlated carriers (`deriv/shift.rs`).
    #[inline]
    fn mul(self, o: Deriv<S>) -> Deriv<S> {
        self.mul_by_ref(&o)
    }
}

impl<S: Scalar> Div for Deriv<S> {
    type Output = Deriv<S>;
    /// The quotient per component, the shifted ones by difference identity on
    /// correlated carriers (`deriv/shift.rs`).
    #[inline]
    fn div(self, o: Deriv<S>) -> Deriv<S> {
        self.div_by_ref(&o)
    }
}

impl<S: Scalar> Neg for Deriv<S> {
    type Output = Deriv<S>;
    #[inline]
    fn neg(self) -> Deriv<S> {
        count(Op::Deriv);
        Deriv {
            f: -self.f,
            fu: -self.fu,
            fv: -self.fv,
        }
    }
}

macro_rules! deriv_f32_op {
    ($tr:ident, $m:ident, $via:ident) => {
        /// Arithmetic with a uniform constant (the same as the
        /// [`Scalar`] method of the matching name).
        impl<S: Scalar> $tr<f32> for Deriv<S> {
            type Output = Deriv<S>;
            #[inline]
            fn $m(self, c: f32) -> Deriv<S> {
                Scalar::$via(&self, c)
            }
        }
    };
}
deriv_f32_op!(Add, add, add_f32);
deriv_f32_op!(Sub, sub, sub_f32);
deriv_f32_op!(Mul, mul, mul_f32);
deriv_f32_op!(Div, div, div_f32);

/// Methods of one `&self` argument, applied to each component.
macro_rules! unary {
    ($($name:ident),* $(,)?) => {
        $(
            #[inline]
            fn $name(&self) -> Self {
                count(Op::Deriv);
                Deriv { f: self.f.$name(), fu: self.fu.$name(), fv: self.fv.$name() }
            }
        )*
    };
}

/// Methods of `&self` and one uniform `f32`, applied to each component.
macro_rules! with_f32 {
    ($($name:ident),* $(,)?) => {
        $(
            #[inline]
            fn $name(&self, c: f32) -> Self {
                count(Op::Deriv);
                Deriv { f: self.f.$name(c), fu: self.fu.$name(c), fv: self.fv.$name(c) }
            }
        )*
    };
}

/// Methods of `&self` and one more triple, applied pairwise.
macro_rules! binary {
    ($($name:ident),* $(,)?) => {
        $(
            #[inline]
            fn $name(&self, o: &Self) -> Self {
                count(Op::Deriv);
                Deriv { f: self.f.$name(&o.f), fu: self.fu.$name(&o.fu), fv: self.fv.$name(&o.fv) }
            }
        )*
    };
}

impl<S: Scalar> Scalar for Deriv<S> {
    const CORRELATED: bool = S::CORRELATED;

    #[inline]
    fn add_ref(&self, o: &Self) -> Self {
        self.add_by_ref(o)
    }
    #[inline]
    fn sub_ref(&self, o: &Self) -> Self {
        self.sub_by_ref(o)
    }
    #[inline]
    fn mul_ref(&self, o: &Self) -> Self {
        self.mul_by_ref(o)
    }
    #[inline]
    fn div_ref(&self, o: &Self) -> Self {
        self.div_by_ref(o)
    }

    #[inline]
    fn cst(x: f32) -> Self {
        Deriv::constant(S::cst(x))
    }

    /// The bounds of the main value `f`.
    #[inline]
    fn bounds(&self) -> Interval {
        self.f.bounds()
    }

    /// The centre of the main value `f`.
    #[inline]
    fn center(&self) -> f64 {
        self.f.center()
    }

    with_f32!(add_f32, sub_f32, rsub_f32, mul_f32, div_f32, rdiv_f32, log, powf, modulo);

    #[inline]
    fn powi(&self, n: u32) -> Self {
        count(Op::Deriv);
        self.map(|x| x.powi(n))
    }

    /// `xs^2 = y + d (x + xs)`.
    #[inline]
    fn sqr(&self) -> Self {
        self.lift(S::sqr, |x, xs, _, d, _| d.mul_ref(&x.add_ref(xs)))
    }

    /// `1/xs = y - d y r`.
    #[inline]
    fn recip(&self) -> Self {
        self.lift(S::recip, |_, _, y, d, r| -(d.mul_ref(y).mul_ref(&r())))
    }

    /// `sqrt(xs) = y + d / (y + r)`.
    #[inline]
    fn sqrt(&self) -> Self {
        self.lift(S::sqrt, |_, _, y, d, r| d.div_ref(&y.add_ref(&r())))
    }

    /// `1/sqrt(xs) = y - d (y r)^2 / (y + r)`.
    #[inline]
    fn inversesqrt(&self) -> Self {
        self.lift(S::inversesqrt, |_, _, y, d, r| {
            let r = r();
            -(d.mul_ref(&y.mul_ref(&r).sqr()).div_ref(&y.add_ref(&r)))
        })
    }

    /// `exp(xs) = y exp(d)`, written `y + y (exp(d) - 1)`.
    #[inline]
    fn exp(&self) -> Self {
        self.lift(S::exp, |_, _, y, d, _| y.mul_ref(&d.exp().sub_f32(1.0)))
    }

    /// `ln(xs) = y + ln(1 + d / x)`.
    #[inline]
    fn ln(&self) -> Self {
        self.lift(S::ln, |x, _, _, d, _| {
            d.mul_ref(&x.recip()).add_f32(1.0).ln()
        })
    }

    /// `sin(xs) = y cos(d) + cos(x) sin(d)`.
    #[inline]
    fn sin(&self) -> Self {
        let c = S::CORRELATED.then(|| self.f.cos());
        self.lift(S::sin, |_, _, y, d, _| {
            let c = c.clone().unwrap_or_else(|| self.f.cos());
            let (sd, cd) = d.sin_cos();
            y.mul_ref(&cd.sub_f32(1.0)).add_ref(&c.mul_ref(&sd))
        })
    }

    /// `cos(xs) = y cos(d) - sin(x) sin(d)`.
    #[inline]
    fn cos(&self) -> Self {
        let s = S::CORRELATED.then(|| self.f.sin());
        self.lift(S::cos, |_, _, y, d, _| {
            let s = s.clone().unwrap_or_else(|| self.f.sin());
            let (sd, cd) = d.sin_cos();
            y.mul_ref(&cd.sub_f32(1.0)).sub_ref(&s.mul_ref(&sd))
        })
    }

    unary!(tan, asin, acos, atan, abs, sign, floor, ceil, round, fract,);

    binary!(pow, atan2, min, max);

    #[inline]
    fn known_within(&self, lo: f32, hi: f32) -> Self {
        self.map(|x| x.known_within(lo, hi))
    }

    #[inline]
    fn clamp(&self, lo: f32, hi: f32) -> Self {
        count(Op::Deriv);
        Deriv {
            f: self.f.clamp(lo, hi),
            fu: self.fu.clamp(lo, hi),
            fv: self.fv.clamp(lo, hi),
        }
    }

    #[inline]
    fn step(edge: &Self, x: &Self) -> Self {
        count(Op::Deriv);
        Deriv {
            f: S::step(&edge.f, &x.f),
            fu: S::step(&edge.fu, &x.fu),
            fv: S::step(&edge.fv, &x.fv),
        }
    }

    #[inline]
    fn smoothstep(e0: &Self, e1: &Self, x: &Self) -> Self {
        count(Op::Deriv);
        Deriv {
            f: S::smoothstep(&e0.f, &e1.f, &x.f),
            fu: S::smoothstep(&e0.fu, &e1.fu, &x.fu),
            fv: S::smoothstep(&e0.fv, &e1.fv, &x.fv),
        }
    }

    #[inline]
    fn mix(a: &Self, b: &Self, t: &Self) -> Self {
        count(Op::Deriv);
        Deriv {
            f: S::mix(&a.f, &b.f, &t.f),
            fu: S::mix(&a.fu, &b.fu, &t.fu),
            fv: S::mix(&a.fv, &b.fv, &t.fv),
        }
    }

    /// Certain only when the three masks agree: `True` if all three are
    /// certainly 1, `False` if all are certainly 0, `Unknown` otherwise
    /// (then both branches run, as the paper prescribes, so each component
    /// can follow its own branch in [`Scalar::select`]).
    #[inline]
    fn decide(&self) -> Truth {
        match (self.f.decide(), self.fu.decide(), self.fv.decide()) {
            (Truth::True, Truth::True, Truth::True) => Truth::True,
            (Truth::False, Truth::False, Truth::False) => Truth::False,
            _ => Truth::Unknown,
        }
    }

    /// Component-wise `S::select(mask.c, then.c, otherwise.c)`.
    ///
    /// Sound because the three components are independent evaluations of the
    /// same program at three points: at `(u + du, v)` the conditional's value
    /// is decided by the mask at that point, `mask.fu`, alone, and likewise
    /// for the other two. A triple whose masks disagree therefore takes the
    /// `then` value in one component and the `otherwise` value in another,
    /// which is exactly what evaluating the shader three times would do.
    #[inline]
    fn select(mask: &Self, then: &Self, otherwise: &Self) -> Self {
        count(Op::Deriv);
        Deriv {
            f: S::select(&mask.f, &then.f, &otherwise.f),
            fu: S::select(&mask.fu, &then.fu, &otherwise.fu),
            fv: S::select(&mask.fv, &then.fv, &otherwise.fv),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Check that an operation on triples equals the operation on each point.
    fn check_unary(
        name: &str,
        op: impl Fn(&Deriv<f64>) -> Deriv<f64>,
        pt: impl Fn(f64) -> f64,
        us: &[f64],
    ) {
        for &u in us {
            for du in [1e-3, 0.25, -0.1] {
                let x = Deriv::new(u, u + du, u - 0.5 * du);
                let r = op(&x);
                let want = [pt(u), pt(u + du), pt(u - 0.5 * du)];
                for (g, w) in [r.f, r.fu, r.fv].into_iter().zip(want) {
                    assert!(
                        g.to_bits() == w.to_bits() || (g - w).abs() <= 1e-15 * w.abs(),
                        "{name}({u}): {g} vs {w}"
                    );
                }
                // du is exactly the divided difference of the point function.
                let d = r.du(&du);
                let exact = (pt(u + du) - pt(u)) / du;
                assert!(
                    d.to_bits() == exact.to_bits() || (d.is_nan() && exact.is_nan()),
                    "{name} du at {u}"
                );
                let dv = r.dv(&(-0.5 * du));
                let exact_v = (pt(u - 0.5 * du) - pt(u)) / (-0.5 * du);
                assert!(
                    dv.to_bits() == exact_v.to_bits() || (dv.is_nan() && exact_v.is_nan()),
                    "{name} dv at {u}"
                );
            }
        }
    }

    #[test]
    fn deriv_unary_ops_are_pointwise() {
        let pos = [0.3, 0.7, 1.5, 4.0];
        let any = [-2.5, -0.3, 0.2, 0.9, 3.1];
        let unit = [-0.8, -0.2, 0.1, 0.6];
        check_unary("sqr", |x| x.sqr(), |x| x * x, &any);
        check_unary("recip", |x| x.recip(), |x| 1.0 / x, &pos);
        check_unary("sqrt", |x| x.sqrt(), f64::sqrt, &pos);
        check_unary("inversesqrt", |x| x.inversesqrt(), |x| 1.0 / x.sqrt(), &pos);
        check_unary("exp", |x| x.exp(), f64::exp, &any);
        check_unary("ln", |x| x.ln(), f64::ln, &pos);
        check_unary("log", |x| x.log(2.0), f64::log2, &pos);
        check_unary("log3", |x| x.log(3.0), |x| x.ln() / 3f64.ln(), &pos);
        check_unary("powf", |x| x.powf(2.5), |x| x.powf(2.5), &pos);
        check_unary("powi", |x| x.powi(3), |x| x.powf(3.0), &any);
        check_unary("sin", |x| x.sin(), f64::sin, &any);
        check_unary("cos", |x| x.cos(), f64::cos, &any);
        check_unary("tan", |x| x.tan(), f64::tan, &unit);
        check_unary("asin", |x| x.asin(), f64::asin, &unit);
        check_unary("acos", |x| x.acos(), f64::acos, &unit);
        check_unary("atan", |x| x.atan(), f64::atan, &any);
        check_unary("abs", |x| x.abs(), f64::abs, &any);
        check_unary("sign", |x| x.sign(), |x| Scalar::sign(&x), &any);
        check_unary("floor", |x| x.floor(), f64::floor, &any);
        check_unary("ceil", |x| x.ceil(), f64::ceil, &any);
        check_unary("round", |x| x.round(), f64::round, &any);
        check_unary("fract", |x| x.fract(), |x| x - x.floor(), &any);
        check_unary(
            "modulo",
            |x| x.modulo(0.75),
            |x| Scalar::modulo(&x, 0.75),
            &any,
        );
        check_unary(
            "clamp",
            |x| x.clamp(-0.5, 1.0),
            |x| x.clamp(-0.5, 1.0),
            &any,
        );
        check_unary("add_f32", |x| x.add_f32(2.0), |x| x + 2.0, &any);
        check_unary("sub_f32", |x| x.sub_f32(2.0), |x| x - 2.0, &any);
        check_unary("rsub_f32", |x| x.rsub_f32(2.0), |x| 2.0 - x, &any);
        check_unary("mul_f32", |x| x.mul_f32(3.0), |x| x * 3.0, &any);
        check_unary("div_f32", |x| x.div_f32(4.0), |x| x / 4.0, &any);
        check_unary("rdiv_f32", |x| x.rdiv_f32(4.0), |x| 4.0 / x, &pos);
        check_unary(
            "op_f32",
            |x| (*x * 2.0 + 1.0 - 0.5) / 4.0,
            |x| (x * 2.0 + 1.0 - 0.5) / 4.0,
            &any,
        );
        check_unary("neg", |x| -*x, |x| -x, &any);
        // Chains: f(u) = sin(u^2) * exp(-u) / (1 + u^2) etc.
        check_unary(
            "chain",
            |x| x.sqr().sin() * (-*x).exp() / x.sqr().add_f32(1.0),
            |x| (x * x).sin() * (-x).exp() / (x * x + 1.0),
            &any,
        );
        check_unary(
            "chain2",
            |x| x.sqrt().ln().atan() + x.powf(1.5).cos(),
            |x| x.sqrt().ln().atan() + x.powf(1.5).cos(),
            &pos,
        );
    }

    #[test]
    fn deriv_binary_ops_are_pointwise() {
        let a = Deriv::new(1.5f64, 1.75, 1.25);
        let b = Deriv::new(0.5f64, -0.25, 2.0);
        let t = Deriv::new(0.25f64, 0.5, 0.75);
        let pairs: [(&str, Deriv<f64>, [f64; 3]); 10] = [
            ("add", a + b, [2.0, 1.5, 3.25]),
            ("sub", a - b, [1.0, 2.0, -0.75]),
            ("mul", a * b, [0.75, -0.4375, 2.5]),
            ("div", a / b, [3.0, -7.0, 0.625]),
            (
                "pow",
                a.pow(&b),
                [1.5f64.powf(0.5), 1.75f64.powf(-0.25), 1.25f64.powf(2.0)],
            ),
            (
                "atan2",
                a.atan2(&b),
                [1.5f64.atan2(0.5), 1.75f64.atan2(-0.25), 1.25f64.atan2(2.0)],
            ),
            ("min", a.min(&b), [0.5, -0.25, 1.25]),
            ("max", a.max(&b), [1.5, 1.75, 2.0]),
            (
                "mix",
                Deriv::mix(&a, &b, &t),
                [1.25, 1.75 + 0.5 * (-2.0), 1.25 + 0.75 * 0.75],
            ),
            (
                "smoothstep",
                Deriv::smoothstep(&b, &Deriv::constant(2.0), &a),
                [
                    f64::smoothstep(&0.5, &2.0, &1.5),
                    f64::smoothstep(&-0.25, &2.0, &1.75),
                    f64::smoothstep(&2.0, &2.0, &1.25),
                ],
            ),
        ];
        for (name, r, want) in pairs {
            for (g, w) in [r.f, r.fu, r.fv].into_iter().zip(want) {
                assert!(
                    (g - w).abs() <= 1e-15 * w.abs().max(1.0),
                    "{name}: {g} vs {w}"
                );
            }
        }
        let s = Deriv::step(&b, &a);
        assert_eq!((s.f, s.fu, s.fv), (1.0, 1.0, 0.0));
    }

    #[test]
    fn deriv_du_dv_are_divided_differences() {
        // f(u, v) = u^2 v + sin(u v) at (0.7, 1.3), du = 0.01, dv = 0.02.
        let (u0, v0, du, dv) = (0.7f64, 1.3f64, 0.01f64, 0.02f64);
        let f = |u: f64, v: f64| u * u * v + (u * v).sin();
        let u = Deriv::new(u0, u0 + du, u0);
        let v = Deriv::new(v0, v0, v0 + dv);
        let r = u.sqr() * v + (u * v).sin();
        assert_eq!(r.value(), f(u0, v0));
        assert_eq!(r.du(&du), (f(u0 + du, v0) - f(u0, v0)) / du);
        assert_eq!(r.dv(&dv), (f(u0, v0 + dv) - f(u0, v0)) / dv);
        // Through the Differential trait too.
        assert_eq!(Differential::du(&r, &du), r.du(&du));
        assert_eq!(
            <Deriv<f64> as Differential<f64>>::constant(2.0).du(&du),
            0.0
        );
        // Divided differences approach the analytic partials as the step shrinks.
        let h = 1e-7;
        let u = Deriv::new(u0, u0 + h, u0);
        let v = Deriv::new(v0, v0, v0 + h);
        let r = u.sqr() * v + (u * v).sin();
        let dfdu = 2.0 * u0 * v0 + v0 * (u0 * v0).cos();
        let dfdv = u0 * u0 + u0 * (u0 * v0).cos();
        assert!((r.du(&h) - dfdu).abs() < 1e-5);
        assert!((r.dv(&h) - dfdv).abs() < 1e-5);
    }

    #[test]
    fn deriv_decide_and_select() {
        let all1 = Deriv::new(1.0f64, 1.0, 1.0);
        let all0 = Deriv::new(0.0f64, 0.0, 0.0);
        let mixed = Deriv::new(1.0f64, 0.0, 1.0);
        assert_eq!(all1.decide(), Truth::True);
        assert_eq!(all0.decide(), Truth::False);
        assert_eq!(mixed.decide(), Truth::Unknown);
        assert_eq!(Deriv::new(0.5f64, 1.0, 1.0).decide(), Truth::Unknown);
        let a = Deriv::new(10.0f64, 11.0, 12.0);
        let b = Deriv::new(20.0f64, 21.0, 22.0);
        let s = Deriv::select(&mixed, &a, &b);
        assert_eq!((s.f, s.fu, s.fv), (10.0, 21.0, 12.0));
        // A mask built from step follows each point: |x| via select on a triple
        // straddling 0 is the pointwise |x|.
        let x = Deriv::new(0.1f64, -0.2, 0.3);
        let m = Deriv::step(&Deriv::cst(0.0), &x);
        let abs = Deriv::select(&m, &x, &-x);
        assert_eq!((abs.f, abs.fu, abs.fv), (0.1, 0.2, 0.3));
    }

    #[test]
    fn deriv_bounds_center_constant() {
        let d = Deriv::new(2.0f64, 3.0, 4.0);
        assert_eq!(d.bounds(), 2.0f64.bounds());
        assert_eq!(d.center(), 2.0);
        let c = <Deriv<f32> as Scalar>::cst(1.5);
        assert_eq!((c.f, c.fu, c.fv), (1.5, 1.5, 1.5));
        assert_eq!(c.du(&0.1), 0.0);
        let m = d.map(|x| x * 2.0);
        assert_eq!((m.f, m.fu, m.fv), (4.0, 6.0, 8.0));
    }

    #[cfg(feature = "op-counter")]
    #[test]
    fn deriv_ops_are_counted() {
        let x = Deriv::new(1.0f64, 2.0, 3.0);
        let (_, n) = crate::counter::measure(|| (x * x).sin() + x);
        assert_eq!(n.deriv_ops, 3);
    }
}

/// Containment of Deriv triples over Interval and Affine regions.
#[cfg(test)]
mod range_tests {
    use super::Deriv;
    use crate::point::range_case;
    use crate::Scalar;

    /// `u` as a triple for the step `du = 0.01`: `(u, u + du, u)`.
    fn tu<S: Scalar>(u: &S) -> Deriv<S> {
        Deriv::new(u.clone(), u.add_f32(0.01), u.clone())
    }

    /// `v` as a triple for the step `dv = 0.02`: `(v, v, v + dv)`.
    fn tv<S: Scalar>(v: &S) -> Deriv<S> {
        Deriv::new(v.clone(), v.clone(), v.add_f32(0.02))
    }

    /// The three components and both divided differences.
    fn out<S: Scalar>(d: &Deriv<S>) -> Vec<S> {
        vec![
            d.f.clone(),
            d.fu.clone(),
            d.fv.clone(),
            d.du(&S::cst(0.01)),
            d.dv(&S::cst(0.02)),
        ]
    }

    #[test]
    fn deriv_range_unary() {
        range_case!("deriv unary", [(0.3, 0.34), (1.2, 1.25)], |x| {
            let (u, v) = (tu(&x[0]), tv(&x[1]));
            let w = u.clone() * v.clone();
            [
                w.sqr(),
                w.recip(),
                w.sqrt(),
                w.inversesqrt(),
                w.exp(),
                w.ln(),
                w.log(10.0),
                w.powf(2.5),
                w.sin(),
                w.cos(),
                w.tan(),
                w.asin(),
                w.acos(),
                w.atan(),
                (w.clone() - v.clone()).abs(),
                (w.clone() - v.clone()).sign(),
                w.mul_f32(3.0).floor(),
                w.mul_f32(3.0).ceil(),
                w.mul_f32(3.0).round(),
                w.mul_f32(3.0).fract(),
                w.modulo(0.25),
                w.clamp(0.0, 0.4),
                w.rdiv_f32(2.0),
                w.rsub_f32(2.0),
            ]
            .iter()
            .flat_map(out)
            .collect()
        });
    }

    #[test]
    fn deriv_range_binary_and_chain() {
        range_case!("deriv binary", [(0.3, 0.34), (1.2, 1.25)], |x| {
            let (u, v) = (tu(&x[0]), tv(&x[1]));
            let chain = (u.sqr() * v.clone()).sin() * (-u.clone()).exp() / v.sqr().add_f32(1.0)
                + u.sqrt() * v.ln();
            let mask = Deriv::step(&u.mul_f32(4.0), &v);
            [
                u.clone() + v.clone(),
                u.clone() - v.clone(),
                u.clone() * v.clone(),
                u.clone() / v.clone(),
                u.pow(&v),
                u.atan2(&v),
                u.min(&v.mul_f32(0.27)),
                u.max(&v.mul_f32(0.27)),
                Deriv::step(&v.mul_f32(0.27), &u),
                Deriv::smoothstep(&u, &v, &v.mul_f32(0.8)),
                Deriv::mix(&u, &v, &u),
                Deriv::select(&mask, &u.sin(), &v.cos()),
                chain,
            ]
            .iter()
            .flat_map(out)
            .collect()
        });
    }
}
