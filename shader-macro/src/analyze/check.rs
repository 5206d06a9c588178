//! The checker: `syn` bodies to the typed IR, with name resolution, RenderMan typing
//! and the errors for everything outside the language.
//!
//! Helpers are inlined at each call (so uniformity, needs and derivatives are per call
//! site, and "through helpers" comes for free); `if` expressions and blocks used as
//! values are hoisted into statements that assign a temporary, so the typed
//! expressions never contain statements.

use std::collections::HashMap;

use proc_macro2::Ident;
use quote::ToTokens;

/// The source range of any syntax node.
trait SourceRange {
    fn range(&self) -> Range;
}

impl<T: ToTokens> SourceRange for T {
    fn range(&self) -> Range {
        Range::of(self)
    }
}

use crate::analyze::builtins::{join, promotes, suggest, Builtin};
use crate::ast::*;
use crate::report::{Errors, Problem};

/// Check one surface against the helpers of its `shader!` block.
pub fn check_surface(
    def: &SurfaceDef,
    helpers: &HashMap<String, &HelperDef>,
    errors: &mut Errors,
) -> Shader {
    let mut c = Checker {
        errors,
        helpers,
        params: &def.params,
        vars: Vec::new(),
        scopes: vec![Vec::new()],
        implicit: Vec::new(),
        nodes: 0,
        stack: Vec::new(),
        constant: false,
        prefix: String::new(),
        inlines: 0,
    };
    let mut defaults = Vec::new();
    c.constant = true;
    for p in &def.params {
        let mut pre = Vec::new();
        let e = c
            .expr(&p.default, &mut pre)
            .and_then(|e| c.coerce_to(e, p.ty, p.default.range()));
        let e = e.unwrap_or_else(|| c.node(Ty::Float, p.default.range(), ExprKind::Float(0.0)));
        defaults.push(e);
    }
    c.constant = false;

    let site = def.name.span();
    let mut body = Vec::new();
    let zero = c.node(Ty::Float, site, ExprKind::Float(0.0));
    let zero = c.convert(zero, Ty::Color);
    let ci = c.new_var("Ci", Ty::Color, true, VarKind::Output, site);
    body.push(Stmt::Let {
        var: ci,
        init: zero,
    });
    let one = c.node(Ty::Float, site, ExprKind::Float(1.0));
    let one = c.convert(one, Ty::Color);
    let oi = c.new_var("Oi", Ty::Color, true, VarKind::Output, site);
    body.push(Stmt::Let { var: oi, init: one });
    c.implicit.push(("Ci".into(), ci));
    c.implicit.push(("Oi".into(), oi));
    if writes_n(&def.body) {
        let g = c.node(Ty::Vec3, site, ExprKind::Global(Global::N));
        let n = c.new_var("N", Ty::Vec3, true, VarKind::Normal, site);
        body.push(Stmt::Let { var: n, init: g });
        c.implicit.push(("N".into(), n));
    }
    c.stmts(&def.body.stmts, &mut body, false);
    // Straight-line assignments made new versions: the outputs are the last ones.
    let ci = c
        .implicit
        .iter()
        .find(|(n, _)| n == "Ci")
        .map_or(ci, |x| x.1);
    let oi = c
        .implicit
        .iter()
        .find(|(n, _)| n == "Oi")
        .map_or(oi, |x| x.1);
    Shader {
        name: def.name.clone(),
        struct_name: Ident::new(&camel(&def.name.to_string()), def.name.span()),
        docs: def.docs.clone(),
        vis: def.vis.clone(),
        params: def.params.iter().map(clone_param).collect(),
        defaults,
        nodes: c.nodes,
        vars: c.vars,
        body: Block { stmts: body },
        ci,
        oi,
        deriv: def.deriv,
    }
}

fn clone_param(p: &ParamDef) -> ParamDef {
    ParamDef {
        name: p.name.clone(),
        ty: p.ty,
        ty_span: p.ty_span,
        default: p.default.clone(),
    }
}

/// `screen_door` -> `ScreenDoor`.
pub fn camel(s: &str) -> String {
    let mut out = String::new();
    for part in s.split('_').filter(|p| !p.is_empty()) {
        let mut ch = part.chars();
        if let Some(f) = ch.next() {
            out.extend(f.to_uppercase());
            out.push_str(ch.as_str());
        }
    }
    if out.is_empty() {
        out.push_str("Surface");
    }
    out
}

