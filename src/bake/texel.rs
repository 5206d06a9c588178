//! The texel record and the affine restriction that fills it.

use affine_core::round::two_sum;
use affine_core::{affine::Affine, affine::Symbol, Interval, Raa};

/// One texel (or one sample cell) of a bake, per colour channel `r, g, b` of `Ci`.
///
/// For the guaranteed methods (`interval`, `affine`) `[lo, hi]` encloses every value
/// the shader takes at a point of the cell and `[mean_lo, mean_hi]` encloses the
/// cell's exact *mean* (its integral over the cell divided by the area). For `point`
/// and `mc:K` they are only the sampled estimates (no guarantee).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Texel {
    /// The representative value: for the guaranteed methods the affine centre or
    /// the interval midpoint where the mean bound is narrow, else the average of
    /// stratified point samples clamped into the mean bound (see
    /// [`estimate`](super::estimate)); the Monte Carlo average; or the point sample.
    pub mean: [f64; 3],
    /// Lower ends of the enclosures.
    pub lo: [f64; 3],
    /// Upper ends of the enclosures.
    pub hi: [f64; 3],
    /// Lower ends of the bounds on the cell's mean.
    pub mean_lo: [f64; 3],
    /// Upper ends of the bounds on the cell's mean.
    pub mean_hi: [f64; 3],
}

impl Texel {
    /// A texel whose every bound is the one value `x` per channel.
    pub fn exact(x: [f64; 3]) -> Texel {
        Texel {
            mean: x,
            lo: x,
            hi: x,
            mean_lo: x,
            mean_hi: x,
        }
    }

    /// Channel `c` from a restriction's `(estimate, enclosure, mean bound)`.
    pub(crate) fn set(&mut self, c: usize, est: f64, range: Interval, mean: Interval) {
        self.mean[c] = est;
        self.lo[c] = range.lo();
        self.hi[c] = range.hi();
        self.mean_lo[c] = mean.lo();
        self.mean_hi[c] = mean.hi();
    }

    /// The error per channel: the enclosure width `hi - lo` (infinite if unbounded).
    pub fn error(&self) -> [f64; 3] {
        [0, 1, 2].map(|c| self.hi[c] - self.lo[c])
    }

    /// Per channel, the tighter of two sound texels of the same cell: both
    /// enclosures and both mean bounds hold, so their intersections do; the
    /// estimate is the one of the narrower enclosure, clamped into the result.
    pub fn tighter(a: &Texel, b: &Texel) -> Texel {
        let mut t = *a;
        for c in 0..3 {
            let ra = interval_of(a.lo[c], a.hi[c]);
            let rb = interval_of(b.lo[c], b.hi[c]);
            let range = ra
                .intersect(rb)
                .unwrap_or(if rb.width() < ra.width() { rb } else { ra });
            let ma = interval_of(a.mean_lo[c], a.mean_hi[c]);
            let mb = interval_of(b.mean_lo[c], b.mean_hi[c]);
            let mean = ma
                .intersect(mb)
                .unwrap_or(if mb.width() < ma.width() { mb } else { ma });
            let est = if rb.width() < ra.width() {
                b.mean[c]
            } else {
                a.mean[c]
            };
            t.lo[c] = range.lo();
            t.hi[c] = range.hi();
            t.mean_lo[c] = mean.lo();
            t.mean_hi[c] = mean.hi();
            t.mean[c] = if range.is_bounded() {
                est.clamp(range.lo(), range.hi())
            } else {
                est
            };
        }
        t
    }

    /// The largest error over the channels.
    pub fn max_error(&self) -> f64 {
        self.error().into_iter().fold(0.0, f64::max)
    }

    /// The width of the mean bound per channel.
    pub fn mean_width(&self) -> [f64; 3] {
        [0, 1, 2].map(|c| self.mean_hi[c] - self.mean_lo[c])
    }

