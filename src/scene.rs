//! [`Scene`]: a surface, its eye and its lights; shading at points and over regions.

use affine_core::{affine::Affine, Interval, Raa, Slot};
use shaders_stdlib::{
    AngleMemo, DynShader, Lights, Needs, PureCarrier, Real, ShadeInput, Shaded, Shader, Surface,
};

use crate::surface::{SceneSurface, Sphere};

/// What a shader is shaded on: a surface (with its eye and colour) and the lights.
///
/// [`Scene::default`] is the figures' scene (docs/LANGUAGE.md, *The figures' scene*):
/// - the unit [`Sphere`] at the origin with `s = u` around the `y` axis (`u = 1/2`
///   faces the eye) and `t = v` from the south pole (`t = 0`) to the north pole;
/// - the eye at [`Sphere::FIGURE_EYE`] `(0, 1, 3.873)`, 4 units from the centre on the
///   `+z` side, a little above the equator;
/// - [`Lights::default`]: an ambient light of intensity 0.2 and a white distant light
///   of intensity 1 travelling along `(1, -1, -1)` (from the upper left front);
/// - the point step `du = dv = 1/512` (one texel of the figures' 512 x 512 textures),
///   used by [`Scene::shade_point`].
///
/// The whole sphere is shaded, also the half turned away from the eye: there
/// `faceforward` flips the normal, and the error plots show that line.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The surface.
    pub surface: SceneSurface,
    /// The lights.
    pub lights: Lights,
    /// The parameter step `du = dv` a point sample uses (derivatives, `area`).
    pub step: f32,
}

impl Default for Scene {
    fn default() -> Scene {
        Scene {
            surface: SceneSurface::Sphere(Sphere::default()),
            lights: Lights::default(),
            step: 1.0 / 512.0,
        }
    }
}

/// Number types a region of the parameter square can be given in: [`Interval`]
/// (the range itself), [`Affine`] (`mid + rad*e` with a fresh symbol `e`) and
/// [`Raa`] (`mid + rad*eu` in its `u` slot, `ev` for `v`).
pub trait Region: DynEval {
    /// The range `[lo, hi]` of the region's `u` (`Slot::U`) or `v` parameter:
    /// [`Real::enclosing`] except for [`Raa`], which keeps the two in their fixed
    /// slots.
    fn over_slot(slot: Slot, lo: f64, hi: f64) -> Self {
        let _ = slot;
        Self::enclosing(lo, hi)
    }
}

impl Region for Interval {}

impl Region for Affine {}

impl Region for Raa {
    fn over_slot(slot: Slot, lo: f64, hi: f64) -> Raa {
        Raa::input(slot, lo, hi)
    }
}

/// The number types a type-erased shader ([`DynShader`]) runs on: `f32`, `f64`,
/// [`Interval`], [`Affine`] and [`Raa`].
pub trait DynEval: Real {
    /// Runs `shader` on `input` in this number type.
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, Self>) -> Shaded<Self>;
}

impl DynEval for f32 {
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, f32>) -> Shaded<f32> {
        shader.shade_f32(input)
    }
}

impl DynEval for f64 {
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, f64>) -> Shaded<f64> {
        shader.shade_f64(input)
    }
}

impl DynEval for Interval {
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, Interval>) -> Shaded<Interval> {
        shader.shade_interval(input)
    }
}

impl DynEval for Affine {
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, Affine>) -> Shaded<Affine> {
        shader.shade_affine(input)
    }
}

impl DynEval for Raa {
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, Raa>) -> Shaded<Raa> {
        shader.shade_raa(input)
    }
}

/// `du` for a region `[lo, hi]`: its size, or the point step when it is a point.
fn step_of(lo: f32, hi: f32, step: f32) -> f32 {
    let d = hi - lo;
    if d > 0.0 {
        d
    } else {
        step
    }
}

impl Scene {
    /// The figures' scene (the same as [`Scene::default`]).
    pub fn figures() -> Scene {
        Scene::default()
    }

    /// The scene's eye position.
    pub fn eye(&self) -> [f32; 3] {
        self.surface.eye()
    }

    /// A point sample of `shader` at texture coordinates `(s, t)`, in `f32`, with
    /// the point step `du = dv = self.step`.
    ///
    /// ```
    /// use affine_shaders::prelude::*;
    /// shader! { /// Red.
    ///     pub surface red() { Ci = color(1.0, 0.0, 0.0); } }
    /// let p: Shaded<f32> = Scene::default().shade_point(&Red::default(), 0.3, 0.6);
    /// assert_eq!(p.ci.r, 1.0);
    /// ```
    pub fn shade_point<Sh: Shader + ?Sized>(&self, shader: &Sh, s: f32, t: f32) -> Shaded<f32> {
        let step = (self.step, self.step);
        self.lend(Sh::NEEDS, (s, t), step, |input| shader.shade(input))
    }

