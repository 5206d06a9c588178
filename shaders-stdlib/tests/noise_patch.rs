//! The noise of wide patches (`noise::patch`): sound against dense point
//! samples of the patch, for the patch range itself and for the affine and
//! fixed-size noise that use it; and narrower than the patch's box, on
//! sphere-like patches (thin boxes turned every way) a quarter cell to two
//! cells wide.

use affine_core::affine::Affine;
use affine_core::Raa;
use shaders_stdlib::noise::patch::{snoise_patch, Patch, SPLIT_MIN_SIDE};
use shaders_stdlib::noise::range::snoise_box;
use shaders_stdlib::noise::{Lattice, Noise};

mod common;

use common::{end_biased, Random, XorShift64Star};

const TOL: f64 = 1e-12;

/// A random patch in 3-D: centre anywhere in a few cells, the two tangent
/// directions random, their lengths `side / 2` (in cells), plus a small
/// uncorrelated radius per axis.
fn random_patch(rng: &mut XorShift64Star, side: f64) -> Patch<3> {
    let c = [0, 1, 2].map(|_| rng.range(-6.0, 6.0));
    let a = [0, 1, 2].map(|_| rng.range(-1.0, 1.0));
    let b = [0, 1, 2].map(|_| rng.range(-1.0, 1.0));
    let (na, nb) = (
        a.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-9),
        b.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-9),
    );
    let a = a.map(|x| x / na * side / 2.0);
    let b = b.map(|x| x / nb * side / 2.0);
    let r = [0, 1, 2].map(|_| rng.range(0.0, 0.02 * side));
    let lo = core::array::from_fn(|k| c[k] - a[k].abs() - b[k].abs() - r[k] - 1e-9);
    let hi = core::array::from_fn(|k| c[k] + a[k].abs() + b[k].abs() + r[k] + 1e-9);
    Patch { c, a, b, r, lo, hi }
}

/// The point of the patch at `(s, t)` and uncorrelated fractions `e`.
fn at(p: &Patch<3>, s: f64, t: f64, e: [f64; 3]) -> [f64; 3] {
    core::array::from_fn(|k| p.c[k] + p.a[k] * s + p.b[k] * t + p.r[k] * e[k])
}

/// `n` random points of the patch (its corners first), uncorrelated parts at
/// their ends half of the time.
fn samples(rng: &mut XorShift64Star, p: &Patch<3>, n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|i| {
            let (s, t) = if i < 4 {
                (
                    if i & 1 == 1 { 1.0 } else { -1.0 },
                    if i & 2 == 2 { 1.0 } else { -1.0 },
                )
            } else {
                (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))
            };
            let e = [0, 1, 2].map(|_| end_biased(rng));
            at(p, s, t, e)
        })
        .collect()
}

/// The patch as sparse affine inputs: symbols `s`, `t` and one per axis for
/// the uncorrelated part.
fn affine_inputs(p: &Patch<3>) -> [Affine; 3] {
    let (s, t) = (Affine::from_range(-1.0, 1.0), Affine::from_range(-1.0, 1.0));
    core::array::from_fn(|k| {
        &(&(&s * p.a[k]) + &(&t * p.b[k])) + &Affine::from_range(p.c[k] - p.r[k], p.c[k] + p.r[k])
    })
}

/// The patch as fixed-size inputs: slots `u`, `v` and the error term.
fn raa_inputs(p: &Patch<3>) -> [Raa; 3] {
    core::array::from_fn(|k| {
        Raa::from_range_u(-1.0, 1.0) * p.a[k]
            + Raa::from_range_v(-1.0, 1.0) * p.b[k]
            + Raa::from_range(p.c[k] - p.r[k], p.c[k] + p.r[k])
    })
}

