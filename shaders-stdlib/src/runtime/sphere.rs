//! The unit sphere of the paper's figures.

use affine_core::{Color, Deriv, Vec3};

use super::angle_memo::{AngleMemo, PureCarrier};
use super::surface::{complete_input, spaces_of};
use super::{
    reads_lights, shade_input, DerivKind, GlobalSet, Globals, Lights, Needs, Real, ShadeInput,
    SharedSpaces, Spaces, Surface,
};

/// A sphere of radius `radius` at the origin, parametrized over the whole unit square.
///
/// With `theta = 2*PI*(u - 1/2)` (around the `y` axis) and `phi = PI*(v - 1/2)`
/// (latitude, `v = 0` the south pole, `v = 1` the north pole):
///
/// ```text
/// P    = radius * (cos(phi) sin(theta), sin(phi), cos(phi) cos(theta))
/// dPdu = 2*PI*radius * (cos(phi) cos(theta), 0, -cos(phi) sin(theta))
/// dPdv =   PI*radius * (-sin(phi) sin(theta), cos(phi), -sin(phi) cos(theta))
/// N = Ng = P / radius   (outward; equal to normalize(dPdu x dPdv) where that is defined)
/// s = u, t = v, I = P - E
/// ```
///
/// so `u = 1/2` faces `+z` (the figures' eye) and the seam `u = 0 = 1` is at the back.
/// Only the globals in the shader's `needs` are computed: a shader reading only `s`
/// and `t` costs no trigonometry. Over a region `u` and `v` are affine forms (or
/// intervals, or derivative carriers), and every global above is computed from
/// them in the same number type, so correlations through `u` and `v` are kept.
#[derive(Clone, Debug, PartialEq)]
pub struct Sphere {
    /// The radius (1 for the figures).
    pub radius: f32,
    /// The eye position `E`.
    pub eye: [f32; 3],
    /// The surface colour `Cs`.
    pub color: [f32; 3],
    /// The surface opacity `Os`.
    pub opacity: [f32; 3],
}

impl Default for Sphere {
    /// The figures' sphere: unit radius, white, opaque, eye at [`Sphere::FIGURE_EYE`].
    fn default() -> Sphere {
        Sphere {
            radius: 1.0,
            eye: Sphere::FIGURE_EYE,
            color: [1.0; 3],
            opacity: [1.0; 3],
        }
    }
}

impl Sphere {
    /// The figures' eye: on the `+z` side, a little above the equator, 4 units away
    /// from the centre (`(0, 1, 3.87)` has length 4).
    pub const FIGURE_EYE: [f32; 3] = [0.0, 1.0, 3.872_983_3];

    /// The parameters `(u, v)` of a point on the sphere (the inverse of `P(u, v)`),
    /// in `[0, 1]`; `p` need not be exactly on the sphere (it is projected).
    pub fn uv_of(&self, p: [f64; 3]) -> (f64, f64) {
        let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt().max(1e-300);
        let phi = (p[1] / r).clamp(-1.0, 1.0).asin();
        let theta = p[0].atan2(p[2]);
        let u = theta / (2.0 * std::f64::consts::PI) + 0.5;
        let v = phi / std::f64::consts::PI + 0.5;
        (u.clamp(0.0, 1.0), v.clamp(0.0, 1.0))
    }
}

/// The trigonometry of one shading point or region, computed once: `st, ct` =
/// `sin, cos(theta)`, `sp, cp` = `sin, cos(phi)`, and the products `a = cp*st`,
/// `b = cp*ct` of the normal; `c = sp*st` and `d = sp*ct`, which only the
/// tangent `dPdv` and the shifted points need, on request ([`Trig::c`], [`Trig::d`]).
struct Trig<T> {
    st: T,
    ct: T,
    sp: T,
    cp: T,
    a: T,
    b: T,
}

impl<T: Real> Trig<T> {
    #[inline]
    fn new(u: &T, v: &T) -> Trig<T> {
        Trig::of_angles(theta_sin_cos(u), phi_sin_cos(v))
    }

    /// From `(sin, cos)` of `theta` and of `phi`.
    #[inline]
    fn of_angles((st, ct): (T, T), (sp, cp): (T, T)) -> Trig<T> {
        Trig {
            a: cp.clone() * st.clone(),
            b: cp.clone() * ct.clone(),
            st,
            ct,
            sp,
            cp,
        }
    }

    /// `sin(phi) sin(theta)`.
    #[inline]
    fn c(&self) -> T {
        self.sp.clone() * self.st.clone()
    }

