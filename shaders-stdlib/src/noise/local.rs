//! The cell polynomials of an affine box evaluated in a fixed-size form over
//! the box's own coordinates, then written back over the inputs' symbols once:
//! the sparse [`Affine`] noise's cross-cell join at a fraction of its cost.
//!
//! # The form
//! Inside a cell the noise is a polynomial in the local coordinates
//! `t_k = p_k - i_k`. The box's inputs `p_k` are sparse forms; their symbols are
//! sorted into *slots* (`Basis`): up to `SLOTS - 2 D` symbols that appear on
//! several axes keep a slot each (the heaviest: a surface's two parameters),
//! and the rest of each `p_k`, `rho_k = p_k - x0_k - (its shared part)`, is one
//! slot `R_k z_k` with `R_k` its radius and `z_k = rho_k / R_k` in `[-1, 1]`.
//! A value is then `Local`:
//!
//! ```text
//! c + sum_j x_j z_j +- e
//! ```
//!
//! over those slots, `D` more for the errors of each axis's fade line (the same
//! symbol in every lerp along that axis, as the sparse form's fresh symbol is),
//! and `e >= 0`, the radius of everything else (products' quadratic parts,
//! rounding), private to the value. Each coefficient is computed in
//! round-to-nearest and its rounding error goes into `e` (the TwoSum remainder
//! of sums, `u |r|` for products, summed by `Acc` with one final slack).
//!
//! Products bound the quadratic part as the sparse form does: the diagonal
//! `sum_j x_j y_j z_j^2` lies in `[-N, P]` (`P`, `N` the sums of the positive and
//! of the negative `x_j y_j`), the rest within `uv - P - N` (`u`, `v` the radii),
//! so the part lies in `[-(uv - P), uv - N]`.
//!
//! A lerp `a + f (b - a)` takes `b - a` of the two forms' slot parts only and
//! adds their error terms as `max|1 - f| e_a + max|f| e_b`: the true value is
//! `(1 - F) A + F B` with `A = a' + d_a`, `|d_a| <= e_a` (`a'` the form without
//! its error term) and likewise `B`, so it is `a' + F (b' - a') + (1 - F) d_a +
//! F d_b`. (The sparse form counts `e_a` in both `a` and `b - a`.)
//!
//! # Back to the inputs
//! By the definition of the slots, `x_j z_j` is `x_j e_s` for a shared symbol
//! `e_s` and `(x_j / R_k) rho_k` for a rest, so the result is the inputs' own
//! terms scaled and summed (one symbol merge per noise call instead of one per
//! operation), the fade slots and `e` in one fresh symbol (`Basis::write_back`).
//! The slots lose only the correlation between the rests of different axes
//! (symbols past the shared cap); on the bakes the result is as narrow as the
//! sparse evaluation or narrower, measured in BENCHMARKS.md ("The noise's local
//! form"), and the tests of `tests/noise_affine.rs` compare both on random boxes.

use affine_core::affine::{fresh_symbol, Symbol};
use affine_core::round::{
    add_up, mul_down, mul_up, rounding_error, sub_down, sub_up, two_sum, up, up_finite,
    MIN_SUBNORMAL, UNIT_ROUNDOFF,
};
use affine_core::{Affine, Decoration, Interval};
use smallvec::SmallVec;

use super::affine::{boxed, fade_chebyshev, full, snoise_mean_value, Boxed, Cells};
use super::bound::INV_BOUND;
use super::cell::{box_cells, counts, for_each_cell};
use super::perlin::{gradient, Lattice, Num};
use super::rig::R;

/// `1 + 2^-40`: covers the round-to-nearest summation of an [`Acc`] (fewer
/// than a hundred non-negative terms, each with at most two roundings of
/// relative error `u = 2^-53`: the exact sum is below the computed one times
/// `1 + gamma_102 < 1 + 2^-45`).
const SLACK: f64 = 1.0 + 1.0 / 1_099_511_627_776.0;

