//! Varying conditions (paper section 3.1): comparisons become step masks, and an `if`
//! whose condition varies runs the branch that is certain, or both and merges.
//!
//! Masks: `a >= b` is `step(b, a)`, `a < b` is `1 - step(b, a)`, `a <= b` is
//! `step(a, b)`, `a > b` is `1 - step(a, b)`; `&&` is the product, `||` is
//! `1 - (1 - a)(1 - b)`, `!` is `1 - a`. At run time `decide()` of the mask picks one
//! branch when it is certain; otherwise both branches run on copies of the variables
//! they assign, and each such variable becomes `select(mask, then, else)`. `select`
//! is the per-type merge of `affine-core` (the tighter of the paper's blend
//! `mask*then + (1-mask)*else` and the hull of the branches; on points it picks).
//! Uniform conditions stay plain Rust `if`s.
//!
//! Before:
//! ```text
//! if s < 0.5 { Oi = Os; } else { Oi = color(0.0, 0.0, 0.0); }
//! ```
//! After:
//! ```text
//! let __t0 = <S as Scalar>::rsub_f32(&<S as Scalar>::step(&<S>::cst(0.5), &__g.s), 1.0);
//! match <S as Scalar>::decide(&__t0) {
//!     Truth::True => { Oi = __g.os.clone(); }
//!     Truth::False => { Oi = lift_c::<S>(&Color::<f32>::new(0.0, 0.0, 0.0)); }
//!     Truth::Unknown => {
//!         let (__then_Oi,) = { let mut Oi = Oi.clone(); Oi = __g.os.clone(); (Oi,) };
//!         let (__else_Oi,) = { let mut Oi = Oi.clone(); Oi = ...; (Oi,) };
//!         Oi = Color::select(&__t0, &__then_Oi, &__else_Oi);
//!     }
//! }
//! ```

use proc_macro2::{Span, TokenStream};
use quote::{format_ident, quote, quote_spanned};

use super::cse::{key, reads};
use super::emitter::internal_error;
use super::{Emitter, Level};
use crate::ast::{Block, CmpOp, Expr, ExprKind, LogicOp, Ty, UnOp, VarId};

