//! A cubic polynomial with constant coefficients over a range: a rigorous
//! enclosure of its range, and its affine linearization.
//!
//! A spline segment through constant knots is `p(t) = c3 t^3 + c2 t^2 + c1 t + c0`.
//! Evaluating it by Horner in the range type makes every product a new
//! approximation (an interval's width grows with each multiplication; an affine
//! product adds `rad(a) rad(t)` per step), so the result can be several times
//! wider than `p`'s variation. Treating `p` as one univariate function instead:
//!
//! - **Range** ([`cubic_range`]): `[l, h]` is cut into [`PIECES`] equal parts; on
//!   each part `X` with midpoint `m` the mean value theorem gives
//!   `p(X) in p(m) + p'(X) (X - m)` (the *centered form*, every operation in
//!   outward-rounded interval arithmetic), and the range is the hull of the parts.
//!   Its overestimation is of order `max|p''| (w / PIECES)^2` for a width `w`.
//! - **Affine** ([`cubic_affine`]): the slope `alpha` is `p`'s secant slope over
//!   `[l, h]` (the Chebyshev choice for a convex or concave `p`; any float slope is
//!   sound), `g(t) = p(t) - alpha t` is bounded on `[l, h]` by [`cubic_range`]
//!   (it is a cubic too), and the result is `alpha t + mid(g) + rad(g) e_new`.
//!   Its width is `p`'s variation plus the curvature's deviation from a line, and
//!   it stays correlated with `t`.
//!
//! Both take the part `[l, h]` of the input's range on which the caller needs the
//! cubic (a spline segment's `[0, 1]`): the results enclose `p(t)` for the `t` of
//! that part only, which is all a piecewise function merged by masks needs.

use affine_core::{AffineCarrier, Interval, Scalar};

/// The parts [`cubic_range`] cuts its range into.
pub const PIECES: usize = 12;

/// `p(x)` for the coefficients `c = [c3, c2, c1, c0]` by Horner, in intervals.
fn horner(c: &[Interval; 4], x: Interval) -> Interval {
    ((c[0] * x + c[1]) * x + c[2]) * x + c[3]
}

/// `p'(x) = 3 c3 x^2 + 2 c2 x + c1` in intervals.
fn slope(c: &[Interval; 4], x: Interval) -> Interval {
    (c[0].mul_f32(3.0) * x + c[1].mul_f32(2.0)) * x + c[2]
}

/// An enclosure of `{ p(t) : t in [l, h] }` for `p(t) = c[0] t^3 + c[1] t^2 +
/// c[2] t + c[3]` (the centered form on [`PIECES`] parts; see the module docs).
/// `l <= h`, both finite; otherwise the entire line.
pub fn cubic_range(c: &[Interval; 4], l: f64, h: f64) -> Interval {
    if !(l <= h && l.is_finite() && h.is_finite()) {
        return Interval::entire();
    }
    if l == h {
        return horner(c, Interval::point(l));
    }
    let mut out: Option<Interval> = None;
    let mut a = l;
    for k in 1..=PIECES {
        // The cut points need not be exact: consecutive parts share them, and
        // the first and last are `l` and `h` themselves.
        let b = if k == PIECES {
            h
        } else {
            (l + (h - l) * (k as f64 / PIECES as f64)).clamp(a, h)
        };
        let x = Interval::new(a, b);
        let m = (0.5 * (a + b)).clamp(a, b);
        let centered = horner(c, Interval::point(m)) + slope(c, x) * (x - Interval::point(m));
        // The centered form can be wider than direct evaluation on a wide part;
        // both enclose the part's range, so their intersection does too.
        let part = centered.intersect(horner(c, x)).unwrap_or(centered);
        out = Some(match out {
            None => part,
            Some(o) => o.hull(part),
        });
        a = b;
    }
    out.unwrap_or_else(Interval::entire)
}

/// The affine form of `p(t)` for the `t` of `t`'s range that lie in `[lo, hi]`:
/// `alpha t + zeta +- delta` with the secant slope over that part and
/// `zeta +- delta` enclosing `p(t) - alpha t` there (see the module docs).
/// `None` where `t`'s range misses `[lo, hi]` or is not finite.
pub fn cubic_affine<F: AffineCarrier>(t: &F, c: &[Interval; 4], lo: f64, hi: f64) -> Option<F> {
    let part = t.bounds().intersect(Interval::new(lo, hi))?;
    let (l, h) = (part.lo(), part.hi());
    if !(l.is_finite() && h.is_finite()) {
        return None;
    }
    let mid = |x: f64| {
        let m = c.map(|ci| ci.mid());
        ((m[0] * x + m[1]) * x + m[2]) * x + m[3]
    };
    // Any finite slope is sound; the secant is the minimax one for a convex or
    // concave p and close to it otherwise.
    let alpha = if h > l {
        (mid(h) - mid(l)) / (h - l)
    } else {
        slope(c, Interval::point(l)).mid()
    };
    if !alpha.is_finite() {
        return None;
    }
    let g = [c[0], c[1], c[2] - Interval::point(alpha), c[3]];
    let range = cubic_range(&g, l, h);
    if !(range.lo().is_finite() && range.hi().is_finite()) {
        return None;
    }
    let zeta = range.mid();
    let delta = (Interval::point(range.hi()) - Interval::point(zeta))
        .hi()
        .max((Interval::point(zeta) - Interval::point(range.lo())).hi());
    Some(t.affine_approx(alpha, zeta, delta))
}

