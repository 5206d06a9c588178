//! Affine operations (exact in the algebra, rounded rigorously) and the product.
//!
//! Every kernel here computes each coefficient once in round-to-nearest and
//! records its rounding error in an [`ErrAcc`]: sums exactly through TwoSum,
//! products by `u |p|` plus the underflow floor (an FMA would give the exact
//! error, but without a hardware FMA in the baseline target it costs a libm
//! call per coefficient). The accumulated bound becomes the coefficient of one
//! fresh symbol, and no symbol is added when the operation was exact (`x - x`,
//! `x + y` over distinct symbols with an exact centre sum, scaling by 2).
//!
//! # Multiplication: which error estimate
//! Writing `x = x0 + X`, `y = y0 + Y` with `X = sum xi ei`, `Y = sum yi ei`:
//! `x y = x0 y0 + x0 Y + y0 X + X Y`, and only the quadratic `Q = X Y` is not
//! affine. The paper (after de Figueiredo and Stolfi) bounds `|Q| <= u v` with
//! `u = sum |xi|`, `v = sum |yi|`: [`Affine::mul_trivial`]. Splitting `Q` into
//! its diagonal `sum xi yi ei^2` (each `ei^2` in `[0, 1]`) and the rest
//! (bounded by `u v - sum |xi yi|`) gives, with `P` / `N` the sums of the
//! positive / negative diagonal products,
//! `Q in [-(u v - P), u v - N]`: a centre shift of `(P - N)/2` and a radius of
//! `u v - (P + N)/2`, never above `u v`, and equal to it when the factors share
//! no symbol. For `x * x` with one symbol it is the exact `[0, x1^2]`.
//! Measured (test `better_product_is_never_wider`: 2000 random products of
//! forms built from a pool of 6 symbols, a quarter of them squares): the
//! better estimate is never wider; its result radius is 0.961 of the trivial
//! one on average and 0.52 at best (on squares); the extra cost is one product
//! per shared symbol. It is the one the `*` operator uses.

use core::cell::Cell;

use super::eft::{down, mul_down, mul_up, sub_hi, two_sum, up};
use super::range::Range;
use super::terms::{is_pow2, map_finish, merge_finish, scale_pow2, underflow_floor, ErrAcc};
use super::Affine;
use crate::interval::Decoration;
use crate::round::UNIT_ROUNDOFF;

/// `-x`: exact.
fn neg_form(x: &Affine) -> Affine {
    if x.entire {
        return x.clone();
    }
    let mut out = x.clone();
    out.x0 = -out.x0;
    for t in out.terms.iter_mut() {
        t.1 = -t.1;
    }
    out
}

/// `x + y`.
fn add_form(x: &Affine, y: &Affine) -> Affine {
    let dec = x.dec.combine(y.dec);
    if x.entire || y.entire {
        return Affine::entire_with(dec);
    }
    merge_finish(
        &x.terms,
        &y.terms,
        dec,
        ErrAcc::default(),
        |a, _| a,
        |b, _| b,
        |a, b, acc| {
            let (s, e) = two_sum(a, b);
            acc.exact(e);
            s
        },
        |acc| {
            let (s, e) = two_sum(x.x0, y.x0);
            acc.exact(e);
            s
        },
    )
}

/// `x - y`.
fn sub_form(x: &Affine, y: &Affine) -> Affine {
    let dec = x.dec.combine(y.dec);
    if x.entire || y.entire {
        return Affine::entire_with(dec);
    }
    merge_finish(
        &x.terms,
        &y.terms,
        dec,
        ErrAcc::default(),
        |a, _| a,
        |b, _| -b,
        |a, b, acc| {
            let (s, e) = two_sum(a, -b);
            acc.exact(e);
            s
        },
        |acc| {
            let (s, e) = two_sum(x.x0, -y.x0);
            acc.exact(e);
            s
        },
    )
}

/// `x + c` for a real constant `c` (non-finite: entire, `OutsideDomain`).
fn shift_form(x: &Affine, c: f64) -> Affine {
    if !c.is_finite() {
        return Affine::entire_with(Decoration::OutsideDomain);
    }
    if x.entire {
        return x.clone();
    }
    let (s, e) = two_sum(x.x0, c);
    if e == 0.0 && s.is_finite() {
        let mut out = x.clone();
        out.x0 = s;
        return out;
    }
    let mut acc = ErrAcc::default();
    acc.exact(e);
    map_finish(&x.terms, x.dec, acc, |a, _| a, |_| s)
}