    /// `sin(phi) cos(theta)`.
    #[inline]
    fn d(&self) -> T {
        self.sp.clone() * self.ct.clone()
    }

    /// `N` (the unit normal, `P / radius`).
    #[inline]
    fn normal(&self) -> Vec3<T> {
        Vec3::new(self.a.clone(), self.sp.clone(), self.b.clone())
    }
}

/// `(sin, cos)` of `theta = 2 PI (u - 1/2)`: affine in the input, exact up to
/// the rounding of the constants, which every number type accounts for itself.
#[inline]
fn theta_sin_cos<T: Real>(u: &T) -> (T, T) {
    u.sub_f32(0.5).mul_f32(2.0 * std::f32::consts::PI).sin_cos()
}

/// `(sin, cos)` of `phi = PI (v - 1/2)`, as [`theta_sin_cos`].
#[inline]
fn phi_sin_cos<T: Real>(v: &T) -> (T, T) {
    v.sub_f32(0.5).mul_f32(std::f32::consts::PI).sin_cos()
}

/// The geometry at one point from `(a, b, c, d, sp, cp)`: `(N, dPdu, dPdv)`.
#[inline]
fn frame<T: Real>(r: f32, a: &T, b: &T, c: &T, d: &T, sp: &T, cp: &T) -> [Vec3<T>; 3] {
    let n = Vec3::new(a.clone(), sp.clone(), b.clone());
    let [dpdu, dpdv] = tangents(r, a, b, c, d, cp);
    [n, dpdu, dpdv]
}

/// `(dPdu, dPdv)` from `(a, b, c, d, cp)`.
#[inline]
fn tangents<T: Real>(r: f32, a: &T, b: &T, c: &T, d: &T, cp: &T) -> [Vec3<T>; 2] {
    use std::f32::consts::PI;
    let dpdu = Vec3::new(
        b.mul_f32(2.0 * PI * r),
        T::cst(0.0),
        a.mul_f32(-2.0 * PI * r),
    );
    let dpdv = Vec3::new(c.mul_f32(-PI * r), cp.mul_f32(PI * r), d.mul_f32(-PI * r));
    [dpdu, dpdv]
}

impl Sphere {
    /// Fills the geometric globals of `needs` from the normal and tangents.
    #[inline]
    fn fill<T: Real>(&self, g: &mut Globals<T>, [n, dpdu, dpdv]: [Vec3<T>; 3], needs: GlobalSet) {
        let p = if self.radius == 1.0 {
            n.clone()
        } else {
            n.mul_f32(self.radius)
        };
        if needs.contains(GlobalSet::I) {
            g.i = p.clone() - g.e.clone();
        }
        g.p = p;
        g.ng = n.clone();
        g.n = n;
        // N = (cos phi sin theta, sin phi, cos phi cos theta): unit.
        g.unit_normal = true;
        g.dpdu = dpdu;
        g.dpdv = dpdv;
    }

    /// The globals that do not depend on the geometry, written into `g`.
    #[inline]
    fn base_into<T: Real>(&self, g: &mut Globals<T>, u: &T, v: &T, du: f32, dv: f32) {
        g.s = u.clone();
        g.t = v.clone();
        g.u = u.clone();
        g.v = v.clone();
        g.du = T::cst(du);
        g.dv = T::cst(dv);
        g.cs = Color::cst(self.color[0], self.color[1], self.color[2]);
        g.os = Color::cst(self.opacity[0], self.opacity[1], self.opacity[2]);
        g.e = Vec3::cst(self.eye[0], self.eye[1], self.eye[2]);
    }

    /// The plain globals and their divided-difference copies at once, with the
    /// shifted points computed by rotation instead of by new trigonometry.
    ///
    /// `theta(u + du) = theta + du_angle` with `du_angle = du * f32(2 PI)`, and
    /// `phi(v + dv) = phi + dv_angle`, `dv_angle = dv * f32(PI)`, so by the angle sums
    /// `sin(theta + x) = st cos x + ct sin x`, `cos(theta + x) = ct cos x - st sin x`
    /// (and the same for `phi`) every global at the shifted points is a linear
    /// combination of the products `a, b, c, d` at `(u, v)` with the uniform
    /// coefficients `rot = [[cos du_angle, sin du_angle], [cos dv_angle, sin dv_angle]]`
    /// (given as enclosures by the caller). On affine forms the three corners of the
    /// triple then share their noise symbols, and `Du(P) = (P(u + du) - P(u))/du`
    /// keeps its correlation instead of dividing two independent errors by `du`.
    pub fn with_derivs<T: Real>(
        &self,
        u: &T,
        v: &T,
        du: f32,
        dv: f32,
        needs: Needs,
        rot: &[[T; 2]; 2],
    ) -> (Globals<T>, Globals<Deriv<T>>) {
        let (plain, deriv) = self.rotated_frames(u, v, rot);
        let (ud, vd) = shifted_parameters(u, v, du, dv);
        (
            self.globals_from((u, v), (du, dv), plain, needs.read, None),
            self.globals_from((&ud, &vd), (du, dv), deriv, needs.deriv, None),
        )
    }

