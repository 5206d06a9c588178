//! Blending and branching: `mix`, `decide`, `select`.

use super::arith::{add, mul, sub};
use super::bound::{diff_bounds, hi_of, lo_of};
use super::set::hull;
use super::Interval;
use crate::counter::{count, Op};
use crate::round::{down, up, MIN_SUBNORMAL, UNIT_ROUNDOFF};
use crate::scalar::Truth;

/// Bounds of the exact `p + s (q - p)` for finite reals `p`, `q`, `s`,
/// evaluated in that form with every step rounded outward: `q - p` first,
/// then the product (its lower bound uses the lower `q - p` when `s > 0`,
/// the upper one when `s < 0`), then the sum. The difference and the sum
/// go through `diff_bounds`, which keeps them exact where they are. `s = 0`
/// and `s = 1` are exactly `p` and `q`.
#[inline]
fn mix_point(p: f64, q: f64, s: f64) -> (f64, f64) {
    if s == 0.0 {
        return (p, p);
    } else if s == 1.0 {
        return (q, q);
    }
    let (dl, dh) = diff_bounds(q, p);
    // No 0 * inf here: s is non-zero, and dl (dh) is never +inf (-inf).
    let (pl, ph) = if s > 0.0 {
        (lo_of(s * dl, dl == 0.0), hi_of(s * dh, dh == 0.0))
    } else {
        (lo_of(s * dh, dh == 0.0), hi_of(s * dl, dl == 0.0))
    };
    (diff_bounds(p, -pl).0, diff_bounds(p, -ph).1)
}

/// An upper bound, over the whole box, of how far the point types' rounded
/// `fl(a + fl(t * fl(b - a)))` can be from the exact `a + t (b - a)`.
///
/// With `D = b - a` and relative errors `|d_i| <= u = 2^-53` per operation
/// (and at most half a subnormal absolute error from the product), the
/// result is `(a + t D (1 + d1)(1 + d2))(1 + d3)`, off by at most
/// `u |a| + (2u + u^2 + u (1 + u)^2) |t D| + 2^-1074 <= u (|a| + 3.01 |t D|)
/// + 2^-1074`. `|a|` is at most `mag(a)`, `|t D|` at most `mag(t)` times
/// the largest `|b - a|`; every step rounds up.
#[inline]
fn point_rounding(a: Interval, b: Interval, t: Interval) -> f64 {
    let dm = up((b.hi - a.lo).abs()).max(up((a.hi - b.lo).abs()));
    // t = 0 exactly: the point formula gives a exactly (t D = 0), and dm may
    // be +inf (an endpoint difference near f64::MAX steps up to inf): 0 * inf
    // would make the bounds NaN.
    let tm = t.mag();
    let td = if tm == 0.0 {
        0.0
    } else {
        up(up(tm * dm) * 3.01)
    };
    up(up(td + a.mag()) * UNIT_ROUNDOFF) + 2.0 * MIN_SUBNORMAL
}

/// `mix(a, b, t) = a + t (b - a) = (1 - t) a + t b`.
///
/// The function is linear in each of `a`, `b`, `t` separately, so its
/// extremes over the box are at corners. For `t` in `[0, 1]` both weights
/// `1 - t` and `t` are non-negative (the convex combination), so it is
/// non-decreasing in `a` and `b`: the minimum is at `(a.lo, b.lo, t.lo or
/// t.hi)`, the maximum at `(a.hi, b.hi, t.lo or t.hi)`, and the range stays
/// within the hull of `a` and `b`. For other `t` all eight corners count.
///
/// The point types evaluate the formula with three roundings, which inside
/// the box can land a few ulps beyond the exact range (`0.75 + (0.2 -
/// 0.75)` is `0.19999999999999996`); the bounds are widened by
/// [`point_rounding`] so that those values are enclosed too. With an
/// infinite endpoint anywhere, the corner formula would meet `inf - inf`;
/// the plain interval expression is used there instead (it mirrors the
/// formula step by step, so it holds the rounded values as well).
pub(super) fn mix(a: Interval, b: Interval, t: Interval) -> Interval {
    let dec = a.dec.combine(b.dec).combine(t.dec);
    let finite = a.is_bounded() && b.is_bounded() && t.is_bounded();
    if !finite {
        return add(a, mul(t, sub(b, a))).with_decoration(dec);
    }
    let (lo, hi) = if t.lo >= 0.0 && t.hi <= 1.0 {
        let l0 = mix_point(a.lo, b.lo, t.lo).0;
        let h0 = mix_point(a.hi, b.hi, t.lo).1;
        if t.lo == t.hi {
            (l0, h0)
        } else {
            (
                l0.min(mix_point(a.lo, b.lo, t.hi).0),
                h0.max(mix_point(a.hi, b.hi, t.hi).1),
            )
        }
    } else {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for p in [a.lo, a.hi] {
            for q in [b.lo, b.hi] {
                for s in [t.lo, t.hi] {
                    let (l, h) = mix_point(p, q, s);
                    lo = lo.min(l);
                    hi = hi.max(h);
                }
            }
        }
        (lo, hi)
    };
    let e = point_rounding(a, b, t);
    Interval::raw(down(lo - e), up(hi + e), dec)
}

