//! Texel-sized ranges: `sin`, `cos`, `sqrt`, `inversesqrt`, `exp`, `ln` and `x^p` by a
//! second-order Taylor bound instead of the convex/concave pieces of `approx.rs`.
//!
//! With `m` the middle of the range and `r` its radius, for every `x` in it
//! `f(x) = f(m) + f'(m) (x - m) + f''(xi) (x - m)^2 / 2` with `xi` in the range.
//! For `sin` and `cos`, `f'' = -f` with `|f''| <= 1`, so `f''(xi)` lies in
//! `-(f(m) +- (|f'(m)| r + r^2 / 2))` (ranges of radius up to 1/32). The
//! line `alpha x + zeta` with the slope `alpha = f'(m)` (rounded) then misses
//! `f` by
//! `g(x) = f(m) - alpha m + (f'(m) - alpha)(x - m) + f''(xi)(x - m)^2 / 2`,
//! enclosed in outward-rounded interval arithmetic; `zeta` is its middle and
//! `delta` its radius. Where `f''` keeps its sign over the range (all but the
//! ranges that hold a zero of `f`) the quadratic term spans `[0, |f''| r^2 / 2]`,
//! so the error is `|f''| r^2 / 4` either side: the minimax line's, at a
//! fraction of the cost (two correctly rounded values and a dozen roundings,
//! against the pieces' tangent points and extremum tests).
//!
//! The other functions are monotone with a second derivative of one sign, and
//! the range is small *relative to its middle* (`r <= m / 128` with `m` in
//! `[1e-100, 1e100]`; for `exp`, `r <= 1/128` with `|m| <= 700`, so that no
//! bound overflows or underflows), so `f''` over it is `f''(m)` times a factor within a few
//! multiples of `rho = r / m` of 1 (each bound below is the tangent or the
//! secant of a convex function of `rho` on `[0, 1/128]`):
//!
//! | f | f(m), f'(m) | f'' over the range |
//! |---|---|---|
//! | `sqrt` | `s = sqrt(m)` (correctly rounded), `1 / 2s` | `-m^(-3/2) / 4 * [1 - 1.5 rho, 1 + 1.6 rho]` |
//! | `inversesqrt` | `q = 1 / s`, `-q^3 / 2` | `3 q^5 / 4 * [1 - 2.5 rho, 1 + 2.6 rho]` |
//! | `exp` | `e = exp(m)`, `e` | `e * [1 - r, 1 + 1.01 r]` |
//! | `ln` | `ln(m)`, `1 / m` | `-m^(-2) * [1 - 2 rho, 1 + 2.1 rho]` |
//!
//! `x^p` (`powf` with a constant exponent, [`pow`]) takes the same kind of line
//! with `f'' = p (p - 1) m^(p-2) (t / m)^(p-2)` bounded for `|p - 2| rho <= 1/2`,
//! and the image's clip from the ends' expansions ([`pow_line`]).

use super::form::Form;
use crate::correct;
use crate::round::{down_finite, up_finite};

// Outward steps without `next_up`'s branches (`round::up_finite`: at least
// one float, at most three). Every bound below starts from finite values and
// is checked finite before it is used: an overflow on the way gives an
// infinity or a NaN that reaches that check (the only `min` and `max` that
// could swallow a NaN clip a product's bound by 0, where 0 is the bound
// anyway), and the line is refused.
use crate::round::finite::{
    add_down, add_up, div_down, div_up, mul_down, mul_up, sub_down, sub_up,
};

/// Bounds of the exact value of a correctly rounded result `v` (finite here:
/// the functions' arguments are inside their finite ranges).
#[inline(always)]
fn widen(v: f64) -> (f64, f64) {
    (down_finite(v), up_finite(v))
}

/// Ranges of at most this radius take the Taylor path: the dropped third-order
/// slack (`r^3` against the error's `r^2 / 4`) stays below 1 %.
pub(crate) const SMALL: f64 = 1.0 / 128.0;

