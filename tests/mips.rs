//! The mip pyramid (`BakeOptions::mips`, `bake --mips`): every level's enclosures
//! hold the shader's values (dense `f64` sampling), every level's mean bound holds
//! the box filter of the finer level's means (they are the same integral) and the
//! finer mean bounds' average, the coarse levels take no evaluation, and the files
//! (`SHADER_mips.exr` with its mip levels, one PNG per level, the levels in the
//! stats) are written, the same bytes on 1 and 2 threads.

mod bake_support;
mod cli_support;

use affine_shaders::bake::mips::MipLevel;
use affine_shaders::bake::{BakeOptions, Method};
use affine_shaders::shaders_stdlib::shaders::find;
use affine_shaders::{Scene, Texel};
use bake_support::{opts, run};

/// `x` in `[lo, hi]` up to a relative `1e-9` (the bake check's tolerance).
fn within(x: f64, lo: f64, hi: f64) -> bool {
    let tol = 1e-9 * (1.0 + x.abs());
    x >= lo - tol && x <= hi + tol
}

fn mips(size: u32, method: Method, threshold: Option<f64>) -> BakeOptions {
    BakeOptions {
        threshold,
        check_samples: 2,
        mips: true,
        ..opts(size, method)
    }
}

/// The level's children of texel `(i, j)` of the next coarser level.
fn children(l: &MipLevel, i: u32, j: u32) -> [Texel; 4] {
    [
        *l.texel(2 * i, 2 * j),
        *l.texel(2 * i + 1, 2 * j),
        *l.texel(2 * i, 2 * j + 1),
        *l.texel(2 * i + 1, 2 * j + 1),
    ]
}

/// The parameter value of grid line `k` of `m` (as the bake computes it).
fn edge_of(k: u32, m: u32) -> f64 {
    k as f64 / m as f64
}

#[test]
fn levels_halve_down_to_one_texel_and_start_with_the_bake() {
    let b = run("wood", &mips(32, Method::Cascade, None));
    let sizes: Vec<u32> = b.mips.iter().map(|l| l.size).collect();
    assert_eq!(sizes, [32, 16, 8, 4, 2, 1]);
    assert_eq!(b.mips[0].texels, b.texels());
    let levels = b.stats.levels.as_ref().expect("level stats");
    assert_eq!(levels.len(), 6);
    assert_eq!(levels[0].within_5, b.stats.within_5);
    assert_eq!(levels[0].evaluations, b.stats.evaluations);
    for (k, l) in levels.iter().enumerate() {
        assert_eq!(l.level, k as u32);
        assert_eq!(l.size, 32 >> k);
        assert_eq!(l.sound, Some(1.0), "level {k}");
        assert_eq!(l.checked, 3 * 2 * (l.size as u64).pow(2), "level {k}");
        if k > 0 {
            assert_eq!(l.evaluations, 0, "coarse levels are merges");
            // A coarser texel spans more of the shader's variation.
            assert!(l.within_1 <= levels[k - 1].within_1 + 1e-12, "level {k}");
        }
    }
    let plain = run(
        "wood",
        &BakeOptions {
            mips: false,
            ..mips(32, Method::Cascade, None)
        },
    );
    assert!(plain.mips.is_empty() && plain.stats.levels.is_none());
    assert_eq!(
        plain.cells, b.cells,
        "the pyramid changes no texel of the bake"
    );
}

