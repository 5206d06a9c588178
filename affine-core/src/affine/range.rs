//! Mixed mode: the interval both affine carriers ([`Affine`](super::Affine)
//! and [`Raa`](crate::Raa)) carry beside their forms.
//!
//! Every operation computes the form and, from the operands' ranges, the
//! interval of the same operation (outward-rounded, as [`Interval`] does);
//! the value's range is the intersection of that interval with the form's
//! bounds. Both enclose the real result, so their intersection does too, and
//! it is never wider than either: a value is never looser than the same
//! operations on intervals, and where products and sums of uncorrelated
//! errors make the form wider than the interval (turbulence's sums of
//! `abs`), the nonlinear approximations that follow take the narrower range
//! as their domain (a line valid over `[a, b]` is valid for every value the
//! form can take *that lies in* `[a, b]`, and the real value does).
//!
//! [`Interval`]: crate::Interval

use crate::affine::eft::{add_hi, add_lo, div_lh, down, mul_down, mul_up, sub_lo, up};

/// The least part of a value's own width a range must cut off to be kept
/// ([`Range::worth_keeping`]). Measured on the default bake (BENCHMARKS.md,
/// "Mixed mode"): keeping every cut, however small, cost up to 1.4x the time
/// of the turbulence shaders for the same `within_*` figures.
pub(crate) const KEEP_FRACTION: f64 = 1.0 / 16.0;

/// A closed range `[lo, hi]` of reals (`lo <= hi`, possibly infinite ends).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Range {
    pub lo: f64,
    pub hi: f64,
}

impl Range {
    /// Every real.
    pub(crate) const ENTIRE: Range = Range {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };

    /// Whether this is every real (no knowledge beyond the form).
    #[inline(always)]
    pub(crate) fn is_entire(self) -> bool {
        self.lo == f64::NEG_INFINITY && self.hi == f64::INFINITY
    }

    /// Whether this range, known to hold a value whose own bounds are
    /// `[lo, hi]`, is worth keeping beside them: it cuts off at least
    /// [`KEEP_FRACTION`] of their width. A range that cuts off less (a
    /// Chebyshev line's `delta` against the exact image, on a small range)
    /// would make every later linear operation pay its interval half for
    /// almost nothing; dropping it is always sound.
    #[inline(always)]
    pub(crate) fn worth_keeping(self, lo: f64, hi: f64) -> bool {
        let cut = (self.lo - lo).max(0.0) + (hi - self.hi).max(0.0);
        cut > KEEP_FRACTION * (hi - lo)
    }

    /// `[lo, hi]`.
    #[inline(always)]
    pub(crate) fn new(lo: f64, hi: f64) -> Range {
        Range { lo, hi }
    }

    /// The common part of two ranges that both hold the value. It is never
    /// empty in exact arithmetic; should rounding ever make it so, `self` is
    /// kept (still an enclosure).
    #[inline(always)]
    pub(crate) fn meet(self, o: Range) -> Range {
        let (lo, hi) = (self.lo.max(o.lo), self.hi.min(o.hi));
        if lo <= hi {
            Range { lo, hi }
        } else {
            self
        }
    }