/// Whether the body assigns the global `N` (which RenderMan allows).
fn writes_n(b: &syn::Block) -> bool {
    struct V(bool);
    impl<'ast> syn::visit::Visit<'ast> for V {
        fn visit_expr_assign(&mut self, e: &'ast syn::ExprAssign) {
            if is_ident(&e.left, "N") {
                self.0 = true;
            }
            syn::visit::visit_expr_assign(self, e);
        }
        fn visit_expr_binary(&mut self, e: &'ast syn::ExprBinary) {
            if compound(&e.op).is_some() && is_ident(&e.left, "N") {
                self.0 = true;
            }
            syn::visit::visit_expr_binary(self, e);
        }
    }
    let mut v = V(false);
    syn::visit::Visit::visit_block(&mut v, b);
    v.0
}

fn is_ident(e: &syn::Expr, name: &str) -> bool {
    matches!(e, syn::Expr::Path(p) if p.path.is_ident(name))
}

fn compound(op: &syn::BinOp) -> Option<BinOp> {
    Some(match op {
        syn::BinOp::AddAssign(_) => BinOp::Add,
        syn::BinOp::SubAssign(_) => BinOp::Sub,
        syn::BinOp::MulAssign(_) => BinOp::Mul,
        syn::BinOp::DivAssign(_) => BinOp::Div,
        _ => return None,
    })
}

enum Name {
    Var(VarId),
    Param(usize),
    Global(Global),
    Pi,
}

struct Checker<'a> {
    errors: &'a mut Errors,
    helpers: &'a HashMap<String, &'a HelperDef>,
    params: &'a [ParamDef],
    vars: Vec<Var>,
    scopes: Vec<Vec<(String, VarId)>>,
    /// `Ci`, `Oi`, a writable `N` (invisible inside helpers).
    implicit: Vec<(String, VarId)>,
    nodes: usize,
    /// The helpers being inlined (recursion check); non-empty means "inside a helper".
    stack: Vec<String>,
    /// Checking a parameter default: constants only.
    constant: bool,
    /// Name prefix of the helper being inlined.
    prefix: String,
    inlines: usize,
}

