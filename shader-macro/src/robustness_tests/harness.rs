//! What every robustness test shares: token-tree edits, the stdlib's shaders
//! lexed from their sources, and the checks on an expansion (the random source
//! is `test_rng`'s SplitMix64).

use std::panic::{catch_unwind, AssertUnwindSafe};

use proc_macro2::{Delimiter, Group, Span, TokenStream, TokenTree};
use quote::quote;

/// The multiplier of the random cases (`SHADER_MACRO_FUZZ`, default 1).
pub(super) fn fuzz_factor() -> usize {
    std::env::var("SHADER_MACRO_FUZZ")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1)
}

/// The global byte range of a span in proc-macro2's fallback source map (its `Debug`
/// is `bytes(lo..hi)` with `span-locations`; the call site is `bytes(0..0)`).
fn range(span: Span) -> (u32, u32) {
    let d = format!("{span:?}");
    let inner = d
        .strip_prefix("bytes(")
        .and_then(|r| r.strip_suffix(')'))
        .unwrap_or_else(|| panic!("span-locations is off: a span prints as {d}"));
    let (a, b) = inner.split_once("..").expect("lo..hi");
    (a.parse().expect("lo"), b.parse().expect("hi"))
}

/// The source extent of `ts`: the smallest and largest global offset of its tokens.
fn extent(ts: &TokenStream) -> Option<(u32, u32)> {
    let mut out: Option<(u32, u32)> = None;
    let mut add = |s: Span| {
        let (lo, hi) = range(s);
        if (lo, hi) != (0, 0) {
            out = Some(out.map_or((lo, hi), |(a, b)| (a.min(lo), b.max(hi))));
        }
    };
    fn walk(ts: &TokenStream, add: &mut dyn FnMut(Span)) {
        for tt in ts.clone() {
            add(tt.span());
            if let TokenTree::Group(g) = &tt {
                walk(&g.stream(), add);
            }
        }
    }
    walk(ts, &mut add);
    out
}

/// A group like `g` (same delimiter and span) around `inner`.
pub(super) fn regroup(g: &Group, inner: TokenStream) -> TokenTree {
    let mut n = Group::new(g.delimiter(), inner);
    n.set_span(g.span());
    TokenTree::Group(n)
}

/// The number of token trees of `ts` in preorder (a group counts once, then its
/// contents).
pub(super) fn size(ts: &TokenStream) -> usize {
    ts.clone()
        .into_iter()
        .map(|tt| match &tt {
            TokenTree::Group(g) => 1 + size(&g.stream()),
            _ => 1,
        })
        .sum()
}

/// The first `k` token trees of `ts` in preorder; a group cut inside keeps its
/// delimiters around the part of its contents that is left.
pub(super) fn truncate(ts: &TokenStream, k: &mut usize) -> TokenStream {
    let mut out = Vec::new();
    for tt in ts.clone() {
        if *k == 0 {
            break;
        }
        *k -= 1;
        match &tt {
            TokenTree::Group(g) => {
                let inner = truncate(&g.stream(), k);
                out.push(regroup(g, inner));
            }
            _ => out.push(tt),
        }
    }
    out.into_iter().collect()
}

/// `ts` with `f` applied to the sibling list holding the token tree at preorder
/// position `k`, and that tree's index in it; `None` when `f` declines.
fn edit_at(
    ts: &TokenStream,
    k: &mut usize,
    f: &mut dyn FnMut(&mut Vec<TokenTree>, usize) -> bool,
) -> Option<Option<TokenStream>> {
    let mut v: Vec<TokenTree> = ts.clone().into_iter().collect();
    for i in 0..v.len() {
        if *k == 0 {
            return Some(f(&mut v, i).then(|| v.into_iter().collect()));
        }
        *k -= 1;
        if let TokenTree::Group(g) = v[i].clone() {
            if let Some(done) = edit_at(&g.stream(), k, f) {
                return Some(done.map(|inner| {
                    v[i] = regroup(&g, inner);
                    v.into_iter().collect()
                }));
            }
        }
    }
    None
}

/// [`edit_at`] from the top: the edited stream, if `f` made an edit.
pub(super) fn edited(
    ts: &TokenStream,
    k: usize,
    mut f: impl FnMut(&mut Vec<TokenTree>, usize) -> bool,
) -> Option<TokenStream> {
    edit_at(ts, &mut { k }, &mut f).flatten()
}

