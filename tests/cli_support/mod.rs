//! What the command-line tests share: a scratch folder and a run of the built binary.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A fresh empty folder for one test (named by the test and the process).
pub fn scratch(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("affine-shaders-cli-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the binary in `dir` with `args`; returns (exit code, stdout, stderr).
pub fn run(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_affine-shaders"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("the binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}
