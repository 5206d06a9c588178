//! Noise over [`Affine`] forms: the paper's construction, a cross-cell
//! mean-value form that keeps the correlation with the input symbols, and the
//! per-case choice between them.
//!
//! # The paper's method ([`Method::Paper`])
//! Per axis the input's bounds decide:
//! - inside one lattice cell, the gradient-noise formula is evaluated with
//!   affine operations on the local coordinates `t_k = x_k - i_k`: corner
//!   values `g . d` are affine (exact), the fade gets its own Chebyshev
//!   approximation ([`fade_affine`]), and the lerps are affine products;
//! - spanning two cells on some axes, the input is clamped to each covered
//!   cell, evaluated there, and the cells' ranges are combined (their hull, as a
//!   form with one fresh symbol: the correlation with the input is lost here,
//!   which is the weakness the paper reports for `eroded`); [`Method::PaperJoin`]
//!   combines the clamped cells' forms by [`join`] instead;
//! - spanning more cells: the proved full range `[-1, 1]` of `snoise`.
//!
//! # The cross-cell mean-value form ([`Method::MeanValue`])
//! The noise is C2 everywhere (quintic fade), so for `x` in the box of the
//! inputs, with `c` their centres (`x_k = c_k + sum_i x_ki e_i`),
//!
//! ```text
//! n(x) = n(c) + grad n(xi) . (x - c)       for some xi in the box (mean value theorem)
//!      in n(c) + sum_k m_k (x_k - c_k)  +  [-1, 1] * sum_k rad(J_k) r_k
//! ```
//!
//! where `J` is a rigorous enclosure of `grad n` over the *whole* box (the hull
//! of the per-cell interval gradients, [`range::raw_grad_box`](super::range::raw_grad_box),
//! or the proved global gradient bound past `MAX_CELLS` cells), `m_k = mid J_k`,
//! and `r_k` the radius of `x_k`. The first two terms are affine in the input
//! symbols (`x_k - c_k` *is* the noise part of `x_k`), so the result keeps the
//! correlation with the input across cell borders; only the last term and the
//! rounding of `n(c)` go into one fresh symbol. Its overestimate is
//! `sum_k rad(J_k) r_k`, second order in the box size.
//!
//! # The cross-cell join ([`Method::CellJoin`])
//! Up to two cells per axis: in each touched cell the cell's polynomial (the
//! formula with the *unclamped* fade polynomial, [`fade_chebyshev`] with
//! `clamp = false`) is evaluated with affine operations on the unclamped
//! input, giving a form valid over the whole box that equals the noise on the
//! cell's part of it; the forms are merged by [`join`] (common part over the
//! input symbols, one fresh symbol for the largest deviation). The noise is
//! C2, so neighbouring polynomials differ by `O(d^3)` near their border.
//!
//! # The same join in local forms ([`Method::LocalJoin`])
//! The cell join's arithmetic in a fixed-size form over the box's own
//! coordinates (the inputs' shared symbols, each axis's other terms as one
//! slot, each fade line's error), written back over the input symbols once
//! ([`local`](super::local)): no symbol merge or condensation per operation.
//! It gives the cell join's widths (the table below) in a fraction of the
//! time, and is what `Best` evaluates.
//!
//! # The choice ([`Method::Best`], the default)
//! All are sound. `Best` evaluates the candidates that apply (up to two cells
//! per axis: the local join, and past a tenth of a cell the merged
//! expansions of the patch's pieces, [`super::split_taylor`]; beyond two
//! cells, none) plus the interval range of the box
//! as a one-symbol form, and keeps the one with the smallest *uncorrelated*
//! part (the coefficients of symbols that are not the input's: what survives
//! in `noise(x) - noise(x)`-style differences such as divided differences),
//! breaking ties by total radius.
//!
//! # Measured (`tests/noise_affine.rs`, `measure_methods`; 3-D snoise, 400 random boxes per row)
//! Each cell: mean width / mean free width.
//! Widths are `2 * radius` of the result in snoise units; "free" is the width of
//! the part not correlated with the input (`snoise(x) - snoise(x)` for two
//! evaluations is twice it). Each input coordinate is `c_k + a_k1 e1 + a_k2 e2` with
//! `|a_k1| + |a_k2| = r` (a surface-like input: three coordinates, two symbols).
//!
//! | box (3-D, 2 input symbols) | interval | paper (hull) | paper + join | mean-value | cell-join | local join | best |
//! |---|---|---|---|---|---|---|---|
//! | in one cell, r = 1/512 | 6.69e-3 | 4.14e-3 / 4.15e-5 | 4.14e-3 / 4.15e-5 | 4.33e-3 / 2.34e-4 | 4.14e-3 / 4.15e-5 | 4.14e-3 / 4.15e-5 | 4.14e-3 / 4.15e-5 |
//! | in one cell, r = 0.05 | 3.55e-1 | 1.46e-1 / 3.94e-2 | 1.46e-1 / 3.82e-2 | 3.06e-1 / 1.94e-1 | 1.46e-1 / 3.75e-2 | 1.46e-1 / 3.75e-2 | 1.46e-1 / 3.75e-2 |
//! | 2 cells/axis, r = 1/512 | 7.54e-3 | 7.12e-3 / 7.12e-3 | 8.54e-3 / 7.02e-3 | 4.82e-3 / 8.42e-7 | 4.82e-3 / 4.67e-7 | 4.82e-3 / 4.67e-7 | 4.82e-3 / 4.67e-7 |
//! | 2 cells/axis, r = 0.05 | 1.96e-1 | 1.85e-1 / 1.85e-1 | 2.21e-1 / 1.82e-1 | 1.40e-1 / 1.63e-2 | 1.33e-1 / 8.99e-3 | 1.33e-1 / 8.99e-3 | 1.33e-1 / 8.99e-3 |
//! | 2 cells/axis, r = 0.25 | 1.17e0 | 1.30e0 / 1.30e0 | 1.47e0 / 1.29e0 | 2.00e0 / 2.00e0 | 5.54e0 / 4.67e0 | 5.54e0 / 4.67e0 | 9.41e-1 / 9.41e-1 |
//! | 3-4 cells/axis, r = 1.2 | 2.00e0 | 2.00e0 / 2.00e0 | 2.00e0 / 2.00e0 | 2.00e0 / 2.00e0 | 2.00e0 / 2.00e0 | 2.00e0 / 2.00e0 | 2.00e0 / 2.00e0 |
//! | many cells, r = 4 | 2.00e0 | 2.00e0 / 2.00e0 | 2.00e0 / 2.00e0 | 2.00e0 / 2.00e0 | 2.00e0 / 2.00e0 | 2.00e0 / 2.00e0 | 2.00e0 / 2.00e0 |
//!
//! Reading it: inside a cell the affine formula is best (the mean-value
//! form's interval gradient overestimates); across one border the paper
//! loses all correlation (free = width; joining the clamped cells instead of
//! hulling them does not help, the clamp itself is where it goes), while both
//! cross-cell forms keep it:
//! at texel size the free width drops from `7.1e-3` to `4.7e-7` (15000 times)
//! and the total width from `7.1e-3` to `4.8e-3`; at `r = 0.05` free width
//! drops 20 times. For boxes of a quarter cell and more, correlation is lost
//! anyway and the interval range (hull over the cells of the intersected
//! natural and mean-value enclosures) is the tightest, which `Best` picks.
//!
//! [`Affine`]: affine_core::affine::Affine

