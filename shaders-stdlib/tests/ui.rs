//! trybuild cases for a crate that depends on `shaders-stdlib` directly (not on the
//! facade): the macro must name the runtime as `::shaders_stdlib`. The facade's own
//! suite (`tests/ui.rs` at the repository root) covers the `::affine_shaders::__rt` path
//! and the compile errors.
//!
//! As there, the categories are the folders under `tests/ui/`: `pass` must compile and
//! run, any other folder holds compile-fail cases with their `.stderr`. Regenerate with
//! `TRYBUILD=overwrite cargo test -p shaders-stdlib --test ui` and review.

use std::path::Path;

#[test]
fn stdlib_path() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/ui");
    let mut categories = Vec::new();
    for entry in std::fs::read_dir(&root).expect("tests/ui is readable") {
        let path = entry.expect("an entry of tests/ui").path();
        assert!(
            path.is_dir(),
            "{} is not in a category folder of tests/ui, so no harness would run it",
            path.display()
        );
        categories.push(path.file_name().unwrap().to_str().unwrap().to_string());
    }
    categories.sort();
    let t = trybuild::TestCases::new();
    for category in &categories {
        let cases = format!("tests/ui/{category}/*.rs");
        if category == "pass" {
            t.pass(cases);
        } else {
            t.compile_fail(cases);
        }
    }
}
