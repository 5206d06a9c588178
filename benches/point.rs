//! The cost of one point sample (surface globals, lights, shader) through the
//! generated code, against the same sphere and shader written by hand in `f32`.
//!
//! `cargo bench --bench point`. Each iteration shades the 256 points of a 16 x 16
//! grid over the figures' sphere with `Scene::default().shade_point` (the
//! shader's own type, as a user calls it) and with the hand-written version; the
//! ratio of the two is what BENCHMARKS.md reports, with the points per second.
//! The hand-written versions are checked against the generated ones before the
//! timing starts, so they do the same work.

mod common;

use criterion::{black_box, Criterion, Throughput};

use affine_shaders::shaders_stdlib::noise::Noise;
use affine_shaders::shaders_stdlib::shaders::{
    bluemarble::Bluemarble, checker::Checker, matte::Matte, metal::Metal, plastic::Plastic,
    screen::Screen, wood::Wood,
};
use affine_shaders::shaders_stdlib::Shader;
use affine_shaders::{Scene, Vec3};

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
fn scale(a: V, k: f32) -> V {
    [a[0] * k, a[1] * k, a[2] * k]
}
fn normalize(a: V) -> V {
    scale(a, 1.0 / dot(a, a).sqrt())
}

/// The figures' scene written out: the unit sphere seen from `(0, 1, 3.873)`,
/// ambient 0.2 and a white distant light along `(1, -1, -1)`.
struct HandScene {
    eye: V,
    ambient: f32,
    to_light: V,
}

/// What the hand-written shaders read at one point.
struct Point {
    s: f32,
    t: f32,
    p: V,
    /// `faceforward(normalize(N), I)`.
    nf: V,
    /// `-normalize(I)`.
    view: V,
    /// `cos(phi)`: the sphere's `|dPdu x dPdv| = 2 PI^2 cos(phi)`.
    cos_phi: f32,
}

impl HandScene {
    fn new() -> HandScene {
        HandScene {
            eye: [0.0, 1.0, 3.872_983_3],
            ambient: 0.2,
            // normalize(-direction), computed once as any renderer would.
            to_light: normalize([-1.0, 1.0, 1.0]),
        }
    }

    /// The sphere at `(u, v)`: `theta = 2 PI (u - 1/2)`, `phi = PI (v - 1/2)`,
    /// `N = P = (cos phi sin theta, sin phi, cos phi cos theta)`.
    fn point(&self, u: f32, v: f32) -> Point {
        use std::f32::consts::PI;
        let (st, ct) = ((u - 0.5) * (2.0 * PI)).sin_cos();
        let (sp, cp) = ((v - 0.5) * PI).sin_cos();
        let n = [cp * st, sp, cp * ct];
        let i = sub(n, self.eye);
        let nn = normalize(n);
        let nf = if dot(i, n) <= 0.0 {
            nn
        } else {
            scale(nn, -1.0)
        };
        Point {
            s: u,
            t: v,
            p: n,
            nf,
            view: scale(normalize(i), -1.0),
            cos_phi: cp,
        }
    }

    fn diffuse(&self, nf: V) -> f32 {
        dot(nf, self.to_light).max(0.0)
    }

    fn specular(&self, nf: V, view: V, roughness: f32) -> f32 {
        if dot(nf, self.to_light) < 0.0 {
            return 0.0;
        }
        let h = normalize(add(self.to_light, view));
        dot(nf, h).max(0.0).powf(1.0 / roughness)
    }
}

fn fmod(a: f32, b: f32) -> f32 {
    a - b * (a / b).floor()
}

