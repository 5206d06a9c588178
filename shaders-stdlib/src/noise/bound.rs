//! The proved range of the raw gradient noise, and its derivation.
//!
//! RenderMan's `noise` lies in `[0, 1]`; we map the raw noise `n` of
//! [`perlin`](super::perlin) by `noise = 0.5 (1 + n / B_D)` and `snoise = n / B_D`,
//! where `B_D` is a **proved** upper bound of `|n|` in dimension `D`. This
//! module gives the proof: a short analytic argument that reduces the question
//! to the maximum of one explicit function `F_D` over the unit cell (exact for
//! `D = 1, 2`), and for `D = 3, 4` a computer-assisted proof of `max F_D <= B_D`
//! by rigorous branch and bound ([`prove_max_bound`]), which the test suite
//! runs. Sampling plays no part in the proof; the tests only check, afterwards,
//! that dense samples stay inside and reach most of the bound.
//!
//! # Step 1: from the noise to `F_D`
//! In a cell, `n(t) = sum_b W_b(t) g_b . (t - b)` with weights
//! `W_b = prod_k (b_k ? u_k : 1 - u_k) >= 0`, `u_k = fade(t_k)`, summing to 1.
//! Every gradient set is closed under sign changes of single components, so
//! `|g . d| <= |g| . |d| <= M(|d|)` with `M(a) = max_g g . a` over the set for
//! `a >= 0`:
//! - 1-D (`±k/8`): `M(a) = a`;
//! - 2-D (axes and diagonals): `M(a) = a_1 + a_2`;
//! - 3-D (12 edges, two `±1`): `M(a)` = the sum of the two largest `a_k`;
//! - 4-D (32 edges, three `±1`): `M(a)` = the sum of the three largest.
//!
//! Hence, whatever the hash, `|n(t)| <= F_D(t) := sum_b W_b(t) M(|t - b|)`, and
//! `B_D = max F_D` over `[0, 1]^D` bounds the noise everywhere. (It is the best
//! bound that does not look at the permutation: at any `t`, the gradient
//! assignment `g_b = argmax g . |t - b|` with matching signs reaches `F_D(t)`.)
//!
//! # Step 2: the lemma `h(t) <= 1/2`
//! Summing `W_b |t_k - b_k|` over all corners leaves
//! `h(t_k) = (1 - u_k) t_k + u_k (1 - t_k)` (the other factors sum to 1), and
//!
//! ```text
//! h(t) - 1/2 = -(1/2) (1 - 2t) (1 - 2 fade(t)) <= 0,
//! ```
//!
//! because `fade` is increasing with `fade(1/2) = 1/2`, so `1 - 2t` and
//! `1 - 2 fade(t)` never have opposite signs. Equality holds at `t = 1/2`.
//!
//! # Step 3: the bounds
//! - `D = 1`: `F_1 = h(t) <= 1/2`, reached at `t = 1/2` with gradients `+1`
//!   and `-1`: **`B_1 = 1/2`**, exact.
//! - `D = 2`: `M` is the full sum, so `F_2 = h(t_1) + h(t_2) <= 1`, reached at
//!   the cell centre with the four diagonals pointing inwards: **`B_2 = 1`**, exact.
//! - `D = 3, 4`: `M <= ` the full sum gives the simple bounds `F_3 <= 3/2`,
//!   `F_4 <= 2`, which are far from the truth (the edge gradients drop the
//!   smallest component). The maximum of `F_D` itself is proved by
//!   [`prove_max_bound`]: **`B_3 = 1.0364`** (`max F_3 ≈ 1.036354`, near
//!   `t ≈ (0.355, 0.481, 0.5)` up to symmetry) and **`B_4 = 1.545`**
//!   (`max F_4 ≈ 1.53658` near `(0.356, 0.482, 0.492, 0.5)`; the bound is
//!   left 0.5 % above it so the proof runs in well under a second).
//!
//! # Step 4: the computer-assisted part
//! `F_D` is invariant under `t_k -> 1 - t_k` (it swaps the corners `b_k = 0, 1`;
//! `fade(1-t) = 1 - fade(t)` keeps the weights) and under permutations of the
//! axes (every `M` is symmetric), so its maximum is reached on the simplex
//! `0 <= t_1 <= ... <= t_D <= 1/2`. Branch and bound over boxes covering it,
//! in outward-rounded arithmetic ([`super::rig::R`]), with two upper bounds per box:
//! 1. *multilinear*: `M` is increasing in each argument, so
//!    `F <= sum_b W_b(u) M_b^hi` with `M_b^hi` the value at the box's far
//!    corner; for fixed `M^hi` this is multilinear in `u`, hence maximal at a
//!    vertex of the box of `u = fade(t)` (exact endpoints, `fade` monotone);
//! 2. *mean value*: where every corner's set of largest components is the same
//!    over the whole box, `F` is a polynomial there and
//!    `F(t) <= F(c) + sum_j r_j max(|G_j|)` with `G` a rigorous interval
//!    enclosure of `grad F` over the box (second-order accurate, which is what
//!    lets the search close in on the maximum).
//!
//! A box is discarded when a bound is `<= B_D`; otherwise it is halved along
//! its widest side. The search proves the claim when no box is left.
//!
//! # The gradient bound
//! The range code's fallback for boxes spanning many cells needs
//! `|dn/dt_k| <= G_D`. Differentiating the blend,
//! `dn/dt_k = sum_b W_b g_{b,k} + fade'(t_k) sum_{b'} W'_{b'} (v_{b',1} - v_{b',0})`
//! (`b'` ranges over the corners of the other axes, `W'` their weights,
//! `v_{b',0/1}` the corner values at `b_k = 0, 1`). The first sum is at most
//! `1` (`|g_{b,k}| <= 1`), `|v| <= M(1, ..., 1) = K_D` (`K = 1, 2, 2, 3` non-zero
//! components), and `fade' <= 15/8`, so `G_D = 1 + (15/8) 2 K_D`.

