//! Set operations, numeric queries and comparisons as named predicates.
//!
//! An interval is a set of reals, so there is no `PartialOrd`: "is `x` less
//! than `y`" has several honest meanings, each a predicate here (IEEE 1788's
//! `less`, `precedes`, `interior`, ... and the [`Overlap`] state that
//! refines them all). Every set here is non-empty (the type has no empty
//! interval), which is why `intersect` returns an `Option`.

use super::Interval;
use crate::counter::{count, Op};
use crate::round::up;

/// How two intervals `[a, b]` (`self`) and `[c, d]` (`other`) lie relative to
/// each other: the thirteen states of Allen's interval algebra, as in IEEE
/// 1788's `overlap`. Returned by [`Interval::overlap`].
///
/// ```text
///            c       d
///            •———————•          other
///   •——•     :       :          Before        b < c
///      •—————•       :          Meets         a < b = c < d
///        •———:——•    :          Overlaps      a < c < b < d
///            •———•   :          Starts        a = c, b < d
///            : •———• :          ContainedBy   c < a, b < d
///            :   •———•          Finishes      c < a, b = d
///            •———————•          Equals        a = c, b = d
///         •——————————•          FinishedBy    a < c, b = d
///         •——————————————•      Contains      a < c, d < b
///            •———————————•      StartedBy     a = c, d < b
///            :    •——————:——•   OverlappedBy  c < a < d < b
///            :       •———•      MetBy         c < d = a < b
///            :       :   •——•   After         d < a
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Overlap {
    /// `b < c`: `self` lies entirely before `other`.
    Before,
    /// `a < b = c < d`: `self` ends where `other` starts.
    Meets,
    /// `a < c < b < d`.
    Overlaps,
    /// `a = c` and `b < d`.
    Starts,
    /// `c < a` and `b < d`: `self` lies in the interior of `other`.
    ContainedBy,
    /// `c < a` and `b = d`.
    Finishes,
    /// `a = c` and `b = d`.
    Equals,
    /// `a < c` and `b = d`.
    FinishedBy,
    /// `a < c` and `d < b`: `other` lies in the interior of `self`.
    Contains,
    /// `a = c` and `d < b`.
    StartedBy,
    /// `c < a < d < b`.
    OverlappedBy,
    /// `c < d = a < b`: `self` starts where `other` ends.
    MetBy,
    /// `d < a`: `self` lies entirely after `other`.
    After,
}

impl Interval {
    /// The smallest interval holding both (the convex hull of the union).
    ///
    /// ```
    /// use affine_core::Interval;
    /// let h = Interval::new(0.0, 1.0).hull(Interval::new(3.0, 4.0));
    /// assert_eq!(h, Interval::new(0.0, 4.0));
    /// ```
    #[inline]
    pub fn hull(self, other: Interval) -> Interval {
        count(Op::Interval);
        hull(self, other)
    }

    /// The common part, or `None` when the intervals are disjoint.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let x = Interval::new(0.0, 2.0);
    /// assert_eq!(x.intersect(Interval::new(1.0, 3.0)), Some(Interval::new(1.0, 2.0)));
    /// assert_eq!(x.intersect(Interval::new(2.0, 3.0)), Some(Interval::point(2.0)));
    /// assert_eq!(x.intersect(Interval::new(2.5, 3.0)), None);
    /// ```
    #[inline]
    pub fn intersect(self, other: Interval) -> Option<Interval> {
        count(Op::Interval);
        let (lo, hi) = (self.lo.max(other.lo), self.hi.min(other.hi));
        (lo <= hi).then(|| Interval::raw(lo, hi, self.dec.combine(other.dec)))
    }

