//! Lowering: the analyzed IR to Rust statements generic over the scalar.
//!
//! Every value has a *level* ([`Level`]): uniform values are `f32` (or
//! `Vec3<f32>`/`Color<f32>`), varying ones `S`, and values in the derivative cone the
//! carrier `D` (`Deriv<S>` or `Grad<S>`). Operands are converted to the level of the
//! operation that uses them: uniform values are lifted once (`S::cst`, or the `*_f32`
//! forms of the arithmetic), carrier values are projected to their main value where a
//! plain `S` is wanted. Each compound expression becomes one `let` temporary, so
//! [`cse`] can reuse it.
//!
//! One rewrite per file: [`conditions`] (varying `if` into masks and merges),
//! [`loops`] (varying `while` under a mask, with the cap), [`cse`].

pub mod conditions;
pub mod cse;
pub mod loops;

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote, quote_spanned};

use crate::analyze::builtins::Builtin;
use crate::analyze::Analyzed;
use crate::ast::*;
use cse::Cse;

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

    /// Lower the whole body; returns its statements and the `Shaded` result expression.
    pub fn body(&mut self) -> (TokenStream, TokenStream) {
        let sh = &self.a.shader;
        self.stmts(&sh.body.stmts);
        let rt = self.rt.clone();
        let ci = self.var_val(sh.ci);
        let ci = self.convert(ci, Level::S, vec![sh.ci]);
        let oi = self.var_val(sh.oi);
        let oi = self.convert(oi, Level::S, vec![sh.oi]);
        let (ci, oi) = (ci.tokens, oi.tokens);
        let stmts = self.out.pop().unwrap_or_default();
        self.out.push(Vec::new());
        (
            quote!(#(#stmts)*),
            quote!(#rt::Shaded { ci: #ci.clone(), oi: #oi.clone() }),
        )
    }

    /// Lower a uniform constant (a parameter default) into statements and a value.
    pub fn constant(&mut self, e: &Expr) -> (TokenStream, TokenStream) {
        self.out.push(Vec::new());
        let v = self.expr(e);
        let stmts = self.out.pop().unwrap_or_default();
        let t = v.tokens;
        (quote!(#(#stmts)*), t)
    }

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

    fn var_val(&self, v: VarId) -> Val {
        let id = &self.a.shader.vars[v].ident;
        Val {
            tokens: quote!(#id),
            level: self.var_level(v),
            ty: self.a.shader.vars[v].ty,
        }
    }

    fn push(&mut self, ts: TokenStream) {
        self.out.last_mut().expect("an open block").push(ts);
    }

    /// Bind `value` to a new temporary (remembered under `key` for CSE).
    fn temp(&mut self, value: TokenStream, key: Option<(String, Vec<VarId>)>) -> TokenStream {
        let id = format_ident!("__t{}", self.tmp);
        self.tmp += 1;
        self.push(quote!(let #id = #value;));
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
            _ => quote!(::core::compile_error!("shader!: internal error: a varying value outside the derivative cone flows into it")),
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

    /// An expression at its own level.
    pub fn expr(&mut self, e: &Expr) -> Val {
        let rt = self.rt.clone();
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
        let t = self.scalar(level);
        let sp = e.span.start;
        let code = match &e.kind {
            ExprKind::Unary(UnOp::Neg, a) => {
                let a = self.expr_at(a, level);
                let x = &a.tokens;
                match (a.ty, level) {
                    (Ty::Float | Ty::Int, Level::U) => quote!((-#x)),
                    (Ty::Float, _) => quote!((-(#x.clone()))),
                    _ => quote_spanned!(sp=> #rt::lang::Value::neg(&#x)),
                }
            }
            ExprKind::Unary(UnOp::Not, a) if level == Level::U => {
                let x = self.expr(a).tokens;
                quote!((!#x))
            }
            ExprKind::Cmp(op, l, r) if level == Level::U => self.compare(*op, l, r),
            ExprKind::Logic(op, l, r) if level == Level::U => {
                let (x, y) = (self.expr(l).tokens, self.expr(r).tokens);
                match op {
                    LogicOp::And => quote!((#x && #y)),
                    LogicOp::Or => quote!((#x || #y)),
                }
            }
            ExprKind::Unary(UnOp::Not, _) | ExprKind::Cmp(..) | ExprKind::Logic(..) => {
                // A varying condition used as a value: its mask, with positive polarity.
                let conditions::Mask { m, negated, .. } = self.mask(e, level);
                if negated {
                    quote!(<#t as #rt::Scalar>::rsub_f32(&#m, 1.0f32))
                } else {
                    quote!(#m.clone())
                }
            }
            ExprKind::Binary(op, l, r) => self.binary(e, *op, l, r, level),
            ExprKind::Convert(c) => {
                let c_ty = c.ty;
                let x = self.expr_at(c, level);
                let x = owned(&x);
                match (c_ty, e.ty) {
                    (Ty::Int, Ty::Float) => quote!((#x as f32)),
                    (Ty::Float, Ty::Color) => quote!(#rt::Color::splat(#x)),
                    (Ty::Float, Ty::Vec3) => quote!(#rt::Vec3::splat(#x)),
                    _ => quote!(#x),
                }
            }
            ExprKind::Call(b, args) => self.call(*b, args, level, sp),
            _ => unreachable_kind(),
        };
        let tokens = self.temp(code, Some((key, reads(e))));
        Val {
            tokens,
            level,
            ty: e.ty,
        }
    }

    /// `(x, n)` when `e` is a varying float product of `n` (2 to 8) copies of one
    /// expression `x`, grouped any way (`x * x`, `x * (x * x)`, ...).
    fn power<'e>(&self, e: &'e Expr, level: Level) -> Option<(&'e Expr, u32)> {
        fn factors<'e>(e: &'e Expr, out: &mut Vec<&'e Expr>) {
            match &e.kind {
                ExprKind::Binary(BinOp::Mul, a, b) if e.ty == Ty::Float => {
                    factors(a, out);
                    factors(b, out);
                }
                _ => out.push(e),
            }
        }
        if e.ty != Ty::Float || level == Level::U {
            return None;
        }
        let mut fs = Vec::new();
        factors(e, &mut fs);
        let base = key(fs[0]);
        let same = fs[1..].iter().all(|f| key(f) == base);
        (fs.len() >= 2 && fs.len() <= 8 && same && self.node_level(fs[0]) != Level::U)
            .then(|| (fs[0], fs.len() as u32))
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

    fn binary(&mut self, e: &Expr, op: BinOp, l: &Expr, r: &Expr, level: Level) -> TokenStream {
        let rt = self.rt.clone();
        let t = self.scalar(level);
        let sp = e.span.start;
        if let Some((base, n)) = self.power(e, level) {
            // `x * x` and `x * x * x ...`: one approximation of the power instead of
            // a chain of products of (to the range types) unrelated factors.
            let x = self.expr_at(base, level).tokens;
            return if n == 2 {
                quote_spanned!(sp=> <#t as #rt::Scalar>::sqr(&#x))
            } else {
                quote_spanned!(sp=> <#t as #rt::Scalar>::powi(&#x, #n))
            };
        }
        let sym = match op {
            BinOp::Add => quote!(+),
            BinOp::Sub => quote!(-),
            BinOp::Mul => quote!(*),
            BinOp::Div => quote!(/),
        };
        let scalar_ty = |t: Ty| matches!(t, Ty::Float | Ty::Int);
        match (scalar_ty(l.ty), scalar_ty(r.ty)) {
            (true, true) => {
                let a = self.expr(l);
                let b = self.expr(r);
                if level == Level::U {
                    let (x, y) = (&a.tokens, &b.tokens);
                    return quote!((#x #sym #y));
                }
                if a.level == Level::U {
                    let b = self.convert(b, level, reads(r));
                    let (x, y) = (&a.tokens, &b.tokens);
                    let m = match op {
                        BinOp::Add => quote!(add_f32),
                        BinOp::Sub => quote!(rsub_f32),
                        BinOp::Mul => quote!(mul_f32),
                        BinOp::Div => quote!(rdiv_f32),
                    };
                    return quote_spanned!(sp=> <#t as #rt::Scalar>::#m(&#y, #x));
                }
                if b.level == Level::U {
                    let a = self.convert(a, level, reads(l));
                    let (x, y) = (&a.tokens, &b.tokens);
                    let m = match op {
                        BinOp::Add => quote!(add_f32),
                        BinOp::Sub => quote!(sub_f32),
                        BinOp::Mul => quote!(mul_f32),
                        BinOp::Div => quote!(div_f32),
                    };
                    return quote_spanned!(sp=> <#t as #rt::Scalar>::#m(&#x, #y));
                }
                let a = self.convert(a, level, reads(l));
                let b = self.convert(b, level, reads(r));
                let (x, y) = (&a.tokens, &b.tokens);
                quote!((#x.clone() #sym #y.clone()))
            }
            (false, false) => {
                let a = self.expr_at(l, level);
                let b = self.expr_at(r, level);
                let (x, y) = (&a.tokens, &b.tokens);
                let m = match op {
                    BinOp::Add => quote!(add),
                    BinOp::Sub => quote!(sub),
                    BinOp::Mul => quote!(mul),
                    BinOp::Div => quote!(div),
                };
                quote_spanned!(sp=> #rt::lang::Value::#m(&#x, &#y))
            }
            (vec_is_right, _) => {
                // A colour or point scaled by a float: `v * k`, `k * v`, `v / k`, `k / v`.
                let (v_e, k_e) = if vec_is_right { (r, l) } else { (l, r) };
                let v = self.expr_at(v_e, level);
                let k = self.expr(k_e);
                let vx = &v.tokens;
                if op == BinOp::Div && vec_is_right {
                    // k / v: per component, with k splatted.
                    let k = self.convert(k, level, reads(k_e));
                    let kx = &k.tokens;
                    let splat = match v.ty {
                        Ty::Color => quote!(#rt::Color::splat(#kx.clone())),
                        _ => quote!(#rt::Vec3::splat(#kx.clone())),
                    };
                    return quote_spanned!(sp=> #rt::lang::Value::div(&#splat, &#vx));
                }
                let uniform_k = k.level == Level::U && level != Level::U;
                let k = if uniform_k {
                    k
                } else {
                    self.convert(k, level, reads(k_e))
                };
                let kx = &k.tokens;
                match (op, uniform_k) {
                    (BinOp::Div, true) => quote_spanned!(sp=> #rt::lang::Value::div_f32(&#vx, #kx)),
                    (BinOp::Div, false) => {
                        quote_spanned!(sp=> #rt::lang::Value::div_by(&#vx, &#kx))
                    }
                    (_, true) => quote_spanned!(sp=> #rt::lang::Value::scale_f32(&#vx, #kx)),
                    (_, false) => quote_spanned!(sp=> #rt::lang::Value::scale(&#vx, &#kx)),
                }
            }
        }
    }

    /// `<S as Scalar>::name(&arg0, &arg1, ...)` with every argument at `level`.
    fn scalar_call(&mut self, name: &str, args: &[Expr], level: Level, sp: Span) -> TokenStream {
        let rt = self.rt.clone();
        let t = self.scalar(level);
        let m = Ident::new(name, sp);
        let vals: Vec<TokenStream> = args.iter().map(|a| self.expr_at(a, level).tokens).collect();
        quote_spanned!(sp=> <#t as #rt::Scalar>::#m(#(&#vals),*))
    }

    fn call(&mut self, b: Builtin, args: &[Expr], level: Level, sp: Span) -> TokenStream {
        use Builtin as B;
        let rt = self.rt.clone();
        let t = self.scalar(level);
        match b {
            B::Abs
            | B::Sign
            | B::Floor
            | B::Ceil
            | B::Round
            | B::Fract
            | B::Sqrt
            | B::Inversesqrt
            | B::Exp
            | B::Sin
            | B::Cos
            | B::Tan
            | B::Asin
            | B::Acos
            | B::Min
            | B::Max
            | B::Step
            | B::Smoothstep => self.scalar_call(b.name(), args, level, sp),
            B::Atan if args.len() == 2 => self.scalar_call("atan2", args, level, sp),
            B::Atan => self.scalar_call("atan", args, level, sp),
            B::Log if args.len() == 1 => self.scalar_call("ln", args, level, sp),
            B::Log => {
                let base = self.expr(&args[1]);
                if base.level == Level::U {
                    let x = self.expr_at(&args[0], level).tokens;
                    let y = base.tokens;
                    quote_spanned!(sp=> <#t as #rt::Scalar>::log(&#x, #y))
                } else {
                    // log_b(x) = ln(x) / ln(b) for a varying base.
                    let x = self.expr_at(&args[0], level).tokens;
                    let y = self.convert(base, level, reads(&args[1])).tokens;
                    quote_spanned!(sp=> (<#t as #rt::Scalar>::ln(&#x) / <#t as #rt::Scalar>::ln(&#y)))
                }
            }
            B::Radians | B::Degrees => {
                let k = if b == B::Radians {
                    std::f32::consts::PI / 180.0
                } else {
                    180.0 / std::f32::consts::PI
                };
                let x = self.expr_at(&args[0], level).tokens;
                quote_spanned!(sp=> <#t as #rt::Scalar>::mul_f32(&#x, #k))
            }
            B::Pow | B::Modulo | B::Clamp => {
                let uniform_tail = args[1..].iter().all(|a| self.node_level(a) == Level::U);
                let x = self.expr_at(&args[0], level).tokens;
                if uniform_tail {
                    let rest: Vec<TokenStream> =
                        args[1..].iter().map(|a| self.expr(a).tokens).collect();
                    let m = match b {
                        B::Pow => quote!(powf),
                        B::Modulo => quote!(modulo),
                        _ => quote!(clamp),
                    };
                    return quote_spanned!(sp=> <#t as #rt::Scalar>::#m(&#x, #(#rest),*));
                }
                let rest: Vec<TokenStream> = args[1..]
                    .iter()
                    .map(|a| self.expr_at(a, level).tokens)
                    .collect();
                match b {
                    B::Pow => {
                        let e = &rest[0];
                        quote_spanned!(sp=> <#t as #rt::Scalar>::pow(&#x, &#e))
                    }
                    // modulo(x, m) = x - m * floor(x / m) for a varying m (RenderMan's floor mod).
                    B::Modulo => {
                        let m = &rest[0];
                        quote_spanned!(sp=> (#x.clone() - #m.clone() * <#t as #rt::Scalar>::floor(&(#x.clone() / #m.clone()))))
                    }
                    // clamp(x, lo, hi) = min(max(x, lo), hi) for varying limits.
                    _ => {
                        let (lo, hi) = (&rest[0], &rest[1]);
                        quote_spanned!(sp=> <#t as #rt::Scalar>::min(&<#t as #rt::Scalar>::max(&#x, &#lo), &#hi))
                    }
                }
            }
            B::Mix => {
                let vals: Vec<TokenStream> =
                    args.iter().map(|a| self.expr_at(a, level).tokens).collect();
                let (x, y, w) = (&vals[0], &vals[1], &vals[2]);
                match args[0].ty {
                    Ty::Color => quote_spanned!(sp=> #rt::Color::mix(&#x, &#y, &#w)),
                    Ty::Vec3 => quote_spanned!(sp=> #rt::Vec3::mix(&#x, &#y, &#w)),
                    _ => quote_spanned!(sp=> <#t as #rt::Scalar>::mix(&#x, &#y, &#w)),
                }
            }
            B::Dot | B::Cross | B::Length | B::Distance | B::Normalize | B::Reflect => {
                let vals: Vec<TokenStream> =
                    args.iter().map(|a| self.expr_at(a, level).tokens).collect();
                let m = Ident::new(b.name(), sp);
                let x = &vals[0];
                let rest = &vals[1..];
                quote_spanned!(sp=> #rt::Vec3::#m(&#x #(, &#rest)*))
            }
            B::Refract => {
                let vals: Vec<TokenStream> =
                    args.iter().map(|a| self.expr_at(a, level).tokens).collect();
                let (i, n, eta) = (&vals[0], &vals[1], &vals[2]);
                quote_spanned!(sp=> #rt::Vec3::refract(&#i, &#n, &#eta))
            }
            B::Faceforward => {
                let vals: Vec<TokenStream> =
                    args.iter().map(|a| self.expr_at(a, level).tokens).collect();
                let (n, i) = (&vals[0], &vals[1]);
                let nref = match vals.get(2) {
                    Some(r) => r.clone(),
                    // RenderMan's two-argument form faces against the geometric normal.
                    None => {
                        let g = Val {
                            tokens: self.global(Global::Ng, level.max(Level::S)),
                            level: level.max(Level::S),
                            ty: Ty::Vec3,
                        };
                        self.convert(g, level, Vec::new()).tokens
                    }
                };
                quote_spanned!(sp=> #rt::Vec3::faceforward_with(&#n, &#i, &#nref))
            }
            B::Color | B::Point | B::Vector | B::Normal => {
                let vals: Vec<TokenStream> = args
                    .iter()
                    .map(|a| owned(&self.expr_at(a, level)))
                    .collect();
                let ty = if b == B::Color {
                    quote!(Color)
                } else {
                    quote!(Vec3)
                };
                if vals.len() == 1 {
                    let x = &vals[0];
                    quote_spanned!(sp=> #rt::#ty::<#t>::splat(#x))
                } else {
                    let (x, y, z) = (&vals[0], &vals[1], &vals[2]);
                    quote_spanned!(sp=> #rt::#ty::<#t>::new(#x, #y, #z))
                }
            }
            B::Ambient => quote_spanned!(sp=> #rt::ambient::<#t>(__lights)),
            B::Diffuse | B::Specular | B::Phong => {
                let p = self.global(Global::P, level);
                let n = self.expr_at(&args[0], level).tokens;
                if b == B::Diffuse {
                    return quote_spanned!(sp=> #rt::diffuse::<#t>(__lights, &#p, &#n));
                }
                let v = self.expr_at(&args[1], level).tokens;
                let k = self.expr(&args[2]).tokens;
                let m = Ident::new(b.name(), sp);
                quote_spanned!(sp=> #rt::#m::<#t>(__lights, &#p, &#n, &#v, #k))
            }
            B::Du | B::Dv => {
                let x = self.expr_at(&args[0], Level::D).tokens;
                self.derivative(b == B::Du, args[0].ty, &x, sp)
            }
            B::Deriv => {
                // Deriv(f, g) = Du(f)/Du(g) + Dv(f)/Dv(g) (paper section 3.3).
                let f = self.expr_at(&args[0], Level::D).tokens;
                let g = self.expr_at(&args[1], Level::D).tokens;
                let fu = self.derivative(true, Ty::Float, &f, sp);
                let gu = self.derivative(true, Ty::Float, &g, sp);
                let fv = self.derivative(false, Ty::Float, &f, sp);
                let gv = self.derivative(false, Ty::Float, &g, sp);
                quote_spanned!(sp=> (#fu / #gu + #fv / #gv))
            }
            B::Filterstep => {
                // filterstep(edge, x): the box-filtered step with x's derivatives
                // (builtins::filterstep); a plain `S` value like `Du`.
                let d = self.scalar(Level::D);
                let edge = self.expr_at(&args[0], Level::S).tokens;
                let x = self.expr_at(&args[1], Level::D).tokens;
                quote_spanned!(sp=> #rt::builtins::filterstep::filterstep::<S, #d>(&#edge, &#x, &__g.du, &__g.dv))
            }
            B::Spline => {
                let off = usize::from(args[0].ty == Ty::Str);
                let basis = match &args[0].kind {
                    ExprKind::Str(name) if off == 1 => crate::analyze::builtins::SPLINE_BASES
                        .iter()
                        .find(|(n, _, _)| n == name)
                        .map_or("CatmullRom", |(_, v, _)| v),
                    _ => "CatmullRom",
                };
                let basis = Ident::new(basis, sp);
                let x = self.expr_at(&args[off], level).tokens;
                let knots: Vec<TokenStream> = args[off + 1..]
                    .iter()
                    .map(|a| owned(&self.expr_at(a, level)))
                    .collect();
                let f = if args[off + 1].ty == Ty::Color {
                    quote!(spline_color)
                } else {
                    quote!(spline)
                };
                quote_spanned!(sp=> #rt::builtins::spline::#f::<#t>(#rt::builtins::spline::Basis::#basis, &#x, &[#(#knots),*]))
            }
            B::Transform | B::Vtransform | B::Ntransform => {
                let spaces: Vec<Ident> = args[..args.len() - 1]
                    .iter()
                    .map(|a| {
                        let v = match &a.kind {
                            ExprKind::Str(name) => crate::analyze::builtins::SPACES
                                .iter()
                                .find(|(n, _)| n == name)
                                .map_or("Current", |(_, v)| v),
                            _ => "Current",
                        };
                        Ident::new(v, sp)
                    })
                    .collect();
                let p = self.expr_at(&args[args.len() - 1], level).tokens;
                let base = b.name();
                let m = if spaces.len() == 2 {
                    format_ident!("{}2", base)
                } else {
                    format_ident!("{}", base)
                };
                quote_spanned!(sp=> __input.spaces.#m::<#t>(#(#rt::Space::#spaces,)* &#p))
            }
            B::Fresnel => {
                let vals: Vec<TokenStream> =
                    args.iter().map(|a| self.expr_at(a, level).tokens).collect();
                let (i, n, eta) = (&vals[0], &vals[1], &vals[2]);
                quote_spanned!(sp=> #rt::builtins::geometric::fresnel::<#t>(&#i, &#n, &#eta))
            }
            B::Xcomp | B::Ycomp | B::Zcomp => {
                let x = self.expr_at(&args[0], level).tokens;
                let m = Ident::new(b.name(), sp);
                quote_spanned!(sp=> #rt::builtins::geometric::#m(&#x))
            }
            B::Noise | B::Snoise | B::Cellnoise | B::Vnoise | B::Cnoise => {
                let vals: Vec<TokenStream> =
                    args.iter().map(|a| self.expr_at(a, level).tokens).collect();
                let dim: usize = match (args.len(), args[0].ty) {
                    (1, Ty::Vec3) => 3,
                    (1, _) => 1,
                    (_, Ty::Vec3) => 4,
                    _ => 2,
                };
                let stem = match b {
                    B::Noise => "noise",
                    B::Snoise => "snoise",
                    B::Cellnoise => "cellnoise",
                    _ => "vnoise",
                };
                let m = format_ident!("{}{}", stem, dim);
                let call = quote_spanned!(sp=> <#t as #rt::noise::Noise>::#m(#(&#vals),*));
                if b == B::Cnoise {
                    quote_spanned!(sp=> { let __v = #call; #rt::Color::<#t>::new(__v.x, __v.y, __v.z) })
                } else {
                    call
                }
            }
            B::Pnoise => {
                // The periods are uniform (`uniform_args`): plain f32s.
                let n = args.len() / 2;
                let vals: Vec<TokenStream> = args[..n]
                    .iter()
                    .map(|a| self.expr_at(a, level).tokens)
                    .collect();
                let per: Vec<TokenStream> = args[n..].iter().map(|a| self.expr(a).tokens).collect();
                let three = args[0].ty == Ty::Vec3;
                match (n, three) {
                    (1, false) => {
                        let (x, px) = (&vals[0], &per[0]);
                        quote_spanned!(sp=> <#t as #rt::noise::Noise>::pnoise1(&#x, #px))
                    }
                    (1, true) => {
                        let (p, pp) = (&vals[0], &per[0]);
                        quote_spanned!(sp=> <#t as #rt::noise::Noise>::pnoise3(&#p, [#pp.x, #pp.y, #pp.z]))
                    }
                    (_, false) => {
                        let (x, y, px, py) = (&vals[0], &vals[1], &per[0], &per[1]);
                        quote_spanned!(sp=> <#t as #rt::noise::Noise>::pnoise2(&#x, &#y, #px, #py))
                    }
                    (_, true) => {
                        let (p, w, pp, pw) = (&vals[0], &vals[1], &per[0], &per[1]);
                        quote_spanned!(sp=> <#t as #rt::noise::Noise>::pnoise4(&#p, &#w, [#pp.x, #pp.y, #pp.z, #pw]))
                    }
                }
            }
            B::Turbulence | B::Fbm => {
                // turbulence(p, octaves) / fbm(p, octaves): lacunarity 2, gain 1/2
                // (the Companion's sums); octaves uniform, 6 when omitted.
                let p = self.expr_at(&args[0], level).tokens;
                let oct = match args.get(1) {
                    Some(o) => {
                        let o = self.expr(o).tokens;
                        quote!(((#o).max(0.0) as u32))
                    }
                    None => quote!(6u32),
                };
                let m = if b == B::Turbulence {
                    quote!(turbulence3)
                } else {
                    quote!(fbm3)
                };
                quote_spanned!(sp=> #rt::noise::fractal::#m::<#t>(&#p, #oct, 2.0f32, 0.5f32))
            }
            B::Calculatenormal | B::Area => {
                // calculatenormal(P) = Du(P) x Dv(P); area(P) = |calculatenormal(P)|.
                let p = self.expr_at(&args[0], Level::D).tokens;
                let pu = self.derivative(true, Ty::Vec3, &p, sp);
                let pv = self.derivative(false, Ty::Vec3, &p, sp);
                let n = quote_spanned!(sp=> #rt::Vec3::cross(&#pu, &#pv));
                if b == B::Area {
                    quote_spanned!(sp=> #rt::Vec3::length(&#n))
                } else {
                    n
                }
            }
        }
    }

    /// `Du(x)` / `Dv(x)` of a carrier value: a plain `S` value.
    fn derivative(&mut self, u: bool, ty: Ty, x: &TokenStream, sp: Span) -> TokenStream {
        let rt = self.rt.clone();
        let d = self.scalar(Level::D);
        let step = if u { quote!(__g.du) } else { quote!(__g.dv) };
        match (ty, u) {
            (Ty::Vec3, true) => quote_spanned!(sp=> #rt::lang::du_v::<S, #d>(&#x, &#step)),
            (Ty::Vec3, false) => quote_spanned!(sp=> #rt::lang::dv_v::<S, #d>(&#x, &#step)),
            (Ty::Color, true) => quote_spanned!(sp=> #rt::lang::du_c::<S, #d>(&#x, &#step)),
            (Ty::Color, false) => quote_spanned!(sp=> #rt::lang::dv_c::<S, #d>(&#x, &#step)),
            (_, true) => quote_spanned!(sp=> <#d as #rt::Differential<S>>::du(&#x, &#step)),
            (_, false) => quote_spanned!(sp=> <#d as #rt::Differential<S>>::dv(&#x, &#step)),
        }
    }

    // ----- statements -----

    /// Lower statements into the current block.
    pub fn stmts(&mut self, stmts: &[Stmt]) {
        for s in stmts {
            self.stmt(s);
        }
    }

    /// Lower statements into a new block (and CSE scope); returns its statements.
    pub fn block(&mut self, stmts: &[Stmt]) -> TokenStream {
        self.cse.push();
        self.out.push(Vec::new());
        self.stmts(stmts);
        let body = self.out.pop().unwrap_or_default();
        self.cse.pop();
        quote!(#(#body)*)
    }

    fn stmt(&mut self, s: &Stmt) {
        match s {
            Stmt::Let { var, init } => {
                let lv = self.var_level(*var);
                let v = self.expr_at(init, lv);
                let id = &self.a.shader.vars[*var].ident;
                let x = owned(&v);
                self.push(quote!(let mut #id = #x;));
                self.cse.invalidate(*var);
            }
            Stmt::Assign {
                var, field, value, ..
            } => {
                let lv = self.var_level(*var);
                let v = self.expr_at(value, lv);
                let x = owned(&v);
                let id = self.a.shader.vars[*var].ident.clone();
                match field {
                    Some(i) => {
                        let f = field_ident(self.a.shader.vars[*var].ty, *i);
                        self.push(quote!(#id.#f = #x;));
                    }
                    None => self.push(quote!(#id = #x;)),
                }
                self.cse.invalidate(*var);
            }
            Stmt::If {
                cond,
                then,
                els,
                span,
            } => {
                if self.node_level(cond) == Level::U {
                    let c = self.expr(cond).tokens;
                    let t = self.block(&then.stmts);
                    let e = self.block(&els.stmts);
                    self.invalidate_all(&then.assigned_vars());
                    self.invalidate_all(&els.assigned_vars());
                    if els.stmts.is_empty() {
                        self.push(quote!(if #c { #t }));
                    } else {
                        self.push(quote!(if #c { #t } else { #e }));
                    }
                } else {
                    self.varying_if(cond, then, els, *span);
                }
            }
            Stmt::For { var, lo, hi, body } => {
                let lo = self.expr(lo).tokens;
                let hi = self.expr(hi).tokens;
                let assigned = body.assigned_vars();
                self.invalidate_all(&assigned);
                let b = self.block(&body.stmts);
                self.invalidate_all(&assigned);
                let id = &self.a.shader.vars[*var].ident;
                self.push(quote!(for #id in (#lo)..(#hi) { #b }));
            }
            Stmt::While {
                pre,
                cond,
                body,
                span,
            } => {
                if self.node_level(cond) == Level::U {
                    self.uniform_while(pre, cond, body);
                } else {
                    self.varying_while(pre, cond, body, *span);
                }
            }
        }
    }

    /// Forget the cached values of every variable in `vars`.
    pub fn invalidate_all(&mut self, vars: &[VarId]) {
        for v in vars {
            self.cse.invalidate(*v);
        }
    }

    /// `select(mask, then, else)` for a value of type `ty` at `level`.
    pub fn select(
        &self,
        ty: Ty,
        level: Level,
        m: &TokenStream,
        a: &TokenStream,
        b: &TokenStream,
    ) -> TokenStream {
        let rt = &self.rt;
        let t = self.scalar(level);
        match ty {
            Ty::Color => quote!(#rt::Color::select(&#m, &#a, &#b)),
            Ty::Vec3 => quote!(#rt::Vec3::select(&#m, &#a, &#b)),
            _ => quote!(<#t as #rt::Scalar>::select(&#m, &#a, &#b)),
        }
    }

    /// Open a nested statement list (for the conditions and loops rewrites).
    pub(crate) fn open(&mut self) {
        self.out.push(Vec::new());
    }

    /// Close the list opened by [`Emitter::open`].
    pub(crate) fn close(&mut self) -> Vec<TokenStream> {
        self.out.pop().unwrap_or_default()
    }

    /// Append a finished statement.
    pub(crate) fn emit(&mut self, ts: TokenStream) {
        self.push(ts);
    }
}

fn owned(v: &Val) -> TokenStream {
    let x = &v.tokens;
    if v.level == Level::U {
        quote!(#x)
    } else {
        quote!(#x.clone())
    }
}

fn unreachable_kind() -> TokenStream {
    quote!(::core::compile_error!(
        "shader!: internal error: unexpected leaf"
    ))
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

/// The variables an expression reads.
pub fn reads(e: &Expr) -> Vec<VarId> {
    let mut v = Vec::new();
    e.walk(&mut |n| {
        if let ExprKind::Var(x) = n.kind {
            v.push(x);
        }
    });
    v
}

/// A structural key of an expression: equal keys compute equal values.
pub fn key(e: &Expr) -> String {
    let kids = || {
        e.children()
            .iter()
            .map(|c| key(c))
            .collect::<Vec<_>>()
            .join(",")
    };
    match &e.kind {
        ExprKind::Float(x) => format!("f{}", x.to_bits()),
        ExprKind::Int(x) => format!("i{x}"),
        ExprKind::Bool(b) => format!("b{b}"),
        ExprKind::Str(s) => format!("{s:?}"),
        ExprKind::Var(v) => format!("v{v}"),
        ExprKind::Param(p) => format!("p{p}"),
        ExprKind::Global(g) => format!("g{g:?}"),
        ExprKind::Unary(op, _) => format!("{op:?}({})", kids()),
        ExprKind::Binary(op, _, _) => format!("{op:?}({})", kids()),
        ExprKind::Cmp(op, _, _) => format!("{op:?}({})", kids()),
        ExprKind::Logic(op, _, _) => format!("{op:?}({})", kids()),
        ExprKind::Field(_, i) => format!("F{i}({})", kids()),
        ExprKind::Call(b, _) => format!("{}({})", b.name(), kids()),
        ExprKind::Convert(_) => format!("C{:?}({})", e.ty, kids()),
    }
}
