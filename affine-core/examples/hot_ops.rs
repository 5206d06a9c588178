//! A loop of one hot operation, for instruction counts under callgrind.
//!
//! `cargo run --release -p affine-core --example hot_ops -- <op> <n>` runs
//! `n` repetitions of `<op>` on fixed operands (through `black_box`, so
//! nothing is hoisted or dropped). Instructions per operation are the
//! difference of two runs over their difference in `n`, which cancels the
//! set-up:
//!
//! ```text
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/examples/hot_ops iv_mul 1000000
//! ```
//!
//! `hot_ops list` prints the operation names.

use std::hint::black_box;

use affine_core::affine::{fresh_symbol, Symbol};
use affine_core::{affine, Affine, Interval, Raa, Scalar};

/// The affine pair of the `ops` bench: `n` shared symbols.
fn affine_pair(n: usize) -> (Affine, Affine) {
    let syms: Vec<Affine> = (0..n).map(|_| Affine::from_range(-1.0, 1.0)).collect();
    let mut x = Affine::constant(0.6);
    let mut y = Affine::constant(0.4);
    for (k, s) in syms.iter().enumerate() {
        x += s.mul_f32(0.2 / (k + 1) as f32);
        y += s.mul_f32(-0.1 / (k + 2) as f32);
    }
    (x, y)
}

/// A form over exactly the given symbols, coefficients `0.3 / (k + 1)`.
fn form(c: f64, syms: &[Symbol]) -> Affine {
    let x = Affine::from_terms(
        c,
        syms.iter()
            .enumerate()
            .map(|(k, &s)| (s, 0.3 / (k + 1) as f64)),
    );
    assert_eq!(x.len(), syms.len());
    x
}

/// The `ops` bench's fixed chain.
fn texel_chain<S: Scalar>(u: &S, v: &S) -> S {
    let x = u.mul_f32(10.0) + v.mul_f32(3.0);
    let y = x.sin() * v.mul_f32(7.0).cos() + (u.sqr() + v.sqr()).add_f32(1.0).sqrt();
    y.mul_f32(0.1).exp() * y.clone() - x * u.clone()
}

fn run_iv(n: u64, x: Interval, y: Interval, f: impl Fn(Interval, Interval) -> Interval) {
    for _ in 0..n {
        let r = f(black_box(x), black_box(y));
        black_box(&r);
    }
}

fn run_f32(n: u64, f: impl Fn(f32, f32) -> f32) {
    for _ in 0..n {
        let r = f(black_box(0.6f32), black_box(0.4f32));
        black_box(&r);
    }
}

fn run_aff(n: u64, x: &Affine, y: &Affine, f: impl Fn(&Affine, &Affine) -> Affine) {
    for _ in 0..n {
        let r = f(black_box(x), black_box(y));
        black_box(&r);
    }
}