    /// The midpoint, rounded to nearest and always inside the interval. An
    /// unbounded interval has none: `[a, inf]` and `[-inf, b]` give their
    /// finite endpoint, the entire line gives 0.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert_eq!(Interval::new(1.0, 2.0).mid(), 1.5);
    /// assert_eq!(Interval::new(-f64::MAX, f64::MAX).mid(), 0.0);
    /// assert_eq!(Interval::new(3.0, f64::INFINITY).mid(), 3.0);
    /// assert_eq!(Interval::entire().mid(), 0.0);
    /// ```
    #[inline]
    pub fn mid(&self) -> f64 {
        let (a, b) = (self.lo, self.hi);
        if a.is_finite() && b.is_finite() {
            let m = 0.5 * (a + b);
            // a + b overflows only for huge endpoints of one sign; halve first there.
            let m = if m.is_finite() { m } else { 0.5 * a + 0.5 * b };
            m.clamp(a, b)
        } else if a.is_finite() {
            a
        } else if b.is_finite() {
            b
        } else {
            0.0
        }
    }

    /// The radius: an upper bound of the distance from [`Interval::mid`] to
    /// either endpoint, so `[mid - rad, mid + rad]` holds the interval
    /// (infinite when it is unbounded).
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert!(Interval::new(1.0, 2.0).rad() >= 0.5);
    /// assert_eq!(Interval::point(3.0).rad(), 0.0);
    /// assert_eq!(Interval::new(0.0, f64::INFINITY).rad(), f64::INFINITY);
    /// ```
    #[inline]
    pub fn rad(&self) -> f64 {
        if self.lo == self.hi {
            return 0.0;
        }
        let m = self.mid();
        up(m - self.lo).max(up(self.hi - m))
    }

    /// The magnitude `max |x|` over the interval.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert_eq!(Interval::new(-3.0, 2.0).mag(), 3.0);
    /// ```
    #[inline]
    pub fn mag(&self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }

    /// The mignitude `min |x|` over the interval (0 when it holds 0).
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert_eq!(Interval::new(-3.0, 2.0).mig(), 0.0);
    /// assert_eq!(Interval::new(-3.0, -2.0).mig(), 2.0);
    /// ```
    #[inline]
    pub fn mig(&self) -> f64 {
        if self.lo > 0.0 {
            self.lo
        } else if self.hi < 0.0 {
            -self.hi
        } else {
            0.0
        }
    }

    /// Whether this is the whole real line.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert!(Interval::entire().is_entire());
    /// assert!(!Interval::new(0.0, f64::INFINITY).is_entire());
    /// ```
    #[inline]
    pub fn is_entire(&self) -> bool {
        self.lo == f64::NEG_INFINITY && self.hi == f64::INFINITY
    }

    /// Whether this holds a single real (`lo == hi`).
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert!(Interval::point(2.0).is_point());
    /// assert!(!Interval::new(2.0, 3.0).is_point());
    /// ```
    #[inline]
    pub fn is_point(&self) -> bool {
        self.lo == self.hi
    }

    /// Whether both endpoints are finite.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert!(Interval::new(-1.0, 1.0).is_bounded());
    /// assert!(!Interval::new(-1.0, f64::INFINITY).is_bounded());
    /// ```
    #[inline]
    pub fn is_bounded(&self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }

    /// Whether every real of `other` lies in `self` (`other` is a subset).
    ///
    /// ```
    /// use affine_core::Interval;
    /// let x = Interval::new(0.0, 4.0);
    /// assert!(x.contains_interval(Interval::new(1.0, 4.0)));
    /// assert!(!x.contains_interval(Interval::new(-1.0, 1.0)));
    /// ```
    #[inline]
    pub fn contains_interval(&self, other: Interval) -> bool {
        self.lo <= other.lo && other.hi <= self.hi
    }

    /// Whether every real of `self` lies in `other` (the converse of
    /// [`Interval::contains_interval`]).
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert!(Interval::new(1.0, 2.0).subset(Interval::new(0.0, 2.0)));
    /// ```
    #[inline]
    pub fn subset(&self, other: Interval) -> bool {
        other.contains_interval(*self)
    }

