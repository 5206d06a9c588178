//! The emitter: the state of lowering one surface (its open statement lists, the
//! temporaries and fresh names), the levels of values and the conversions between
//! them, and the walk of an expression that binds each compound node to a temporary.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

use super::cse::{key, reads, Cse};
use crate::analyze::Analyzed;
use crate::ast::*;
use crate::report::Problem;

/// Where a value lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Level {
    /// Uniform: plain `f32`.
    U,
    /// Varying: the shader's scalar `S`.
    S,
    /// In the derivative cone: `Deriv<S>` / `Grad<S>`.
    D,
}

/// An emitted value: tokens that can be borrowed (`&tokens`) or cloned.
#[derive(Clone)]
pub struct Val {
    /// An identifier, a field path, or a literal.
    pub tokens: TokenStream,
    /// Its level.
    pub level: Level,
    /// Its type.
    pub ty: Ty,
}

/// The state of lowering one surface.
pub struct Emitter<'a> {
    /// The analyzed surface.
    pub a: &'a Analyzed,
    /// The path of the runtime (`::shaders_stdlib`, `::affine_shaders::__rt`).
    pub rt: TokenStream,
    /// The subexpression cache.
    pub cse: Cse,
    tmp: usize,
    out: Vec<Vec<TokenStream>>,
}

impl<'a> Emitter<'a> {
    /// A fresh emitter.
    pub fn new(a: &'a Analyzed, rt: TokenStream) -> Self {
        Emitter {
            a,
            rt,
            cse: Cse::new(),
            tmp: 0,
            out: vec![Vec::new()],
        }
    }
}

