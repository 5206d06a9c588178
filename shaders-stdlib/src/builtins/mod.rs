//! The RenderMan built-in functions beyond [`Scalar`](affine_core::Scalar) and the
//! vector/colour types, each generic over the number type and sound on ranges.
//!
//! - [`spline`]: `spline(basis, x, k0, k1, ...)` for floats and colours, per
//!   segment over ranges (Catmull-Rom by default; B-spline, Bezier, Hermite, linear).
//! - [`cubic`]: a cubic with constant coefficients over a range (the spline
//!   segments through constant knots): centered-form range, affine linearization.
//! - [`filterstep`]: the box-filtered step, with the derivatives of its argument.
//! - [`transform`]: `transform`/`vtransform`/`ntransform` between `"current"`,
//!   `"world"`, `"object"`, `"shader"`, `"camera"` with the scene's [`Spaces`](transform::Spaces).
//! - [`geometric`]: `fresnel`, `radians`, `degrees`, `xcomp`, `ycomp`, `zcomp`.
//!
//! Noise (`noise`, `vnoise`, `cnoise`, `snoise`, `cellnoise`, `pnoise`,
//! `turbulence`, `fbm`) lives in [`crate::noise`]; the lighting built-ins in
//! [`crate::runtime`]. `shader!` bodies call all of them by their RenderMan names.

pub mod cubic;
pub mod filterstep;
pub mod geometric;
pub mod spline;
pub mod transform;