impl Checker<'_> {
    fn node(&mut self, ty: Ty, span: impl Into<Range>, kind: ExprKind) -> Expr {
        let span = span.into();
        self.nodes += 1;
        Expr {
            id: self.nodes - 1,
            ty,
            span,
            kind,
        }
    }

    fn convert(&mut self, e: Expr, ty: Ty) -> Expr {
        if e.ty == ty {
            return e;
        }
        let span = e.span;
        // Integer to colour goes through float.
        let e = if e.ty == Ty::Int && ty != Ty::Float {
            self.node(Ty::Float, span, ExprKind::Convert(Box::new(e)))
        } else {
            e
        };
        self.node(ty, span, ExprKind::Convert(Box::new(e)))
    }

    fn coerce_to(&mut self, e: Expr, ty: Ty, span: impl Into<Range>) -> Option<Expr> {
        if promotes(e.ty, ty) {
            Some(self.convert(e, ty))
        } else {
            self.errors.report(
                span,
                Problem::TypeMismatch(format!("expected a {}, found a {}", ty.name(), e.ty.name())),
            );
            None
        }
    }

    fn new_var(
        &mut self,
        name: &str,
        ty: Ty,
        mutable: bool,
        kind: VarKind,
        span: impl Into<Range>,
    ) -> VarId {
        let span = span.into().start;
        let id = self.vars.len();
        let base = if self.prefix.is_empty() {
            name.to_string()
        } else {
            format!("{}{}", self.prefix, name)
        };
        let taken = self.vars.iter().any(|v| v.ident == base.as_str())
            || base.starts_with("__")
            || matches!(base.as_str(), "self" | "S" | "_");
        let mut ident = if kind == VarKind::Temp {
            format!("__if{id}")
        } else if taken && self.prefix.is_empty() {
            format!("{base}_{id}")
        } else if taken {
            format!("{base}{id}")
        } else {
            base
        };
        // A user name may already look like a generated one (`x_5`).
        while kind != VarKind::Temp && self.vars.iter().any(|v| v.ident == ident.as_str()) {
            ident.push('_');
        }
        let ident = syn::parse_str::<Ident>(&ident)
            .unwrap_or_else(|_| Ident::new(&format!("__v{id}"), span));
        let ident = Ident::new(&ident.to_string(), span);
        self.vars.push(Var {
            ident,
            name: name.to_string(),
            ty,
            uniform_decl: false,
            mutable,
        });
        id
    }

    fn bind(&mut self, name: &str, var: VarId) {
        self.scopes
            .last_mut()
            .expect("a scope is open")
            .push((name.to_string(), var));
    }

    fn lookup(&self, name: &str) -> Option<Name> {
        for scope in self.scopes.iter().rev() {
            if let Some((_, v)) = scope.iter().rev().find(|(n, _)| n == name) {
                return Some(Name::Var(*v));
            }
        }
        if self.stack.is_empty() {
            if let Some((_, v)) = self.implicit.iter().find(|(n, _)| n == name) {
                return Some(Name::Var(*v));
            }
            if let Some(i) = self.params.iter().position(|p| p.name == name) {
                return Some(Name::Param(i));
            }
        }
        if let Some(g) = Global::from_name(name) {
            return Some(Name::Global(g));
        }
        if name == "PI" {
            return Some(Name::Pi);
        }
        None
    }

    fn known_names(&self) -> Vec<String> {
        let mut v: Vec<String> = self
            .scopes
            .iter()
            .flatten()
            .map(|(n, _)| n.clone())
            .collect();
        v.extend(self.implicit.iter().map(|(n, _)| n.clone()));
        v.extend(self.params.iter().map(|p| p.name.to_string()));
        v.extend(Global::ALL.iter().map(|g| g.name().to_string()));
        v.push("PI".into());
        v
    }

    fn unsupported(&mut self, span: impl Into<Range>, what: &'static str, instead: &'static str) {
        self.errors
            .report(span, Problem::Unsupported { what, instead });
    }

    // ----- statements -----

    /// Check statements into `out`. With `value`, the trailing expression is not checked
    /// here (the caller takes it as the block's value).
    fn stmts(&mut self, stmts: &[syn::Stmt], out: &mut Vec<Stmt>, value: bool) {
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

    /// Whether `var` is bound in the innermost scope (so no branch or loop lies between
    /// its declaration and here).
    fn declared_here(&self, var: VarId) -> bool {
        if self.implicit.iter().any(|(_, v)| *v == var) {
            return self.stack.is_empty() && self.scopes.len() == 1;
        }
        self.scopes
            .last()
            .is_some_and(|s| s.iter().any(|(_, v)| *v == var))
    }

    fn rebind(&mut self, old: VarId, new: VarId) {
        for (_, v) in self.implicit.iter_mut() {
            if *v == old {
                *v = new;
            }
        }
        if let Some(scope) = self.scopes.last_mut() {
            if let Some(pos) = scope.iter().position(|(_, v)| *v == old) {
                let name = scope[pos].0.clone();
                scope.push((name, new));
            }
        }
    }

    fn component(&mut self, m: &syn::Member, ty: Ty) -> Option<u8> {
        let name = match m {
            syn::Member::Named(i) => i.to_string(),
            syn::Member::Unnamed(i) => i.index.to_string(),
        };
        let c = match (ty, name.as_str()) {
            (Ty::Vec3, "x") | (Ty::Color, "r") => Some(0),
            (Ty::Vec3, "y") | (Ty::Color, "g") => Some(1),
            (Ty::Vec3, "z") | (Ty::Color, "b") => Some(2),
            _ => None,
        };
        if c.is_none() {
            self.errors.report(
                m.range(),
                Problem::BadField {
                    field: name,
                    ty: ty.name(),
                },
            );
        }
        c
    }

    fn cond(&mut self, e: &syn::Expr, pre: &mut Vec<Stmt>) -> Option<Expr> {
        let c = self.expr(e, pre)?;
        if c.ty != Ty::Bool {
            self.errors
                .report(e.range(), Problem::NotACondition(c.ty.name()));
            return None;
        }
        Some(c)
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

    // ----- expressions -----

    fn expr(&mut self, e: &syn::Expr, pre: &mut Vec<Stmt>) -> Option<Expr> {
        use syn::Expr as E;
        let span = e.range();
        match e {
            E::Lit(l) => self.lit(&l.lit),
            E::Paren(p) => self.expr(&p.expr, pre),
            E::Group(g) => self.expr(&g.expr, pre),
            E::Path(p) => {
                let Some(id) = p.path.get_ident() else {
                    self.unsupported(
                        span,
                        "a path",
                        "use a plain name; the globals and built-ins need no prefix",
                    );
                    return None;
                };
                self.name(id)
            }
            E::Unary(u) => {
                let x = self.expr(&u.expr, pre)?;
                match u.op {
                    syn::UnOp::Neg(_) => {
                        if matches!(x.ty, Ty::Bool | Ty::Str) {
                            self.errors.report(
                                span,
                                Problem::TypeMismatch(format!("cannot negate a {}", x.ty.name())),
                            );
                            return None;
                        }
                        Some(self.node(x.ty, span, ExprKind::Unary(UnOp::Neg, Box::new(x))))
                    }
                    syn::UnOp::Not(_) => {
                        if x.ty != Ty::Bool {
                            self.errors
                                .report(u.expr.range(), Problem::NotACondition(x.ty.name()));
                            return None;
                        }
                        Some(self.node(Ty::Bool, span, ExprKind::Unary(UnOp::Not, Box::new(x))))
                    }
                    _ => {
                        self.unsupported(span, "a dereference", "values are used directly");
                        None
                    }
                }
            }
            E::Binary(b) => self.binary(b, pre),
            E::Call(c) => self.call(c, pre),
            E::Field(f) => {
                let base = self.expr(&f.base, pre)?;
                let c = self.component(&f.member, base.ty)?;
                Some(self.node(Ty::Float, span, ExprKind::Field(Box::new(base), c)))
            }
            E::If(i) => self.if_expr(i, pre),
            E::Block(b) if b.label.is_none() => self.block_expr(&b.block, pre),
            E::Assign(_) => {
                self.unsupported(
                    span,
                    "an assignment inside an expression",
                    "assign in its own statement: `x = ...;`",
                );
                None
            }
            E::Match(m) => {
                self.unsupported(
                    m.match_token.span,
                    "`match`",
                    "use `if` / `else if` / `else`",
                );
                None
            }
            E::Return(r) => {
                self.unsupported(r.return_token.span, "`return`", "assign `Ci` and `Oi` and let the body end; a helper returns its last expression");
                None
            }
            E::Closure(c) => {
                self.unsupported(
                    c.or1_token.span,
                    "a closure",
                    "define a helper `fn` at the top level of the `shader!` block",
                );
                None
            }
            E::Loop(l) => {
                self.unsupported(
                    l.loop_token.span,
                    "`loop`",
                    "use `while cond { ... }` or `for i in 0..n { ... }`",
                );
                None
            }
            E::Break(b) => {
                self.unsupported(
                    b.break_token.span,
                    "`break`",
                    "put the exit test in the `while` condition",
                );
                None
            }
            E::Continue(c) => {
                self.unsupported(
                    c.continue_token.span,
                    "`continue`",
                    "wrap the rest of the body in an `if`",
                );
                None
            }
            E::MethodCall(m) => {
                self.unsupported(
                    m.method.span(),
                    "a method call",
                    "call the built-in as a function: `normalize(v)`, `sin(x)`",
                );
                None
            }
            E::Macro(m) => {
                self.unsupported(m.range(), "a macro call", "call a built-in instead");
                None
            }
            E::Index(i) => {
                self.unsupported(
                    i.bracket_token.span.join(),
                    "indexing",
                    "use the components `.x .y .z` / `.r .g .b`",
                );
                None
            }
            E::Cast(c) => {
                self.unsupported(c.as_token.span, "`as`", "integers convert to floats by themselves; use `floor`/`round` for the other way");
                None
            }
            E::Reference(r) => {
                self.unsupported(
                    r.and_token.span,
                    "a reference",
                    "values are passed directly",
                );
                None
            }
            E::Range(_) => {
                self.unsupported(
                    span,
                    "a range outside a `for` loop",
                    "write `for i in 0..n { ... }`",
                );
                None
            }
            E::Tuple(_) | E::Array(_) | E::Struct(_) | E::Repeat(_) => {
                self.unsupported(
                    span,
                    "a compound value",
                    "use `color(r, g, b)` or `point(x, y, z)`",
                );
                None
            }
            E::ForLoop(_) | E::While(_) => {
                self.unsupported(
                    span,
                    "a loop used as a value",
                    "write the loop as a statement",
                );
                None
            }
            _ => {
                self.unsupported(
                    span,
                    "this Rust expression",
                    "see docs/LANGUAGE.md, section Statements and expressions",
                );
                None
            }
        }
    }

    fn lit(&mut self, l: &syn::Lit) -> Option<Expr> {
        let span = l.range();
        match l {
            syn::Lit::Float(f) => match f.base10_parse::<f32>() {
                Ok(x) if x.is_finite() && (f.suffix().is_empty() || f.suffix() == "f32") => {
                    Some(self.node(Ty::Float, span, ExprKind::Float(x)))
                }
                _ => {
                    self.errors.report(
                        span,
                        Problem::TypeMismatch("float literals are finite `f32`s".into()),
                    );
                    None
                }
            },
            syn::Lit::Int(i) => match i.base10_parse::<i64>() {
                Ok(x) if i.suffix().is_empty() || i.suffix() == "i32" => {
                    Some(self.node(Ty::Int, span, ExprKind::Int(x)))
                }
                Ok(x) if i.suffix() == "f32" => {
                    Some(self.node(Ty::Float, span, ExprKind::Float(x as f32)))
                }
                _ => {
                    self.errors.report(
                        span,
                        Problem::TypeMismatch("integer literals are `i32`".into()),
                    );
                    None
                }
            },
            syn::Lit::Bool(b) => Some(self.node(Ty::Bool, span, ExprKind::Bool(b.value))),
            syn::Lit::Str(s) => Some(self.node(Ty::Str, span, ExprKind::Str(s.value()))),
            _ => {
                self.unsupported(
                    span,
                    "this literal",
                    "use float, integer or boolean literals",
                );
                None
            }
        }
    }

    fn name(&mut self, id: &Ident) -> Option<Expr> {
        let name = id.to_string();
        let span = id.span();
        let found = self.lookup(&name);
        if self.constant && !matches!(found, Some(Name::Pi)) {
            self.errors.report(span, Problem::BadDefault);
            return None;
        }
        match found {
            Some(Name::Var(v)) => Some(self.node(self.vars[v].ty, span, ExprKind::Var(v))),
            Some(Name::Param(i)) => Some(self.node(self.params[i].ty, span, ExprKind::Param(i))),
            Some(Name::Global(g)) => Some(self.node(g.ty(), span, ExprKind::Global(g))),
            Some(Name::Pi) => {
                Some(self.node(Ty::Float, span, ExprKind::Float(std::f32::consts::PI)))
            }
            None => {
                if !self.stack.is_empty() {
                    self.errors.report(span, Problem::HelperScope(name));
                    return None;
                }
                let suggestion = suggest(&name, self.known_names().iter().map(|s| s.as_str()))
                    .map(str::to_string);
                self.errors
                    .report(span, Problem::UnknownName { name, suggestion });
                None
            }
        }
    }

    fn binary(&mut self, b: &syn::ExprBinary, pre: &mut Vec<Stmt>) -> Option<Expr> {
        use syn::BinOp as B;
        let span = b.range();
        let op_span = b.op.range();
        if compound(&b.op).is_some() {
            self.unsupported(
                op_span,
                "a compound assignment inside an expression",
                "write it as its own statement: `x += 1.0;`",
            );
            return None;
        }
        if let B::Rem(_) = b.op {
            self.unsupported(
                op_span,
                "`%`",
                "use `modulo(a, b)` (RenderMan's `mod`, a floor modulo)",
            );
            return None;
        }
        if matches!(
            b.op,
            B::BitAnd(_) | B::BitOr(_) | B::BitXor(_) | B::Shl(_) | B::Shr(_)
        ) {
            self.unsupported(
                op_span,
                "a bitwise operator",
                "use `&&`, `||`, `!` on conditions",
            );
            return None;
        }
        let l = self.expr(&b.left, pre);
        let r = self.expr(&b.right, pre);
        let (l, r) = (l?, r?);
        match b.op {
            B::Add(_) => self.arith(BinOp::Add, l, r, span),
            B::Sub(_) => self.arith(BinOp::Sub, l, r, span),
            B::Mul(_) => self.arith(BinOp::Mul, l, r, span),
            B::Div(_) => self.arith(BinOp::Div, l, r, span),
            B::And(_) | B::Or(_) => {
                for x in [&l, &r] {
                    if x.ty != Ty::Bool {
                        self.errors
                            .report(x.span, Problem::NotACondition(x.ty.name()));
                        return None;
                    }
                }
                let op = if matches!(b.op, B::And(_)) {
                    LogicOp::And
                } else {
                    LogicOp::Or
                };
                Some(self.node(
                    Ty::Bool,
                    span,
                    ExprKind::Logic(op, Box::new(l), Box::new(r)),
                ))
            }
            B::Lt(_) | B::Le(_) | B::Gt(_) | B::Ge(_) | B::Eq(_) | B::Ne(_) => {
                let op = match b.op {
                    B::Lt(_) => CmpOp::Lt,
                    B::Le(_) => CmpOp::Le,
                    B::Gt(_) => CmpOp::Gt,
                    B::Ge(_) => CmpOp::Ge,
                    B::Eq(_) => CmpOp::Eq,
                    _ => CmpOp::Ne,
                };
                let numeric = |t: Ty| matches!(t, Ty::Float | Ty::Int);
                let ok = (numeric(l.ty) && numeric(r.ty))
                    || (matches!(op, CmpOp::Eq | CmpOp::Ne)
                        && l.ty == Ty::Bool
                        && r.ty == Ty::Bool);
                if !ok {
                    self.errors.report(
                        op_span,
                        Problem::TypeMismatch(format!(
                            "cannot compare a {} with a {}",
                            l.ty.name(),
                            r.ty.name()
                        )),
                    );
                    return None;
                }
                let (l, r) = if l.ty != r.ty && l.ty != Ty::Bool {
                    (self.convert(l, Ty::Float), self.convert(r, Ty::Float))
                } else {
                    (l, r)
                };
                Some(self.node(
                    Ty::Bool,
                    op_span,
                    ExprKind::Cmp(op, Box::new(l), Box::new(r)),
                ))
            }
            _ => {
                self.unsupported(op_span, "this operator", "use + - * / < <= > >= && || !");
                None
            }
        }
    }

    fn arith(&mut self, op: BinOp, l: Expr, r: Expr, span: Range) -> Option<Expr> {
        let bad = |t: Ty| matches!(t, Ty::Bool | Ty::Str | Ty::Void);
        if bad(l.ty) || bad(r.ty) {
            let t = if bad(l.ty) { l.ty } else { r.ty };
            self.errors.report(
                span,
                Problem::TypeMismatch(format!("cannot do arithmetic on a {}", t.name())),
            );
            return None;
        }
        let Some(ty) = join(l.ty, r.ty) else {
            self.errors.report(
                span,
                Problem::TypeMismatch(format!(
                    "cannot combine a {} and a {}",
                    l.ty.name(),
                    r.ty.name()
                )),
            );
            return None;
        };
        // A float scales a colour or point: keep it a float for `*` and `/`.
        let scale = matches!(op, BinOp::Mul | BinOp::Div) && ty != Ty::Float && ty != Ty::Int;
        let (l, r) = if scale {
            let l = if matches!(l.ty, Ty::Int) {
                self.convert(l, Ty::Float)
            } else {
                l
            };
            let r = if matches!(r.ty, Ty::Int) {
                self.convert(r, Ty::Float)
            } else {
                r
            };
            (l, r)
        } else {
            (self.convert(l, ty), self.convert(r, ty))
        };
        Some(self.node(ty, span, ExprKind::Binary(op, Box::new(l), Box::new(r))))
    }

    fn call(&mut self, c: &syn::ExprCall, pre: &mut Vec<Stmt>) -> Option<Expr> {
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

    fn block_expr(&mut self, b: &syn::Block, pre: &mut Vec<Stmt>) -> Option<Expr> {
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
    fn if_expr(&mut self, i: &syn::ExprIf, pre: &mut Vec<Stmt>) -> Option<Expr> {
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