    /// The texel covering `parts` (the sub-cells of one texel, equal areas): the
    /// hull of their enclosures, the average of their means, and the average of
    /// their mean bounds (the mean over the union of equal areas is the average
    /// of the parts' means), rounded outward.
    pub fn merge(parts: &[Texel]) -> Texel {
        if parts.len() == 1 {
            return parts[0];
        }
        let k = parts.len() as f64;
        let mut t = parts[0];
        for c in 0..3 {
            let mut lo = f64::INFINITY;
            let mut hi = f64::NEG_INFINITY;
            let mut mean = 0.0;
            let mut mb = Interval::point(0.0);
            for p in parts {
                lo = lo.min(p.lo[c]);
                hi = hi.max(p.hi[c]);
                mean += p.mean[c];
                mb += interval_of(p.mean_lo[c], p.mean_hi[c]);
            }
            let mb = mb / k;
            t.lo[c] = lo;
            t.hi[c] = hi;
            t.mean[c] = mean / k;
            t.mean_lo[c] = mb.lo();
            t.mean_hi[c] = mb.hi();
        }
        t
    }
}

/// `[lo, hi]` as an interval; a reversed or NaN pair (never produced here) becomes
/// the entire line rather than a panic.
pub(crate) fn interval_of(lo: f64, hi: f64) -> Interval {
    Interval::try_new(lo, hi).unwrap_or_else(|_| Interval::entire())
}

/// How a region's input was made: `x = center + radius * e` over one symbol `e`
/// (or a constant when the side is a single value).
#[derive(Clone, Copy, Debug)]
pub struct InputSymbol {
    /// The symbol, if the input has one.
    pub symbol: Option<Symbol>,
    /// The centre.
    pub center: f64,
    /// The radius (0 for a constant).
    pub radius: f64,
}

impl InputSymbol {
    /// The centre and radius of an input made by `Raa::from_range_u` or `_v`
    /// (the slot is known from the side, so no symbol is recorded).
    pub fn of_raa(x: &Raa) -> InputSymbol {
        InputSymbol {
            symbol: None,
            center: x.center(),
            radius: x.coeff_u().abs() + x.coeff_v().abs(),
        }
    }

    /// Reads the symbol, centre and radius of an input made by `Affine::from_range`.
    pub fn of(x: &Affine) -> InputSymbol {
        match x.terms() {
            [(s, r)] => InputSymbol {
                symbol: Some(*s),
                center: x.center(),
                radius: r.abs(),
            },
            _ => InputSymbol {
                symbol: None,
                center: x.center(),
                radius: 0.0,
            },
        }
    }

    /// The values of the symbol `e` for which `center + radius*e` lies in `[a, b]`,
    /// and the mean of `e` over them, both as enclosures, clipped to `[-1, 1]`.
    ///
    /// `e = (x - center) / radius` is affine in `x`, so over `x` uniform in `[a, b]`
    /// it is uniform in `[(a - c)/r, (b - c)/r]` with mean `((a + b)/2 - c)/r`.
    fn range_and_mean(&self, a: f64, b: f64) -> (Interval, Interval) {
        let unit = Interval::new(-1.0, 1.0);
        if self.radius == 0.0 {
            return (unit, Interval::point(0.0));
        }
        if self.spans_exactly(a, b) {
            return (unit, Interval::point(0.0));
        }
        let c = Interval::point(self.center);
        let r = Interval::point(self.radius);
        let clip = |x: Interval| x.intersect(unit).unwrap_or(unit);
        let range = clip((interval_of(a, b) - c) / r);
        let mid = (Interval::point(a) + Interval::point(b)) * Interval::point(0.5);
        let mean = clip((mid - c) / r);
        (range, mean)
    }

    /// Whether `[a, b]` is exactly `[center - radius, center + radius]` (the whole
    /// input: every texel of a flat bake, whose ends are `f32`s, so that the
    /// centre and radius the bake makes of them are exact). Then the symbol's
    /// range over it is exactly `[-1, 1]` and its mean exactly 0; both ends are
    /// checked by TwoSum, so a rounded coincidence does not pass.
    fn spans_exactly(&self, a: f64, b: f64) -> bool {
        let exact = |(s, e): (f64, f64), end: f64| s == end && e == 0.0;
        exact(two_sum(self.center, -self.radius), a) && exact(two_sum(self.center, self.radius), b)
    }
}

