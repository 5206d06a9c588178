//! Robustness of the expansion against malformed input.
//!
//! Inputs: every stdlib shader (lexed from `shaders-stdlib/src/shaders/*.rs`, so each
//! token has a real span) cut at every token boundary, with every single token tree
//! deleted, every group unwrapped, every pair of adjacent siblings swapped, and
//! random single-token substitutions and duplications; random token soup, bare or
//! inside a surface header; and random shaders from a small grammar of the language
//! with wrong names, arities, types and constructs mixed in.
//!
//! For each input [`crate::expand::expand`] must not panic, its output must parse as
//! Rust (the surfaces, their stubs and the `compile_error!`s), and every
//! `compile_error!` must carry a non-empty message and a span inside the input's
//! source. Errors at the call site are allowed only for syntax errors at the end of
//! the input, where no token is left to point at (the compiler then shows the macro
//! call): with one more token appended, no error may be at the call site.
//!
//! Bounded to a few seconds; `SHADER_MACRO_FUZZ=K` runs `K` times the random cases
//! (`cargo test -p shader-macro --release robustness -- --nocapture` prints the counts).
//! Spans are read through proc-macro2's `span-locations` (a dev-dependency feature).
#![cfg(test)]

use std::panic::{catch_unwind, AssertUnwindSafe};

use proc_macro2::{Delimiter, Group, Literal, Span, TokenStream, TokenTree};
use quote::quote;

/// SplitMix64: a small deterministic random source.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (`n > 0`).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    /// True with probability `1 / n`.
    fn one_in(&mut self, n: usize) -> bool {
        self.below(n) == 0
    }

    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
}

