//! `recip sqrt inversesqrt exp ln log powf pow`: convex or concave monotone
//! functions, approximated by [`approx`](super::approx) (Chebyshev or
//! min-range), with their domains handled set-wise.
//!
//! Each curve gives rigorous point enclosures of `f` and `f'` (correctly
//! rounded operations bracketed exactly, the correctly rounded transcendental
//! values of [`crate::correct`] stepped one float outward) and the closed
//! form of the tangent point `f'(x*) = alpha`, the third point of maximal error
//! of the Chebyshev line.

use super::approx::{approximate, split, widen, Curve, Piece, Shape};
use super::eft::{div_lh, mul_lh, sqrt_lh};
use super::form::Form;
use super::form::{mul, sqr};
use super::taylor::{self, Smooth};
use crate::correct;
use crate::interval::Decoration;
use crate::round::cr_up;

/// `1/x`: convex for `x > 0`, concave for `x < 0`; `f' = -1/x^2`, so the
/// tangent point of slope `alpha < 0` is `|x*| = sqrt(-1/alpha)` (for the
/// Chebyshev slope `-1/(ab)` that is `sqrt(ab)`, the paper's `x*`).
pub(crate) struct Recip;

impl Curve for Recip {
    fn eval(&self, x: f64) -> (f64, f64) {
        div_lh(1.0, x)
    }
    fn deriv(&self, x: f64) -> (f64, f64) {
        let (l, h) = mul_lh(x, x);
        (-div_lh(1.0, l).1, -div_lh(1.0, h).0)
    }
    fn tangent(&self, alpha: f64, p: &Piece) -> f64 {
        let t = (-1.0 / alpha).sqrt();
        if p.hi <= 0.0 {
            -t
        } else {
            t
        }
    }
}

/// `sqrt(x)`: concave; `f' = 1/(2 sqrt x)` (infinite at 0), tangent point
/// `x* = 1/(4 alpha^2)`.
struct Sqrt;

impl Curve for Sqrt {
    fn eval(&self, x: f64) -> (f64, f64) {
        sqrt_lh(x)
    }
    fn deriv(&self, x: f64) -> (f64, f64) {
        let (l, h) = sqrt_lh(x);
        (div_lh(0.5, h).0, div_lh(0.5, l).1)
    }
    fn tangent(&self, alpha: f64, _: &Piece) -> f64 {
        0.25 / (alpha * alpha)
    }
}

/// `1/sqrt(x)`: convex decreasing; `f' = -x^(-3/2)/2`, tangent point
/// `x* = (-2 alpha)^(-2/3)`.
struct InvSqrt;

impl Curve for InvSqrt {
    fn eval(&self, x: f64) -> (f64, f64) {
        let (l, h) = sqrt_lh(x);
        (div_lh(1.0, h).0, div_lh(1.0, l).1)
    }
    fn deriv(&self, x: f64) -> (f64, f64) {
        let (l, h) = self.eval(x);
        // f' = -(1/sqrt x) / (2x).
        let two_x = 2.0 * x;
        (-div_lh(h, two_x).1, -div_lh(l, two_x).0)
    }
    fn tangent(&self, alpha: f64, _: &Piece) -> f64 {
        (-2.0 * alpha).powf(-2.0 / 3.0)
    }
}

/// `exp(x)`: convex increasing; `f' = f`, tangent point `x* = ln(alpha)`.
struct Exp;

impl Curve for Exp {
    fn eval(&self, x: f64) -> (f64, f64) {
        if x == 0.0 {
            return (1.0, 1.0);
        }
        let (l, h) = widen(correct::exp(x));
        (l.max(0.0), h)
    }
    fn deriv(&self, x: f64) -> (f64, f64) {
        self.eval(x)
    }
    fn tangent(&self, alpha: f64, _: &Piece) -> f64 {
        alpha.ln()
    }
}

/// `k ln(x)` for an enclosure `[k_lo, k_hi]` of a constant `k` (1 for `ln`,
/// `1/ln(base)` for `log`): concave if `k > 0`, convex if `k < 0`;
/// `f' = k/x`, tangent point `x* = k/alpha`.
struct Log {
    k: (f64, f64),
}

