//! RenderMan noise over every number type: gradient noise (`noise`, `snoise`,
//! vector noise), `cellnoise`, periodic `pnoise`, and the fractal sums
//! `turbulence` / `fbm`.
//!
//! # The functions
//! | function | range | what |
//! |---|---|---|
//! | [`Noise::noise3`] (and 1-, 2-, 4-D) | `[0, 1]` | Perlin's improved gradient noise, `0.5 (1 + n / B_D)` |
//! | [`Noise::snoise3`] (and 1-, 2-, 4-D) | `[-1, 1]` | the signed noise `n / B_D` |
//! | [`Noise::vnoise3`] | `[0, 1]^3` | three decorrelated channels (lattice shifted per channel) |
//! | [`Noise::cellnoise3`] | `[0, 1)` | one pseudo-random value per integer cell |
//! | [`Noise::pnoise3`] | `[0, 1]` | noise periodic with integer periods per axis |
//! | [`fractal::turbulence3`], [`fractal::fbm3`] | | sums over octaves with lacunarity and gain |
//!
//! `B_D` is a *proved* bound of the raw noise (see [`bound`]): `B = 1/2, 1,
//! 1.0364, 1.545` for `D = 1..4`, so no value can leave `[0, 1]`, and the range
//! is well used: dense sampling reaches 100 %, 98 %, 97 % and 70 % of the
//! bound in 1-, 2-, 3- and 4-D (in 4-D no cell of the permutation realises
//! the worst gradient assignment).
//!
//! # Speed
//! The point path is Perlin's formula with the hash chain shared between
//! corners and branch-free gradient dot products; on f32 it runs at about
//! 25-30 ns per 3-D point, 5-6 times faster than the `noise` crate's `Perlin`
//! (`benches/noise.rs`).
//!
//! # Over ranges (the paper's section 3.2, and beyond)
//! The [`Interval`] and [`Affine`] implementations enclose the noise of every
//! point of their input's range; see [`range`] for intervals and [`affine`]
//! for affine forms (including the cross-cell affine noise that keeps the
//! correlation with the input symbols, with its measured gain), and
//! [`taylor`] for texel-sized boxes: the second-order expansion about the box
//! centre with a proved third-derivative remainder, which the fixed-size form
//! [`Raa`](affine_core::Raa) takes alone on small boxes ([`raa`]). Past the
//! expansion's reach (a tenth of a cell), [`split_taylor`] splits the texel's
//! patch into pieces small enough for it and merges their expansions into one
//! form that keeps the correlation with the texel's parameters. Past a
//! quarter cell, where the correlated forms stop paying, [`patch`] takes the
//! interval range over the texel's patch split into quarters rather than
//! over its whole bounding box.
//!
//! # Derivatives
//! [`Deriv<S>`] applies the noise to each of its three evaluations.
//! [`Grad<S>`] needs the noise gradient over `S`, the [`NoiseGradient`] trait
//! (implemented for `f32`, `f64`, [`Interval`], [`Affine`] and `Deriv<S>`), and
//! applies the chain rule. (`Grad<Grad<S>>` would need the Hessian; it is not
//! provided.)
//!
//! ```
//! use shaders_stdlib::noise::Noise;
//! use affine_core::{Interval, Scalar, Vec3};
//! let p = Vec3::new(0.3f32, 1.7, -2.2);
//! let n = f32::noise3(&p);
//! assert!((0.0..=1.0).contains(&n));
//! // Over a box: an enclosure of every value inside.
//! let b = Vec3::new(Interval::new(0.3, 0.31), Interval::new(1.7, 1.71), Interval::new(-2.2, -2.19));
//! let e = Interval::noise3(&b);
//! assert!(e.contains(f64::noise3(&Vec3::new(0.305, 1.705, -2.195))));
//! ```
//!
//! [`Interval`]: affine_core::Interval
//! [`Affine`]: affine_core::Affine
//! [`Deriv<S>`]: affine_core::Deriv
//! [`Grad<S>`]: affine_core::Grad

// Per-axis data lives in parallel fixed-size arrays (`[f64; D]`, `[R; D]`,
// `[Affine; D]`); index loops over `0..D` read more clearly than zips of three.
#![allow(clippy::needless_range_loop)]

use affine_core::{Scalar, Vec3};