/// The multiplier of the random cases (`SHADER_MACRO_FUZZ`, default 1).
fn fuzz_factor() -> usize {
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
fn regroup(g: &Group, inner: TokenStream) -> TokenTree {
    let mut n = Group::new(g.delimiter(), inner);
    n.set_span(g.span());
    TokenTree::Group(n)
}

/// The number of token trees of `ts` in preorder (a group counts once, then its
/// contents).
fn size(ts: &TokenStream) -> usize {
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
fn truncate(ts: &TokenStream, k: &mut usize) -> TokenStream {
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
fn edited(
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
fn stdlib_shaders() -> Vec<(String, TokenStream)> {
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
fn compile_errors(ts: &TokenStream, out: &mut Vec<(String, Span, Span)>) {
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
struct Tally {
    inputs: usize,
    rejected: usize,
    accepted: usize,
    errors: usize,
    at_end_of_input: usize,
    problems: Vec<String>,
}

impl Tally {
    /// Expands `input` and checks the result (see the module docs).
    fn run(&mut self, what: &str, input: TokenStream) {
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

    fn finish(self, name: &str) {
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

#[test]
fn robustness_the_stdlib_shaders_expand_cleanly() {
    let shaders = stdlib_shaders();
    assert!(
        shaders.len() >= 12,
        "found {} stdlib shaders",
        shaders.len()
    );
    let mut t = Tally::default();
    for (name, ts) in &shaders {
        t.run(name, ts.clone());
    }
    assert_eq!(
        t.rejected, 0,
        "a stdlib shader is rejected: {:?}",
        t.problems
    );
    t.finish("stdlib");
}

#[test]
fn robustness_truncations_of_every_stdlib_shader() {
    let mut t = Tally::default();
    for (name, ts) in stdlib_shaders() {
        let n = size(&ts);
        for k in 0..n {
            t.run(
                &format!("{name} cut after {k} of {n} tokens"),
                truncate(&ts, &mut { k }),
            );
        }
    }
    // Every cut inside the surface header, at least, must be an error.
    assert!(t.rejected > 12 * 10, "{t:?}");
    t.finish("truncations");
}

#[test]
fn robustness_deletions_unwraps_and_swaps_of_every_stdlib_shader() {
    let mut t = Tally::default();
    for (name, ts) in stdlib_shaders() {
        let n = size(&ts);
        for k in 0..n {
            let del = edited(&ts, k, |v, i| {
                v.remove(i);
                true
            });
            if let Some(x) = del {
                t.run(&format!("{name} without token {k}"), x);
            }
            let unwrap = edited(&ts, k, |v, i| match v[i].clone() {
                TokenTree::Group(g) => {
                    v.splice(i..=i, g.stream());
                    true
                }
                _ => false,
            });
            if let Some(x) = unwrap {
                t.run(&format!("{name} with group {k} unwrapped"), x);
            }
            let swap = edited(&ts, k, |v, i| {
                if i + 1 < v.len() {
                    v.swap(i, i + 1);
                    true
                } else {
                    false
                }
            });
            if let Some(x) = swap {
                t.run(&format!("{name} with tokens {k} and the next swapped"), x);
            }
        }
    }
    t.finish("deletions, unwraps, swaps");
}

/// Leaves and groups to build soup from, lexed once so that each has a real span.
struct Vocabulary {
    leaves: Vec<TokenTree>,
    groups: Vec<Group>,
    ident: Vec<TokenTree>,
}

const VOCABULARY: &str = r#"
    surface pub fn let mut if else for while in return match loop break continue as
    struct impl const static self Self where unsafe async move ref type use mod
    s t u v du dv P N Ng I E L Cl Cs Os Ci Oi dPdu dPdv x y z r g b Ka Kd roughness
    f32 f64 i32 bool Color Point Vector Normal Uniform String
    color point vector normal noise vnoise cnoise snoise pnoise cellnoise turbulence
    spline transform sin cos tan pow sqrt exp log mix smoothstep step clamp min max
    abs floor ceil modulo length distance normalize dot cross faceforward reflect
    refract diffuse specular ambient phong Du Dv Deriv calculatenormal area filterstep
    radians degrees PI derivatives grad deriv doc
    0 1 2 3 4 255 0.0 1.0 0.5 1e30 1e-30 3.4e38 1e400 1u8 2.0f32 0x10 "shader" "object"
    "world" "camera" "bspline" "catmull-rom" "nurbs" "" 'c' b"x" true false
    + - * / % = += -= *= /= == != < <= > >= && || ! . .. ..= , ; : :: -> => # & | ^ @ ? $ ~
    ( ) [ ] { }
"#;

impl Vocabulary {
    fn new() -> Vocabulary {
        let ts: TokenStream = VOCABULARY.parse().expect("the vocabulary lexes");
        let mut v = Vocabulary {
            leaves: Vec::new(),
            groups: Vec::new(),
            ident: Vec::new(),
        };
        for tt in ts {
            match &tt {
                TokenTree::Group(g) => v.groups.push(g.clone()),
                TokenTree::Ident(_) => {
                    v.ident.push(tt.clone());
                    v.leaves.push(tt);
                }
                _ => v.leaves.push(tt),
            }
        }
        assert_eq!(v.groups.len(), 3);
        v
    }

    /// A random leaf; now and then a fresh literal re-spanned to a vocabulary token.
    fn leaf(&self, rng: &mut Rng) -> TokenTree {
        let t = rng.pick(&self.leaves).clone();
        if rng.one_in(8) {
            let x = f64::from_bits(rng.next());
            let mut l = if x.is_finite() {
                Literal::f64_unsuffixed(x)
            } else {
                Literal::i64_unsuffixed(rng.next() as i64)
            };
            l.set_span(t.span());
            return TokenTree::Literal(l);
        }
        t
    }

    /// Random token soup of about `len` trees, nested at most `depth` deep.
    fn soup(&self, rng: &mut Rng, len: usize, depth: u32) -> TokenStream {
        let mut out = Vec::new();
        for _ in 0..len {
            if depth > 0 && rng.one_in(5) {
                let g = rng.pick(&self.groups);
                let n = rng.below(len + 1);
                let inner = self.soup(rng, n, depth - 1);
                out.push(regroup(g, inner));
            } else {
                out.push(self.leaf(rng));
            }
        }
        out.into_iter().collect()
    }

    /// The vocabulary token spelled `s`.
    fn tok(&self, s: &str) -> TokenTree {
        self.leaves
            .iter()
            .find(|t| t.to_string() == s)
            .unwrap_or_else(|| panic!("{s} is in the vocabulary"))
            .clone()
    }

    fn group(&self, open: char, inner: TokenStream) -> TokenTree {
        let g = self
            .groups
            .iter()
            .find(|g| g.to_string().starts_with(open))
            .expect("a group");
        regroup(g, inner)
    }
}

#[test]
fn robustness_random_soup_and_single_token_substitutions() {
    let voc = Vocabulary::new();
    let mut rng = Rng(0x5eed);
    let k = fuzz_factor();
    let mut t = Tally::default();
    for i in 0..2000 * k {
        let len = rng.below(40);
        let soup = voc.soup(&mut rng, len, 3);
        t.run(&format!("soup {i}"), soup);
    }
    // Soup inside a surface header: in the parameters, in the body, or both.
    for i in 0..2000 * k {
        let params = if rng.one_in(2) {
            let n = rng.below(12);
            voc.soup(&mut rng, n, 2)
        } else {
            "Ka: f32 = 1.0".parse().unwrap()
        };
        let n = rng.below(40);
        let body = voc.soup(&mut rng, n, 3);
        let mut ts = TokenStream::new();
        if rng.one_in(2) {
            ts.extend([voc.tok("pub")]);
        }
        ts.extend([
            voc.tok("surface"),
            rng.pick(&voc.ident).clone(),
            voc.group('(', params),
            voc.group('{', body),
        ]);
        t.run(&format!("surface with soup {i}"), ts);
    }
    // Single substitutions and duplications in the stdlib shaders.
    for (name, ts) in stdlib_shaders() {
        let n = size(&ts);
        for _ in 0..60 * k {
            let at = rng.below(n);
            let new = voc.leaf(&mut rng);
            if let Some(x) = edited(&ts, at, |v, i| {
                v[i] = new.clone();
                true
            }) {
                t.run(&format!("{name} with token {at} replaced by {new}"), x);
            }
            let at = rng.below(n);
            if let Some(x) = edited(&ts, at, |v, i| {
                v.insert(i, v[i].clone());
                true
            }) {
                t.run(&format!("{name} with token {at} doubled"), x);
            }
        }
    }
    t.finish("soup and substitutions");
}

/// A random shader from a small grammar of the language, with mistakes mixed in.
struct Grammar<'a> {
    rng: &'a mut Rng,
    vars: Vec<String>,
}

const GLOBALS: &[&str] = &[
    "P", "N", "Ng", "I", "E", "s", "t", "u", "v", "du", "dv", "dPdu", "dPdv", "Cs", "Os", "L",
    "Cl", "Ci", "Oi",
];

/// Built-ins with their usual arity, and some misspelt or unknown names.
const CALLS: &[(&str, usize)] = &[
    ("abs", 1),
    ("sign", 1),
    ("floor", 1),
    ("ceil", 1),
    ("round", 1),
    ("modulo", 2),
    ("min", 2),
    ("max", 2),
    ("clamp", 3),
    ("step", 2),
    ("smoothstep", 3),
    ("mix", 3),
    ("sqrt", 1),
    ("inversesqrt", 1),
    ("exp", 1),
    ("log", 1),
    ("pow", 2),
    ("sin", 1),
    ("cos", 1),
    ("tan", 1),
    ("asin", 1),
    ("acos", 1),
    ("atan", 2),
    ("radians", 1),
    ("degrees", 1),
    ("dot", 2),
    ("cross", 2),
    ("length", 1),
    ("distance", 2),
    ("normalize", 1),
    ("faceforward", 2),
    ("reflect", 2),
    ("refract", 3),
    ("transform", 2),
    ("vtransform", 2),
    ("ntransform", 2),
    ("color", 3),
    ("point", 3),
    ("vector", 3),
    ("normal", 3),
    ("ambient", 0),
    ("diffuse", 1),
    ("specular", 3),
    ("phong", 3),
    ("Du", 1),
    ("Dv", 1),
    ("Deriv", 2),
    ("calculatenormal", 1),
    ("area", 1),
    ("filterstep", 2),
    ("spline", 5),
    ("noise", 1),
    ("noise", 2),
    ("vnoise", 1),
    ("cnoise", 1),
    ("snoise", 2),
    ("cellnoise", 1),
    ("pnoise", 2),
    ("turbulence", 2),
    ("helper", 1),
    ("nosuch", 1),
    ("sinn", 1),
    ("mod", 2),
];

impl Grammar<'_> {
    fn lit(&mut self) -> String {
        match self.rng.below(9) {
            0 => "0.0".into(),
            1 => "1.0".into(),
            2 => format!("{}", self.rng.below(100)),
            3 => "\"shader\"".into(),
            4 => "1e38".into(),
            5 => "-0.0".into(),
            6 => "true".into(),
            7 => "PI".into(),
            _ => format!("{:.3}", self.rng.below(10_000) as f64 / 1000.0),
        }
    }

    fn name(&mut self) -> String {
        match self.rng.below(10) {
            0..=3 => (*self.rng.pick(GLOBALS)).into(),
            4..=7 if !self.vars.is_empty() => self.rng.pick(&self.vars).clone(),
            8 => self.rng.pick(&["Ka", "Kd", "n", "on", "c"]).to_string(),
            _ => "undefined_thing".into(),
        }
    }

    fn expr(&mut self, depth: u32) -> String {
        if depth == 0 {
            return if self.rng.one_in(2) {
                self.lit()
            } else {
                self.name()
            };
        }
        let d = depth - 1;
        match self.rng.below(12) {
            0 | 1 => {
                let (f, n) = *self.rng.pick(CALLS);
                // Usually the right arity, sometimes one more or one less.
                let n = match self.rng.below(6) {
                    0 => n + 1,
                    1 => n.saturating_sub(1),
                    _ => n,
                };
                let args: Vec<String> = (0..n).map(|_| self.expr(d)).collect();
                format!("{f}({})", args.join(", "))
            }
            2..=4 => {
                let op = *self.rng.pick(&[
                    "+", "-", "*", "/", "<", ">", "<=", ">=", "==", "!=", "&&", "||", "%",
                ]);
                format!("({} {op} {})", self.expr(d), self.expr(d))
            }
            5 => format!("-{}", self.expr(d)),
            6 => format!("!{}", self.expr(d)),
            7 => {
                let f = *self.rng.pick(&["x", "y", "z", "r", "g", "b", "w", "0"]);
                format!("{}.{f}", self.expr(d))
            }
            8 => format!(
                "if {} {{ {} }} else {{ {} }}",
                self.expr(d),
                self.expr(d),
                self.expr(d)
            ),
            9 => format!("({})", self.expr(d)),
            _ => {
                if self.rng.one_in(2) {
                    self.lit()
                } else {
                    self.name()
                }
            }
        }
    }

    /// Up to `max - 1` statements.
    fn block_below(&mut self, max: usize, depth: u32) -> String {
        let n = self.rng.below(max);
        self.block(n, depth)
    }

    fn block(&mut self, n: usize, depth: u32) -> String {
        let mut out = String::new();
        for _ in 0..n {
            out += &self.stmt(depth);
            out.push(' ');
        }
        out
    }

    fn stmt(&mut self, depth: u32) -> String {
        let e = self.rng.below(4) as u32 + 1;
        match self.rng.below(16) {
            0..=2 => {
                let v = format!("v{}", self.vars.len());
                let m = if self.rng.one_in(2) { "mut " } else { "" };
                let s = format!("let {m}{v} = {};", self.expr(e));
                self.vars.push(v);
                s
            }
            3..=5 => {
                let target = if self.rng.one_in(2) {
                    (*self.rng.pick(&["Ci", "Oi", "N", "P", "s", "Ka"])).to_string()
                } else {
                    self.name()
                };
                let op = *self.rng.pick(&["=", "=", "+=", "-=", "*=", "/="]);
                format!("{target} {op} {};", self.expr(e))
            }
            6 | 7 if depth > 0 => {
                let c = self.expr(e);
                let t = self.block_below(3, depth - 1);
                if self.rng.one_in(2) {
                    let f = self.block_below(3, depth - 1);
                    format!("if {c} {{ {t} }} else {{ {f} }}")
                } else {
                    format!("if {c} {{ {t} }}")
                }
            }
            8 if depth > 0 => {
                let c = self.expr(e);
                let b = self.block_below(3, depth - 1);
                format!("while {c} {{ {b} }}")
            }
            9 if depth > 0 => {
                let hi = if self.rng.one_in(3) {
                    self.expr(1)
                } else {
                    format!("{}", self.rng.below(5))
                };
                let b = self.block_below(3, depth - 1);
                format!("for i in 0..{hi} {{ {b} }}")
            }
            10 => format!("{};", self.expr(e)),
            11 => match self.rng.below(6) {
                0 => "return;".into(),
                1 => format!("match {} {{ _ => {{}} }}", self.expr(1)),
                2 => "loop { break; }".into(),
                3 => format!("let w{};", self.vars.len()),
                4 => "let (a, b) = (1.0, 2.0);".into(),
                _ => "surface inner() { Ci = Cs; }".into(),
            },
            _ => format!("Ci = Cs * {};", self.expr(e)),
        }
    }

    fn shader(&mut self) -> String {
        let mut params = vec!["Ka: f32 = 1.0", "Kd: f32 = 0.5"];
        for _ in 0..self.rng.below(4) {
            params.push(*self.rng.pick(&[
                "n: i32 = 3",
                "on: bool = true",
                "c: Color = color(1.0, 0.5, 0.0)",
                "p: Point = point(0.0, 1.0, 0.0)",
                "bad: f32",
                "w: String = 1.0",
                "Ka: f32 = 2.0",
                "q: f32 = s",
                "u2: Uniform<f32> = 1.0",
            ]));
        }
        let attr = *self.rng.pick(&[
            "",
            "",
            "#[derivatives(grad)]",
            "#[derivatives(deriv)]",
            "#[inline]",
        ]);
        let helper = if self.rng.one_in(3) {
            let body = self.expr(2).replace("undefined_thing", "x");
            format!("fn helper(x: f32) -> f32 {{ {body} }}")
        } else {
            String::new()
        };
        let n = self.rng.below(6) + 1;
        let body = self.block(n, 2);
        format!(
            "{helper} /// Random.\n {attr} pub surface random({}) {{ {body} }}",
            params.join(", ")
        )
    }
}

#[test]
fn robustness_random_shaders_from_the_grammar() {
    let mut rng = Rng(0x6a3d);
    let mut t = Tally::default();
    for i in 0..1500 * fuzz_factor() {
        let src = Grammar {
            rng: &mut rng,
            vars: Vec::new(),
        }
        .shader();
        let ts: TokenStream = match src.parse() {
            Ok(ts) => ts,
            Err(e) => panic!("the grammar made text that does not lex ({e}): {src}"),
        };
        t.run(&format!("random shader {i}"), ts);
    }
    // Most are wrong somewhere; some pass the checker and reach the lowering.
    assert!(t.accepted > 0 && t.rejected > 1000, "{t:?}");
    t.finish("random shaders");
}

/// A random *well-typed* shader: float, point and colour expressions and statements
/// the language accepts, so that the checker passes and the analyses and the
/// lowering run (varying conditions and loops, CSE, derivatives, noise, splines).
struct Typed<'a> {
    rng: &'a mut Rng,
    /// Variables in scope: name, type (`f` float, `p` point, `c` colour), mutable.
    vars: Vec<(String, char, bool)>,
    next: usize,
    /// The variables whose value takes a derivative.
    derived: Vec<String>,
    /// Inside a derivative's argument: no derivative may be taken there, nor of a
    /// variable that holds one (derivatives are one level deep).
    in_deriv: bool,
}

/// Whether generated text takes a derivative.
fn takes_derivative(e: &str) -> bool {
    ["Du(", "Dv(", "calculatenormal("]
        .iter()
        .any(|d| e.contains(d))
}

impl Typed<'_> {
    fn var_of(&mut self, ty: char, mutable: bool) -> Option<String> {
        let vs: Vec<String> = self
            .vars
            .iter()
            .filter(|v| v.1 == ty && (v.2 || !mutable))
            .filter(|v| !(self.in_deriv && self.derived.contains(&v.0)))
            .map(|v| v.0.clone())
            .collect();
        (!vs.is_empty()).then(|| self.rng.pick(&vs).clone())
    }

    fn float(&mut self, d: u32) -> String {
        let leaf = d == 0 || self.rng.one_in(4);
        if leaf {
            if self.rng.one_in(2) {
                if let Some(v) = self.var_of('f', false) {
                    return v;
                }
            }
            let f = self.rng.below(1000) as f64 / 100.0;
            return self
                .rng
                .pick(&["s", "t", "u", "v", "Ka", "Kd", "du", "dv"])
                .to_string()
                .replace("Kd", &format!("{f:.2}"));
        }
        let d = d - 1;
        match self.rng.below(24) {
            0..=3 => {
                let op = *self.rng.pick(&["+", "-", "*", "/"]);
                format!("({} {op} {})", self.float(d), self.float(d))
            }
            4 => format!("-{}", self.float(d)),
            5 => {
                let f = *self
                    .rng
                    .pick(&["sin", "cos", "abs", "floor", "ceil", "exp", "sign"]);
                format!("{f}({})", self.float(d))
            }
            6 => format!("sqrt(abs({}))", self.float(d)),
            7 => format!("noise({})", self.float(d)),
            8 => format!("noise({})", self.point(d)),
            9 => format!("snoise({}, {})", self.float(d), self.float(d)),
            10 => format!("length({})", self.point(d)),
            11 => format!("dot({}, {})", self.point(d), self.point(d)),
            12 => format!("{}.{}", self.point(d), self.rng.pick(&["x", "y", "z"])),
            13 => format!("{}.{}", self.color(d), self.rng.pick(&["r", "g", "b"])),
            14 => format!("clamp({}, 0.0, 1.0)", self.float(d)),
            15 => format!("modulo({}, 1.0)", self.float(d)),
            16 => format!(
                "mix({}, {}, {})",
                self.float(d),
                self.float(d),
                self.float(d)
            ),
            17 => format!("smoothstep(0.2, 0.8, {})", self.float(d)),
            18 => format!("step({}, {})", self.float(d), self.float(d)),
            19 => format!(
                "{}({}, {})",
                self.rng.pick(&["min", "max"]),
                self.float(d),
                self.float(d)
            ),
            20 if !self.in_deriv => {
                self.in_deriv = true;
                let x = self.float(d);
                self.in_deriv = false;
                format!("{}(s * {x})", self.rng.pick(&["Du", "Dv"]))
            }
            21 => format!(
                "if {} {{ {} }} else {{ {} }}",
                self.cond(d),
                self.float(d),
                self.float(d)
            ),
            22 => format!("helper({})", self.float(d)),
            _ => format!("pow(abs({}), 2.0)", self.float(d)),
        }
    }

    fn point(&mut self, d: u32) -> String {
        if d == 0 || self.rng.one_in(4) {
            if self.rng.one_in(2) {
                if let Some(v) = self.var_of('p', false) {
                    return v;
                }
            }
            return self
                .rng
                .pick(&["P", "N", "Ng", "I", "dPdu", "dPdv"])
                .to_string();
        }
        let d = d - 1;
        match self.rng.below(11) {
            0 => format!(
                "point({}, {}, {})",
                self.float(d),
                self.float(d),
                self.float(d)
            ),
            1 => format!("normalize({})", self.point(d)),
            2 => {
                let op = *self.rng.pick(&["+", "-"]);
                format!("({} {op} {})", self.point(d), self.point(d))
            }
            3 => format!("({} * {})", self.point(d), self.float(d)),
            4 => format!("cross({}, {})", self.point(d), self.point(d)),
            5 => "faceforward(normalize(N), I)".into(),
            6 => format!("vnoise({})", self.point(d)),
            7 => format!("transform(\"shader\", {})", self.point(d)),
            8 if !self.in_deriv => {
                self.in_deriv = true;
                let x = self.float(d);
                self.in_deriv = false;
                format!("calculatenormal(P + N * {x})")
            }
            9 => format!("-{}", self.point(d)),
            _ => format!("reflect({}, normalize(N))", self.point(d)),
        }
    }

    fn color(&mut self, d: u32) -> String {
        if d == 0 || self.rng.one_in(4) {
            if self.rng.one_in(2) {
                if let Some(v) = self.var_of('c', false) {
                    return v;
                }
            }
            return self.rng.pick(&["Cs", "Os", "c0", "ambient()"]).to_string();
        }
        let d = d - 1;
        match self.rng.below(10) {
            0 => format!(
                "color({}, {}, {})",
                self.float(d),
                self.float(d),
                self.float(d)
            ),
            1 => format!("({} * {})", self.color(d), self.float(d)),
            2 => format!("({} * {})", self.float(d), self.color(d)),
            3 => {
                let op = *self.rng.pick(&["+", "-", "*"]);
                format!("({} {op} {})", self.color(d), self.color(d))
            }
            4 => format!(
                "mix({}, {}, {})",
                self.color(d),
                self.color(d),
                self.float(d)
            ),
            5 => "diffuse(faceforward(normalize(N), I))".into(),
            6 => format!(
                "specular(faceforward(normalize(N), I), -normalize(I), {})",
                self.rng.pick(&["0.1", "0.25", "Ka"])
            ),
            7 => format!("cnoise({})", self.point(d)),
            8 => format!(
                "spline({}, {}, {}, {}, {})",
                self.float(d),
                self.color(d),
                self.color(d),
                self.color(d),
                self.color(d)
            ),
            _ => format!("color({})", self.float(d)),
        }
    }

    fn cond(&mut self, d: u32) -> String {
        let op = *self.rng.pick(&["<", "<=", ">", ">="]);
        let c = format!("{} {op} {}", self.float(d), self.float(d));
        match self.rng.below(4) {
            0 => format!("{c} && 0.5 < {}", self.float(d)),
            1 => format!("{c} || s > {}", self.float(d)),
            2 => format!("!({c})"),
            _ => c,
        }
    }

    fn block(&mut self, n: usize, depth: u32) -> String {
        let scope = self.vars.len();
        let mut out = String::new();
        for _ in 0..n {
            out += &self.stmt(depth);
            out.push(' ');
        }
        self.vars.truncate(scope);
        out
    }

    fn stmt(&mut self, depth: u32) -> String {
        let e = self.rng.below(3) as u32 + 1;
        match self.rng.below(12) {
            0..=2 => {
                let ty = *self.rng.pick(&['f', 'f', 'p', 'c']);
                let value = match ty {
                    'f' => self.float(e),
                    'p' => self.point(e),
                    _ => self.color(e),
                };
                let m = self.rng.one_in(2);
                let name = format!("v{}", self.next);
                self.next += 1;
                let words = value.split(|c: char| !(c.is_alphanumeric() || c == '_'));
                let copies = words
                    .into_iter()
                    .any(|w| self.derived.iter().any(|d| d == w));
                if takes_derivative(&value) || copies || m {
                    // A mutable variable may be given a derivative later.
                    self.derived.push(name.clone());
                }
                self.vars.push((name.clone(), ty, m));
                format!("let {}{name} = {value};", if m { "mut " } else { "" })
            }
            3 => match self.var_of('f', true) {
                Some(v) => {
                    let op = *self.rng.pick(&["=", "+=", "-=", "*="]);
                    format!("{v} {op} {};", self.float(e))
                }
                None => format!("Ci = {};", self.color(e)),
            },
            4 => match self.var_of('c', true) {
                Some(v) => format!("{v} = {};", self.color(e)),
                None => format!("Oi = {};", self.color(e)),
            },
            5 | 6 if depth > 0 => {
                let c = self.cond(e);
                // No derivatives under a condition that takes one: an outer variable
                // assigned there and then differentiated is a true nested derivative,
                // which a well-typed generator must not make. (The accepted cases,
                // values declared inside the branch, are
                // `a_derivative_under_a_derivative_condition`.)
                let saved = self.in_deriv;
                self.in_deriv |= takes_derivative(&c);
                let n = self.rng.below(3);
                let t = self.block(n, depth - 1);
                let out = if self.rng.one_in(2) {
                    let n = self.rng.below(3);
                    let f = self.block(n, depth - 1);
                    format!("if {c} {{ {t} }} else {{ {f} }}")
                } else {
                    format!("if {c} {{ {t} }}")
                };
                self.in_deriv = saved;
                out
            }
            7 if depth > 0 => {
                let w = format!("w{}", self.next);
                self.next += 1;
                let limit = self.float(1);
                let saved = self.in_deriv;
                self.in_deriv |= takes_derivative(&limit);
                let n = self.rng.below(3);
                let b = self.block(n, depth - 1);
                self.in_deriv = saved;
                format!("let mut {w} = 0.0; while {w} < {limit} {{ {b} {w} = {w} + 0.25; }}")
            }
            8 if depth > 0 => {
                let n = self.rng.below(3);
                let b = self.block(n, depth - 1);
                let hi = *self.rng.pick(&["3", "n", "0"]);
                format!("for i in 0..{hi} {{ {b} }}")
            }
            9 => format!("Oi = {};", self.float(e)),
            _ => format!("Ci = {};", self.color(e)),
        }
    }

    fn shader(&mut self) -> String {
        let attr = *self
            .rng
            .pick(&["", "#[derivatives(grad)]", "#[derivatives(deriv)]"]);
        let n = self.rng.below(6) + 1;
        let body = self.block(n, 2);
        format!(
            "fn helper(x: f32) -> f32 {{ x * x + 1.0 }}
             /// Random.
             {attr} pub surface random(Ka: f32 = 1.0, n: i32 = 2,
                                       c0: Color = color(1.0, 0.5, 0.25)) {{ {body} }}"
        )
    }
}

#[test]
fn robustness_random_well_typed_shaders_are_accepted() {
    let mut rng = Rng(0x7e57);
    let mut t = Tally::default();
    let mut rejected = Vec::new();
    for i in 0..600 * fuzz_factor() {
        let src = Typed {
            rng: &mut rng,
            vars: Vec::new(),
            next: 0,
            derived: Vec::new(),
            in_deriv: false,
        }
        .shader();
        let ts: TokenStream = src.parse().expect("lexes");
        let before = t.rejected;
        t.run(&format!("typed shader {i}"), ts.clone());
        if t.rejected > before && rejected.len() < 10 {
            let out = crate::expand::expand(ts, &quote!(rt));
            let mut errs = Vec::new();
            compile_errors(&out, &mut errs);
            rejected.push(format!(
                "{src}\n  -> {:?}",
                errs.iter().map(|e| &e.0).collect::<Vec<_>>()
            ));
        }
    }
    assert!(
        rejected.is_empty(),
        "well-typed shaders rejected:\n{}",
        rejected.join("\n")
    );
    t.finish("well-typed shaders");
}

#[test]
fn robustness_an_empty_statement_is_accepted() {
    // Found by the token doubling above: `;;` was "not part of the shading language",
    // reported at the call site (syn gives the empty statement as an empty `Verbatim`).
    let src: TokenStream = "surface a() { Ci = Cs;; ; if s < 0.5 { Oi = 0.0;; } }"
        .parse()
        .expect("lexes");
    let out = crate::expand::expand(src, &quote!(rt));
    let mut errs = Vec::new();
    compile_errors(&out, &mut errs);
    assert!(errs.is_empty(), "{errs:?}");
}

/// A false rejection the well-typed shaders found (regression test): under a
/// varying condition that takes a derivative, `Du` of a variable declared inside
/// the branch (or of an `if` expression, or a helper call, which become such
/// variables) was reported as a nested derivative, because every definition of a
/// variable got all the conditions around it, also those outside its declaration.
/// `analyze/derivatives.rs` now keeps only the conditions opened since the `let`.
#[test]
fn a_derivative_under_a_derivative_condition() {
    for src in [
        "surface a() { if Dv(s * t) < 0.5 { let y = s * t; Ci = color(Du(y)); } }",
        "surface a() { if Dv(t) < 0.5 { Ci = color(Du(if s < 0.5 { s } else { t })); } }",
    ] {
        let out = crate::expand::expand(src.parse().expect("lexes"), &quote!(rt));
        let mut errs = Vec::new();
        compile_errors(&out, &mut errs);
        assert!(errs.is_empty(), "{src}: {errs:?}");
    }
}
