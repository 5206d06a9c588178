//! The lighting built-ins over ranges enclose their point values, for every kind of
//! light, and follow RenderMan's definitions on points.

mod common;

use common::*;
use shaders_stdlib::{
    ambient, diffuse, diffuse_unit, phong, phong_unit, shader, specular, specular_unit, Affine,
    Color, Interval, Light, Lights, Raa, Real, Scalar, Vec3,
};

shader! {
    /// Lighting with a normal that varies over the region.
    surface lit(rough: f32 = 0.2, size: f32 = 12.0) {
        let n = normalize(N + vector(s - 0.5, t - 0.5, 0.0));
        let V = -normalize(I);
        Ci = ambient() + diffuse(n) + specular(n, V, rough);
        Oi = phong(n, V, size);
    }
}

fn scene() -> Lights {
    Lights::new(vec![
        Light::ambient(0.1),
        Light::distant([0.3, -0.2, -1.0], 0.8),
        Light::point([0.2, 0.9, 1.5], 0.6),
        Light::point([0.5, 0.5, -1.0], 0.5), // below the plane: masked out by N . L
    ])
}

#[test]
fn ranges_enclose_points_for_every_light_kind() {
    let (wi, wa) = check_enclosures_with(&Lit::default(), &scene(), 21, 200, 64, 0.05);
    eprintln!("lighting: mean channel width interval {wi:.4}, affine {wa:.4}");
}

#[test]
fn point_values_follow_the_definitions() {
    let lights = scene();
    let p = Vec3::new(0.3f64, 0.4, 0.0);
    let n = Vec3::new(0.0f64, 0.0, 1.0);
    let v = Vec3::new(0.0f64, 0.0, 1.0);
    assert_eq!(
        ambient::<f64>(&lights),
        Color::new(0.1f32 as f64, 0.1f32 as f64, 0.1f32 as f64)
    );
    // diffuse = sum Cl max(0, N . normalize(L)).
    let mut want = 0.0;
    for l in &lights.lights {
        if let Some(d) = l.direction_from(&p) {
            want += l.color.r as f64 * n.dot(&d.normalize()).max(0.0);
        }
    }
    let got = diffuse::<f64>(&lights, &p, &n).r;
    assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    // The light below the plane contributes nothing to the specular terms either.
    let below = Lights::new(vec![Light::point([0.5, 0.5, -1.0], 1.0)]);
    assert_eq!(specular::<f64>(&below, &p, &n, &v, 0.2).r, 0.0);
    assert_eq!(phong::<f64>(&below, &p, &n, &v, 10.0).r, 0.0);
    // A light straight along the normal seen along the normal: H = N, R = N: both 1.
    let above = Lights::new(vec![Light::distant([0.0, 0.0, -1.0], 1.0)]);
    assert!((specular::<f64>(&above, &p, &n, &v, 0.2).r - 1.0).abs() < 1e-12);
    assert!((phong::<f64>(&above, &p, &n, &v, 10.0).r - 1.0).abs() < 1e-12);
}

/// The three lighting terms of the normal `normalize(c + a u + b v)` and the view
/// `normalize(w)`, `u, v` in `[-1, 1]`: the plain forms, then the `_unit` ones.
fn lit_terms<T: Real>(u: &T, v: &T, [c, a, b]: [[f64; 3]; 3], w: [f64; 3]) -> [Color<T>; 6] {
    let comp = |k: usize| T::cst(c[k] as f32) + u.mul_f32(a[k] as f32) + v.mul_f32(b[k] as f32);
    let n = Vec3::new(comp(0), comp(1), comp(2)).normalize();
    let view = Vec3::new(
        T::cst(w[0] as f32),
        T::cst(w[1] as f32),
        T::cst(w[2] as f32),
    )
    .normalize();
    let lights = scene();
    let p = Vec3::new(T::cst(0.3), T::cst(0.4), T::cst(0.0));
    [
        diffuse(&lights, &p, &n),
        specular(&lights, &p, &n, &view, 0.25),
        phong(&lights, &p, &n, &view, 6.0),
        diffuse_unit(&lights, &p, &n),
        specular_unit(&lights, &p, &n, &view, 0.25),
        phong_unit(&lights, &p, &n, &view, 6.0),
    ]
}

