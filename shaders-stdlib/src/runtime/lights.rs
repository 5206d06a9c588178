//! Lights and the lighting built-ins `ambient`, `diffuse`, `specular`, `phong`.
//!
//! Lights are uniform (`f32`); the built-ins work over every [`Real`], lifting the
//! light data once. The definitions are RenderMan's, with `illuminance(P, N, PI/2)`
//! spelled out: a light contributes only where it is on the side `N` faces
//! (`N . L > 0`), which `diffuse` gets from `max(0, N . L)` and `specular`/`phong`
//! from the mask `step(0, N . L)` (on ranges the mask encloses both cases).
//! `N` and `V` are expected to be unit vectors, as in RenderMan's definitions.

use affine_core::{Color, Truth, Vec3};

use super::Real;

/// What kind of light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Light from everywhere: only `ambient()` sees it.
    Ambient,
    /// Light from infinitely far, travelling along `direction` (RenderMan's `to - from`).
    Distant {
        /// The direction the light travels.
        direction: Vec3<f32>,
    },
    /// Light from a point.
    Point {
        /// Its position.
        position: Vec3<f32>,
    },
}

/// One light: a kind and a colour (intensity included).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// Where it shines from.
    pub kind: LightKind,
    /// Its colour times its intensity.
    pub color: Color<f32>,
}

impl Light {
    /// An ambient light.
    pub fn ambient(intensity: f32) -> Light {
        Light {
            kind: LightKind::Ambient,
            color: Color::cst(intensity, intensity, intensity),
        }
    }

    /// A white distant light travelling along `direction`.
    pub fn distant(direction: [f32; 3], intensity: f32) -> Light {
        let [x, y, z] = direction;
        Light {
            kind: LightKind::Distant {
                direction: Vec3::new(x, y, z),
            },
            color: Color::cst(intensity, intensity, intensity),
        }
    }

    /// A white point light at `position`.
    pub fn point(position: [f32; 3], intensity: f32) -> Light {
        let [x, y, z] = position;
        Light {
            kind: LightKind::Point {
                position: Vec3::new(x, y, z),
            },
            color: Color::cst(intensity, intensity, intensity),
        }
    }

    /// `L` at `p`: the (unnormalized) direction from `p` towards the light;
    /// `None` for ambient lights.
    pub fn direction_from<T: Real>(&self, p: &Vec3<T>) -> Option<Vec3<T>> {
        match self.kind {
            LightKind::Ambient => None,
            LightKind::Distant { direction } => Some(lift_v(&(-direction))),
            LightKind::Point { position } => Some(lift_v::<T>(&position) - p.clone()),
        }
    }
}

/// The lights of a scene.
///
/// ```
/// use shaders_stdlib::{Light, Lights};
///
/// // What `Lights::default()` holds: ambient 0.2 and a white distant light from the upper left front.
/// let lights = Lights::new(vec![Light::ambient(0.2), Light::distant([1.0, -1.0, -1.0], 1.0)]);
/// assert_eq!(lights, Lights::default());
/// assert!(Lights::none().lights.is_empty());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Lights {
    /// Every light.
    pub lights: Vec<Light>,
}

impl Lights {
    /// These lights.
    pub fn new(lights: Vec<Light>) -> Lights {
        Lights { lights }
    }

    /// No light at all (everything shades black but the emission).
    pub fn none() -> Lights {
        Lights { lights: Vec::new() }
    }

    /// The first non-ambient light, which fills the globals `L` and `Cl`.
    pub fn first_direct(&self) -> Option<&Light> {
        self.lights
            .iter()
            .find(|l| !matches!(l.kind, LightKind::Ambient))
    }
}

impl Default for Lights {
    /// The figures' lighting: ambient 0.2 plus a white distant light of intensity 1
    /// shining from the upper left front (`(-1, 1, 1)` towards the origin).
    fn default() -> Lights {
        Lights::new(vec![
            Light::ambient(0.2),
            Light::distant([1.0, -1.0, -1.0], 1.0),
        ])
    }
}

