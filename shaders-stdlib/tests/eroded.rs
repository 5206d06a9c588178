//! The stdlib's eroded shader (`src/shaders/eroded.rs`, the paper's figure 7): its
//! `scale` parameter (the first octave's noise frequency) leaves the Companion's
//! shader unchanged at its default and changes it when set.

mod common;

use common::*;
use shaders_stdlib::shaders::eroded::{Eroded, ErodedGrad};
use shaders_stdlib::{shader, Lights, Raa, Shader};

shader! {
    /// The shader as it was before `scale` was a parameter: the Companion's literal
    /// first size 4 (the source of `src/shaders/eroded.rs` otherwise).
    surface eroded_literal(Ks: f32 = 0.4, Ka: f32 = 0.1, Km: f32 = 0.3, roughness: f32 = 0.25) {
        let W = transform("object", P);
        let mut size = 4.0;
        let mut magnitude = 0.0;
        for i in 0..6 {
            magnitude = magnitude + 4.0 * abs(0.5 - noise(W * size)) / size;
            size = size * 2.0;
        }
        magnitude = magnitude * magnitude * magnitude * Km;
        let Nn = calculatenormal(P - magnitude * normalize(N));
        let Nf = faceforward(normalize(Nn), I);
        let V = -normalize(I);
        Oi = smoothstep(0.0001, 0.003, magnitude);
        Ci = Oi * Cs * (Ka * ambient() + Ks * specular(Nf, V, roughness));
    }
}

/// The bits of every channel of a point sample.
fn point_bits<Sh: Shader>(sh: &Sh, u: f64, v: f64) -> Vec<u64> {
    channels(&point(sh, u, v, &Lights::default()))
        .map(f64::to_bits)
        .to_vec()
}

/// The bits of every channel's bounds over a region, as intervals, affine forms
/// and fixed-size affine forms.
fn region_bits<Sh: Shader>(sh: &Sh, r: Region) -> Vec<u64> {
    let lights = Lights::default();
    let mut bits = Vec::new();
    for c in channels(&interval(sh, r, &lights)) {
        bits.extend([c.lo().to_bits(), c.hi().to_bits()]);
    }
    for c in channels(&affine(sh, r, &lights)) {
        let b = c.bounds();
        bits.extend([b.lo().to_bits(), b.hi().to_bits()]);
    }
    let raa = shaders_stdlib::shade(
        sh,
        &shaders_stdlib::Plane::default(),
        Raa::from_range_u(r.u[0], r.u[1]),
        Raa::from_range_v(r.v[0], r.v[1]),
        DU,
        DV,
        &lights,
    );
    for c in channels(&raa) {
        let b = c.bounds();
        bits.extend([b.lo().to_bits(), b.hi().to_bits()]);
    }
    bits
}

#[test]
fn the_default_scale_is_the_companions_literal_bit_for_bit() {
    assert_eq!(Eroded::default().scale, 4.0);
    assert_eq!(ErodedGrad::default().scale, 4.0);
    let (sh, old) = (Eroded::default(), ErodedLiteral::default());
    let mut rng = XorShift64Star::new(17);
    for _ in 0..200 {
        let (u, v) = (rng.next_f64(), rng.next_f64());
        assert_eq!(
            point_bits(&sh, u, v),
            point_bits(&old, u, v),
            "at ({u}, {v})"
        );
        let f = |x: f64| x as f32;
        let lights = Lights::default();
        let plane = shaders_stdlib::Plane::default();
        let a = shaders_stdlib::shade(&sh, &plane, f(u), f(v), DU, DV, &lights);
        let b = shaders_stdlib::shade(&old, &plane, f(u), f(v), DU, DV, &lights);
        assert_eq!(a, b, "f32 at ({u}, {v})");
    }
    for _ in 0..40 {
        let r = Region::random(&mut rng, 0.01);
        assert_eq!(region_bits(&sh, r), region_bits(&old, r), "over {r:?}");
    }
}

#[test]
fn another_scale_changes_the_output() {
    let (four, two) = (
        Eroded::default(),
        Eroded {
            scale: 2.0,
            ..Eroded::default()
        },
    );
    let mut rng = XorShift64Star::new(18);
    let points: Vec<(f64, f64)> = (0..50).map(|_| (rng.next_f64(), rng.next_f64())).collect();
    let differ = points
        .iter()
        .filter(|&&(u, v)| point_bits(&four, u, v) != point_bits(&two, u, v))
        .count();
    // Half the first octave's frequency moves every noise octave: the opacity and
    // colour change almost everywhere (where both are fully eroded they can agree).
    assert!(differ >= 40, "{differ} of 50 points differ");
}