fn smoothstep(a: f32, b: f32, x: f32) -> f32 {
    let t = ((x - a) / (b - a)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

fn hand_matte(sc: &HandScene, q: &Point) -> Rgb {
    let (ka, kd) = (1.0, 1.0);
    grey(ka * sc.ambient + kd * sc.diffuse(q.nf))
}

fn hand_screen(sc: &HandScene, q: &Point) -> Rgb {
    let (ks, kd, ka, roughness, density, frequency) = (0.5, 0.5, 0.1, 0.1, 0.25, 20.0);
    let on = fmod(q.s * frequency, 1.0) < density || fmod(q.t * frequency, 1.0) < density;
    let oi = if on { 1.0 } else { 0.0 };
    grey(oi * (ka * sc.ambient + kd * sc.diffuse(q.nf) + ks * sc.specular(q.nf, q.view, roughness)))
}

fn hand_plastic(sc: &HandScene, q: &Point) -> Rgb {
    let (ks, kd, ka, roughness) = (0.5, 0.5, 1.0, 0.1);
    grey(ka * sc.ambient + kd * sc.diffuse(q.nf) + ks * sc.specular(q.nf, q.view, roughness))
}

fn hand_metal(sc: &HandScene, q: &Point) -> Rgb {
    let (ka, ks, roughness) = (1.0, 1.0, 0.25);
    grey(ka * sc.ambient + ks * sc.specular(q.nf, q.view, roughness))
}

fn hand_checker(sc: &HandScene, q: &Point) -> Rgb {
    let (frequency, ka, kd) = (8.0, 1.0, 0.8);
    let white = (fmod(q.s * frequency, 1.0) < 0.5) == (fmod(q.t * frequency, 1.0) < 0.5);
    let c = if white { 1.0 } else { 0.05 };
    grey(c * (ka * sc.ambient + kd * sc.diffuse(q.nf)))
}

/// `wood`, with the stdlib's `f32` noise (the part no hand-written version would
/// write again).
fn hand_wood(sc: &HandScene, q: &Point) -> Rgb {
    let (ringscale, ka, kd, ks, roughness) = (10.0, 0.2, 0.4, 0.6, 0.1);
    let (light, dark) = ([0.3, 0.12, 0.03], [0.05, 0.01, 0.005]);
    let pv = Vec3::new(q.p[0], q.p[1], q.p[2]);
    let n = f32::vnoise3(&pv);
    let pp = [q.p[0] + n.x, q.p[1] + n.y, q.p[2] + n.z];
    let mut r = (pp[1] * pp[1] + pp[2] * pp[2]).sqrt() * ringscale;
    r += f32::noise1(&r).abs();
    r -= r.floor();
    r = smoothstep(0.0, 0.8, r) - smoothstep(0.83, 1.0, r);
    let lit = ka * sc.ambient + kd * sc.diffuse(q.nf);
    let highlight = (0.3 * r + 0.7) * ks * sc.specular(q.nf, q.view, roughness);
    std::array::from_fn(|c| (light[c] + (dark[c] - light[c]) * r) * lit + highlight)
}

/// `bluemarble`: the footprint from the sphere's analytic area (`2 PI^2 cos(phi)`,
/// where the shader differentiates `P` automatically), the turbulence loop with
/// the stdlib's `f32` noise (as the shader), RenderMan's Catmull-Rom spline per
/// channel through the colour knots, plastic-like lighting.
fn hand_bluemarble(sc: &HandScene, q: &Point) -> Rgb {
    use std::f32::consts::PI;
    let (ks, kd, ka, roughness, minpixel) = (0.4, 0.6, 0.1, 0.1, 0.000_01);
    let du = 1.0 / 512.0; // Scene::default()'s point step
    let pp = Vec3::new(q.p[0], q.p[1], q.p[2]);
    let area = 2.0 * PI * PI * q.cos_phi;
    let pixelsize = (area * du * du).sqrt().max(minpixel);
    let twice = 2.0 * pixelsize;
    let (mut turb, mut scale) = (0.0, 1.0);
    while scale > twice && scale > minpixel {
        turb += scale * f32::noise3(&(pp / scale));
        scale /= 2.0;
    }
    if scale > pixelsize {
        let weight = (scale / pixelsize - 1.0).clamp(0.0, 1.0);
        turb += weight * scale * f32::noise3(&(pp / scale));
    }
    let csp = (4.0 * turb - 3.0).clamp(0.0, 1.0);
    let rg = [
        0.25, 0.25, 0.20, 0.20, 0.20, 0.25, 0.25, 0.15, 0.15, 0.10, 0.10, 0.25, 0.10,
    ];
    let b = [
        0.35, 0.35, 0.30, 0.30, 0.30, 0.35, 0.35, 0.26, 0.26, 0.20, 0.20, 0.35, 0.20,
    ];
    let lit = ka * sc.ambient + kd * sc.diffuse(q.nf);
    let highlight = ks * sc.specular(q.nf, q.view, roughness);
    [&rg, &rg, &b].map(|k| catmull_rom(csp, k) * lit + highlight)
}

/// RenderMan's Catmull-Rom spline at `x` in `[0, 1]`: `nseg = n - 3` segments,
/// `[t^3 t^2 t 1] M [k_i .. k_i+3]`.
fn catmull_rom(x: f32, k: &[f32]) -> f32 {
    let nseg = k.len() - 3;
    let u = x * nseg as f32;
    let i = (u.floor() as usize).min(nseg - 1);
    let t = u - i as f32;
    let [k0, k1, k2, k3] = [k[i], k[i + 1], k[i + 2], k[i + 3]];
    let a = 0.5 * (-k0 + 3.0 * k1 - 3.0 * k2 + k3);
    let b = 0.5 * (2.0 * k0 - 5.0 * k1 + 4.0 * k2 - k3);
    let c = 0.5 * (k2 - k0);
    ((a * t + b) * t + c) * t + k1
}

/// A colour as the hand-written versions return it.
type Rgb = [f32; 3];

/// A grey colour (the shaders whose colours are all white).
fn grey(x: f32) -> Rgb {
    [x; 3]
}

type Hand = fn(&HandScene, &Point) -> Rgb;

/// The 16 x 16 grid of sample points, off the texel corners.
fn grid() -> Vec<(f32, f32)> {
    (0..16)
        .flat_map(|i| (0..16).map(move |j| ((i as f32 + 0.37) / 16.0, (j as f32 + 0.61) / 16.0)))
        .collect()
}

/// Checks that the hand-written version gives the generated shader's colour.
fn confirm<Sh: Shader>(name: &str, scene: &Scene, sh: &Sh, hand: Hand, hs: &HandScene) {
    for &(u, v) in &grid() {
        let ci = scene.shade_point(sh, u, v).ci;
        let want = hand(hs, &hs.point(u, v));
        for (got, want) in [ci.r, ci.g, ci.b].into_iter().zip(want) {
            assert!(
                (got - want).abs() <= 1e-4 * (1.0 + want.abs()),
                "{name} at ({u}, {v}): generated {got}, hand-written {want}"
            );
        }
    }
}

/// The generated point sample and the hand-written one over the grid, each
/// summing every channel of its colour (so neither skips a channel's work).
fn bench_one<Sh: Shader>(c: &mut Criterion, name: &str, sh: Sh, hand: Hand) {
    let (scene, hs, pts) = (Scene::default(), HandScene::new(), grid());
    confirm(name, &scene, &sh, hand, &hs);
    let mut g = c.benchmark_group(format!("point/{name}"));
    g.throughput(Throughput::Elements(pts.len() as u64));
    g.bench_function("generated", |b| {
        b.iter(|| {
            pts.iter()
                .map(|&(u, v)| {
                    let ci = scene.shade_point(&sh, black_box(u), black_box(v)).ci;
                    ci.r + ci.g + ci.b
                })
                .sum::<f32>()
        })
    });
    g.bench_function("hand", |b| {
        b.iter(|| {
            pts.iter()
                .map(|&(u, v)| {
                    hand(&hs, &hs.point(black_box(u), black_box(v)))
                        .iter()
                        .sum::<f32>()
                })
                .sum::<f32>()
        })
    });
    g.finish();
}

fn points(c: &mut Criterion) {
    bench_one(c, "matte", Matte::default(), hand_matte);
    bench_one(c, "screen", Screen::default(), hand_screen);
    bench_one(c, "plastic", Plastic::default(), hand_plastic);
    bench_one(c, "metal", Metal::default(), hand_metal);
    bench_one(c, "checker", Checker::default(), hand_checker);
    bench_one(c, "wood", Wood::default(), hand_wood);
    bench_one(c, "bluemarble", Bluemarble::default(), hand_bluemarble);
}

quick_group!(benches, points);
criterion::criterion_main!(benches);
