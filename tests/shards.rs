//! Sharded bakes through the binary: a bake run whole and the same bake run as 3
//! shard processes (started together, in reverse order) then merged write the
//! same bytes in every file (the stats file but for its four timing fields); a
//! finished shard is not redone and a leftover temporary does not count; bad
//! shard specs, parts of another bake in the folder and missing or damaged parts
//! are one-line errors with exit code 2 that write nothing.

mod cli_support;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::SystemTime;

use cli_support::{run, scratch};

/// The fields of `SHADER_stats.json` that are the run's own (README.md, *Sharded bakes*).
const RUN_FIELDS: [&str; 4] = ["seconds", "micros_per_cell", "check_seconds", "threads"];

/// Every file under `dir` (recursively), by path relative to it: bytes and mtime.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, (Vec<u8>, SystemTime)> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let rel = p.strip_prefix(dir).unwrap().to_path_buf();
                let mtime = e.metadata().unwrap().modified().unwrap();
                out.insert(rel, (std::fs::read(&p).unwrap(), mtime));
            }
        }
    }
    out
}

/// The stats file's JSON without the run's own fields.
fn stats_without_run_fields(bytes: &[u8]) -> serde_json::Value {
    let mut v: serde_json::Value = serde_json::from_slice(bytes).expect("stats JSON");
    let map = v.as_object_mut().expect("an object");
    for k in RUN_FIELDS {
        assert!(map.remove(k).is_some(), "the stats file has {k}");
    }
    v
}

/// Asserts that the five files of `shader` in `a` and in `b` are the same bytes
/// (the stats file without its run fields).
fn same_outputs(a: &Path, b: &Path, shader: &str) {
    for suffix in [
        ".png",
        "_error.png",
        "_sphere.png",
        "_bounds.exr",
        "_stats.json",
    ] {
        let name = format!("{shader}{suffix}");
        let x = std::fs::read(a.join(&name)).unwrap_or_else(|e| panic!("{name} in {a:?}: {e}"));
        let y = std::fs::read(b.join(&name)).unwrap_or_else(|e| panic!("{name} in {b:?}: {e}"));
        if suffix == "_stats.json" {
            assert_eq!(
                stats_without_run_fields(&x),
                stats_without_run_fields(&y),
                "{name}"
            );
        } else {
            assert!(x == y, "{name} differs between {a:?} and {b:?}");
        }
    }
}

/// Runs the shards `0/n .. (n-1)/n` of `bake args` into `dir/out` as `n`
/// processes at once, started last shard first; asserts each succeeded.
fn shard_processes(dir: &Path, args: &[&str], n: u32) {
    let children: Vec<_> = (0..n)
        .rev()
        .map(|i| {
            let spec = format!("{i}/{n}");
            let child = Command::new(env!("CARGO_BIN_EXE_affine-shaders"))
                .current_dir(dir)
                .args(args)
                .args(["--threads", "1", "--shard", &spec, "--out", "out"])
                .stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .expect("the binary starts");
            (spec, child)
        })
        .collect();
    for (spec, child) in children {
        let out = child.wait_with_output().expect("the binary runs");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "shard {spec}: {stdout} {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(stdout.contains(&format!("shard {spec}")), "{stdout}");
    }
}

