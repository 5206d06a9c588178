//! Geometric and conversion extras: `fresnel`, `radians`, `degrees`, `xcomp`,
//! `ycomp`, `zcomp`.

use affine_core::{Scalar, Vec3};

/// `radians(deg)`: `deg * pi / 180`.
pub fn radians<T: Scalar>(deg: &T) -> T {
    deg.mul_f32(core::f32::consts::PI / 180.0)
}

/// `degrees(rad)`: `rad * 180 / pi`.
pub fn degrees<T: Scalar>(rad: &T) -> T {
    rad.mul_f32(180.0 / core::f32::consts::PI)
}

/// `xcomp(p)`.
pub fn xcomp<T: Clone>(p: &Vec3<T>) -> T {
    p.x.clone()
}

/// `ycomp(p)`.
pub fn ycomp<T: Clone>(p: &Vec3<T>) -> T {
    p.y.clone()
}

/// `zcomp(p)`.
pub fn zcomp<T: Clone>(p: &Vec3<T>) -> T {
    p.z.clone()
}

/// `fresnel(I, N, eta)`: the reflected fraction `Kr` of unpolarized light
/// arriving along `I` at a surface with normal `N`, where `eta` is the ratio of
/// the indices of refraction (inside over outside is `1/eta`, as RenderMan's
/// `refract`); the transmitted fraction is `Kt = 1 - Kr`. (RenderMan returns `Kr`
/// and `Kt` through output arguments; the shading language here has none.)
///
/// The exact dielectric formula (Cook and Torrance), with `c = |I.N|` for unit
/// vectors and `g^2 = 1/eta^2 + c^2 - 1`:
///
/// ```text
/// Kr = 1/2 ((g - c)/(g + c))^2 (1 + ((c (g + c) - 1)/(c (g - c) + 1))^2)
/// ```
///
/// Total internal reflection (`g^2 < 0`) gives `Kr = 1`, which is the formula's
/// value at `g = 0`, so `g = sqrt(max(g^2, 0))` covers both cases continuously.
/// `Kr` lies in `[0, 1]`; over ranges the result is intersected with it (sound,
/// since every point value lies there).
pub fn fresnel<T: Scalar>(i: &Vec3<T>, n: &Vec3<T>, eta: &T) -> T {
    let c = i.normalize().dot(&n.normalize()).abs();
    let g2 = eta.sqr().recip() + c.sqr() - T::cst(1.0);
    let g = g2.max(&T::cst(0.0)).sqrt();
    let a = (g.clone() - c.clone()) / (g.clone() + c.clone());
    let b = (c.clone() * (g.clone() + c.clone())).sub_f32(1.0) / (c.clone() * (g - c)).add_f32(1.0);
    (a.sqr() * b.sqr().add_f32(1.0))
        .mul_f32(0.5)
        .clamp(0.0, 1.0)
}