use super::perlin::Num;
use super::rig::R;

/// The proved bound `B_D` of `|n|` for `D = 1..=4` (index `D - 1`).
pub const RAW_BOUND: [f64; 4] = [0.5, 1.0, 1.0364, 1.545];

/// `1 / B_D` as used by `snoise` (f64).
pub const INV_BOUND: [f64; 4] = [
    1.0 / RAW_BOUND[0],
    1.0 / RAW_BOUND[1],
    1.0 / RAW_BOUND[2],
    1.0 / RAW_BOUND[3],
];

/// `1 / B_D` as used by `snoise` on `f32`.
pub const INV_BOUND_F32: [f32; 4] = [
    (1.0 / RAW_BOUND[0]) as f32,
    (1.0 / RAW_BOUND[1]) as f32,
    (1.0 / RAW_BOUND[2]) as f32,
    (1.0 / RAW_BOUND[3]) as f32,
];

/// A proved bound of `|dn/dp_k|` (raw noise, any axis), `D = 1..=4`.
pub const RAW_GRAD_BOUND: [f64; 4] = [4.75, 8.5, 8.5, 12.25];

/// How many of the largest components `M` adds in dimension `d`.
fn top_count(d: usize) -> usize {
    if d <= 2 {
        d
    } else {
        d - 1
    }
}

/// The outcome of [`prove_max_bound`].
#[derive(Clone, Debug)]
pub struct Proof {
    /// Whether `F_D <= candidate` was proved over the whole cell.
    pub proved: bool,
    /// Boxes examined.
    pub boxes: usize,
    /// The largest value of `F_D` (a rigorous lower enclosure) met at a box
    /// centre: a lower bound of `max F_D`, so `candidate - best` is the slack.
    pub best: f64,
    /// On failure, the box where the search stopped (`(lo, hi)` per axis).
    pub failed_at: Option<Vec<(f64, f64)>>,
}

/// The component intervals `|t_k - b_k|` for corner `b` (box inside `[0, 1/2]^D`).
fn comps(b: usize, t: &[R]) -> Vec<R> {
    t.iter()
        .enumerate()
        .map(|(k, &tk)| {
            if (b >> k) & 1 == 1 {
                R::point(1.0) - tk
            } else {
                tk
            }
        })
        .collect()
}

/// The index set of the `top_count` largest components, if it is the same at
/// every point of the box.
fn top_set(a: &[R], kk: usize) -> Option<Vec<usize>> {
    let mut idx: Vec<usize> = (0..a.len()).collect();
    idx.sort_by(|&i, &j| a[j].mid().partial_cmp(&a[i].mid()).unwrap());
    let (top, rest) = idx.split_at(kk);
    let min_top = top.iter().map(|&i| a[i].lo).fold(f64::INFINITY, f64::min);
    let max_rest = rest
        .iter()
        .map(|&i| a[i].hi)
        .fold(f64::NEG_INFINITY, f64::max);
    if min_top >= max_rest {
        Some(top.to_vec())
    } else {
        None
    }
}