use affine_core::affine::{fresh_symbol, Affine, Symbol};
use affine_core::round::{add_up, mul_up, rounding_error, sub_up};
use affine_core::{AffineCarrier, Decoration, Interval, Scalar};
use smallvec::SmallVec;

use super::bound::INV_BOUND;
use super::cell::{box_cells, counts, for_each_cell, local};
use super::local::snoise_local;
use super::patch::{snoise_patch, Patch};
use super::perlin::{gradient, raw_in_cell, Lattice, Num};
use super::range::{cellnoise_box, raw_grad_box};
use super::rig::R;
use super::split_taylor::snoise_split_taylor_affine;
use super::taylor::{box_radius, TAYLOR_RADIUS_MAX};
use super::{Noise, NoiseGradient};

/// Which affine noise construction to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The paper's section 3.2 (see the module docs): clamp per cell, hull.
    Paper,
    /// The paper's clamping per cell, the cells combined by [`join`].
    PaperJoin,
    /// The cross-cell mean-value form.
    MeanValue,
    /// The cross-cell join of per-cell polynomial evaluations (up to two
    /// cells per axis).
    CellJoin,
    /// Per case, the better of the two (the [`Noise`] implementation).
    Best,
    /// The cross-cell join in local forms ([`local`](super::local)).
    LocalJoin,
}

/// Rigorous residual `fade(t') - alpha t` at the point `t`, with `t'` the
/// clamp of `t` to `[0, 1]` or `t` itself (the polynomial).
fn residual(t: f64, alpha: f64, clamp: bool) -> R {
    let f = R::point(if clamp { t.clamp(0.0, 1.0) } else { t }).fade();
    f - R::point(alpha) * R::point(t)
}

