//! Interval noise: soundness over random boxes spanning 0, 1, 2 and many
//! lattice cells per axis (1-D to 4-D, vector, periodic and cell noise), the
//! gradient enclosure, and the derivative carriers over intervals.

use affine_core::{Deriv, Grad, Interval, Vec3};
use shaders_stdlib::noise::{Lattice, Noise, NoiseGradient};

// xorshift64, the sequence these tests have always drawn (the same seeds, the same boxes).
use test_rng::{Random, XorShift64};

/// f64 samples carry their own rounding (~1e-16); the enclosures are of the
/// exact real noise.
const TOL: f64 = 1e-12;

/// One axis of a random box: `kind` 0 = a point, 1 = inside one cell,
/// 2 = across one border, 3 = many cells.
fn axis(rng: &mut XorShift64, kind: u32) -> (f64, f64) {
    let i = rng.range(-60.0, 60.0).floor();
    match kind {
        0 => {
            let x = i + rng.next_f64();
            (x, x)
        }
        1 => {
            let a = rng.next_f64();
            let b = a + (1.0 - a) * rng.next_f64().powi(2);
            (i + a, i + b)
        }
        2 => (i + rng.range(0.05, 0.999), i + 1.0 + rng.range(0.001, 0.95)),
        _ => {
            let a = i + rng.next_f64();
            (a, a + rng.range(1.1, 5.0))
        }
    }
}

fn random_box<const D: usize>(rng: &mut XorShift64, kind: Option<u32>) -> [(f64, f64); D] {
    core::array::from_fn(|_| {
        let k = kind.unwrap_or_else(|| (rng.next_f64() * 4.0) as u32);
        // Mostly narrow boxes on "point" and "one cell" so the mean-value path runs.
        if k == 1 && rng.next_f64() < 0.5 {
            let i = rng.range(-60.0, 60.0).floor();
            let a = rng.range(0.0, 0.99);
            return (i + a, i + a + rng.range(0.0, 0.01));
        }
        axis(rng, k)
    })
}

/// Points inside the box: the corners, a grid, and random points.
fn samples<const D: usize>(b: &[(f64, f64); D], rng: &mut XorShift64, n: usize) -> Vec<[f64; D]> {
    let mut out = Vec::new();
    for c in 0..(1usize << D) {
        out.push(core::array::from_fn(|k| {
            if (c >> k) & 1 == 1 {
                b[k].1
            } else {
                b[k].0
            }
        }));
    }
    let g: usize = if D <= 2 {
        17
    } else if D == 3 {
        7
    } else {
        4
    };
    let total = g.pow(D as u32);
    for idx in 0..total {
        let mut r = idx;
        out.push(core::array::from_fn(|k| {
            let j = r % g;
            r /= g;
            b[k].0 + (b[k].1 - b[k].0) * j as f64 / (g - 1) as f64
        }));
    }
    for _ in 0..n {
        out.push(core::array::from_fn(|k| {
            b[k].0 + (b[k].1 - b[k].0) * rng.next_f64()
        }));
    }
    out
}

fn iv<const D: usize>(b: &[(f64, f64); D]) -> [Interval; D] {
    core::array::from_fn(|k| Interval::new(b[k].0, b[k].1))
}

fn check_sound<const D: usize>(seed: u64, boxes: usize) {
    let mut rng = XorShift64::new(seed);
    let lattices = [
        Lattice::<D>::PLAIN,
        Lattice::shifted([89; D]),
        Lattice::periodic([3.0; D]),
    ];
    for n in 0..boxes {
        let kind = if n < boxes / 2 {
            Some((n % 4) as u32)
        } else {
            None
        };
        let b = random_box::<D>(&mut rng, kind);
        let lat = lattices[n % 3];
        let e = Interval::snoise_on(&iv(&b), &lat);
        let en = Interval::noise_on(&iv(&b), &lat);
        let (_, ge) = Interval::snoise_grad_on(&iv(&b), &lat);
        let c = Interval::cellnoise_on(&iv(&b));
        assert!(e.lo() >= -1.0 && e.hi() <= 1.0);
        for p in samples(&b, &mut rng, 60) {
            let v = f64::snoise_on(&p, &lat);
            assert!(
                e.lo() - TOL <= v && v <= e.hi() + TOL,
                "D={D} box={b:?} lat={lat:?} p={p:?} v={v} e={e:?}"
            );
            let vn = f64::noise_on(&p, &lat);
            assert!(en.lo() - TOL <= vn && vn <= en.hi() + TOL);
            let (_, g) = f64::snoise_grad_on(&p, &lat);
            for k in 0..D {
                assert!(
                    ge[k].lo() - 1e-9 <= g[k] && g[k] <= ge[k].hi() + 1e-9,
                    "grad k={k} box={b:?} p={p:?}"
                );
            }
            let cv = f64::cellnoise_on(&p);
            assert!(c.contains(cv), "cell box={b:?} p={p:?} {cv} {c:?}");
        }
    }
}

#[test]
fn sound_1d() {
    check_sound::<1>(1, 3000);
}
#[test]
fn sound_2d() {
    check_sound::<2>(2, 2000);
}
#[test]
fn sound_3d() {
    check_sound::<3>(3, 1500);
}
#[test]
fn sound_4d() {
    check_sound::<4>(4, 600);
}

