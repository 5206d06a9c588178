//! Support code that `shader!` output calls. Not a stable API: the macro and this
//! module change together.
//!
//! The macro's type checker knows every value's type and level (uniform `f32`,
//! varying `S`, or the derivative carrier `D`), so the calls here are chosen
//! statically: lifts of uniform values, projections of carrier values to their main
//! value, component-wise colour and point arithmetic through [`Value`].

use affine_core::{Color, Deriv, Differential, Grad, Vec3};

use super::{Globals, Real, ShadeInput};

pub use super::diag::report_loop_cap;
pub use affine_core::Truth;

/// Colour and point arithmetic, component-wise, over one scalar type.
pub trait Value: Clone {
    /// The component type.
    type S: Real;
    /// `a + b`.
    fn add(&self, o: &Self) -> Self;
    /// `a - b`.
    fn sub(&self, o: &Self) -> Self;
    /// `a * b` per component.
    fn mul(&self, o: &Self) -> Self;
    /// `a / b` per component.
    fn div(&self, o: &Self) -> Self;
    /// `-a`.
    fn neg(&self) -> Self;
    /// `a * k`.
    fn scale(&self, k: &Self::S) -> Self;
    /// `a * k` for a uniform `k`.
    fn scale_f32(&self, k: f32) -> Self;
    /// `a / k`.
    fn div_by(&self, k: &Self::S) -> Self;
    /// `a / k` for a uniform `k`.
    fn div_f32(&self, k: f32) -> Self;
}

macro_rules! value_impl {
    ($ty:ident, $a:ident, $b:ident, $c:ident) => {
        impl<T: Real> Value for $ty<T> {
            type S = T;
            fn add(&self, o: &Self) -> Self {
                $ty::new(
                    self.$a.add_ref(&o.$a),
                    self.$b.add_ref(&o.$b),
                    self.$c.add_ref(&o.$c),
                )
            }
            fn sub(&self, o: &Self) -> Self {
                $ty::new(
                    self.$a.sub_ref(&o.$a),
                    self.$b.sub_ref(&o.$b),
                    self.$c.sub_ref(&o.$c),
                )
            }
            fn mul(&self, o: &Self) -> Self {
                $ty::new(
                    self.$a.mul_ref(&o.$a),
                    self.$b.mul_ref(&o.$b),
                    self.$c.mul_ref(&o.$c),
                )
            }
            fn div(&self, o: &Self) -> Self {
                $ty::new(
                    self.$a.div_ref(&o.$a),
                    self.$b.div_ref(&o.$b),
                    self.$c.div_ref(&o.$c),
                )
            }
            fn neg(&self) -> Self {
                -self.clone()
            }
            fn scale(&self, k: &T) -> Self {
                $ty::scale(self, k)
            }
            fn scale_f32(&self, k: f32) -> Self {
                $ty::mul_f32(self, k)
            }
            fn div_by(&self, k: &T) -> Self {
                $ty::new(self.$a.div_ref(k), self.$b.div_ref(k), self.$c.div_ref(k))
            }
            fn div_f32(&self, k: f32) -> Self {
                $ty::div_f32(self, k)
            }
        }
    };
}
value_impl!(Vec3, x, y, z);
value_impl!(Color, r, g, b);

/// `normalize(N)` of the surface's own normal where the surface promises it
/// is unit ([`Globals::unit_normal`]): `N` itself, each component known to lie
/// in `[-1, 1]` as `normalize`'s are. Dividing the exact normal by its length
/// changes nothing; over a range it would divide by an enclosure of that
/// length (and on points round once more).
#[inline]
pub fn unit_normal<T: Real>(n: &Vec3<T>) -> Vec3<T> {
    Vec3::new(
        n.x.known_within(-1.0, 1.0),
        n.y.known_within(-1.0, 1.0),
        n.z.known_within(-1.0, 1.0),
    )
}

