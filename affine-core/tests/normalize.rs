//! `Vec3::normalize` on every range type against dense f64 sampling: the
//! enclosure holds every sampled unit vector and is never unbounded, also over
//! boxes that hold or touch the zero vector, where its components are at most
//! `[-1, 1]` (an affine form off the origin may reach a little past 1: the
//! linearisation's own slack, kept for its correlations).

use affine_core::{Affine, Deriv, Grad, Interval, Raa, Vec3};
use affine_stress::cases::{Case, Tolerance};

/// Boxes `[lo, hi]` per component: tiny to wide, off the origin, touching it,
/// holding it.
fn boxes() -> Vec<[(f64, f64); 3]> {
    vec![
        [(0.6, 0.6 + 1e-6), (0.8, 0.8 + 1e-6), (-1e-6, 1e-6)],
        [(0.5, 0.52), (-0.3, -0.29), (0.8, 0.81)],
        [(0.9, 1.1), (-0.2, 0.2), (-0.1, 0.3)],
        [(-2.0, 3.0), (1.0, 4.0), (-1.0, 1.0)],
        [(0.1, 0.5), (0.0, 0.2), (0.0, 0.1)],
        [(-0.5, 0.5), (-0.5, 0.5), (-0.5, 0.5)],
        [(-1e-3, 2e-3), (1e-3, 3e-3), (-2e-3, 1e-3)],
        [(1e3, 1e3 + 1.0), (-5e2, -4e2), (1.0, 9.0)],
    ]
}

fn check<S: Case>() {
    for b in boxes() {
        let v = Vec3::new(
            S::input(b[0].0, b[0].1),
            S::input(b[1].0, b[1].1),
            S::input(b[2].0, b[2].1),
        );
        let n = v.normalize();
        let holds_zero = b.iter().all(|&(lo, hi)| lo <= 0.0 && 0.0 <= hi);
        for c in [&n.x, &n.y, &n.z] {
            let r = c.bounds();
            assert!(
                r.lo().is_finite() && r.hi().is_finite(),
                "{}: {b:?}: component {r:?}",
                S::NAME
            );
            if holds_zero {
                assert!(r.lo() >= -1.0 && r.hi() <= 1.0, "{}: {b:?}: {r:?}", S::NAME);
            }
        }
        let k = 9;
        for i in 0..k {
            for j in 0..k {
                for l in 0..k {
                    let t = |m: usize| m as f64 / (k - 1) as f64;
                    let p = Vec3::new(
                        S::point(b[0].0, b[0].1, t(i)),
                        S::point(b[1].0, b[1].1, t(j)),
                        S::point(b[2].0, b[2].1, t(l)),
                    );
                    let q = p.normalize();
                    let tol = Tolerance {
                        relative: 1e-14,
                        scale: 1.0,
                        ..Tolerance::strict()
                    };
                    for (e, x) in [(&n.x, &q.x), (&n.y, &q.y), (&n.z, &q.z)] {
                        if let Err(m) = e.check(x, &tol) {
                            panic!("{}: {b:?} at ({i}, {j}, {l}): {m}", S::NAME);
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn normalize_holds_every_sampled_direction() {
    check::<Interval>();
    check::<Affine>();
    check::<Raa>();
    check::<Deriv<Interval>>();
    check::<Deriv<Affine>>();
    check::<Grad<Affine>>();
}

#[test]
fn normalize_is_tight_off_the_origin_and_nan_free_at_it() {
    // A texel-sized box around a unit direction: the enclosure is of the box's size.
    let v = Vec3::new(
        Affine::from_range(0.6, 0.6 + 1e-4),
        Affine::from_range(0.8, 0.8 + 1e-4),
        Affine::from_range(0.0, 1e-4),
    );
    let n = v.normalize();
    for c in [&n.x, &n.y, &n.z] {
        assert!(c.bounds().width() < 4e-4, "{:?}", c.bounds());
    }
    // The zero vector: NaN on points (RenderMan's), [-1, 1] over a range.
    let z = Vec3::new(0.0f64, 0.0, 0.0).normalize();
    assert!(z.x.is_nan());
    let zr = Vec3::new(
        Interval::point(0.0),
        Interval::point(0.0),
        Interval::point(0.0),
    )
    .normalize();
    assert!(zr.x.lo() >= -1.0 && zr.x.hi() <= 1.0, "{zr:?}");
    assert_eq!(
        zr.x.decoration(),
        affine_core::Decoration::OutsideDomain,
        "the undefined direction stays flagged"
    );
}