    /// Whether `self` lies in the interior of `other` (IEEE 1788: each
    /// endpoint strictly inside, or both infinite on that side).
    ///
    /// ```
    /// use affine_core::Interval;
    /// let x = Interval::new(0.0, 4.0);
    /// assert!(Interval::new(1.0, 3.0).interior(x));
    /// assert!(!Interval::new(0.0, 3.0).interior(x));
    /// assert!(Interval::entire().interior(Interval::entire()));
    /// ```
    #[inline]
    pub fn interior(&self, other: Interval) -> bool {
        let lo_ok =
            other.lo < self.lo || (other.lo == f64::NEG_INFINITY && self.lo == f64::NEG_INFINITY);
        let hi_ok = self.hi < other.hi || (other.hi == f64::INFINITY && self.hi == f64::INFINITY);
        lo_ok && hi_ok
    }

    /// Whether the intervals share no real.
    ///
    /// ```
    /// use affine_core::Interval;
    /// let x = Interval::new(0.0, 1.0);
    /// assert!(x.disjoint(Interval::new(2.0, 3.0)));
    /// assert!(!x.disjoint(Interval::new(1.0, 3.0))); // they share 1
    /// ```
    #[inline]
    pub fn disjoint(&self, other: Interval) -> bool {
        self.hi < other.lo || other.hi < self.lo
    }

    /// IEEE 1788's weak order `less`: `a <= c` and `b <= d`.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert!(Interval::new(0.0, 2.0).less(Interval::new(1.0, 2.0)));
    /// assert!(!Interval::new(0.0, 3.0).less(Interval::new(1.0, 2.0)));
    /// ```
    #[inline]
    pub fn less(&self, other: Interval) -> bool {
        self.lo <= other.lo && self.hi <= other.hi
    }

    /// IEEE 1788's `strictLess`: `a < c` and `b < d` (infinite endpoints on
    /// the same side count as ordered).
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert!(Interval::new(0.0, 1.0).strict_less(Interval::new(0.5, 2.0)));
    /// assert!(!Interval::new(0.0, 2.0).strict_less(Interval::new(0.5, 2.0)));
    /// ```
    #[inline]
    pub fn strict_less(&self, other: Interval) -> bool {
        let lo_ok =
            self.lo < other.lo || (self.lo == f64::NEG_INFINITY && other.lo == f64::NEG_INFINITY);
        let hi_ok = self.hi < other.hi || (self.hi == f64::INFINITY && other.hi == f64::INFINITY);
        lo_ok && hi_ok
    }

    /// Whether every real of `self` is `<=` every real of `other` (`b <= c`).
    /// The mask `step(other, self)` is then certain wherever `b < c`.
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert!(Interval::new(0.0, 1.0).precedes(Interval::new(1.0, 2.0)));
    /// assert!(!Interval::new(0.0, 1.5).precedes(Interval::new(1.0, 2.0)));
    /// ```
    #[inline]
    pub fn precedes(&self, other: Interval) -> bool {
        self.hi <= other.lo
    }

    /// Whether every real of `self` is `<` every real of `other` (`b < c`).
    ///
    /// ```
    /// use affine_core::Interval;
    /// assert!(Interval::new(0.0, 1.0).strict_precedes(Interval::new(1.5, 2.0)));
    /// assert!(!Interval::new(0.0, 1.0).strict_precedes(Interval::new(1.0, 2.0)));
    /// ```
    #[inline]
    pub fn strict_precedes(&self, other: Interval) -> bool {
        self.hi < other.lo
    }

    /// The [`Overlap`] state of `self` relative to `other`.
    ///
    /// ```
    /// use affine_core::{Interval, Overlap};
    /// let x = Interval::new(0.0, 2.0);
    /// assert_eq!(x.overlap(Interval::new(1.0, 3.0)), Overlap::Overlaps);
    /// assert_eq!(x.overlap(Interval::new(2.0, 3.0)), Overlap::Meets);
    /// assert_eq!(x.overlap(Interval::new(-1.0, 3.0)), Overlap::ContainedBy);
    /// assert_eq!(x.overlap(x), Overlap::Equals);
    /// ```
    pub fn overlap(&self, other: Interval) -> Overlap {
        use Overlap::*;
        let (a, b, c, d) = (self.lo, self.hi, other.lo, other.hi);
        // Decide on b vs d first, then on a vs c, then on the touching cases.
        if b < d {
            if a < c {
                if b < c {
                    Before
                } else if b == c {
                    Meets
                } else {
                    Overlaps
                }
            } else if a == c {
                Starts
            } else {
                ContainedBy
            }
        } else if b == d {
            if a > c {
                Finishes
            } else if a == c {
                Equals
            } else {
                FinishedBy
            }
        } else if a < c {
            Contains
        } else if a == c {
            StartedBy
        } else if a < d {
            OverlappedBy
        } else if a == d {
            MetBy
        } else {
            After
        }
    }
}

