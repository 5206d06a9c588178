//! [`Color`]: RenderMan RGB colours over any [`Scalar`].
//!
//! Colours add, subtract and multiply component-wise (the colour product
//! `Cs * Cl` filters light), scale by scalars, and `mix`. Every operation is
//! written with `S`'s own operations, so over a range type each channel
//! encloses the channel at every point of the inputs' ranges.
//!
//! ```
//! use affine_core::Color;
//! let cs = Color::<f32>::cst(1.0, 0.5, 0.25);
//! let light = Color::<f32>::gray(0.5);
//! assert_eq!(cs * light, Color::cst(0.5, 0.25, 0.125));
//! ```

use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::{Interval, Scalar, Vec3};

/// An RGB colour `(r, g, b)`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Color<S> {
    /// The red channel.
    pub r: S,
    /// The green channel.
    pub g: S,
    /// The blue channel.
    pub b: S,
}

impl<S> Color<S> {
    /// The colour `(r, g, b)`.
    #[inline]
    pub fn new(r: S, g: S, b: S) -> Self {
        Color { r, g, b }
    }

    /// Apply `f` to each channel (lifts any function of `S`, or converts
    /// between scalar types).
    #[inline]
    pub fn map<T>(&self, mut f: impl FnMut(&S) -> T) -> Color<T> {
        Color {
            r: f(&self.r),
            g: f(&self.g),
            b: f(&self.b),
        }
    }

    /// The channels as an array `[r, g, b]`.
    #[inline]
    pub fn to_array(self) -> [S; 3] {
        [self.r, self.g, self.b]
    }
}

impl<S: Clone> Color<S> {
    /// The gray `(s, s, s)`: RenderMan's promotion of a float to a colour.
    #[inline]
    pub fn gray(s: S) -> Self {
        Color {
            r: s.clone(),
            g: s.clone(),
            b: s,
        }
    }

    /// `(s, s, s)`, the same as [`Color::gray`].
    #[inline]
    pub fn splat(s: S) -> Self {
        Color::gray(s)
    }
}

impl<S: Scalar> Color<S> {
    /// A constant colour from uniform channels (`S::cst` of each).
    #[inline]
    pub fn cst(r: f32, g: f32, b: f32) -> Self {
        Color {
            r: S::cst(r),
            g: S::cst(g),
            b: S::cst(b),
        }
    }

    /// Black, `(0, 0, 0)`.
    #[inline]
    pub fn black() -> Self {
        Color::cst(0.0, 0.0, 0.0)
    }

    /// A uniform `glam` vector `(r, g, b)` as a constant colour.
    #[inline]
    pub fn lift(c: glam::Vec3) -> Self {
        Color::cst(c.x, c.y, c.z)
    }