/// `x + [lo, hi]`: adds a constant known only as an enclosure (`pi/2`, ...).
fn shift_interval_form(x: &Affine, lo: f64, hi: f64) -> Affine {
    if x.entire {
        return x.clone();
    }
    let mid = 0.5 * lo + 0.5 * hi;
    let rad = sub_hi(hi, mid).max(sub_hi(mid, lo));
    let mut acc = ErrAcc::default();
    acc.bound(rad);
    map_finish(
        &x.terms,
        x.dec,
        acc,
        |a, _| a,
        |acc| {
            let (s, e) = two_sum(x.x0, mid);
            acc.exact(e);
            s
        },
    )
}

/// `c * x` for a real constant `c` (non-finite: entire, `OutsideDomain`).
fn scale_form(x: &Affine, c: f64) -> Affine {
    if !c.is_finite() {
        return Affine::entire_with(Decoration::OutsideDomain);
    }
    if c == 0.0 {
        // Zero times any real is zero, the entire form included (as Interval's
        // `[0, 0] * entire = [0, 0]`).
        return Affine::constant(0.0).with_decoration(x.dec);
    }
    if x.entire {
        return x.clone();
    }
    if c == 1.0 {
        return x.clone();
    }
    if c == -1.0 {
        return neg(x);
    }
    if is_pow2(c) {
        map_finish(
            &x.terms,
            x.dec,
            ErrAcc::default(),
            |a, acc| scale_pow2(c, a, acc),
            |acc| scale_pow2(c, x.x0, acc),
        )
    } else {
        map_finish(
            &x.terms,
            x.dec,
            ErrAcc::default(),
            |a, acc| {
                let p = c * a;
                acc.rounded(p);
                p
            },
            |acc| {
                let p = c * x.x0;
                acc.rounded(p);
                p
            },
        )
    }
}

/// `x / c` for a real constant `c` (`c = 0` or non-finite: entire, `OutsideDomain`).
fn div_scalar_form(x: &Affine, c: f64) -> Affine {
    if !c.is_finite() || c == 0.0 {
        return Affine::entire_with(Decoration::OutsideDomain.combine(x.dec));
    }
    if is_pow2(c) {
        // 1/c is exact for a power of two whose reciprocal is normal.
        let r = 1.0 / c;
        if is_pow2(r) {
            return scale(x, r);
        }
    }
    if x.entire {
        return x.clone();
    }
    map_finish(
        &x.terms,
        x.dec,
        ErrAcc::default(),
        |a, acc| {
            let q = a / c;
            acc.rounded(q);
            q
        },
        |acc| {
            let q = x.x0 / c;
            acc.rounded(q);
            q
        },
    )
}

/// `x * y` with the better quadratic-term estimate (see the module docs).
fn mul_form(x: &Affine, y: &Affine) -> Affine {
    mul_impl::<true>(x, y)
}

/// `x * y` with the paper's estimate `|X Y| <= u v`.
fn mul_trivial_form(x: &Affine, y: &Affine) -> Affine {
    mul_impl::<false>(x, y)
}

/// A lower bound of the exact `P = sum_i |a_i b_i|` from its round-to-nearest
/// evaluation `p` over `n` products: each product is `|a_i b_i| (1 + d) + t`
/// with `|d| <= u`, `|t| <= eta / 2` (`eta` the smallest subnormal), and the
/// recursive sum of non-negative terms adds at most `n - 1` more factors
/// `(1 + d)`, so `p <= (P + n eta / 2) (1 + u)^n` and
/// `P >= p (1 - n u) - n eta / 2 >= p (1 - (2n + 2) u) - n eta`. The factor
/// `1 - k 2^-53` (`k` even, below 2^52) is exact, and both remaining
/// operations are rounded down. Clamped at 0.
#[inline]
fn sum_lower_bound(p: f64, n: usize) -> f64 {
    if p == 0.0 {
        return 0.0;
    }
    let k = (2 * n + 2) as f64;
    let f = 1.0 - k * UNIT_ROUNDOFF;
    down(mul_down(p, f) - underflow_floor(n as u64)).max(0.0)
}