/// The `_unit` forms over normals of every spread, from nearly fixed to any
/// direction: each encloses the point values on a 25 x 25 grid of `(u, v)`, and
/// stays at (intervals) or near (forms) the lights' summed colour (a cosine of
/// unit vectors is at most 1), where the plain forms' boxes of a wide normal
/// reach far past it.
#[test]
fn unit_forms_enclose_points_and_bound_each_cosine_by_one() {
    let mut rng = XorShift64Star::new(0x5eed_0017);
    let sum_cl: f64 = scene()
        .lights
        .iter()
        .filter(|l| l.direction_from(&Vec3::new(0.3, 0.4, 0.0)).is_some())
        .map(|l| l.color.r as f64)
        .sum();
    let (mut past_plain, mut cases) = (0, 0);
    let mut worst = [0.0f64; 3];
    for case in 0..300 {
        let spread = [0.01, 0.1, 0.5, 1.5][case % 4];
        let mut r3 = |s: f64| [0, 1, 2].map(|_| rng.range(-s, s));
        let coeffs = [r3(1.0), r3(spread), r3(spread)];
        let w = r3(1.0);
        let iv = lit_terms(
            &Interval::new(-1.0, 1.0),
            &Interval::new(-1.0, 1.0),
            coeffs,
            w,
        );
        let af = lit_terms(
            &Affine::from_range(-1.0, 1.0),
            &Affine::from_range(-1.0, 1.0),
            coeffs,
            w,
        );
        let ra = lit_terms(
            &Raa::from_range_u(-1.0, 1.0),
            &Raa::from_range_v(-1.0, 1.0),
            coeffs,
            w,
        );
        let bounds: Vec<[Interval; 6]> = vec![
            iv.map(|c| c.r.bounds()),
            af.map(|c| c.r.bounds()),
            ra.map(|c| c.r.bounds()),
        ];
        for k in 0..=24 {
            for l in 0..=24 {
                let (u, v) = (-1.0 + k as f64 / 12.0, -1.0 + l as f64 / 12.0);
                let x = lit_terms(&u, &v, coeffs, w).map(|c| c.r);
                for b in &bounds {
                    for (t, (iv, x)) in b.iter().zip(x).enumerate() {
                        assert!(
                            encloses(*iv, x),
                            "case {case}, term {t}: {x} outside {iv:?}"
                        );
                    }
                }
            }
        }
        for (carrier, b) in bounds.iter().enumerate() {
            cases += 1;
            for term in &b[3..] {
                worst[carrier] = worst[carrier].max(term.hi() / sum_cl);
            }
            past_plain += (b[1].hi() > sum_cl + 1e-3) as usize;
        }
    }
    // Intervals bound each term, so their sum too; a sum of forms may pass the
    // sum of its terms' bounds by what their linear parts reach (4 % here).
    assert!(worst[0] <= 1.0 + 1e-9, "intervals: {worst:?}");
    assert!(worst[1] <= 1.1 && worst[2] <= 1.1, "forms: {worst:?}");
    assert!(
        past_plain > 0,
        "no wide normal took the plain specular past the lights' sum"
    );
    eprintln!("plain specular past the lights' sum in {past_plain} of {cases} enclosures");
}

shader! {
    /// Reads the light globals themselves (the first direct light's `L` and `Cl`).
    surface light_globals() {
        Ci = Cl * normalize(L).z;
    }
}

shader! {
    /// Reads neither: the inputs may leave `L` and `Cl` unset.
    surface no_light_globals() {
        Ci = Cs * s;
    }
}

#[test]
fn the_light_globals_are_there_for_the_shaders_that_read_them() {
    use shaders_stdlib::{reads_lights, shade, GlobalSet, Plane, Shader};
    assert!(reads_lights(LightGlobals::NEEDS.read));
    assert!(!reads_lights(NoLightGlobals::NEEDS.read));
    assert!(reads_lights(GlobalSet::CL) && !reads_lights(GlobalSet::EMPTY));
    // The first direct light of scene() shines along (0.3, -0.2, -1): L points back up.
    let lights = scene();
    let c = shade(
        &LightGlobals,
        &Plane::default(),
        0.3f32,
        0.4f32,
        0.01,
        0.01,
        &lights,
    )
    .ci;
    let l = [-0.3f32, 0.2, 1.0];
    let want = 0.8 * l[2] / (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt();
    assert!((c.r - want).abs() < 1e-6, "{} against {want}", c.r);
}
