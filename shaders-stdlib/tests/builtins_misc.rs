//! `filterstep`, `transform`/`vtransform`/`ntransform`, `fresnel`, `radians`,
//! `degrees`, `xcomp`/`ycomp`/`zcomp` and the noise built-ins: containment on
//! intervals and affine forms against dense f64 sampling, point semantics, and
//! the shader-language names end to end through `shader!`.

mod common;

use common::*;
use shaders_stdlib::builtins::filterstep::{filterstep, filterwidth, MIN_FILTER_WIDTH};
use shaders_stdlib::builtins::geometric::{degrees, fresnel, radians, xcomp, ycomp, zcomp};
use shaders_stdlib::noise::Noise;
use shaders_stdlib::{
    shade, shader, Affine, Deriv, Interval, Lights, Plane, Scalar, Shader, Space, Spaces, Vec3,
    Xform,
};

fn inside(iv: Interval, x: f64) -> bool {
    let tol = 1e-9 * (1.0 + x.abs());
    iv.lo() - tol <= x && x <= iv.hi() + tol
}

#[test]
fn filterstep_is_a_ramp_of_the_footprint_and_sound_on_ranges() {
    // Points: the ramp's ends and middle.
    let x = |f: f64, fu: f64, fv: f64| Deriv::new(f, fu, fv);
    let (du, dv) = (0.01f64, 0.01f64);
    assert_eq!(filterstep(&0.5, &x(0.3, 0.31, 0.3), &du, &dv), 0.0);
    assert_eq!(filterstep(&0.5, &x(0.7, 0.71, 0.7), &du, &dv), 1.0);
    assert!((filterstep(&0.5, &x(0.5, 0.6, 0.5), &du, &dv) - 0.5).abs() < 1e-12);
    // A constant x gives the sharp step (width floored).
    assert_eq!(
        filterwidth(&x(0.5, 0.5, 0.5), &du, &dv),
        MIN_FILTER_WIDTH as f64
    );
    assert_eq!(
        filterstep(&0.5, &x(0.500001, 0.500001, 0.500001), &du, &dv),
        1.0
    );
    // Ranges: x = a u + b v over boxes, as Deriv carriers over intervals and affine forms.
    let mut rng = XorShift64Star::new(5);
    for _ in 0..300 {
        let (a, b) = (rng.range(-3.0, 3.0), rng.range(-3.0, 3.0));
        let (u0, v0) = (rng.range(0.0, 1.0), rng.range(0.0, 1.0));
        let w = 10f64.powf(rng.range(-4.0, -0.7));
        let edge = rng.range(-2.0, 2.0);
        let f = |u: f64, v: f64| a * u * u + b * v;
        let carrier_f64 = |u: f64, v: f64| Deriv::new(f(u, v), f(u + du, v), f(u, v + dv));
        let ui = Interval::new(u0, u0 + w);
        let vi = Interval::new(v0, v0 + w);
        let fi = |u: Interval, v: Interval| u.sqr().mul_f32(a as f32) + v.mul_f32(b as f32);
        let ci = Deriv::new(
            fi(ui, vi),
            fi(ui.add_f32(du as f32), vi),
            fi(ui, vi.add_f32(dv as f32)),
        );
        let ua = Affine::from_range(u0, u0 + w);
        let va = Affine::from_range(v0, v0 + w);
        let fa = |u: &Affine, v: &Affine| u.sqr().mul_f32(a as f32) + v.mul_f32(b as f32);
        let ca = Deriv::new(
            fa(&ua, &va),
            fa(&ua.add_f32(du as f32), &va),
            fa(&ua, &va.add_f32(dv as f32)),
        );
        let (dui, dvi) = (Interval::cst(du as f32), Interval::cst(dv as f32));
        let ri = filterstep(&Interval::cst(edge as f32), &ci, &dui, &dvi);
        let ra = filterstep(
            &Affine::cst(edge as f32),
            &ca,
            &Affine::cst(du as f32),
            &Affine::cst(dv as f32),
        )
        .bounds();
        for _ in 0..30 {
            let (u, v) = (rng.range(u0, u0 + w), rng.range(v0, v0 + w));
            let a32 = (a as f32) as f64;
            let b32 = (b as f32) as f64;
            let g = |u: f64, v: f64| a32 * u * u + b32 * v;
            let _ = carrier_f64;
            let cp = Deriv::new(
                g(u, v),
                g(u + (du as f32) as f64, v),
                g(u, v + (dv as f32) as f64),
            );
            let p = filterstep(
                &((edge as f32) as f64),
                &cp,
                &((du as f32) as f64),
                &((dv as f32) as f64),
            );
            assert!(inside(ri, p), "interval {ri:?} misses {p}");
            assert!(inside(ra, p), "affine {ra:?} misses {p}");
        }
    }
}

