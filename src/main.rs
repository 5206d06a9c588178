//! The affine-shaders command line.
//!
//! For now it prints a side-by-side demo of the number systems: a few
//! expressions evaluated at a point (f64), over an interval and over an affine
//! form, with the true range found by dense sampling. The paper's figures and
//! the `bake`/`compare`/`list` commands come with the baking issue.

use affine_core::{Affine, Interval, Scalar};

/// The expressions of the demo.
#[derive(Clone, Copy)]
enum Expr {
    Poly,
    Dependency,
    Trig,
    Shading,
}

fn eval<S: Scalar>(e: Expr, x: S) -> S {
    match e {
        // x^3 - 2x + 1
        Expr::Poly => x.powf(3.0) - x.mul_f32(2.0) + S::cst(1.0),
        // (x + 1)(x - 1) - x^2: exactly -1
        Expr::Dependency => x.add_f32(1.0) * x.sub_f32(1.0) - x.sqr(),
        // sin(x)^2 + cos(x)^2: exactly 1
        Expr::Trig => x.sin().sqr() + x.cos().sqr(),
        // a diffuse-like term: smoothstep(0.2, 0.8, x) * pow(max(x, 0), 10)
        Expr::Shading => {
            S::smoothstep(&S::cst(0.2), &S::cst(0.8), &x) * x.max(&S::cst(0.0)).powf(10.0)
        }
    }
}

/// The true range, estimated by 100,001 f64 samples (not a bound).
fn sampled(e: Expr, lo: f64, hi: f64) -> (f64, f64) {
    let n = 100_000;
    (0..=n)
        .map(|k| eval(e, lo + (hi - lo) * k as f64 / n as f64))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(y), b.max(y))
        })
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if !args.is_empty() {
        eprintln!(
            "error: unexpected argument '{}': this build only runs the number-system demo (no arguments)",
            args[0]
        );
        std::process::exit(2);
    }
    let demos = [
        ("x^3 - 2x + 1", Expr::Poly, 0.0, 1.0),
        ("(x+1)(x-1) - x^2", Expr::Dependency, -0.5, 2.0),
        ("sin(x)^2 + cos(x)^2", Expr::Trig, 0.0, 1.5),
        ("smoothstep(.2,.8,x)*max(x,0)^10", Expr::Shading, 0.5, 1.0),
    ];
    println!("Point, interval and affine evaluation of the same generic code (f64 endpoints).");
    println!(
        "{:<32} {:>14} {:>26} {:>26} {:>26}",
        "expression over x", "f64 at centre", "true range (sampled)", "Interval", "Affine"
    );
    for (name, e, lo, hi) in demos {
        let point = eval(e, (lo + hi) / 2.0);
        let (slo, shi) = sampled(e, lo, hi);
        let iv: Interval = eval(e, Interval::new(lo, hi)).bounds();
        let af: Interval = eval(e, Affine::from_range(lo, hi)).bounds();
        println!(
            "{:<32} {:>14.6} {:>26} {:>26} {:>26}",
            format!("{name} on [{lo}, {hi}]"),
            point,
            format!("[{slo:.6}, {shi:.6}]"),
            format!("{iv:.6}"),
            format!("{af:.6}"),
        );
    }
    println!(
        "Affine keeps the correlation between the uses of x (first three rows); on a monotone"
    );
    println!(
        "expression (last row) intervals are already exact and affine approximations cost width."
    );
}
