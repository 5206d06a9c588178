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
}

#[test]
fn a_certain_loop_runs_exactly_and_an_uncertain_one_stops_at_the_cap() {
    let lights = Lights::default();
    // t in [0.6, 0.61]: 0.6 -> 0.9 -> 1.2, every point leaves after two steps.
    let r = Region { u: [0.3, 0.31], v: [0.6, 0.61] };
    let before = loop_cap_hits();
    for c in [interval(&Counting, r, &lights).ci.map(|x| x.bounds()), affine(&Counting, r, &lights).ci.map(|x| x.bounds())] {
        assert!(c.r.contains(2.0) && c.r.width() < 1e-12, "two steps everywhere: {c:?}");
        assert!(c.g.lo() > 1.19 && c.g.hi() < 1.22, "{c:?}");
    }
    assert_eq!(loop_cap_hits(), before, "no cap for a loop whose mask is always certain");

    // t in [0.65, 0.75]: the exit falls inside the region, the merged x keeps its lower
    // bound, the mask stays uncertain: the loop stops at the cap and says so.
    let r = Region { u: [0.3, 0.31], v: [0.65, 0.75] };
    let c = interval(&Counting, r, &lights).ci;
    assert!(loop_cap_hits() > before);
    assert!(c.r.hi() >= LOOP_CAP as f64 - 1.0, "{c:?}");
    assert!(c.r.contains(2.0) && c.r.contains(1.0));

    // Points are exact.
    let p = point(&Counting, 0.3, 0.65, &lights);
    assert_eq!(p.ci.r, 2.0);
}