/// The Chebyshev-style linear approximation of the fade over `[a, b]`:
/// `(alpha, zeta, delta)` with `|fade(clamp(t)) - (alpha t + zeta)| <= delta`
/// for every real `t` in `[a, b]`.
///
/// The slope is the secant `alpha = (fade(b) - fade(a)) / (b - a)` (minimax for
/// a convex or concave piece; any slope is *sound*, because the error is then
/// measured exactly). The residual `e(t) = fade(t) - alpha t` is extremal at `a`,
/// `b`, the kinks `0` and `1` of the clamp, and where `fade'(t) = 30 q^2 = alpha`
/// with `q = t (1 - t)`: `t = 1/2 ± sqrt(1/4 - sqrt(alpha/30))`. Those roots are
/// enclosed rigorously (outward-rounded square roots) and `e` is bounded over
/// the enclosure with `fade` exact at its endpoints; then `zeta` is the middle
/// of the residual range and `delta` its half width, rounded up.
///
/// With `clamp = false` the function is the fade *polynomial* on the whole
/// line (still increasing), which the cell-join method needs for a box that
/// reaches past its cell: then `t (1 - t) = -sqrt(alpha/30)` adds the roots
/// `1/2 ± sqrt(1/4 + sqrt(alpha/30))`, and there are no kinks.
pub fn fade_chebyshev(a: f64, b: f64, clamp: bool) -> (f64, f64, f64) {
    debug_assert!(a < b);
    if b - a <= TAYLOR_WIDTH && a >= 0.0 && b <= 1.0 {
        return fade_taylor(a, b);
    }
    let cl = |t: f64| if clamp { t.clamp(0.0, 1.0) } else { t };
    let fa = R::point(cl(a)).fade();
    let fb = R::point(cl(b)).fade();
    let alpha = ((fb.mid() - fa.mid()) / (b - a)).max(0.0);
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    let mut take = |r: R| {
        lo = lo.min(r.lo);
        hi = hi.max(r.hi);
    };
    take(residual(a, alpha, clamp));
    take(residual(b, alpha, clamp));
    if clamp {
        for k in [0.0, 1.0] {
            if a < k && k < b {
                take(residual(k, alpha, clamp));
            }
        }
    }
    // Critical points of fade(t) - alpha t: t (1 - t) = ±q, q = sqrt(alpha/30),
    // so t = 1/2 ± sqrt(1/4 ∓ q); each root enclosed with outward-rounded sqrt.
    let q_lo = (alpha / 30.0)
        .next_down()
        .max(0.0)
        .sqrt()
        .next_down()
        .max(0.0);
    let q_hi = (alpha / 30.0).next_up().sqrt().next_up();
    let mut roots: [(f64, f64); 4] = [(1.0, 0.0); 4];
    if q_lo <= 0.25 {
        let s_lo = (0.25 - q_hi).max(0.0).sqrt().next_down().max(0.0);
        let s_hi = (0.25 - q_lo).next_up().sqrt().next_up();
        roots[0] = (0.5 - s_hi, 0.5 - s_lo);
        roots[1] = (0.5 + s_lo, 0.5 + s_hi);
    }
    if !clamp {
        let s_lo = (0.25 + q_lo).next_down().sqrt().next_down();
        let s_hi = (0.25 + q_hi).next_up().sqrt().next_up();
        roots[2] = (0.5 - s_hi, 0.5 - s_lo);
        roots[3] = (0.5 + s_lo, 0.5 + s_hi);
    }
    let (dom_lo, dom_hi) = if clamp {
        (a.max(0.0), b.min(1.0))
    } else {
        (a, b)
    };
    for (tl, th) in roots {
        let (tl, th) = (tl.next_down().max(dom_lo), th.next_up().min(dom_hi));
        if tl <= th {
            // e over [tl, th]: fade increasing (exact at the ends), alpha >= 0.
            let f = R::new(tl, th).fade();
            let at = R::point(alpha) * R::new(tl, th);
            take(f - at);
        }
    }
    let zeta = 0.5 * lo + 0.5 * hi;
    let delta = sub_up(hi, zeta).max(sub_up(zeta, lo));
    (alpha, zeta, delta)
}

/// The widest range [`fade_chebyshev`] bounds by [`fade_taylor`] (texel-sized
/// local coordinates: a few hundredths of a lattice cell).
const TAYLOR_WIDTH: f64 = 1.0 / 16.0;

/// The linear approximation of the fade *polynomial* over a small `[a, b]` by
/// its tangent at the midpoint `m` with a second-order remainder: with
/// `alpha ~ fade'(m)` (any float; `d` bounds `fade'(m) - alpha`),
///
/// ```text
/// fade(t) - alpha t = fade(m) - alpha m + d (t - m) + fade''(xi) (t - m)^2 / 2
/// ```
///
/// for some `xi` in `[a, b]`, with `(t - m)^2` in `[0, r^2]`. So the residual lies
/// in `g(m) + [-|d| r, |d| r] + [min(0, F_lo), max(0, F_hi)] r^2 / 2` for `F` an
/// enclosure of `fade'' = 60 t (1 - t)(1 - 2t)` over `[a, b]`: where `fade''`
/// keeps its sign (every range that misses `1/2` and the cell's corners) this is
/// as tight as the minimax line (`max|fade''| r^2 / 4` either side), at a fraction
/// of the cost of [`fade_chebyshev`]'s critical points. Everything is in
/// outward-rounded arithmetic; the result is `(alpha, zeta, delta)` as there.
fn fade_taylor(a: f64, b: f64) -> (f64, f64, f64) {
    let m = 0.5 * a + 0.5 * b;
    let r = sub_up(b, m).max(sub_up(m, a));
    let rm = R::point(m);
    let d1 = rm.dfade();
    let alpha = d1.mid().max(0.0);
    let d = sub_up(d1.hi, alpha).max(sub_up(alpha, d1.lo));
    let t = R::new(a, b);
    let f2 = (t * (R::point(1.0) - t) * (R::point(1.0) - t.scale(2.0))).scale(60.0);
    let r2 = R::point(r) * R::point(r);
    let quad = R::new(f2.lo.min(0.0), f2.hi.max(0.0)) * r2.scale(0.5);
    let lin = R::point(d) * R::new(-r, r);
    let g = rm.fade() - R::point(alpha) * rm + lin + quad;
    let zeta = g.mid();
    let delta = sub_up(g.hi, zeta).max(sub_up(zeta, g.lo));
    (alpha, zeta, delta)
}

