//! affine-shaders: RenderMan-style procedural shaders evaluated on points,
//! intervals and affine forms, with guaranteed bounds.
//!
//! Write a shader once with [`shader!`] and evaluate the same code on `f32` point
//! samples, on [`Interval`]s and on [`Affine`] forms (and on the derivative carriers
//! [`Deriv`] / [`Grad`] where it takes derivatives):
//!
//! ```
//! use affine_shaders::prelude::*;
//!
//! shader! {
//!     /// Red where `s < 0.5`.
//!     pub surface half(split: f32 = 0.5) {
//!         if s < split { Ci = color(1.0, 0.0, 0.0); } else { Ci = Cs; }
//!     }
//! }
//!
//! let lights = Lights::default();
//! let plane = Plane::default();
//! let p: Shaded<f32> = shade(&Half::default(), &plane, 0.25f32, 0.5f32, 0.01, 0.01, &lights);
//! assert_eq!((p.ci.r, p.ci.g), (1.0, 0.0));
//! let r: Shaded<Affine> = shade(&Half::default(), &plane, Affine::from_range(0.4, 0.6),
//!                               Affine::from_range(0.5, 0.5), 0.01, 0.01, &lights);
//! assert!(r.ci.g.bounds().contains(0.0) && r.ci.g.bounds().contains(1.0));
//! ```
#![deny(missing_docs)]

extern crate self as affine_shaders;

pub use affine_core;
pub use shaders_stdlib;

pub mod bake;
pub mod cli;
pub mod output;
pub mod paper;
pub mod scene;
pub mod surface;

pub use bake::{bake, Bake, BakeOptions, Method, Stats, Texel};
pub use scene::Scene;
pub use surface::{SceneSurface, Sphere};

/// The runtime path that `shader!` output names in crates depending on this facade.
#[doc(hidden)]
pub use shaders_stdlib as __rt;

pub use affine_core::affine::Affine;
pub use affine_core::{Color, Deriv, Grad, Interval, Raa, Scalar, Slot, Vec3};
pub use shaders_stdlib::{
    shade, shader, DynShader, Globals, Lights, Needs, Plane, Real, Shaded, Shader,
};

/// Everything a shader author and a caller need: `use affine_shaders::prelude::*;`.
pub mod prelude {
    pub use crate::bake::{bake, Bake, BakeOptions, Method, Texel};
    pub use crate::scene::Scene;
    pub use crate::surface::Sphere;
    pub use affine_core::affine::Affine;
    pub use affine_core::{Color, Deriv, Grad, Interval, Raa, Scalar, Vec3};
    pub use shaders_stdlib::{
        shade, shader, DynShader, GlobalSet, Globals, Light, Lights, Needs, Plane, Real,
        ShadeInput, Shaded, Shader, Surface,
    };
}

/// The README's example, compiled and run as a doctest so the README stays true.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