/// Sum of the `kk` largest of `xs`.
fn top_sum(xs: &mut [f64], kk: usize) -> f64 {
    xs.sort_by(|a, b| b.partial_cmp(a).unwrap());
    xs[..kk].iter().sum()
}

/// Rigorous enclosure of `F_D` at the point `t` (inside `[0, 1/2]^D`).
fn f_at(t: &[f64]) -> R {
    let d = t.len();
    let kk = top_count(d);
    let tr: Vec<R> = t.iter().map(|&x| R::point(x)).collect();
    let u: Vec<R> = tr.iter().map(|x| x.fade()).collect();
    let mut s = R::point(0.0);
    for b in 0..(1usize << d) {
        let a = comps(b, &tr);
        // The top-kk sum of point enclosures: sort by midpoint, then add the
        // lower (upper) ends; swapping near-equal entries changes nothing
        // beyond the enclosures' own width.
        let mut lo: Vec<f64> = a.iter().map(|x| x.lo).collect();
        let mut hi: Vec<f64> = a.iter().map(|x| x.hi).collect();
        let m = R::new(top_sum(&mut lo, kk), top_sum(&mut hi, kk));
        // Round the sums outward too.
        let m = R::new(
            m.lo - m.lo.abs() * 1e-15 - 1e-300,
            m.hi + m.hi.abs() * 1e-15 + 1e-300,
        );
        let mut w = R::point(1.0);
        for k in 0..d {
            w = w * if (b >> k) & 1 == 1 {
                u[k]
            } else {
                R::point(1.0) - u[k]
            };
        }
        s = s + w * m;
    }
    s
}

/// Upper bound 1 (multilinear in `u`, see the module docs).
fn ub_multilinear(t: &[R]) -> f64 {
    let d = t.len();
    let kk = top_count(d);
    let n = 1usize << d;
    let mhi: Vec<f64> = (0..n)
        .map(|b| {
            let mut hi: Vec<f64> = comps(b, t).iter().map(|x| x.hi).collect();
            let s = top_sum(&mut hi, kk);
            s + s.abs() * 1e-15 + 1e-300
        })
        .collect();
    let u: Vec<R> = t.iter().map(|x| x.fade()).collect();
    let mut best = f64::NEG_INFINITY;
    for v in 0..n {
        // Vertex v of the u-box: u_k = u_k.lo or u_k.hi.
        let mut s = R::point(0.0);
        for (b, &mb) in mhi.iter().enumerate() {
            let mut w = R::point(1.0);
            for k in 0..d {
                let uk = R::point(if (v >> k) & 1 == 1 { u[k].hi } else { u[k].lo });
                w = w * if (b >> k) & 1 == 1 {
                    uk
                } else {
                    R::point(1.0) - uk
                };
            }
            s = s + w * R::point(mb);
        }
        best = best.max(s.hi);
    }
    best
}

/// Upper bound 2 (mean value form), when every corner's top set is fixed.
fn ub_mean_value(t: &[R]) -> Option<f64> {
    let d = t.len();
    let kk = top_count(d);
    let n = 1usize << d;
    let mut sets = Vec::with_capacity(n);
    for b in 0..n {
        sets.push(top_set(&comps(b, t), kk)?);
    }
    // On the box F = sum_b W_b L_b with L_b = sum_{k in S_b} |t_k - b_k|,
    // |t_k - b_k| = t_k (b_k = 0) or 1 - t_k (b_k = 1) since t_k <= 1/2.
    let u: Vec<R> = t.iter().map(|x| x.fade()).collect();
    let du: Vec<R> = t.iter().map(|x| x.dfade()).collect();
    let mut g = vec![R::point(0.0); d];
    for b in 0..n {
        let a = comps(b, t);
        let l = sets[b].iter().fold(R::point(0.0), |s, &k| s + a[k]);
        for j in 0..d {
            // dW_b/dt_j = ±fade'(t_j) prod_{k != j} (weights).
            let mut w = R::point(1.0);
            let mut dw = R::point(1.0);
            for k in 0..d {
                let wk = if (b >> k) & 1 == 1 {
                    u[k]
                } else {
                    R::point(1.0) - u[k]
                };
                w = w * wk;
                dw = dw
                    * if k == j {
                        if (b >> k) & 1 == 1 {
                            du[k]
                        } else {
                            -du[k]
                        }
                    } else {
                        wk
                    };
            }
            let dl = if sets[b].contains(&j) {
                if (b >> j) & 1 == 1 {
                    -1.0
                } else {
                    1.0
                }
            } else {
                0.0
            };
            g[j] = g[j] + dw * l + w.scale(dl);
        }
    }
    let c: Vec<f64> = t.iter().map(|x| x.mid()).collect();
    let mut ub = f_at(&c).hi;
    for j in 0..d {
        let r = (t[j].hi - c[j]).max(c[j] - t[j].lo);
        let gm = g[j].hi.max(-g[j].lo).max(0.0);
        ub = affine_core::round::add_up(ub, affine_core::round::mul_up(gm, r));
    }
    Some(ub)
}