fn lift_v<T: Real>(v: &Vec3<f32>) -> Vec3<T> {
    Vec3::new(T::cst(v.x), T::cst(v.y), T::cst(v.z))
}

fn lift_c<T: Real>(c: &Color<f32>) -> Color<T> {
    Color::new(T::cst(c.r), T::cst(c.g), T::cst(c.b))
}

fn zero<T: Real>() -> Color<T> {
    Color::new(T::cst(0.0), T::cst(0.0), T::cst(0.0))
}

/// `ambient()`: the sum of the ambient lights (uniform).
pub fn ambient<T: Real>(lights: &Lights) -> Color<T> {
    let mut c = Color::cst(0.0, 0.0, 0.0);
    for l in lights
        .lights
        .iter()
        .filter(|l| l.kind == LightKind::Ambient)
    {
        c += l.color;
    }
    lift_c(&c)
}

/// `diffuse(N)`: `sum Cl * max(0, N . normalize(L))` over the non-ambient lights.
///
/// On a range the result encloses every point's:
///
/// ```
/// use shaders_stdlib::{Interval, Vec3};
/// use shaders_stdlib::{diffuse, Light, Lights};
///
/// let lights = Lights::new(vec![Light::distant([0.0, 0.0, -1.0], 1.0)]); // straight down -z
/// let p = Vec3::new(Interval::point(0.0), Interval::point(0.0), Interval::point(0.0));
/// let n = |z: f64| Vec3::new(Interval::new(-0.1, 0.1), Interval::point(0.0), Interval::point(z));
/// let c = diffuse(&lights, &p, &n(1.0)); // N within about 6 degrees of the light
/// assert!(c.r.contains(1.0) && c.r.lo() > 0.98);
/// assert_eq!(diffuse(&lights, &p, &n(-1.0)).r.hi(), 0.0); // facing away: black
/// ```
pub fn diffuse<T: Real>(lights: &Lights, p: &Vec3<T>, n: &Vec3<T>) -> Color<T> {
    diffuse_of(lights, p, n, false)
}

/// [`diffuse`] for a normal of length at most 1 (the shader compiler's
/// `analyze/unit.rs` proves it, e.g. of `faceforward(normalize(N), I)`): the
/// same function, but range carriers bound each cosine by 1.
pub fn diffuse_unit<T: Real>(lights: &Lights, p: &Vec3<T>, n: &Vec3<T>) -> Color<T> {
    diffuse_of(lights, p, n, true)
}

fn diffuse_of<T: Real>(lights: &Lights, p: &Vec3<T>, n: &Vec3<T>, unit: bool) -> Color<T> {
    over_lights(lights, p, |ln| cosine(n, &ln, unit).max(&T::cst(0.0)))
}

/// `sum Cl * k(Ln)` over the non-ambient lights, `Ln = normalize(L)` the
/// direction from `p` towards each (a distant light's from [`unit_towards`]).
fn over_lights<T: Real>(lights: &Lights, p: &Vec3<T>, k: impl Fn(Vec3<T>) -> T) -> Color<T> {
    let mut c = zero::<T>();
    for l in &lights.lights {
        // Range types take a distant light's direction as an enclosure; points
        // normalize the constant themselves (a few f32 operations, cheaper than
        // the f64 divisions).
        let distant = match l.kind {
            LightKind::Distant { direction } if T::RANGE => unit_towards(direction),
            _ => None,
        };
        let ln = match distant {
            Some(ln) => ln,
            None => {
                let Some(dir) = l.direction_from(p) else {
                    continue;
                };
                dir.normalize()
            }
        };
        c += lift_c::<T>(&l.color).scale(&k(ln));
    }
    c
}

