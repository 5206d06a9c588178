//! `spline(basis, x, k0, k1, ...)`: RenderMan's cubic splines through knots, for
//! floats and colours, with the bases `"catmullrom"` (the default), `"bspline"`,
//! `"bezier"`, `"hermite"` and `"linear"`.
//!
//! # Definition (RISpec 3.2, section 15.1)
//! A basis is a 4x4 matrix `M` and a step. With `n` knots there are
//! `nseg = (n - 4) / step + 1` segments; `x` is clamped to `[0, 1]`, `u = x * nseg`,
//! the segment is `i = min(floor(u), nseg - 1)` and the local parameter
//! `t = u - i`. The value is `[t^3 t^2 t 1] M [k_{i step} .. k_{i step + 3}]^T`.
//! Catmull-Rom and linear interpolate `k_1 .. k_{n-2}` (the first and last knots
//! only shape the ends); B-spline approximates; Bezier takes 3 knots per segment
//! (shared ends), Hermite 2 (value, tangent pairs).
//!
//! # Over ranges: per segment
//! A range `x` may cover several segments. Each covered segment `i` is evaluated
//! with `t_i = clamp(u - i, 0, 1)` (for the points of `x` inside segment `i` the
//! clamp is the identity, so the piece encloses them), as a Horner polynomial in
//! the scalar's own arithmetic (on affine forms the result stays correlated with
//! `x`'s symbols). The pieces are merged left to right with the mask
//! `step(i, u)` and [`Scalar::select`](affine_core::Scalar::select): on points
//! that picks the segment exactly, on ranges it takes the hull / affine join of
//! the pieces that can occur. Which segments are covered comes from
//! [`Real::extent`](crate::Real::extent), so a `Deriv` carrier's three
//! evaluations are each in a covered segment.

use affine_core::{Color, Interval, Scalar};
use smallvec::SmallVec;

use crate::Real;

/// A spline basis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Basis {
    /// Catmull-Rom (interpolating; RenderMan's default).
    CatmullRom,
    /// Uniform cubic B-spline (approximating, C2).
    BSpline,
    /// Cubic Bezier (3 knots per segment).
    Bezier,
    /// Cubic Hermite (value, tangent pairs: 2 knots per segment).
    Hermite,
    /// Piecewise linear between `k_1 .. k_{n-2}`.
    Linear,
}

