//! `Deriv<Affine>` with correlated components: the triple `(x, x + h, x - h/2)`
//! made from one input form (as a surface makes `u` and `u + du`), so the shifted
//! components share the input's symbol and the difference identities of
//! `deriv/shift.rs` run. Every operation must enclose the f64 oracle at each
//! component jointly: at 65 points `t` of the input, every component's value and
//! the two divided differences `(fu - f)/h` and `(fv - f)/(-h/2)` contain the
//! point function's. And where the identities apply, the divided difference is
//! narrower than the independent evaluation's.

use affine_core::{Affine, Deriv, Interval, Scalar};
use affine_stress::ops::{Un, BINARY, UNARY};

/// The triple of one input over `[lo, hi]` shifted by `h` and `-h/2`.
fn triple(lo: f64, hi: f64, h: f64) -> Deriv<Affine> {
    let x = Affine::from_range(lo, hi);
    Deriv::new(
        x.clone(),
        x.clone() + Affine::constant(h),
        x - Affine::constant(0.5 * h),
    )
}

/// `x` inside `i` up to a relative `1e-12` (the oracle's own rounding).
fn holds(i: Interval, x: f64) -> bool {
    if !x.is_finite() {
        return true;
    }
    let tol = 1e-12 * (1.0 + x.abs());
    i.lo() - tol <= x && x <= i.hi() + tol
}

/// Whether every component and both divided differences of `r` hold the point
/// values `[g(x), g(x + h), g(x - h/2)]` at the sampled input.
fn check(r: &Deriv<Affine>, p: [f64; 3], h: f64) -> Result<(), String> {
    for (k, (c, x)) in [&r.f, &r.fu, &r.fv].into_iter().zip(p).enumerate() {
        if !holds(c.bounds(), x) {
            return Err(format!("component {k}: {x} outside {:?}", c.bounds()));
        }
    }
    if p.iter().all(|x| x.is_finite()) {
        let du = r.du(&Affine::constant(h));
        let dv = r.dv(&Affine::constant(-0.5 * h));
        let (eu, ev) = ((p[1] - p[0]) / h, (p[2] - p[0]) / (-0.5 * h));
        // The oracle's differences carry the rounding of the point values.
        let slack = |e: f64| 1e-9 * (1.0 + e.abs());
        let inside = |i: Interval, e: f64| {
            !i.lo().is_finite()
                || !i.hi().is_finite()
                || (i.lo() - slack(e) <= e && e <= i.hi() + slack(e))
        };
        if !inside(du.bounds(), eu) {
            return Err(format!("Du: {eu} outside {:?}", du.bounds()));
        }
        if !inside(dv.bounds(), ev) {
            return Err(format!("Dv: {ev} outside {:?}", dv.bounds()));
        }
    }
    Ok(())
}

const RANGES: [(f64, f64); 9] = [
    (0.3, 0.3 + 1.0 / 512.0),
    (0.6, 0.61),
    (-0.4, 0.2),
    (1.5, 1.75),
    (2.0, 6.0),
    (-3.0, -2.9),
    (0.01, 0.02),
    (10.0, 10.5),
    (-0.001, 0.001),
];
const STEPS: [f64; 4] = [1.0 / 512.0, 0.01, -0.05, 0.5];

