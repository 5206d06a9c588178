//! trybuild pass case for a crate that depends on `shaders-stdlib` directly (not on the
//! facade): the macro must name the runtime as `::shaders_stdlib`. The facade's own
//! suite (`tests/ui.rs` at the repository root) covers the `::affine_shaders::__rt` path
//! and the compile errors.

#[test]
fn stdlib_path() {
    let t = trybuild::TestCases::new();
    t.pass("tests/ui/pass/*.rs");
}
