//! Extreme inputs for every operation of the op table, on every range type.
//!
//! Families of hard cases (overflow to infinity, 1e308, subnormals, signed
//! zeros, NaN and infinite inputs and parameters, poles, domain edges, widths
//! from 1e-30 to 1e30, catastrophic cancellation, huge arguments of sin/cos),
//! each run through the conformance checks of `common` (containment of the
//! f64 oracle at the endpoints, the critical points and 64+ points inside;
//! infinities the oracle reaches by overflow must be reached too; the
//! decoration is `OutsideDomain` when a sampled input left the domain) plus:
//! no panic (each case runs under `catch_unwind`, so the report names it),
//! no NaN bound in any component, and `OutsideDomain` wherever the f64
//! oracle is NaN at a finite input.

mod common;

use std::f64::consts::{FRAC_PI_2, PI};
use std::panic::{catch_unwind, AssertUnwindSafe};

use affine_core::{Affine, Decoration, Deriv, Grad, Interval, Raa, Scalar};
use affine_stress::cases::{at, encloses, Case};
use affine_stress::ops::{Un, BINARY, TERNARY, UNARY};
use common::{check_binary, check_ternary, check_unary, positions, report, Failure};

const MAX: f64 = f64::MAX;
const INF: f64 = f64::INFINITY;
const TINY: f64 = 5e-324;

/// Named families of finite input ranges.
fn families() -> Vec<(&'static str, Vec<(f64, f64)>)> {
    let mut widths = Vec::new();
    for c in [0.0, 1.0, -3.0, FRAC_PI_2, 1e10] {
        for e in (-30..=30).step_by(5) {
            let w = 10f64.powi(e);
            widths.push((c - w / 2.0, c + w / 2.0));
        }
    }
    vec![
        (
            "overflow",
            vec![
                (1e300, 1.7e308),
                (MAX, MAX),
                (-MAX, -1e300),
                (1.3e154, 1.4e154),
                (709.0, 710.0),
                (700.0, 800.0),
                (-MAX, MAX),
                (MAX / 2.0, MAX),
            ],
        ),
        (
            "1e308",
            vec![
                (1e308, 1e308),
                (-1e308, -1e308),
                (-1e308, 1e308),
                (1e308, MAX),
            ],
        ),
        (
            "subnormals",
            vec![
                (TINY, TINY),
                (-TINY, TINY),
                (f64::MIN_POSITIVE / 4.0, f64::MIN_POSITIVE),
                (-1e-310, -1e-315),
                (0.0, TINY),
                (-TINY, 0.0),
                (1e-320, 1e-300),
            ],
        ),
        (
            "signed zeros",
            vec![
                (0.0, 0.0),
                (-0.0, -0.0),
                (-0.0, 0.0),
                (-0.0, 1.0),
                (-1.0, -0.0),
                (0.0, 1e-300),
            ],
        ),
        (
            "poles",
            vec![
                (-1.0, 0.0),
                (0.0, 1.0),
                (-1e-300, 1e-300),
                (FRAC_PI_2, FRAC_PI_2),
                (FRAC_PI_2.next_down(), FRAC_PI_2.next_up()),
                (-FRAC_PI_2 - 1e-9, -FRAC_PI_2 + 1e-9),
                (3.0 * FRAC_PI_2 - 1e-12, 3.0 * FRAC_PI_2 + 1e-12),
                (1e6 * PI + FRAC_PI_2 - 1e-6, 1e6 * PI + FRAC_PI_2 + 1e-6),
                (1.5, 1.6),
            ],
        ),
        (
            "domain edges",
            vec![
                (-1e-300, 0.0),
                (-TINY, 0.0),
                (-1.0, -1e-300),
                (1.0, 1.0),
                (-1.0, -1.0),
                (1.0, 1f64.next_up()),
                ((-1f64).next_down(), -1.0),
                (1f64.next_down(), 1.0),
                (-1.0, (-1f64).next_up()),
                (1.0 - 1e-9, 1.0 + 1e-9),
                (-1.0 - 1e-9, -1.0 + 1e-9),
            ],
        ),
        ("widths 1e-30 to 1e30", widths),
        (
            "huge sin/cos arguments",
            vec![
                (1e300, 1e300),
                (1e22, 1e22),
                (1e22, 1e22 + 1e7),
                (9007199254740992.0, 9007199254740994.0),
                (1e15, 1e15 + 1.0),
                (-1e300, -1e300 + 1e285),
                (1e18, 1e18 + 1e3),
                (-MAX, -MAX),
            ],
        ),
    ]
}

