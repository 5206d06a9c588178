//! The shading-language runtime: what `shader!` output and the surfaces talk through.
//!
//! - [`Shader`]: implemented by every `surface` the macro generates, with its
//!   [`Needs`] as a constant and one `shade` generic over every [`Real`].
//! - [`DynShader`]: the object-safe companion (blanket-implemented) for registries.
//! - [`Globals`]: RenderMan's implicit inputs (`P`, `N`, `s`, `t`, ...) for one shading
//!   point or region; [`ShadeInput`] bundles them with their derivative copies and the
//!   [`Lights`].
//! - [`Surface`]: what a surface supplies (the globals as functions of `(u, v)`), with
//!   [`Plane`] as the reference surface and [`Sphere`] as the figures'; [`shade`]
//!   drives a shader on a surface.
//! - [`ambient`], [`diffuse`], [`specular`], [`phong`]: the lighting built-ins.

mod angle_memo;
mod diag;
mod globals;
pub mod lang;
mod lights;
mod shader;
mod sphere;
mod surface;

pub use crate::builtins::transform::{SharedSpaces, Space, Spaces, Xform};
pub use angle_memo::{AngleMemo, PureCarrier};
pub use diag::{loop_cap_hits, reset_loop_cap_hits, LOOP_CAP};
pub use globals::{DerivKind, GlobalSet, Globals, Needs};
pub use lights::{
    ambient, diffuse, diffuse_unit, phong, phong_unit, specular, specular_unit, Light, LightKind,
    Lights,
};
pub use shader::{DynShader, ShadeInput, Shaded, Shader};
pub use sphere::Sphere;
pub use surface::{add_lights, reads_lights, shade, shade_input, Plane, Surface};

use affine_core::{affine::Affine, Deriv, Grad, Interval, Raa, Scalar};

use crate::noise::{Lattice, Noise, NoiseGradient};

/// The number types shaders run on: `f32`, `f64`, `Interval`, `Affine`, `Raa`, and the
/// derivative carriers `Deriv<S>` / `Grad<S>` over any of them.
///
/// Beside [`Scalar`] it requires the noise ([`Noise`]) and its gradient
/// ([`NoiseGradient`], which `Grad<S>`'s noise needs for the chain rule), and adds
/// two queries the built-ins use to split work over a range (splines per segment):
/// [`Real::extent`] and [`Real::unknown`].
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a number type shaders run on",
    label = "shaders run on `f32`, `f64`, `Interval`, `Affine`, `Raa`, `Deriv<S>` and `Grad<S>`",
    note = "implement `shaders_stdlib::Real` (with `affine_core::Scalar`, `noise::Noise` and `noise::NoiseGradient`) for a new number type"
)]
pub trait Real: Scalar + Noise + NoiseGradient {
    /// An enclosure of every value this stands for: [`Scalar::bounds`] for plain
    /// types; for `Deriv<S>` the hull of its three evaluations (at `(u, v)`,
    /// `(u + du, v)`, `(u, v + dv)`), which is what a piecewise function (a spline)
    /// must cover to treat each of them right. `Grad<S>` is local at its value:
    /// its main value's bounds.
    fn extent(&self) -> Interval {
        self.bounds()
    }

    /// Whether values of this type are ranges: every type but `f32` and `f64`
    /// (and the derivative carriers over them).
    const RANGE: bool = true;

    /// A value standing for a real known only to lie in `[lo, hi]` (`lo <= hi`,
    /// finite): the range itself on range types (`mid + rad e` with a fresh
    /// symbol on `Affine`, the error term on `Raa`), its midpoint on points.
    fn enclosing(lo: f64, hi: f64) -> Self;

    /// A value that may be anything: NaN on points, the entire line on range
    /// types (`bounds()` of it is entire). Used where a quantity is not carried
    /// (the second derivatives of noise on `Grad<Grad<S>>`).
    fn unknown() -> Self;

    /// `p(self)` for the cubic `p(t) = c[0] t^3 + c[1] t^2 + c[2] t + c[3]` with
    /// constant coefficients, enclosing `p(t)` only for the values `t` of `self`
    /// that lie in `[lo, hi]` (the part of a spline segment a piece is merged
    /// for), where this type evaluates a cubic tighter than Horner in its own
    /// arithmetic: intervals by the centered form, affine forms by a linearization
    /// ([`crate::builtins::cubic`]). `None` (the default, and for points and the
    /// derivative carriers) means: use Horner.
    fn cubic_on(&self, c: &[Interval; 4], lo: f64, hi: f64) -> Option<Self> {
        let _ = (c, lo, hi);
        None
    }
}

