//! Op-counter proofs (affine-core's `op-counter` feature, enabled for these tests):
//! uniform subexpressions cost no range operations, derivative-free shaders no
//! derivative operations, `Du(f)` lifts only `f`'s cone, and a product of one
//! value with itself is one power.

mod common;

use affine_core::counter::measure;
use common::*;
use shaders_stdlib::{shader, Lights};

shader! {
    /// Only `s` varies; the uniform part is long.
    surface uniform_heavy(Ka: f32 = 1.5, Kd: f32 = 0.25) {
        let k = sin(Ka * 3.0) * Kd + sqrt(Ka) * exp(Kd) / (1.0 + pow(Ka, 3.0)) + 2.0;
        Ci = color(s * k, 0.0, 0.0);
    }

    /// The same with the uniform part replaced by one constant.
    surface uniform_light() {
        Ci = color(s * 2.5, 0.0, 0.0);
    }

    /// A derivative-free shader with some work.
    surface no_derivatives() {
        let f = sin(s * 10.0) * t;
        Ci = color(f, f * f, 0.0);
    }

    /// `Du(f)` plus a large computation outside `f`'s cone.
    surface du_with_extra() {
        let f = s * s;
        let extra = sin(t * 3.0) * cos(t * 5.0) + exp(t) * sqrt(t + 1.0);
        Ci = color(Du(f), extra, extra * extra);
    }

    /// A cube and a square written as products of one value.
    surface powers_by_products() {
        let x = s * 3.0 - t;
        Ci = color(x * x * x, x * x, 0.0);
    }

    /// The same powers through `pow`.
    surface powers_by_pow() {
        let x = s * 3.0 - t;
        Ci = color(pow(x, 3.0), pow(x, 2.0), 0.0);
    }

    /// The same cube as products of two different values (what the macro did
    /// before it knew powers).
    surface cube_by_distinct_products() {
        let x = s * 3.0 - t;
        let y = s * 3.0 - t;
        Ci = color(x * y * x, y * x, 0.0);
    }

    /// `Du(f)` alone.
    surface du_alone() {
        let f = s * s;
        Ci = color(Du(f), 0.0, 0.0);
    }
}

fn region() -> Region {
    Region {
        u: [0.3, 0.35],
        v: [0.6, 0.62],
    }
}

#[test]
fn uniform_subexpressions_run_in_f32() {
    const _: () = assert!(
        affine_core::counter::ENABLED,
        "the op-counter feature is on for these tests"
    );
    let lights = Lights::default();
    let (_, heavy) = measure(|| interval(&UniformHeavy::default(), region(), &lights));
    let (_, light) = measure(|| interval(&UniformLight, region(), &lights));
    assert_eq!(
        heavy.interval_ops, light.interval_ops,
        "{heavy:?} vs {light:?}"
    );
    let (_, heavy) = measure(|| affine(&UniformHeavy::default(), region(), &lights));
    let (_, light) = measure(|| affine(&UniformLight, region(), &lights));
    assert_eq!(heavy.affine_ops, light.affine_ops, "{heavy:?} vs {light:?}");
    assert_eq!(heavy.affine_nonlinear, light.affine_nonlinear);
    eprintln!("uniform-heavy shader on Affine: {heavy:?}");
}

#[test]
fn derivative_free_shaders_do_no_derivative_ops() {
    let lights = Lights::default();
    let (_, c) = measure(|| affine(&NoDerivatives, region(), &lights));
    assert_eq!((c.deriv_ops, c.grad_ops), (0, 0), "{c:?}");
    assert!(c.affine_ops > 0);
}

#[test]
fn du_lifts_only_its_cone() {
    let lights = Lights::default();
    let (_, with_extra) = measure(|| affine(&DuWithExtra, region(), &lights));
    let (_, alone) = measure(|| affine(&DuAlone, region(), &lights));
    assert!(alone.deriv_ops > 0);
    assert_eq!(
        with_extra.deriv_ops, alone.deriv_ops,
        "{with_extra:?} vs {alone:?}"
    );
    eprintln!(
        "Du(s*s) on Deriv<Affine>: {alone:?}; with an extra varying computation: {with_extra:?}"
    );
}

