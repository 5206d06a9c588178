//! Robustness of the expansion against malformed input.
//!
//! Inputs: every stdlib shader (lexed from `shaders-stdlib/src/shaders/*.rs`, so each
//! token has a real span) cut at every token boundary, with every single token tree
//! deleted, every group unwrapped, every pair of adjacent siblings swapped, and
//! random single-token substitutions and duplications; random token soup, bare or
//! inside a surface header; and random shaders from a small grammar of the language
//! with wrong names, arities, types and constructs mixed in.
//!
//! For each input [`crate::expand::expand`] must not panic, its output must parse as
//! Rust (the surfaces, their stubs and the `compile_error!`s), and every
//! `compile_error!` must carry a non-empty message and a span inside the input's
//! source. Errors at the call site are allowed only for syntax errors at the end of
//! the input, where no token is left to point at (the compiler then shows the macro
//! call): with one more token appended, no error may be at the call site.
//!
//! Bounded to a few seconds; `SHADER_MACRO_FUZZ=K` runs `K` times the random cases
//! (`cargo test -p shader-macro --release robustness -- --nocapture` prints the counts).
//! Spans are read through proc-macro2's `span-locations` (a dev-dependency feature).
//!
//! The files: [`harness`] (token-tree edits, the stdlib's shaders lexed, and the
//! [`harness::Tally`] that expands and checks each input; the random source is
//! `test_rng::SplitMix64`),
//! [`mutations`] (the stdlib shaders cut, with a token deleted, a group unwrapped,
//! siblings swapped), [`soup`] (random token soup and single-token substitutions),
//! [`grammar`] (random shaders with mistakes), [`typed`] (random well-typed shaders)
//! and [`regressions`] (the cases these found, kept as plain tests).
#![cfg(test)]

mod grammar;
mod harness;
mod mutations;
mod regressions;
mod soup;
mod typed;
