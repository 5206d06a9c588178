//! The stdlib's screen shader (`src/shaders/screen.rs`, the paper's figure 2) end to
//! end: f32 equals the same shader written by hand, and interval / affine shading
//! enclose f64 point samples.

mod common;

use common::*;
use shaders_stdlib::shaders::screen::Screen;
use shaders_stdlib::{
    ambient, diffuse, shade, specular, Color, Globals, Lights, Plane, Scalar, ShadeInput, Shaded,
    Shader, Surface, Vec3,
};

/// The screen shader written by hand on `f32` with the same runtime functions.
fn screen_by_hand(sh: &Screen, g: &Globals<f32>, lights: &Lights) -> Shaded<f32> {
    let nf = g.n.normalize().faceforward_with(&g.i, &g.ng);
    let v = -g.i.normalize();
    let on = <f32 as Scalar>::modulo(&(g.s * sh.frequency), 1.0) < sh.density
        || <f32 as Scalar>::modulo(&(g.t * sh.frequency), 1.0) < sh.density;
    let oi = Color::splat(if on { 1.0 } else { 0.0 });
    let amb = ambient::<f32>(lights).scale(&sh.Ka);
    let dif = diffuse::<f32>(lights, &g.p, &nf).mul_f32(sh.Kd);
    let spec =
        sh.specularcolor.scale(&sh.Ks) * specular::<f32>(lights, &g.p, &nf, &v, sh.roughness);
    let ci = oi * (g.cs * (amb + dif) + spec);
    Shaded { ci, oi }
}

#[test]
fn defaults_and_needs() {
    let sh = Screen::default();
    assert_eq!(
        (sh.Ka, sh.Kd, sh.Ks, sh.roughness, sh.density, sh.frequency),
        (0.1, 0.5, 0.5, 0.1, 0.25, 20.0)
    );
    assert_eq!(sh.specularcolor, Color::new(1.0, 1.0, 1.0));
    assert_eq!(Screen::NAME, "screen");
    assert_eq!(
        Screen::NEEDS.read.names(),
        vec!["P", "N", "Ng", "I", "s", "t", "Cs"]
    );
    assert!(Screen::NEEDS.deriv.is_empty());
}

#[test]
fn f32_equals_the_hand_written_shader() {
    let lights = Lights::default();
    let plane = Plane::default();
    let sh = Screen {
        frequency: 7.0,
        ..Screen::default()
    };
    let mut rng = XorShift64Star::new(7);
    for _ in 0..2000 {
        let (u, v) = (rng.next_f64() as f32, rng.next_f64() as f32);
        let got = shade(&sh, &plane, u, v, DU, DV, &lights);
        let g = plane.globals(&u, &v, DU, DV, Screen::NEEDS.read);
        let mut input = ShadeInput::new(g, &lights);
        if let Some(l) = lights.first_direct() {
            input.globals.l = l
                .direction_from(&input.globals.p)
                .unwrap_or(Vec3::new(0.0, 0.0, 0.0));
            input.globals.cl = l.color;
        }
        let want = screen_by_hand(&sh, &input.globals, &lights);
        assert_eq!(got, want, "at ({u}, {v})");
    }
}

#[test]
fn interval_and_affine_enclose_point_samples() {
    let (wi, wa) = check_enclosures(&Screen::default(), 11, 200, 64, 0.05);
    eprintln!("screen: mean channel width interval {wi:.4}, affine {wa:.4}");
}

#[test]
fn a_region_inside_one_strip_takes_one_branch() {
    // s in [0.01, 0.011] with frequency 20: s*f mod 1 in [0.2, 0.22] < density 0.25: inside a strip.
    let lights = Lights::default();
    let r = Region {
        u: [0.01, 0.011],
        v: [0.5, 0.501],
    };
    let a = affine(&Screen::default(), r, &lights);
    assert_eq!(a.oi.r.bounds().lo(), 1.0);
    assert_eq!(a.oi.r.bounds().hi(), 1.0);
}

#[test]
fn dyn_shader_lists_and_shades_by_name() {
    use shaders_stdlib::{DynShader, Interval};
    let registry: Vec<Box<dyn DynShader>> = vec![
        Box::new(Screen::default()),
        Box::new(Screen {
            density: 0.5,
            ..Screen::default()
        }),
    ];
    let lights = Lights::default();
    let plane = Plane::default();
    for sh in &registry {
        assert_eq!(sh.name(), "screen");
        assert_eq!(sh.needs(), Screen::NEEDS);
        let (u, v) = (Interval::new(0.3, 0.31), Interval::new(0.6, 0.61));
        let mut input = ShadeInput::new(plane.globals(&u, &v, DU, DV, sh.needs().read), &lights);
        if let Some(l) = lights.first_direct() {
            input.globals.l = l
                .direction_from(&input.globals.p)
                .unwrap_or(input.globals.l);
        }
        let r = sh.shade_interval(&input);
        let p = sh.shade_f64(&ShadeInput::new(
            plane.globals(&0.305f64, &0.605f64, DU, DV, sh.needs().read),
            &lights,
        ));
        assert!(encloses(r.ci.r, p.ci.r), "{:?} vs {}", r.ci.r, p.ci.r);
    }
}
