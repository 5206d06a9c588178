//! Noise over the fixed-size form `Raa`: joint soundness over random boxes
//! inside a cell, across one border and across many (1-D to 4-D, plain,
//! periodic and shifted lattices), for the chosen construction, the Taylor
//! expansion alone, and the gradient; inputs driven by the two slots `u`, `v`
//! plus an uncorrelated error term, as a surface's coordinates are.

use affine_core::Raa;
use shaders_stdlib::noise::taylor::{snoise_taylor, TAYLOR_RADIUS_MAX};
use shaders_stdlib::noise::{Lattice, Noise, NoiseGradient};

mod common;

use common::{class_box, InCell, Random, XorShift64Star};

const TOL: f64 = 1e-11;

/// `x_k = c_k + a_k e_u + b_k e_v +- err_k`, read back from the forms built.
struct Input<const D: usize> {
    x: [Raa; D],
}

impl<const D: usize> Input<D> {
    fn new(rng: &mut XorShift64Star, c: [f64; D], r: [f64; D], with_err: bool) -> Self {
        let x = core::array::from_fn(|k| {
            let (wu, wv) = (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let we = if with_err { rng.range(0.0, 0.3) } else { 0.0 };
            let s = (wu.abs() + wv.abs() + we).max(1e-300);
            let (a, b, e) = (wu / s * r[k], wv / s * r[k], we / s * r[k]);
            Raa::from_range_u(-1.0, 1.0) * a
                + Raa::from_range_v(-1.0, 1.0) * b
                + Raa::from_range(-e, e)
                + c[k]
        });
        Input { x }
    }

    /// The input point at slot values `(eu, ev)` and error fractions `f` in `[-1, 1]`.
    fn point(&self, eu: f64, ev: f64, f: &[f64; D]) -> [f64; D] {
        core::array::from_fn(|k| {
            let x = &self.x[k];
            x.center() + x.coeff_u() * eu + x.coeff_v() * ev + x.err() * f[k]
        })
    }

    /// Every sampled point's value lies within `y`'s error term of `y` at the
    /// same slot values.
    fn check(
        &self,
        y: &Raa,
        f: impl Fn(&[f64; D]) -> f64,
        rng: &mut XorShift64Star,
        n: usize,
        what: &str,
    ) {
        assert!(
            !y.bounds().lo().is_nan() && !y.bounds().hi().is_nan(),
            "{what}: NaN"
        );
        for s in 0..n + 4 {
            let (eu, ev) = if s < 4 {
                (
                    if s & 1 == 1 { 1.0 } else { -1.0 },
                    if s & 2 == 2 { 1.0 } else { -1.0 },
                )
            } else {
                (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))
            };
            let fr: [f64; D] = core::array::from_fn(|_| match rng.next_f64() {
                t if t < 0.25 => -1.0,
                t if t < 0.5 => 1.0,
                _ => rng.range(-1.0, 1.0),
            });
            let p = self.point(eu, ev, &fr);
            let v = f(&p);
            let form = y.center() + y.coeff_u() * eu + y.coeff_v() * ev;
            assert!(
                (v - form).abs() <= y.err() + TOL,
                "{what}: x={:?} p={p:?} v={v} form={form} err={} y={y:?}",
                self.x,
                y.err()
            );
        }
    }
}

/// The boxes of [`class_box`]: class 1 up to the Taylor expansion's radius, and
/// classes 0 and 1 around a lattice point half of the time.
const IN_CELL: InCell = InCell {
    radius: TAYLOR_RADIUS_MAX,
    straddle: true,
};

