//! Expression typing: literals, names, operators, components and conditions.

use proc_macro2::Ident;

use super::{compound, Checker, Name, SourceRange};
use crate::analyze::builtins::{join, suggest};
use crate::ast::*;
use crate::report::Problem;

impl Checker<'_> {
    pub(super) fn expr(&mut self, e: &syn::Expr, pre: &mut Vec<Stmt>) -> Option<Expr> {
        use syn::Expr as E;
        let span = e.range();
        match e {
            E::Lit(l) => self.lit(&l.lit),
            E::Paren(p) => self.expr(&p.expr, pre),
            E::Group(g) => self.expr(&g.expr, pre),
            E::Path(p) => {
                let Some(id) = p.path.get_ident() else {
                    self.unsupported(
                        span,
                        "a path",
                        "use a plain name; the globals and built-ins need no prefix",
                    );
                    return None;
                };
                self.name(id)
            }
            E::Unary(u) => {
                let x = self.expr(&u.expr, pre)?;
                match u.op {
                    syn::UnOp::Neg(_) => {
                        if matches!(x.ty, Ty::Bool | Ty::Str) {
                            self.errors.report(
                                span,
                                Problem::TypeMismatch(format!("cannot negate a {}", x.ty.name())),
                            );
                            return None;
                        }
                        Some(self.node(x.ty, span, ExprKind::Unary(UnOp::Neg, Box::new(x))))
                    }
                    syn::UnOp::Not(_) => {
                        if x.ty != Ty::Bool {
                            self.errors
                                .report(u.expr.range(), Problem::NotACondition(x.ty.name()));
                            return None;
                        }
                        Some(self.node(Ty::Bool, span, ExprKind::Unary(UnOp::Not, Box::new(x))))
                    }
                    _ => {
                        self.unsupported(span, "a dereference", "values are used directly");
                        None
                    }
                }
            }
            E::Binary(b) => self.binary(b, pre),
            E::Call(c) => self.call(c, pre),
            E::Field(f) => {
                let base = self.expr(&f.base, pre)?;
                let c = self.component(&f.member, base.ty)?;
                Some(self.node(Ty::Float, span, ExprKind::Field(Box::new(base), c)))
            }
            E::If(i) => self.if_expr(i, pre),
            E::Block(b) if b.label.is_none() => self.block_expr(&b.block, pre),
            E::Assign(_) => {
                self.unsupported(
                    span,
                    "an assignment inside an expression",
                    "assign in its own statement: `x = ...;`",
                );
                None
            }
            E::Match(m) => {
                self.unsupported(
                    m.match_token.span,
                    "`match`",
                    "use `if` / `else if` / `else`",
                );
                None
            }
            E::Return(r) => {
                self.unsupported(r.return_token.span, "`return`", "assign `Ci` and `Oi` and let the body end; a helper returns its last expression");
                None
            }
            E::Closure(c) => {
                self.unsupported(
                    c.or1_token.span,
                    "a closure",
                    "define a helper `fn` at the top level of the `shader!` block",
                );
                None
            }
            E::Loop(l) => {
                self.unsupported(
                    l.loop_token.span,
                    "`loop`",
                    "use `while cond { ... }` or `for i in 0..n { ... }`",
                );
                None
            }
            E::Break(b) => {
                self.unsupported(
                    b.break_token.span,
                    "`break`",
                    "put the exit test in the `while` condition",
                );
                None
            }
            E::Continue(c) => {
                self.unsupported(
                    c.continue_token.span,
                    "`continue`",
                    "wrap the rest of the body in an `if`",
                );
                None
            }
            E::MethodCall(m) => {
                self.unsupported(
                    m.method.span(),
                    "a method call",
                    "call the built-in as a function: `normalize(v)`, `sin(x)`",
                );
                None
            }
            E::Macro(m) => {
                self.unsupported(m.range(), "a macro call", "call a built-in instead");
                None
            }
            E::Index(i) => {
                self.unsupported(
                    i.bracket_token.span.join(),
                    "indexing",
                    "use the components `.x .y .z` / `.r .g .b`",
                );
                None
            }
            E::Cast(c) => {
                self.unsupported(c.as_token.span, "`as`", "integers convert to floats by themselves; use `floor`/`round` for the other way");
                None
            }
            E::Reference(r) => {
                self.unsupported(
                    r.and_token.span,
                    "a reference",
                    "values are passed directly",
                );
                None
            }
            E::Range(_) => {
                self.unsupported(
                    span,
                    "a range outside a `for` loop",
                    "write `for i in 0..n { ... }`",
                );
                None
            }
            E::Tuple(_) | E::Array(_) | E::Struct(_) | E::Repeat(_) => {
                self.unsupported(
                    span,
                    "a compound value",
                    "use `color(r, g, b)` or `point(x, y, z)`",
                );
                None
            }
            E::ForLoop(_) | E::While(_) => {
                self.unsupported(
                    span,
                    "a loop used as a value",
                    "write the loop as a statement",
                );
                None
            }
            _ => {
                self.unsupported(
                    span,
                    "this Rust expression",
                    "see docs/LANGUAGE.md, section Statements and expressions",
                );
                None
            }
        }
    }

    fn lit(&mut self, l: &syn::Lit) -> Option<Expr> {
        let span = l.range();
        match l {
            syn::Lit::Float(f) => match f.base10_parse::<f32>() {
                Ok(x) if x.is_finite() && (f.suffix().is_empty() || f.suffix() == "f32") => {
                    Some(self.node(Ty::Float, span, ExprKind::Float(x)))
                }
                _ => {
                    self.errors.report(
                        span,
                        Problem::TypeMismatch("float literals are finite `f32`s".into()),
                    );
                    None
                }
            },
            syn::Lit::Int(i) => match i.base10_parse::<i64>() {
                Ok(x) if i.suffix().is_empty() || i.suffix() == "i32" => {
                    Some(self.node(Ty::Int, span, ExprKind::Int(x)))
                }
                Ok(x) if i.suffix() == "f32" => {
                    Some(self.node(Ty::Float, span, ExprKind::Float(x as f32)))
                }
                _ => {
                    self.errors.report(
                        span,
                        Problem::TypeMismatch("integer literals are `i32`".into()),
                    );
                    None
                }
            },
            syn::Lit::Bool(b) => Some(self.node(Ty::Bool, span, ExprKind::Bool(b.value))),
            syn::Lit::Str(s) => Some(self.node(Ty::Str, span, ExprKind::Str(s.value()))),
            _ => {
                self.unsupported(
                    span,
                    "this literal",
                    "use float, integer or boolean literals",
                );
                None
            }
        }
    }

    fn name(&mut self, id: &Ident) -> Option<Expr> {
        let name = id.to_string();
        let span = id.span();
        let found = self.lookup(&name);
        if self.constant && !matches!(found, Some(Name::Pi)) {
            self.errors.report(span, Problem::BadDefault);
            return None;
        }
        match found {
            Some(Name::Var(v)) => Some(self.node(self.vars[v].ty, span, ExprKind::Var(v))),
            Some(Name::Param(i)) => Some(self.node(self.params[i].ty, span, ExprKind::Param(i))),
            Some(Name::Global(g)) => Some(self.node(g.ty(), span, ExprKind::Global(g))),
            Some(Name::Pi) => {
                Some(self.node(Ty::Float, span, ExprKind::Float(std::f32::consts::PI)))
            }
            None => {
                if !self.stack.is_empty() {
                    self.errors.report(span, Problem::HelperScope(name));
                    return None;
                }
                let suggestion = suggest(&name, self.known_names().iter().map(|s| s.as_str()))
                    .map(str::to_string);
                self.errors
                    .report(span, Problem::UnknownName { name, suggestion });
                None
            }
        }
    }

    fn binary(&mut self, b: &syn::ExprBinary, pre: &mut Vec<Stmt>) -> Option<Expr> {
        use syn::BinOp as B;
        let span = b.range();
        let op_span = b.op.range();
        if compound(&b.op).is_some() {
            self.unsupported(
                op_span,
                "a compound assignment inside an expression",
                "write it as its own statement: `x += 1.0;`",
            );
            return None;
        }
        if let B::Rem(_) = b.op {
            self.unsupported(
                op_span,
                "`%`",
                "use `modulo(a, b)` (RenderMan's `mod`, a floor modulo)",
            );
            return None;
        }
        if matches!(
            b.op,
            B::BitAnd(_) | B::BitOr(_) | B::BitXor(_) | B::Shl(_) | B::Shr(_)
        ) {
            self.unsupported(
                op_span,
                "a bitwise operator",
                "use `&&`, `||`, `!` on conditions",
            );
            return None;
        }
        let l = self.expr(&b.left, pre);
        let r = self.expr(&b.right, pre);
        let (l, r) = (l?, r?);
        match b.op {
            B::Add(_) => self.arith(BinOp::Add, l, r, span),
            B::Sub(_) => self.arith(BinOp::Sub, l, r, span),
            B::Mul(_) => self.arith(BinOp::Mul, l, r, span),
            B::Div(_) => self.arith(BinOp::Div, l, r, span),
            B::And(_) | B::Or(_) => {
                for x in [&l, &r] {
                    if x.ty != Ty::Bool {
                        self.errors
                            .report(x.span, Problem::NotACondition(x.ty.name()));
                        return None;
                    }
                }
                let op = if matches!(b.op, B::And(_)) {
                    LogicOp::And
                } else {
                    LogicOp::Or
                };
                Some(self.node(
                    Ty::Bool,
                    span,
                    ExprKind::Logic(op, Box::new(l), Box::new(r)),
                ))
            }
            B::Lt(_) | B::Le(_) | B::Gt(_) | B::Ge(_) | B::Eq(_) | B::Ne(_) => {
                let op = match b.op {
                    B::Lt(_) => CmpOp::Lt,
                    B::Le(_) => CmpOp::Le,
                    B::Gt(_) => CmpOp::Gt,
                    B::Ge(_) => CmpOp::Ge,
                    B::Eq(_) => CmpOp::Eq,
                    _ => CmpOp::Ne,
                };
                let numeric = |t: Ty| matches!(t, Ty::Float | Ty::Int);
                let ok = (numeric(l.ty) && numeric(r.ty))
                    || (matches!(op, CmpOp::Eq | CmpOp::Ne)
                        && l.ty == Ty::Bool
                        && r.ty == Ty::Bool);
                if !ok {
                    self.errors.report(
                        op_span,
                        Problem::TypeMismatch(format!(
                            "cannot compare a {} with a {}",
                            l.ty.name(),
                            r.ty.name()
                        )),
                    );
                    return None;
                }
                let (l, r) = if l.ty != r.ty && l.ty != Ty::Bool {
                    (self.convert(l, Ty::Float), self.convert(r, Ty::Float))
                } else {
                    (l, r)
                };
                Some(self.node(
                    Ty::Bool,
                    op_span,
                    ExprKind::Cmp(op, Box::new(l), Box::new(r)),
                ))
            }
            _ => {
                self.unsupported(op_span, "this operator", "use + - * / < <= > >= && || !");
                None
            }
        }
    }

    pub(super) fn arith(&mut self, op: BinOp, l: Expr, r: Expr, span: Range) -> Option<Expr> {
        let bad = |t: Ty| matches!(t, Ty::Bool | Ty::Str | Ty::Void);
        if bad(l.ty) || bad(r.ty) {
            let t = if bad(l.ty) { l.ty } else { r.ty };
            self.errors.report(
                span,
                Problem::TypeMismatch(format!("cannot do arithmetic on a {}", t.name())),
            );
            return None;
        }
        let Some(ty) = join(l.ty, r.ty) else {
            self.errors.report(
                span,
                Problem::TypeMismatch(format!(
                    "cannot combine a {} and a {}",
                    l.ty.name(),
                    r.ty.name()
                )),
            );
            return None;
        };
        // A float scales a colour or point: keep it a float for `*` and `/`.
        let scale = matches!(op, BinOp::Mul | BinOp::Div) && ty != Ty::Float && ty != Ty::Int;
        let (l, r) = if scale {
            let l = if matches!(l.ty, Ty::Int) {
                self.convert(l, Ty::Float)
            } else {
                l
            };
            let r = if matches!(r.ty, Ty::Int) {
                self.convert(r, Ty::Float)
            } else {
                r
            };
            (l, r)
        } else {
            (self.convert(l, ty), self.convert(r, ty))
        };
        Some(self.node(ty, span, ExprKind::Binary(op, Box::new(l), Box::new(r))))
    }

    pub(super) fn component(&mut self, m: &syn::Member, ty: Ty) -> Option<u8> {
        let name = match m {
            syn::Member::Named(i) => i.to_string(),
            syn::Member::Unnamed(i) => i.index.to_string(),
        };
        let c = match (ty, name.as_str()) {
            (Ty::Vec3, "x") | (Ty::Color, "r") => Some(0),
            (Ty::Vec3, "y") | (Ty::Color, "g") => Some(1),
            (Ty::Vec3, "z") | (Ty::Color, "b") => Some(2),
            _ => None,
        };
        if c.is_none() {
            self.errors.report(
                m.range(),
                Problem::BadField {
                    field: name,
                    ty: ty.name(),
                },
            );
        }
        c
    }

    pub(super) fn cond(&mut self, e: &syn::Expr, pre: &mut Vec<Stmt>) -> Option<Expr> {
        let c = self.expr(e, pre)?;
        if c.ty != Ty::Bool {
            self.errors
                .report(e.range(), Problem::NotACondition(c.ty.name()));
            return None;
        }
        Some(c)
    }
}