fn mul_impl<const BETTER: bool>(x: &Affine, y: &Affine) -> Affine {
    let dec = x.dec.combine(y.dec);
    if x.entire || y.entire {
        // An exact zero factor: zero times any real is zero (as Interval's
        // `[0, 0] * entire = [0, 0]`); otherwise anything.
        let zero = |a: &Affine| !a.entire && a.terms.is_empty() && a.x0 == 0.0;
        if zero(x) || zero(y) {
            return Affine::constant(0.0).with_decoration(dec);
        }
        return Affine::entire_with(dec);
    }
    if y.terms.is_empty() {
        return scale(x, y.x0).with_decoration(dec);
    }
    if x.terms.is_empty() {
        return scale(y, x.x0).with_decoration(dec);
    }
    let (x0, y0) = (x.x0, y.x0);
    let (u, v) = (x.radius(), y.radius());
    // P = sum of positive xi*yi and N = sum of |negative xi*yi|, summed in
    // round-to-nearest (bounded below once, by `sum_lower_bound`), and the
    // number of shared symbols.
    let (p_rn, n_rn, shared) = (Cell::new(0.0f64), Cell::new(0.0f64), Cell::new(0usize));
    merge_finish(
        &x.terms,
        &y.terms,
        dec,
        ErrAcc::default(),
        |a, acc| {
            let p = y0 * a;
            acc.rounded(p);
            p
        },
        |b, acc| {
            let p = x0 * b;
            acc.rounded(p);
            p
        },
        |a, b, acc| {
            let p = x0 * b;
            let q = y0 * a;
            acc.rounded(p);
            acc.rounded(q);
            let (s, e) = two_sum(p, q);
            acc.exact(e);
            if BETTER {
                let d = a * b;
                // d > 0: a positive diagonal product; otherwise |d| goes to N
                // (a zero product adds nothing either way).
                if d > 0.0 {
                    p_rn.set(p_rn.get() + d);
                } else {
                    n_rn.set(n_rn.get() - d);
                }
                shared.set(shared.get() + 1);
            }
            s
        },
        |acc| {
            // Q in [-(uv - P), uv - N]: centre it at s ~ (P - N) / 2 and keep
            // the half-width max(uv - N - s, s + uv - P) = uv + max(s - P,
            // -N - s) as error, with P, N replaced by their lower bounds
            // (which only widens). Any s is sound; each rounded-to-nearest
            // difference is within half an ulp, so stepping their maximum
            // up, then the sum with uv, bounds the half-width.
            let uv = mul_up(u, v);
            let (p_lo, n_lo) = if BETTER {
                let k = shared.get();
                (
                    sum_lower_bound(p_rn.get(), k),
                    sum_lower_bound(n_rn.get(), k),
                )
            } else {
                (0.0, 0.0)
            };
            let (shift, rad) = if p_lo == 0.0 && n_lo == 0.0 {
                (0.0, uv)
            } else {
                let s = 0.5 * (p_lo - n_lo);
                let d = up((s - p_lo).max(-n_lo - s));
                (s, up(uv + d).max(0.0))
            };
            acc.bound(rad);
            let p0 = x0 * y0;
            acc.rounded(p0);
            let (z0, e) = two_sum(p0, shift);
            acc.exact(e);
            z0
        },
    )
}

/// `x * x`: `x0^2 + sum 2 x0 xi ei + X^2` with `X^2` in `[0, r^2]`
/// (`r = sum |xi|`, the exact range of the square of the noise part): the
/// centre moves up by `r^2/2` and `r^2/2` is the error.
fn sqr_form(x: &Affine) -> Affine {
    if x.entire {
        return x.clone();
    }
    if x.terms.is_empty() {
        let p = x.x0 * x.x0;
        let mut acc = ErrAcc::default();
        acc.rounded(p);
        return map_finish(&[], x.dec, acc, |a, _| a, |_| p);
    }
    let r = x.radius();
    let r2 = mul_up(r, r);
    let half = mul_up(r2, 0.5);
    let two_x0 = 2.0 * x.x0;
    let mut acc = ErrAcc::default();
    acc.bound(half.max(sub_hi(r2, half)));
    map_finish(
        &x.terms,
        x.dec,
        acc,
        |a, acc| {
            let p = two_x0 * a;
            acc.rounded(p);
            p
        },
        |acc| {
            let p0 = x.x0 * x.x0;
            acc.rounded(p0);
            let (z0, e) = two_sum(p0, half);
            acc.exact(e);
            z0
        },
    )
}

