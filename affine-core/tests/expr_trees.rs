//! Random expression trees over every operation, evaluated on every range type
//! over random boxes: the enclosure must contain the f64 value at every sampled
//! point of the box, and for Affine, at every random assignment of the input
//! noise symbols the f64 value must be reachable by the result's own new
//! symbols (libaa's validation: it checks the correlations, not just the range).

mod common;

use affine_core::affine::Symbol;
use affine_core::{Affine, Deriv, Grad, Interval, Scalar};
use common::cases::{at, Case, Tolerance};
use common::ops::{Bin, Tern, Un, BINARY, TERNARY, UNARY};
use proptest::prelude::*;

/// An expression in two variables.
#[derive(Clone, Debug)]
pub enum Expr {
    X,
    Y,
    Const(f32),
    Un(Un, Box<Expr>),
    Bin(Bin, Box<Expr>, Box<Expr>),
    Tern(Tern, Box<Expr>, Box<Expr>, Box<Expr>),
}

impl Expr {
    fn eval<T: Scalar>(&self, x: &T, y: &T) -> T {
        match self {
            Expr::X => x.clone(),
            Expr::Y => y.clone(),
            Expr::Const(c) => T::cst(*c),
            Expr::Un(op, a) => op.apply(&a.eval(x, y)),
            Expr::Bin(op, a, b) => op.apply(&a.eval(x, y), &b.eval(x, y)),
            Expr::Tern(op, a, b, c) => op.apply(&a.eval(x, y), &b.eval(x, y), &c.eval(x, y)),
        }
    }

    /// The point oracle: like `eval`, but `None` as soon as an operation's
    /// input (its main value) leaves that operation's domain, where IEEE
    /// arithmetic gives values (`pow` of a negative base, infinities at poles)
    /// that the range types' set-based contract does not promise to hold.
    fn eval_point<T: Scalar>(&self, x: &T, y: &T) -> Option<T> {
        Some(match self {
            Expr::X => x.clone(),
            Expr::Y => y.clone(),
            Expr::Const(c) => T::cst(*c),
            Expr::Un(op, a) => {
                let a = a.eval_point(x, y)?;
                if !op.in_domain(a.center()) {
                    return None;
                }
                op.apply(&a)
            }
            Expr::Bin(op, a, b) => {
                let (a, b) = (a.eval_point(x, y)?, b.eval_point(x, y)?);
                if !op.in_domain(a.center(), b.center()) {
                    return None;
                }
                op.apply(&a, &b)
            }
            Expr::Tern(op, a, b, c) => op.apply(
                &a.eval_point(x, y)?,
                &b.eval_point(x, y)?,
                &c.eval_point(x, y)?,
            ),
        })
    }
}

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

/// Evaluate on a range type and check the enclosure at a 9 x 9 grid of the box.
fn contains_samples<S: Case>(e: &Expr, x: (f64, f64), y: (f64, f64)) -> Result<(), String> {
    let r = e.eval(&S::input(x.0, x.1), &S::input(y.0, y.1));
    for i in 0..=8 {
        for j in 0..=8 {
            let (tx, ty) = (i as f64 / 8.0, j as f64 / 8.0);
            let Some(p) = e.eval_point(&S::point(x.0, x.1, tx), &S::point(y.0, y.1, ty)) else {
                continue;
            };
            // Only the main value's domain is tracked by the oracle (a Deriv's
            // other two components run the same code at shifted points), and a
            // deep f64 evaluation carries its own rounding error.
            let tol = Tolerance {
                in_domain: [true, S::NAME != "Deriv", S::NAME != "Deriv"],
                strict_infinities: false,
                relative: 1e-12,
                scale: 1.0,
            };
            r.check(&p, &tol).map_err(|m| {
                format!("{}: {e:?} on x={x:?} y={y:?} at ({tx}, {ty}): {m}", S::NAME)
            })?;
        }
    }
    Ok(())
}

/// libaa's validation: fix the input symbols at random values, evaluate in f64,
/// and check the value is within the result's radius over the symbols the
/// evaluation itself created.
fn affine_assignments(e: &Expr, x: (f64, f64), y: (f64, f64), seed: u64) -> Result<(), String> {
    let (ax, ay) = (Affine::from_range(x.0, x.1), Affine::from_range(y.0, y.1));
    let r = e.eval(&ax, &ay);
    if r.is_entire() {
        return Ok(());
    }
    let (sx, sy) = (only_symbol(&ax), only_symbol(&ay));
    let mut state = seed | 1;
    for _ in 0..16 {
        let ex = uniform(&mut state);
        let ey = uniform(&mut state);
        let px = at(x.0, x.1, (ex + 1.0) / 2.0);
        let py = at(y.0, y.1, (ey + 1.0) / 2.0);
        let Some(want) = e.eval_point(&px, &py).filter(|w: &f64| w.is_finite()) else {
            continue;
        };
        // the result evaluated at the fixed input symbols, +- its other terms
        let mut value = r.center();
        let mut slack = 0.0;
        for &(sym, c) in r.terms() {
            if Some(sym) == sx {
                value += c * ex;
            } else if Some(sym) == sy {
                value += c * ey;
            } else {
                slack += c.abs();
            }
        }
        // the f64 arithmetic above rounds too: allow its own error
        let tol = 1e-9 * (value.abs() + slack + r.center().abs()) + 1e-300;
        if (want - value).abs() > slack + tol {
            return Err(format!(
                "{e:?} on x={x:?} y={y:?} at e=({ex}, {ey}): f64 {want:e} vs {value:e} +- {slack:e}"
            ));
        }
    }
    Ok(())
}

fn only_symbol(a: &Affine) -> Option<Symbol> {
    a.terms().first().map(|(s, _)| *s)
}

/// A uniform value in [-1, 1] from a xorshift state.
fn uniform(state: &mut u64) -> f64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    (*state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(
        std::env::var("EXPR_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(256)
    ))]

    #[test]
    fn interval_trees_are_sound(e in expr(), x in range(), y in range()) {
        prop_assert!(contains_samples::<Interval>(&e, x, y).is_ok(), "{}", contains_samples::<Interval>(&e, x, y).unwrap_err());
    }

    #[test]
    fn affine_trees_are_sound(e in expr(), x in range(), y in range(), seed in any::<u64>()) {
        if let Err(m) = contains_samples::<Affine>(&e, x, y) { prop_assert!(false, "{}", m); }
        if let Err(m) = affine_assignments(&e, x, y, seed) { prop_assert!(false, "{}", m); }
    }

    #[test]
    fn deriv_affine_trees_are_sound(e in expr(), x in range(), y in range()) {
        if let Err(m) = contains_samples::<Deriv<Affine>>(&e, x, y) { prop_assert!(false, "{}", m); }
    }

    #[test]
    fn grad_affine_trees_are_sound(e in expr(), x in range(), y in range()) {
        if let Err(m) = contains_samples::<Grad<Affine>>(&e, x, y) { prop_assert!(false, "{}", m); }
    }
}
