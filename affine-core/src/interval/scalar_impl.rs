//! `impl Scalar for Interval`: every method forwards to the inherent one of
//! the same name (one op count each), so concrete and generic code agree.
//!
//! ```
//! use affine_core::{Interval, Scalar, Truth};
//! fn shade<S: Scalar>(s: &S) -> S {
//!     // 0.5 + 0.5 * sin(10 s), then a mask s >= 0.5
//!     let w = s.mul_f32(10.0).sin().mul_f32(0.5).add_f32(0.5);
//!     let m = S::step(&S::cst(0.5), s);
//!     S::select(&m, &w, &S::cst(0.0))
//! }
//! let r = shade(&Interval::new(0.0, 0.25));
//! assert_eq!(r, Interval::point(0.0)); // the mask is certainly 0 there
//! let r = shade(&Interval::new(0.6, 0.7));
//! assert!(r.bounds().contains(0.5 + 0.5 * 6.5f64.sin()));
//! assert_eq!(Interval::new(0.6, 0.7).decide(), Truth::Unknown);
//! ```

use super::bound::lift;
use super::Interval;
use crate::scalar::{Scalar, Truth};

impl Scalar for Interval {
    /// The point `[x, x]` (f32 to f64 is exact); a non-finite `x` is lifted
    /// as described in the [`interval`](super) module docs. Not counted as an operation.
    #[inline]
    fn cst(x: f32) -> Interval {
        lift(f64::from(x))
    }

    /// The interval itself, decoration included. Not counted.
    #[inline]
    fn bounds(&self) -> Interval {
        *self
    }

    /// [`Interval::mid`]: the midpoint; the finite endpoint of a half-line,
    /// 0 for the entire line. Not counted.
    #[inline]
    fn center(&self) -> f64 {
        self.mid()
    }

    #[inline]
    fn add_f32(&self, c: f32) -> Interval {
        *self + c
    }
    #[inline]
    fn sub_f32(&self, c: f32) -> Interval {
        *self - c
    }
    #[inline]
    fn rsub_f32(&self, c: f32) -> Interval {
        c - *self
    }
    #[inline]
    fn mul_f32(&self, c: f32) -> Interval {
        *self * c
    }
    #[inline]
    fn div_f32(&self, c: f32) -> Interval {
        *self / c
    }
    #[inline]
    fn rdiv_f32(&self, c: f32) -> Interval {
        c / *self
    }

