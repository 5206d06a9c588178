//! Operators: negation, `!`, comparisons and `&&`/`||` (uniform ones as plain Rust,
//! varying ones as masks), the arithmetic `+ - * /` on every pair of value types, and
//! the implicit conversions the checker inserted.

use proc_macro2::TokenStream;
use quote::{quote, quote_spanned};

use super::conditions::Mask;
use super::cse::{key, reads};
use super::emitter::{internal_error, owned};
use super::{Emitter, Level};
use crate::ast::*;

impl Emitter<'_> {
    /// The code of an operator node `e` computed at `level`.
    pub(crate) fn operator(&mut self, e: &Expr, level: Level) -> TokenStream {
        let rt = self.rt.clone();
        let t = self.scalar(level);
        let sp = e.span.start;
        match &e.kind {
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
                let Mask { m, negated, .. } = self.mask(e, level);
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
            _ => internal_error("unexpected leaf", e.span),
        }
    }

    /// A uniform comparison: a plain `bool`.
    fn compare(&mut self, op: CmpOp, l: &Expr, r: &Expr) -> TokenStream {
        let a = self.expr(l).tokens;
        let b = self.expr(r).tokens;
        let sym = match op {
            CmpOp::Lt => quote!(<),
            CmpOp::Le => quote!(<=),
            CmpOp::Gt => quote!(>),
            CmpOp::Ge => quote!(>=),
            CmpOp::Eq => quote!(==),
            CmpOp::Ne => quote!(!=),
        };
        quote!((#a #sym #b))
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

    /// `l op r` (the node `e`) at `level`: on numbers, on two points or colours, or a
    /// point or colour scaled by a float.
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
                if a.level == Level::U || b.level == Level::U {
                    // One uniform operand `k`: the `*_f32` form on the varying one, `v`
                    // (`k - v` is `rsub_f32(v, k)`, `k / v` is `rdiv_f32(v, k)`).
                    let k_left = a.level == Level::U;
                    let (v, k, v_e) = if k_left { (b, a, r) } else { (a, b, l) };
                    let v = self.convert(v, level, reads(v_e));
                    let (x, y) = (&v.tokens, &k.tokens);
                    let m = match (op, k_left) {
                        (BinOp::Add, _) => quote!(add_f32),
                        (BinOp::Sub, true) => quote!(rsub_f32),
                        (BinOp::Sub, false) => quote!(sub_f32),
                        (BinOp::Mul, _) => quote!(mul_f32),
                        (BinOp::Div, true) => quote!(rdiv_f32),
                        (BinOp::Div, false) => quote!(div_f32),
                    };
                    return quote_spanned!(sp=> <#t as #rt::Scalar>::#m(&#x, #y));
                }
                let a = self.convert(a, level, reads(l));
                let b = self.convert(b, level, reads(r));
                let (x, y) = (&a.tokens, &b.tokens);
                // By reference: no operand copied (the sparse form is not `Copy`).
                let m = match op {
                    BinOp::Add => quote!(add_ref),
                    BinOp::Sub => quote!(sub_ref),
                    BinOp::Mul => quote!(mul_ref),
                    BinOp::Div => quote!(div_ref),
                };
                quote_spanned!(sp=> <#t as #rt::Scalar>::#m(&#x, &#y))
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
}
