//! `abs sign floor ceil round fract modulo min max clamp step smoothstep`.
//!
//! Each is exact (the input itself, a constant, or an exact shift) when its
//! kink or jump lies outside the range, and approximated when it lies inside:
//!
//! - Piecewise-linear functions (`abs`, `max`, `min`, `clamp`) use the
//!   Chebyshev slope, the secant `(f(b) - f(a)) / (b - a)`; then
//!   `g = f - alpha t` is piecewise linear, so its range is the hull of its
//!   values at the ends and the kinks, all computed exactly or with directed
//!   rounding. For `|t|` on `[a, b]`, `a < 0 < b`: `alpha = (a + b)/(b - a)`,
//!   `g(a) = g(b) = -a (1 + alpha)`, `g(0) = 0`, so `zeta = delta = g(a)/2`.
//!   As everywhere, the range (slope 0) is used instead when the line's range is
//!   more than [`WIDTH_SLACK`] times wider than the function's.
//! - `min(x, y) = x - relu(x - y)` and `max(x, y) = y + relu(x - y)` (the
//!   `(x + y -+ |x - y|)/2` identities), with `relu` approximated over the
//!   range of `x - y` as above and the result assembled as one bivariate
//!   combination `ax x + ay y + zeta +- delta`: a single new symbol.
//! - Staircases (`floor`, `ceil`, `round`): `floor(t) - t` is in `(-1, 0]`,
//!   `ceil(t) - t` in `[0, 1)`, `round(t) - t` in `[-1/2, 1/2]`, so `t + c +- 1/2`
//!   keeps the correlation with `t`; it is used when it is at most
//!   `WIDTH_SLACK` times as wide as the range `[f(a), f(b)]` (two or more
//!   jumps), else the range. `fract` and `modulo` jump down, so with a jump
//!   inside their range `[0, 1]` / `[0, m]` is always the tighter choice.
//! - `step(edge, x)` with the edge inside the range is the mask `1/2 +- 1/2`
//!   on a fresh symbol. Chosen over the sloped Chebyshev line: any line
//!   approximating a unit jump has error at least 1/2, so a slope buys no
//!   smaller error term, and the sloped line's range leaves `[0, 1]`
//!   (`[-s|a|, 1 + s b]`), which makes masks, `decide` and blends looser. The
//!   constant mask stays exactly within `[0, 1]`.
//! - `smoothstep` (RenderMan's order: 0 below `e0`, else 1 from `e1` on, else
//!   the cubic): with `e0 < e1`, the clamped Hermite cubic `S(t) = 3t^2 - 2t^3`
//!   of `t = (x - e0)/(e1 - e0)` is convex on `t <= 1/2` (flat, then curving
//!   up) and concave on `t >= 1/2`, so it is cut at `t = 1/2` (a float) and
//!   approximated by the piecewise scheme of `approx.rs`.

use super::approx::{approx_from_g, approximate, split, Approx, Curve, Piece, Shape, WIDTH_SLACK};
use super::eft::{add_hi, mul_lh, sub_hi, sub_lo, two_sum};
use super::elementary::recip;
use super::form::Form;
use super::form::{affine_approx, combo, div_scalar, mul, neg, shift, shift_interval, sub};
use crate::interval::Decoration;
use crate::round::{div_down, div_up, mul_up};

/// The slope-`alpha` approximation of a piecewise-linear `f` known exactly
/// at its ends and kinks `pts = [(t, f(t))]`.
fn pwl_approx(alpha: f64, pts: &[(f64, f64)]) -> Option<Approx> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &(t, f) in pts {
        let (pl, ph) = mul_lh(alpha, t);
        lo = lo.min(sub_lo(f, ph));
        hi = hi.max(sub_hi(f, pl));
    }
    approx_from_g(alpha, lo, hi)
}