#[test]
fn each_mean_bound_holds_the_box_filter_of_the_finer_means() {
    for (name, method, threshold) in [
        ("wood", Method::Cascade, None),
        ("screen", Method::Raa, Some(0.05)),
        ("bump", Method::Interval, None),
        ("matte", Method::Affine, None),
    ] {
        let b = run(name, &mips(16, method, threshold));
        for w in b.mips.windows(2) {
            let (fine, coarse) = (&w[0], &w[1]);
            for j in 0..coarse.size {
                for i in 0..coarse.size {
                    let t = coarse.texel(i, j);
                    let kids = children(fine, i, j);
                    for c in 0..3 {
                        let filtered = kids.iter().map(|k| k.mean[c]).sum::<f64>() / 4.0;
                        let what = format!(
                            "{name} {method} level {} ({i}, {j}) channel {c}",
                            coarse.size
                        );
                        assert!(
                            within(filtered, t.mean_lo[c], t.mean_hi[c]),
                            "{what}: {filtered} outside [{}, {}]",
                            t.mean_lo[c],
                            t.mean_hi[c]
                        );
                        assert!(
                            within(t.mean[c], t.mean_lo[c], t.mean_hi[c]),
                            "{what}: the value outside its bound"
                        );
                        assert_eq!(t.mean[c], filtered, "{what}: the value is the box filter");
                        let lo = kids.iter().map(|k| k.mean_lo[c]).sum::<f64>() / 4.0;
                        let hi = kids.iter().map(|k| k.mean_hi[c]).sum::<f64>() / 4.0;
                        assert!(
                            t.mean_lo[c] <= lo && hi <= t.mean_hi[c],
                            "{what}: the bound is the children's average, rounded outward"
                        );
                        for k in &kids {
                            assert!(t.lo[c] <= k.lo[c] && k.hi[c] <= t.hi[c], "{what}: the hull");
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn every_level_encloses_dense_f64_samples() {
    let shader = (find("screen").unwrap().make)();
    let scene = Scene::default();
    let b = run("screen", &mips(16, Method::Cascade, None));
    for l in &b.mips[1..] {
        let n = l.size;
        let k = 64 / n; // samples per texel side
        for j in 0..n {
            for i in 0..n {
                let t = l.texel(i, j);
                for q in 0..k * k {
                    let u = edge_of(i, n)
                        + (edge_of(i + 1, n) - edge_of(i, n)) * ((q % k) as f64 + 0.5) / k as f64;
                    let v = edge_of(j, n)
                        + (edge_of(j + 1, n) - edge_of(j, n)) * ((q / k) as f64 + 0.5) / k as f64;
                    let r = scene.shade_dyn::<f64>(shader.as_ref(), &u, &v, 1.0 / 16.0, 1.0 / 16.0);
                    for (c, x) in [r.ci.r, r.ci.g, r.ci.b].into_iter().enumerate() {
                        assert!(
                            within(x, t.lo[c], t.hi[c]),
                            "level {n} ({i}, {j}) at ({u}, {v}) channel {c}: {x} outside [{}, {}]",
                            t.lo[c],
                            t.hi[c]
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn the_mip_files_are_written_and_the_same_on_one_and_two_threads() {
    let dir = cli_support::scratch("mips");
    let bytes = |threads: &str| {
        let out = format!("o{threads}");
        let (code, stdout, stderr) = cli_support::run(
            &dir,
            &[
                "bake",
                "checker",
                "--size",
                "16",
                "--mips",
                "--check",
                "1",
                "--threads",
                threads,
                "--out",
                &out,
            ],
        );
        assert_eq!(code, 0, "{stdout} {stderr}");
        assert!(stdout.contains("mip level 4 (1x1)"), "{stdout}");
        let d = dir.join(&out);
        let mut names: Vec<String> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        let files: Vec<(String, Vec<u8>)> = names
            .iter()
            .filter(|n| !n.ends_with("_stats.json"))
            .map(|n| (n.clone(), std::fs::read(d.join(n)).unwrap()))
            .collect();
        (names, files, d)
    };
    let (names, one, d1) = bytes("1");
    let mut expect: Vec<String> = [
        "checker.png",
        "checker_error.png",
        "checker_sphere.png",
        "checker_bounds.exr",
        "checker_mips.exr",
        "checker_stats.json",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain((0..5).map(|l| format!("checker_mip{l}.png")))
    .collect();
    expect.sort();
    assert_eq!(names, expect);
    let (_, two, _) = bytes("2");
    assert_eq!(one, two, "the same bake, the same bytes");

    // The EXR holds every level of all 15 channels, level 1 the pyramid's.
    let image = exr::prelude::read_all_data_from_file(d1.join("checker_mips.exr")).unwrap();
    let layer = &image.layer_data[0];
    assert_eq!(layer.channel_data.list.len(), 15);
    let b = run(
        "checker",
        &BakeOptions {
            check_samples: 1,
            ..mips(16, Method::Cascade, None)
        },
    );
    for ch in &layer.channel_data.list {
        let exr::prelude::Levels::Mip { level_data, .. } = &ch.sample_data else {
            panic!("{}: not mip-mapped", ch.name);
        };
        assert_eq!(level_data.len(), 5, "{}", ch.name);
        if ch.name.to_string() == "mean.R" {
            let l1: Vec<f32> = level_data[1].values_as_f32().collect();
            // Image row 0 is the top (t upward): texel row size - 1.
            assert_eq!(l1[0], b.mips[1].texel(0, 7).mean[0] as f32);
        }
    }
    // The PNG of level 2 is 4 x 4; the stats list every level.
    let png = image::open(d1.join("checker_mip2.png")).unwrap();
    assert_eq!((png.width(), png.height()), (4, 4));
    let stats: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d1.join("checker_stats.json")).unwrap()).unwrap();
    let levels = stats["levels"].as_array().unwrap();
    assert_eq!(levels.len(), 5);
    assert_eq!(levels[4]["size"], 1);
    assert_eq!(levels[4]["sound"], 1.0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bake_without_mips_has_no_levels_in_its_stats() {
    let dir = cli_support::scratch("nomips");
    let (code, _, stderr) = cli_support::run(&dir, &["bake", "matte", "--size", "8", "--out", "o"]);
    assert_eq!(code, 0, "{stderr}");
    let json = std::fs::read_to_string(dir.join("o/matte_stats.json")).unwrap();
    assert!(!json.contains("levels"), "{json}");
    assert!(!dir.join("o/matte_mips.exr").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
