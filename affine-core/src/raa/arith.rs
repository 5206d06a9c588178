//! The primitives of [`Form`] on the fixed-size form: sums, scaling, the
//! product, the square, the affine approximation, the bivariate combination
//! and the join. Everything else (the nonlinear functions) is the generic
//! code of `crate::affine`, applied through these.
//!
//! Rounding: each centre and slot coefficient is one round-to-nearest result
//! whose error goes into an [`Acc`] (the exact TwoSum remainder for the sums
//! of `add`, `u |r| + eta` for the other results), together with the
//! non-negative error terms of the operands and the quadratic bounds, all
//! summed in round-to-nearest; [`Acc::total`] covers that summation with one
//! relative slack and one upward rounding, so no term costs a branch.

use crate::affine::eft::{mul_lh, sub_hi, two_sum, up};
use crate::affine::form::Form;
use crate::affine::terms::{is_pow2, underflow_floor};
use crate::interval::Decoration;
use crate::round::UNIT_ROUNDOFF;

use super::Raa;
use crate::affine::range::Range;

/// `1 + 2^-46`: covers the round-to-nearest evaluation of [`Acc`]'s sum.
///
/// The sum has at most 32 non-negative terms, each a rounded product or sum of
/// exact non-negative quantities (at most two roundings, relative error
/// `<= 2u`) or an exact value, summed in round-to-nearest (relative error
/// `<= gamma_31`): the computed sum is at least the exact one divided by
/// `1 + gamma_33 < 1 + 2^-47`.
const SLACK: f64 = 1.0 + 1.0 / 70_368_744_177_664.0;

/// An upper bound of a sum of non-negative error terms, built without a branch
/// per term: the terms are summed in round-to-nearest, and [`Acc::total`]
/// multiplies by [`SLACK`], adds the underflow floor (`eta` per rounded
/// product, which may have lost up to half the smallest subnormal) and rounds
/// up once.
#[derive(Clone, Copy, Default)]
struct Acc {
    s: f64,
    n: u64,
}

impl Acc {
    /// An exactly known error `e` (a TwoSum remainder).
    #[inline(always)]
    fn exact(&mut self, e: f64) {
        self.s += e.abs();
    }
    /// The rounding error of the round-to-nearest result `r`: `u |r|`, plus
    /// the underflow floor.
    #[inline(always)]
    fn rounded(&mut self, r: f64) {
        self.s += r.abs() * UNIT_ROUNDOFF;
        self.n += 1;
    }
    /// A non-negative value (an operand's error term, a bound rounded up).
    #[inline(always)]
    fn bound(&mut self, b: f64) {
        self.s += b;
    }
    /// The product `m * e` of non-negative quantities (rounded here). A zero
    /// factor (an exact operand's error term) makes it exactly 0: nothing is
    /// added, so exact operations keep a point a point (`1 / 2` stays the
    /// point `0.5`, not `0.5 +- 1e-323`).
    #[inline(always)]
    fn product(&mut self, m: f64, e: f64) {
        if m != 0.0 && e != 0.0 {
            self.s += m * e;
            self.n += 1;
        }
    }
    /// The accumulated bound: exactly 0 when nothing inexact was added.
    #[inline(always)]
    fn total(&self) -> f64 {
        if self.s == 0.0 && self.n == 0 {
            0.0
        } else {
            up(self.s * SLACK + underflow_floor(self.n))
        }
    }
}

/// `a + b` with its exact rounding error recorded.
#[inline(always)]
fn sum(a: f64, b: f64, acc: &mut Acc) -> f64 {
    let (s, e) = two_sum(a, b);
    acc.exact(e);
    s
}

/// `c * a` with its rounding error recorded (none for a zero factor, or for a
/// power-of-two `c` with a normal result).
#[inline(always)]
fn prod(c: f64, a: f64, exact: bool, acc: &mut Acc) -> f64 {
    let p = c * a;
    if a != 0.0 && c != 0.0 && !(exact && p.abs() >= f64::MIN_POSITIVE && p.abs() < f64::INFINITY) {
        acc.rounded(p);
    }
    p
}

impl Raa {
    /// The form `(x0, u, v)` with error `acc.total()`, known to lie in `known`
    /// (the operation on the operands' ranges, `affine/range.rs`).
    #[inline(always)]
    fn finish(x0: f64, u: f64, v: f64, acc: &Acc, dec: Decoration, known: Range) -> Raa {
        Raa::parts_within(x0, u, v, acc.total(), dec, known)
    }
}

