//! The commands at small sizes: bake writes its five files, list and compare print.

mod cli_support;

use cli_support::{run, scratch};

#[test]
fn bake_writes_five_whole_files() {
    let dir = scratch("bake");
    let (code, stdout, stderr) = run(&dir, &["bake", "screen", "--size", "16", "--out", "o"]);
    assert_eq!(code, 0, "{stdout} {stderr}");
    let mut names: Vec<String> = std::fs::read_dir(dir.join("o"))
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "screen.png",
            "screen_bounds.exr",
            "screen_error.png",
            "screen_sphere.png",
            "screen_stats.json"
        ]
    );
    for png in ["screen.png", "screen_error.png", "screen_sphere.png"] {
        let img = image::open(dir.join("o").join(png)).expect(png).to_rgb8();
        assert!(img.width() >= 16 && img.height() >= 16);
    }
    let tex = image::open(dir.join("o/screen.png")).unwrap();
    assert_eq!((tex.width(), tex.height()), (16, 16));
    let exr = std::fs::read(dir.join("o/screen_bounds.exr")).unwrap();
    assert_eq!(&exr[..4], &[0x76, 0x2f, 0x31, 0x01], "OpenEXR magic");
    let img =
        exr::prelude::read_all_flat_layers_from_file(dir.join("o/screen_bounds.exr")).unwrap();
    let layer = &img.layer_data[0];
    assert_eq!((layer.size.0, layer.size.1), (16, 16));
    let channel = |name: &str| -> Vec<f32> {
        let c = layer
            .channel_data
            .list
            .iter()
            .find(|c| c.name.to_string() == name)
            .unwrap_or_else(|| panic!("channel {name}"));
        (0..256)
            .map(|k| c.sample_data.value_by_flat_index(k).to_f32())
            .collect()
    };
    assert_eq!(layer.channel_data.list.len(), 15);
    for ch in ["R", "G", "B"] {
        let (lo, hi, mean) = (
            channel(&format!("lo.{ch}")),
            channel(&format!("hi.{ch}")),
            channel(&format!("mean.{ch}")),
        );
        let (mlo, mhi) = (
            channel(&format!("mean_lo.{ch}")),
            channel(&format!("mean_hi.{ch}")),
        );
        for k in 0..256 {
            assert!(lo[k] <= mean[k] && mean[k] <= hi[k], "{ch} {k}");
            assert!(
                lo[k] <= mlo[k] && mlo[k] <= mhi[k] && mhi[k] <= hi[k],
                "{ch} {k}"
            );
        }
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("o/screen_stats.json")).unwrap())
            .unwrap();
    assert_eq!(json["shader"], "screen");
    assert_eq!(json["method"], "cascade");
    assert_eq!(json["size"], 16);
    assert_eq!(json["sound"], 1.0);
    for k in ["within_5", "within_1"] {
        let x = json[k].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&x), "{k} {x}");
    }
    // The cascade: one raa evaluation per texel, and intervals and the sparse
    // affine form again on the texels that raa left at least 0.01 wide (a bake
    // this small takes no pilot: src/bake/pilot.rs).
    let second = json["fallback_evaluations"].as_u64().unwrap();
    let interval = json["interval_evaluations"].as_u64().unwrap();
    assert!(second <= 256 && interval <= 256);
    assert_eq!(
        json["evaluations"].as_u64().unwrap(),
        256 + second + interval
    );
    assert!(json["seconds"].as_f64().unwrap() >= 0.0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bake_hierarchical_reports_evaluations() {
    let dir = scratch("hier");
    let args = [
        "bake",
        "matte",
        "--size",
        "32",
        "--method",
        "interval",
        "--threshold",
        "0.5",
        "--out",
        ".",
    ];
    let (code, stdout, stderr) = run(&dir, &args);
    assert_eq!(code, 0, "{stdout} {stderr}");
    assert!(stdout.contains("(hierarchical)"), "{stdout}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("matte_stats.json")).unwrap())
            .unwrap();
    assert_eq!(json["mode"], "hierarchical");
    assert_eq!(json["flat_evaluations"], 1024);
    assert_eq!(
        json["evaluations_saved"].as_i64().unwrap(),
        1024 - json["evaluations"].as_i64().unwrap()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn list_names_every_figure_shader() {
    let dir = scratch("list");
    let (code, stdout, _) = run(&dir, &["list"]);
    assert_eq!(code, 0);
    for s in [
        "screen",
        "wood",
        "bluemarble",
        "bump",
        "eroded",
        "matte",
        "metal",
        "plastic",
    ] {
        assert!(
            stdout.lines().any(|l| l.starts_with(s)),
            "{s} missing from {stdout}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn compare_prints_every_method() {
    let dir = scratch("compare");
    let (code, stdout, stderr) = run(&dir, &["compare", "screen", "--size", "8"]);
    assert_eq!(code, 0, "{stderr}");
    for m in [
        "| point |",
        "| mc:4 |",
        "| mc:1024 |",
        "| interval |",
        "| affine, cap 8 |",
        "| affine, cap 16 (default) |",
        "| affine, cap 32 |",
        "| affine, unbounded |",
        "| affine, hier. 0.01 |",
        "range missed",
        "dense reference",
    ] {
        assert!(stdout.contains(m), "{m} missing from {stdout}");
    }
    assert!(
        !stdout.contains("| affine, Grad |"),
        "screen takes no derivatives"
    );
    assert!(
        std::fs::read_dir(&dir).unwrap().next().is_none(),
        "compare writes nothing"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn compare_report_replaces_its_section_and_draws_plots() {
    let dir = scratch("compare_report");
    std::fs::write(dir.join("B.md"), "# Bench\n\nkept\n").unwrap();
    for _ in 0..2 {
        let (code, stdout, stderr) = run(
            &dir,
            &["compare", "bump", "--size", "4", "--report", "B.md"],
        );
        assert_eq!(code, 0, "{stdout} {stderr}");
        assert!(stdout.contains("| affine, Deriv |") && stdout.contains("| affine, Grad |"));
    }
    let md = std::fs::read_to_string(dir.join("B.md")).unwrap();
    assert!(md.starts_with("# Bench\n\nkept\n"), "{md}");
    assert_eq!(md.matches("<!-- compare:begin").count(), 1, "{md}");
    assert!(md.contains("![bump error against time](bench-plots/bump.png)"));
    assert!(md.contains("compare bump --size 4 --report B.md"));
    let img = image::open(dir.join("bench-plots").join("bump.png"))
        .expect("the plot")
        .to_rgb8();
    assert!(img.width() >= 400 && img.pixels().any(|p| p.0 != [255, 255, 255]));
    let _ = std::fs::remove_dir_all(&dir);
}
