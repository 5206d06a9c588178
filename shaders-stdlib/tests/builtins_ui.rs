//! trybuild: the compile errors of the built-ins' literal arguments (spline bases,
//! knot counts, coordinate-system names, noise argument forms) point at the
//! offending argument. Regenerate with
//! `TRYBUILD=overwrite cargo test -p shaders-stdlib --test builtins_ui` and review.

#[test]
fn builtin_argument_errors() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/builtins_ui/*.rs");
}
