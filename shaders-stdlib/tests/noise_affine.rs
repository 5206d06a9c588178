//! Affine noise: joint soundness over random boxes spanning 0, 1, 2 and many
//! cell borders (1-D to 4-D, vector, periodic, cell noise, Grad/Deriv), for
//! the paper's method, the cross-cell mean-value form and the per-case choice;
//! and the measurement of their widths (the table in `src/noise/affine.rs`).

use affine_core::affine::{fresh_symbol, Affine, Symbol};
use affine_core::{Deriv, Grad, Interval, Scalar, Vec3};
use shaders_stdlib::noise::affine::{fade_affine, snoise_affine, uncorrelated_radius, Method};
use shaders_stdlib::noise::{Lattice, Noise, NoiseGradient};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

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
        let x = core::array::from_fn(|k| Affine::from_terms(c[k], (0..m).map(|j| (syms[j], a[j][k]))));
        Input { syms, c, a, x }
    }
    fn point(&self, e: &[f64]) -> [f64; D] {
        core::array::from_fn(|k| self.c[k] + (0..self.syms.len()).map(|j| self.a[j][k] * e[j]).sum::<f64>())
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
        let m = self.syms.len();
        for s in 0..n + (1 << m) {
            let e: Vec<f64> = if s < (1 << m) {
                (0..m).map(|j| if (s >> j) & 1 == 1 { 1.0 } else { -1.0 }).collect()
            } else {
                (0..m).map(|_| rng.range(-1.0, 1.0)).collect()
            };
            let p = self.point(&e);
            let v = f(&p);
            let (yv, free) = self.eval(y, &e);
            assert!((v - yv).abs() <= free + TOL, "{what}: c={:?} p={p:?} v={v} form={yv} free={free} y={y:?}", self.c);
            let b = y.bounds();
            assert!(b.lo() - TOL <= v && v <= b.hi() + TOL);
        }
    }
}

/// Box classes: borders crossed per axis 0 (inside a cell), 1, or many.
fn class_box<const D: usize>(rng: &mut Rng, class: u32) -> ([f64; D], [f64; D]) {
    let mut c = [0.0; D];
    let mut r = [0.0; D];
    for k in 0..D {
        let i = rng.range(-40.0, 40.0).floor();
        let rk = match class {
            0 => rng.range(0.0, 0.01),
            1 => rng.range(0.0, 0.2),
            2 => rng.range(0.01, 0.3),
            _ => rng.range(0.6, 3.0),
        };
        c[k] = match class {
            0 | 1 => i + rng.range(rk, 1.0 - rk).max(0.0).min(1.0),
            2 => i + rng.range(-0.8 * rk, 0.8 * rk),
            _ => i + rng.next(),
        };
        r[k] = rk;
    }
    (c, r)
}