    /// The frames `[N, dPdu, dPdv]` at `(u, v)` and as divided-difference
    /// triples over the points shifted by rotation ([`Sphere::with_derivs`]).
    #[inline(always)]
    #[allow(clippy::type_complexity)]
    fn rotated_frames<T: Real>(
        &self,
        u: &T,
        v: &T,
        rot: &[[T; 2]; 2],
    ) -> ([Vec3<T>; 3], [Vec3<Deriv<T>>; 3]) {
        let k = Trig::new(u, v);
        let (kc, kd) = (k.c(), k.d());
        let (cu, su) = (&rot[0][0], &rot[0][1]);
        let (cv, sv) = (&rot[1][0], &rot[1][1]);
        let r = self.radius;
        let here = frame(r, &k.a, &k.b, &kc, &kd, &k.sp, &k.cp);
        // Rotation about the axis by du_angle: (a, b) and (c, d) turn, sp and cp stay.
        let au = k.a.clone() * cu.clone() + k.b.clone() * su.clone();
        let bu = k.b.clone() * cu.clone() - k.a.clone() * su.clone();
        let cu_ = kc.clone() * cu.clone() + kd.clone() * su.clone();
        let du_ = kd.clone() * cu.clone() - kc.clone() * su.clone();
        let at_u = frame(r, &au, &bu, &cu_, &du_, &k.sp, &k.cp);
        // Latitude shift by dv_angle: cp' = cp cv - sp sv, sp' = sp cv + cp sv, so
        // a' = a cv - c sv, b' = b cv - d sv, c' = c cv + a sv, d' = d cv + b sv.
        let av = k.a.clone() * cv.clone() - kc.clone() * sv.clone();
        let bv = k.b.clone() * cv.clone() - kd.clone() * sv.clone();
        let cv_ = kc.clone() * cv.clone() + k.a.clone() * sv.clone();
        let dv_ = kd.clone() * cv.clone() + k.b.clone() * sv.clone();
        let spv = k.sp.clone() * cv.clone() + k.cp.clone() * sv.clone();
        let cpv = k.cp.clone() * cv.clone() - k.sp.clone() * sv.clone();
        let at_v = frame(r, &av, &bv, &cv_, &dv_, &spv, &cpv);
        let tri = |x: &Vec3<T>, y: &Vec3<T>, z: &Vec3<T>| {
            Vec3::new(
                Deriv::new(x.x.clone(), y.x.clone(), z.x.clone()),
                Deriv::new(x.y.clone(), y.y.clone(), z.y.clone()),
                Deriv::new(x.z.clone(), y.z.clone(), z.z.clone()),
            )
        };
        let deriv = [
            tri(&here[0], &at_u[0], &at_v[0]),
            tri(&here[1], &at_u[1], &at_v[1]),
            tri(&here[2], &at_u[2], &at_v[2]),
        ];
        (here, deriv)
    }