impl Emitter<'_> {
    // ----- levels and types -----

    /// The Rust scalar type of a level.
    pub fn scalar(&self, l: Level) -> TokenStream {
        let rt = &self.rt;
        match l {
            Level::U => quote!(f32),
            Level::S => quote!(S),
            Level::D => match self.a.shader.deriv {
                DerivKind::Deriv => quote!(#rt::Deriv<S>),
                DerivKind::Grad => quote!(#rt::Grad<S>),
            },
        }
    }

    /// The level an expression node is computed at.
    pub fn node_level(&self, e: &Expr) -> Level {
        if !self.a.uni.node[e.id] {
            Level::U
        } else if self.a.cone.node[e.id] {
            Level::D
        } else {
            Level::S
        }
    }

    /// The level a variable is stored at.
    pub fn var_level(&self, v: VarId) -> Level {
        if !self.a.uni.var[v] {
            Level::U
        } else if self.a.cone.var[v] {
            Level::D
        } else {
            Level::S
        }
    }

    /// A variable as a value, at the level it is stored at.
    pub(crate) fn var_val(&self, v: VarId) -> Val {
        let id = &self.a.shader.vars[v].ident;
        Val {
            tokens: quote!(#id),
            level: self.var_level(v),
            ty: self.a.shader.vars[v].ty,
        }
    }

    /// A global at a level (`__g.s` or, in the cone, `__gd.s`).
    pub fn global(&self, g: Global, level: Level) -> TokenStream {
        let f = Ident::new(g.field(), Span::call_site());
        if level == Level::D {
            quote!(__gd.#f)
        } else {
            quote!(__g.#f)
        }
    }

    // ----- statement lists, temporaries and names -----

    /// Open a nested statement list.
    pub(crate) fn open(&mut self) {
        self.out.push(Vec::new());
    }

    /// Close the list opened by [`Emitter::open`].
    pub(crate) fn close(&mut self) -> Vec<TokenStream> {
        self.out.pop().unwrap_or_default()
    }

    /// Append a finished statement to the open list.
    pub(crate) fn emit(&mut self, ts: TokenStream) {
        self.out.last_mut().expect("an open block").push(ts);
    }

    /// Bind `value` to a new temporary (remembered under `key` for CSE).
    pub(crate) fn temp(
        &mut self,
        value: TokenStream,
        key: Option<(String, Vec<VarId>)>,
    ) -> TokenStream {
        let id = format_ident!("__t{}", self.tmp);
        self.tmp += 1;
        self.emit(quote!(let #id = #value;));
        if let Some((k, reads)) = key {
            self.cse.insert(k, id.clone(), reads);
        }
        quote!(#id)
    }

    /// A fresh identifier with a prefix.
    pub fn fresh(&mut self, prefix: &str) -> Ident {
        self.tmp += 1;
        format_ident!("__{}{}", prefix, self.tmp - 1)
    }

    // ----- conversions -----

    /// `v` at level `to`: lifted if uniform, projected if a carrier value.
    pub fn convert(&mut self, v: Val, to: Level, reads: Vec<VarId>) -> Val {
        if v.level == to {
            return v;
        }
        let rt = self.rt.clone();
        let t = self.scalar(to);
        let x = &v.tokens;
        let code = match (v.level, to) {
            (Level::U, _) => match v.ty {
                Ty::Float => quote!(<#t as #rt::Scalar>::cst(#x)),
                Ty::Int => quote!(<#t as #rt::Scalar>::cst(#x as f32)),
                Ty::Bool => quote!(#rt::lang::lift_b::<#t>(#x)),
                Ty::Vec3 => quote!(#rt::lang::lift_v::<#t>(&#x)),
                Ty::Color => quote!(#rt::lang::lift_c::<#t>(&#x)),
                Ty::Str | Ty::Void => quote!(#x),
            },
            (Level::D, Level::S) => {
                let d = self.scalar(Level::D);
                match v.ty {
                    Ty::Vec3 => quote!(#rt::lang::value_v::<S, #d>(&#x)),
                    Ty::Color => quote!(#rt::lang::value_c::<S, #d>(&#x)),
                    _ => quote!(<#d as #rt::Differential<S>>::value(&#x)),
                }
            }
            // The cone is backward-closed, so a plain varying value never has to become a
            // carrier; reaching this is a bug in the analysis.
            _ => internal_error(
                "a varying value outside the derivative cone flows into it",
                Span::call_site(),
            ),
        };
        let key = format!("conv {:?}->{:?} {}", v.level, to, x);
        let tokens = match self.cse.lookup(&key) {
            Some(id) => quote!(#id),
            None => self.temp(code, Some((key, reads))),
        };
        Val {
            tokens,
            level: to,
            ty: v.ty,
        }
    }

    /// An expression at level `l`.
    pub fn expr_at(&mut self, e: &Expr, l: Level) -> Val {
        let v = self.expr(e);
        self.convert(v, l, reads(e))
    }

    // ----- expressions -----

    /// An expression at its own level: leaves as they are, every compound node (an
    /// operator, `operators.rs`, or a built-in call, `calls.rs`) bound to a temporary.
    pub fn expr(&mut self, e: &Expr) -> Val {
        match &e.kind {
            ExprKind::Float(x) => {
                let lit = Literal::f32_suffixed(*x);
                return Val {
                    tokens: quote!(#lit),
                    level: Level::U,
                    ty: Ty::Float,
                };
            }
            ExprKind::Int(x) => {
                let lit = Literal::i32_suffixed(*x as i32);
                return Val {
                    tokens: quote!(#lit),
                    level: Level::U,
                    ty: Ty::Int,
                };
            }
            ExprKind::Bool(b) => {
                return Val {
                    tokens: quote!(#b),
                    level: Level::U,
                    ty: Ty::Bool,
                }
            }
            ExprKind::Str(s) => {
                return Val {
                    tokens: quote!(#s),
                    level: Level::U,
                    ty: Ty::Str,
                }
            }
            ExprKind::Param(i) => {
                let name = &self.a.shader.params[*i].name;
                return Val {
                    tokens: quote!(self.#name),
                    level: Level::U,
                    ty: e.ty,
                };
            }
            ExprKind::Global(g) => {
                let level = self.node_level(e);
                return Val {
                    tokens: self.global(*g, level),
                    level,
                    ty: e.ty,
                };
            }
            ExprKind::Var(v) => return self.var_val(*v),
            ExprKind::Field(c, i) => {
                let c = self.expr(c);
                let f = field_ident(c.ty, *i);
                let x = &c.tokens;
                let tokens = if c.level == Level::U {
                    quote!(#x.#f)
                } else {
                    quote!(#x.#f.clone())
                };
                return Val {
                    tokens: quote!((#tokens)),
                    level: c.level,
                    ty: Ty::Float,
                };
            }
            _ => {}
        }
        let level = self.node_level(e);
        let key = format!("{:?} {}", level, key(e));
        if let Some(id) = self.cse.lookup(&key) {
            return Val {
                tokens: quote!(#id),
                level,
                ty: e.ty,
            };
        }
        let code = match &e.kind {
            ExprKind::Call(b, args) => self.call(*b, args, level, e.span.start),
            _ => self.operator(e, level),
        };
        let tokens = self.temp(code, Some((key, reads(e))));
        Val {
            tokens,
            level,
            ty: e.ty,
        }
    }
}

/// A value as an owned expression: uniform values are `Copy`, others are cloned.
pub(crate) fn owned(v: &Val) -> TokenStream {
    let x = &v.tokens;
    if v.level == Level::U {
        quote!(#x)
    } else {
        quote!(#x.clone())
    }
}

/// The compile error of a state the analyses rule out (a bug in the macro), in place
/// of the code that cannot be generated.
pub(crate) fn internal_error(what: &'static str, span: impl Into<Range>) -> TokenStream {
    Problem::Internal(what).at(span).to_compile_error()
}

/// `.x .y .z` or `.r .g .b`.
pub fn field_ident(ty: Ty, i: u8) -> Ident {
    let names = if ty == Ty::Color {
        ["r", "g", "b"]
    } else {
        ["x", "y", "z"]
    };
    Ident::new(names[i as usize % 3], Span::call_site())
}

#[cfg(test)]
mod tests {
    use quote::quote;

    /// An internal error stands where the code it replaces would: the value of a
    /// temporary, the scrutinee of a `match` (a mask's truth).
    #[test]
    fn internal_errors_stand_in_for_expressions() {
        let e = super::internal_error("a test", proc_macro2::Span::call_site());
        let s = e.to_string();
        assert!(
            s.contains("internal error: a test\\nhint: this is a bug"),
            "{s}"
        );
        syn::parse2::<syn::Stmt>(quote!(let __t0 = #e;)).expect("a let value");
        syn::parse2::<syn::Expr>(quote!(match #e { _ => {} })).expect("a scrutinee");
    }
}