/// Ranges of at most this radius take the Taylor line for `sin` and `cos`:
/// their second derivative is bounded within about `r` of its middle value
/// ([`sinusoid_line`]), so the line's radius stays within `1 + r^2 / 2` of
/// the minimax line's (1.0018 at 1/16, 1.0074 at 1/8: the unit test). The
/// sphere's angles at 128^2 and finer and the fixed chain's `sin` take it.
/// Not higher: measured at 1/16, bump's `sin(20 pi s)` (radius 0.061 at
/// 512^2) lost 0.0004 of its `within_1`, with the image's clip as without
/// it (the line's slope `f'(m)` against the minimax line's).
pub(crate) const SMALL_SINUSOID: f64 = 1.0 / 32.0;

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
    /// `self * t` for a non-negative `t` (`self` of any sign).
    fn times_nonneg(self, t: Iv) -> Iv {
        debug_assert!(t.lo >= 0.0);
        Iv {
            lo: mul_down(self.lo, t.lo).min(mul_down(self.lo, t.hi)),
            hi: mul_up(self.hi, t.lo).max(mul_up(self.hi, t.hi)),
        }
    }
    /// `self * o` for non-negative intervals.
    fn mul_pos(self, o: Iv) -> Iv {
        debug_assert!(self.lo >= 0.0 && o.lo >= 0.0);
        Iv {
            lo: mul_down(self.lo, o.lo),
            hi: mul_up(self.hi, o.hi),
        }
    }
    fn neg(self) -> Iv {
        Iv {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
    /// `self * o` for intervals of any sign: the hull of the four corners.
    fn mul(self, o: Iv) -> Iv {
        let (a, b, c, d) = (self.lo, self.hi, o.lo, o.hi);
        Iv {
            lo: mul_down(a, c)
                .min(mul_down(a, d))
                .min(mul_down(b, c).min(mul_down(b, d))),
            hi: mul_up(a, c)
                .max(mul_up(a, d))
                .max(mul_up(b, c).max(mul_up(b, d))),
        }
    }
    /// `self / m` for `m > 0`.
    fn over_pos(self, m: f64) -> Iv {
        debug_assert!(m > 0.0);
        Iv {
            lo: div_down(self.lo, m),
            hi: div_up(self.hi, m),
        }
    }
}

/// `c / b` for a constant `c > 0` and `b > 0`, outward.
fn div_pos(c: f64, b: Iv) -> Iv {
    debug_assert!(c > 0.0 && b.lo > 0.0);
    Iv {
        lo: div_down(c, b.hi),
        hi: div_up(c, b.lo),
    }
}

/// The middle and radius of `[a, b]` and `rho = r / m`, when the range is
/// small relative to its middle (`rho <= 1/128`) and `m` lies in
/// `[1e-100, 1e100]`, where the powers of `m` the bounds use (up to `m^-5/2`)
/// are normal numbers.
fn relative_range(a: f64, b: f64) -> Option<(f64, f64, f64)> {
    let m = 0.5 * a + 0.5 * b;
    let r = sub_up(b, m).max(sub_up(m, a));
    let rho = div_up(r, m);
    ((1e-100..=1e100).contains(&m) && rho <= SMALL).then_some((m, r, rho))
}

/// The line of a function with value `f`, slope `d1` at the middle `m` and
/// second derivative within `d2` over the range of radius `r` (module docs).
fn line(m: f64, r: f64, f: Iv, d1: Iv, d2: Iv) -> Option<(f64, f64, f64)> {
    // An overflowed derivative (a range near 0 or far out) has no line here.
    if ![f, d1, d2]
        .iter()
        .all(|v| v.lo.is_finite() && v.hi.is_finite())
    {
        return None;
    }
    let alpha = 0.5 * d1.lo + 0.5 * d1.hi;
    let half_sq = Iv {
        lo: 0.0,
        hi: mul_up(0.5, mul_up(r, r)),
    };
    let am = Iv::new((mul_down(alpha, m), mul_up(alpha, m)));
    // (f'(m) - alpha) (x - m) with |x - m| <= r: symmetric.
    let slope_gap = d1.sub(Iv::point(alpha));
    let tilt = mul_up(slope_gap.lo.abs().max(slope_gap.hi.abs()), r);
    // f'' (x - m)^2 / 2 with (x - m)^2 / 2 in [0, h].
    let curve = Iv {
        lo: mul_down(d2.lo, half_sq.hi).min(0.0),
        hi: mul_up(d2.hi, half_sq.hi).max(0.0),
    };
    let g = f
        .sub(am)
        .add(Iv {
            lo: -tilt,
            hi: tilt,
        })
        .add(curve);
    if !(alpha.is_finite() && g.lo.is_finite() && g.hi.is_finite()) {
        return None;
    }
    let zeta = 0.5 * g.lo + 0.5 * g.hi;
    let delta = sub_up(g.hi, zeta).max(sub_up(zeta, g.lo));
    Some((alpha, zeta, delta))
}

/// `1 +- c rho` as `[1 - lo rho, 1 + hi rho]`, outward.
fn near_one(rho: f64, lo: f64, hi: f64) -> Iv {
    Iv {
        lo: sub_down(1.0, mul_up(lo, rho)),
        hi: add_up(1.0, mul_up(hi, rho)),
    }
}

/// Which smooth function [`smooth`] approximates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Smooth {
    Sqrt,
    InverseSqrt,
    Exp,
    Ln,
}

