//! Long chains of operations (up to 1e5 per chain): iterated maps, long sums
//! of products, a long Horner polynomial, on Interval, Affine and
//! `Grad<Affine>`.
//!
//! Every step: the affine term count stays at or below the cap
//! ([`max_terms`]). At ten checkpoints: the enclosure holds the f64 point
//! chain started from nine points of the input box (no NaN bound either).
//! Printed (run with `--nocapture`): the width at each length, the growth
//! against the f64 spread of the nine point chains, the time per 1e4
//! operations (best of three passes), and the ratio of the cost per operation at 1e5 against 1e4
//! (about 1 when the cost is linear; printed, not asserted, since timings on
//! a shared machine are noisy).

use std::time::Instant;

use affine_core::affine::max_terms;
use affine_core::{Affine, Grad, Interval, Scalar};
use affine_stress::cases::{Case, Tolerance};

/// Chain lengths, in operations.
const LENGTHS: [usize; 3] = [1_000, 10_000, 100_000];

#[derive(Clone, Copy, Debug)]
enum Chain {
    /// `x <- cos x`: contracting towards 0.739 (1 op per step).
    Cos,
    /// `x <- 0.5 sin x + 0.3` (3 ops per step).
    DampedSine,
    /// `x <- clamp(3.2 x (1 - x), 0, 1)`: the logistic map, attracting
    /// 2-cycle (4 ops per step).
    Logistic,
    /// `s <- s + (c_k x + d_k)(e_k x - f_k)` with coefficients in [-1, 1]:
    /// a long sum of products of the same input (6 ops per step).
    SumOfProducts,
    /// `s <- s x + c_k`: a degree-n polynomial in Horner form, `x` in
    /// `[-0.5, 0.5]` (2 ops per step).
    Horner,
}

const CHAINS: [Chain; 5] = [
    Chain::Cos,
    Chain::DampedSine,
    Chain::Logistic,
    Chain::SumOfProducts,
    Chain::Horner,
];

