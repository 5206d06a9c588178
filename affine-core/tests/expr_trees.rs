//! Random expression trees over every operation, evaluated on every range type
//! over random boxes: the enclosure must contain the f64 value at every sampled
//! point of the box, and for Affine, at every random assignment of the input
//! noise symbols the f64 value must be reachable by the result's own new
//! symbols (libaa's validation: it checks the correlations, not just the range).
//!
//! The trees and checks live in `affine-stress` (`affine_stress::expr`), whose
//! seeded long run and fuzz target go further.
//! `EXPR_CASES=N` raises the number of cases per carrier (default 256).

use affine_core::{Affine, Deriv, Grad, Interval, Raa};
use affine_stress::expr::{affine_assignments, contains_samples, grid, raa_assignments, Expr};
use affine_stress::ops::{Bin, Tern, Un, BINARY, TERNARY, UNARY};
use proptest::prelude::*;

fn expr() -> impl Strategy<Value = Expr> {
    let leaf = prop_oneof![
        3 => Just(Expr::X),
        3 => Just(Expr::Y),
        1 => prop::sample::select(vec![0.0f32, 0.5, 1.0, -1.0, 2.0, 3.25, 1e-3, 100.0]).prop_map(Expr::Const),
    ];
    leaf.prop_recursive(8, 48, 3, |inner| {
        prop_oneof![
            4 => (prop::sample::select(UNARY.to_vec()), inner.clone())
                .prop_map(|(op, a)| Expr::Un(op, Box::new(a))),
            4 => (prop::sample::select(BINARY.to_vec()), inner.clone(), inner.clone())
                .prop_map(|(op, a, b)| Expr::Bin(op, Box::new(a), Box::new(b))),
            1 => (prop::sample::select(TERNARY.to_vec()), inner.clone(), inner.clone(), inner)
                .prop_map(|(op, a, b, c)| Expr::Tern(op, Box::new(a), Box::new(b), Box::new(c))),
        ]
    })
}

fn range() -> impl Strategy<Value = (f64, f64)> {
    (-4.0f64..4.0, -6i32..2, 0.0f64..1.0).prop_map(|(c, we, wm)| {
        let w = (1.0 + 9.0 * wm) * 10f64.powi(we);
        (c - w / 2.0, c + w / 2.0)
    })
}

/// Every carrier on one tree and box, on a 9 x 9 grid; Affine also at 16
/// random assignments of its input symbols.
fn all_carriers(e: &Expr, x: (f64, f64), y: (f64, f64)) -> Result<(), String> {
    let ts = grid(8);
    contains_samples::<Interval>(e, x, y, &ts)?;
    contains_samples::<Affine>(e, x, y, &ts)?;
    affine_assignments(e, x, y, 0x5eed, 16)?;
    contains_samples::<Deriv<Affine>>(e, x, y, &ts)?;
    contains_samples::<Grad<Affine>>(e, x, y, &ts)?;
    contains_samples::<Raa>(e, x, y, &ts)?;
    raa_assignments(e, x, y, 0x5eed, 16)?;
    contains_samples::<Deriv<Raa>>(e, x, y, &ts)?;
    contains_samples::<Grad<Raa>>(e, x, y, &ts)?;
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(
        std::env::var("EXPR_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(256)
    ))]

    #[test]
    fn interval_trees_are_sound(e in expr(), x in range(), y in range()) {
        if let Err(m) = contains_samples::<Interval>(&e, x, y, &grid(8)) { prop_assert!(false, "{}", m); }
    }

    #[test]
    fn affine_trees_are_sound(e in expr(), x in range(), y in range(), seed in any::<u64>()) {
        if let Err(m) = contains_samples::<Affine>(&e, x, y, &grid(8)) { prop_assert!(false, "{}", m); }
        if let Err(m) = affine_assignments(&e, x, y, seed, 16) { prop_assert!(false, "{}", m); }
    }

    #[test]
    fn deriv_affine_trees_are_sound(e in expr(), x in range(), y in range()) {
        if let Err(m) = contains_samples::<Deriv<Affine>>(&e, x, y, &grid(8)) { prop_assert!(false, "{}", m); }
    }

    #[test]
    fn raa_trees_are_sound(e in expr(), x in range(), y in range(), seed in any::<u64>()) {
        if let Err(m) = contains_samples::<Raa>(&e, x, y, &grid(8)) { prop_assert!(false, "{}", m); }
        if let Err(m) = raa_assignments(&e, x, y, seed, 16) { prop_assert!(false, "{}", m); }
    }

    #[test]
    fn deriv_raa_trees_are_sound(e in expr(), x in range(), y in range()) {
        if let Err(m) = contains_samples::<Deriv<Raa>>(&e, x, y, &grid(8)) { prop_assert!(false, "{}", m); }
    }

    #[test]
    fn grad_raa_trees_are_sound(e in expr(), x in range(), y in range()) {
        if let Err(m) = contains_samples::<Grad<Raa>>(&e, x, y, &grid(8)) { prop_assert!(false, "{}", m); }
    }

    #[test]
    fn grad_affine_trees_are_sound(e in expr(), x in range(), y in range()) {
        if let Err(m) = contains_samples::<Grad<Affine>>(&e, x, y, &grid(8)) { prop_assert!(false, "{}", m); }
    }
}

fn b(e: Expr) -> Box<Expr> {
    Box::new(e)
}

/// Found by `EXPR_CASES=20000`: `ceil` of a negative range is `-0`, and the
/// f64 oracle's IEEE `atan2(-0, x < 0)` was `-pi` while Affine (like the
/// `(-pi, pi]` contract) says `pi`; the smoothstep then flipped from 0 to 1.
/// Fixed in the point types (`-0` is the same real as `+0`).
#[test]
fn regression_atan2_of_negative_zero_on_the_branch_cut() {
    let e = Expr::Tern(
        Tern::Smoothstep,
        b(Expr::X),
        b(Expr::Bin(
            Bin::Atan2,
            b(Expr::Un(Un::Ceil, b(Expr::X))),
            b(Expr::X),
        )),
        b(Expr::Tern(
            Tern::SelectOnStep,
            b(Expr::X),
            b(Expr::X),
            b(Expr::X),
        )),
    );
    let x = (-0.7197887661121583, -0.7097887661121582);
    all_carriers(&e, x, (-0.5, 0.5)).unwrap();
    let direct = Expr::Bin(
        Bin::Atan2,
        b(Expr::Un(Un::Neg, b(Expr::Const(0.0)))),
        b(Expr::X),
    );
    all_carriers(&direct, (-2.0, -1.0), (0.0, 1.0)).unwrap();
}