/// The mask test: `lo >= 1` is certainly true, `hi <= 0` certainly false.
#[inline]
pub(super) fn decide(mask: Interval) -> Truth {
    if mask.lo >= 1.0 {
        Truth::True
    } else if mask.hi <= 0.0 {
        Truth::False
    } else {
        Truth::Unknown
    }
}

/// The branch the mask picks, or the hull of both when it is not certain:
/// the true value is one of the two branches, so the hull holds it. The
/// mask's decoration joins the result's (the choice depended on it).
#[inline]
pub(super) fn select(mask: Interval, then: Interval, otherwise: Interval) -> Interval {
    let r = match decide(mask) {
        Truth::True => then,
        Truth::False => otherwise,
        Truth::Unknown => hull(then, otherwise),
    };
    r.with_decoration(r.dec.combine(mask.dec))
}

impl Interval {
    /// `a + t (b - a)`, tight: the hull of its values at the corners of the
    /// box (it is linear in each argument), which for `t` in `[0, 1]` stays
    /// within the hull of `a` and `b`; widened by the few ulps the point
    /// types' own rounding of the formula can add.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let (a, b) = (Interval::point(1.0), Interval::point(3.0));
    /// let m = Interval::mix(a, b, Interval::new(0.0, 1.0));
    /// assert!(m.contains(1.0) && m.contains(3.0) && m.width() < 2.0 + 1e-14);
    /// let u = Interval::new(0.0, 1.0);
    /// let w = Interval::mix(u, u, Interval::new(0.25, 0.75));
    /// assert!(w.contains(0.0) && w.contains(1.0) && w.width() < 1.0 + 1e-14);
    /// // The textbook a + t*(b - a) by parts gives about [-0.75, 1.75].
    /// assert!((u + Interval::new(0.25, 0.75) * (u - u)).width() > 2.4);
    /// ```
    #[inline]
    pub fn mix(a: Interval, b: Interval, t: Interval) -> Interval {
        count(Op::Interval);
        mix(a, b, t)
    }

    /// For a mask in `[0, 1]`: [`Truth::True`] if `lo >= 1`, [`Truth::False`]
    /// if `hi <= 0`, [`Truth::Unknown`] otherwise.
    ///
    /// ```
    /// use affine_core::{Interval, Truth};
    /// assert_eq!(Interval::point(1.0).decide(), Truth::True);
    /// assert_eq!(Interval::point(0.0).decide(), Truth::False);
    /// assert_eq!(Interval::new(0.0, 1.0).decide(), Truth::Unknown);
    /// ```
    #[inline]
    pub fn decide(&self) -> Truth {
        count(Op::Interval);
        decide(*self)
    }

    /// The branch a certain mask picks; the hull of both branches otherwise.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let (a, b) = (Interval::new(0.0, 1.0), Interval::new(5.0, 6.0));
    /// assert_eq!(Interval::select(Interval::point(1.0), a, b), a);
    /// assert_eq!(Interval::select(Interval::new(0.0, 1.0), a, b), Interval::new(0.0, 6.0));
    /// ```
    #[inline]
    pub fn select(mask: Interval, then: Interval, otherwise: Interval) -> Interval {
        count(Op::Interval);
        select(mask, then, otherwise)
    }
}

#[cfg(test)]
mod tests {
    use super::super::testutil::{assert_in, assert_sane, few, samples, spicy_small};
    use super::*;
    use crate::Decoration;

    fn iv(a: f64, b: f64) -> Interval {
        Interval::new(a, b)
    }

