//! Loops. `for i in lo..hi` has uniform bounds and stays a Rust `for`; a `while` with a
//! uniform condition stays a plain loop. A `while` whose condition varies runs while
//! the condition *may* hold (paper section 3.1). Each iteration computes the mask:
//! certainly false ends the loop, certainly true runs the body; uncertain means that
//! some points leave here, so their values are merged into an *exit accumulator*
//! (a join: `select` under an uncertain mask), and the body runs on for the others.
//! When the mask becomes certainly false, each assigned variable is the join of the
//! accumulator and its current value.
//!
//! Why not the per-iteration blend `x = select(mask, body(x), x)`? Over a range it
//! keeps the values of the points that already left inside `x`, so the mask stays
//! uncertain and the loop never ends (measured: `while x < 1 { x += 0.3 }` over
//! `t in [0.65, 0.75]` ran to the cap). The accumulator is sound for the same reason:
//! every point either left at an uncertain iteration, with a value inside that
//! iteration's `x` (so inside the accumulator), or is still running with a value
//! inside `x`. The loop stops after `LOOP_CAP` iterations with a run-time report
//! (`shaders_stdlib::loop_cap_hits()` and one message on stderr): never an infinite
//! loop; points still running there are not enclosed.
//!
//! Before:
//! ```text
//! while x < 1.0 { x += s; }
//! ```
//! After (`x < 1` is the complement of `step(1, x)`, so the mask is 1 where the loop ends):
//! ```text
//! let mut __n0: u32 = 0;
//! let mut __exited1 = false;
//! let mut __exit_x = x.clone();
//! loop {
//!     let __t0 = <S as Scalar>::step(&<S>::cst(1.0), &x);
//!     match <S as Scalar>::decide(&__t0) {
//!         Truth::True => break,
//!         Truth::False => {}
//!         Truth::Unknown => {
//!             if __exited1 { __exit_x = <S as Scalar>::select(&<S>::cst(0.5), &__exit_x, &x); }
//!             else { __exit_x = x.clone(); __exited1 = true; }
//!         }
//!     }
//!     x = (x.clone() + __g.s.clone());
//!     __n0 += 1;
//!     if __n0 >= LOOP_CAP { report_loop_cap(NAME, line!()); break; }
//! }
//! if __exited1 { x = <S as Scalar>::select(&<S>::cst(0.5), &__exit_x, &x); }
//! ```

use proc_macro2::Span;
use quote::{format_ident, quote, quote_spanned};

use super::Emitter;
use crate::ast::{Block, Expr, Stmt, VarId};

impl Emitter<'_> {
    fn loop_vars(pre: &[Stmt], body: &Block) -> Vec<VarId> {
        let mut v = Block {
            stmts: pre.to_vec(),
        }
        .assigned_vars();
        for x in body.assigned_vars() {
            if !v.contains(&x) {
                v.push(x);
            }
        }
        v
    }

    /// `while` with a uniform condition: `loop { pre; if !cond { break } body }`.
    pub(crate) fn uniform_while(&mut self, pre: &[Stmt], cond: &Expr, body: &Block) {
        let assigned = Self::loop_vars(pre, body);
        self.invalidate_all(&assigned);
        self.cse.push();
        self.open();
        self.stmts(pre);
        let c = self.expr(cond).tokens;
        let b = self.block(&body.stmts);
        let head = self.close();
        self.cse.pop();
        self.invalidate_all(&assigned);
        self.emit(quote!(loop { #(#head)* if !(#c) { break; } #b }));
    }

    /// `while` with a varying condition.
    pub(crate) fn varying_while(&mut self, pre: &[Stmt], cond: &Expr, body: &Block, span: Span) {
        let assigned = Self::loop_vars(pre, body);
        self.invalidate_all(&assigned);
        self.cse.push();
        self.open();
        self.stmts(pre);
        let lm = self.node_level(cond);
        // With a negated mask, `m` holds where the loop ends.
        let super::conditions::Mask { truth, negated, .. } = self.mask(cond, lm);
        let body_ts = self.block(&body.stmts);
        let head = self.close();
        self.cse.pop();
        self.invalidate_all(&assigned);
        let rt = self.rt.clone();
        let mut vars = Vec::new();
        let mut accs = Vec::new();
        let mut joins = Vec::new();
        for v in body.assigned_vars() {
            let var = &self.a.shader.vars[v];
            let id = var.ident.clone();
            let acc = format_ident!("__exit_{}", id);
            let t = self.scalar(self.var_level(v));
            // A join of the two: `select` under a mask that is certainly uncertain
            // (the hull for intervals, `Affine::join`, per component for carriers).
            let half = quote!(<#t as #rt::Scalar>::cst(0.5f32));
            joins.push(self.select(
                var.ty,
                self.var_level(v),
                &half,
                &quote!(#acc),
                &quote!(#id),
            ));
            vars.push(id);
            accs.push(acc);
        }
        let n = self.fresh("n");
        let exited = self.fresh("exited");
        let (go, stop) = if negated {
            (quote!(False), quote!(True))
        } else {
            (quote!(True), quote!(False))
        };
        let line = quote_spanned!(span=> ::core::line!());
        self.emit(quote_spanned! {span=>
            let mut #n: u32 = 0;
            let mut #exited = false;
            #(let mut #accs = #vars.clone();)*
            loop {
                #(#head)*
                match #truth {
                    #rt::lang::Truth::#stop => break,
                    #rt::lang::Truth::#go => {}
                    #rt::lang::Truth::Unknown => {
                        // Where the condition fails the points leave now, with these values.
                        if #exited {
                            #(#accs = #joins;)*
                        } else {
                            #(#accs = #vars.clone();)*
                            #exited = true;
                        }
                    }
                }
                #body_ts
                #n += 1;
                if #n >= #rt::LOOP_CAP {
                    #rt::lang::report_loop_cap(<Self as #rt::Shader>::NAME, #line);
                    break;
                }
            }
            if #exited {
                #(#vars = #joins;)*
            }
        });
    }
}