/// The approximation of a piecewise-linear `f` over `[a, b]` with range
/// `[rlo, rhi]`: the secant line if it fits, else the range.
fn pwl<F: Form>(
    x: &F,
    a: f64,
    b: f64,
    pts: &[(f64, f64)],
    rlo: f64,
    rhi: f64,
    dec: Decoration,
) -> F {
    let alpha = (pts[pts.len() - 1].1 - pts[0].1) / (b - a);
    if let Some(ap) = pwl_approx(alpha, pts) {
        if ap.width(a, b) <= WIDTH_SLACK * sub_hi(rhi, rlo) {
            return affine_approx(x, ap.alpha, ap.zeta, ap.delta, dec);
        }
    }
    F::from_bounds(rlo, rhi, dec)
}

/// `|x|`.
pub(crate) fn abs<F: Form>(x: &F) -> F {
    if x.is_entire() {
        return x.clone();
    }
    let (a, b) = x.lo_hi();
    if a >= 0.0 {
        return x.clone();
    }
    if b <= 0.0 {
        return neg(x);
    }
    pwl(
        x,
        a,
        b,
        &[(a, -a), (0.0, 0.0), (b, b)],
        0.0,
        (-a).max(b),
        x.dec(),
    )
}

/// `relu(d) = max(d, 0)` over `[dl, dh]`, `dl < 0 < dh`: the secant line, or
/// the range `[0, dh]` as a constant when the line is too wide.
fn relu_approx(dl: f64, dh: f64) -> Approx {
    let alpha = dh / (dh - dl);
    if let Some(ap) = pwl_approx(alpha, &[(dl, 0.0), (0.0, 0.0), (dh, dh)]) {
        if ap.width(dl, dh) <= WIDTH_SLACK * dh {
            return ap;
        }
    }
    approx_from_g(0.0, 0.0, dh).unwrap_or(Approx {
        alpha: 0.0,
        zeta: 0.0,
        delta: f64::INFINITY,
    })
}

/// The largest magnitude a form can take, rounded up.
fn abs_max<F: Form>(x: &F) -> f64 {
    let (l, h) = x.lo_hi();
    (-l).max(h)
}

/// `max(x, y) = y + relu(x - y) ~ alpha x + (1 - alpha) y + zeta +- delta`.
pub(crate) fn max<F: Form>(x: &F, y: &F) -> F {
    minmax(x, y, true)
}

/// `min(x, y) = x - relu(x - y) ~ (1 - alpha) x + alpha y - zeta +- delta`.
pub(crate) fn min<F: Form>(x: &F, y: &F) -> F {
    minmax(x, y, false)
}

fn minmax<F: Form>(x: &F, y: &F, is_max: bool) -> F {
    let dec = x.dec().combine(y.dec());
    if x.is_entire() || y.is_entire() {
        return F::entire_with(dec);
    }
    let (dl, dh) = sub(x, y).lo_hi();
    if dl >= 0.0 {
        return if is_max { x.clone() } else { y.clone() }.with_decoration(dec);
    }
    if dh <= 0.0 {
        return if is_max { y.clone() } else { x.clone() }.with_decoration(dec);
    }
    let ap = relu_approx(dl, dh);
    // 1 - alpha in floats: its rounding times the other operand goes to delta.
    let (beta, e) = two_sum(1.0, -ap.alpha);
    if is_max {
        let delta = add_hi(ap.delta, mul_up(e.abs(), abs_max(y)));
        combo(x, ap.alpha, y, beta, ap.zeta, delta, dec)
    } else {
        let delta = add_hi(ap.delta, mul_up(e.abs(), abs_max(x)));
        combo(x, beta, y, ap.alpha, -ap.zeta, delta, dec)
    }
}

