//! The checker: `syn` bodies to the typed IR, with name resolution, RenderMan typing
//! and the errors for everything outside the language.
//!
//! Helpers are inlined at each call (so uniformity, needs and derivatives are per call
//! site, and "through helpers" comes for free); `if` expressions and blocks used as
//! values are hoisted into statements that assign a temporary, so the typed
//! expressions never contain statements.
//!
//! One concern per file: this one holds the checker, its scopes and the surface's
//! implicit variables; [`stmt`] the statements, [`expr`] the typing of expressions,
//! [`calls`] built-in calls and helper inlining, [`hoist`] the blocks and `if`s used
//! as values.

use std::collections::HashMap;

use proc_macro2::Ident;
use quote::ToTokens;

mod calls;
mod expr;
mod hoist;
mod stmt;

/// The source range of any syntax node.
trait SourceRange {
    fn range(&self) -> Range;
}

impl<T: ToTokens> SourceRange for T {
    fn range(&self) -> Range {
        Range::of(self)
    }
}

use crate::analyze::builtins::promotes;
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

    fn unsupported(&mut self, span: impl Into<Range>, what: &'static str, instead: &'static str) {
        self.errors
            .report(span, Problem::Unsupported { what, instead });
    }
}