/// A uniform point as a `T` point (exact constants).
pub fn lift_v<T: Real>(v: &Vec3<f32>) -> Vec3<T> {
    Vec3::new(T::cst(v.x), T::cst(v.y), T::cst(v.z))
}

/// A uniform colour as a `T` colour (exact constants).
pub fn lift_c<T: Real>(c: &Color<f32>) -> Color<T> {
    Color::new(T::cst(c.r), T::cst(c.g), T::cst(c.b))
}

/// A uniform condition as a mask: 1 or 0.
pub fn lift_b<T: Real>(b: bool) -> T {
    T::cst(if b { 1.0 } else { 0.0 })
}

/// The main value of a carrier point.
pub fn value_v<S: Real, D: Differential<S>>(v: &Vec3<D>) -> Vec3<S> {
    Vec3::new(v.x.value(), v.y.value(), v.z.value())
}

/// The main value of a carrier colour.
pub fn value_c<S: Real, D: Differential<S>>(c: &Color<D>) -> Color<S> {
    Color::new(c.r.value(), c.g.value(), c.b.value())
}

/// `Du` of a point, per component.
pub fn du_v<S: Real, D: Differential<S>>(v: &Vec3<D>, du: &S) -> Vec3<S> {
    Vec3::new(v.x.du(du), v.y.du(du), v.z.du(du))
}

/// `Dv` of a point, per component.
pub fn dv_v<S: Real, D: Differential<S>>(v: &Vec3<D>, dv: &S) -> Vec3<S> {
    Vec3::new(v.x.dv(dv), v.y.dv(dv), v.z.dv(dv))
}

/// `Du` of a colour, per component.
pub fn du_c<S: Real, D: Differential<S>>(c: &Color<D>, du: &S) -> Color<S> {
    Color::new(c.r.du(du), c.g.du(du), c.b.du(du))
}

/// `Dv` of a colour, per component.
pub fn dv_c<S: Real, D: Differential<S>>(c: &Color<D>, dv: &S) -> Color<S> {
    Color::new(c.r.dv(dv), c.g.dv(dv), c.b.dv(dv))
}

/// The divided-difference globals a derivative shader needs.
///
/// # Panics
/// If the caller did not supply them; [`shade`](super::shade) always does when
/// the shader's `NEEDS.deriv` is not empty.
pub fn deriv_globals<'a, S>(input: &'a ShadeInput<'_, S>, shader: &str) -> &'a Globals<Deriv<S>> {
    match &input.deriv {
        Some(g) => g,
        None => panic!(
            "shader `{shader}` needs derivative globals (Shader::NEEDS.deriv): \
             fill ShadeInput::deriv, or call shaders_stdlib::shade"
        ),
    }
}

/// The automatic-differentiation globals a `#[derivatives(grad)]` shader needs.
///
/// # Panics
/// If the caller did not supply them (see [`deriv_globals`]).
pub fn grad_globals<'a, S>(input: &'a ShadeInput<'_, S>, shader: &str) -> &'a Globals<Grad<S>> {
    match &input.grad {
        Some(g) => g,
        None => panic!(
            "shader `{shader}` needs derivative globals (Shader::NEEDS.deriv): \
             fill ShadeInput::grad, or call shaders_stdlib::shade"
        ),
    }
}

/// The decision of a product of two masks in `[0, 1]`: certainly 1 only if both
/// are, certainly 0 if either is.
pub fn truth_and(a: Truth, b: Truth) -> Truth {
    match (a, b) {
        (Truth::False, _) | (_, Truth::False) => Truth::False,
        (Truth::True, Truth::True) => Truth::True,
        _ => Truth::Unknown,
    }
}

/// The decision of `1 - m` from that of `m`.
pub fn truth_not(a: Truth) -> Truth {
    match a {
        Truth::True => Truth::False,
        Truth::False => Truth::True,
        Truth::Unknown => Truth::Unknown,
    }
}
