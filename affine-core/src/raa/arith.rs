//! The primitives of [`Form`] on the fixed-size form: sums, scaling, the
//! product, the square, the affine approximation, the bivariate combination
//! and the join. Everything else (the nonlinear functions) is the generic
//! code of `crate::affine`, applied through these.
//!
//! Rounding: each centre and slot coefficient is one round-to-nearest result
//! whose error goes into [`ErrAcc`] (the exact TwoSum remainder for sums,
//! `u |p| + eta` for products and quotients), and the non-negative error terms
//! of the operands (and every other bound already rounded up) are added to it
//! by [`ErrAcc::bound`] (one directed addition each, so a large error term is
//! not inflated by the slack that covers the summation of rounding errors);
//! [`ErrAcc::total`] rounds the sum up.

use crate::affine::eft::{add_hi, mul_lh, mul_up, sub_hi, two_sum};
use crate::affine::form::Form;
use crate::affine::terms::{is_pow2, scale_pow2, ErrAcc};
use crate::interval::Decoration;

use super::Raa;

/// `a + b` with its exact rounding error recorded.
#[inline(always)]
fn sum(a: f64, b: f64, acc: &mut ErrAcc) -> f64 {
    let (s, e) = two_sum(a, b);
    acc.exact(e);
    s
}

/// `c * a` with its rounding error recorded (exact for a power-of-two `c`
/// with a normal result).
#[inline(always)]
fn prod(c: f64, a: f64, exact: bool, acc: &mut ErrAcc) -> f64 {
    if exact {
        scale_pow2(c, a, acc)
    } else {
        let p = c * a;
        acc.rounded(p);
        p
    }
}

/// Records the bound `m * e` (`m, e >= 0`, rounded up) in `acc`.
#[inline(always)]
fn scaled_err(m: f64, e: f64, acc: &mut ErrAcc) {
    if e != 0.0 && m != 0.0 {
        acc.bound(mul_up(m, e));
    }
}

/// An upper bound of the exact `a * b` for `a, b >= 0`; exactly 0 when a factor is.
#[inline(always)]
fn mul_up0(a: f64, b: f64) -> f64 {
    if a == 0.0 || b == 0.0 {
        0.0
    } else {
        mul_up(a, b)
    }
}

impl Raa {
    /// The form `(x0, u, v)` with error `acc.total()`.
    #[inline(always)]
    fn finish(x0: f64, u: f64, v: f64, acc: &ErrAcc, dec: Decoration) -> Raa {
        Raa::parts(x0, u, v, acc.total(), dec)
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
        let mut acc = ErrAcc::default();
        let x0 = sum(x.x0, y.x0, &mut acc);
        let u = sum(x.u, y.u, &mut acc);
        let v = sum(x.v, y.v, &mut acc);
        acc.bound(x.err);
        acc.bound(y.err);
        Raa::finish(x0, u, v, &acc, dec)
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
        let mut acc = ErrAcc::default();
        let x0 = sum(x.x0, c, &mut acc);
        acc.bound(x.err);
        Raa::finish(x0, x.u, x.v, &acc, x.dec)
    }

