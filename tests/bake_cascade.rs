//! The fixed-size carrier (`raa`) and the cascade (the default method): sound on
//! every classic shader, the cascade never looser than its first stage and as
//! tight as `interval` and `affine` wherever those stages ran, and hierarchical
//! mode on both.

use affine_shaders::bake::{BakeOptions, Method, Texel, CASCADE_THRESHOLD};
use affine_shaders::shaders_stdlib::shaders::registry;

mod bake_support;
use bake_support::{opts, run};

#[test]
fn the_cascade_is_the_default() {
    assert_eq!(BakeOptions::default().method, Method::Cascade);
    assert_eq!("raa".parse::<Method>(), Ok(Method::Raa));
    assert_eq!("cascade".parse::<Method>(), Ok(Method::Cascade));
    assert!(Method::Raa.guaranteed() && Method::Cascade.guaranteed());
    assert!("fast"
        .parse::<Method>()
        .unwrap_err()
        .contains("raa, cascade"));
}

#[test]
fn raa_and_cascade_bakes_are_sound_for_every_shader() {
    for e in registry() {
        for method in [Method::Raa, Method::Cascade] {
            let b = run(e.name, &opts(48, method));
            assert_eq!(
                b.stats.sound,
                Some(1.0),
                "{} {method}: {:?}",
                e.name,
                b.stats
            );
            for t in &b.cells {
                for c in 0..3 {
                    assert!(
                        t.lo[c] <= t.mean[c] && t.mean[c] <= t.hi[c],
                        "{}: {t:?}",
                        e.name
                    );
                    assert!(t.mean_lo[c] <= t.mean_hi[c], "{}: {t:?}", e.name);
                    assert!(!t.lo[c].is_nan() && !t.hi[c].is_nan());
                }
            }
        }
    }
}

#[test]
fn the_cascade_keeps_the_tighter_stage_and_counts_its_later_stages() {
    let inside = |c: &Texel, o: &Texel, k: usize| c.lo[k] >= o.lo[k] && c.hi[k] <= o.hi[k];
    for name in ["wood", "bluemarble", "plastic", "granite"] {
        let fast = run(name, &opts(40, Method::Raa));
        let full = run(name, &opts(40, Method::Affine));
        let ivl = run(name, &opts(40, Method::Interval));
        let cas = run(name, &opts(40, Method::Cascade));
        let (mut missed, mut changed, mut by_interval) = (0, 0, 0);
        for (((f, a), i), c) in fast
            .cells
            .iter()
            .zip(&full.cells)
            .zip(&ivl.cells)
            .zip(&cas.cells)
        {
            missed += (f.max_error() >= CASCADE_THRESHOLD) as u64;
            let same = (0..3).all(|k| (c.lo[k], c.hi[k]) == (f.lo[k], f.hi[k]));
            changed += !same as u64;
            by_interval += (0..3).any(|k| !inside(c, a, k)) as u64;
            for k in 0..3 {
                // Never looser than the first stage.
                assert!(inside(c, f, k), "{name}: {f:?} {c:?}");
                if !same {
                    // Where a later stage ran, never looser than it: the cell is
                    // inside the affine result, or the interval one.
                    assert!(
                        inside(c, a, k) || inside(c, i, k),
                        "{name}: {a:?} {i:?} {c:?}"
                    );
                }
            }
        }
        // The later stages run only on cells the first stage left too wide.
        let (second, interval) = (
            cas.stats.fallback_evaluations,
            cas.stats.interval_evaluations,
        );
        assert!(
            changed <= second + interval && second <= missed && interval <= missed,
            "{name}: {changed} {second} {interval} {missed}"
        );
        // Besides, the pilot (`src/bake/pilot.rs`): one cell in 64 on at most
        // its three stages.
        let pilot = cas.stats.evaluations - (40 * 40 + second + interval);
        assert!(pilot <= 3 * 40 * 40 / 32, "{name}: {pilot}");
        // The interval stage narrows some cells beyond the affine result.
        if name == "bluemarble" {
            assert!(by_interval > 0, "{name}");
        }
        // Skipped where it cannot help: the statistics at least the sparse form's.
        assert!(cas.stats.within_1 >= full.stats.within_1 - 1e-3, "{name}");
        assert!(cas.stats.within_5 >= full.stats.within_5 - 1e-3, "{name}");
    }
}