#[cfg(test)]
mod tests {
    use super::*;
    use affine_core::{Affine, Raa};

    fn coeffs(c: [f64; 4]) -> [Interval; 4] {
        c.map(Interval::point)
    }

    fn p(c: [f64; 4], t: f64) -> f64 {
        ((c[0] * t + c[1]) * t + c[2]) * t + c[3]
    }

    /// Cubics with extrema inside and outside the range, an inflection, a line.
    const CUBICS: [[f64; 4]; 5] = [
        [1.0, -1.5, 0.5, 0.2],
        [-0.35, 0.6, 0.05, 0.25],
        [0.0, 0.0, 2.0, -1.0],
        [4.0, -6.0, 3.0, 0.0],
        [-2.0, 3.0, 0.0, 0.1],
    ];

    #[test]
    fn the_range_encloses_dense_samples_and_is_tight() {
        for c in CUBICS {
            for (l, h) in [(0.0, 1.0), (0.2, 0.35), (0.5, 0.5), (-1.0, 2.0), (0.9, 1.0)] {
                let r = cubic_range(&coeffs(c), l, h);
                let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                for k in 0..=2000 {
                    let t = l + (h - l) * k as f64 / 2000.0;
                    let v = p(c, t);
                    assert!(
                        r.contains(v),
                        "{c:?} on [{l}, {h}]: p({t}) = {v} outside {r:?}"
                    );
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
                // Within a few percent of the true variation (plus rounding).
                let extra = r.width() - (hi - lo);
                assert!(
                    extra <= 0.02 * (hi - lo) + 1e-12 + 0.02 * (h - l).powi(2),
                    "{c:?} on [{l}, {h}]: {r:?} against [{lo}, {hi}]"
                );
            }
        }
    }

    #[test]
    fn the_affine_form_encloses_p_at_every_assignment_and_keeps_the_slope() {
        for c in CUBICS {
            for (a, b) in [(0.1, 0.4), (-0.3, 0.6), (0.0, 1.0), (0.7, 1.4)] {
                let t = Affine::from_range(a, b);
                let r = cubic_affine(&t, &coeffs(c), 0.0, 1.0).expect("overlaps [0, 1]");
                let (s, e) = (
                    t.terms()[0].0,
                    r.terms().iter().find(|x| x.0 != t.terms()[0].0),
                );
                // Every assignment of t's symbol with t in [0, 1] is reachable by
                // the result's new symbol.
                for k in 0..=400 {
                    let x = -1.0 + 2.0 * k as f64 / 400.0;
                    let tv = t.center() + t.terms()[0].1 * x;
                    if !(0.0..=1.0).contains(&tv) {
                        continue;
                    }
                    let at = r.center()
                        + r.terms()
                            .iter()
                            .filter(|q| q.0 == s)
                            .map(|q| q.1 * x)
                            .sum::<f64>();
                    let slack = e.map_or(0.0, |q| q.1.abs()) + 1e-12;
                    assert!(
                        (p(c, tv) - at).abs() <= slack,
                        "{c:?} t in [{a}, {b}]: p({tv}) = {} vs {at} +- {slack}",
                        p(c, tv)
                    );
                }
            }
        }
    }

    #[test]
    fn the_fixed_size_form_encloses_p_at_every_value_of_its_slot() {
        for c in CUBICS {
            for (a, b) in [(0.1, 0.4), (-0.3, 0.6), (0.0, 1.0), (0.7, 1.4)] {
                let t = Raa::from_range_u(a, b);
                let r = cubic_affine(&t, &coeffs(c), 0.0, 1.0).expect("overlaps [0, 1]");
                for k in 0..=400 {
                    let x = -1.0 + 2.0 * k as f64 / 400.0;
                    let tv = t.center() + t.coeff_u() * x;
                    if !(0.0..=1.0).contains(&tv) {
                        continue;
                    }
                    let at = r.center() + r.coeff_u() * x;
                    assert!(
                        (p(c, tv) - at).abs() <= r.err() + 1e-12,
                        "{c:?} on [{a}, {b}]"
                    );
                }
            }
        }
    }

    #[test]
    fn the_affine_form_is_tighter_than_horner_on_affine_forms() {
        let c = [1.0, -1.5, 0.5, 0.2];
        let t = Affine::from_range(0.3, 0.7);
        let fast = cubic_affine(&t, &coeffs(c), 0.0, 1.0).unwrap();
        let ci = c.map(|x| x as f32);
        let horner = ((t.mul_f32(ci[0]).add_f32(ci[1]) * t.clone()).add_f32(ci[2]) * t.clone())
            .add_f32(ci[3]);
        assert!(fast.bounds().width() < 0.8 * horner.bounds().width());
    }

    #[test]
    fn bad_ranges_give_entire_or_none() {
        let c = coeffs(CUBICS[0]);
        assert!(cubic_range(&c, 1.0, 0.0).is_entire());
        assert!(cubic_range(&c, 0.0, f64::INFINITY).is_entire());
        assert!(cubic_affine(&Affine::from_range(2.0, 3.0), &c, 0.0, 1.0).is_none());
    }
}
