//! Noise of a small box by its second-order Taylor expansion about the box
//! centre: one rigorous point evaluation (value, gradient, Hessian) instead of
//! the polynomial of every touched cell.
//!
//! # The bound
//! For `x = c + d` in the box (`c` the centre, `|d_k| <= r_k`),
//!
//! ```text
//! n(c + d) = n(c) + g . d + 1/2 d^T H d + R3,      |R3| <= sum_{|a| = 3} C_a r^a / a!
//! ```
//!
//! with `g`, `H` the gradient and Hessian at `c` (computed in `f64` with
//! a-priori rounding bounds, [`raw_hess_in_cell`], [`VALUE_ERROR`]) and `C_a` a
//! bound of `|d^a n|` valid everywhere. The expansion holds across cell
//! borders: with the quintic fade the noise is C2 (value, gradient and Hessian
//! agree on every face, see [`perlin`](super::perlin)), and its third
//! derivatives are bounded on every cell, so the Hessian is Lipschitz along the
//! segment from `c` to `x` and the integral form of the remainder,
//! `R3 = int_0^1 (1 - s)^2 / 2 D^3 n(c + s d)[d, d, d] ds`, gives the bound above.
//!
//! Inside one cell per axis `n` is a polynomial, so `D^3 n(c + s d)[d^3]` is
//! within `s sup |D^4 n [d^4]|` of its value at the centre, and
//!
//! ```text
//! |R3| <= sum_{|a| = 3} |T_a| r^a / a!  +  sum_{|b| = 4} C_b r^b / b!
//! ```
//!
//! with `T` the third derivatives at `c` ([`raw_third_in_cell`]): much tighter
//! than the global constants (typical third derivatives are a fraction of
//! `C_a`). The fourth-order `C_b` here are the constants below with each fade
//! derivative's maximum taken over the box's own local coordinates instead of
//! the whole cell (`fade_derivative_max_on`, `quartic_in_cell`): near a cell's
//! centre `fade''''` is near 0, near a face `fade'` is, and the global
//! constants take every maximum at once (they were most of the remainder on
//! the split expansion's pieces; BENCHMARKS.md, "The noise expansion's quadratic
//! term over the patch"). It is computed where the global bound exceeds 1 % of
//! the linear part `sum_k |g_k| r_k`, and the smaller of the two is kept.
//!
//! The linear part keeps the correlation with the inputs (`g_k (x_k - c_k)`
//! with the input forms themselves); the quadratic and cubic parts, the
//! point value's rounding and the gradient's enclosure width go into the
//! carrier's uncorrelated part. The quadratic part is bounded term by term over
//! the box: `1/2 H_jj d_j^2` lies between 0 and `1/2 H_jj r_j^2` (centre
//! `H_jj r_j^2 / 4`), `H_jl d_j d_l` (j < l) within `|H_jl| r_j r_l`; and, where
//! the caller gives the inputs' patch ([`Patch`]: `raa`'s noise, every piece of
//! [`split_taylor`](super::split_taylor), the public [`snoise_taylor`]), over
//! the patch `d = a s + b t + e`: the exact range of the quadratic form `1/2 (a s + b
//! t)^T H (a s + b t)` over the square plus bounds of the terms in `e`
//! (`quadratic_over_patch`). The intersection of the two is kept. On a
//! surface's tilted patch the box's terms add up where the patch's cancel:
//! over random tilted patches and Hessians the patch's bound is 0.35 of the
//! box's width (median, `tests::the_patch_bound_holds_and_beats_the_box`).
//!
//! # The third-derivative constants
//! In a cell `n = sum_b W_b(t) L_b(t)`, `W_b = prod_k w_bk(t_k)` (`w = fade` or
//! `1 - fade`), `L_b = g_b . (t - b)` linear, every gradient component in
//! `[-1, 1]`. Leibniz's rule, with `L_b` linear:
//!
//! ```text
//! d^a (W_b L_b) = (d^a W_b) L_b + sum_m a_m (d^(a - e_m) W_b) g_bm.
//! ```
//!
//! Let `F_j = max |fade^(j)|` on `[0, 1]`: `F_0 = 1`, `F_1 = 15/8`, `F_2 = 10/sqrt(3)`,
//! `F_3 = 60`, and `#a` the number of axes with `a_k > 0`. The weights of the
//! other axes sum to 1 over their corners; each axis with `a_k > 0` has two
//! corners of equal `|w^(a_k)|`. With `|L_b| <= sum_m |t_m - b_m|`,
//! `sum_(b_m) |t_m - b_m| = 1` on an axis with `a_m > 0`, and `(1 - u) t + u (1 - t) <= 1/2`
//! on the others (the lemma of [`bound`](super::bound)):
//!
//! ```text
//! sum_b |d^a W_b| |L_b|       <= prod_k F_(a_k) * 2^(#a - 1) * D
//! sum_b |d^(a-e_m) W_b| |g_bm| <= prod_k F_((a - e_m)_k) * 2^(#(a - e_m))
//! ```
//!
//! and `C_a` is the first plus `sum_m a_m` times the second, for any order
//! `|a|` (with `F_4 = 360` for the fourth-order constants). In 1-D,
//! `C_3 = 60 + 3 * 2 * 10/sqrt(3) = 94.6` (the true maximum of `|n'''|` is above 40).

use affine_core::round::{add_up, mul_up, sub_down, sub_up};
use affine_core::{AffineCarrier, Interval};

use super::affine::{boxed, Boxed};
use super::bound::{INV_BOUND, RAW_GRAD_BOUND};
use super::patch::{OnPatch, Patch};
use super::perlin::{raw_hess_in_cell, raw_third_in_cell, Lattice};
use super::rig::R;

/// Bounds of the rounding error of the raw noise's value, gradient entries and
/// Hessian entries evaluated in `f64` at exact local coordinates `t` in
/// `[0, 1]` ([`raw_hess_in_cell`] on `f64`). A priori (unit roundoff
/// `u = 2^-53`): the corner values `g . (t - b)` have `|v| <= 4` and error
/// `<= 20u`; `fade`, `fade'`, `fade''` are products of at most six rounded
/// factors of `t`, `1 - t`, `1 - 2t`, error `<= 10u` times their bounds
/// (`F_j` below); each lerp `a + u (b - a) = (1 - u) a + u b` carries the
/// larger of its inputs' errors plus `|b - a| <= 8` times the fade's error and
/// three roundings. Over at most four levels that is `<= 1.1e-12` for the
/// value, `<= 2e-11` for the gradient (`|g_j| <= 61`) and `<= 1e-9` for the
/// Hessian (`|H_jl| <= 2100`); the constants leave a factor of ten or more,
/// and `tests::f64_evaluation_within_its_error_bounds` checks them against the
/// outward-rounded evaluation.
pub const VALUE_ERROR: f64 = 1e-10;
/// See [`VALUE_ERROR`].
pub const GRADIENT_ERROR: f64 = 1e-9;
/// See [`VALUE_ERROR`].
pub const HESSIAN_ERROR: f64 = 1e-8;
/// The third derivatives' rounding (`|T| <= 4000` after four levels of the
/// same recursion); checked like the others.
pub const THIRD_ERROR: f64 = 1e-7;