impl Form for Raa {
    #[inline]
    fn constant(c: f64) -> Raa {
        Raa::constant(c)
    }
    #[inline]
    fn entire_with(dec: Decoration) -> Raa {
        Raa::entire_with(dec)
    }
    #[inline]
    fn from_bounds(lo: f64, hi: f64, dec: Decoration) -> Raa {
        Raa::from_bounds_in(lo, hi, dec, None)
    }
    #[inline]
    fn is_entire(&self) -> bool {
        self.entire
    }
    #[inline]
    fn is_point(&self) -> bool {
        Raa::is_point(self)
    }
    #[inline]
    fn dec(&self) -> Decoration {
        self.dec
    }
    #[inline]
    fn with_decoration(self, dec: Decoration) -> Raa {
        Raa::with_decoration(self, dec)
    }
    #[inline]
    fn center(&self) -> f64 {
        self.x0
    }
    #[inline]
    fn lo_hi(&self) -> (f64, f64) {
        Raa::lo_hi(self)
    }

    /// `-x`: exact.
    #[inline]
    fn neg(x: &Raa) -> Raa {
        if x.entire {
            return *x;
        }
        Raa {
            x0: -x.x0,
            u: -x.u,
            v: -x.v,
            range: x.range.neg(),
            ..*x
        }
    }

    /// `x + y`: the slots add (TwoSum remainders into the error), the error
    /// terms add (independent symbols: `|a e1 + b e2| <= a + b`).
    #[inline]
    fn add(x: &Raa, y: &Raa) -> Raa {
        let dec = x.dec.combine(y.dec);
        if x.entire || y.entire {
            return Raa::entire_with(dec);
        }
        let mut acc = Acc::default();
        let x0 = sum(x.x0, y.x0, &mut acc);
        let u = sum(x.u, y.u, &mut acc);
        let v = sum(x.v, y.v, &mut acc);
        acc.bound(x.err);
        acc.bound(y.err);
        Raa::finish(
            x0,
            u,
            v,
            &acc,
            dec,
            if x.clipped() || y.clipped() {
                x.known().add(y.known())
            } else {
                Range::ENTIRE
            },
        )
    }

    #[inline]
    fn sub(x: &Raa, y: &Raa) -> Raa {
        Form::add(x, &Form::neg(y))
    }

    /// `x + c` (non-finite `c`: entire, `OutsideDomain`).
    #[inline]
    fn shift(x: &Raa, c: f64) -> Raa {
        if !c.is_finite() {
            return Raa::entire_with(Decoration::OutsideDomain);
        }
        if x.entire {
            return *x;
        }
        let mut acc = Acc::default();
        let x0 = sum(x.x0, c, &mut acc);
        acc.bound(x.err);
        Raa::finish(x0, x.u, x.v, &acc, x.dec, x.linear_range(|r| r.shift(c, c)))
    }

    /// `x + [lo, hi]`: the constant's midpoint into the centre, its radius into the error.
    #[inline]
    fn shift_interval(x: &Raa, lo: f64, hi: f64) -> Raa {
        if x.entire {
            return *x;
        }
        let mid = 0.5 * lo + 0.5 * hi;
        let rad = sub_hi(hi, mid).max(sub_hi(mid, lo));
        let mut acc = Acc::default();
        let x0 = sum(x.x0, mid, &mut acc);
        acc.bound(x.err);
        acc.bound(rad);
        Raa::finish(
            x0,
            x.u,
            x.v,
            &acc,
            x.dec,
            x.linear_range(|r| r.shift(lo, hi)),
        )
    }

    /// `c x`: every coefficient scaled, the error by `|c|`.
    #[inline]
    fn scale(x: &Raa, c: f64) -> Raa {
        if !c.is_finite() {
            return Raa::entire_with(Decoration::OutsideDomain);
        }
        if c == 0.0 {
            // Zero times any real is zero, the entire form included.
            return Raa::constant(0.0).with_decoration(x.dec);
        }
        if x.entire || c == 1.0 {
            return *x;
        }
        if x.is_point() {
            // A point's product as an interval: a point again where it is
            // exact (`0.5 * 3`), where the form's `u |x0 c|` would not be.
            let (lo, hi) = mul_lh(c, x.x0);
            return Raa::from_bounds_in(lo, hi, x.dec, None);
        }
        let exact = is_pow2(c);
        let mut acc = Acc::default();
        let x0 = prod(c, x.x0, exact, &mut acc);
        let u = prod(c, x.u, exact, &mut acc);
        let v = prod(c, x.v, exact, &mut acc);
        acc.product(c.abs(), x.err);
        Raa::finish(x0, u, v, &acc, x.dec, x.linear_range(|r| r.scale(c)))
    }

