//! Noise on the derivative carriers.
//!
//! - [`Deriv<S>`]: the triple `(f, f at u+du, f at v+dv)` is three evaluations
//!   of the same expression, so the noise applies to each component.
//! - [`Grad<S>`]: `(f, df/du, df/dv)`; the chain rule with the noise gradient
//!   over `S` ([`NoiseGradient`]): `d snoise(p)/du = sum_k d snoise/dp_k * dp_k/du`.
//!   Over a range type each factor encloses its true value over the range, so
//!   the sums enclose the true partials. `cellnoise` is piecewise constant:
//!   zero partials (the jumps are ignored, as for `floor`).

use affine_core::{Deriv, Grad};

use super::perlin::Lattice;
use super::{Noise, NoiseGradient};

fn parts<S: Clone, const D: usize>(p: &[Deriv<S>; D]) -> [[S; D]; 3] {
    [
        core::array::from_fn(|k| p[k].f.clone()),
        core::array::from_fn(|k| p[k].fu.clone()),
        core::array::from_fn(|k| p[k].fv.clone()),
    ]
}

impl<S: Noise> Noise for Deriv<S> {
    fn snoise_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> Self {
        let [f, fu, fv] = parts(p);
        Deriv::new(
            S::snoise_on(&f, lattice),
            S::snoise_on(&fu, lattice),
            S::snoise_on(&fv, lattice),
        )
    }
    fn cellnoise_on<const D: usize>(p: &[Self; D]) -> Self {
        let [f, fu, fv] = parts(p);
        Deriv::new(
            S::cellnoise_on(&f),
            S::cellnoise_on(&fu),
            S::cellnoise_on(&fv),
        )
    }
}

impl<S: NoiseGradient> NoiseGradient for Deriv<S> {
    fn snoise_grad_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> (Self, [Self; D]) {
        let [f, fu, fv] = parts(p);
        let (a, ga) = S::snoise_grad_on(&f, lattice);
        let (b, gb) = S::snoise_grad_on(&fu, lattice);
        let (c, gc) = S::snoise_grad_on(&fv, lattice);
        (
            Deriv::new(a, b, c),
            core::array::from_fn(|k| Deriv::new(ga[k].clone(), gb[k].clone(), gc[k].clone())),
        )
    }
}

impl<S: NoiseGradient> Noise for Grad<S> {
    fn snoise_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> Self {
        let f: [S; D] = core::array::from_fn(|k| p[k].f.clone());
        let (v, g) = S::snoise_grad_on(&f, lattice);
        let mut du = g[0].clone() * p[0].du.clone();
        let mut dv = g[0].clone() * p[0].dv.clone();
        for k in 1..D {
            du = du + g[k].clone() * p[k].du.clone();
            dv = dv + g[k].clone() * p[k].dv.clone();
        }
        Grad::new(v, du, dv)
    }
    fn cellnoise_on<const D: usize>(p: &[Self; D]) -> Self {
        let f: [S; D] = core::array::from_fn(|k| p[k].f.clone());
        Grad::constant(S::cellnoise_on(&f))
    }
}
