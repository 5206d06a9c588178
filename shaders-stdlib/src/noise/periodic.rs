//! Periodic noise (`pnoise`): the gradient noise with the lattice wrapped.
//!
//! RenderMan's `pnoise(p, period)` repeats with the given (integer) period on
//! each axis. The lattice coordinate of every corner is reduced modulo the
//! period before hashing ([`Lattice::periodic`]), so the cell `i` and the cell
//! `i + period` see the same gradients, and `pnoise(p + period) = pnoise(p)`
//! exactly wherever `p + period` is computed exactly. Periods are rounded to
//! integers `>= 1` (a period of 1 gives the same gradients at every corner). The
//! wrapped noise is still continuous and C2 (neighbouring cells share their
//! corners' gradients), so the range versions and the cross-cell affine noise
//! apply unchanged.
//!
//! These free functions are the generic forms of the
//! [`Noise::pnoise1`] family, for any dimension.

use super::perlin::Lattice;
use super::Noise;

/// Periodic noise in `[0, 1]` at `p` with one period per axis.
///
/// ```
/// use shaders_stdlib::noise::periodic::pnoise;
/// let a: f64 = pnoise(&[0.3, 0.7], [4.0, 3.0]);
/// let b: f64 = pnoise(&[4.3, 3.7 - 3.0], [4.0, 3.0]);
/// assert!((a - b).abs() < 1e-12);
/// ```
#[inline]
pub fn pnoise<S: Noise, const D: usize>(p: &[S; D], period: [f32; D]) -> S {
    S::noise_on(p, &Lattice::periodic(period))
}

/// Periodic signed noise in `[-1, 1]`.
#[inline]
pub fn psnoise<S: Noise, const D: usize>(p: &[S; D], period: [f32; D]) -> S {
    S::snoise_on(p, &Lattice::periodic(period))
}
