//! The unit sphere of the paper's figures.

use affine_core::{Color, Vec3};
use shaders_stdlib::{GlobalSet, Globals, Real, Spaces, Surface};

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

impl Surface for Sphere {
    fn globals<T: Real>(&self, u: &T, v: &T, du: f32, dv: f32, needs: GlobalSet) -> Globals<T> {
        use std::f32::consts::PI;
        let mut g = Globals::zero();
        g.s = u.clone();
        g.t = v.clone();
        g.u = u.clone();
        g.v = v.clone();
        g.du = T::cst(du);
        g.dv = T::cst(dv);
        g.cs = Color::cst(self.color[0], self.color[1], self.color[2]);
        g.os = Color::cst(self.opacity[0], self.opacity[1], self.opacity[2]);
        let e = Vec3::cst(self.eye[0], self.eye[1], self.eye[2]);
        g.e = e.clone();
        // P is needed for P itself, for I = P - E, for the normals (N = P / radius),
        // and by the lighting built-ins (which the macro's needs count as reading P).
        let geometry = [GlobalSet::P, GlobalSet::N, GlobalSet::NG, GlobalSet::I]
            .iter()
            .any(|&x| needs.contains(x));
        let tangents = needs.contains(GlobalSet::DPDU) || needs.contains(GlobalSet::DPDV);
        if !(geometry || tangents) {
            return g;
        }
        // theta = 2 PI (u - 1/2), phi = PI (v - 1/2): affine in the inputs, exact up to
        // the rounding of the constants, which every number type accounts for itself.
        let theta = u.sub_f32(0.5).mul_f32(2.0 * PI);
        let phi = v.sub_f32(0.5).mul_f32(PI);
        let (st, ct) = (theta.sin(), theta.cos());
        let (sp, cp) = (phi.sin(), phi.cos());
        let r = self.radius;
        if geometry {
            // The unit normal first; P = radius * N shares its noise symbols.
            let n = Vec3::new(cp.clone() * st.clone(), sp.clone(), cp.clone() * ct.clone());
            let p = if r == 1.0 { n.clone() } else { n.mul_f32(r) };
            if needs.contains(GlobalSet::I) {
                g.i = p.clone() - e;
            }
            g.ng = n.clone();
            g.n = n;
            g.p = p;
        }
        if tangents {
            g.dpdu = Vec3::new(
                (cp.clone() * ct.clone()).mul_f32(2.0 * PI * r),
                T::cst(0.0),
                -(cp.clone() * st.clone()).mul_f32(2.0 * PI * r),
            );
            g.dpdv = Vec3::new(
                -(sp.clone() * st).mul_f32(PI * r),
                cp.mul_f32(PI * r),
                -(sp * ct).mul_f32(PI * r),
            );
        }
        g
    }

    /// Object and shader space are world space (the sphere sits at the origin,
    /// unscaled); camera space looks from the eye at the centre with `+y` up.
    fn spaces(&self) -> Spaces {
        Spaces::IDENTITY.look_at(self.eye, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0])
    }
}