/// `(alpha, zeta, delta)` for `f` over `[a, b]` (module docs), or `None` when
/// the range is not small enough (or not inside the domain).
fn smooth_line(a: f64, b: f64, f: Smooth) -> Option<(f64, f64, f64)> {
    if f == Smooth::Exp {
        let m = 0.5 * a + 0.5 * b;
        let r = sub_up(b, m).max(sub_up(m, a));
        if !(r <= SMALL && (-700.0..=700.0).contains(&m)) {
            return None;
        }
        let e = Iv::new(widen(correct::exp(m)));
        let d2 = e.mul_pos(Iv {
            lo: sub_down(1.0, r),
            hi: add_up(1.0, mul_up(1.01, r)),
        });
        return line(m, r, e, e, d2);
    }
    let (m, r, rho) = relative_range(a, b)?;
    let mi = Iv::point(m);
    let s = Iv::new(widen(m.sqrt()));
    match f {
        Smooth::Sqrt => {
            let d1 = div_pos(0.5, s);
            let m32 = div_pos(0.25, mi.mul_pos(s));
            line(m, r, s, d1, m32.mul_pos(near_one(rho, 1.5, 1.6)).neg())
        }
        Smooth::InverseSqrt => {
            let q = div_pos(1.0, s);
            let q3 = q.mul_pos(q).mul_pos(q);
            let d1 = q3.mul_pos(Iv::point(0.5)).neg();
            let d2 = q3.mul_pos(q).mul_pos(q).mul_pos(Iv::point(0.75));
            line(m, r, q, d1, d2.mul_pos(near_one(rho, 2.5, 2.6)))
        }
        Smooth::Ln => {
            let d1 = div_pos(1.0, mi);
            let d2 = d1.mul_pos(d1).mul_pos(near_one(rho, 2.0, 2.1)).neg();
            line(m, r, Iv::new(widen(correct::ln(m))), d1, d2)
        }
        Smooth::Exp => unreachable!("handled above"),
    }
}

/// `f(x)` by the Taylor line when `x`'s range is small enough (module docs);
/// `None` otherwise, and for the entire form or a constant.
pub(crate) fn smooth<F: Form>(x: &F, f: Smooth) -> Option<F> {
    by_line(x, |a, b| smooth_line(a, b, f).map(|line| (line, None)))
}

/// A line `(alpha, zeta, delta)` and, where known, an enclosure of the
/// function's image over the range (mixed mode's clip).
type Line = ((f64, f64, f64), Option<(f64, f64)>);

/// `x^p` (`p` finite, not 0 or 1) by the Taylor line when `x`'s range is
/// small relative to its middle ([`relative_range`], so `x > 0`); `None`
/// otherwise. One correctly rounded `m^p` instead of the pieces' three.
pub(crate) fn pow<F: Form>(x: &F, p: f64) -> Option<F> {
    by_line(x, |a, b| pow_line(a, b, p))
}