/// Operations with uniform parameters outside the usual: NaN, infinities,
/// zero divisors and moduli, degenerate logarithm bases, reversed clamps.
fn odd_parameters() -> Vec<Un> {
    let nan = f32::NAN;
    let inf = f32::INFINITY;
    vec![
        Un::AddF(nan),
        Un::AddF(-inf),
        Un::SubF(inf),
        Un::RsubF(-inf),
        Un::MulF(nan),
        Un::MulF(inf),
        Un::MulF(0.0),
        Un::MulF(-0.0),
        Un::MulF(f32::MAX),
        Un::DivF(0.0),
        Un::DivF(-0.0),
        Un::DivF(nan),
        Un::DivF(inf),
        Un::DivF(1e-45),
        Un::RdivF(0.0),
        Un::RdivF(nan),
        Un::RdivF(inf),
        Un::Log(nan),
        Un::Log(1.0),
        Un::Log(0.0),
        Un::Log(-2.0),
        Un::Log(inf),
        Un::Powf(nan),
        Un::Powf(inf),
        Un::Powf(-inf),
        Un::Powf(1e30),
        Un::Powf(-1e-30),
        Un::Powf(-3.0),
        Un::Powi(0),
        Un::Powi(1),
        Un::Powi(201),
        Un::Modulo(0.0),
        Un::Modulo(nan),
        Un::Modulo(inf),
        Un::Modulo(1e-45),
        Un::Clamp(nan, 1.0),
        Un::Clamp(0.0, nan),
        Un::Clamp(1.0, 0.0),
        Un::Clamp(-inf, inf),
        Un::Clamp(inf, inf),
    ]
}

/// Whether the uniform parameters of `op` are finite or NaN (not infinite).
fn finite_parameters(op: Un) -> bool {
    match op {
        Un::AddF(c)
        | Un::SubF(c)
        | Un::RsubF(c)
        | Un::MulF(c)
        | Un::DivF(c)
        | Un::RdivF(c)
        | Un::Log(c)
        | Un::Powf(c)
        | Un::Modulo(c) => !c.is_infinite(),
        Un::Clamp(a, b) => !a.is_infinite() && !b.is_infinite(),
        _ => true,
    }
}

/// Run `f` for one named case; a panic becomes a failure naming the case.
fn guarded(
    what: impl Fn() -> String,
    failures: &mut Vec<Failure>,
    f: impl FnOnce(&mut Vec<Failure>),
) {
    let mut local = Vec::new();
    match catch_unwind(AssertUnwindSafe(|| f(&mut local))) {
        Ok(()) => failures.extend(local),
        Err(p) => {
            let msg = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            failures.push(Failure {
                what: format!("{}: panicked: {msg}", what()),
            });
        }
    }
}

/// No component of `r` has a NaN or reversed bound.
fn no_nan<S: Case>(r: &S, what: impl Fn() -> String, failures: &mut Vec<Failure>) {
    for b in r.all_bounds() {
        if b.lo().is_nan() || b.hi().is_nan() || b.lo() > b.hi() {
            failures.push(Failure {
                what: format!("{}: {}: NaN or reversed bound {b:?}", S::NAME, what()),
            });
        }
    }
}