/// `alpha * x + zeta + delta * e_new`: the affine approximation of a function
/// `f` with `|f(t) - (alpha t + zeta)| <= delta` over the range of `x` (the
/// caller's guarantee); the rounding of the new coefficients is added to
/// `delta`. `dec` is the result's decoration.
fn affine_approx_form(x: &Affine, alpha: f64, zeta: f64, delta: f64, dec: Decoration) -> Affine {
    if !(alpha.is_finite() && zeta.is_finite() && delta.is_finite()) || x.entire {
        return Affine::entire_with(dec);
    }
    let mut acc = ErrAcc::default();
    acc.bound(delta);
    let terms: &[_] = if alpha == 0.0 { &[] } else { &x.terms };
    let exact = is_pow2(alpha);
    map_finish(
        terms,
        dec,
        acc,
        |a, acc| {
            if exact {
                scale_pow2(alpha, a, acc)
            } else {
                let p = alpha * a;
                acc.rounded(p);
                p
            }
        },
        |acc| {
            let p = if exact {
                scale_pow2(alpha, x.x0, acc)
            } else {
                let p = alpha * x.x0;
                if alpha != 0.0 {
                    acc.rounded(p);
                }
                p
            };
            let (z0, e) = two_sum(p, zeta);
            acc.exact(e);
            z0
        },
    )
}

/// `ax * x + ay * y + zeta + delta * e_new`: the bivariate affine
/// approximation (`min`, `max`, the join), with the rounding added to `delta`.
#[allow(clippy::too_many_arguments)] // reason: the two linear coefficients, the offset and the error are the approximation
fn combo_form(
    x: &Affine,
    ax: f64,
    y: &Affine,
    ay: f64,
    zeta: f64,
    delta: f64,
    dec: Decoration,
) -> Affine {
    if !(ax.is_finite() && ay.is_finite() && zeta.is_finite() && delta.is_finite())
        || x.entire
        || y.entire
    {
        return Affine::entire_with(dec);
    }
    let mut acc = ErrAcc::default();
    acc.bound(delta);
    let xt: &[_] = if ax == 0.0 { &[] } else { &x.terms };
    let yt: &[_] = if ay == 0.0 { &[] } else { &y.terms };
    merge_finish(
        xt,
        yt,
        dec,
        acc,
        |a, acc| {
            let p = ax * a;
            acc.rounded(p);
            p
        },
        |b, acc| {
            let p = ay * b;
            acc.rounded(p);
            p
        },
        |a, b, acc| {
            let p = ax * a;
            let q = ay * b;
            acc.rounded(p);
            acc.rounded(q);
            let (s, e) = two_sum(p, q);
            acc.exact(e);
            s
        },
        |acc| {
            let p = ax * x.x0;
            let q = ay * y.x0;
            acc.rounded(p);
            acc.rounded(q);
            let (s, e1) = two_sum(p, q);
            let (z0, e2) = two_sum(s, zeta);
            acc.exact(e1);
            acc.exact(e2);
            z0
        },
    )
}

impl Affine {
    /// `self * y` with the paper's error estimate `u v` for the quadratic term
    /// (`u`, `v` the radii). Never tighter than the `*` operator, which also
    /// uses the diagonal of the quadratic term; kept for comparison and benches.
    ///
    /// ```
    /// use affine_core::{Affine, Scalar};
    /// let x = Affine::from_range(1.0, 3.0);
    /// let (a, b) = (x.mul_trivial(&x).bounds(), (&x * &x).bounds());
    /// assert!(b.width() < a.width());
    /// ```
    pub fn mul_trivial(&self, y: &Affine) -> Affine {
        crate::counter::count(crate::counter::Op::AffineNonlinear);
        mul_trivial(self, y)
    }

