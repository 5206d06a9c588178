//! Texel-sized ranges: `sin` and `cos` by a second-order Taylor bound instead of
//! the convex/concave pieces of `approx.rs`.
//!
//! With `m` the middle of the range and `r` its radius, for every `x` in it
//! `f(x) = f(m) + f'(m) (x - m) + f''(xi) (x - m)^2 / 2` with `xi` in the range.
//! For `sin` and `cos`, `f'' = -f` and `f` is 1-Lipschitz, so
//! `f''(xi)` lies in `-(f(m) +- r)`. The line `alpha x + zeta` with the slope
//! `alpha = f'(m)` (rounded) then misses `f` by
//! `g(x) = f(m) - alpha m + (f'(m) - alpha)(x - m) + f''(xi)(x - m)^2 / 2`,
//! enclosed in outward-rounded interval arithmetic; `zeta` is its middle and
//! `delta` its radius. Where `f''` keeps its sign over the range (all but the
//! ranges that hold a zero of `f`) the quadratic term spans `[0, |f''| r^2 / 2]`,
//! so the error is `|f''| r^2 / 4` either side: the minimax line's, at a
//! fraction of the cost (two correctly rounded values and a dozen roundings,
//! against the pieces' tangent points and extremum tests).

use super::approx::widen;
use super::form::Form;
use crate::correct;
use crate::round::{add_down, add_up, mul_down, mul_up, sub_down, sub_up};

/// Ranges of at most this radius take the Taylor path: the dropped third-order
/// slack (`r^3` against the error's `r^2 / 4`) stays below 1 %.
pub(crate) const SMALL: f64 = 1.0 / 128.0;

/// An outward-rounded interval, for the error terms.
#[derive(Clone, Copy, Debug)]
struct Iv {
    lo: f64,
    hi: f64,
}

impl Iv {
    fn new((lo, hi): (f64, f64)) -> Iv {
        Iv { lo, hi }
    }
    fn point(x: f64) -> Iv {
        Iv { lo: x, hi: x }
    }
    fn add(self, o: Iv) -> Iv {
        Iv {
            lo: add_down(self.lo, o.lo),
            hi: add_up(self.hi, o.hi),
        }
    }
    fn sub(self, o: Iv) -> Iv {
        Iv {
            lo: sub_down(self.lo, o.hi),
            hi: sub_up(self.hi, o.lo),
        }
    }
    fn mul(self, o: Iv) -> Iv {
        let lo = [
            mul_down(self.lo, o.lo),
            mul_down(self.lo, o.hi),
            mul_down(self.hi, o.lo),
            mul_down(self.hi, o.hi),
        ];
        let hi = [
            mul_up(self.lo, o.lo),
            mul_up(self.lo, o.hi),
            mul_up(self.hi, o.lo),
            mul_up(self.hi, o.hi),
        ];
        Iv {
            lo: lo.into_iter().fold(f64::INFINITY, f64::min),
            hi: hi.into_iter().fold(f64::NEG_INFINITY, f64::max),
        }
    }
    fn neg(self) -> Iv {
        Iv {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

/// `sin(x)` (`cos = false`) or `cos(x)` when `x`'s range has radius at most
/// [`SMALL`] (the module docs); `None` otherwise, and for the entire form or a
/// constant (the caller's own cases).
pub(crate) fn sinusoid<F: Form>(x: &F, cos: bool) -> Option<F> {
    if x.is_entire() || x.is_point() {
        return None;
    }
    let (a, b) = x.lo_hi();
    let (alpha, zeta, delta) = sinusoid_line(a, b, cos)?;
    Some(F::affine_approx(x, alpha, zeta, delta, x.dec()))
}

/// `(alpha, zeta, delta)` with `|f(t) - alpha t - zeta| <= delta` for every `t`
/// in `[a, b]`, `f` = `sin` or `cos`, when `[a, b]` is small enough.
fn sinusoid_line(a: f64, b: f64, cos: bool) -> Option<(f64, f64, f64)> {
    let m = 0.5 * a + 0.5 * b;
    let r = sub_up(b, m).max(sub_up(m, a));
    if r > SMALL || r.is_nan() || !m.is_finite() {
        return None;
    }
    let (s, c) = (
        Iv::new(widen(correct::sin(m))),
        Iv::new(widen(correct::cos(m))),
    );
    let (f, d1) = if cos { (c, s.neg()) } else { (s, c) };
    let alpha = 0.5 * d1.lo + 0.5 * d1.hi;
    // f'' over the range: -(f(m) +- r), within [-1, 1].
    let f_range = Iv {
        lo: sub_down(f.lo, r).max(-1.0),
        hi: add_up(f.hi, r).min(1.0),
    };
    let half_sq = Iv {
        lo: 0.0,
        hi: 0.5 * mul_up(r, r),
    };
    let g = f
        .sub(Iv::point(alpha).mul(Iv::point(m)))
        .add(d1.sub(Iv::point(alpha)).mul(Iv { lo: -r, hi: r }))
        .add(f_range.neg().mul(half_sq));
    if !(g.lo.is_finite() && g.hi.is_finite()) {
        return None;
    }
    let zeta = 0.5 * g.lo + 0.5 * g.hi;
    let delta = sub_up(g.hi, zeta).max(sub_up(zeta, g.lo));
    Some((alpha, zeta, delta))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Affine;

    /// The Taylor line against the pieces' minimax line on texel-sized ranges
    /// over several periods: never more than 1 % wider, and it holds the exact
    /// values at dense points (`|f(t) - alpha t - zeta| <= delta`).
    #[test]
    fn as_tight_as_the_pieces_and_sound() {
        let mut worst: f64 = 0.0;
        for k in 0..4000 {
            let m = -20.0 + 40.0 * (k as f64 * 0.618_033_988_75).fract();
            let r = SMALL * ((k % 7) as f64 + 0.5) / 7.5;
            let x = Affine::from_range(m - r, m + r);
            for cos in [false, true] {
                let fast = sinusoid(&x, cos).expect("a small range");
                let slow = if cos {
                    super::super::trig::cos_by_pieces(&x)
                } else {
                    super::super::trig::sin_by_pieces(&x)
                };
                let (wf, ws) = (fast.bounds().width(), slow.bounds().width());
                worst = worst.max(wf / ws);
                assert!(
                    wf <= 1.01 * ws + 1e-15,
                    "{m} +- {r} cos={cos}: {wf} vs {ws}"
                );
                let (alpha, zeta, delta) = sinusoid_line(m - r, m + r, cos).unwrap();
                for j in 0..=32 {
                    let t = m - r + 2.0 * r * j as f64 / 32.0;
                    let exact = if cos {
                        correct::cos(t)
                    } else {
                        correct::sin(t)
                    };
                    // The exact value is within half an ulp of `exact`; the line's
                    // own evaluation here rounds twice.
                    let err = (exact - (alpha * t + zeta)).abs();
                    assert!(err <= delta + 4e-16, "{m} +- {r}: {err} > {delta}");
                }
            }
        }
        eprintln!("Taylor / pieces width, worst: {worst:.5}");
    }

    #[test]
    fn large_or_special_ranges_take_the_pieces() {
        assert!(sinusoid(&Affine::from_range(0.0, 0.1), false).is_none());
        assert!(sinusoid(&Affine::entire(), true).is_none());
        assert!(sinusoid(&Affine::constant(0.3), true).is_none());
    }
}
