//! A minimal rigorous interval for the noise internals: `[lo, hi]` with f64
//! endpoints and outward rounding on every operation (`affine_core::round`'s
//! branch-free steps for finite values), so it encloses the exact real result.
//!
//! It exists so the noise formula can run, unchanged, on enclosures (of a box,
//! or of a single point to get a rigorous point value) without going through
//! the full [`Interval`](affine_core::Interval) type and its decorations: the
//! noise inputs here are always finite and the local coordinates lie in
//! `[0, 1]`. It adds two noise-specific tight operations: the fade over a
//! sub-range of `[0, 1]` (monotone, so exact at the endpoints) and the exact
//! range of a lerp with an independent weight in `[0, 1]`.

use core::ops::{Add, Mul, Neg, Sub};

// The endpoints are always finite: the branch-free outward steps serve.
use affine_core::round::{down_finite as down, up_finite as up};

use super::perlin::Num;

// The outward-rounded sums, differences and products of the endpoints.
use affine_core::round::finite::{add_down, add_up, mul_down, mul_up, sub_down, sub_up};

/// A rigorous interval `[lo, hi]` (finite endpoints expected).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct R {
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

impl R {
    /// `[lo, hi]`.
    #[inline(always)]
    pub fn new(lo: f64, hi: f64) -> R {
        debug_assert!(lo <= hi, "R::new({lo}, {hi})");
        R { lo, hi }
    }
    /// The point `[x, x]`.
    #[inline(always)]
    pub fn point(x: f64) -> R {
        R { lo: x, hi: x }
    }
    /// Smallest interval holding both.
    #[inline(always)]
    pub fn hull(self, o: R) -> R {
        R {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }
    /// Intersection; both must enclose the same quantity, so it is non-empty
    /// in exact arithmetic (an empty result can only come from a bug, and we
    /// return the hull then, to stay sound).
    #[inline(always)]
    pub fn meet(self, o: R) -> R {
        let lo = self.lo.max(o.lo);
        let hi = self.hi.min(o.hi);
        if lo <= hi {
            R { lo, hi }
        } else {
            self.hull(o)
        }
    }
    /// Upper bound of the midpoint's distance to the endpoints.
    #[inline(always)]
    pub fn rad(self) -> f64 {
        let m = self.mid();
        sub_up(self.hi, m).max(sub_up(m, self.lo))
    }
    /// The midpoint (rounded; not a bound).
    #[inline(always)]
    pub fn mid(self) -> f64 {
        0.5 * self.lo + 0.5 * self.hi
    }
    /// `hi - lo`, rounded up.
    #[inline(always)]
    pub fn width(self) -> f64 {
        sub_up(self.hi, self.lo)
    }
    /// Largest absolute value.
    #[inline(always)]
    pub fn mag(self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }
    /// `self` times the exact constant `c`.
    #[inline(always)]
    pub fn scale(self, c: f64) -> R {
        if c >= 0.0 {
            R {
                lo: mul_down(self.lo, c),
                hi: mul_up(self.hi, c),
            }
        } else {
            R {
                lo: mul_down(self.hi, c),
                hi: mul_up(self.lo, c),
            }
        }
    }
    /// Clamp into `[a, b]` (both ends; `a <= b`).
    #[inline(always)]
    pub fn clamp(self, a: f64, b: f64) -> R {
        let lo = self.lo.max(a).min(b);
        let hi = self.hi.min(b).max(a);
        R { lo, hi: hi.max(lo) }
    }
}

impl Add for R {
    type Output = R;
    #[inline(always)]
    fn add(self, o: R) -> R {
        R {
            lo: add_down(self.lo, o.lo),
            hi: add_up(self.hi, o.hi),
        }
    }
}

impl Sub for R {
    type Output = R;
    #[inline(always)]
    fn sub(self, o: R) -> R {
        R {
            lo: sub_down(self.lo, o.hi),
            hi: sub_up(self.hi, o.lo),
        }
    }
}

impl Neg for R {
    type Output = R;
    #[inline(always)]
    fn neg(self) -> R {
        R {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

impl Mul for R {
    type Output = R;
    #[inline(always)]
    fn mul(self, o: R) -> R {
        if self.lo >= 0.0 && o.lo >= 0.0 {
            return R {
                lo: mul_down(self.lo, o.lo),
                hi: mul_up(self.hi, o.hi),
            };
        }
        // The four products in round-to-nearest, then one step out from their
        // least and greatest: the steps are monotone, so `down(min p)` is
        // `min down(p)` (the same bits as rounding each product both ways).
        let (a, b, c, d) = (self.lo, self.hi, o.lo, o.hi);
        let (p, q, r, s) = (a * c, a * d, b * c, b * d);
        R {
            lo: down(p.min(q).min(r).min(s)),
            hi: up(p.max(q).max(r).max(s)),
        }
    }
}

/// Rigorous enclosure of `fade(t)` at one point `t`: the Horner form
/// `t^3 (t (6t - 15) + 10)` in round-to-nearest, widened by a running error
/// bound.
///
/// Why: each rounded step `a1 = 6t`, `a2 = a1 - 15`, `a3 = t a2`,
/// `a4 = a3 + 10` errs by at most `u` times its result, and an error in `a2`
/// reaches `a4` times `|t|`, so `|a4 - q| <= u (|a4| + |a3| + |t| (|a2| + |a1|))`
/// for `q = 6t^2 - 15t + 10`; `t^3` and the last product add three roundings
/// of `p`, `|p - t^3 q| <= |t^3| |a4 - q| + 3u |p|` (to first order; the factor
/// `u (1 + 2^-20)` covers the second-order terms and the bound's own
/// rounding). Each operation may also underflow by half the least subnormal:
/// `8 * 2^-1074` absolute. A dozen flops instead of six outward interval
/// operations, and as tight (the unit test).
#[inline(always)]
fn fade_at(t: f64) -> R {
    let a1 = 6.0 * t;
    let a2 = a1 - 15.0;
    let a3 = t * a2;
    let a4 = a3 + 10.0;
    let t3 = t * t * t;
    let p = t3 * a4;
    let eq = a4.abs() + a3.abs() + t.abs() * (a2.abs() + a1.abs());
    let e = (t3.abs() * eq + 3.0 * p.abs()) * FADE_U + 8.0 * affine_core::round::MIN_SUBNORMAL;
    R {
        lo: down(p - e),
        hi: up(p + e),
    }
}

/// `u (1 + 2^-20)`, `u = 2^-53`: [`fade_at`]'s unit of error.
const FADE_U: f64 = (1.0 + 1.0 / 1_048_576.0) / 9_007_199_254_740_992.0;

/// Rigorous enclosure of `t (1 - t)` at one point.
#[inline(always)]
fn q_at(t: f64) -> R {
    let x = R::point(t);
    x * (R::point(1.0) - x)
}

impl Num for R {
    #[inline(always)]
    fn k(x: f32) -> Self {
        R::point(x as f64)
    }

    /// The fade polynomial is increasing on the whole line
    /// (`fade' = 30 t^2 (1-t)^2 >= 0`), so its exact range over `[a, b]` is
    /// `[fade(a), fade(b)]`; each endpoint value is itself enclosed by rigorous
    /// Horner evaluation (and, inside `[0, 1]`, clipped to `[0, 1]`, which
    /// `fade` maps into itself).
    #[inline(always)]
    fn fade(self) -> Self {
        let (mut lo, mut hi) = (fade_at(self.lo).lo, fade_at(self.hi).hi);
        if self.lo >= 0.0 {
            lo = lo.max(0.0);
        }
        if self.hi <= 1.0 {
            hi = hi.min(1.0);
        }
        R { lo, hi }
    }

    /// `fade' = 30 q^2` with `q = t (1 - t)`; `q` increases on `[0, 1/2]` and
    /// decreases on `[1/2, 1]` (maximum `1/4`), so over `[a, b]` in `[0, 1]` its
    /// range is spanned by `q(a)`, `q(b)` and `1/4` when `1/2` is inside.
    #[inline(always)]
    fn dfade(self) -> Self {
        let q = if self.lo >= 0.0 && self.hi <= 1.0 {
            let (qa, qb) = (q_at(self.lo), q_at(self.hi));
            let lo = qa.lo.min(qb.lo).max(0.0);
            let hi = if self.lo <= 0.5 && 0.5 <= self.hi {
                0.25
            } else {
                qa.hi.max(qb.hi)
            };
            R { lo, hi }
        } else {
            let q = self * (R::point(1.0) - self);
            // q^2 >= 0 whatever q's sign.
            let m = q.mag();
            return R {
                lo: 0.0,
                hi: mul_up(mul_up(m, m), 30.0),
            };
        };
        (q * q).scale(30.0)
    }

    /// `g . d`. In 2-D and 3-D every gradient component is `-1`, `0` or `1`
    /// with at most two nonzero (`perlin.rs`'s tables, checked by a test), so
    /// each term `g_k d_k` is exact (`max(g, 0) d.lo + min(g, 0) d.hi` adds an
    /// exact zero) and the sum rounds at most once: one outward step per end,
    /// without a branch on the gradient. 1-D (gradients `k/8`) and 4-D (three
    /// nonzero terms) take a step per operation.
    #[inline(always)]
    fn dot<const D: usize>(g: &[f32; 4], d: &[Self; D]) -> Self {
        if D == 2 || D == 3 {
            let (mut lo, mut hi) = (0.0, 0.0);
            for k in 0..D {
                let (gp, gn) = ((g[k] as f64).max(0.0), (g[k] as f64).min(0.0));
                lo += gp * d[k].lo + gn * d[k].hi;
                hi += gp * d[k].hi + gn * d[k].lo;
            }
            return R {
                lo: down(lo),
                hi: up(hi),
            };
        }
        let mut s: Option<R> = None;
        for k in 0..D {
            let term = match g[k] {
                0.0 => continue,
                1.0 => d[k],
                -1.0 => -d[k],
                c => d[k].scale(c as f64),
            };
            s = Some(s.map_or(term, |s| s + term));
        }
        s.unwrap_or(R::point(0.0))
    }

    /// The exact range of `(1-u) a + u b` over independent `u` in `[u0, u1]`
    /// inside `[0, 1]`, `a` in `A`, `b` in `B`: for fixed `u` both weights are
    /// non-negative, so the minimum over `a, b` is `(1-u) A.lo + u B.lo`, which
    /// is linear in `u` and so minimal at `u0` or `u1`; likewise the maximum.
    /// (The naive `A + U (B - A)` counts `A` twice and is wider.)
    #[inline(always)]
    fn lerp(u: Self, a: Self, b: Self) -> Self {
        if !(u.lo >= 0.0 && u.hi <= 1.0) {
            return a + u * (b - a);
        }
        // The minimum of `A.lo + u (B.lo - A.lo)` over `u` in `[u0, u1]` is at
        // `u0` when the slope is non-negative and at `u1` otherwise. With the
        // slope's lower bound `d` and `w >= 0`, `a.lo + w d` bounds every `u`'s
        // value from below whichever sign `d` was rounded to: three outward
        // steps per end.
        let lo = {
            let d = sub_down(b.lo, a.lo);
            let w = if d >= 0.0 { u.lo } else { u.hi };
            add_down(a.lo, mul_down(w, d))
        };
        let hi = {
            let d = sub_up(b.hi, a.hi);
            let w = if d <= 0.0 { u.lo } else { u.hi };
            add_up(a.hi, mul_up(w, d))
        };
        R { lo, hi }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `fade(t)` in double-double (error-free products and sums): within
    /// about `2^-100` relative of the exact value.
    fn fade_dd(t: f64) -> (f64, f64) {
        fn two_prod(a: f64, b: f64) -> (f64, f64) {
            let p = a * b;
            (p, a.mul_add(b, -p))
        }
        fn two_sum(a: f64, b: f64) -> (f64, f64) {
            let s = a + b;
            let bb = s - a;
            (s, (a - (s - bb)) + (b - bb))
        }
        // (x, y) * t and (x, y) + c in double-double.
        let mul = |(x, y): (f64, f64), t: f64| {
            let (p, e) = two_prod(x, t);
            let (s, f) = two_sum(p, e + y * t);
            (s, f)
        };
        let add = |(x, y): (f64, f64), c: f64| {
            let (s, e) = two_sum(x, c);
            two_sum(s, e + y)
        };
        let q = add(mul(add((6.0 * t, 0.0), -15.0), t), 10.0);
        mul(mul(mul(q, t), t), t)
    }

    #[test]
    fn fade_at_holds_the_exact_value() {
        use test_rng::{Random, XorShift64Star};
        let mut rng = XorShift64Star::new(7);
        let mut worst: f64 = 0.0;
        for k in 0..20_000 {
            let t = match k % 4 {
                0 => rng.next_f64(),
                1 => rng.range(-2.0, 3.0),
                2 => rng.next_f64() * 1e-5,
                _ => 1.0 - rng.next_f64() * 1e-6,
            };
            let r = fade_at(t);
            let (hi, lo) = fade_dd(t);
            let slack = hi.abs() * 1e-28;
            assert!(
                r.lo <= hi + lo - slack && hi + lo + slack <= r.hi,
                "{t}: {hi} + {lo} outside {r:?}"
            );
            // As tight as the outward-rounded interval Horner form it replaced.
            let x = R::point(t);
            let interval = x * x * x * (x * (x.scale(6.0) - R::point(15.0)) + R::point(10.0));
            worst = worst.max(r.width() / interval.width());
        }
        eprintln!("fade_at width against the interval form, worst: {worst:.3}");
        assert!(worst < 1.5, "width against the interval form: {worst}");
        for (t, exact) in [(0.0, 0.0), (1.0, 1.0), (0.5, 0.5)] {
            let r = fade_at(t);
            assert!(
                r.lo <= exact && exact <= r.hi && r.width() < 1e-12,
                "{t}: {r:?}"
            );
        }
    }

    /// The premise of the 2-D and 3-D `dot`: unit components, at most two
    /// nonzero; and the dot holds every exact value on random boxes.
    #[test]
    fn dot_terms_are_exact_in_2d_and_3d() {
        use super::super::perlin::{GRAD2, GRAD3, GRAD4};
        use test_rng::{Random, XorShift64Star};
        let unit = |c: &f32| [-1.0, 0.0, 1.0].contains(c);
        for g in GRAD2.iter() {
            assert!(g.iter().all(unit) && g.iter().filter(|c| **c != 0.0).count() <= 2);
        }
        for g in GRAD3.iter() {
            assert!(g.iter().all(unit) && g.iter().filter(|c| **c != 0.0).count() <= 2);
        }
        let mut rng = XorShift64Star::new(5);
        for i in 0..4000 {
            let mut d = [R::point(0.0); 3];
            for x in d.iter_mut() {
                // Cubes: full mantissas of varied exponents, whose sums round
                // (uniform draws on a fixed grid would add exactly).
                let (a, b) = (rng.range(-1.0, 1.0).powi(3), rng.range(-1.0, 1.0).powi(3));
                *x = R::new(a.min(b), a.max(b));
            }
            let g3 = GRAD3[i % 16];
            let g = [g3[0], g3[1], g3[2], 0.0];
            let r = R::dot::<3>(&g, &d);
            let g4 = GRAD4[i % 32];
            let d4 = [d[0], d[1], d[2], R::new(-0.5, 0.25)];
            let r4 = R::dot::<4>(&g4, &d4);
            // Every corner of the box: the extremes of a linear function.
            for corner in 0..16 {
                let x: Vec<f64> = (0..4)
                    .map(|k| {
                        if corner >> k & 1 == 1 {
                            d4[k].hi
                        } else {
                            d4[k].lo
                        }
                    })
                    .collect();
                // Exact sums of two or three unit-weighted terms, by TwoSum.
                let exact = |gs: &[f32], n: usize| {
                    let terms: Vec<f64> = (0..n).map(|k| gs[k] as f64 * x[k]).collect();
                    let (mut s, mut e) = (0.0f64, 0.0f64);
                    for t in terms {
                        let s2 = s + t;
                        let bb = s2 - s;
                        e += (s - (s2 - bb)) + (t - bb);
                        s = s2;
                    }
                    (s, e)
                };
                let (s, e) = exact(&g, 3);
                assert!(r.lo <= s && (r.lo < s || e >= 0.0) && s <= r.hi && (s < r.hi || e <= 0.0));
                let (s, e) = exact(&g4, 4);
                assert!(
                    r4.lo <= s && (r4.lo < s || e >= 0.0) && s <= r4.hi && (s < r4.hi || e <= 0.0)
                );
            }
        }
    }

    #[test]
    fn fade_encloses_points() {
        for i in 0..=1000 {
            let a = i as f64 / 1000.0;
            let b = (a + 0.0371).min(1.0);
            let r = R::new(a, b).fade();
            let dr = R::new(a, b).dfade();
            for j in 0..=50 {
                let t = a + (b - a) * j as f64 / 50.0;
                assert!(r.lo <= t.fade() && t.fade() <= r.hi);
                assert!(dr.lo <= t.dfade() && t.dfade() <= dr.hi);
            }
        }
    }

    #[test]
    fn products_hold_every_exact_product_and_match_rounding_each_product() {
        use test_rng::{Random, XorShift64Star};
        let mut rng = XorShift64Star::new(41);
        for _ in 0..20_000 {
            let mut iv = || {
                let (x, y) = (rng.range(-3.0, 3.0), rng.range(-3.0, 3.0));
                R::new(x.min(y), x.max(y))
            };
            let (a, b) = (iv(), iv());
            let r = a * b;
            // The same bits as each product rounded down and up on its own.
            let ends = [(a.lo, b.lo), (a.lo, b.hi), (a.hi, b.lo), (a.hi, b.hi)];
            let lo = ends
                .iter()
                .map(|&(x, y)| mul_down(x, y))
                .fold(f64::INFINITY, f64::min);
            let hi = ends
                .iter()
                .map(|&(x, y)| mul_up(x, y))
                .fold(f64::NEG_INFINITY, f64::max);
            if !(a.lo >= 0.0 && b.lo >= 0.0) {
                assert_eq!((r.lo, r.hi), (lo, hi), "{a:?} * {b:?}");
            }
            // Exact products of sampled points: `x y - lo` and `hi - x y` by one
            // fused rounding, whose sign is the exact difference's.
            for _ in 0..8 {
                let x = a.lo + (a.hi - a.lo) * rng.next_f64();
                let y = b.lo + (b.hi - b.lo) * rng.next_f64();
                assert!(
                    x.mul_add(y, -r.lo) >= 0.0 && (-x).mul_add(y, r.hi) >= 0.0,
                    "{x} {y} {r:?}"
                );
            }
        }
    }

    /// The lerp's bounds against double-double values at every corner of
    /// random `u`, `a`, `b` (full mantissas, so the sums and products round):
    /// the test fails without the outward steps.
    #[test]
    fn lerp_holds_every_corner_value() {
        use test_rng::{Random, XorShift64Star};
        fn two_sum(a: f64, b: f64) -> (f64, f64) {
            let s = a + b;
            let bb = s - a;
            (s, (a - (s - bb)) + (b - bb))
        }
        let mut rng = XorShift64Star::new(9);
        for _ in 0..5000 {
            let mut iv = |lo: f64, hi: f64| {
                let (x, y) = (rng.range(lo, hi) * 1.1, rng.range(lo, hi) * 1.1);
                R::new(x.min(y), x.max(y))
            };
            let u = iv(0.0, 0.9);
            let (a, b) = (iv(-1.0, 1.0), iv(-1.0, 1.0));
            let r = R::lerp(u, a, b);
            for c in 0..8 {
                let uu = if c & 1 == 1 { u.hi } else { u.lo };
                let aa = if c & 2 == 2 { a.hi } else { a.lo };
                let bb = if c & 4 == 4 { b.hi } else { b.lo };
                // a + u (b - a) in double-double.
                let (dh, dl) = two_sum(bb, -aa);
                let ph = uu * dh;
                let pl = uu.mul_add(dh, -ph) + uu * dl;
                let (sh, sl) = two_sum(aa, ph);
                let sl = sl + pl;
                assert!(
                    (sh - r.lo) + sl >= 0.0 && (r.hi - sh) - sl >= 0.0,
                    "{u:?} {a:?} {b:?}"
                );
            }
        }
    }

    #[test]
    fn lerp_is_exact_range_and_sound() {
        let (u, a, b) = (R::new(0.2, 0.7), R::new(-1.0, 0.5), R::new(0.25, 2.0));
        let r = R::lerp(u, a, b);
        let naive = a + u * (b - a);
        assert!(r.width() < naive.width());
        for i in 0..=20 {
            for j in 0..=20 {
                for k in 0..=20 {
                    let uu = 0.2 + 0.5 * i as f64 / 20.0;
                    let aa = -1.0 + 1.5 * j as f64 / 20.0;
                    let bb = 0.25 + 1.75 * k as f64 / 20.0;
                    let v = aa + uu * (bb - aa);
                    assert!(r.lo <= v + 1e-15 && v - 1e-15 <= r.hi);
                }
            }
        }
    }
}
