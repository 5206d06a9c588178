//! The classic shaders on `f32` against plain-Rust transcriptions of their algorithms
//! (docs/LANGUAGE.md, *The classic shaders*; lighting written out by hand, independent
//! of the runtime's), at sample points of the reference plane.

use shaders_stdlib::shaders::metal::Metal;
use shaders_stdlib::shaders::{checker::Checker, matte::Matte, plastic::Plastic, screen::Screen};
use shaders_stdlib::{shade, Light, LightKind, Lights, Plane, Shader};

type V = [f32; 3];
fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn dot(a: V, b: V) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn norm(a: V) -> V {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}
fn neg(a: V) -> V {
    [-a[0], -a[1], -a[2]]
}

/// What the plane gives at (s, t): P, N, I.
fn geometry(plane: &Plane, s: f32, t: f32) -> (V, V, V) {
    let p = [s, t, 0.0];
    (p, [0.0, 0.0, 1.0], sub(p, plane.eye))
}

/// faceforward(N, I) against Ng = N (the plane's geometric normal).
fn faceforward(n: V, i: V) -> V {
    if dot(i, n) < 0.0 {
        n
    } else {
        neg(n)
    }
}

/// L from P towards a light (None for ambient).
fn to_light(l: &Light, p: V) -> Option<V> {
    match l.kind {
        LightKind::Ambient => None,
        LightKind::Distant { direction } => Some([-direction.x, -direction.y, -direction.z]),
        LightKind::Point { position } => Some(sub([position.x, position.y, position.z], p)),
    }
}

fn ambient(lights: &Lights) -> f32 {
    lights
        .lights
        .iter()
        .filter(|l| l.kind == LightKind::Ambient)
        .map(|l| l.color.r)
        .sum()
}

/// RISpec: sum over lights with L.N > 0 of Cl * normalize(L).N (white lights: one channel).
fn diffuse(lights: &Lights, p: V, n: V) -> f32 {
    lights
        .lights
        .iter()
        .filter_map(|l| to_light(l, p).map(|d| (l, norm(d))))
        .map(|(l, d)| l.color.r * dot(n, d).max(0.0))
        .sum()
}

/// RISpec: sum over lights with L.N > 0 of Cl * max(0, N.H)^(1/roughness).
fn specular(lights: &Lights, p: V, n: V, v: V, roughness: f32) -> f32 {
    lights
        .lights
        .iter()
        .filter_map(|l| to_light(l, p).map(|d| (l, norm(d))))
        .filter(|(_, d)| dot(n, *d) >= 0.0)
        .map(|(l, d)| {
            let h = norm(add(d, v));
            l.color.r * dot(n, h).max(0.0).powf(1.0 / roughness)
        })
        .sum()
}

fn fmod(a: f32, b: f32) -> f32 {
    a - b * (a / b).floor()
}

fn close(a: f32, b: f32) -> bool {
    (a - b).abs() <= 1e-5 * (1.0 + b.abs())
}

/// Points of a grid that stay clear of the screen's strip edges.
fn samples() -> impl Iterator<Item = (f32, f32)> {
    (0..40).flat_map(|i| (0..40).map(move |j| ((i as f32 + 0.37) / 40.0, (j as f32 + 0.61) / 40.0)))
}

fn lights() -> Lights {
    // Default lights plus a point light, so diffuse and specular sum two terms.
    let mut l = Lights::default();
    l.lights.push(Light::point([0.2, 0.9, 1.5], 0.8));
    l
}

#[test]
fn screen_matches_its_transcription() {
    let (lights, plane, sh) = (lights(), Plane::default(), Screen::default());
    assert_eq!(
        (sh.Ks, sh.Kd, sh.Ka, sh.roughness, sh.density, sh.frequency),
        (0.5, 0.5, 0.1, 0.1, 0.25, 20.0)
    );
    for (s, t) in samples() {
        let got = shade(&sh, &plane, s, t, 1e-3, 1e-3, &lights);
        let (p, n, i) = geometry(&plane, s, t);
        let nf = faceforward(norm(n), i);
        let v = neg(norm(i));
        let on =
            fmod(s * sh.frequency, 1.0) < sh.density || fmod(t * sh.frequency, 1.0) < sh.density;
        let oi = if on { 1.0 } else { 0.0 };
        let ci = oi
            * (1.0 * (sh.Ka * ambient(&lights) + sh.Kd * diffuse(&lights, p, nf))
                + 1.0 * sh.Ks * specular(&lights, p, nf, v, sh.roughness));
        for (g, w) in [
            (got.ci.r, ci),
            (got.ci.g, ci),
            (got.ci.b, ci),
            (got.oi.r, oi),
        ] {
            assert!(close(g, w), "screen at ({s}, {t}): {g} vs {w}");
        }
    }
}