pub mod affine;
pub mod bound;
mod carriers;
pub mod cell;
pub mod cellnoise;
pub mod fractal;
pub mod local;
pub mod patch;
pub mod periodic;
pub mod perlin;
mod point;
pub mod raa;
pub mod range;
pub mod rig;
pub mod split_taylor;
mod symmetric;
pub mod taylor;

pub use perlin::Lattice;

/// The lattice shifts of the three channels of vector noise. Channel 0 is the
/// plain noise; channels 1 and 2 read the noise at `p + shift`, integer shifts
/// that land on unrelated parts of the permutation table (decorrelation is
/// tested), and that cost nothing over a range (no rounding, same cells).
pub const VECTOR_SHIFTS: [[i64; 4]; 3] = [[0, 0, 0, 0], [89, 137, 201, 59], [173, 43, 67, 229]];

fn shift<const D: usize>(ch: usize) -> Lattice<D> {
    let mut s = [0i64; D];
    s.copy_from_slice(&VECTOR_SHIFTS[ch][..D]);
    Lattice::shifted(s)
}

/// Noise over a number type: the per-type entry points, and the RenderMan
/// functions built on them.
///
/// Implementors provide [`Noise::snoise_on`] and [`Noise::cellnoise_on`]; the
/// rest are provided. Every implementation encloses (range types) or equals
/// (points) the same real function.
pub trait Noise: Scalar {
    /// The signed noise `n / B_D` in `[-1, 1]` at `p` (`D` = 1 to 4) on the
    /// given lattice (shift and period).
    fn snoise_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> Self;

    /// The cell noise of the integer cell holding `p`, in `[0, 1)`.
    fn cellnoise_on<const D: usize>(p: &[Self; D]) -> Self;

    /// `0.5 (1 + snoise)` on the given lattice, in `[0, 1]`.
    #[inline]
    fn noise_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> Self {
        Self::snoise_on(p, lattice).mul_f32(0.5).add_f32(0.5)
    }

    /// 1-D noise in `[0, 1]`.
    #[inline]
    fn noise1(x: &Self) -> Self {
        Self::noise_on(core::array::from_ref(x), &Lattice::PLAIN)
    }
    /// 2-D noise in `[0, 1]`.
    #[inline]
    fn noise2(x: &Self, y: &Self) -> Self {
        Self::noise_on(&[x.clone(), y.clone()], &Lattice::PLAIN)
    }
    /// 3-D noise of a point, in `[0, 1]`.
    #[inline]
    fn noise3(p: &Vec3<Self>) -> Self {
        Self::noise_on(&[p.x.clone(), p.y.clone(), p.z.clone()], &Lattice::PLAIN)
    }
    /// 4-D noise of a point and a float (RenderMan's `noise(point, float)`), in `[0, 1]`.
    #[inline]
    fn noise4(p: &Vec3<Self>, w: &Self) -> Self {
        Self::noise_on(
            &[p.x.clone(), p.y.clone(), p.z.clone(), w.clone()],
            &Lattice::PLAIN,
        )
    }

    /// 1-D signed noise in `[-1, 1]`.
    #[inline]
    fn snoise1(x: &Self) -> Self {
        Self::snoise_on(core::array::from_ref(x), &Lattice::PLAIN)
    }
    /// 2-D signed noise in `[-1, 1]`.
    #[inline]
    fn snoise2(x: &Self, y: &Self) -> Self {
        Self::snoise_on(&[x.clone(), y.clone()], &Lattice::PLAIN)
    }
    /// 3-D signed noise in `[-1, 1]`.
    #[inline]
    fn snoise3(p: &Vec3<Self>) -> Self {
        Self::snoise_on(&[p.x.clone(), p.y.clone(), p.z.clone()], &Lattice::PLAIN)
    }
    /// 4-D signed noise in `[-1, 1]`.
    #[inline]
    fn snoise4(p: &Vec3<Self>, w: &Self) -> Self {
        Self::snoise_on(
            &[p.x.clone(), p.y.clone(), p.z.clone(), w.clone()],
            &Lattice::PLAIN,
        )
    }