/// The fade of an affine local coordinate (values in `[0, 1]` up to rounding),
/// by [`fade_chebyshev`] over its bounds: one fresh symbol.
pub fn fade_affine(t: &Affine) -> Affine {
    fade_affine_with(t, true)
}

/// [`fade_affine`] of the clamped coordinate (`clamp`) or of the polynomial,
/// on either affine carrier.
pub fn fade_affine_with<F: AffineCarrier>(t: &F, clamp: bool) -> F {
    let b = t.bounds();
    if b.lo() == b.hi() {
        let x = b.lo();
        let f = R::point(if clamp { x.clamp(0.0, 1.0) } else { x }).fade();
        return F::from_interval(Interval::new(f.lo, f.hi).with_decoration(b.decoration()));
    }
    let (alpha, zeta, delta) = fade_chebyshev(b.lo(), b.hi(), clamp);
    t.affine_approx(alpha, zeta, delta)
}

fn from_r(r: R, dec: Decoration) -> Affine {
    Affine::from_interval(Interval::new(r.lo, r.hi).with_decoration(dec))
}

pub(crate) fn full(dec: Decoration) -> Affine {
    Affine::from_interval(Interval::new(-1.0, 1.0).with_decoration(dec))
}

/// The raw formula in one cell with affine operations (the paper's in-cell
/// step), on either affine carrier.
pub(crate) fn formula_in_cell<F: AffineCarrier, const D: usize>(
    w: &[[usize; 2]; D],
    t: &[F; D],
    clamp: bool,
) -> F {
    let u: [F; D] = core::array::from_fn(|k| fade_affine_with(&t[k], clamp));
    formula_in_cell_faded(w, t, &u)
}

/// [`formula_in_cell`] with the fades `u` of the local coordinates given (a
/// box across cells shares them: each axis has at most two cells, so the
/// `2^D` cells need only `2 D` fades).
pub(crate) fn formula_in_cell_faded<F: AffineCarrier, const D: usize>(
    w: &[[usize; 2]; D],
    t: &[F; D],
    u: &[F; D],
) -> F {
    let tm1: [F; D] = core::array::from_fn(|k| t[k].sub_f32(1.0));
    let n = 1usize << D;
    // The 2^D corner values; inline up to D = 3 (no heap allocation per texel).
    let mut v: Cells<F> = SmallVec::with_capacity(n);
    for b in 0..n {
        let g = gradient::<D>(Lattice::<D>::corner_hash(w, b));
        // `g . d` over the nonzero components; a unit component adds `d` or
        // its negation as it is (both exact), and the first term starts the
        // sum (no addition to 0, whose rounding bookkeeping is not free).
        let mut s: Option<F> = None;
        for k in 0..D {
            if g[k] != 0.0 {
                let d = if (b >> k) & 1 == 1 { &tm1[k] } else { &t[k] };
                let term = match g[k] {
                    1.0 => d.clone(),
                    -1.0 => -d.clone(),
                    gk => d.mul_f32(gk),
                };
                s = Some(match s {
                    None => term,
                    Some(s) => s + term,
                });
            }
        }
        v.push(s.unwrap_or_else(|| F::cst(0.0)));
    }
    let mut m = n;
    for uk in u.iter() {
        m /= 2;
        for j in 0..m {
            let (a, bb) = (v[2 * j].clone(), v[2 * j + 1].clone());
            v[j] = a.clone() + uk.clone() * (bb - a);
        }
    }
    v.swap_remove(0)
}

/// The local coordinates `t = x - i` and their unclamped fades for each of the
/// (at most two) cells of each axis of a box: computed once per axis instead of
/// once per cell.
pub(crate) struct AxisLocals<F, const D: usize> {
    t: [[F; 2]; D],
    u: [[F; 2]; D],
}

impl<F: AffineCarrier, const D: usize> AxisLocals<F, D> {
    /// For a box of at most two cells per axis (`cells`).
    pub(crate) fn new(p: &[F; D], cells: &[(i64, i64); D]) -> Self {
        let t: [[F; 2]; D] = core::array::from_fn(|k| {
            core::array::from_fn(|c| p[k].shift(-((cells[k].0 + c as i64) as f64)))
        });
        let u = core::array::from_fn(|k| {
            let second = cells[k].1 > cells[k].0;
            let f0 = fade_affine_with(&t[k][0], false);
            let f1 = if second {
                fade_affine_with(&t[k][1], false)
            } else {
                f0.clone()
            };
            [f0, f1]
        });
        AxisLocals { t, u }
    }

    /// The local coordinates and fades of cell `i`.
    pub(crate) fn at(&self, cells: &[(i64, i64); D], i: &[i64; D]) -> ([F; D], [F; D]) {
        let c = |k: usize| (i[k] - cells[k].0) as usize;
        (
            core::array::from_fn(|k| self.t[k][c(k)].clone()),
            core::array::from_fn(|k| self.u[k][c(k)].clone()),
        )
    }
}