    #[inline]
    fn sqr(&self) -> Interval {
        Interval::sqr(*self)
    }
    #[inline]
    fn recip(&self) -> Interval {
        Interval::recip(*self)
    }
    #[inline]
    fn sqrt(&self) -> Interval {
        Interval::sqrt(*self)
    }
    #[inline]
    fn inversesqrt(&self) -> Interval {
        Interval::inversesqrt(*self)
    }
    #[inline]
    fn exp(&self) -> Interval {
        Interval::exp(*self)
    }
    #[inline]
    fn ln(&self) -> Interval {
        Interval::ln(*self)
    }
    #[inline]
    fn log(&self, base: f32) -> Interval {
        Interval::log(*self, base)
    }
    #[inline]
    fn pow(&self, e: &Interval) -> Interval {
        Interval::pow(*self, *e)
    }
    #[inline]
    fn powf(&self, e: f32) -> Interval {
        Interval::powf(*self, e)
    }
    #[inline]
    fn sin(&self) -> Interval {
        Interval::sin(*self)
    }
    #[inline]
    fn cos(&self) -> Interval {
        Interval::cos(*self)
    }
    #[inline]
    fn tan(&self) -> Interval {
        Interval::tan(*self)
    }
    #[inline]
    fn asin(&self) -> Interval {
        Interval::asin(*self)
    }
    #[inline]
    fn acos(&self) -> Interval {
        Interval::acos(*self)
    }
    #[inline]
    fn atan(&self) -> Interval {
        Interval::atan(*self)
    }
    #[inline]
    fn atan2(&self, x: &Interval) -> Interval {
        Interval::atan2(*self, *x)
    }
    #[inline]
    fn abs(&self) -> Interval {
        Interval::abs(*self)
    }
    #[inline]
    fn sign(&self) -> Interval {
        Interval::sign(*self)
    }
    #[inline]
    fn floor(&self) -> Interval {
        Interval::floor(*self)
    }
    #[inline]
    fn ceil(&self) -> Interval {
        Interval::ceil(*self)
    }
    #[inline]
    fn round(&self) -> Interval {
        Interval::round(*self)
    }
    #[inline]
    fn fract(&self) -> Interval {
        Interval::fract(*self)
    }
    #[inline]
    fn modulo(&self, m: f32) -> Interval {
        Interval::modulo(*self, m)
    }
    #[inline]
    fn min(&self, o: &Interval) -> Interval {
        Interval::min(*self, *o)
    }
    #[inline]
    fn max(&self, o: &Interval) -> Interval {
        Interval::max(*self, *o)
    }
    #[inline]
    fn clamp(&self, lo: f32, hi: f32) -> Interval {
        Interval::clamp(*self, lo, hi)
    }
    #[inline]
    fn step(edge: &Interval, x: &Interval) -> Interval {
        Interval::step(*edge, *x)
    }
    #[inline]
    fn smoothstep(e0: &Interval, e1: &Interval, x: &Interval) -> Interval {
        Interval::smoothstep(*e0, *e1, *x)
    }
    #[inline]
    fn mix(a: &Interval, b: &Interval, t: &Interval) -> Interval {
        Interval::mix(*a, *b, *t)
    }
    #[inline]
    fn decide(&self) -> Truth {
        Interval::decide(self)
    }
    #[inline]
    fn select(mask: &Interval, then: &Interval, otherwise: &Interval) -> Interval {
        Interval::select(*mask, *then, *otherwise)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::counter::{measure, ENABLED};
    use crate::Decoration;

    /// Generic code sees the same results as the inherent methods.
    fn through_trait<S: Scalar>(x: &S, y: &S) -> Vec<S> {
        vec![
            x.sqr(),
            x.recip(),
            x.sqrt(),
            x.inversesqrt(),
            x.exp(),
            x.ln(),
            x.log(2.0),
            x.pow(y),
            x.powf(3.0),
            x.sin(),
            x.cos(),
            x.tan(),
            x.asin(),
            x.acos(),
            x.atan(),
            x.atan2(y),
            x.abs(),
            x.sign(),
            x.floor(),
            x.ceil(),
            x.round(),
            x.fract(),
            x.modulo(0.75),
            x.min(y),
            x.max(y),
            x.clamp(0.25, 0.5),
            S::step(y, x),
            S::smoothstep(&S::cst(0.0), &S::cst(1.0), x),
            S::mix(x, y, &S::cst(0.25)),
            S::select(&S::step(y, x), x, y),
            x.add_f32(1.5),
            x.sub_f32(1.5),
            x.rsub_f32(1.5),
            x.mul_f32(1.5),
            x.div_f32(1.5),
            x.rdiv_f32(1.5),
            x.clone() + y.clone(),
            x.clone() - y.clone(),
            x.clone() * y.clone(),
            x.clone() / y.clone(),
            -x.clone(),
        ]
    }

    #[test]
    fn trait_and_inherent_methods_agree() {
        let (x, y) = (Interval::new(0.25, 0.75), Interval::new(0.5, 2.0));
        let c = |v: f64| Interval::point(v);
        let direct = vec![
            x.sqr(),
            x.recip(),
            x.sqrt(),
            x.inversesqrt(),
            x.exp(),
            x.ln(),
            x.log(2.0),
            x.pow(y),
            x.powf(3.0),
            x.sin(),
            x.cos(),
            x.tan(),
            x.asin(),
            x.acos(),
            x.atan(),
            x.atan2(y),
            x.abs(),
            x.sign(),
            x.floor(),
            x.ceil(),
            x.round(),
            x.fract(),
            x.modulo(0.75),
            x.min(y),
            x.max(y),
            x.clamp(0.25, 0.5),
            Interval::step(y, x),
            Interval::smoothstep(c(0.0), c(1.0), x),
            Interval::mix(x, y, c(0.25)),
            Interval::select(Interval::step(y, x), x, y),
            x + 1.5f64,
            x - 1.5f64,
            1.5f64 - x,
            x * 1.5f64,
            x / 1.5f64,
            1.5f64 / x,
            x + y,
            x - y,
            x * y,
            x / y,
            -x,
        ];
        assert_eq!(through_trait(&x, &y), direct);
    }

    #[test]
    fn constants_bounds_and_centers() {
        assert_eq!(Interval::cst(0.1), Interval::point(f64::from(0.1f32)));
        assert_eq!(
            Interval::cst(f32::INFINITY),
            Interval::new(f64::MAX, f64::INFINITY)
        );
        assert!(Interval::cst(f32::NAN).is_entire());
        assert_eq!(
            Interval::cst(f32::NAN).decoration(),
            Decoration::OutsideDomain
        );
        let x = Interval::new(1.0, 2.0).with_decoration(Decoration::OutsideDomain);
        assert_eq!(x.bounds(), x);
        assert_eq!(x.bounds().decoration(), Decoration::OutsideDomain);
        assert_eq!(Scalar::center(&x), 1.5);
        assert_eq!(Scalar::center(&Interval::new(f64::NEG_INFINITY, 3.0)), 3.0);
        assert_eq!(Scalar::center(&Interval::entire()), 0.0);
    }

    #[test]
    fn each_method_counts_once() {
        let (x, y) = (Interval::new(0.25, 0.75), Interval::new(0.5, 2.0));
        let (v, n) = measure(|| through_trait(&x, &y));
        // select(step(..)) and smoothstep/mix with constants: cst is not counted,
        // the step inside select is (one extra op).
        let expected = if ENABLED { v.len() as u64 + 1 } else { 0 };
        assert_eq!(n.interval_ops, expected);
        let (_, n) = measure(|| (Interval::cst(1.0), x.bounds(), Scalar::center(&x)));
        assert_eq!(n.interval_ops, 0);
    }
}
