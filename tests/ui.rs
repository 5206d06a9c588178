//! The `shader!` compile-error catalogue and pass cases (trybuild).
//!
//! `tests/ui/<category>/<what-is-wrong>.rs` must fail with the `.stderr` beside it;
//! `tests/ui/pass/*.rs` must compile and run. The categories are the folders found
//! under `tests/ui/`, so a new one is run without being listed here (and a file
//! outside a folder, or an empty folder, fails the test instead of being skipped).
//! Regenerate the expected output with
//! `TRYBUILD=overwrite cargo test -p affine-shaders --test ui` and review the diff.
//! Every entry of the error catalogue (`shader-macro/src/report.rs`) has a case here:
//! its unit test `every_problem_has_a_ui_case` checks that.

use std::path::Path;

#[test]
fn ui() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/ui");
    let mut categories = Vec::new();
    for entry in std::fs::read_dir(&root).expect("tests/ui is readable") {
        let path = entry.expect("an entry of tests/ui").path();
        assert!(
            path.is_dir(),
            "{} is not in a category folder of tests/ui, so no harness would run it",
            path.display()
        );
        let name = path.file_name().unwrap().to_str().unwrap().to_string();
        let cases = std::fs::read_dir(&path)
            .expect("a category folder is readable")
            .filter(|e| {
                e.as_ref()
                    .is_ok_and(|e| e.path().extension().is_some_and(|x| x == "rs"))
            })
            .count();
        assert!(cases > 0, "tests/ui/{name} holds no .rs case");
        categories.push(name);
    }
    categories.sort();
    assert!(
        categories.iter().any(|c| c == "pass"),
        "tests/ui/pass is missing"
    );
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
