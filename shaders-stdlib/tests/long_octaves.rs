//! Deep noise octaves on Affine: `fbm` and `turbulence` with thousands of
//! octaves (each octave is one noise evaluation, tens of affine operations:
//! the longest chain here is above 1e5 operations), and with so many
//! doubling octaves that the f32 frequency overflows to infinity.
//!
//! Checked: no panic, no NaN bound, the term count at or below the cap, the
//! documented range (`|fbm| <= amplitude_sum`, `0 <= turbulence <=
//! amplitude_sum`), and containment of the f64 point fbm at a 9 x 9 grid of
//! the input region. Printed (`--nocapture`): affine operations counted, width,
//! time per octave and the ratio of the cost per octave at the longest chain
//! against the middle one (about 1 when linear; not asserted).

use std::time::Instant;

use affine_core::affine::max_terms;
use affine_core::counter::measure;
use affine_core::{Affine, Scalar};
use shaders_stdlib::noise::fractal::{amplitude_sum, fbm, turbulence};

/// The input region: `s` in [0.3, 0.31], `t` in [0.6, 0.61], `z = 0.2`.
const S: (f64, f64) = (0.3, 0.31);
const T: (f64, f64) = (0.6, 0.61);
const Z: f32 = 0.2;

#[derive(Clone, Copy, Debug)]
enum Kind {
    Fbm,
    Turbulence,
}

fn eval<N: shaders_stdlib::noise::Noise>(
    kind: Kind,
    p: &[N; 3],
    octaves: u32,
    lac: f32,
    gain: f32,
) -> N {
    match kind {
        Kind::Fbm => fbm(p, octaves, lac, gain),
        Kind::Turbulence => turbulence(p, octaves, lac, gain),
    }
}

/// Evaluate, check, and return (width, affine ops, seconds).
fn deep(kind: Kind, octaves: u32, lac: f32, gain: f32) -> (f64, u64, f64) {
    let p = [
        Affine::from_range(S.0, S.1),
        Affine::from_range(T.0, T.1),
        Affine::cst(Z),
    ];
    let t0 = Instant::now();
    let (r, counts) = measure(|| eval(kind, &p, octaves, lac, gain));
    let seconds = t0.elapsed().as_secs_f64();
    let what = format!("{kind:?}, {octaves} octaves, lacunarity {lac}, gain {gain}");
    let b = r.bounds();
    assert!(!b.lo().is_nan() && !b.hi().is_nan(), "{what}: {b:?}");
    assert!(r.len() <= max_terms(), "{what}: {} terms", r.len());
    let amp = amplitude_sum(octaves, gain);
    let (lo_bound, hi_bound) = match kind {
        Kind::Fbm => (-amp, amp),
        Kind::Turbulence => (0.0, amp),
    };
    // the enclosure stays within the documented range (up to rounding): the
    // sum of octave ranges, each within gain^i times [-1, 1] (or [0, 1])
    let slack = 1e-9 * (1.0 + amp);
    assert!(
        b.lo() >= lo_bound - slack && b.hi() <= hi_bound + slack,
        "{what}: {b:?} beyond [{lo_bound}, {hi_bound}]"
    );
    for i in 0..=8 {
        for j in 0..=8 {
            let s = S.0 + (S.1 - S.0) * i as f64 / 8.0;
            let t = T.0 + (T.1 - T.0) * j as f64 / 8.0;
            let v: f64 = eval(kind, &[s, t, Z as f64], octaves, lac, gain);
            assert!(
                v.is_nan() || b.contains(v) || (b.lo() - slack <= v && v <= b.hi() + slack),
                "{what}: point value {v:e} at ({s}, {t}) outside {b:?}"
            );
            assert!(
                v.is_nan() || (lo_bound - slack <= v && v <= hi_bound + slack),
                "{what}: point value {v:e} outside the documented range"
            );
        }
    }
    (b.width(), counts.affine_ops, seconds)
}

#[test]
fn thousands_of_slowly_rising_octaves_stay_sound_and_linear() {
    for kind in [Kind::Fbm, Kind::Turbulence] {
        let mut per_octave = Vec::new();
        for octaves in [100, 1_000, 4_000] {
            let (width, ops, secs) = deep(kind, octaves, 1.001, 0.999);
            per_octave.push(secs / octaves as f64);
            println!(
                "long octaves {kind:?}: {octaves} octaves (lacunarity 1.001, gain 0.999): {ops} affine ops, width {width:.4e} (amplitude sum {:.4e}), {:.2} us per octave",
                amplitude_sum(octaves, 0.999),
                secs / octaves as f64 * 1e6
            );
        }
        println!(
            "long octaves {kind:?}: cost per octave at 4000 / at 1000 = {:.2}",
            per_octave[2] / per_octave[1]
        );
    }
}

#[test]
fn doubling_octaves_past_the_f32_frequency_overflow_stay_sound() {
    // freq = 2^k overflows f32 at k = 128: p * inf is no real number, so
    // those octaves contribute their whole (tiny, gain^k) range.
    for kind in [Kind::Fbm, Kind::Turbulence] {
        for octaves in [8, 32, 127, 128, 129, 200] {
            let (width, ops, _) = deep(kind, octaves, 2.0, 0.5);
            println!(
                "long octaves {kind:?}: {octaves} doubling octaves: {ops} affine ops, width {width:.4e}"
            );
        }
    }
}

#[test]
fn gain_one_octaves_grow_the_width_at_most_linearly() {
    // gain 1: every octave adds up to 1 to the range, so the width may grow
    // with the octave count but never beyond 2 * octaves (the documented range).
    for octaves in [10, 100, 1000] {
        let (width, _, _) = deep(Kind::Fbm, octaves, 1.01, 1.0);
        assert!(
            width <= 2.0 * octaves as f64 * (1.0 + 1e-9),
            "{octaves}: {width}"
        );
        println!("long octaves Fbm: {octaves} octaves at gain 1: width {width:.4e}");
    }
}