impl Log {
    fn times_k(&self, v: (f64, f64)) -> (f64, f64) {
        if self.k == (1.0, 1.0) {
            return v;
        }
        let c = [
            mul_lh(v.0, self.k.0),
            mul_lh(v.0, self.k.1),
            mul_lh(v.1, self.k.0),
            mul_lh(v.1, self.k.1),
        ];
        (
            c.iter().map(|p| p.0).fold(f64::INFINITY, f64::min),
            c.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max),
        )
    }
}

impl Curve for Log {
    fn eval(&self, x: f64) -> (f64, f64) {
        if x == 1.0 {
            return (0.0, 0.0);
        }
        self.times_k(widen(correct::ln(x)))
    }
    fn deriv(&self, x: f64) -> (f64, f64) {
        self.times_k(div_lh(1.0, x))
    }
    fn tangent(&self, alpha: f64, _: &Piece) -> f64 {
        (0.5 * self.k.0 + 0.5 * self.k.1) / alpha
    }
}

/// `x^p` for a constant `p` (not 0 or 1): `f' = p x^(p-1)`, tangent point
/// `|x*| = |alpha/p|^(1/(p-1))`; its sign is that of `alpha/p` when `p - 1` is
/// an odd integer (then `x^(p-1)` has the sign of `x`), else the piece's side.
struct Pow {
    p: f64,
    /// `x^p >= 0` wherever this curve is used (an even integer, or `x >= 0`).
    nonneg: bool,
}

impl Curve for Pow {
    fn eval(&self, x: f64) -> (f64, f64) {
        if x == 0.0 && self.p > 0.0 {
            return (0.0, 0.0);
        }
        if x == 1.0 {
            return (1.0, 1.0);
        }
        let (l, h) = widen(correct::pow(x, self.p));
        (if self.nonneg { l.max(0.0) } else { l }, h)
    }
    fn deriv(&self, x: f64) -> (f64, f64) {
        let q = self.p - 1.0;
        let v = if q == 0.0 {
            (1.0, 1.0)
        } else if x == 0.0 && q > 0.0 {
            (0.0, 0.0)
        } else {
            widen(correct::pow(x, q))
        };
        let (a, b) = (mul_lh(self.p, v.0), mul_lh(self.p, v.1));
        (a.0.min(b.0), a.1.max(b.1))
    }
    fn tangent(&self, alpha: f64, piece: &Piece) -> f64 {
        let q = self.p - 1.0;
        let t = (alpha / self.p).abs().powf(1.0 / q);
        let odd_q = q.fract() == 0.0 && (q / 2.0).fract() != 0.0;
        let negative = if odd_q {
            (alpha / self.p) < 0.0
        } else {
            piece.hi <= 0.0
        };
        if negative {
            -t
        } else {
            t
        }
    }
}

/// One monotone piece `[a, b]` of `curve` with the given shape.
fn one_piece<F: Form>(
    x: &F,
    curve: &impl Curve,
    a: f64,
    b: f64,
    shape: Shape,
    dec: Decoration,
) -> F {
    let pieces = [Piece::new(curve, a, b, shape)];
    approximate(x, curve, &pieces, None, dec)
}