/// An upper bound of a sum of non-negative error terms: summed in
/// round-to-nearest, then multiplied by [`SLACK`], the underflow floor added
/// (`eta` per rounded product) and rounded up once.
#[derive(Clone, Copy, Default)]
struct Acc {
    s: f64,
    n: u32,
}

impl Acc {
    /// The exactly known error `e` of a sum (a TwoSum remainder).
    #[inline(always)]
    fn exact(&mut self, e: f64) {
        self.s += e.abs();
    }
    /// The rounding error of the round-to-nearest result `r`: at most half
    /// an ulp of `r`, `u |r|`, or half the smallest subnormal.
    #[inline(always)]
    fn rounded(&mut self, r: f64) {
        self.s += r.abs() * UNIT_ROUNDOFF;
        self.n += 1;
    }
    /// A non-negative bound (already rounded up).
    #[inline(always)]
    fn bound(&mut self, b: f64) {
        self.s += b;
    }
    /// The product of two non-negative exact quantities, rounded here.
    #[inline(always)]
    fn product(&mut self, m: f64, e: f64) {
        self.s += m * e;
        self.n += 1;
    }
    #[inline(always)]
    fn total(&self) -> f64 {
        if self.s == 0.0 && self.n == 0 {
            0.0
        } else {
            // Non-negative: the branch-free step holds.
            up_finite(self.s * SLACK + self.n as f64 * MIN_SUBNORMAL)
        }
    }
}

/// A lower bound of the exact sum `S` of `n` non-negative products whose
/// round-to-nearest evaluation is `p`: `p <= (S + n eta / 2) (1 + u)^(2n)`, so
/// `S >= p (1 - 2^-40) - n eta` for the `n <= 8` here. Clamped at 0.
#[inline]
fn sum_lower_bound(p: f64, n: usize) -> f64 {
    if p == 0.0 {
        return 0.0;
    }
    sub_down(
        mul_down(p, 1.0 - 1.0 / 1_099_511_627_776.0),
        n as f64 * MIN_SUBNORMAL,
    )
    .max(0.0)
}

/// `c + sum a_k eta_k + sum b_k phi_k +- e` (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Local<const N: usize> {
    c: f64,
    x: [f64; N],
    e: f64,
}

impl<const N: usize> Local<N> {
    /// The constant `c`.
    pub(crate) fn constant(c: f64) -> Self {
        Local {
            c,
            x: [0.0; N],
            e: 0.0,
        }
    }

    /// The radius `sum |x| + e`, rounded up: summed in round to nearest (at
    /// most `N + 1 <= 13` non-negative terms, so the exact sum is at most the
    /// computed one over `(1 - u)^12`, far below [`SLACK`] times it; sums of
    /// floats in the subnormal range are exact), times [`SLACK`], one step up
    /// (non-negative or `+inf`: [`up_finite`] holds).
    fn radius(&self) -> f64 {
        let mut r = self.e;
        for x in self.x {
            r += x.abs();
        }
        up_finite(r * SLACK)
    }

    /// `[c - radius, c + radius]`, rounded outward.
    pub(crate) fn bounds(&self) -> (f64, f64) {
        let r = self.radius();
        (sub_down(self.c, r), add_up(self.c, r))
    }

    /// Whether every coefficient is finite (an overflow anywhere makes the
    /// caller fall back to a range).
    pub(crate) fn is_finite(&self) -> bool {
        self.c.is_finite() && self.e.is_finite() && self.x.iter().all(|x| x.is_finite())
    }

    /// The form without its error term.
    fn symbols_only(&self) -> Self {
        Local { e: 0.0, ..*self }
    }