#[test]
fn matte_matches_its_transcription() {
    let (lights, sh) = (lights(), Matte::default());
    let plane = Plane {
        color: [0.8, 0.5, 0.2],
        opacity: [1.0, 0.9, 0.5],
        ..Plane::default()
    };
    for (s, t) in samples() {
        let got = shade(&sh, &plane, s, t, 1e-3, 1e-3, &lights);
        let (p, n, i) = geometry(&plane, s, t);
        let nf = faceforward(norm(n), i);
        let k = sh.Ka * ambient(&lights) + sh.Kd * diffuse(&lights, p, nf);
        for c in 0..3 {
            let want = plane.opacity[c] * plane.color[c] * k;
            let g = [got.ci.r, got.ci.g, got.ci.b][c];
            assert!(
                close(g, want),
                "matte at ({s}, {t}) channel {c}: {g} vs {want}"
            );
            assert_eq!([got.oi.r, got.oi.g, got.oi.b][c], plane.opacity[c]);
        }
    }
}

#[test]
fn plastic_and_metal_match_their_transcriptions() {
    let lights = lights();
    let plane = Plane {
        color: [0.8, 0.5, 0.2],
        ..Plane::default()
    };
    let (pl, me) = (Plastic::default(), Metal::default());
    assert_eq!((pl.Ks, pl.Kd, pl.Ka, pl.roughness), (0.5, 0.5, 1.0, 0.1));
    assert_eq!((me.Ka, me.Ks, me.roughness), (1.0, 1.0, 0.25));
    for (s, t) in samples() {
        let (p, n, i) = geometry(&plane, s, t);
        let nf = faceforward(norm(n), i);
        let v = neg(norm(i));
        let gp = shade(&pl, &plane, s, t, 1e-3, 1e-3, &lights);
        let gm = shade(&me, &plane, s, t, 1e-3, 1e-3, &lights);
        for c in 0..3 {
            let cs = plane.color[c];
            let want_p = cs * (pl.Ka * ambient(&lights) + pl.Kd * diffuse(&lights, p, nf))
                + pl.Ks * specular(&lights, p, nf, v, pl.roughness);
            let want_m =
                cs * (me.Ka * ambient(&lights) + me.Ks * specular(&lights, p, nf, v, me.roughness));
            let (g_p, g_m) = (
                [gp.ci.r, gp.ci.g, gp.ci.b][c],
                [gm.ci.r, gm.ci.g, gm.ci.b][c],
            );
            assert!(
                close(g_p, want_p),
                "plastic at ({s}, {t}): {g_p} vs {want_p}"
            );
            assert!(close(g_m, want_m), "metal at ({s}, {t}): {g_m} vs {want_m}");
        }
    }
}

#[test]
fn checker_matches_its_transcription() {
    let (lights, sh) = (lights(), Checker::default());
    let plane = Plane::default();
    for (s, t) in samples() {
        let got = shade(&sh, &plane, s, t, 1e-3, 1e-3, &lights);
        let (p, n, i) = geometry(&plane, s, t);
        let nf = faceforward(norm(n), i);
        let (ss, tt) = (fmod(s * sh.frequency, 1.0), fmod(t * sh.frequency, 1.0));
        let white = (ss < 0.5) == (tt < 0.5);
        let c = if white { 1.0 } else { sh.blackcolor.r };
        let want = c * (sh.Ka * ambient(&lights) + sh.Kd * diffuse(&lights, p, nf));
        assert!(
            close(got.ci.r, want),
            "checker at ({s}, {t}): {} vs {want}",
            got.ci.r
        );
    }
    assert_eq!(Checker::NAME, "checker");
}
