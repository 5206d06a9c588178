//! Noise over the fixed-size form [`Raa`]: the constructions of the sparse
//! form's noise ([`super::affine`]), with the uncorrelated part measured by
//! the error term.
//!
//! - on boxes of radius up to [`TAYLOR_ALONE`] (texel-sized inputs), the
//!   second-order Taylor expansion about the box centre alone
//!   ([`super::taylor`]): one point evaluation of value, gradient and
//!   Hessian, measured no wider than the constructions below and several
//!   times cheaper; up to [`TAYLOR_RADIUS_MAX`](super::taylor::TAYLOR_RADIUS_MAX)
//!   it is one more candidate; past it, the expansions of the patch's
//!   pieces merged into one form ([`super::split_taylor`]), taken at once
//!   when its error term is below the floor described below, and otherwise
//!   set only against the cells' polynomials below and the hull of the
//!   pieces' bounds (neither the mean-value form nor the patch's box ranges
//!   is tried then);
//! - inside one lattice cell per axis, and across two: each touched cell's
//!   polynomial evaluated with affine operations on the unclamped input
//!   (the same generic formula as the sparse form), the cells' forms merged
//!   by [`Raa::join`];
//! - the cross-cell mean-value form `n(c) + sum_k m_k (x_k - c_k) +- sum_k
//!   rad(J_k) r_k` with `J` the interval gradient over the box (see
//!   [`super::affine`]), built from `Raa` operations, so its rounding is
//!   that of the carrier;
//! - the interval range of the box, uncorrelated.
//!
//! The choice keeps the candidate with the smallest error term (what
//! survives in a divided difference), then the smallest radius, and skips
//! the interval evaluation when a candidate's error term is already below
//! half the spread of a few point values (no enclosure can beat it there).

use affine_core::round::{add_up, mul_up, sub_up};
use affine_core::{Decoration, Interval, Raa};

use super::affine::{
    boxed, formula_grad_in_cell, formula_in_cell_faded, spread_lower_bound, AxisLocals,
};
use super::bound::INV_BOUND;
use super::cell::{box_cells, counts, for_each_cell, local};
use super::cellnoise::CELL_MAX;
use super::patch::{snoise_patch, Patch};
use super::perlin::{raw_in_cell, Lattice};
use super::range::{cellnoise_box, raw_grad_box};
use super::rig::R;
use super::split_taylor::snoise_split_taylor_raa;
use super::taylor::{box_radius, snoise_taylor_in, TAYLOR_ALONE};
use super::{Noise, NoiseGradient};

fn from_r(r: R, dec: Decoration) -> Raa {
    Raa::from_interval(Interval::new(r.lo, r.hi).with_decoration(dec))
}

fn full(dec: Decoration) -> Raa {
    from_r(R::new(-1.0, 1.0), dec)
}

/// The candidate with the smaller error term, then the smaller radius.
fn better(a: Raa, b: Raa) -> Raa {
    let key = |x: &Raa| (x.err(), x.radius());
    if key(&b) < key(&a) {
        b
    } else {
        a
    }
}

/// `p - i` per axis: the local coordinates in cell `i`.
fn local_coords<const D: usize>(p: &[Raa; D], i: &[i64; D]) -> [Raa; D] {
    core::array::from_fn(|k| p[k] - i[k] as f64)
}

/// The cross-cell mean-value form (see the module docs).
pub fn snoise_mean_value<const D: usize>(p: &[Raa; D], lattice: &Lattice<D>) -> Raa {
    let bx = boxed(p);
    if bx.entire {
        return full(bx.dec);
    }
    let inv = INV_BOUND[D - 1];
    // n(c), rigorously, in the cell of the centre.
    let mut ci = [0i64; D];
    let mut tc = [R::point(0.0); D];
    for k in 0..D {
        let c = p[k].center();
        ci[k] = c.floor() as i64;
        tc[k] = local(c, c, ci[k]);
    }
    let nc = raw_in_cell::<R, D>(&lattice.cell(&ci), &tc).scale(inv);
    let j = raw_grad_box(&bx.lo, &bx.hi, lattice, false);
    let mut out = from_r(nc, bx.dec);
    let mut dev = 0.0f64;
    for k in 0..D {
        let jk = j[k].scale(inv);
        let s = jk.mid();
        let d = sub_up(jk.hi, s).max(sub_up(s, jk.lo));
        dev = add_up(dev, mul_up(d, p[k].radius()));
        if s != 0.0 {
            // m_k (x_k - c_k): the noise part of x_k, scaled.
            out += (p[k] - p[k].center()) * s;
        }
    }
    if !(dev.is_finite() && dev < 1.0) || out.is_entire() {
        return full(bx.dec);
    }
    (out + Raa::from_range(-dev, dev)).with_decoration(bx.dec)
}

/// The join over the touched cells (at most two per axis) of each cell's
/// polynomial; the mean-value form past that.
pub fn snoise_cell_join<const D: usize>(p: &[Raa; D], lattice: &Lattice<D>) -> Raa {
    let bx = boxed(p);
    if bx.entire {
        return full(bx.dec);
    }
    let Some(cells) = box_cells(&bx.lo, &bx.hi) else {
        return snoise_mean_value(p, lattice);
    };
    if counts(&cells).iter().any(|&c| c > 2) {
        return snoise_mean_value(p, lattice);
    }
    let inv = INV_BOUND[D - 1];
    let axes = AxisLocals::new(p, &cells);
    let mut joined: Option<Raa> = None;
    for_each_cell(&cells, |i| {
        let (t, u) = axes.at(&cells, i);
        let f = formula_in_cell_faded(&lattice.cell(i), &t, &u) * inv;
        joined = Some(match joined {
            None => f,
            Some(a) => Raa::join(&a, &f),
        });
    });
    joined.map_or_else(|| full(bx.dec), |f| f.with_decoration(bx.dec))
}

