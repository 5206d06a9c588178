//! [`Vec3`]: RenderMan points, vectors and normals over any [`Scalar`].
//!
//! One type serves `point`, `vector` and `normal` (RenderMan distinguishes
//! them only in how `transform` treats them). Every operation is written with
//! `S`'s own operations, so over a range type the result encloses the result
//! at every point of the inputs' ranges; the RenderMan functions that branch
//! (`faceforward`, `refract`) branch through a `step` mask and
//! [`Scalar::select`], so they work on ranges too.
//!
//! ```
//! use affine_core::Vec3;
//! let a = Vec3::<f64>::cst(1.0, 0.0, 0.0);
//! let b = Vec3::<f64>::cst(0.0, 1.0, 0.0);
//! assert_eq!(a.cross(&b), Vec3::cst(0.0, 0.0, 1.0));
//! assert_eq!((a + b).length_squared(), 2.0);
//! ```

use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::{Color, Interval, Scalar};

/// A point, vector or normal `(x, y, z)`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Vec3<S> {
    /// The x component.
    pub x: S,
    /// The y component.
    pub y: S,
    /// The z component.
    pub z: S,
}

impl<S> Vec3<S> {
    /// The vector `(x, y, z)`.
    #[inline]
    pub fn new(x: S, y: S, z: S) -> Self {
        Vec3 { x, y, z }
    }

    /// Apply `f` to each component (lifts any function of `S`, or converts
    /// between scalar types: `v.map(|c| Interval::point(*c as f64))`).
    #[inline]
    pub fn map<T>(&self, mut f: impl FnMut(&S) -> T) -> Vec3<T> {
        Vec3 {
            x: f(&self.x),
            y: f(&self.y),
            z: f(&self.z),
        }
    }

    /// The components as an array `[x, y, z]`.
    #[inline]
    pub fn to_array(self) -> [S; 3] {
        [self.x, self.y, self.z]
    }
}

impl<S: Clone> Vec3<S> {
    /// `(s, s, s)`.
    #[inline]
    pub fn splat(s: S) -> Self {
        Vec3 {
            x: s.clone(),
            y: s.clone(),
            z: s,
        }
    }
}

impl<S: Scalar> Vec3<S> {
    /// A constant vector from uniform components (`S::cst` of each).
    #[inline]
    pub fn cst(x: f32, y: f32, z: f32) -> Self {
        Vec3 {
            x: S::cst(x),
            y: S::cst(y),
            z: S::cst(z),
        }
    }

    /// The zero vector.
    #[inline]
    pub fn zero() -> Self {
        Vec3::cst(0.0, 0.0, 0.0)
    }

    /// A uniform `glam` vector as a constant of this scalar type.
    #[inline]
    pub fn lift(v: glam::Vec3) -> Self {
        Vec3::cst(v.x, v.y, v.z)
    }

    /// `s * self` (the scalar on the left, which `S * Vec3<S>` cannot spell
    /// generically).
    #[inline]
    pub fn scale(&self, s: &S) -> Self {
        self.map(|c| c.mul_ref(s))
    }

    /// `self * c` for a uniform constant.
    #[inline]
    pub fn mul_f32(&self, c: f32) -> Self {
        self.map(|x| x.mul_f32(c))
    }

    /// `self / c` for a uniform constant.
    #[inline]
    pub fn div_f32(&self, c: f32) -> Self {
        self.map(|x| x.div_f32(c))
    }

    /// The component-wise product `(x1 x2, y1 y2, z1 z2)` (RenderMan's `*` on points).
    #[inline]
    pub fn mul_elem(&self, o: &Self) -> Self {
        Vec3 {
            x: self.x.mul_ref(&o.x),
            y: self.y.mul_ref(&o.y),
            z: self.z.mul_ref(&o.z),
        }
    }

    /// The dot product `x1 x2 + y1 y2 + z1 z2` (RenderMan's `.`).
    #[inline]
    pub fn dot(&self, o: &Self) -> S {
        self.x
            .mul_ref(&o.x)
            .add_ref(&self.y.mul_ref(&o.y))
            .add_ref(&self.z.mul_ref(&o.z))
    }

    /// The cross product (RenderMan's `^`), right-handed: `x × y = z`.
    #[inline]
    pub fn cross(&self, o: &Self) -> Self {
        Vec3 {
            x: self.y.mul_ref(&o.z).sub_ref(&self.z.mul_ref(&o.y)),
            y: self.z.mul_ref(&o.x).sub_ref(&self.x.mul_ref(&o.z)),
            z: self.x.mul_ref(&o.y).sub_ref(&self.y.mul_ref(&o.x)),
        }
    }