#[test]
fn transforms_are_exact_linear_maps_and_identity_where_spaces_coincide() {
    let mut m = Xform::IDENTITY;
    m.m = [
        [0.5, -1.0, 0.25, 2.0],
        [1.0, 2.0, 0.0, -1.0],
        [0.0, 0.125, 3.0, 0.5],
    ];
    let sp = Spaces::IDENTITY.with(Space::ShaderSpace, m).look_at(
        [0.0, 1.0, 4.0],
        [0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
    );
    // Identity spaces: the very same value back.
    let pa = Vec3::new(
        Affine::from_range(0.1, 0.2),
        Affine::from_range(0.3, 0.4),
        Affine::cst(0.0),
    );
    for s in [Space::Current, Space::World, Space::Object] {
        let q = sp.transform(s, &pa);
        assert_eq!(q.x.bounds(), pa.x.bounds());
        assert_eq!(q.x.len(), pa.x.len());
    }
    let mut rng = XorShift64Star::new(9);
    for _ in 0..200 {
        let lo = [
            rng.range(-2.0, 2.0),
            rng.range(-2.0, 2.0),
            rng.range(-2.0, 2.0),
        ];
        let w = 10f64.powf(rng.range(-4.0, 0.0));
        let pi = Vec3::new(
            Interval::new(lo[0], lo[0] + w),
            Interval::new(lo[1], lo[1] + w),
            Interval::new(lo[2], lo[2] + w),
        );
        let pa = Vec3::new(
            Affine::from_range(lo[0], lo[0] + w),
            Affine::from_range(lo[1], lo[1] + w),
            Affine::from_range(lo[2], lo[2] + w),
        );
        type F = fn(&Spaces, &Vec3<f64>) -> Vec3<f64>;
        let cases: [(F, Vec3<Interval>, Vec3<Affine>); 5] = [
            (
                |s, p| s.transform(Space::ShaderSpace, p),
                sp.transform(Space::ShaderSpace, &pi),
                sp.transform(Space::ShaderSpace, &pa),
            ),
            (
                |s, p| s.transform(Space::Camera, p),
                sp.transform(Space::Camera, &pi),
                sp.transform(Space::Camera, &pa),
            ),
            (
                |s, p| s.transform2(Space::ShaderSpace, Space::Camera, p),
                sp.transform2(Space::ShaderSpace, Space::Camera, &pi),
                sp.transform2(Space::ShaderSpace, Space::Camera, &pa),
            ),
            (
                |s, p| s.vtransform(Space::ShaderSpace, p),
                sp.vtransform(Space::ShaderSpace, &pi),
                sp.vtransform(Space::ShaderSpace, &pa),
            ),
            (
                |s, p| s.ntransform(Space::ShaderSpace, p),
                sp.ntransform(Space::ShaderSpace, &pi),
                sp.ntransform(Space::ShaderSpace, &pa),
            ),
        ];
        for (f, ri, ra) in cases {
            let (bi, ba) = (ri.bounds(), ra.bounds());
            // Affine keeps the input symbols: never wider than the interval result.
            for c in 0..3 {
                assert!(ba[c].width() <= bi[c].width() * (1.0 + 1e-9) + 1e-15);
            }
            for _ in 0..20 {
                let p = Vec3::new(
                    rng.range(lo[0], lo[0] + w),
                    rng.range(lo[1], lo[1] + w),
                    rng.range(lo[2], lo[2] + w),
                );
                let q = f(&sp, &p);
                for (c, qc) in [q.x, q.y, q.z].into_iter().enumerate() {
                    assert!(
                        inside(bi[c], qc) && inside(ba[c], qc),
                        "{qc} outside {:?} / {:?}",
                        bi[c],
                        ba[c]
                    );
                }
            }
        }
    }
    // Round trip through camera space.
    let p = Vec3::new(0.3f64, -0.7, 1.1);
    let back = sp.transform2(
        Space::Camera,
        Space::World,
        &sp.transform(Space::Camera, &p),
    );
    assert!(
        (back.x - p.x).abs() < 1e-5 && (back.y - p.y).abs() < 1e-5 && (back.z - p.z).abs() < 1e-5
    );
}

#[test]
fn fresnel_matches_the_normal_incidence_value_and_is_sound() {
    // Normal incidence: ((n - 1)/(n + 1))^2 with n = 1/eta.
    let (i, n) = (Vec3::new(0.0f64, 0.0, -1.0), Vec3::new(0.0f64, 0.0, 1.0));
    let kr = fresnel(&i, &n, &(1.0 / 1.5));
    assert!((kr - 0.04).abs() < 1e-12, "{kr}");
    // Total internal reflection: Kr = 1.
    let ig = Vec3::new(0.9f64, 0.0, -0.1);
    assert!((fresnel(&ig, &n, &1.5) - 1.0).abs() < 1e-12);
    let mut rng = XorShift64Star::new(21);
    for _ in 0..300 {
        let c = [
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, -0.1),
        ];
        let w = 10f64.powf(rng.range(-4.0, -1.0));
        let eta = rng.range(0.5, 1.6);
        let iv = |k: usize| Interval::new(c[k], c[k] + w);
        let af = |k: usize| Affine::from_range(c[k], c[k] + w);
        let ri = fresnel(
            &Vec3::new(iv(0), iv(1), iv(2)),
            &Vec3::cst(0.0, 0.0, 1.0),
            &Interval::point(eta),
        );
        let ra = fresnel(
            &Vec3::new(af(0), af(1), af(2)),
            &Vec3::cst(0.0, 0.0, 1.0),
            &Affine::constant(eta),
        )
        .bounds();
        for _ in 0..20 {
            let p = Vec3::new(
                rng.range(c[0], c[0] + w),
                rng.range(c[1], c[1] + w),
                rng.range(c[2], c[2] + w),
            );
            let k = fresnel(&p, &n, &eta);
            assert!((0.0..=1.0).contains(&k));
            assert!(
                inside(ri, k) && inside(ra, k),
                "{k} outside {ri:?} / {ra:?}"
            );
        }
    }
}