/// `x` rounded to the grid of `g = ulp(2 max(|x|, 1))`, a power of two: then
/// `x - floor(x)` is a multiple of `g` below 1, so the local coordinate is
/// exact (the expansion point moves by at most `g / 2`, and the box radius is
/// measured from the moved point).
fn on_grid(x: f64) -> f64 {
    let exponent = (2.0 * x.abs().max(1.0)).to_bits() >> 52;
    let g = f64::from_bits((exponent - 52) << 52);
    (x / g).round() * g
}

/// The largest `r_k` of the box of `p` (half its widest side).
pub(crate) fn box_radius<const D: usize>(bx: &Boxed<D>) -> f64 {
    (0..D)
        .map(|k| 0.5 * (bx.hi[k] - bx.lo[k]))
        .fold(0.0, f64::max)
}

/// Upper bounds of `max |fade^(j)|` on `[0, 1]`, `j = 0..4`: `1`, `15/8` (at 1/2),
/// `10/sqrt(3) = 5.77350269...` (at `(3 - sqrt(3))/6`), `60` (at 0 and 1), `360`
/// (`fade'''' = 720 t - 360`, at 0 and 1).
const FADE_DERIVATIVE_MAX: [f64; 5] = [1.0, 1.875, 5.773_502_7, 60.0, 360.0];

/// The widest box (largest `r_k`, in lattice cells) the expansion is tried on:
/// past a tenth of a cell the cubic term (`C_3 r^3 / 6`) outgrows what the
/// cells' polynomials give.
pub const TAYLOR_RADIUS_MAX: f64 = 0.1;

/// The box radius (largest `r_k`, per dimension `D = 1..4`) up to which the
/// expansion is taken alone: below it, it is measured no wider than the
/// cells' polynomials and the mean-value form on inputs with an error term
/// (what a shader's coordinates carry), within 3 % of them on inputs without
/// (medians over random boxes, `tests/noise_raa.rs`), at a fraction of their
/// cost. Median radius ratios, Taylor / the best of the others, inputs with
/// an error term (without):
///
/// | D | r = 0.003 | 0.01 | 0.02 | 0.03 | 0.05 | 0.09 |
/// |---|---|---|---|---|---|---|
/// | 1 | 0.98 (1.00) | 0.94 (0.99) | 0.90 (0.98) | 0.86 (0.97) | 0.85 (0.99) | 0.87 (1.04) |
/// | 2 | 0.96 (0.99) | 0.89 (0.97) | 0.81 (0.92) | 0.75 (0.90) | 0.70 (0.93) | 0.83 (1.08) |
/// | 3 | 0.94 (0.97) | 0.81 (0.90) | 0.71 (0.83) | 0.66 (0.81) | 0.64 (0.85) | 0.92 (1.40) |
/// | 4 | 0.91 (0.94) | 0.74 (0.81) | 0.61 (0.72) | 0.58 (0.69) | 0.64 (0.84) | 1.90 (1.88) |
///
/// (measured with the patch's quadratic bound.) The 3-D threshold was 0.03
/// before that bound (the table's 3-D row was then 0.69 (0.89) at 0.03 and 0.67
/// (0.95) at 0.05); at 0.05 the `raa` texel of blue marble runs 2.3 % fewer
/// instructions and granite's 2.8 %, for 5 and 12 of 196608 colour values
/// leaving a limit at 256^2 (BENCHMARKS.md, "The noise expansion's quadratic
/// term over the patch").
///
/// (Boxes inside one cell take the cubic remainder from the third derivatives
/// at the centre; those across a border, more frequent as `r` grows, the
/// global constants.)
pub const TAYLOR_ALONE: [f64; 4] = [0.05, 0.05, 0.05, 0.02];

/// `prod_k F_(a_k)` (axis `k`'s maxima `fade_max[k]`) and the number of
/// `a_k > 0`.
const fn weight_derivative_bound<const D: usize>(
    a: &[usize; D],
    fade_max: &[[f64; 5]; D],
) -> (f64, u32) {
    let mut p = 1.0f64;
    let mut active = 0;
    let mut k = 0;
    while k < D {
        p *= fade_max[k][a[k]];
        active += (a[k] > 0) as u32;
        k += 1;
    }
    (p, active)
}

/// `C_a`: a bound of `|d^a n|` (`|a| >= 1`) for the raw noise, everywhere in a
/// cell (module docs), in plain arithmetic (products and sums of a few small
/// positive numbers: relative error below `2^-48`, which [`Table`] covers).
const fn derivative_bound<const D: usize>(a: &[usize; D]) -> f64 {
    derivative_bound_on(a, &[FADE_DERIVATIVE_MAX; D])
}

/// [`derivative_bound`] with the fade derivatives' maxima per axis
/// `fade_max[k][j]` in place of the global ones: a bound of `|d^a n|` over
/// the part of a cell where each local coordinate stays in the range those
/// maxima hold for (the module docs' derivation bounds each factor
/// `|w^(j)(t_k)|` by its maximum and nothing else). [`Quartic`]'s weights are
/// held to it by the tests.
const fn derivative_bound_on<const D: usize>(a: &[usize; D], fade_max: &[[f64; 5]; D]) -> f64 {
    let (p, active) = weight_derivative_bound(a, fade_max);
    // prod F * 2^(#a - 1) * D (#a >= 1 since |a| >= 1).
    let mut c = p * (1u64 << (active - 1)) as f64 * D as f64;
    let mut m = 0;
    while m < D {
        if a[m] > 0 {
            let mut b = *a;
            b[m] -= 1;
            let (q, act) = weight_derivative_bound(&b, fade_max);
            c += a[m] as f64 * q * (1u64 << act) as f64;
        }
        m += 1;
    }
    c
}

/// The terms of a Taylor remainder of order `N` (3 or 4), one per multi-index
/// `|a| = N` (at most 35, for `D = N = 4`): the axes `i_1 <= ... <= i_N` and
/// `C_a / a!`, raised by `2^-40` relative to cover the rounding of their
/// computation.
struct Table<const D: usize, const N: usize> {
    axes: [[usize; 4]; 35],
    coef: [f64; 35],
    len: usize,
}