    /// `x^2 + y^2 + z^2`, with [`Scalar::sqr`] (tighter than `self.dot(self)`
    /// on range types, which do not know the two factors are equal).
    #[inline]
    pub fn length_squared(&self) -> S {
        self.x.sqr() + self.y.sqr() + self.z.sqr()
    }

    /// The Euclidean length `sqrt(x^2 + y^2 + z^2)`.
    #[inline]
    pub fn length(&self) -> S {
        self.length_squared().sqrt()
    }

    /// `length(self - o)`.
    #[inline]
    pub fn distance(&self, o: &Self) -> S {
        (self.clone() - o.clone()).length()
    }

    /// `self * inversesqrt(length_squared)`: one inverse square root, then
    /// three products, each component kept within `[-1, 1]` (where a unit vector's
    /// components lie: [`Scalar::known_within`]). The zero vector gives NaN
    /// components on points; over a range that holds it (or comes so near that
    /// the length's enclosure reaches 0) the components are `[-1, 1]`, decorated
    /// as outside the domain, rather than unbounded.
    #[inline]
    pub fn normalize(&self) -> Self {
        let n = self.scale(&self.length_squared().inversesqrt());
        Vec3 {
            x: n.x.known_within(-1.0, 1.0),
            y: n.y.known_within(-1.0, 1.0),
            z: n.z.known_within(-1.0, 1.0),
        }
    }

    /// RenderMan's two-argument `faceforward(N, I)` with `self` as `N` and
    /// as the reference normal: see [`Vec3::faceforward_with`].
    #[inline]
    pub fn faceforward(&self, i: &Self) -> Self {
        self.faceforward_with(i, self)
    }

    /// `faceforward(N, I, Nref)`: `N` flipped, if needed, to face against
    /// the incident direction `I`: `N` where `I . Nref <= 0`, `-N` where
    /// `I . Nref > 0` (RenderMan's `sign(-I . Nref) * N`, except that the
    /// boundary `I . Nref = 0` keeps `N` instead of giving the zero vector).
    ///
    /// The choice is `select(step(I . Nref, 0), N, -N)` per component, so over
    /// a range where the sign is unknown each component encloses both `N` and
    /// `-N`. The shading language's `faceforward(N, I)` uses the geometric
    /// normal `Ng` as `Nref`: pass it here.
    #[inline]
    pub fn faceforward_with(&self, i: &Self, nref: &Self) -> Self {
        let faces = S::step(&i.dot(nref), &S::cst(0.0));
        Vec3::select(&faces, self, &-self.clone())
    }

    /// The reflection of the incident direction `self` about the normal `n`
    /// (`n` unit length): `I - 2 (I . N) N`.
    #[inline]
    pub fn reflect(&self, n: &Self) -> Self {
        let k = self.dot(n).mul_f32(2.0);
        self.clone() - n.scale(&k)
    }

    /// RenderMan's `refract(I, N, eta)` with `self` as the unit incident
    /// direction `I`, `n` the unit normal and `eta` the ratio of indices of
    /// refraction:
    /// `k = 1 - eta^2 (1 - (I.N)^2)`; `eta I - (eta (I.N) + sqrt(k)) N` where
    /// `k >= 0`, the zero vector where `k < 0` (total internal reflection),
    /// chosen with `select(step(0, k), ..)` so ranges enclose both cases.
    #[inline]
    pub fn refract(&self, n: &Self, eta: &S) -> Self {
        let idn = self.dot(n);
        let k = (eta.sqr() * idn.sqr().rsub_f32(1.0)).rsub_f32(1.0);
        let ok = S::step(&S::cst(0.0), &k);
        let refracted = self.scale(eta) - n.scale(&(eta.clone() * idn + k.sqrt()));
        Vec3::select(&ok, &refracted, &Vec3::zero())
    }

    /// `a + t (b - a)` per component.
    #[inline]
    pub fn mix(a: &Self, b: &Self, t: &S) -> Self {
        Vec3 {
            x: S::mix(&a.x, &b.x, t),
            y: S::mix(&a.y, &b.y, t),
            z: S::mix(&a.z, &b.z, t),
        }
    }

