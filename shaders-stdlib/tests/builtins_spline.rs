//! `spline` on points against RenderMan's definition written out per basis, and on
//! intervals and affine forms against dense f64 sampling: inside one segment,
//! across knots, over the whole range, for floats and colours.

mod common;
use common::{Random, XorShift64Star};
use shaders_stdlib::builtins::spline::{spline, spline_color, Basis};
use shaders_stdlib::{Affine, Color, Interval, Scalar};

/// The segment polynomials in closed form (RISpec's bases).
fn reference(basis: Basis, x: f64, k: &[f64]) -> f64 {
    let n = k.len();
    let step = basis.step();
    let nseg = (n - 4) / step + 1;
    let u = x.clamp(0.0, 1.0) * nseg as f64;
    let i = (u.floor() as usize).min(nseg - 1);
    let t = u - i as f64;
    let p = &k[i * step..i * step + 4];
    let (t2, t3) = (t * t, t * t * t);
    match basis {
        Basis::CatmullRom => {
            0.5 * (2.0 * p[1]
                + (-p[0] + p[2]) * t
                + (2.0 * p[0] - 5.0 * p[1] + 4.0 * p[2] - p[3]) * t2
                + (-p[0] + 3.0 * p[1] - 3.0 * p[2] + p[3]) * t3)
        }
        Basis::BSpline => {
            ((1.0 - t).powi(3) * p[0]
                + (3.0 * t3 - 6.0 * t2 + 4.0) * p[1]
                + (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) * p[2]
                + t3 * p[3])
                / 6.0
        }
        Basis::Bezier => {
            let s = 1.0 - t;
            s * s * s * p[0] + 3.0 * s * s * t * p[1] + 3.0 * s * t2 * p[2] + t3 * p[3]
        }
        Basis::Hermite => {
            (2.0 * t3 - 3.0 * t2 + 1.0) * p[0]
                + (t3 - 2.0 * t2 + t) * p[1]
                + (-2.0 * t3 + 3.0 * t2) * p[2]
                + (t3 - t2) * p[3]
        }
        Basis::Linear => (1.0 - t) * p[1] + t * p[2],
    }
}

/// Deterministic pseudo-random numbers.
fn knots(rng: &mut XorShift64Star, n: usize) -> Vec<f32> {
    (0..n)
        .map(|_| (rng.next_f64() * 4.0 - 2.0) as f32)
        .collect()
}

fn bases_and_counts() -> Vec<(Basis, usize)> {
    vec![
        (Basis::CatmullRom, 4),
        (Basis::CatmullRom, 13),
        (Basis::BSpline, 7),
        (Basis::Bezier, 10),
        (Basis::Hermite, 8),
        (Basis::Linear, 6),
    ]
}

#[test]
fn points_follow_the_renderman_definition() {
    let mut rng = XorShift64Star::new(3);
    for (basis, n) in bases_and_counts() {
        let k32 = knots(&mut rng, n);
        let k: Vec<f64> = k32.iter().map(|&x| x as f64).collect();
        for j in 0..=400 {
            let x = j as f64 / 400.0 * 1.2 - 0.1;
            let got = spline(basis, &x, &k);
            let want = reference(basis, x, &k);
            assert!(
                (got - want).abs() < 1e-12,
                "{basis:?} n={n} x={x}: {got} vs {want}"
            );
            let g32 = spline(basis, &(x as f32), &k32);
            assert!((g32 as f64 - want).abs() < 1e-5, "{basis:?} f32 x={x}");
        }
    }
}

#[test]
fn interpolating_bases_pass_through_their_knots() {
    let k = [5.0f64, 1.0, -2.0, 3.0, 0.5, 7.0];
    // Catmull-Rom and linear: x = j / nseg hits k[j + 1].
    for basis in [Basis::CatmullRom, Basis::Linear] {
        for j in 0..=3 {
            let v = spline(basis, &(j as f64 / 3.0), &k);
            assert!((v - k[j + 1]).abs() < 1e-12, "{basis:?} at knot {j}: {v}");
        }
    }
}

