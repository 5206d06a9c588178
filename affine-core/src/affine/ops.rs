//! Operator impls: `+ - * /` between forms (by value and by reference), with
//! `f64` and `f32` on either side, unary `-`, and the compound assignments.
//!
//! With both `f32` and `f64` impls an unsuffixed literal is resolved late: it
//! works where the result's type is already known (`let y: Affine = &x * 2.0;`,
//! an argument), but in method-call position write the suffix:
//! `(&x * 2.0f64).bounds()`.
//!
//! Each operator counts one op ([`Op::Affine`] when it is affine in its
//! varying inputs, [`Op::AffineNonlinear`] for a product or quotient of two
//! varying forms and for `c / x`).

use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use super::arith::{add, div_scalar, mul, neg, scale, shift, sub};
use super::elementary::recip;
use super::Affine;
use crate::counter::{count, Op};

#[inline]
fn op_add(x: &Affine, y: &Affine) -> Affine {
    count(Op::Affine);
    add(x, y)
}

#[inline]
fn op_sub(x: &Affine, y: &Affine) -> Affine {
    count(Op::Affine);
    sub(x, y)
}

/// `x * y`: affine (a scaling) when either side has no noise terms.
#[inline]
pub(crate) fn op_mul(x: &Affine, y: &Affine) -> Affine {
    count(if x.is_empty() || y.is_empty() {
        Op::Affine
    } else {
        Op::AffineNonlinear
    });
    mul(x, y)
}

/// `x / y`: a division by a constant form is a scaling; otherwise `x * (1/y)`.
pub(crate) fn div(x: &Affine, y: &Affine) -> Affine {
    if y.is_empty() && !y.is_entire() {
        let r = div_scalar(x, y.x0);
        let d = r.dec.combine(y.dec);
        return r.with_decoration(d);
    }
    mul(x, &recip(y))
}

#[inline]
pub(crate) fn op_div(x: &Affine, y: &Affine) -> Affine {
    count(if y.is_empty() {
        Op::Affine
    } else {
        Op::AffineNonlinear
    });
    div(x, y)
}

macro_rules! forms_op {
    ($Tr:ident, $m:ident, $Asg:ident, $am:ident, $f:ident) => {
        impl $Tr<&Affine> for &Affine {
            type Output = Affine;
            #[inline]
            fn $m(self, o: &Affine) -> Affine {
                $f(self, o)
            }
        }
        impl $Tr<Affine> for Affine {
            type Output = Affine;
            #[inline]
            fn $m(self, o: Affine) -> Affine {
                $f(&self, &o)
            }
        }
        impl $Tr<&Affine> for Affine {
            type Output = Affine;
            #[inline]
            fn $m(self, o: &Affine) -> Affine {
                $f(&self, o)
            }
        }
        impl $Tr<Affine> for &Affine {
            type Output = Affine;
            #[inline]
            fn $m(self, o: Affine) -> Affine {
                $f(self, &o)
            }
        }
        impl $Asg<&Affine> for Affine {
            #[inline]
            fn $am(&mut self, o: &Affine) {
                *self = $f(self, o);
            }
        }
        impl $Asg<Affine> for Affine {
            #[inline]
            fn $am(&mut self, o: Affine) {
                *self = $f(self, &o);
            }
        }
    };
}

forms_op!(Add, add, AddAssign, add_assign, op_add);
forms_op!(Sub, sub, SubAssign, sub_assign, op_sub);
forms_op!(Mul, mul, MulAssign, mul_assign, op_mul);
forms_op!(Div, div, DivAssign, div_assign, op_div);

#[inline]
fn add_c(x: &Affine, c: f64) -> Affine {
    count(Op::Affine);
    shift(x, c)
}

#[inline]
fn sub_c(x: &Affine, c: f64) -> Affine {
    count(Op::Affine);
    shift(x, -c)
}

#[inline]
fn rsub_c(x: &Affine, c: f64) -> Affine {
    count(Op::Affine);
    shift(&neg(x), c)
}

#[inline]
fn mul_c(x: &Affine, c: f64) -> Affine {
    count(Op::Affine);
    scale(x, c)
}

#[inline]
fn div_c(x: &Affine, c: f64) -> Affine {
    count(Op::Affine);
    div_scalar(x, c)
}

#[inline]
fn rdiv_c(x: &Affine, c: f64) -> Affine {
    count(Op::AffineNonlinear);
    scale(&recip(x), c)
}

