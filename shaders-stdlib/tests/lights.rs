//! The lighting built-ins over ranges enclose their point values, for every kind of
//! light, and follow RenderMan's definitions on points.

mod common;

use common::*;
use shaders_stdlib::{ambient, diffuse, phong, shader, specular, Color, Light, Lights, Vec3};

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