/// `1/x`. Entire (decorated `OutsideDomain`) over a range holding 0.
pub(crate) fn recip<F: Form>(x: &F) -> F {
    if x.is_entire() {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let (a, b) = x.lo_hi();
    if a > 0.0 {
        one_piece(x, &Recip, a, b, Shape::Convex, x.dec())
    } else if b < 0.0 {
        one_piece(x, &Recip, a, b, Shape::Concave, x.dec())
    } else {
        F::entire_with(Decoration::OutsideDomain)
    }
}

/// `sqrt(x)` over the part of `x` at or above 0.
pub(crate) fn sqrt<F: Form>(x: &F) -> F {
    taylor::smooth(x, Smooth::Sqrt).unwrap_or_else(|| sqrt_by_pieces(x))
}

/// [`sqrt`] by the pieces of `approx.rs` (any range).
pub(crate) fn sqrt_by_pieces<F: Form>(x: &F) -> F {
    if x.is_entire() {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let (a, b) = x.lo_hi();
    if b < 0.0 {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let dec = if a < 0.0 {
        Decoration::OutsideDomain
    } else {
        x.dec()
    };
    let a = a.max(0.0);
    if b == 0.0 {
        return F::constant(0.0).with_decoration(dec);
    }
    one_piece(x, &Sqrt, a, b, Shape::Concave, dec)
}

/// `1/sqrt(x)`; entire (decorated) when the range reaches 0.
pub(crate) fn inversesqrt<F: Form>(x: &F) -> F {
    taylor::smooth(x, Smooth::InverseSqrt).unwrap_or_else(|| inversesqrt_by_pieces(x))
}

/// [`inversesqrt`] by the pieces of `approx.rs` (any range).
pub(crate) fn inversesqrt_by_pieces<F: Form>(x: &F) -> F {
    if x.is_entire() {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let (a, b) = x.lo_hi();
    if a <= 0.0 {
        return F::entire_with(Decoration::OutsideDomain);
    }
    one_piece(x, &InvSqrt, a, b, Shape::Convex, x.dec())
}

/// `exp(x)`; entire when the result overflows.
pub(crate) fn exp<F: Form>(x: &F) -> F {
    taylor::smooth(x, Smooth::Exp).unwrap_or_else(|| exp_by_pieces(x))
}

/// [`exp`] by the pieces of `approx.rs` (any range).
pub(crate) fn exp_by_pieces<F: Form>(x: &F) -> F {
    if x.is_entire() {
        return x.clone();
    }
    let (a, b) = x.lo_hi();
    one_piece(x, &Exp, a, b, Shape::Convex, x.dec())
}

/// `k ln(x)` over `x > 0`; entire (decorated) when the range reaches 0.
fn log_k<F: Form>(x: &F, k: (f64, f64)) -> F {
    if x.is_entire() {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let (a, b) = x.lo_hi();
    if a <= 0.0 {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let shape = if k.0 > 0.0 {
        Shape::Concave
    } else {
        Shape::Convex
    };
    one_piece(x, &Log { k }, a, b, shape, x.dec())
}

/// `ln(x)`.
pub(crate) fn ln<F: Form>(x: &F) -> F {
    taylor::smooth(x, Smooth::Ln).unwrap_or_else(|| ln_by_pieces(x))
}

/// [`ln`] by the pieces of `approx.rs` (any range).
pub(crate) fn ln_by_pieces<F: Form>(x: &F) -> F {
    log_k(x, (1.0, 1.0))
}

/// `ln(x) / ln(base)`; a base that is not positive, finite and different
/// from 1 gives the entire form, decorated.
pub(crate) fn log<F: Form>(x: &F, base: f64) -> F {
    if !(base > 0.0 && base.is_finite() && base != 1.0) {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let (l, h) = widen(correct::ln(base));
    if l <= 0.0 && h >= 0.0 {
        return F::entire_with(Decoration::OutsideDomain);
    }
    // 1/t is decreasing on each side of 0, so 1/ln(base) is in [1/h, 1/l].
    log_k(x, (div_lh(1.0, h).0, div_lh(1.0, l).1))
}

/// `x^p` for a constant exponent. Integer exponents accept negative bases
/// (a negative integer exponent is entire, decorated, over a range holding 0);
/// other exponents use the part of the range at or above 0 (above 0 for
/// `p < 0`). `p = 0` gives 1 everywhere.
pub(crate) fn powf<F: Form>(x: &F, p: f64) -> F {
    if p.is_nan() || p.is_infinite() {
        return F::entire_with(Decoration::OutsideDomain);
    }
    if p == 0.0 {
        return F::constant(1.0).with_decoration(x.dec());
    }
    if p == 1.0 {
        return x.clone();
    }
    if p == 2.0 {
        return sqr(x);
    }
    if p == 0.5 {
        return sqrt(x);
    }
    if p == -1.0 {
        return recip(x);
    }
    if p == -0.5 {
        return inversesqrt(x);
    }
    // Every f64 of magnitude at least 2^53 is an even integer (as Interval's
    // powi and IEEE pow treat it): `(-1)^1e30` is 1, not outside the domain.
    let integer = p.fract() == 0.0;
    if x.is_entire() {
        let dec = if integer && p > 0.0 {
            x.dec()
        } else {
            Decoration::OutsideDomain
        };
        return F::entire_with(dec);
    }
    // A range small relative to its middle (so positive): the Taylor line.
    taylor::pow(x, p).unwrap_or_else(|| powf_by_pieces(x, p))
}

/// `x^p` by pieces, for a finite `p` other than the cases `powf` maps to
/// other functions, and `x` not entire (the Taylor line's reference in its
/// tests).
pub(crate) fn powf_by_pieces<F: Form>(x: &F, p: f64) -> F {
    let integer = p.fract() == 0.0;
    let (a, b) = x.lo_hi();
    if integer {
        let even = (p / 2.0).fract() == 0.0;
        let curve = Pow { p, nonneg: even };
        if p > 0.0 {
            if even && a < 0.0 && b > 0.0 {
                // Convex, not monotone: the range is [0, max of the ends].
                let pieces = [Piece::new(&curve, a, b, Shape::Convex)];
                let top = curve.eval(a).1.max(curve.eval(b).1);
                return approximate(x, &curve, &pieces, Some((0.0, top)), x.dec());
            }
            if even || a >= 0.0 {
                let shape = if even || a >= 0.0 {
                    Shape::Convex
                } else {
                    Shape::Concave
                };
                return one_piece(x, &curve, a, b, shape, x.dec());
            }
            if b <= 0.0 {
                return one_piece(x, &curve, a, b, Shape::Concave, x.dec());
            }
            // Odd power across 0: concave below, convex above, increasing.
            let pieces = split(&curve, a, b, Shape::Concave, &[(0.0, 0.0)]);
            return approximate(x, &curve, &pieces, None, x.dec());
        }
        if a <= 0.0 && b >= 0.0 {
            return F::entire_with(Decoration::OutsideDomain);
        }
        // x^-n: convex for x > 0; for x < 0 convex if n is even, concave if odd.
        let shape = if a > 0.0 || even {
            Shape::Convex
        } else {
            Shape::Concave
        };
        return one_piece(x, &curve, a, b, shape, x.dec());
    }
    if b < 0.0 {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let dec = if a < 0.0 {
        Decoration::OutsideDomain
    } else {
        x.dec()
    };
    let a = a.max(0.0);
    if p < 0.0 && a == 0.0 {
        return F::entire_with(Decoration::OutsideDomain);
    }
    if b == 0.0 {
        return F::constant(0.0).with_decoration(dec);
    }
    let shape = if (0.0..=1.0).contains(&p) {
        Shape::Concave
    } else {
        Shape::Convex
    };
    one_piece(x, &Pow { p, nonneg: true }, a, b, shape, dec)
}

/// `x^e` for a varying exponent: `exp(e ln x)` where `x > 0`; where the base
/// reaches 0 (allowed with `e > 0`), the range `[0, max]` of the corners; a
/// base below 0 is outside the domain.
pub(crate) fn pow<F: Form>(x: &F, e: &F) -> F {
    let dec = x.dec().combine(e.dec());
    if !e.is_entire() && e.is_point() {
        let r = powf(x, e.center());
        // powf's integer exponents accept negative bases (the enclosure holds
        // the IEEE value), but pow's domain is x > 0 (x = 0 with e > 0, any x
        // with e = 0): a base reaching below 0 is decorated, as Interval::pow does.
        let below = if e.center() != 0.0 && x.lo_hi().0 < 0.0 {
            Decoration::OutsideDomain
        } else {
            Decoration::Defined
        };
        let d = dec.combine(r.dec()).combine(below);
        return r.with_decoration(d);
    }
    if x.is_entire() || e.is_entire() {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let (a, b) = x.lo_hi();
    if a > 0.0 {
        let r = exp(&mul(e, &ln(x)));
        let d = dec.combine(r.dec());
        return r.with_decoration(d);
    }
    if b < 0.0 {
        return F::entire_with(Decoration::OutsideDomain);
    }
    let dec = if a < 0.0 {
        Decoration::OutsideDomain
    } else {
        dec
    };
    let (el, eh) = e.lo_hi();
    if el <= 0.0 {
        return F::entire_with(Decoration::OutsideDomain);
    }
    if b == 0.0 {
        return F::constant(0.0).with_decoration(dec);
    }
    // x in [0, b], e in [el, eh] > 0: x^e is increasing in x, and in e it
    // increases for x > 1 and decreases for x < 1: the max is at b.
    let top = if b >= 1.0 {
        cr_up(correct::pow(b, eh))
    } else {
        cr_up(correct::pow(b, el))
    };
    F::from_bounds(0.0, top, dec)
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

    #[test]
    fn recip_contains_samples() {
        each_range(|x| check_unary(x, &recip(x), |t| 1.0 / t, 0));
        let mut rng = Rng::new(11);
        each_range(|x| validate(&[x], &recip(x), |v| 1.0 / v[0], &mut rng, 1e-9));
    }

    #[test]
    fn recip_matches_the_paper_on_half_to_two() {
        let x = Affine::from_range(0.5, 2.0);
        let r = recip(&x);
        // x = 1.25 + 0.75 e1; 1/x ~ -x + 2.25 +- 0.25 = 1 - 0.75 e1 +- 0.25.
        assert_eq!(r.len(), 2);
        assert!((r.center() - 1.0).abs() < 1e-15, "{r:?}");
        assert_eq!(r.terms()[0].1, -0.75);
        assert!(
            r.terms()[1].1 >= 0.25 && r.terms()[1].1 < 0.25 + 1e-15,
            "{r:?}"
        );
        // So x * (1/x) stays close to 1, far tighter than [0.5, 2] * [0.5, 2].
        let one = mul(&x, &r);
        // [0, 1.9375]: x0 y0 = 1.25, the e1 terms nearly cancel (-0.1875),
        // and the diagonal -0.5625 e1^2 shifts the centre down.
        assert!(one.bounds().width() < 1.95, "{:?}", one.bounds());
    }

    #[test]
    fn recip_domain() {
        assert!(recip(&Affine::from_range(-1.0, 1.0)).is_entire());
        assert_eq!(
            recip(&Affine::from_range(0.0, 1.0)).decoration(),
            Decoration::OutsideDomain
        );
        assert!(recip(&Affine::constant(0.0)).is_entire());
        // 1/x near a pole stays positive (min-range).
        let r = recip(&Affine::from_range(1e-6, 1.0));
        assert!(r.bounds().lo() > 0.0, "{:?}", r.bounds());
        // Overflow.
        assert!(recip(&Affine::from_range(1e-320, 1e-310)).is_entire());
    }

    #[test]
    fn sqrt_contains_samples_and_decorates() {
        each_range(|x| check_unary(x, &sqrt(x), f64::sqrt, 0));
        let mut rng = Rng::new(12);
        each_range(|x| validate(&[x], &sqrt(x), |v| v[0].sqrt(), &mut rng, 1e-9));
        let s = sqrt(&Affine::from_range(-1.0, 4.0));
        assert_eq!(s.decoration(), Decoration::OutsideDomain);
        assert!(s.bounds().hi() >= 2.0 && s.bounds().lo() <= 0.0);
        assert!(sqrt(&Affine::from_range(-2.0, -1.0)).is_entire());
        let z = sqrt(&Affine::from_range(0.0, 0.0));
        assert!({
            let b = z.bounds();
            b.lo() == b.hi()
        });
        assert_eq!(
            sqrt(&Affine::from_range(0.0, 4.0)).decoration(),
            Decoration::Defined
        );
    }

    #[test]
    fn inversesqrt_contains_samples() {
        each_range(|x| check_unary(x, &inversesqrt(x), |t| 1.0 / t.sqrt(), 2));
        assert!(inversesqrt(&Affine::from_range(0.0, 1.0)).is_entire());
    }

    #[test]
    fn exp_contains_samples() {
        each_range(|x| check_unary(x, &exp(x), f64::exp, 0));
        let mut rng = Rng::new(13);
        each_range(|x| validate(&[x], &exp(x), |v| v[0].exp(), &mut rng, 1e-9));
        assert!(exp(&Affine::from_range(700.0, 710.0)).is_entire());
        // Underflow: the range is below 1e-304; only the rounding floors reach below 0.
        let tiny = exp(&Affine::from_range(-750.0, -700.0)).bounds();
        assert!(tiny.lo() >= -1e-300 && tiny.hi() < 1e-303, "{tiny:?}");
    }

    #[test]
    fn ln_and_log_contain_samples() {
        each_range(|x| check_unary(x, &ln(x), f64::ln, 0));
        each_range(|x| check_unary(x, &log(x, 10.0), |t| t.ln() / 10f64.ln(), 3));
        each_range(|x| check_unary(x, &log(x, 0.5), |t| t.ln() / 0.5f64.ln(), 3));
        let mut rng = Rng::new(14);
        each_range(|x| validate(&[x], &ln(x), |v| v[0].ln(), &mut rng, 1e-9));
        assert!(ln(&Affine::from_range(0.0, 1.0)).is_entire());
        assert!(log(&Affine::from_range(1.0, 2.0), 1.0).is_entire());
        assert!(log(&Affine::from_range(1.0, 2.0), -2.0).is_entire());
    }

    #[test]
    fn powf_contains_samples() {
        for p in [
            3.0, 4.0, 5.0, 10.0, -2.0, -3.0, 0.3, 1.5, 2.5, -0.7, 7.0, 2.0, 0.5, -1.0, -0.5, 0.0,
            1.0,
        ] {
            each_range(|x| {
                check_unary(
                    x,
                    &powf(x, p),
                    |t| t.powf(p),
                    if p.fract() == 0.0 { 0 } else { 2 },
                )
            });
            let mut rng = Rng::new(15);
            each_range(|x| validate(&[x], &powf(x, p), |v| v[0].powf(p), &mut rng, 1e-9));
        }
        let c = powf(&Affine::from_range(-2.0, 3.0), 3.0);
        assert!(c.bounds().lo() <= -8.0 && c.bounds().hi() >= 27.0);
        assert_eq!(
            powf(&Affine::from_range(-2.0, 3.0), 0.5).decoration(),
            Decoration::OutsideDomain
        );
        assert!(powf(&Affine::from_range(-2.0, 3.0), -2.0).is_entire());
    }

    #[test]
    fn pow_contains_samples() {
        let bases = [
            (0.5, 2.0),
            (0.0, 1.0),
            (1.0, 3.0),
            (-1.0, 1.0),
            (0.1, 0.2),
            (2.0, 2.0),
            (0.0, 0.0),
        ];
        let exps = [
            (1.0, 2.0),
            (-1.0, 1.0),
            (0.5, 0.75),
            (2.0, 2.0),
            (-3.0, -2.0),
            (0.1, 10.0),
        ];
        let mut rng = Rng::new(16);
        for &(a, b) in &bases {
            for &(c, d) in &exps {
                let x = Affine::from_range(a, b);
                let e = Affine::from_range(c, d);
                let z = pow(&x, &e);
                // Varying exponents: the domain is x > 0, and x = 0 with e > 0.
                let reference = |s: f64, t: f64| {
                    if s < 0.0 || (s == 0.0 && t <= 0.0) {
                        f64::NAN
                    } else {
                        s.powf(t)
                    }
                };
                check_binary(&x, &e, &z, reference, 2);
                validate(&[&x, &e], &z, |v| reference(v[0], v[1]), &mut rng, 1e-9);
            }
        }
        assert!(pow(
            &Affine::from_range(0.0, 1.0),
            &Affine::from_range(-1.0, 1.0)
        )
        .is_entire());
    }

    #[test]
    fn more_validation() {
        let mut rng = Rng::new(17);
        each_range(|x| {
            validate(&[x], &sqr(x), |v| v[0] * v[0], &mut rng, 1e-9);
            validate(&[x], &inversesqrt(x), |v| 1.0 / v[0].sqrt(), &mut rng, 1e-9);
            validate(&[x], &log(x, 10.0), |v| v[0].log10(), &mut rng, 1e-9);
        });
    }

    #[test]
    fn decorations_propagate() {
        let s = sqrt(&Affine::from_range(-1.0, 1.0));
        let t = super::super::arith::add(&s, &Affine::from_range(0.0, 1.0));
        assert_eq!(t.decoration(), Decoration::OutsideDomain);
        assert_eq!(exp(&t).decoration(), Decoration::OutsideDomain);
        assert_eq!(
            exp(&Affine::from_range(0.0, 1.0)).decoration(),
            Decoration::Defined
        );
        // Entire propagates.
        let e = recip(&Affine::from_range(-1.0, 1.0));
        assert!(super::super::arith::add(&e, &Affine::constant(1.0)).is_entire());
        assert!(exp(&e).is_entire() && sqrt(&e).is_entire() && mul(&e, &e).is_entire());
    }

    #[test]
    fn min_range_for_wide_recip_and_sqrt() {
        // Chebyshev of 1/x on [0.1, 10] would give [-8, 10]; min-range gives [0.1, 10].
        let r = recip(&Affine::from_range(0.1, 10.0));
        assert!(
            r.bounds().lo() > 0.0999 && r.bounds().hi() < 10.0001,
            "{:?}",
            r.bounds()
        );
        let s = sqrt(&Affine::from_range(0.0, 1.0));
        assert!(s.bounds().hi() <= 1.25 + 1e-12, "{:?}", s.bounds());
    }
}
