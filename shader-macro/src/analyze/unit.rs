//! Unit vectors: which `Vec3` values are known to have length at most 1 wherever
//! the shader runs, so that a cosine between two of them (the lighting built-ins'
//! `N . H`, a `dot` in the shader) may be bounded by 1 (Cauchy-Schwarz).
//!
//! Exactly, `normalize(x)` has length 1 (0 or less where `x` is 0), and
//! `faceforward(n, ..)`, `-n` and `reflect(i, n)` keep the length of `n`
//! (`|i - 2 (n . i) n|^2 = |i|^2 + 4 (n . i)^2 (|n|^2 - 1) <= |i|^2` for
//! `|n| <= 1`). A variable is unit when its `let` and every whole assignment
//! of it give a unit value: the greatest such set, found by striking out
//! variables until every one left passes (by induction over the shader's run,
//! each then holds a unit value whenever it is read; a varying `if`'s `select`
//! picks one branch's value at each point). Writing one component
//! (`v.x = ..`) makes a variable not unit.
//!
//! The bound is on the real values, so range carriers may drop what their
//! enclosure has past it (`Scalar::known_within`) while points keep what they
//! computed: the shader's function is unchanged.

use crate::analyze::builtins::Builtin;
use crate::ast::{Expr, ExprKind, Shader, Stmt, Ty, UnOp, VarId};

/// Per variable, whether it is known to hold a vector of length at most 1.
#[derive(Debug, Default)]
pub struct UnitVars {
    unit: Vec<bool>,
}

impl UnitVars {
    /// Whether `e` is a vector of length at most 1 wherever it is evaluated.
    pub fn is_unit(&self, e: &Expr) -> bool {
        if e.ty != Ty::Vec3 {
            return false;
        }
        match &e.kind {
            ExprKind::Var(v) => self.unit[*v],
            ExprKind::Unary(UnOp::Neg, x) => self.is_unit(x),
            ExprKind::Call(Builtin::Normalize, _) => true,
            ExprKind::Call(Builtin::Faceforward, args) => self.is_unit(&args[0]),
            ExprKind::Call(Builtin::Reflect, args) => {
                self.is_unit(&args[0]) && self.is_unit(&args[1])
            }
            _ => false,
        }
    }
}

/// The unit variables of `sh`.
pub fn analyze(sh: &Shader) -> UnitVars {
    let mut assignments: Vec<Vec<AssignedValue<'_>>> = vec![Vec::new(); sh.vars.len()];
    collect(&sh.body.stmts, &mut assignments);
    let mut u = UnitVars {
        unit: sh.vars.iter().map(|v| v.ty == Ty::Vec3).collect(),
    };
    loop {
        let struck: Vec<VarId> = (0..sh.vars.len())
            .filter(|&v| u.unit[v])
            .filter(|&v| {
                assignments[v].iter().any(|a| match a {
                    AssignedValue::Whole(e) => !u.is_unit(e),
                    AssignedValue::Component => true,
                })
            })
            .collect();
        if struck.is_empty() {
            return u;
        }
        for v in struck {
            u.unit[v] = false;
        }
    }
}

/// What one statement stores into a variable.
#[derive(Clone, Copy)]
enum AssignedValue<'a> {
    /// `let v = e` or `v = e`.
    Whole(&'a Expr),
    /// `v.x = e`.
    Component,
}

fn collect<'a>(stmts: &'a [Stmt], out: &mut [Vec<AssignedValue<'a>>]) {
    for s in stmts {
        match s {
            Stmt::Let { var, init } => out[*var].push(AssignedValue::Whole(init)),
            Stmt::Assign {
                var, field, value, ..
            } => out[*var].push(match field {
                None => AssignedValue::Whole(value),
                Some(_) => AssignedValue::Component,
            }),
            Stmt::If { then, els, .. } => {
                collect(&then.stmts, out);
                collect(&els.stmts, out);
            }
            Stmt::For { body, .. } => collect(&body.stmts, out),
            Stmt::While { pre, body, .. } => {
                collect(pre, out);
                collect(&body.stmts, out);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::analyze::tests::analyzed;

    /// The unit flags of the variables named `names`, in order.
    fn flags(src: proc_macro2::TokenStream, names: &[&str]) -> Vec<bool> {
        let a = analyzed(src);
        names
            .iter()
            .map(|n| {
                let v = a
                    .shader
                    .vars
                    .iter()
                    .position(|v| v.name == *n)
                    .unwrap_or_else(|| panic!("no variable {n}"));
                a.unit.unit[v]
            })
            .collect()
    }

    #[test]
    fn normalize_and_what_keeps_its_length_are_unit() {
        let f = flags(
            quote::quote! {
                surface a() {
                    let n = normalize(N);
                    let f = faceforward(n, I);
                    let v = -normalize(I);
                    let r = reflect(-v, f);
                    let w = N;
                    let s = n * 0.5;
                    let h = normalize(w) + v;
                    Ci = color(dot(f, v), dot(r, s.x * w), h.z);
                }
            },
            &["n", "f", "v", "r", "w", "s", "h"],
        );
        assert_eq!(f, [true, true, true, true, false, false, false]);
    }

    #[test]
    fn a_variable_is_unit_only_if_every_assignment_is() {
        let f = flags(
            quote::quote! {
                surface a() {
                    let mut a = normalize(N);
                    let mut b = normalize(I);
                    let mut c = normalize(I);
                    let mut d = normalize(N);
                    if s > 0.5 { a = -b; b = a; }
                    for i in 0..3 { c = c * 2.0; }
                    d.x = 0.5;
                    Ci = color(a.x + b.y, c.z, d.z);
                }
            },
            &["a", "b", "c", "d"],
        );
        assert_eq!(f, [true, true, false, false]);
    }

    #[test]
    fn a_cycle_through_a_non_unit_value_is_not_unit() {
        let f = flags(
            quote::quote! {
                surface a() {
                    let mut a = normalize(N);
                    let mut b = normalize(I);
                    while s > 0.5 { a = b; b = a + I; }
                    Ci = color(a.x, b.y, 0.0);
                }
            },
            &["a", "b"],
        );
        assert_eq!(f, [false, false]);
    }
}