impl Emitter<'_> {
    /// The mask of a varying condition at `level`, with its polarity and its decision.
    ///
    /// Tracking the polarity keeps `1 - x` out of the common cases (`a < b` is the
    /// complement of `step(b, a)`; `!`, and `||` of complements, only flip it). The
    /// decision of a product of masks is composed from the factors' decisions
    /// (certainly 1 only if both are, certainly 0 if either is), so a branch is never
    /// taken as uncertain because a product rounded `1 * 1` outward.
    pub(crate) fn mask(&mut self, e: &Expr, level: Level) -> Mask {
        let rt = self.rt.clone();
        let t = self.scalar(level);
        let sp = e.span.start;
        let decide = |m: &TokenStream| quote!(<#t as #rt::Scalar>::decide(&#m));
        if self.node_level(e) == Level::U {
            let m = self.expr_at(e, level).tokens;
            return Mask {
                truth: decide(&m),
                m,
                negated: false,
            };
        }
        match &e.kind {
            ExprKind::Cmp(op, l, r) => {
                let key = format!("mask {level:?} {}", key(e));
                let negated = matches!(op, CmpOp::Lt | CmpOp::Gt);
                if let Some(id) = self.cse.lookup(&key) {
                    let m = quote!(#id);
                    return Mask {
                        truth: decide(&m),
                        m,
                        negated,
                    };
                }
                let a = self.expr_at(l, level).tokens;
                let b = self.expr_at(r, level).tokens;
                // a >= b = step(b, a); a < b = 1 - step(b, a);
                // a <= b = step(a, b); a > b = 1 - step(a, b).
                let (edge, x) = match op {
                    CmpOp::Ge | CmpOp::Lt => (b, a),
                    CmpOp::Le | CmpOp::Gt => (a, b),
                    // Rejected by the uniformity analysis.
                    CmpOp::Eq | CmpOp::Ne => {
                        let m = internal_error("varying equality", e.span);
                        return Mask {
                            truth: m.clone(),
                            m,
                            negated: false,
                        };
                    }
                };
                let code = quote_spanned!(sp=> <#t as #rt::Scalar>::step(&#edge, &#x));
                let m = self.temp(code, Some((key, reads(e))));
                Mask {
                    truth: decide(&m),
                    m,
                    negated,
                }
            }
            ExprKind::Unary(UnOp::Not, a) => {
                // !c = 1 - c: flip the polarity.
                let inner = self.mask(a, level);
                Mask {
                    negated: !inner.negated,
                    ..inner
                }
            }
            ExprKind::Logic(op, a, b) => {
                let ma = self.mask(a, level);
                let mb = self.mask(b, level);
                // A factor as a mask of the wanted polarity: free when it already has it.
                let factor = |x: &Mask, flip: bool| -> (TokenStream, TokenStream) {
                    let (m, truth) = (&x.m, &x.truth);
                    if flip {
                        (
                            quote!(<#t as #rt::Scalar>::rsub_f32(&#m, 1.0f32)),
                            quote!(#rt::lang::truth_not(#truth)),
                        )
                    } else {
                        (quote!(#m.clone()), truth.clone())
                    }
                };
                // a && b = a * b (positive factors); a || b = 1 - (1 - a)(1 - b), the
                // complement of the product of the complements.
                let (flip_a, flip_b, negated) = match op {
                    LogicOp::And => (ma.negated, mb.negated, false),
                    LogicOp::Or => (!ma.negated, !mb.negated, true),
                };
                let (x, tx) = factor(&ma, flip_a);
                let (y, ty) = factor(&mb, flip_b);
                let m = self.temp(quote!((#x * #y)), None);
                Mask {
                    m,
                    negated,
                    truth: quote!(#rt::lang::truth_and(#tx, #ty)),
                }
            }
            _ => {
                let m = self.expr_at(e, level).tokens;
                Mask {
                    truth: decide(&m),
                    m,
                    negated: false,
                }
            }
        }
    }

    /// An `if` whose condition is varying.
    pub(crate) fn varying_if(&mut self, cond: &Expr, then: &Block, els: &Block, span: Span) {
        let lm = self.node_level(cond);
        let Mask { m, negated, truth } = self.mask(cond, lm);
        // A negated mask holds where the condition fails: swap the branches.
        let (then, els) = if negated { (els, then) } else { (then, els) };
        let mut merged: Vec<VarId> = then.assigned_vars();
        for v in els.assigned_vars() {
            if !merged.contains(&v) {
                merged.push(v);
            }
        }
        let then_ts = self.block(&then.stmts);
        let else_ts = self.block(&els.stmts);
        self.invalidate_all(&merged);
        if merged.is_empty() {
            return; // nothing observable happens in either branch
        }
        let merge = self.merge_selects(&merged, lm, &m, "then", Some("else"), false);
        let (vars, xt, xe, selects) = (
            merge.vars,
            merge.then_names,
            merge.else_names,
            merge.selects,
        );
        let rt = self.rt.clone();
        let pre = merge.pre;
        self.emit(quote_spanned! {span=>
            match #truth {
                #rt::lang::Truth::True => { #then_ts }
                #rt::lang::Truth::False => { #else_ts }
                #rt::lang::Truth::Unknown => {
                    let (#(#xt,)*) = { #(let mut #vars = #vars.clone();)* #then_ts (#(#vars,)*) };
                    let (#(#xe,)*) = { #(let mut #vars = #vars.clone();)* #else_ts (#(#vars,)*) };
                    #pre
                    #(#selects)*
                }
            }
        });
    }

    /// The names and `select` statements that merge `merged` under the mask `m`
    /// (computed at `lm`). Without `else_prefix` the else value is the variable itself.
    pub(crate) fn merge_selects(
        &mut self,
        merged: &[VarId],
        lm: Level,
        m: &TokenStream,
        then_prefix: &str,
        else_prefix: Option<&str>,
        swap: bool,
    ) -> Merge {
        let rt = self.rt.clone();
        let mut out = Merge::default();
        let d = self.scalar(Level::D);
        let projected = format_ident!("__mask{}", self.fresh("m"));
        let mut need_projection = false;
        for &v in merged {
            let var = &self.a.shader.vars[v];
            let id = var.ident.clone();
            let xt = format_ident!("__{}_{}", then_prefix, id);
            let lv = self.var_level(v);
            let mask = if lv == lm {
                m.clone()
            } else if lv == Level::S && lm == Level::D {
                need_projection = true;
                quote!(#projected)
            } else {
                internal_error("a carrier variable merged under a plain mask", id.span())
            };
            let other = match else_prefix {
                Some(p) => {
                    let xe = format_ident!("__{}_{}", p, id);
                    out.else_names.push(xe.clone());
                    quote!(#xe)
                }
                None => quote!(#id),
            };
            let sel = if swap {
                self.select(var.ty, lv, &mask, &other, &quote!(#xt))
            } else {
                self.select(var.ty, lv, &mask, &quote!(#xt), &other)
            };
            out.selects.push(quote!(#id = #sel;));
            out.then_names.push(xt);
            out.vars.push(id);
        }
        if need_projection {
            out.pre = quote!(let #projected = <#d as #rt::Differential<S>>::value(&#m););
        }
        out
    }

    /// `select(mask, then, else)` for a value of type `ty` at `level`.
    pub(crate) fn select(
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
}

/// A lowered condition: `m` (or `1 - m` when `negated`) is its mask, `truth` the
/// `Truth` of `m`.
pub(crate) struct Mask {
    pub m: TokenStream,
    pub negated: bool,
    pub truth: TokenStream,
}

/// What [`Emitter::merge_selects`] produces.
#[derive(Default)]
pub(crate) struct Merge {
    pub vars: Vec<proc_macro2::Ident>,
    pub then_names: Vec<proc_macro2::Ident>,
    pub else_names: Vec<proc_macro2::Ident>,
    pub selects: Vec<TokenStream>,
    pub pre: TokenStream,
}