/// A sub-rectangle `[a0, a1] x [b0, b1]` of a region as its input symbols see it:
/// the ranges `eu`, `ev` of the symbols over it and their means `mu`, `mv`
/// ([`InputSymbol::range_and_mean`]). The same for every channel of a texel, so
/// computed once per texel.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SubRect {
    eu: Interval,
    mu: Interval,
    ev: Interval,
    mv: Interval,
}

impl SubRect {
    /// The sub-rectangle `a x b` of the region whose inputs are `su`, `sv`.
    pub(crate) fn of(su: &InputSymbol, sv: &InputSymbol, a: [f64; 2], b: [f64; 2]) -> SubRect {
        let (eu, mu) = su.range_and_mean(a[0], a[1]);
        let (ev, mv) = sv.range_and_mean(b[0], b[1]);
        SubRect { eu, mu, ev, mv }
    }
}

/// A form restricted to the sub-rectangle `[a0, a1] x [b0, b1]` of the region its
/// inputs `u` (symbol `su`) and `v` (symbol `sv`) span: `(estimate, enclosure,
/// mean bound)`.
///
/// With `x = x0 + xu*eu + xv*ev + sum_k xk*ek`, every `ek` (approximation and rounding
/// symbols) is some function of the point with values in `[-1, 1]`, so over the
/// sub-rectangle `x` lies in `x0 + xu*Eu + xv*Ev + [-R, R]`, `R = sum |xk|`, with
/// `Eu`, `Ev` the symbols' ranges there, and the mean of `x` over it (the point
/// uniform in the sub-rectangle) lies in `x0 + xu*mean(eu) + xv*mean(ev) + [-R, R]`:
/// the input symbols average out, the others may not. All in outward-rounded
/// interval arithmetic. With the whole region as the sub-rectangle this is the
/// paper's range and the mean bound of the texel.
pub fn restrict(
    x: &Affine,
    su: &InputSymbol,
    sv: &InputSymbol,
    [a0, a1]: [f64; 2],
    [b0, b1]: [f64; 2],
) -> (f64, Interval, Interval) {
    if x.is_entire() {
        return (0.0, Interval::entire(), Interval::entire());
    }
    let sub = SubRect::of(su, sv, [a0, a1], [b0, b1]);
    Linear::of_affine(x, su, sv).restrict(&sub, x.bounds())
}

/// A form as seen from one region: `center + cu eu + cv ev +- rest`, the input
/// symbols' coefficients and the radius of every other term.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Linear {
    pub center: f64,
    pub cu: f64,
    pub cv: f64,
    pub rest: f64,
}

impl Linear {
    /// The parts of a sparse form whose input symbols are `su`, `sv` (the
    /// radius of the other terms rounded up).
    pub(crate) fn of_affine(x: &Affine, su: &InputSymbol, sv: &InputSymbol) -> Linear {
        let (mut cu, mut cv) = (0.0, 0.0);
        let mut rest = Interval::point(0.0);
        for &(s, c) in x.terms() {
            if Some(s) == su.symbol {
                cu = c;
            } else if Some(s) == sv.symbol {
                cv = c;
            } else {
                rest += Interval::new(-c.abs(), c.abs());
            }
        }
        Linear {
            center: x.center(),
            cu,
            cv,
            rest: rest.hi(),
        }
    }

    /// The parts of a fixed-size form whose `u`, `v` slots are the region's inputs.
    pub(crate) fn of_raa(x: &Raa) -> Linear {
        Linear {
            center: x.center(),
            cu: x.coeff_u(),
            cv: x.coeff_v(),
            rest: x.err(),
        }
    }

