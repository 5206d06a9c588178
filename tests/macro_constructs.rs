//! Integration test of `shader!`: one shader using every construct of the
//! language gives on `f32` exactly what the same shader written by hand in plain Rust
//! gives, and on `Interval` and `Affine` its enclosures contain the `f64` point values
//! at 64 sampled points in each of 200 random regions.

use affine_shaders::prelude::*;
use affine_shaders::shaders_stdlib::{ambient, diffuse};
use test_rng::{Random, XorShift64Star};

shader! {
    /// A helper: inlined at each call, generic over the scalar.
    fn ramp(x: f32, k: f32) -> f32 {
        let y = x * k;
        clamp(y, 0.0, 1.0)
    }

    /// Every construct: let / let mut / Uniform, for, while (varying), if/else as a
    /// statement and as an expression, && || !, compound assignment, field
    /// assignment, promotion, constructors, helpers, globals, PI, lighting.
    pub surface constructs(Kd: f32 = 0.8, tint: Color = color(0.9, 0.6, 0.3), octaves: i32 = 3,
                           freq: f32 = 6.0) {
        let k: Uniform<f32> = Kd * PI / 4.0;
        let mut acc = 0.0;
        for i in 0..octaves {
            acc += sin(s * freq * (1.0 + i)) / (1.0 + i);
        }
        let mut x = t;
        let mut steps = 0.0;
        while x < 1.0 {
            x += 0.25 + s * 0.1;
            steps += 1.0;
        }
        let w = if s < 0.5 && !(t > 0.75) || acc > 0.9 { 1.0 } else { 0.5 };
        let mut c = tint * w;
        c.g = c.g * 0.5;
        if acc >= 0.2 { c += color(0.1, 0.1, 0.1); } else { c -= 0.05; }
        let pt = point(s, t, 0.0) - P * 0.5;
        let d = length(pt) + dot(normalize(N), vector(0.0, 0.0, 1.0));
        let e = abs(-d) + ramp(s, 2.0) + modulo(t * freq, 1.0) + max(s, t) * step(0.3, s)
            + smoothstep(0.2, 0.8, t) + mix(s, t, 0.25);
        let Nf = faceforward(normalize(N), I);
        Ci = c * (Kd * diffuse(Nf) + ambient()) * e * 0.2 + Cs * k * steps * 0.05;
        Oi = 1.0;
    }
}

/// `constructs` by hand, on f32, with the same operations in the same order.
#[allow(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "mirrors the shader's `!(t > 0.75)`"
)]
fn by_hand(sh: &Constructs, g: &Globals<f32>, lights: &Lights) -> Shaded<f32> {
    let (s, t) = (g.s, g.t);
    let k = sh.Kd * std::f32::consts::PI / 4.0;
    let mut acc = 0.0f32;
    for i in 0..sh.octaves {
        acc += <f32 as Scalar>::sin(&(s * sh.freq * (1.0 + i as f32))) / (1.0 + i as f32);
    }
    let mut x = t;
    let mut steps = 0.0f32;
    while x < 1.0 {
        x += 0.25 + s * 0.1;
        steps += 1.0;
    }
    let w = if s < 0.5 && !(t > 0.75) || acc > 0.9 {
        1.0
    } else {
        0.5
    };
    let mut c = sh.tint.scale(&w);
    c.g *= 0.5;
    if acc >= 0.2 {
        c += Color::new(0.1, 0.1, 0.1);
    } else {
        c -= Color::splat(0.05);
    }
    let pt = Vec3::new(s, t, 0.0) - g.p.mul_f32(0.5);
    let d = pt.length() + g.n.normalize().dot(&Vec3::new(0.0, 0.0, 1.0));
    let ramp = <f32 as Scalar>::clamp(&(s * 2.0), 0.0, 1.0);
    let e = <f32 as Scalar>::abs(&(-d))
        + ramp
        + <f32 as Scalar>::modulo(&(t * sh.freq), 1.0)
        + <f32 as Scalar>::max(&s, &t) * <f32 as Scalar>::step(&0.3, &s)
        + <f32 as Scalar>::smoothstep(&0.2, &0.8, &t)
        + <f32 as Scalar>::mix(&s, &t, &0.25);
    let nf = g.n.normalize().faceforward_with(&g.i, &g.ng);
    let lit = diffuse::<f32>(lights, &g.p, &nf).mul_f32(sh.Kd) + ambient::<f32>(lights);
    let ci = (c * lit).scale(&e).mul_f32(0.2) + g.cs.mul_f32(k).scale(&steps).mul_f32(0.05);
    Shaded {
        ci,
        oi: Color::splat(1.0),
    }
}