    /// `x / c` (zero or non-finite `c`: entire, `OutsideDomain`).
    #[inline]
    fn div_scalar(x: &Raa, c: f64) -> Raa {
        if !c.is_finite() || c == 0.0 {
            return Raa::entire_with(Decoration::OutsideDomain.combine(x.dec));
        }
        if is_pow2(c) {
            let r = 1.0 / c;
            if is_pow2(r) {
                return Form::scale(x, r);
            }
        }
        if x.entire {
            return *x;
        }
        let mut acc = Acc::default();
        let mut quot = |a: f64| {
            let q = a / c;
            if a != 0.0 {
                acc.rounded(q);
            }
            q
        };
        let (x0, u, v) = (quot(x.x0), quot(x.u), quot(x.v));
        if x.err != 0.0 {
            // The quotient rounds like a product: `u |q| + eta`.
            let q = x.err / c.abs();
            acc.bound(q);
            acc.rounded(q);
        }
        Raa::finish(x0, u, v, &acc, x.dec, x.linear_range(|r| r.div_scalar(c)))
    }

    /// `x y`. With `x = x0 + L_x`, `y = y0 + L_y` (`L` the noise parts):
    /// `x y = x0 y0 + x0 L_y + y0 L_x + L_x L_y`. The quadratic part is
    /// `xu yu eu^2 + xv yv ev^2` (in `[min(0, d), max(0, d)]` each: its
    /// midpoint moves into the centre, half its magnitude into the error),
    /// `(xu yv + xv yu) eu ev`, and the terms with an error symbol, bounded by
    /// `ex (|yu| + |yv| + ey) + ey (|xu| + |xv|)`.
    fn mul(x: &Raa, y: &Raa) -> Raa {
        let dec = x.dec.combine(y.dec);
        let zero = |a: &Raa| a.is_point() && !a.entire && a.x0 == 0.0;
        if x.entire || y.entire {
            // An exact zero times any real is zero (as on intervals).
            if zero(x) || zero(y) {
                return Raa::constant(0.0).with_decoration(dec);
            }
            return Raa::entire_with(dec);
        }
        if x.is_point() && y.is_point() {
            let (lo, hi) = mul_lh(x.x0, y.x0);
            return Raa::from_bounds_in(lo, hi, dec, None);
        }
        if x.is_point() {
            return Form::scale(y, x.x0).with_decoration(dec);
        }
        if y.is_point() {
            return Form::scale(x, y.x0).with_decoration(dec);
        }
        let mut acc = Acc::default();
        // The linear part (each sum's rounding as `u |s|`: cheaper than TwoSum).
        let c0 = prod(x.x0, y.x0, false, &mut acc);
        let u = x.x0 * y.u + y.x0 * x.u;
        let v = x.x0 * y.v + y.x0 * x.v;
        for r in [x.x0 * y.u, y.x0 * x.u, u, x.x0 * y.v, y.x0 * x.v, v] {
            acc.rounded(r);
        }
        acc.product(x.x0.abs(), y.err);
        acc.product(y.x0.abs(), x.err);
        // The diagonal of the quadratic part: d eu^2 in [min(0, d), max(0, d)],
        // its midpoint d/2 into the centre and |d|/2 into the error.
        let (du, dv) = (x.u * y.u, x.v * y.v);
        let shift = 0.5 * (du + dv);
        let x0 = c0 + shift;
        for r in [du, dv, shift, x0] {
            acc.rounded(r);
        }
        acc.bound(0.5 * (du.abs() + dv.abs()));
        // The cross term and the terms with an error symbol.
        let (xu, xv, yu, yv) = (x.u.abs(), x.v.abs(), y.u.abs(), y.v.abs());
        acc.product(xu, yv);
        acc.product(xv, yu);
        acc.product(x.err, yu + yv + y.err);
        acc.product(y.err, xu + xv);
        // Mixed mode: the interval product beats the form's by about its
        // quadratic term `rx ry` (of a width `2 (|x0| ry + |y0| rx + rx ry)`):
        // worth computing where that is an eighth of the linear part or more,
        // or where an operand's range cuts into its form.
        let (rx, ry) = (xu + xv + x.err, yu + yv + y.err);
        let known =
            if x.clipped() || y.clipped() || 8.0 * rx * ry >= x.x0.abs() * ry + y.x0.abs() * rx {
                x.known().mul(y.known())
            } else {
                Range::ENTIRE
            };
        Raa::finish(x0, u, v, &acc, dec, known)
    }

