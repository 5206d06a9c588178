//! The `shader!` compile-error catalogue and pass cases (trybuild).
//!
//! `tests/ui/<category>/<what-is-wrong>.rs` must fail with the `.stderr` beside it;
//! `tests/ui/pass/*.rs` must compile and run. Regenerate the expected output with
//! `TRYBUILD=overwrite cargo test -p affine-shaders --test ui` and review the diff.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    for category in [
        "syntax",
        "names",
        "types",
        "assign",
        "uniformity",
        "derivatives",
        "params",
        "items",
    ] {
        t.compile_fail(format!("tests/ui/{category}/*.rs"));
    }
    t.pass("tests/ui/pass/*.rs");
}