impl Basis {
    /// Every basis with its RenderMan name.
    pub const ALL: [(Basis, &'static str); 5] = [
        (Basis::CatmullRom, "catmull-rom"),
        (Basis::BSpline, "b-spline"),
        (Basis::Bezier, "bezier"),
        (Basis::Hermite, "hermite"),
        (Basis::Linear, "linear"),
    ];

    /// The basis called `name`. Accepts RenderMan's spellings (`"catmull-rom"`,
    /// `"catmullrom"`, `"b-spline"`, `"bspline"`, `"bezier"`, `"hermite"`, `"linear"`).
    pub fn from_name(name: &str) -> Option<Basis> {
        match name {
            "catmull-rom" | "catmullrom" => Some(Basis::CatmullRom),
            "b-spline" | "bspline" => Some(Basis::BSpline),
            "bezier" => Some(Basis::Bezier),
            "hermite" => Some(Basis::Hermite),
            "linear" => Some(Basis::Linear),
            _ => None,
        }
    }

    /// Knots consumed per segment after the first four.
    pub fn step(self) -> usize {
        match self {
            Basis::Bezier => 3,
            Basis::Hermite => 2,
            _ => 1,
        }
    }

    /// Whether `n` knots make whole segments (`n >= 4`, `(n - 4) % step == 0`).
    pub fn valid_knots(self, n: usize) -> bool {
        n >= 4 && (n - 4) % self.step() == 0
    }

    /// The number of segments for `n` valid knots.
    pub fn segments(self, n: usize) -> usize {
        (n - 4) / self.step() + 1
    }

    /// The basis matrix, rows for `t^3, t^2, t, 1`. Every entry is a small
    /// dyadic or a sixth; the sixths are applied as `/ 6` (see [`Basis::divisor`])
    /// so every coefficient here is an exact `f32`.
    pub fn matrix(self) -> [[f32; 4]; 4] {
        match self {
            // RISpec's RiCatmullRomBasis, times 2 (divisor 2).
            Basis::CatmullRom => [
                [-1.0, 3.0, -3.0, 1.0],
                [2.0, -5.0, 4.0, -1.0],
                [-1.0, 0.0, 1.0, 0.0],
                [0.0, 2.0, 0.0, 0.0],
            ],
            // RiBSplineBasis times 6 (divisor 6).
            Basis::BSpline => [
                [-1.0, 3.0, -3.0, 1.0],
                [3.0, -6.0, 3.0, 0.0],
                [-3.0, 0.0, 3.0, 0.0],
                [1.0, 4.0, 1.0, 0.0],
            ],
            Basis::Bezier => [
                [-1.0, 3.0, -3.0, 1.0],
                [3.0, -6.0, 3.0, 0.0],
                [-3.0, 3.0, 0.0, 0.0],
                [1.0, 0.0, 0.0, 0.0],
            ],
            // Control points (p0, r0, p1, r1).
            Basis::Hermite => [
                [2.0, 1.0, -2.0, 1.0],
                [-3.0, -2.0, 3.0, -1.0],
                [0.0, 1.0, 0.0, 0.0],
                [1.0, 0.0, 0.0, 0.0],
            ],
            Basis::Linear => [
                [0.0, 0.0, 0.0, 0.0],
                [0.0, 0.0, 0.0, 0.0],
                [0.0, -1.0, 1.0, 0.0],
                [0.0, 1.0, 0.0, 0.0],
            ],
        }
    }

    /// What [`Basis::matrix`] must be divided by.
    pub fn divisor(self) -> f32 {
        match self {
            Basis::CatmullRom => 2.0,
            Basis::BSpline => 6.0,
            _ => 1.0,
        }
    }
}

/// `sum_k c_k x_k` over the non-zero `c_k` (exact coefficients).
fn combo<T: Real>(c: &[f32; 4], k: &[T]) -> Option<T> {
    let mut acc: Option<T> = None;
    for (ci, ki) in c.iter().zip(k) {
        if *ci == 0.0 {
            continue;
        }
        let term = if *ci == 1.0 {
            ki.clone()
        } else {
            ki.mul_f32(*ci)
        };
        acc = Some(match acc {
            None => term,
            Some(a) => a + term,
        });
    }
    acc
}

/// One segment: `[t^3 t^2 t 1] M k / divisor` by Horner, skipping zero rows.
fn segment<T: Real>(basis: Basis, t: &T, k: &[T]) -> T {
    let m = basis.matrix();
    let mut acc: Option<T> = None;
    for row in &m {
        let c = combo(row, k);
        acc = match (acc, c) {
            (None, c) => c,
            (Some(a), None) => Some(a * t.clone()),
            (Some(a), Some(c)) => Some(a * t.clone() + c),
        };
    }
    let v = acc.unwrap_or_else(|| T::cst(0.0));
    match basis.divisor() {
        1.0 => v,
        d => v.div_f32(d),
    }
}

/// The coefficients `[c3, c2, c1, c0]` of segment `[t^3 t^2 t 1] M k / divisor`
/// for constant knots `k`, in intervals (rigorous however the products round).
fn constant_coefficients(basis: Basis, k: &[f64]) -> [Interval; 4] {
    let d = basis.divisor();
    basis.matrix().map(|row| {
        let mut acc = Interval::point(0.0);
        for (m, kj) in row.iter().zip(k) {
            acc += Interval::point(*kj).mul_f32(*m);
        }
        acc.div_f32(d)
    })
}

/// The knots' values when they are all constants and `x` is a true range (on
/// points Horner is exact enough and keeps the f32 semantics bit for bit).
/// Inline up to 16 knots, so a spline makes no heap allocation per texel.
fn constant_knots<T: Real>(
    x: &T,
    knots: impl Iterator<Item = Interval>,
) -> Option<SmallVec<[f64; 16]>> {
    if x.bounds().width() == 0.0 {
        return None;
    }
    knots.map(|b| b.is_point().then(|| b.lo())).collect()
}

/// Segment `i`'s piece at `u` from its four knots `k` (and their values
/// `constant`, when constant) at `t = clamp(u - i, 0, 1)`: for the points of `u`
/// inside segment `i` (the only ones the merge takes this piece for) the clamp is
/// the identity, so the piece encloses them, and the clamp keeps the piece's own
/// range inside the segment's values where `u` reaches beyond it. On constant
/// knots over a range the cubic is [`Real::cubic_on`] (tighter than Horner);
/// otherwise Horner in `T`'s arithmetic.
fn piece<T: Real>(basis: Basis, u: &T, i: usize, k: &[T], constant: Option<&[f64]>) -> T {
    let t = u.sub_f32(i as f32).clamp(0.0, 1.0);
    if let Some(c) = constant {
        if let Some(v) = t.cubic_on(&constant_coefficients(basis, c), 0.0, 1.0) {
            return v;
        }
    }
    segment(basis, &t, k)
}

/// The segment parameter `u = clamp(x, 0, 1) * nseg` and the covered segments.
fn locate<T: Real>(x: &T, nseg: usize) -> (T, usize, usize) {
    let u = x.clamp(0.0, 1.0).mul_f32(nseg as f32);
    let e = u.extent();
    let last = nseg - 1;
    let seg = |y: f64| -> usize {
        if y.is_nan() || y <= 0.0 {
            0
        } else {
            (y.floor() as usize).min(last)
        }
    };
    // NaN bounds (a NaN point) cover every segment: the result is NaN as the input.
    let (i0, i1) = if e.lo().is_nan() || e.hi().is_nan() {
        (0, last)
    } else {
        (seg(e.lo()), seg(e.hi()))
    };
    (u, i0, i1)
}

/// A float spline through `knots` (at least 4, whole segments: see
/// [`Basis::valid_knots`]; the macro checks this at compile time).
///
/// # Panics
/// If the knot count is not valid for the basis.
///
/// ```
/// use shaders_stdlib::builtins::spline::{spline, Basis};
/// let k = [0.0f64, 1.0, 2.0, 3.0, 4.0];
/// // Catmull-Rom through evenly spaced knots is linear between k1 and k3.
/// assert!((spline(Basis::CatmullRom, &0.25, &k) - 1.5).abs() < 1e-12);
/// ```
pub fn spline<T: Real>(basis: Basis, x: &T, knots: &[T]) -> T {
    assert!(
        basis.valid_knots(knots.len()),
        "spline: {} knots do not make whole {basis:?} segments",
        knots.len()
    );
    let nseg = basis.segments(knots.len());
    let (u, i0, i1) = locate(x, nseg);
    let constant = constant_knots(x, knots.iter().map(|k| k.bounds()));
    let piece = |i: usize| {
        let s = i * basis.step();
        let c = constant.as_ref().map(|c| &c[s..s + 4]);
        piece(basis, &u, i, &knots[s..s + 4], c)
    };
    let mut r = piece(i0);
    for i in i0 + 1..=i1 {
        let m = T::step(&T::cst(i as f32), &u);
        r = T::select(&m, &piece(i), &r);
    }
    r
}

/// A colour spline: the float spline per channel, sharing the segment search.
///
/// # Panics
/// If the knot count is not valid for the basis.
pub fn spline_color<T: Real>(basis: Basis, x: &T, knots: &[Color<T>]) -> Color<T> {
    assert!(
        basis.valid_knots(knots.len()),
        "spline: {} knots do not make whole {basis:?} segments",
        knots.len()
    );
    let nseg = basis.segments(knots.len());
    let (u, i0, i1) = locate(x, nseg);
    let chan: [fn(&Color<T>) -> T; 3] = [|c| c.r.clone(), |c| c.g.clone(), |c| c.b.clone()];
    // Only a true range looks at the knots' values (and a point does not move
    // three empty inline vectors about).
    let constant = (x.bounds().width() != 0.0)
        .then(|| chan.map(|f| constant_knots(x, knots.iter().map(|k| f(k).bounds()))));
    let piece = |i: usize| {
        let s = i * basis.step();
        let [r, g, b] = [0, 1, 2].map(|c| {
            let k: [T; 4] = core::array::from_fn(|j| chan[c](&knots[s + j]));
            let values = constant
                .as_ref()
                .and_then(|v| v[c].as_ref())
                .map(|v| &v[s..s + 4]);
            piece(basis, &u, i, &k, values)
        });
        Color::new(r, g, b)
    };
    let mut r = piece(i0);
    for i in i0 + 1..=i1 {
        let m = T::step(&T::cst(i as f32), &u);
        r = Color::select(&m, &piece(i), &r);
    }
    r
}

/// A float spline with uniform (`f32`) knots, lifted once.
///
/// # Panics
/// If the knot count is not valid for the basis.
pub fn spline_uniform<T: Real>(basis: Basis, x: &T, knots: &[f32]) -> T {
    let k: Vec<T> = knots.iter().map(|&k| T::cst(k)).collect();
    spline(basis, x, &k)
}

/// A colour spline with uniform knots, lifted once.
///
/// # Panics
/// If the knot count is not valid for the basis.
pub fn spline_color_uniform<T: Real>(basis: Basis, x: &T, knots: &[Color<f32>]) -> Color<T> {
    let k: Vec<Color<T>> = knots
        .iter()
        .map(|c| Color::new(T::cst(c.r), T::cst(c.g), T::cst(c.b)))
        .collect();
    spline_color(basis, x, &k)
}