const OPS: &[&str] = &[
    "f32_add",
    "f32_mul",
    "iv_add",
    "iv_sub",
    "iv_mul_pp",
    "iv_mul_pn",
    "iv_mul_mixed",
    "iv_mul_zero",
    "iv_div",
    "iv_add_f64",
    "iv_mul_f64",
    "iv_sqr",
    "iv_sqrt",
    "aff_add1",
    "aff_add3",
    "aff_add7",
    "aff_sub3",
    "aff_mul1",
    "aff_mul3",
    "aff_mul7",
    "aff_mul15x8",
    "aff_scale3",
    "aff_shift3",
    "aff_add_owned3",
    "aff_clone7",
    "aff_recip3",
    "aff_sqrt3",
    "aff_add_disjoint8x8",
    "aff_mul2",
    "aff_mul8",
    "aff_mul16",
    "raa_add",
    "raa_mul",
    "raa_scale",
    "raa_sqr",
    "raa_sin",
    "raa_cos",
    "raa_sqrt",
    "raa_exp",
    "raa_chain",
    "f64_chain",
];

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let op = args.get(1).map(String::as_str).unwrap_or("list");
    let n: u64 = args
        .get(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let ia = Interval::new(0.55, 0.65);
    let ib = Interval::new(0.35, 0.45);
    let neg = Interval::new(-0.45, -0.35);
    let mixed = Interval::new(-0.35, 0.45);
    affine::set_max_terms(16);
    match op {
        "list" => OPS.iter().for_each(|o| println!("{o}")),
        "f32_add" => run_f32(n, |a, b| a + b),
        "f32_mul" => run_f32(n, |a, b| a * b),
        "iv_add" => run_iv(n, ia, ib, |a, b| a + b),
        "iv_sub" => run_iv(n, ia, ib, |a, b| a - b),
        "iv_mul_pp" => run_iv(n, ia, ib, |a, b| a * b),
        "iv_mul_pn" => run_iv(n, ia, neg, |a, b| a * b),
        "iv_mul_mixed" => run_iv(n, mixed, mixed, |a, b| a * b),
        "iv_mul_zero" => run_iv(n, Interval::new(0.0, 1.0), ib, |a, b| a * b),
        "iv_div" => run_iv(n, ia, ib, |a, b| a / b),
        "iv_add_f64" => run_iv(n, ia, ib, |a, b| a + b.lo()),
        "iv_mul_f64" => run_iv(n, ia, ib, |a, b| a * b.lo()),
        "iv_sqr" => run_iv(n, mixed, ib, |a, _| a.sqr()),
        "iv_sqrt" => run_iv(n, ia, ib, |a, _| a.sqrt()),
        "f64_chain" => {
            let (u, v) = (0.3 + 0.5 / 512.0, 0.6 + 0.5 / 512.0);
            for _ in 0..n {
                let (u, v) = (black_box(u), black_box(v));
                black_box(texel_chain(&u, &v));
            }
        }
        "raa_add" | "raa_mul" | "raa_scale" | "raa_sqr" | "raa_sin" | "raa_cos" | "raa_sqrt"
        | "raa_exp" | "raa_chain" => {
            // A texel of 1/512, as the `ops` bench's texel_chain.
            let w = 1.0 / 512.0;
            let u = Raa::from_range_u(0.3, 0.3 + w);
            let v = Raa::from_range_v(0.6, 0.6 + w);
            let x = u.mul_f32(10.0) + v.mul_f32(3.0);
            let f: fn(&Raa, &Raa) -> Raa = match op {
                "raa_add" => |a, b| *a + *b,
                "raa_mul" => |a, b| *a * *b,
                "raa_scale" => |a, _| a.mul_f32(0.1),
                "raa_sqr" => |a, _| a.sqr(),
                "raa_sin" => |a, _| a.sin(),
                "raa_cos" => |a, _| a.cos(),
                "raa_sqrt" => |a, _| a.sqrt(),
                "raa_exp" => |a, _| a.exp(),
                _ => texel_chain,
            };
            let (a, b) = if op == "raa_chain" { (u, v) } else { (x, v) };
            for _ in 0..n {
                let (a, b) = (black_box(a), black_box(b));
                black_box(f(&a, &b));
            }
        }
        _ => {
            let syms: Vec<Symbol> = (0..16).map(|_| fresh_symbol()).collect();
            let f1 = form(0.6, &syms[..1]);
            let g1 = form(0.4, &syms[..1]);
            let f3 = form(0.6, &syms[..3]);
            let g3 = form(0.4, &syms[1..4]);
            let f7 = form(0.6, &syms[..7]);
            let g7 = form(0.4, &syms[2..9]);
            let f15 = form(0.6, &syms[..15]);
            let d8a = form(0.6, &syms[..8]);
            let d8b = form(0.4, &syms[8..]);
            match op {
                "aff_add1" => run_aff(n, &f1, &g1, |a, b| a + b),
                "aff_add3" => run_aff(n, &f3, &g3, |a, b| a + b),
                "aff_add7" => run_aff(n, &f7, &g7, |a, b| a + b),
                "aff_sub3" => run_aff(n, &f3, &g3, |a, b| a - b),
                "aff_mul1" => run_aff(n, &f1, &g1, |a, b| a * b),
                "aff_mul3" => run_aff(n, &f3, &g3, |a, b| a * b),
                "aff_mul7" => run_aff(n, &f7, &g7, |a, b| a * b),
                "aff_mul15x8" => {
                    let g = form(0.4, &syms[8..]);
                    run_aff(n, &f15, &g, |a, b| a * b)
                }
                "aff_scale3" => run_aff(n, &f3, &g3, |a, _| a * 0.3f64),
                "aff_shift3" => run_aff(n, &f3, &g3, |a, _| a + 0.3f64),
                "aff_add_owned3" => run_aff(n, &f3, &g3, |a, b| a.clone() + b.clone()),
                "aff_clone7" => run_aff(n, &f7, &g7, |a, _| a.clone()),
                "aff_recip3" => run_aff(n, &f3, &g3, |a, _| Scalar::recip(a)),
                "aff_sqrt3" => run_aff(n, &f3, &g3, |a, _| Scalar::sqrt(a)),
                "aff_add_disjoint8x8" => run_aff(n, &d8a, &d8b, |a, b| a + b),
                "aff_mul2" | "aff_mul8" | "aff_mul16" => {
                    let k: usize = op[7..].parse().unwrap();
                    let (x, y) = affine_pair(k);
                    run_aff(n, &x, &y, |a, b| a * b)
                }
                _ => panic!("unknown op {op}; `hot_ops list` prints them"),
            }
        }
    }
}