    /// Every global from the frame `[N, dPdu, dPdv]`, as one value: `I` where
    /// `needs` reads it, `L` and `Cl` where `lights` are given and `needs` reads
    /// them ([`reads_lights`]), zero otherwise. One literal, instead of a
    /// zeroed value filled in field by field: a `Globals<Deriv<Affine>>` is
    /// 35 KB, and each whole write or move of it costs about as much as a
    /// sparse product (LLVM still moves the finished value into the input once
    /// or twice; BENCHMARKS.md, "The divided-difference input without copies").
    #[inline(always)]
    fn globals_from<T: Real>(
        &self,
        (u, v): (&T, &T),
        (du, dv): (f32, f32),
        [n, dpdu, dpdv]: [Vec3<T>; 3],
        needs: GlobalSet,
        lights: Option<&Lights>,
    ) -> Globals<T> {
        let p = if self.radius == 1.0 {
            n.clone()
        } else {
            n.mul_f32(self.radius)
        };
        let e = Vec3::cst(self.eye[0], self.eye[1], self.eye[2]);
        let i = if needs.contains(GlobalSet::I) {
            p.clone() - e.clone()
        } else {
            Vec3::zero()
        };
        let light = lights
            .filter(|_| reads_lights(needs))
            .and_then(Lights::first_direct);
        let l = light
            .and_then(|l| l.direction_from(&p))
            .unwrap_or_else(Vec3::zero);
        let cl = match light {
            Some(l) => Color::new(T::cst(l.color.r), T::cst(l.color.g), T::cst(l.color.b)),
            None => Color::cst(0.0, 0.0, 0.0),
        };
        Globals {
            ng: n.clone(),
            n,
            p,
            i,
            e,
            s: u.clone(),
            t: v.clone(),
            u: u.clone(),
            v: v.clone(),
            du: T::cst(du),
            dv: T::cst(dv),
            dpdu,
            dpdv,
            cs: Color::cst(self.color[0], self.color[1], self.color[2]),
            os: Color::cst(self.opacity[0], self.opacity[1], self.opacity[2]),
            l,
            cl,
            // N = (cos phi sin theta, sin phi, cos phi cos theta): unit.
            unit_normal: true,
        }
    }

    /// [`Surface::globals`] written into `g` (fresh from [`Globals::zero`]), with
    /// the trigonometry from `trig` (called only where the geometry is needed).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn fill_globals<T: Real>(
        &self,
        g: &mut Globals<T>,
        u: &T,
        v: &T,
        du: f32,
        dv: f32,
        needs: GlobalSet,
        trig: impl FnOnce() -> Trig<T>,
    ) {
        self.base_into(g, u, v, du, dv);
        // P is needed for P itself, for I = P - E, for the normals (N = P / radius),
        // and by the lighting built-ins (which the macro's needs count as reading P).
        let geometry = [
            GlobalSet::P,
            GlobalSet::N,
            GlobalSet::NG,
            GlobalSet::I,
            GlobalSet::DPDU,
            GlobalSet::DPDV,
        ]
        .iter()
        .any(|&x| needs.contains(x));
        if geometry {
            let k = trig();
            // The tangents (and the products c, d only they use) where read.
            let [dpdu, dpdv] = if needs.contains(GlobalSet::DPDU) || needs.contains(GlobalSet::DPDV)
            {
                tangents(self.radius, &k.a, &k.b, &k.c(), &k.d(), &k.cp)
            } else {
                [Vec3::zero(), Vec3::zero()]
            };
            self.fill(g, [k.normal(), dpdu, dpdv], needs);
        }
    }

    /// `f` of the shader input at `(u, v)` ([`Surface::input`]), made in place
    /// and lent to `f`: returned, a range type's input is copied whole (15 KB for
    /// `Raa` with its derivative slots), a point's globals once more.
    #[inline(always)]
    pub fn shade_lent<'a, S: Real, R>(
        &self,
        needs: Needs,
        (u, v): (S, S),
        (du, dv): (f32, f32),
        lights: &'a Lights,
        f: impl FnOnce(&ShadeInput<'a, S>) -> R,
    ) -> R {
        self.lend(needs, (&u, &v), (du, dv), lights, || Trig::new(&u, &v), f)
    }

    /// [`Sphere::shade_lent`] with the angles' `sin` and `cos` taken from `memo`
    /// where it holds them (see [`AngleMemo`]): the same input, computed once per
    /// parameter value for a texture's rows and columns.
    #[inline(always)]
    pub fn shade_memo<'a, S: PureCarrier, R>(
        &self,
        needs: Needs,
        (u, v): (S, S),
        (du, dv): (f32, f32),
        lights: &'a Lights,
        memo: &mut AngleMemo<S>,
        f: impl FnOnce(&ShadeInput<'a, S>) -> R,
    ) -> R {
        let trig = || Trig::of_angles(memo.theta(&u, theta_sin_cos), memo.phi(&v, phi_sin_cos));
        self.lend(needs, (&u, &v), (du, dv), lights, trig, f)
    }

    /// The input made in place with the trigonometry from `trig`, lent to `f`.
    /// Shaders whose derivatives are divided differences over ranges take the
    /// shifted points by rotation ([`Sphere::with_derivs`]) instead.
    #[inline(always)]
    fn lend<'a, S: Real, R>(
        &self,
        needs: Needs,
        (u, v): (&S, &S),
        (du, dv): (f32, f32),
        lights: &'a Lights,
        trig: impl FnOnce() -> Trig<S>,
        f: impl FnOnce(&ShadeInput<'a, S>) -> R,
    ) -> R {
        if rotated_derivs::<S>(needs) {
            return f(&self.rotated_input(needs, (u, v), (du, dv), lights));
        }
        let mut input = ShadeInput {
            globals: Globals::zero(),
            deriv: None,
            grad: None,
            lights,
            spaces: spaces_of(needs, self),
        };
        self.fill_globals(&mut input.globals, u, v, du, dv, needs.read, trig);
        complete_input(needs, self, &mut input, u, v, du, dv, lights);
        f(&input)
    }

    /// The input of a shader whose derivatives are divided differences over a
    /// range type ([`rotated_derivs`]): the shifted points by rotation
    /// ([`Sphere::with_derivs`]), the lights' globals where read, as one value
    /// built where it stays.
    #[inline(always)]
    fn rotated_input<'a, S: Real>(
        &self,
        needs: Needs,
        (u, v): (&S, &S),
        (du, dv): (f32, f32),
        lights: &'a Lights,
    ) -> ShadeInput<'a, S> {
        use std::f32::consts::PI;
        // The angle steps exactly as the surface computes them: du * f32(2 PI)
        // and dv * f32(PI), products of two f32s, exact in f64.
        let rot = [
            cos_sin::<S>(du as f64 * (2.0 * PI) as f64),
            cos_sin::<S>(dv as f64 * PI as f64),
        ];
        let (plain, deriv) = self.rotated_frames(u, v, &rot);
        let (ud, vd) = shifted_parameters(u, v, du, dv);
        ShadeInput {
            globals: self.globals_from((u, v), (du, dv), plain, needs.read, Some(lights)),
            deriv: Some(self.globals_from((&ud, &vd), (du, dv), deriv, needs.deriv, Some(lights))),
            grad: None,
            lights,
            spaces: spaces_of(needs, self),
        }
    }
}