    /// `self + sign y` (sign = 1 or -1).
    fn add_signed(&self, y: &Self, sign: f64) -> Self {
        let mut acc = Acc::default();
        let mut sum = |x: f64, y: f64| {
            let (s, e) = two_sum(x, sign * y);
            acc.exact(e);
            s
        };
        let c = sum(self.c, y.c);
        let x = core::array::from_fn(|k| sum(self.x[k], y.x[k]));
        acc.bound(self.e);
        acc.bound(y.e);
        Local {
            c,
            x,
            e: acc.total(),
        }
    }

    pub(crate) fn add(&self, y: &Self) -> Self {
        self.add_signed(y, 1.0)
    }

    pub(crate) fn sub(&self, y: &Self) -> Self {
        self.add_signed(y, -1.0)
    }

    /// `self + x` for a constant `x`.
    pub(crate) fn shift(&self, x: f64) -> Self {
        let (c, err) = two_sum(self.c, x);
        let mut acc = Acc::default();
        acc.exact(err);
        acc.bound(self.e);
        Local {
            c,
            e: acc.total(),
            ..*self
        }
    }

    /// `g self` for a constant `g`.
    pub(crate) fn scale(&self, g: f64) -> Self {
        let mut acc = Acc::default();
        let mut mul = |x: f64| {
            let p = x * g;
            acc.rounded(p);
            p
        };
        let c = mul(self.c);
        let x = self.x.map(&mut mul);
        acc.product(g.abs(), self.e);
        Local {
            c,
            x,
            e: acc.total(),
        }
    }

    /// `self * y` with the quadratic bound of the module docs.
    pub(crate) fn mul(&self, y: &Self) -> Self {
        let mut acc = Acc::default();
        let (mut pos, mut neg) = (0.0f64, 0.0f64);
        let mut lin = |xk: f64, yk: f64| {
            let p = self.c * yk;
            let q = y.c * xk;
            acc.rounded(p);
            acc.rounded(q);
            let (s, e) = two_sum(p, q);
            acc.exact(e);
            let d = xk * yk;
            if d > 0.0 {
                pos += d;
            } else {
                neg -= d;
            }
            s
        };
        let x: [f64; N] = core::array::from_fn(|k| lin(self.x[k], y.x[k]));
        let c0 = self.c * y.c;
        acc.rounded(c0);
        acc.product(self.c.abs(), y.e);
        acc.product(y.c.abs(), self.e);
        // The quadratic part lies in [lo, hi] = [-(uv - P), uv - N].
        let uv = mul_up(self.radius(), y.radius());
        let hi = sub_up(uv, sum_lower_bound(neg, N));
        let lo = sub_down(sum_lower_bound(pos, N), uv);
        let mid = 0.5 * lo + 0.5 * hi;
        acc.bound(sub_up(hi, mid).max(sub_up(mid, lo)));
        let (c, e) = two_sum(c0, mid);
        acc.exact(e);
        Local {
            c,
            x,
            e: acc.total(),
        }
    }

    /// `a + f (b - a)`, the error terms weighted as the module docs say.
    pub(crate) fn lerp(a: &Self, b: &Self, f: &Self) -> Self {
        let a0 = a.symbols_only();
        let d = b.symbols_only().sub(&a0);
        let mut r = a0.add(&f.mul(&d));
        if a.e > 0.0 || b.e > 0.0 {
            let (lo, hi) = f.bounds();
            let wa = sub_up(1.0, lo).max(sub_up(hi, 1.0));
            let wb = lo.abs().max(hi.abs());
            let mut acc = Acc::default();
            acc.bound(r.e);
            acc.product(wa, a.e);
            acc.product(wb, b.e);
            r.e = acc.total();
        }
        r
    }

