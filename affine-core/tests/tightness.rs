//! Affine forms keep the correlations intervals lose.

use affine_core::{Affine, Interval, Scalar};

fn width<S: Scalar>(x: &S) -> f64 {
    x.bounds().width()
}

#[test]
fn x_minus_x_is_exactly_zero() {
    for (lo, hi) in [(0.0, 1.0), (-3.0, 2.0), (1e-9, 1e9), (-1e300, 1e300)] {
        let x = Affine::from_range(lo, hi);
        let d = x.clone() - x.clone();
        assert_eq!(d.bounds().lo(), 0.0, "[{lo}, {hi}]");
        assert_eq!(d.bounds().hi(), 0.0, "[{lo}, {hi}]");
    }
}

#[test]
fn affine_is_strictly_narrower_on_dependency_heavy_expressions() {
    for (lo, hi) in [(0.0, 1.0), (-0.5, 0.75), (-2.0, 2.0)] {
        let (i, a) = (Interval::new(lo, hi), Affine::from_range(lo, hi));
        // (x + 1) * (x - 1)
        let wi = width(&((i + 1.0) * (i - 1.0)));
        let wa = width(&(a.add_f32(1.0) * a.sub_f32(1.0)));
        assert!(
            wa < wi,
            "(x+1)(x-1) on [{lo}, {hi}]: affine {wa} vs interval {wi}"
        );
        // x * (1 - x)
        let wi = width(&(i * i.rsub_f32(1.0)));
        let wa = width(&(a.clone() * a.rsub_f32(1.0)));
        assert!(
            wa < wi,
            "x(1-x) on [{lo}, {hi}]: affine {wa} vs interval {wi}"
        );
    }
    // sin(x)^2 + cos(x)^2, over ranges narrow enough for linear approximations
    // of sin and cos to beat their ranges (on [-2, 2] they do not)
    for (lo, hi) in [(0.0, 0.5), (1.0, 1.25), (-0.3, 0.2)] {
        let (i, a) = (Interval::new(lo, hi), Affine::from_range(lo, hi));
        let wi = width(&(i.sin().sqr() + i.cos().sqr()));
        let wa = width(&(a.sin().sqr() + a.cos().sqr()));
        assert!(
            wa < wi,
            "sin^2+cos^2 on [{lo}, {hi}]: affine {wa} vs interval {wi}"
        );
    }
}

#[test]
fn reciprocal_matches_the_papers_worked_example() {
    // 1/x on [0.5, 2]: alpha = -1/(ab) = -1, x* = sqrt(ab) = 1,
    // d1 = 1/a - alpha a = 2.5, d2 = 1/x* - alpha x* = 2, zeta = 2.25, delta = 0.25.
    // With x = 1.25 + 0.75 e1: 1/x ~ -x + 2.25 +- 0.25 = 1 - 0.75 e1 +- 0.25.
    let x = Affine::from_range(0.5, 2.0);
    let r = x.recip();
    assert!((r.center() - 1.0).abs() < 1e-12, "centre {}", r.center());
    let sym = x.terms()[0].0;
    let lin = r.terms().iter().find(|(s, _)| *s == sym).unwrap().1;
    assert!((lin + 0.75).abs() < 1e-12, "linear coefficient {lin}");
    // The form's own range is the paper's [0, 2] ...
    let (lo, hi) = (r.center() - r.radius(), r.center() + r.radius());
    assert!(
        (lo - 0.0).abs() < 1e-12 && (hi - 2.0).abs() < 1e-12,
        "{lo} {hi}"
    );
    // ... and mixed mode keeps the exact image [0.5, 2] beside it.
    let b = r.bounds();
    assert!(b.lo() <= 0.5 && b.hi() >= 2.0);
    assert!(b.lo() > 0.5 - 1e-12 && b.hi() < 2.0 + 1e-12, "{b:?}");
}

#[test]
fn sqr_is_tighter_than_the_papers_product() {
    for (lo, hi) in [(-1.0, 2.0), (0.5, 3.0), (-4.0, -1.0)] {
        let x = Affine::from_range(lo, hi);
        let s = x.sqr();
        let paper = x.mul_trivial(&x);
        let better = x.clone() * x.clone();
        // The forms themselves (mixed mode cuts both products' bounds to the
        // interval square here, so the bounds alone could not tell them apart).
        assert!(
            s.radius() < paper.radius(),
            "[{lo}, {hi}]: sqr {:?} vs paper x*x {:?}",
            s,
            paper
        );
        assert!(
            width(&s) <= width(&better) * (1.0 + 1e-12),
            "[{lo}, {hi}]: sqr {:?} vs x*x {:?}",
            s.bounds(),
            better.bounds()
        );
        // and it is sound
        for k in 0..=64 {
            let v = lo + (hi - lo) * k as f64 / 64.0;
            assert!(s.bounds().contains(v * v));
        }
    }
}
