//! libFuzzer target: any byte string decodes (affine_stress::decode) into an
//! expression tree over every operation, an input box and sample positions;
//! the tree runs on Interval, Affine, Raa and Deriv/Grad over both, and a
//! containment violation or a panic is a crash. A crash file replays with
//! `cargo +nightly fuzz run expr fuzz/artifacts/expr/crash-...`, and its bytes
//! become a regression test in affine-stress/tests/regressions.rs.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let input = affine_stress::decode(data);
    if let Err(v) = affine_stress::check(&input) {
        panic!("{v}");
    }
});
