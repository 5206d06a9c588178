//! The shading-language runtime and standard library.
//!
//! [`runtime`] holds what `shader!` output and surfaces talk through: [`Shader`],
//! [`Globals`], [`Needs`], [`Shaded`], [`Lights`] and the lighting built-ins
//! ([`ambient`], [`diffuse`], [`specular`], [`phong`]); the reference [`Plane`]
//! surface and the [`shade`] driver. Shaders are generic over [`Real`], implemented
//! for `f32`, `f64`, `Interval`, `Affine`, `Deriv<S>` and `Grad<S>`.
//!
//! ```
//! use shaders_stdlib::{shade, shader, Lights, Plane, Interval, Scalar};
//!
//! shader! {
//!     /// Stripes along `s`.
//!     pub surface stripes(freq: f32 = 4.0) {
//!         if modulo(s * freq, 1.0) < 0.5 { Ci = color(1.0, 0.0, 0.0); } else { Ci = Cs; }
//!     }
//! }
//!
//! let lights = Lights::default();
//! let p = shade(&Stripes::default(), &Plane::default(), 0.1f32, 0.5f32, 0.01, 0.01, &lights);
//! assert_eq!(p.ci.g, 0.0);
//! let r = shade(&Stripes::default(), &Plane::default(), Interval::new(0.1, 0.2),
//!               Interval::new(0.5, 0.5), 0.01, 0.01, &lights);
//! assert!(r.ci.r.contains(1.0));
//! ```
#![deny(missing_docs)]

extern crate self as shaders_stdlib;

pub mod builtins;
pub mod noise;
pub mod runtime;
pub mod shaders;

pub use runtime::*;

pub use affine_core::affine::Affine;
pub use affine_core::{Color, Deriv, Differential, Grad, Interval, Scalar, Truth, Vec3};
pub use affine_core::{Raa, Slot};
pub use shader_macro::shader;
