//! What a surface supplies, the reference [`Plane`], and the [`shade`] driver.
//! The figures' [`Sphere`](super::Sphere) is in `sphere.rs`.

use affine_core::{Color, Deriv, Grad, Vec3};

use super::{
    DerivKind, GlobalSet, Globals, Lights, Needs, Real, ShadeInput, Shaded, Shader, SharedSpaces,
    Spaces,
};

/// A parametric surface: the globals as functions of the parameters `(u, v)`.
///
/// `globals` is generic over the number type so that one definition serves points,
/// ranges and the derivative carriers: [`shade`] calls it with `T = S` for the plain
/// globals and with `T = Deriv<S>` (seeded `u = (u, u + du, u)`, `v = (v, v, v + dv)`)
/// or `T = Grad<S>` (seeded `du/du = 1`, `dv/dv = 1`) for the derivative copies.
pub trait Surface {
    /// The globals at `(u, v)` with parameter steps `du`, `dv`. Only the members of
    /// `needs` have to be meaningful.
    fn globals<T: Real>(&self, u: &T, v: &T, du: f32, dv: f32, needs: GlobalSet) -> Globals<T>;

    /// The coordinate systems of the scene this surface is seen in (what
    /// `transform("object", P)` and the others use). Every space coincides with
    /// world space unless the surface says otherwise.
    fn spaces(&self) -> SharedSpaces {
        SharedSpaces::Identity
    }

    /// The input of a shader with `needs` at `(u, v)` with steps `du`, `dv`:
    /// [`shade_input`] (the globals from [`Surface::globals`], their derivative
    /// copies from the same function on the derivative carriers) unless the
    /// surface has a better way to make them (the sphere shifts its points by
    /// rotation: [`Sphere`](super::Sphere)). What [`shade`] and the facade's
    /// scene call.
    fn input<'a, S: Real>(
        &self,
        needs: Needs,
        u: S,
        v: S,
        du: f32,
        dv: f32,
        lights: &'a Lights,
    ) -> ShadeInput<'a, S> {
        shade_input(needs, self, u, v, du, dv, lights)
    }
}

/// The reference surface: the unit square of the plane `z = 0`, seen from a fixed eye.
///
/// `P = (u, v, 0)`, `s = u`, `t = v`, `N = Ng = (0, 0, 1)`, `dPdu = (1, 0, 0)`,
/// `dPdv = (0, 1, 0)`, `I = P - E`, `Cs`/`Os` from the fields. Object and shader
/// space are world space; camera space looks from the eye at the square's centre
/// with `+y` up.
///
/// ```
/// use shaders_stdlib::{Affine, Scalar};
/// use shaders_stdlib::{shade, shader, Lights, Plane, Shaded};
///
/// shader! {
///     /// The texture coordinates as a colour.
///     pub surface st() { Ci = color(s, t, 0.0); }
/// }
/// let plane = Plane::default(); // s = u, t = v on the unit square
/// let r: Shaded<Affine> = shade(&St::default(), &plane, Affine::from_range(0.25, 0.5),
///                               Affine::from_range(0.5, 0.75), 0.25, 0.25, &Lights::default());
/// assert!(r.ci.r.bounds().contains(0.25) && r.ci.r.bounds().contains(0.5));
/// assert!(r.ci.g.bounds().lo() >= 0.5 - 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Plane {
    /// The eye position `E`.
    pub eye: [f32; 3],
    /// The surface colour `Cs`.
    pub color: [f32; 3],
    /// The surface opacity `Os`.
    pub opacity: [f32; 3],
}

impl Default for Plane {
    /// Eye at `(0.5, 0.5, 2)` above the square's centre, white, opaque.
    fn default() -> Plane {
        Plane {
            eye: [0.5, 0.5, 2.0],
            color: [1.0; 3],
            opacity: [1.0; 3],
        }
    }
}