/// The unary checks of `common` plus: no NaN bound, and `OutsideDomain`
/// wherever the f64 oracle is NaN at a finite input of the range.
fn unary_case<S: Case>(family: &str, op: Un, (lo, hi): (f64, f64), failures: &mut Vec<Failure>) {
    let what = || format!("{family}: {op:?} on [{lo:e}, {hi:e}]");
    guarded(
        || format!("{}: {}", S::NAME, what()),
        failures,
        |failures| {
            check_unary::<S>(op, lo, hi, failures);
            let r = op.apply(&S::input(lo, hi));
            no_nan(&r, what, failures);
            // An infinite uniform constant is, for Interval, the overflow
            // [f64::MAX, inf] of a real (see the interval module docs), so
            // 0 * inf is 0 there while the f64 oracle says NaN: only finite
            // (or NaN) parameters take part in this rule.
            let nan_somewhere = finite_parameters(op)
                && positions(64)
                    .into_iter()
                    .map(|t| at(lo, hi, t))
                    .any(|x| Scalar::center(&op.apply(&x)).is_nan());
            if nan_somewhere && r.decoration() != Decoration::OutsideDomain {
                failures.push(Failure {
                    what: format!(
                        "{}: {}: the f64 oracle is NaN inside the range but the result {:?} is not decorated",
                        S::NAME,
                        what(),
                        r.bounds()
                    ),
                });
            }
        },
    );
}

fn unary_families<S: Case>() {
    let mut failures = Vec::new();
    let mut n = 0;
    for (family, ranges) in families() {
        for &op in UNARY {
            for &r in &ranges {
                unary_case::<S>(family, op, r, &mut failures);
                n += 1;
            }
        }
    }
    for op in odd_parameters() {
        for (_, ranges) in families() {
            for &r in &ranges {
                unary_case::<S>("odd parameter", op, r, &mut failures);
                n += 1;
            }
        }
    }
    report(failures, n);
}

/// Inputs that are not finite ranges: the unbounded ones, and the NaN
/// constant (`cst(NaN)`, the entire line decorated `OutsideDomain`).
fn unbounded_inputs<S: Case>() {
    let mut failures = Vec::new();
    let mut n = 0;
    let ranges = [
        (-INF, INF),
        (0.0, INF),
        (-INF, 0.0),
        (1.0, INF),
        (-INF, -1.0),
        (MAX, INF),
        (-INF, -MAX),
    ];
    // finite samples of an unbounded range
    let probes = [
        -MAX, -1e308, -1e300, -1e10, -1.0, -0.0, 0.0, 1.0, 1e10, 1e300, 1e308, MAX,
    ];
    let ops: Vec<Un> = UNARY.iter().copied().chain(odd_parameters()).collect();
    for &op in &ops {
        for (lo, hi) in ranges {
            n += 1;
            let what = || format!("{op:?} on [{lo:e}, {hi:e}]");
            guarded(
                || format!("{}: {}", S::NAME, what()),
                &mut failures,
                |failures| {
                    let r = op.apply(&S::input(lo, hi));
                    no_nan(&r, what, failures);
                    let mut left = false;
                    for p in probes.into_iter().filter(|p| (lo..=hi).contains(p)) {
                        if !op.in_domain(p) {
                            left = true;
                            continue;
                        }
                        if let Err(e) = encloses(r.bounds(), op.apply(&p), false, 0.0) {
                            failures.push(Failure {
                                what: format!("{}: {} at {p:e}: {e}", S::NAME, what()),
                            });
                        }
                    }
                    if left && r.decoration() != Decoration::OutsideDomain {
                        failures.push(Failure {
                            what: format!(
                                "{}: {}: left the domain, not decorated",
                                S::NAME,
                                what()
                            ),
                        });
                    }
                },
            );
        }
        n += 1;
        let what = || format!("{op:?} of cst(NaN)");
        guarded(
            || format!("{}: {}", S::NAME, what()),
            &mut failures,
            |failures| {
                let r = op.apply(&S::cst(f32::NAN));
                no_nan(&r, what, failures);
                if r.decoration() != Decoration::OutsideDomain {
                    failures.push(Failure {
                        what: format!("{}: {}: not decorated: {:?}", S::NAME, what(), r.bounds()),
                    });
                }
            },
        );
    }
    for &op in BINARY {
        for (a, b) in [(f32::NAN, 1.0), (1.0, f32::NAN), (f32::NAN, f32::NAN)] {
            n += 1;
            let what = || format!("{op:?} of cst({a}), cst({b})");
            guarded(
                || format!("{}: {}", S::NAME, what()),
                &mut failures,
                |failures| {
                    let r = op.apply(&S::cst(a), &S::cst(b));
                    no_nan(&r, what, failures);
                    // step is a mask of a comparison: its value does not
                    // depend on the operands' magnitudes, but a NaN operand
                    // still is no real number
                    if r.decoration() != Decoration::OutsideDomain {
                        failures.push(Failure {
                            what: format!(
                                "{}: {}: not decorated: {:?}",
                                S::NAME,
                                what(),
                                r.bounds()
                            ),
                        });
                    }
                },
            );
        }
        for x in ranges {
            for y in ranges {
                n += 1;
                let what = || format!("{op:?} on x={x:?} y={y:?}");
                guarded(
                    || format!("{}: {}", S::NAME, what()),
                    &mut failures,
                    |failures| {
                        let r = op.apply(&S::input(x.0, x.1), &S::input(y.0, y.1));
                        no_nan(&r, what, failures);
                        for p in probes.into_iter().filter(|p| (x.0..=x.1).contains(p)) {
                            for q in probes.into_iter().filter(|q| (y.0..=y.1).contains(q)) {
                                if !op.in_domain(p, q) {
                                    continue;
                                }
                                if let Err(e) = encloses(r.bounds(), op.apply(&p, &q), false, 0.0) {
                                    failures.push(Failure {
                                        what: format!(
                                            "{}: {} at ({p:e}, {q:e}): {e}",
                                            S::NAME,
                                            what()
                                        ),
                                    });
                                }
                            }
                        }
                    },
                );
            }
        }
    }
    report(failures, n);
}

