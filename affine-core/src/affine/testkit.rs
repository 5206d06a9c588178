//! Test support: spicy input ranges, containment against dense f64 sampling,
//! and libaa-style validation at random noise-symbol values.
//!
//! The f64 reference functions are not exact: a single correctly rounded
//! operation or a libm call with an error below one ulp always lands inside a
//! rigorous float enclosure of the exact value (it is one of the two floats
//! around it), so those are checked with no tolerance (`ulps = 0`).
//! References built from several operations get `ulps` units of
//! `EPSILON * (|v| + |t| + t^2)` of slack for their own rounding.

#![allow(dead_code)] // reason: not every test file uses every helper

use std::collections::HashSet;
use std::f64::consts::{FRAC_PI_2, PI};

use super::arith::{add, scale};
use super::{Affine, Symbol};
use crate::Interval;
use test_rng::{Random, XorShift64Star};

/// Ranges that stress the approximations: zeros of both signs, poles, domain
/// edges, +-1, multiples of pi/2, integers, huge and tiny magnitudes, widths
/// from 1e-12 to 1e6.
pub(crate) fn spicy_ranges() -> Vec<(f64, f64)> {
    vec![
        (0.0, 0.0),
        (-0.0, 0.0),
        (0.0, 1.0),
        (-1.0, 0.0),
        (-1.0, 1.0),
        (0.5, 2.0),
        (1.0, 3.0),
        (-3.0, -1.0),
        (-0.5, 0.5),
        (-1.0, 3.0),
        (-3.0, 1.0),
        (1.0, 1.0 + 1e-12),
        (-1e-12, 1e-12),
        (0.0, 1e-300),
        (1e-300, 1e-299),
        (-1e-310, 1e-310),
        (2e-308, 3e-308),
        (0.999, 1.001),
        (0.999, 1.0),
        (-1.0, -0.999),
        (-1.0, -0.5),
        (0.25, 1.0),
        (FRAC_PI_2 - 1e-9, FRAC_PI_2 + 1e-9),
        (1.5, 1.6),
        (-1.6, -1.5),
        (3.1, 3.2),
        (PI - 1e-12, PI),
        (0.0, PI),
        (-PI, PI),
        (1.0, 7.0),
        (2.9, 3.1),
        (0.9999999, 1.0000001),
        (-2.5, -1.5),
        (2.5, 2.5 + 1e-9),
        (-5e5, 5e5),
        (10.0, 1e6 + 10.0),
        (1e6, 1e6 + 1.0),
        (1e6, 1e6 + 1e-6),
        (700.0, 710.0),
        (-750.0, -700.0),
        (1e-5, 1e5),
        (-1e-5, 1e5),
        (1e15, 1e15 + 8.0),
        (1e300, 1.0000001e300),
        (-1e300, 1e300),
        (0.1, 0.30000000000000004),
        (-7.25, -7.0),
        (0.3, 0.7),
    ]
}

/// Points worth sampling in `[lo, hi]`: the endpoints, the critical points of
/// the library's functions that fall inside (0, +-0.5, +-1, +-2, integers and
/// their neighbours, half-integers, multiples of pi/2), evenly spaced points
/// and pseudo-random ones.
pub(crate) fn samples(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let mut v = vec![lo, hi, lo.next_up(), hi.next_down(), 0.5 * lo + 0.5 * hi];
    let mut crit = vec![0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 2.0, -2.0, 0.8, 0.83];
    if hi - lo < 64.0 && lo.abs() < 1e15 && hi.abs() < 1e15 {
        let mut k = lo.floor();
        while k <= hi.ceil() {
            crit.extend([
                k,
                k.next_up(),
                k.next_down(),
                k + 0.5,
                (k + 0.5).next_down(),
                (k + 0.5).next_up(),
            ]);
            k += 1.0;
        }
    }
    if hi - lo < 200.0 && lo.abs() < 1e6 && hi.abs() < 1e6 {
        let mut k = (lo / FRAC_PI_2).floor() - 1.0;
        while k * FRAC_PI_2 <= hi + 1.0 {
            let p = k * FRAC_PI_2;
            crit.extend([p, p.next_up(), p.next_down()]);
            k += 1.0;
        }
    }
    v.extend(crit.into_iter().filter(|&c| lo <= c && c <= hi));
    let w = hi - lo;
    if w.is_finite() {
        for i in 1..n {
            v.push(lo + w * (i as f64 / n as f64));
        }
    } else {
        for i in 1..n {
            let t = i as f64 / n as f64;
            v.push((1.0 - t) * lo + t * hi);
        }
    }
    let mut rng = Rng::new(lo.to_bits() ^ hi.to_bits().rotate_left(17));
    for _ in 0..n {
        v.push(rng.uniform(lo, hi));
    }
    v.retain(|t| lo <= *t && *t <= hi);
    v
}

