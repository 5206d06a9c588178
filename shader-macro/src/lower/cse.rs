//! Common subexpression elimination: identical pure subexpressions are computed once.
//!
//! In affine arithmetic this tightens bounds as well as saving time: a recomputed
//! expression gets a fresh error symbol and loses its correlation with the first copy,
//! so `sin(s * 10.0) - sin(s * 10.0)` is not 0 unless both sides are one value.
//!
//! The lowering emits every compound expression as a `let` temporary; this cache maps
//! an expression's structural key (and the level it is computed at) to the temporary
//! that already holds it. Entries are scoped like Rust blocks, and dropped when a
//! variable they read is assigned.
//!
//! Before:
//! ```text
//! Ci = color(sin(s * 10.0) - sin(s * 10.0), 0.0, 0.0);
//! ```
//! After:
//! ```text
//! let __t0 = <S as Scalar>::mul_f32(&__g.s, 10.0f32);
//! let __t1 = <S as Scalar>::sin(&__t0);
//! let __t2 = (__t1.clone() - __t1.clone());
//! ```

use proc_macro2::Ident;

use crate::ast::{Expr, ExprKind, VarId};

struct Entry {
    key: String,
    ident: Ident,
    reads: Vec<VarId>,
}

/// The scoped cache of computed expressions.
#[derive(Default)]
pub struct Cse {
    scopes: Vec<Vec<Entry>>,
    /// Whether lookups may hit (off only for tests that show the code without CSE).
    pub enabled: bool,
}

impl Cse {
    /// An empty cache with one open scope.
    pub fn new() -> Self {
        Cse {
            scopes: vec![Vec::new()],
            enabled: true,
        }
    }

    /// The temporary holding `key`, if one is live.
    pub fn lookup(&self, key: &str) -> Option<Ident> {
        if !self.enabled {
            return None;
        }
        self.scopes
            .iter()
            .rev()
            .flatten()
            .find(|e| e.key == key)
            .map(|e| e.ident.clone())
    }

    /// Remember that `ident` holds `key`, which reads the variables `reads`.
    pub fn insert(&mut self, key: String, ident: Ident, reads: Vec<VarId>) {
        self.scopes
            .last_mut()
            .expect("a scope is open")
            .push(Entry { key, ident, reads });
    }

    /// Enter a block.
    pub fn push(&mut self) {
        self.scopes.push(Vec::new());
    }

    /// Leave a block: its temporaries go out of scope.
    pub fn pop(&mut self) {
        self.scopes.pop();
    }

    /// `var` was assigned: forget everything computed from it.
    pub fn invalidate(&mut self, var: VarId) {
        for s in &mut self.scopes {
            s.retain(|e| !e.reads.contains(&var));
        }
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use proc_macro2::Span;

    #[test]
    fn scoped_and_invalidated() {
        let mut c = Cse::new();
        let id = Ident::new("__t0", Span::call_site());
        c.insert("a".into(), id.clone(), vec![3]);
        c.push();
        assert_eq!(c.lookup("a"), Some(id.clone()));
        c.insert("b".into(), id.clone(), vec![]);
        c.pop();
        assert_eq!(c.lookup("b"), None);
        c.invalidate(3);
        assert_eq!(c.lookup("a"), None);
    }
}
