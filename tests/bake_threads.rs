//! Determinism across thread counts: bakes of every classic shader with 1, 2 and 8
//! worker threads (rayon pools built by `BakeOptions::threads`) give the same cells
//! bit for bit, the same evaluation counts and the same soundness check, in
//! interval and affine, flat and hierarchical; the EXR file of a bake has the
//! same bytes every time it is written; and a bake on 1 and on 2 threads writes the
//! same bytes in every file (the stats file but for its timings and thread count),
//! which the merge of a sharded bake relies on (`tests/shards.rs`).
//!
//! The size is 33 texels at rate 1: 9 tiles (16 x 16, the unit of parallel work, and
//! the slivers of the last row and column; in hierarchical mode each tile is a root
//! cell), so 8 threads really run tiles concurrently and finish them out of order.
//! `tests/bake_modes.rs` checks 1 against 2 threads on a few shaders; this covers the
//! whole registry and 8 threads. Ignored in unoptimized builds (minutes there):
//! `cargo test --release --test bake_threads`.

use affine_shaders::bake::{bake, Bake, BakeOptions, Method, Texel};
use affine_shaders::shaders_stdlib::shaders::registry;
use affine_shaders::Scene;

/// Every float of a cell, as bits (so `-0.0 != 0.0` and NaN payloads count).
fn bits(t: &Texel) -> Vec<u64> {
    [t.mean, t.lo, t.hi, t.mean_lo, t.mean_hi]
        .iter()
        .flat_map(|a| a.map(f64::to_bits))
        .collect()
}

/// Asserts that `a` and `b` are the same bake (cells, counts, check).
fn same(a: &Bake, b: &Bake, what: &str) {
    assert_eq!(a.cells.len(), b.cells.len(), "{what}");
    let m = a.cells_per_side();
    for (k, (x, y)) in a.cells.iter().zip(&b.cells).enumerate() {
        assert_eq!(
            bits(x),
            bits(y),
            "{what}: cell ({}, {}) differs:\n{x:?}\n{y:?}",
            k as u32 % m,
            k as u32 / m
        );
    }
    let (s, t) = (&a.stats, &b.stats);
    assert_eq!(s.evaluations, t.evaluations, "{what}");
    assert_eq!(s.checked, t.checked, "{what}");
    assert_eq!(
        s.sound.map(f64::to_bits),
        t.sound.map(f64::to_bits),
        "{what}"
    );
    assert_eq!(s.unbounded, t.unbounded, "{what}");
    assert_eq!(s.within_5.to_bits(), t.within_5.to_bits(), "{what}");
    assert_eq!(s.within_1.to_bits(), t.within_1.to_bits(), "{what}");
    assert_eq!(s.mean_error.to_bits(), t.mean_error.to_bits(), "{what}");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "about 150 bakes: minutes without optimizations; run with --release"
)]
fn one_two_and_eight_threads_bake_every_shader_bit_for_bit() {
    let scene = Scene::default();
    let mut bakes = 0;
    for e in registry() {
        let shader = (e.make)();
        for method in [Method::Interval, Method::Affine] {
            for threshold in [None, Some(0.05)] {
                let run = |threads: usize| {
                    let o = BakeOptions {
                        size: 33,
                        method,
                        threshold,
                        check_samples: 1,
                        threads: Some(threads),
                        ..BakeOptions::default()
                    };
                    bake(&scene, shader.as_ref(), &o)
                };
                let one = run(1);
                assert_eq!(one.stats.threads, 1);
                assert_eq!(one.stats.sound, Some(1.0), "{} {method}", e.name);
                for n in [2, 8] {
                    let other = run(n);
                    assert_eq!(other.stats.threads, n);
                    same(
                        &one,
                        &other,
                        &format!("{} {method} {threshold:?}: 1 vs {n} threads", e.name),
                    );
                }
                bakes += 3;
            }
        }
    }
    assert_eq!(bakes, registry().len() * 12);
}

/// The EXR of a bake has the same bytes however its blocks were compressed: the
/// encoder compresses tiles in parallel, and the file stores them in increasing
/// line order, not in the order they finished (what shards and merges rely on).
#[test]
fn the_exr_file_has_the_same_bytes_every_time() {
    let scene = Scene::default();
    let shader = registry()
        .iter()
        .find(|e| e.name == "checker")
        .map(|e| (e.make)())
        .expect("checker is in the registry");
    // 300 x 300: 25 tiles of 64 x 64, compressed concurrently.
    let o = BakeOptions {
        size: 300,
        method: Method::Interval,
        check_samples: 0,
        ..BakeOptions::default()
    };
    let first = bake(&scene, shader.as_ref(), &o);
    let again = bake(
        &scene,
        shader.as_ref(),
        &BakeOptions {
            threads: Some(1),
            ..o
        },
    );
    let bytes = affine_shaders::output::bounds_exr(&first).unwrap();
    for k in 0..8 {
        let b = if k % 2 == 0 { &first } else { &again };
        assert!(
            affine_shaders::output::bounds_exr(b).unwrap() == bytes,
            "write {k} differs from the first"
        );
    }
}

/// The stats file's JSON without the fields that are the run's own (README.md,
/// *Baking*): the timings and the thread count.
fn stats_without_run_fields(bytes: &[u8]) -> serde_json::Value {
    let mut v: serde_json::Value = serde_json::from_slice(bytes).expect("stats JSON");
    let map = v.as_object_mut().expect("an object");
    for k in ["seconds", "micros_per_cell", "check_seconds", "threads"] {
        assert!(map.remove(k).is_some(), "the stats file has {k}");
    }
    v
}

/// Every file a bake writes is the same bytes on 1 and on 2 threads: the three
/// PNGs and the EXR file byte for byte, the stats file but for its run fields
/// (which do differ: `threads` is 1 and 2).
#[test]
fn one_and_two_threads_write_the_same_files() {
    let scene = Scene::default();
    let cases = [
        (
            "wood",
            BakeOptions {
                size: 48,
                ..BakeOptions::default()
            },
        ),
        (
            "bump",
            BakeOptions {
                size: 40,
                threshold: Some(0.05),
                ..BakeOptions::default()
            },
        ),
        (
            "matte",
            BakeOptions {
                size: 20,
                rate: 2,
                refine: 2,
                ..BakeOptions::default()
            },
        ),
    ];
    let root = std::env::temp_dir().join(format!("bake-threads-files-{}", std::process::id()));
    for (name, o) in cases {
        let e = registry()
            .iter()
            .find(|e| e.name == name)
            .expect("in the registry");
        let shader = (e.make)();
        let write = |threads: usize| {
            let b = bake(
                &scene,
                shader.as_ref(),
                &BakeOptions {
                    threads: Some(threads),
                    ..o.clone()
                },
            );
            let dir = root.join(format!("{name}-{threads}"));
            affine_shaders::output::write_all(&scene, &b, &dir).unwrap()
        };
        let (one, two) = (write(1), write(2));
        assert_eq!(one.len(), 5);
        for (a, b) in one.iter().zip(&two) {
            let (x, y) = (std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
            if a.extension().is_some_and(|e| e == "json") {
                assert_eq!(
                    stats_without_run_fields(&x),
                    stats_without_run_fields(&y),
                    "{a:?}"
                );
                assert_ne!(x, y, "{a:?}: the thread counts are in it");
            } else {
                assert!(x == y, "{name}: {a:?} and {b:?} differ");
            }
        }
    }
    let _ = std::fs::remove_dir_all(&root);
}