    /// The fade polynomial (`clamp = false`) or the clamped fade of `self`, a
    /// local coordinate: its Chebyshev or tangent line `alpha t + zeta` over
    /// the bounds, the line's error `delta` on slot `k` (which `self` leaves 0).
    /// `known` is a range of the coordinate's values (the box's, which mixed
    /// mode may have cut below the form's bounds); the line is taken over the
    /// intersection.
    pub(crate) fn fade(&self, k: usize, clamp: bool, known: (f64, f64)) -> Self {
        let (lo, hi) = self.bounds();
        let (lo, hi) = (lo.max(known.0), hi.min(known.1));
        if lo == hi {
            let f = R::point(if clamp { lo.clamp(0.0, 1.0) } else { lo }).fade();
            let c = 0.5 * f.lo + 0.5 * f.hi;
            let mut out = Local::constant(c);
            out.e = sub_up(f.hi, c).max(sub_up(c, f.lo));
            return out;
        }
        let (alpha, zeta, delta) = fade_chebyshev(lo, hi, clamp);
        let mut out = self.scale(alpha).shift(zeta);
        out.x[k] = delta;
        out
    }

    /// The raw noise polynomial of the cell with corner hashes `w`, over the
    /// local coordinates `t` and their fades `u` (the in-cell formula of
    /// [`affine`](super::affine), corner values then lerps along each axis).
    pub(crate) fn formula<const D: usize>(
        w: &[[usize; 2]; D],
        t: &[Self; D],
        u: &[Self; D],
    ) -> Self {
        let n = 1usize << D;
        let tm1: [Self; D] = core::array::from_fn(|k| t[k].shift(-1.0));
        let mut v: Cells<Self> = SmallVec::with_capacity(n);
        for corner in 0..n {
            let g = gradient::<D>(Lattice::<D>::corner_hash(w, corner));
            let mut s = Local::constant(0.0);
            for k in 0..D {
                if g[k] != 0.0 {
                    let d = if (corner >> k) & 1 == 1 {
                        &tm1[k]
                    } else {
                        &t[k]
                    };
                    // A unit gradient component adds or subtracts `d` as it is
                    // (scaling by 1 is exact: no rounding error to count).
                    s = if g[k].abs() == 1.0 {
                        s.add_signed(d, g[k] as f64)
                    } else {
                        s.add(&d.scale(g[k] as f64))
                    };
                }
            }
            v.push(s);
        }
        let mut m = n;
        for uk in u.iter() {
            m /= 2;
            for j in 0..m {
                v[j] = Local::lerp(&v[2 * j], &v[2 * j + 1], uk);
            }
        }
        v[0]
    }

    /// A form enclosing each of `forms` (each valid on its part of the box):
    /// the midpoints of their centres and of their first `kept` coefficients
    /// (the input slots) as the common part, the largest deviation (the other
    /// slots and the error terms included) as the error term.
    pub(crate) fn join(forms: &[Self], kept: usize) -> Self {
        let mid = |f: &dyn Fn(&Self) -> f64| {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for x in forms {
                lo = lo.min(f(x));
                hi = hi.max(f(x));
            }
            0.5 * lo + 0.5 * hi
        };
        let c = mid(&|y: &Self| y.c);
        let x: [f64; N] = core::array::from_fn(|k| {
            if k < kept {
                mid(&|y: &Self| y.x[k])
            } else {
                0.0
            }
        });
        let abs_diff_up = |a: f64, b: f64| {
            let d = (a - b).abs();
            add_up(d, rounding_error(d))
        };
        let mut dev = 0.0f64;
        for y in forms {
            let mut d = add_up(y.e, abs_diff_up(y.c, c));
            for k in 0..N {
                d = add_up(d, abs_diff_up(y.x[k], x[k]));
            }
            dev = dev.max(d);
        }
        Local { c, x, e: dev }
    }
}

/// The slots of a box's [`Local`] forms: the first `shared` slots stand for
/// input symbols common to the box's coordinates (the largest ones, so that
/// the coordinates' correlation, a surface's two parameters, is kept), then
/// one slot per axis for the rest of that coordinate's form, scaled to
/// `[-1, 1]` (`rest[k]` its radius), then one per axis for its fade's error.
pub(crate) struct Basis<const D: usize> {
    syms: SmallVec<[Symbol; SLOTS]>,
    shared: usize,
    rest: [f64; D],
}