    /// Vector-valued noise of a point (RenderMan's `vector noise(point)`): three
    /// decorrelated channels in `[0, 1]`, channel `c` being the noise at
    /// `p + VECTOR_SHIFTS[c]`.
    #[inline]
    fn vnoise3(p: &Vec3<Self>) -> Vec3<Self> {
        let a = [p.x.clone(), p.y.clone(), p.z.clone()];
        Vec3::new(
            Self::noise_on(&a, &shift(0)),
            Self::noise_on(&a, &shift(1)),
            Self::noise_on(&a, &shift(2)),
        )
    }
    /// Vector-valued signed noise of a point, three channels in `[-1, 1]`.
    #[inline]
    fn vsnoise3(p: &Vec3<Self>) -> Vec3<Self> {
        let a = [p.x.clone(), p.y.clone(), p.z.clone()];
        Vec3::new(
            Self::snoise_on(&a, &shift(0)),
            Self::snoise_on(&a, &shift(1)),
            Self::snoise_on(&a, &shift(2)),
        )
    }
    /// Vector-valued noise of a float (`vector noise(float)`), in `[0, 1]^3`.
    #[inline]
    fn vnoise1(x: &Self) -> Vec3<Self> {
        let a = [x.clone()];
        Vec3::new(
            Self::noise_on(&a, &shift(0)),
            Self::noise_on(&a, &shift(1)),
            Self::noise_on(&a, &shift(2)),
        )
    }
    /// Vector-valued noise of a point and a float (`vector noise(point, float)`).
    #[inline]
    fn vnoise4(p: &Vec3<Self>, w: &Self) -> Vec3<Self> {
        let a = [p.x.clone(), p.y.clone(), p.z.clone(), w.clone()];
        Vec3::new(
            Self::noise_on(&a, &shift(0)),
            Self::noise_on(&a, &shift(1)),
            Self::noise_on(&a, &shift(2)),
        )
    }

    /// 1-D cell noise in `[0, 1)`.
    #[inline]
    fn cellnoise1(x: &Self) -> Self {
        Self::cellnoise_on(core::array::from_ref(x))
    }
    /// 2-D cell noise in `[0, 1)`.
    #[inline]
    fn cellnoise2(x: &Self, y: &Self) -> Self {
        Self::cellnoise_on(&[x.clone(), y.clone()])
    }
    /// 3-D cell noise in `[0, 1)`: constant on each unit cube `[i, i+1)^3`.
    #[inline]
    fn cellnoise3(p: &Vec3<Self>) -> Self {
        Self::cellnoise_on(&[p.x.clone(), p.y.clone(), p.z.clone()])
    }
    /// 4-D cell noise in `[0, 1)`.
    #[inline]
    fn cellnoise4(p: &Vec3<Self>, w: &Self) -> Self {
        Self::cellnoise_on(&[p.x.clone(), p.y.clone(), p.z.clone(), w.clone()])
    }

    /// 1-D periodic noise in `[0, 1]`: `pnoise1(x + period) = pnoise1(x)`
    /// (period rounded to an integer `>= 1`, as RenderMan requires integers).
    #[inline]
    fn pnoise1(x: &Self, period: f32) -> Self {
        Self::noise_on(core::array::from_ref(x), &Lattice::periodic([period]))
    }
    /// 2-D periodic noise in `[0, 1]`.
    #[inline]
    fn pnoise2(x: &Self, y: &Self, px: f32, py: f32) -> Self {
        Self::noise_on(&[x.clone(), y.clone()], &Lattice::periodic([px, py]))
    }
    /// 3-D periodic noise in `[0, 1]`, with one period per axis.
    #[inline]
    fn pnoise3(p: &Vec3<Self>, period: [f32; 3]) -> Self {
        Self::noise_on(
            &[p.x.clone(), p.y.clone(), p.z.clone()],
            &Lattice::periodic(period),
        )
    }
    /// 4-D periodic noise in `[0, 1]`.
    #[inline]
    fn pnoise4(p: &Vec3<Self>, w: &Self, period: [f32; 4]) -> Self {
        Self::noise_on(
            &[p.x.clone(), p.y.clone(), p.z.clone(), w.clone()],
            &Lattice::periodic(period),
        )
    }
    /// 3-D periodic signed noise in `[-1, 1]`.
    #[inline]
    fn psnoise3(p: &Vec3<Self>, period: [f32; 3]) -> Self {
        Self::snoise_on(
            &[p.x.clone(), p.y.clone(), p.z.clone()],
            &Lattice::periodic(period),
        )
    }
}

/// The noise gradient over a number type: what [`Grad`](affine_core::Grad)
/// needs for the chain rule.
pub trait NoiseGradient: Noise {
    /// The signed noise and its gradient `d snoise / d p_k`. For range types
    /// the value encloses `snoise` and each component encloses the partial
    /// over the whole input range.
    fn snoise_grad_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> (Self, [Self; D]);
}
