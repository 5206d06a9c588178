//! Bakes of every classic shader at small sizes: soundness, determinism across
//! thread counts, the mean bound, and hierarchical mode against flat mode.

use affine_shaders::bake::{bake, BakeOptions, Method, Texel};
use affine_shaders::shaders_stdlib::shaders::{find, registry};
use affine_shaders::Scene;

mod bake_support;
use bake_support::{opts, run};

fn bits(t: &Texel) -> Vec<u64> {
    [t.mean, t.lo, t.hi, t.mean_lo, t.mean_hi]
        .iter()
        .flat_map(|a| a.map(f64::to_bits))
        .collect()
}

#[test]
fn interval_and_affine_bakes_are_sound_for_every_shader() {
    for e in registry() {
        for method in [Method::Interval, Method::Affine] {
            let b = run(e.name, &opts(64, method));
            assert_eq!(
                b.stats.sound,
                Some(1.0),
                "{} {method}: {:?}",
                e.name,
                b.stats
            );
            assert_eq!(b.stats.checked, 64 * 64 * 4 * 3);
            assert!((0.0..=1.0).contains(&b.stats.within_5));
            assert!(b.stats.within_1 <= b.stats.within_5);
            for t in &b.cells {
                for c in 0..3 {
                    assert!(
                        t.lo[c] <= t.mean[c] && t.mean[c] <= t.hi[c],
                        "{}: {t:?}",
                        e.name
                    );
                    assert!(t.mean_lo[c] <= t.mean_hi[c], "{}: {t:?}", e.name);
                    // The mean bound is never looser than the range by more than rounding.
                    assert!(t.mean_lo[c] >= t.lo[c] - 1e-12 && t.mean_hi[c] <= t.hi[c] + 1e-12);
                }
            }
        }
    }
}

#[test]
fn no_enclosure_is_below_the_sampled_floor() {
    // A sound enclosure is at least as wide as the sampled variation of its cell,
    // so on the same cells our fractions can never exceed the floor's.
    use affine_shaders::bake::floor::sampled_floor;
    let scene = Scene::default();
    for name in ["screen", "wood", "bump", "bluemarble"] {
        let shader = (find(name).unwrap().make)();
        for (method, rate) in [
            (Method::Affine, 1),
            (Method::Interval, 1),
            (Method::Affine, 2),
        ] {
            let o = BakeOptions {
                rate,
                ..opts(32, method)
            };
            let b = bake(&scene, shader.as_ref(), &o);
            let f = sampled_floor(&scene, shader.as_ref(), &b, 64, 5);
            assert_eq!((f.cells, f.samples_per_cell), (64, 25));
            assert!(
                f.ours_5 <= f.floor_5 && f.ours_1 <= f.floor_1,
                "{name} {method} x{rate}: {f:?}"
            );
            assert!(f.floor_1 <= f.floor_5 && f.floor_5 <= 1.0, "{f:?}");
        }
    }
}

#[test]
fn one_and_two_threads_give_the_same_bake_bit_for_bit() {
    for name in ["screen", "bluemarble", "bump", "wood"] {
        for threshold in [None, Some(0.05)] {
            let mut o = BakeOptions {
                threshold,
                threads: Some(1),
                ..opts(32, Method::Affine)
            };
            let one = run(name, &o);
            o.threads = Some(2);
            let two = run(name, &o);
            assert_eq!(two.stats.threads, 2);
            for (a, b) in one.cells.iter().zip(&two.cells) {
                assert_eq!(bits(a), bits(b), "{name} {threshold:?}");
            }
            assert_eq!(one.stats.evaluations, two.stats.evaluations);
            assert_eq!(one.stats.sound, two.stats.sound);
        }
    }
}

#[test]
fn the_mean_bound_holds_the_monte_carlo_mean() {
    let scene = Scene::default();
    for name in ["wood", "bluemarble", "bump", "screen"] {
        let shader = (find(name).unwrap().make)();
        // 16 x 16: at 8 x 8 blue marble's ranges, cut by its unit normal's cosine
        // bound (analyze/unit.rs), are no wider than its mean bounds anywhere.
        let n = 16u32;
        let b = bake(&scene, shader.as_ref(), &opts(n, Method::Affine));
        let mut tighter = 0;
        for j in 0..n {
            for i in 0..n {
                let t = b.cell(i, j);
                let k = 400;
                let mut rng = affine_shaders::bake::rng::SplitMix::new(9, (j * n + i) as u64, 5);
                let (mut sum, mut sq) = ([0.0; 3], [0.0; 3]);
                for _ in 0..k {
                    let u = (i as f64 + rng.unit()) / n as f64;
                    let v = (j as f64 + rng.unit()) / n as f64;
                    let x = scene.shade_dyn::<f64>(
                        shader.as_ref(),
                        &u,
                        &v,
                        1.0 / n as f32,
                        1.0 / n as f32,
                    );
                    for (c, y) in [x.ci.r, x.ci.g, x.ci.b].into_iter().enumerate() {
                        sum[c] += y;
                        sq[c] += y * y;
                    }
                }
                for c in 0..3 {
                    let mean = sum[c] / k as f64;
                    let sd = (sq[c] / k as f64 - mean * mean).max(0.0).sqrt();
                    // Four standard errors of the Monte Carlo estimate.
                    let slack = 4.0 * sd / (k as f64).sqrt() + 1e-9;
                    assert!(
                        mean >= t.mean_lo[c] - slack && mean <= t.mean_hi[c] + slack,
                        "{name} ({i}, {j}) channel {c}: MC mean {mean} outside [{}, {}]",
                        t.mean_lo[c],
                        t.mean_hi[c]
                    );
                    if t.mean_hi[c] - t.mean_lo[c] < t.hi[c] - t.lo[c] - 1e-12 {
                        tighter += 1;
                    }
                }
            }
        }
        assert!(
            tighter > 0,
            "{name}: the mean bound is never tighter than the range"
        );
    }
}