fn soundness<const D: usize>(seed: u64, boxes: usize) {
    let mut rng = XorShift64Star::new(seed);
    let lats = [
        Lattice::<D>::PLAIN,
        Lattice::periodic([2.0; D]),
        Lattice::shifted([173; D]),
    ];
    let mut taylor_taken = 0;
    for n in 0..boxes {
        let (c, r) = class_box::<D>(&mut rng, (n % 4) as u32, IN_CELL);
        let inp = Input::new(&mut rng, c, r, n % 2 == 1);
        let lat = lats[n % 3];
        let what = format!("D={D} box {n}");
        let y = Raa::snoise_on(&inp.x, &lat);
        inp.check(&y, |p| f64::snoise_on(p, &lat), &mut rng, 40, &what);
        if let Some(t) = snoise_taylor(&inp.x, &lat) {
            taylor_taken += 1;
            inp.check(
                &t,
                |p| f64::snoise_on(p, &lat),
                &mut rng,
                40,
                &format!("{what} taylor"),
            );
            assert!(
                t.radius() < 1.0,
                "{what}: a Taylor form as wide as the range: {t:?}"
            );
        }
        let y = Raa::noise_on(&inp.x, &lat);
        inp.check(
            &y,
            |p| f64::noise_on(p, &lat),
            &mut rng,
            20,
            &format!("{what} noise"),
        );
        let (_, g) = Raa::snoise_grad_on(&inp.x, &lat);
        for (k, gk) in g.iter().enumerate() {
            let grad = |p: &[f64; D]| f64::snoise_grad_on(p, &lat).1[k];
            inp.check(gk, grad, &mut rng, 10, &format!("{what} gradient {k}"));
        }
    }
    assert!(
        taylor_taken > boxes / 4,
        "the Taylor form was tried on {taylor_taken} boxes"
    );
}

#[test]
fn sound_1d() {
    soundness::<1>(11, 1500);
}

#[test]
fn sound_2d() {
    soundness::<2>(12, 1000);
}

#[test]
fn sound_3d() {
    soundness::<3>(13, 800);
}

#[test]
fn sound_4d() {
    soundness::<4>(14, 400);
}

/// Unbounded and huge inputs: no Taylor form, and the chosen noise is the
/// full range, never NaN.
#[test]
fn unbounded_and_far_inputs() {
    let lat = Lattice::<3>::PLAIN;
    let far = Raa::from_range_u(1.0e15, 1.0e15 + 0.001);
    let p = [far, Raa::constant(0.5), Raa::constant(0.25)];
    assert!(snoise_taylor(&p, &lat).is_none());
    let y = Raa::snoise_on(&p, &lat);
    assert!(y.bounds().lo() >= -1.0 && y.bounds().hi() <= 1.0);
    let p = [Raa::entire(), Raa::constant(0.5), Raa::constant(0.25)];
    assert!(snoise_taylor::<Raa, 3>(&p, &lat).is_none());
    let y = Raa::snoise_on(&p, &lat);
    assert_eq!((y.bounds().lo(), y.bounds().hi()), (-1.0, 1.0));
}

/// The Taylor form against the cells' polynomials and the mean-value form on
/// surface-like inputs (two slots, with and without an error term): median
/// ratios of radius per box size, printed for the table in `noise/taylor.rs`.
/// Where the choice takes the expansion alone (`TAYLOR_ALONE`), it must be no
/// wider than the others in the median (within 3 % without an error term).
#[test]
fn taylor_against_the_cell_forms() {
    measure::<1>();
    measure::<2>();
    measure::<3>();
    measure::<4>();
}

fn measure<const D: usize>() {
    use shaders_stdlib::noise::raa::{snoise_cell_join, snoise_mean_value};
    use shaders_stdlib::noise::taylor::TAYLOR_ALONE;
    let lat = Lattice::<D>::PLAIN;
    let mut rng = XorShift64Star::new(99);
    for with_err in [false, true] {
        for r in [0.001, 0.003, 0.01, 0.02, 0.03, 0.05, 0.07, 0.09] {
            let mut rad = Vec::new();
            for _ in 0..400 {
                let c: [f64; D] = core::array::from_fn(|_| rng.range(-20.0, 20.0));
                let inp = Input::new(&mut rng, c, [r; D], with_err);
                let t = snoise_taylor(&inp.x, &lat).expect("small box");
                let a = snoise_cell_join(&inp.x, &lat);
                let b = snoise_mean_value(&inp.x, &lat);
                rad.push(t.radius() / a.radius().min(b.radius()));
            }
            rad.sort_by(f64::total_cmp);
            let (m, p90) = (rad[rad.len() / 2], rad[rad.len() * 9 / 10]);
            println!("D = {D}, error term {with_err}, r = {r}: Taylor / best radius {m:.3} (p90 {p90:.3})");
            if r <= TAYLOR_ALONE[D - 1] {
                let limit = if with_err { 1.0 } else { 1.03 };
                assert!(
                    m <= limit,
                    "D = {D}, r = {r}: Taylor wider than the cell forms, median {m}"
                );
            }
        }
    }
}