/// `min(max(x, lo), hi)` for constant limits (NaN limits: entire, decorated;
/// `lo > hi` gives `hi`, as the formula does).
pub(crate) fn clamp<F: Form>(x: &F, lo: f64, hi: f64) -> F {
    if lo.is_nan() || hi.is_nan() {
        return F::entire_with(Decoration::OutsideDomain);
    }
    if lo > hi {
        return F::constant(hi).with_decoration(x.dec());
    }
    if x.is_entire() {
        return F::from_bounds(lo, hi, x.dec());
    }
    let (a, b) = x.lo_hi();
    if b <= lo {
        return F::constant(lo).with_decoration(x.dec());
    }
    if a >= hi {
        return F::constant(hi).with_decoration(x.dec());
    }
    if a >= lo && b <= hi {
        return x.clone();
    }
    let (fa, fb) = (a.clamp(lo, hi), b.clamp(lo, hi));
    let mut pts: smallvec::SmallVec<[(f64, f64); 4]> = smallvec::SmallVec::new();
    pts.push((a, fa));
    if a < lo {
        pts.push((lo, lo));
    }
    if b > hi {
        pts.push((hi, hi));
    }
    pts.push((b, fb));
    pwl(x, a, b, &pts, fa, fb, x.dec())
}

/// `-1`, `0` or `1` (`sign(0) = 0`).
pub(crate) fn sign<F: Form>(x: &F) -> F {
    if x.is_entire() {
        return F::from_bounds(-1.0, 1.0, x.dec());
    }
    let (a, b) = x.lo_hi();
    let (lo, hi) = (
        if a > 0.0 {
            1.0
        } else if a == 0.0 {
            0.0
        } else {
            -1.0
        },
        if b < 0.0 {
            -1.0
        } else if b == 0.0 {
            0.0
        } else {
            1.0
        },
    );
    F::from_bounds(lo, hi, x.dec())
}

/// A non-decreasing staircase `f` with `f(t) - t` in `[g_lo, g_hi]`.
fn staircase<F: Form>(x: &F, f: fn(f64) -> f64, g_lo: f64, g_hi: f64) -> F {
    if x.is_entire() {
        return x.clone();
    }
    let (a, b) = x.lo_hi();
    let (fa, fb) = (f(a), f(b));
    if fa == fb {
        return F::constant(fa).with_decoration(x.dec());
    }
    let line_w = add_hi(sub_hi(b, a), g_hi - g_lo);
    if line_w <= WIDTH_SLACK * (fb - fa) {
        let zeta = 0.5 * (g_lo + g_hi);
        return affine_approx(x, 1.0, zeta, 0.5 * (g_hi - g_lo), x.dec());
    }
    F::from_bounds(fa, fb, x.dec())
}

/// `floor(x)`.
pub(crate) fn floor<F: Form>(x: &F) -> F {
    staircase(x, f64::floor, -1.0, 0.0)
}

/// `ceil(x)`.
pub(crate) fn ceil<F: Form>(x: &F) -> F {
    staircase(x, f64::ceil, 0.0, 1.0)
}

/// `round(x)`, halves away from zero.
pub(crate) fn round<F: Form>(x: &F) -> F {
    staircase(x, f64::round, -0.5, 0.5)
}

/// `x - floor(x)`.
pub(crate) fn fract<F: Form>(x: &F) -> F {
    if x.is_entire() {
        return F::from_bounds(0.0, 1.0, x.dec());
    }
    let (a, b) = x.lo_hi();
    let fa = a.floor();
    if fa == b.floor() {
        return shift(x, -fa);
    }
    F::from_bounds(0.0, 1.0, x.dec())
}

