//! Per-operation cost of every number system, relative to f32.
//!
//! `cargo bench -p affine-core --bench ops`; with the inari comparison:
//! `RUSTFLAGS="-C target-cpu=haswell" cargo bench -p affine-core --bench ops --features compare-inari`.
//!
//! Each benchmark runs a short *dependent* chain (the result of one operation
//! feeds the next) so that the measured time is latency, as in a shader, and
//! the optimizer cannot drop or batch the work.

use std::hint::black_box;

use affine_core::{affine, Affine, Deriv, Grad, Interval, Scalar};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

/// The chain the issue names: mul, add, sqrt, mul, div.
fn chain<S: Scalar>(x: &S, y: &S) -> S {
    let a = x.clone() * y.clone();
    let b = a + x.clone();
    let c = b.abs().sqrt();
    let d = c * y.clone();
    d / x.add_f32(4.0)
}

fn bench_type<S: Scalar>(c: &mut Criterion, name: &str, x: S, y: S) {
    let mut g = c.benchmark_group(name);
    g.bench_function("add", |b| {
        b.iter(|| black_box(x.clone()) + black_box(y.clone()))
    });
    g.bench_function("mul", |b| {
        b.iter(|| black_box(x.clone()) * black_box(y.clone()))
    });
    g.bench_function("div", |b| {
        b.iter(|| black_box(x.clone()) / black_box(y.add_f32(4.0)))
    });
    g.bench_function("sqrt", |b| b.iter(|| black_box(x.add_f32(2.0)).sqrt()));
    g.bench_function("exp", |b| b.iter(|| black_box(x.clone()).exp()));
    g.bench_function("sin", |b| b.iter(|| black_box(x.clone()).sin()));
    g.bench_function("powf10", |b| b.iter(|| black_box(x.abs()).powf(10.0)));
    g.bench_function("chain", |b| b.iter(|| chain(black_box(&x), black_box(&y))));
    g.finish();
}

/// An affine pair over `n` shared symbols (like a shader's values, which all
/// depend on the same few inputs and approximation symbols).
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

fn ops(c: &mut Criterion) {
    affine::set_max_terms(64);
    bench_type(c, "f32", 0.6f32, 0.4f32);
    bench_type(c, "f64", 0.6f64, 0.4f64);
    bench_type(
        c,
        "Interval",
        Interval::new(0.55, 0.65),
        Interval::new(0.35, 0.45),
    );
    for n in [2, 8, 16, 32] {
        let (x, y) = affine_pair(n);
        bench_type(c, &format!("Affine{n}"), x, y);
    }
    let (x, y) = affine_pair(2);
    let dx = Deriv::new(x.clone(), x.add_f32(0.01), x.add_f32(0.02));
    let dy = Deriv::new(y.clone(), y.add_f32(0.01), y.add_f32(0.02));
    bench_type(c, "Deriv<Affine2>", dx, dy);
    bench_type(c, "Grad<Affine2>", Grad::variable_u(x), Grad::variable_v(y));
    affine::set_max_terms(16);
    let mut g = c.benchmark_group("term_count");
    for n in [2usize, 8, 16] {
        let (x, y) = affine_pair(n);
        g.bench_with_input(BenchmarkId::new("mul", n), &n, |b, _| {
            b.iter(|| black_box(x.clone()) * black_box(y.clone()))
        });
    }
    g.finish();
}

#[cfg(feature = "compare-inari")]
fn inari_ops(c: &mut Criterion) {
    use inari::{interval, Interval as I};
    let x: I = interval!(0.55, 0.65).unwrap();
    let y: I = interval!(0.35, 0.45).unwrap();
    let four: I = interval!(4.0, 4.0).unwrap();
    let mut g = c.benchmark_group("inari");
    g.bench_function("add", |b| b.iter(|| black_box(x) + black_box(y)));
    g.bench_function("mul", |b| b.iter(|| black_box(x) * black_box(y)));
    g.bench_function("div", |b| b.iter(|| black_box(x) / (black_box(y) + four)));
    g.bench_function("sqrt", |b| b.iter(|| (black_box(x) + four).sqrt()));
    g.bench_function("chain", |b| {
        b.iter(|| {
            let (x, y) = (black_box(x), black_box(y));
            let a = x * y;
            let b2 = a + x;
            let c2 = b2.abs().sqrt();
            let d = c2 * y;
            d / (x + four)
        })
    });
    g.finish();
}

#[cfg(feature = "compare-inari")]
criterion_group!(benches, ops, inari_ops);
#[cfg(not(feature = "compare-inari"))]
criterion_group!(benches, ops);
criterion_main!(benches);