    /// The smallest range holding both.
    #[inline(always)]
    pub(crate) fn hull(self, o: Range) -> Range {
        Range {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    /// `-x`: exact.
    #[inline(always)]
    pub(crate) fn neg(self) -> Range {
        Range {
            lo: -self.hi,
            hi: -self.lo,
        }
    }

    /// `x + y`, rounded outward.
    #[inline(always)]
    pub(crate) fn add(self, o: Range) -> Range {
        Range {
            lo: add_lo(self.lo, o.lo),
            hi: add_hi(self.hi, o.hi),
        }
    }

    /// `x + [lo, hi]`.
    #[inline(always)]
    pub(crate) fn shift(self, lo: f64, hi: f64) -> Range {
        self.add(Range { lo, hi })
    }

    /// `c x` for a finite `c`, rounded outward.
    #[inline(always)]
    pub(crate) fn scale(self, c: f64) -> Range {
        let (a, b) = if c >= 0.0 {
            (self.lo, self.hi)
        } else {
            (self.hi, self.lo)
        };
        Range {
            lo: mul_down(c, a),
            hi: mul_up(c, b),
        }
    }

    /// `x / c` for a finite nonzero `c`, rounded outward.
    #[inline(always)]
    pub(crate) fn div_scalar(self, c: f64) -> Range {
        let (a, b) = (div_lh(self.lo, c), div_lh(self.hi, c));
        if c > 0.0 {
            Range { lo: a.0, hi: b.1 }
        } else {
            Range { lo: b.0, hi: a.1 }
        }
    }

    /// `x y`: the extremes of the four corner products, rounded outward
    /// (finite ends only; the caller handles the entire form).
    #[inline(always)]
    pub(crate) fn mul(self, o: Range) -> Range {
        let c = [
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ];
        // One step outward from the extreme rounded products covers the
        // exact ones (round-to-nearest is monotone).
        Range {
            lo: down(c[0].min(c[1]).min(c[2]).min(c[3])),
            hi: up(c[0].max(c[1]).max(c[2]).max(c[3])),
        }
    }

    /// `x^2`: `[0, max(lo^2, hi^2)]` when the range holds 0, otherwise the
    /// squares of the ends in order.
    #[inline(always)]
    pub(crate) fn sqr(self) -> Range {
        let (a, b) = (self.lo * self.lo, self.hi * self.hi);
        if self.lo >= 0.0 {
            Range {
                lo: down(a),
                hi: up(b),
            }
        } else if self.hi <= 0.0 {
            Range {
                lo: down(b),
                hi: up(a),
            }
        } else {
            Range {
                lo: 0.0,
                hi: up(a.max(b)),
            }
        }
    }

    /// `alpha x + zeta +- delta` over this range (`delta >= 0`).
    #[inline(always)]
    pub(crate) fn line(self, alpha: f64, zeta: f64, delta: f64) -> Range {
        let s = self.scale(alpha);
        Range {
            lo: sub_lo(add_lo(s.lo, zeta), delta),
            hi: add_hi(add_hi(s.hi, zeta), delta),
        }
    }

    /// `ax x + ay y + zeta +- delta` over the two ranges (`delta >= 0`).
    #[inline(always)]
    pub(crate) fn combo(self, ax: f64, y: Range, ay: f64, zeta: f64, delta: f64) -> Range {
        self.scale(ax).add(y.scale(ay)).line(1.0, zeta, delta)
    }
}

#[cfg(test)]
mod tests {
    use super::Range;

    /// Every operation's range holds the exact results at the corners and
    /// inside (f64 grid against the exact rationals would be the ideal
    /// oracle; the ends here are chosen so that products round).
    #[test]
    fn operations_hold_sampled_results() {
        let xs = [
            Range::new(-0.3, 0.7),
            Range::new(0.1, 0.2),
            Range::new(-3.0, -1.0 / 3.0),
        ];
        for &x in &xs {
            for &y in &xs {
                for i in 0..=16 {
                    for j in 0..=16 {
                        let a = x.lo + (x.hi - x.lo) * i as f64 / 16.0;
                        let b = y.lo + (y.hi - y.lo) * j as f64 / 16.0;
                        let inside = |r: Range, v: f64| r.lo <= v && v <= r.hi;
                        assert!(inside(x.add(y), a + b));
                        assert!(inside(x.mul(y), a * b));
                        assert!(inside(x.sqr(), a * a));
                        assert!(inside(x.neg(), -a));
                        assert!(inside(x.scale(-1.7), -1.7 * a));
                        assert!(inside(x.div_scalar(-3.0), a / -3.0));
                        assert!(inside(x.line(0.5, 0.25, 0.125), 0.5 * a + 0.25 + 0.1));
                        assert!(inside(x.combo(2.0, y, -1.0, 0.5, 0.0), 2.0 * a - b + 0.5));
                    }
                }
            }
        }
    }

    #[test]
    fn meet_keeps_the_common_part_and_never_empties() {
        let a = Range::new(0.0, 2.0);
        assert_eq!(a.meet(Range::new(1.0, 3.0)), Range::new(1.0, 2.0));
        assert_eq!(a.meet(Range::new(3.0, 4.0)), a);
        assert_eq!(a.hull(Range::new(3.0, 4.0)), Range::new(0.0, 4.0));
    }
}