#[test]
fn products_of_one_value_are_one_power() {
    let lights = Lights::default();
    // Straddling 0, where a product of unrelated factors loses the most.
    let r = Region {
        u: [0.3, 0.36],
        v: [0.85, 0.95],
    };
    let (by_products, c) = measure(|| affine(&PowersByProducts, r, &lights));
    let (by_pow, p) = measure(|| affine(&PowersByPow, r, &lights));
    let (distinct, d) = measure(|| affine(&CubeByDistinctProducts, r, &lights));
    // One nonlinear op per power: the cube and the square, as `pow` gives them.
    assert_eq!(c.affine_nonlinear, p.affine_nonlinear, "{c:?} vs {p:?}");
    assert_eq!(d.affine_nonlinear, c.affine_nonlinear + 1, "{d:?} vs {c:?}");
    let (wc, wp, wd) = (
        widths(&by_products.ci),
        widths(&by_pow.ci),
        widths(&distinct.ci),
    );
    // The same approximation: `powi` on the range types is `powf`.
    assert_eq!(wc, wp);
    assert!(wc[0] < wd[0] && wc[1] < wd[1], "{wc:?} vs {wd:?}");
    // And sound: dense points of the region lie inside, on every carrier.
    check_enclosures(&PowersByProducts, 23, 40, 200, 0.2);
}

#[test]
fn the_sphere_makes_its_tangents_only_where_read() {
    use shaders_stdlib::{Affine, GlobalSet, Sphere, Surface};
    let sphere = Sphere::default();
    let (u, v) = (Affine::from_range(0.3, 0.31), Affine::from_range(0.6, 0.61));
    let normal_only = GlobalSet::N.union(GlobalSet::P);
    let with_tangents = normal_only.union(GlobalSet::DPDU).union(GlobalSet::DPDV);
    let (lean, lean_ops) = measure(|| sphere.globals(&u, &v, 0.01, 0.01, normal_only));
    let (full, full_ops) = measure(|| sphere.globals(&u, &v, 0.01, 0.01, with_tangents));
    // Two products (sin phi sin theta, sin phi cos theta) and five scalings fewer.
    assert!(
        lean_ops.affine_ops + 7 <= full_ops.affine_ops,
        "{lean_ops:?} vs {full_ops:?}"
    );
    // The normal is the same either way, and the tangents are there where read:
    // dPdv = PI (-sin phi sin theta, cos phi, -sin phi cos theta).
    assert_eq!(lean.n.x.bounds(), full.n.x.bounds());
    assert_eq!(lean.n.z.bounds(), full.n.z.bounds());
    let (th, ph) = (
        2.0 * std::f64::consts::PI * (0.305 - 0.5),
        std::f64::consts::PI * (0.605 - 0.5),
    );
    let want = [
        -std::f64::consts::PI * ph.sin() * th.sin(),
        std::f64::consts::PI * ph.cos(),
        -std::f64::consts::PI * ph.sin() * th.cos(),
    ];
    let got = [&full.dpdv.x, &full.dpdv.y, &full.dpdv.z];
    for (g, w) in got.iter().zip(want) {
        assert!(g.bounds().contains(w), "{:?} misses {w}", g.bounds());
    }
}

#[test]
fn a_highlight_facing_away_from_every_light_costs_no_power() {
    use shaders_stdlib::{specular, Affine, Scalar, Vec3};
    let lights = Lights::default(); // the distant light comes from (-1, 1, 1)
    let p = Vec3::new(
        Affine::from_range(0.0, 0.01),
        Affine::cst(0.0),
        Affine::cst(0.0),
    );
    // Around (-0.59, 0.57, 0.57) (towards the light) and its opposite.
    let around = |c: f64| Affine::from_range(c - 0.01, c + 0.01);
    let n = |k: f64| Vec3::new(around(-0.59 * k), around(0.57 * k), around(0.57 * k));
    let view = Vec3::new(Affine::cst(0.0), Affine::cst(0.0), Affine::cst(1.0));
    let (lit, lit_ops) = measure(|| specular(&lights, &p, &n(1.0), &view, 0.1));
    let (dark, dark_ops) = measure(|| specular(&lights, &p, &n(-1.0), &view, 0.1));
    // Facing the light: a lobe; facing away: exactly 0, without the lobe's work.
    assert!(lit.r.bounds().hi() > 0.1, "{:?}", lit.r.bounds());
    assert_eq!((dark.r.bounds().lo(), dark.r.bounds().hi()), (0.0, 0.0));
    assert!(
        dark_ops.affine_nonlinear < lit_ops.affine_nonlinear,
        "{dark_ops:?} vs {lit_ops:?}"
    );
    // Points take the same branch.
    let pn = |k: f32| Vec3::new(-0.59 * k, 0.57 * k, 0.57 * k);
    let pp = Vec3::new(0.0f32, 0.0, 0.0);
    let pv = Vec3::new(0.0f32, 0.0, 1.0);
    assert_eq!(specular(&lights, &pp, &pn(-1.0), &pv, 0.1).r, 0.0);
    assert!(specular(&lights, &pp, &pn(1.0), &pv, 0.1).r > 0.1);
}