macro_rules! scalar_ops {
    ($t:ty) => {
        scalar_ops!(@one $t, Add, add, AddAssign, add_assign, add_c, add_c);
        scalar_ops!(@one $t, Sub, sub, SubAssign, sub_assign, sub_c, rsub_c);
        scalar_ops!(@one $t, Mul, mul, MulAssign, mul_assign, mul_c, mul_c);
        scalar_ops!(@one $t, Div, div, DivAssign, div_assign, div_c, rdiv_c);
    };
    (@one $t:ty, $Tr:ident, $m:ident, $Asg:ident, $am:ident, $f:ident, $rf:ident) => {
        impl $Tr<$t> for Affine {
            type Output = Affine;
            #[inline]
            fn $m(self, c: $t) -> Affine {
                $f(&self, c as f64)
            }
        }
        impl $Tr<$t> for &Affine {
            type Output = Affine;
            #[inline]
            fn $m(self, c: $t) -> Affine {
                $f(self, c as f64)
            }
        }
        impl $Tr<Affine> for $t {
            type Output = Affine;
            #[inline]
            fn $m(self, x: Affine) -> Affine {
                $rf(&x, self as f64)
            }
        }
        impl $Tr<&Affine> for $t {
            type Output = Affine;
            #[inline]
            fn $m(self, x: &Affine) -> Affine {
                $rf(x, self as f64)
            }
        }
        impl $Asg<$t> for Affine {
            #[inline]
            fn $am(&mut self, c: $t) {
                *self = $f(self, c as f64);
            }
        }
    };
}

scalar_ops!(f64);
scalar_ops!(f32);

impl Neg for Affine {
    type Output = Affine;
    #[inline]
    fn neg(self) -> Affine {
        count(Op::Affine);
        neg(&self)
    }
}

impl Neg for &Affine {
    type Output = Affine;
    #[inline]
    fn neg(self) -> Affine {
        count(Op::Affine);
        neg(self)
    }
}

#[cfg(test)]
mod tests {
    use super::super::testkit::*;
    use super::*;
    use crate::Scalar;

    #[test]
    fn operators_agree_with_kernels() {
        let x = Affine::from_range(1.0, 2.0);
        let y = Affine::from_range(-3.0, 0.5);
        let pairs = [
            (&x + &y, add(&x, &y)),
            (x.clone() - y.clone(), sub(&x, &y)),
            (&x * y.clone(), mul(&x, &y)),
            (x.clone() * &y, mul(&x, &y)),
            (&y / &x, mul(&y, &recip(&x))),
        ];
        for (a, b) in pairs {
            assert_eq!(a.center(), b.center());
            assert_eq!(a.len(), b.len());
        }
        check_unary(&x, &(&x * 2.5f32), |t| t * 2.5, 0);
        check_unary(&x, &(2.5f32 * &x), |t| t * 2.5, 0);
        check_unary(&x, &(3.0 - &x), |t| 3.0 - t, 0);
        check_unary(&x, &(3.0f32 - x.clone()), |t| 3.0 - t, 0);
        check_unary(&x, &(&x - 0.1), |t| t - 0.1, 0);
        check_unary(&x, &(&x + 0.1f32), |t| t + 0.1f32 as f64, 0);
        check_unary(&x, &(&x / 3.0), |t| t / 3.0, 0);
        check_unary(&x, &(3.0 / &x), |t| 3.0 / t, 0);
        check_unary(&x, &(0.1f32 / x.clone()), |t| 0.1f32 as f64 / t, 1);
        check_unary(&x, &(-&x), |t| -t, 0);
        let mut z = x.clone();
        z += &y;
        z -= 1.0;
        z *= 2.0f32;
        z /= &x;
        z += y.clone();
        assert!(!z.is_entire());
        let c = Affine::cst(2.0);
        assert_eq!((&x / &c).len(), 1);
    }

    #[test]
    fn division_contains_samples() {
        let ranges = spicy_ranges();
        let mut rng = Rng::new(51);
        for (i, a) in ranges.iter().enumerate().step_by(2) {
            for b in ranges.iter().skip(i % 3).step_by(3) {
                let x = Affine::from_range(a.0, a.1);
                let y = Affine::from_range(b.0, b.1);
                let q = &x / &y;
                check_binary(&x, &y, &q, |s, t| s / t, 0);
                validate(&[&x, &y], &q, |v| v[0] / v[1], &mut rng, 1e-9);
                let m = Affine::mix(&x, &y, &Affine::from_range(0.0, 1.0));
                assert!(m.bounds().contains(x.center()) && m.bounds().contains(y.center()));
            }
        }
    }

