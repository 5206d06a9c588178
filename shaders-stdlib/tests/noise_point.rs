//! Point noise: the proved bound, the ranges, continuity, periodicity, cell
//! noise, vector channels, fractal sums, f32/f64 agreement, and derivatives.

use affine_core::{Deriv, Grad, Scalar, Vec3};
use shaders_stdlib::noise::bound::{RAW_BOUND, RAW_GRAD_BOUND};
use shaders_stdlib::noise::fractal::{amplitude_sum, fbm3, turbulence3};
use shaders_stdlib::noise::perlin::{raw_grad_point, raw_point};
use shaders_stdlib::noise::{Lattice, Noise, NoiseGradient};

// xorshift64, the sequence these tests have always drawn (the same seeds, the same boxes).
use test_rng::{Random, XorShift64};

/// Sample the raw noise of dimension D densely: a fine grid over the first
/// `cells` lattice cells (all hash configurations recur within 256) plus
/// random points; returns max |n|.
fn sampled_max<const D: usize>(n: usize, rng: &mut XorShift64) -> f64 {
    let mut m = 0.0f64;
    for _ in 0..n {
        let p: [f64; D] = core::array::from_fn(|_| rng.range(-300.0, 300.0));
        let v = raw_point(&p, &Lattice::PLAIN);
        assert!(v.abs() <= RAW_BOUND[D - 1], "D={D} p={p:?} n={v}");
        m = m.max(v.abs());
    }
    m
}

#[test]
fn the_proved_bound_holds_and_is_nearly_reached() {
    let mut rng = XorShift64::new(0x9E3779B97F4A7C15);
    // 1-D: a dense grid over all 256 cells.
    let mut m1 = 0.0f64;
    for i in 0..256 * 200 {
        let x = i as f64 / 200.0;
        let v = raw_point(&[x], &Lattice::PLAIN);
        assert!(v.abs() <= RAW_BOUND[0]);
        m1 = m1.max(v.abs());
    }
    let m2 = sampled_max::<2>(400_000, &mut rng);
    let m3 = sampled_max::<3>(400_000, &mut rng);
    let m4 = sampled_max::<4>(400_000, &mut rng);
    // Near the worst configuration of the 3-D bound: the maximiser of F_3 is
    // (0.355, 0.481, 0.5) up to symmetry; try it in every cell of a slab.
    let mut m3b = m3;
    for cx in 0..64 {
        for cy in 0..64 {
            for cz in 0..4 {
                for &(a, b, c) in &[
                    (0.355, 0.481, 0.5),
                    (0.481, 0.355, 0.5),
                    (0.5, 0.481, 0.355),
                    (0.645, 0.519, 0.5),
                ] {
                    let v = raw_point(
                        &[cx as f64 + a, cy as f64 + b, cz as f64 + c],
                        &Lattice::PLAIN,
                    );
                    assert!(v.abs() <= RAW_BOUND[2]);
                    m3b = m3b.max(v.abs());
                }
            }
        }
    }
    // 4-D: the maximiser of F_4, (0.356, 0.482, 0.492, 0.5), permuted and
    // reflected, in every cell of a 16^4 block.
    let mut m4b = m4;
    let base = [0.356, 0.482, 0.492, 0.5];
    for cell in 0..16u32.pow(4) {
        let c = [cell % 16, (cell / 16) % 16, (cell / 256) % 16, cell / 4096];
        for perm in 0..24u32 {
            let mut idx = vec![0usize, 1, 2, 3];
            let mut q = perm;
            let mut t = [0.0; 4];
            for k in 0..4 {
                let j = (q % (4 - k as u32)) as usize;
                q /= 4 - k as u32;
                let a = base[idx.remove(j)];
                t[k] = c[k] as f64
                    + if (perm + cell) & (1 << k) != 0 {
                        1.0 - a
                    } else {
                        a
                    };
            }
            let v = raw_point(&t, &Lattice::PLAIN);
            assert!(v.abs() <= RAW_BOUND[3]);
            m4b = m4b.max(v.abs());
        }
    }
    let frac = [
        m1 / RAW_BOUND[0],
        m2 / RAW_BOUND[1],
        m3b / RAW_BOUND[2],
        m4b / RAW_BOUND[3],
    ];
    println!("sampled max / proved bound: {frac:?}");
    assert!(frac[0] > 0.99, "{frac:?}");
    assert!(frac[1] > 0.85, "{frac:?}");
    assert!(frac[2] > 0.85, "{frac:?}");
    // In 4-D the assignment-free bound needs 16 specific gradients out of 32
    // at once; no cell of the 256-permutation lattice comes close (sampled
    // max ~1.08), so only about 70 % of the proved bound is reached.
    assert!(frac[3] > 0.68, "{frac:?}");
}

