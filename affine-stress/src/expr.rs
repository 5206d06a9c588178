//! Expression trees in two variables over every operation, and the two
//! soundness checks run on them: containment of f64 point samples, and (for
//! Affine) libaa's validation at random assignments of the input noise symbols.
//!
//! Used by `affine-core/tests/expr_trees.rs` (proptest) and by this crate's
//! byte decoder, seeded long runs and fuzz target.

use crate::cases::{at, Case, Tolerance};
use crate::ops::{Bin, Tern, Un};
use affine_core::affine::Symbol;
use affine_core::{Affine, Decoration, Interval, Raa, Scalar};
use test_rng::{Random, XorShift64};

/// An expression in two variables `x` and `y`.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// The first input.
    X,
    /// The second input.
    Y,
    /// A uniform constant (entered through `Scalar::cst`).
    Const(f32),
    /// A one-argument operation.
    Un(Un, Box<Expr>),
    /// A two-argument operation.
    Bin(Bin, Box<Expr>, Box<Expr>),
    /// A three-argument operation.
    Tern(Tern, Box<Expr>, Box<Expr>, Box<Expr>),
}

impl Expr {
    /// Evaluate on any scalar; every `X` leaf is the same `x` (so range types
    /// see the correlations of the tree).
    pub fn eval<T: Scalar>(&self, x: &T, y: &T) -> T {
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
    pub fn eval_point<T: Scalar>(&self, x: &T, y: &T) -> Option<T> {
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

    /// The number of nodes.
    pub fn size(&self) -> usize {
        match self {
            Expr::X | Expr::Y | Expr::Const(_) => 1,
            Expr::Un(_, a) => 1 + a.size(),
            Expr::Bin(_, a, b) => 1 + a.size() + b.size(),
            Expr::Tern(_, a, b, c) => 1 + a.size() + b.size() + c.size(),
        }
    }
}

/// The relative positions `(tx, ty)` of a regular `(n + 1) x (n + 1)` grid over the box.
pub fn grid(n: usize) -> Vec<(f64, f64)> {
    let mut v = Vec::with_capacity((n + 1) * (n + 1));
    for i in 0..=n {
        for j in 0..=n {
            v.push((i as f64 / n as f64, j as f64 / n as f64));
        }
    }
    v
}

/// Evaluate `e` on the range type `S` over the box `x` by `y` and check that
/// the enclosure holds the f64 value at every relative position `ts` of the box.
///
/// A deep f64 evaluation can be far from the exact value (cancellation,
/// overflow to infinity then NaN, a step or floor at a rounded edge, `sin` of
/// a huge rounded argument), so a miss is confirmed against a rigorous
/// enclosure of the exact value at the same point (the tree evaluated on
/// point intervals, [`Case::exact`]): it is a violation only if the two are
/// disjoint and the exact computation stayed in every domain (an exact
/// enclosure decorated `OutsideDomain` means the real computation left a
/// domain at that point, where the f64 one, rounded, did not). `Ok(n)` counts the samples where the f64 value was outside but
/// the exact enclosure overlapped (the oracle's own error, not a violation).
pub fn contains_samples<S: Case>(
    e: &Expr,
    x: (f64, f64),
    y: (f64, f64),
    ts: &[(f64, f64)],
) -> Result<usize, String> {
    let r = e.eval(&S::input(x.0, x.1), &S::input(y.0, y.1));
    // Only the main value's domain is tracked by the oracle (a Deriv's other
    // two components run the same code at shifted points), and a deep f64
    // evaluation carries its own rounding error.
    let tol = Tolerance {
        in_domain: [true, S::NAME != "Deriv", S::NAME != "Deriv"],
        strict_infinities: false,
        relative: 1e-12,
        scale: 1.0,
    };
    let mut oracle_misses = 0;
    for &(tx, ty) in ts {
        let Some(p) = e.eval_point(&S::point(x.0, x.1, tx), &S::point(y.0, y.1, ty)) else {
            continue;
        };
        if let Err(m) = r.check(&p, &tol) {
            let q = e.eval(&S::exact(x.0, x.1, tx), &S::exact(y.0, y.1, ty));
            if m.contains("malformed") {
                return Err(format!("{}: {e:?} on x={x:?} y={y:?}: {m}", S::NAME));
            }
            r.confirm(&q, &tol).map_err(|c| {
                format!(
                    "{}: {e:?} on x={x:?} y={y:?} at ({tx}, {ty}): {m}; {c}",
                    S::NAME
                )
            })?;
            oracle_misses += 1;
        }
    }
    Ok(oracle_misses)
}

/// libaa's validation: fix the input symbols at `n` random values, evaluate in
/// f64, and check the value is within the result's radius over the symbols the
/// evaluation itself created (it checks the correlations, not just the range).
/// A miss is confirmed against the exact enclosure at the point as in
/// [`contains_samples`]; `Ok(n)` counts the unconfirmed misses.
pub fn affine_assignments(
    e: &Expr,
    x: (f64, f64),
    y: (f64, f64),
    seed: u64,
    n: usize,
) -> Result<usize, String> {
    let (ax, ay) = (Affine::from_range(x.0, x.1), Affine::from_range(y.0, y.1));
    let r = e.eval(&ax, &ay);
    if r.is_entire() {
        return Ok(0);
    }
    let (sx, sy) = (only_symbol(&ax), only_symbol(&ay));
    let mut rng = XorShift64::new(seed | 1);
    let mut oracle_misses = 0;
    for _ in 0..n {
        // A random point of the box, and the symbol values that give it: the
        // symbols are derived from the point (not the other way round), so
        // the f64 point is exactly the one the symbols stand for, up to one
        // rounding of the symbol (subnormal or tiny ranges would otherwise
        // see a large relative error in the point).
        let px = at(x.0, x.1, rng.next_f64());
        let py = at(y.0, y.1, rng.next_f64());
        let (ex, ey) = (symbol_value(&ax, px), symbol_value(&ay, py));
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
        let terms: f64 = r.terms().iter().map(|t| t.1.abs()).sum();
        let tol = 1e-9 * (value.abs() + terms + r.center().abs()) + 1e-300;
        let what = || format!("Affine symbols: {e:?} on x={x:?} y={y:?} at e=({ex}, {ey})");
        oracle_misses += confirm_miss(e, (px, py), want, value, slack, tol, what)?;
    }
    Ok(oracle_misses)
}

/// [`affine_assignments`] for the fixed-size form: `x` in the `u` slot, `y` in
/// the `v` slot; at random points of the box the f64 value must lie within
/// `x0 + xu eu + xv ev +- err` at the slots' values for that point.
pub fn raa_assignments(
    e: &Expr,
    x: (f64, f64),
    y: (f64, f64),
    seed: u64,
    n: usize,
) -> Result<usize, String> {
    let (ax, ay) = (Raa::from_range_u(x.0, x.1), Raa::from_range_v(y.0, y.1));
    let r = e.eval(&ax, &ay);
    if r.is_entire() {
        return Ok(0);
    }
    let slot = |a: &Raa, c: f64, p: f64| {
        if c == 0.0 {
            0.0
        } else {
            ((p - a.center()) / c).clamp(-1.0, 1.0)
        }
    };
    let mut rng = XorShift64::new(seed | 1);
    let mut oracle_misses = 0;
    for _ in 0..n {
        let px = at(x.0, x.1, rng.next_f64());
        let py = at(y.0, y.1, rng.next_f64());
        let (eu, ev) = (slot(&ax, ax.coeff_u(), px), slot(&ay, ay.coeff_v(), py));
        let Some(want) = e.eval_point(&px, &py).filter(|w: &f64| w.is_finite()) else {
            continue;
        };
        let value = r.center() + r.coeff_u() * eu + r.coeff_v() * ev;
        let slack = r.err();
        let size = r.coeff_u().abs() + r.coeff_v().abs() + r.err();
        let tol = 1e-9 * (value.abs() + size + r.center().abs()) + 1e-300;
        let what = || format!("Raa slots: {e:?} on x={x:?} y={y:?} at e=({eu}, {ev})");
        oracle_misses += confirm_miss(e, (px, py), want, value, slack, tol, what)?;
    }
    Ok(oracle_misses)
}

/// A symbol-assignment check at the point `(px, py)`: `Ok(0)` when the f64 value
/// `want` is within `slack + tol` of the form's `value` there; otherwise `Ok(1)` (an
/// oracle miss) unless the rigorous point enclosure of the tree confirms it, then
/// `Err` naming `what`. (An exact point enclosure decorated OutsideDomain: the
/// exact computation left a domain there, see `Case::confirm`.)
fn confirm_miss(
    e: &Expr,
    (px, py): (f64, f64),
    want: f64,
    value: f64,
    slack: f64,
    tol: f64,
    what: impl Fn() -> String,
) -> Result<usize, String> {
    let missed = (want - value).abs() > slack + tol;
    if !missed {
        return Ok(0);
    }
    let q = e.eval(&Interval::point(px), &Interval::point(py)).bounds();
    let (lo, hi) = (value - slack - tol, value + slack + tol);
    let in_domain = q.decoration() == Decoration::Defined;
    if in_domain && (q.hi() < lo || hi < q.lo()) {
        return Err(format!(
            "{}: f64 {want:e} vs {value:e} +- {slack:e}, exact point enclosure {q:?}",
            what()
        ));
    }
    Ok(1)
}

/// The value of the only symbol of the input `a = x0 + c e` at which `a = p`
/// (`0` for a constant input).
fn symbol_value(a: &Affine, p: f64) -> f64 {
    match a.terms() {
        [(_, c)] => ((p - a.center()) / c).clamp(-1.0, 1.0),
        _ => 0.0,
    }
}

fn only_symbol(a: &Affine) -> Option<Symbol> {
    a.terms().first().map(|(s, _)| *s)
}
