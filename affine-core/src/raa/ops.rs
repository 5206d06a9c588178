//! Operators on [`Raa`]: `+ - * /` between forms and with `f64` on either
//! side, unary `-`, and the assigning forms. `Raa` is `Copy`: operands go by
//! value, nothing is cloned or allocated.

use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::affine::elementary::recip;
use crate::affine::form::{add, div_scalar, mul, neg, scale, shift, sub};
use crate::counter::{count, Op};

use super::Raa;

/// `x / y`: a constant divisor is a scaling, otherwise `x * (1/y)`.
fn div(x: &Raa, y: &Raa) -> Raa {
    if y.is_point() && !y.entire {
        let r = div_scalar(x, y.x0);
        let d = r.dec.combine(y.dec);
        return r.with_decoration(d);
    }
    mul(x, &recip(y))
}

impl Add for Raa {
    type Output = Raa;
    #[inline]
    fn add(self, y: Raa) -> Raa {
        count(Op::Affine);
        add(&self, &y)
    }
}

impl Sub for Raa {
    type Output = Raa;
    #[inline]
    fn sub(self, y: Raa) -> Raa {
        count(Op::Affine);
        sub(&self, &y)
    }
}

impl Mul for Raa {
    type Output = Raa;
    #[inline]
    fn mul(self, y: Raa) -> Raa {
        count(if self.is_point() || y.is_point() {
            Op::Affine
        } else {
            Op::AffineNonlinear
        });
        mul(&self, &y)
    }
}

impl Div for Raa {
    type Output = Raa;
    #[inline]
    fn div(self, y: Raa) -> Raa {
        count(if y.is_point() {
            Op::Affine
        } else {
            Op::AffineNonlinear
        });
        div(&self, &y)
    }
}

impl Neg for Raa {
    type Output = Raa;
    #[inline]
    fn neg(self) -> Raa {
        neg(&self)
    }
}

impl Add<f64> for Raa {
    type Output = Raa;
    #[inline]
    fn add(self, c: f64) -> Raa {
        count(Op::Affine);
        shift(&self, c)
    }
}

impl Sub<f64> for Raa {
    type Output = Raa;
    #[inline]
    fn sub(self, c: f64) -> Raa {
        count(Op::Affine);
        shift(&self, -c)
    }
}

impl Mul<f64> for Raa {
    type Output = Raa;
    #[inline]
    fn mul(self, c: f64) -> Raa {
        count(Op::Affine);
        scale(&self, c)
    }
}

impl Div<f64> for Raa {
    type Output = Raa;
    #[inline]
    fn div(self, c: f64) -> Raa {
        count(Op::Affine);
        div_scalar(&self, c)
    }
}

impl Add<Raa> for f64 {
    type Output = Raa;
    #[inline]
    fn add(self, x: Raa) -> Raa {
        x + self
    }
}

impl Sub<Raa> for f64 {
    type Output = Raa;
    #[inline]
    fn sub(self, x: Raa) -> Raa {
        count(Op::Affine);
        shift(&neg(&x), self)
    }
}

impl Mul<Raa> for f64 {
    type Output = Raa;
    #[inline]
    fn mul(self, x: Raa) -> Raa {
        x * self
    }
}

impl Div<Raa> for f64 {
    type Output = Raa;
    #[inline]
    fn div(self, x: Raa) -> Raa {
        Raa::constant(self) / x
    }
}

macro_rules! assign {
    ($($tr:ident $m:ident $op:tt),*) => {$(
        impl $tr for Raa {
            #[inline]
            fn $m(&mut self, y: Raa) {
                *self = *self $op y;
            }
        }
        impl $tr<f64> for Raa {
            #[inline]
            fn $m(&mut self, c: f64) {
                *self = *self $op c;
            }
        }
    )*};
}
assign!(AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /);