#[test]
fn divided_difference_shaders_cascade_straight_to_the_sparse_form() {
    // (stripes filters its step over the footprint from divided differences.)
    for name in ["eroded", "bump", "stripes"] {
        let full = run(name, &opts(24, Method::Affine));
        let cas = run(name, &opts(24, Method::Cascade));
        for (a, c) in full.cells.iter().zip(&cas.cells) {
            for k in 0..3 {
                assert!(c.lo[k] >= a.lo[k] && c.hi[k] <= a.hi[k], "{a:?} {c:?}");
                assert!(c.mean_lo[k] >= a.mean_lo[k] && c.mean_hi[k] <= a.mean_hi[k]);
            }
        }
        let interval = cas.stats.interval_evaluations;
        assert!(interval <= 24 * 24);
        assert_eq!(cas.stats.evaluations, 24 * 24 + interval);
        assert_eq!(cas.stats.fallback_evaluations, 24 * 24);
    }
}

#[test]
fn hierarchical_raa_and_cascade_agree_with_flat_within_the_threshold() {
    let e = 0.05;
    for method in [Method::Raa, Method::Cascade] {
        // bump and eroded: divided-difference shaders, whose cascade goes to
        // the sparse form directly, blocks and cells.
        for name in ["screen", "wood", "matte", "checker", "bump", "eroded"] {
            let flat = run(name, &opts(64, method));
            let hier = run(
                name,
                &BakeOptions {
                    threshold: Some(e),
                    ..opts(64, method)
                },
            );
            assert_eq!(hier.stats.sound, Some(1.0), "{name} {method}");
            for (f, h) in flat.cells.iter().zip(&hier.cells) {
                if f.max_error() < e {
                    assert!(h.max_error() < e, "{name} {method}: flat {f:?} hier {h:?}");
                }
                for c in 0..3 {
                    assert!(
                        h.lo[c] <= f.hi[c] && f.lo[c] <= h.hi[c],
                        "{name}: {f:?} {h:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn a_smooth_shader_saves_most_evaluations_with_the_restricted_test() {
    // matte varies smoothly: whole blocks pass once restricted to their cells.
    let flat = 128 * 128;
    let b = run(
        "matte",
        &BakeOptions {
            threshold: Some(0.05),
            check_samples: 0,
            ..opts(128, Method::Raa)
        },
    );
    assert!(b.stats.evaluations < flat / 2, "{:?}", b.stats);
    // A cell that misses the threshold kept its own flat evaluation.
    let f = run(
        "matte",
        &BakeOptions {
            check_samples: 0,
            ..opts(128, Method::Raa)
        },
    );
    for (h, f) in b.cells.iter().zip(&f.cells) {
        assert!(h.max_error() < 0.05 || h == f, "{h:?} {f:?}");
    }
}

#[test]
fn the_pilot_leaves_the_cascade_the_same_on_one_and_two_threads() {
    // Granite and screen take a pilot at 48^2 (src/bake/pilot.rs).
    for name in ["granite", "screen"] {
        let mut o = BakeOptions {
            threads: Some(1),
            ..opts(48, Method::Cascade)
        };
        let one = run(name, &o);
        o.threads = Some(2);
        let two = run(name, &o);
        for (a, b) in one.cells.iter().zip(&two.cells) {
            for c in 0..3 {
                let (x, y) = ((a.lo[c], a.hi[c], a.mean[c]), (b.lo[c], b.hi[c], b.mean[c]));
                assert_eq!(x, y, "{name}");
            }
        }
        assert_eq!(one.stats.evaluations, two.stats.evaluations, "{name}");
        assert_eq!(
            one.stats.fallback_evaluations, two.stats.fallback_evaluations,
            "{name}"
        );
    }
}
