//! Common subexpressions are computed once: on affine forms that keeps the correlation.

mod common;

use common::*;
use shaders_stdlib::{shader, Lights, Scalar};

shader! {
    surface same_twice() {
        Ci = color(sin(s * 10.0) - sin(s * 10.0), 0.0, 0.0);
    }
    surface through_variables() {
        let a = sin(s * 10.0);
        let b = sin(s * 10.0);
        Ci = color(a - b, 0.0, 0.0);
    }
    surface not_after_assignment() {
        let mut x = s;
        let a = sin(x * 10.0);
        x = x + 0.5;
        let b = sin(x * 10.0);
        Ci = color(a - b, 0.0, 0.0);
    }
}

#[test]
fn identical_subexpressions_cancel_on_affine() {
    let lights = Lights::default();
    let r = Region {
        u: [0.2, 0.3],
        v: [0.5, 0.6],
    };
    // Width 0 up to the outward rounding of `Interval::width` (one subnormal ulp).
    for b in [
        affine(&SameTwice, r, &lights).ci.r.bounds(),
        affine(&ThroughVariables, r, &lights).ci.r.bounds(),
    ] {
        assert_eq!((b.lo(), b.hi()), (0.0, 0.0), "{b:?}");
    }
    // Intervals cannot see that both sides are one value.
    assert!(interval(&SameTwice, r, &lights).ci.r.bounds().width() > 0.1);
}

#[test]
fn an_assignment_ends_the_reuse() {
    let lights = Lights::default();
    // sin(10 s) - sin(10 s + 5) is not constant: CSE must not merge the two.
    let p1 = point(&NotAfterAssignment, 0.21, 0.5, &lights).ci.r;
    let p2 = point(&NotAfterAssignment, 0.29, 0.5, &lights).ci.r;
    assert!((p1 - p2).abs() > 1e-3);
    let r = Region {
        u: [0.2, 0.3],
        v: [0.5, 0.6],
    };
    let a = affine(&NotAfterAssignment, r, &lights).ci.r.bounds();
    assert!(a.contains(p1) && a.contains(p2));
}
