//! `f32` and `f64` point noise: the formula of [`perlin`](super::perlin)
//! scaled by `1 / B_D` ([`bound`](super::bound)).
//!
//! `snoise` is clamped to `[-1, 1]`: the proved bound leaves room for the
//! float rounding of the formula in f64; the clamp only matters for f32, whose
//! rounding could otherwise step a hair past the bound. NaN stays NaN.
//! Coordinates beyond `2^63` saturate in the cell index (noise there is 0 on
//! integer axes anyway: every such float is an integer).

use super::bound::{INV_BOUND, INV_BOUND_F32};
use super::cellnoise::cell_value;
use super::perlin::{raw_grad_point, raw_point, Lattice, PointFloat};
use super::{Noise, NoiseGradient};

macro_rules! point_noise {
    ($t:ty, $inv:ident) => {
        impl Noise for $t {
            #[inline]
            fn snoise_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> Self {
                (raw_point(p, lattice) * $inv[D - 1]).clamp(-1.0, 1.0)
            }
            #[inline]
            fn cellnoise_on<const D: usize>(p: &[Self; D]) -> Self {
                let mut i = [0i64; D];
                for k in 0..D {
                    if p[k].is_nan() {
                        return <$t>::NAN;
                    }
                    i[k] = p[k].cell_();
                }
                cell_value(&i) as $t
            }
        }

        impl NoiseGradient for $t {
            #[inline]
            fn snoise_grad_on<const D: usize>(
                p: &[Self; D],
                lattice: &Lattice<D>,
            ) -> (Self, [Self; D]) {
                let (v, mut g) = raw_grad_point(p, lattice);
                for gk in g.iter_mut() {
                    *gk *= $inv[D - 1];
                }
                ((v * $inv[D - 1]).clamp(-1.0, 1.0), g)
            }
        }
    };
}

point_noise!(f32, INV_BOUND_F32);
point_noise!(f64, INV_BOUND);