#[test]
fn unary_ops_on_correlated_triples_hold_values_and_divided_differences() {
    let mut failures = Vec::new();
    for &op in UNARY {
        for (lo, hi) in RANGES {
            for h in STEPS {
                let r = op.apply(&triple(lo, hi, h));
                for k in 0..=64 {
                    let x = lo + (hi - lo) * k as f64 / 64.0;
                    let xs = [x, x + h, x - 0.5 * h];
                    if !xs.iter().all(|&x| op.in_domain(x)) {
                        continue;
                    }
                    let p = xs.map(|x| op.apply(&x));
                    if let Err(m) = check(&r, p, h) {
                        failures.push(format!("{op:?} on [{lo}, {hi}] h {h} at {x}: {m}"));
                        break;
                    }
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn binary_ops_on_correlated_triples_hold_values_and_divided_differences() {
    let mut failures = Vec::new();
    for &op in BINARY {
        for (a, b) in [(0, 1), (1, 3), (2, 4), (5, 6), (3, 7), (0, 8), (4, 4)] {
            let ((alo, ahi), (blo, bhi)) = (RANGES[a], RANGES[b]);
            for h in STEPS {
                // The second argument moves by its own step, both with the same
                // parameter step (as two globals along one du).
                let (x, y) = (triple(alo, ahi, h), triple(blo, bhi, 0.3 * h));
                let r = op.apply(&x, &y);
                for k in 0..=64 {
                    let s = k as f64 / 64.0;
                    let xa = alo + (ahi - alo) * s;
                    let yb = blo + (bhi - blo) * (1.0 - s);
                    let xs = [xa, xa + h, xa - 0.5 * h];
                    let ys = [yb, yb + 0.3 * h, yb - 0.15 * h];
                    if !(0..3).all(|c| op.in_domain(xs[c], ys[c])) {
                        continue;
                    }
                    let p = [0, 1, 2].map(|c| op.apply(&xs[c], &ys[c]));
                    if let Err(m) = check(&r, p, h) {
                        failures.push(format!(
                            "{op:?} on [{alo}, {ahi}] x [{blo}, {bhi}] h {h} at {s}: {m}"
                        ));
                        break;
                    }
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The sampled range width of `(g(x + h) - g(x)) / h` over `x` in `[lo, hi]`.
fn true_spread(g: impl Fn(f64) -> f64, lo: f64, hi: f64, h: f64) -> f64 {
    let d: Vec<f64> = (0..=4096)
        .map(|k| lo + (hi - lo) * k as f64 / 4096.0)
        .map(|x| (g(x + h) - g(x)) / h)
        .collect();
    d.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - d.iter().cloned().fold(f64::INFINITY, f64::min)
}

#[test]
fn divided_differences_are_narrower_than_with_independent_shifted_values() {
    // A texel of 1/512 in u, shifted by one texel; sin and cos of 2 pi 10 u as in
    // the bump shader, the others of 1 + u. What is compared is the width beyond
    // the true (sampled) spread of the divided difference: the enclosure's excess.
    // Measured ratios (independent / ours): sin 2.0 at 0.3 (where the excess is
    // cos's own linearization over the texel, which the identity keeps) and 13.7
    // at 0.41, cos 130, exp 1025, sqrt 890, inversesqrt 258, recip 444, ln 667.
    let h = 1.0 / 512.0;
    let k = 2.0 * std::f32::consts::PI * 10.0;
    for (op, lo, scale, least) in [
        (Un::Sin, 0.3, k, 1.5),
        (Un::Sin, 0.41, k, 10.0),
        (Un::Cos, 0.3, k, 50.0),
        (Un::Exp, 1.3, 1.0, 100.0),
        (Un::Sqrt, 1.3, 1.0, 100.0),
        (Un::InverseSqrt, 1.3, 1.0, 100.0),
        (Un::Recip, 1.3, 1.0, 100.0),
        (Un::Ln, 1.3, 1.0, 100.0),
        (Un::Sqr, 1.3, 1.0, 1000.0),
    ] {
        let hi = lo + 1.0 / 512.0;
        let t = triple(lo, hi, h).mul_f32(scale);
        let ours = op.apply(&t).du(&Affine::constant(h)).bounds().width();
        // The old way: the op evaluated on each component by itself.
        let direct = ((op.apply(&t.fu) - op.apply(&t.f)) / Affine::constant(h))
            .bounds()
            .width();
        let s = scale as f64;
        let spread = true_spread(|x| op.apply(&(s * x)), lo, hi, h);
        let (e_ours, e_direct) = (ours - spread, direct - spread);
        assert!(
            e_ours >= -1e-9 * spread.max(1.0),
            "{op:?}: narrower than the true spread"
        );
        assert!(e_ours * least <= e_direct, "{op:?} at {lo}: Du excess {e_ours} against {e_direct} evaluated independently (true spread {spread})");
    }
    // Products: the shifted product shares the main one's error.
    let x = triple(1.0, 1.0 + h, h);
    let y = triple(0.5, 0.5 + h, h).mul_f32(k).sin();
    let ours = (x.clone() * y.clone())
        .du(&Affine::constant(h))
        .bounds()
        .width();
    let direct = ((x.fu.clone() * y.fu.clone() - x.f.clone() * y.f.clone()) / Affine::constant(h))
        .bounds()
        .width();
    assert!(ours < direct, "mul: {ours} against {direct}");
}

/// A constant factor or divisor (an octave's frequency, a uniform parameter: the
/// same number in all three components) scales the shifted components directly:
/// the values and divided differences hold, and `Du(x c)` is `c Du(x)` up to
/// rounding, as narrow as `x`'s own.
#[test]
fn constant_factors_scale_the_shifted_components() {
    let h = 1.0 / 512.0;
    for (lo, hi) in [(0.3, 0.3 + 1.0 / 512.0), (-2.0, -1.5), (10.0, 10.25)] {
        let x = triple(lo, hi, h);
        let x = x.clone() * x; // a nonlinear value with its own shifted components
        for c in [4.0, -0.375, 128.0] {
            let k = Deriv::new(
                Affine::constant(c),
                Affine::constant(c),
                Affine::constant(c),
            );
            for (name, r, g) in [
                ("product", x.clone() * k.clone(), c),
                ("quotient", x.clone() / k.clone(), 1.0 / c),
            ] {
                for s in 0..=64 {
                    let t = lo + (hi - lo) * s as f64 / 64.0;
                    let p = [t, t + h, t - 0.5 * h].map(|y| y * y * g);
                    check(&r, p, h)
                        .unwrap_or_else(|m| panic!("{name} by {c} on [{lo}, {hi}]: {m}"));
                }
                let hc = Affine::constant(h);
                let (w, w0) = (r.du(&hc).bounds().width(), x.du(&hc).bounds().width());
                assert!(
                    w <= w0 * g.abs() * (1.0 + 1e-9) + 1e-12,
                    "{name} by {c}: Du width {w} against {}",
                    w0 * g.abs()
                );
            }
        }
    }
}
