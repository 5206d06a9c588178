//! Derivative analysis (paper sections 3.3 and 4): the derivative cone.
//!
//! Only the expressions that flow into `Du`, `Dv`, `Deriv`, `calculatenormal` or `area`
//! are computed on the derivative carrier (`Deriv<S>` or `Grad<S>`); everything else
//! stays plain `S`. The cone is backward-closed: every varying input of a node in the
//! cone is in the cone, every assignment of a variable in the cone is in it, and so is
//! every varying condition under which such an assignment happens (the value depends
//! on which branch ran). Uniform nodes never enter it: they lift to the carrier as
//! constants with zero derivatives. Globals read inside the cone must come from the
//! surface with their derivatives.

use crate::analyze::uniformity::Uniformity;
use crate::ast::{Expr, ExprKind, Range, Shader, Stmt, VarId};
use crate::report::{Errors, Problem};

/// Which nodes and variables live on the derivative carrier.
pub struct Cone {
    /// Per expression node.
    pub node: Vec<bool>,
    /// Per variable.
    pub var: Vec<bool>,
}

impl Cone {
    /// Whether the shader uses derivatives at all.
    pub fn is_empty(&self) -> bool {
        !self.node.iter().any(|&b| b)
    }
}

struct Def<'a> {
    value: &'a Expr,
    conds: Vec<&'a Expr>,
}

/// Compute the cone; a derivative inside a derivative's argument is an error.
pub fn analyze(sh: &Shader, uni: &Uniformity, errors: &mut Errors) -> Cone {
    let mut defs: Vec<Vec<Def>> = (0..sh.vars.len()).map(|_| Vec::new()).collect();
    let mut seeds = Vec::new();
    let mut scope = Scope {
        conds: Vec::new(),
        declared_at: vec![0; sh.vars.len()],
    };
    collect(&sh.body.stmts, &mut scope, uni, &mut defs, &mut seeds);
    let mut cone = Cone {
        node: vec![false; sh.nodes],
        var: vec![false; sh.vars.len()],
    };
    let mut st = State {
        uni,
        defs: &defs,
        cone: &mut cone,
        errors,
        reported: false,
        seed: sh.name.span().into(),
    };
    for (b, arg) in seeds {
        st.seed = arg.span;
        st.mark_expr(arg, b);
    }
    cone
}

/// The varying conditions around the statement being collected, and for every
/// variable how many of them were already open where it was declared.
struct Scope<'a> {
    conds: Vec<&'a Expr>,
    /// Per variable: `conds.len()` at its `let` (0 for the globals and outputs,
    /// which exist before every condition).
    declared_at: Vec<usize>,
}

fn collect<'a>(
    stmts: &'a [Stmt],
    scope: &mut Scope<'a>,
    uni: &Uniformity,
    defs: &mut [Vec<Def<'a>>],
    seeds: &mut Vec<(&'static str, &'a Expr)>,
) {
    for s in stmts {
        match s {
            Stmt::Let { var, init: value } | Stmt::Assign { var, value, .. } => {
                find_seeds(value, seeds);
                if matches!(s, Stmt::Let { .. }) {
                    scope.declared_at[*var] = scope.conds.len();
                }
                // Only the conditions opened since the variable's declaration decide
                // which of its assignments reached a point: a variable declared
                // inside a branch is never merged across that branch's condition.
                let open = scope.declared_at[*var].min(scope.conds.len());
                defs[*var].push(Def {
                    value,
                    conds: scope.conds[open..].to_vec(),
                });
            }
            Stmt::If {
                cond, then, els, ..
            } => {
                find_seeds(cond, seeds);
                let pushed = uni.varying(cond);
                if pushed {
                    scope.conds.push(cond);
                }
                collect(&then.stmts, scope, uni, defs, seeds);
                collect(&els.stmts, scope, uni, defs, seeds);
                if pushed {
                    scope.conds.pop();
                }
            }
            Stmt::For { lo, hi, body, .. } => {
                find_seeds(lo, seeds);
                find_seeds(hi, seeds);
                collect(&body.stmts, scope, uni, defs, seeds);
            }
            Stmt::While {
                pre, cond, body, ..
            } => {
                find_seeds(cond, seeds);
                let pushed = uni.varying(cond);
                if pushed {
                    scope.conds.push(cond);
                }
                collect(pre, scope, uni, defs, seeds);
                collect(&body.stmts, scope, uni, defs, seeds);
                if pushed {
                    scope.conds.pop();
                }
            }
        }
    }
}

