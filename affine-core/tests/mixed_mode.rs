//! Mixed mode: both affine carriers keep an interval range beside the form
//! where it cuts into the form's bounds (`affine/range.rs`). These tests build
//! values whose range does cut in (products of wide uncorrelated inputs, whose
//! form carries the quadratic term), then check every operation on them
//! against dense f64 sampling of the inputs, so that a range left stale by an
//! operation (a kernel that returns a modified copy of its operand) or used
//! wrongly as a domain shows up as a missed value; and that the range is what
//! the bounds report: never wider than the interval product.

use affine_core::{Affine, Interval, Raa, Scalar};

/// A binary operation's name, on a carrier, and its f64 model.
type Binary<S> = (&'static str, fn(&S, &S) -> S, fn(f64, f64) -> f64);

/// `f` on a carrier and its f64 model.
struct Case<S> {
    name: &'static str,
    carrier: fn(&S) -> S,
    model: fn(f64) -> f64,
}

fn unary_cases<S: Scalar>() -> Vec<Case<S>> {
    let c = |name, carrier: fn(&S) -> S, model: fn(f64) -> f64| Case {
        name,
        carrier,
        model,
    };
    vec![
        c("neg", |x| -x.clone(), |x| -x),
        c("x + 0.75", |x| x.add_f32(0.75), |x| x + 0.75),
        c("x - 3", |x| x.sub_f32(3.0), |x| x - 3.0),
        c("2 - x", |x| x.rsub_f32(2.0), |x| 2.0 - x),
        c("-1.5 x", |x| x.mul_f32(-1.5), |x| -1.5 * x),
        c("x / 3", |x| x.div_f32(3.0), |x| x / 3.0),
        c("x / -0.5", |x| x.div_f32(-0.5), |x| x / -0.5),
        c("x * 1", |x| x.mul_f32(1.0), |x| x),
        c("x + 0", |x| x.add_f32(0.0), |x| x),
        c("sqr", |x| x.sqr(), |x| x * x),
        c("sin", |x| x.sin(), f64::sin),
        c("cos", |x| x.cos(), f64::cos),
        c("exp", |x| x.exp(), f64::exp),
        c("abs", |x| x.abs(), f64::abs),
        c("floor", |x| x.floor(), f64::floor),
        c("fract", |x| x.fract(), |x| x - x.floor()),
        c(
            "sqrt(x + 3)",
            |x| x.add_f32(3.0).sqrt(),
            |x| (x + 3.0).sqrt(),
        ),
        c(
            "1 / (x + 4)",
            |x| x.add_f32(4.0).recip(),
            |x| 1.0 / (x + 4.0),
        ),
        c("clamp", |x| x.clamp(0.0, 1.0), |x| x.clamp(0.0, 1.0)),
        c("x - x", |x| x.clone() - x.clone(), |_| 0.0),
        c("x * x", |x| x.clone() * x.clone(), |x| x * x),
        c(
            "(x + 1)(x - 1)",
            |x| x.add_f32(1.0) * x.sub_f32(1.0),
            |x| x * x - 1.0,
        ),
        c(
            "min(x, 1 - x)",
            |x| x.min(&x.rsub_f32(1.0)),
            |x| x.min(1.0 - x),
        ),
    ]
}

/// Inputs `p` over `[-1, 2]` and `q` over `[0.5, 3]` on their own symbols,
/// and the clipped value `w = p q` (its form's bounds are wider than the
/// interval product `[-3, 6]`).
fn inputs<S: Scalar>(make: fn(u8, f64, f64) -> S) -> (S, S) {
    (make(0, -1.0, 2.0), make(1, 0.5, 3.0))
}

const P: (f64, f64) = (-1.0, 2.0);
const Q: (f64, f64) = (0.5, 3.0);

fn grid(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| lo + (hi - lo) * i as f64 / n as f64)
}

