//! Fractal sums of noise over octaves: `fbm` and `turbulence`.
//!
//! With `octaves` terms, frequency `lacunarity^i` and amplitude `gain^i`:
//!
//! ```text
//! fbm(p)        = sum_{i < octaves} gain^i *  snoise(p * lacunarity^i)
//! turbulence(p) = sum_{i < octaves} gain^i * |snoise(p * lacunarity^i)|
//! ```
//!
//! With `lacunarity = 2`, `gain = 1/2` this is the RenderMan Companion's
//! `turbulence` (`sum abs(snoise(P*f))/f`, `f = 1, 2, 4, ...`). The bounds follow
//! from `|snoise| <= 1`: `|fbm| <= sum gain^i` and `0 <= turbulence <= sum gain^i`
//! ([`amplitude_sum`]). Everything is written with `S`'s own operations, so it
//! runs on every [`Noise`] type; over ranges each octave is one noise
//! evaluation (its own cell split) and `|.|` is `S`'s `abs`.

use affine_core::Vec3;

use super::perlin::Lattice;
use super::Noise;

/// `sum_{i < octaves} gain^i`, the bound of `|fbm|` and of `turbulence`.
pub fn amplitude_sum(octaves: u32, gain: f32) -> f64 {
    (0..octaves)
        .map(|i| (gain as f64).abs().powi(i as i32))
        .sum()
}

#[inline]
fn octave<S: Noise, const D: usize>(p: &[S; D], freq: f32) -> S {
    let q: [S; D] = core::array::from_fn(|k| {
        if freq == 1.0 {
            p[k].clone()
        } else {
            p[k].mul_f32(freq)
        }
    });
    S::snoise_on(&q, &Lattice::PLAIN)
}

/// Fractional Brownian motion: the sum of signed noise over octaves.
///
/// ```
/// use shaders_stdlib::noise::fractal::{amplitude_sum, fbm};
/// let v: f64 = fbm(&[0.3, 0.4, 0.5], 6, 2.0, 0.5);
/// assert!(v.abs() <= amplitude_sum(6, 0.5));
/// ```
pub fn fbm<S: Noise, const D: usize>(p: &[S; D], octaves: u32, lacunarity: f32, gain: f32) -> S {
    let mut sum = S::cst(0.0);
    let (mut amp, mut freq) = (1.0f32, 1.0f32);
    for _ in 0..octaves {
        let n = octave(p, freq);
        sum = sum + if amp == 1.0 { n } else { n.mul_f32(amp) };
        amp *= gain;
        freq *= lacunarity;
    }
    sum
}

/// Turbulence: the sum of `|snoise|` over octaves, in `[0, amplitude_sum]`.
pub fn turbulence<S: Noise, const D: usize>(
    p: &[S; D],
    octaves: u32,
    lacunarity: f32,
    gain: f32,
) -> S {
    let mut sum = S::cst(0.0);
    let (mut amp, mut freq) = (1.0f32, 1.0f32);
    for _ in 0..octaves {
        let n = octave(p, freq).abs();
        sum = sum + if amp == 1.0 { n } else { n.mul_f32(amp) };
        amp *= gain;
        freq *= lacunarity;
    }
    sum
}

/// [`fbm`] of a point.
#[inline]
pub fn fbm3<S: Noise>(p: &Vec3<S>, octaves: u32, lacunarity: f32, gain: f32) -> S {
    fbm(
        &[p.x.clone(), p.y.clone(), p.z.clone()],
        octaves,
        lacunarity,
        gain,
    )
}

/// [`turbulence`] of a point.
#[inline]
pub fn turbulence3<S: Noise>(p: &Vec3<S>, octaves: u32, lacunarity: f32, gain: f32) -> S {
    turbulence(
        &[p.x.clone(), p.y.clone(), p.z.clone()],
        octaves,
        lacunarity,
        gain,
    )
}