/// The slots of every [`Local`] form here: up to `SLOTS - 2 D` shared symbols.
pub(crate) const SLOTS: usize = 12;

impl<const D: usize> Basis<D> {
    /// For the inputs `p` (finite forms).
    pub(crate) fn new(p: &[Affine; D]) -> Self {
        let cap = SLOTS - 2 * D;
        // The input symbols by their total weight over the axes; the heaviest
        // `cap` that appear on at least two axes are shared.
        let mut all: SmallVec<[(Symbol, f64, u32); 48]> = SmallVec::new();
        for x in p {
            for &(s, c) in x.terms() {
                match all.iter_mut().find(|t| t.0 == s) {
                    Some(t) => {
                        t.1 += c.abs();
                        t.2 += 1;
                    }
                    None => all.push((s, c.abs(), 1)),
                }
            }
        }
        all.retain(|t| t.2 > 1);
        all.sort_unstable_by(|a, b| b.1.total_cmp(&a.1));
        let shared = all.len().min(cap);
        let syms: SmallVec<[Symbol; SLOTS]> = all.iter().take(shared).map(|t| t.0).collect();
        let rest = core::array::from_fn(|k| {
            let mut r = 0.0f64;
            for &(s, c) in p[k].terms() {
                if !syms.contains(&s) {
                    r = add_up(r, c.abs());
                }
            }
            r
        });
        Basis { syms, shared, rest }
    }

    /// The slot of axis `k`'s rest, and of its fade error.
    fn rest_slot(&self, k: usize) -> usize {
        self.shared + k
    }
    pub(crate) fn fade_slot(&self, k: usize) -> usize {
        self.shared + D + k
    }

    /// The local coordinate `p_k - i` of axis `k` in cell `i`.
    pub(crate) fn coordinate(&self, p: &[Affine; D], k: usize, i: i64) -> Local<SLOTS> {
        let (c, err) = two_sum(p[k].center(), -(i as f64));
        let mut t = Local::constant(c);
        for &(s, a) in p[k].terms() {
            if let Some(j) = self.syms.iter().position(|&x| x == s) {
                t.x[j] = a;
            }
        }
        t.x[self.rest_slot(k)] = self.rest[k];
        t.e = if err == 0.0 { 0.0 } else { up(err.abs()) };
        t
    }

    /// How many leading slots the inputs share (the shared symbols and the rests).
    pub(crate) fn input_slots(&self) -> usize {
        self.shared + D
    }

    /// `y` over the inputs' symbols: the shared slots on their symbols, each
    /// rest slot as its coordinate's other terms scaled by `x / rest`, the fade
    /// slots and the error term in one fresh symbol; clipped to `y`'s own
    /// bounds, decorated `dec`.
    pub(crate) fn write_back(&self, y: &Local<SLOTS>, p: &[Affine; D], dec: Decoration) -> Affine {
        let mut acc = Acc::default();
        let mut terms: SmallVec<[(Symbol, f64); 49]> = SmallVec::new();
        for j in 0..self.shared {
            if y.x[j] != 0.0 {
                terms.push((self.syms[j], y.x[j]));
            }
        }
        for k in 0..D {
            let a = y.x[self.rest_slot(k)];
            if a == 0.0 || self.rest[k] == 0.0 {
                continue;
            }
            // a rho_k = q (rest of p_k) + (a / rest_k - q)(rest of p_k).
            let q = a / self.rest[k];
            acc.bound(mul_up(rounding_error(q), self.rest[k]));
            for &(s, c) in p[k].terms() {
                if !self.syms.contains(&s) {
                    let z = q * c;
                    acc.rounded(z);
                    terms.push((s, z));
                }
            }
        }
        // The fade slots, and any slot past them (none is ever set), go free.
        for &x in &y.x[self.fade_slot(0)..] {
            acc.bound(x.abs());
        }
        acc.bound(y.e);
        let free = acc.total();
        if free > 0.0 {
            terms.push((fresh_symbol(), free));
        }
        let (lo, hi) = y.bounds();
        Affine::from_terms(y.c, terms)
            .clip(Interval::new(lo, hi))
            .with_decoration(dec)
    }
}

