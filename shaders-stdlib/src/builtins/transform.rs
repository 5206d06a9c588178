//! `transform`, `vtransform`, `ntransform`: points, vectors and normals between
//! RenderMan's coordinate systems, with the scene's uniform matrices.
//!
//! # The spaces
//! Surfaces supply `P`, `N`, `I`, ... in *world* coordinates, so `"current"` and
//! `"world"` are the same space here and transforming to either is the identity.
//! [`Spaces`] holds one uniform affine map per other space, `world -> space`, and
//! its inverse:
//!
//! | space | default | meaning |
//! |---|---|---|
//! | `"current"`, `"world"` | identity (always) | the surfaces' coordinates |
//! | `"object"` | identity | the object's own frame (the figures' unit sphere sits at the origin unscaled) |
//! | `"shader"` | identity | the frame the shader was attached in (= object space in every scene here) |
//! | `"camera"` | identity unless the surface sets it ([`Plane`](crate::Plane) and a scene's sphere do, with [`Spaces::look_at`]) | eye at the origin looking down `+z`, RenderMan's left-handed camera |
//!
//! # Over ranges
//! The matrices are uniform `f32`s, so each transformed component is an exact
//! linear combination `sum_j m_ij x_j + t_i` computed with the scalar's own
//! `mul_f32`/`add_f32`: sound on intervals, and on affine forms it keeps every
//! input symbol (an affine map of an affine form is affine). Identity maps are
//! skipped (no operation at all), and so are zero and unit coefficients.

use std::ops::Deref;
use std::rc::Rc;

use affine_core::{Scalar, Vec3};
use glam::{DMat3, DVec3};

/// A uniform affine map `y = A x + t` (`m[i] = [A_i0, A_i1, A_i2, t_i]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Xform {
    /// The rows `[A_i0, A_i1, A_i2, t_i]`.
    pub m: [[f32; 4]; 3],
}

impl Xform {
    /// The identity map.
    pub const IDENTITY: Xform = Xform {
        m: [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ],
    };

    /// Whether this is exactly the identity.
    pub fn is_identity(&self) -> bool {
        *self == Xform::IDENTITY
    }

    /// A translation by `t`.
    pub fn translate(t: [f32; 3]) -> Xform {
        let mut x = Xform::IDENTITY;
        for (i, ti) in t.into_iter().enumerate() {
            x.m[i][3] = ti;
        }
        x
    }

    /// A uniform scale by `k` about the origin.
    pub fn scale(k: f32) -> Xform {
        let mut x = Xform::IDENTITY;
        for i in 0..3 {
            x.m[i][i] = k;
        }
        x
    }

    /// `self` after `first`: `x -> self(first(x))`, composed in f64 and rounded to f32.
    pub fn after(&self, first: &Xform) -> Xform {
        let (a, at) = self.to_f64();
        let (b, bt) = first.to_f64();
        Xform::from_f64(a * b, a * bt + at)
    }

    /// The inverse map, computed in f64 and rounded to f32 (the rounded matrix is
    /// the one every number type then applies, so points and ranges agree).
    pub fn inverse(&self) -> Xform {
        let (a, t) = self.to_f64();
        let ai = a.inverse();
        Xform::from_f64(ai, -(ai * t))
    }

    fn to_f64(self) -> (DMat3, DVec3) {
        let r = |i: usize| {
            DVec3::new(
                self.m[i][0] as f64,
                self.m[i][1] as f64,
                self.m[i][2] as f64,
            )
        };
        let a = DMat3::from_cols(r(0), r(1), r(2)).transpose();
        let t = DVec3::new(
            self.m[0][3] as f64,
            self.m[1][3] as f64,
            self.m[2][3] as f64,
        );
        (a, t)
    }

    fn from_f64(a: DMat3, t: DVec3) -> Xform {
        let mut m = [[0.0f32; 4]; 3];
        for (i, row) in m.iter_mut().enumerate() {
            let r = a.row(i);
            *row = [r.x as f32, r.y as f32, r.z as f32, t[i] as f32];
        }
        Xform { m }
    }

