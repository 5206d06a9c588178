//! The registry lists every classic shader; `find` works; each shader gives finite
//! colours on points, and the figure shaders follow their algorithms (docs/LANGUAGE.md,
//! *The classic shaders*; wood and blue marble transcribed in plain Rust over the noise
//! module).

use shaders_stdlib::noise::Noise;
use shaders_stdlib::shaders::bluemarble::Bluemarble;
use shaders_stdlib::shaders::wood::Wood;
use shaders_stdlib::shaders::{find, registry};
use shaders_stdlib::{
    ambient, diffuse, loop_cap_hits, shade, shade_input, specular, Color, Interval, Lights, Plane,
    Scalar, Vec3,
};

#[test]
fn registry_lists_every_shader_once_by_name() {
    let names: Vec<&str> = registry().iter().map(|e| e.name).collect();
    for want in [
        "screen",
        "wood",
        "bluemarble",
        "bump",
        "eroded",
        "matte",
        "metal",
        "plastic",
        "checker",
        "brick",
        "granite",
        "stripes",
    ] {
        assert_eq!(names.iter().filter(|n| **n == want).count(), 1, "{want}");
    }
    for e in registry() {
        let sh = (e.make)();
        assert_eq!(sh.name(), e.name);
        assert!(!e.summary.is_empty());
        assert_eq!(find(e.name).map(|f| f.name), Some(e.name));
    }
    let fig = |n: &str| find(n).and_then(|e| e.figure);
    assert_eq!(
        [
            fig("screen"),
            fig("wood"),
            fig("bluemarble"),
            fig("bump"),
            fig("eroded"),
            fig("matte")
        ],
        [Some(2), Some(3), Some(4), Some(6), Some(7), None]
    );
    assert!(find("nonesuch").is_none());
}

#[test]
fn every_shader_gives_finite_colours_and_patterns_vary() {
    let lights = Lights::default();
    let plane = Plane::default();
    for e in registry() {
        let sh = (e.make)();
        let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
        for i in 0..32 {
            for j in 0..32 {
                let (u, v) = ((i as f32 + 0.5) / 32.0, (j as f32 + 0.5) / 32.0);
                let r = sh.shade_f32(&shade_input(
                    sh.needs(),
                    &plane,
                    u,
                    v,
                    1.0 / 512.0,
                    1.0 / 512.0,
                    &lights,
                ));
                for x in [r.ci.r, r.ci.g, r.ci.b, r.oi.r, r.oi.g, r.oi.b] {
                    assert!(
                        x.is_finite() && (-1e-6..=4.0).contains(&x),
                        "{} at ({u}, {v}): {x}",
                        e.name
                    );
                }
                lo = lo.min(r.ci.r + r.ci.g + r.ci.b);
                hi = hi.max(r.ci.r + r.ci.g + r.ci.b);
            }
        }
        // On the plane the diffuse term is constant, so matte is the one uniform image.
        if e.name != "matte" {
            assert!(hi - lo > 1e-3, "{}: Ci constant ({lo}..{hi})", e.name);
        }
    }
}

/// RISpec Catmull-Rom, written out.
fn catmull_rom(x: f32, k: &[f32]) -> f32 {
    let nseg = k.len() - 3;
    let u = x.clamp(0.0, 1.0) * nseg as f32;
    let i = (u.floor() as usize).min(nseg - 1);
    let t = u - i as f32;
    let p = &k[i..i + 4];
    0.5 * (2.0 * p[1]
        + (-p[0] + p[2]) * t
        + (2.0 * p[0] - 5.0 * p[1] + 4.0 * p[2] - p[3]) * t * t
        + (-p[0] + 3.0 * p[1] - 3.0 * p[2] + p[3]) * t * t * t)
}

const KNOTS: [[f32; 3]; 13] = [
    [0.25, 0.25, 0.35],
    [0.25, 0.25, 0.35],
    [0.20, 0.20, 0.30],
    [0.20, 0.20, 0.30],
    [0.20, 0.20, 0.30],
    [0.25, 0.25, 0.35],
    [0.25, 0.25, 0.35],
    [0.15, 0.15, 0.26],
    [0.15, 0.15, 0.26],
    [0.10, 0.10, 0.20],
    [0.10, 0.10, 0.20],
    [0.25, 0.25, 0.35],
    [0.10, 0.10, 0.20],
];