/// The touched cells' polynomials (at most two cells per axis, `cells`) over
/// the box `bx`, joined: `coordinate(k, i)` is the local coordinate `p_k - i`
/// of axis `k` in a cell of index `i` along it, `fade_slot(k)` the slot of its
/// fade line's error, and the first `input_slots` slots are the inputs' (the
/// join's common part).
fn joined_cells<const D: usize>(
    bx: &Boxed<D>,
    cells: &[(i64, i64); D],
    lattice: &Lattice<D>,
    coordinate: impl Fn(usize, i64) -> Local<SLOTS>,
    fade_slot: impl Fn(usize) -> usize,
    input_slots: usize,
) -> Local<SLOTS> {
    // Each axis's (at most two) cells: the local coordinates and their fades
    // (the polynomial's, over the part of the box's bounds in reach).
    let t: [[Local<SLOTS>; 2]; D] =
        core::array::from_fn(|k| core::array::from_fn(|c| coordinate(k, cells[k].0 + c as i64)));
    let u: [[Local<SLOTS>; 2]; D] = core::array::from_fn(|k| {
        let fade = |c: usize| {
            let i = (cells[k].0 + c as i64) as f64;
            let known = (sub_down(bx.lo[k], i), sub_up(bx.hi[k], i));
            t[k][c].fade(fade_slot(k), false, known)
        };
        let f0 = fade(0);
        [f0, if cells[k].1 > cells[k].0 { fade(1) } else { f0 }]
    });
    let mut forms: Cells<Local<SLOTS>> = SmallVec::with_capacity(1 << D);
    for_each_cell(cells, |i| {
        let at = |k: usize| (i[k] - cells[k].0) as usize;
        let ti: [Local<SLOTS>; D] = core::array::from_fn(|k| t[k][at(k)]);
        let ui: [Local<SLOTS>; D] = core::array::from_fn(|k| u[k][at(k)]);
        forms.push(Local::formula(&lattice.cell(i), &ti, &ui).scale(INV_BOUND[D - 1]));
    });
    if forms.len() == 1 {
        forms[0]
    } else {
        Local::join(&forms, input_slots)
    }
}

/// The cells of a box for the local join: at most two per axis, else `None`.
fn near_cells<const D: usize>(bx: &Boxed<D>) -> Option<[(i64, i64); D]> {
    box_cells(&bx.lo, &bx.hi).filter(|c| counts(c).iter().all(|&n| n <= 2))
}

/// The cross-cell join affine snoise ([`snoise_cell_join`](super::affine::snoise_cell_join)'s
/// construction: in each touched cell, at most two per axis, the cell's
/// polynomial with the unclamped fade, valid over the whole box; the cells
/// joined) evaluated in local forms (module docs) and written over the inputs'
/// symbols once. More than two cells per axis: the mean-value form.
pub fn snoise_local<const D: usize>(p: &[Affine; D], lattice: &Lattice<D>) -> Affine {
    let bx = boxed(p);
    if bx.entire {
        return full(bx.dec);
    }
    let Some(cells) = near_cells(&bx) else {
        return snoise_mean_value(p, lattice);
    };
    let basis = Basis::new(p);
    let y = joined_cells(
        &bx,
        &cells,
        lattice,
        |k, i| basis.coordinate(p, k, i),
        |k| basis.fade_slot(k),
        basis.input_slots(),
    );
    if !y.is_finite() {
        return snoise_mean_value(p, lattice);
    }
    basis.write_back(&y, p, bx.dec)
}