    #[test]
    fn mix_contains_every_sample() {
        let ab = spicy_small();
        let ts = [
            iv(0.0, 1.0),
            iv(0.25, 0.75),
            iv(0.0, 0.0),
            iv(1.0, 1.0),
            iv(0.5, 0.5),
            iv(0.1, 0.1),
            iv(-1.0, 2.0),
            iv(-0.5, 0.5),
            iv(0.9, 1.5),
            iv(1e-300, 1e-12),
            iv(0.0, f64::INFINITY),
            Interval::entire(),
        ];
        for &a in &ab {
            for &b in &ab {
                for &t in &ts {
                    let m = Interval::mix(a, b, t);
                    let what = || format!("mix({a:?}, {b:?}, {t:?})");
                    assert_sane(m, &what);
                    assert_eq!(
                        Interval::mix(a.with_decoration(Decoration::OutsideDomain), b, t)
                            .decoration(),
                        Decoration::OutsideDomain
                    );
                    if t.lo() >= 0.0 && t.hi() <= 1.0 && a.is_bounded() && b.is_bounded() {
                        // Only the rounding envelope may stick out of the hull.
                        let h = a.hull(b);
                        let slack = 1e-14 * h.mag().max(1.0);
                        assert!(
                            m.lo() >= h.lo() - slack && m.hi() <= h.hi() + slack,
                            "{}: {m:?} leaves the hull {h:?}",
                            what()
                        );
                    }
                    for p in few(a) {
                        for q in few(b) {
                            for s in samples(t, 8) {
                                // The f64 reference rounds three times; the envelope covers it.
                                let v = p + s * (q - p);
                                let tol = 0.0;
                                assert_in(m, v, tol, &|| {
                                    format!("{} at ({p:e}, {q:e}, {s:e})", what())
                                });
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn mix_is_tight() {
        // Within a few ulps of the exact range (the point rounding envelope).
        let close = |m: Interval, lo: f64, hi: f64| {
            m.lo() <= lo && m.hi() >= hi && lo - m.lo() < 4e-15 && m.hi() - hi < 4e-15
        };
        let (a, b) = (iv(0.0, 1.0), iv(2.0, 3.0));
        assert!(close(Interval::mix(a, b, iv(0.0, 1.0)), 0.0, 3.0));
        assert!(close(Interval::mix(a, b, iv(0.0, 0.0)), 0.0, 1.0));
        assert!(close(Interval::mix(a, b, iv(1.0, 1.0)), 2.0, 3.0));
        // a + t*(b - a) by parts gives [-0.5, 1.5] for a = b = [0, 1], t = 0.5.
        let m = Interval::mix(iv(0.0, 1.0), iv(0.0, 1.0), iv(0.5, 0.5));
        assert!(close(m, 0.0, 1.0), "{m:?}");
        let naive = iv(0.0, 1.0) + iv(0.5, 0.5) * (iv(0.0, 1.0) - iv(0.0, 1.0));
        assert!(naive.width() > 1.9);
        // Extrapolation: all eight corners.
        let e = Interval::mix(iv(1.0, 1.0), iv(3.0, 3.0), iv(-1.0, 2.0));
        assert!(close(e, -1.0, 5.0), "{e:?}");
        assert!(Interval::mix(iv(0.0, 1.0), iv(0.0, 1.0), Interval::entire()).is_entire());
        // The point formula's rounding at an interior point is enclosed.
        let p = 0.75 + 1.0 * (0.2 - 0.75);
        assert!(p < 0.2 && Interval::mix(iv(0.0, 1.0), iv(0.2, 0.3), iv(1.0, 1.0)).contains(p));
    }

    #[test]
    fn decide_and_select() {
        assert_eq!(iv(1.0, 1.0).decide(), Truth::True);
        assert_eq!(iv(1.0, 2.0).decide(), Truth::True);
        assert_eq!(iv(0.0, 0.0).decide(), Truth::False);
        assert_eq!(iv(-1.0, 0.0).decide(), Truth::False);
        assert_eq!(iv(0.0, 1.0).decide(), Truth::Unknown);
        assert_eq!(iv(0.5, 0.5).decide(), Truth::Unknown);
        assert_eq!(Interval::entire().decide(), Truth::Unknown);
        let (a, b) = (iv(0.0, 1.0), iv(5.0, 6.0));
        assert_eq!(Interval::select(iv(1.0, 1.0), a, b), a);
        assert_eq!(Interval::select(iv(0.0, 0.0), a, b), b);
        assert_eq!(Interval::select(iv(0.0, 1.0), a, b), iv(0.0, 6.0));
        let od = iv(1.0, 1.0).with_decoration(Decoration::OutsideDomain);
        assert_eq!(
            Interval::select(od, a, b).decoration(),
            Decoration::OutsideDomain
        );
        assert_eq!(
            Interval::select(
                iv(0.0, 0.0),
                a,
                b.with_decoration(Decoration::OutsideDomain)
            )
            .decoration(),
            Decoration::OutsideDomain
        );
        assert_eq!(
            Interval::select(
                iv(1.0, 1.0),
                a,
                b.with_decoration(Decoration::OutsideDomain)
            )
            .decoration(),
            Decoration::Defined
        );
    }
}