    /// The affine approximation `alpha * self + zeta + delta * e_new` of some
    /// function `f`, for callers that derive their own approximations (libaa's
    /// `aa_affine`). The caller guarantees `|f(t) - (alpha t + zeta)| <= delta`
    /// for every real `t` in `self.bounds()`; the rounding of the new
    /// coefficients is added to the new symbol. Non-finite arguments give the
    /// entire form.
    ///
    /// ```
    /// use affine_core::{Affine, Scalar};
    /// // |t| <= 1 on [-1, 1] is within 0.5 of 0.5: approximate |t| by 0.5 +- 0.5.
    /// let x = Affine::from_range(-1.0, 1.0);
    /// let a = x.affine_approx(0.0, 0.5, 0.5);
    /// assert_eq!((a.bounds().lo(), a.bounds().hi()), (0.0, 1.0));
    /// ```
    pub fn affine_approx(&self, alpha: f64, zeta: f64, delta: f64) -> Affine {
        crate::counter::count(crate::counter::Op::AffineNonlinear);
        affine_approx(self, alpha, zeta, delta.abs(), self.dec)
    }
}

// Mixed mode (`range.rs`): each operation on the form, with the same
// operation on the operands' bounds kept beside it where it may cut into the
// result's own bounds. Linear operations on values whose range adds nothing
// give nothing new (the form's sum is at least as tight as the sum of its
// bounds); products and squares may, through their quadratic term.

/// `-x` (exact; the range negated).
pub(crate) fn neg(x: &Affine) -> Affine {
    let mut out = neg_form(x);
    out.range = x.range.neg();
    out
}

/// `x + y`.
pub(crate) fn add(x: &Affine, y: &Affine) -> Affine {
    let known = if x.clipped() || y.clipped() {
        x.known().add(y.known())
    } else {
        Range::ENTIRE
    };
    add_form(x, y).cut(known)
}

/// `x - y`.
pub(crate) fn sub(x: &Affine, y: &Affine) -> Affine {
    let known = if x.clipped() || y.clipped() {
        x.known().add(y.known().neg())
    } else {
        Range::ENTIRE
    };
    sub_form(x, y).cut(known)
}

/// `x + c`.
pub(crate) fn shift(x: &Affine, c: f64) -> Affine {
    let known = x.linear_range(|r| r.shift(c, c));
    shift_form(x, c).cut(known)
}

/// `x + [lo, hi]`.
pub(crate) fn shift_interval(x: &Affine, lo: f64, hi: f64) -> Affine {
    let known = x.linear_range(|r| r.shift(lo, hi));
    shift_interval_form(x, lo, hi).cut(known)
}

/// `c x`.
pub(crate) fn scale(x: &Affine, c: f64) -> Affine {
    let known = if x.clipped() && c.is_finite() {
        x.known().scale(c)
    } else {
        Range::ENTIRE
    };
    scale_form(x, c).cut(known)
}

/// `x / c`.
pub(crate) fn div_scalar(x: &Affine, c: f64) -> Affine {
    let known = if x.clipped() && c.is_finite() && c != 0.0 {
        x.known().div_scalar(c)
    } else {
        Range::ENTIRE
    };
    div_scalar_form(x, c).cut(known)
}

/// The interval product of the bounds where it may beat the form's: its
/// quadratic term `rx ry` against the linear part `|x0| ry + |y0| rx` of the
/// width, from an eighth, or where an operand's range cuts into its form.
fn product_range(x: &Affine, y: &Affine) -> Range {
    if x.entire || y.entire {
        return Range::ENTIRE;
    }
    let (rx, ry) = (x.radius(), y.radius());
    if x.clipped() || y.clipped() || 8.0 * rx * ry >= x.x0.abs() * ry + y.x0.abs() * rx {
        x.known().mul(y.known())
    } else {
        Range::ENTIRE
    }
}

/// `x * y` with the better quadratic-term estimate (see the module docs).
pub(crate) fn mul(x: &Affine, y: &Affine) -> Affine {
    mul_form(x, y).cut(product_range(x, y))
}

/// `x * y` with the paper's estimate `|X Y| <= u v`, and no range beside it:
/// the paper's product as it is, for comparison.
pub(crate) fn mul_trivial(x: &Affine, y: &Affine) -> Affine {
    mul_trivial_form(x, y).cut(Range::ENTIRE)
}

/// `x * x`: the interval square's lower end beats the form's by `r^2` (of
/// `4 |x0| r`), worth it from `r >= |x0| / 8` or where the range cuts in.
pub(crate) fn sqr(x: &Affine) -> Affine {
    let known = if !x.entire && (x.clipped() || 8.0 * x.radius() >= x.x0.abs()) {
        x.known().sqr()
    } else {
        Range::ENTIRE
    };
    sqr_form(x).cut(known)
}