#[test]
fn patch_range_holds_every_sample() {
    let mut rng = XorShift64Star::new(0x9a7c);
    let lats = [
        Lattice::<3>::PLAIN,
        Lattice::periodic([2.0; 3]),
        Lattice::shifted([173; 3]),
    ];
    for n in 0..300 {
        let side = [0.05, 0.3, 0.7, 1.5, 3.0][n % 5];
        let patch = random_patch(&mut rng, side);
        let lat = lats[n % 3];
        let range = snoise_patch(&patch.lo, &patch.hi, &lat, || patch);
        assert!(range.lo.is_finite() && range.hi.is_finite() && range.lo <= range.hi);
        for x in samples(&mut rng, &patch, 200) {
            let v = f64::snoise_on(&x, &lat);
            assert!(
                range.lo - TOL <= v && v <= range.hi + TOL,
                "patch {n} (side {side}): {v} at {x:?} outside {range:?}, {patch:?}"
            );
        }
    }
}

#[test]
fn affine_and_raa_noise_of_wide_patches_hold_every_sample() {
    let mut rng = XorShift64Star::new(0x51de);
    let lat = Lattice::<3>::PLAIN;
    for n in 0..200 {
        let side = [0.3, 0.7, 1.5, 3.0][n % 4];
        let patch = random_patch(&mut rng, side);
        let af = Affine::snoise_on(&affine_inputs(&patch), &lat).bounds();
        let ra = Raa::snoise_on(&raa_inputs(&patch), &lat).bounds();
        for x in samples(&mut rng, &patch, 200) {
            let v = f64::snoise_on(&x, &lat);
            assert!(
                af.lo() - TOL <= v && v <= af.hi() + TOL,
                "patch {n}: {v} outside affine {af:?}"
            );
            assert!(
                ra.lo() - TOL <= v && v <= ra.hi() + TOL,
                "patch {n}: {v} outside raa {ra:?}"
            );
        }
    }
}

#[test]
fn the_builders_read_the_forms_back() {
    let mut rng = XorShift64Star::new(0xb11d);
    let patch = random_patch(&mut rng, 1.0);
    for built in [
        Patch::of_affine(&affine_inputs(&patch)),
        Patch::of_raa(&raa_inputs(&patch)),
    ] {
        for k in 0..3 {
            // The two largest symbols may come in either order.
            let (a, b) = if (built.a[k] - patch.a[k]).abs() < 1e-12 {
                (built.a[k], built.b[k])
            } else {
                (built.b[k], built.a[k])
            };
            assert!((a - patch.a[k]).abs() < 1e-12 && (b - patch.b[k]).abs() < 1e-12);
            assert!((built.c[k] - patch.c[k]).abs() < 1e-12);
            assert!(built.r[k] >= patch.r[k] - 1e-15 && built.r[k] < patch.r[k] + 1e-9);
        }
    }
}

/// Mean width of the patch range over the mean width of its box's range.
fn width_ratio(side: f64, seed: u64) -> f64 {
    let mut rng = XorShift64Star::new(seed);
    let lat = Lattice::<3>::PLAIN;
    let (mut split, mut whole) = (0.0, 0.0);
    for _ in 0..200 {
        let patch = random_patch(&mut rng, side);
        split += snoise_patch(&patch.lo, &patch.hi, &lat, || patch).width();
        whole += snoise_box(&patch.lo, &patch.hi, &lat).width();
    }
    split / whole
}

#[test]
fn wide_patches_are_narrower_than_their_boxes() {
    // Measured (random orientations, 200 patches each): 0.676 at 0.3 cells,
    // 0.755 at 0.5, 0.893 at 0.75, 0.970 at 1; at 2 cells each quarter still
    // spans about a cell per axis and both are the full range (1.000).
    for (side, most) in [
        (0.3, 0.75),
        (0.5, 0.85),
        (0.75, 0.95),
        (1.0, 0.99),
        (2.0, 1.0 + 1e-12),
    ] {
        assert!(side > SPLIT_MIN_SIDE);
        let r = width_ratio(side, 0x7e57);
        assert!(r < most, "side {side}: patch / box width {r:.3}");
    }
    // Narrow patches are left to the box.
    assert_eq!(width_ratio(0.1, 0x7e57), 1.0);
}