impl<const D: usize, const N: usize> Table<D, N> {
    const TABLE: Table<D, N> = Self::build();

    const fn build() -> Table<D, N> {
        let mut t = Table {
            axes: [[0; 4]; 35],
            coef: [0.0; 35],
            len: 0,
        };
        // Every N-tuple of axes in increasing order, from a counter in base D.
        let mut code = 0;
        while code < D.pow(N as u32) {
            let mut idx = [0usize; 4];
            let mut x = code;
            let mut ordered = true;
            let mut k = 0;
            while k < N {
                idx[k] = x % D;
                x /= D;
                if k > 0 && idx[k] < idx[k - 1] {
                    ordered = false;
                }
                k += 1;
            }
            if ordered {
                let mut a = [0usize; D];
                let mut k = 0;
                while k < N {
                    a[idx[k]] += 1;
                    k += 1;
                }
                let mut factorial = 1.0;
                let mut k = 0;
                while k < D {
                    factorial *= [1.0, 1.0, 2.0, 6.0, 24.0][a[k]];
                    k += 1;
                }
                t.axes[t.len] = idx;
                t.coef[t.len] =
                    derivative_bound(&a) / factorial * (1.0 + 1.0 / (1u64 << 40) as f64);
                t.len += 1;
            }
            code += 1;
        }
        t
    }
}

/// `sum_{|a| = N} C_a r^a / a!`, `N` = 3 or 4: the bound of the Taylor
/// remainder of order `N` of the raw noise over the box of radii `r` about its
/// centre. A sum of at most 35 positive products of five factors, rounded to
/// nearest: relative error below `2^-46`, covered by the final `2^-40` (plus
/// the smallest normal, for underflow).
fn remainder<const D: usize, const N: usize>(r: &[f64; D]) -> f64 {
    let table = &Table::<D, N>::TABLE;
    let mut sum = 0.0f64;
    for e in 0..table.len {
        let mut term = table.coef[e];
        for k in 0..N {
            term *= r[table.axes[e][k]];
        }
        sum += term;
    }
    sum * (1.0 + 1.0 / (1u64 << 40) as f64) + f64::MIN_POSITIVE
}

/// `sum_{|a| = 3} C_a r^a / a!`: the bound of the cubic remainder of the raw
/// noise over the box of radii `r` about its centre, wherever the box lies.
pub fn cubic_remainder<const D: usize>(r: &[f64; D]) -> f64 {
    remainder::<D, 3>(r)
}

/// The cubic remainder over a box inside one cell: `n` is a polynomial there,
/// so the third derivative along the segment is its value `T` at the centre
/// plus at most the fourth-derivative bound times the distance, and the
/// integral form of the remainder gives
/// `sum_{|a| = 3} |T_a| r^a / a! + sum_{|b| = 4} C_b r^b / b!`
/// (`|T_a|` raised by [`THIRD_ERROR`]).
fn cubic_remainder_in_cell<const D: usize>(
    third: &[[[f64; D]; D]; D],
    r: &[f64; D],
    fade_max: &[[f64; 5]; D],
) -> f64 {
    let table = &Table::<D, 3>::TABLE;
    let mut sum = 0.0f64;
    for e in 0..table.len {
        let [i, j, l, _] = table.axes[e];
        // 1 / a! for the multi-index of (i, j, l).
        let factorial = if i == l {
            6.0
        } else if i == j || j == l {
            2.0
        } else {
            1.0
        };
        sum += (third[i][j][l].abs() + THIRD_ERROR) / factorial * r[i] * r[j] * r[l];
    }
    sum * (1.0 + 1.0 / (1u64 << 40) as f64) + f64::MIN_POSITIVE + quartic_in_cell(r, fade_max)
}

/// Upper bounds of `max |fade^(j)|`, `j = 0..4`, over local coordinates in
/// `[t0, t1]` (inside `[0, 1]`), never above the global ones
/// ([`FADE_DERIVATIVE_MAX`]). With `fade' = 30 t^2 (1 - t)^2` (largest at
/// 1/2), `fade'' = 60 t (1 - t) (1 - 2 t)` (extremes `+-10/sqrt(3)` at `(3 -+
/// sqrt(3)) / 6`), `fade''' = 60 (6 t^2 - 6 t + 1)` (extreme -30 at 1/2) and
/// `fade'''' = 720 t - 360`, each is largest in magnitude at an end of the
/// range or at an interior critical point. Evaluated to nearest with at most
/// six roundings of terms below 720 in magnitude, so within `1e-12` of the
/// exact values; that much is added.
fn fade_derivative_max_on(t0: f64, t1: f64) -> [f64; 5] {
    let d1 = |t: f64| 30.0 * t * t * (1.0 - t) * (1.0 - t);
    let d2 = |t: f64| (60.0 * t * (1.0 - t) * (1.0 - 2.0 * t)).abs();
    let d3 = |t: f64| (60.0 * (6.0 * t * t - 6.0 * t + 1.0)).abs();
    let d4 = |t: f64| (720.0 * t - 360.0).abs();
    let inside = |x: f64| t0 <= x && x <= t1;
    let mut m = [
        1.0,
        d1(t0).max(d1(t1)),
        d2(t0).max(d2(t1)),
        d3(t0).max(d3(t1)),
        d4(t0).max(d4(t1)),
    ];
    if inside(0.5) {
        m[1] = m[1].max(1.875);
        m[3] = m[3].max(30.0);
    }
    // The zeros of fade''' (where |fade''| peaks), `(3 -+ sqrt(3)) / 6` within 1e-15: tested
    // with a margin, so the extreme is taken whenever one is in the range.
    let (c1, c2) = (0.211_324_865_405_187, 0.788_675_134_594_813);
    if t0 <= c1 + 1e-9 && c1 - 1e-9 <= t1 || t0 <= c2 + 1e-9 && c2 - 1e-9 <= t1 {
        m[2] = m[2].max(5.773_502_7);
    }
    for j in 1..5 {
        m[j] = (m[j] + 1e-12).min(FADE_DERIVATIVE_MAX[j]);
    }
    m
}