#[cfg(test)]
mod tests {
    use super::*;
    use test_rng::{Random, XorShift64Star as Rng};

    /// A random form: some slots empty, an error term or none.
    fn form(rng: &mut Rng) -> Local<SLOTS> {
        let mut f = Local::constant(rng.range(-2.0, 2.0));
        for x in f.x.iter_mut() {
            if rng.one_in(3) {
                *x = rng.range(-0.5, 0.5);
            }
        }
        if rng.one_in(2) {
            f.e = rng.range(0.0, 0.1);
        }
        f
    }

    /// The value of `f` at slot values `z` with its private error `d` (in
    /// `[-1, 1]`, scaled by `e`).
    fn at(f: &Local<SLOTS>, z: &[f64; SLOTS], d: f64) -> f64 {
        f.c + f.x.iter().zip(z).map(|(a, b)| a * b).sum::<f64>() + f.e * d
    }

    /// Whether `v` lies in `f` at `z` for some private error (with a tolerance
    /// for this check's own rounding, far below any error term the ops make).
    fn holds(f: &Local<SLOTS>, z: &[f64; SLOTS], v: f64) -> bool {
        (v - at(f, z, 0.0)).abs() <= f.e + 1e-12 * (1.0 + v.abs())
    }

    fn point(rng: &mut Rng) -> [f64; SLOTS] {
        core::array::from_fn(|_| {
            if rng.one_in(4) {
                if rng.one_in(2) {
                    1.0
                } else {
                    -1.0
                }
            } else {
                rng.range(-1.0, 1.0)
            }
        })
    }

    #[test]
    fn every_operation_contains_its_values() {
        let mut rng = Rng::new(17);
        for _ in 0..300 {
            let (x, y, f) = (form(&mut rng), form(&mut rng), form(&mut rng));
            let g = rng.range(-3.0, 3.0);
            let s = rng.range(-5.0, 5.0);
            let sum = x.add(&y);
            let diff = x.sub(&y);
            let prod = x.mul(&y);
            let scaled = x.scale(g);
            let shifted = x.shift(s);
            let lerp = Local::lerp(&x, &y, &f);
            let kept = rng.below(SLOTS + 1);
            let join = Local::join(&[x, y], kept);
            for _ in 0..200 {
                let z = point(&mut rng);
                let (dx, dy, df) = (
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                );
                let (a, b, c) = (at(&x, &z, dx), at(&y, &z, dy), at(&f, &z, df));
                assert!(holds(&sum, &z, a + b), "add {x:?} {y:?}");
                assert!(holds(&diff, &z, a - b), "sub {x:?} {y:?}");
                assert!(holds(&prod, &z, a * b), "mul {x:?} {y:?} -> {prod:?}");
                assert!(holds(&scaled, &z, g * a), "scale");
                assert!(holds(&shifted, &z, a + s), "shift");
                assert!(holds(&lerp, &z, a + c * (b - a)), "lerp {x:?} {y:?} {f:?}");
                assert!(holds(&join, &z, a) && holds(&join, &z, b), "join");
                let (lo, hi) = prod.bounds();
                assert!(lo <= a * b + 1e-12 && a * b <= hi + 1e-12);
            }
        }
    }

    #[test]
    fn products_keep_the_square_of_a_shared_slot() {
        // x = 0.5 z: x * x = z^2 / 4 lies in [0, 1/4]; the diagonal bound
        // centres it there instead of [-1/4, 1/4].
        let mut x = Local::<SLOTS>::constant(0.0);
        x.x[0] = 0.5;
        let (lo, hi) = x.mul(&x).bounds();
        assert!(
            lo > -1e-12 && lo <= 0.0 && (0.25..0.25 + 1e-12).contains(&hi),
            "{lo} {hi}"
        );
    }

