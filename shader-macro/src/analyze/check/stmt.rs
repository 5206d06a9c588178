//! Statements: `let`, assignments (a whole assignment in the declaring block
//! starts a new version), `if`, `for` and `while`.

use super::{compound, Checker, Name, SourceRange};
use crate::analyze::builtins::{promotes, suggest, Builtin};
use crate::ast::*;
use crate::report::Problem;

impl Checker<'_> {
    /// Check statements into `out`. With `value`, the trailing expression is not checked
    /// here (the caller takes it as the block's value).
    pub(super) fn stmts(&mut self, stmts: &[syn::Stmt], out: &mut Vec<Stmt>, value: bool) {
        let n = stmts.len();
        for (i, s) in stmts.iter().enumerate() {
            if value && i + 1 == n && matches!(s, syn::Stmt::Expr(_, None)) {
                break;
            }
            self.stmt(s, out);
        }
    }

    fn block(&mut self, b: &syn::Block) -> Block {
        self.scopes.push(Vec::new());
        let mut out = Vec::new();
        self.stmts(&b.stmts, &mut out, false);
        self.scopes.pop();
        Block { stmts: out }
    }

    fn stmt(&mut self, s: &syn::Stmt, out: &mut Vec<Stmt>) {
        match s {
            syn::Stmt::Local(l) => self.local(l, out),
            syn::Stmt::Item(it) => self.unsupported(
                it.range(),
                "an item inside a shader body",
                "move helper `fn`s to the top level of the `shader!` block",
            ),
            syn::Stmt::Macro(m) => self.unsupported(
                m.range(),
                "a macro call",
                "shader bodies are plain expressions and statements; call a built-in instead",
            ),
            // An empty statement (`;;`, which syn gives as an empty `Verbatim`) does nothing.
            syn::Stmt::Expr(syn::Expr::Verbatim(t), Some(_)) if t.is_empty() => {}
            syn::Stmt::Expr(e, semi) => self.expr_stmt(e, semi.is_some(), out),
        }
    }

    fn local(&mut self, l: &syn::Local, out: &mut Vec<Stmt>) {
        let (pat, ty) = match &l.pat {
            syn::Pat::Type(pt) => (&*pt.pat, Some(&*pt.ty)),
            p => (p, None),
        };
        let syn::Pat::Ident(pi) = pat else {
            self.unsupported(l.pat.range(), "a pattern", "bind one name: `let x = ...;`");
            return;
        };
        let name = pi.ident.to_string();
        let mutable = pi.mutability.is_some();
        let (declared, uniform) = match ty {
            None => (None, false),
            Some(t) => match local_type(t) {
                Some(x) => (Some(x.0), x.1),
                None => {
                    self.errors.report(
                        t.range(),
                        Problem::BadParamType(quote::quote!(#t).to_string().replace(' ', "")),
                    );
                    return;
                }
            },
        };
        let Some(init) = &l.init else {
            self.errors
                .report(pi.ident.span(), Problem::LetWithoutValue(name.clone()));
            // Bind it anyway so that its uses do not report more errors.
            let ty = declared.unwrap_or(Ty::Float);
            let v = self.new_var(&name, ty, true, VarKind::Local, pi.ident.span());
            self.bind(&name, v);
            return;
        };
        if let Some((_, d)) = &init.diverge {
            self.unsupported(d.range(), "`let ... else`", "write a plain `let x = ...;`");
            return;
        }
        let Some(value) = self.expr(&init.expr, out) else {
            // Bind the name anyway so later uses do not cascade into "unknown variable",
            // with the type a failed built-in call would have had (`.x` of a failed
            // `transform(...)` is then no second error).
            let guess = match &*init.expr {
                syn::Expr::Call(c) => match &*c.func {
                    syn::Expr::Path(p) => p
                        .path
                        .get_ident()
                        .and_then(|id| Builtin::from_name(&id.to_string()))
                        .and_then(Builtin::result_hint),
                    _ => None,
                },
                _ => None,
            };
            let v = self.new_var(
                &name,
                declared.or(guess).unwrap_or(Ty::Float),
                true,
                VarKind::Local,
                pi.ident.span(),
            );
            self.bind(&name, v);
            return;
        };
        // RenderMan has only floats: an integer initializer makes a float variable
        // unless `i32` is written.
        let ty = declared.unwrap_or(if value.ty == Ty::Int {
            Ty::Float
        } else {
            value.ty
        });
        let Some(value) = self.assign_value(value, ty, &name, init.expr.range()) else {
            return;
        };
        let v = self.new_var(&name, ty, mutable, VarKind::Local, pi.ident.span());
        self.vars[v].uniform_decl = uniform;
        out.push(Stmt::Let {
            var: v,
            init: value,
        });
        self.bind(&name, v);
    }

    fn assign_value(&mut self, value: Expr, ty: Ty, name: &str, span: Range) -> Option<Expr> {
        if promotes(value.ty, ty) {
            Some(self.convert(value, ty))
        } else {
            self.errors.report(
                span,
                Problem::AssignType {
                    name: name.to_string(),
                    want: ty.name(),
                    have: value.ty.name(),
                },
            );
            None
        }
    }

    fn expr_stmt(&mut self, e: &syn::Expr, _semi: bool, out: &mut Vec<Stmt>) {
        match e {
            syn::Expr::Assign(a) => self.assign(&a.left, None, &a.right, a.range(), out),
            syn::Expr::Binary(b) if compound(&b.op).is_some() => {
                self.assign(&b.left, compound(&b.op), &b.right, b.range(), out)
            }
            syn::Expr::If(i) => self.if_stmt(i, out),
            syn::Expr::ForLoop(f) => self.for_loop(f, out),
            syn::Expr::While(w) => self.while_loop(w, out),
            syn::Expr::Block(b) if b.label.is_none() => {
                let blk = self.block(&b.block);
                out.extend(blk.stmts);
            }
            syn::Expr::Paren(p) => self.expr_stmt(&p.expr, _semi, out),
            other => {
                // Check it for its own errors, then say that it does nothing.
                let mut pre = Vec::new();
                if self.expr(other, &mut pre).is_some() {
                    self.errors.report(other.range(), Problem::UselessStatement);
                }
            }
        }
    }

    fn assign(
        &mut self,
        left: &syn::Expr,
        op: Option<BinOp>,
        right: &syn::Expr,
        span: Range,
        out: &mut Vec<Stmt>,
    ) {
        let (base, field) = match left {
            syn::Expr::Field(f) => (&*f.base, Some(&f.member)),
            other => (other, None),
        };
        let syn::Expr::Path(p) = base else {
            self.unsupported(
                left.range(),
                "this assignment target",
                "assign a variable, `Ci`, `Oi`, `N`, or a component such as `c.r`",
            );
            return;
        };
        let Some(id) = p.path.get_ident() else {
            self.unsupported(left.range(), "a path", "use a plain name");
            return;
        };
        let name = id.to_string();
        let var = match self.lookup(&name) {
            Some(Name::Var(v)) => v,
            Some(Name::Param(_)) => {
                self.errors.report(id.span(), Problem::ReadOnlyParam(name));
                return;
            }
            Some(Name::Global(_)) | Some(Name::Pi) => {
                self.errors.report(id.span(), Problem::ReadOnlyGlobal(name));
                return;
            }
            None => {
                let suggestion = suggest(&name, self.known_names().iter().map(|s| s.as_str()))
                    .map(str::to_string);
                self.errors
                    .report(id.span(), Problem::UnknownName { name, suggestion });
                return;
            }
        };
        if !self.vars[var].mutable {
            self.errors.report(id.span(), Problem::Immutable(name));
            return;
        }
        let vty = self.vars[var].ty;
        let comp = match field {
            None => None,
            Some(m) => match self.component(m, vty) {
                Some(c) => Some(c),
                None => return,
            },
        };
        let target_ty = if comp.is_some() { Ty::Float } else { vty };
        let Some(rhs) = self.expr(right, out) else {
            return;
        };
        let value = match op {
            None => rhs,
            Some(op) => {
                let cur = self.node(vty, id.span(), ExprKind::Var(var));
                let cur = match comp {
                    Some(c) => {
                        self.node(Ty::Float, left.range(), ExprKind::Field(Box::new(cur), c))
                    }
                    None => cur,
                };
                match self.arith(op, cur, rhs, span) {
                    Some(e) => e,
                    None => return,
                }
            }
        };
        let shown = match field {
            Some(m) => format!("{name}.{}", quote::quote!(#m)),
            None => name,
        };
        let Some(value) = self.assign_value(value, target_ty, &shown, right.range()) else {
            return;
        };
        if comp.is_none() && self.declared_here(var) {
            // A whole assignment in the block that declares the variable starts a new
            // version (single assignment): `N = calculatenormal(P + N * h)` reads the old
            // `N`, writes a new one, and each version gets its own level and cone.
            let old = self.vars[var].clone();
            let new = self.new_var(&old.name, old.ty, true, VarKind::Local, id.span());
            self.vars[new].uniform_decl = old.uniform_decl;
            out.push(Stmt::Let {
                var: new,
                init: value,
            });
            self.rebind(var, new);
            return;
        }
        out.push(Stmt::Assign {
            var,
            field: comp,
            value,
            span,
        });
    }

    fn if_stmt(&mut self, i: &syn::ExprIf, out: &mut Vec<Stmt>) {
        let cond = self.cond(&i.cond, out);
        let then = self.block(&i.then_branch);
        let els = match &i.else_branch {
            None => Block::default(),
            Some((_, e)) => match &**e {
                syn::Expr::Block(b) => self.block(&b.block),
                syn::Expr::If(inner) => {
                    self.scopes.push(Vec::new());
                    let mut v = Vec::new();
                    self.if_stmt(inner, &mut v);
                    self.scopes.pop();
                    Block { stmts: v }
                }
                other => {
                    self.unsupported(other.range(), "this else branch", "write `else { ... }`");
                    Block::default()
                }
            },
        };
        if let Some(cond) = cond {
            out.push(Stmt::If {
                cond,
                then,
                els,
                span: i.if_token.span,
            });
        }
    }

    fn for_loop(&mut self, f: &syn::ExprForLoop, out: &mut Vec<Stmt>) {
        if let Some(l) = &f.label {
            self.unsupported(
                l.range(),
                "a loop label",
                "remove the label; `break` is not supported",
            );
        }
        let syn::Pat::Ident(pi) = &*f.pat else {
            self.unsupported(
                f.pat.range(),
                "a pattern",
                "name the index: `for i in 0..n`",
            );
            return;
        };
        let syn::Expr::Range(r) = &*f.expr else {
            self.errors.report(f.expr.range(), Problem::BadForRange);
            return;
        };
        let (Some(lo), Some(hi)) = (&r.start, &r.end) else {
            self.errors.report(r.range(), Problem::BadForRange);
            return;
        };
        let lo_e = self.expr(lo, out);
        let hi_e = self.expr(hi, out);
        let (Some(lo_e), Some(mut hi_e)) = (lo_e, hi_e) else {
            return;
        };
        if lo_e.ty != Ty::Int || hi_e.ty != Ty::Int {
            let at = if lo_e.ty != Ty::Int {
                lo.range()
            } else {
                hi.range()
            };
            self.errors.report(at, Problem::VaryingForBounds);
            return;
        }
        if matches!(r.limits, syn::RangeLimits::Closed(_)) {
            let one = self.node(Ty::Int, hi.range(), ExprKind::Int(1));
            hi_e = self.node(
                Ty::Int,
                hi.range(),
                ExprKind::Binary(BinOp::Add, Box::new(hi_e), Box::new(one)),
            );
        }
        self.scopes.push(Vec::new());
        let var = self.new_var(
            &pi.ident.to_string(),
            Ty::Int,
            false,
            VarKind::Index,
            pi.ident.span(),
        );
        self.bind(&pi.ident.to_string(), var);
        let body = self.block(&f.body);
        self.scopes.pop();
        out.push(Stmt::For {
            var,
            lo: lo_e,
            hi: hi_e,
            body,
        });
    }

    fn while_loop(&mut self, w: &syn::ExprWhile, out: &mut Vec<Stmt>) {
        if let Some(l) = &w.label {
            self.unsupported(
                l.range(),
                "a loop label",
                "remove the label; `break` is not supported",
            );
        }
        let mut pre = Vec::new();
        let cond = self.cond(&w.cond, &mut pre);
        let body = self.block(&w.body);
        if let Some(cond) = cond {
            out.push(Stmt::While {
                pre,
                cond,
                body,
                span: w.while_token.span,
            });
        }
    }
}

/// `f32`, `Color`, ... or `Uniform<T>`: (type, declared uniform).
fn local_type(t: &syn::Type) -> Option<(Ty, bool)> {
    if let syn::Type::Path(p) = t {
        if let Some(seg) = p.path.segments.last() {
            if seg.ident == "Uniform" && p.path.segments.len() == 1 {
                if let syn::PathArguments::AngleBracketed(a) = &seg.arguments {
                    if let Some(syn::GenericArgument::Type(inner)) = a.args.first() {
                        return crate::parse::param_type(inner).map(|x| (x, true));
                    }
                }
                return None;
            }
        }
    }
    crate::parse::param_type(t).map(|x| (x, false))
}