/// `sum_{|b| = 4} C_b r^b / b!` with each `C_b` ([`derivative_bound`]'s
/// formula) from the fade derivatives' maxima over the box's own local
/// coordinates (`fade_max`, per axis) instead of over the whole cell: a bound
/// of `sup |D^4 n [d^4]| / 24` over a box inside one cell. Near a cell's
/// centre the fade's fourth derivative is near 0 and its first near its
/// maximum, near a face the other way round, so the products are much smaller
/// than the global constants' (which take every maximum at once). Plain
/// arithmetic on positive numbers, raised by `2^-40` as [`remainder`] is.
fn quartic_in_cell<const D: usize>(r: &[f64; D], fade_max: &[[f64; 5]; D]) -> f64 {
    let table = &Quartic::<D>::TABLE;
    let product = |a: &[usize; 4]| {
        let mut p = 1.0f64;
        for k in 0..D {
            p *= fade_max[k][a[k]];
        }
        p
    };
    let mut sum = 0.0f64;
    for e in 0..table.len {
        let a = &table.exps[e];
        // C_a / a! = w0 prod F(a) + sum_m w_m prod F(a - e_m).
        let mut c = table.w0[e] * product(a);
        for m in 0..D {
            if a[m] > 0 {
                let mut b = *a;
                b[m] -= 1;
                c += table.wm[e][m] * product(&b);
            }
        }
        let [i, j, k, l] = table.axes[e];
        sum += c * r[i] * r[j] * r[k] * r[l];
    }
    sum * (1.0 + 1.0 / (1u64 << 40) as f64) + f64::MIN_POSITIVE
}

/// The multi-indices `|a| = 4` of [`Table`] with the weights of
/// [`derivative_bound_on`]'s two parts divided by `a!`: `w0 = 2^(#a - 1) D /
/// a!` and `w_m = a_m 2^#(a - e_m) / a!` (each within `2^-52` relative, which
/// [`quartic_in_cell`]'s final raise covers), so that a box's constants are
/// products of its fade maxima and nothing else.
struct Quartic<const D: usize> {
    axes: [[usize; 4]; 35],
    exps: [[usize; 4]; 35],
    w0: [f64; 35],
    wm: [[f64; 4]; 35],
    len: usize,
}

impl<const D: usize> Quartic<D> {
    const TABLE: Quartic<D> = Self::build();

    const fn build() -> Quartic<D> {
        let t = &Table::<D, 4>::TABLE;
        let mut q = Quartic {
            axes: t.axes,
            exps: [[0; 4]; 35],
            w0: [0.0; 35],
            wm: [[0.0; 4]; 35],
            len: t.len,
        };
        let mut e = 0;
        while e < t.len {
            let mut a = [0usize; 4];
            let mut k = 0;
            while k < 4 {
                a[t.axes[e][k]] += 1;
                k += 1;
            }
            let (mut factorial, mut active) = (1.0f64, 0u32);
            let mut k = 0;
            while k < D {
                factorial *= [1.0, 1.0, 2.0, 6.0, 24.0][a[k]];
                active += (a[k] > 0) as u32;
                k += 1;
            }
            q.exps[e] = a;
            q.w0[e] = (1u64 << (active - 1)) as f64 * D as f64 / factorial;
            let mut m = 0;
            while m < D {
                if a[m] > 0 {
                    let act = active - (a[m] == 1) as u32;
                    q.wm[e][m] = a[m] as f64 * (1u64 << act) as f64 / factorial;
                }
                m += 1;
            }
            e += 1;
        }
        q
    }
}

/// The quadratic term `1/2 d^T H d`, `d = x - c`, over the inputs' patch
/// `x = x0 + a s + b t +- r` (`None` in one dimension, where the patch's bound
/// is the box's). With `d = L + e`, `L = a s + b t` and `|e_k| <= rho_k` (the
/// rest `r_k`, plus the centre's move `x0_k - c_k` onto its grid):
///
/// ```text
/// 1/2 d^T H d = A s^2 + 2 B s t + C t^2 + e^T H L + 1/2 e^T H e,
/// A = 1/2 a^T H a,  B = 1/2 a^T H b,  C = 1/2 b^T H b,
/// ```
///
/// with `s^2`, `t^2` in `[0, 1]` and `s t` in `[-1, 1]`, `|e^T H L| <= sum_j
/// rho_j (|(H a)_j| + |(H b)_j|)` and `|e^T H e| <= sum_jl |H_jl| rho_j rho_l`.
/// The box's bound takes every axis on its own, `|H_jl| r_j r_l` with `r_k =
/// |a_k| + |b_k| + rho_k`; on a patch tilted against the lattice's axes (a
/// sphere's texel) the patch's terms cancel where the box's add up (and where
/// `a` and `b` are nearly parallel the box is the tighter: the caller keeps
/// both).
///
/// Rounding: `2 A = a . (H a)` (and `2 B`, `2 C`) is two nested sums of
/// products evaluated to nearest, at most `2 D` roundings along each path:
/// within `gamma_(2 D) a^T |H| a` (below `2^-48` of it for `D <= 4`) of its
/// value with the computed `h`, and the Hessian's own error adds
/// `HESSIAN_ERROR (sum |a|)^2` (and likewise). The two bounds of the rest
/// are sums of non-negative products, raised by `2^-44` relative.
fn quadratic_over_patch<const D: usize>(
    patch: &Patch<D>,
    c: &[f64; D],
    h: &[[f64; D]; D],
) -> Option<R> {
    use affine_core::round::finite::{add_up, sub_down, sub_up};
    if D == 1 {
        // A line's patch is its box: `1/2 h (a s + b t + e)^2` has the box's range.
        return None;
    }
    let mut a = [0.0f64; D];
    let mut b = [0.0f64; D];
    let mut rho = [0.0f64; D];
    for k in 0..D {
        let x0 = patch.c[k];
        a[k] = patch.a[k];
        b[k] = patch.b[k];
        rho[k] = add_up(sub_up(x0, c[k]).max(sub_up(c[k], x0)), patch.r[k]);
    }
    // H a, H b, and |H| a, |H| b with |H| raised by the Hessian's rounding.
    let (mut ha, mut hb) = ([0.0f64; D], [0.0f64; D]);
    let (mut ha_mag, mut hb_mag, mut hr_mag) = ([0.0f64; D], [0.0f64; D], [0.0f64; D]);
    for j in 0..D {
        for l in 0..D {
            let hm = h[j][l].abs() + HESSIAN_ERROR;
            ha[j] += h[j][l] * a[l];
            hb[j] += h[j][l] * b[l];
            ha_mag[j] += hm * a[l].abs();
            hb_mag[j] += hm * b[l].abs();
            hr_mag[j] += hm * rho[l];
        }
    }
    // A, B, C (doubled) and the sums of their terms' magnitudes, which
    // bound their rounding (2 D roundings along each nested sum) and, with
    // the Hessian's error inside `|H|`, the Hessian's part.
    let (mut aa, mut ab, mut bb) = (0.0f64, 0.0f64, 0.0f64);
    let (mut aa_abs, mut ab_abs, mut bb_abs) = (0.0f64, 0.0f64, 0.0f64);
    let (mut cross, mut rest) = (0.0f64, 0.0f64);
    for j in 0..D {
        aa += a[j] * ha[j];
        ab += a[j] * hb[j];
        bb += b[j] * hb[j];
        aa_abs += a[j].abs() * ha_mag[j];
        ab_abs += a[j].abs() * hb_mag[j];
        bb_abs += b[j].abs() * hb_mag[j];
        cross += rho[j] * (ha_mag[j] + hb_mag[j]);
        rest += rho[j] * hr_mag[j];
    }
    const REL: f64 = 1.0 / (1u64 << 48) as f64;
    const RAISE: f64 = 1.0 + 1.0 / (1u64 << 44) as f64;
    // The computed value is within `REL` of its terms' magnitudes of its
    // value with the computed `h`, which is within `HESSIAN_ERROR` times the
    // products of the coefficients' sums of the exact one.
    let (sa, sb) = (
        a.iter().map(|x| x.abs()).sum::<f64>() * RAISE,
        b.iter().map(|x| x.abs()).sum::<f64>() * RAISE,
    );
    let enclose = |v: f64, abs: f64, hess: f64| {
        let e = (abs * REL + hess * HESSIAN_ERROR) * RAISE + f64::MIN_POSITIVE;
        R::new(sub_down(v, e), add_up(v, e))
    };
    let aa = enclose(aa, aa_abs, sa * sa);
    let ab = enclose(ab, ab_abs, sa * sb);
    let bb = enclose(bb, bb_abs, sb * sb);
    // 1/2 (aa s^2 + 2 ab s t + bb t^2) + e^T H L + 1/2 e^T H e.
    let spread = (cross + 0.5 * rest) * RAISE + f64::MIN_POSITIVE;
    Some(square_range(aa, ab, bb).scale(0.5) + R::new(-spread, spread))
}

