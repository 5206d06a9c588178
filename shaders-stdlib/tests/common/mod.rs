//! Shared helpers of the runtime's integration tests: a deterministic generator,
//! random regions on the reference plane, enclosure checks against f64 points, and
//! the random boxes of the noise tests.
#![allow(dead_code, reason = "each test file uses a different subset")]

use shaders_stdlib::{shade, Affine, Color, Interval, Lights, Plane, Scalar, Shaded, Shader};
/// The generator of these tests: xorshift64*, the sequence their seeds have always
/// drawn (`noise_raa.rs`'s width table was measured with it).
pub use test_rng::{Random, XorShift64Star};

/// A region `[u0, u1] x [v0, v1]` of the plane's parameters.
#[derive(Clone, Copy, Debug)]
pub struct Region {
    pub u: [f64; 2],
    pub v: [f64; 2],
}

impl Region {
    /// A random region inside the unit square with sides in `[1e-4, max_side]`.
    pub fn random(rng: &mut XorShift64Star, max_side: f64) -> Region {
        let w = rng.range(1e-4, max_side);
        let h = rng.range(1e-4, max_side);
        let u0 = rng.range(0.0, 1.0 - w);
        let v0 = rng.range(0.0, 1.0 - h);
        Region {
            u: [u0, u0 + w],
            v: [v0, v0 + h],
        }
    }

    /// A random point inside.
    pub fn sample(&self, rng: &mut XorShift64Star) -> (f64, f64) {
        (
            rng.range(self.u[0], self.u[1]),
            rng.range(self.v[0], self.v[1]),
        )
    }
}

pub const DU: f32 = 1e-3;
pub const DV: f32 = 1e-3;

/// The shader over a region as intervals.
pub fn interval<Sh: Shader>(sh: &Sh, r: Region, lights: &Lights) -> Shaded<Interval> {
    shade(
        sh,
        &Plane::default(),
        Interval::new(r.u[0], r.u[1]),
        Interval::new(r.v[0], r.v[1]),
        DU,
        DV,
        lights,
    )
}

/// The shader over a region as affine forms (one fresh symbol per parameter).
pub fn affine<Sh: Shader>(sh: &Sh, r: Region, lights: &Lights) -> Shaded<Affine> {
    shade(
        sh,
        &Plane::default(),
        Affine::from_range(r.u[0], r.u[1]),
        Affine::from_range(r.v[0], r.v[1]),
        DU,
        DV,
        lights,
    )
}

/// The shader at a point, in f64.
pub fn point<Sh: Shader>(sh: &Sh, u: f64, v: f64, lights: &Lights) -> Shaded<f64> {
    shade(sh, &Plane::default(), u, v, DU, DV, lights)
}

/// The six channels (`Ci` then `Oi`) of a shading result.
pub fn channels<S: Clone>(s: &Shaded<S>) -> [S; 6] {
    let c = |c: &Color<S>| [c.r.clone(), c.g.clone(), c.b.clone()];
    let [a, b, d] = c(&s.ci);
    let [e, f, g] = c(&s.oi);
    [a, b, d, e, f, g]
}

/// Whether `x` lies in `iv`, allowing for the point sample's own f64 rounding.
pub fn encloses(iv: Interval, x: f64) -> bool {
    let tol = 1e-9 * (1.0 + x.abs());
    iv.lo() - tol <= x && x <= iv.hi() + tol
}

/// Check that interval and affine shading enclose `points` f64 samples in each of
/// `regions` random regions; returns the mean enclosure widths (interval, affine).
pub fn check_enclosures_with<Sh: Shader>(
    sh: &Sh,
    lights: &Lights,
    seed: u64,
    regions: usize,
    points: usize,
    max_side: f64,
) -> (f64, f64) {
    let mut rng = XorShift64Star::new(seed);
    let (mut wi, mut wa, mut n) = (0.0, 0.0, 0.0);
    for k in 0..regions {
        let r = Region::random(&mut rng, max_side);
        let iv = channels(&interval(sh, r, lights)).map(|x| x.bounds());
        let af = channels(&affine(sh, r, lights)).map(|x| x.bounds());
        for c in 0..6 {
            if iv[c].width().is_finite() && af[c].width().is_finite() {
                wi += iv[c].width();
                wa += af[c].width();
                n += 1.0;
            }
        }
        for _ in 0..points {
            let (u, v) = r.sample(&mut rng);
            let p = channels(&point(sh, u, v, lights));
            for c in 0..6 {
                assert!(
                    encloses(iv[c], p[c]),
                    "{}: region {k} {r:?}: interval channel {c} {:?} misses {} at ({u}, {v})",
                    Sh::NAME,
                    iv[c],
                    p[c]
                );
                assert!(
                    encloses(af[c], p[c]),
                    "{}: region {k} {r:?}: affine channel {c} {:?} misses {} at ({u}, {v})",
                    Sh::NAME,
                    af[c],
                    p[c]
                );
            }
        }
    }
    (wi / f64::max(n, 1.0), wa / f64::max(n, 1.0))
}

/// How [`class_box`] draws the axes of classes 0 and 1 (inside a cell).
#[derive(Clone, Copy, Debug)]
pub struct InCell {
    /// The largest radius of class 1 (class 0's is 0.01).
    pub radius: f64,
    /// Whether such an axis is, half of the time, centred near a lattice point
    /// instead (so it crosses one border, with a small radius).
    pub straddle: bool,
}

/// A random box of noise inputs (centres, radii), each axis of `class`: 0 and 1
/// inside a lattice cell (radius below 0.01, below `in_cell.radius`), 2 across one
/// border (radius 0.01 to 0.3 around a lattice point), 3 across many (0.6 to 3).
pub fn class_box<const D: usize>(
    rng: &mut impl Random,
    class: u32,
    in_cell: InCell,
) -> ([f64; D], [f64; D]) {
    let mut c = [0.0; D];
    let mut r = [0.0; D];
    for k in 0..D {
        let i = rng.range(-40.0, 40.0).floor();
        let rk = match class {
            0 => rng.range(0.0, 0.01),
            1 => rng.range(0.0, in_cell.radius),
            2 => rng.range(0.01, 0.3),
            _ => rng.range(0.6, 3.0),
        };
        c[k] = match class {
            0 | 1 if !in_cell.straddle || rng.next_f64() < 0.5 => {
                i + rng.range(rk, 1.0 - rk).clamp(0.0, 1.0)
            }
            0..=2 => i + rng.range(-0.8 * rk, 0.8 * rk),
            _ => i + rng.next_f64(),
        };
        r[k] = rk;
    }
    (c, r)
}

/// `Scalar` bounds of a colour, for assertions.
pub fn widths<S: Scalar>(c: &Color<S>) -> [f64; 3] {
    [
        c.r.bounds().width(),
        c.g.bounds().width(),
        c.b.bounds().width(),
    ]
}

/// [`check_enclosures_with`] under the default lights.
pub fn check_enclosures<Sh: Shader>(
    sh: &Sh,
    seed: u64,
    regions: usize,
    points: usize,
    max_side: f64,
) -> (f64, f64) {
    check_enclosures_with(sh, &Lights::default(), seed, regions, points, max_side)
}

/// A symbol's value for sampling a form: at `-1` or `1` half of the time
/// (where enclosures are most often missed), uniform in `[-1, 1]` otherwise.
pub fn end_biased(rng: &mut XorShift64Star) -> f64 {
    match rng.next_f64() {
        x if x < 0.25 => -1.0,
        x if x < 0.5 => 1.0,
        _ => rng.range(-1.0, 1.0),
    }
}
