//! Uniform/varying analysis (paper section 4).
//!
//! An expression is *varying* if it reads a global, a varying variable, or calls a
//! built-in that reads the shaded point (the lighting functions); everything else
//! (literals, parameters, and whatever depends only on them) is *uniform* and is
//! computed in plain `f32`. A variable is varying if any of its assignments stores a
//! varying value or happens under a varying condition (an `if` or `while` whose
//! condition varies): uniformity is a fixpoint over assignments, since a variable
//! can turn varying late (`m += noise(P)` in a loop).

use crate::ast::{Block, CmpOp, Expr, ExprKind, Shader, Stmt};
use crate::report::{Errors, Problem};

/// Which nodes and variables are varying.
pub struct Uniformity {
    /// Per expression node.
    pub node: Vec<bool>,
    /// Per variable.
    pub var: Vec<bool>,
}

impl Uniformity {
    /// Whether an expression is varying.
    pub fn varying(&self, e: &Expr) -> bool {
        self.node[e.id]
    }
}

/// Run the analysis and report the uniformity errors.
pub fn analyze(sh: &Shader, errors: &mut Errors) -> Uniformity {
    let mut u = Uniformity {
        node: vec![false; sh.nodes],
        var: vec![false; sh.vars.len()],
    };
    loop {
        let mut changed = false;
        walk(sh, &sh.body, false, &mut u, &mut changed);
        if !changed {
            break;
        }
    }
    report(sh, &sh.body, false, &u, errors);
    for e in &sh.defaults {
        expr(e, &mut u);
    }
    u
}

fn expr(e: &Expr, u: &mut Uniformity) -> bool {
    let mut any = false;
    for c in e.children() {
        any |= expr(c, u);
    }
    let v = match &e.kind {
        ExprKind::Global(_) => true,
        ExprKind::Var(v) => u.var[*v],
        ExprKind::Call(b, args) => {
            any || b.is_lighting() || b.is_derivative() || !b.implicit_reads(args.len()).is_empty()
        }
        ExprKind::Float(_) | ExprKind::Int(_) | ExprKind::Bool(_) | ExprKind::Str(_) => false,
        ExprKind::Param(_) => false,
        _ => any,
    };
    u.node[e.id] = v;
    v
}

fn set_var(sh: &Shader, v: usize, varying: bool, u: &mut Uniformity, changed: &mut bool) {
    // A `Uniform<..>`-declared variable never turns varying; the report says why.
    let fixed = sh.vars[v].uniform_decl || sh.vars[v].ty == crate::ast::Ty::Int;
    if varying && !u.var[v] && !fixed {
        u.var[v] = true;
        *changed = true;
    }
}

fn walk(sh: &Shader, b: &Block, ctrl: bool, u: &mut Uniformity, changed: &mut bool) {
    walk_stmts(sh, &b.stmts, ctrl, u, changed)
}

fn walk_stmts(sh: &Shader, stmts: &[Stmt], ctrl: bool, u: &mut Uniformity, changed: &mut bool) {
    for s in stmts {
        match s {
            Stmt::Let { var, init } => {
                let v = expr(init, u) || ctrl;
                set_var(sh, *var, v, u, changed);
            }
            Stmt::Assign { var, value, .. } => {
                let v = expr(value, u) || ctrl;
                set_var(sh, *var, v, u, changed);
            }
            Stmt::If {
                cond, then, els, ..
            } => {
                let c = expr(cond, u) || ctrl;
                walk(sh, then, c, u, changed);
                walk(sh, els, c, u, changed);
            }
            Stmt::For { lo, hi, body, .. } => {
                let c = expr(lo, u) | expr(hi, u) || ctrl;
                walk(sh, body, c, u, changed);
            }
            Stmt::While {
                pre, cond, body, ..
            } => {
                let c = expr(cond, u) || ctrl;
                walk_stmts(sh, pre, c, u, changed);
                walk(sh, body, c, u, changed);
            }
        }
    }
}

fn report(sh: &Shader, b: &Block, ctrl: bool, u: &Uniformity, errors: &mut Errors) {
    report_stmts(sh, &b.stmts, ctrl, u, errors)
}