/// The range of `q(s, t) = aa s^2 + 2 ab s t + bb t^2` over `[-1, 1]^2`, for
/// coefficients known as enclosures. A quadratic form's extremes on the
/// square lie at its corners (`aa + bb +- 2 ab`), at the origin (its only
/// interior critical value, 0, also along a degenerate form's null line) or
/// inside an edge: on `s = +-1`, `g(t) = aa +- 2 ab t + bb t^2` has its one
/// critical value `aa - ab^2 / bb`, a minimum where `bb > 0` (a maximum where
/// `bb < 0`), inside the edge only if `|ab| <= |bb|` (likewise on `t = +-1`
/// with `aa` and `bb` exchanged). Where `bb`'s sign is not known, the edge is
/// bounded term by term. Each bound is outward rounded (the branch-free
/// steps of `round::finite`: every input is finite; an edge value that
/// overflows gives an infinite end, which the box's bound then cuts).
fn square_range(aa: R, ab: R, bb: R) -> R {
    use affine_core::round::finite::{add_down, add_up, div_up, mul_up, sub_down};
    let two_ab = ab.scale(2.0);
    let mut range = R::point(0.0).hull(aa + bb + two_ab).hull(aa + bb - two_ab);
    let m = ab.mag();
    let m_low = if ab.lo <= 0.0 && ab.hi >= 0.0 {
        0.0
    } else {
        ab.lo.abs().min(ab.hi.abs())
    };
    let m2 = mul_up(m, m);
    // The edges where the variable part has coefficient `v` and the fixed
    // part `f` (s = +-1: f = aa, v = bb; t = +-1: f = bb, v = aa).
    for (f, v) in [(aa, bb), (bb, aa)] {
        if m_low > v.mag() {
            // The critical point is outside the edge: the corners hold it.
            continue;
        }
        if v.lo > 0.0 {
            range = range.hull(R::point(sub_down(f.lo, div_up(m2, v.lo))));
        } else if v.hi < 0.0 {
            range = range.hull(R::point(add_up(f.hi, div_up(m2, -v.hi))));
        } else {
            let two_m = mul_up(2.0, m);
            range = range.hull(R::new(
                add_down(sub_down(f.lo, two_m), v.lo.min(0.0)),
                add_up(add_up(f.hi, two_m), v.hi.max(0.0)),
            ));
        }
    }
    range
}

/// The expansion of `snoise` over the box of `p` (see the module docs), or
/// `None` when the box is unbounded, wider than [`TAYLOR_RADIUS_MAX`] or too
/// far out for exact local coordinates.
/// The quadratic term is bounded over the inputs' patch too ([`OnPatch`]).
pub fn snoise_taylor<F: OnPatch, const D: usize>(p: &[F; D], lattice: &Lattice<D>) -> Option<F> {
    let bx = boxed(p);
    if bx.entire {
        return None;
    }
    snoise_taylor_in(p, &bx, lattice, Some(&F::patch(p)))
}

