//! `impl Scalar for Affine`: the trait methods, each counting one op.
//!
//! The approximations live in `arith.rs`, `elementary.rs`, `trig.rs`,
//! `nonsmooth.rs` and `select.rs`; this file only routes and counts
//! ([`Op::AffineNonlinear`] for every operation that is not affine in its
//! inputs, [`Op::Affine`] for the affine ones and for a `select` whose mask is
//! certain).

use super::arith::{div_scalar, mix, neg, scale, shift, sqr};
use super::elementary::{exp, inversesqrt, ln, log, pow, powf, recip, sqrt};
use super::nonsmooth::{
    abs, ceil, clamp, floor, fract, max, min, modulo, round, sign, smoothstep, step,
};
use super::select::{decide, select};
use super::trig::{acos, asin, atan, atan2, cos, sin, tan};
use super::Affine;
use crate::counter::{count, Op};
use crate::{Interval, Scalar, Truth};

#[inline]
fn nl() {
    count(Op::AffineNonlinear);
}

#[inline]
fn lin() {
    count(Op::Affine);
}

impl Scalar for Affine {
    /// [`Affine::constant`] of the exact f64 value of `x`.
    #[inline]
    fn cst(x: f32) -> Affine {
        Affine::constant(x as f64)
    }
    #[inline]
    fn bounds(&self) -> Interval {
        Affine::bounds(self)
    }
    #[inline]
    fn center(&self) -> f64 {
        self.x0
    }
    #[inline]
    fn add_f32(&self, c: f32) -> Affine {
        lin();
        shift(self, c as f64)
    }
    #[inline]
    fn sub_f32(&self, c: f32) -> Affine {
        lin();
        shift(self, -(c as f64))
    }
    #[inline]
    fn rsub_f32(&self, c: f32) -> Affine {
        lin();
        shift(&neg(self), c as f64)
    }
    #[inline]
    fn mul_f32(&self, c: f32) -> Affine {
        lin();
        scale(self, c as f64)
    }
    #[inline]
    fn div_f32(&self, c: f32) -> Affine {
        lin();
        div_scalar(self, c as f64)
    }
    #[inline]
    fn rdiv_f32(&self, c: f32) -> Affine {
        nl();
        scale(&recip(self), c as f64)
    }
    fn sqr(&self) -> Affine {
        nl();
        sqr(self)
    }
    fn recip(&self) -> Affine {
        nl();
        recip(self)
    }
    fn sqrt(&self) -> Affine {
        nl();
        sqrt(self)
    }
    fn inversesqrt(&self) -> Affine {
        nl();
        inversesqrt(self)
    }
    fn exp(&self) -> Affine {
        nl();
        exp(self)
    }
    fn ln(&self) -> Affine {
        nl();
        ln(self)
    }
    fn log(&self, base: f32) -> Affine {
        nl();
        log(self, base as f64)
    }
    fn pow(&self, e: &Affine) -> Affine {
        nl();
        pow(self, e)
    }
    fn powf(&self, e: f32) -> Affine {
        nl();
        powf(self, e as f64)
    }
    fn sin(&self) -> Affine {
        nl();
        sin(self)
    }
    fn cos(&self) -> Affine {
        nl();
        cos(self)
    }
    fn tan(&self) -> Affine {
        nl();
        tan(self)
    }
    fn asin(&self) -> Affine {
        nl();
        asin(self)
    }
    fn acos(&self) -> Affine {
        nl();
        acos(self)
    }
    fn atan(&self) -> Affine {
        nl();
        atan(self)
    }
    fn atan2(&self, x: &Affine) -> Affine {
        nl();
        atan2(self, x)
    }
    fn abs(&self) -> Affine {
        nl();
        abs(self)
    }
    fn sign(&self) -> Affine {
        nl();
        sign(self)
    }
    fn floor(&self) -> Affine {
        nl();
        floor(self)
    }
    fn ceil(&self) -> Affine {
        nl();
        ceil(self)
    }
    fn round(&self) -> Affine {
        nl();
        round(self)
    }
    fn fract(&self) -> Affine {
        nl();
        fract(self)
    }
    fn modulo(&self, m: f32) -> Affine {
        nl();
        modulo(self, m as f64)
    }
    fn min(&self, o: &Affine) -> Affine {
        nl();
        min(self, o)
    }
    fn max(&self, o: &Affine) -> Affine {
        nl();
        max(self, o)
    }
    fn clamp(&self, lo: f32, hi: f32) -> Affine {
        nl();
        clamp(self, lo as f64, hi as f64)
    }
    fn step(edge: &Affine, x: &Affine) -> Affine {
        nl();
        step(edge, x)
    }
    fn smoothstep(e0: &Affine, e1: &Affine, x: &Affine) -> Affine {
        nl();
        smoothstep(e0, e1, x)
    }
    fn mix(a: &Affine, b: &Affine, t: &Affine) -> Affine {
        nl();
        mix(a, b, t)
    }
    fn decide(&self) -> Truth {
        decide(self)
    }
    fn select(mask: &Affine, then: &Affine, otherwise: &Affine) -> Affine {
        let r = select(mask, then, otherwise);
        count(if decide(mask) == Truth::Unknown {
            Op::AffineNonlinear
        } else {
            Op::Affine
        });
        r
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::affine::testkit::*;

    #[test]
    fn trait_methods_route_correctly() {
        let x = Affine::from_range(0.5, 2.0);
        check_unary(&x, &Scalar::sqrt(&x), f64::sqrt, 0);
        check_unary(&x, &x.recip(), |t| 1.0 / t, 0);
        check_unary(&x, &x.sqr(), |t| t * t, 0);
        check_unary(&x, &x.log(2.0), f64::log2, 4);
        check_unary(&x, &x.powf(1.5), |t| t.powf(1.5), 2);
        check_unary(&x, &x.modulo(0.75), |t| t - 0.75 * (t / 0.75).floor(), 2);
        check_unary(&x, &x.clamp(1.0, 1.5), |t| t.clamp(1.0, 1.5), 0);
        check_unary(&x, &x.rdiv_f32(2.0), |t| 2.0 / t, 0);
        check_unary(&x, &x.rsub_f32(2.0), |t| 2.0 - t, 0);
        check_unary(&x, &x.div_f32(3.0), |t| t / 3.0, 0);
        let m = Affine::mix(
            &Affine::cst(1.0),
            &Affine::cst(3.0),
            &Affine::from_range(0.0, 1.0),
        );
        assert!(m.bounds().contains(1.0) && m.bounds().contains(3.0));
        assert!({
            let b = Affine::cst(0.25).bounds();
            b.lo() == b.hi()
        });
        assert_eq!(Scalar::center(&x), 1.25);
    }

    #[cfg(feature = "op-counter")]
    #[test]
    fn each_op_counts_once() {
        use crate::counter::measure;
        let x = Affine::from_range(0.5, 2.0);
        let y = Affine::from_range(1.0, 3.0);
        let (_, c) = measure(|| x.sin());
        assert_eq!((c.affine_ops, c.affine_nonlinear), (1, 1));
        let (_, c) = measure(|| &x + &y);
        assert_eq!(
            (c.affine_ops, c.affine_nonlinear, c.fresh_symbols),
            (1, 0, 0)
        );
        let (_, c) = measure(|| x.min(&y));
        assert_eq!((c.affine_ops, c.affine_nonlinear), (1, 1));
        let (_, c) = measure(|| &x * 2.0);
        assert_eq!(
            (c.affine_ops, c.affine_nonlinear, c.fresh_symbols),
            (1, 0, 0)
        );
        let (_, c) = measure(|| x.pow(&y));
        assert_eq!((c.affine_ops, c.affine_nonlinear), (1, 1));
        let (_, c) = measure(|| &x * &y);
        assert_eq!(
            (c.affine_ops, c.affine_nonlinear, c.fresh_symbols),
            (1, 1, 1)
        );
    }
}