/// The noise of a box by the better construction (see the module docs).
pub fn snoise_raa<const D: usize>(p: &[Raa; D], lattice: &Lattice<D>) -> Raa {
    let bx = boxed(p);
    if bx.entire {
        return full(bx.dec);
    }
    // On small boxes the expansion is the tightest construction (measured,
    // `noise::taylor`) and the others are skipped.
    let patch = Patch::of_raa_within(p, bx.lo, bx.hi);
    let taylor = snoise_taylor_in(p, &bx, lattice, Some(&patch));
    if box_radius(&bx) <= TAYLOR_ALONE[D - 1] {
        if let Some(t) = taylor {
            return t;
        }
    }
    // Any sound enclosure is at least half the spread of a few point values
    // wide: a candidate whose error term is below that cannot be beaten on
    // it, and the (costly) other candidates are skipped.
    let floor = spread_lower_bound(&bx, lattice);
    let keep = |a: Option<Raa>, b: Raa| a.map_or(b, |a| better(a, b));
    let near = box_cells(&bx.lo, &bx.hi).is_some_and(|c| counts(&c).iter().all(|&n| n <= 2));
    // Past the expansion's radius, the expansions of the patch's pieces
    // merged (`split_taylor`), kept at once below the floor. Otherwise only
    // the cells' polynomials and the pieces' hull compete with it: the hull is
    // a tighter range than the patch's box ranges below (the pieces are
    // smaller), and the mean-value form's interval gradient spans more than
    // the pieces' slopes.
    if taylor.is_none() {
        if let Some(t) = snoise_split_taylor_raa(p, &bx, lattice) {
            if t.err() <= floor {
                return t;
            }
            let c = if near {
                better(t, snoise_cell_join(p, lattice))
            } else {
                t
            };
            if c.err() <= floor {
                return c;
            }
            let b = t.bounds();
            return better(c, Raa::from_interval(b).with_decoration(bx.dec)).clip(b);
        }
    }
    // Past two cells on an axis the mean-value form spans the noise's range
    // (as for the sparse form, `noise/affine.rs`): only the interval range.
    let cand = if near {
        let c = keep(taylor, snoise_cell_join(p, lattice));
        if c.err() <= floor {
            return c;
        }
        let c = better(c, snoise_mean_value(p, lattice));
        if c.err() <= floor {
            return c;
        }
        Some(c)
    } else {
        match taylor {
            Some(t) if t.err() <= floor => return t,
            t => t,
        }
    };
    // Mixed mode: the box's interval range bounds the kept form as well.
    // On wide boxes, split along the texel's patch (`patch`).
    let range = snoise_patch(&bx.lo, &bx.hi, lattice, || Patch::of_raa(p));
    keep(cand, from_r(range, bx.dec)).clip(Interval::new(range.lo, range.hi))
}

impl Noise for Raa {
    fn snoise_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> Self {
        snoise_raa(p, lattice)
    }

    fn cellnoise_on<const D: usize>(p: &[Self; D]) -> Self {
        let bx = boxed(p);
        if bx.entire {
            return from_r(R::new(0.0, CELL_MAX), bx.dec);
        }
        from_r(cellnoise_box(&bx.lo, &bx.hi), bx.dec)
    }
}

impl NoiseGradient for Raa {
    /// The value as [`Noise::snoise_on`]; per gradient component the better of
    /// the cells' polynomial gradients (joined, up to two cells per axis) and
    /// the interval gradient over the box.
    fn snoise_grad_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> (Self, [Self; D]) {
        let v = Self::snoise_on(p, lattice);
        let bx = boxed(p);
        let inv = INV_BOUND[D - 1];
        let j = raw_grad_box(&bx.lo, &bx.hi, lattice, true);
        let iv: [Raa; D] = core::array::from_fn(|k| from_r(j[k].scale(inv), bx.dec));
        if bx.entire {
            return (v, iv);
        }
        let Some(cells) = box_cells(&bx.lo, &bx.hi) else {
            return (v, iv);
        };
        if counts(&cells).iter().any(|&c| c > 2) {
            return (v, iv);
        }
        let mut joined: Option<[Raa; D]> = None;
        for_each_cell(&cells, |i| {
            let g = formula_grad_in_cell(&lattice.cell(i), &local_coords(p, i));
            let g: [Raa; D] = core::array::from_fn(|k| g[k] * inv);
            joined = Some(match joined {
                None => g,
                Some(a) => core::array::from_fn(|k| Raa::join(&a[k], &g[k])),
            });
        });
        let Some(g) = joined else {
            return (v, iv);
        };
        // Mixed mode: the interval gradient bounds the kept form as well.
        let grads = core::array::from_fn(|k| {
            let r = j[k].scale(inv);
            better(g[k].with_decoration(bx.dec), iv[k]).clip(Interval::new(r.lo, r.hi))
        });
        (v, grads)
    }
}