    /// `known_within` on a form whose bounds pass what its values reach
    /// (`u^2 - u/4` over `u` in `[-1, 1]`, real range `[-1/64, 1.25]`): the
    /// bounds meet the limits, every sampled value stays inside, and the form
    /// itself is kept (its difference from the unclipped form is exactly 0,
    /// which a clamped new form's would not be).
    #[test]
    fn known_within_meets_the_bounds_and_keeps_the_form() {
        let u = Affine::from_range(-1.0, 1.0);
        let x = &u * &u - u.mul_f32(0.25);
        let (lo, hi) = (x.bounds().lo(), x.bounds().hi());
        // x = u^2 - u/4 over [-1, 1]: its real range is [-1/64, 1.25].
        let y = x.known_within(-1.0 / 64.0, 1.25);
        let b = y.bounds();
        assert!(b.lo() >= -1.0 / 64.0 && b.hi() <= 1.25 && b.lo() >= lo && b.hi() <= hi);
        assert!(
            lo < -1.0 / 64.0,
            "the test needs a form reaching past the range: {lo}"
        );
        for t in samples(-1.0, 1.0, 400) {
            let v = t * t - 0.25 * t;
            assert!(inside(b, v, slack(4, v, 1.0)), "{v} outside {b:?}");
        }
        let d = &y - &x;
        assert_eq!((d.bounds().lo(), d.bounds().hi()), (0.0, 0.0), "{d:?}");
    }

    #[test]
    fn mix_contains_samples() {
        let t = Affine::from_range(0.0, 1.0);
        for r in spicy_ranges().into_iter().step_by(3) {
            let a = Affine::from_range(r.0, r.1);
            let b = Affine::from_range(-2.0, 5.0);
            let m = Affine::mix(&a, &b, &t);
            let bm = m.bounds();
            let (al, ah) = inner(&a);
            for s in samples(al, ah, 10) {
                for u in samples(-2.0, 5.0, 10) {
                    for w in samples(0.0, 1.0, 10) {
                        let v = s + w * (u - s);
                        assert!(
                            inside(bm, v, slack(4, v, s.abs() + u.abs())),
                            "mix({s}, {u}, {w}) = {v} outside {bm:?}"
                        );
                    }
                }
            }
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(300))]
        #[test]
        fn binary_ops_contain_random_points(
            a in -1e3f64..1e3, w in 0.0f64..50.0, c in -1e3f64..1e3, v in 0.0f64..50.0,
            s in 0.0f64..=1.0, t in 0.0f64..=1.0, scale_exp in -8i32..8,
        ) {
            let k = 2f64.powi(scale_exp);
            let (a, w, c, v) = (a * k, w * k, c * k, v * k);
            let x = Affine::from_range(a, a + w);
            let y = Affine::from_range(c, c + v);
            let (p, q) = (a + s * w, c + t * v);
            let (p, q) = (p.clamp(a, a + w), q.clamp(c, c + v));
            let cases: [(Affine, f64); 8] = [
                (&x + &y, p + q),
                (&x - &y, p - q),
                (&x * &y, p * q),
                (&x / &y, p / q),
                (x.min(&y), p.min(q)),
                (x.max(&y), p.max(q)),
                (x.abs().pow(&y.mul_f32(1e-3)), p.abs().powf(q * 1e-3f32 as f64)),
                (y.atan2(&x), if q == 0.0 && p < 0.0 { core::f64::consts::PI } else { q.atan2(p) }),
            ];
            for (i, (z, r)) in cases.iter().enumerate() {
                if r.is_nan() {
                    continue;
                }
                let b = z.bounds();
                // The pow reference rounds twice (q * 1e-3 and pow): a few ulps of slack.
                let tol = if i == 6 { 8.0 * f64::EPSILON * r.abs() } else { 0.0 };
                proptest::prop_assert!(inside(b, *r, tol), "case {} at ({}, {}): {} outside {:?}", i, p, q, r, b);
            }
        }
    }

    #[test]
    fn division_by_constant_forms_and_zero() {
        let x = Affine::from_range(1.0, 2.0);
        assert!((&x / 0.0f64).is_entire());
        assert!((&x / &Affine::from_range(-1.0, 1.0)).is_entire());
        let q = &x / &Affine::from_range(2.0, 4.0);
        check_binary(&x, &Affine::from_range(2.0, 4.0), &q, |s, t| s / t, 0);
    }
}
