//! Affine noise: joint soundness over random boxes spanning 0, 1, 2 and many
//! cell borders (1-D to 4-D, vector, periodic, cell noise, Grad/Deriv), for
//! the paper's method, the cross-cell mean-value form and the per-case choice;
//! and the measurement of their widths (the table in `src/noise/affine.rs`).

use affine_core::affine::{fresh_symbol, Affine, Symbol};
use affine_core::{Deriv, Grad, Interval, Scalar, Vec3};
use shaders_stdlib::noise::affine::{fade_affine, snoise_affine, uncorrelated_radius, Method};
use shaders_stdlib::noise::{Lattice, Noise, NoiseGradient};

mod common;

use common::{class_box, InCell};
// xorshift64: the generator the width table of `src/noise/affine.rs` was measured with.
use test_rng::{Random, XorShift64 as Rng};

const TOL: f64 = 1e-11;

/// A box of `D` inputs driven by `m` shared symbols (a surface-like input when
/// `m < D`): `x_k = c_k + sum_j a_kj e_j` with `sum_j |a_kj| = r_k`.
struct Input<const D: usize> {
    syms: Vec<Symbol>,
    c: [f64; D],
    a: Vec<[f64; D]>,
    x: [Affine; D],
}

impl<const D: usize> Input<D> {
    fn new(rng: &mut Rng, c: [f64; D], r: [f64; D], m: usize) -> Self {
        let syms: Vec<Symbol> = (0..m).map(|_| fresh_symbol()).collect();
        let mut a = vec![[0.0; D]; m];
        for k in 0..D {
            let w: Vec<f64> = (0..m).map(|_| rng.range(-1.0, 1.0)).collect();
            let s: f64 = w.iter().map(|v| v.abs()).sum::<f64>().max(1e-300);
            for j in 0..m {
                a[j][k] = w[j] / s * r[k];
            }
        }
        let x =
            core::array::from_fn(|k| Affine::from_terms(c[k], (0..m).map(|j| (syms[j], a[j][k]))));
        Input { syms, c, a, x }
    }
    fn point(&self, e: &[f64]) -> [f64; D] {
        core::array::from_fn(|k| {
            self.c[k]
                + (0..self.syms.len())
                    .map(|j| self.a[j][k] * e[j])
                    .sum::<f64>()
        })
    }
    /// `y` at the input symbols `e`, and the radius of its other symbols.
    fn eval(&self, y: &Affine, e: &[f64]) -> (f64, f64) {
        let mut v = y.center();
        let mut free = 0.0;
        for &(s, c) in y.terms() {
            match self.syms.iter().position(|t| *t == s) {
                Some(j) => v += c * e[j],
                None => free += c.abs(),
            }
        }
        (v, free)
    }
    /// Joint soundness: for every sampled input-symbol vector, the point value
    /// is within the free radius of the form's input-symbol part.
    fn check(&self, y: &Affine, f: impl Fn(&[f64; D]) -> f64, rng: &mut Rng, n: usize, what: &str) {
        self.check_tol(y, f, rng, n, what, TOL)
    }
    /// [`Input::check`] with a tolerance for the rounding of the sample points.
    fn check_tol(
        &self,
        y: &Affine,
        f: impl Fn(&[f64; D]) -> f64,
        rng: &mut Rng,
        n: usize,
        what: &str,
        tol: f64,
    ) {
        let m = self.syms.len();
        // Every vertex of the symbol box (up to 8 symbols), then random points.
        let vertices = if m <= 8 { 1usize << m } else { 0 };
        for s in 0..n + vertices {
            let e: Vec<f64> = if s < vertices {
                (0..m)
                    .map(|j| if (s >> j) & 1 == 1 { 1.0 } else { -1.0 })
                    .collect()
            } else {
                (0..m).map(|_| rng.range(-1.0, 1.0)).collect()
            };
            let p = self.point(&e);
            let v = f(&p);
            let (yv, free) = self.eval(y, &e);
            assert!(
                (v - yv).abs() <= free + tol,
                "{what}: c={:?} p={p:?} v={v} form={yv} free={free} y={y:?}",
                self.c
            );
            let b = y.bounds();
            assert!(b.lo() - tol <= v && v <= b.hi() + tol);
        }
    }
}

/// The boxes of [`class_box`]: classes 0 and 1 always inside a cell.
const IN_CELL: InCell = InCell {
    radius: 0.2,
    straddle: false,
};