/// The slack allowed for a reference computed with several roundings.
pub(crate) fn slack(ulps: u32, v: f64, t: f64) -> f64 {
    if ulps == 0 {
        0.0
    } else {
        ulps as f64 * f64::EPSILON * (v.abs() + t.abs() + t * t) + 1e-300
    }
}

/// Whether `v` is inside `b` up to `tol` (an infinite `v` needs an infinite bound).
pub(crate) fn inside(b: Interval, v: f64, tol: f64) -> bool {
    if v.is_infinite() {
        return b.contains(v);
    }
    b.lo() - tol <= v && v <= b.hi() + tol
}

/// The floats the form `x` can really take: `[x0 - R, x0 + R]` (`R = sum |xi|`
/// exactly) rounded inward. `bounds()` rounds outward, so its float endpoints
/// may lie just outside the form's range; sampling there would test values the
/// input never takes.
pub(crate) fn inner(x: &Affine) -> (f64, f64) {
    use super::eft::{add_hi, add_lo};
    let r = x.terms.iter().fold(0.0, |r, t| add_lo(r, t.1.abs()));
    let (lo, hi) = (add_hi(x.x0, -r), add_lo(x.x0, r));
    if lo <= hi {
        (lo, hi)
    } else {
        (x.x0, x.x0)
    }
}

/// Every finite (or infinite) f64 sample of `f` over the range of `x` lies in
/// `z.bounds()`. NaN samples (outside the domain) are skipped.
#[track_caller]
pub(crate) fn check_unary(x: &Affine, z: &Affine, f: impl Fn(f64) -> f64, ulps: u32) {
    let b = z.bounds();
    assert!(!b.lo().is_nan() && !b.hi().is_nan());
    assert!(z.x0.is_finite() && z.terms.iter().all(|t| t.1.is_finite() && t.1 != 0.0));
    assert!(
        z.terms.windows(2).all(|w| w[0].0 < w[1].0),
        "terms not sorted: {z:?}"
    );
    if x.is_entire() {
        return;
    }
    let (xl, xh) = inner(x);
    for t in samples(xl, xh, 80) {
        let v = f(t);
        if v.is_nan() {
            continue;
        }
        assert!(
            inside(b, v, slack(ulps, v, t)),
            "f({t:e}) = {v:e} outside {b:?} (input {x:?}, result {z:?})"
        );
    }
}

/// [`check_unary`] for two independent inputs: a grid plus random pairs.
#[track_caller]
pub(crate) fn check_binary(
    x: &Affine,
    y: &Affine,
    z: &Affine,
    f: impl Fn(f64, f64) -> f64,
    ulps: u32,
) {
    let b = z.bounds();
    assert!(!b.lo().is_nan() && !b.hi().is_nan());
    assert!(z.x0.is_finite() && z.terms.iter().all(|t| t.1.is_finite() && t.1 != 0.0));
    if x.is_entire() || y.is_entire() {
        return;
    }
    let ((xl, xh), (yl, yh)) = (inner(x), inner(y));
    let xs = samples(xl, xh, 12);
    let ys = samples(yl, yh, 12);
    for &s in &xs {
        for &t in &ys {
            let v = f(s, t);
            if v.is_nan() {
                continue;
            }
            let tol = slack(ulps, v, s.abs().max(t.abs()));
            assert!(
                inside(b, v, tol),
                "f({s:e}, {t:e}) = {v:e} outside {b:?} (inputs {x:?}, {y:?}; result {z:?})"
            );
        }
    }
}

