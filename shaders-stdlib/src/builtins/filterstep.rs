//! `filterstep(edge, x)`: the step `x >= edge` box-filtered over the shading
//! sample's footprint, as RenderMan's `filterstep` does with the derivatives of `x`.
//!
//! # Definition
//! The filter width is RenderMan's `filterwidth(x)`,
//! `w = |Du(x) du| + |Dv(x) dv|`, floored at [`MIN_FILTER_WIDTH`] (where `x` does
//! not change over the sample the step is sharp); a box filter of width `w`
//! centred on `x` covers the part `clamp((x - edge) / w + 1/2, 0, 1)` of the
//! step. (RenderMan lets a parameter list pick other filter shapes; this is the
//! box, whose result is the linear ramp.)
//!
//! # Over ranges
//! The formula is evaluated in the scalar's own arithmetic on the value of `x`
//! and its derivative enclosures, so by inclusion it encloses the point results
//! of every sample in the range: `w` encloses each point's width, the floor
//! keeps the division away from 0, and `clamp` is monotone.

use affine_core::Differential;

use crate::Real;

/// The smallest filter width (RenderMan's usual `MINFILTWIDTH`).
pub const MIN_FILTER_WIDTH: f32 = 1.0e-6;

/// RenderMan's `filterwidth(x) = |Du(x) du| + |Dv(x) dv|`, floored at
/// [`MIN_FILTER_WIDTH`], for a value `x` carried with its derivatives.
pub fn filterwidth<S: Real, D: Differential<S>>(x: &D, du: &S, dv: &S) -> S {
    let wu = (x.du(du) * du.clone()).abs();
    let wv = (x.dv(dv) * dv.clone()).abs();
    (wu + wv).max(&S::cst(MIN_FILTER_WIDTH))
}

/// `filterstep(edge, x)`: the box-filtered step, in `[0, 1]`.
///
/// ```
/// use affine_core::Deriv;
/// use shaders_stdlib::builtins::filterstep::filterstep;
/// // x = 0.5 changing by 0.1 over the sample in u: half the box is past the edge.
/// let x = Deriv::new(0.5f64, 0.6, 0.5);
/// let r = filterstep(&0.5, &x, &0.01, &0.01);
/// assert!((r - 0.5).abs() < 1e-9);
/// ```
pub fn filterstep<S: Real, D: Differential<S>>(edge: &S, x: &D, du: &S, dv: &S) -> S {
    let w = filterwidth(x, du, dv);
    ((x.value() - edge.clone()) / w)
        .add_f32(0.5)
        .clamp(0.0, 1.0)
}
