//! Loops. `for i in lo..hi` has uniform bounds and stays a Rust `for`; a `while` with a
//! uniform condition stays a plain loop. A `while` whose condition varies runs while
//! the condition *may* hold (paper section 3.1): each iteration computes the mask;
//! certainly false ends the loop, certainly true runs the body, uncertain runs the body
//! on copies and merges every variable it assigns with `select(mask, new, old)`. The
//! loop stops after `LOOP_CAP` iterations with a run-time report
//! (`shaders_stdlib::loop_cap_hits()` and one message on stderr): never an infinite loop.
//!
//! Before:
//! ```text
//! while x < 1.0 { x += s; }
//! ```
//! After:
//! ```text
//! let mut __n0: u32 = 0;
//! loop {
//!     let __t0 = <S as Scalar>::rsub_f32(&<S as Scalar>::step(&<S>::cst(1.0), &x), 1.0);
//!     match <S as Scalar>::decide(&__t0) {
//!         Truth::False => break,
//!         Truth::True => { x = (x.clone() + __g.s.clone()); }
//!         Truth::Unknown => {
//!             let (__body_x,) = { let mut x = x.clone(); x = (x.clone() + __g.s.clone()); (x,) };
//!             x = <S as Scalar>::select(&__t0, &__body_x, &x);
//!         }
//!     }
//!     __n0 += 1;
//!     if __n0 >= LOOP_CAP { report_loop_cap(NAME, line!()); break; }
//! }
//! ```

use proc_macro2::Span;
use quote::{quote, quote_spanned};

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
        let super::conditions::Mask { m, negated, truth } = self.mask(cond, lm);
        let body_ts = self.block(&body.stmts);
        let head = self.close();
        self.cse.pop();
        self.invalidate_all(&assigned);
        let merged = body.assigned_vars();
        let merge = self.merge_selects(&merged, lm, &m, "body", None, negated);
        let (vars, xt, selects, mpre) = (merge.vars, merge.then_names, merge.selects, merge.pre);
        let rt = self.rt.clone();
        let n = self.fresh("n");
        let (go, stop) = if negated { (quote!(False), quote!(True)) } else { (quote!(True), quote!(False)) };
        let line = quote_spanned!(span=> ::core::line!());
        self.emit(quote_spanned! {span=>
            let mut #n: u32 = 0;
            loop {
                #(#head)*
                match #truth {
                    #rt::lang::Truth::#stop => break,
                    #rt::lang::Truth::#go => { #body_ts }
                    #rt::lang::Truth::Unknown => {
                        let (#(#xt,)*) = { #(let mut #vars = #vars.clone();)* #body_ts (#(#vars,)*) };
                        #mpre
                        #(#selects)*
                    }
                }
                #n += 1;
                if #n >= #rt::LOOP_CAP {
                    #rt::lang::report_loop_cap(<Self as #rt::Shader>::NAME, #line);
                    break;
                }
            }
        });
    }
}
