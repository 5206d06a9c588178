//! Needs analysis: which globals the shader reads, and which of them it needs with
//! derivatives (those read inside the derivative cone).
//!
//! Helpers are inlined before this runs, so globals read through helpers count.
//! Built-ins add their implicit reads: the lighting functions read `P`, the
//! two-argument `faceforward` reads `Ng`, and the derivative operators read the
//! steps `du`, `dv`. The transform family reads the scene's coordinate systems,
//! which a surface then has to supply (`spaces`).

use std::collections::BTreeSet;

use crate::analyze::derivatives::Cone;
use crate::ast::{Expr, ExprKind, Global, Shader, Stmt};

/// The two sets that become the shader's `const NEEDS`.
#[derive(Debug, Default, PartialEq, Eq)]
pub struct NeedSets {
    /// Every global read.
    pub read: BTreeSet<Global>,
    /// The globals needed as derivative carriers.
    pub deriv: BTreeSet<Global>,
    /// Whether a built-in maps between coordinate systems (`transform` and its kin).
    pub spaces: bool,
}

/// Compute both sets.
pub fn analyze(sh: &Shader, cone: &Cone) -> NeedSets {
    let mut n = NeedSets::default();
    visit(&sh.body.stmts, &mut |e: &Expr| {
        let in_cone = cone.node[e.id];
        match &e.kind {
            ExprKind::Global(g) => {
                n.read.insert(*g);
                if in_cone {
                    n.deriv.insert(*g);
                }
            }
            ExprKind::Call(b, args) => {
                n.spaces |= b.is_transform();
                for g in b.implicit_reads(args.len()) {
                    n.read.insert(*g);
                    if in_cone && !matches!(g, Global::Du | Global::Dv) {
                        n.deriv.insert(*g);
                    }
                }
            }
            _ => {}
        }
    });
    n
}

fn visit(stmts: &[Stmt], f: &mut dyn FnMut(&Expr)) {
    for s in stmts {
        match s {
            Stmt::Let { init: e, .. } | Stmt::Assign { value: e, .. } => e.walk(f),
            Stmt::If {
                cond, then, els, ..
            } => {
                cond.walk(f);
                visit(&then.stmts, f);
                visit(&els.stmts, f);
            }
            Stmt::For { lo, hi, body, .. } => {
                lo.walk(f);
                hi.walk(f);
                visit(&body.stmts, f);
            }
            Stmt::While {
                pre, cond, body, ..
            } => {
                visit(pre, f);
                cond.walk(f);
                visit(&body.stmts, f);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::analyze::tests::analyzed;
    use crate::ast::Global;

    #[test]
    fn reading_s_and_t_needs_no_normal() {
        let a = analyzed(quote::quote! {
            surface a() { Ci = color(s, t, 0.0) * modulo(s * 4.0, 1.0); }
        });
        assert_eq!(
            a.needs.read.iter().copied().collect::<Vec<_>>(),
            vec![Global::S, Global::T]
        );
        assert!(a.needs.deriv.is_empty());
    }

    #[test]
    fn helpers_and_lighting_count() {
        let a = analyzed(quote::quote! {
            fn facing(n: Normal) -> f32 { dot(n, I) }
            surface a() { Ci = diffuse(N) * facing(N); }
        });
        let read: Vec<_> = a.needs.read.iter().copied().collect();
        assert_eq!(read, vec![Global::P, Global::N, Global::I]);
    }

    #[test]
    fn only_the_transform_family_reads_the_spaces() {
        let plain = analyzed(quote::quote! { surface a() { Ci = diffuse(normalize(N)); } });
        assert!(!plain.needs.spaces);
        for call in [
            quote::quote!(transform("shader", P)),
            quote::quote!(vtransform("object", "camera", N)),
            quote::quote!(ntransform("camera", N)),
        ] {
            let a = analyzed(quote::quote! {
                fn f(n: Normal) -> Vector { #call + n }
                surface a() { let q = f(N); Ci = color(q.x, q.y, q.z); }
            });
            assert!(a.needs.spaces, "{call}");
        }
    }

    #[test]
    fn derivative_globals() {
        let a = analyzed(quote::quote! {
            surface a() { let n = calculatenormal(P + N * sin(s)); Ci = color(n.x, t, 0.0); }
        });
        let deriv: Vec<_> = a.needs.deriv.iter().copied().collect();
        assert_eq!(deriv, vec![Global::P, Global::N, Global::S]);
        assert!(a.needs.read.contains(&Global::T));
    }
}