/// The line of `x^p` over `[a, b]` and the image's enclosure.
///
/// With `f = m^p` (correctly rounded), `f' = p m^(p-1) = p f / m`, and over
/// the range `f'' = p (p - 1) t^(p-2) = p (p - 1) f / m^2 (t / m)^q`, `q = p - 2`,
/// `t / m` in `[1 - rho, 1 + rho]`. The factor `(1 + s)^q`, `|s| <= rho`, lies in
/// `[1 - q rho, 1 + q rho + (q rho)^2]` for `q >= 1` (Bernoulli below, `e^y <=
/// 1 + y + y^2` for `0 <= y <= 1` above), in `[1 - rho, 1 + rho]` for `0 <= q < 1`,
/// and in `[1 + q rho, 1 + y + y^2]` with `y = |q| rho / (1 - rho)` for `q < 0`;
/// `|q| rho <= 1/2` is required. `x^p` is monotone for `x > 0`, so its image is
/// the hull of the ends' values, each enclosed by the expansion
/// `f -+ f' t + f'' t^2 / 2` at its distance `t` from `m` (nearly the exact
/// image, as the pieces give, without their two further powers).
fn pow_line(a: f64, b: f64, p: f64) -> Option<Line> {
    if !p.is_finite() || p == 0.0 || p == 1.0 {
        return None;
    }
    let (m, r, rho) = relative_range(a, b)?;
    let q = p - 2.0;
    let qr = mul_up(q.abs(), rho);
    if qr.is_nan() || qr > 0.5 {
        return None;
    }
    let factor = if q >= 1.0 {
        Iv::new((sub_down(1.0, qr), add_up(add_up(1.0, qr), mul_up(qr, qr))))
    } else if q >= 0.0 {
        near_one(rho, 1.0, 1.0)
    } else {
        let y = div_up(qr, sub_down(1.0, rho));
        Iv::new((sub_down(1.0, qr), add_up(add_up(1.0, y), mul_up(y, y))))
    };
    let f = Iv::new(widen(correct::pow(m, p)));
    let d1 = f.mul(Iv::point(p)).over_pos(m);
    let pm1 = Iv::new((sub_down(p, 1.0), sub_up(p, 1.0)));
    let d2 = f
        .mul(Iv::point(p))
        .mul(pm1)
        .over_pos(m)
        .over_pos(m)
        .mul(factor);
    let line = line(m, r, f, d1, d2)?;
    // The ends' values, at distances ta = m - a, tb = b - m (each within a float of r).
    let end = |t: Iv, sign: f64| {
        let half_sq = Iv::new((
            mul_down(0.5, mul_down(t.lo, t.lo)),
            mul_up(0.5, mul_up(t.hi, t.hi)),
        ));
        let slope_part = d1.mul(t.mul(Iv::point(sign)));
        f.add(slope_part).add(d2.mul(half_sq))
    };
    let ta = Iv::new((sub_down(m, a).max(0.0), sub_up(m, a)));
    let tb = Iv::new((sub_down(b, m).max(0.0), sub_up(b, m)));
    let (fa, fb) = (end(ta, -1.0), end(tb, 1.0));
    let (lo, hi) = (fa.lo.min(fb.lo), fa.hi.max(fb.hi));
    let image = (lo.is_finite() && hi.is_finite()).then_some((lo.max(0.0), hi));
    Some((line, image))
}

/// `x` through the line `line(a, b)` gives for its range `[a, b]`, clipped to
/// the image it gives with it; `None` for the entire form, a constant, or a
/// range the line refuses.
fn by_line<F: Form>(x: &F, line: impl FnOnce(f64, f64) -> Option<Line>) -> Option<F> {
    if x.is_entire() || x.is_point() {
        return None;
    }
    let (a, b) = x.lo_hi();
    Some(through_line(x, line(a, b)?))
}

/// `x` through the line, clipped to its image where one is given.
fn through_line<F: Form>(x: &F, ((alpha, zeta, delta), image): Line) -> F {
    let y = F::affine_approx(x, alpha, zeta, delta, x.dec());
    match image {
        Some((lo, hi)) => y.clip_to(lo, hi),
        None => y,
    }
}

/// `sin(x)` (`cos = false`) or `cos(x)` when `x`'s range has radius at most
/// [`SMALL_SINUSOID`] (the module docs); `None` otherwise, and for the entire form or a
/// constant (the caller's own cases).
pub(crate) fn sinusoid<F: Form>(x: &F, cos: bool) -> Option<F> {
    by_line(x, |a, b| sinusoid_line(a, b, cos))
}