    /// The map applied to a point: `A p + t`.
    pub fn point<T: Scalar>(&self, p: &Vec3<T>) -> Vec3<T> {
        if self.is_identity() {
            return p.clone();
        }
        let row = |i: usize| lin(&self.m[i][..3], p, self.m[i][3]);
        Vec3::new(row(0), row(1), row(2))
    }

    /// The linear part applied to a vector: `A v`.
    pub fn vector<T: Scalar>(&self, v: &Vec3<T>) -> Vec3<T> {
        if self.is_identity() {
            return v.clone();
        }
        let row = |i: usize| lin(&self.m[i][..3], v, 0.0);
        Vec3::new(row(0), row(1), row(2))
    }

    /// The transposed linear part applied to a vector: `A^T v`. A normal maps by
    /// the inverse transpose of the point map, so `ntransform` applies this to
    /// the *inverse* map.
    pub fn transpose_vector<T: Scalar>(&self, v: &Vec3<T>) -> Vec3<T> {
        if self.is_identity() {
            return v.clone();
        }
        let col = |j: usize| {
            let c = [self.m[0][j], self.m[1][j], self.m[2][j]];
            lin(&c, v, 0.0)
        };
        Vec3::new(col(0), col(1), col(2))
    }
}

/// `sum_j c_j x_j + t`, skipping zero terms and unit factors (exact on every type).
fn lin<T: Scalar>(c: &[f32], x: &Vec3<T>, t: f32) -> T {
    let xs = [&x.x, &x.y, &x.z];
    let mut acc: Option<T> = None;
    for (cj, xj) in c.iter().zip(xs) {
        if *cj == 0.0 {
            continue;
        }
        let term = if *cj == 1.0 {
            xj.clone()
        } else {
            xj.mul_f32(*cj)
        };
        acc = Some(match acc {
            None => term,
            Some(a) => a + term,
        });
    }
    match acc {
        None => T::cst(t),
        Some(a) if t == 0.0 => a,
        Some(a) => a.add_f32(t),
    }
}

/// A named coordinate system.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Space {
    /// `"current"`: the space the globals are given in (world, here).
    Current,
    /// `"world"`.
    World,
    /// `"object"`.
    Object,
    /// `"shader"` (spelled so that the name `Shader` stays the trait's alone, which
    /// keeps rustc's diagnostics saying `Shader`, not a full path).
    ShaderSpace,
    /// `"camera"`.
    Camera,
}

impl Space {
    /// Every space with its shading-language name.
    pub const ALL: [(Space, &'static str); 5] = [
        (Space::Current, "current"),
        (Space::World, "world"),
        (Space::Object, "object"),
        (Space::ShaderSpace, "shader"),
        (Space::Camera, "camera"),
    ];

    /// The space called `name` (RenderMan's names).
    pub fn from_name(name: &str) -> Option<Space> {
        Space::ALL.iter().find(|(_, n)| *n == name).map(|(s, _)| *s)
    }
}

/// The scene's uniform coordinate systems: for each named space the map
/// `world -> space` and its inverse. See the module docs for the defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spaces {
    to: [Xform; 3],
    from: [Xform; 3],
}

impl Default for Spaces {
    fn default() -> Spaces {
        Spaces::IDENTITY
    }
}

impl Spaces {
    /// Every space coincides with world space.
    pub const IDENTITY: Spaces = Spaces {
        to: [Xform::IDENTITY; 3],
        from: [Xform::IDENTITY; 3],
    };

    fn slot(space: Space) -> Option<usize> {
        match space {
            Space::Current | Space::World => None,
            Space::Object => Some(0),
            Space::ShaderSpace => Some(1),
            Space::Camera => Some(2),
        }
    }

