//! The IR: what the parser produces ([`Input`], [`SurfaceDef`], [`HelperDef`]) and what
//! the checker produces from it ([`Shader`], [`Block`], [`Stmt`], [`Expr`]).
//!
//! Bodies are parsed as `syn` statements first (so the user's spans are kept) and the
//! checker turns them into the typed tree below. Every typed node keeps its span and a
//! [`NodeId`], the index the analyses use for their per-node facts.

use proc_macro2::{Ident, Span};

/// Everything inside one `shader! { ... }`.
pub struct Input {
    /// The items in source order.
    pub items: Vec<Item>,
}

/// A top-level item.
pub enum Item {
    /// `[pub] surface name(params) { body }`.
    Surface(SurfaceDef),
    /// `fn name(params) -> T { body }`.
    Helper(HelperDef),
}

/// Which derivative carrier the derivative cone is computed on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DerivKind {
    /// RenderMan's divided differences (`Deriv<S>`), the paper's choice; the default.
    Deriv,
    /// Automatic differentiation (`Grad<S>`): `#[derivatives(grad)]`.
    Grad,
}

/// A parsed surface header plus its (still untyped) body.
pub struct SurfaceDef {
    /// Doc comments, passed through to the generated struct.
    pub docs: Vec<syn::Attribute>,
    /// `pub` or nothing.
    pub vis: syn::Visibility,
    /// The surface name as written (`screen`).
    pub name: Ident,
    /// The parameters.
    pub params: Vec<ParamDef>,
    /// The body.
    pub body: syn::Block,
    /// `#[derivatives(...)]`.
    pub deriv: DerivKind,
}

/// One surface parameter `name: TYPE = DEFAULT`.
pub struct ParamDef {
    /// The name as written (kept as the struct field name).
    pub name: Ident,
    /// Its type.
    pub ty: Ty,
    /// The span of the type, for errors.
    pub ty_span: Span,
    /// The default value (a uniform constant expression).
    pub default: syn::Expr,
}

/// A helper function, inlined at every call.
pub struct HelperDef {
    /// The name.
    pub name: Ident,
    /// Parameters with their types.
    pub params: Vec<(Ident, Ty)>,
    /// The result type ([`Ty::Void`] for none).
    pub ret: Ty,
    /// The body; its tail expression is the result.
    pub body: syn::Block,
}

/// A shading-language type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Ty {
    /// `float` (`f32` in headers).
    Float,
    /// `i32`: parameters and `for` indices.
    Int,
    /// A condition; varying ones are masks in `[0, 1]`.
    Bool,
    /// `color` (`Color`).
    Color,
    /// `point`, `vector` and `normal` (`Point`, `Vector`, `Normal`): one `Vec3`.
    Vec3,
    /// A string literal (spline basis names).
    Str,
    /// No value.
    Void,
}

impl Ty {
    /// The RenderMan name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Ty::Float => "float",
            Ty::Int => "integer",
            Ty::Bool => "condition",
            Ty::Color => "colour",
            Ty::Vec3 => "point",
            Ty::Str => "string",
            Ty::Void => "nothing",
        }
    }
}

/// The first and last token of a piece of source: errors underline the whole range
/// (`syn::Error::new_spanned` does the same; `Span::join` is nightly-only).
#[derive(Clone, Copy, Debug)]
pub struct Range {
    /// The first token.
    pub start: Span,
    /// The last token.
    pub end: Span,
}

impl Range {
    /// The range of some tokens.
    pub fn of(t: &impl quote::ToTokens) -> Range {
        let mut it = t.to_token_stream().into_iter();
        let start = it.next().map_or_else(Span::call_site, |t| t.span());
        let end = it.last().map_or(start, |t| t.span());
        Range { start, end }
    }
}

impl From<Span> for Range {
    fn from(s: Span) -> Range {
        Range { start: s, end: s }
    }
}

/// A position in the typed tree (index into the analyses' tables).
pub type NodeId = usize;
/// A variable (locals, helper locals, `Ci`, `Oi`, a writable `N`, loop indices).
pub type VarId = usize;

/// What a variable is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarKind {
    /// A `let` in the body or in an inlined helper.
    Local,
    /// `Ci` or `Oi`.
    Output,
    /// `N` when the body assigns it (initialized from the global).
    Normal,
    /// The index of a `for` loop.
    Index,
    /// A temporary the checker introduced (an `if` expression's value).
    Temp,
}

