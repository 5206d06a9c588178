//! Unit tests of the fixed-size form: exactness where the algebra is exact,
//! tightness against intervals, the entire form and domains.

use super::*;
use crate::{Affine, Scalar};

#[test]
fn inputs_are_exact_and_cancel() {
    let u = Raa::from_range_u(0.0, 0.3);
    assert_eq!((u.bounds().lo(), u.bounds().hi()), (0.0, 0.3));
    assert_eq!((u - u).bounds().width(), 0.0);
    let v = Raa::from_range_v(1.0, 2.0);
    let w = u + v - u;
    assert!(
        (w.bounds().width() - 1.0).abs() < 1e-15
            && w.bounds().contains(1.0)
            && w.bounds().contains(2.0)
    );
    assert!(Raa::from_range(2.0, 2.0).is_point());
    assert!(Raa::try_input(None, f64::NAN, 0.0).is_err());
    assert!(Raa::from_range_u(f64::NEG_INFINITY, 0.0).is_entire());
}

/// Exact operations on points give points, with no error term: a shader's
/// halving loop variable (`scale = scale / 2`) stays a point, so dividing by it
/// stays a scaling instead of a product with a reciprocal's enclosure. It fails
/// with a zero error term's product counted as a rounding (`0.5 +- 1e-323`), or
/// with a point's exact scaling given the rounding error `u |x0 c|`.
#[test]
fn exact_operations_on_points_give_points() {
    let mut scale = Raa::constant(1.0);
    for k in 1..=20 {
        scale = scale.div_ref(&Raa::constant(2.0));
        assert!(scale.is_point(), "{scale:?}");
        assert_eq!(scale.bounds().lo(), 0.5f64.powi(k));
    }
    for (a, b) in [(3.0, 0.25), (0.75, 4.0), (-6.0, 0.5)] {
        let p = Raa::constant(a) * Raa::constant(b);
        assert!(p.is_point() && p.bounds().lo() == a * b, "{p:?}");
        let q = Raa::constant(a).div_ref(&Raa::constant(b));
        assert!(q.is_point() && q.bounds().lo() == a / b, "{q:?}");
    }
    // A point scaled by a constant that is no power of two, exactly.
    let s = Raa::constant(0.5).mul_f32(3.0);
    assert!(s.is_point() && s.bounds().lo() == 1.5, "{s:?}");
}

#[test]
fn products_keep_the_correlation() {
    // x (4 - x) over [1, 3] is [3, 4].
    let x = Raa::from_range_u(1.0, 3.0);
    let b = (x * x.rsub_f32(4.0)).bounds();
    assert!(
        b.lo() <= 3.0 && b.hi() >= 4.0 && b.width() < 1.0 + 1e-12,
        "{b:?}"
    );
    // The dedicated square of a symmetric range is [0, r^2].
    let s = Raa::from_range_v(-1.0, 1.0).sqr().bounds();
    assert!(s.lo() <= 0.0 && s.lo() > -1e-13 && s.hi() >= 1.0 && s.hi() < 1.0 + 1e-13);
}

#[test]
fn as_tight_as_the_sparse_form_on_one_nonlinear_step() {
    let cases: [fn(&Raa) -> Raa; 4] = [|x| x.exp(), |x| x.sin(), |x| x.sqrt(), |x| x.recip()];
    let sparse: [fn(&Affine) -> Affine; 4] =
        [|x| x.exp(), |x| x.sin(), |x| x.sqrt(), |x| x.recip()];
    for (f, g) in cases.iter().zip(sparse.iter()) {
        let a = f(&Raa::from_range_u(0.5, 0.75)).bounds();
        let b = g(&Affine::from_range(0.5, 0.75)).bounds();
        assert!(
            (a.width() - b.width()).abs() <= 1e-12 * b.width().max(1.0),
            "{a:?} vs {b:?}"
        );
    }
}

#[test]
fn errors_add_where_the_sparse_form_cancels() {
    // sin(u) - sin(u): the sparse form shares the approximation symbol, the
    // fixed form's error terms are independent (twice the error, still sound).
    let x = Raa::from_range_u(0.0, 0.5);
    let d = x.sin() - x.sin();
    assert!(d.bounds().contains(0.0) && d.err() > 0.0 && d.coeff_u() == 0.0);
}

#[test]
fn entire_and_domains() {
    let e = Raa::entire();
    assert!(
        e.bounds().lo() == f64::NEG_INFINITY && (e * Raa::constant(0.0)).bounds().width() == 0.0
    );
    let z = Raa::from_range_u(-1.0, 1.0);
    assert!(z.recip().is_entire());
    assert_eq!(z.sqrt().decoration(), Decoration::OutsideDomain);
    assert!(Raa::from_range_u(1e308, 1.7e308).mul_f32(1e10).is_entire());
    let big = Raa::from_range_v(700.0, 800.0).exp();
    assert!(big.is_entire() && !big.bounds().lo().is_nan());
    assert!(format!("{:?}", Raa::from_range_u(0.0, 1.0)).contains("eu"));
}

#[test]
fn join_encloses_both_branches() {
    let u = Raa::from_range_u(0.0, 1.0);
    let a = u.mul_f32(2.0);
    let b = u.add_f32(0.5);
    let j = <Raa as crate::affine::form::Form>::join(&a, &b);
    for k in 0..=20 {
        let t = k as f64 / 20.0;
        let e = 2.0 * t - 1.0; // the u slot's value at u = t
        let (va, vb) = (2.0 * t, t + 0.5);
        let lin = j.center() + j.coeff_u() * e;
        assert!((va - lin).abs() <= j.err() + 1e-15 && (vb - lin).abs() <= j.err() + 1e-15);
    }
}