/// `alpha x + zeta +- delta` (see [`affine_approx_form`]).
pub(crate) fn affine_approx(
    x: &Affine,
    alpha: f64,
    zeta: f64,
    delta: f64,
    dec: Decoration,
) -> Affine {
    let known = if x.clipped() && alpha.is_finite() && zeta.is_finite() && delta.is_finite() {
        x.known().line(alpha, zeta, delta)
    } else {
        Range::ENTIRE
    };
    affine_approx_form(x, alpha, zeta, delta, dec).cut(known)
}

/// `ax x + ay y + zeta +- delta` (see [`combo_form`]).
#[allow(clippy::too_many_arguments)] // reason: as combo_form
pub(crate) fn combo(
    x: &Affine,
    ax: f64,
    y: &Affine,
    ay: f64,
    zeta: f64,
    delta: f64,
    dec: Decoration,
) -> Affine {
    let finite = ax.is_finite() && ay.is_finite() && zeta.is_finite() && delta.is_finite();
    let known = if (x.clipped() || y.clipped()) && finite {
        x.known().combo(ax, y.known(), ay, zeta, delta)
    } else {
        Range::ENTIRE
    };
    combo_form(x, ax, y, ay, zeta, delta, dec).cut(known)
}

#[cfg(test)]
mod tests {
    use super::super::testkit::*;
    use super::*;
    use crate::Interval;

    #[test]
    fn an_exact_zero_times_the_entire_form_is_zero_as_on_intervals() {
        let e = Affine::entire();
        let z = Affine::constant(0.0);
        for p in [mul(&e, &z), mul(&z, &e), scale(&e, 0.0)] {
            assert!(!p.entire && p.terms.is_empty() && p.x0 == 0.0, "{p:?}");
        }
        let iv = Interval::entire() * Interval::point(0.0);
        assert_eq!((iv.lo(), iv.hi()), (0.0, 0.0));
        // A factor that is merely near zero still gives the entire form.
        assert!(mul(&e, &Affine::constant(1e-300)).entire);
        assert!(mul(&e, &Affine::from_range(0.0, 1.0)).entire);
    }

    #[test]
    fn x_minus_x_is_exactly_zero() {
        let x = Affine::from_range(0.1, 0.7);
        let d = sub(&x, &x);
        assert!(d.terms.is_empty());
        assert!({
            let b = d.bounds();
            b.lo() == b.hi()
        });
        assert_eq!(d.center(), 0.0);
        // Also after some arithmetic that rounds.
        let y = mul(&x, &Affine::from_range(0.3, 0.9));
        let z = sub(&y, &y);
        assert!({
            let b = z.bounds();
            b.lo() == b.hi()
        });
    }

    #[test]
    fn exact_operations_make_no_symbol() {
        let x = Affine::from_range(1.0, 2.0);
        let y = Affine::from_range(3.0, 5.0);
        assert_eq!(add(&x, &y).len(), 2);
        assert_eq!(scale(&x, 2.0).len(), 1);
        // A zero centre scaled by a power of two is an exact zero, no symbol.
        let z = Affine::from_range(-1.0, 1.0);
        assert_eq!(scale(&z, 0.5).len(), 1);
        assert_eq!(scale(&z, -4.0).len(), 1);
        assert_eq!(scale(&x, -0.25).len(), 1);
        assert_eq!(shift(&x, 0.5).len(), 1);
        assert_eq!(neg(&x).len(), 1);
        assert_eq!(div_scalar(&x, 4.0).len(), 1);
        // An inexact scaling adds exactly one error symbol.
        assert_eq!(scale(&x, 0.1).len(), 2);
    }

