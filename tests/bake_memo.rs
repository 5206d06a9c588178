//! `bake_flat_then_hierarchical` (the figures job's pair of bakes, the second
//! taking the cells it evaluates on its own from the first) gives bit for bit the
//! two bakes made one after the other without it: every cell, every count and
//! statistic but the timings, on shaders of each kind (no derivatives, noise with
//! a mip pyramid, divided differences, `Grad` at twice the rate, refinement) and
//! at a threshold other than the cascade's, where nothing is shared. Ignored in
//! unoptimized builds: `cargo test --release --test bake_memo`.

use affine_shaders::bake::{bake, bake_flat_then_hierarchical, Bake, BakeOptions, Stats, Texel};
use affine_shaders::shaders_stdlib::shaders::find;
use affine_shaders::Scene;

/// Every float of a cell, as bits.
fn bits(t: &Texel) -> Vec<u64> {
    [t.mean, t.lo, t.hi, t.mean_lo, t.mean_hi]
        .iter()
        .flat_map(|a| a.map(f64::to_bits))
        .collect()
}

/// The statistics without what depends on the run (times, threads).
fn untimed(s: &Stats) -> Stats {
    Stats {
        seconds: 0.0,
        micros_per_cell: 0.0,
        check_seconds: 0.0,
        threads: 0,
        ..s.clone()
    }
}

fn same(a: &Bake, b: &Bake, what: &str) {
    assert_eq!(a.cells.len(), b.cells.len(), "{what}");
    for (k, (x, y)) in a.cells.iter().zip(&b.cells).enumerate() {
        assert_eq!(bits(x), bits(y), "{what}: cell {k} differs:\n{x:?}\n{y:?}");
    }
    assert_eq!(untimed(&a.stats), untimed(&b.stats), "{what}");
    assert_eq!(a.mips.len(), b.mips.len(), "{what}");
}

fn check(name: &str, options: BakeOptions, threshold: f64) {
    let scene = Scene::default();
    let shader = (find(name).expect("a stdlib shader").make)();
    let (flat, hier) = bake_flat_then_hierarchical(&scene, shader.as_ref(), &options, threshold);
    let what = format!("{name} {options:?} at {threshold}");
    same(
        &flat,
        &bake(&scene, shader.as_ref(), &options),
        &format!("flat: {what}"),
    );
    let alone = BakeOptions {
        threshold: Some(threshold),
        check_samples: 0,
        mips: false,
        ..options
    };
    same(
        &hier,
        &bake(&scene, shader.as_ref(), &alone),
        &format!("hierarchical: {what}"),
    );
    assert_eq!(hier.stats.mode, "hierarchical");
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "a dozen bakes: slow without optimizations; run with --release"
)]
fn the_pair_of_bakes_is_the_two_bakes_bit_for_bit() {
    let base = BakeOptions {
        size: 33,
        threads: Some(2),
        ..BakeOptions::default()
    };
    check("matte", base.clone(), 0.01);
    check("screen", base.clone(), 0.01);
    check("bump", base.clone(), 0.01);
    check(
        "wood",
        BakeOptions {
            size: 32,
            mips: true,
            ..base.clone()
        },
        0.01,
    );
    check(
        "bluemarble",
        BakeOptions {
            size: 12,
            rate: 2,
            ..base.clone()
        },
        0.01,
    );
    check(
        "plastic",
        BakeOptions {
            refine: 2,
            ..base.clone()
        },
        0.01,
    );
    // Another threshold: the cascade's second stage and the refinement limit
    // differ, so the cells are made twice (and must still agree with `bake`).
    check("wood", base, 0.05);
}