/// Dense samples of the range must lie in the enclosure.
fn check_range(basis: Basis, k32: &[f32], lo: f64, hi: f64) {
    let k: Vec<f64> = k32.iter().map(|&x| x as f64).collect();
    let ki: Vec<Interval> = k32.iter().map(|&x| Interval::cst(x)).collect();
    let ka: Vec<Affine> = k32.iter().map(|&x| Affine::cst(x)).collect();
    let iv = spline(basis, &Interval::new(lo, hi), &ki);
    let af = spline(basis, &Affine::from_range(lo, hi), &ka).bounds();
    for j in 0..=500 {
        let x = lo + (hi - lo) * j as f64 / 500.0;
        let p = reference(basis, x, &k);
        let tol = 1e-12 * (1.0 + p.abs());
        assert!(
            iv.lo() - tol <= p && p <= iv.hi() + tol,
            "{basis:?} [{lo}, {hi}]: interval {iv:?} misses {p} at {x}"
        );
        assert!(
            af.lo() - tol <= p && p <= af.hi() + tol,
            "{basis:?} [{lo}, {hi}]: affine {af:?} misses {p} at {x}"
        );
    }
}

#[test]
fn ranges_inside_a_segment_across_knots_and_everywhere_are_enclosed() {
    let mut rng = XorShift64Star::new(17);
    for (basis, n) in bases_and_counts() {
        let k = knots(&mut rng, n);
        let nseg = basis.segments(n) as f64;
        // Inside one segment, straddling the first inner knot, spanning all, clamped ends.
        let inner = 1.0 / nseg;
        for (lo, hi) in [
            (0.1 * inner, 0.6 * inner),
            (0.8 * inner, 1.3 * inner),
            (0.0, 1.0),
            (-0.2, 0.3),
            (0.7, 1.4),
        ] {
            check_range(basis, &k, lo, hi);
        }
        for _ in 0..60 {
            let a = rng.next_f64() * 1.2 - 0.1;
            let w = 10f64.powf(-4.0 + 3.5 * rng.next_f64());
            check_range(basis, &k, a, a + w);
        }
    }
}

#[test]
fn affine_splines_stay_correlated_with_their_input_inside_a_segment() {
    // spline(x) - spline(x) is 0 only if the result keeps x's symbol; a small
    // range inside one segment gives a width close to |slope| * width.
    let k = [0.0f32, 0.0, 1.0, 1.0];
    let x = Affine::from_range(0.4, 0.41);
    let y = spline(Basis::CatmullRom, &x, &k.map(Affine::cst));
    // With knots 0 0 1 1 the segment is 0.5 (t + 3t^2 - 2t^3), slope 0.5 (1 + 6t - 6t^2)
    // = 1.223 at t = 0.405: the enclosure is within 5 % of slope * width.
    let slope = 0.5 * (1.0 + 6.0 * 0.405 - 6.0 * 0.405 * 0.405);
    assert!(y.bounds().width() < 1.05 * slope * 0.01, "{:?}", y.bounds());
    // Correlated: taking the slope times x away leaves almost nothing.
    let rest = y.clone() - x.mul_f32(slope as f32);
    assert!(
        rest.bounds().width() < 0.1 * y.bounds().width(),
        "{:?}",
        rest.bounds()
    );
    // Intervals over constant knots use the centered form: tight too (no
    // correlation to keep; Horner in intervals overestimates every product).
    let i = spline(
        Basis::CatmullRom,
        &Interval::new(0.4, 0.41),
        &k.map(Interval::cst),
    );
    assert!(i.width() < 1.05 * slope * 0.01, "{i:?}");
}