fn soundness<const D: usize>(seed: u64, boxes: usize) {
    let mut rng = Rng::new(seed);
    let lats = [
        Lattice::<D>::PLAIN,
        Lattice::periodic([2.0; D]),
        Lattice::shifted([173; D]),
    ];
    for n in 0..boxes {
        let (c, r) = class_box::<D>(&mut rng, (n % 4) as u32, IN_CELL);
        let m = 1 + n % 3;
        let inp = Input::new(&mut rng, c, r, m);
        let lat = lats[n % 3];
        for method in [
            Method::Paper,
            Method::PaperJoin,
            Method::MeanValue,
            Method::CellJoin,
            Method::LocalJoin,
            Method::Best,
        ] {
            let y = snoise_affine(&inp.x, &lat, method);
            inp.check(
                &y,
                |p| f64::snoise_on(p, &lat),
                &mut rng,
                40,
                &format!("D={D} {method:?}"),
            );
        }
        let y = Affine::noise_on(&inp.x, &lat);
        inp.check(&y, |p| f64::noise_on(p, &lat), &mut rng, 20, "noise");
        let cn = Affine::cellnoise_on(&inp.x);
        inp.check(&cn, f64::cellnoise_on, &mut rng, 20, "cellnoise");
        let (_, g) = Affine::snoise_grad_on(&inp.x, &lat);
        for (k, gk) in g.iter().enumerate() {
            inp.check(
                gk,
                |p| f64::snoise_grad_on(p, &lat).1[k],
                &mut rng,
                10,
                "gradient",
            );
        }
    }
}

#[test]
fn sound_1d() {
    soundness::<1>(1, 1200);
}
#[test]
fn sound_2d() {
    soundness::<2>(2, 800);
}
#[test]
fn sound_3d() {
    soundness::<3>(3, 800);
}
#[test]
fn sound_4d() {
    soundness::<4>(4, 300);
}

#[test]
fn fade_affine_keeps_the_input_symbol() {
    let e = fresh_symbol();
    let t = Affine::from_terms(0.4, [(e, 0.05)]);
    let u = fade_affine(&t);
    assert!(u.terms().iter().any(|x| x.0 == e));
    // fade(t) - alpha t is nearly flat over a narrow range: small remainder.
    let free: f64 = u
        .terms()
        .iter()
        .filter(|x| x.0 != e)
        .map(|x| x.1.abs())
        .sum();
    assert!(free < 2.5e-3, "{u:?}"); // ~ fade'' w^2 / 16 = 1.8e-3
}

#[test]
fn vector_and_carriers_over_affine_are_sound() {
    let mut rng = Rng::new(77);
    for n in 0..300 {
        let (c, r) = class_box::<3>(&mut rng, (n % 4) as u32, IN_CELL);
        let inp = Input::new(&mut rng, c, r, 2);
        let v = Affine::vnoise3(&Vec3::new(
            inp.x[0].clone(),
            inp.x[1].clone(),
            inp.x[2].clone(),
        ));
        inp.check(
            &v.x,
            |p| f64::vnoise3(&Vec3::new(p[0], p[1], p[2])).x,
            &mut rng,
            20,
            "vx",
        );
        inp.check(
            &v.y,
            |p| f64::vnoise3(&Vec3::new(p[0], p[1], p[2])).y,
            &mut rng,
            20,
            "vy",
        );
        inp.check(
            &v.z,
            |p| f64::vnoise3(&Vec3::new(p[0], p[1], p[2])).z,
            &mut rng,
            20,
            "vz",
        );
        // Deriv<Affine>: each component is the noise at its own point.
        let shift = 0.01;
        let xs: [Deriv<Affine>; 3] = core::array::from_fn(|k| {
            Deriv::new(inp.x[k].clone(), inp.x[k].add_f32(shift), inp.x[k].clone())
        });
        let d = Deriv::<Affine>::snoise_on(&xs, &Lattice::PLAIN);
        inp.check(
            &d.fu,
            |p| {
                f64::snoise_on(
                    &[
                        p[0] + shift as f64,
                        p[1] + shift as f64,
                        p[2] + shift as f64,
                    ],
                    &Lattice::PLAIN,
                )
            },
            &mut rng,
            20,
            "deriv fu",
        );
        // The difference the divided difference is made of, jointly with the main
        // value (the mean-value form shares its symbols).
        let shifted = |p: &[f64; 3]| -> [f64; 3] { core::array::from_fn(|k| p[k] + shift as f64) };
        inp.check(
            &(d.fu.clone() - d.f.clone()),
            |p| f64::snoise_on(&shifted(p), &Lattice::PLAIN) - f64::snoise_on(p, &Lattice::PLAIN),
            &mut rng,
            20,
            "deriv fu - f",
        );
        // Grad<Affine> with x_k = u (du = 1, dv = 0) on every axis: du = sum of partials.
        let gs: [Grad<Affine>; 3] = core::array::from_fn(|k| {
            Grad::new(
                inp.x[k].clone(),
                Affine::constant(1.0),
                Affine::constant(0.0),
            )
        });
        let g = Grad::<Affine>::snoise_on(&gs, &Lattice::PLAIN);
        inp.check(
            &g.du,
            |p| f64::snoise_grad_on(p, &Lattice::PLAIN).1.iter().sum(),
            &mut rng,
            20,
            "grad du",
        );
        assert!(g.dv.bounds().width() < 1e-300);
    }
}