fn find_seeds<'a>(e: &'a Expr, seeds: &mut Vec<(&'static str, &'a Expr)>) {
    if let ExprKind::Call(b, args) = &e.kind {
        if b.is_derivative() {
            for a in &args[b.derivative_args(args.len())] {
                seeds.push((b.name(), a));
            }
        }
    }
    for c in e.children() {
        find_seeds(c, seeds);
    }
}

struct State<'a, 'b> {
    uni: &'a Uniformity,
    defs: &'a [Vec<Def<'a>>],
    cone: &'b mut Cone,
    errors: &'b mut Errors,
    reported: bool,
    /// The argument of the derivative being closed (where a nested one is reported).
    seed: Range,
}

impl State<'_, '_> {
    fn mark_expr(&mut self, e: &Expr, under: &'static str) {
        if !self.uni.varying(e) || self.cone.node[e.id] {
            return;
        }
        self.cone.node[e.id] = true;
        match &e.kind {
            ExprKind::Var(v) => self.mark_var(*v, under),
            ExprKind::Call(b, _) if b.is_derivative() => {
                if !self.reported {
                    self.reported = true;
                    self.errors
                        .report(self.seed, Problem::NestedDerivative(under));
                }
                return;
            }
            _ => {}
        }
        for c in e.children() {
            self.mark_expr(c, under);
        }
    }

    fn mark_var(&mut self, v: VarId, under: &'static str) {
        if self.cone.var[v] {
            return;
        }
        self.cone.var[v] = true;
        for d in &self.defs[v] {
            self.mark_expr(d.value, under);
            for c in &d.conds {
                self.mark_expr(c, under);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::analyze::tests::analyzed;

    #[test]
    fn only_the_argument_cone_is_lifted() {
        let a = analyzed(quote::quote! {
            surface a() {
                let f = sin(s * 10.0);
                let g = cos(t);
                let d = Du(f);
                Ci = color(d, g, f);
            }
        });
        let name = |n: &str| a.shader.vars.iter().position(|v| v.name == n).unwrap();
        assert!(a.cone.var[name("f")]);
        assert!(!a.cone.var[name("g")]);
        assert!(!a.cone.var[name("d")]);
        assert!(!a.cone.var[a.shader.ci]);
    }

    #[test]
    fn conditions_of_assignments_join_the_cone() {
        let a = analyzed(quote::quote! {
            surface a() {
                let mut f = s;
                let c = t * 2.0;
                if c > 1.0 { f = s * 2.0; }
                Ci = Du(f);
            }
        });
        let name = |n: &str| a.shader.vars.iter().position(|v| v.name == n).unwrap();
        assert!(a.cone.var[name("f")]);
        assert!(
            a.cone.var[name("c")],
            "the condition's inputs are in the cone"
        );
    }

    #[test]
    fn derivative_free_shaders_have_an_empty_cone() {
        let a = analyzed(quote::quote! { surface a() { Ci = color(s, t, 0.0); } });
        assert!(a.cone.is_empty());
    }

    #[test]
    fn nested_derivatives_are_an_error() {
        let e = crate::analyze::tests::errors_of(quote::quote! {
            surface a() { let d = Du(s); Ci = Du(d * 2.0); }
        });
        assert!(e.iter().any(|m| m.contains("itself a derivative")), "{e:?}");
    }

    #[test]
    fn a_top_level_reassignment_is_a_new_version() {
        // `N` on the right is the surface's; the new `N` is not in the cone.
        let a = analyzed(quote::quote! {
            surface a() { N = calculatenormal(P + N * sin(s)); Ci = color(N.x, 0.0, 0.0); }
        });
        let ns: Vec<usize> = (0..a.shader.vars.len())
            .filter(|&v| a.shader.vars[v].name == "N")
            .collect();
        assert_eq!(ns.len(), 2);
        assert!(a.cone.var[ns[0]] && !a.cone.var[ns[1]]);
    }
}
