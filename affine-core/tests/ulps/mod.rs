//! Distances in floats, shared by the IEEE 1788 and the mpmath tests.

/// The float steps from `a` to `b` (`+0 = -0`; a finite and an infinite end
/// are infinitely far apart).
pub fn steps(a: f64, b: f64) -> u64 {
    if a == b {
        return 0;
    }
    if a.is_infinite() || b.is_infinite() {
        return u64::MAX;
    }
    let key = |v: f64| {
        let i = v.to_bits() as i64;
        if i < 0 {
            -(i & i64::MAX)
        } else {
            i
        }
    };
    key(a).abs_diff(key(b))
}
