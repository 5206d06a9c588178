//! Every failure the fuzzer or the seeded runs found, as its byte string (or
//! its decoded tree), replayed through `decode` + `check`.

use affine_stress::{check, decode};

/// libFuzzer, run 696 776 (`fuzz/artifacts/expr/crash-bc8f00e0...`):
/// `0.001 * pow((-(y + 1.5 + 1.5)) + 1.5 + 1.5, 1.5 + smoothstep(...))` with `y`
/// around 0 (width 1e-30). The exact base is `-y`, negative at the sampled
/// symbol value, so that point is outside `pow`'s domain; the f64 oracle
/// rounded `y + 3` to 3 and saw a base of exactly 0, inside. Not a bug of the
/// carriers but of the checker, which now skips points where the exact point
/// enclosure is decorated `OutsideDomain`.
#[test]
fn fuzz_crash_pow_of_a_base_the_oracle_rounded_to_zero() {
    let bytes: &[u8] = &[
        0xff, 0xf7, 0xf7, 0xf7, 0xf7, 0x1, 0x0, 0x0, 0x0, 0x0, 0x0, 0x0, 0x5, 0xf7, 0xf7, 0xf7,
        0xf7, 0xf7, 0xf7, 0xf7, 0x29, 0xf7, 0xf7, 0xf7, 0xf7, 0xf7, 0xf7, 0xf7, 0xf7, 0xff, 0xff,
        0xff, 0xff, 0x6, 0x92, 0xf7, 0xf7, 0xf7, 0xe7, 0xe7, 0xf7, 0xf7, 0xf7, 0x3d, 0xa,
    ];
    let input = decode(bytes);
    assert_eq!(input.y, (-4.9999999999999995e-31, 4.9999999999999995e-31));
    if let Err(v) = check(&input) {
        panic!("{v}");
    }
}

/// Empty and tiny inputs decode to small trees and pass.
#[test]
fn short_byte_strings_decode_and_pass() {
    for bytes in [&[][..], &[0], &[5, 9], &[255; 3], &[15; 64]] {
        let input = decode(bytes);
        assert!(input.expr.size() >= 2, "{input:?}");
        if let Err(v) = check(&input) {
            panic!("{v}");
        }
    }
}