impl Surface for Plane {
    fn globals<T: Real>(&self, u: &T, v: &T, du: f32, dv: f32, _needs: GlobalSet) -> Globals<T> {
        let c = |x: f32| T::cst(x);
        let p = Vec3::new(u.clone(), v.clone(), c(0.0));
        let e = Vec3::cst(self.eye[0], self.eye[1], self.eye[2]);
        let mut g = Globals::zero();
        g.i = p.clone() - e.clone();
        g.p = p;
        g.e = e;
        g.n = Vec3::cst(0.0, 0.0, 1.0);
        g.ng = Vec3::cst(0.0, 0.0, 1.0);
        g.unit_normal = true;
        g.s = u.clone();
        g.t = v.clone();
        g.u = u.clone();
        g.v = v.clone();
        g.du = c(du);
        g.dv = c(dv);
        g.dpdu = Vec3::cst(1.0, 0.0, 0.0);
        g.dpdv = Vec3::cst(0.0, 1.0, 0.0);
        g.cs = Color::cst(self.color[0], self.color[1], self.color[2]);
        g.os = Color::cst(self.opacity[0], self.opacity[1], self.opacity[2]);
        g
    }

    fn spaces(&self) -> SharedSpaces {
        SharedSpaces::Shared(Spaces::camera(self.eye, [0.5, 0.5, 0.0], [0.0, 1.0, 0.0]))
    }
}

/// Fills `L` and `Cl` of `g` from the first non-ambient light (the globals a
/// shader reads outside `illuminance`), in place: a `Globals<Affine>` is several
/// kilobytes, so the inputs are built where they stay rather than moved.
/// Only where `needs` reads `L` or `Cl` ([`reads_lights`]) do the inputs call it.
#[inline]
pub fn add_lights<T: Real>(g: &mut Globals<T>, lights: &Lights) {
    if let Some(l) = lights.first_direct() {
        if let Some(d) = l.direction_from(&g.p) {
            g.l = d;
        }
        g.cl = Color::new(T::cst(l.color.r), T::cst(l.color.g), T::cst(l.color.b));
    }
}

/// Whether globals with these members read the light globals `L` or `Cl` (the
/// lighting built-ins take the lights themselves, so most shaders do not).
#[inline]
pub fn reads_lights(needs: GlobalSet) -> bool {
    needs.contains(GlobalSet::L) || needs.contains(GlobalSet::CL)
}

/// Shade `shader` on `surface` at parameters `(u, v)` (points or ranges) with
/// parameter steps `du`, `dv`: computes the globals the shader needs, their
/// derivative copies if it needs any ([`Surface::input`]), and runs it.
#[inline]
pub fn shade<Sh, Su, S>(
    shader: &Sh,
    surface: &Su,
    u: S,
    v: S,
    du: f32,
    dv: f32,
    lights: &Lights,
) -> Shaded<S>
where
    Sh: Shader + ?Sized,
    Su: Surface + ?Sized,
    S: Real,
{
    shader.shade(&surface.input(Sh::NEEDS, u, v, du, dv, lights))
}

