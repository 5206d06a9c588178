//! trybuild: the compile errors of the built-ins' literal arguments (spline bases,
//! knot counts, coordinate-system names, noise argument forms) point at the
//! offending argument. Regenerate with
//! `TRYBUILD=overwrite cargo test -p shaders-stdlib --test builtins_ui` and review.

use std::path::Path;

#[test]
fn builtin_argument_errors() {
    // The cases are the files of the folder itself: a subfolder would not be run.
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/builtins_ui");
    for entry in std::fs::read_dir(&root).expect("tests/builtins_ui is readable") {
        let path = entry.expect("an entry of tests/builtins_ui").path();
        assert!(
            path.is_file(),
            "{} is a folder: put its cases in tests/builtins_ui itself",
            path.display()
        );
    }
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/builtins_ui/*.rs");
}