/// Per-cell or per-corner values: at most `2^D` of them, inline up to `D = 3` (the
/// noise of points and vectors), so the affine noise makes no heap allocation.
pub(crate) type Cells<T> = SmallVec<[T; 8]>;

pub(crate) struct Boxed<const D: usize> {
    pub(crate) lo: [f64; D],
    pub(crate) hi: [f64; D],
    pub(crate) dec: Decoration,
    pub(crate) entire: bool,
}

/// The bounds of the inputs of a box, their decoration, and whether one is unbounded.
pub(crate) fn boxed<S: Scalar, const D: usize>(p: &[S; D]) -> Boxed<D> {
    let mut b = Boxed {
        lo: [0.0; D],
        hi: [0.0; D],
        dec: Decoration::Defined,
        entire: false,
    };
    for k in 0..D {
        let iv = p[k].bounds();
        b.lo[k] = iv.lo();
        b.hi[k] = iv.hi();
        b.dec = b.dec.combine(iv.decoration());
        b.entire |= !(iv.lo().is_finite() && iv.hi().is_finite());
    }
    b
}

/// The paper's affine snoise (see the module docs): clamp to each covered
/// cell, evaluate, and combine the cells by their hull (`join = false`, the
/// paper's "combine the ranges") or by [`join`] (`join = true`).
pub fn snoise_paper<const D: usize>(
    p: &[Affine; D],
    lattice: &Lattice<D>,
    join_cells: bool,
) -> Affine {
    let bx = boxed(p);
    if bx.entire {
        return full(bx.dec);
    }
    let Some(cells) = box_cells(&bx.lo, &bx.hi) else {
        return full(bx.dec);
    };
    let cnt = counts(&cells);
    if cnt.iter().any(|&c| c > 2) {
        return full(bx.dec);
    }
    let inv = Affine::constant(INV_BOUND[D - 1]);
    let mut forms: Cells<Affine> = SmallVec::with_capacity(1 << D);
    let mut ok = true;
    for_each_cell(&cells, |i| {
        let mut t: [Affine; D] = core::array::from_fn(|_| Affine::constant(0.0));
        for k in 0..D {
            let fi = i[k] as f64;
            // `Scalar::clamp` takes f32 limits: exact below 2^24.
            if fi.abs() > 1.6e7 {
                ok = false;
                return;
            }
            let xk = if cnt[k] == 2 {
                p[k].clamp(fi as f32, (fi + 1.0) as f32)
            } else {
                p[k].clone()
            };
            t[k] = xk - Affine::constant(fi);
        }
        let w = lattice.cell(i);
        forms.push(formula_in_cell(&w, &t, true) * inv.clone());
    });
    if !ok {
        return full(bx.dec);
    }
    if forms.len() == 1 {
        return forms.swap_remove(0).with_decoration(bx.dec);
    }
    if join_cells {
        return join(&forms, &input_symbols(p), bx.dec);
    }
    let mut hull: Option<R> = None;
    for f in forms.iter() {
        let b = f.bounds();
        let e = R::new(b.lo(), b.hi());
        hull = Some(hull.map_or(e, |h| h.hull(e)));
    }
    match hull {
        Some(h) => from_r(h.clamp(-1.0, 1.0), bx.dec),
        None => full(bx.dec),
    }
}

/// The cross-cell mean-value affine snoise (see the module docs).
pub fn snoise_mean_value<const D: usize>(p: &[Affine; D], lattice: &Lattice<D>) -> Affine {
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
    let z0 = nc.mid();
    let mut err = nc.rad();
    let mut terms: SmallVec<[(Symbol, f64); 48]> = SmallVec::new();
    for k in 0..D {
        let jk = j[k].scale(inv);
        let s = jk.mid();
        let dev = sub_up(jk.hi, s).max(sub_up(s, jk.lo));
        err = add_up(err, mul_up(dev, p[k].radius()));
        if s != 0.0 {
            for &(sym, c) in p[k].terms() {
                let v = s * c;
                err = add_up(err, rounding_error(v));
                terms.push((sym, v));
            }
        }
    }
    // The inputs share symbols: sum each symbol's contributions here (the
    // rounding of every sum, at most `u |sum| + eta`, goes into `err`), so that
    // only the union of the inputs' symbols reaches `from_terms` and stays
    // inline. `|a + b| <= |a| + |b|`, so the radius only shrinks.
    terms.sort_unstable_by_key(|t| t.0);
    let mut merged: SmallVec<[(Symbol, f64); 49]> = SmallVec::new();
    for (sym, v) in terms {
        match merged.last_mut() {
            Some(last) if last.0 == sym => {
                last.1 += v;
                err = add_up(err, rounding_error(last.1));
            }
            _ => merged.push((sym, v)),
        }
    }
    let mut terms = merged;
    let mut radius_bound = err;
    for t in terms.iter() {
        radius_bound = add_up(radius_bound, t.1.abs());
    }
    // (NaN-safe: a NaN bound also takes the full range.)
    if radius_bound.is_nan() || radius_bound >= 1.0 + z0.abs() || !err.is_finite() {
        // The full range [-1, 1] is narrower.
        return full(bx.dec);
    }
    terms.push((fresh_symbol(), err));
    Affine::from_terms(z0, terms).with_decoration(bx.dec)
}

