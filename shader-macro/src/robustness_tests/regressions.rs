//! Inputs the random tests found mishandled, kept as plain tests.

use proc_macro2::TokenStream;
use quote::quote;

use super::harness::compile_errors;

#[test]
fn robustness_an_empty_statement_is_accepted() {
    // Found by the token doubling above: `;;` was "not part of the shading language",
    // reported at the call site (syn gives the empty statement as an empty `Verbatim`).
    let src: TokenStream = "surface a() { Ci = Cs;; ; if s < 0.5 { Oi = 0.0;; } }"
        .parse()
        .expect("lexes");
    let out = crate::expand::expand(src, &quote!(rt));
    let mut errs = Vec::new();
    compile_errors(&out, &mut errs);
    assert!(errs.is_empty(), "{errs:?}");
}

/// A false rejection the well-typed shaders found (regression test): under a
/// varying condition that takes a derivative, `Du` of a variable declared inside
/// the branch (or of an `if` expression, or a helper call, which become such
/// variables) was reported as a nested derivative, because every definition of a
/// variable got all the conditions around it, also those outside its declaration.
/// `analyze/derivatives.rs` now keeps only the conditions opened since the `let`.
#[test]
fn a_derivative_under_a_derivative_condition() {
    for src in [
        "surface a() { if Dv(s * t) < 0.5 { let y = s * t; Ci = color(Du(y)); } }",
        "surface a() { if Dv(t) < 0.5 { Ci = color(Du(if s < 0.5 { s } else { t })); } }",
    ] {
        let out = crate::expand::expand(src.parse().expect("lexes"), &quote!(rt));
        let mut errs = Vec::new();
        compile_errors(&out, &mut errs);
        assert!(errs.is_empty(), "{src}: {errs:?}");
    }
}