/// `(alpha, zeta, delta)` with `|f(t) - alpha t - zeta| <= delta` for every `t`
/// in `[a, b]`, `f` = `sin` or `cos`, when `[a, b]` has radius at most
/// [`SMALL_SINUSOID`]; with it an enclosure of the image `f([a, b])` (mixed
/// mode's clip, as the pieces give).
///
/// `f'' = -f`, and over the range `f(xi) = f(m) + f'(m) (xi - m) + f''(eta)
/// (xi - m)^2 / 2` with `|f''| <= 1`, so `f''` lies in
/// `-(f(m) +- (|f'(m)| r + r^2 / 2))` (and in `[-1, 1]`): about `r^2` from
/// `-f(m)` where the range holds an extremum, `r` elsewhere, which keeps the
/// line within a fraction `r^2 / 4` of the minimax line's radius.
///
/// The image: at the distances `ta = m - a`, `tb = b - m` (each within a
/// float of `r`) the ends' values are
/// `f(m -+ t) = f(m) -+ f'(m) t - f(m) t^2 / 2 -+ f'''(xi) t^3 / 6` with
/// `|f'''| = |f'| <= min(1, |f'(m)| + r)`. Where `f` is monotone over the
/// range (`|f'(m)| > r`, as `|f''| <= 1`) they span the image, and the two
/// ends' quadratic terms nearly cancel in its width (`2 |f'(m)| r` and a
/// cubic term), which the line's bounds keep (about `|f(m)| r^2 / 2` more);
/// elsewhere an extremum `+-1` may lie inside, and the image runs from the
/// lower (upper) end's value to it.
fn sinusoid_line(a: f64, b: f64, cos: bool) -> Option<Line> {
    let centre = SinusoidCentre::of(a, b)?;
    if cos {
        centre.cos_line()
    } else {
        centre.sin_line()
    }
}

/// What the lines of `sin` and `cos` over one range share: the middle `m`,
/// the radius `r`, and enclosures of `sin m` and `cos m` from one correctly
/// rounded `sincos` (a caller that wants both functions of the same argument
/// pays for it once: [`sinusoid_pair`]).
struct SinusoidCentre {
    a: f64,
    b: f64,
    m: f64,
    r: f64,
    s: Iv,
    c: Iv,
}

impl SinusoidCentre {
    /// The centre of `[a, b]` when its radius is at most [`SMALL_SINUSOID`].
    fn of(a: f64, b: f64) -> Option<SinusoidCentre> {
        let m = 0.5 * a + 0.5 * b;
        let r = sub_up(b, m).max(sub_up(m, a));
        if r > SMALL_SINUSOID || r.is_nan() || !m.is_finite() {
            return None;
        }
        let (s, c) = correct::sin_cos(m);
        let (s, c) = (Iv::new(widen(s)), Iv::new(widen(c)));
        Some(SinusoidCentre { a, b, m, r, s, c })
    }

    /// `sin`'s line: value `sin m`, slope `cos m`.
    fn sin_line(&self) -> Option<Line> {
        self.line(self.s, self.c)
    }

    /// `cos`'s line: value `cos m`, slope `-sin m`.
    fn cos_line(&self) -> Option<Line> {
        self.line(self.c, self.s.neg())
    }

    /// The line of the sinusoid with value `f` and slope `d1` at `m`
    /// ([`sinusoid_line`]'s docs).
    fn line(&self, f: Iv, d1: Iv) -> Option<Line> {
        let SinusoidCentre { a, b, m, r, .. } = *self;
        sinusoid_line_at(a, b, m, r, f, d1)
    }
}

/// `sin(x)` and `cos(x)` together, from one [`SinusoidCentre`]: the same
/// forms as [`sinusoid`] gives for each, for one `sincos` and one range.
pub(crate) fn sinusoid_pair<F: Form>(x: &F) -> Option<(F, F)> {
    if x.is_entire() || x.is_point() {
        return None;
    }
    let (a, b) = x.lo_hi();
    let centre = SinusoidCentre::of(a, b)?;
    let (sin, cos) = (centre.sin_line(), centre.cos_line());
    Some((through_line(x, sin?), through_line(x, cos?)))
}

