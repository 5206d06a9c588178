//! Bad input on the command line: one line naming the problem and the valid
//! choices, exit code 2, and nothing written.

mod cli_support;

use cli_support::{run, scratch};
use std::path::{Path, PathBuf};

fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p);
            }
        }
    }
    out
}

fn bad(tag: &str, args: &[&str], expect: &[&str]) {
    let dir = scratch(tag);
    let before = files_under(&dir);
    let (code, stdout, stderr) = run(&dir, args);
    assert_eq!(code, 2, "{args:?}: stdout {stdout:?} stderr {stderr:?}");
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{args:?}: one line, got {stderr:?}");
    assert!(lines[0].starts_with("error: "), "{stderr:?}");
    for e in expect {
        assert!(lines[0].contains(e), "{args:?}: {:?} lacks {e:?}", lines[0]);
    }
    assert!(stdout.is_empty(), "{args:?}: {stdout:?}");
    assert_eq!(files_under(&dir), before, "{args:?} wrote files");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn unknown_shader() {
    bad(
        "shader",
        &["bake", "nope", "--size", "8", "--out", "o"],
        &["unknown shader 'nope'", "screen", "wood", "bluemarble"],
    );
    bad(
        "cshader",
        &["compare", "nope"],
        &["unknown shader 'nope'", "eroded"],
    );
}

#[test]
fn bad_sizes() {
    bad(
        "size0",
        &["bake", "screen", "--size", "0", "--out", "o"],
        &["size 0", "1 to 4096"],
    );
    bad(
        "sizebig",
        &["bake", "screen", "--size", "100000", "--out", "o"],
        &["1 to 4096"],
    );
    bad(
        "sizetext",
        &["bake", "screen", "--size", "big", "--out", "o"],
        &["invalid size 'big'"],
    );
    bad(
        "figsize",
        &["figures", "--size", "-3", "--out", "o"],
        &["invalid size '-3'"],
    );
}

#[test]
fn bad_methods() {
    for m in ["foo", "mc:0", "mc:", "mc:abc"] {
        bad(
            "method",
            &["bake", "screen", "--size", "8", "--method", m, "--out", "o"],
            &["invalid method", "point, mc:K", "interval, affine"],
        );
    }
}

#[test]
fn bad_refinements() {
    for r in ["0", "3", "16", "-2", "two"] {
        bad(
            "refine",
            &["bake", "screen", "--size", "8", "--refine", r, "--out", "o"],
            &["refine"],
        );
    }
    bad(
        "refinemc",
        &[
            "bake", "screen", "--size", "8", "--method", "mc:4", "--refine", "2", "--out", "o",
        ],
        &["refine needs a guaranteed method"],
    );
    bad(
        "refinefigures",
        &["figures", "--size", "8", "--refine", "5", "--out", "o"],
        &["refine 5 is out of range", "2, 4 or 8"],
    );
}

#[test]
fn mips_of_a_size_that_is_not_a_power_of_two() {
    for n in ["48", "100", "3"] {
        bad(
            "mips",
            &["bake", "matte", "--size", n, "--mips", "--out", "o"],
            &["mips need a power-of-two size", n],
        );
    }
}

#[test]
fn mips_with_a_shard() {
    bad(
        "mipsshard",
        &[
            "bake", "matte", "--size", "32", "--mips", "--shard", "0/2", "--out", "o",
        ],
        &["--mips and --shard do not go together"],
    );
}

#[test]
fn bad_thresholds() {
    for t in ["-1", "0", "abc", "inf", "NaN"] {
        bad(
            "threshold",
            &[
                "bake",
                "screen",
                "--size",
                "8",
                "--threshold",
                t,
                "--out",
                "o",
            ],
            &["invalid threshold", "positive number"],
        );
    }
    bad(
        "thresholdpoint",
        &[
            "bake",
            "screen",
            "--size",
            "8",
            "--method",
            "point",
            "--threshold",
            "0.1",
            "--out",
            "o",
        ],
        &["interval, affine, raa or cascade"],
    );
}

#[test]
fn unwritable_output_folder() {
    let dir = scratch("unwritable");
    std::fs::write(dir.join("file"), b"x").unwrap();
    let (code, _, stderr) = run(
        &dir,
        &["bake", "screen", "--size", "8", "--out", "file/sub"],
    );
    assert_eq!(code, 2, "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("cannot write to output folder 'file/sub'"),
        "{stderr}"
    );
    assert_eq!(files_under(&dir), vec![dir.join("file")]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn unknown_commands_and_flags() {
    bad(
        "cmd",
        &["bakee"],
        &[
            "unrecognized subcommand",
            "valid commands: bake, compare, list",
        ],
    );
    bad("flag", &["bake", "screen", "--sise", "8"], &["--sise"]);
    bad("missing", &["bake"], &["SHADER"]);
}
