//! Test support for the interval families: a table of spicy ranges, dense
//! sampling of a range, and the containment checks every op runs against an
//! f64 point reference.
//!
//! The rule checked: for every sample point (a finite real inside the input),
//! a finite reference value must lie in the enclosure (within `tol`, which is
//! zero unless the reference formula itself rounds several times); a NaN
//! reference (the point is outside the domain) requires the result to be
//! decorated `OutsideDomain`. Every result must also be a valid interval
//! (no NaN endpoint, `lo <= hi`, `lo != +inf`, `hi != -inf`), and an
//! `OutsideDomain` input must give an `OutsideDomain` result.

use core::f64::consts::{FRAC_PI_2, PI};

use super::{Decoration, Interval};

const INF: f64 = f64::INFINITY;
const OD: Decoration = Decoration::OutsideDomain;

/// The ranges every op is checked over: zeros of both signs, poles and
/// domain edges, `+-1`, multiples of pi/2, integers and halves, huge and tiny
/// magnitudes, widths from 1e-12 to 1e6 and beyond, half-lines and the
/// entire line.
pub(super) fn spicy() -> Vec<Interval> {
    let r = |a: f64, b: f64| Interval::new(a, b);
    vec![
        r(0.0, 0.0),
        r(-0.0, -0.0),
        r(-0.0, 0.0),
        r(0.0, 1.0),
        r(-1.0, 0.0),
        r(-1.0, 1.0),
        r(1.0, 2.0),
        r(-2.0, -1.0),
        r(0.5, 0.5),
        r(2.5, 2.5),
        r(-2.5, -1.5),
        r(3.0, 7.0),
        r(-7.0, -3.0),
        r(1.0, 1.0),
        r(-1.0, -1.0),
        r(4.0, 4.0),
        r(0.999999, 1.000001),
        r(-1.000001, -0.999999),
        r(-1.5, 1.5),
        r(2.0, 3.0),
        r(-3.0, -2.0),
        r(0.25, 0.75),
        r(0.1, 0.3),
        r(-0.3, -0.1),
        r(0.9, 1.1),
        r(1e-300, 1e-299),
        r(-1e-300, 1e-300),
        r(5e-324, 1e-320),
        r(-1e-310, -5e-324),
        r(1e300, 1e301),
        r(-1e300, 1e300),
        r(f64::MAX / 2.0, f64::MAX),
        r(-f64::MAX, -1e308),
        r(0.5, 0.5 + 1e-12),
        r(1.0, 1.0 + 1e-12),
        r(-1e-12, 1e-12),
        r(10.0, 10.0 + 1e-9),
        r(-1e6, 1e6),
        r(0.0, 1e6),
        r(1e5, 1e6),
        r(FRAC_PI_2 - 1e-12, FRAC_PI_2 + 1e-12),
        r(PI - 0.1, PI + 0.1),
        r(-FRAC_PI_2, FRAC_PI_2),
        r(0.0, PI),
        r(0.0, 2.0 * PI),
        r(PI, PI),
        r(FRAC_PI_2, FRAC_PI_2),
        r(3.0 * FRAC_PI_2, 3.0 * FRAC_PI_2),
        r(-PI, -PI),
        r(1e15, 1e15 + 1.0),
        r(1e16, 1e16),
        r(1e300, 1e300),
        r(100.0, 1000.0),
        r(-1000.0, -700.0),
        r(700.0, 710.0),
        r(-750.0, -740.0),
        r(f64::NEG_INFINITY, 0.0),
        r(f64::NEG_INFINITY, -0.0),
        r(0.0, INF),
        r(f64::NEG_INFINITY, -1.0),
        r(1.0, INF),
        r(0.5, INF),
        r(f64::NEG_INFINITY, 0.5),
        r(f64::NEG_INFINITY, 1e300),
        r(-1e300, INF),
        Interval::entire(),
    ]
}

/// A smaller table for ops with three arguments.
pub(super) fn spicy_small() -> Vec<Interval> {
    let r = |a: f64, b: f64| Interval::new(a, b);
    vec![
        r(0.0, 0.0),
        r(0.0, 1.0),
        r(-1.0, 1.0),
        r(1.0, 2.0),
        r(-2.0, -1.0),
        r(0.5, 0.5),
        r(0.25, 0.75),
        r(-1e-12, 1e-12),
        r(1e300, 1e301),
        r(-1e300, 1e300),
        r(1e-300, 1e-299),
        r(-1e6, 1e6),
        r(0.0, INF),
        r(f64::NEG_INFINITY, -1.0),
        Interval::entire(),
    ]
}

