//! Calls: built-in functions (checked against the catalogue of
//! `analyze/builtins.rs`) and helpers, inlined at each call site.

use proc_macro2::Ident;

use super::{Checker, SourceRange};
use crate::analyze::builtins::{promotes, suggest, Builtin};
use crate::ast::*;
use crate::report::Problem;

impl Checker<'_> {
    pub(super) fn call(&mut self, c: &syn::ExprCall, pre: &mut Vec<Stmt>) -> Option<Expr> {
        let span = c.range();
        let syn::Expr::Path(p) = &*c.func else {
            self.unsupported(
                c.func.range(),
                "calling this",
                "call a built-in or a helper by name",
            );
            return None;
        };
        let Some(id) = p.path.get_ident() else {
            self.unsupported(
                c.func.range(),
                "a path",
                "call a built-in or a helper by name",
            );
            return None;
        };
        let name = id.to_string();
        let mut args = Vec::new();
        let mut failed = false;
        for a in &c.args {
            match self.expr(a, pre) {
                Some(e) => args.push(e),
                None => failed = true,
            }
        }
        if failed {
            return None;
        }
        if let Some(&h) = self.helpers.get(&name) {
            return self.inline(h, id, args, pre);
        }
        let Some(b) = Builtin::from_name(&name) else {
            let mut cands: Vec<&str> = Builtin::ALL.iter().map(|b| b.name()).collect();
            cands.extend(self.helpers.keys().map(|k| k.as_str()));
            let mut suggestion = suggest(&name, cands).map(str::to_string);
            if name == "mod" {
                suggestion = Some("modulo".into());
            }
            self.errors
                .report(id.span(), Problem::UnknownFunction { name, suggestion });
            return None;
        };
        if self.constant
            && (b.is_derivative() || b.is_lighting() || b.is_transform() || b == Builtin::Ambient)
        {
            self.errors.report(span, Problem::BadDefault);
            return None;
        }
        let tys: Vec<Ty> = args.iter().map(|a| a.ty).collect();
        let sig = match b.signature(&tys) {
            Ok(s) => s,
            Err(m) => {
                self.errors.report(span, Problem::BadCall(m));
                return None;
            }
        };
        let args: Vec<Expr> = args
            .into_iter()
            .zip(sig.args)
            .map(|(a, t)| self.convert(a, t))
            .collect();
        if let Err((i, m)) = b.check_args(&args) {
            self.errors.report(args[i].span, Problem::BadCall(m));
            return None;
        }
        Some(self.node(sig.ret, span, ExprKind::Call(b, args)))
    }

    fn inline(
        &mut self,
        h: &HelperDef,
        id: &Ident,
        args: Vec<Expr>,
        pre: &mut Vec<Stmt>,
    ) -> Option<Expr> {
        let name = h.name.to_string();
        if self.stack.contains(&name) {
            self.errors.report(id.span(), Problem::Recursion(name));
            return None;
        }
        if args.len() != h.params.len() {
            let s = if h.params.len() == 1 { "" } else { "s" };
            self.errors.report(
                id.span(),
                Problem::BadCall(format!(
                    "`{name}` takes {} argument{s}, found {}",
                    h.params.len(),
                    args.len()
                )),
            );
            return None;
        }
        let mut coerced = Vec::new();
        for (i, (a, (_, t))) in args.into_iter().zip(&h.params).enumerate() {
            if !promotes(a.ty, *t) {
                self.errors.report(
                    a.span,
                    Problem::BadCall(format!(
                        "argument {} of `{name}` must be a {}, found a {}",
                        i + 1,
                        t.name(),
                        a.ty.name()
                    )),
                );
                return None;
            }
            coerced.push(self.convert(a, *t));
        }
        let saved_scopes = std::mem::replace(&mut self.scopes, vec![Vec::new()]);
        let saved_prefix = std::mem::take(&mut self.prefix);
        self.inlines += 1;
        self.prefix = format!("{name}{}_", self.inlines);
        self.stack.push(name.clone());
        for (a, (pname, t)) in coerced.into_iter().zip(&h.params) {
            let v = self.new_var(&pname.to_string(), *t, false, VarKind::Local, pname.span());
            pre.push(Stmt::Let { var: v, init: a });
            self.bind(&pname.to_string(), v);
        }
        self.stmts(&h.body.stmts, pre, true);
        let result = match h.body.stmts.last() {
            Some(syn::Stmt::Expr(e, None)) => self.expr(e, pre).and_then(|r| {
                if promotes(r.ty, h.ret) && h.ret != Ty::Void {
                    Some(self.convert(r, h.ret))
                } else {
                    self.errors.report(
                        e.range(),
                        Problem::TypeMismatch(format!(
                            "`{name}` must return a {}, found a {}",
                            h.ret.name(),
                            r.ty.name()
                        )),
                    );
                    None
                }
            }),
            _ => {
                self.errors
                    .report(h.name.span(), Problem::MissingResult(name));
                None
            }
        };
        self.stack.pop();
        self.prefix = saved_prefix;
        self.scopes = saved_scopes;
        result.map(|mut r| {
            r.span = id.span().into();
            r
        })
    }
}
