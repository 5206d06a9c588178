//! Point noise speed: our f32 / f64 3-D gradient noise against the `noise`
//! crate's `Perlin` (noise-rs, `NoiseFn<f64, 3>`), plus the range types for
//! scale. Each iteration evaluates 1024 pseudo-random points in `[-64, 64]^3`.
//!
//! `cargo bench -p shaders-stdlib --bench noise`; the ratio of
//! `noise_rs_perlin_f64` to `ours_f32` is the speed-up reported in the docs.
//!
//! Measured on the shared 2-core development machine (2026-12-14, under
//! varying load from parallel builds): ours_f32 25-31 ns per point, ours_f64
//! 38-43 ns, noise-rs `Perlin` 160-165 ns, so **5.3-6.3x faster** in the two
//! quiet runs (4x in a loaded one); an Interval texel box 4.6 us, an Affine
//! texel (three coordinates over two symbols) 10 us.

use affine_core::affine::Affine;
use affine_core::{Interval, Vec3};
use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use noise::{NoiseFn, Perlin};
use shaders_stdlib::noise::Noise;
use test_rng::{Random, XorShift64};

fn points() -> Vec<[f64; 3]> {
    let mut rng = XorShift64::new(0x2545F4914F6CDD1D);
    let mut r = || rng.next_f64() * 128.0 - 64.0;
    (0..1024).map(|_| [r(), r(), r()]).collect()
}

fn bench(c: &mut Criterion) {
    let pts = points();
    let pf: Vec<Vec3<f32>> = pts
        .iter()
        .map(|p| Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32))
        .collect();
    let pd: Vec<Vec3<f64>> = pts.iter().map(|p| Vec3::new(p[0], p[1], p[2])).collect();
    let perlin = Perlin::new(0);
    let mut g = c.benchmark_group("noise3");
    g.throughput(Throughput::Elements(pts.len() as u64));
    g.bench_function("ours_f32", |b| {
        b.iter(|| {
            let mut s = 0.0f32;
            for p in pf.iter() {
                s += f32::snoise3(black_box(p));
            }
            s
        })
    });
    g.bench_function("ours_f64", |b| {
        b.iter(|| {
            let mut s = 0.0f64;
            for p in pd.iter() {
                s += f64::snoise3(black_box(p));
            }
            s
        })
    });
    g.bench_function("noise_rs_perlin_f64", |b| {
        b.iter(|| {
            let mut s = 0.0f64;
            for p in pts.iter() {
                s += perlin.get(black_box(*p));
            }
            s
        })
    });
    g.finish();

    let boxes: Vec<Vec3<Interval>> = pd
        .iter()
        .map(|p| p.map(|x| Interval::new(*x, *x + 1.0 / 512.0)))
        .collect();
    let mut g = c.benchmark_group("noise3_range");
    g.throughput(Throughput::Elements(pts.len() as u64));
    g.bench_function("interval_texel", |b| {
        b.iter(|| {
            let mut s = 0.0f64;
            for p in boxes.iter() {
                s += Interval::snoise3(black_box(p)).hi();
            }
            s
        })
    });
    let forms: Vec<Vec3<Affine>> = pd
        .iter()
        .map(|p| {
            // A surface-like texel: three coordinates driven by two symbols.
            let (u, v) = (
                Affine::from_range(0.0, 1.0 / 512.0),
                Affine::from_range(0.0, 1.0 / 512.0),
            );
            Vec3::new(
                u.clone() + Affine::constant(p.x),
                v.clone() + Affine::constant(p.y),
                u * Affine::constant(0.5) + v * Affine::constant(0.5) + Affine::constant(p.z),
            )
        })
        .collect();
    g.bench_function("affine_texel", |b| {
        b.iter(|| {
            let mut s = 0.0f64;
            for p in forms.iter() {
                s += Affine::snoise3(black_box(p)).radius();
            }
            s
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
