//! Surfaces: the globals as functions of the surface parameters `(u, v)`.
//!
//! [`Sphere`] is the figures' surface and [`Plane`] the reference square, both the
//! runtime's (re-exported here). Both implement the runtime's [`Surface`] trait, generic over the
//! number type, and compute only the globals a shader's `Needs` lists. Over a region
//! the caller passes `u = u0 + du*e1`, `v = v0 + dv*e2` with fresh symbols (paper
//! section 3); see [`crate::Scene::shade_region`].

pub use shaders_stdlib::{Plane, Sphere, Surface};

use shaders_stdlib::{GlobalSet, Globals, Lights, Needs, Real, ShadeInput, SharedSpaces};

/// The surface a [`crate::Scene`] shades: one of the built-in surfaces.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneSurface {
    /// A sphere (the figures').
    Sphere(Sphere),
    /// The unit square of the plane `z = 0`.
    Plane(Plane),
}

impl SceneSurface {
    /// The eye position `E` of the surface's globals.
    pub fn eye(&self) -> [f32; 3] {
        match self {
            SceneSurface::Sphere(s) => s.eye,
            SceneSurface::Plane(p) => p.eye,
        }
    }
}

impl Surface for SceneSurface {
    #[inline]
    fn globals<T: Real>(&self, u: &T, v: &T, du: f32, dv: f32, needs: GlobalSet) -> Globals<T> {
        match self {
            SceneSurface::Sphere(s) => s.globals(u, v, du, dv, needs),
            SceneSurface::Plane(p) => p.globals(u, v, du, dv, needs),
        }
    }

    fn spaces(&self) -> SharedSpaces {
        match self {
            SceneSurface::Sphere(s) => s.spaces(),
            SceneSurface::Plane(p) => p.spaces(),
        }
    }

    #[inline(always)]
    fn input<'a, S: Real>(
        &self,
        needs: Needs,
        u: S,
        v: S,
        du: f32,
        dv: f32,
        lights: &'a Lights,
    ) -> ShadeInput<'a, S> {
        match self {
            SceneSurface::Sphere(s) => s.input(needs, u, v, du, dv, lights),
            SceneSurface::Plane(p) => p.input(needs, u, v, du, dv, lights),
        }
    }
}