impl Real for f32 {
    const RANGE: bool = false;
    fn enclosing(lo: f64, hi: f64) -> Self {
        (0.5 * (lo + hi)) as f32
    }
    fn unknown() -> Self {
        f32::NAN
    }
}
impl Real for f64 {
    const RANGE: bool = false;
    fn enclosing(lo: f64, hi: f64) -> Self {
        0.5 * (lo + hi)
    }
    fn unknown() -> Self {
        f64::NAN
    }
}
impl Real for Interval {
    fn enclosing(lo: f64, hi: f64) -> Self {
        Interval::new(lo, hi)
    }
    fn unknown() -> Self {
        Interval::entire()
    }
    fn cubic_on(&self, c: &[Interval; 4], lo: f64, hi: f64) -> Option<Self> {
        let part = self.intersect(Interval::new(lo, hi))?;
        Some(
            crate::builtins::cubic::cubic_range(c, part.lo(), part.hi())
                .with_decoration(self.decoration()),
        )
    }
}
impl Real for Affine {
    fn enclosing(lo: f64, hi: f64) -> Self {
        Affine::from_range(lo, hi)
    }
    fn unknown() -> Self {
        Affine::entire()
    }
    fn cubic_on(&self, c: &[Interval; 4], lo: f64, hi: f64) -> Option<Self> {
        crate::builtins::cubic::cubic_affine(self, c, lo, hi)
    }
}
impl Real for Raa {
    fn enclosing(lo: f64, hi: f64) -> Self {
        Raa::from_range(lo, hi)
    }
    fn unknown() -> Self {
        Raa::entire()
    }
    fn cubic_on(&self, c: &[Interval; 4], lo: f64, hi: f64) -> Option<Self> {
        crate::builtins::cubic::cubic_affine(self, c, lo, hi)
    }
}
impl<S: Real> Real for Deriv<S> {
    const RANGE: bool = S::RANGE;
    fn enclosing(lo: f64, hi: f64) -> Self {
        Deriv::constant(S::enclosing(lo, hi))
    }
    fn extent(&self) -> Interval {
        let (a, b, c) = (self.f.extent(), self.fu.extent(), self.fv.extent());
        Interval::new(
            a.lo().min(b.lo()).min(c.lo()),
            a.hi().max(b.hi()).max(c.hi()),
        )
    }
    fn unknown() -> Self {
        Deriv::new(S::unknown(), S::unknown(), S::unknown())
    }
}
impl<S: Real> Real for Grad<S> {
    const RANGE: bool = S::RANGE;
    fn enclosing(lo: f64, hi: f64) -> Self {
        Grad::constant(S::enclosing(lo, hi))
    }
    fn unknown() -> Self {
        Grad::new(S::unknown(), S::unknown(), S::unknown())
    }
}

/// The noise gradient on `Grad<S>`, so that `Grad<S>` is a [`Real`] (its own noise
/// needs only `S`'s gradient; this impl exists for the trait bound). The value and
/// its first partials are exact (the chain rule with `S`'s noise gradient); the
/// gradient components are returned *without* their own partials, which would be
/// second derivatives of the noise (the Hessian): those are [`Real::unknown`]
/// (NaN on points, entire on ranges), never a wrong finite number. Generated code
/// never asks for them: derivatives are one level deep in `shader!`.
impl<S: Real> NoiseGradient for Grad<S> {
    fn snoise_grad_on<const D: usize>(p: &[Self; D], lattice: &Lattice<D>) -> (Self, [Self; D]) {
        let f: [S; D] = core::array::from_fn(|k| p[k].f.clone());
        let (v, g) = S::snoise_grad_on(&f, lattice);
        let mut du = g[0].clone() * p[0].du.clone();
        let mut dv = g[0].clone() * p[0].dv.clone();
        for k in 1..D {
            du = du + g[k].clone() * p[k].du.clone();
            dv = dv + g[k].clone() * p[k].dv.clone();
        }
        let grads = core::array::from_fn(|k| Grad::new(g[k].clone(), S::unknown(), S::unknown()));
        (Grad::new(v, du, dv), grads)
    }
}
