//! The noise of patches a few tenths of a cell wide by the merged expansions
//! of their pieces (`noise::split_taylor`): the merged form holds the noise of
//! every point of the patch *at that point's `(s, t)`* (the correlation is what
//! is tested, not only the bounds), on both affine carriers; and its radius is
//! below the patch range's on sphere-like patches.

use affine_core::affine::{Affine, Symbol};
use affine_core::Raa;
use shaders_stdlib::noise::patch::{snoise_patch, Patch};
use shaders_stdlib::noise::split_taylor::{snoise_split_taylor, snoise_split_taylor_sparse};
use shaders_stdlib::noise::taylor::snoise_taylor;
use shaders_stdlib::noise::{Lattice, Noise};

mod common;

use common::{end_biased, Random, XorShift64Star};

const TOL: f64 = 1e-12;

/// A random 3-D patch: centre anywhere in a few cells, tangents of lengths
/// `side_s / 2` and `side_t / 2` cells in random directions, a small
/// uncorrelated radius per axis.
fn random_patch(rng: &mut XorShift64Star, side_s: f64, side_t: f64) -> Patch<3> {
    let c = [0, 1, 2].map(|_| rng.range(-6.0, 6.0));
    let unit = |rng: &mut XorShift64Star| {
        let d = [0, 1, 2].map(|_| rng.range(-1.0, 1.0));
        let n = d.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-9);
        d.map(|x| x / n)
    };
    let a = unit(rng).map(|x| x * side_s / 2.0);
    let b = unit(rng).map(|x| x * side_t / 2.0);
    let r = [0, 1, 2].map(|_| rng.range(0.0, 0.002));
    let lo = core::array::from_fn(|k| c[k] - a[k].abs() - b[k].abs() - r[k] - 1e-9);
    let hi = core::array::from_fn(|k| c[k] + a[k].abs() + b[k].abs() + r[k] + 1e-9);
    Patch { c, a, b, r, lo, hi }
}

/// `(s, t, x)`: `n` random points of the patch (its corners first), the
/// uncorrelated parts at their ends half of the time.
fn samples(rng: &mut XorShift64Star, p: &Patch<3>, n: usize) -> Vec<(f64, f64, [f64; 3])> {
    (0..n)
        .map(|i| {
            let (s, t) = if i < 4 {
                ([-1.0, 1.0][i & 1], [-1.0, 1.0][(i >> 1) & 1])
            } else {
                (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))
            };
            let e = [0, 1, 2].map(|_| end_biased(rng));
            let x = core::array::from_fn(|k| p.c[k] + p.a[k] * s + p.b[k] * t + p.r[k] * e[k]);
            (s, t, x)
        })
        .collect()
}

fn raa_inputs(p: &Patch<3>) -> [Raa; 3] {
    core::array::from_fn(|k| {
        Raa::from_range_u(-1.0, 1.0) * p.a[k]
            + Raa::from_range_v(-1.0, 1.0) * p.b[k]
            + Raa::from_range(p.c[k] - p.r[k], p.c[k] + p.r[k])
    })
}

/// The sparse inputs and their symbols `s`, `t`.
fn affine_inputs(p: &Patch<3>) -> ([Affine; 3], Symbol, Symbol) {
    let (s, t) = (Affine::from_range(-1.0, 1.0), Affine::from_range(-1.0, 1.0));
    let x = core::array::from_fn(|k| {
        &(&(&s * p.a[k]) + &(&t * p.b[k])) + &Affine::from_range(p.c[k] - p.r[k], p.c[k] + p.r[k])
    });
    (x, s.terms()[0].0, t.terms()[0].0)
}

/// The sparse form at `(s, t)`: its value there, and the radius of its other terms.
fn affine_at(f: &Affine, (ss, ts): (Symbol, Symbol), s: f64, t: f64) -> (f64, f64) {
    let (mut v, mut rest) = (f.center(), 0.0);
    for &(sym, c) in f.terms() {
        if sym == ss {
            v += c * s;
        } else if sym == ts {
            v += c * t;
        } else {
            rest += c.abs();
        }
    }
    (v, rest)
}