/// Whether the box meets the simplex `t_1 <= t_2 <= ... <= t_D`.
fn meets_simplex(t: &[R]) -> bool {
    let mut cur = f64::NEG_INFINITY;
    for x in t {
        cur = cur.max(x.lo);
        if cur > x.hi {
            return false;
        }
    }
    true
}

/// Prove `F_D(t) <= candidate` for every `t` in `[0, 1]^D` by rigorous branch
/// and bound (see the module docs); `min_width` stops the search on failure.
///
/// ```
/// use shaders_stdlib::noise::bound::prove_max_bound;
/// assert!(prove_max_bound(2, 1.0 + 1e-9, 1e-12).proved); // exact in 2-D
/// assert!(!prove_max_bound(2, 0.99, 1e-3).proved);
/// ```
pub fn prove_max_bound(d: usize, candidate: f64, min_width: f64) -> Proof {
    assert!((1..=4).contains(&d), "dimension {d} not in 1..=4");
    let mut stack = vec![vec![R::new(0.0, 0.5); d]];
    let mut boxes = 0;
    let mut best = f64::NEG_INFINITY;
    while let Some(t) = stack.pop() {
        boxes += 1;
        if !meets_simplex(&t) {
            continue;
        }
        let c: Vec<f64> = t.iter().map(|x| x.mid()).collect();
        best = best.max(f_at(&c).lo);
        let mut ub = ub_multilinear(&t);
        if ub > candidate {
            if let Some(u2) = ub_mean_value(&t) {
                ub = ub.min(u2);
            }
        }
        if ub <= candidate {
            continue;
        }
        let (k, w) = t
            .iter()
            .enumerate()
            .map(|(k, x)| (k, x.hi - x.lo))
            .fold((0, -1.0), |a, b| if b.1 > a.1 { b } else { a });
        if w < min_width || best > candidate {
            return Proof {
                proved: false,
                boxes,
                best,
                failed_at: Some(t.iter().map(|x| (x.lo, x.hi)).collect()),
            };
        }
        let m = t[k].mid();
        let mut a = t.clone();
        let mut b = t;
        a[k] = R::new(a[k].lo, m);
        b[k] = R::new(m, b[k].hi);
        stack.push(a);
        stack.push(b);
    }
    Proof {
        proved: true,
        boxes,
        best,
        failed_at: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lemma_h_is_at_most_half() {
        // The algebraic identity behind the lemma, checked at many points.
        for i in 0..=1000 {
            let t = i as f64 / 1000.0;
            let u = t.fade();
            let h = (1.0 - u) * t + u * (1.0 - t);
            let rhs = 0.5 - 0.5 * (1.0 - 2.0 * t) * (1.0 - 2.0 * u);
            assert!((h - rhs).abs() < 1e-15);
            assert!(h <= 0.5 + 1e-15);
        }
    }

    #[test]
    fn proves_1d_and_2d_exactly() {
        // Steps 2-3 prove these exactly; the search, which needs a sliver of
        // room at a maximum that is reached, confirms them to 1e-9.
        assert!(prove_max_bound(1, RAW_BOUND[0] + 1e-9, 1e-12).proved);
        assert!(prove_max_bound(2, RAW_BOUND[1] + 1e-9, 1e-12).proved);
        assert!(!prove_max_bound(1, 0.499, 1e-6).proved);
    }

    #[test]
    fn proves_the_3d_bound() {
        let p = prove_max_bound(3, RAW_BOUND[2], 1e-7);
        assert!(p.proved, "{p:?}");
        assert!(p.best > RAW_BOUND[2] - 1e-4, "{p:?}");
    }

    #[test]
    fn proves_the_4d_bound() {
        let p = prove_max_bound(4, RAW_BOUND[3], 1e-7);
        assert!(p.proved, "{p:?}");
        assert!(p.best > RAW_BOUND[3] - 1e-2, "{p:?}");
    }

    #[test]
    fn refuses_a_bound_below_the_maximum() {
        assert!(!prove_max_bound(3, 1.0360, 1e-4).proved);
    }
}
