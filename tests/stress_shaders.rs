//! Stress: every classic shader of the registry over regions of every size from
//! `1e-6` to the whole `(s, t)` square, and at the sphere's poles (`t = 0`, `t = 1`)
//! and seam (`s = 0 = 1`), in the figures' scene ([`Scene::default`]).
//!
//! For each region, in [`Interval`] and in [`Affine`]:
//! - the evaluation does not panic;
//! - no enclosure has a NaN endpoint (an infinite one is allowed, and counted);
//! - it is *sound*: `f64` point samples on a grid over the region (its corners and
//!   edges included) and at random points inside it lie in the enclosure, up to the
//!   bake's tolerance `1e-9 * (1 + |x|)` for the `f64` evaluation's own rounding
//!   (`tests/bake_scene.rs` and the bake's check do the same); the point samples use
//!   the region's steps `du = s1 - s0`, `dv = t1 - t0`, as `Scene::shade_region` does;
//! - the `f64` point samples themselves are never NaN.
//!
//! The table of unbounded regions per shader, size and method is printed
//! (`cargo test --release --test stress_shaders -- --nocapture`).
//! `STRESS_SHADER_REGIONS=K` takes `K` random regions per shader and size (default 3)
//! besides the fixed poles/seam/corner regions; `STRESS_SHADER_VERBOSE=1` prints
//! every unbounded region with its enclosure.

use std::collections::BTreeMap;
use std::panic::{catch_unwind, AssertUnwindSafe};

use affine_shaders::bake::rng::SplitMix;
use affine_shaders::scene::DynEval;
use affine_shaders::shaders_stdlib::shaders::registry;
use affine_shaders::{Affine, DynShader, Interval, Scalar, Scene};

/// The region sizes: every decade from `1e-6` to `0.1`, then `1/2` and the whole square.
const SIZES: [f64; 8] = [1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.5, 1.0];

/// Grid points per region side (corners and edges included).
const GRID: u32 = 5;

/// Random points inside each region, beyond the grid.
const RANDOM_POINTS: u32 = 8;

