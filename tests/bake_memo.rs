//! `bake_sharing` (the figures job's bakes of a figure: flat, hierarchical and
//! refined, the later ones taking the cells' staged results from the first)
//! gives bit for bit the bakes made one after the other without it: every cell,
//! every count and statistic but the timings, on shaders of each kind (no
//! derivatives, noise with a mip pyramid, divided differences, `Grad` at twice the
//! rate), refined at 2 and 4, and at a threshold other than the cascade's, where
//! the hierarchical bake shares nothing. Ignored in unoptimized builds: `cargo
//! test --release --test bake_memo`.

use affine_shaders::bake::{bake, bake_sharing, Bake, BakeOptions, Stats, Texel};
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

fn check(name: &str, options: BakeOptions, threshold: f64, refine: u32) {
    let scene = Scene::default();
    let shader = (find(name).expect("a stdlib shader").make)();
    let later = |o: BakeOptions| BakeOptions {
        check_samples: 0,
        mips: false,
        ..o
    };
    let then = [
        later(BakeOptions {
            threshold: Some(threshold),
            ..options.clone()
        }),
        later(BakeOptions {
            refine,
            ..options.clone()
        }),
    ];
    let (first, bakes) = bake_sharing(&scene, shader.as_ref(), &options, &then);
    let what = format!("{name} {options:?} at {threshold}, refined {refine}");
    same(
        &first,
        &bake(&scene, shader.as_ref(), &options),
        &format!("flat: {what}"),
    );
    for (b, o) in bakes.iter().zip(&then) {
        same(
            b,
            &bake(&scene, shader.as_ref(), o),
            &format!("{o:?}: {what}"),
        );
    }
    assert_eq!(bakes[0].stats.mode, "hierarchical");
    assert_eq!(bakes[1].stats.refine, refine);
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "three dozen bakes: slow without optimizations; run with --release"
)]
fn the_shared_bakes_are_the_bakes_alone_bit_for_bit() {
    let base = BakeOptions {
        size: 33,
        threads: Some(2),
        ..BakeOptions::default()
    };
    check("matte", base.clone(), 0.01, 2);
    check("screen", base.clone(), 0.01, 4);
    check("bump", base.clone(), 0.01, 2);
    check(
        "wood",
        BakeOptions {
            size: 32,
            mips: true,
            ..base.clone()
        },
        0.01,
        2,
    );
    check(
        "bluemarble",
        BakeOptions {
            size: 12,
            rate: 2,
            ..base.clone()
        },
        0.01,
        2,
    );
    // Another threshold: the hierarchical bake's cascade stages its cells
    // differently, so it makes them again (and must still agree with `bake`).
    check("plastic", base, 0.05, 2);
}