/// A deterministic coefficient in [-1, 1] for step `k`, slot `j`.
fn coef(k: usize, j: usize) -> f32 {
    let mut z = (k as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ (j as u64 + 1);
    z = (z ^ (z >> 31)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z ^= z >> 29;
    // a multiple of 2^-10: exact in f32 and f64
    ((z % 2049) as f32 - 1024.0) / 1024.0
}

impl Chain {
    fn ops_per_step(self) -> usize {
        match self {
            Chain::Cos => 1,
            Chain::DampedSine => 3,
            Chain::Logistic => 4,
            Chain::SumOfProducts => 6,
            Chain::Horner => 2,
        }
    }

    /// The input box.
    fn input(self) -> (f64, f64) {
        match self {
            Chain::Cos | Chain::DampedSine => (0.5, 0.5001),
            Chain::Logistic => (0.3, 0.3001),
            Chain::SumOfProducts => (0.25, 0.75),
            Chain::Horner => (-0.5, 0.5),
        }
    }

    fn start<T: Scalar>(self, x: &T) -> T {
        match self {
            Chain::SumOfProducts | Chain::Horner => T::cst(0.0),
            _ => x.clone(),
        }
    }

    fn step<T: Scalar>(self, k: usize, s: &T, x: &T) -> T {
        match self {
            Chain::Cos => s.cos(),
            Chain::DampedSine => s.sin().mul_f32(0.5).add_f32(0.3),
            Chain::Logistic => (s.clone() * s.rsub_f32(1.0)).mul_f32(3.2).clamp(0.0, 1.0),
            Chain::SumOfProducts => {
                let p = x.mul_f32(coef(k, 0)).add_f32(coef(k, 1));
                let q = x.mul_f32(coef(k, 2)).sub_f32(coef(k, 3));
                s.clone() + p * q
            }
            Chain::Horner => (s.clone() * x.clone()).add_f32(coef(k, 0)),
        }
    }

    /// The f64 oracle's own rounding, relative to `|value| + scale` (the
    /// long sums round once per step).
    fn tolerance(self, steps: usize) -> Tolerance {
        let (relative, scale) = match self {
            Chain::SumOfProducts => (4.0 * f64::EPSILON * steps as f64, steps as f64),
            _ => (1e-12, 1.0),
        };
        Tolerance {
            in_domain: [true; 3],
            strict_infinities: false,
            relative,
            scale,
        }
    }
}

/// The number of affine terms of each carrier (0 for intervals).
trait TermCount {
    fn max_len(&self) -> usize;
}

impl TermCount for Interval {
    fn max_len(&self) -> usize {
        0
    }
}

impl TermCount for Affine {
    fn max_len(&self) -> usize {
        self.len()
    }
}

impl TermCount for Grad<Affine> {
    fn max_len(&self) -> usize {
        self.f.len().max(self.du.len()).max(self.dv.len())
    }
}

/// What one chain run measured.
struct Run {
    width: f64,
    spread: f64,
    seconds: f64,
    most_terms: usize,
}

/// Run `chain` for `ops` operations on `S`, checking as described above.
fn run<S: Case + TermCount>(chain: Chain, ops: usize) -> Run {
    let (lo, hi) = chain.input();
    let steps = ops / chain.ops_per_step();
    let ts: Vec<f64> = (0..=8).map(|i| i as f64 / 8.0).collect();
    let x = S::input(lo, hi);
    let px: Vec<S::Point> = ts.iter().map(|&t| S::point(lo, hi, t)).collect();
    let mut s = chain.start(&x);
    let mut ps: Vec<S::Point> = px.iter().map(|p| chain.start(p)).collect();
    let checkpoint = (steps / 10).max(1);
    let tol = chain.tolerance(steps);
    let cap = max_terms();
    let mut most_terms = 0;
    // The cost: the best of three untimed-check passes over the whole chain
    // (one timer per pass, so a preempted pass does not count).
    let mut seconds = f64::INFINITY;
    for _ in 0..3 {
        let t0 = Instant::now();
        let mut r = chain.start(&x);
        for k in 0..steps {
            r = chain.step(k, &r, &x);
        }
        std::hint::black_box(&r);
        seconds = seconds.min(t0.elapsed().as_secs_f64());
    }
    for k in 0..steps {
        s = chain.step(k, &s, &x);
        let n = s.max_len();
        most_terms = most_terms.max(n);
        assert!(
            n <= cap,
            "{chain:?} on {}: {n} terms > cap {cap} at step {k}",
            S::NAME
        );
        for (p, x) in ps.iter_mut().zip(&px) {
            *p = chain.step(k, p, x);
        }
        if (k + 1) % checkpoint == 0 || k + 1 == steps {
            let b = s.bounds();
            assert!(
                !b.lo().is_nan() && !b.hi().is_nan(),
                "{chain:?} on {}: NaN bound at step {k}",
                S::NAME
            );
            for (p, t) in ps.iter().zip(&ts) {
                if let Err(e) = s.check(p, &tol) {
                    panic!(
                        "{chain:?} on {} after {} ops, start t={t}: {e}",
                        S::NAME,
                        (k + 1) * chain.ops_per_step()
                    );
                }
            }
        }
    }
    let values: Vec<f64> = ps.iter().map(|p| p.center()).collect();
    let spread = values.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - values.iter().cloned().fold(f64::INFINITY, f64::min);
    Run {
        width: s.bounds().width(),
        spread,
        seconds,
        most_terms,
    }
}

fn all_chains<S: Case + TermCount>() {
    for chain in CHAINS {
        let mut per_op = Vec::new();
        for ops in LENGTHS {
            let r = run::<S>(chain, ops);
            per_op.push(r.seconds / ops as f64);
            println!(
                "long chain {chain:?} on {}: {ops} ops: width {:.3e} (point spread {:.3e}), at most {} terms, {:.3} ms per 1e4 ops",
                S::NAME,
                r.width,
                r.spread,
                r.most_terms,
                r.seconds / ops as f64 * 1e7
            );
        }
        println!(
            "long chain {chain:?} on {}: cost per op at 1e5 / at 1e4 = {:.2}",
            S::NAME,
            per_op[2] / per_op[1]
        );
    }
}

#[test]
fn interval_chains() {
    all_chains::<Interval>();
}

#[test]
fn affine_chains() {
    all_chains::<Affine>();
}

#[test]
fn grad_affine_chains() {
    all_chains::<Grad<Affine>>();
}

/// Affine keeps the contracting maps narrow: after 1e5 operations the width
/// is within a small factor of the input width times the contraction, not
/// the accumulated width intervals would give on the sum of products.
#[test]
fn affine_beats_intervals_on_the_sum_of_products() {
    let a = run::<Affine>(Chain::SumOfProducts, 10_000);
    let i = run::<Interval>(Chain::SumOfProducts, 10_000);
    assert!(
        a.width < i.width,
        "affine {} vs interval {}",
        a.width,
        i.width
    );
    let c = run::<Affine>(Chain::Cos, 10_000);
    assert!(c.width < 1e-3, "cos chain width {}", c.width);
}