/// The random regions per shader and size (`STRESS_SHADER_REGIONS`, default 3).
fn random_regions() -> u32 {
    std::env::var("STRESS_SHADER_REGIONS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3)
}

/// `[a, a + w]` inside `[0, 1]` with `a = f * (1 - w)`.
fn side(f: f64, w: f64) -> [f64; 2] {
    if w >= 1.0 {
        return [0.0, 1.0];
    }
    let a = f * (1.0 - w);
    [a, (a + w).min(1.0)]
}

/// The regions of one size `w`: the four corners of the square (both poles on both
/// sides of the seam), the middle of each pole's edge and of each side of the seam,
/// the point facing the eye, the limb (`s = 1/4`, where the sphere turns away from the
/// eye and `faceforward` flips), then `k` random ones.
fn regions(w: f64, k: u32, rng: &mut SplitMix) -> Vec<([f64; 2], [f64; 2], &'static str)> {
    let mut out = vec![
        (side(0.0, w), side(0.0, w), "seam 0, south pole"),
        (side(1.0, w), side(0.0, w), "seam 1, south pole"),
        (side(0.0, w), side(1.0, w), "seam 0, north pole"),
        (side(1.0, w), side(1.0, w), "seam 1, north pole"),
        (side(0.5, w), side(0.0, w), "south pole"),
        (side(0.5, w), side(1.0, w), "north pole"),
        (side(0.0, w), side(0.5, w), "seam 0"),
        (side(1.0, w), side(0.5, w), "seam 1"),
        (side(0.5, w), side(0.5, w), "facing the eye"),
        (side(0.25, w), side(0.5, w), "limb"),
    ];
    for _ in 0..k {
        out.push((side(rng.unit(), w), side(rng.unit(), w), "random"));
    }
    out
}

/// The `k`-th of `n + 1` grid points of `[a, b]`, exactly `a` and `b` at the ends.
fn grid(r: [f64; 2], k: u32, n: u32) -> f64 {
    if k == n {
        r[1]
    } else {
        (r[0] + (r[1] - r[0]) * k as f64 / n as f64).min(r[1])
    }
}

/// What one region gave in one number type.
#[derive(Default, Clone, Copy)]
struct Tally {
    regions: u32,
    unbounded: u32,
    points: u64,
}

/// Evaluates `sh` over `s x t` in `S` and checks it against `f64` point samples;
/// the problems found go to `fails`. Returns whether some channel was unbounded.
fn check<S: DynEval>(
    scene: &Scene,
    sh: &dyn DynShader,
    (s, t, what): ([f64; 2], [f64; 2], &str),
    method: &str,
    rng: &mut SplitMix,
    fails: &mut Vec<String>,
) -> (bool, u64) {
    let step = |r: [f64; 2]| {
        let d = (r[1] - r[0]) as f32;
        if d > 0.0 {
            d
        } else {
            scene.step
        }
    };
    let (du, dv) = (step(s), step(t));
    let at = format!("{} {method} s {s:?} t {t:?} ({what})", sh.name());
    let shaded = catch_unwind(AssertUnwindSafe(|| {
        let u = S::enclosing(s[0], s[1]);
        let v = S::enclosing(t[0], t[1]);
        let r = scene.shade_dyn::<S>(sh, &u, &v, du, dv);
        [r.ci.r.bounds(), r.ci.g.bounds(), r.ci.b.bounds()]
    }));
    let b = match shaded {
        Ok(b) => b,
        Err(_) => {
            fails.push(format!("{at}: panicked"));
            return (false, 0);
        }
    };
    if b.iter().any(|c| c.lo().is_nan() || c.hi().is_nan()) {
        fails.push(format!("{at}: NaN bound {b:?}"));
    }
    let unbounded = b
        .iter()
        .any(|c| !(c.lo().is_finite() && c.hi().is_finite()));
    if unbounded && std::env::var_os("STRESS_SHADER_VERBOSE").is_some() {
        println!("unbounded: {at}: {b:?}");
    }
    let mut points = Vec::new();
    for k in 0..=GRID {
        for l in 0..=GRID {
            points.push((grid(s, k, GRID), grid(t, l, GRID)));
        }
    }
    for _ in 0..RANDOM_POINTS {
        let u = (s[0] + (s[1] - s[0]) * rng.unit()).min(s[1]);
        let v = (t[0] + (t[1] - t[0]) * rng.unit()).min(t[1]);
        points.push((u, v));
    }
    let mut n = 0;
    for (u, v) in points {
        let x = match catch_unwind(AssertUnwindSafe(|| {
            scene.shade_dyn::<f64>(sh, &u, &v, du, dv).ci
        })) {
            Ok(c) => [c.r, c.g, c.b],
            Err(_) => {
                fails.push(format!("{at}: the f64 point ({u}, {v}) panicked"));
                continue;
            }
        };
        n += 1;
        for (c, (xc, bc)) in x.iter().zip(&b).enumerate() {
            let tol = 1e-9 * (1.0 + xc.abs());
            if xc.is_nan() {
                fails.push(format!("{at}: the f64 point ({u}, {v}) is NaN"));
            } else if !(*xc >= bc.lo() - tol && *xc <= bc.hi() + tol) {
                fails.push(format!(
                    "{at}: channel {c} at ({u}, {v}) = {xc} outside [{}, {}]",
                    bc.lo(),
                    bc.hi()
                ));
            }
        }
    }
    (unbounded, n)
}

#[test]
fn every_shader_is_sound_over_regions_of_every_size_and_at_the_poles_and_seam() {
    let scene = Scene::default();
    let k = random_regions();
    let mut fails = Vec::new();
    // (shader, size index, method) -> tally
    let mut table: BTreeMap<(usize, usize, &str), Tally> = BTreeMap::new();
    let reg = registry();
    assert!(reg.len() >= 12, "the registry lists {} shaders", reg.len());
    for (si, e) in reg.iter().enumerate() {
        let sh = (e.make)();
        for (wi, &w) in SIZES.iter().enumerate() {
            let mut rng = SplitMix::new(7, (si * SIZES.len() + wi) as u64, 11);
            for r in regions(w, k, &mut rng) {
                for method in ["interval", "affine"] {
                    let (unb, n) = if method == "interval" {
                        check::<Interval>(&scene, sh.as_ref(), r, method, &mut rng, &mut fails)
                    } else {
                        check::<Affine>(&scene, sh.as_ref(), r, method, &mut rng, &mut fails)
                    };
                    let t = table.entry((si, wi, method)).or_default();
                    t.regions += 1;
                    t.unbounded += unb as u32;
                    t.points += n;
                }
            }
        }
    }
    println!("unbounded regions / regions (interval, affine) per shader and region size:");
    print!("{:>11}", "");
    for w in SIZES {
        print!(" {:>13}", format!("{w:e}"));
    }
    println!();
    let (mut regions, mut points) = (0, 0);
    for (si, e) in reg.iter().enumerate() {
        print!("{:>11}", e.name);
        for wi in 0..SIZES.len() {
            let i = table[&(si, wi, "interval")];
            let a = table[&(si, wi, "affine")];
            regions += i.regions + a.regions;
            points += i.points + a.points;
            print!(
                " {:>13}",
                format!(
                    "{}/{}, {}/{}",
                    i.unbounded, i.regions, a.unbounded, a.regions
                )
            );
        }
        println!();
    }
    println!(
        "{regions} region evaluations, {points} f64 point samples, {} problems",
        fails.len()
    );
    assert!(
        fails.is_empty(),
        "{} problems, the first ones:\n{}",
        fails.len(),
        fails[..fails.len().min(30)].join("\n")
    );
}
