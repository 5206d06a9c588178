//! Derivatives: `Du`, `Dv`, `Deriv`, `calculatenormal`, `area` on the divided-difference
//! triple (the default) and on automatic differentiation (`#[derivatives(grad)]`):
//! values against the analytic derivative, enclosures against f64 points, op counts.

mod common;

use affine_core::counter::measure;
use common::*;
use shaders_stdlib::{shader, Lights, Shader};

shader! {
    /// A sine-wave bump on the plane, on divided differences.
    surface bumps() {
        let h = sin(s * 10.0) * 0.1;
        let n = calculatenormal(P + N * h);
        Ci = color(Du(h), n.x, area(P) + Deriv(h, s));
        Oi = color(Dv(h), n.z, 0.0);
    }

    /// The same on automatic differentiation.
    #[derivatives(grad)]
    surface bumps_grad() {
        let h = sin(s * 10.0) * 0.1;
        let n = calculatenormal(P + N * h);
        Ci = color(Du(h), n.x, area(P) + Deriv(h, s));
        Oi = color(Dv(h), n.z, 0.0);
    }

    /// The bump shader's pattern: `N` is reassigned from a normal computed from `N`.
    surface bump_n() {
        N = calculatenormal(P + N * sin(s * 10.0) * 0.1);
        Ci = color(N.x, N.y, N.z);
    }
}

#[test]
fn values_match_the_analytic_derivatives() {
    let lights = Lights::default();
    for k in 0..50 {
        let (u, v) = (0.02 * k as f64, 0.5);
        // h = 0.1 sin(10 u): dh/du = cos(10 u); P + N h = (u, v, h): normal (-dh/du, 0, 1);
        // area(P) = |dPdu x dPdv| = 1; Deriv(h, s) = Du(h)/Du(s) + Dv(h)/Dv(s) with Dv(s) = 0.
        let exact = (10.0 * u).cos();
        let g = point(&BumpsGrad, u, v, &lights);
        assert!(
            (g.ci.r - exact).abs() < 1e-5,
            "Grad Du at {u}: {} vs {exact}",
            g.ci.r
        );
        assert!((g.ci.g + exact).abs() < 1e-5 && (g.oi.g - 1.0).abs() < 1e-9);
        assert!(g.oi.r.abs() < 1e-12, "Dv(h) = 0");
        let d = point(&Bumps, u, v, &lights);
        // Divided differences with du = 1e-3: error at most |h''| du / 2 = 5e-3 (plus f32 lifts).
        assert!(
            (d.ci.r - exact).abs() < 6e-3,
            "Deriv Du at {u}: {} vs {exact}",
            d.ci.r
        );
        assert!((d.ci.g + exact).abs() < 6e-3);
        let n = point(&BumpN, u, v, &lights);
        assert!(
            (n.ci.r + (10.0 * u).cos()).abs() < 6e-3 && (n.ci.b - 1.0).abs() < 1e-9,
            "{:?}",
            n.ci
        );
    }
    // Dv(s) = 0 makes Deriv(h, s) infinite or NaN on points: RenderMan's definition.
    assert_eq!(Bumps::NEEDS.deriv.names(), vec!["P", "N", "s"]);
    assert_eq!(BumpN::NEEDS.deriv.names(), vec!["P", "N", "s"]);
}

#[test]
fn range_derivatives_enclose_point_derivatives() {
    // Measured: divided differences over intervals lose the correlation of f(u + du)
    // and f(u) and divide by du; affine forms keep it; Grad needs no division.
    for (name, (wi, wa)) in [
        ("Deriv", check_enclosures(&BumpN, 3, 200, 64, 0.05)),
        ("Grad", check_enclosures(&BumpNGradTop, 4, 200, 64, 0.05)),
    ] {
        eprintln!("{name}: bump normal mean width interval {wi:.4}, affine {wa:.4}");
    }
}

#[test]
fn op_counts_of_the_two_carriers() {
    let lights = Lights::default();
    let r = Region {
        u: [0.3, 0.32],
        v: [0.5, 0.52],
    };
    let (_, d) = measure(|| affine(&BumpN, r, &lights));
    let (_, g) = measure(|| affine(&BumpNGradTop, r, &lights));
    assert!(d.deriv_ops > 0 && d.grad_ops == 0, "{d:?}");
    assert!(g.grad_ops > 0 && g.deriv_ops == 0, "{g:?}");
    eprintln!("bump normal on Affine: Deriv {d:?}\n                      Grad  {g:?}");
}

shader! {
    #[derivatives(grad)]
    surface bump_n_grad_top() {
        N = calculatenormal(P + N * sin(s * 10.0) * 0.1);
        Ci = color(N.x, N.y, N.z);
    }
}

shader! {
    /// Carrier values through a varying `if` and a varying `while`.
    surface cone_flow() {
        let mut h = s * 2.0;
        if t > 0.5 { h = sin(s * 10.0); }
        let mut k = s;
        while k < 1.0 { k += 0.3 + s * 0.1; }
        Ci = color(Du(h), Du(k), Dv(h) + h);
    }

    #[derivatives(grad)]
    surface cone_flow_grad() {
        let mut h = s * 2.0;
        if t > 0.5 { h = sin(s * 10.0); }
        let mut k = s;
        while k < 1.0 { k += 0.3 + s * 0.1; }
        Ci = color(Du(h), Du(k), Dv(h) + h);
    }
}

#[test]
fn carriers_flow_through_conditions_and_loops() {
    let lights = Lights::default();
    // At a point: t > 0.5 gives h = sin(10 s), Du(h) = 10 cos(10 s); k = s + n (0.3 + 0.1 s).
    let g = point(&ConeFlowGrad, 0.2, 0.7, &lights);
    assert!((g.ci.r - 10.0 * 2.0f64.cos()).abs() < 1e-4, "{:?}", g.ci);
    assert!(
        (g.ci.g - (1.0 + 3.0 * 0.1)).abs() < 1e-6,
        "three steps: dk/du = 1 + 3 * 0.1: {:?}",
        g.ci
    );
    check_enclosures(&ConeFlow, 8, 100, 64, 0.05);
    check_enclosures(&ConeFlowGrad, 9, 100, 64, 0.05);
}