    #[test]
    fn products_are_tighter_than_intervals() {
        // Where the two factors' extremes fall at different x (the dependency
        // problem), the interval product overestimates and the form does not.
        // (Where they coincide, e.g. (x+1)(x-1) on [1, 3], intervals are exact
        // and the form is wider by the r^2 of its quadratic term.)
        let around_zero = [
            (-1.0, 1.0),
            (0.2, 0.5),
            (-0.9, -0.1),
            (-0.5, 2.0),
            (-3.0, 0.5),
            (0.9, 1.1),
        ];
        for &(a, b) in &around_zero {
            let x = Affine::from_range(a, b);
            let p = mul(&shift(&x, 1.0), &shift(&x, -1.0));
            let iv = hand_mul(
                Interval::new(a + 1.0, b + 1.0),
                Interval::new(a - 1.0, b - 1.0),
            );
            assert!(
                p.bounds().width() < iv.width(),
                "[{a},{b}] {:?} vs {iv:?}",
                p.bounds()
            );
            check_unary(&x, &p, |t| (t + 1.0) * (t - 1.0), 4);
        }
        let spread = [
            (0.1, 0.4),
            (0.0, 1.0),
            (0.3, 0.7),
            (-0.5, 0.5),
            (0.6, 0.9),
            (-0.2, 1.2),
        ];
        for &(a, b) in &spread {
            let x = Affine::from_range(a, b);
            let q = mul(&x, &shift(&neg(&x), 1.0));
            let iv = hand_mul(Interval::new(a, b), Interval::new(1.0 - b, 1.0 - a));
            assert!(
                q.bounds().width() < iv.width(),
                "[{a},{b}] {:?} vs {iv:?}",
                q.bounds()
            );
            check_unary(&x, &q, |t| t * (1.0 - t), 4);
        }
    }

    #[test]
    fn better_product_is_never_wider() {
        let mut rng = Rng::new(7);
        let (mut ratio_sum, mut n, mut best) = (0.0, 0, 1.0f64);
        for _ in 0..2000 {
            let pool: Vec<_> = (0..6).map(|_| rng.range(-4.0, 4.0, 3.0)).collect();
            let x = rng.combination(&pool);
            let y = if rng.next() % 4 == 0 {
                x.clone()
            } else {
                rng.combination(&pool)
            };
            let (b, t) = (mul(&x, &y), mul_trivial(&x, &y));
            assert!(
                b.radius() <= t.radius() * (1.0 + 1e-12) + 1e-300,
                "{x:?} * {y:?}: {b:?} vs {t:?}"
            );
            if t.radius() > 0.0 {
                let r = b.radius() / t.radius();
                ratio_sum += r;
                n += 1;
                best = best.min(r);
            }
            validate(&[&x, &y], &b, |v| v[0] * v[1], &mut rng, 1e-12);
            validate(&[&x, &y], &t, |v| v[0] * v[1], &mut rng, 1e-12);
        }
        let mean = ratio_sum / n as f64;
        println!("better / trivial radius: mean {mean:.3}, best {best:.3} over {n} products");
        assert!(mean < 0.97 && best < 0.8, "mean {mean}, best {best}");
    }

    #[test]
    fn sqr_is_exact_on_one_symbol() {
        let x = Affine::from_range(-1.0, 3.0);
        let s = sqr(&x);
        let b = s.bounds();
        assert!(b.lo() <= 0.0 && b.hi() >= 9.0);
        // Dedicated square: centre 1 + 2 = 3, terms 2*1*2 = 4 and 2 (error): [-3, 9].
        assert!(b.width() <= 12.0 + 1e-12);
        assert!(b.width() <= mul_trivial(&x, &x).bounds().width());
        for r in spicy_ranges() {
            let x = Affine::from_range(r.0, r.1);
            check_unary(&x, &sqr(&x), |t| t * t, 0);
            check_unary(&x, &mul(&x, &x), |t| t * t, 0);
        }
    }

    #[test]
    fn affine_ops_contain_samples() {
        for r in spicy_ranges() {
            let x = Affine::from_range(r.0, r.1);
            for &c in &[
                0.0,
                -0.0,
                1.0,
                -3.0,
                0.1,
                1e-300,
                1e300,
                2.0f64.powi(-1074),
                7.5,
            ] {
                check_unary(&x, &shift(&x, c), |t| t + c, 0);
                check_unary(&x, &scale(&x, c), |t| t * c, 0);
                if c != 0.0 {
                    check_unary(&x, &div_scalar(&x, c), |t| t / c, 0);
                }
            }
            check_unary(&x, &neg(&x), |t| -t, 0);
            check_unary(
                &x,
                &shift_interval(&x, core::f64::consts::PI, core::f64::consts::PI.next_up()),
                |t| t + core::f64::consts::PI,
                0,
            );
        }
    }

