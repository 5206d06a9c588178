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
//! One concern per file: this one holds the entry points; [`emitter`] the state of
//! the lowering, the levels and the conversions, and the walk of an expression;
//! [`operators`] the operators; [`calls`] the built-in calls, one arm per row of
//! `analyze/builtins.rs`; [`statements`] the statements. One rewrite per file:
//! [`conditions`] (varying `if` into masks and merges), [`loops`] (varying `while`
//! under a mask, with the cap), [`cse`].

mod calls;
pub mod conditions;
pub mod cse;
mod emitter;
pub mod loops;
mod operators;
mod statements;

use proc_macro2::TokenStream;
use quote::quote;

use crate::ast::Expr;
pub use emitter::{Emitter, Level, Val};

impl Emitter<'_> {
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
        let stmts = self.close();
        self.open();
        (
            quote!(#(#stmts)*),
            quote!(#rt::Shaded { ci: #ci.clone(), oi: #oi.clone() }),
        )
    }

    /// Lower a uniform constant (a parameter default) into statements and a value.
    pub fn constant(&mut self, e: &Expr) -> (TokenStream, TokenStream) {
        self.open();
        let v = self.expr(e);
        let stmts = self.close();
        let t = v.tokens;
        (quote!(#(#stmts)*), t)
    }
}