/// The input symbols of a box, sorted and unique: at most three inputs of up to 16
/// terms each stay inline.
type Symbols = SmallVec<[Symbol; 48]>;

/// The input symbols of a box (sorted, unique).
fn input_symbols<const D: usize>(p: &[Affine; D]) -> Symbols {
    let mut v: Symbols = p
        .iter()
        .flat_map(|x| x.terms().iter().map(|t| t.0))
        .collect();
    v.sort_unstable();
    v.dedup();
    v
}

/// `|a - b|`, rounded up.
#[inline]
fn abs_diff_up(a: f64, b: f64) -> f64 {
    let d = (a - b).abs();
    add_up(d, rounding_error(d))
}

/// The join of forms `A_i` that each enclose the target on part of the box:
/// a common part `L` over the input symbols (the midpoints of the forms'
/// coefficients) and one fresh symbol of radius
/// `max_i (|A_i0 - L_0| + sum_s |A_is - L_s| + free_i)`, `free_i` the radius of
/// `A_i`'s other symbols. For `x` in the part of `A_i`, the target lies in
/// `A_i = L + (A_i - L)` and `|A_i - L| <=` that radius.
pub fn join(forms: &[Affine], inputs: &[Symbol], dec: Decoration) -> Affine {
    if forms.iter().any(|f| f.is_entire()) {
        return Affine::entire().with_decoration(dec);
    }
    let coef = |f: &Affine, s: Symbol| f.terms().iter().find(|t| t.0 == s).map_or(0.0, |t| t.1);
    let mid = |vals: &mut dyn Iterator<Item = f64>| {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in vals {
            lo = lo.min(v);
            hi = hi.max(v);
        }
        0.5 * lo + 0.5 * hi
    };
    let l0 = mid(&mut forms.iter().map(|f| f.center()));
    let ls: SmallVec<[f64; 48]> = inputs
        .iter()
        .map(|&s| mid(&mut forms.iter().map(|f| coef(f, s))))
        .collect();
    let mut dev = 0.0f64;
    for f in forms {
        let mut d = abs_diff_up(f.center(), l0);
        for (j, &s) in inputs.iter().enumerate() {
            d = add_up(d, abs_diff_up(coef(f, s), ls[j]));
        }
        for &(s, c) in f.terms() {
            if inputs.binary_search(&s).is_err() {
                d = add_up(d, c.abs());
            }
        }
        dev = dev.max(d);
    }
    let mut terms: SmallVec<[(Symbol, f64); 49]> = inputs
        .iter()
        .copied()
        .zip(ls)
        .filter(|t| t.1 != 0.0)
        .collect();
    terms.push((fresh_symbol(), dev));
    Affine::from_terms(l0, terms).with_decoration(dec)
}

/// The cross-cell join affine snoise: in each touched cell (at most two per
/// axis) the cell's *polynomial* (the formula with the unclamped fade) is
/// evaluated with affine operations on the unclamped input, which gives a
/// form valid over the whole box that equals the noise on the cell's part;
/// the forms are then [`join`]ed. The noise is C2, so neighbouring cells'
/// polynomials differ by `O(d^3)` at distance `d` from their border, and the
/// join of a small box across a border costs little more than one cell.
/// More than two cells per axis: the mean-value form.
pub fn snoise_cell_join<const D: usize>(p: &[Affine; D], lattice: &Lattice<D>) -> Affine {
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
    let inv = Affine::constant(INV_BOUND[D - 1]);
    let axes = AxisLocals::new(p, &cells);
    let mut forms: Cells<Affine> = SmallVec::with_capacity(1 << D);
    for_each_cell(&cells, |i| {
        let (t, u) = axes.at(&cells, i);
        let w = lattice.cell(i);
        forms.push(formula_in_cell_faded(&w, &t, &u) * inv.clone());
    });
    if forms.len() == 1 {
        return forms.swap_remove(0).with_decoration(bx.dec);
    }
    join(&forms, &input_symbols(p), bx.dec)
}

/// Sum of the magnitudes of the coefficients of symbols not among the inputs'
/// ([`AffineCarrier::uncorrelated_radius`]).
pub fn uncorrelated_radius<const D: usize>(y: &Affine, inputs: &[Affine; D]) -> f64 {
    AffineCarrier::uncorrelated_radius(y, inputs)
}

