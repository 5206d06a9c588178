//! A cubic polynomial with constant coefficients over a range: a rigorous
//! enclosure of its range, and its affine linearization.
//!
//! A spline segment through constant knots is `p(t) = c3 t^3 + c2 t^2 + c1 t + c0`.
//! Evaluating it by Horner in the range type makes every product a new
//! approximation (an interval's width grows with each multiplication; an affine
//! product adds `rad(a) rad(t)` per step), so the result can be several times
//! wider than `p`'s variation. Treating `p` as one univariate function instead:
//!
//! - **Range** ([`cubic_range`]): `[l, h]` cut at the roots of `p'` into parts on
//!   which `p` is monotone (checked on an exact-range form of `p'`): the range is
//!   the hull of the parts' ends' values and of a tiny centered form around each
//!   root, exact but for rounding. Where a check fails, `[l, h]` is cut into [`PIECES`] equal parts; on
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

/// `p'` over `x`, exact but for rounding where `c3 != 0`: in the vertex form
/// `A (t + v)^2 + (C - A v^2)` with `A = 3 c3`, `v = 2 c2 / (2 A)`, `C = c1`,
/// where `t` occurs once (Horner's form, [`slope`], holds it twice). Where
/// `A`'s enclosure holds 0, Horner's (exact for a line).
fn slope_range(c: &[Interval; 4], x: Interval) -> Interval {
    let a = c[0].mul_f32(3.0);
    if a.contains(0.0) {
        return slope(c, x);
    }
    let v = c[1].mul_f32(2.0) / a.mul_f32(2.0);
    a * (x + v).sqr() + (c[2] - a * v.sqr())
}

