//! Statements: `let`, assignments, and the uniform forms of `if` and `for`; varying
//! `if`s are [`super::conditions`]' and every `while` is [`super::loops`]'.

use proc_macro2::TokenStream;
use quote::quote;

use super::emitter::{field_ident, owned};
use super::{Emitter, Level};
use crate::ast::*;

impl Emitter<'_> {
    /// Lower statements into the current block.
    pub fn stmts(&mut self, stmts: &[Stmt]) {
        for s in stmts {
            self.stmt(s);
        }
    }

    /// Lower statements into a new block (and CSE scope); returns its statements.
    pub fn block(&mut self, stmts: &[Stmt]) -> TokenStream {
        self.cse.push();
        self.open();
        self.stmts(stmts);
        let body = self.close();
        self.cse.pop();
        quote!(#(#body)*)
    }

    /// Lower one statement into the current block.
    fn stmt(&mut self, s: &Stmt) {
        match s {
            Stmt::Let { var, init } => {
                let lv = self.var_level(*var);
                let v = self.expr_at(init, lv);
                let id = &self.a.shader.vars[*var].ident;
                let x = owned(&v);
                self.emit(quote!(let mut #id = #x;));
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
                        self.emit(quote!(#id.#f = #x;));
                    }
                    None => self.emit(quote!(#id = #x;)),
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
                        self.emit(quote!(if #c { #t }));
                    } else {
                        self.emit(quote!(if #c { #t } else { #e }));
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
                self.emit(quote!(for #id in (#lo)..(#hi) { #b }));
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
}
