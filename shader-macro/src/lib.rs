//! The `shader!` proc macro: RenderMan-style surface shaders written inline in Rust,
//! compiled into one implementation generic over every `Scalar`.
//!
//! This file is the entry point only; the pipeline (parse -> check -> analyze ->
//! lower -> expand) works on `proc_macro2` and is unit-tested without the compiler.
//! The language is described in `docs/LANGUAGE.md` and the pipeline in
//! `ARCHITECTURE.md` at the repository root.
#![deny(missing_docs)]

mod analyze;
mod ast;
mod builtin;
mod expand;
mod lower;
mod parse;
mod report;

mod robustness_tests;
#[cfg(test)]
mod tests;

/// Define surface shaders (and helper functions) in the shading language.
///
/// Each `[pub] surface name(param: Type = default, ...) { body }` becomes a
/// `pub struct Name` (CamelCase) with one public field per parameter, `Default` from
/// the declared defaults, and an implementation of the runtime's `Shader` trait
/// generic over every scalar. See the `affine-shaders` crate documentation.
#[proc_macro]
pub fn shader(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    expand::expand(input.into(), &expand::runtime_path()).into()
}