/// Affine snoise by the chosen method.
pub fn snoise_affine<const D: usize>(
    p: &[Affine; D],
    lattice: &Lattice<D>,
    method: Method,
) -> Affine {
    match method {
        Method::Paper => snoise_paper(p, lattice, false),
        Method::PaperJoin => snoise_paper(p, lattice, true),
        Method::MeanValue => snoise_mean_value(p, lattice),
        Method::CellJoin => snoise_cell_join(p, lattice),
        Method::LocalJoin => super::local::snoise_local(p, lattice),
        Method::Best => {
            let bx = boxed(p);
            if bx.entire {
                return full(bx.dec);
            }
            let cells = box_cells(&bx.lo, &bx.hi);
            // Any sound enclosure is at least half the spread of a few point
            // values wide, so a candidate whose free part is below that cannot
            // be beaten on it, and the (costly) others are skipped.
            let floor = spread_lower_bound(&bx, lattice);
            let cand = match cells.map(|c| counts(&c)) {
                // Up to two cells per axis the cell join beats the mean-value
                // form (every such row of the table but the quarter-cell one,
                // where the interval range below wins); taking the mean-value
                // form as a second candidate there changed no bake's within_*
                // by more than 0.0002 at 256^2 and cost eroded 1.12x the time
                // (BENCHMARKS.md, "The noise's local form").
                Some(cnt) if cnt.iter().all(|&n| n <= 2) => {
                    let local = snoise_local(p, lattice);
                    if uncorrelated_radius(&local, p) <= floor {
                        return local;
                    }
                    // Past the expansion's radius, the expansions of the
                    // patch's pieces merged (`split_taylor`).
                    match split_affine(p, &bx, lattice) {
                        Some(split) => Some(pick(p, [Some(local), Some(split)])),
                        None => Some(local),
                    }
                }
                // Past two cells on an axis the box is over a cell wide there,
                // and the mean-value form's interval gradient spans about its
                // whole range: its error `rad(J_k) r_k` alone passes the
                // noise's range, and the interval range below is kept anyway
                // (the table's last two rows).
                _ => None,
            };
            // The interval range of the box as a one-symbol form is the
            // fallback when a correlated form keeps more free width than it
            // (skipped, as above, when the candidate's free part is below the
            // floor).
            let cand = match cand {
                Some(c) if uncorrelated_radius(&c, p) <= floor => return c,
                c => c,
            };
            // Mixed mode: the box's interval range bounds the kept form too.
            // On wide boxes, split along the texel's patch (`patch`).
            let range = snoise_patch(&bx.lo, &bx.hi, lattice, || Patch::of_affine(p));
            let iv = from_r(range, bx.dec);
            pick(p, [cand, Some(iv)]).clip(Interval::new(range.lo, range.hi))
        }
    }
}

/// Half the spread of `snoise` over the corners of the box (and the
/// centre), minus a margin for the point rounding: a lower bound of the
/// radius of any enclosure. (It only steers the choice, never soundness.)
pub(crate) fn spread_lower_bound<const D: usize>(bx: &Boxed<D>, lattice: &Lattice<D>) -> f64 {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let corners = if D <= 2 { 1usize << D } else { 4 };
    for c in 0..corners {
        // Up to 4 corners: the main diagonal and the one with alternating ends.
        let pick_hi = |k: usize| match c {
            0 => false,
            1 => true,
            2 => k % 2 == 0,
            _ => k % 2 == 1,
        };
        let q: [f64; D] = core::array::from_fn(|k| if pick_hi(k) { bx.hi[k] } else { bx.lo[k] });
        let v = <f64 as Noise>::snoise_on(&q, lattice);
        lo = lo.min(v);
        hi = hi.max(v);
    }
    let q: [f64; D] = core::array::from_fn(|k| 0.5 * bx.lo[k] + 0.5 * bx.hi[k]);
    let v = <f64 as Noise>::snoise_on(&q, lattice);
    lo = lo.min(v);
    hi = hi.max(v);
    (0.5 * (hi - lo) - 1e-12).max(0.0)
}

/// The candidate with the least uncorrelated radius, then the least radius.
fn pick<const D: usize, const N: usize>(p: &[Affine; D], cands: [Option<Affine>; N]) -> Affine {
    let mut best: Option<(f64, f64, Affine)> = None;
    for c in cands.into_iter().flatten() {
        let (f, r) = (uncorrelated_radius(&c, p), c.radius());
        let better = match &best {
            None => true,
            Some((bf, br, _)) => f < *bf || (f == *bf && r < *br),
        };
        if better {
            best = Some((f, r, c));
        }
    }
    best.map(|b| b.2).expect("at least one candidate")
}

/// The split expansion ([`snoise_split_taylor_affine`]) where one
/// expansion's radius is passed.
fn split_affine<const D: usize>(
    p: &[Affine; D],
    bx: &Boxed<D>,
    lattice: &Lattice<D>,
) -> Option<Affine> {
    if box_radius(bx) <= TAYLOR_RADIUS_MAX {
        return None;
    }
    snoise_split_taylor_affine(p, bx, lattice)
}

impl Noise for Affine {
    fn snoise_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> Self {
        snoise_affine(p, lattice, Method::Best)
    }

    fn cellnoise_on<const D: usize>(p: &[Self; D]) -> Self {
        let bx = boxed(p);
        if bx.entire {
            return from_r(R::new(0.0, super::cellnoise::CELL_MAX), bx.dec);
        }
        from_r(cellnoise_box(&bx.lo, &bx.hi), bx.dec)
    }
}