/// A variable's facts known after checking.
#[derive(Clone, Debug)]
pub struct Var {
    /// The Rust identifier it is emitted as (unique in the shader).
    pub ident: Ident,
    /// The name the user wrote (for messages).
    pub name: String,
    /// Its type.
    pub ty: Ty,
    /// Declared `let x: Uniform<..>`: may never become varying.
    pub uniform_decl: bool,
    /// `let mut`.
    pub mutable: bool,
}

/// The implicit RenderMan globals a shader reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[allow(missing_docs)]
pub enum Global {
    P,
    N,
    Ng,
    I,
    E,
    S,
    T,
    U,
    V,
    Du,
    Dv,
    DPdu,
    DPdv,
    Cs,
    Os,
    L,
    Cl,
}

impl Global {
    /// Every global, in the runtime's bit order.
    pub const ALL: [Global; 17] = [
        Global::P,
        Global::N,
        Global::Ng,
        Global::I,
        Global::E,
        Global::S,
        Global::T,
        Global::U,
        Global::V,
        Global::Du,
        Global::Dv,
        Global::DPdu,
        Global::DPdv,
        Global::Cs,
        Global::Os,
        Global::L,
        Global::Cl,
    ];

    /// The name in shader bodies.
    pub fn name(self) -> &'static str {
        match self {
            Global::P => "P",
            Global::N => "N",
            Global::Ng => "Ng",
            Global::I => "I",
            Global::E => "E",
            Global::S => "s",
            Global::T => "t",
            Global::U => "u",
            Global::V => "v",
            Global::Du => "du",
            Global::Dv => "dv",
            Global::DPdu => "dPdu",
            Global::DPdv => "dPdv",
            Global::Cs => "Cs",
            Global::Os => "Os",
            Global::L => "L",
            Global::Cl => "Cl",
        }
    }

    /// The field of the runtime's `Globals<S>` and the constant of `GlobalSet`.
    pub fn field(self) -> &'static str {
        match self {
            Global::P => "p",
            Global::N => "n",
            Global::Ng => "ng",
            Global::I => "i",
            Global::E => "e",
            Global::S => "s",
            Global::T => "t",
            Global::U => "u",
            Global::V => "v",
            Global::Du => "du",
            Global::Dv => "dv",
            Global::DPdu => "dpdu",
            Global::DPdv => "dpdv",
            Global::Cs => "cs",
            Global::Os => "os",
            Global::L => "l",
            Global::Cl => "cl",
        }
    }

    /// The global named `name`, if any.
    pub fn from_name(name: &str) -> Option<Global> {
        Global::ALL.iter().copied().find(|g| g.name() == name)
    }

    /// Its type.
    pub fn ty(self) -> Ty {
        match self {
            Global::P | Global::N | Global::Ng | Global::I | Global::E => Ty::Vec3,
            Global::DPdu | Global::DPdv | Global::L => Ty::Vec3,
            Global::Cs | Global::Os | Global::Cl => Ty::Color,
            _ => Ty::Float,
        }
    }
}

/// Unary operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum UnOp {
    /// `-x`.
    Neg,
    /// `!c`.
    Not,
}

/// Arithmetic operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
}

/// Comparisons.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum CmpOp {
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
}

/// `&&` and `||`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum LogicOp {
    And,
    Or,
}

/// A typed expression.
#[derive(Clone, Debug)]
pub struct Expr {
    /// Its index in the analyses' tables.
    pub id: NodeId,
    /// Its type.
    pub ty: Ty,
    /// The user's tokens it came from.
    pub span: Range,
    /// What it is.
    pub kind: ExprKind,
}

/// The expression forms (statements and `if` expressions were hoisted out by the checker).
#[derive(Clone, Debug)]
pub enum ExprKind {
    /// A float literal or `PI`.
    Float(f32),
    /// An integer literal.
    Int(i64),
    /// `true` / `false`.
    Bool(bool),
    /// A string literal.
    Str(String),
    /// A variable.
    Var(VarId),
    /// The surface parameter with this index.
    Param(usize),
    /// A RenderMan global.
    Global(Global),
    /// `-x`, `!c`.
    Unary(UnOp, Box<Expr>),
    /// `a + b` etc.
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `a < b` etc.
    Cmp(CmpOp, Box<Expr>, Box<Expr>),
    /// `a && b`, `a || b`.
    Logic(LogicOp, Box<Expr>, Box<Expr>),
    /// `.x .y .z` / `.r .g .b`: the component index.
    Field(Box<Expr>, u8),
    /// A built-in call.
    Call(crate::builtin::Builtin, Vec<Expr>),
    /// A conversion to `ty` (integer to float, float to colour or point).
    Convert(Box<Expr>),
}

