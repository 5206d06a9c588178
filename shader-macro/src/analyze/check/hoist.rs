//! Blocks and `if` expressions used as values, hoisted into statements that
//! assign a temporary, so the typed expressions never contain statements.

use super::{Checker, SourceRange};
use crate::analyze::builtins::join;
use crate::ast::*;
use crate::report::Problem;

impl Checker<'_> {
    pub(super) fn block_expr(&mut self, b: &syn::Block, pre: &mut Vec<Stmt>) -> Option<Expr> {
        self.scopes.push(Vec::new());
        self.stmts(&b.stmts, pre, true);
        let r = match b.stmts.last() {
            Some(syn::Stmt::Expr(e, None)) => self.expr(e, pre),
            _ => {
                self.errors.report(
                    b.range(),
                    Problem::TypeMismatch("this block has no value".into()),
                );
                None
            }
        };
        self.scopes.pop();
        r
    }

    /// `if c { a } else { b }` as a value: a temporary assigned in both branches.
    pub(super) fn if_expr(&mut self, i: &syn::ExprIf, pre: &mut Vec<Stmt>) -> Option<Expr> {
        let span = i.range();
        let Some((_, els)) = &i.else_branch else {
            self.errors.report(
                span,
                Problem::TypeMismatch("an `if` used as a value needs an `else`".into()),
            );
            return None;
        };
        let cond = self.cond(&i.cond, pre);
        let mut then_stmts = Vec::new();
        let a = self.block_expr(&i.then_branch, &mut then_stmts);
        let mut else_stmts = Vec::new();
        let b = match &**els {
            syn::Expr::Block(b) => self.block_expr(&b.block, &mut else_stmts),
            other => {
                self.scopes.push(Vec::new());
                let r = self.expr(other, &mut else_stmts);
                self.scopes.pop();
                r
            }
        };
        let (cond, a, b) = (cond?, a?, b?);
        let Some(ty) = join(a.ty, b.ty) else {
            self.errors.report(
                span,
                Problem::TypeMismatch(format!(
                    "the branches give a {} and a {}",
                    a.ty.name(),
                    b.ty.name()
                )),
            );
            return None;
        };
        let ty = if ty == Ty::Int { Ty::Float } else { ty };
        let init = match ty {
            Ty::Bool => self.node(Ty::Bool, span, ExprKind::Bool(false)),
            _ => {
                let z = self.node(Ty::Float, span, ExprKind::Float(0.0));
                self.convert(z, ty)
            }
        };
        let t = self.new_var("if", ty, true, VarKind::Temp, span);
        pre.push(Stmt::Let { var: t, init });
        let a = self.convert(a, ty);
        let b = self.convert(b, ty);
        then_stmts.push(Stmt::Assign {
            var: t,
            field: None,
            value: a,
            span,
        });
        else_stmts.push(Stmt::Assign {
            var: t,
            field: None,
            value: b,
            span,
        });
        pre.push(Stmt::If {
            cond,
            then: Block { stmts: then_stmts },
            els: Block { stmts: else_stmts },
            span: i.if_token.span,
        });
        Some(self.node(ty, span, ExprKind::Var(t)))
    }
}