    /// These spaces with `space` given by its map `world -> space`. Setting
    /// `"current"` or `"world"` is ignored: they are the surfaces' coordinates.
    pub fn with(mut self, space: Space, world_to_space: Xform) -> Spaces {
        if let Some(i) = Spaces::slot(space) {
            self.to[i] = world_to_space;
            self.from[i] = world_to_space.inverse();
        }
        self
    }

    /// Camera space for an eye at `eye` looking at `target` with `up` roughly up:
    /// RenderMan's left-handed camera (`+z` forward, `+y` up, `+x` right).
    pub fn look_at(self, eye: [f32; 3], target: [f32; 3], up: [f32; 3]) -> Spaces {
        let e = DVec3::from(eye.map(f64::from));
        let z = (DVec3::from(target.map(f64::from)) - e).normalize();
        let x = DVec3::from(up.map(f64::from)).cross(z).normalize();
        let y = z.cross(x);
        // Rows x, y, z: world -> camera is R (p - e).
        let r = DMat3::from_cols(x, y, z).transpose();
        self.with(Space::Camera, Xform::from_f64(r, -(r * e)))
    }

    /// `Spaces::IDENTITY.look_at(eye, target, up)`, remembered per thread for the
    /// last arguments and handed out shared: a surface's spaces are the same for
    /// every sample of a scene, and the camera's frame (two normalizations, a cross
    /// product, a 3 x 3 product in f64) was a sixth of a point sample of `wood`.
    /// Allocates only when the arguments change.
    pub fn camera(eye: [f32; 3], target: [f32; 3], up: [f32; 3]) -> Rc<Spaces> {
        use std::cell::RefCell;
        type Key = ([f32; 3], [f32; 3], [f32; 3]);
        thread_local! {
            static LAST: RefCell<Option<(Key, Rc<Spaces>)>> = const { RefCell::new(None) };
        }
        let key = (eye, target, up);
        LAST.with_borrow_mut(|last| match last {
            Some((k, s)) if *k == key => Rc::clone(s),
            _ => {
                let s = Rc::new(Spaces::IDENTITY.look_at(eye, target, up));
                *last = Some((key, Rc::clone(&s)));
                s
            }
        })
    }

    /// The map `world -> space`.
    pub fn to(&self, space: Space) -> Xform {
        Spaces::slot(space).map_or(Xform::IDENTITY, |i| self.to[i])
    }

    /// The map `space -> world`.
    pub fn from(&self, space: Space) -> Xform {
        Spaces::slot(space).map_or(Xform::IDENTITY, |i| self.from[i])
    }

    /// The map `from -> to`.
    pub fn between(&self, from: Space, to: Space) -> Xform {
        if from == to || Spaces::slot(from) == Spaces::slot(to) {
            return Xform::IDENTITY;
        }
        let (a, b) = (self.from(from), self.to(to));
        if a.is_identity() {
            b
        } else if b.is_identity() {
            a
        } else {
            b.after(&a)
        }
    }

    /// `transform(space, p)`: a point from current space to `space`.
    pub fn transform<T: Scalar>(&self, space: Space, p: &Vec3<T>) -> Vec3<T> {
        self.to(space).point(p)
    }

    /// `transform(from, to, p)`.
    pub fn transform2<T: Scalar>(&self, from: Space, to: Space, p: &Vec3<T>) -> Vec3<T> {
        self.between(from, to).point(p)
    }

    /// `vtransform(space, v)`: a vector (the linear part only).
    pub fn vtransform<T: Scalar>(&self, space: Space, v: &Vec3<T>) -> Vec3<T> {
        self.to(space).vector(v)
    }

    /// `vtransform(from, to, v)`.
    pub fn vtransform2<T: Scalar>(&self, from: Space, to: Space, v: &Vec3<T>) -> Vec3<T> {
        self.between(from, to).vector(v)
    }