fn report_stmts(sh: &Shader, stmts: &[Stmt], ctrl: bool, u: &Uniformity, errors: &mut Errors) {
    for s in stmts {
        match s {
            Stmt::Let { var, init } => {
                report_expr(init, u, errors);
                let int = sh.vars[*var].ty == crate::ast::Ty::Int;
                if (sh.vars[*var].uniform_decl || int) && (u.varying(init) || ctrl) {
                    errors.report(
                        init.span,
                        Problem::VaryingIntoUniform(sh.vars[*var].name.clone()),
                    );
                }
            }
            Stmt::Assign {
                var, value, span, ..
            } => {
                report_expr(value, u, errors);
                let int = sh.vars[*var].ty == crate::ast::Ty::Int;
                if (sh.vars[*var].uniform_decl || int) && (u.varying(value) || ctrl) {
                    let at = if u.varying(value) { value.span } else { *span };
                    errors.report(at, Problem::VaryingIntoUniform(sh.vars[*var].name.clone()));
                }
            }
            Stmt::If {
                cond, then, els, ..
            } => {
                report_expr(cond, u, errors);
                let c = u.varying(cond) || ctrl;
                report(sh, then, c, u, errors);
                report(sh, els, c, u, errors);
            }
            Stmt::For { lo, hi, body, .. } => {
                report_expr(lo, u, errors);
                report_expr(hi, u, errors);
                for b in [lo, hi] {
                    if u.varying(b) {
                        errors.report(b.span, Problem::VaryingForBounds);
                    }
                }
                report(sh, body, ctrl, u, errors);
            }
            Stmt::While {
                pre, cond, body, ..
            } => {
                report_expr(cond, u, errors);
                let c = u.varying(cond) || ctrl;
                report_stmts(sh, pre, c, u, errors);
                report(sh, body, c, u, errors);
            }
        }
    }
}

fn report_expr(e: &Expr, u: &Uniformity, errors: &mut Errors) {
    e.walk(&mut |n| match &n.kind {
        ExprKind::Cmp(CmpOp::Eq | CmpOp::Ne, a, b)
            if (u.varying(a) || u.varying(b)) && a.ty != crate::ast::Ty::Int =>
        {
            errors.report(n.span, Problem::VaryingEquality)
        }
        ExprKind::Call(b, args) => {
            for &i in b.uniform_args(args.len()) {
                if let Some(a) = args.get(i) {
                    if u.varying(a) {
                        errors.report(
                            a.span,
                            Problem::VaryingArgument {
                                func: b.name(),
                                index: i + 1,
                            },
                        );
                    }
                }
            }
            if b.is_derivative() {
                let checked: &[Expr] = &args[b.derivative_args(args.len())];
                for a in checked {
                    if !u.varying(a) {
                        errors.report(a.span, Problem::UniformDerivative(b.name()));
                    }
                }
            }
        }
        _ => {}
    });
}

#[cfg(test)]
mod tests {
    use crate::analyze::tests::checked;

    #[test]
    fn parameters_are_uniform_globals_varying() {
        let (sh, u, _) = checked(quote::quote! {
            surface a(k: f32 = 1.0) {
                let x = k * 2.0;
                let y = s * k;
                Ci = color(x, y, 0.0);
            }
        });
        let name = |n: &str| sh.vars.iter().position(|v| v.name == n).unwrap();
        assert!(!u.var[name("x")]);
        assert!(u.var[name("y")]);
        assert!(u.var[sh.ci]);
    }

    #[test]
    fn a_variable_turns_varying_late_and_under_varying_control() {
        let (sh, u, _) = checked(quote::quote! {
            surface a() {
                let mut m = 0.0;
                let mut c = 0.0;
                for i in 0..3 { m += s * 2.0; }
                if t > 0.5 { c = 1.0; }
                Ci = color(m, c, 0.0);
            }
        });
        let name = |n: &str| sh.vars.iter().position(|v| v.name == n).unwrap();
        assert!(u.var[name("m")]);
        assert!(u.var[name("c")], "assigned under a varying condition");
        assert!(!u.var[name("i")]);
    }

    #[test]
    fn uniform_errors() {
        for (src, msg) in [
            (
                quote::quote! { surface a() { let k: Uniform<f32> = s; } },
                "must stay uniform",
            ),
            (
                quote::quote! { surface a() { if s == 0.5 { Ci = 1.0; } } },
                "`==` and `!=`",
            ),
            (quote::quote! { surface a() { let n = floor(s); } }, ""),
            (
                quote::quote! { surface a() { let d = Du(2.0); } },
                "always zero",
            ),
        ] {
            let e = crate::analyze::tests::errors_of(src);
            if msg.is_empty() {
                assert!(e.is_empty(), "{e:?}");
            } else {
                assert!(e.iter().any(|m| m.contains(msg)), "{e:?}");
            }
        }
    }
}
