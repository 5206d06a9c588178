//! `impl Scalar` for the affine carriers: the trait methods, each counting one op.
//!
//! The approximations live in `arith.rs` (the sparse form's primitives),
//! `elementary.rs`, `trig.rs`, `nonsmooth.rs` and `select.rs` (generic over
//! [`Form`](super::form::Form)); this file only routes and counts
//! ([`Op::AffineNonlinear`](crate::counter::Op) for every operation that is not affine in its
//! inputs, `Op::Affine` for the affine ones and for a `select` whose mask is
//! certain), for [`Affine`] and, through [`scalar_via_form`], for [`Raa`](crate::Raa).

use super::Affine;

/// `impl Scalar` for an affine carrier whose [`Form`](super::form::Form)
/// primitives are implemented: every method routes to the approximation shared
/// by both carriers and counts one op. Used for [`Affine`] here and for
/// [`Raa`](crate::Raa).
macro_rules! scalar_via_form {
    ($t:ident, correlated: $c:expr) => {
        $crate::affine::scalar_impl::scalar_via_form!($t, correlated: $c, by_ref: {});
    };
    ($t:ident, correlated: $c:expr, by_ref: { $($by_ref:item)* }) => {
        impl $crate::Scalar for $t {
            const CORRELATED: bool = $c;
            $($by_ref)*

            /// The exact constant: the f64 value of `x`.
            #[inline]
            fn cst(x: f32) -> $t {
                $t::constant(x as f64)
            }
            #[inline]
            fn bounds(&self) -> $crate::Interval {
                $t::bounds(self)
            }
            #[inline]
            fn center(&self) -> f64 {
                self.x0
            }
            #[inline]
            fn add_f32(&self, c: f32) -> $t {
                $crate::counter::count($crate::counter::Op::Affine);
                $crate::affine::form::shift(self, c as f64)
            }
            #[inline]
            fn sub_f32(&self, c: f32) -> $t {
                $crate::counter::count($crate::counter::Op::Affine);
                $crate::affine::form::shift(self, -(c as f64))
            }
            #[inline]
            fn rsub_f32(&self, c: f32) -> $t {
                $crate::counter::count($crate::counter::Op::Affine);
                $crate::affine::form::shift(&$crate::affine::form::neg(self), c as f64)
            }
            #[inline]
            fn mul_f32(&self, c: f32) -> $t {
                $crate::counter::count($crate::counter::Op::Affine);
                $crate::affine::form::scale(self, c as f64)
            }
            #[inline]
            fn div_f32(&self, c: f32) -> $t {
                $crate::counter::count($crate::counter::Op::Affine);
                $crate::affine::form::div_scalar(self, c as f64)
            }
            #[inline]
            fn rdiv_f32(&self, c: f32) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::form::scale(&$crate::affine::elementary::recip(self), c as f64)
            }
            fn sqr(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::form::sqr(self)
            }
            fn recip(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::elementary::recip(self)
            }
            fn sqrt(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::elementary::sqrt(self)
            }
            fn inversesqrt(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::elementary::inversesqrt(self)
            }
            fn exp(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::elementary::exp(self)
            }
            fn ln(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::elementary::ln(self)
            }
            fn log(&self, base: f32) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::elementary::log(self, base as f64)
            }
            fn pow(&self, e: &$t) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::elementary::pow(self, e)
            }
            fn powf(&self, e: f32) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::elementary::powf(self, e as f64)
            }
            fn sin(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::trig::sin(self)
            }
            fn cos(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::trig::cos(self)
            }
            fn sin_cos(&self) -> ($t, $t) {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::trig::sin_cos(self)
            }
            fn tan(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::trig::tan(self)
            }
            fn asin(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::trig::asin(self)
            }
            fn acos(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::trig::acos(self)
            }
            fn atan(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::trig::atan(self)
            }
            fn atan2(&self, x: &$t) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::trig::atan2(self, x)
            }
            fn abs(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::abs(self)
            }
            fn sign(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::sign(self)
            }
            fn floor(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::floor(self)
            }
            fn ceil(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::ceil(self)
            }
            fn round(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::round(self)
            }
            fn fract(&self) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::fract(self)
            }
            fn modulo(&self, m: f32) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::modulo(self, m as f64)
            }
            fn min(&self, o: &$t) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::min(self, o)
            }
            fn max(&self, o: &$t) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::max(self, o)
            }
            fn clamp(&self, lo: f32, hi: f32) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::clamp(self, lo as f64, hi as f64)
            }
            /// The form kept and its bounds met with `[lo, hi]` (mixed mode's
            /// range beside the form): the caller's knowledge cuts the bounds
            /// without losing a correlation, as `clamp`'s new form would.
            fn known_within(&self, lo: f32, hi: f32) -> $t {
                if $crate::affine::form::Form::is_entire(self) || lo.is_nan() || hi.is_nan() {
                    return self.clamp(lo, hi);
                }
                $crate::affine::form::Form::clip_to(self.clone(), lo as f64, hi as f64)
            }
            fn step(edge: &$t, x: &$t) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::step(edge, x)
            }
            fn smoothstep(e0: &$t, e1: &$t, x: &$t) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::nonsmooth::smoothstep(e0, e1, x)
            }
            fn mix(a: &$t, b: &$t, t: &$t) -> $t {
                $crate::counter::count($crate::counter::Op::AffineNonlinear);
                $crate::affine::form::mix(a, b, t)
            }
            fn decide(&self) -> $crate::Truth {
                $crate::affine::select::decide(self)
            }
            fn select(mask: &$t, then: &$t, otherwise: &$t) -> $t {
                let certain = $crate::affine::select::decide(mask) != $crate::Truth::Unknown;
                $crate::counter::count(if certain {
                    $crate::counter::Op::Affine
                } else {
                    $crate::counter::Op::AffineNonlinear
                });
                $crate::affine::select::select(mask, then, otherwise)
            }
        }
    };
}
pub(crate) use scalar_via_form;

// The sparse form is not `Copy`: its operators by reference copy nothing.
scalar_via_form!(Affine, correlated: true, by_ref: {
    #[inline]
    fn add_ref(&self, o: &Affine) -> Affine {
        self + o
    }
    #[inline]
    fn sub_ref(&self, o: &Affine) -> Affine {
        self - o
    }
    #[inline]
    fn mul_ref(&self, o: &Affine) -> Affine {
        self * o
    }
    #[inline]
    fn div_ref(&self, o: &Affine) -> Affine {
        self / o
    }
});

#[cfg(test)]
mod tests {
    use super::*;
    use crate::affine::testkit::*;
    use crate::Scalar;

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
