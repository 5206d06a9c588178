//! Random well-typed shaders, which the macro must accept.

use proc_macro2::TokenStream;
use quote::quote;

use super::harness::{compile_errors, fuzz_factor, Tally};
use test_rng::{Random, SplitMix64};

/// A random *well-typed* shader: float, point and colour expressions and statements
/// the language accepts, so that the checker passes and the analyses and the
/// lowering run (varying conditions and loops, CSE, derivatives, noise, splines).
struct Typed<'a> {
    rng: &'a mut SplitMix64,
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
    let mut rng = SplitMix64::new(0x7e57);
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