#[test]
fn ranges_hold_on_f32_and_f64() {
    let mut rng = XorShift64::new(7);
    for _ in 0..100_000 {
        let p = Vec3::new(
            rng.range(-50.0, 50.0),
            rng.range(-50.0, 50.0),
            rng.range(-50.0, 50.0),
        );
        let w = rng.range(-50.0, 50.0);
        let pf = p.map(|x| *x as f32);
        for v in [
            f64::noise1(&p.x),
            f64::noise2(&p.x, &p.y),
            f64::noise3(&p),
            f64::noise4(&p, &w),
        ] {
            assert!((0.0..=1.0).contains(&v));
        }
        for v in [
            f64::snoise1(&p.x),
            f64::snoise2(&p.x, &p.y),
            f64::snoise3(&p),
            f64::snoise4(&p, &w),
        ] {
            assert!((-1.0..=1.0).contains(&v));
        }
        for v in [
            f32::noise1(&pf.x),
            f32::noise3(&pf),
            f32::noise4(&pf, &(w as f32)),
        ] {
            assert!((0.0..=1.0).contains(&v));
        }
        let c = f64::cellnoise3(&p);
        assert!((0.0..1.0).contains(&c));
        let vn = f64::vnoise3(&p);
        for v in [vn.x, vn.y, vn.z] {
            assert!((0.0..=1.0).contains(&v));
        }
    }
}

#[test]
fn f32_matches_f64() {
    let mut rng = XorShift64::new(11);
    for _ in 0..20_000 {
        let p = Vec3::new(
            rng.range(-20.0, 20.0) as f32,
            rng.range(-20.0, 20.0) as f32,
            rng.range(-20.0, 20.0) as f32,
        );
        let a = f32::snoise3(&p) as f64;
        let b = f64::snoise3(&p.map(|x| *x as f64));
        assert!((a - b).abs() < 2e-5, "{p:?}: {a} vs {b}");
    }
}

#[test]
fn zero_at_lattice_points_and_continuous_across_borders() {
    for i in -5..5 {
        for j in -5..5 {
            assert_eq!(raw_point(&[i as f64, j as f64, 3.0], &Lattice::PLAIN), 0.0);
        }
    }
    // Across a border x = k the values on both sides agree to O(eps), and so do
    // the gradients (the quintic fade makes the noise C2).
    let mut rng = XorShift64::new(3);
    for _ in 0..5000 {
        let k = (rng.range(-40.0, 40.0)).floor();
        let (y, z, w) = (
            rng.range(-9.0, 9.0),
            rng.range(-9.0, 9.0),
            rng.range(-9.0, 9.0),
        );
        let h = 1e-9;
        let a = raw_point(&[k - h, y, z, w], &Lattice::PLAIN);
        let b = raw_point(&[k + h, y, z, w], &Lattice::PLAIN);
        assert!((a - b).abs() < 2.0 * h * RAW_GRAD_BOUND[3] + 1e-12);
        let (_, ga) = raw_grad_point(&[y, k - h, z], &Lattice::PLAIN);
        let (_, gb) = raw_grad_point(&[y, k + h, z], &Lattice::PLAIN);
        for d in 0..3 {
            assert!((ga[d] - gb[d]).abs() < 1e-6, "{ga:?} {gb:?}");
        }
        let a1 = raw_point(&[k - h], &Lattice::PLAIN);
        let b1 = raw_point(&[k + h], &Lattice::PLAIN);
        assert!((a1 - b1).abs() < 1e-8);
    }
}