    /// `(estimate, enclosure, mean bound)` over the sub-rectangle (see
    /// [`restrict`]); `bounds` is the form's own enclosure, which holds on every
    /// sub-rectangle too.
    pub(crate) fn restrict(&self, sub: &SubRect, bounds: Interval) -> (f64, Interval, Interval) {
        let (range, mean) = match self.rounding_slack() {
            Some(slack) => self.sums_rounded(sub, slack),
            None => self.sums_by_intervals(sub),
        };
        let est = self.center + self.cu * sub.mu.mid() + self.cv * sub.mv.mid();
        // The form's own bounds also hold on every sub-rectangle: keep the tighter.
        let range = range.intersect(bounds).unwrap_or(range);
        // A mean of values in `range` lies in `range` too.
        let mean = mean.intersect(range).unwrap_or(range);
        (est.clamp(range.lo(), range.hi()), range, mean)
    }

    /// The range and the mean, `center + cu [e_u] + cv [e_v] +- rest` over the
    /// symbols' ranges and over their means, as two sums of four terms in round
    /// to nearest, each widened by the same bound of its rounding
    /// ([`rounding_slack`](Linear::rounding_slack)).
    fn sums_rounded(&self, sub: &SubRect, slack: f64) -> (Interval, Interval) {
        let ends = |e: Interval, k: f64| {
            let (p, q) = (k * e.lo(), k * e.hi());
            (p.min(q), p.max(q))
        };
        let sum = |x: Interval, y: Interval| {
            let ((ul, uh), (vl, vh)) = (ends(x, self.cu), ends(y, self.cv));
            let lo = ((self.center + ul) + vl) - self.rest;
            let hi = ((self.center + uh) + vh) + self.rest;
            Interval::new(lo - slack, hi + slack)
        };
        (sum(sub.eu, sub.ev), sum(sub.mu, sub.mv))
    }

    /// A bound of the rounding error of [`sums_rounded`](Linear::sums_rounded),
    /// when every part is finite: with `m = |center| + |cu| + |cv| + rest`, each of the two
    /// products `cu e`, `cv e` (`|e| <= 1`, the symbols' ranges and means are
    /// clipped to `[-1, 1]`) rounds by at most `u m`, each of the three sums by
    /// at most `u` times a partial sum, itself at most `m (1 + 2u)`, and the
    /// final widening `lo - slack` by `u (m + slack)`: in all under `6.01 u m`,
    /// plus twice the underflow floor of a product (`2^-1074`). `m` computed in
    /// round to nearest is at least `(1 - 3u)` of itself, so `8 u m + 2^-1070`
    /// (two more roundings of its own, at most `2u`) covers it. `None` where a
    /// part is not finite or `m` is near overflow, where a partial sum could
    /// (the interval path takes those).
    fn rounding_slack(&self) -> Option<f64> {
        let m = self.center.abs() + self.cu.abs() + self.cv.abs() + self.rest;
        let slack = m * (8.0 * f64::EPSILON / 2.0) + f64::from_bits(1 << 4);
        (m < 1e300 && self.rest >= 0.0).then_some(slack)
    }

    /// [`sums_rounded`](Linear::sums_rounded) in outward-rounded interval
    /// arithmetic: the path for parts that are not all finite, and the test's
    /// reference.
    fn sums_by_intervals(&self, sub: &SubRect) -> (Interval, Interval) {
        let (ku, kv) = (Interval::point(self.cu), Interval::point(self.cv));
        let c = Interval::point(self.center);
        let rest = Interval::new(-self.rest, self.rest);
        (
            c + ku * sub.eu + kv * sub.ev + rest,
            c + ku * sub.mu + kv * sub.mv + rest,
        )
    }
}

/// The texel of a fixed-size colour over `[a0, a1] x [b0, b1]` of the region
/// whose inputs `u` (centre and radius `su`) and `v` (`sv`) are its slots:
/// [`restrict`] with the error term as the rest.
pub fn raa_texel(
    ci: [&Raa; 3],
    su: &InputSymbol,
    sv: &InputSymbol,
    a: [f64; 2],
    b: [f64; 2],
) -> Texel {
    let sub = SubRect::of(su, sv, a, b);
    let mut t = Texel::exact([0.0; 3]);
    for (c, x) in ci.into_iter().enumerate() {
        let (est, range, mean) = if x.is_entire() {
            (0.0, Interval::entire(), Interval::entire())
        } else {
            Linear::of_raa(x).restrict(&sub, x.bounds())
        };
        t.set(c, est, range, mean);
    }
    t
}