/// The `shader! { ... }` invocations of a source file, lexed: the top-level ones,
/// and those a `macro_rules!` template makes (the stdlib files that expand one
/// source once per derivative carrier: `X_surface!([head] name)` calls of a
/// template `shader! { $($head)* pub surface $name(...) ... }`).
fn invocations(src: &str) -> Vec<TokenStream> {
    let ts: TokenStream = src.parse().expect("the stdlib sources lex");
    let v: Vec<TokenTree> = ts.into_iter().collect();
    let mut out = Vec::new();
    let mut template = None;
    for w in v.windows(3) {
        if let (TokenTree::Ident(i), TokenTree::Punct(p), TokenTree::Group(g)) =
            (&w[0], &w[1], &w[2])
        {
            if i == "shader" && p.as_char() == '!' {
                out.push(g.stream());
            }
        }
    }
    for w in v.windows(4) {
        if let (
            TokenTree::Ident(m),
            TokenTree::Punct(p),
            TokenTree::Ident(x),
            TokenTree::Group(g),
        ) = (&w[0], &w[1], &w[2], &w[3])
        {
            if m == "macro_rules" && p.as_char() == '!' {
                template = Some((x.to_string(), g.stream()));
            }
        }
    }
    let Some((macro_name, rules)) = template else {
        return out;
    };
    // The rule's expansion: `(pattern) => { shader! { ... } };`.
    let shader_in = |ts: TokenStream| {
        let a: Vec<TokenTree> = ts.into_iter().collect();
        a.windows(3).find_map(|w| match (&w[0], &w[1], &w[2]) {
            (TokenTree::Ident(i), TokenTree::Punct(_), TokenTree::Group(g)) if i == "shader" => {
                Some(g.stream())
            }
            _ => None,
        })
    };
    let body = rules.into_iter().find_map(|t| match t {
        TokenTree::Group(arm) if arm.delimiter() == Delimiter::Brace => shader_in(arm.stream()),
        _ => None,
    });
    let body = body.expect("a shader! template in the macro_rules");
    for w in v.windows(3) {
        if let (TokenTree::Ident(i), TokenTree::Punct(p), TokenTree::Group(g)) =
            (&w[0], &w[1], &w[2])
        {
            if *i == macro_name && p.as_char() == '!' && g.delimiter() == Delimiter::Parenthesis {
                let args: Vec<TokenTree> = g.stream().into_iter().collect();
                if let [TokenTree::Group(head), TokenTree::Ident(name)] = &args[..] {
                    out.push(substitute(body.clone(), &head.stream(), name));
                }
            }
        }
    }
    out
}

/// A `macro_rules!` template's tokens with `$($head)*` replaced by `head` and
/// `$name` by `name` (the only two metavariables the stdlib's templates use).
fn substitute(ts: TokenStream, head: &TokenStream, name: &proc_macro2::Ident) -> TokenStream {
    let v: Vec<TokenTree> = ts.into_iter().collect();
    let mut out: Vec<TokenTree> = Vec::new();
    let mut i = 0;
    while i < v.len() {
        match (&v[i], v.get(i + 1)) {
            (TokenTree::Punct(p), Some(TokenTree::Ident(_))) if p.as_char() == '$' => {
                out.push(TokenTree::Ident(name.clone()));
                i += 2;
            }
            (TokenTree::Punct(p), Some(TokenTree::Group(_))) if p.as_char() == '$' => {
                // `$ ( $head ) *`: the group and the repetition operator.
                out.extend(head.clone());
                i += 3;
            }
            (TokenTree::Group(g), _) => {
                let mut ng = Group::new(g.delimiter(), substitute(g.stream(), head, name));
                ng.set_span(g.span());
                out.push(TokenTree::Group(ng));
                i += 1;
            }
            (t, _) => {
                out.push(t.clone());
                i += 1;
            }
        }
    }
    out.into_iter().collect()
}

/// Every stdlib shader: `(file name, tokens)`.
pub(super) fn stdlib_shaders() -> Vec<(String, TokenStream)> {
    let dir =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shaders-stdlib/src/shaders");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "rs"))
        .collect();
    files.sort();
    let mut out = Vec::new();
    for f in files {
        let src = std::fs::read_to_string(&f).expect("readable");
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        for ts in invocations(&src) {
            out.push((name.clone(), ts));
        }
    }
    out
}

