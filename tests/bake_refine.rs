//! Sub-texel refinement (`BakeOptions::refine`): sound, never looser than the
//! bake it refines, tighter where it splits, counted, and valid only where it
//! means something.

use affine_shaders::bake::{BakeOptions, Method};
use affine_shaders::shaders_stdlib::shaders::find;
use affine_shaders::Scene;

mod bake_support;
use bake_support::{opts, run};

/// The bake of `name` with and without refinement down to `r x r`.
fn pair(name: &str, o: BakeOptions, r: u32) -> (affine_shaders::Bake, affine_shaders::Bake) {
    let plain = run(name, &o);
    let refined = run(name, &BakeOptions { refine: r, ..o });
    (plain, refined)
}

#[test]
fn refined_bakes_are_sound_and_never_looser() {
    for (name, method) in [
        ("wood", Method::Cascade),
        ("bump", Method::Cascade),
        ("bluemarble", Method::Raa),
        ("screen", Method::Affine),
        ("checker", Method::Interval),
    ] {
        let (plain, refined) = pair(name, opts(24, method), 4);
        assert_eq!(
            refined.stats.sound,
            Some(1.0),
            "{name}: {:?}",
            refined.stats
        );
        let mut narrower = 0;
        for (p, r) in plain.cells.iter().zip(&refined.cells) {
            for c in 0..3 {
                // Intersected with the cell's own bounds: never wider (NaN-free).
                assert!(
                    r.lo[c] >= p.lo[c] && r.hi[c] <= p.hi[c],
                    "{name}: {p:?} {r:?}"
                );
                assert!(r.mean_lo[c] >= p.mean_lo[c] && r.mean_hi[c] <= p.mean_hi[c]);
                assert!(
                    r.lo[c] <= r.mean[c] && r.mean[c] <= r.hi[c],
                    "{name}: {r:?}"
                );
                narrower += (r.hi[c] - r.lo[c] < p.hi[c] - p.lo[c]) as u32;
            }
        }
        assert!(narrower > 0, "{name}: refinement narrowed nothing");
        assert!(refined.stats.within_5 >= plain.stats.within_5, "{name}");
        assert!(refined.stats.within_1 >= plain.stats.within_1, "{name}");
        let s = &refined.stats;
        assert!(s.refine_evaluations > 0, "{name}: {s:?}");
        assert_eq!(s.refine, 4);
        assert_eq!(
            s.evaluations,
            plain.stats.evaluations + s.refine_evaluations,
            "{name}: the cells' own evaluations plus the sub-cells'"
        );
        assert_eq!(plain.stats.refine_evaluations, 0);
    }
}

#[test]
fn refined_mean_bounds_hold_the_dense_mean() {
    // The mean bound of a refined texel is the average of its parts' bounds: it
    // must hold the texel's mean, estimated densely (16 x 16 f64 samples).
    let shader = (find("wood").unwrap().make)();
    let scene = Scene::default();
    let o = BakeOptions {
        refine: 8,
        ..opts(16, Method::Cascade)
    };
    let b = run("wood", &o);
    let du = 1.0 / 16.0f32;
    for j in 0..16u32 {
        for i in 0..16u32 {
            let t = b.texel(i, j);
            let mut mean = [0.0f64; 3];
            for k in 0..256u32 {
                let u = (i as f64 + ((k % 16) as f64 + 0.5) / 16.0) / 16.0;
                let v = (j as f64 + ((k / 16) as f64 + 0.5) / 16.0) / 16.0;
                let p = scene.shade_dyn::<f64>(shader.as_ref(), &u, &v, du, du).ci;
                for (c, x) in [p.r, p.g, p.b].into_iter().enumerate() {
                    mean[c] += x / 256.0;
                }
            }
            for (c, m) in mean.into_iter().enumerate() {
                // The dense mean is an estimate: allow its own sampling error,
                // at most the texel's range over the sample count's square root.
                let slack = (t.hi[c] - t.lo[c]) / 16.0 + 1e-9;
                assert!(
                    t.mean_lo[c] - slack <= m && m <= t.mean_hi[c] + slack,
                    "texel ({i}, {j}) channel {c}: mean {m} outside [{}, {}]",
                    t.mean_lo[c],
                    t.mean_hi[c]
                );
            }
        }
    }
}

#[test]
fn refined_eroded_is_sound() {
    // Eroded's enclosures are mostly unbounded at small sizes; the parts that
    // split must still hold every sample.
    let b = run(
        "eroded",
        &BakeOptions {
            refine: 2,
            ..opts(12, Method::Cascade)
        },
    );
    assert_eq!(b.stats.sound, Some(1.0), "{:?}", b.stats);
}

#[test]
fn refinement_with_rate_and_hierarchy_is_sound() {
    for o in [
        BakeOptions {
            rate: 2,
            ..opts(16, Method::Cascade)
        },
        BakeOptions {
            threshold: Some(0.01),
            ..opts(32, Method::Cascade)
        },
    ] {
        let (plain, refined) = pair("wood", o, 2);
        assert_eq!(refined.stats.sound, Some(1.0), "{:?}", refined.stats);
        assert!(refined.stats.within_1 >= plain.stats.within_1);
        assert!(refined.stats.refine_evaluations > 0);
    }
}

#[test]
fn refine_is_validated() {
    let base = opts(8, Method::Cascade);
    for r in [0, 3, 5, 16] {
        let e = BakeOptions {
            refine: r,
            ..base.clone()
        }
        .validate()
        .unwrap_err();
        assert!(e.contains("refine") && e.contains("2, 4 or 8"), "{e}");
    }
    let e = BakeOptions {
        refine: 2,
        method: Method::MonteCarlo(4),
        ..base.clone()
    }
    .validate()
    .unwrap_err();
    assert!(e.contains("guaranteed method"), "{e}");
    assert!(BakeOptions { refine: 8, ..base }.validate().is_ok());
}