#[test]
fn hierarchical_agrees_with_flat_where_flat_is_within_the_threshold() {
    let e = 0.05;
    for name in ["screen", "wood", "bump", "matte", "checker"] {
        let flat = run(name, &opts(64, Method::Affine));
        let hier = run(
            name,
            &BakeOptions {
                threshold: Some(e),
                ..opts(64, Method::Affine)
            },
        );
        assert_eq!(hier.stats.sound, Some(1.0), "{name}");
        assert_eq!(hier.stats.mode, "hierarchical");
        for (f, h) in flat.cells.iter().zip(&hier.cells) {
            if f.max_error() < e {
                assert!(h.max_error() < e, "{name}: flat {f:?} hier {h:?}");
                for c in 0..3 {
                    // Both enclose the same values: they intersect, and the means differ
                    // by at most the two widths.
                    assert!(
                        h.lo[c] <= f.hi[c] && f.lo[c] <= h.hi[c],
                        "{name}: {f:?} {h:?}"
                    );
                    assert!((h.mean[c] - f.mean[c]).abs() <= 2.0 * e);
                    assert!(h.mean_lo[c] <= f.mean_hi[c] && f.mean_lo[c] <= h.mean_hi[c]);
                }
            }
        }
        assert_eq!(
            hier.stats.evaluations_saved,
            hier.stats.flat_evaluations as i64 - hier.stats.evaluations as i64
        );
    }
    // A shader that is constant over large areas saves evaluations.
    let o = BakeOptions {
        threshold: Some(e),
        ..opts(64, Method::Affine)
    };
    let hier = bake(&Scene::default(), &HalfFlat, &o);
    assert!(hier.stats.evaluations_saved > 0, "{:?}", hier.stats);
    assert_eq!(hier.stats.sound, Some(1.0));
}

/// Eroded's `2 x 2` blocks hand no cell a value (its wide octaves' error part does
/// not shrink with the block): after a few in a row, a tile stops trying them,
/// so the hierarchy costs about its flat bake (it tried every one: 1.25x).
#[test]
fn futile_two_by_two_blocks_stop_being_tried() {
    let hier = run(
        "eroded",
        &BakeOptions {
            threshold: Some(0.01),
            ..opts(64, Method::Affine)
        },
    );
    let s = &hier.stats;
    assert_eq!(s.sound, Some(1.0));
    assert!(
        (s.evaluations as f64) <= 1.03 * s.flat_evaluations as f64,
        "{} evaluations against the flat bake's {}",
        s.evaluations,
        s.flat_evaluations
    );
}

affine_shaders::shader! {
    /// Constant red for s < 0.5, a gradient in t beyond.
    pub surface half_flat() {
        if s < 0.5 { Ci = color(1.0, 0.0, 0.0); } else { Ci = Cs * t; }
    }
}

#[test]
fn hierarchical_interval_is_sound() {
    let b = run(
        "screen",
        &BakeOptions {
            threshold: Some(0.05),
            ..opts(32, Method::Interval)
        },
    );
    assert_eq!(b.stats.sound, Some(1.0));
}

#[test]
fn twice_the_rate_counts_sample_cells() {
    let one = run("wood", &opts(16, Method::Affine));
    let two = run(
        "wood",
        &BakeOptions {
            rate: 2,
            ..opts(16, Method::Affine)
        },
    );
    assert_eq!(two.cells.len(), 4 * one.cells.len());
    assert_eq!(two.stats.evaluations, 4 * 16 * 16);
    assert_eq!(two.stats.sound, Some(1.0));
    // Smaller cells, smaller errors.
    assert!(
        two.stats.mean_error < one.stats.mean_error,
        "{:?} {:?}",
        one.stats,
        two.stats
    );
    // A texel is the merge of its cells: it holds each of them.
    let t = two.texel(3, 5);
    for k in 0..4 {
        let c = two.cell(6 + k % 2, 10 + k / 2);
        for ch in 0..3 {
            assert!(t.lo[ch] <= c.lo[ch] && c.hi[ch] <= t.hi[ch]);
        }
    }
}

#[test]
fn point_and_monte_carlo_are_estimates() {
    let p = run("screen", &opts(16, Method::Point));
    assert_eq!(p.stats.evaluations, 256);
    assert_eq!(p.stats.within_5, 1.0); // a point has no width...
    assert!(p.stats.sound.unwrap() < 1.0); // ...and no guarantee
    let m = run("screen", &opts(16, Method::MonteCarlo(8)));
    assert_eq!(m.stats.evaluations, 256 * 8);
    let s = m.stats.sound.unwrap();
    assert!(s > p.stats.sound.unwrap() && s <= 1.0);
}

#[test]
fn methods_parse_and_print() {
    for s in ["point", "mc:16", "interval", "affine", "raa", "cascade"] {
        assert_eq!(s.parse::<Method>().unwrap().to_string(), s);
    }
    for s in ["mc:0", "mc:", "mc:x", "affine2", "", "mc:70000"] {
        let e = s.parse::<Method>().unwrap_err();
        assert!(e.contains("valid methods are point, mc:K"), "{e}");
    }
    let mut o = opts(0, Method::Affine);
    assert!(o.validate().unwrap_err().contains("out of range"));
    o.size = 16;
    o.threshold = Some(-1.0);
    assert!(o.validate().is_err());
    o.threshold = Some(0.1);
    o.method = Method::Point;
    assert!(o
        .validate()
        .unwrap_err()
        .contains("interval, affine, raa or cascade"));
}
