//! `impl Scalar for Raa`: routes each method to the approximation shared with
//! the sparse form (generic over [`Form`](crate::affine::form::Form)), counting
//! one op as [`Affine`](crate::Affine) does.

use crate::affine::elementary::{exp, inversesqrt, ln, log, pow, powf, recip, sqrt};
use crate::affine::form::{div_scalar, mix, neg, scale, shift, sqr};
use crate::affine::nonsmooth::{
    abs, ceil, clamp, floor, fract, max, min, modulo, round, sign, smoothstep, step,
};
use crate::affine::select::{decide, select};
use crate::affine::trig::{acos, asin, atan, atan2, cos, sin, tan};
use crate::counter::{count, Op};
use crate::{Interval, Scalar, Truth};

use super::Raa;

#[inline]
fn nl() {
    count(Op::AffineNonlinear);
}

#[inline]
fn lin() {
    count(Op::Affine);
}

impl Scalar for Raa {
    /// [`Raa::constant`] of the exact f64 value of `x`.
    #[inline]
    fn cst(x: f32) -> Raa {
        Raa::constant(x as f64)
    }
    #[inline]
    fn bounds(&self) -> Interval {
        Raa::bounds(self)
    }
    #[inline]
    fn center(&self) -> f64 {
        self.x0
    }
    #[inline]
    fn add_f32(&self, c: f32) -> Raa {
        lin();
        shift(self, c as f64)
    }
    #[inline]
    fn sub_f32(&self, c: f32) -> Raa {
        lin();
        shift(self, -(c as f64))
    }
    #[inline]
    fn rsub_f32(&self, c: f32) -> Raa {
        lin();
        shift(&neg(self), c as f64)
    }
    #[inline]
    fn mul_f32(&self, c: f32) -> Raa {
        lin();
        scale(self, c as f64)
    }
    #[inline]
    fn div_f32(&self, c: f32) -> Raa {
        lin();
        div_scalar(self, c as f64)
    }
    #[inline]
    fn rdiv_f32(&self, c: f32) -> Raa {
        nl();
        scale(&recip(self), c as f64)
    }
    fn sqr(&self) -> Raa {
        nl();
        sqr(self)
    }
    fn recip(&self) -> Raa {
        nl();
        recip(self)
    }
    fn sqrt(&self) -> Raa {
        nl();
        sqrt(self)
    }
    fn inversesqrt(&self) -> Raa {
        nl();
        inversesqrt(self)
    }
    fn exp(&self) -> Raa {
        nl();
        exp(self)
    }
    fn ln(&self) -> Raa {
        nl();
        ln(self)
    }
    fn log(&self, base: f32) -> Raa {
        nl();
        log(self, base as f64)
    }
    fn pow(&self, e: &Raa) -> Raa {
        nl();
        pow(self, e)
    }
    fn powf(&self, e: f32) -> Raa {
        nl();
        powf(self, e as f64)
    }
    fn sin(&self) -> Raa {
        nl();
        sin(self)
    }
    fn cos(&self) -> Raa {
        nl();
        cos(self)
    }
    fn tan(&self) -> Raa {
        nl();
        tan(self)
    }
    fn asin(&self) -> Raa {
        nl();
        asin(self)
    }
    fn acos(&self) -> Raa {
        nl();
        acos(self)
    }
    fn atan(&self) -> Raa {
        nl();
        atan(self)
    }
    fn atan2(&self, x: &Raa) -> Raa {
        nl();
        atan2(self, x)
    }
    fn abs(&self) -> Raa {
        nl();
        abs(self)
    }
    fn sign(&self) -> Raa {
        nl();
        sign(self)
    }
    fn floor(&self) -> Raa {
        nl();
        floor(self)
    }
    fn ceil(&self) -> Raa {
        nl();
        ceil(self)
    }
    fn round(&self) -> Raa {
        nl();
        round(self)
    }
    fn fract(&self) -> Raa {
        nl();
        fract(self)
    }
    fn modulo(&self, m: f32) -> Raa {
        nl();
        modulo(self, m as f64)
    }
    fn min(&self, o: &Raa) -> Raa {
        nl();
        min(self, o)
    }
    fn max(&self, o: &Raa) -> Raa {
        nl();
        max(self, o)
    }
    fn clamp(&self, lo: f32, hi: f32) -> Raa {
        nl();
        clamp(self, lo as f64, hi as f64)
    }
    fn step(edge: &Raa, x: &Raa) -> Raa {
        nl();
        step(edge, x)
    }
    fn smoothstep(e0: &Raa, e1: &Raa, x: &Raa) -> Raa {
        nl();
        smoothstep(e0, e1, x)
    }
    fn mix(a: &Raa, b: &Raa, t: &Raa) -> Raa {
        nl();
        mix(a, b, t)
    }
    fn decide(&self) -> Truth {
        decide(self)
    }
    fn select(mask: &Raa, then: &Raa, otherwise: &Raa) -> Raa {
        let certain = decide(mask) != Truth::Unknown;
        count(if certain {
            Op::Affine
        } else {
            Op::AffineNonlinear
        });
        select(mask, then, otherwise)
    }
}