fn check_carrier<S: Scalar>(label: &str, make: fn(u8, f64, f64) -> S) {
    let (p, q) = inputs(make);
    let w = p.clone() * q.clone();
    let wb = w.bounds();
    // The range is the interval product (up to its outward rounding).
    assert!(
        wb.lo() >= -3.0 - 1e-12 && wb.hi() <= 6.0 + 1e-12,
        "{label}: p q bounds {wb} wider than the interval product [-3, 6]"
    );
    // A second clipped value, to test binary operations between two of them.
    let z = (p.clone().add_f32(0.5)) * (q.clone().sub_f32(1.75));
    for case in unary_cases::<S>() {
        let r = (case.carrier)(&w).bounds();
        for a in grid(P.0, P.1, 48) {
            for b in grid(Q.0, Q.1, 48) {
                let t = (case.model)(a * b);
                assert!(
                    r.lo() <= t && t <= r.hi(),
                    "{label}: {} of p q at p = {a}, q = {b}: {t} outside {r}",
                    case.name
                );
            }
        }
    }
    let binary: [Binary<S>; 5] = [
        ("w + z", |w, z| w.clone() + z.clone(), |w, z| w + z),
        ("w - z", |w, z| w.clone() - z.clone(), |w, z| w - z),
        ("w z", |w, z| w.clone() * z.clone(), |w, z| w * z),
        ("max(w, z)", |w, z| w.max(z), f64::max),
        (
            "mix(w, z, 0.25)",
            |w, z| S::mix(w, z, &S::cst(0.25)),
            |w, z| w + 0.25 * (z - w),
        ),
    ];
    for (name, carrier, model) in binary {
        let r = carrier(&w, &z).bounds();
        for a in grid(P.0, P.1, 48) {
            for b in grid(Q.0, Q.1, 48) {
                let t = model(a * b, (a + 0.5) * (b - 1.75));
                assert!(
                    r.lo() <= t && t <= r.hi(),
                    "{label}: {name} at p = {a}, q = {b}: {t} outside {r}"
                );
            }
        }
    }
}

#[test]
fn affine_operations_on_clipped_values_hold_every_sample() {
    check_carrier::<Affine>("Affine", |_, lo, hi| Affine::from_range(lo, hi));
}

#[test]
fn raa_operations_on_clipped_values_hold_every_sample() {
    check_carrier::<Raa>("Raa", |slot, lo, hi| {
        if slot == 0 {
            Raa::from_range_u(lo, hi)
        } else {
            Raa::from_range_v(lo, hi)
        }
    });
}

/// Without the range, `p q` of the inputs above has bounds wider than the
/// interval product on both carriers; with it, the same as intervals.
#[test]
fn the_product_of_wide_inputs_is_no_wider_than_on_intervals() {
    let iv = Interval::new(-1.0, 2.0) * Interval::new(0.5, 3.0);
    let a = (Affine::from_range(-1.0, 2.0) * Affine::from_range(0.5, 3.0)).bounds();
    let r = (Raa::from_range_u(-1.0, 2.0) * Raa::from_range_v(0.5, 3.0)).bounds();
    for b in [a, r] {
        assert!(b.lo() >= iv.lo() && b.hi() <= iv.hi(), "{b} against {iv}");
    }
}

/// `clip` takes an enclosure found elsewhere: the bounds become the
/// intersection, and operations carry it on.
#[test]
fn clip_narrows_and_operations_carry_it() {
    let x = Raa::from_range_u(0.0, 1.0).clip(Interval::new(0.25, 0.5));
    let y = x.add_f32(1.0).bounds();
    assert!(y.lo() >= 1.25 - 1e-15 && y.hi() <= 1.5 + 1e-15, "{y}");
    let a = Affine::from_range(0.0, 1.0).clip(Interval::new(0.25, 0.5));
    let b = a.mul_f32(-2.0).bounds();
    assert!(b.lo() >= -1.0 - 1e-15 && b.hi() <= -0.5 + 1e-15, "{b}");
    // An entire form stays entire.
    assert!(Raa::entire()
        .clip(Interval::new(0.0, 1.0))
        .bounds()
        .hi()
        .is_infinite());
}