/// The measured comparison of the methods (printed; the table in the docs of
/// `src/noise/affine.rs` comes from `cargo test --release --test noise_affine
/// measure -- --nocapture`). Also asserts the claims made there.
#[test]
fn measure_methods() {
    let rows: [(&str, u32, f64, f64); 7] = [
        ("in one cell, r = 1/512", 0, 1.0 / 512.0, 1.0 / 512.0),
        ("in one cell, r = 0.05", 1, 0.05, 0.05),
        ("2 cells/axis, r = 1/512", 2, 1.0 / 512.0, 1.0 / 512.0),
        ("2 cells/axis, r = 0.05", 2, 0.05, 0.05),
        ("2 cells/axis, r = 0.25", 2, 0.25, 0.25),
        ("3-4 cells/axis, r = 1.2", 3, 1.2, 1.2),
        ("many cells, r = 4", 3, 4.0, 4.0),
    ];
    let mut rng = Rng::new(2024);
    println!("| box (3-D, 2 input symbols) | interval | paper (hull) | paper + join | mean-value | cell-join | local join | best |");
    println!("|---|---|---|---|---|---|---|---|");
    for (name, class, r0, r1) in rows {
        let mut acc = [0.0f64; 13];
        let n = 400;
        for _ in 0..n {
            let (mut c, _) = class_box::<3>(&mut rng, class, IN_CELL);
            if class == 2 {
                for ck in c.iter_mut() {
                    *ck = ck.round() + rng.range(-0.5, 0.5) * r0;
                }
            }
            let r = [rng.range(r0, r1); 3];
            let inp = Input::new(&mut rng, c, r, 2);
            let ivs: [Interval; 3] = core::array::from_fn(|k| inp.x[k].bounds());
            acc[0] += Interval::snoise_on(&ivs, &Lattice::PLAIN).width();
            for (j, m) in [
                Method::Paper,
                Method::PaperJoin,
                Method::MeanValue,
                Method::CellJoin,
                Method::LocalJoin,
                Method::Best,
            ]
            .iter()
            .enumerate()
            {
                let y = snoise_affine(&inp.x, &Lattice::PLAIN, *m);
                acc[1 + 2 * j] += 2.0 * y.radius();
                acc[2 + 2 * j] += 2.0 * uncorrelated_radius(&y, &inp.x);
            }
        }
        for a in acc.iter_mut() {
            *a /= n as f64;
        }
        println!(
            "| {name} | {:.2e} | {:.2e} / {:.2e} | {:.2e} / {:.2e} | {:.2e} / {:.2e} | {:.2e} / {:.2e} | {:.2e} / {:.2e} | {:.2e} / {:.2e} |",
            acc[0], acc[1], acc[2], acc[3], acc[4], acc[5], acc[6], acc[7], acc[8], acc[9], acc[10], acc[11], acc[12]
        );
        // Best never keeps more uncorrelated width than the paper's method
        // (up to the sampling of the boxes: 2 %).
        assert!(acc[12] <= acc[2] * 1.02 + 1e-15, "{name}: {acc:?}");
        assert!(acc[12] <= acc[4] * 1.02 + 1e-15, "{name}: {acc:?}");
        if class == 2 && r0 < 0.1 {
            // Across a border the cross-cell forms keep the correlation.
            assert!(
                acc[12] < 0.5 * acc[2] && acc[12] < 0.5 * acc[4],
                "{name}: {acc:?}"
            );
        }
    }
}