/// Extreme ranges for the operands of binary operations: all pairs.
fn binary_ranges() -> Vec<(f64, f64)> {
    vec![
        (0.0, 0.0),
        (-0.0, -0.0),
        (TINY, 1e-320),
        (1e308, MAX),
        (-MAX, -1e308),
        (-1e308, 1e308),
        // catastrophic cancellation: independent ranges that nearly coincide
        (1e16, 1e16 + 2.0),
        (1.0, 1.0 + f64::EPSILON),
        (-1e-300, 1e-300),
        (0.0, 1e-300),
        (2.0, 2.0),
        (-1.0, -0.5),
        (1e-30, 1e30),
    ]
}

fn binary_families<S: Case>() {
    let mut failures = Vec::new();
    let mut n = 0;
    let ranges = binary_ranges();
    for &op in BINARY {
        for &x in &ranges {
            for &y in &ranges {
                n += 1;
                let what = || format!("{op:?} on x={x:?} y={y:?}");
                guarded(
                    || format!("{}: {}", S::NAME, what()),
                    &mut failures,
                    |failures| {
                        check_binary::<S>(op, x, y, failures);
                        no_nan(
                            &op.apply(&S::input(x.0, x.1), &S::input(y.0, y.1)),
                            what,
                            failures,
                        );
                    },
                );
            }
        }
    }
    report(failures, n);
}

fn ternary_families<S: Case>() {
    let ranges = [
        (0.0, 0.0),
        (1e308, MAX),
        (-MAX, -1e308),
        (TINY, 1e-320),
        (-1e30, 1e30),
        (1.0, 1.0),
        (0.5, 0.5),
    ];
    let mut failures = Vec::new();
    let mut n = 0;
    for &op in TERNARY {
        for a in ranges {
            for b in ranges {
                for c in ranges {
                    n += 1;
                    let what = || format!("{op:?} on {:?}", [a, b, c]);
                    guarded(
                        || format!("{}: {}", S::NAME, what()),
                        &mut failures,
                        |failures| {
                            check_ternary::<S>(op, [a, b, c], failures);
                            let r = op.apply(
                                &S::input(a.0, a.1),
                                &S::input(b.0, b.1),
                                &S::input(c.0, c.1),
                            );
                            no_nan(&r, what, failures);
                        },
                    );
                }
            }
        }
    }
    report(failures, n);
}

