//! Every classic shader of the registry on random `(s, t)` regions of the
//! reference plane and of the runtime's unit sphere (the figures' geometry, where `N` varies and
//! `faceforward` flips), sides from 1e-4 to 0.25, and on texel-sized regions
//! (1/512): the f64 point samples inside each region lie inside the interval and
//! the affine enclosures of `Ci` and `Oi`; no NaN bounds, no panics. Prints the
//! median affine / interval width ratio per shader.

mod common;
use common::{Random, XorShift64Star};
use shaders_stdlib::shaders::{registry, Entry};
use shaders_stdlib::{
    shade_input, Affine, Color, Interval, Lights, Plane, Scalar, Shaded, Sphere, Surface,
};

/// The derivative step: one texel of a 512 x 512 bake.
const DU: f32 = 1.0 / 512.0;

fn six<S: Clone>(s: &Shaded<S>) -> [S; 6] {
    let c = |c: &Color<S>| [c.r.clone(), c.g.clone(), c.b.clone()];
    let [a, b, d] = c(&s.ci);
    let [e, f, g] = c(&s.oi);
    [a, b, d, e, f, g]
}

fn encloses(iv: Interval, x: f64) -> bool {
    // The point sample's own f64 rounding (it is not an enclosure).
    let tol = 1e-9 * (1.0 + x.abs());
    iv.lo() - tol <= x && x <= iv.hi() + tol
}

/// Region sides: log-uniform in `[1e-4, 0.25]`, or one texel of a 512 x 512 bake.
#[derive(Clone, Copy)]
enum Sides {
    Random,
    Texel,
}

fn check<Su: Surface>(e: &Entry, plane: &Su, sides: Sides, regions: usize, points: usize) -> f64 {
    let sh = (e.make)();
    let needs = sh.needs();
    let lights = Lights::default();
    let mut rng = XorShift64Star::new(0x9e37_79b9_7f4a_7c15 ^ e.name.len() as u64);
    let mut ratios = Vec::new();
    for k in 0..regions {
        let side = |rng: &mut XorShift64Star| match sides {
            Sides::Random => 10f64.powf(rng.range(-4.0, 0.25f64.log10())),
            Sides::Texel => 1.0 / 512.0,
        };
        let (w, h) = (side(&mut rng), side(&mut rng));
        let (u0, v0) = (rng.range(0.0, 1.0 - w), rng.range(0.0, 1.0 - h));
        let (u1, v1) = (u0 + w, v0 + h);
        let hits = shaders_stdlib::loop_cap_hits();
        let iv = sh.shade_interval(&shade_input(
            needs,
            plane,
            Interval::new(u0, u1),
            Interval::new(v0, v1),
            DU,
            DU,
            &lights,
        ));
        let af = sh.shade_affine(&shade_input(
            needs,
            plane,
            Affine::from_range(u0, u1),
            Affine::from_range(v0, v1),
            DU,
            DU,
            &lights,
        ));
        // Past the loop cap a result may not enclose every point: it must never be hit
        // (the counter is process-wide, so a hit in any test fails one of them).
        assert_eq!(
            shaders_stdlib::loop_cap_hits(),
            hits,
            "{}: region {k} [{u0}, {u1}] x [{v0}, {v1}] hit the loop cap",
            e.name
        );
        let iv = six(&iv).map(|x| x.bounds());
        let af = six(&af).map(|x| x.bounds());
        for c in 0..6 {
            assert!(
                !iv[c].lo().is_nan()
                    && !iv[c].hi().is_nan()
                    && !af[c].lo().is_nan()
                    && !af[c].hi().is_nan(),
                "{}: region {k}: NaN bounds in channel {c}: {:?} {:?}",
                e.name,
                iv[c],
                af[c]
            );
            if iv[c].width() > 1e-12 && iv[c].width().is_finite() && af[c].width().is_finite() {
                ratios.push(af[c].width() / iv[c].width());
            }
        }
        for _ in 0..points {
            let (u, v) = (rng.range(u0, u1), rng.range(v0, v1));
            let p = six(&sh.shade_f64(&shade_input(needs, plane, u, v, DU, DU, &lights)));
            for c in 0..6 {
                assert!(
                    encloses(iv[c], p[c]),
                    "{}: region {k} [{u0}, {u1}] x [{v0}, {v1}]: interval channel {c} {:?} misses {} at ({u}, {v})",
                    e.name, iv[c], p[c]
                );
                assert!(
                    encloses(af[c], p[c]),
                    "{}: region {k} [{u0}, {u1}] x [{v0}, {v1}]: affine channel {c} {:?} misses {} at ({u}, {v})",
                    e.name, af[c], p[c]
                );
            }
        }
    }
    ratios.sort_by(f64::total_cmp);
    let median = ratios.get(ratios.len() / 2).copied().unwrap_or(f64::NAN);
    eprintln!(
        "{:>10} {:>6}: median AA/IA width ratio {median:.3} over {} channels",
        e.name,
        match sides {
            Sides::Random => "random",
            Sides::Texel => "texel",
        },
        ratios.len()
    );
    median
}

macro_rules! sound {
    ($($test:ident => $name:literal,)*) => {$(
        #[test]
        fn $test() {
            let e = shaders_stdlib::shaders::find($name).expect("registered");
            // Fewer regions in unoptimized builds; CI runs the full counts (--release).
            let k = if cfg!(debug_assertions) { 8 } else { 1 };
            check(e, &Plane::default(), Sides::Random, 200 / k, 16);
            check(e, &Sphere::default(), Sides::Random, 200 / k, 16);
            check(e, &Sphere::default(), Sides::Texel, 1000 / k, 64);
        }
    )*};
}

sound! {
    screen_is_sound => "screen",
    wood_is_sound => "wood",
    bluemarble_is_sound => "bluemarble",
    bump_is_sound => "bump",
    eroded_is_sound => "eroded",
    matte_is_sound => "matte",
    metal_is_sound => "metal",
    plastic_is_sound => "plastic",
    checker_is_sound => "checker",
    brick_is_sound => "brick",
    granite_is_sound => "granite",
    stripes_is_sound => "stripes",
}

#[test]
fn every_registered_shader_has_a_soundness_test() {
    let tested = [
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
    ];
    for e in registry() {
        assert!(tested.contains(&e.name), "{} has no soundness test", e.name);
    }
}
