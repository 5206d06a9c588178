//! [`Scene`]: a surface, its eye and its lights; shading at points and over regions.

use std::borrow::Cow;

use affine_core::{affine::Affine, Interval, Raa, Slot};
use shaders_stdlib::{
    add_lights, shade, DerivKind, DynShader, Lights, Needs, Real, ShadeInput, Shaded, Shader,
    Spaces, Surface,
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
    /// The parameter range `[lo, hi]` as a value of this type (`lo <= hi`, finite).
    fn over(lo: f64, hi: f64) -> Self;
    /// The range of the region's `u` (`Slot::U`) or `v` parameter: [`Region::over`]
    /// except for [`Raa`], which keeps the two in their fixed slots.
    fn over_slot(slot: Slot, lo: f64, hi: f64) -> Self {
        let _ = slot;
        Self::over(lo, hi)
    }
}

impl Region for Interval {
    fn over(lo: f64, hi: f64) -> Interval {
        Interval::new(lo, hi)
    }
}

impl Region for Affine {
    fn over(lo: f64, hi: f64) -> Affine {
        Affine::from_range(lo, hi)
    }
}

impl Region for Raa {
    fn over(lo: f64, hi: f64) -> Raa {
        Raa::from_range(lo, hi)
    }
    fn over_slot(slot: Slot, lo: f64, hi: f64) -> Raa {
        Raa::input(slot, lo, hi)
    }
}

/// The number types a type-erased shader ([`DynShader`]) runs on: `f32`, `f64`,
/// [`Interval`], [`Affine`] and [`Raa`].
pub trait DynEval: Real {
    /// Whether values of this type are ranges (interval, affine) rather than points.
    const RANGE: bool;
    /// Runs `shader` on `input` in this number type.
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, Self>) -> Shaded<Self>;
    /// A value enclosing the real constant known to lie in `[lo, hi]` (points take
    /// the midpoint).
    fn enclose(lo: f64, hi: f64) -> Self;
}

impl DynEval for f32 {
    const RANGE: bool = false;
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, f32>) -> Shaded<f32> {
        shader.shade_f32(input)
    }
    fn enclose(lo: f64, hi: f64) -> f32 {
        (0.5 * (lo + hi)) as f32
    }
}

impl DynEval for f64 {
    const RANGE: bool = false;
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, f64>) -> Shaded<f64> {
        shader.shade_f64(input)
    }
    fn enclose(lo: f64, hi: f64) -> f64 {
        0.5 * (lo + hi)
    }
}

impl DynEval for Interval {
    const RANGE: bool = true;
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, Interval>) -> Shaded<Interval> {
        shader.shade_interval(input)
    }
    fn enclose(lo: f64, hi: f64) -> Interval {
        Interval::new(lo, hi)
    }
}

impl DynEval for Affine {
    const RANGE: bool = true;
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, Affine>) -> Shaded<Affine> {
        shader.shade_affine(input)
    }
    fn enclose(lo: f64, hi: f64) -> Affine {
        Affine::from_range(lo, hi)
    }
}

impl DynEval for Raa {
    const RANGE: bool = true;
    fn run(shader: &dyn DynShader, input: &ShadeInput<'_, Raa>) -> Shaded<Raa> {
        shader.shade_raa(input)
    }
    fn enclose(lo: f64, hi: f64) -> Raa {
        Raa::from_range(lo, hi)
    }
}

/// `(cos x, sin x)` as enclosures: libm's values widened by `4 eps |y|` plus the
/// smallest normal (libm's cos and sin are within 1 ulp), clipped to `[-1, 1]`.
fn cos_sin<S: DynEval>(x: f64) -> [S; 2] {
    [x.cos(), x.sin()].map(|y| {
        let e = 4.0 * f64::EPSILON * y.abs() + f64::MIN_POSITIVE;
        S::enclose((y - e).max(-1.0), (y + e).min(1.0))
    })
}

/// The input of a shader with needs `needs` on `surface` at `(u, v)`: the globals it
/// reads and, when it takes derivatives, their copies as divided-difference triples
/// (`u = (u, u + du, u)`, `v = (v, v, v + dv)`) or with partials: the runtime's
/// [`shaders_stdlib::shade_input`], with the needs known only at run time.
pub fn shade_input<'a, S: Real, Su: Surface + ?Sized>(
    surface: &Su,
    u: &S,
    v: &S,
    du: f32,
    dv: f32,
    needs: Needs,
    lights: &'a Lights,
) -> ShadeInput<'a, S> {
    shaders_stdlib::shade_input(needs, surface, u.clone(), v.clone(), du, dv, lights)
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
        shade(
            shader,
            &self.surface,
            s,
            t,
            self.step,
            self.step,
            &self.lights,
        )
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
        shader.shade(&self.input(&u, &v, du, dv, Sh::NEEDS))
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
        S::run(shader, &self.input(u, v, du, dv, shader.needs()))
    }

    /// The input of a shader with needs `needs` at `(u, v)` with steps `du`, `dv`.
    ///
    /// On the sphere, over ranges, the divided-difference copies come from
    /// [`Sphere::with_derivs`] (the shifted points by rotation, sharing the noise
    /// symbols of the point itself); otherwise from [`shade_input`], as the
    /// runtime's `shade` does.
    #[inline(always)]
    pub fn input<S: DynEval>(
        &self,
        u: &S,
        v: &S,
        du: f32,
        dv: f32,
        needs: Needs,
    ) -> ShadeInput<'_, S> {
        use std::f32::consts::PI;
        if let SceneSurface::Sphere(sphere) = &self.surface {
            if S::RANGE && needs.kind == DerivKind::Deriv && !needs.deriv.is_empty() {
                // The angle steps exactly as the surface computes them: du * f32(2 PI)
                // and dv * f32(PI), products of two f32s, exact in f64.
                let rot = [
                    cos_sin::<S>(du as f64 * (2.0 * PI) as f64),
                    cos_sin::<S>(dv as f64 * PI as f64),
                ];
                let (globals, deriv) = sphere.with_derivs(u, v, du, dv, needs, &rot);
                let mut input = ShadeInput {
                    globals,
                    deriv: Some(deriv),
                    grad: None,
                    lights: &self.lights,
                    spaces: if needs.spaces {
                        Cow::Owned(sphere.spaces())
                    } else {
                        Cow::Borrowed(&Spaces::IDENTITY)
                    },
                };
                add_lights(&mut input.globals, &self.lights);
                if let Some(d) = input.deriv.as_mut() {
                    add_lights(d, &self.lights);
                }
                return input;
            }
        }
        shade_input(&self.surface, u, v, du, dv, needs, &self.lights)
    }
}