fn channels<S: Clone>(s: &Shaded<S>) -> [S; 6] {
    [
        s.ci.r.clone(),
        s.ci.g.clone(),
        s.ci.b.clone(),
        s.oi.r.clone(),
        s.oi.g.clone(),
        s.oi.b.clone(),
    ]
}

#[test]
fn f32_equals_the_hand_written_function() {
    let lights = Lights::default();
    let plane = Plane::default();
    let mut rng = XorShift64Star::new(99);
    for sh in [
        Constructs::default(),
        Constructs {
            octaves: 5,
            freq: 11.0,
            ..Constructs::default()
        },
    ] {
        for _ in 0..3000 {
            let (u, v) = (rng.next_f64() as f32, rng.next_f64() as f32);
            let got = shade(&sh, &plane, u, v, 1e-3, 1e-3, &lights);
            let g = plane.globals(&u, &v, 1e-3, 1e-3, Constructs::NEEDS.read);
            assert_eq!(got, by_hand(&sh, &g, &lights), "at ({u}, {v})");
        }
    }
}

#[test]
fn interval_and_affine_enclose_point_samples() {
    let lights = Lights::default();
    let plane = Plane::default();
    let sh = Constructs::default();
    let mut rng = XorShift64Star::new(2024);
    let (mut wi, mut wa) = (0.0, 0.0);
    for region in 0..200 {
        let side = |r: &mut XorShift64Star| 1e-4 + r.next_f64() * 0.05;
        let (w, h) = (side(&mut rng), side(&mut rng));
        let (u0, v0) = (rng.next_f64() * (1.0 - w), rng.next_f64() * (1.0 - h));
        let (u1, v1) = (u0 + w, v0 + h);
        let iv: Shaded<Interval> = shade(
            &sh,
            &plane,
            Interval::new(u0, u1),
            Interval::new(v0, v1),
            1e-3,
            1e-3,
            &lights,
        );
        let af: Shaded<Affine> = shade(
            &sh,
            &plane,
            Affine::from_range(u0, u1),
            Affine::from_range(v0, v1),
            1e-3,
            1e-3,
            &lights,
        );
        let iv = channels(&iv).map(|x| x.bounds());
        let af = channels(&af).map(|x| x.bounds());
        wi += iv[0].width();
        wa += af[0].width();
        for _ in 0..64 {
            let (u, v) = (u0 + rng.next_f64() * w, v0 + rng.next_f64() * h);
            let p: Shaded<f64> = shade(&sh, &plane, u, v, 1e-3, 1e-3, &lights);
            for (c, x) in channels(&p).into_iter().enumerate() {
                // Allow for the point sample's own f64 rounding.
                let tol = 1e-9 * (1.0 + x.abs());
                for (name, b) in [("interval", iv[c]), ("affine", af[c])] {
                    assert!(
                        b.lo() - tol <= x && x <= b.hi() + tol,
                        "region {region} [{u0}, {u1}] x [{v0}, {v1}]: {name} channel {c} {b:?} misses {x} at ({u}, {v})"
                    );
                }
            }
        }
    }
    eprintln!(
        "constructs: mean Ci.r width interval {:.4}, affine {:.4}",
        wi / 200.0,
        wa / 200.0
    );
}