/// [`snoise_taylor`] with the box of `p` already at hand (its bounds `bx`).
pub(crate) fn snoise_taylor_in<F: AffineCarrier, const D: usize>(
    p: &[F; D],
    bx: &Boxed<D>,
    lattice: &Lattice<D>,
    patch: Option<&Patch<D>>,
) -> Option<F> {
    if bx.entire {
        return None;
    }
    let mut c = [0.0f64; D];
    let mut r = [0.0f64; D];
    let mut cell = [0i64; D];
    let mut t = [0.0f64; D];
    for k in 0..D {
        if p[k].center().abs() >= 1.0e12 || p[k].center().is_nan() {
            return None;
        }
        c[k] = on_grid(p[k].center());
        r[k] = sub_up(bx.hi[k], c[k]).max(sub_up(c[k], bx.lo[k]));
        if r[k] > TAYLOR_RADIUS_MAX || r[k].is_nan() {
            return None;
        }
        cell[k] = c[k].floor() as i64;
        t[k] = c[k] - cell[k] as f64;
        debug_assert_eq!(t[k] + cell[k] as f64, c[k], "inexact local coordinate");
    }
    let w = lattice.cell(&cell);
    // Inside one cell per axis the third derivatives at the centre give a
    // tighter cubic remainder than the global constants; worth their cost
    // only where the global one is more than 1 % of the linear part. Where it
    // passes 1 % of the linear part's bound (the gradient's bound times the
    // box) that is sure before the gradient is known, and the value,
    // gradient and Hessian come with the third derivatives in one evaluation
    // (the same recurrences, so the same numbers).
    let global = cubic_remainder(&r);
    let one_cell = (0..D).all(|k| {
        let i = cell[k] as f64;
        bx.lo[k].floor() == i && bx.hi[k].floor() == i
    });
    let with_third = || {
        let (n, g, h, third) = raw_third_in_cell::<f64, D>(&w, &t);
        // The local coordinates the segments from `c` to the box's points
        // cover (inside this cell).
        let fade_max: [[f64; 5]; D] = core::array::from_fn(|k| {
            let i = cell[k] as f64;
            let t0 = sub_down(bx.lo[k].min(c[k]), i).max(0.0);
            let t1 = sub_up(bx.hi[k].max(c[k]), i).min(1.0);
            fade_derivative_max_on(t0, t1)
        });
        (
            n,
            g,
            h,
            global.min(cubic_remainder_in_cell(&third, &r, &fade_max)),
        )
    };
    let linear_bound = RAW_GRAD_BOUND[D - 1] * r.iter().sum::<f64>();
    let (n, g, h, cubic) = if one_cell && global > 0.01 * linear_bound {
        with_third()
    } else {
        let (n, g, h) = raw_hess_in_cell::<f64, D>(&w, &t);
        let linear: f64 = (0..D).map(|k| g[k].abs() * r[k]).sum();
        if one_cell && global > 0.01 * linear {
            with_third()
        } else {
            (n, g, h, global)
        }
    };
    let within = |x: f64, e: f64| R::new(sub_down(x, e), add_up(x, e));
    // The quadratic term over the box, and over the patch where the inputs
    // keep their two symbols in slots (both enclose it: the narrower is kept).
    let mut quadratic = R::point(0.0);
    for j in 0..D {
        let half_square = mul_up(0.5, mul_up(r[j], r[j]));
        quadratic = quadratic + within(h[j][j], HESSIAN_ERROR) * R::new(0.0, half_square);
        for l in j + 1..D {
            let rr = mul_up(r[j], r[l]);
            quadratic = quadratic + within(h[j][l], HESSIAN_ERROR) * R::new(-rr, rr);
        }
    }
    if let Some(q) = patch.and_then(|patch| quadratic_over_patch(patch, &c, &h)) {
        quadratic = quadratic.meet(q);
    }
    // The constant part: n(c), the quadratic term, the cubic remainder and the
    // gradient's rounding times the box, as one interval.
    let mut constant = within(n, VALUE_ERROR) + quadratic;
    for rj in r {
        let spread = mul_up(GRADIENT_ERROR, rj);
        constant = constant + R::new(-spread, spread);
    }
    constant = constant + R::new(-cubic, cubic);
    let mut out = F::from_interval(Interval::new(constant.lo, constant.hi).with_decoration(bx.dec));
    for k in 0..D {
        if g[k] != 0.0 {
            out = out + p[k].shift(-c[k]).affine_approx(g[k], 0.0, 0.0);
        }
    }
    Some(out.affine_approx(INV_BOUND[D - 1], 0.0, 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use affine_core::Raa;
    use test_rng::{Random, XorShift64Star};

    /// The fade derivatives' maxima over a range hold every sampled value of
    /// `|fade^(j)|` there (ends and critical points included), and over the
    /// whole cell they are the global constants.
    #[test]
    fn fade_derivative_maxima_on_a_range() {
        let derivs = [
            |t: f64| 6.0 * t.powi(5) - 15.0 * t.powi(4) + 10.0 * t.powi(3),
            |t: f64| 30.0 * t.powi(4) - 60.0 * t.powi(3) + 30.0 * t * t,
            |t: f64| 120.0 * t.powi(3) - 180.0 * t * t + 60.0 * t,
            |t: f64| 360.0 * t * t - 360.0 * t + 60.0,
            |t: f64| 720.0 * t - 360.0,
        ];
        let mut rng = XorShift64Star::new(47);
        let mut tighter = 0;
        for n in 0..3000 {
            let a = rng.next_f64();
            let w = [0.001, 0.01, 0.05, 0.2, 1.0][n % 5] * rng.next_f64();
            let (t0, t1) = (a, (a + w).min(1.0));
            let m = fade_derivative_max_on(t0, t1);
            for (j, d) in derivs.iter().enumerate() {
                for i in 0..=400 {
                    let t = t0 + (t1 - t0) * i as f64 / 400.0;
                    // The sample's own rounding: a few ulps of values up to 720.
                    assert!(
                        d(t).abs() <= m[j] + 1e-12,
                        "j = {j}, t = {t} in [{t0}, {t1}]: {} > {}",
                        d(t),
                        m[j]
                    );
                }
            }
            tighter += (m[4] < 0.5 * FADE_DERIVATIVE_MAX[4]) as usize;
        }
        assert!(tighter > 1000, "{tighter}");
        let whole = fade_derivative_max_on(0.0, 1.0);
        for j in 0..5 {
            assert_eq!(whole[j], FADE_DERIVATIVE_MAX[j], "j = {j}");
        }
    }

    /// On small boxes inside a cell the local constants bound the fourth
    /// derivatives sampled there (central differences of the third
    /// derivatives), and the table's weights give the formula's constants.
    #[test]
    fn local_fourth_order_constants_bound_the_box() {
        let table = &Table::<3, 4>::TABLE;
        let lattice = Lattice::<3>::shifted([3, 8, 1]);
        let mut rng = XorShift64Star::new(53);
        let (mut worst, mut saved) = (0.0f64, 0.0f64);
        let h = 1e-5;
        for _ in 0..600 {
            let cell = [0, 1, 2].map(|_| rng.range(-4.0, 4.0).floor());
            let rad = 0.1 * rng.next_f64();
            let centre: [f64; 3] =
                core::array::from_fn(|_| rng.range(rad + 2.0 * h, 1.0 - rad - 2.0 * h));
            let fade_max: [[f64; 5]; 3] =
                core::array::from_fn(|k| fade_derivative_max_on(centre[k] - rad, centre[k] + rad));
            let w = lattice.cell(&cell.map(|x| x as i64));
            for _ in 0..8 {
                let t: [f64; 3] = core::array::from_fn(|k| centre[k] + rng.range(-rad, rad));
                for m in 0..3 {
                    let (mut up, mut down) = (t, t);
                    up[m] += h;
                    down[m] -= h;
                    let tu = raw_third_in_cell::<f64, 3>(&w, &up).3;
                    let td = raw_third_in_cell::<f64, 3>(&w, &down).3;
                    for i in 0..3 {
                        for j in 0..3 {
                            for l in 0..3 {
                                let d4 = ((tu[i][j][l] - td[i][j][l]) / (2.0 * h)).abs();
                                let mut idx = [0usize; 3];
                                for q in [m, i, j, l] {
                                    idx[q] += 1;
                                }
                                let local = derivative_bound_on(&idx, &fade_max);
                                worst = worst.max(d4 / local);
                                saved = saved.max(1.0 - local / derivative_bound(&idx));
                            }
                        }
                    }
                }
            }
        }
        // The table's weights give the formula's constants.
        for _ in 0..200 {
            let fade_max: [[f64; 5]; 3] = core::array::from_fn(|_| {
                let a = rng.next_f64();
                fade_derivative_max_on(a, (a + 0.2 * rng.next_f64()).min(1.0))
            });
            let r: [f64; 3] = core::array::from_fn(|_| 0.1 * rng.next_f64());
            let mut direct = 0.0;
            for e in 0..table.len {
                let mut a = [0usize; 3];
                let mut term = 1.0;
                for k in 0..4 {
                    a[table.axes[e][k]] += 1;
                    term *= r[table.axes[e][k]];
                }
                let factorial: f64 = a.iter().map(|&x| [1.0, 1.0, 2.0, 6.0, 24.0][x]).product();
                direct += derivative_bound_on(&a, &fade_max) * term / factorial;
            }
            let tabled = quartic_in_cell(&r, &fade_max);
            assert!(
                (tabled - direct).abs() <= 1e-12 * direct + 1e-300 && tabled >= direct,
                "{tabled} against {direct}"
            );
        }
        // Central differences err by about h^2 |d^6 n| / 6, far below the margin.
        assert!(
            worst <= 1.0 + 1e-6,
            "a fourth derivative past its local bound: {worst}"
        );
        assert!(saved > 0.5, "the local constants are no tighter: {saved}");
    }

    /// `square_range` holds `q` at every point of a fine grid over the square
    /// (corners and edges included) and is its exact range up to rounding:
    /// within 1e-12 of the sampled extremes, degenerate and sign-uncertain
    /// coefficients included (the term-by-term edges are looser, so those
    /// cases are only held to containment).
    #[test]
    fn square_range_is_the_quadratic_forms_range() {
        let mut rng = XorShift64Star::new(41);
        for n in 0..4000 {
            let mut coef = || match rng.next_f64() {
                x if x < 0.1 => 0.0,
                x if x < 0.15 => 1e-300,
                _ => rng.range(-3.0, 3.0),
            };
            let (mut aa, mut ab, bb) = (coef(), coef(), coef());
            if n % 7 == 0 {
                // |ab| = |bb|: the edge's critical point on a corner.
                ab = bb.abs() * if n % 2 == 0 { 1.0 } else { -1.0 };
            }
            if n % 11 == 0 {
                aa = -bb;
            }
            let range = square_range(R::point(aa), R::point(ab), R::point(bb));
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            let grid = 200;
            for i in 0..=grid {
                for j in 0..=grid {
                    let s = -1.0 + 2.0 * i as f64 / grid as f64;
                    let t = -1.0 + 2.0 * j as f64 / grid as f64;
                    let q = aa * s * s + 2.0 * ab * s * t + bb * t * t;
                    assert!(
                        range.lo <= q + 1e-12 && q - 1e-12 <= range.hi,
                        "q({s}, {t}) = {q} outside {range:?} for {aa} {ab} {bb}"
                    );
                    lo = lo.min(q);
                    hi = hi.max(q);
                }
            }
            // The grid misses an edge's critical point by at most its spacing:
            // `|bb| (1 / grid)^2` of the value.
            let slack = 1e-12 + 2.0 * (aa.abs() + bb.abs()) / (grid * grid) as f64;
            assert!(
                range.lo >= lo - slack && range.hi <= hi + slack,
                "{range:?} against sampled [{lo}, {hi}] for {aa} {ab} {bb}"
            );
        }
    }

    /// The quadratic term over the patch encloses `1/2 d^T H d` at random
    /// points of random tilted patches (slots and error term at their
    /// extremes too), and is narrower than the box's term by term bound in
    /// the median: what the patch buys on a surface's inputs.
    #[test]
    fn the_patch_bound_holds_and_beats_the_box() {
        let mut rng = XorShift64Star::new(43);
        let mut ratios = Vec::new();
        for n in 0..2000 {
            let mut h = [[0.0f64; 3]; 3];
            for j in 0..3 {
                for l in j..3 {
                    h[j][l] = rng.range(-20.0, 20.0);
                    h[l][j] = h[j][l];
                }
            }
            let c: [f64; 3] = core::array::from_fn(|_| on_grid(rng.range(-9.0, 9.0)));
            let err = if n % 2 == 0 {
                0.0
            } else {
                rng.range(0.0, 0.01)
            };
            let p: [Raa; 3] = core::array::from_fn(|k| {
                let (a, b) = (rng.range(-0.06, 0.06), rng.range(-0.06, 0.06));
                Raa::from_parts(c[k] + rng.range(-1e-9, 1e-9), a, b, err)
            });
            let q = quadratic_over_patch(&Patch::of_raa(&p), &c, &h).expect("3-D");
            for m in 0..60 {
                let (s, t) = if m < 4 {
                    ([-1.0, 1.0][m & 1], [-1.0, 1.0][m >> 1])
                } else {
                    (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))
                };
                let d: [f64; 3] = core::array::from_fn(|k| {
                    let e = if rng.one_in(2) { err } else { -err } * rng.next_f64().max(0.5);
                    p[k].center() + p[k].coeff_u() * s + p[k].coeff_v() * t + e - c[k]
                });
                let mut v = 0.0;
                for j in 0..3 {
                    for l in 0..3 {
                        v += 0.5 * d[j] * h[j][l] * d[l];
                    }
                }
                assert!(
                    q.lo <= v + 1e-12 && v <= q.hi + 1e-12,
                    "{v} outside {q:?}: p {p:?} h {h:?}"
                );
            }
            let r: [f64; 3] =
                core::array::from_fn(|k| p[k].coeff_u().abs() + p[k].coeff_v().abs() + err + 1e-9);
            let mut bx = 0.0;
            for j in 0..3 {
                bx += 0.5 * h[j][j].abs() * r[j] * r[j];
                for l in j + 1..3 {
                    bx += 2.0 * h[j][l].abs() * r[j] * r[l];
                }
            }
            ratios.push(q.width() / bx);
        }
        ratios.sort_by(f64::total_cmp);
        let median = ratios[ratios.len() / 2];
        assert!(median < 0.7, "patch / box width, median {median}");
    }

    /// The `f64` value, gradient and Hessian lie within their error constants
    /// of the outward-rounded enclosures, by a factor of 100 at least.
    #[test]
    fn f64_evaluation_within_its_error_bounds() {
        fn check<const D: usize>(lattice: Lattice<D>) {
            let mut worst = [0.0f64; 3];
            let off = |x: f64, e: R| (e.lo - x).max(x - e.hi).max(0.0) + e.width();
            for s in 0..3000u32 {
                let q: [f64; D] = core::array::from_fn(|k| {
                    (s as f64 * [0.618_034, 0.414_214, 0.732_051, 0.236_068][k]) % 9.0 - 4.5
                });
                let cell = q.map(|v| v.floor() as i64);
                let t: [f64; D] = core::array::from_fn(|k| q[k] - cell[k] as f64);
                let w = lattice.cell(&cell);
                let (n, g, h) = raw_hess_in_cell::<f64, D>(&w, &t);
                let tr = t.map(R::point);
                let (nr, gr, hr) = raw_hess_in_cell::<R, D>(&w, &tr);
                worst[0] = worst[0].max(off(n, nr));
                for j in 0..D {
                    worst[1] = worst[1].max(off(g[j], gr[j]));
                    for l in 0..D {
                        worst[2] = worst[2].max(off(h[j][l], hr[j][l]));
                    }
                }
            }
            let bounds = [VALUE_ERROR, GRADIENT_ERROR, HESSIAN_ERROR];
            for k in 0..3 {
                assert!(
                    100.0 * worst[k] <= bounds[k],
                    "D = {D}, part {k}: {worst:?}"
                );
            }
        }
        check(Lattice::<1>::PLAIN);
        check(Lattice::<2>::PLAIN);
        check(Lattice::<3>::shifted([7, 3, 11]));
        check(Lattice::<4>::PLAIN);
    }

    #[test]
    fn the_one_dimensional_constant_is_the_documented_one() {
        let c = derivative_bound(&[3usize]);
        assert!((c - (60.0 + 6.0 * 10.0 / 3f64.sqrt())).abs() < 1e-6, "{c}");
    }

    /// The third derivatives match central differences of the Hessian, the
    /// fourth-order constants bound central differences of the third
    /// derivatives, and the `f64` third derivatives lie within
    /// [`THIRD_ERROR`] / 100 of the outward-rounded ones.
    #[test]
    fn third_derivatives_and_fourth_order_constants() {
        let lattice = Lattice::<3>::shifted([5, 1, 9]);
        let at = |x: [f64; 3]| {
            let cell = x.map(|v| v.floor() as i64);
            let t: [f64; 3] = core::array::from_fn(|k| x[k] - cell[k] as f64);
            (lattice.cell(&cell), t)
        };
        let (mut fd_gap, mut worst4, mut rounding) = (0.0f64, 0.0f64, 0.0f64);
        let h = 1e-5;
        for s in 0..2000u32 {
            // Points away from the cell borders (central differences stay in the cell).
            let q: [f64; 3] = core::array::from_fn(|k| {
                let f = (s as f64 * [0.618_034, 0.414_214, 0.732_051][k]).fract();
                (s % 7) as f64 + 0.01 + 0.98 * f
            });
            let (w, t) = at(q);
            let (_, _, _, third) = raw_third_in_cell::<f64, 3>(&w, &t);
            let (_, _, _, third_r) = raw_third_in_cell::<R, 3>(&w, &t.map(R::point));
            for m in 0..3 {
                let (mut a, mut b) = (t, t);
                a[m] += h;
                b[m] -= h;
                let ha = raw_hess_in_cell::<f64, 3>(&w, &a).2;
                let hb = raw_hess_in_cell::<f64, 3>(&w, &b).2;
                let ta = raw_third_in_cell::<f64, 3>(&w, &a).3;
                let tb = raw_third_in_cell::<f64, 3>(&w, &b).3;
                for j in 0..3 {
                    for l in 0..3 {
                        let fd = (ha[j][l] - hb[j][l]) / (2.0 * h);
                        fd_gap = fd_gap.max((fd - third[m][j][l]).abs());
                        let e = third_r[m][j][l];
                        let x = third[m][j][l];
                        rounding = rounding.max((e.lo - x).max(x - e.hi).max(0.0) + e.width());
                        for q in 0..3 {
                            let d4 = ((ta[j][l][q] - tb[j][l][q]) / (2.0 * h)).abs();
                            let mut idx = [0usize; 3];
                            for i in [m, j, l, q] {
                                idx[i] += 1;
                            }
                            worst4 = worst4.max(d4 / derivative_bound(&idx));
                        }
                    }
                }
            }
        }
        assert!(
            fd_gap < 1e-3,
            "third derivatives against differences of the Hessian: {fd_gap}"
        );
        assert!(
            worst4 <= 1.0 && worst4 > 0.05,
            "fourth derivatives against their bounds: {worst4}"
        );
        assert!(
            100.0 * rounding <= THIRD_ERROR,
            "rounding of the third derivatives: {rounding}"
        );
    }

    /// `C_a` bounds the third derivatives of the raw noise: checked against
    /// central differences of the Hessian at many points of many cells.
    #[test]
    fn the_constants_bound_sampled_third_derivatives() {
        let lattice = Lattice::<3>::PLAIN;
        let mut worst = 0.0f64;
        let h = 1e-4;
        for s in 0..4000u32 {
            let q = [
                (s as f64 * 0.618_034) % 7.0,
                (s as f64 * 0.414_214) % 5.0,
                (s as f64 * 0.732_051) % 3.0,
            ];
            for m in 0..3 {
                let hess = |x: [f64; 3]| {
                    let cell = x.map(|v| v.floor() as i64);
                    let t: [f64; 3] = core::array::from_fn(|k| x[k] - cell[k] as f64);
                    raw_hess_in_cell::<f64, 3>(&lattice.cell(&cell), &t).2
                };
                let (mut a, mut b) = (q, q);
                a[m] += h;
                b[m] -= h;
                let (ha, hb) = (hess(a), hess(b));
                for j in 0..3 {
                    for l in 0..3 {
                        let d3 = ((ha[j][l] - hb[j][l]) / (2.0 * h)).abs();
                        let mut idx = [0usize; 3];
                        idx[m] += 1;
                        idx[j] += 1;
                        idx[l] += 1;
                        let bound = derivative_bound(&idx);
                        worst = worst.max(d3 / bound);
                    }
                }
            }
        }
        assert!(
            worst <= 1.0,
            "a sampled third derivative exceeds its bound: {worst}"
        );
        // ... and the bound is not absurdly loose.
        assert!(worst > 0.1, "{worst}");
    }
}