/// libaa-style validation: fix every noise symbol of the inputs at random
/// values in `[-1, 1]` (the corners included), evaluate the inputs there,
/// apply `f`, and check that the result is reachable by the form: within the
/// form evaluated at those symbol values plus or minus the magnitude of the
/// symbols the operation created. `rel` is the slack for the f64 evaluation,
/// relative to the magnitudes involved.
#[track_caller]
pub(crate) fn validate(
    inputs: &[&Affine],
    z: &Affine,
    f: impl Fn(&[f64]) -> f64,
    rng: &mut Rng,
    rel: f64,
) {
    if z.is_entire() || inputs.iter().any(|x| x.is_entire()) {
        return;
    }
    let old: HashSet<Symbol> = inputs
        .iter()
        .flat_map(|x| x.terms.iter().map(|t| t.0))
        .collect();
    let mut syms: Vec<Symbol> = old.iter().copied().collect();
    syms.sort();
    let fresh: f64 = z
        .terms
        .iter()
        .filter(|t| !old.contains(&t.0))
        .map(|t| t.1.abs())
        .sum();
    for trial in 0..40 {
        let eps: Vec<f64> = syms
            .iter()
            .map(|_| match trial {
                0 => 1.0,
                1 => -1.0,
                2 => 0.0,
                _ if rng.next() % 4 == 0 => {
                    if rng.next() % 2 == 0 {
                        1.0
                    } else {
                        -1.0
                    }
                }
                _ => rng.uniform(-1.0, 1.0),
            })
            .collect();
        let at = |x: &Affine| -> (f64, f64) {
            let mut v = x.x0;
            let mut mag = x.x0.abs();
            for &(s, c) in x.terms.iter() {
                if let Ok(i) = syms.binary_search(&s) {
                    v += c * eps[i];
                    mag += (c * eps[i]).abs();
                }
            }
            (v, mag)
        };
        let vals: Vec<f64> = inputs.iter().map(|x| at(x).0).collect();
        let in_mag: f64 = inputs.iter().map(|x| at(x).1).sum();
        let w = f(&vals);
        if !w.is_finite() {
            continue;
        }
        let (zv, zmag) = at(z);
        let tol = rel * (1.0 + w.abs() + zmag + in_mag);
        assert!(
            (w - zv).abs() <= fresh * (1.0 + 1e-12) + tol,
            "validation: f({vals:?}) = {w:e}, form gives {zv:e} +- {fresh:e} (tol {tol:e}); result {z:?}"
        );
    }
}

/// The interval product by hand (corner products, no rounding care; for width
/// comparisons only).
pub(crate) fn hand_mul(a: Interval, b: Interval) -> Interval {
    let c = [
        a.lo() * b.lo(),
        a.lo() * b.hi(),
        a.hi() * b.lo(),
        a.hi() * b.hi(),
    ];
    Interval::new(
        c.iter().copied().fold(f64::INFINITY, f64::min),
        c.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    )
}

/// The unit tests' generator: xorshift64* started at the seed times
/// `0x9E37_79B9_7F4A_7C15`, made odd; with the draws of affine inputs.
pub(crate) struct Rng(XorShift64Star);

impl Rng {
    pub(crate) fn new(seed: u64) -> Rng {
        Rng(XorShift64Star::new(
            seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1,
        ))
    }

    pub(crate) fn next(&mut self) -> u64 {
        self.0.next_u64()
    }

    /// Uniform in `[lo, hi]`.
    pub(crate) fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = self.0.next_f64();
        let v = lo + (hi - lo) * u;
        if v.is_finite() {
            v.clamp(lo, hi)
        } else {
            (1.0 - u) * lo + u * hi
        }
    }

    /// A fresh input over a random sub-range of `[lo, hi]` of width up to `maxw`.
    pub(crate) fn range(&mut self, lo: f64, hi: f64, maxw: f64) -> Affine {
        let a = self.uniform(lo, hi);
        let w = self.uniform(0.0, maxw);
        Affine::from_range(a, a + w)
    }

    /// A random linear combination of forms from `pool` (so results share symbols).
    pub(crate) fn combination(&mut self, pool: &[Affine]) -> Affine {
        let mut z = Affine::constant(self.uniform(-2.0, 2.0));
        for p in pool {
            if self.next() % 2 == 0 {
                let c = self.uniform(-2.0, 2.0);
                z = add(&z, &scale(p, c));
            }
        }
        z
    }
}