/// The input a shader with these `needs` reads on `surface` at `(u, v)`: the
/// globals, their derivative copies when `needs.deriv` is not empty (as
/// `Deriv` or `Grad` by `needs.kind`), the lights and, when `needs.spaces`, the
/// surface's spaces (identity otherwise). What
/// [`shade`] passes; for a [`DynShader`](super::DynShader) from a registry, call
/// `shade_input(sh.needs(), ...)` and then `sh.shade_interval(&input)` or its kin.
#[inline(always)]
pub fn shade_input<'a, Su, S>(
    needs: Needs,
    surface: &Su,
    u: S,
    v: S,
    du: f32,
    dv: f32,
    lights: &'a Lights,
) -> ShadeInput<'a, S>
where
    Su: Surface + ?Sized,
    S: Real,
{
    // Built as one struct literal per case (rather than filled in and returned), so
    // that where this is inlined the input is made in place: a point sample would
    // otherwise copy it, kilobytes for the derivative copies, several times.
    let globals = globals_lit(surface, (&u, &v), du, dv, needs.read, lights);
    let spaces = spaces_of(needs, surface);
    if needs.deriv.is_empty() {
        return ShadeInput {
            globals,
            deriv: None,
            grad: None,
            lights,
            spaces,
        };
    }
    match needs.kind {
        DerivKind::Deriv => {
            let (ud, vd) = deriv_inputs(&u, &v, du, dv);
            let d = globals_lit(surface, (&ud, &vd), du, dv, needs.deriv, lights);
            ShadeInput {
                globals,
                deriv: Some(d),
                grad: None,
                lights,
                spaces,
            }
        }
        DerivKind::Grad => {
            let (ug, vg) = grad_inputs(&u, &v);
            let g = globals_lit(surface, (&ug, &vg), du, dv, needs.deriv, lights);
            ShadeInput {
                globals,
                deriv: None,
                grad: Some(g),
                lights,
                spaces,
            }
        }
    }
}

/// What [`shade_input`] adds to the plain globals, for an `input` whose globals
/// the surface has filled in place (`needs.read`, without the lights'): the
/// lights' globals and the derivative copies. Its `spaces` are the caller's.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn complete_input<'a, Su, S>(
    needs: Needs,
    surface: &Su,
    input: &mut ShadeInput<'a, S>,
    u: &S,
    v: &S,
    du: f32,
    dv: f32,
    lights: &'a Lights,
) where
    Su: Surface + ?Sized,
    S: Real,
{
    if reads_lights(needs.read) {
        add_lights(&mut input.globals, lights);
    }
    if needs.deriv.is_empty() {
        return;
    }
    match needs.kind {
        DerivKind::Deriv => {
            let (ud, vd) = deriv_inputs(u, v, du, dv);
            input.deriv = Some(globals_lit(
                surface,
                (&ud, &vd),
                du,
                dv,
                needs.deriv,
                lights,
            ));
        }
        DerivKind::Grad => {
            let (ug, vg) = grad_inputs(u, v);
            input.grad = Some(globals_lit(
                surface,
                (&ug, &vg),
                du,
                dv,
                needs.deriv,
                lights,
            ));
        }
    }
}

/// The surface's spaces where the shader maps between them, identity otherwise.
#[inline(always)]
pub(crate) fn spaces_of<Su: Surface + ?Sized>(needs: Needs, surface: &Su) -> SharedSpaces {
    if needs.spaces {
        surface.spaces()
    } else {
        SharedSpaces::Identity
    }
}

/// The surface's globals of `set` at `(u, v)` (on any carrier: the plain one, or
/// the derivative carriers with the parameters lifted to them), with the
/// lights' globals where `set` reads them.
#[inline(always)]
fn globals_lit<Su, D>(
    surface: &Su,
    (u, v): (&D, &D),
    du: f32,
    dv: f32,
    set: GlobalSet,
    lights: &Lights,
) -> Globals<D>
where
    Su: Surface + ?Sized,
    D: Real,
{
    let mut g = surface.globals(u, v, du, dv, set);
    if reads_lights(set) {
        add_lights(&mut g, lights);
    }
    g
}

/// `u` and `v` as divided-difference triples with steps `du`, `dv`.
#[inline(always)]
fn deriv_inputs<S: Real>(u: &S, v: &S, du: f32, dv: f32) -> (Deriv<S>, Deriv<S>) {
    (
        Deriv::new(u.clone(), u.add_f32(du), u.clone()),
        Deriv::new(v.clone(), v.clone(), v.add_f32(dv)),
    )
}

/// `u` and `v` as the gradient carrier's variables.
#[inline(always)]
fn grad_inputs<S: Real>(u: &S, v: &S) -> (Grad<S>, Grad<S>) {
    (Grad::variable_u(u.clone()), Grad::variable_v(v.clone()))
}
