//! Cost per texel of every classic shader on `Scene::default()`: one `f32` point
//! sample, an interval texel, an affine texel, a fixed-size (`raa`) texel, and for
//! the derivative shaders the affine and raa texels with each derivative carrier
//! (`Deriv`, `Grad`).
//!
//! `cargo bench --bench texel`. Each iteration shades the 16 fixed texels of
//! `common::regions` (texels of 1/512 on the sphere); criterion reports the time
//! per iteration and the throughput in texels per second. The affine / point and
//! interval / point ratios of BENCHMARKS.md are medians of these times.

mod common;

use criterion::{black_box, Criterion, Throughput};

use affine_shaders::Scene;

fn texels(c: &mut Criterion) {
    let scene = Scene::default();
    let regions = common::regions();
    for e in common::classic() {
        let shader = (e.make)();
        let sh = shader.as_ref();
        let mut g = c.benchmark_group(format!("texel/{}", e.name));
        g.throughput(Throughput::Elements(regions.len() as u64));
        g.bench_function("point", |b| {
            b.iter(|| {
                regions
                    .iter()
                    .map(|r| common::point(&scene, sh, black_box(r)))
                    .sum::<f32>()
            })
        });
        g.bench_function("interval", |b| {
            b.iter(|| {
                regions
                    .iter()
                    .map(|r| common::interval(&scene, sh, black_box(r)))
                    .sum::<f64>()
            })
        });
        g.bench_function("affine", |b| {
            b.iter(|| {
                regions
                    .iter()
                    .map(|r| common::affine(&scene, sh, black_box(r)))
                    .sum::<f64>()
            })
        });
        g.bench_function("raa", |b| {
            b.iter(|| {
                regions
                    .iter()
                    .map(|r| common::raa(&scene, sh, black_box(r)))
                    .sum::<f64>()
            })
        });
        for (label, twin) in common::carrier_variants(e) {
            let tw = twin.as_ref();
            g.bench_function(label.clone(), |b| {
                b.iter(|| {
                    regions
                        .iter()
                        .map(|r| common::affine(&scene, tw, black_box(r)))
                        .sum::<f64>()
                })
            });
            g.bench_function(label.replace("affine", "raa"), |b| {
                b.iter(|| {
                    regions
                        .iter()
                        .map(|r| common::raa(&scene, tw, black_box(r)))
                        .sum::<f64>()
                })
            });
        }
        g.finish();
    }
}

quick_group!(benches, texels);
criterion::criterion_main!(benches);
