//! Rigorous number systems for procedural shaders.
//!
//! One trait, [`Scalar`], and six implementations with the same semantics on
//! points: `f32` and `f64` point samples, [`Interval`] (outward-rounded f64
//! endpoints), [`Affine`] forms (`x0 + sum xi*ei`, Chebyshev approximations,
//! rigorous rounding), and the derivative carriers [`Deriv`] (RenderMan's
//! divided-difference triple) and [`Grad`] (automatic differentiation) over any
//! of them. [`Vec3`] and [`Color`] carry the RenderMan vector and colour
//! operations over any `Scalar`.
//!
//! ```
//! use affine_core::{Affine, Interval, Scalar};
//! let x = Affine::from_range(1.0, 2.0);
//! // x - x is exactly zero: affine forms remember that both sides are the same x.
//! assert_eq!((x.clone() - x.clone()).bounds().width(), 0.0);
//! // Intervals forget it: [1, 2] - [1, 2] is [-1, 1] (outward-rounded).
//! let i = Interval::new(1.0, 2.0);
//! assert!((i - i).bounds().width() >= 2.0);
//! ```
#![deny(missing_docs)]

pub mod correct;
pub mod counter;
pub mod round;
mod scalar;

pub mod affine;
mod carrier;
mod color;
mod deriv;
mod grad;
pub mod interval;
mod point;
pub mod raa;
mod vec3;

pub use affine::Affine;
pub use carrier::AffineCarrier;
pub use color::Color;
pub use deriv::{Deriv, Differential};
pub use grad::Grad;
pub use interval::Overlap;
pub use interval::{Decoration, Interval, IntervalError};
pub use raa::{Raa, Slot};
pub use scalar::{Scalar, Truth};
pub use vec3::Vec3;