/// Finite sample points inside `x`: the endpoints and their neighbours,
/// special values (zeros, `+-1`, tiny and huge), multiples of pi/2 and
/// integers and halves near the endpoints (all of them in a short range),
/// and about `n` interior points spaced linearly and geometrically.
pub(super) fn samples(x: Interval, n: usize) -> Vec<f64> {
    let (lo, hi) = (x.lo(), x.hi());
    let mut c = vec![lo, hi, lo.next_up(), hi.next_down()];
    for v in [
        0.0,
        -0.0,
        1.0,
        0.5,
        2.0,
        1e-300,
        f64::MIN_POSITIVE,
        5e-324,
        1e300,
        f64::MAX,
        1e15,
        9007199254740992.0,
    ] {
        c.push(v);
        c.push(-v);
    }
    let l = lo.max(-f64::MAX);
    let h = hi.min(f64::MAX);
    for e in [l, h] {
        let k = (e / FRAC_PI_2).round();
        for d in -2..=2 {
            let v = (k + f64::from(d)) * FRAC_PI_2;
            c.extend([v, v.next_up(), v.next_down()]);
        }
        let k = e.floor();
        for d in -2..=2 {
            let v = k + f64::from(d);
            c.extend([
                v,
                v.next_up(),
                v.next_down(),
                v + 0.5,
                (v + 0.5).next_up(),
                (v + 0.5).next_down(),
            ]);
        }
    }
    // Every integer and multiple of pi/2 of a short range (while they are
    // still distinct floats).
    if h - l < 64.0 && l.abs().max(h.abs()) < 1e15 {
        let mut v = l.ceil();
        while v <= h {
            c.extend([v, v.next_up(), v.next_down(), v + 0.5]);
            v += 1.0;
        }
        let mut k = (l / FRAC_PI_2).floor();
        while k * FRAC_PI_2 <= h {
            let v = k * FRAC_PI_2;
            c.extend([v, v.next_up(), v.next_down()]);
            k += 1.0;
        }
    }
    let n = n.max(2);
    for i in 1..n {
        let f = i as f64 / n as f64;
        c.push(l * (1.0 - f) + h * f);
    }
    // Geometric spacing over the positive and the negative part.
    let half = n / 2 + 1;
    if h > 0.0 {
        let a = l.max(1e-308);
        if a < h {
            let (la, lh) = (a.ln(), h.ln());
            for i in 0..=half {
                c.push((la + (lh - la) * i as f64 / half as f64).exp());
            }
        }
    }
    if l < 0.0 {
        let a = (-h).max(1e-308);
        if a < -l {
            let (la, ll) = (a.ln(), (-l).ln());
            for i in 0..=half {
                c.push(-(la + (ll - la) * i as f64 / half as f64).exp());
            }
        }
    }
    c.retain(|&s| s.is_finite() && x.contains(s));
    c
}

/// The endpoints and the midpoint of `x` that are finite: a sparse sample
/// for the secondary arguments of ops with three of them.
pub(super) fn few(x: Interval) -> Vec<f64> {
    let mut v = vec![x.lo(), x.mid(), x.hi()];
    v.retain(|s| s.is_finite());
    v
}

/// Asserts that `r` is a valid interval.
#[track_caller]
pub(super) fn assert_sane(r: Interval, what: &dyn Fn() -> String) {
    assert!(
        !r.lo().is_nan() && !r.hi().is_nan() && r.lo() <= r.hi() && r.lo() != INF && r.hi() != -INF,
        "{}: invalid result {r:?}",
        what()
    );
}

/// Asserts that a reference value `v` is consistent with the enclosure `r`.
#[track_caller]
pub(super) fn assert_in(r: Interval, v: f64, tol: f64, what: &dyn Fn() -> String) {
    if v.is_nan() {
        assert_eq!(
            r.decoration(),
            OD,
            "{}: NaN reference but result {r:?} is not decorated",
            what()
        );
    } else if v.is_finite() {
        assert!(
            r.lo() - tol <= v && v <= r.hi() + tol,
            "{}: reference {v:e} ({v:?}) not in {r:?}",
            what()
        );
    }
}

/// Checks a unary op `f` against its point reference `p` over [`spicy`].
#[track_caller]
pub(super) fn check_unary(name: &str, f: impl Fn(Interval) -> Interval, p: impl Fn(f64) -> f64) {
    for x in spicy() {
        let r = f(x);
        let what = || format!("{name}({x:?})");
        assert_sane(r, &what);
        assert_eq!(
            f(x.with_decoration(OD)).decoration(),
            OD,
            "{name}({x:?}): decoration lost"
        );
        for s in samples(x, 80) {
            assert_in(r, p(s), 0.0, &|| format!("{name}({x:?}) at {s:e}"));
        }
    }
}

/// Checks a binary op `f` against its point reference `p` over all pairs of
/// `xs` x `ys`, with `n` interior samples per axis.
#[track_caller]
pub(super) fn check_binary(
    name: &str,
    xs: &[Interval],
    ys: &[Interval],
    n: usize,
    f: impl Fn(Interval, Interval) -> Interval,
    p: impl Fn(f64, f64) -> f64,
) {
    for &x in xs {
        let sx = samples(x, n);
        for &y in ys {
            let r = f(x, y);
            let what = || format!("{name}({x:?}, {y:?})");
            assert_sane(r, &what);
            assert_eq!(
                f(x.with_decoration(OD), y).decoration(),
                OD,
                "{name}({x:?}, {y:?}): decoration lost"
            );
            assert_eq!(
                f(x, y.with_decoration(OD)).decoration(),
                OD,
                "{name}({x:?}, {y:?}): decoration lost"
            );
            for s in samples(y, n) {
                for &t in &sx {
                    assert_in(r, p(t, s), 0.0, &|| {
                        format!("{name}({x:?}, {y:?}) at ({t:e}, {s:e})")
                    });
                }
            }
        }
    }
}

/// A point strictly or loosely inside `x` chosen by `u` in `[0, 1]`, for
/// property tests: the infinite sides are cut at `+-f64::MAX`.
pub(super) fn point_in(x: Interval, u: f64) -> f64 {
    let (l, h) = (x.lo().max(-f64::MAX), x.hi().min(f64::MAX));
    (l * (1.0 - u) + h * u).clamp(l, h)
}
