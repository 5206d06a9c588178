//! Whole bakes: flat against hierarchical mode (threshold 0.01), one against two
//! worker threads, affine at 64 x 64 (no soundness check), on `wood` (figure 3)
//! and `screen` (figure 2).
//!
//! `cargo bench --bench bake`. The parallel speed-up is `flat_1t / flat_2t`; on a
//! 2-core machine shared with builds it is only as good as the idle core.

mod common;

use criterion::{black_box, Criterion, Throughput};

use affine_shaders::shaders_stdlib::shaders::find;
use affine_shaders::{bake, BakeOptions, Method, Scene};

/// The bake side.
const SIZE: u32 = 64;

fn bakes(c: &mut Criterion) {
    let scene = Scene::default();
    for name in ["wood", "screen"] {
        let shader = (find(name).expect("a classic shader").make)();
        let mut g = c.benchmark_group(format!("bake/{name}_{SIZE}"));
        g.throughput(Throughput::Elements(SIZE as u64 * SIZE as u64));
        g.sample_size(10);
        for (mode, threshold) in [("flat", None), ("hier", Some(0.01))] {
            for threads in [1usize, 2] {
                let o = BakeOptions {
                    size: SIZE,
                    method: Method::Affine,
                    threshold,
                    check_samples: 0,
                    threads: Some(threads),
                    ..BakeOptions::default()
                };
                g.bench_function(format!("{mode}_{threads}t"), |b| {
                    b.iter(|| {
                        bake(&scene, shader.as_ref(), black_box(&o))
                            .stats
                            .evaluations
                    })
                });
            }
        }
        g.finish();
    }
}

quick_group!(benches, bakes);
criterion::criterion_main!(benches);