/// The raw formula's gradient in one cell with affine operations, on the
/// unclamped local coordinates (the cell polynomial's gradient, valid over the
/// whole box): the reduction of [`perlin::raw_grad_in_cell`](super::perlin::raw_grad_in_cell)
/// with `fade'(t) = 30 (t (1 - t))^2` from affine products and the dedicated square.
pub(crate) fn formula_grad_in_cell<F: AffineCarrier, const D: usize>(
    w: &[[usize; 2]; D],
    t: &[F; D],
) -> [F; D] {
    let u: [F; D] = core::array::from_fn(|k| fade_affine_with(&t[k], false));
    let du: [F; D] =
        core::array::from_fn(|k| (t[k].clone() * t[k].rsub_f32(1.0)).sqr().mul_f32(30.0));
    let tm1: [F; D] = core::array::from_fn(|k| t[k].sub_f32(1.0));
    let n = 1usize << D;
    let mut v: Cells<F> = SmallVec::with_capacity(n);
    let mut gr: Cells<[F; D]> = SmallVec::with_capacity(n);
    let hs = Lattice::<D>::corner_hashes(w);
    for &h in hs.iter().take(n) {
        let g = gradient::<D>(h);
        let b = v.len();
        let mut s = F::cst(0.0);
        for k in 0..D {
            if g[k] != 0.0 {
                let d = if (b >> k) & 1 == 1 { &tm1[k] } else { &t[k] };
                s = s + d.mul_f32(g[k]);
            }
        }
        v.push(s);
        gr.push(core::array::from_fn(|k| F::cst(g[k])));
    }
    let mut m = n;
    for k in 0..D {
        m /= 2;
        for j in 0..m {
            let (a, b) = (v[2 * j].clone(), v[2 * j + 1].clone());
            let mut gj: [F; D] = core::array::from_fn(|l| {
                let (ga, gb) = (&gr[2 * j][l], &gr[2 * j + 1][l]);
                ga.clone() + u[k].clone() * (gb.clone() - ga.clone())
            });
            gj[k] = gj[k].clone() + du[k].clone() * (b.clone() - a.clone());
            v[j] = a.clone() + u[k].clone() * (b - a);
            gr[j] = gj;
        }
    }
    gr.swap_remove(0)
}

impl NoiseGradient for Affine {
    /// The value as [`Noise::snoise_on`]. The gradient: up to two cells per
    /// axis, each cell polynomial's gradient evaluated with affine operations
    /// (and [`join`]ed across cells), which keeps the correlation with the
    /// input symbols; beside it the interval gradient over the box as a form
    /// with one fresh symbol; per component the one with the smaller
    /// uncorrelated part. Beyond two cells per axis: the interval gradient.
    fn snoise_grad_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> (Self, [Self; D]) {
        let v = Self::snoise_on(p, lattice);
        let bx = boxed(p);
        let inv = INV_BOUND[D - 1];
        let j = raw_grad_box(&bx.lo, &bx.hi, lattice, true);
        let iv: [Affine; D] = core::array::from_fn(|k| from_r(j[k].scale(inv), bx.dec));
        if bx.entire {
            return (v, iv);
        }
        let Some(cells) = box_cells(&bx.lo, &bx.hi) else {
            return (v, iv);
        };
        if counts(&cells).iter().any(|&c| c > 2) {
            return (v, iv);
        }
        let invf = Affine::constant(inv);
        let mut per_cell: Cells<[Affine; D]> = SmallVec::with_capacity(1 << D);
        for_each_cell(&cells, |i| {
            let t: [Affine; D] =
                core::array::from_fn(|k| p[k].clone() - Affine::constant(i[k] as f64));
            let g = formula_grad_in_cell(&lattice.cell(i), &t);
            per_cell.push(core::array::from_fn(|k| g[k].clone() * invf.clone()));
        });
        let syms = input_symbols(p);
        let grads: [Affine; D] = core::array::from_fn(|k| {
            let forms: Cells<Affine> = per_cell.iter().map(|g| g[k].clone()).collect();
            let a = if forms.len() == 1 {
                forms[0].clone().with_decoration(bx.dec)
            } else {
                join(&forms, &syms, bx.dec)
            };
            // Mixed mode: the interval gradient bounds the kept form too.
            let r = j[k].scale(inv);
            pick(p, [Some(a), Some(iv[k].clone())]).clip(Interval::new(r.lo, r.hi))
        });
        (v, grads)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fade_chebyshev_is_sound_and_tight() {
        let mut s = 0.37f64;
        for _ in 0..3000 {
            s = (s * 997.0 + 0.123).fract();
            let a = s * 1.3 - 0.15;
            let w = (s * 7.77).fract().powi(3) * 0.6 + 1e-9;
            let b = a + w;
            for clamp in [true, false] {
                let (al, ze, de) = fade_chebyshev(a, b, clamp);
                let mut worst = 0.0f64;
                for i in 0..=400 {
                    let t = a + (b - a) * i as f64 / 400.0;
                    let f = if clamp { t.clamp(0.0, 1.0) } else { t }.fade();
                    let e = (f - (al * t + ze)).abs();
                    assert!(e <= de + 1e-15, "a={a} b={b} e={e} delta={de}");
                    worst = worst.max(e);
                }
                // Tight: the sampled error reaches most of delta (or delta is tiny).
                assert!(
                    worst >= 0.9 * de - 1e-12,
                    "a={a} b={b} worst={worst} delta={de}"
                );
            }
        }
    }
}