/// The affine noise gradient (cell polynomials' gradients with affine
/// operations) against the interval gradient: total and free widths.
#[test]
fn affine_gradient_keeps_correlation() {
    let mut rng = Rng::new(99);
    for (class, r) in [(0u32, 1.0 / 512.0), (2, 1.0 / 512.0), (1, 0.05)] {
        let (mut w_aff, mut f_aff, mut w_iv) = (0.0, 0.0, 0.0);
        for _ in 0..200 {
            let (mut c, _) = class_box::<3>(&mut rng, class, IN_CELL);
            if class == 2 {
                for ck in c.iter_mut() {
                    *ck = ck.round() + rng.range(-0.5, 0.5) * r;
                }
            }
            let inp = Input::new(&mut rng, c, [r; 3], 2);
            let (_, g) = Affine::snoise_grad_on(&inp.x, &Lattice::PLAIN);
            let ivs: [Interval; 3] = core::array::from_fn(|k| inp.x[k].bounds());
            let (_, gi) = Interval::snoise_grad_on(&ivs, &Lattice::PLAIN);
            for k in 0..3 {
                w_aff += 2.0 * g[k].radius();
                f_aff += 2.0 * uncorrelated_radius(&g[k], &inp.x);
                w_iv += gi[k].width();
            }
        }
        println!("gradient, class {class}, r = {r}: affine width {w_aff:.3e} free {f_aff:.3e}, interval width {w_iv:.3e}");
        assert!(f_aff <= w_iv * 1.0001, "class {class}");
        // Inside a cell at texel size the affine gradient keeps most of its
        // width correlated. (Next to a border the gradient is nearly constant,
        // fade'' = 0 there, and both are already tight.)
        if class == 0 {
            assert!(f_aff < 0.1 * w_iv, "class {class}: {f_aff} vs {w_iv}");
        }
    }
}

/// The effect on the paper's worst case: `eroded`'s displacement magnitude
/// `sum_{6 octaves} 4 |0.5 - noise(W size)| / size` (`= 2 |snoise| / size`)
/// and its divided difference `(m(u + du) - m(u)) / du` over texels of a
/// 512 x 512 texture on the unit sphere, with the noise of every octave by
/// the paper's method and by `Best`. Prints the median widths.
#[test]
fn eroded_magnitude_and_its_derivative() {
    fn magnitude(w: &[Affine; 3], method: Method) -> Affine {
        let mut m = Affine::constant(0.0);
        let mut size = 4.0f32;
        for _ in 0..6 {
            let q: [Affine; 3] = core::array::from_fn(|k| w[k].mul_f32(size));
            let n = snoise_affine(&q, &Lattice::PLAIN, method).abs();
            m += n.mul_f32(2.0 / size);
            size *= 2.0;
        }
        m
    }
    let sphere = |u: &Affine, v: &Affine| -> [Affine; 3] {
        let (th, ph) = (
            u.mul_f32(std::f32::consts::TAU),
            v.mul_f32(std::f32::consts::PI),
        );
        let s = ph.sin();
        [s.clone() * th.cos(), s * th.sin(), ph.cos()]
    };
    let mut rng = Rng::new(512);
    for res in [512.0f64, 2048.0] {
        let du = 1.0 / res;
        let mut rows: Vec<[f64; 4]> = Vec::new();
        for _ in 0..150 {
            let (u0, v0) = (
                (rng.range(0.0, 511.0)).floor() * du,
                (rng.range(40.0, 471.0)).floor() * du,
            );
            let mut r = [0.0; 4];
            for (j, method) in [Method::Paper, Method::Best].iter().enumerate() {
                // One pair of symbols per texel, shared by the three evaluations.
                let (eu, ev) = (fresh_symbol(), fresh_symbol());
                let u = Affine::from_terms(u0 + du / 2.0, [(eu, du / 2.0)]);
                let v = Affine::from_terms(v0 + du / 2.0, [(ev, du / 2.0)]);
                let m = magnitude(&sphere(&u, &v), *method);
                let mu = magnitude(&sphere(&u.add_f32(du as f32), &v), *method);
                let d = (mu - m.clone()).mul_f32(res as f32);
                r[2 * j] = m.bounds().width();
                r[2 * j + 1] = d.bounds().width();
            }
            rows.push(r);
        }
        let median = |k: usize| {
            let mut v: Vec<f64> = rows.iter().map(|r| r[k]).collect();
            v.sort_by(|a, b| a.partial_cmp(b).unwrap());
            v[v.len() / 2]
        };
        let (mp, dp, mb, db) = (median(0), median(1), median(2), median(3));
        let mean = |k: usize| rows.iter().map(|r| r[k]).sum::<f64>() / rows.len() as f64;
        println!(
        "eroded at {res}^2, mean widths: magnitude paper {:.3e} best {:.3e}; Du(magnitude) paper {:.3e} best {:.3e}",
        mean(0), mean(2), mean(1), mean(3)
    );
        println!("eroded at {res}^2, median widths: magnitude paper {mp:.3e} best {mb:.3e}; Du(magnitude) paper {dp:.3e} best {db:.3e}");
        assert!(mb <= mp * 1.0001 && db < dp, "{mp} {mb} {dp} {db}");
    }
}