    /// `x + [lo, hi]`: the constant's midpoint into the centre, its radius into the error.
    #[inline]
    fn shift_interval(x: &Raa, lo: f64, hi: f64) -> Raa {
        if x.entire {
            return *x;
        }
        let mid = 0.5 * lo + 0.5 * hi;
        let rad = sub_hi(hi, mid).max(sub_hi(mid, lo));
        let mut acc = ErrAcc::default();
        let x0 = sum(x.x0, mid, &mut acc);
        acc.bound(x.err);
        acc.bound(rad);
        Raa::finish(x0, x.u, x.v, &acc, x.dec)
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
        let exact = is_pow2(c);
        let mut acc = ErrAcc::default();
        let x0 = prod(c, x.x0, exact, &mut acc);
        let u = prod(c, x.u, exact, &mut acc);
        let v = prod(c, x.v, exact, &mut acc);
        if exact {
            let e = scale_pow2(c.abs(), x.err, &mut acc);
            acc.bound(e);
        } else {
            scaled_err(c.abs(), x.err, &mut acc);
        }
        Raa::finish(x0, u, v, &acc, x.dec)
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
        let mut acc = ErrAcc::default();
        let mut quot = |a: f64| {
            let q = a / c;
            acc.rounded(q);
            q
        };
        let (x0, u, v) = (quot(x.x0), quot(x.u), quot(x.v));
        if x.err != 0.0 {
            acc.bound(crate::affine::eft::div_lh(x.err, c.abs()).1);
        }
        Raa::finish(x0, u, v, &acc, x.dec)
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
        let mut acc = ErrAcc::default();
        // The linear part.
        let c0 = prod(x.x0, y.x0, false, &mut acc);
        let (p, q) = (
            prod(x.x0, y.u, false, &mut acc),
            prod(y.x0, x.u, false, &mut acc),
        );
        let u = sum(p, q, &mut acc);
        let (p, q) = (
            prod(x.x0, y.v, false, &mut acc),
            prod(y.x0, x.v, false, &mut acc),
        );
        let v = sum(p, q, &mut acc);
        scaled_err(x.x0.abs(), y.err, &mut acc);
        scaled_err(y.x0.abs(), x.err, &mut acc);
        // The diagonal of the quadratic part: d eu^2 in [min(0, d), max(0, d)].
        let du = prod(x.u, y.u, false, &mut acc);
        let dv = prod(x.v, y.v, false, &mut acc);
        let (s, e) = two_sum(du, dv);
        acc.exact(0.5 * e);
        let shift = 0.5 * s;
        acc.rounded(shift);
        let x0 = sum(c0, shift, &mut acc);
        acc.bound(add_hi(mul_up0(du.abs(), 0.5), mul_up0(dv.abs(), 0.5)));
        // The cross term and the terms with an error symbol, each rounded up.
        let cross = add_hi(mul_up0(x.u.abs(), y.v.abs()), mul_up0(x.v.abs(), y.u.abs()));
        acc.bound(cross);
        let ry = add_hi(add_hi(y.u.abs(), y.v.abs()), y.err);
        let rx = add_hi(x.u.abs(), x.v.abs());
        acc.bound(mul_up0(x.err, ry));
        acc.bound(mul_up0(y.err, rx));
        Raa::finish(x0, u, v, &acc, dec)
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
        let mut acc = ErrAcc::default();
        let c0 = prod(x.x0, x.x0, false, &mut acc);
        // Exact (an overflow makes the slots infinite: the entire form).
        let two = 2.0 * x.x0;
        let u = prod(two, x.u, false, &mut acc);
        let v = prod(two, x.v, false, &mut acc);
        scaled_err(two.abs(), x.err, &mut acc);
        let r = x.radius();
        let half = 0.5 * mul_up0(r, r);
        acc.rounded(half);
        let x0 = sum(c0, half, &mut acc);
        acc.bound(half);
        Raa::finish(x0, u, v, &acc, x.dec)
    }

    /// `alpha x + zeta +- delta`.
    fn affine_approx(x: &Raa, alpha: f64, zeta: f64, delta: f64, dec: Decoration) -> Raa {
        if !(alpha.is_finite() && zeta.is_finite() && delta.is_finite()) || x.entire {
            return Raa::entire_with(dec);
        }
        let exact = is_pow2(alpha);
        let mut acc = ErrAcc::default();
        acc.bound(delta);
        let p = prod(alpha, x.x0, exact, &mut acc);
        let x0 = sum(p, zeta, &mut acc);
        let u = prod(alpha, x.u, exact, &mut acc);
        let v = prod(alpha, x.v, exact, &mut acc);
        scaled_err(alpha.abs(), x.err, &mut acc);
        Raa::finish(x0, u, v, &acc, dec)
    }

    /// `ax x + ay y + zeta +- delta`.
    fn combo(x: &Raa, ax: f64, y: &Raa, ay: f64, zeta: f64, delta: f64, dec: Decoration) -> Raa {
        if !(ax.is_finite() && ay.is_finite() && zeta.is_finite() && delta.is_finite())
            || x.entire
            || y.entire
        {
            return Raa::entire_with(dec);
        }
        let mut acc = ErrAcc::default();
        acc.bound(delta);
        let lin = |a: f64, b: f64, acc: &mut ErrAcc| {
            let p = prod(ax, a, false, acc);
            let q = prod(ay, b, false, acc);
            sum(p, q, acc)
        };
        let s0 = lin(x.x0, y.x0, &mut acc);
        let u = lin(x.u, y.u, &mut acc);
        let v = lin(x.v, y.v, &mut acc);
        let x0 = sum(s0, zeta, &mut acc);
        scaled_err(ax.abs(), x.err, &mut acc);
        scaled_err(ay.abs(), y.err, &mut acc);
        Raa::finish(x0, u, v, &acc, dec)
    }

    /// `m +- (|a - b|_lin / 2 + max(ea, eb))` with `m` the midpoint of the
    /// linear parts: `a - m = (a - b)_lin / 2 + ea e_a`, so both `a` and `b`
    /// lie within that distance of `m` for every value of the symbols.
    fn join(a: &Raa, b: &Raa) -> Raa {
        let dec = a.dec.combine(b.dec);
        if a.entire || b.entire {
            return Raa::entire_with(dec);
        }
        let mut acc = ErrAcc::default();
        let mut diff = 0.0f64;
        let mut mid = |p: f64, q: f64, acc: &mut ErrAcc| {
            let (ds, de) = two_sum(p, -q);
            diff = add_hi(add_hi(diff, ds.abs()), de.abs());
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
        acc.bound(mul_up0(diff, 0.5));
        acc.bound(a.err.max(b.err));
        Raa::finish(x0, u, v, &acc, dec)
    }
}