/// The texel of an affine colour restricted to a sub-rectangle (see [`restrict`]).
pub fn affine_texel(
    ci: [&Affine; 3],
    su: &InputSymbol,
    sv: &InputSymbol,
    a: [f64; 2],
    b: [f64; 2],
) -> Texel {
    let sub = SubRect::of(su, sv, a, b);
    let mut t = Texel::exact([0.0; 3]);
    for (c, x) in ci.into_iter().enumerate() {
        let (est, range, mean) = if x.is_entire() {
            (0.0, Interval::entire(), Interval::entire())
        } else {
            Linear::of_affine(x, su, sv).restrict(&sub, x.bounds())
        };
        t.set(c, est, range, mean);
    }
    t
}

/// The texel of an interval colour: the enclosure, its midpoint as the estimate,
/// and the enclosure as the mean bound (an interval keeps no correlation to use).
pub fn interval_texel(ci: [Interval; 3]) -> Texel {
    let mut t = Texel::exact([0.0; 3]);
    for (c, b) in ci.into_iter().enumerate() {
        let mid = if b.is_bounded() {
            b.mid()
        } else {
            0.0_f64.clamp(b.lo(), b.hi())
        };
        t.mean[c] = mid;
        t.lo[c] = b.lo();
        t.hi[c] = b.hi();
        t.mean_lo[c] = b.lo();
        t.mean_hi[c] = b.hi();
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A double-double value `hi + lo`, enough for sums of four products of
    /// doubles here (the test's exact reference).
    fn dd_add((h, l): (f64, f64), x: f64) -> (f64, f64) {
        let (s, e) = two_sum(h, x);
        let (h2, l2) = two_sum(s, e + l);
        (h2, l2)
    }

    /// A flat texel's range, `f32` ends in `f64`, is exactly the input's whole
    /// span, so its symbol's range is `[-1, 1]` and its mean 0, inside what the
    /// interval quotients give; a centre and radius whose sum only rounds to the end
    /// do not pass, and a texel of the hierarchy's children keeps the quotients.
    #[test]
    fn a_whole_texel_is_the_unit_range_and_a_rounded_one_is_not() {
        let texels: [(f32, f32); 3] = [(0.25, 0.25 + 1.0 / 512.0), (0.3, 0.301), (0.0, 1.0 / 3.0)];
        for (s0, s1) in texels {
            let (a, b) = (f64::from(s0), f64::from(s1));
            let sym = InputSymbol {
                symbol: None,
                center: 0.5 * (a + b),
                radius: 0.5 * (b - a),
            };
            assert!(sym.spans_exactly(a, b), "{s0} {s1}");
            let (range, mean) = sym.range_and_mean(a, b);
            assert_eq!(
                (range.lo(), range.hi(), mean.lo(), mean.hi()),
                (-1.0, 1.0, 0.0, 0.0)
            );
            // The outward-rounded quotients hold the same (clipped, the range is it).
            let (c, r) = (Interval::point(sym.center), Interval::point(sym.radius));
            let q = ((interval_of(a, b) - c) / r).intersect(Interval::new(-1.0, 1.0));
            assert_eq!(q.map(|q| (q.lo(), q.hi())), Some((-1.0, 1.0)));
            let mid = (Interval::point(a) + Interval::point(b)) * Interval::point(0.5);
            assert!(((mid - c) / r).contains(0.0));
            // A quarter of the texel (a child's) is not the whole span.
            assert!(!sym.spans_exactly(a, 0.5 * (a + b)));
        }
        // `1 + 2^-60` rounds to 1: a radius that small passes by rounding only.
        let sym = InputSymbol {
            symbol: None,
            center: 1.0,
            radius: 2f64.powi(-60),
        };
        assert!(!sym.spans_exactly(1.0, 1.0));
    }

    /// The restriction in round to nearest with its slack encloses the exact
    /// extremes `center + cu e_u + cv e_v -+ rest` (double-double reference) on
    /// random parts of mixed magnitudes and random sub-rectangles; and the
    /// sums do round past those extremes without the slack, so the slack is
    /// what the test checks.
    #[test]
    fn the_round_to_nearest_restriction_holds_the_exact_extremes() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut rounded_past = 0;
        for _ in 0..20_000 {
            let mut mag = |e: f64| (next() - 0.5) * 10f64.powf(e * (next() - 0.5));
            let lin = Linear {
                center: mag(8.0),
                cu: mag(12.0),
                cv: mag(12.0),
                rest: mag(12.0).abs(),
            };
            let side = |next: &mut dyn FnMut() -> f64| {
                let (c, r) = (next() * 4.0, 10f64.powf(-6.0 * next()));
                InputSymbol {
                    symbol: None,
                    center: c,
                    radius: r,
                }
            };
            let (su, sv) = (side(&mut next), side(&mut next));
            // A sub-interval of the side `center +- radius`.
            let corner = |s: &InputSymbol, t: f64, w: f64| {
                let a = s.center + s.radius * (2.0 * t - 1.0);
                [a, a + (s.center + s.radius - a) * w]
            };
            let a = corner(&su, next(), next());
            let b = corner(&sv, next(), next());
            let sub = SubRect::of(&su, &sv, a, b);
            let (est, range, mean) = lin.restrict(&sub, Interval::entire());
            let exact = |eu: Interval, ev: Interval, lower: bool| {
                let pick = |e: Interval, k: f64| {
                    let (p, q) = (k * e.lo(), k * e.hi());
                    let e = if (p < q) == lower { e.lo() } else { e.hi() };
                    // k e exactly as a pair (FMA).
                    let h = k * e;
                    (h, k.mul_add(e, -h))
                };
                let ((uh, ul), (vh, vl)) = (pick(eu, lin.cu), pick(ev, lin.cv));
                let rest = if lower { -lin.rest } else { lin.rest };
                let mut acc = (lin.center, 0.0);
                for x in [uh, ul, vh, vl, rest] {
                    acc = dd_add(acc, x);
                }
                acc
            };
            for (got, eu, ev) in [(range, sub.eu, sub.ev), (mean, sub.mu, sub.mv)] {
                let (lo, lo_tail) = exact(eu, ev, true);
                let (hi, hi_tail) = exact(eu, ev, false);
                assert!(
                    got.lo() < lo || (got.lo() == lo && lo_tail >= 0.0),
                    "{lin:?}: lower end {} above the exact {lo} + {lo_tail}",
                    got.lo()
                );
                assert!(
                    got.hi() > hi || (got.hi() == hi && hi_tail <= 0.0),
                    "{lin:?} {sub:?}: upper end {} below the exact {hi} + {hi_tail}",
                    got.hi()
                );
                // Without the slack: the plain sum of the lower end.
                let slack = lin.rounding_slack().unwrap();
                if got.lo() + slack > lo || (got.lo() + slack == lo && lo_tail < 0.0) {
                    rounded_past += 1;
                }
            }
            assert!(range.contains(est) && range.contains(mean.lo()) && range.contains(mean.hi()));
            // As tight as the interval path to a few ulps of the parts' magnitude.
            let (r2, m2) = lin.sums_by_intervals(&sub);
            let m2 = m2.intersect(r2).unwrap_or(r2);
            let m = lin.center.abs() + lin.cu.abs() + lin.cv.abs() + lin.rest;
            assert!(range.width() <= r2.width() + 16.0 * f64::EPSILON * m);
            assert!(mean.width() <= m2.width() + 16.0 * f64::EPSILON * m);
        }
        assert!(
            rounded_past > 100,
            "only {rounded_past} sums rounded past the exact end"
        );
    }
}
