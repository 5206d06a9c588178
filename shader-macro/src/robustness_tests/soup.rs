//! Random token soup, bare or inside a surface header, and single-token
//! substitutions and duplications in the stdlib shaders.

use proc_macro2::{Group, Literal, TokenStream, TokenTree};

use super::harness::{edited, fuzz_factor, regroup, size, stdlib_shaders, Tally};
use test_rng::{Random, SplitMix64};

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
    fn leaf(&self, rng: &mut SplitMix64) -> TokenTree {
        let t = rng.pick(&self.leaves).clone();
        if rng.one_in(8) {
            let x = f64::from_bits(rng.next_u64());
            let mut l = if x.is_finite() {
                Literal::f64_unsuffixed(x)
            } else {
                Literal::i64_unsuffixed(rng.next_u64() as i64)
            };
            l.set_span(t.span());
            return TokenTree::Literal(l);
        }
        t
    }

    /// Random token soup of about `len` trees, nested at most `depth` deep.
    fn soup(&self, rng: &mut SplitMix64, len: usize, depth: u32) -> TokenStream {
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
    let mut rng = SplitMix64::new(0x5eed);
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