/// Stress: far from the origin (1e3 to 1e12), tiny and huge widths, and
/// inputs with more symbols than the term cap (condensation).
#[test]
fn stress_magnitudes_widths_and_many_symbols() {
    let mut rng = Rng::new(4242);
    for n in 0..300 {
        let scale = [1e3, 1e6, 1e9, 1e12, -1e7][n % 5];
        let c: [f64; 3] = core::array::from_fn(|_| scale + rng.range(-50.0, 50.0));
        let r = [1e-12, 1e-6, 1e-3, 0.3, 30.0][(n / 5) % 5];
        let m = [1, 3, 24][n % 3];
        let inp = Input::new(&mut rng, c, [r; 3], m);
        // A sample point `c + a e` computed in f64 is off by a few ulps of
        // |c|, and the noise slope is below 10: that is the sampling's own
        // precision far from the origin.
        let tol = TOL + scale.abs() * 1e-14;
        let y = Affine::snoise_on(&inp.x, &Lattice::PLAIN);
        inp.check_tol(
            &y,
            |p| f64::snoise_on(p, &Lattice::PLAIN),
            &mut rng,
            30,
            "stress",
            tol,
        );
        let ivs: [Interval; 3] = core::array::from_fn(|k| inp.x[k].bounds());
        let e = Interval::snoise_on(&ivs, &Lattice::PLAIN);
        for _ in 0..30 {
            let e_in: Vec<f64> = (0..m).map(|_| rng.range(-1.0, 1.0)).collect();
            let v = f64::snoise_on(&inp.point(&e_in), &Lattice::PLAIN);
            assert!(e.lo() - tol <= v && v <= e.hi() + tol, "{e:?} {v}");
        }
    }
}

/// The effect on `bluemarble`'s turbulence `sum scale * noise(PP / scale)`
/// (`scale = 1, 1/2, ..., 1/64`; `noise = 0.5 + 0.5 snoise`) over texels of a
/// 512 x 512 texture on the unit sphere scaled by 4: median widths of the sum
/// with every octave's noise by the paper's method and by `Best`.
#[test]
fn bluemarble_turbulence_width() {
    fn turb(pp: &[Affine; 3], method: Method) -> Affine {
        let mut t = Affine::constant(0.0);
        let mut scale = 1.0f32;
        for _ in 0..7 {
            let q: [Affine; 3] = core::array::from_fn(|k| pp[k].mul_f32(1.0 / scale));
            let n = snoise_affine(&q, &Lattice::PLAIN, method)
                .mul_f32(0.5)
                .add_f32(0.5);
            t += n.mul_f32(scale);
            scale *= 0.5;
        }
        t
    }
    let mut rng = Rng::new(777);
    let du = 1.0 / 512.0;
    let (mut wp, mut wb) = (Vec::new(), Vec::new());
    for _ in 0..150 {
        let (u0, v0) = (
            rng.range(0.0, 511.0).floor() * du,
            rng.range(40.0, 471.0).floor() * du,
        );
        for (j, method) in [Method::Paper, Method::Best].iter().enumerate() {
            let u = Affine::from_range(u0, u0 + du);
            let v = Affine::from_range(v0, v0 + du);
            let (th, ph) = (
                u.mul_f32(std::f32::consts::TAU),
                v.mul_f32(std::f32::consts::PI),
            );
            let s = ph.sin();
            let pp = [
                (s.clone() * th.cos()).mul_f32(4.0),
                (s * th.sin()).mul_f32(4.0),
                ph.cos().mul_f32(4.0),
            ];
            let w = turb(&pp, *method).bounds().width();
            if j == 0 {
                wp.push(w)
            } else {
                wb.push(w)
            }
        }
    }
    wp.sort_by(|a, b| a.partial_cmp(b).unwrap());
    wb.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let (mp, mb) = (wp[wp.len() / 2], wb[wb.len() / 2]);
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let p90 = |v: &[f64]| v[v.len() * 9 / 10];
    println!(
        "bluemarble turbulence at 512^2, width: median paper {mp:.3e} best {mb:.3e}; mean paper {:.3e} best {:.3e}; 90th pct paper {:.3e} best {:.3e}",
        mean(&wp), mean(&wb), p90(&wp), p90(&wb)
    );
    assert!(mb <= mp);
}