/// The `compile_error!`s of an expansion: `(message, start span, end span)`.
pub(super) fn compile_errors(ts: &TokenStream, out: &mut Vec<(String, Span, Span)>) {
    let v: Vec<TokenTree> = ts.clone().into_iter().collect();
    for (i, tt) in v.iter().enumerate() {
        if let TokenTree::Group(g) = tt {
            compile_errors(&g.stream(), out);
        }
        if let (TokenTree::Ident(id), Some(TokenTree::Punct(p)), Some(TokenTree::Group(g))) =
            (tt, v.get(i + 1), v.get(i + 2))
        {
            if id == "compile_error" && p.as_char() == '!' {
                let msg = syn::parse2::<syn::LitStr>(g.stream())
                    .map(|l| l.value())
                    .unwrap_or_default();
                out.push((msg, id.span(), g.span()));
            }
        }
    }
}

/// Whether the call-site errors of `input` (expanded to `out`) are there because
/// nothing is left to point at: they are syntax errors (the expansion stopped at
/// parsing: no struct, no stub), and with one more token (a spanned `@`) at the end,
/// no error is at the call site.
fn at_end_of_input(input: &TokenStream, out: &TokenStream) -> bool {
    let parse_stage = out
        .clone()
        .into_iter()
        .all(|tt| !matches!(&tt, TokenTree::Ident(i) if i == "struct" || i == "impl"));
    if !parse_stage {
        return false;
    }
    let mut more = input.clone();
    more.extend("@".parse::<TokenStream>().expect("lexes"));
    let out = crate::expand::expand(more, &quote!(rt));
    let mut errs = Vec::new();
    compile_errors(&out, &mut errs);
    errs.iter()
        .all(|(_, s, e)| range(*s) != (0, 0) || range(*e) != (0, 0))
}

/// What the inputs gave.
#[derive(Default, Debug)]
pub(super) struct Tally {
    inputs: usize,
    pub(super) rejected: usize,
    pub(super) accepted: usize,
    errors: usize,
    at_end_of_input: usize,
    pub(super) problems: Vec<String>,
}

impl Tally {
    /// Expands `input` and checks the result (see the module docs).
    pub(super) fn run(&mut self, what: &str, input: TokenStream) {
        self.inputs += 1;
        let source = extent(&input);
        let out = match catch_unwind(AssertUnwindSafe(|| {
            crate::expand::expand(input.clone(), &quote!(rt))
        })) {
            Ok(out) => out,
            Err(e) => {
                let msg = e
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                self.problem(what, &input, format!("panicked: {msg}"));
                return;
            }
        };
        if let Err(e) = syn::parse2::<syn::File>(out.clone()) {
            self.problem(
                what,
                &input,
                format!("the output does not parse ({e}): {out}"),
            );
        }
        let mut errs = Vec::new();
        compile_errors(&out, &mut errs);
        if errs.is_empty() {
            self.accepted += 1;
            return;
        }
        self.rejected += 1;
        self.errors += errs.len();
        for (msg, start, end) in errs {
            if msg.trim().is_empty() {
                self.problem(what, &input, "an error without a message".into());
            }
            let (a, b) = (range(start), range(end));
            if a == (0, 0) && b == (0, 0) {
                if at_end_of_input(&input, &out) {
                    self.at_end_of_input += 1;
                } else {
                    self.problem(what, &input, format!("an error at the call site: {msg:?}"));
                }
                continue;
            }
            let inside = |(lo, hi): (u32, u32)| {
                source.is_some_and(|(s0, s1)| (lo, hi) != (0, 0) && s0 <= lo && hi <= s1)
            };
            if !inside(a) || !inside(b) {
                self.problem(
                    what,
                    &input,
                    format!(
                        "an error spanning {a:?}..{b:?}, outside the input {source:?}: {msg:?}"
                    ),
                );
            }
        }
    }

    fn problem(&mut self, what: &str, input: &TokenStream, p: String) {
        if self.problems.len() < 40 {
            let mut text = input.to_string();
            if text.len() > 600 {
                let cut = (0..=600)
                    .rev()
                    .find(|&i| text.is_char_boundary(i))
                    .unwrap_or(0);
                text.truncate(cut);
                text.push_str(" ...");
            }
            self.problems
                .push(format!("{what}: {p}\n    input: {text}"));
        } else if self.problems.len() == 40 {
            self.problems.push("(more problems left out)".into());
        }
    }

    pub(super) fn finish(self, name: &str) {
        println!(
            "{name}: {} inputs, {} rejected with {} errors ({} at the end of input), {} accepted",
            self.inputs, self.rejected, self.errors, self.at_end_of_input, self.accepted
        );
        assert!(
            self.problems.is_empty(),
            "{name}: {} problems:\n{}",
            self.problems.len(),
            self.problems.join("\n")
        );
    }
}