fn soundness<const D: usize>(seed: u64, boxes: usize) {
    let mut rng = Rng(seed);
    let lats = [Lattice::<D>::PLAIN, Lattice::periodic([2.0; D]), Lattice::shifted([173; D])];
    for n in 0..boxes {
        let (c, r) = class_box::<D>(&mut rng, (n % 4) as u32);
        let m = 1 + n % 3;
        let inp = Input::new(&mut rng, c, r, m);
        let lat = lats[n % 3];
        for method in [Method::Paper, Method::MeanValue, Method::CellJoin, Method::Best] {
            let y = snoise_affine(&inp.x, &lat, method);
            inp.check(&y, |p| f64::snoise_on(p, &lat), &mut rng, 40, &format!("D={D} {method:?}"));
        }
        let y = Affine::noise_on(&inp.x, &lat);
        inp.check(&y, |p| f64::noise_on(p, &lat), &mut rng, 20, "noise");
        let cn = Affine::cellnoise_on(&inp.x);
        inp.check(&cn, |p| f64::cellnoise_on(p), &mut rng, 20, "cellnoise");
        let (_, g) = Affine::snoise_grad_on(&inp.x, &lat);
        for k in 0..D {
            inp.check(&g[k], |p| f64::snoise_grad_on(p, &lat).1[k], &mut rng, 10, "gradient");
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
    let free: f64 = u.terms().iter().filter(|x| x.0 != e).map(|x| x.1.abs()).sum();
    assert!(free < 2.5e-3, "{u:?}"); // ~ fade'' w^2 / 16 = 1.8e-3
}

#[test]
fn vector_and_carriers_over_affine_are_sound() {
    let mut rng = Rng(77);
    for n in 0..300 {
        let (c, r) = class_box::<3>(&mut rng, (n % 4) as u32);
        let inp = Input::new(&mut rng, c, r, 2);
        let v = Affine::vnoise3(&Vec3::new(inp.x[0].clone(), inp.x[1].clone(), inp.x[2].clone()));
        inp.check(&v.x, |p| f64::vnoise3(&Vec3::new(p[0], p[1], p[2])).x, &mut rng, 20, "vx");
        inp.check(&v.y, |p| f64::vnoise3(&Vec3::new(p[0], p[1], p[2])).y, &mut rng, 20, "vy");
        inp.check(&v.z, |p| f64::vnoise3(&Vec3::new(p[0], p[1], p[2])).z, &mut rng, 20, "vz");
        // Deriv<Affine>: each component is the noise at its own point.
        let shift = 0.01;
        let xs: [Deriv<Affine>; 3] =
            core::array::from_fn(|k| Deriv::new(inp.x[k].clone(), inp.x[k].add_f32(shift), inp.x[k].clone()));
        let d = Deriv::<Affine>::snoise_on(&xs, &Lattice::PLAIN);
        inp.check(&d.fu, |p| f64::snoise_on(&[p[0] + shift as f64, p[1] + shift as f64, p[2] + shift as f64], &Lattice::PLAIN), &mut rng, 20, "deriv fu");
        // Grad<Affine> with x_k = u (du = 1, dv = 0) on every axis: du = sum of partials.
        let gs: [Grad<Affine>; 3] = core::array::from_fn(|k| Grad::new(inp.x[k].clone(), Affine::constant(1.0), Affine::constant(0.0)));
        let g = Grad::<Affine>::snoise_on(&gs, &Lattice::PLAIN);
        inp.check(&g.du, |p| f64::snoise_grad_on(p, &Lattice::PLAIN).1.iter().sum(), &mut rng, 20, "grad du");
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
    let mut rng = Rng(2024);
    println!("| box (3-D, 2 input symbols) | interval | paper | mean-value | cell-join | best |");
    println!("|---|---|---|---|---|---|");
    for (name, class, r0, r1) in rows {
        let mut acc = [0.0f64; 9];
        let n = 400;
        for _ in 0..n {
            let (mut c, _) = class_box::<3>(&mut rng, class);
            if class == 2 {
                for ck in c.iter_mut() {
                    *ck = ck.round() + rng.range(-0.5, 0.5) * r0;
                }
            }
            let r = [rng.range(r0, r1); 3];
            let inp = Input::new(&mut rng, c, r, 2);
            let ivs: [Interval; 3] = core::array::from_fn(|k| inp.x[k].bounds());
            acc[0] += Interval::snoise_on(&ivs, &Lattice::PLAIN).width();
            for (j, m) in [Method::Paper, Method::MeanValue, Method::CellJoin, Method::Best].iter().enumerate() {
                let y = snoise_affine(&inp.x, &Lattice::PLAIN, *m);
                acc[1 + 2 * j] += 2.0 * y.radius();
                acc[2 + 2 * j] += 2.0 * uncorrelated_radius(&y, &inp.x);
            }
        }
        for a in acc.iter_mut() {
            *a /= n as f64;
        }
        println!(
            "| {name} | {:.2e} | {:.2e} / {:.2e} | {:.2e} / {:.2e} | {:.2e} / {:.2e} | {:.2e} / {:.2e} |",
            acc[0], acc[1], acc[2], acc[3], acc[4], acc[5], acc[6], acc[7], acc[8]
        );
        // Best never keeps more uncorrelated width than the paper's method
        // (up to the sampling of the boxes: 2 %).
        assert!(acc[8] <= acc[2] * 1.02 + 1e-15, "{name}: {acc:?}");
        if class == 2 && r0 < 0.1 {
            // Across a border the cross-cell forms keep the correlation.
            assert!(acc[8] < 0.5 * acc[2], "{name}: {acc:?}");
        }
    }
}