/// Over random patches of the sides `sides` (each `side x side`, `/ 2` or
/// `/ 4`) on three lattices, `raa` and `sparse` (the construction under test
/// on each carrier, or `None` where it declines) hold the noise of every
/// sampled point at that point's `(s, t)`; returns how many patches each
/// carrier took.
fn holds_at_every_point(
    seed: u64,
    patches: usize,
    sides: [f64; 5],
    raa: impl Fn(&[Raa; 3], &Lattice<3>) -> Option<Raa>,
    sparse: impl Fn(&[Affine; 3], &Lattice<3>) -> Option<Affine>,
) -> [usize; 2] {
    let mut rng = XorShift64Star::new(seed);
    let lats = [
        Lattice::<3>::PLAIN,
        Lattice::periodic([3.0; 3]),
        Lattice::shifted([89; 3]),
    ];
    let mut made = [0usize; 2];
    for n in 0..patches {
        let side = sides[n % 5];
        let patch = random_patch(&mut rng, side, side * [1.0, 0.5, 0.25][n % 3]);
        let lat = lats[n % 3];
        let fixed = raa(&raa_inputs(&patch), &lat);
        let (ax, ss, ts) = affine_inputs(&patch);
        let sparse = sparse(&ax, &lat);
        made[0] += fixed.is_some() as usize;
        made[1] += sparse.is_some() as usize;
        for (s, t, x) in samples(&mut rng, &patch, 150) {
            let v = f64::snoise_on(&x, &lat);
            if let Some(f) = fixed {
                let at = f.center() + f.coeff_u() * s + f.coeff_v() * t;
                assert!(
                    (v - at).abs() <= f.err() + TOL,
                    "patch {n}: {v} at ({s}, {t}) outside {f:?}, {patch:?}"
                );
            }
            if let Some(f) = &sparse {
                let (at, rest) = affine_at(f, (ss, ts), s, t);
                assert!((v - at).abs() <= rest + TOL, "patch {n}: {v} outside {f:?}");
            }
        }
    }
    made
}

#[test]
fn merged_pieces_hold_the_noise_at_every_point_of_the_patch() {
    let made = holds_at_every_point(
        0x5917,
        600,
        [0.2, 0.3, 0.45, 0.6, 0.75],
        snoise_split_taylor,
        snoise_split_taylor_sparse,
    );
    // The split serves most of these patches (the widest need more pieces
    // than `MOST_PIECES` along some axis).
    assert!(made[0] > 400 && made[1] > 400, "{made:?}");
}

/// The single expansion (`snoise_taylor`, whose quadratic term is bounded
/// over the patch as well as over the box) holds the noise of every point of
/// small patches at that point's `(s, t)`, on both carriers (the sparse form's
/// patch from its two heaviest symbols).
#[test]
fn the_expansion_holds_the_noise_at_every_point_of_small_patches() {
    let made = holds_at_every_point(
        0x7a11,
        800,
        [0.01, 0.03, 0.06, 0.1, 0.15],
        snoise_taylor,
        snoise_taylor,
    );
    // Up to a tenth of a cell from the centre the expansion is taken.
    assert!(made[0] > 500 && made[1] > 500, "{made:?}");
}

/// The merged form's mean error term and mean radius over the mean radius of
/// the patch range, on sphere-like patches `side x side / 2`.
fn ratios(side: f64) -> (f64, f64) {
    let mut rng = XorShift64Star::new(0x7a1e);
    let lat = Lattice::<3>::PLAIN;
    let (mut err, mut radius, mut range) = (0.0, 0.0, 0.0);
    for _ in 0..300 {
        let patch = random_patch(&mut rng, side, side / 2.0);
        let Some(f) = snoise_split_taylor(&raa_inputs(&patch), &lat) else {
            continue;
        };
        err += f.err();
        radius += f.radius();
        range += 0.5 * snoise_patch(&patch.lo, &patch.hi, &lat, || patch).width();
    }
    (err / range, radius / range)
}

#[test]
fn merged_pieces_keep_the_correlation_the_patch_range_lacks() {
    // The uncorrelated part (what a sum of octaves adds up, and what a
    // divided difference divides by the step) is a fraction of the range's
    // radius; the whole radius about the range's. Measured (err, radius):
    // 0.25 cells 0.544, 0.960; 0.4 cells 0.533, 0.956; 0.6 cells (the
    // patches 8 x 4 pieces can take) 0.412, 0.778.
    for (side, most_err, most_radius) in [(0.25, 0.62, 1.02), (0.4, 0.62, 1.02), (0.6, 0.5, 0.9)] {
        let (e, r) = ratios(side);
        assert!(
            e < most_err && r < most_radius,
            "side {side}: err / range {e:.3}, radius / range {r:.3}"
        );
    }
}
