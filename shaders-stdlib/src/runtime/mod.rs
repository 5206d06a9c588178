//! The shading-language runtime: what `shader!` output and the surfaces talk through.
//!
//! - [`Shader`]: implemented by every `surface` the macro generates, with its
//!   [`Needs`] as a constant and one `shade` generic over every [`Real`].
//! - [`DynShader`]: the object-safe companion (blanket-implemented) for registries.
//! - [`Globals`]: RenderMan's implicit inputs (`P`, `N`, `s`, `t`, ...) for one shading
//!   point or region; [`ShadeInput`] bundles them with their derivative copies and the
//!   [`Lights`].
//! - [`Surface`]: what a surface supplies (the globals as functions of `(u, v)`), with
//!   [`Plane`] as the reference surface; [`shade`] drives a shader on a surface.
//! - [`ambient`], [`diffuse`], [`specular`], [`phong`]: the lighting built-ins.

mod diag;
mod globals;
pub mod lang;
mod lights;
mod shader;
mod surface;

pub use diag::{loop_cap_hits, reset_loop_cap_hits, LOOP_CAP};
pub use globals::{DerivKind, GlobalSet, Globals, Needs};
pub use lights::{ambient, diffuse, phong, specular, Light, LightKind, Lights};
pub use shader::{DynShader, ShadeInput, Shaded, Shader};
pub use surface::{shade, Plane, Surface};

use affine_core::{Deriv, Grad, Interval, Scalar};

/// The number types shaders run on: `f32`, `f64`, `Interval`, `Affine`, and the
/// derivative carriers `Deriv<S>` / `Grad<S>` over any of them.
///
/// It adds nothing to [`Scalar`] yet; it exists so that the runtime (noise, in a later
/// version) can dispatch per number type without touching `affine-core`.
#[diagnostic::on_unimplemented(
    message = "`{Self}` is not a number type shaders run on",
    label = "shaders run on `f32`, `f64`, `Interval`, `Affine`, `Deriv<S>` and `Grad<S>`",
    note = "implement `shaders_stdlib::Real` (and `affine_core::Scalar`) for a new number type"
)]
pub trait Real: Scalar {}

impl Real for f32 {}
impl Real for f64 {}
impl Real for Interval {}
impl Real for affine_core::affine::Affine {}
impl<S: Real> Real for Deriv<S> {}
impl<S: Real> Real for Grad<S> {}
