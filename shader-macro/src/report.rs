//! The error collector and the catalogue of messages.
//!
//! Every problem the macro can report is a [`Problem`]: a lowercase message naming the
//! construct and a `hint:` saying what to write instead. [`Errors`] gathers all the
//! independent problems of one stage so that the user sees them together.

use proc_macro2::Ident;

use crate::ast::Range;

/// Everything the macro can complain about.
#[derive(Clone, Debug, PartialEq)]
pub enum Problem {
    /// A Rust construct outside the language (`match`, `return`, closures, `loop`, ...).
    Unsupported {
        /// What it is (`match`, `a closure`, ...).
        what: &'static str,
        /// What to write instead.
        instead: &'static str,
    },
    /// An identifier that is no variable, parameter or global.
    UnknownName {
        /// The name.
        name: String,
        /// A close known name.
        suggestion: Option<String>,
    },
    /// A name a helper cannot see (a caller's local or a surface parameter).
    HelperScope(String),
    /// A call of something that is no built-in or helper.
    UnknownFunction {
        /// The name.
        name: String,
        /// A close known name.
        suggestion: Option<String>,
    },
    /// Wrong arity or argument type of a call.
    BadCall(String),
    /// Operands that do not mix, or a value where another type is expected.
    TypeMismatch(String),
    /// Assigning a value of the wrong type.
    AssignType {
        /// The variable.
        name: String,
        /// Its type.
        want: &'static str,
        /// The value's type.
        have: &'static str,
    },
    /// Writing a read-only global.
    ReadOnlyGlobal(String),
    /// Writing a parameter.
    ReadOnlyParam(String),
    /// Writing an immutable `let`.
    Immutable(String),
    /// A varying value stored into a `Uniform<..>` variable.
    VaryingIntoUniform(String),
    /// `==` / `!=` on varying floats.
    VaryingEquality,
    /// A `for` loop whose bounds are varying.
    VaryingForBounds,
    /// A uniform argument of a built-in that must be uniform.
    VaryingArgument {
        /// The built-in.
        func: &'static str,
        /// Which argument (1-based).
        index: usize,
    },
    /// `Du` (and friends) of a uniform expression: always 0.
    UniformDerivative(&'static str),
    /// A derivative inside a derivative's argument.
    NestedDerivative(&'static str),
    /// A parameter without `= default`.
    MissingDefault(String),
    /// A parameter type outside the language.
    BadParamType(String),
    /// Two parameters with one name.
    DuplicateParam(String),
    /// A parameter default that is not a uniform constant.
    BadDefault,
    /// A surface inside a surface.
    NestedSurface,
    /// A helper calling itself.
    Recursion(String),
    /// `let` without a value.
    LetWithoutValue(String),
    /// A statement that computes a value and drops it.
    UselessStatement,
    /// An unknown attribute on a surface.
    BadAttribute,
    /// A helper whose body does not end in a value.
    MissingResult(String),
    /// A condition that is not a comparison or a boolean.
    NotACondition(&'static str),
    /// A `for` loop over something other than `lo..hi`.
    BadForRange,
    /// A field that does not exist.
    BadField {
        /// The field.
        field: String,
        /// The value's type.
        ty: &'static str,
    },
    /// An item other than `surface` or `fn`.
    BadItem,
    /// A state the analyses rule out, met by the lowering: a bug in the macro, so no
    /// input shows it (the one variant without a trybuild case).
    Internal(&'static str),
}

impl Problem {
    /// The message and the hint.
    pub fn render(&self) -> (String, String) {
        use Problem::*;
        match self {
            Unsupported { what, instead } => {
                (format!("{what} is not part of the shading language"), (*instead).to_string())
            }
            UnknownName { name, suggestion } => (
                format!("unknown variable or global `{name}`"),
                match suggestion {
                    Some(s) => format!("did you mean `{s}`?"),
                    None => "declare it with `let` first; the globals are P N Ng I E s t u v du dv dPdu dPdv Cs Os L Cl, and Ci Oi".into(),
                },
            ),
            HelperScope(name) => (
                format!("unknown variable or global `{name}` in a helper"),
                format!("helpers see only their own parameters and the globals: pass `{name}` as an argument"),
            ),
            UnknownFunction { name, suggestion } => (
                format!("unknown function `{name}`"),
                match suggestion {
                    Some(s) => format!("did you mean `{s}`?"),
                    None => "call a built-in (sin, mix, normalize, diffuse, ...) or define a helper `fn` in the same `shader!`".into(),
                },
            ),
            BadCall(m) => (m.clone(), "see the signatures in docs/LANGUAGE.md, section Built-ins".into()),
            TypeMismatch(m) => (m.clone(), "convert explicitly: `color(x)`, `point(x)`, or use a component such as `.x` or `.r`".into()),
            AssignType { name, want, have } => (
                format!("cannot assign a {have} to `{name}`, which is a {want}"),
                match (*want, *have) {
                    ("float", "colour") | ("float", "point") => "take a component (`.r`, `.x`) or a function of it such as `length(..)`".into(),
                    _ => format!("declare a new variable for the {have}: `let name = ...;`"),
                },
            ),
            ReadOnlyGlobal(g) => (
                format!("the global `{g}` is read-only"),
                format!("copy it into a variable first: `let mut my_{} = {g};` (only `Ci`, `Oi` and `N` may be written)", g.to_lowercase()),
            ),
            ReadOnlyParam(p) => (
                format!("the parameter `{p}` is read-only"),
                format!("copy it into a variable first: `let mut {p}2 = {p};`"),
            ),
            Immutable(v) => (
                format!("cannot assign twice to the immutable variable `{v}`"),
                format!("declare it with `let mut {v} = ...;`"),
            ),
            VaryingIntoUniform(v) => (
                format!("cannot store a varying value in `{v}`, which must stay uniform"),
                "`Uniform<..>` and `i32` variables are uniform: drop the annotation (a plain `let` may vary), or compute the value from parameters and constants only".into(),
            ),
            VaryingEquality => (
                "`==` and `!=` on varying values are not supported".into(),
                "a varying value is a range: compare with `<`, `<=`, `>` or `>=`, e.g. `abs(a - b) < 1e-4`".into(),
            ),
            VaryingForBounds => (
                "the bounds of a `for` loop must be uniform integers".into(),
                "use an `i32` parameter or literal; for a loop that depends on varying values write `while cond { ... }`".into(),
            ),
            VaryingArgument { func, index } => (
                format!("argument {index} of `{func}` must be uniform"),
                "pass a parameter or a constant".into(),
            ),
            UniformDerivative(f) => (
                format!("`{f}` of a uniform expression is always zero"),
                "differentiate something that varies over the surface (s, t, P, ...), or write `0.0`".into(),
            ),
            NestedDerivative(f) => (
                format!("`{f}` of a value that is itself a derivative is not supported"),
                "derivatives are one level deep (divided differences of the surface globals); differentiate the original expression".into(),
            ),
            MissingDefault(p) => (
                format!("the parameter `{p}` has no default value"),
                format!("every parameter needs one, e.g. `{p}: f32 = 1.0`"),
            ),
            BadParamType(t) => (
                format!("`{t}` is not a shader parameter type"),
                "use one of f32, Color, Point, Vector, Normal, i32, bool".into(),
            ),
            DuplicateParam(p) => (
                format!("the parameter `{p}` is declared twice"),
                "rename one of them".into(),
            ),
            BadDefault => (
                "a parameter default must be a constant".into(),
                "use literals, `PI`, constructors such as `color(1.0, 1.0, 1.0)` and built-ins of them".into(),
            ),
            NestedSurface => (
                "a surface cannot be declared inside another surface".into(),
                "move it to the top level of the `shader!` block".into(),
            ),
            Recursion(f) => (
                format!("the helper `{f}` calls itself"),
                "helpers are inlined and cannot recurse; write the repetition as a `for` loop".into(),
            ),
            LetWithoutValue(v) => (
                format!("`let {v}` needs an initial value"),
                format!("write `let mut {v} = 0.0;` (or a colour/point)"),
            ),
            UselessStatement => (
                "this statement computes a value and drops it".into(),
                "assign it: `let x = ...;` or `Ci = ...;`".into(),
            ),
            BadAttribute => (
                "unknown attribute on a surface".into(),
                "only doc comments and `#[derivatives(deriv)]` / `#[derivatives(grad)]` are allowed".into(),
            ),
            MissingResult(f) => (
                format!("the helper `{f}` must end with the value it returns"),
                "end the body with an expression without `;`".into(),
            ),
            NotACondition(t) => (
                format!("expected a condition, found a {t}"),
                "compare it: `x > 0.0`".into(),
            ),
            BadForRange => (
                "a `for` loop must run over `lo..hi`".into(),
                "write `for i in 0..n { ... }` with integer bounds".into(),
            ),
            BadField { field, ty } => (
                format!("a {ty} has no field `{field}`"),
                "points have `.x .y .z`, colours `.r .g .b`".into(),
            ),
            BadItem => (
                "expected `surface` or `fn`".into(),
                "write `[pub] surface name(param: f32 = 1.0, ...) { ... }` or a helper `fn name(x: f32) -> f32 { ... }`".into(),
            ),
            Internal(what) => (
                format!("internal error: {what}"),
                "this is a bug in `shader!`, not in the shader: please report it with the shader's source".into(),
            ),
        }
    }

    /// The compile error at `span` (a token or a range of tokens).
    pub fn at(&self, span: impl Into<Range>) -> syn::Error {
        let (msg, hint) = self.render();
        let r = span.into();
        let (a, b) = (Ident::new("a", r.start), Ident::new("b", r.end));
        syn::Error::new_spanned(quote::quote!(#a #b), format!("{msg}\nhint: {hint}"))
    }
}

/// Collects the independent errors of one stage.
#[derive(Default)]
#[must_use = "errors must be reported with `finish`"]
pub struct Errors {
    list: Vec<syn::Error>,
}

impl Errors {
    /// No errors yet.
    pub fn new() -> Self {
        Errors::default()
    }

    /// Record a problem at a span.
    pub fn report(&mut self, span: impl Into<Range>, p: Problem) {
        self.list.push(p.at(span));
    }

    /// Record a ready error (from `syn`).
    pub fn push(&mut self, e: syn::Error) {
        self.list.push(e);
    }

    /// Whether nothing was reported.
    pub fn is_empty(&self) -> bool {
        self.list.is_empty()
    }

    /// Move every error of `other` into this one.
    pub fn extend(&mut self, other: Errors) {
        self.list.extend(other.list);
    }

    /// `Ok` if nothing was reported, else all errors combined into one.
    pub fn finish(self) -> syn::Result<()> {
        let mut it = self.list.into_iter();
        match it.next() {
            None => Ok(()),
            Some(mut first) => {
                for e in it {
                    first.combine(e);
                }
                Err(first)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proc_macro2::Span;

    #[test]
    fn every_message_is_lowercase_with_a_hint() {
        let p = Problem::Unsupported {
            what: "`match`",
            instead: "use `if`",
        };
        let (m, h) = p.render();
        assert!(m.starts_with('`') || m.chars().next().unwrap().is_lowercase());
        assert!(!h.is_empty());
        let e = p.at(Span::call_site()).to_string();
        assert!(e.contains("\nhint: use `if`"), "{e}");
    }

    /// The variant's name; exhaustive, so a new variant must be named here (and then
    /// given a case in [`ui_cases`]).
    fn variant(p: &Problem) -> &'static str {
        use Problem::*;
        match p {
            Unsupported { .. } => "Unsupported",
            UnknownName { .. } => "UnknownName",
            HelperScope(_) => "HelperScope",
            UnknownFunction { .. } => "UnknownFunction",
            BadCall(_) => "BadCall",
            TypeMismatch(_) => "TypeMismatch",
            AssignType { .. } => "AssignType",
            ReadOnlyGlobal(_) => "ReadOnlyGlobal",
            ReadOnlyParam(_) => "ReadOnlyParam",
            Immutable(_) => "Immutable",
            VaryingIntoUniform(_) => "VaryingIntoUniform",
            VaryingEquality => "VaryingEquality",
            VaryingForBounds => "VaryingForBounds",
            VaryingArgument { .. } => "VaryingArgument",
            UniformDerivative(_) => "UniformDerivative",
            NestedDerivative(_) => "NestedDerivative",
            MissingDefault(_) => "MissingDefault",
            BadParamType(_) => "BadParamType",
            DuplicateParam(_) => "DuplicateParam",
            BadDefault => "BadDefault",
            NestedSurface => "NestedSurface",
            Recursion(_) => "Recursion",
            LetWithoutValue(_) => "LetWithoutValue",
            UselessStatement => "UselessStatement",
            BadAttribute => "BadAttribute",
            MissingResult(_) => "MissingResult",
            NotACondition(_) => "NotACondition",
            BadForRange => "BadForRange",
            BadField { .. } => "BadField",
            BadItem => "BadItem",
            Internal(_) => "Internal",
        }
    }

    /// One trybuild case per entry of the catalogue (a path under the repository
    /// root, without `.rs`), with the problem exactly as that case reports it.
    fn ui_cases() -> Vec<(Problem, &'static str)> {
        use Problem::*;
        let s = String::from;
        vec![
            (
                Unsupported {
                    what: "`match`",
                    instead: "use `if` / `else if` / `else`",
                },
                "tests/ui/syntax/match",
            ),
            (
                UnknownName {
                    name: s("dPdw"),
                    suggestion: Some(s("dPdu")),
                },
                "tests/ui/names/unknown_global",
            ),
            (HelperScope(s("k")), "tests/ui/names/helper_sees_no_locals"),
            (
                UnknownFunction {
                    name: s("normalise"),
                    suggestion: Some(s("normalize")),
                },
                "tests/ui/names/unknown_function",
            ),
            (
                BadCall(s("`mix` takes 3 arguments, found 2")),
                "tests/ui/types/wrong_arity",
            ),
            (
                TypeMismatch(s("cannot combine a colour and a point")),
                "tests/ui/types/colour_plus_point",
            ),
            (
                AssignType {
                    name: s("x"),
                    want: "float",
                    have: "colour",
                },
                "tests/ui/types/colour_to_float",
            ),
            (ReadOnlyGlobal(s("s")), "tests/ui/assign/read_only_global"),
            (ReadOnlyParam(s("Kd")), "tests/ui/assign/read_only_param"),
            (Immutable(s("x")), "tests/ui/assign/immutable_let"),
            (
                VaryingIntoUniform(s("k")),
                "tests/ui/assign/varying_into_uniform",
            ),
            (VaryingEquality, "tests/ui/uniformity/varying_equality"),
            (VaryingForBounds, "tests/ui/uniformity/varying_for_bounds"),
            (
                VaryingArgument {
                    func: "specular",
                    index: 3,
                },
                "tests/ui/uniformity/varying_roughness",
            ),
            (
                UniformDerivative("Du"),
                "tests/ui/derivatives/uniform_derivative",
            ),
            (
                NestedDerivative("Du"),
                "tests/ui/derivatives/nested_derivative",
            ),
            (MissingDefault(s("Kd")), "tests/ui/params/missing_default"),
            (BadParamType(s("f64")), "tests/ui/params/bad_type"),
            (DuplicateParam(s("Kd")), "tests/ui/params/duplicate"),
            (BadDefault, "tests/ui/params/non_constant_default"),
            (NestedSurface, "tests/ui/items/nested_surface"),
            (Recursion(s("fib")), "tests/ui/items/recursion"),
            (LetWithoutValue(s("x")), "tests/ui/items/let_without_value"),
            (UselessStatement, "tests/ui/items/useless_statement"),
            (BadAttribute, "tests/ui/items/bad_attribute"),
            (
                MissingResult(s("half")),
                "tests/ui/items/helper_without_result",
            ),
            (NotACondition("float"), "tests/ui/types/not_a_condition"),
            (BadForRange, "tests/ui/syntax/for_without_range"),
            (
                BadField {
                    field: s("x"),
                    ty: "colour",
                },
                "tests/ui/types/bad_field",
            ),
            (BadItem, "tests/ui/items/not_a_surface"),
        ]
    }

    /// Every variant of [`Problem`] (read from this file's source) has a trybuild
    /// case whose expected output shows its message and hint. Reads the cases of the
    /// facade (`tests/ui/` at the repository root), so it runs in the workspace.
    #[test]
    fn every_problem_has_a_ui_case() {
        let src = include_str!("report.rs");
        let start = src.find("pub enum Problem {").expect("the enum");
        let body = &src[start..];
        let body = &body[..body.find("\n}\n").expect("the end of the enum")];
        let variants: Vec<&str> = body
            .lines()
            .filter_map(|l| l.strip_prefix("    "))
            .filter(|l| l.starts_with(|c: char| c.is_ascii_uppercase()))
            .map(|l| {
                l.split(|c: char| !c.is_ascii_alphanumeric())
                    .next()
                    .unwrap()
            })
            .collect();
        assert!(variants.len() >= 30, "{variants:?}");
        let cases = ui_cases();
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
        // No input reaches an internal error (that would be the bug it reports).
        for v in variants.iter().filter(|v| **v != "Internal") {
            assert!(
                cases.iter().any(|(p, _)| variant(p) == *v),
                "`Problem::{v}` has no trybuild case: add one under tests/ui/ and to ui_cases"
            );
        }
        // The language reference documents every entry, under its own heading.
        let docs = std::fs::read_to_string(format!("{root}/docs/LANGUAGE.md")).unwrap();
        for v in &variants {
            assert!(
                docs.contains(&format!("\n### `{v}`: ")),
                "docs/LANGUAGE.md has no section `### `{v}`: ...` in its catalogue of errors"
            );
        }
        for (p, case) in &cases {
            let (msg, hint) = p.render();
            let path = format!("{root}/{case}.stderr");
            let stderr = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
            let want = format!("error: {msg}\n       hint: {hint}\n");
            assert!(
                stderr.contains(&want),
                "{path} does not show `{}`:\n{want}",
                variant(p)
            );
            assert!(std::path::Path::new(&format!("{root}/{case}.rs")).is_file());
        }
    }

    #[test]
    fn errors_combine() {
        let mut e = Errors::new();
        assert!(e.is_empty());
        e.report(Span::call_site(), Problem::VaryingEquality);
        e.report(Span::call_site(), Problem::BadAttribute);
        let err = e.finish().unwrap_err();
        assert_eq!(err.into_iter().count(), 2);
    }
}
