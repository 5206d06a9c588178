//! The shifted components of a [`Deriv`](super::Deriv) triple by difference
//! identities, so that a divided difference keeps its correlations.
//!
//! `Du(f) = (f(u + du) - f(u)) / du` divides the difference of two enclosures by
//! a texel's step. Evaluated independently, `g(x)` and `g(xs)` (with `xs` the
//! shifted value) carry independent linearization errors `delta` each, and the
//! divided difference an error of `2 delta / du`: the order of the true spread
//! of the derivative, or more. Written as `g(xs) = g(x) + (a term in d = xs - x)`,
//! the shifted value shares `g(x)`'s error symbols, which cancel in the
//! difference; what remains is the correction term's own error, of the order of
//! `delta * |d|`, so the divided difference loses `delta * |d| / du` instead (for
//! `sin(2 pi 10 s)` over a texel of 1/512: 8 times less).
//!
//! The identities (`y = g(x)`, `r = g(xs)` evaluated directly):
//!
//! ```text
//! sqr:          xs^2      = y + d (x + xs)
//! recip:        1/xs      = y - d y r
//! sqrt:         sqrt(xs)  = y + d / (y + r)
//! inversesqrt:  1/sqrt(xs) = y - d (y r)^2 / (y + r)
//! exp:          exp(xs)   = y exp(d)
//! ln:           ln(xs)    = y + ln(1 + d / x)
//! sin:          sin(xs)   = y cos(d) + cos(x) sin(d)
//! cos:          cos(xs)   = y cos(d) - sin(x) sin(d)
//! mul:          as bs     = y + a (bs - b) + (as - a) bs
//! div:          as / bs   = y + ((as - a) - y (bs - b)) / bs
//! ```
//!
//! Each is exact mathematics evaluated in the carrier's sound arithmetic, so
//! the shifted value it gives encloses `g` at the shifted point as the direct
//! one does. Where the shift `d` is nearly certain (its radius at most a
//! quarter of the argument's, as for a surface's `u + du`), the identity is
//! taken alone: its error is `delta |d|`-sized against the direct value's
//! independent `delta`. Otherwise (components that took different branches,
//! independent inputs) both are evaluated and [`pick`] keeps whichever lies
//! closer to `y` (the narrower difference). Only carriers whose forms share error symbols between
//! values ([`Scalar::CORRELATED`]: the sparse affine form) gain from this; on the
//! others the shifted components are evaluated directly, as before.

use crate::{Interval, Scalar};

/// Of two enclosures of `g` at a shifted point, the one whose difference from
/// `y = g(x)` is the narrower (the direct one when they tie or the identity's is
/// unbounded).
#[inline]
pub(super) fn pick<S: Scalar>(y: &S, direct: S, identity: S) -> S {
    let wd = direct.sub_ref(y).bounds().width();
    let wi = identity.sub_ref(y).bounds().width();
    if wi < wd {
        identity
    } else {
        direct
    }
}

/// The radius of `x`'s enclosure.
#[inline]
fn radius<S: Scalar>(x: &S) -> f64 {
    0.5 * x.bounds().width()
}

/// Whether a shift with bounds `d` is exactly 0.
#[inline]
fn is_zero(d: &Interval) -> bool {
    d.lo() == 0.0 && d.hi() == 0.0
}

/// Whether a shift with bounds `d` of `x` is certain enough for the identity
/// alone.
#[inline]
fn nearly_certain<S: Scalar>(d: &Interval, x: &S) -> bool {
    0.5 * d.width() <= 0.25 * radius(x)
}

/// `g(xs)` for a shifted component `xs` of the main value `x` with `y = g(x)`:
/// `y` itself where `xs - x` is exactly 0 (the value does not move along this
/// step), the direct `g(xs)` on uncorrelated carriers, else
/// `identity(d, r)` with `d = xs - x` and `r` giving the direct `g(xs)` (see
/// the module docs for when the direct value is compared).
#[inline]
pub(super) fn shifted<S: Scalar>(
    x: &S,
    xs: &S,
    y: &S,
    g: impl Fn(&S) -> S,
    identity: impl FnOnce(&S, &dyn Fn() -> S) -> S,
) -> S {
    if !S::CORRELATED {
        return g(xs);
    }
    let d = xs.sub_ref(x);
    let bd = d.bounds();
    if is_zero(&bd) {
        return y.clone();
    }
    if nearly_certain(&bd, x) {
        return identity(&d, &|| g(xs));
    }
    let r = g(xs);
    let via = identity(&d, &|| r.clone());
    pick(y, r, via)
}

/// [`shifted`] for a function of two values: `g(as, bs)` for the shifted
/// components `as`, `bs` of `a`, `b`, with `y = g(a, b)`; `identity(da, db)`
/// with `da = as - a`, `db = bs - b`.
#[inline]
pub(super) fn shifted2<S: Scalar>(
    a: &S,
    a_s: &S,
    b: &S,
    b_s: &S,
    y: &S,
    g: impl Fn(&S, &S) -> S,
    identity: impl FnOnce(&S, &S) -> S,
) -> S {
    if !S::CORRELATED {
        return g(a_s, b_s);
    }
    let da = a_s.sub_ref(a);
    let db = b_s.sub_ref(b);
    // Each difference's bounds once (a sparse form's radius is a sum over its terms).
    let (bda, bdb) = (da.bounds(), db.bounds());
    if is_zero(&bda) && is_zero(&bdb) {
        return y.clone();
    }
    if nearly_certain(&bda, a) && nearly_certain(&bdb, b) {
        return identity(&da, &db);
    }
    let r = g(a_s, b_s);
    let via = identity(&da, &db);
    pick(y, r, via)
}

/// Whether `x` and its shifted component `xs` are the same exact number (a
/// constant factor, such as an octave's frequency).
#[inline]
fn same_constant<S: Scalar>(x: &S, xs: &S) -> bool {
    let b = x.bounds();
    if b.lo() != b.hi() {
        // Most factors are not constants: `xs`'s bounds are not needed.
        return false;
    }
    let bs = xs.bounds();
    bs.lo() == bs.hi() && b.lo() == bs.lo()
}

/// `as bs` for the shifted components of `a`, `b` with `y = a b`:
/// `y + a (bs - b) + (as - a) bs`; by a constant `c` (in both components),
/// `as c` itself: a scaling keeps every correlation `as` has, and costs one
/// operation instead of the identity's four.
#[inline]
pub(super) fn product<S: Scalar>(a: &S, b: &S, a_s: &S, b_s: &S, y: &S) -> S {
    if same_constant(b, b_s) || same_constant(a, a_s) {
        return a_s.mul_ref(b_s);
    }
    shifted2(
        a,
        a_s,
        b,
        b_s,
        y,
        |p, q| p.mul_ref(q),
        |da, db| y.add_ref(&a.mul_ref(db)).add_ref(&da.mul_ref(b_s)),
    )
}

/// `as / bs` for the shifted components of `a`, `b` with `y = a / b`:
/// `y + ((as - a) - y (bs - b)) / bs`; by a constant divisor, `as / c` itself
/// (as [`product`]).
#[inline]
pub(super) fn quotient<S: Scalar>(a: &S, b: &S, a_s: &S, b_s: &S, y: &S) -> S {
    if same_constant(b, b_s) {
        return a_s.div_ref(b_s);
    }
    shifted2(
        a,
        a_s,
        b,
        b_s,
        y,
        |p, q| p.div_ref(q),
        |da, db| y.add_ref(&da.sub_ref(&y.mul_ref(db)).div_ref(b_s)),
    )
}