/// Floor modulo `x - m floor(x/m)`, in `[0, m)` for `m > 0` and `(m, 0]` for
/// `m < 0`; `m = 0` or non-finite: entire, decorated.
pub(crate) fn modulo<F: Form>(x: &F, m: f64) -> F {
    if m == 0.0 || !m.is_finite() {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let (rlo, rhi) = if m > 0.0 { (0.0, m) } else { (m, 0.0) };
    if x.is_entire() {
        return F::from_bounds(rlo, rhi, x.dec());
    }
    let (a, b) = x.lo_hi();
    // x/m over [a, b], outward.
    let (ql, qh) = if m > 0.0 {
        (div_down(a, m), div_up(b, m))
    } else {
        (div_down(b, m), div_up(a, m))
    };
    let k = ql.floor();
    if k == qh.floor() && k.is_finite() {
        // No multiple of m inside: x - m k, an exact shift when m k is exact.
        let (pl, ph) = mul_lh(m, k);
        return if pl == ph {
            shift(x, -pl)
        } else {
            shift_interval(x, -ph, -pl)
        };
    }
    F::from_bounds(rlo, rhi, x.dec())
}

/// `1` where `x >= edge`, else `0`: exact when certain, else `1/2 +- 1/2`.
pub(crate) fn step<F: Form>(edge: &F, x: &F) -> F {
    let dec = edge.dec().combine(x.dec());
    if edge.is_entire() || x.is_entire() {
        return F::from_bounds(0.0, 1.0, dec);
    }
    let (dl, dh) = sub(x, edge).lo_hi();
    if dl >= 0.0 {
        F::constant(1.0).with_decoration(dec)
    } else if dh < 0.0 {
        F::constant(0.0).with_decoration(dec)
    } else {
        F::from_bounds(0.0, 1.0, dec)
    }
}

/// The clamped Hermite cubic `S(t)`: 0 for `t <= 0`, 1 for `t >= 1`,
/// `t^2 (3 - 2t)` between; `S' = 6 t (1 - t)` there, so the tangent point of
/// slope `alpha` in `(0, 3/2]` is `(1 -+ sqrt(1 - 2 alpha/3))/2`.
struct Hermite;

impl Curve for Hermite {
    fn eval(&self, t: f64) -> (f64, f64) {
        if t <= 0.0 {
            return (0.0, 0.0);
        }
        if t >= 1.0 {
            return (1.0, 1.0);
        }
        let (t2l, t2h) = mul_lh(t, t);
        let (ul, uh) = (sub_lo(3.0, 2.0 * t), sub_hi(3.0, 2.0 * t));
        (mul_lh(t2l, ul).0.max(0.0), mul_lh(t2h, uh).1.min(1.0))
    }
    fn deriv(&self, t: f64) -> (f64, f64) {
        if t <= 0.0 || t >= 1.0 {
            return (0.0, 0.0);
        }
        let (sl, sh) = mul_lh(6.0, t);
        let (ul, uh) = (sub_lo(1.0, t), sub_hi(1.0, t));
        (mul_lh(sl, ul).0, mul_lh(sh, uh).1)
    }
    fn tangent(&self, alpha: f64, piece: &Piece) -> f64 {
        let s = (1.0 - alpha / 1.5).sqrt();
        if piece.shape == Shape::Convex {
            0.5 - 0.5 * s
        } else {
            0.5 + 0.5 * s
        }
    }
}

/// `smoothstep(e0, e1, x)` in RenderMan's test order, as the point types
/// compute it: 0 where `x < e0`, else 1 where `x >= e1`, else `S(t)` of
/// `t = (x - e0)/(e1 - e0)`. Where `e0 < e1` everywhere this is `S(t)` with
/// `S` clamped; where `e0 >= e1` everywhere nothing lies between and it is
/// `step(e0, x)`; where the edges may cross, the hull `[0, 1]`.
pub(crate) fn smoothstep<F: Form>(e0: &F, e1: &F, x: &F) -> F {
    let dec = e0.dec().combine(e1.dec()).combine(x.dec());
    if e0.is_entire() || e1.is_entire() || x.is_entire() {
        return F::from_bounds(0.0, 1.0, dec);
    }
    let below = sub(x, e0);
    let (bl, bh) = below.lo_hi();
    if bh < 0.0 {
        return F::constant(0.0).with_decoration(dec);
    }
    if bl >= 0.0 && sub(x, e1).lo_hi().0 >= 0.0 {
        return F::constant(1.0).with_decoration(dec);
    }
    let w = sub(e1, e0);
    let (wl, wh) = w.lo_hi();
    if wh <= 0.0 {
        return step(e0, x);
    }
    if wl <= 0.0 {
        return F::from_bounds(0.0, 1.0, dec);
    }
    let t = if w.is_point() {
        div_scalar(&below, w.center())
    } else {
        mul(&below, &recip(&w))
    };
    let dec = dec.combine(t.dec());
    if t.is_entire() {
        return F::from_bounds(0.0, 1.0, dec);
    }
    let (ta, tb) = t.lo_hi();
    if tb <= 0.0 {
        return F::constant(0.0).with_decoration(dec);
    }
    if ta >= 1.0 {
        return F::constant(1.0).with_decoration(dec);
    }
    let pieces = split(&Hermite, ta, tb, Shape::Convex, &[(0.5, 0.5)]);
    approximate(&t, &Hermite, &pieces, None, dec)
}

#[cfg(test)]
mod tests {
    use super::super::testkit::*;
    use super::*;
    use crate::affine::Affine;

    fn each_range(mut f: impl FnMut(&Affine)) {
        for r in spicy_ranges() {
            f(&Affine::from_range(r.0, r.1));
        }
    }

    fn rm_mod(x: f64, m: f64) -> f64 {
        x - m * (x / m).floor()
    }

    /// RenderMan's order, as the point types: 0 below e0, else 1 from e1 on.
    fn smooth(e0: f64, e1: f64, x: f64) -> f64 {
        if x < e0 {
            0.0
        } else if x >= e1 {
            1.0
        } else {
            let t = (x - e0) / (e1 - e0);
            t * t * (3.0 - 2.0 * t)
        }
    }

    #[test]
    fn abs_sign_contain_samples() {
        let mut rng = Rng::new(31);
        each_range(|x| {
            check_unary(x, &abs(x), f64::abs, 0);
            check_unary(
                x,
                &sign(x),
                |t| {
                    if t > 0.0 {
                        1.0
                    } else if t < 0.0 {
                        -1.0
                    } else {
                        0.0
                    }
                },
                0,
            );
            validate(&[x], &abs(x), |v| v[0].abs(), &mut rng, 1e-9);
        });
        // abs over [-1, 3]: alpha = 1/2, g(a) = 3/2: 0.5 x + 0.75 +- 0.75.
        let x = Affine::from_range(-1.0, 3.0);
        let a = abs(&x);
        assert_eq!(a.len(), 2);
        assert!(
            (a.center() - 1.25).abs() < 1e-15 && (a.terms()[0].1 - 1.0).abs() < 1e-15,
            "{a:?}"
        );
        // Exact when the kink is outside.
        let p = Affine::from_range(1.0, 2.0);
        assert_eq!(abs(&p).terms(), p.terms());
    }

    #[test]
    fn staircases_contain_samples() {
        let mut rng = Rng::new(32);
        each_range(|x| {
            check_unary(x, &floor(x), f64::floor, 0);
            check_unary(x, &ceil(x), f64::ceil, 0);
            check_unary(x, &round(x), f64::round, 0);
            check_unary(x, &fract(x), |t| t - t.floor(), 1);
            validate(&[x], &floor(x), |v| v[0].floor(), &mut rng, 1e-9);
            validate(&[x], &ceil(x), |v| v[0].ceil(), &mut rng, 1e-9);
            validate(&[x], &round(x), |v| v[0].round(), &mut rng, 1e-9);
            validate(&[x], &fract(x), |v| v[0] - v[0].floor(), &mut rng, 1e-9);
            validate(
                &[x],
                &modulo(x, 0.75),
                |v| rm_mod(v[0], 0.75),
                &mut rng,
                1e-9,
            );
            validate(
                &[x],
                &sign(x),
                |v| {
                    if v[0] > 0.0 {
                        1.0
                    } else if v[0] < 0.0 {
                        -1.0
                    } else {
                        0.0
                    }
                },
                &mut rng,
                1e-9,
            );
            for m in [1.0, 0.25, 3.0, -2.0, 0.1f32 as f64, 1e-3] {
                check_unary(x, &modulo(x, m), |t| rm_mod(t, m), 2);
            }
        });
        assert!({
            let b = floor(&Affine::from_range(2.1, 2.9)).bounds();
            b.lo() == b.hi()
        });
        assert!(
            floor(&Affine::from_range(0.5, 1.5)).is_empty()
                || floor(&Affine::from_range(0.5, 1.5)).len() == 1
        );
        // Many jumps: x - 1/2 +- 1/2 keeps the correlation with x.
        let x = Affine::from_range(0.0, 10.0);
        let d = sub(&x, &floor(&x));
        assert!(d.bounds().width() <= 1.0 + 1e-12, "{d:?}");
        assert!(modulo(&Affine::from_range(1.0, 2.0), 0.0).is_entire());
        let m = modulo(&Affine::from_range(2.25, 2.5), 1.0);
        assert_eq!((m.bounds().lo(), m.bounds().hi()), (0.25, 0.5));
    }

    #[test]
    fn min_max_clamp_contain_samples() {
        let ranges = spicy_ranges();
        let mut rng = Rng::new(33);
        for (i, a) in ranges.iter().enumerate().step_by(2) {
            for b in ranges.iter().skip(i % 3).step_by(3) {
                let x = Affine::from_range(a.0, a.1);
                let y = Affine::from_range(b.0, b.1);
                check_binary(&x, &y, &min(&x, &y), f64::min, 0);
                check_binary(&x, &y, &max(&x, &y), f64::max, 0);
                validate(&[&x, &y], &max(&x, &y), |v| v[0].max(v[1]), &mut rng, 1e-9);
                validate(&[&x, &y], &min(&x, &y), |v| v[0].min(v[1]), &mut rng, 1e-9);
            }
        }
        each_range(|x| {
            for (lo, hi) in [(0.0, 1.0), (-0.5, 0.5), (2.0, 3.0), (1.0, 1.0), (3.0, 2.0)] {
                let reference = |t: f64| t.max(lo).min(hi);
                check_unary(x, &clamp(x, lo, hi), reference, 0);
                validate(&[x], &clamp(x, lo, hi), |v| reference(v[0]), &mut rng, 1e-9);
            }
        });
        // Correlated operands: min(x, x + 1) is x exactly.
        let x = Affine::from_range(-1.0, 1.0);
        assert_eq!(min(&x, &shift(&x, 1.0)).terms(), x.terms());
    }

    #[test]
    fn step_and_smoothstep_contain_samples() {
        let mut rng = Rng::new(34);
        each_range(|x| {
            for e in [0.0, 0.5, -1.0, 1e6] {
                let edge = Affine::constant(e);
                let s = step(&edge, x);
                check_unary(x, &s, |t| if t >= e { 1.0 } else { 0.0 }, 0);
                validate(
                    &[x],
                    &s,
                    |v| if v[0] >= e { 1.0 } else { 0.0 },
                    &mut rng,
                    1e-9,
                );
                let b = s.bounds();
                assert!(b.lo() >= 0.0 && b.hi() <= 1.0, "mask {b:?}");
            }
            for (e0, e1) in [
                (0.0, 1.0),
                (0.0, 0.8),
                (0.83, 1.0),
                (-1.0, 1.0),
                (1.0, 0.0),
                (0.5, 0.5),
                (1e5, 2e5),
            ] {
                let z = smoothstep(&Affine::constant(e0), &Affine::constant(e1), x);
                check_unary(x, &z, |t| smooth(e0, e1, t), 8);
                validate(&[x], &z, |v| smooth(e0, e1, v[0]), &mut rng, 1e-9);
            }
        });
        // Varying edges.
        let (e0, e1) = (Affine::from_range(0.0, 0.1), Affine::from_range(0.9, 1.0));
        let x = Affine::from_range(0.2, 0.6);
        let z = smoothstep(&e0, &e1, &x);
        let b = z.bounds();
        for (a, c, t) in [
            (0.0, 0.9, 0.2),
            (0.1, 1.0, 0.6),
            (0.05, 0.95, 0.4),
            (0.1, 0.9, 0.2),
            (0.0, 1.0, 0.6),
        ] {
            assert!(b.contains(smooth(a, c, t)), "{b:?}");
        }
        assert_eq!(step(&x, &x).bounds().lo(), 1.0);
    }
}