    #[test]
    fn binary_affine_ops_contain_samples() {
        let ranges = spicy_ranges();
        for (i, a) in ranges.iter().enumerate().step_by(3) {
            for b in ranges.iter().skip(i % 5).step_by(4) {
                let x = Affine::from_range(a.0, a.1);
                let y = Affine::from_range(b.0, b.1);
                check_binary(&x, &y, &add(&x, &y), |s, t| s + t, 0);
                check_binary(&x, &y, &sub(&x, &y), |s, t| s - t, 0);
                check_binary(&x, &y, &mul(&x, &y), |s, t| s * t, 0);
                check_binary(&x, &y, &mul_trivial(&x, &y), |s, t| s * t, 0);
            }
        }
    }

    #[test]
    fn overflow_gives_entire() {
        let x = Affine::from_range(1e308, 1.5e308);
        assert!(add(&x, &x).is_entire());
        assert!(scale(&x, 10.0).is_entire());
        assert!(mul(&x, &x).is_entire());
        assert!(sqr(&x).is_entire());
        assert!(scale(&x, f64::NAN).is_entire());
        assert!(div_scalar(&x, 0.0).is_entire());
        assert_eq!(div_scalar(&x, 0.0).decoration(), Decoration::OutsideDomain);
    }

    #[test]
    fn combo_and_approx_validate() {
        let mut rng = Rng::new(3);
        for _ in 0..200 {
            let pool: Vec<_> = (0..4).map(|_| rng.range(-10.0, 10.0, 2.0)).collect();
            let x = rng.combination(&pool);
            let y = rng.combination(&pool);
            let (ax, ay, z) = (
                rng.uniform(-3.0, 3.0),
                rng.uniform(-3.0, 3.0),
                rng.uniform(-1.0, 1.0),
            );
            let c = combo(&x, ax, &y, ay, z, 0.0, Decoration::Defined);
            validate(
                &[&x, &y],
                &c,
                |v| ax * v[0] + ay * v[1] + z,
                &mut rng,
                1e-12,
            );
            let a = affine_approx(&x, ax, z, 0.0, Decoration::Defined);
            validate(&[&x], &a, |v| ax * v[0] + z, &mut rng, 1e-12);
            let m = super::super::form::mix(&x, &y, &Affine::from_range(0.0, 1.0));
            assert!(m.bounds().lo() <= x.bounds().lo().min(y.bounds().lo()));
        }
    }

    #[test]
    #[ignore = "timing; run with --release -- --ignored --nocapture"]
    fn timing_add_mul() {
        use std::hint::black_box;
        // The minimum over repetitions: the machine is shared.
        fn ns(mut f: impl FnMut()) -> f64 {
            let iters = 200_000;
            (0..15)
                .map(|_| {
                    let t = std::time::Instant::now();
                    for _ in 0..iters {
                        f();
                    }
                    t.elapsed().as_nanos() as f64 / iters as f64
                })
                .fold(f64::INFINITY, f64::min)
        }
        for n in [1usize, 2, 4, 8] {
            let pool: Vec<_> = (0..n)
                .map(|i| Affine::from_range(i as f64, i as f64 + 1.5))
                .collect();
            let mut x = pool[0].clone();
            let mut y = Affine::from_range(0.25, 0.75);
            for p in &pool[1..] {
                x = add(&x, &scale(p, 0.75));
                y = add(&y, &scale(p, -0.5));
            }
            let ta = ns(|| {
                black_box(add(black_box(&x), black_box(&y)));
            });
            let tm = ns(|| {
                black_box(mul(black_box(&x), black_box(&y)));
            });
            let tq = ns(|| {
                black_box(sqr(black_box(&x)));
            });
            let tc = ns(|| {
                black_box(black_box(&x).clone());
            });
            let ts = ns(|| {
                black_box(scale(black_box(&x), 0.3));
            });
            let raw = [7u8; 280];
            let tr = ns(|| {
                black_box(*black_box(&raw));
            });
            println!(
                "terms {} / {}: add {ta:.1} ns, mul {tm:.1} ns, sqr {tq:.1}, clone {tc:.1}, scale {ts:.1}, copy280 {tr:.1}",
                x.len(),
                y.len()
            );
        }
    }
}