/// `u` and `v` as divided-difference triples: `(u, u + du, u)` and `(v, v, v + dv)`.
#[inline(always)]
fn shifted_parameters<T: Real>(u: &T, v: &T, du: f32, dv: f32) -> (Deriv<T>, Deriv<T>) {
    (
        Deriv::new(u.clone(), u.add_f32(du), u.clone()),
        Deriv::new(v.clone(), v.clone(), v.add_f32(dv)),
    )
}

/// Whether a shader with `needs` on the carrier `S` takes its divided
/// differences' shifted points by rotation ([`Sphere::with_derivs`]): range
/// types with `Deriv` globals; points and `Grad` go through [`shade_input`].
#[inline(always)]
fn rotated_derivs<S: Real>(needs: Needs) -> bool {
    S::RANGE && needs.kind == DerivKind::Deriv && !needs.deriv.is_empty()
}

impl Surface for Sphere {
    #[inline]
    fn globals<T: Real>(&self, u: &T, v: &T, du: f32, dv: f32, needs: GlobalSet) -> Globals<T> {
        let mut g = Globals::zero();
        self.fill_globals(&mut g, u, v, du, dv, needs, || Trig::new(u, v));
        g
    }

    /// Object and shader space are world space (the sphere sits at the origin,
    /// unscaled); camera space looks from the eye at the centre with `+y` up.
    fn spaces(&self) -> SharedSpaces {
        SharedSpaces::Shared(Spaces::camera(self.eye, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]))
    }

    /// Over ranges, the divided-difference copies come from
    /// [`Sphere::with_derivs`] (the shifted points by rotation, sharing the noise
    /// symbols of the point itself); otherwise, and on points, from
    /// [`shade_input`]. Inlined into the caller so that the input (a kilobyte with
    /// the empty derivative slots) is made in place, not copied out.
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
        if !rotated_derivs::<S>(needs) {
            return shade_input(needs, self, u, v, du, dv, lights);
        }
        self.rotated_input(needs, (&u, &v), (du, dv), lights)
    }
}

/// `(cos x, sin x)` as enclosures: libm's values widened by `4 eps |y|` plus the
/// smallest normal (libm's cos and sin are within 1 ulp), clipped to `[-1, 1]`.
fn cos_sin<S: Real>(x: f64) -> [S; 2] {
    [x.cos(), x.sin()].map(|y| {
        let e = 4.0 * f64::EPSILON * y.abs() + f64::MIN_POSITIVE;
        S::enclosing((y - e).max(-1.0), (y + e).min(1.0))
    })
}