#[test]
fn pnoise_is_periodic() {
    let mut rng = XorShift64::new(5);
    for _ in 0..5000 {
        let p = Vec3::new(
            rng.range(-10.0, 10.0),
            rng.range(-10.0, 10.0),
            rng.range(-10.0, 10.0),
        );
        let per = [3.0f32, 5.0, 7.0];
        let a = f64::pnoise3(&p, per);
        let q = Vec3::new(p.x + 3.0, p.y - 10.0, p.z + 7.0);
        let b = f64::pnoise3(&q, per);
        assert!((a - b).abs() < 1e-9, "{a} {b}");
        let a1 = f64::pnoise1(&p.x, 4.0);
        assert!((a1 - f64::pnoise1(&(p.x + 8.0), 4.0)).abs() < 1e-9);
        let a4 = f64::pnoise4(&p, &p.y, [2.0, 2.0, 3.0, 6.0]);
        assert!(
            (a4 - f64::pnoise4(
                &Vec3::new(p.x + 2.0, p.y, p.z - 3.0),
                &(p.y + 6.0),
                [2.0, 2.0, 3.0, 6.0]
            ))
            .abs()
                < 1e-9
        );
    }
    // A period of 256 gives the plain noise; other periods differ from it.
    let p = Vec3::new(1.3, 2.7, 0.4);
    assert_eq!(f64::pnoise3(&p, [256.0; 3]), f64::noise3(&p));
    assert_ne!(
        f64::pnoise3(&Vec3::new(3.3, 2.7, 0.4), [3.0; 3]),
        f64::noise3(&Vec3::new(3.3, 2.7, 0.4))
    );
}

#[test]
fn cellnoise_is_constant_per_cell_and_varies_between() {
    let mut rng = XorShift64::new(9);
    let mut distinct = std::collections::HashSet::new();
    for _ in 0..3000 {
        let i = [
            rng.range(-100.0, 100.0).floor(),
            rng.range(-100.0, 100.0).floor(),
            rng.range(-100.0, 100.0).floor(),
        ];
        let c0 = f64::cellnoise3(&Vec3::new(i[0], i[1], i[2]));
        for _ in 0..8 {
            let p = Vec3::new(
                i[0] + rng.next_f64() * 0.999,
                i[1] + rng.next_f64() * 0.999,
                i[2] + rng.next_f64() * 0.999,
            );
            assert_eq!(f64::cellnoise3(&p), c0);
            assert_eq!(f32::cellnoise3(&p.map(|x| *x as f32)) as f64, c0);
        }
        distinct.insert(c0.to_bits());
    }
    assert!(distinct.len() > 2500, "{}", distinct.len());
}

fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    sab / (saa * sbb).sqrt()
}

#[test]
fn vector_noise_channels_are_decorrelated() {
    let mut rng = XorShift64::new(13);
    let (mut x, mut y, mut z) = (vec![], vec![], vec![]);
    for _ in 0..50_000 {
        let p = Vec3::new(
            rng.range(-60.0, 60.0),
            rng.range(-60.0, 60.0),
            rng.range(-60.0, 60.0),
        );
        let v = f64::vnoise3(&p);
        x.push(v.x);
        y.push(v.y);
        z.push(v.z);
        assert_eq!(v.x, f64::noise3(&p));
    }
    for (a, b) in [(&x, &y), (&y, &z), (&x, &z)] {
        let c = correlation(a, b);
        assert!(c.abs() < 0.05, "channel correlation {c}");
    }
}