#[test]
fn point_intervals_are_tight_and_wide_boxes_get_the_full_range() {
    let mut rng = XorShift64::new(31);
    for _ in 0..2000 {
        let p = Vec3::new(
            rng.range(-9.0, 9.0),
            rng.range(-9.0, 9.0),
            rng.range(-9.0, 9.0),
        );
        let e = Interval::snoise3(&p.map(|x| Interval::point(*x)));
        let v = f64::snoise3(&p);
        assert!(
            e.width() < 1e-13 && e.lo() - TOL <= v && v <= e.hi() + TOL,
            "{e:?}"
        );
    }
    let wide = Vec3::new(
        Interval::new(0.0, 100.0),
        Interval::new(0.0, 100.0),
        Interval::new(0.0, 0.5),
    );
    let e = Interval::snoise3(&wide);
    assert_eq!((e.lo(), e.hi()), (-1.0, 1.0));
    let ent = Interval::snoise1(&Interval::entire());
    assert_eq!((ent.lo(), ent.hi()), (-1.0, 1.0));
    // Narrow boxes: width shrinks linearly with the box (no plateau).
    let c = Vec3::new(0.37, 4.61, -2.2);
    let w = |h: f64| Interval::snoise3(&c.map(|x| Interval::new(x - h, x + h))).width();
    assert!(w(1e-4) < 0.2 * w(1e-3) && w(1e-3) < 0.2 * w(1e-2));
}

#[test]
fn vector_noise_over_boxes_is_sound() {
    let mut rng = XorShift64::new(37);
    for n in 0..800 {
        let b = random_box::<3>(&mut rng, Some((n % 4) as u32));
        let e = Interval::vnoise3(&Vec3::new(
            Interval::new(b[0].0, b[0].1),
            Interval::new(b[1].0, b[1].1),
            Interval::new(b[2].0, b[2].1),
        ));
        for p in samples(&b, &mut rng, 30) {
            let v = f64::vnoise3(&Vec3::new(p[0], p[1], p[2]));
            for (ei, vi) in [(e.x, v.x), (e.y, v.y), (e.z, v.z)] {
                assert!(ei.lo() - TOL <= vi && vi <= ei.hi() + TOL);
            }
        }
    }
}

#[test]
fn derivative_carriers_over_intervals_are_sound() {
    let mut rng = XorShift64::new(41);
    for _ in 0..400 {
        let (u0, v0) = (rng.range(-3.0, 3.0), rng.range(-3.0, 3.0));
        let (hu, hv) = (rng.range(0.0, 0.05), rng.range(0.0, 0.05));
        let pt = |u: f64, v: f64| [3.0 * u + v, u * v, 2.0 * v - u];
        let u = Interval::new(u0, u0 + hu);
        let v = Interval::new(v0, v0 + hv);
        let gu = Grad::variable_u(u);
        let gv = Grad::variable_v(v);
        let three = Interval::point(3.0);
        let two = Interval::point(2.0);
        let pg = Vec3::new(
            gu * Grad::constant(three) + gv,
            gu * gv,
            gv * Grad::constant(two) - gu,
        );
        let ng = Grad::<Interval>::snoise3(&pg);
        let (du, dv) = (0.01, 0.02);
        let ui = |d: f64| Interval::new(u0 + d, u0 + hu + d);
        let vi = |d: f64| Interval::new(v0 + d, v0 + hv + d);
        let comp = |uu: Interval, vv: Interval| Vec3::new(three * uu + vv, uu * vv, two * vv - uu);
        let pd = {
            let a = comp(ui(0.0), vi(0.0));
            let b = comp(ui(du), vi(0.0));
            let c = comp(ui(0.0), vi(dv));
            Vec3::new(
                Deriv::new(a.x, b.x, c.x),
                Deriv::new(a.y, b.y, c.y),
                Deriv::new(a.z, b.z, c.z),
            )
        };
        let nd = Deriv::<Interval>::snoise3(&pd);
        for _ in 0..40 {
            let (uu, vv) = (u0 + hu * rng.next_f64(), v0 + hv * rng.next_f64());
            let p = pt(uu, vv);
            let val = f64::snoise_on(&p, &Lattice::PLAIN);
            assert!(ng.f.lo() - TOL <= val && val <= ng.f.hi() + TOL);
            let (_, g) = f64::snoise_grad_on(&p, &Lattice::PLAIN);
            let exact_du = g[0] * 3.0 + g[1] * vv - g[2];
            let exact_dv = g[0] + g[1] * uu + g[2] * 2.0;
            assert!(ng.du.lo() - 1e-9 <= exact_du && exact_du <= ng.du.hi() + 1e-9);
            assert!(ng.dv.lo() - 1e-9 <= exact_dv && exact_dv <= ng.dv.hi() + 1e-9);
            let fu = f64::snoise_on(&pt(uu + du, vv), &Lattice::PLAIN);
            let fv = f64::snoise_on(&pt(uu, vv + dv), &Lattice::PLAIN);
            assert!(nd.f.lo() - TOL <= val && val <= nd.f.hi() + TOL);
            assert!(nd.fu.lo() - TOL <= fu && fu <= nd.fu.hi() + TOL);
            assert!(nd.fv.lo() - TOL <= fv && fv <= nd.fv.hi() + TOL);
        }
    }
}
