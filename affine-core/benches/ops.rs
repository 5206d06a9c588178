//! Per-operation cost of every number system, relative to f32.
//!
//! `cargo bench -p affine-core --bench ops`; with the inari comparison:
//! `RUSTFLAGS="-C target-cpu=haswell" cargo bench -p affine-core --bench ops --features compare-inari`.
//!
//! Each benchmark runs a short *dependent* chain (the result of one operation
//! feeds the next) so that the measured time is latency, as in a shader, and
//! the optimizer cannot drop or batch the work.

use std::hint::black_box;

use affine_core::{affine, Affine, Deriv, Grad, Interval, Raa, Scalar};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

/// The chain the issue names: mul, add, sqrt, mul, div.
fn chain<S: Scalar>(x: &S, y: &S) -> S {
    let a = x.clone() * y.clone();
    let b = a + x.clone();
    let c = b.abs().sqrt();
    let d = c * y.clone();
    d / x.add_f32(4.0)
}

/// The fixed chain of the speed targets, on the inputs `u`, `v` of a texel:
/// `x = 10u + 3v; y = sin(x) cos(7v) + sqrt(u^2 + v^2 + 1); z = exp(0.1 y) y - x u`.
fn texel_chain<S: Scalar>(u: &S, v: &S) -> S {
    let x = u.mul_f32(10.0) + v.mul_f32(3.0);
    let y = x.sin() * v.mul_f32(7.0).cos() + (u.sqr() + v.sqr()).add_f32(1.0).sqrt();
    y.mul_f32(0.1).exp() * y.clone() - x * u.clone()
}

/// [`texel_chain`] on a point and on a texel of 1/512 at `(0.3, 0.6)` on every
/// range type: the ratios to the f64 point of BENCHMARKS.md.
fn chains(c: &mut Criterion) {
    let (u0, v0, w) = (0.3, 0.6, 1.0 / 512.0);
    let mut g = c.benchmark_group("texel_chain");
    g.bench_function("f64", |b| {
        b.iter(|| texel_chain(black_box(&(u0 + 0.5 * w)), black_box(&(v0 + 0.5 * w))))
    });
    let (iu, iv) = (Interval::new(u0, u0 + w), Interval::new(v0, v0 + w));
    g.bench_function("Interval", |b| {
        b.iter(|| texel_chain(black_box(&iu), black_box(&iv)))
    });
    let (au, av) = (
        Affine::from_range(u0, u0 + w),
        Affine::from_range(v0, v0 + w),
    );
    g.bench_function("Affine", |b| {
        b.iter(|| texel_chain(black_box(&au), black_box(&av)))
    });
    let (ru, rv) = (Raa::from_range_u(u0, u0 + w), Raa::from_range_v(v0, v0 + w));
    g.bench_function("Raa", |b| {
        b.iter(|| texel_chain(black_box(&ru), black_box(&rv)))
    });
    g.finish();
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
    let (rx, ry) = (
        Raa::from_range_u(0.55, 0.65),
        Raa::from_range_v(0.35, 0.45) + Raa::from_range_u(0.0, 0.01),
    );
    bench_type(c, "Raa", rx, ry);
    let drx = Deriv::new(rx, rx.add_f32(0.01), rx.add_f32(0.02));
    let dry = Deriv::new(ry, ry.add_f32(0.01), ry.add_f32(0.02));
    bench_type(c, "Deriv<Raa>", drx, dry);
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
criterion_group!(benches, ops, chains, inari_ops);
#[cfg(not(feature = "compare-inari"))]
criterion_group!(benches, ops, chains);
criterion_main!(benches);