/// The body of [`sinusoid_line`] once the centre is known.
fn sinusoid_line_at(a: f64, b: f64, m: f64, r: f64, f: Iv, d1: Iv) -> Option<Line> {
    let slope = d1.lo.abs().max(d1.hi.abs());
    let drift = add_up(mul_up(slope, r), mul_up(0.5, mul_up(r, r)));
    let d2 = Iv {
        lo: sub_down(-f.hi, drift).max(-1.0),
        hi: add_up(-f.lo, drift).min(1.0),
    };
    let line = line(m, r, f, d1, d2)?;
    // The image cuts about `|f(m)| r^2 / 2` off the line's bounds of width at
    // least `2 |f'(m)| r`: under mixed mode's KEEP_FRACTION (1/16) wherever
    // `|f'(m)| > 4 r`, so it is computed only nearer an extremum.
    if d1.lo > 4.0 * r || d1.hi < -4.0 * r {
        return Some((line, None));
    }
    // |f'''| = |f'| <= |f'(m)| + r over the range (|f''''| <= 1).
    let third = add_up(slope, r).min(1.0);
    let ta = Iv::new((sub_down(m, a).max(0.0), sub_up(m, a)));
    let tb = Iv::new((sub_down(b, m).max(0.0), sub_up(b, m)));
    let end = |t: Iv, sign: f64| {
        let half_sq = Iv::new((
            mul_down(0.5, mul_down(t.lo, t.lo)),
            mul_up(0.5, mul_up(t.hi, t.hi)),
        ));
        let cubic = mul_up(
            mul_up(mul_up(t.hi, t.hi), mul_up(t.hi, 1.0 / 6.0 + f64::EPSILON)),
            third,
        );
        let slope_part = d1.times_nonneg(t);
        let slope_part = if sign < 0.0 {
            slope_part.neg()
        } else {
            slope_part
        };
        f.add(slope_part)
            .sub(f.times_nonneg(half_sq))
            .add(Iv::new((-cubic, cubic)))
    };
    let (fa, fb) = (end(ta, -1.0), end(tb, 1.0));
    let ends = (fa.lo.min(fb.lo), fa.hi.max(fb.hi));
    // Monotone: the ends span the image. Otherwise `|f'(m)| <= r <= 1/32`
    // puts `|f|` above 0.999 over the range, so `f''` keeps the sign of `-f`
    // and only one extremum (of value +-1) can lie inside.
    let image = if d1.lo > r || d1.hi < -r {
        Some(ends)
    } else if f.lo > 0.0 {
        Some((ends.0, 1.0))
    } else if f.hi < 0.0 {
        Some((-1.0, ends.1))
    } else {
        None
    }
    .map(|(lo, hi)| (lo.max(-1.0), hi.min(1.0)));
    Some((line, image))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Affine;

    /// A double-double value `(hi, lo)`, for comparisons that must not round.
    type Dd = (f64, f64);

    fn dd_sum(a: Dd, b: Dd) -> Dd {
        let s = a.0 + b.0;
        let bb = s - a.0;
        let e = (a.0 - (s - bb)) + (b.0 - bb) + a.1 + b.1;
        let h = s + e;
        (h, e - (h - s))
    }

    fn dd_prod(a: f64, b: f64) -> Dd {
        let p = a * b;
        (p, a.mul_add(b, -p))
    }

    fn dd_neg(a: Dd) -> Dd {
        (-a.0, -a.1)
    }

    /// The Taylor line against the pieces' minimax line on texel-sized ranges
    /// over several periods: never more than 1 % wider, and it holds the exact
    /// values at dense points (`|f(t) - alpha t - zeta| <= delta`).
    #[test]
    fn as_tight_as_the_pieces_and_sound() {
        let (mut worst, mut worst_bounds): (f64, f64) = (0.0, 0.0);
        for k in 0..4000 {
            let m = -20.0 + 40.0 * (k as f64 * 0.618_033_988_75).fract();
            let r = SMALL_SINUSOID * ((k % 7) as f64 + 0.5) / 7.5;
            let x = Affine::from_range(m - r, m + r);
            for cos in [false, true] {
                let fast = sinusoid(&x, cos).expect("a small range");
                let slow = if cos {
                    super::super::trig::cos_by_pieces(&x)
                } else {
                    super::super::trig::sin_by_pieces(&x)
                };
                // The lines themselves: the forms' own radii (mixed mode clips
                // the pieces' result to the exact image as well).
                let (wf, ws) = (fast.radius(), slow.radius());
                worst = worst.max(wf / ws);
                assert!(
                    wf <= 1.01 * ws + 1e-15,
                    "{m} +- {r} cos={cos}: {wf} vs {ws}"
                );
                // The bounds, with the image's clip on both: as tight as the
                // pieces' exact image, to a few parts in 10^4 (the cubic terms).
                let (bf, bs) = (fast.bounds().width(), slow.bounds().width());
                worst_bounds = worst_bounds.max(bf / bs);
                assert!(
                    bf <= 1.001 * bs + 1e-15,
                    "{m} +- {r} cos={cos}: bounds {bf} vs {bs}"
                );
                let ((alpha, zeta, delta), image) = sinusoid_line(m - r, m + r, cos).unwrap();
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
                    if let Some((lo, hi)) = image {
                        assert!(
                            lo <= exact && exact <= hi,
                            "{m} +- {r}: {exact} outside [{lo}, {hi}]"
                        );
                    }
                }
            }
        }
        eprintln!("Taylor / pieces width, worst: {worst:.5}; bounds {worst_bounds:.5}");
    }

    /// The smooth functions' lines against the pieces on ranges small relative
    /// to their middle, from 1e-3 to 1e3 (exp: -30 to 30): never more than 1 %
    /// wider, and holding the exact values at dense points.
    #[test]
    fn smooth_lines_as_tight_as_the_pieces_and_sound() {
        use super::super::elementary as el;
        type Case = (Smooth, fn(&Affine) -> Affine, fn(f64) -> f64);
        let cases: [Case; 4] = [
            (Smooth::Sqrt, el::sqrt_by_pieces, f64::sqrt),
            (Smooth::InverseSqrt, el::inversesqrt_by_pieces, |t| {
                1.0 / t.sqrt()
            }),
            (Smooth::Exp, el::exp_by_pieces, correct::exp),
            (Smooth::Ln, el::ln_by_pieces, correct::ln),
        ];
        for (f, pieces, exact) in cases {
            let mut worst: f64 = 0.0;
            for k in 0..3000 {
                let w = (k as f64 * 0.618_033_988_75).fract();
                let m = if f == Smooth::Exp {
                    -30.0 + 60.0 * w
                } else {
                    10f64.powf(-3.0 + 6.0 * w)
                };
                let scale = if f == Smooth::Exp { 1.0 } else { m };
                let r = SMALL * scale * ((k % 7) as f64 + 0.5) / 7.5;
                let x = Affine::from_range(m - r, m + r);
                let fast = smooth(&x, f).expect("a small range");
                let slow = pieces(&x);
                let (wf, ws) = (fast.bounds().width(), slow.bounds().width());
                worst = worst.max(wf / ws);
                assert!(wf <= 1.01 * ws + 1e-300, "{f:?} {m} +- {r}: {wf} vs {ws}");
                let (alpha, zeta, delta) = smooth_line(m - r, m + r, f).unwrap();
                for j in 0..=32 {
                    let t = m - r + 2.0 * r * j as f64 / 32.0;
                    let v = exact(t);
                    let line = alpha * t + zeta;
                    // `v` is within an ulp of the exact value; the line's own
                    // evaluation here rounds twice.
                    let slack = 4.0 * f64::EPSILON * (v.abs() + (alpha * t).abs() + zeta.abs());
                    assert!((v - line).abs() <= delta + slack, "{f:?} {m} +- {r} at {t}");
                }
            }
            eprintln!("{f:?}: Taylor / pieces width, worst {worst:.5}");
        }
    }

    /// `x^p` by the Taylor line on ranges small relative to their middle,
    /// from 1e-3 to 1e3, for the exponents shaders use (`1 / roughness` among
    /// them): the values at dense points within the line's `delta` and inside
    /// its image; the bounds and the radius within 1 % of the pieces' (the
    /// minimax line), and the bounds within 5 % of the exact image (the
    /// interval power of the range).
    #[test]
    fn pow_lines_are_sound_and_as_tight_as_the_pieces() {
        use crate::Interval;
        for p in [
            3.0,
            4.0,
            5.0,
            10.0,
            1.0 / 0.3,
            2.5,
            1.5,
            0.3,
            -0.7,
            -2.0,
            -3.0,
            7.0,
        ] {
            let (mut worst_bounds, mut worst_radius): (f64, f64) = (0.0, 0.0);
            for k in 0..3000 {
                let w = (k as f64 * 0.618_033_988_75).fract();
                let m = 10f64.powf(-3.0 + 6.0 * w);
                let r = SMALL * m * ((k % 7) as f64 + 0.5) / 7.5;
                let x = Affine::from_range(m - r, m + r);
                let Some(fast) = pow(&x, p) else {
                    continue;
                };
                let slow = super::super::elementary::powf_by_pieces(&x, p);
                let (bf, bs) = (fast.bounds().width(), slow.bounds().width());
                worst_bounds = worst_bounds.max(bf / bs);
                assert!(
                    bf <= 1.01 * bs + 1e-300,
                    "{p}: {m} +- {r}: bounds {bf} vs {bs}"
                );
                worst_radius = worst_radius.max(fast.radius() / slow.radius());
                assert!(
                    fast.radius() <= 1.01 * slow.radius() + 1e-300,
                    "{p}: {m} +- {r}"
                );
                // Never wider than the exact image by more than the line's curvature
                // part (mixed mode keeps an image that cuts at least 1/16).
                let exact = Interval::new(m - r, m + r).powf(p);
                assert!(
                    bf <= 1.05 * exact.width() + 1e-300,
                    "{p}: {m} +- {r}: {bf} vs {exact:?}"
                );
                let ((alpha, zeta, delta), image) = pow_line(m - r, m + r, p).unwrap();
                let (lo, hi) = image.unwrap();
                for j in 0..=32 {
                    let t = m - r + 2.0 * r * j as f64 / 32.0;
                    let v = correct::pow(t, p);
                    // `v` is within half an ulp of the exact value; the line's value in
                    // double-double.
                    let gap = dd_sum((v, 0.0), dd_neg(dd_sum(dd_prod(alpha, t), (zeta, 0.0))));
                    let slack = v.abs() * f64::EPSILON / 2.0 + 1e-300;
                    assert!(gap.0.abs() <= delta + slack, "{p}: {m} +- {r} at {t}");
                    assert!(
                        lo <= v * (1.0 + f64::EPSILON) && v * (1.0 - f64::EPSILON) <= hi,
                        "{p}: {v} outside [{lo}, {hi}]"
                    );
                }
            }
            eprintln!(
                "pow {p}: bounds / pieces {worst_bounds:.5}, radius / pieces {worst_radius:.5}"
            );
        }
    }

    /// Near the ends of the floating-point range (`r^2` underflowing, `f''`
    /// overflowing) a line is either refused or still holds the values.
    #[test]
    fn smooth_lines_at_extreme_magnitudes() {
        for f in [Smooth::Sqrt, Smooth::InverseSqrt, Smooth::Ln, Smooth::Exp] {
            for e in -307..308 {
                for rel in [1e-300, 1e-20, 1e-10, 1e-5, 1e-3, 7e-3] {
                    let m = 10f64.powi(e) * 1.2345;
                    let r = if f == Smooth::Exp { rel } else { m * rel };
                    let (a, b) = (m - r, m + r);
                    let Some((alpha, zeta, delta)) = smooth_line(a, b, f) else {
                        continue;
                    };
                    for t in [a, 0.5 * a + 0.5 * b, b] {
                        let v = match f {
                            Smooth::Sqrt => t.sqrt(),
                            Smooth::InverseSqrt => 1.0 / t.sqrt(),
                            Smooth::Ln => correct::ln(t),
                            Smooth::Exp => correct::exp(t),
                        };
                        let line = alpha * t + zeta;
                        let slack = 4.0 * f64::EPSILON * (v.abs() + (alpha * t).abs() + zeta.abs());
                        assert!(
                            (v - line).abs() <= delta + slack,
                            "{f:?} m={m:e} r={r:e} t={t:e}: {v} vs {line} +- {delta}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn smooth_lines_refuse_wide_or_outside_ranges() {
        assert!(smooth(&Affine::from_range(1.0, 1.1), Smooth::Sqrt).is_none());
        assert!(smooth(&Affine::from_range(-1e-3, 1e-3), Smooth::InverseSqrt).is_none());
        assert!(smooth(&Affine::from_range(0.0, 1e-9), Smooth::Ln).is_none());
        assert!(smooth(&Affine::from_range(1000.0, 1000.001), Smooth::Exp).is_none());
        assert!(smooth(&Affine::constant(2.0), Smooth::Sqrt).is_none());
    }

    #[test]
    fn large_or_special_ranges_take_the_pieces() {
        assert!(sinusoid(&Affine::from_range(0.0, 0.06), false).is_some());
        assert!(sinusoid(&Affine::from_range(0.0, 0.07), false).is_none());
        assert!(sinusoid(&Affine::entire(), true).is_none());
        assert!(sinusoid(&Affine::constant(0.3), true).is_none());
    }
}
