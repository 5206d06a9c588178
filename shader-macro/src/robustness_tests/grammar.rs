//! Random shaders from a small grammar of the language, with wrong names,
//! arities, types and constructs mixed in.

use proc_macro2::TokenStream;

use super::harness::{fuzz_factor, Tally};
use test_rng::{Random, SplitMix64};

/// A random shader from a small grammar of the language, with mistakes mixed in.
struct Grammar<'a> {
    rng: &'a mut SplitMix64,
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
    let mut rng = SplitMix64::new(0x6a3d);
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