    /// `shader` over the texture region `[s0, s1] x [t0, t1]`: the inputs are
    /// `u = u0 + du*e1`, `v = v0 + dv*e2` with fresh symbols (for [`Affine`]) or the
    /// ranges themselves (for [`Interval`]), and the derivative steps are the
    /// region's size `du = s1 - s0`, `dv = t1 - t0` (the point step where a side is
    /// empty). Every value of the shader at a point of the region (with those
    /// steps) lies inside the result's bounds.
    ///
    /// ```
    /// use affine_shaders::prelude::*;
    /// shader! { /// Stripes.
    ///     pub surface stripes() { if s < 0.5 { Ci = color(1.0, 0.0, 0.0); } else { Ci = Cs; } } }
    /// let a: Shaded<Affine> = Scene::default().shade_region(&Stripes::default(), [0.3, 0.31], [0.6, 0.61]);
    /// let [r, g, _] = a.ci.bounds();
    /// assert!(r.contains(1.0) && g.contains(0.0) && g.width() == 0.0);
    /// ```
    ///
    /// # Panics
    /// If a range is reversed or not finite.
    pub fn shade_region<S: Region, Sh: Shader + ?Sized>(
        &self,
        shader: &Sh,
        [s0, s1]: [f32; 2],
        [t0, t1]: [f32; 2],
    ) -> Shaded<S> {
        let (du, dv) = (step_of(s0, s1, self.step), step_of(t0, t1, self.step));
        let u = S::over_slot(Slot::U, s0 as f64, s1 as f64);
        let v = S::over_slot(Slot::V, t0 as f64, t1 as f64);
        self.lend(Sh::NEEDS, (u, v), (du, dv), |input| shader.shade(input))
    }

    /// A type-erased shader at parameters `(u, v)` (points or ranges) with steps
    /// `du`, `dv`: what the bake runs.
    pub fn shade_dyn<S: DynEval>(
        &self,
        shader: &dyn DynShader,
        u: &S,
        v: &S,
        du: f32,
        dv: f32,
    ) -> Shaded<S> {
        let uv = (u.clone(), v.clone());
        self.lend(shader.needs(), uv, (du, dv), |input| S::run(shader, input))
    }

    /// `f` of the input of a shader with `needs` at `(u, v)` with steps
    /// `(du, dv)`, made in place and lent ([`Sphere::shade_lent`]: returned, the
    /// input is copied, kilobytes for a range type).
    #[inline(always)]
    fn lend<S: Real, R>(
        &self,
        needs: Needs,
        (u, v): (S, S),
        (du, dv): (f32, f32),
        f: impl FnOnce(&ShadeInput<'_, S>) -> R,
    ) -> R {
        match &self.surface {
            SceneSurface::Sphere(sphere) => {
                sphere.shade_lent(needs, (u, v), (du, dv), &self.lights, f)
            }
            SceneSurface::Plane(p) => f(&p.input(needs, u, v, du, dv, &self.lights)),
        }
    }

    /// [`Scene::shade_dyn`] with the sphere's angle functions taken from `memo`
    /// where it holds them ([`AngleMemo`]): the same result bit for bit, for a
    /// caller that shades many regions sharing their `u` or `v` ranges (a bake's
    /// rows and columns). The plane has no angles and ignores it.
    pub fn shade_dyn_memo<S: DynEval + PureCarrier>(
        &self,
        shader: &dyn DynShader,
        u: &S,
        v: &S,
        du: f32,
        dv: f32,
        memo: &mut AngleMemo<S>,
    ) -> Shaded<S> {
        match &self.surface {
            SceneSurface::Sphere(sphere) => {
                let (uv, l) = ((u.clone(), v.clone()), &self.lights);
                sphere.shade_memo(shader.needs(), uv, (du, dv), l, memo, |i| S::run(shader, i))
            }
            SceneSurface::Plane(_) => self.shade_dyn(shader, u, v, du, dv),
        }
    }

    /// The input of a shader with needs `needs` at `(u, v)` with steps `du`, `dv`:
    /// the surface's own ([`Surface::input`]; the sphere's shifts its points by
    /// rotation over ranges).
    #[inline(always)]
    pub fn input<S: DynEval>(
        &self,
        u: &S,
        v: &S,
        du: f32,
        dv: f32,
        needs: Needs,
    ) -> ShadeInput<'_, S> {
        self.surface
            .input(needs, u.clone(), v.clone(), du, dv, &self.lights)
    }
}