#[test]
fn fractal_sums_stay_in_their_bounds() {
    let mut rng = XorShift64::new(17);
    let b = amplitude_sum(6, 0.5);
    for _ in 0..5000 {
        let p = Vec3::new(
            rng.range(-9.0, 9.0),
            rng.range(-9.0, 9.0),
            rng.range(-9.0, 9.0),
        );
        let t = turbulence3(&p, 6, 2.0, 0.5);
        assert!((0.0..=b).contains(&t));
        let f = fbm3(&p, 6, 2.0, 0.5);
        assert!(f.abs() <= b);
        // The Companion's loop, written out.
        let mut s = 0.0;
        let mut fr = 1.0;
        for _ in 0..6 {
            s += f64::snoise3(&p.map(|x| x * fr)).abs() / fr;
            fr *= 2.0;
        }
        assert!((s - t).abs() < 1e-12);
    }
}

#[test]
fn gradient_matches_finite_differences() {
    let mut rng = XorShift64::new(19);
    let h = 1e-6;
    for _ in 0..3000 {
        let p: [f64; 4] = core::array::from_fn(|_| rng.range(-20.0, 20.0));
        let (v, g) = f64::snoise_grad_on(&p, &Lattice::PLAIN);
        assert_eq!(v, f64::snoise_on(&p, &Lattice::PLAIN));
        for k in 0..4 {
            let mut a = p;
            let mut b = p;
            a[k] -= h;
            b[k] += h;
            let fd = (f64::snoise_on(&b, &Lattice::PLAIN) - f64::snoise_on(&a, &Lattice::PLAIN))
                / (2.0 * h);
            assert!((fd - g[k]).abs() < 1e-5, "k={k} fd={fd} g={}", g[k]);
        }
        let (_, g3) = f64::snoise_grad_on(&[p[0], p[1], p[2]], &Lattice::PLAIN);
        let fd = (f64::snoise3(&Vec3::new(p[0], p[1] + h, p[2]))
            - f64::snoise3(&Vec3::new(p[0], p[1] - h, p[2])))
            / (2.0 * h);
        assert!((fd - g3[1]).abs() < 1e-5);
    }
}

#[test]
fn deriv_and_grad_carriers_match_finite_differences() {
    let mut rng = XorShift64::new(23);
    for _ in 0..2000 {
        let (u, v) = (rng.range(-3.0, 3.0), rng.range(-3.0, 3.0));
        // p(u, v) = (3u + v, u v, 2v - u): a point that moves with both parameters.
        let pt = |u: f64, v: f64| Vec3::new(3.0 * u + v, u * v, 2.0 * v - u);
        let (du, dv) = (1e-3, 2e-3);
        // Deriv: the triple of the three evaluations.
        let pd = Vec3::new(
            Deriv::new(pt(u, v).x, pt(u + du, v).x, pt(u, v + dv).x),
            Deriv::new(pt(u, v).y, pt(u + du, v).y, pt(u, v + dv).y),
            Deriv::new(pt(u, v).z, pt(u + du, v).z, pt(u, v + dv).z),
        );
        let nd = Deriv::<f64>::noise3(&pd);
        assert_eq!(nd.f, f64::noise3(&pt(u, v)));
        assert_eq!(nd.fu, f64::noise3(&pt(u + du, v)));
        assert_eq!(nd.fv, f64::noise3(&pt(u, v + dv)));
        // Grad: exact partials vs central differences.
        let gu = Grad::variable_u(u);
        let gv = Grad::variable_v(v);
        let pg = Vec3::new(gu.mul_f32(3.0) + gv, gu * gv, gv.mul_f32(2.0) - gu);
        let ng = Grad::<f64>::noise3(&pg);
        let h = 1e-6;
        let fdu = (f64::noise3(&pt(u + h, v)) - f64::noise3(&pt(u - h, v))) / (2.0 * h);
        let fdv = (f64::noise3(&pt(u, v + h)) - f64::noise3(&pt(u, v - h))) / (2.0 * h);
        assert!((ng.f - f64::noise3(&pt(u, v))).abs() < 1e-15);
        assert!((ng.du - fdu).abs() < 1e-5, "{} {fdu}", ng.du);
        assert!((ng.dv - fdv).abs() < 1e-5, "{} {fdv}", ng.dv);
        // cellnoise has zero partials.
        let c = Grad::<f64>::cellnoise3(&pg);
        assert_eq!((c.du, c.dv), (0.0, 0.0));
    }
}