    /// `x^2 = x0^2 + 2 x0 L + L^2` with `L^2` in `[0, r^2]`, `r = |xu| + |xv| + err`:
    /// its midpoint `r^2/2` moves into the centre and the same into the error.
    fn sqr(x: &Raa) -> Raa {
        if x.entire {
            return Raa::entire_with(x.dec);
        }
        if x.is_point() {
            let (lo, hi) = mul_lh(x.x0, x.x0);
            return Raa::from_bounds_in(lo, hi, x.dec, None);
        }
        let mut acc = Acc::default();
        let c0 = prod(x.x0, x.x0, false, &mut acc);
        // Exact (an overflow makes the slots infinite: the entire form).
        let two = 2.0 * x.x0;
        let u = prod(two, x.u, false, &mut acc);
        let v = prod(two, x.v, false, &mut acc);
        acc.product(two.abs(), x.err);
        let r = x.u.abs() + x.v.abs() + x.err;
        let half = 0.5 * (r * r);
        let x0 = c0 + half;
        acc.rounded(x0);
        // `half` and `r` as computed are within three roundings of the exact
        // values: bound it as a product (covered by the slack) once more.
        acc.product(0.5 * r, r);
        // Mixed mode: the interval square's lower end beats the form's by
        // `r^2` (of `4 |x0| r`): worth it from `r >= |x0| / 8`, or where the
        // range cuts into the form.
        let known = if x.clipped() || 8.0 * r >= x.x0.abs() {
            x.known().sqr()
        } else {
            Range::ENTIRE
        };
        Raa::finish(x0, u, v, &acc, x.dec, known)
    }

    /// `alpha x + zeta +- delta`.
    fn affine_approx(x: &Raa, alpha: f64, zeta: f64, delta: f64, dec: Decoration) -> Raa {
        if !(alpha.is_finite() && zeta.is_finite() && delta.is_finite()) || x.entire {
            return Raa::entire_with(dec);
        }
        let exact = is_pow2(alpha);
        let mut acc = Acc::default();
        acc.bound(delta);
        let p = prod(alpha, x.x0, exact, &mut acc);
        let x0 = sum(p, zeta, &mut acc);
        let u = prod(alpha, x.u, exact, &mut acc);
        let v = prod(alpha, x.v, exact, &mut acc);
        acc.product(alpha.abs(), x.err);
        Raa::finish(
            x0,
            u,
            v,
            &acc,
            dec,
            x.linear_range(|r| r.line(alpha, zeta, delta)),
        )
    }

    /// `ax x + ay y + zeta +- delta`.
    fn combo(x: &Raa, ax: f64, y: &Raa, ay: f64, zeta: f64, delta: f64, dec: Decoration) -> Raa {
        if !(ax.is_finite() && ay.is_finite() && zeta.is_finite() && delta.is_finite())
            || x.entire
            || y.entire
        {
            return Raa::entire_with(dec);
        }
        let mut acc = Acc::default();
        acc.bound(delta);
        let lin = |a: f64, b: f64, acc: &mut Acc| {
            let p = prod(ax, a, false, acc);
            let q = prod(ay, b, false, acc);
            sum(p, q, acc)
        };
        let s0 = lin(x.x0, y.x0, &mut acc);
        let u = lin(x.u, y.u, &mut acc);
        let v = lin(x.v, y.v, &mut acc);
        let x0 = sum(s0, zeta, &mut acc);
        acc.product(ax.abs(), x.err);
        acc.product(ay.abs(), y.err);
        Raa::finish(
            x0,
            u,
            v,
            &acc,
            dec,
            if x.clipped() || y.clipped() {
                x.known().combo(ax, y.known(), ay, zeta, delta)
            } else {
                Range::ENTIRE
            },
        )
    }

    /// `m +- (|a - b|_lin / 2 + max(ea, eb))` with `m` the midpoint of the
    /// linear parts: `a - m = (a - b)_lin / 2 + ea e_a`, so both `a` and `b`
    /// lie within that distance of `m` for every value of the symbols.
    fn join(a: &Raa, b: &Raa) -> Raa {
        let dec = a.dec.combine(b.dec);
        if a.entire || b.entire {
            return Raa::entire_with(dec);
        }
        let mut acc = Acc::default();
        let mut diff = 0.0f64;
        let mut mid = |p: f64, q: f64, acc: &mut Acc| {
            let (ds, de) = two_sum(p, -q);
            diff += ds.abs() + de.abs();
            // (p + q)/2 = s/2 + e/2; halving s is exact unless subnormal.
            let (s, e) = two_sum(p, q);
            let m = 0.5 * s;
            acc.exact(0.5 * e);
            if m.abs() < f64::MIN_POSITIVE {
                acc.rounded(m);
            }
            m
        };
        let x0 = mid(a.x0, b.x0, &mut acc);
        let u = mid(a.u, b.u, &mut acc);
        let v = mid(a.v, b.v, &mut acc);
        acc.bound(0.5 * diff);
        acc.bound(a.err.max(b.err));
        Raa::finish(x0, u, v, &acc, dec, a.known().hull(b.known()))
    }

    #[inline]
    fn clip_to(self, lo: f64, hi: f64) -> Raa {
        self.clip_range(Range::new(lo, hi))
    }
}