/// A bake run whole (2 threads) and as 3 shards merged into another folder.
fn whole_and_sharded(tag: &str, shader: &str, args: &[&str]) {
    let dir = scratch(tag);
    let mut bake = vec!["bake", shader];
    bake.extend_from_slice(args);
    let mut whole = bake.clone();
    whole.extend_from_slice(&["--threads", "2", "--out", "whole"]);
    let (code, stdout, stderr) = run(&dir, &whole);
    assert_eq!(code, 0, "{stdout} {stderr}");
    shard_processes(&dir, &bake, 3);
    let parts: Vec<String> = snapshot(&dir.join("out"))
        .keys()
        .map(|p| p.display().to_string())
        .collect();
    assert_eq!(
        parts,
        (0..3)
            .map(|i| format!("shards/{shader}/part-{i}-of-3"))
            .collect::<Vec<_>>(),
        "one file per shard, nothing else"
    );
    let (code, stdout, stderr) = run(&dir, &["merge", "out", "--out", "merged"]);
    assert_eq!(code, 0, "{stdout} {stderr}");
    assert!(stdout.contains("merged from 3 shards"), "{stdout}");
    same_outputs(&dir.join("whole"), &dir.join("merged"), shader);
    let stats: serde_json::Value = serde_json::from_slice(
        &std::fs::read(dir.join(format!("merged/{shader}_stats.json"))).unwrap(),
    )
    .unwrap();
    assert_eq!(stats["threads"], 1, "the most threads of a shard");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn three_shards_merge_to_the_whole_flat_bake() {
    whole_and_sharded("flat", "matte", &["--size", "48"]);
}

#[test]
fn three_shards_merge_to_the_whole_cascade_bake_with_its_pilot() {
    // Granite's cascade takes a pilot (src/bake/pilot.rs): every shard measures
    // the same one, and the first counts its evaluations.
    whole_and_sharded("pilot", "granite", &["--size", "48"]);
}

#[test]
fn three_shards_merge_to_the_whole_hierarchical_bake() {
    whole_and_sharded("hier", "wood", &["--size", "48", "--threshold", "0.01"]);
}

#[test]
fn three_shards_merge_to_the_whole_bake_at_twice_the_rate_refined() {
    whole_and_sharded(
        "rate",
        "matte",
        &[
            "--size", "24", "--rate", "2", "--refine", "2", "--method", "affine", "--check", "2",
        ],
    );
}

/// Bakes `matte` at 48 (9 tiles) as shard `spec` into `dir/out`.
fn shard(dir: &Path, spec: &str, extra: &[&str]) -> (i32, String, String) {
    let mut args = vec![
        "bake", "matte", "--size", "48", "--shard", spec, "--out", "out",
    ];
    args.extend_from_slice(extra);
    run(dir, &args)
}

#[test]
fn a_finished_shard_is_not_redone() {
    let dir = scratch("done");
    let (code, stdout, stderr) = shard(&dir, "1/3", &[]);
    assert_eq!(code, 0, "{stdout} {stderr}");
    let before = snapshot(&dir);
    std::thread::sleep(std::time::Duration::from_millis(20));
    // The same bake on other threads is the same bake: done.
    let (code, stdout, stderr) = shard(&dir, "1/3", &["--threads", "1"]);
    assert_eq!(code, 0, "{stdout} {stderr}");
    assert_eq!(
        stdout.trim(),
        "shard 1/3 of matte is already done: out/shards/matte/part-1-of-3"
    );
    assert!(stderr.is_empty(), "{stderr}");
    assert_eq!(snapshot(&dir), before, "the part file is untouched");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_leftover_temporary_does_not_count() {
    let dir = scratch("partial");
    for spec in ["0/3", "2/3"] {
        assert_eq!(shard(&dir, spec, &[]).0, 0);
    }
    // What a shard killed while writing leaves: its temporary, never renamed.
    let folder = dir.join("out/shards/matte");
    let whole = std::fs::read(folder.join("part-0-of-3")).unwrap();
    std::fs::write(
        folder.join(".part-1-of-3.4242.tmp"),
        &whole[..whole.len() / 2],
    )
    .unwrap();
    let (code, _, stderr) = run(&dir, &["merge", "out"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("shard 1/3 of matte is missing"), "{stderr}");
    let (code, stdout, stderr) = shard(&dir, "1/3", &[]);
    assert_eq!(code, 0, "{stdout} {stderr}");
    assert!(
        stdout.contains("wrote out/shards/matte/part-1-of-3"),
        "{stdout}"
    );
    let (code, stdout, stderr) = run(&dir, &["merge", "out"]);
    assert_eq!(code, 0, "{stdout} {stderr}");
    assert!(dir.join("out/matte_stats.json").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Runs `args` in `dir` (holding whatever the test put there) and asserts: exit
/// code 2, one `error:` line containing every `expect`, and no file written,
/// changed or removed.
fn refused(dir: &Path, args: &[&str], expect: &[&str]) {
    let before = snapshot(dir);
    let (code, stdout, stderr) = run(dir, args);
    assert_eq!(code, 2, "{args:?}: stdout {stdout:?} stderr {stderr:?}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{args:?}: one line, got {stderr:?}");
    assert!(lines[0].starts_with("error: "), "{stderr:?}");
    for e in expect {
        assert!(lines[0].contains(e), "{args:?}: {:?} lacks {e:?}", lines[0]);
    }
    assert!(stdout.is_empty(), "{args:?}: {stdout:?}");
    assert!(snapshot(dir) == before, "{args:?} wrote or changed files");
}

#[test]
fn bad_shard_specs_are_refused() {
    let dir = scratch("specs");
    for spec in [
        "3/3", "x/2", "1/0", "-1/2", "0/10", "1/2/3", "", "1", "+1/2", "0x1/2",
    ] {
        refused(
            &dir,
            &[
                "bake", "matte", "--size", "48", "--shard", spec, "--out", "out",
            ],
            &[&format!("invalid shard '{spec}'"), "N from 1 to 9"],
        );
    }
    assert!(!dir.join("out").exists());
    refused(&dir, &["merg", "out"], &["merge"]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn parts_of_another_bake_in_the_folder_are_refused() {
    let dir = scratch("mixed");
    assert_eq!(shard(&dir, "0/3", &[]).0, 0);
    // Another size, another option that changes the result, another split.
    refused(
        &dir,
        &[
            "bake", "matte", "--size", "40", "--shard", "1/3", "--out", "out",
        ],
        &[
            "shards of different bakes",
            "part-0-of-3 has size=48",
            "size=40",
        ],
    );
    refused(
        &dir,
        &[
            "bake", "matte", "--size", "48", "--check", "2", "--shard", "1/3", "--out", "out",
        ],
        &[
            "shards of different bakes",
            "check_samples=4",
            "check_samples=2",
        ],
    );
    refused(
        &dir,
        &[
            "bake", "matte", "--size", "48", "--shard", "1/4", "--out", "out",
        ],
        &["shards of different splits", "part-0-of-3"],
    );
    // A part of another bake put into the folder by hand: the merge refuses it.
    assert_eq!(shard(&dir, "2/3", &[]).0, 0);
    let other = scratch("mixed-other");
    let args = [
        "bake", "matte", "--size", "40", "--shard", "1/3", "--out", "out",
    ];
    assert_eq!(run(&other, &args).0, 0);
    let name = "out/shards/matte/part-1-of-3";
    std::fs::copy(other.join(name), dir.join(name)).unwrap();
    refused(
        &dir,
        &["merge", "out"],
        &[
            "shards of different bakes",
            "part-1-of-3 has size=40 where part-0-of-3 has size=48",
        ],
    );
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&other);
}

#[test]
fn a_missing_or_damaged_part_is_refused_at_merge() {
    let dir = scratch("missing");
    // Files of an earlier merge that a refused merge must not touch.
    std::fs::create_dir_all(dir.join("out")).unwrap();
    std::fs::write(dir.join("out/matte.png"), b"an earlier file").unwrap();
    refused(&dir, &["merge", "out"], &["no shards to merge in out"]);
    for spec in ["0/3", "2/3"] {
        assert_eq!(shard(&dir, spec, &[]).0, 0);
    }
    refused(
        &dir,
        &["merge", "out"],
        &["shard 1/3 of matte is missing: out/shards/matte/part-1-of-3"],
    );
    assert_eq!(shard(&dir, "1/3", &[]).0, 0);
    // Damaged: one bit of a cell flipped, then the file cut short.
    let part = dir.join("out/shards/matte/part-1-of-3");
    let good = std::fs::read(&part).unwrap();
    let mut flipped = good.clone();
    flipped[good.len() / 2] ^= 0x10;
    std::fs::write(&part, &flipped).unwrap();
    refused(&dir, &["merge", "out"], &["part-1-of-3", "checksum"]);
    // A shard run again does not take a damaged part for done.
    refused(
        &dir,
        &[
            "bake", "matte", "--size", "48", "--shard", "1/3", "--out", "out",
        ],
        &["part-1-of-3", "checksum", "remove it"],
    );
    std::fs::write(&part, &good[..good.len() - 100]).unwrap();
    refused(&dir, &["merge", "out"], &["part-1-of-3", "truncated"]);
    std::fs::write(&part, b"hello").unwrap();
    refused(
        &dir,
        &["merge", "out"],
        &["part-1-of-3", "not a shard file"],
    );
    std::fs::write(&part, &good).unwrap();
    let (code, stdout, stderr) = run(&dir, &["merge", "out"]);
    assert_eq!(code, 0, "{stdout} {stderr}");
    assert_ne!(
        std::fs::read(dir.join("out/matte.png")).unwrap(),
        b"an earlier file"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn two_runs_of_one_shard_at_once_leave_one_whole_part() {
    let dir = scratch("twice");
    let start = || {
        Command::new(env!("CARGO_BIN_EXE_affine-shaders"))
            .current_dir(&dir)
            .args([
                "bake", "matte", "--size", "48", "--shard", "1/3", "--out", "out",
            ])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("the binary starts")
    };
    let (a, b) = (start(), start());
    for child in [a, b] {
        let out = child.wait_with_output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let files: Vec<PathBuf> = snapshot(&dir.join("out")).into_keys().collect();
    assert_eq!(
        files,
        [PathBuf::from("shards/matte/part-1-of-3")],
        "one part, no temporary"
    );
    for spec in ["0/3", "2/3"] {
        assert_eq!(shard(&dir, spec, &[]).0, 0);
    }
    let (code, stdout, stderr) = run(&dir, &["merge", "out"]);
    assert_eq!(code, 0, "{stdout} {stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}