#[test]
fn conversions_and_components() {
    assert!((radians(&180.0f64) - std::f64::consts::PI).abs() < 1e-6);
    assert!((degrees(&std::f64::consts::FRAC_PI_2) - 90.0).abs() < 1e-4);
    // The factor is the f32 constant pi/180 on every type, so ranges enclose the f64 points.
    let d = radians(&Interval::new(10.0, 20.0));
    assert!(d.contains(radians(&10.0f64)) && d.contains(radians(&20.0f64)));
    assert!((radians(&10.0f64) - 10f64.to_radians()).abs() < 1e-7);
    let p = Vec3::new(1.0f32, 2.0, 3.0);
    assert_eq!((xcomp(&p), ycomp(&p), zcomp(&p)), (1.0, 2.0, 3.0));
}

shader! {
    /// Every new built-in name in one body (not a classic shader: a test of the language).
    pub surface kitchen_sink(freq: f32 = 3.0) {
        let Q = transform("shader", P) * freq;
        let R = transform("shader", "camera", P);
        let Vv = vtransform("object", dPdu);
        let Nn = ntransform("world", "object", N);
        let a = noise(s * 4.0) + noise(s * 4.0, t * 4.0) + noise(Q) + noise(Q, t);
        let b = snoise(Q) + snoise(s * 4.0) + cellnoise(Q) + cellnoise(s * 4.0, t);
        let pn = pnoise(s * 8.0, 4.0) + pnoise(Q, point(2.0, 2.0, 2.0))
            + pnoise(s * 8.0, t * 8.0, 4.0, 4.0) + pnoise(Q, t, point(3.0, 3.0, 3.0), 2.0);
        let v = vnoise(Q) + vnoise(s * 3.0) + vnoise(Q, t);
        let c = cnoise(Q);
        let tb = turbulence(Q, 4) + fbm(Q, 3) + turbulence(Q);
        let f = filterstep(0.5, modulo(s * freq, 1.0));
        let sp = spline("bspline", t, 0.0, 1.0, 0.5, 0.0, 1.0) + spline("linear", s, 0.0, 1.0, 0.5, 0.0)
            + spline("bezier", s, 0.0, 1.0, 0.5, 0.0, 0.2, 0.9, 1.0)
            + spline("hermite", t, 0.0, 1.0, 0.5, -1.0) + spline(s, 1.0, 2.0, 0.0, 1.0);
        let fr = fresnel(I, N, 0.7);
        let comps = xcomp(R) + ycomp(Vv) + zcomp(Nn) + radians(degrees(s));
        Ci = color(a + b + pn + xcomp(v) + f, tb + sp + fr, comps) + c * 0.1;
        Oi = color(f, spline(s, color(0.0, 0.0, 0.0), color(1.0, 0.0, 1.0), color(0.0, 1.0, 0.0), color(1.0, 1.0, 1.0)).g, 1.0);
    }
}

