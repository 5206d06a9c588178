//! The conformance checks of one operation on given ranges, against its f64
//! oracle at sampled points. The operations as data, the range types' oracles
//! and the input ranges are `affine-stress`'s ([`affine_stress::ops`],
//! [`affine_stress::cases`], [`affine_stress::ranges`]).
#![allow(dead_code)] // each test binary uses its own part of the shared machinery

use affine_stress::cases::{Case, Tolerance};
use affine_stress::ops::{Bin, Tern, Un};

/// One containment failure, for the report.
#[derive(Debug)]
pub struct Failure {
    pub what: String,
}

/// The relative positions sampled in each input range: the endpoints, a regular
/// grid of 64 steps, and the two points next to each end.
pub fn positions(n: usize) -> Vec<f64> {
    let mut v: Vec<f64> = (0..=n).map(|k| k as f64 / n as f64).collect();
    v.extend([1e-9, 1.0 - 1e-9, 0.5]);
    v
}

/// The largest finite magnitude among some values (the scale of an oracle's rounding).
fn magnitude(xs: &[f64]) -> f64 {
    xs.iter()
        .filter(|x| x.is_finite())
        .fold(0.0, |m, x| m.max(x.abs()))
}

/// Record that a result is not decorated although some sampled input left the domain.
fn undecorated<S: Case>(r: &S, what: impl FnOnce() -> String, failures: &mut Vec<Failure>) {
    if r.decoration() == affine_core::Decoration::Defined {
        failures.push(Failure {
            what: format!(
                "{}: {}: a point left the domain but the result is not decorated",
                S::NAME,
                what()
            ),
        });
    }
}

/// Check one unary operation on one range: endpoints, critical points and 64+ points inside.
pub fn check_unary<S: Case>(op: Un, lo: f64, hi: f64, failures: &mut Vec<Failure>) {
    let x = S::input(lo, hi);
    let r = op.apply(&x);
    let mut ts = positions(64);
    // critical points of the main range, as relative positions
    if hi > lo {
        for c in op.critical_points(lo, hi) {
            ts.push((c - lo) / (hi - lo));
        }
    }
    let mut left_domain = false;
    for t in ts {
        let inputs = S::component_inputs(lo, hi, t);
        let tol = Tolerance {
            in_domain: inputs.map(|x| op.in_domain(x)),
            ..Tolerance::strict()
        };
        left_domain |= !tol.in_domain[0];
        let p = op.apply(&S::point(lo, hi, t));
        if let Err(e) = r.check(&p, &tol) {
            failures.push(Failure {
                what: format!("{}: {op:?} on [{lo:e}, {hi:e}] at t={t}: {e}", S::NAME),
            });
            return;
        }
    }
    if left_domain {
        undecorated(&r, || format!("{op:?} on [{lo:e}, {hi:e}]"), failures);
    }
}

/// Check one binary operation on a pair of independent ranges over a 17 x 17 grid.
pub fn check_binary<S: Case>(
    op: Bin,
    (xlo, xhi): (f64, f64),
    (ylo, yhi): (f64, f64),
    failures: &mut Vec<Failure>,
) {
    let x = S::input(xlo, xhi);
    let y = S::input(ylo, yhi);
    let r = op.apply(&x, &y);
    let ts = positions(16);
    let mut left_domain = false;
    for &tx in &ts {
        for &ty in &ts {
            let (xi, yi) = (
                S::component_inputs(xlo, xhi, tx),
                S::component_inputs(ylo, yhi, ty),
            );
            let in_domain = [0, 1, 2].map(|k| op.in_domain(xi[k], yi[k]));
            left_domain |= !in_domain[0];
            let tol = Tolerance {
                in_domain,
                ..Tolerance::strict()
            };
            let p = op.apply(&S::point(xlo, xhi, tx), &S::point(ylo, yhi, ty));
            if let Err(e) = r.check(&p, &tol) {
                failures.push(Failure {
                    what: format!(
                        "{}: {op:?} on x=[{xlo:e}, {xhi:e}] y=[{ylo:e}, {yhi:e}] at ({tx}, {ty}): {e}",
                        S::NAME
                    ),
                });
                return;
            }
        }
    }
    if left_domain {
        undecorated(
            &r,
            || format!("{op:?} on x=[{xlo:e}, {xhi:e}] y=[{ylo:e}, {yhi:e}]"),
            failures,
        );
    }
}

/// Check one ternary operation on three independent ranges over a 9^3 grid.
pub fn check_ternary<S: Case>(op: Tern, r3: [(f64, f64); 3], failures: &mut Vec<Failure>) {
    let [(alo, ahi), (blo, bhi), (clo, chi)] = r3;
    let (a, b, c) = (S::input(alo, ahi), S::input(blo, bhi), S::input(clo, chi));
    let r = op.apply(&a, &b, &c);
    let ts = positions(8);
    let tol = Tolerance {
        relative: if op.composite() {
            64.0 * f64::EPSILON
        } else {
            0.0
        },
        scale: magnitude(&[alo, ahi, blo, bhi, clo, chi]),
        ..Tolerance::strict()
    };
    for &ta in &ts {
        for &tb in &ts {
            for &tc in &ts {
                let p = op.apply(
                    &S::point(alo, ahi, ta),
                    &S::point(blo, bhi, tb),
                    &S::point(clo, chi, tc),
                );
                if let Err(e) = r.check(&p, &tol) {
                    // A composite operation's f64 oracle can overflow in an
                    // intermediate (`t (b - a)`) where the real result is
                    // finite: a miss counts only if the rigorous point
                    // enclosure confirms it.
                    let q = op.apply(
                        &S::exact(alo, ahi, ta),
                        &S::exact(blo, bhi, tb),
                        &S::exact(clo, chi, tc),
                    );
                    if op.composite() && r.confirm(&q, &tol).is_ok() {
                        continue;
                    }
                    failures.push(Failure {
                        what: format!("{}: {op:?} on {r3:?} at ({ta}, {tb}, {tc}): {e}", S::NAME),
                    });
                    return;
                }
            }
        }
    }
}

/// Panic with every failure listed, if there is any.
pub fn report(failures: Vec<Failure>, checked: usize) {
    if !failures.is_empty() {
        let shown: Vec<_> = failures.iter().take(40).map(|f| f.what.as_str()).collect();
        panic!(
            "{} of {checked} checks failed:\n{}",
            failures.len(),
            shown.join("\n")
        );
    }
}