/// `normalize(L)` of a distant light travelling along `direction`: the same
/// unit vector at every point, so computed once in `f64` and lifted as an
/// enclosure of the exact one ([`Real::enclosing`]: a point's value, a range
/// type's range), instead of normalizing the constant on the carrier.
///
/// The direction's components are `f32`, so their squares are exact in `f64`;
/// the sum rounds twice, the square root and each quotient once, so each
/// component is within `3.01 u` of the exact one (`u = 2^-53`, components at
/// most 1); the enclosure is `c -+ 8u`, clipped to `[-1, 1]`, whose rounding
/// keeps it outside `c -+ 7u`. `None` for a zero direction, or one so small or
/// large that the sum is not a normal number (the caller normalizes those).
/// Only range types take it: on points the carrier's own `normalize` of the
/// constant is cheaper.
fn unit_towards<T: Real>(direction: Vec3<f32>) -> Option<Vec3<T>> {
    let d = [direction.x, direction.y, direction.z].map(|x| -f64::from(x));
    let s = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if !s.is_normal() {
        return None;
    }
    let len = s.sqrt();
    const E: f64 = 8.0 * (f64::EPSILON / 2.0);
    let [x, y, z] = d.map(|di| {
        let c = di / len;
        T::enclosing((c - E).max(-1.0), (c + E).min(1.0))
    });
    Some(Vec3::new(x, y, z))
}

/// `n . w` for `w` of length at most 1; with `unit` (`n` of length at most 1
/// too) it lies in `[-1, 1]` (Cauchy-Schwarz), and range carriers drop what
/// their enclosure has past that (`Scalar::known_within`; points keep theirs).
fn cosine<T: Real>(n: &Vec3<T>, w: &Vec3<T>, unit: bool) -> T {
    let d = n.dot(w);
    if unit {
        d.known_within(-1.0, 1.0)
    } else {
        d
    }
}

/// A highlight lobe `max(0, c)^k` masked by `[N . Ln > 0]` (RenderMan's
/// `illuminance` cone; on ranges the mask encloses both cases), the mask
/// taken before the cosine `c(Ln)`, as the two models always did. Where the
/// mask is 0 over the whole value (a point, or a range, facing away from the
/// light) the lobe is 0 and neither the cosine nor the power is evaluated:
/// the lobe is finite wherever it is defined, so `0 * lobe` is exactly 0, and
/// so are its derivatives (`Grad`: the masked branch's; `Deriv`: every
/// shifted evaluation is masked too, [`decide`](affine_core::Scalar::decide)).
fn facing_lobe<T: Real>(n: &Vec3<T>, ln: Vec3<T>, k: f32, c: impl FnOnce(Vec3<T>) -> T) -> T {
    let facing = T::step(&T::cst(0.0), &n.dot(&ln));
    if facing.decide() == Truth::False {
        return T::cst(0.0);
    }
    c(ln).max(&T::cst(0.0)).powf(k) * facing
}

/// `specular(N, V, roughness)`: RenderMan's Blinn model,
/// `sum Cl * [N.L > 0] * max(0, N . H)^(1/roughness)`, `H = normalize(normalize(L) + V)`.
pub fn specular<T: Real>(
    lights: &Lights,
    p: &Vec3<T>,
    n: &Vec3<T>,
    v: &Vec3<T>,
    roughness: f32,
) -> Color<T> {
    specular_of(lights, p, n, v, roughness, false)
}

/// [`specular`] for a normal of length at most 1 (as [`diffuse_unit`]): the
/// same function; on ranges `N . H` is bounded by 1, so a normal of unknown
/// direction gives at most `Cl` rather than `(N . H)^(1/roughness)` of a box
/// reaching `sqrt 3`.
pub fn specular_unit<T: Real>(
    lights: &Lights,
    p: &Vec3<T>,
    n: &Vec3<T>,
    v: &Vec3<T>,
    roughness: f32,
) -> Color<T> {
    specular_of(lights, p, n, v, roughness, true)
}

fn specular_of<T: Real>(
    lights: &Lights,
    p: &Vec3<T>,
    n: &Vec3<T>,
    v: &Vec3<T>,
    roughness: f32,
    unit: bool,
) -> Color<T> {
    over_lights(lights, p, |ln| {
        facing_lobe(n, ln, 1.0 / roughness, |ln| {
            cosine(n, &(ln + v.clone()).normalize(), unit)
        })
    })
}

