//! The input ranges every operation is tested on: the spicy cases first.

use std::f64::consts::{FRAC_PI_2, PI};

/// Ranges that hit the special cases of some operation: zeros, poles, domain
/// edges, multiples of pi/2, integers, huge and tiny magnitudes, every width.
pub fn spicy() -> Vec<(f64, f64)> {
    let mut r = vec![
        (0.0, 0.0),
        (-0.0, 0.0),
        (-0.0, -0.0),
        (0.0, 1.0),
        (-1.0, 0.0),
        (-1.0, 1.0),
        (1.0, 1.0),
        (-1.0, -1.0),
        (0.5, 2.0),
        (-2.0, -0.5),
        (-3.0, 2.0),
        (2.0, 2.0),
        (0.25, 0.3),
        // tiny magnitudes, subnormals
        (-1e-300, 1e-300),
        (0.0, 1e-300),
        (5e-324, 1e-320),
        (-1e-310, -1e-320),
        // huge magnitudes
        (1e300, 1.7e308),
        (-1.7e308, -1e300),
        (-1e308, 1e308),
        (1e15, 1e15 + 8.0),
        // domain edges of asin/acos and sqrt/ln
        (-1.0, -0.9),
        (0.9, 1.0),
        (1.0, 1.5),
        (-1.5, -1.0),
        (-1.5, 1.5),
        (-1e-9, 1e-9),
        (-0.5, -1e-300),
        // multiples of pi/2 (trig extrema and tan poles)
        (FRAC_PI_2 - 1e-9, FRAC_PI_2 + 1e-9),
        (FRAC_PI_2 - 0.1, FRAC_PI_2 - 1e-12),
        (0.0, PI),
        (-PI, PI),
        (PI, 2.0 * PI),
        (1.5, 1.6),
        (3.0, 3.3),
        (-7.0, 7.0),
        (1e10, 1e10 + 1.0),
        (1e22, 1e22 + 1e7),
        // integers (floor, round, modulo jumps)
        (0.999, 1.001),
        (-3.5, -2.5),
        (2.5, 2.5),
        (-0.5, 0.5),
        (1.9999999999, 2.0),
        (0.2, 0.2500001),
        // exp overflow and underflow
        (700.0, 710.0),
        (709.0, 709.9),
        (-800.0, -700.0),
        (-750.0, 750.0),
    ];
    // every width from 1e-12 to 1e6 around a few centres
    for c in [0.3, -1.7, 12.5] {
        for w in [1e-12, 1e-9, 1e-6, 1e-3, 0.1, 1.0, 10.0, 1e3, 1e6] {
            r.push((c - w / 2.0, c + w / 2.0));
        }
    }
    r
}

/// Ranges for the second argument of binary operations.
pub fn spicy_pairs() -> Vec<((f64, f64), (f64, f64))> {
    let a = [
        (0.0, 0.0),
        (0.0, 1.0),
        (-1.0, 1.0),
        (0.5, 2.0),
        (-2.0, -0.5),
        (-3.0, 2.0),
        (1e-300, 1e-200),
        (1e300, 1e308),
        (-1e-9, 1e-9),
        (2.0, 3.0),
        (0.9, 1.1),
        (-1e6, 1e6),
        (0.25, 0.3),
    ];
    let mut v = Vec::new();
    for x in a {
        for y in a {
            v.push((x, y));
        }
    }
    v
}

/// `n + 1` evenly spaced points from `lo` to `hi` (both included), plus their
/// neighbouring floats at the ends.
pub fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let mut v: Vec<f64> = (0..=n)
        .map(|k| {
            let t = k as f64 / n as f64;
            // a convex combination that stays inside [lo, hi] even for huge ranges
            let x = lo * (1.0 - t) + hi * t;
            x.clamp(lo, hi)
        })
        .collect();
    v.push(lo);
    v.push(hi);
    if lo.next_up() <= hi {
        v.push(lo.next_up());
        v.push(hi.next_down());
    }
    v.retain(|x| x.is_finite());
    v
}