    /// `s * self` (the scalar on the left).
    #[inline]
    pub fn scale(&self, s: &S) -> Self {
        self.map(|c| c.clone() * s.clone())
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

    /// The mean of the channels, `(r + g + b) / 3` (divided by the exact
    /// constant 3, so range types stay sound).
    #[inline]
    pub fn average(&self) -> S {
        (self.r.clone() + self.g.clone() + self.b.clone()).div_f32(3.0)
    }

    /// Rec. 709 luminance `0.2126 r + 0.7152 g + 0.0722 b`; the weights are
    /// the `f32` constants nearest those decimals, and the function is
    /// defined with them (so every scalar type computes the same function).
    #[inline]
    pub fn luminance(&self) -> S {
        self.r.mul_f32(0.2126) + self.g.mul_f32(0.7152) + self.b.mul_f32(0.0722)
    }

    /// `a + t (b - a)` per channel (RenderMan's `mix` on colours).
    #[inline]
    pub fn mix(a: &Self, b: &Self, t: &S) -> Self {
        Color {
            r: S::mix(&a.r, &b.r, t),
            g: S::mix(&a.g, &b.g, t),
            b: S::mix(&a.b, &b.b, t),
        }
    }

    /// [`Scalar::select`] per channel with one mask: the merge of the two
    /// branches of a varying conditional that assigns a colour.
    #[inline]
    pub fn select(mask: &S, then: &Self, otherwise: &Self) -> Self {
        Color {
            r: S::select(mask, &then.r, &otherwise.r),
            g: S::select(mask, &then.g, &otherwise.g),
            b: S::select(mask, &then.b, &otherwise.b),
        }
    }

    /// The guaranteed enclosure of each channel.
    #[inline]
    pub fn bounds(&self) -> [Interval; 3] {
        [self.r.bounds(), self.g.bounds(), self.b.bounds()]
    }

    /// The representative value ([`Scalar::center`]) of each channel.
    #[inline]
    pub fn center(&self) -> [f64; 3] {
        [self.r.center(), self.g.center(), self.b.center()]
    }
}

impl<S: Scalar> Add for Color<S> {
    type Output = Color<S>;
    #[inline]
    fn add(self, o: Color<S>) -> Color<S> {
        Color {
            r: self.r + o.r,
            g: self.g + o.g,
            b: self.b + o.b,
        }
    }
}

impl<S: Scalar> Sub for Color<S> {
    type Output = Color<S>;
    #[inline]
    fn sub(self, o: Color<S>) -> Color<S> {
        Color {
            r: self.r - o.r,
            g: self.g - o.g,
            b: self.b - o.b,
        }
    }
}

impl<S: Scalar> Mul for Color<S> {
    type Output = Color<S>;
    /// The component-wise colour product (a filter).
    #[inline]
    fn mul(self, o: Color<S>) -> Color<S> {
        Color {
            r: self.r * o.r,
            g: self.g * o.g,
            b: self.b * o.b,
        }
    }
}

impl<S: Scalar> Div for Color<S> {
    type Output = Color<S>;
    /// The component-wise quotient.
    #[inline]
    fn div(self, o: Color<S>) -> Color<S> {
        Color {
            r: self.r / o.r,
            g: self.g / o.g,
            b: self.b / o.b,
        }
    }
}

impl<S: Scalar> Mul<S> for Color<S> {
    type Output = Color<S>;
    /// Each channel times the scalar.
    #[inline]
    fn mul(self, s: S) -> Color<S> {
        Color {
            r: self.r * s.clone(),
            g: self.g * s.clone(),
            b: self.b * s,
        }
    }
}

impl<S: Scalar> Div<S> for Color<S> {
    type Output = Color<S>;
    /// Each channel divided by the scalar.
    #[inline]
    fn div(self, s: S) -> Color<S> {
        Color {
            r: self.r / s.clone(),
            g: self.g / s.clone(),
            b: self.b / s,
        }
    }
}

impl<S: Scalar> Neg for Color<S> {
    type Output = Color<S>;
    #[inline]
    fn neg(self) -> Color<S> {
        Color {
            r: -self.r,
            g: -self.g,
            b: -self.b,
        }
    }
}

impl<S: Scalar> AddAssign for Color<S> {
    #[inline]
    fn add_assign(&mut self, o: Color<S>) {
        *self = self.clone() + o;
    }
}

impl<S: Scalar> SubAssign for Color<S> {
    #[inline]
    fn sub_assign(&mut self, o: Color<S>) {
        *self = self.clone() - o;
    }
}

impl<S: Scalar> MulAssign for Color<S> {
    #[inline]
    fn mul_assign(&mut self, o: Color<S>) {
        *self = self.clone() * o;
    }
}

impl<S: Scalar> MulAssign<S> for Color<S> {
    #[inline]
    fn mul_assign(&mut self, s: S) {
        *self = self.clone() * s;
    }
}

impl From<glam::Vec3> for Color<f32> {
    #[inline]
    fn from(c: glam::Vec3) -> Self {
        Color {
            r: c.x,
            g: c.y,
            b: c.z,
        }
    }
}

impl From<Color<f32>> for glam::Vec3 {
    #[inline]
    fn from(c: Color<f32>) -> Self {
        glam::Vec3::new(c.r, c.g, c.b)
    }
}

/// RenderMan's cast of a point to a colour: `(x, y, z)` becomes `(r, g, b)`.
impl<S> From<Vec3<S>> for Color<S> {
    #[inline]
    fn from(v: Vec3<S>) -> Self {
        Color {
            r: v.x,
            g: v.y,
            b: v.z,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    type C = Color<f64>;

    #[test]
    fn color_arithmetic() {
        let a = C::new(0.5, 0.25, 1.0);
        let b = C::new(2.0, 4.0, 0.5);
        assert_eq!(a + b, C::new(2.5, 4.25, 1.5));
        assert_eq!(a - b, C::new(-1.5, -3.75, 0.5));
        assert_eq!(a * b, C::new(1.0, 1.0, 0.5));
        assert_eq!(a / b, C::new(0.25, 0.0625, 2.0));
        assert_eq!(a * 2.0, C::new(1.0, 0.5, 2.0));
        assert_eq!(a / 2.0, C::new(0.25, 0.125, 0.5));
        assert_eq!(-a, C::new(-0.5, -0.25, -1.0));
        assert_eq!(a.scale(&4.0), a * 4.0);
        assert_eq!(a.mul_f32(4.0), a * 4.0);
        assert_eq!(a.div_f32(4.0), a / 4.0);
        assert_eq!(C::gray(0.3), C::new(0.3, 0.3, 0.3));
        assert_eq!(C::splat(0.3), C::gray(0.3));
        assert_eq!(C::black(), C::new(0.0, 0.0, 0.0));
        assert_eq!(C::cst(0.5, 0.25, 1.0), a);
        let mut c = a;
        c += b;
        assert_eq!(c, a + b);
        c -= b;
        assert_eq!(c, a);
        c *= b;
        assert_eq!(c, a * b);
        c *= 2.0;
        assert_eq!(c, a * b * 2.0);
        assert_eq!(a.map(|x| x * 2.0), a * 2.0);
        assert_eq!(a.to_array(), [0.5, 0.25, 1.0]);
        assert_eq!(a.center(), [0.5, 0.25, 1.0]);
        assert!(a.bounds()[2].contains(1.0));
    }

    #[test]
    fn color_average_luminance_mix() {
        let a = C::new(0.3, 0.6, 0.9);
        assert!((a.average() - 0.6).abs() < 1e-15);
        assert!((C::gray(0.7).luminance() - 0.7).abs() < 1e-7);
        let l = a.luminance();
        let want = 0.2126f32 as f64 * 0.3 + 0.7152f32 as f64 * 0.6 + 0.0722f32 as f64 * 0.9;
        assert!((l - want).abs() < 1e-15);
        let b = C::new(1.0, 0.0, 0.5);
        let m = C::mix(&a, &b, &0.5);
        assert!(
            (m.r - 0.65).abs() < 1e-15 && (m.g - 0.3).abs() < 1e-15 && (m.b - 0.7).abs() < 1e-15
        );
        assert_eq!(C::mix(&a, &b, &0.0), a);
        assert_eq!(C::mix(&a, &b, &1.0), b);
        assert_eq!(C::select(&1.0, &a, &b), a);
        assert_eq!(C::select(&0.0, &a, &b), b);
    }

    #[test]
    fn color_conversions() {
        let g = glam::Vec3::new(0.1, 0.2, 0.3);
        let c: Color<f32> = g.into();
        assert_eq!((c.r, c.g, c.b), (0.1, 0.2, 0.3));
        assert_eq!(glam::Vec3::from(c), g);
        assert_eq!(
            Color::<f64>::lift(g),
            Color::new(0.1f32 as f64, 0.2f32 as f64, 0.3f32 as f64)
        );
        let p: Vec3<f32> = c.into();
        assert_eq!(Color::from(p), c);
    }
}

/// Containment of Color operations over Interval and Affine inputs.
#[cfg(test)]
mod range_tests {
    use super::Color;
    use crate::point::range_case;
    use crate::Scalar;

    /// The colour made of `x[i..i + 3]`.
    fn c3<S: Scalar>(x: &[S], i: usize) -> Color<S> {
        Color::new(x[i].clone(), x[i + 1].clone(), x[i + 2].clone())
    }

    /// All channels of the colours, in order.
    fn flat<S: Scalar>(cs: &[Color<S>]) -> Vec<S> {
        cs.iter().flat_map(|c| c.clone().to_array()).collect()
    }

    #[test]
    fn color_range_ops() {
        range_case!(
            "color ops",
            [
                (0.1, 0.3),
                (0.4, 0.5),
                (0.8, 1.0),
                (0.5, 0.9),
                (0.2, 0.25),
                (0.6, 0.7),
                (0.3, 0.8)
            ],
            |x| {
                let (a, b, t) = (c3(x, 0), c3(x, 3), x[6].clone());
                let mut out = flat(&[
                    a.clone() + b.clone(),
                    a.clone() - b.clone(),
                    a.clone() * b.clone(),
                    a.clone() / b.clone(),
                    a.clone() * t.clone(),
                    a.clone() / t.clone(),
                    a.scale(&t),
                    a.mul_f32(0.3),
                    a.div_f32(7.0),
                    -a.clone(),
                    Color::mix(&a, &b, &t),
                    Color::select(&S::step(&S::cst(0.5), &t), &a, &b),
                ]);
                out.extend([a.average(), a.luminance()]);
                out
            }
        );
    }
}