/// The range of `p` from its monotone parts, or `None` where that fails.
///
/// `[l, h]` is cut at the float roots of `p'` in or near it (at most two);
/// each root `s` gets the part `S = [s - e, s + e]` (`e = 10^-6 (h - l)`,
/// clipped to `[l, h]`, merged with the other root's where they overlap), on
/// which the centered form `p(m) + p'(S) (S - m)` is within about `|p''| e^2`
/// of the range; every part between them is monotone when [`slope_range`]
/// keeps one sign there (checked, as the float roots are only approximate),
/// and then its ends' values span its range. The usual case on a texel's part of a
/// segment, and (but for rounding) exact, where the equal parts of the
/// centered form leave `|p''| (w / PIECES)^2`.
fn by_monotone_parts(c: &[Interval; 4], l: f64, h: f64) -> Option<Interval> {
    let e = 1e-6 * (h - l);
    // The roots of A t^2 + B t + C (float coefficients: they only place cuts).
    let (qa, qb, qc) = (3.0 * c[0].mid(), 2.0 * c[1].mid(), c[2].mid());
    let mut roots = [f64::NAN; 2];
    if qa != 0.0 {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            // The stable pair: q = -(B + sign(B) sqrt(disc)) / 2, roots q / A, C / q.
            let q = -0.5 * (qb + disc.sqrt().copysign(qb));
            roots = [q / qa, if q != 0.0 { qc / q } else { f64::NAN }];
        }
    } else if qb != 0.0 {
        roots[0] = -qc / qb;
    }
    // The critical parts `[s - e, s + e]` of the roots near `[l, h]`, clipped
    // to it, in order, overlapping ones merged.
    roots.sort_by(f64::total_cmp);
    let mut critical: [(f64, f64); 2] = [(0.0, 0.0); 2];
    let mut n = 0;
    for s in roots {
        if !(s.is_finite() && s > l - e && s < h + e) {
            continue;
        }
        let (a, b) = ((s - e).max(l), (s + e).min(h));
        if n > 0 && a <= critical[n - 1].1 {
            critical[n - 1].1 = b;
        } else {
            critical[n] = (a, b);
            n += 1;
        }
    }
    let value = |t: f64| horner(c, Interval::point(t));
    let monotone = |a: f64, b: f64| {
        let d = slope_range(c, Interval::new(a, b));
        (d.lo() >= 0.0 || d.hi() <= 0.0).then(|| value(a).hull(value(b)))
    };
    // Every part's enclosure, hulled (the parts cover [l, h] end to end).
    let mut out: Option<Interval> = None;
    let mut add = |x: Interval| out = Some(out.map_or(x, |o| o.hull(x)));
    let mut a = l;
    for &(s0, s1) in &critical[..n] {
        if s0 > a {
            add(monotone(a, s0)?);
        }
        let part = Interval::new(s0, s1);
        let m = 0.5 * s0 + 0.5 * s1;
        add(value(m) + slope_range(c, part) * (part - Interval::point(m)));
        a = s1;
    }
    if h > a {
        add(monotone(a, h)?);
    }
    out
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
    if let Some(r) = by_monotone_parts(c, l, h) {
        return r;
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
        let mut monotone = 0;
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
                // The true variation but for rounding and the samples' gaps
                // on the monotone parts; within a few per cent on the equal
                // parts (here only the double root of [4, -6, 3, 0] at 1/2).
                let extra = r.width() - (hi - lo);
                let exact = l < h && by_monotone_parts(&coeffs(c), l, h).is_some();
                monotone += usize::from(exact);
                let allowed = if exact {
                    1e-6 * (hi - lo) + 1e-12 + 1e-6 * (h - l).powi(2)
                } else {
                    0.02 * (hi - lo) + 1e-12 + 0.02 * (h - l).powi(2)
                };
                assert!(
                    extra <= allowed,
                    "{c:?} on [{l}, {h}]: {r:?} against [{lo}, {hi}]"
                );
            }
        }
        assert!(monotone >= 18, "{monotone} of 20 ranges");
    }

    /// Random cubics over random ranges (roots of `p'` inside, at the ends,
    /// double, none): the range holds every sampled value, and is within
    /// rounding and the samples' gaps of the sampled span where the monotone
    /// parts apply.
    #[test]
    fn random_cubics_are_enclosed() {
        use test_rng::{Random, XorShift64};
        let mut rng = XorShift64::new(0xc0b1c);
        let mut exact = 0;
        for n in 0..3000 {
            let mut c: [f64; 4] = core::array::from_fn(|_| rng.range(-5.0, 5.0));
            if n % 5 == 0 {
                // A double root of p' at t0: p' = 3 c3 (t - t0)^2.
                let t0 = rng.range(-1.0, 2.0);
                c[1] = -3.0 * c[0] * t0;
                c[2] = 3.0 * c[0] * t0 * t0;
            }
            let l = rng.range(-2.0, 2.0);
            let h = l + [1e-9, 1e-4, 0.1, 1.0, 3.0][n % 5] * rng.range(0.0, 1.0);
            let r = cubic_range(&coeffs(c), l, h);
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for k in 0..=400 {
                let t = l + (h - l) * k as f64 / 400.0;
                // The f64 Horner value is within a few ulps of p(t).
                let v = p(c, t);
                let slack = 1e-13 * (1.0 + v.abs());
                assert!(
                    r.lo() <= v + slack && r.hi() >= v - slack,
                    "{c:?} on [{l}, {h}]: p({t}) = {v} outside {r:?}"
                );
                lo = lo.min(v);
                hi = hi.max(v);
            }
            if by_monotone_parts(&coeffs(c), l, h).is_some() {
                exact += 1;
                // Between samples 1/400 apart the span can miss |p''| (w/400)^2 / 8.
                let scale = 1.0 + 27.0 * c.iter().map(|x| x.abs()).sum::<f64>();
                let gap = 1e-5 * (h - l) * (h - l) * scale;
                assert!(
                    r.width() <= (hi - lo) + gap + 1e-12 * scale,
                    "{c:?} on [{l}, {h}]: {r:?} against [{lo}, {hi}]"
                );
            }
        }
        assert!(exact > 2000, "{exact} of 3000 by monotone parts");
    }

    /// On a part where `p` is monotone the range is the ends' values, to
    /// rounding (the parts' centered forms were a few per cent wider).
    #[test]
    fn a_monotone_part_gets_the_ends_values() {
        // p' = 3 t^2 - 3 t + 0.5 > 0 below 0.211 and above 0.789; its Horner
        // enclosure keeps the sign on these parts.
        let c = CUBICS[0];
        for (l, h) in [(0.0, 0.1), (0.05, 0.06), (0.9, 1.0)] {
            let r = cubic_range(&coeffs(c), l, h);
            let (a, b) = (p(c, l).min(p(c, h)), p(c, l).max(p(c, h)));
            assert!(r.lo() <= a && r.hi() >= b, "{r:?}");
            assert!(
                r.lo() >= a - 1e-15 && r.hi() <= b + 1e-15,
                "{r:?} vs [{a}, {b}]"
            );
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
