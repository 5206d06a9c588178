//! The conformance suite, generated once and run for every range type.
//!
//! For every operation of `Scalar` and every spicy input range, the result's
//! enclosure must contain the f64 point oracle at the endpoints, at the
//! operation's critical points and at 64+ points inside (see `common`).
//! Deriv and Grad are checked component by component against `Deriv<f64>` and
//! `Grad<f64>`. Proptest adds random ranges on top of the fixed table.

mod common;

use affine_core::{Affine, Deriv, Grad, Interval, Raa};
use affine_stress::cases::Case;
use affine_stress::ops::{BINARY, TERNARY, UNARY};
use affine_stress::ranges::{spicy, spicy_pairs};
use common::{check_binary, check_ternary, check_unary, report};
use proptest::prelude::*;

fn unary_table<S: Case>() {
    let mut failures = Vec::new();
    let mut n = 0;
    for &op in UNARY {
        for (lo, hi) in spicy() {
            check_unary::<S>(op, lo, hi, &mut failures);
            n += 1;
        }
    }
    report(failures, n);
}

fn binary_table<S: Case>() {
    let mut failures = Vec::new();
    let mut n = 0;
    for &op in BINARY {
        for (x, y) in spicy_pairs() {
            check_binary::<S>(op, x, y, &mut failures);
            n += 1;
        }
    }
    report(failures, n);
}

fn ternary_table<S: Case>() {
    let ranges = [
        (0.0, 0.0),
        (0.0, 1.0),
        (-1.0, 0.5),
        (0.2, 0.3),
        (1.0, 1.0),
        (0.9, 2.0),
        (-5.0, 5.0),
    ];
    let mut failures = Vec::new();
    let mut n = 0;
    for &op in TERNARY {
        for a in ranges {
            for b in ranges {
                for c in ranges {
                    check_ternary::<S>(op, [a, b, c], &mut failures);
                    n += 1;
                }
            }
        }
    }
    report(failures, n);
}

/// A random finite range: a centre over many magnitudes and a width from 1e-12 to 1e6.
fn any_range() -> impl Strategy<Value = (f64, f64)> {
    (-30i32..30, -1.0f64..1.0, -12i32..7, 0.0f64..1.0).prop_map(|(e, m, we, wm)| {
        let c = m * 10f64.powi(e / 3);
        let w = (1.0 + 9.0 * wm) * 10f64.powi(we);
        (c - w / 2.0, c + w / 2.0)
    })
}

macro_rules! conformance {
    ($($name:ident => $ty:ty),* $(,)?) => {$(
        mod $name {
            use super::*;

            #[test]
            fn unary_ops_contain_the_point_oracle() {
                unary_table::<$ty>();
            }

            #[test]
            fn binary_ops_contain_the_point_oracle() {
                binary_table::<$ty>();
            }

            #[test]
            fn ternary_ops_contain_the_point_oracle() {
                ternary_table::<$ty>();
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(64))]
                #[test]
                fn random_ranges_unary(r in any_range(), k in 0..UNARY.len()) {
                    let mut failures = Vec::new();
                    check_unary::<$ty>(UNARY[k], r.0, r.1, &mut failures);
                    prop_assert!(failures.is_empty(), "{:?}", failures);
                }

                #[test]
                fn random_ranges_binary(x in any_range(), y in any_range(), k in 0..BINARY.len()) {
                    let mut failures = Vec::new();
                    check_binary::<$ty>(BINARY[k], x, y, &mut failures);
                    prop_assert!(failures.is_empty(), "{:?}", failures);
                }
            }
        }
    )*};
}

conformance! {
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