    /// [`Scalar::select`] per component with one mask: the merge of the two
    /// branches of a varying conditional that assigns a vector.
    #[inline]
    pub fn select(mask: &S, then: &Self, otherwise: &Self) -> Self {
        Vec3 {
            x: S::select(mask, &then.x, &otherwise.x),
            y: S::select(mask, &then.y, &otherwise.y),
            z: S::select(mask, &then.z, &otherwise.z),
        }
    }

    /// The guaranteed enclosure of each component.
    #[inline]
    pub fn bounds(&self) -> [Interval; 3] {
        [self.x.bounds(), self.y.bounds(), self.z.bounds()]
    }

    /// The representative value ([`Scalar::center`]) of each component.
    #[inline]
    pub fn center(&self) -> [f64; 3] {
        [self.x.center(), self.y.center(), self.z.center()]
    }
}

impl<S: Scalar> Add for Vec3<S> {
    type Output = Vec3<S>;
    #[inline]
    fn add(self, o: Vec3<S>) -> Vec3<S> {
        Vec3 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl<S: Scalar> Sub for Vec3<S> {
    type Output = Vec3<S>;
    #[inline]
    fn sub(self, o: Vec3<S>) -> Vec3<S> {
        Vec3 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

impl<S: Scalar> Neg for Vec3<S> {
    type Output = Vec3<S>;
    #[inline]
    fn neg(self) -> Vec3<S> {
        Vec3 {
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }
}

impl<S: Scalar> Mul<S> for Vec3<S> {
    type Output = Vec3<S>;
    /// Each component times the scalar.
    #[inline]
    fn mul(self, s: S) -> Vec3<S> {
        Vec3 {
            x: self.x * s.clone(),
            y: self.y * s.clone(),
            z: self.z * s,
        }
    }
}

impl<S: Scalar> Div<S> for Vec3<S> {
    type Output = Vec3<S>;
    /// Each component divided by the scalar.
    #[inline]
    fn div(self, s: S) -> Vec3<S> {
        Vec3 {
            x: self.x / s.clone(),
            y: self.y / s.clone(),
            z: self.z / s,
        }
    }
}

impl<S: Scalar> AddAssign for Vec3<S> {
    #[inline]
    fn add_assign(&mut self, o: Vec3<S>) {
        *self = self.clone() + o;
    }
}

impl<S: Scalar> SubAssign for Vec3<S> {
    #[inline]
    fn sub_assign(&mut self, o: Vec3<S>) {
        *self = self.clone() - o;
    }
}

impl<S: Scalar> MulAssign<S> for Vec3<S> {
    #[inline]
    fn mul_assign(&mut self, s: S) {
        *self = self.clone() * s;
    }
}

impl<S: Scalar> DivAssign<S> for Vec3<S> {
    #[inline]
    fn div_assign(&mut self, s: S) {
        *self = self.clone() / s;
    }
}

impl From<glam::Vec3> for Vec3<f32> {
    #[inline]
    fn from(v: glam::Vec3) -> Self {
        Vec3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

impl From<Vec3<f32>> for glam::Vec3 {
    #[inline]
    fn from(v: Vec3<f32>) -> Self {
        glam::Vec3::new(v.x, v.y, v.z)
    }
}

impl From<glam::DVec3> for Vec3<f64> {
    #[inline]
    fn from(v: glam::DVec3) -> Self {
        Vec3 {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

impl From<Vec3<f64>> for glam::DVec3 {
    #[inline]
    fn from(v: Vec3<f64>) -> Self {
        glam::DVec3::new(v.x, v.y, v.z)
    }
}

/// RenderMan's cast of a colour to a point: `(r, g, b)` becomes `(x, y, z)`.
impl<S> From<Color<S>> for Vec3<S> {
    #[inline]
    fn from(c: Color<S>) -> Self {
        Vec3 {
            x: c.r,
            y: c.g,
            z: c.b,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use test_rng::{Random, XorShift64};

    type V = Vec3<f64>;

    fn v(x: f64, y: f64, z: f64) -> V {
        Vec3::new(x, y, z)
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * b.abs().max(1.0)
    }

    fn vclose(a: &V, b: &V, tol: f64) -> bool {
        close(a.x, b.x, tol) && close(a.y, b.y, tol) && close(a.z, b.z, tol)
    }

    /// A deterministic spread of test vectors.
    fn samples() -> Vec<V> {
        let mut out = Vec::new();
        let mut rng = XorShift64::new(0x2545_f491_4f6c_dd1d);
        let mut next = || rng.next_f64() * 4.0 - 2.0;
        for _ in 0..200 {
            out.push(v(next(), next(), next()));
        }
        out
    }

    #[test]
    fn vec3_arithmetic() {
        let a = v(1.0, 2.0, 3.0);
        let b = v(-4.0, 0.5, 2.0);
        assert_eq!(a + b, v(-3.0, 2.5, 5.0));
        assert_eq!(a - b, v(5.0, 1.5, 1.0));
        assert_eq!(-a, v(-1.0, -2.0, -3.0));
        assert_eq!(a * 2.0, v(2.0, 4.0, 6.0));
        assert_eq!(a / 2.0, v(0.5, 1.0, 1.5));
        assert_eq!(a.scale(&-1.0), -a);
        assert_eq!(a.mul_f32(0.5), a / 2.0);
        assert_eq!(a.div_f32(4.0), v(0.25, 0.5, 0.75));
        assert_eq!(a.mul_elem(&b), v(-4.0, 1.0, 6.0));
        assert_eq!(a.dot(&b), -4.0 + 1.0 + 6.0);
        assert_eq!(Vec3::<f64>::splat(2.0), v(2.0, 2.0, 2.0));
        assert_eq!(Vec3::<f64>::zero(), v(0.0, 0.0, 0.0));
        assert_eq!(Vec3::<f32>::cst(0.1, 0.2, 0.3), Vec3::new(0.1f32, 0.2, 0.3));
        assert_eq!(v(3.0, 4.0, 12.0).length(), 13.0);
        assert_eq!(v(1.0, 1.0, 1.0).distance(&v(4.0, 5.0, 1.0)), 5.0);
        let mut c = a;
        c += b;
        assert_eq!(c, a + b);
        c -= b;
        assert_eq!(c, a);
        c *= 3.0;
        assert_eq!(c, a * 3.0);
        c /= 3.0;
        assert_eq!(c, a);
        assert_eq!(a.map(|x| x * x), v(1.0, 4.0, 9.0));
        assert_eq!(a.to_array(), [1.0, 2.0, 3.0]);
        assert_eq!(a.center(), [1.0, 2.0, 3.0]);
        assert!(a.bounds()[1].contains(2.0));
    }

    #[test]
    fn vec3_cross_identities() {
        let x = V::cst(1.0, 0.0, 0.0);
        let y = V::cst(0.0, 1.0, 0.0);
        let z = V::cst(0.0, 0.0, 1.0);
        assert_eq!(x.cross(&y), z);
        assert_eq!(y.cross(&z), x);
        assert_eq!(z.cross(&x), y);
        let s = samples();
        for w in s.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            let c = a.cross(b);
            let scale = a.length() * b.length();
            assert!(c.dot(a).abs() <= 1e-14 * scale * a.length());
            assert!(c.dot(b).abs() <= 1e-14 * scale * b.length());
            assert!(vclose(&b.cross(a), &-c, 1e-15));
            // |a x b|^2 + (a.b)^2 = |a|^2 |b|^2 (Lagrange).
            assert!(close(
                c.length_squared() + a.dot(b).powi(2),
                a.length_squared() * b.length_squared(),
                1e-13
            ));
            // Agrees with glam (f32).
            let (ga, gb) = (
                glam::Vec3::from(a.map(|c| *c as f32)),
                glam::Vec3::from(b.map(|c| *c as f32)),
            );
            let gc = ga.cross(gb);
            assert!(
                (gc.x as f64 - c.x).abs() < 1e-5
                    && (gc.y as f64 - c.y).abs() < 1e-5
                    && (gc.z as f64 - c.z).abs() < 1e-5
            );
        }
    }

    #[test]
    fn vec3_normalize_has_length_one() {
        for a in samples() {
            let n = a.normalize();
            assert!(close(n.length(), 1.0, 1e-15));
            // Same direction: the cross product vanishes and the dot is positive.
            assert!(n.cross(&a).length() <= 1e-14 * a.length());
            assert!(n.dot(&a) > 0.0);
        }
        assert!(V::zero().normalize().x.is_nan());
    }

    #[test]
    fn vec3_reflect() {
        for w in samples().windows(2) {
            let i = w[0];
            let n = w[1].normalize();
            let r = i.reflect(&n);
            assert!(close(r.length(), i.length(), 1e-14));
            // The normal component flips, the tangential one stays.
            assert!(close(r.dot(&n), -i.dot(&n), 1e-13));
            assert!((r - i).cross(&n).length() <= 1e-13 * i.length().max(1.0));
            // Twice reflected is the original.
            assert!(vclose(&r.reflect(&n), &i, 1e-13));
        }
        assert_eq!(
            v(1.0, -1.0, 0.0).reflect(&v(0.0, 1.0, 0.0)),
            v(1.0, 1.0, 0.0)
        );
    }

    #[test]
    fn vec3_faceforward() {
        let n = v(0.0, 0.0, 1.0);
        // I pointing down onto the surface: N already faces the viewer.
        assert_eq!(n.faceforward(&v(0.3, 0.1, -1.0)), n);
        // I pointing along N: flipped.
        assert_eq!(n.faceforward(&v(0.3, 0.1, 1.0)), -n);
        // With a separate reference normal.
        let ng = v(0.0, 0.0, -1.0);
        assert_eq!(n.faceforward_with(&v(0.0, 0.0, -1.0), &ng), -n);
        // The boundary I . Nref = 0 keeps N.
        assert_eq!(n.faceforward(&v(1.0, 0.0, 0.0)), n);
        for w in samples().windows(2) {
            let (nn, i) = (w[0], w[1]);
            let f = nn.faceforward(&i);
            assert!(f.dot(&i) <= 0.0);
            assert!(f == nn || f == -nn);
        }
        // Works over f32 too.
        let n32 = Vec3::<f32>::cst(0.0, 1.0, 0.0);
        assert_eq!(n32.faceforward(&Vec3::cst(0.0, 2.0, 0.0)), -n32);
    }

    #[test]
    fn vec3_refract() {
        let n = v(0.0, 0.0, 1.0);
        // Straight through at normal incidence.
        let r = v(0.0, 0.0, -1.0).refract(&n, &0.75);
        assert!(vclose(&r, &v(0.0, 0.0, -1.0), 1e-15));
        // Snell's law: sin(t) = eta sin(i), and the result is a unit vector.
        for deg in [5.0f64, 20.0, 40.0, 60.0, 85.0] {
            let th = deg.to_radians();
            let i = v(th.sin(), 0.0, -th.cos());
            for eta in [0.5, 1.0 / 1.5, 1.0, 1.2] {
                let t = i.refract(&n, &eta);
                if eta * th.sin() <= 1.0 {
                    assert!(close(t.length(), 1.0, 1e-14), "unit at {deg} {eta}");
                    assert!(close(t.x, eta * th.sin(), 1e-14), "snell at {deg} {eta}");
                    assert!(t.z < 0.0);
                    assert_eq!(t.y, 0.0);
                } else {
                    assert_eq!(t, V::zero(), "total internal reflection at {deg} {eta}");
                }
            }
        }
        // eta = 1 is the identity.
        let i = v(0.6, 0.0, -0.8);
        assert!(vclose(&i.refract(&n, &1.0), &i, 1e-15));
    }

    #[test]
    fn vec3_mix_select_conversions() {
        let a = v(0.0, 2.0, 4.0);
        let b = v(4.0, 2.0, 0.0);
        assert_eq!(Vec3::mix(&a, &b, &0.25), v(1.0, 2.0, 3.0));
        assert_eq!(Vec3::select(&1.0, &a, &b), a);
        assert_eq!(Vec3::select(&0.0, &a, &b), b);
        let g = glam::Vec3::new(1.0, 2.0, 3.0);
        let p: Vec3<f32> = g.into();
        assert_eq!(p, Vec3::new(1.0f32, 2.0, 3.0));
        let back: glam::Vec3 = p.into();
        assert_eq!(back, g);
        assert_eq!(Vec3::<f64>::lift(g), v(1.0, 2.0, 3.0));
        let d: Vec3<f64> = glam::DVec3::new(0.5, 1.5, 2.5).into();
        assert_eq!(glam::DVec3::from(d), glam::DVec3::new(0.5, 1.5, 2.5));
        let c: Color<f64> = a.into();
        assert_eq!((c.r, c.g, c.b), (0.0, 2.0, 4.0));
        assert_eq!(Vec3::from(c), a);
    }
}

/// Containment of Vec3 operations over Interval and Affine inputs.
#[cfg(test)]
mod range_tests {
    use super::Vec3;
    use crate::point::range_case;
    use crate::Scalar;

    /// The vector made of `x[i..i + 3]`.
    fn v3<S: Scalar>(x: &[S], i: usize) -> Vec3<S> {
        Vec3::new(x[i].clone(), x[i + 1].clone(), x[i + 2].clone())
    }

    /// All components of the vectors, in order.
    fn flat<S: Scalar>(vs: &[Vec3<S>]) -> Vec<S> {
        vs.iter().flat_map(|v| v.clone().to_array()).collect()
    }

    const A: [(f64, f64); 3] = [(0.5, 0.7), (-0.2, 0.1), (1.0, 1.3)];
    const B: [(f64, f64); 3] = [(-1.0, -0.8), (0.3, 0.4), (0.0, 0.2)];

    #[test]
    fn vec3_range_arithmetic() {
        range_case!(
            "vec3 arithmetic",
            [A[0], A[1], A[2], B[0], B[1], B[2], (1.5, 2.0)],
            |x| {
                let (a, b, s) = (v3(x, 0), v3(x, 3), x[6].clone());
                flat(&[
                    a.clone() + b.clone(),
                    a.clone() - b.clone(),
                    -a.clone(),
                    a.scale(&s),
                    a.clone() * s.clone(),
                    a.clone() / s.clone(),
                    a.mul_f32(1.5),
                    a.div_f32(3.0),
                    a.mul_elem(&b),
                    Vec3::mix(&a, &b, &s.sub_f32(1.5)),
                ])
            }
        );
    }

    #[test]
    fn vec3_range_products_and_lengths() {
        range_case!("vec3 products", [A[0], A[1], A[2], B[0], B[1], B[2]], |x| {
            let (a, b) = (v3(x, 0), v3(x, 3));
            let mut out = flat(&[a.cross(&b), a.normalize(), b.normalize()]);
            out.extend([a.dot(&b), a.length_squared(), a.length(), a.distance(&b)]);
            out
        });
    }

    #[test]
    fn vec3_range_reflect() {
        range_case!("vec3 reflect", [A[0], A[1], A[2], B[0], B[1], B[2]], |x| {
            let (i, n) = (v3(x, 0), v3(x, 3).normalize());
            flat(&[i.reflect(&n)])
        });
    }

    #[test]
    fn vec3_range_faceforward() {
        // I . N changes sign inside the box: both N and -N must be covered.
        range_case!(
            "vec3 faceforward (both)",
            [
                (0.1, 0.2),
                (-0.1, 0.1),
                (0.9, 1.0),
                (-0.3, 0.3),
                (0.1, 0.2),
                (-0.1, 0.1)
            ],
            |x| flat(&[v3(x, 0).faceforward(&v3(x, 3))])
        );
        // Certainly facing away: only -N.
        range_case!(
            "vec3 faceforward (flip)",
            [
                (0.1, 0.2),
                (-0.1, 0.1),
                (0.9, 1.0),
                (-0.1, 0.1),
                (0.1, 0.2),
                (0.5, 0.7)
            ],
            |x| flat(&[v3(x, 0).faceforward(&v3(x, 3))])
        );
        range_case!(
            "vec3 faceforward_with",
            [
                (0.1, 0.2),
                (-0.1, 0.1),
                (0.9, 1.0),
                (-0.3, 0.3),
                (0.1, 0.2),
                (-0.1, 0.1)
            ],
            |x| flat(&[v3(x, 0).faceforward_with(&v3(x, 3), &Vec3::cst(0.0, 0.0, -1.0))])
        );
    }

    #[test]
    fn vec3_range_refract() {
        // Incidence 30..40 degrees on N = z (a range of unit vectors).
        let ang = (30f64.to_radians(), 40f64.to_radians());
        // No total internal reflection for eta < 1.
        range_case!("vec3 refract", [ang, (0.6, 0.7)], |x| {
            let i = Vec3::new(x[0].sin(), S::cst(0.0), -x[0].cos());
            flat(&[i.refract(&Vec3::cst(0.0, 0.0, 1.0), &x[1])])
        });
        // eta * sin(i) crosses 1 inside the box: refracted and zero both covered.
        range_case!("vec3 refract (tir)", [ang, (1.6, 2.2)], |x| {
            let i = Vec3::new(x[0].sin(), S::cst(0.0), -x[0].cos());
            flat(&[i.refract(&Vec3::cst(0.0, 0.0, 1.0), &x[1])])
        });
    }

    #[test]
    fn vec3_range_select() {
        range_case!(
            "vec3 select",
            [A[0], A[1], A[2], B[0], B[1], B[2], (-1.0, 1.0)],
            |x| {
                let m = S::step(&S::cst(0.0), &x[6]);
                flat(&[Vec3::select(&m, &v3(x, 0), &v3(x, 3))])
            }
        );
    }
}
