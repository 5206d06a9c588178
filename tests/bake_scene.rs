//! The scene and its surfaces: points inside region bounds, needs-only globals,
//! the sphere's geometry.

use affine_shaders::prelude::*;
use affine_shaders::scene::Region;
use affine_shaders::surface::SceneSurface;

shader! {
    /// A screen-like lattice with illumination (the figure 2 structure).
    pub surface lattice(Ka: f32 = 0.2, Kd: f32 = 0.7, Ks: f32 = 0.4, roughness: f32 = 0.1,
                        density: f32 = 0.25, frequency: f32 = 8.0) {
        let Nf = faceforward(normalize(N), I);
        let V = -normalize(I);
        if modulo(s * frequency, 1.0) < density || modulo(t * frequency, 1.0) < density {
            Oi = Os;
        } else {
            Oi = color(0.0, 0.0, 0.0);
        }
        Ci = Oi * (Cs * (Ka * ambient() + Kd * diffuse(Nf)) + Ks * specular(Nf, V, roughness));
    }
}

shader! {
    /// Reads only the texture coordinates.
    pub surface st_only() { Ci = color(s, t, s * t); }
}

fn f64_point<Sh: Shader>(scene: &Scene, sh: &Sh, s: f64, t: f64, d: f32) -> [f64; 3] {
    let r = affine_shaders::shade(sh, &scene.surface, s, t, d, d, &scene.lights);
    [r.ci.r, r.ci.g, r.ci.b]
}

fn check_region<S: Region>(scene: &Scene, s: [f32; 2], t: [f32; 2]) {
    let sh = Lattice::default();
    let r: Shaded<S> = scene.shade_region(&sh, s, t);
    let b = r.ci.bounds();
    let d = s[1] - s[0];
    for k in 0..=8 {
        for l in 0..=8 {
            let u = s[0] as f64 + (s[1] - s[0]) as f64 * k as f64 / 8.0;
            let v = t[0] as f64 + (t[1] - t[0]) as f64 * l as f64 / 8.0;
            let x = f64_point(scene, &sh, u, v, d);
            for c in 0..3 {
                let tol = 1e-9 * (1.0 + x[c].abs());
                assert!(
                    x[c] >= b[c].lo() - tol && x[c] <= b[c].hi() + tol,
                    "channel {c} at ({u}, {v}): {} outside {:?}",
                    x[c],
                    b[c]
                );
            }
        }
    }
}

#[test]
fn region_bounds_hold_the_points_inside() {
    let scene = Scene::default();
    for (s0, t0) in [
        (0.1f32, 0.2f32),
        (0.5, 0.5),
        (0.74, 0.9),
        (0.02, 0.48),
        (0.97, 0.01),
    ] {
        let s = [s0, s0 + 0.02];
        let t = [t0, t0 + 0.02];
        check_region::<Interval>(&scene, s, t);
        check_region::<Affine>(&scene, s, t);
    }
}

#[test]
fn a_point_is_a_degenerate_region() {
    let scene = Scene::default();
    let sh = Lattice::default();
    let p = scene.shade_point(&sh, 0.3, 0.6);
    let a: Shaded<Affine> = scene.shade_region(&sh, [0.3, 0.3], [0.6, 0.6]);
    for (x, b) in [p.ci.r, p.ci.g, p.ci.b].into_iter().zip(a.ci.bounds()) {
        assert!((x as f64 - b.mid()).abs() < 1e-5, "{x} vs {b:?}");
    }
}

#[test]
fn the_plane_works_too() {
    let scene = Scene {
        surface: SceneSurface::Plane(Plane::default()),
        ..Scene::default()
    };
    check_region::<Affine>(&scene, [0.3, 0.32], [0.3, 0.32]);
    let r: Shaded<Affine> = scene.shade_region(&StOnly, [0.25, 0.5], [0.5, 0.75]);
    assert_eq!((r.ci.r.bounds().lo(), r.ci.r.bounds().hi()), (0.25, 0.5));
}

#[test]
fn the_sphere_computes_only_what_is_needed() {
    let sphere = Sphere::default();
    let u = Affine::from_range(0.4, 0.5);
    let v = Affine::from_range(0.5, 0.6);
    let g = sphere.globals(&u, &v, 0.1, 0.1, GlobalSet::S.union(GlobalSet::T));
    assert!(
        g.p.x.bounds().width() == 0.0 && g.p.x.bounds().lo() == 0.0,
        "P untouched"
    );
    assert_eq!(g.s.bounds(), u.bounds());
    let (u, v) = (Affine::from_range(0.4, 0.41), Affine::from_range(0.5, 0.51));
    let g = sphere.globals(&u, &v, 0.01, 0.01, GlobalSet::P);
    let len = g.p.length().bounds();
    assert!(len.contains(1.0) && len.width() < 0.02, "{len:?}");
}