impl Expr {
    /// The direct sub-expressions.
    pub fn children(&self) -> Vec<&Expr> {
        match &self.kind {
            ExprKind::Unary(_, a) | ExprKind::Field(a, _) | ExprKind::Convert(a) => vec![a],
            ExprKind::Binary(_, a, b) | ExprKind::Cmp(_, a, b) | ExprKind::Logic(_, a, b) => {
                vec![a, b]
            }
            ExprKind::Call(_, args) => args.iter().collect(),
            _ => Vec::new(),
        }
    }

    /// Every node of this expression, itself first.
    pub fn walk(&self, f: &mut dyn FnMut(&Expr)) {
        f(self);
        for c in self.children() {
            c.walk(f);
        }
    }
}

/// A typed statement.
#[derive(Clone, Debug)]
pub enum Stmt {
    /// `let [mut] x = init;`
    Let {
        /// The variable.
        var: VarId,
        /// Its initial value.
        init: Expr,
    },
    /// `x = value;`, `x.r = value;` (compound assignment is desugared).
    Assign {
        /// The variable.
        var: VarId,
        /// A component, for `x.y = ...`.
        field: Option<u8>,
        /// The new value (already of the variable's, or the component's, type).
        value: Expr,
        /// The assignment's tokens.
        span: Range,
    },
    /// `if cond { then } else { els }` (a missing else is empty).
    If {
        /// The condition (type `Bool`).
        cond: Expr,
        /// Taken where it holds.
        then: Block,
        /// Taken elsewhere.
        els: Block,
        /// The `if` keyword.
        span: Span,
    },
    /// `for var in lo..hi { body }` with uniform integer bounds.
    For {
        /// The index.
        var: VarId,
        /// First index.
        lo: Expr,
        /// One past the last.
        hi: Expr,
        /// The body.
        body: Block,
    },
    /// `while cond { body }`; `pre` recomputes what the condition needs.
    While {
        /// Statements hoisted out of the condition (inlined helpers), run before each test.
        pre: Vec<Stmt>,
        /// The condition.
        cond: Expr,
        /// The body.
        body: Block,
        /// The `while` keyword.
        span: Span,
    },
}

/// A typed block.
#[derive(Clone, Debug, Default)]
pub struct Block {
    /// The statements in order.
    pub stmts: Vec<Stmt>,
}

impl Block {
    /// Every variable assigned (not declared) anywhere inside, in first-seen order.
    pub fn assigned_vars(&self) -> Vec<VarId> {
        let mut out = Vec::new();
        let mut declared = Vec::new();
        collect_assigned(&self.stmts, &mut out, &mut declared);
        out.retain(|v| !declared.contains(v));
        out
    }
}

fn collect_assigned(stmts: &[Stmt], out: &mut Vec<VarId>, declared: &mut Vec<VarId>) {
    for s in stmts {
        match s {
            Stmt::Let { var, .. } => declared.push(*var),
            Stmt::Assign { var, .. } => {
                if !out.contains(var) {
                    out.push(*var)
                }
            }
            Stmt::If { then, els, .. } => {
                collect_assigned(&then.stmts, out, declared);
                collect_assigned(&els.stmts, out, declared);
            }
            Stmt::For { var, body, .. } => {
                declared.push(*var);
                collect_assigned(&body.stmts, out, declared);
            }
            Stmt::While { pre, body, .. } => {
                collect_assigned(pre, out, declared);
                collect_assigned(&body.stmts, out, declared);
            }
        }
    }
}

/// One checked surface, ready for the analyses.
pub struct Shader {
    /// The surface name as written.
    pub name: Ident,
    /// The struct name (CamelCase).
    pub struct_name: Ident,
    /// Doc comments.
    pub docs: Vec<syn::Attribute>,
    /// Visibility of the struct.
    pub vis: syn::Visibility,
    /// Parameters (types and defaults).
    pub params: Vec<ParamDef>,
    /// The parameters' defaults, checked (uniform constants).
    pub defaults: Vec<Expr>,
    /// Every variable.
    pub vars: Vec<Var>,
    /// The body, starting with the `let`s of `Ci`, `Oi` (and `N` if written).
    pub body: Block,
    /// `Ci`.
    pub ci: VarId,
    /// `Oi`.
    pub oi: VarId,
    /// How many expression nodes there are (the size of per-node tables).
    pub nodes: usize,
    /// The derivative carrier.
    pub deriv: DerivKind,
}