#[test]
fn bluemarble_matches_its_transcription() {
    let (lights, plane, sh) = (Lights::default(), Plane::default(), Bluemarble::default());
    let du = 1.0f32 / 512.0;
    let before = loop_cap_hits();
    let mut csps = Vec::new();
    for i in 0..30 {
        for j in 0..30 {
            let (s, t) = ((i as f32 + 0.3) / 30.0, (j as f32 + 0.6) / 30.0);
            let got = shade(&sh, &plane, s, t, du, du, &lights);
            // The algorithm: PP = P * txtscale (shader space = world here); the plane's
            // area(P) is |dPdu x dPdv| = 1, so pixelsize = sqrt(du dv).
            let pp = Vec3::new(s, t, 0.0).mul_f32(sh.txtscale);
            let pixelsize = (1.0 * du * du).sqrt().max(sh.minpixel);
            let twice = 2.0 * pixelsize;
            let (mut turb, mut scale) = (0.0f32, 1.0f32);
            while scale > twice {
                turb += scale * f32::noise3(&pp.div_f32(scale));
                scale /= 2.0;
            }
            if scale > pixelsize {
                let weight = (scale / pixelsize - 1.0).clamp(0.0, 1.0);
                turb += weight * scale * f32::noise3(&pp.div_f32(scale));
            }
            let csp = (4.0 * turb - 3.0).clamp(0.0, 1.0);
            csps.push(csp);
            let g = shade_input(Default::default(), &plane, s, t, du, du, &lights).globals;
            let p = Vec3::new(s, t, 0.0);
            let i_ = p - Vec3::cst(plane.eye[0], plane.eye[1], plane.eye[2]);
            let nf = g.n.normalize().faceforward_with(&i_, &g.n);
            let v = -i_.normalize();
            let amb = ambient::<f32>(&lights).r;
            let dif = diffuse::<f32>(&lights, &p, &nf).r;
            let spec = specular::<f32>(&lights, &p, &nf, &v, sh.roughness).r;
            for c in 0..3 {
                let k: Vec<f32> = KNOTS.iter().map(|k| k[c]).collect();
                let want = catmull_rom(csp, &k) * (sh.Ka * amb + sh.Kd * dif) + sh.Ks * spec;
                let got_c = [got.ci.r, got.ci.g, got.ci.b][c];
                assert!(
                    (got_c - want).abs() < 1e-4,
                    "bluemarble at ({s}, {t}) ch {c}: {got_c} vs {want}"
                );
            }
        }
    }
    assert!(csps.iter().any(|&c| c > 0.0) && csps.iter().any(|&c| c < 1.0));
    assert_eq!(
        loop_cap_hits(),
        before,
        "the footprint loop hit the cap on points"
    );
}

#[test]
fn bluemarble_loop_ends_where_the_footprint_vanishes() {
    // A surface whose area is 0 everywhere (all of it one point): the footprint
    // floor ends the loop on points and on ranges.
    struct Dot;
    impl shaders_stdlib::Surface for Dot {
        fn globals<T: shaders_stdlib::Real>(
            &self,
            u: &T,
            v: &T,
            du: f32,
            dv: f32,
            needs: shaders_stdlib::GlobalSet,
        ) -> shaders_stdlib::Globals<T> {
            let mut g = Plane::default().globals(u, v, du, dv, needs);
            g.p = Vec3::cst(0.3, 0.4, 0.0);
            g
        }
    }
    let (lights, sh) = (Lights::default(), Bluemarble::default());
    let before = loop_cap_hits();
    let p = shade(&sh, &Dot, 0.5f32, 0.5f32, 1.0 / 512.0, 1.0 / 512.0, &lights);
    assert!(p.ci.r.is_finite());
    let r = shade(
        &sh,
        &Dot,
        Interval::new(0.3, 0.4),
        Interval::new(0.6, 0.7),
        1.0 / 512.0,
        1.0 / 512.0,
        &lights,
    );
    assert!(r.ci.r.width().is_finite());
    assert_eq!(loop_cap_hits(), before);
}

#[test]
fn bluemarble_loop_ends_on_ranges_too() {
    let (lights, plane, sh) = (Lights::default(), Plane::default(), Bluemarble::default());
    let before = loop_cap_hits();
    let r = shade(
        &sh,
        &plane,
        Interval::new(0.3, 0.302),
        Interval::new(0.6, 0.602),
        1.0 / 512.0,
        1.0 / 512.0,
        &lights,
    );
    assert!(r.ci.r.width() < 1.0, "{:?}", r.ci.r);
    assert_eq!(loop_cap_hits(), before);
}

#[test]
fn wood_matches_its_transcription() {
    let (lights, plane, sh) = (Lights::default(), Plane::default(), Wood::default());
    let mut checked = 0;
    for i in 0..30 {
        for j in 0..30 {
            let (s, t) = ((i as f32 + 0.3) / 30.0, (j as f32 + 0.6) / 30.0);
            let got = shade(&sh, &plane, s, t, 1e-3, 1e-3, &lights);
            let p = Vec3::new(s, t, 0.0);
            let pp = p + f32::vnoise3(&p);
            let mut r = (pp.y * pp.y + pp.z * pp.z).sqrt() * sh.ringscale;
            r += f32::noise1(&r).abs();
            let fr = r - r.floor();
            if !(1e-3..=1.0 - 1e-3).contains(&fr) {
                continue; // at a ring's seam rounding may fold either way
            }
            let r = <f32 as Scalar>::smoothstep(&0.0, &0.8, &fr)
                - <f32 as Scalar>::smoothstep(&0.83, &1.0, &fr);
            let base = Color::mix(&sh.lightwood, &sh.darkwood, &r);
            let e = Vec3::cst(plane.eye[0], plane.eye[1], plane.eye[2]);
            let i_ = p - e;
            let n = Vec3::cst(0.0, 0.0, 1.0);
            let nf = n.faceforward_with(&i_, &n);
            let v = -i_.normalize();
            let k = sh.Ka * ambient::<f32>(&lights).r + sh.Kd * diffuse::<f32>(&lights, &p, &nf).r;
            let spec =
                (0.3 * r + 0.7) * sh.Ks * specular::<f32>(&lights, &p, &nf, &v, sh.roughness).r;
            for (g, w) in [
                (got.ci.r, base.r * k + spec),
                (got.ci.g, base.g * k + spec),
                (got.ci.b, base.b * k + spec),
            ] {
                assert!((g - w).abs() < 1e-4, "wood at ({s}, {t}): {g} vs {w}");
            }
            checked += 1;
        }
    }
    assert!(checked > 800);
}