    #[test]
    fn fades_contain_the_polynomial_and_the_clamped_fade() {
        let poly = |t: f64| t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
        let mut rng = Rng::new(5);
        for _ in 0..2000 {
            let mut t = Local::<SLOTS>::constant(rng.range(-0.4, 1.4));
            let w = if rng.one_in(2) {
                rng.range(0.0, 0.03)
            } else {
                rng.range(0.0, 0.6)
            };
            t.x[0] = w * rng.range(0.2, 1.0);
            t.x[1] = w - t.x[0];
            let clamp = rng.one_in(2);
            let f = t.fade(5, clamp, t.bounds());
            // Slot 5 is the line's error: its value is whatever the fade's
            // departure from the line is, so it counts as free here.
            let free = Local {
                e: add_up(f.e, f.x[5].abs()),
                ..f
            };
            for _ in 0..100 {
                let mut z = point(&mut rng);
                z[5] = 0.0;
                let v = at(&t, &z, 0.0);
                let want = poly(if clamp { v.clamp(0.0, 1.0) } else { v });
                assert!(
                    holds(&free, &z, want),
                    "fade {t:?} clamp {clamp}: {v} -> {want}, {f:?}"
                );
            }
        }
    }

    #[test]
    fn the_basis_writes_forms_back_over_the_inputs_symbols() {
        let mut rng = Rng::new(99);
        for _ in 0..300 {
            // Three inputs over eight symbols, two of them on every axis.
            let syms: Vec<Symbol> = (0..8).map(|_| fresh_symbol()).collect();
            let p: [Affine; 3] = core::array::from_fn(|k| {
                let mut terms: Vec<(Symbol, f64)> = Vec::new();
                for (j, &s) in syms.iter().enumerate() {
                    if j < 2 || j % 3 == k || rng.one_in(3) {
                        terms.push((s, rng.range(-0.05, 0.05)));
                    }
                }
                Affine::from_terms(rng.range(-3.0, 3.0), terms)
            });
            let basis = Basis::new(&p);
            assert!(basis.shared >= 2 && basis.shared <= SLOTS - 6);
            // A random form in the slots, written back.
            let y = form(&mut rng);
            let back = basis.write_back(&y, &p, Decoration::Defined);
            for _ in 0..100 {
                let e: Vec<f64> = (0..8).map(|_| rng.range(-1.0, 1.0)).collect();
                let val = |f: &Affine| {
                    let mut v = f.center();
                    let mut free = 0.0;
                    for &(s, c) in f.terms() {
                        match syms.iter().position(|&t| t == s) {
                            Some(j) => v += c * e[j],
                            None => free += c.abs(),
                        }
                    }
                    (v, free)
                };
                // The slot values this point gives: the shared symbols', each
                // axis's rest over its radius; the fade slots anything.
                let mut z = point(&mut rng);
                for (j, s) in basis.syms.iter().enumerate() {
                    z[j] = e[syms.iter().position(|t| t == s).unwrap()];
                }
                for k in 0..3 {
                    let rest: f64 = p[k]
                        .terms()
                        .iter()
                        .filter(|t| !basis.syms.contains(&t.0))
                        .map(|&(s, c)| c * e[syms.iter().position(|&t| t == s).unwrap()])
                        .sum();
                    z[basis.rest_slot(k)] = if basis.rest[k] > 0.0 {
                        rest / basis.rest[k]
                    } else {
                        0.0
                    };
                    // The coordinate is p_k - i at this point.
                    let t = basis.coordinate(&p, k, 2);
                    assert!(holds(&t, &z, val(&p[k]).0 - 2.0), "coordinate");
                }
                let d = rng.range(-1.0, 1.0);
                let want = at(&y, &z, d);
                let (v, free) = val(&back);
                assert!(
                    (want - v).abs() <= free + 1e-12 * (1.0 + want.abs()),
                    "write_back {y:?} {back:?}"
                );
            }
        }
    }
}