#[test]
fn sphere_geometry_is_consistent() {
    let sphere = Sphere::default();
    let all = GlobalSet::ALL
        .iter()
        .fold(GlobalSet::EMPTY, |a, (g, _)| a.union(*g));
    for (u, v) in [(0.1, 0.2), (0.5, 0.5), (0.8, 0.7), (0.33, 0.95)] {
        let g = sphere.globals(&u, &v, 0.01, 0.01, all);
        let p = [g.p.x, g.p.y, g.p.z];
        assert!((p.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
        // N = P outward, and parallel to dPdu x dPdv.
        let c = g.dpdu.cross(&g.dpdv);
        assert!(c.dot(&g.n) > 0.0);
        // dPdu, dPdv against central differences.
        let h = 1e-6;
        let pu = sphere.globals(&(u + h), &v, 0.01, 0.01, all).p;
        let pv = sphere.globals(&u, &(v + h), 0.01, 0.01, all).p;
        let du = (pu - g.p).div_f32(h as f32);
        let dv = (pv - g.p).div_f32(h as f32);
        for (a, b) in [
            (du.x, g.dpdu.x),
            (du.y, g.dpdu.y),
            (du.z, g.dpdu.z),
            (dv.x, g.dpdv.x),
            (dv.y, g.dpdv.y),
            (dv.z, g.dpdv.z),
        ] {
            assert!((a - b).abs() < 1e-4, "{a} vs {b}");
        }
        // (u, v) back from P.
        let (uu, vv) = sphere.uv_of(p);
        // The angles use f32 constants (2 PI, PI), so the round trip is f32-accurate.
        assert!((uu - u).abs() < 1e-6 && (vv - v).abs() < 1e-6, "{uu} {vv}");
    }
    // u = 1/2 faces the eye.
    let g = sphere.globals(&0.5f64, &0.5f64, 0.01, 0.01, all);
    assert!(g.p.z > 0.99);
}

#[test]
fn rotated_derivative_copies_hold_the_shifted_points() {
    use affine_shaders::Deriv;
    let sphere = Sphere::default();
    let all = GlobalSet::ALL
        .iter()
        .fold(GlobalSet::EMPTY, |a, (g, _)| a.union(*g));
    let (du, dv) = (1.0f32 / 64.0, 1.0f32 / 64.0);
    let rot_of = |x: f64| {
        [
            Affine::from_range(x.cos() - 1e-15, x.cos() + 1e-15),
            Affine::from_range(x.sin() - 1e-15, x.sin() + 1e-15),
        ]
    };
    let rot = [
        rot_of(du as f64 * (2.0 * std::f32::consts::PI) as f64),
        rot_of(dv as f64 * std::f32::consts::PI as f64),
    ];
    let needs = affine_shaders::Needs {
        read: all,
        deriv: all,
        kind: affine_shaders::shaders_stdlib::DerivKind::Deriv,
        spaces: false,
    };
    for (u0, v0) in [(0.1, 0.2), (0.5, 0.5), (0.9, 0.97)] {
        let u = Affine::from_range(u0, u0 + 1.0 / 64.0);
        let v = Affine::from_range(v0, v0 + 1.0 / 64.0);
        let (plain, d) = sphere.with_derivs(&u, &v, du, dv, needs, &rot);
        let corners = |x: &Deriv<Affine>| [x.f.bounds(), x.fu.bounds(), x.fv.bounds()];
        for k in 0..=4 {
            for l in 0..=4 {
                let uu = u0 + k as f64 / 256.0;
                let vv = v0 + l as f64 / 256.0;
                let at = |a: f64, b: f64| sphere.globals(&a, &b, du, dv, all);
                let pts = [at(uu, vv), at(uu + du as f64, vv), at(uu, vv + dv as f64)];
                let comps = |g: &affine_shaders::Globals<f64>| {
                    [
                        g.p.x, g.p.y, g.p.z, g.dpdu.x, g.dpdu.z, g.dpdv.x, g.dpdv.y, g.dpdv.z,
                    ]
                };
                let enc = [
                    &d.p.x, &d.p.y, &d.p.z, &d.dpdu.x, &d.dpdu.z, &d.dpdv.x, &d.dpdv.y, &d.dpdv.z,
                ];
                for (c, e) in enc.iter().enumerate() {
                    for (corner, (b, g)) in corners(e).iter().zip(&pts).enumerate() {
                        let x = comps(g)[c];
                        assert!(
                            x >= b.lo() - 1e-9 && x <= b.hi() + 1e-9,
                            "component {c} corner {corner}: {x} outside {b:?}"
                        );
                    }
                }
                assert!(
                    plain.p.x.bounds().contains(pts[0].p.x)
                        || (plain.p.x.bounds().lo() - pts[0].p.x).abs() < 1e-9
                );
            }
        }
        // The shifted corner shares the point's symbols: P(u + du) - P(u) is tight.
        let diff = (d.p.x.fu.clone() - d.p.x.f.clone()).bounds().width();
        let naive = d.p.x.fu.bounds().width() + d.p.x.f.bounds().width();
        assert!(diff < 0.5 * naive, "{diff} vs {naive}");
    }
}
