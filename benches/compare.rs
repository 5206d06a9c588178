//! The compare harness as a bench: every classic shader at 64 x 64 (override with
//! `AFFINE_COMPARE_SIZE`), every method of `affine_shaders::paper::compare::variants`;
//! writes the tables into the repository's `BENCHMARKS.md` (between the compare
//! markers) and the plots into `bench-plots/`.
//!
//! `cargo bench --bench compare` (a few minutes on 2 cores). Run without `--bench`
//! (as `cargo test --benches` does) it compares one shader at 4 x 4 and writes
//! nothing.

use std::path::Path;

use affine_shaders::paper::compare;
use affine_shaders::shaders_stdlib::shaders::{find, registry, Entry};

fn main() {
    let full = std::env::args().any(|a| a == "--bench");
    if !full {
        let e = find("screen").expect("a classic shader");
        let r = compare::compare(e, 4, false);
        assert!(r
            .rows
            .iter()
            .all(|x| x.kind.estimate() || x.sound == Some(1.0)));
        println!("{}", compare::table(&r));
        return;
    }
    let size = std::env::var("AFFINE_COMPARE_SIZE")
        .ok()
        .and_then(|s| s.parse::<u32>().ok())
        .filter(|n| (1..=1024).contains(n))
        .unwrap_or(64);
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("BENCHMARKS.md");
    let entries: Vec<&Entry> = registry().iter().collect();
    let command = if size == 64 {
        "cargo bench --bench compare".to_string()
    } else {
        format!("AFFINE_COMPARE_SIZE={size} cargo bench --bench compare")
    };
    if let Err(e) = compare::run(&entries, size, Some(&file), &command) {
        eprintln!("writing the report failed: {e}");
        std::process::exit(1);
    }
}