#[test]
fn colour_splines_match_per_channel_splines_and_are_enclosed() {
    let mut rng = XorShift64Star::new(29);
    let n = 13;
    let kc: Vec<Color<f32>> = (0..n)
        .map(|_| {
            Color::new(
                rng.next_f64() as f32,
                rng.next_f64() as f32,
                rng.next_f64() as f32,
            )
        })
        .collect();
    let ch = |f: fn(&Color<f32>) -> f32| -> Vec<f64> { kc.iter().map(|c| f(c) as f64).collect() };
    let (kr, kg, kb) = (ch(|c| c.r), ch(|c| c.g), ch(|c| c.b));
    let lift =
        |c: &Color<f32>| Color::new(Interval::cst(c.r), Interval::cst(c.g), Interval::cst(c.b));
    let ki: Vec<Color<Interval>> = kc.iter().map(lift).collect();
    let ka: Vec<Color<Affine>> = kc
        .iter()
        .map(|c| Color::new(Affine::cst(c.r), Affine::cst(c.g), Affine::cst(c.b)))
        .collect();
    let k64: Vec<Color<f64>> = kc
        .iter()
        .map(|c| Color::new(c.r as f64, c.g as f64, c.b as f64))
        .collect();
    for _ in 0..80 {
        let lo = rng.next_f64();
        let hi = (lo + 10f64.powf(-3.0 + 2.5 * rng.next_f64())).min(1.0);
        let iv = spline_color(Basis::CatmullRom, &Interval::new(lo, hi), &ki);
        let af = spline_color(Basis::CatmullRom, &Affine::from_range(lo, hi), &ka);
        for j in 0..=100 {
            let x = lo + (hi - lo) * j as f64 / 100.0;
            let p = spline_color(Basis::CatmullRom, &x, &k64);
            let want = [
                reference(Basis::CatmullRom, x, &kr),
                reference(Basis::CatmullRom, x, &kg),
                reference(Basis::CatmullRom, x, &kb),
            ];
            let got = [p.r, p.g, p.b];
            let ib = iv.bounds();
            let ab = af.bounds();
            for c in 0..3 {
                assert!((got[c] - want[c]).abs() < 1e-12);
                let tol = 1e-12;
                assert!(ib[c].lo() - tol <= want[c] && want[c] <= ib[c].hi() + tol);
                assert!(ab[c].lo() - tol <= want[c] && want[c] <= ab[c].hi() + tol);
            }
        }
    }
}

#[test]
fn names_and_knot_counts() {
    assert_eq!(Basis::from_name("catmull-rom"), Some(Basis::CatmullRom));
    assert_eq!(Basis::from_name("bspline"), Some(Basis::BSpline));
    assert_eq!(Basis::from_name("nurbs"), None);
    assert!(Basis::Bezier.valid_knots(7) && !Basis::Bezier.valid_knots(6));
    assert!(Basis::Hermite.valid_knots(6) && !Basis::Hermite.valid_knots(5));
    assert_eq!(Basis::CatmullRom.segments(13), 10);
}

#[test]
fn derivative_carriers_evaluate_each_sample_in_its_own_segment() {
    use shaders_stdlib::{Deriv, Grad};
    let k = [0.0f64, 1.0, -1.0, 2.0, 0.5, 3.0, -2.0];
    let kd: Vec<Deriv<f64>> = k.iter().map(|&x| Deriv::constant(x)).collect();
    // The three evaluations fall in three different segments (nseg = 4).
    let (a, b, c) = (0.1, 0.45, 0.9);
    let d = spline(Basis::CatmullRom, &Deriv::new(a, b, c), &kd);
    assert_eq!(d.f, spline(Basis::CatmullRom, &a, &k));
    assert_eq!(d.fu, spline(Basis::CatmullRom, &b, &k));
    assert_eq!(d.fv, spline(Basis::CatmullRom, &c, &k));
    // Over ranges: each component encloses its own samples.
    let ki: Vec<Deriv<Interval>> = k
        .iter()
        .map(|&x| Deriv::constant(Interval::point(x)))
        .collect();
    let r = spline(
        Basis::CatmullRom,
        &Deriv::new(
            Interval::new(0.1, 0.12),
            Interval::new(0.45, 0.5),
            Interval::new(0.7, 0.9),
        ),
        &ki,
    );
    for j in 0..=50 {
        let f = j as f64 / 50.0;
        assert!(r
            .f
            .contains(reference(Basis::CatmullRom, 0.1 + 0.02 * f, &k)));
        assert!(r
            .fu
            .contains(reference(Basis::CatmullRom, 0.45 + 0.05 * f, &k)));
        assert!(r
            .fv
            .contains(reference(Basis::CatmullRom, 0.7 + 0.2 * f, &k)));
    }
    // Grad: the derivative of the segment polynomial (chain rule through Horner).
    let kg: Vec<Grad<f64>> = k.iter().map(|&x| Grad::constant(x)).collect();
    let g = spline(Basis::CatmullRom, &Grad::new(0.3, 1.0, 0.0), &kg);
    let h = 1e-6;
    let fd = (reference(Basis::CatmullRom, 0.3 + h, &k)
        - reference(Basis::CatmullRom, 0.3 - h, &k))
        / (2.0 * h);
    assert!((g.du - fd).abs() < 1e-5, "{} vs {fd}", g.du);
}