/// `[min(a, c), max(b, d)]`.
#[inline]
pub(super) fn hull(x: Interval, y: Interval) -> Interval {
    Interval::raw(x.lo.min(y.lo), x.hi.max(y.hi), x.dec.combine(y.dec))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overlap_states_match_their_definitions() {
        // Every pair of small integer intervals: the state must satisfy its row.
        let mut all = Vec::new();
        for a in 0..5 {
            for b in a..5 {
                all.push(Interval::new(a as f64, b as f64));
            }
        }
        for &x in &all {
            for &y in &all {
                let (a, b, c, d) = (x.lo, x.hi, y.lo, y.hi);
                let ok = match x.overlap(y) {
                    Overlap::Before => b < c,
                    Overlap::Meets => a < b && b == c && c < d,
                    Overlap::Overlaps => a < c && c < b && b < d,
                    Overlap::Starts => a == c && b < d,
                    Overlap::ContainedBy => c < a && b < d,
                    Overlap::Finishes => c < a && b == d,
                    Overlap::Equals => a == c && b == d,
                    Overlap::FinishedBy => a < c && b == d,
                    Overlap::Contains => a < c && d < b,
                    Overlap::StartedBy => a == c && d < b,
                    Overlap::OverlappedBy => c < a && a < d && d < b,
                    Overlap::MetBy => c < d && d == a && a < b,
                    Overlap::After => d < a,
                };
                assert!(ok, "{x:?} vs {y:?}: {:?}", x.overlap(y));
                // The predicates agree with the state.
                assert_eq!(
                    x.disjoint(y),
                    matches!(x.overlap(y), Overlap::Before | Overlap::After)
                );
                assert_eq!(x.strict_precedes(y), x.overlap(y) == Overlap::Before);
                assert_eq!(
                    x.subset(y),
                    matches!(
                        x.overlap(y),
                        Overlap::Starts
                            | Overlap::ContainedBy
                            | Overlap::Finishes
                            | Overlap::Equals
                    )
                );
                assert_eq!(x.intersect(y).is_none(), x.disjoint(y));
                let h = x.hull(y);
                assert!(h.contains_interval(x) && h.contains_interval(y));
            }
        }
    }

    #[test]
    fn mid_and_rad_enclose() {
        let cases = [
            Interval::new(1.0, 2.0),
            Interval::new(-f64::MAX, f64::MAX),
            Interval::new(f64::MAX / 2.0, f64::MAX),
            Interval::new(-f64::MAX, -f64::MAX / 4.0),
            Interval::new(4.9e-324, 1e-323),
            Interval::new(0.1, 0.3),
            Interval::new(-1e300, 1.0),
        ];
        for x in cases {
            let (m, r) = (x.mid(), x.rad());
            assert!(x.contains(m), "{x:?} mid {m}");
            assert!(m - r <= x.lo && x.hi <= m + r, "{x:?} mid {m} rad {r}");
        }
        assert_eq!(Interval::new(f64::NEG_INFINITY, -2.0).mid(), -2.0);
        assert_eq!(Interval::new(f64::NEG_INFINITY, -2.0).rad(), f64::INFINITY);
    }

    #[test]
    fn decorations_combine_in_set_ops() {
        let bad = Interval::new(1.0, 2.0).with_decoration(crate::Decoration::OutsideDomain);
        let good = Interval::new(0.0, 3.0);
        assert_eq!(
            bad.hull(good).decoration(),
            crate::Decoration::OutsideDomain
        );
        assert_eq!(
            good.intersect(bad).unwrap().decoration(),
            crate::Decoration::OutsideDomain
        );
    }
}
