//! The `shader!` proc macro: RenderMan-style surface shaders written inline in Rust,
//! compiled into one implementation generic over every `Scalar`.
//!
//! This file is the entry point only; the pipeline (parse -> check -> analyze ->
//! lower -> expand) works on `proc_macro2` and is unit-tested without the compiler.
//! See `ARCHITECTURE.md` at the repository root.

mod analyze;
mod ast;
mod parse;
mod report;