/// A named computation and its exact real value as a function of the input.
type Cancellation<S> = (&'static str, fn(&S) -> S, fn(f64) -> f64);

/// Cancellation inside one computation (the same input on both sides), which
/// affine forms should resolve exactly and intervals at least enclose.
fn cancellation<S: Case>() {
    let mut failures = Vec::new();
    let cases: [Cancellation<S>; 4] = [
        (
            "(x + 1e16) - 1e16",
            |x| x.add_f32(1e16).sub_f32(1e16),
            |x| x,
        ),
        (
            "x * (1 + eps) - x",
            |x| x.mul_f32(1.0 + f32::EPSILON) - x.clone(),
            |x| x * f32::EPSILON as f64,
        ),
        (
            "(x - 1)(x + 1) - (x^2 - 1)",
            |x| x.sub_f32(1.0) * x.add_f32(1.0) - x.sqr().sub_f32(1.0),
            |x| 0.0 * x,
        ),
        (
            "sin(x)^2 + cos(x)^2 - 1",
            |x| x.sin().sqr() + x.cos().sqr() - S::cst(1.0),
            |x| 0.0 * x,
        ),
    ];
    let ranges = [
        (1.0, 2.0),
        (0.0, 1e-8),
        (1e8, 1e8 + 1.0),
        (-3.0, 3.0),
        (1e15, 1e15 + 64.0),
    ];
    let mut n = 0;
    for (name, f, exact) in cases {
        for (lo, hi) in ranges {
            n += 1;
            let what = || format!("{name} on [{lo:e}, {hi:e}]");
            guarded(
                || format!("{}: {}", S::NAME, what()),
                &mut failures,
                |failures| {
                    let r = f(&S::input(lo, hi));
                    no_nan(&r, what, failures);
                    for t in positions(32) {
                        let x = at(lo, hi, t);
                        // the exact real value (the f64 oracle would cancel
                        // badly), up to one rounding
                        let want = exact(x);
                        let slack = 2.0 * f64::EPSILON * want.abs();
                        if let Err(e) = encloses(r.bounds(), want, false, slack) {
                            failures.push(Failure {
                                what: format!("{}: {} at {x:e}: {e}", S::NAME, what()),
                            });
                        }
                    }
                },
            );
        }
    }
    report(failures, n);
}

macro_rules! extreme {
    ($($name:ident => $ty:ty),* $(,)?) => {$(
        mod $name {
            use super::*;

            #[test]
            fn unary_ops_on_extreme_ranges() {
                unary_families::<$ty>();
            }

            #[test]
            fn unbounded_and_nan_inputs() {
                unbounded_inputs::<$ty>();
            }

            #[test]
            fn binary_ops_on_extreme_pairs() {
                binary_families::<$ty>();
            }

            #[test]
            fn ternary_ops_on_extreme_triples() {
                ternary_families::<$ty>();
            }

            #[test]
            fn catastrophic_cancellation_stays_enclosed() {
                cancellation::<$ty>();
            }
        }
    )*};
}

extreme! {
    interval => Interval,
    affine => Affine,
    deriv_interval => Deriv<Interval>,
    deriv_affine => Deriv<Affine>,
    grad_interval => Grad<Interval>,
    grad_affine => Grad<Affine>,
    raa => Raa,
    deriv_raa => Deriv<Raa>,
    grad_raa => Grad<Raa>,
}

/// Affine forms cancel exactly where intervals cannot.
#[test]
fn affine_resolves_the_cancellations() {
    let x = Affine::from_range(1e15, 1e15 + 64.0);
    let d = x.add_f32(1e16).sub_f32(1e16) - x.clone();
    assert!(d.bounds().width() <= 16.0, "{d:?}");
    let i = Interval::new(1e15, 1e15 + 64.0);
    let di = i.add_f32(1e16).sub_f32(1e16) - i;
    assert!(di.bounds().width() >= 128.0, "{di:?}");
}

/// Regression (found by this suite): `Interval::mix` with a weight of exactly
/// 0 and operands whose difference is near `f64::MAX` computed its rounding
/// allowance as `0 * inf` and returned `[NaN, NaN]` (also through
/// `Deriv<Interval>` and `Grad<Interval>`).
#[test]
fn regression_mix_with_zero_weight_and_huge_operands() {
    let zero = Interval::point(0.0);
    for b in [Interval::new(1e308, MAX), Interval::new(-MAX, -1e308)] {
        for (a, b) in [(zero, b), (b, zero)] {
            let r = Interval::mix(a, b, zero);
            assert!(!r.lo().is_nan() && !r.hi().is_nan(), "{r:?}");
            assert!(r.contains(a.lo()) && r.contains(a.hi()), "{r:?}");
        }
    }
    let d = Deriv::new(
        Interval::new(1e308, MAX),
        Interval::point(0.0),
        Interval::point(0.0),
    );
    let z = Deriv::constant(Interval::point(0.0));
    let r = <Deriv<Interval> as Scalar>::mix(&z, &d, &z);
    assert!(
        !r.f.lo().is_nan() && !r.fu.hi().is_nan() && !r.fv.lo().is_nan(),
        "{r:?}"
    );
}

/// Regression (found by this suite): `Affine::powf` took an exponent of
/// magnitude at least 2^53 (every such f64 is an even integer) for a
/// non-integer, so over `[-1, 0]` it gave `[0, 0]`, excluding `(-1)^1e30 = 1`.
#[test]
fn regression_powf_huge_even_exponent_on_negative_bases() {
    let p = 1e30f32;
    for (lo, hi) in [(-1.0, 0.0), (-1.0, -0.5), (-2.0, -1.0)] {
        for r in [
            Affine::from_range(lo, hi).powf(p).bounds(),
            Interval::new(lo, hi).powf(p as f64),
        ] {
            assert!(r.contains(lo.powf(p as f64)), "[{lo}, {hi}]^{p}: {r:?}");
            assert!(r.contains(hi.powf(p as f64)), "[{lo}, {hi}]^{p}: {r:?}");
        }
    }
    let r = Affine::from_range(-2.0, -1.0).powf(-p).bounds();
    assert!(r.contains(1.0) && r.contains(0.0), "{r:?}");
}

/// Regression (found by this suite): `Affine::pow` with a constant exponent
/// went through `powf`, which accepts negative bases for integer exponents,
/// and lost `pow`'s decoration: `pow([-1, -0.5], 2)` was undecorated while
/// `Interval::pow` (and `Scalar::pow`'s documented domain) say it left the
/// domain. The enclosure (the IEEE values) is unchanged.
#[test]
fn regression_pow_with_a_constant_exponent_is_decorated_below_zero() {
    let e = Affine::constant(2.0);
    let x = Affine::from_range(-1.0, -0.5);
    let r = x.pow(&e);
    assert_eq!(r.decoration(), Decoration::OutsideDomain);
    assert!(
        r.bounds().contains(1.0) && r.bounds().contains(0.25),
        "{r:?}"
    );
    let i = Interval::new(-1.0, -0.5).pow(Interval::point(2.0));
    assert_eq!(i.decoration(), Decoration::OutsideDomain);
    // in the domain, or with exponent 0, nothing changes
    assert_eq!(
        Affine::from_range(0.5, 1.0).pow(&e).decoration(),
        Decoration::Defined
    );
    assert_eq!(
        x.pow(&Affine::constant(0.0)).decoration(),
        Decoration::Defined
    );
}