/// `phong(N, V, size)`: `sum Cl * [N.L > 0] * max(0, R . normalize(L))^size`,
/// `R = reflect(-V, N)`.
pub fn phong<T: Real>(
    lights: &Lights,
    p: &Vec3<T>,
    n: &Vec3<T>,
    v: &Vec3<T>,
    size: f32,
) -> Color<T> {
    phong_of(lights, p, n, v, size, false)
}

/// [`phong`] for `N` and `V` both of length at most 1 (as [`diffuse_unit`]),
/// so that `R` is too: on ranges `R . L` is bounded by 1.
pub fn phong_unit<T: Real>(
    lights: &Lights,
    p: &Vec3<T>,
    n: &Vec3<T>,
    v: &Vec3<T>,
    size: f32,
) -> Color<T> {
    phong_of(lights, p, n, v, size, true)
}

fn phong_of<T: Real>(
    lights: &Lights,
    p: &Vec3<T>,
    n: &Vec3<T>,
    v: &Vec3<T>,
    size: f32,
    unit: bool,
) -> Color<T> {
    let r = (-v.clone()).reflect(n);
    over_lights(lights, p, |ln| {
        facing_lobe(n, ln, size, |ln| cosine(&r, &ln, unit))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use affine_core::Interval;

    /// [`unit_towards`] encloses the exact unit vector: over integer directions
    /// `(a, b, c)` (exact in `f32`) each component's interval holds
    /// `-x / sqrt(a^2 + b^2 + c^2)`, checked by squaring in double-double (so the
    /// check itself does not round), and is a few ulps wide. It fails with the
    /// enclosure's margin taken away.
    #[test]
    fn distant_light_directions_enclose_the_exact_unit_vector() {
        // x^2 k as a double-double, compared with the integer m.
        let sq_times = |x: f64, k: f64| {
            let (h, l) = (x * x, x.mul_add(x, -(x * x)));
            (h * k, h.mul_add(k, -(h * k)) + l * k)
        };
        let cmp = |(h, l): (f64, f64), m: f64| ((h - m) + l).partial_cmp(&0.0).unwrap();
        use core::cmp::Ordering::*;
        let mut inexact = 0;
        for a in -6i32..=6 {
            for b in -6i32..=6 {
                for c in -6i32..=6 {
                    let norm2 = (a * a + b * b + c * c) as f64;
                    let Some(u) = unit_towards::<Interval>(Vec3::new(a as f32, b as f32, c as f32))
                    else {
                        assert_eq!(norm2, 0.0);
                        continue;
                    };
                    for (x, iv) in [(a, u.x), (b, u.y), (c, u.z)] {
                        // The exact component is -x / sqrt(norm2): its sign is -x's, its
                        // square x^2 / norm2.
                        let (x, m) = (-(x as f64), (x * x) as f64);
                        assert!(iv.width() < 1e-14, "({a}, {b}, {c}): {iv:?}");
                        inexact += (iv.lo() != iv.hi()) as usize;
                        let (lo, hi) = (iv.lo(), iv.hi());
                        if x > 0.0 {
                            // lo <= sqrt(m / norm2) <= hi.
                            assert!(
                                lo <= 0.0 || cmp(sq_times(lo, norm2), m) != Greater,
                                "{iv:?}"
                            );
                            assert!(
                                cmp(sq_times(hi, norm2), m) != Less,
                                "({a}, {b}, {c}) {iv:?}"
                            );
                        } else if x < 0.0 {
                            assert!(
                                cmp(sq_times(lo, norm2), m) != Less,
                                "({a}, {b}, {c}) {iv:?}"
                            );
                            assert!(
                                hi >= 0.0 || cmp(sq_times(hi, norm2), m) != Greater,
                                "{iv:?}"
                            );
                        } else {
                            assert!(lo <= 0.0 && hi >= 0.0, "{iv:?}");
                        }
                    }
                }
            }
        }
        assert!(inexact > 3000);
    }
}