#[test]
fn the_new_names_compile_and_are_sound_over_regions() {
    let (wi, wa) = check_enclosures(&KitchenSink::default(), 41, 120, 24, 0.2);
    assert!(wi.is_finite() && wa.is_finite());
    assert!(KitchenSink::NEEDS.deriv.names().contains(&"s"));
}

#[test]
fn noise_names_lower_to_the_noise_module() {
    shader! {
        /// noise(P) as Ci, vnoise(P) as Oi.
        pub surface nz() {
            Ci = color(noise(P), snoise(P), cellnoise(P));
            Oi = color(xcomp(vnoise(P)), ycomp(vnoise(P)), zcomp(vnoise(P)));
        }
    }
    let lights = Lights::default();
    let mut rng = XorShift64Star::new(77);
    for _ in 0..200 {
        let (u, v) = (rng.next_f64() as f32, rng.next_f64() as f32);
        let got = shade(&Nz, &Plane::default(), u, v, DU, DV, &lights);
        let p = Vec3::new(u, v, 0.0);
        assert_eq!(got.ci.r, f32::noise3(&p));
        assert_eq!(got.ci.g, f32::snoise3(&p));
        assert_eq!(got.ci.b, f32::cellnoise3(&p));
        let vn = f32::vnoise3(&p);
        assert_eq!((got.oi.r, got.oi.g, got.oi.b), (vn.x, vn.y, vn.z));
    }
}

#[test]
fn grad_carriers_noise_gradient_is_exact_to_first_order_and_unknown_beyond() {
    use shaders_stdlib::noise::{Lattice, NoiseGradient};
    use shaders_stdlib::{Grad, Real};
    // p(u, v) = (u, 2v, u + v) at (0.3, 0.2).
    let (u, v) = (0.3f64, 0.2f64);
    let p = [
        Grad::new(u, 1.0, 0.0),
        Grad::new(2.0 * v, 0.0, 2.0),
        Grad::new(u + v, 1.0, 1.0),
    ];
    let (val, g) = <Grad<f64> as NoiseGradient>::snoise_grad_on(&p, &Lattice::PLAIN);
    let (want, wg) = f64::snoise_grad_on(&[u, 2.0 * v, u + v], &Lattice::PLAIN);
    assert_eq!(val.f, want);
    assert!((val.du - (wg[0] + wg[2])).abs() < 1e-12);
    assert!((val.dv - (2.0 * wg[1] + wg[2])).abs() < 1e-12);
    for k in 0..3 {
        assert_eq!(g[k].f, wg[k]);
        assert!(
            g[k].du.is_nan() && g[k].dv.is_nan(),
            "second derivatives are not carried"
        );
    }
    // Finite differences agree with the chain rule.
    let h = 1e-6;
    let n = |u: f64, v: f64| f64::snoise3(&Vec3::new(u, 2.0 * v, u + v));
    assert!(((n(u + h, v) - n(u - h, v)) / (2.0 * h) - val.du).abs() < 1e-5);
    // On ranges the uncarried parts are entire, never a finite guess.
    assert!(Interval::unknown().width().is_infinite());
    assert!(<Affine as Real>::unknown().bounds().width().is_infinite());
}
