//! Loops with varying conditions: run while the condition may hold, merge under the
//! mask, stop at the cap with a report.

mod common;

use common::*;
use shaders_stdlib::{loop_cap_hits, shader, Lights, Scalar, LOOP_CAP};

shader! {
    surface counting() {
        let mut x = t;
        let mut steps = 0.0;
        while x < 1.0 {
            x += 0.3;
            steps += 1.0;
        }
        Ci = color(steps, x, 0.0);
    }

    surface forever() {
        let mut n = 0.0;
        while s < 0.5 { n += 1.0; }
        Ci = color(n, 0.0, 0.0);
    }
}

#[test]
fn a_certain_loop_runs_exactly_and_an_uncertain_one_stops_at_the_cap() {
    let lights = Lights::default();
    // t in [0.6, 0.61]: 0.6 -> 0.9 -> 1.2, every point leaves after two steps.
    let r = Region {
        u: [0.3, 0.31],
        v: [0.6, 0.61],
    };
    let before = loop_cap_hits();
    for c in [
        interval(&Counting, r, &lights).ci.map(|x| x.bounds()),
        affine(&Counting, r, &lights).ci.map(|x| x.bounds()),
    ] {
        assert!(
            c.r.contains(2.0) && c.r.width() < 1e-12,
            "two steps everywhere: {c:?}"
        );
        assert!(c.g.lo() > 1.19 && c.g.hi() < 1.22, "{c:?}");
    }
    assert_eq!(
        loop_cap_hits(),
        before,
        "no cap for a loop whose mask is always certain"
    );

    // t in [0.65, 0.75]: the exit falls inside the region. After one certain step
    // x is in [0.95, 1.05]: some points leave (steps = 1), the others take one more step
    // (steps = 2); then every point has left. No cap.
    let r = Region {
        u: [0.3, 0.31],
        v: [0.65, 0.75],
    };
    for c in [
        interval(&Counting, r, &lights).ci.map(|x| x.bounds()),
        affine(&Counting, r, &lights).ci.map(|x| x.bounds()),
    ] {
        assert!(
            c.r.contains(1.0) && c.r.contains(2.0) && c.r.lo() > 0.99 && c.r.hi() < 2.01,
            "{c:?}"
        );
        assert!(
            c.g.contains(1.05) && c.g.contains(1.25) && c.g.lo() > 0.94 && c.g.hi() < 1.36,
            "{c:?}"
        );
    }
    assert_eq!(loop_cap_hits(), before);

    // A condition the body never changes: uncertain forever over a range that straddles
    // it, so the loop stops at the cap and says so.
    let r = Region {
        u: [0.4, 0.6],
        v: [0.5, 0.51],
    };
    let c = interval(&Forever, r, &lights).ci;
    assert!(loop_cap_hits() > before);
    assert!(
        c.r.contains(0.0) && c.r.hi() >= LOOP_CAP as f64 - 1.0,
        "{c:?}"
    );

    // Points are exact.
    let p = point(&Counting, 0.3, 0.65, &lights);
    assert_eq!(p.ci.r, 2.0);
}