    /// `ntransform(space, n)`: a normal, by the inverse transpose of the linear
    /// part (`(A^-1)^T n`), so that it stays perpendicular to transformed tangents.
    pub fn ntransform<T: Scalar>(&self, space: Space, n: &Vec3<T>) -> Vec3<T> {
        self.from(space).transpose_vector(n)
    }

    /// `ntransform(from, to, n)`.
    pub fn ntransform2<T: Scalar>(&self, from: Space, to: Space, n: &Vec3<T>) -> Vec3<T> {
        self.between(to, from).transpose_vector(n)
    }
}

/// The spaces a shader input carries: the identity, or spaces shared with the
/// surface that made them (by reference count). Two words, so that building and
/// moving a point sample's input never moves the 288 bytes of a [`Spaces`];
/// dereferences to the spaces.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum SharedSpaces {
    /// Every space coincides with world space ([`Spaces::IDENTITY`]).
    #[default]
    Identity,
    /// These spaces, shared.
    Shared(Rc<Spaces>),
}

impl Deref for SharedSpaces {
    type Target = Spaces;

    fn deref(&self) -> &Spaces {
        match self {
            SharedSpaces::Identity => &Spaces::IDENTITY,
            SharedSpaces::Shared(s) => s,
        }
    }
}

impl From<Spaces> for SharedSpaces {
    fn from(s: Spaces) -> SharedSpaces {
        SharedSpaces::Shared(Rc::new(s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_is_look_at_for_every_sequence_of_eyes() {
        let (t, up) = ([0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        for eye in [
            [0.0, 0.0, 5.0],
            [1.0, 2.0, 3.0],
            [1.0, 2.0, 3.0],
            [0.0, 0.0, 5.0],
        ] {
            assert_eq!(
                *Spaces::camera(eye, t, up),
                Spaces::IDENTITY.look_at(eye, t, up)
            );
        }
        let other = [0.5, 0.5, 0.0];
        assert_eq!(
            *Spaces::camera([0.0, 0.0, 5.0], other, up),
            Spaces::IDENTITY.look_at([0.0, 0.0, 5.0], other, up)
        );
        // The same arguments share one allocation; the identity needs none.
        let (a, b) = (Spaces::camera(other, t, up), Spaces::camera(other, t, up));
        assert!(Rc::ptr_eq(&a, &b));
        assert_eq!(*SharedSpaces::Identity, Spaces::IDENTITY);
        assert_eq!(*SharedSpaces::from(*a), *b);
    }

    #[test]
    fn camera_maps_the_eye_to_the_origin_and_the_target_ahead() {
        let sp = Spaces::IDENTITY.look_at([0.0, 0.0, 5.0], [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        let e = sp.transform(Space::Camera, &Vec3::new(0.0f64, 0.0, 5.0));
        assert!(e.x.abs() < 1e-6 && e.y.abs() < 1e-6 && e.z.abs() < 1e-6);
        let t = sp.transform(Space::Camera, &Vec3::new(0.0f64, 0.0, 0.0));
        assert!((t.z - 5.0).abs() < 1e-6);
        let back = sp.transform2(Space::Camera, Space::World, &t);
        assert!(back.z.abs() < 1e-5);
    }

    #[test]
    fn normals_stay_perpendicular_to_tangents() {
        let mut m = Xform::IDENTITY;
        m.m[0] = [2.0, 1.0, 0.0, 0.5];
        m.m[1] = [0.0, 3.0, 0.0, 0.0];
        let sp = Spaces::IDENTITY.with(Space::Object, m);
        let (t, n) = (Vec3::new(1.0f64, -2.0, 0.5), Vec3::new(2.0f64, 1.0, 0.0));
        assert!(t.dot(&n).abs() < 1e-12);
        let (t2, n2) = (
            sp.vtransform(Space::Object, &t),
            sp.ntransform(Space::Object, &n),
        );
        assert!(t2.dot(&n2).abs() < 1e-5, "{}", t2.dot(&n2));
    }
}
