//! `normalize(N)` of a surface whose normal is unit (`Globals::unit_normal`) is
//! `N` itself: the same values on points (to rounding), enclosures of the f64
//! points over regions on every carrier, no wider than dividing by the length;
//! and a surface that promises nothing still gets the division.

mod common;

use common::*;
use shaders_stdlib::{
    shade, shader, Affine, GlobalSet, Globals, Interval, Lights, Plane, Raa, Real, Shaded, Sphere,
    Surface, Vec3,
};

shader! {
    /// The normalized surface normal as a colour.
    surface unit_n() {
        let n = normalize(N);
        Ci = color(n.x, n.y, n.z);
    }
}

/// A plane whose normal is `(0, 0, 2)`: not unit, and it says nothing.
struct LongNormal;

impl Surface for LongNormal {
    fn globals<T: Real>(&self, u: &T, v: &T, du: f32, dv: f32, needs: GlobalSet) -> Globals<T> {
        let mut g = Plane::default().globals(u, v, du, dv, needs);
        g.n = Vec3::cst(0.0, 0.0, 2.0);
        g.unit_normal = false;
        g
    }
}

/// Every global.
fn every() -> GlobalSet {
    GlobalSet::ALL
        .iter()
        .fold(GlobalSet::EMPTY, |s, (g, _)| s.union(*g))
}

/// `unit_n`'s colour on the figures' sphere at `(u, v)` (points or ranges).
fn on_sphere<S: Real>(u: S, v: S) -> [S; 3] {
    rgb(&shade(
        &UnitN,
        &Sphere::default(),
        u,
        v,
        DU,
        DV,
        &Lights::default(),
    ))
}

fn rgb<S: Clone>(s: &Shaded<S>) -> [S; 3] {
    [s.ci.r.clone(), s.ci.g.clone(), s.ci.b.clone()]
}

#[test]
fn the_figures_surfaces_promise_unit_normals() {
    let all = every();
    let g = Sphere::default().globals(&0.3f64, &0.7f64, 1e-3, 1e-3, all);
    assert!(g.unit_normal);
    assert!((g.n.dot(&g.n) - 1.0).abs() < 1e-12);
    assert!(
        Plane::default()
            .globals(&0.3f64, &0.7f64, 1e-3, 1e-3, all)
            .unit_normal
    );
    assert!(
        !Globals::<f64>::zero().unit_normal,
        "the default promises nothing"
    );
}

#[test]
fn points_and_regions_of_the_sphere_enclose_the_normal() {
    let sphere = Sphere::default();
    let mut rng = XorShift64Star::new(0x5eed_0001);
    let mut narrower_regions = 0;
    for k in 0..300 {
        // Regions from a texel of 1/512 to a tenth of the sphere, away from the poles.
        let side = 10f64.powf(rng.range(-2.7, -1.0));
        let (u0, v0) = (rng.range(0.0, 1.0 - side), rng.range(0.05, 0.95 - side));
        let (u1, v1) = (u0 + side, v0 + side);
        let iv = on_sphere(Interval::new(u0, u1), Interval::new(v0, v1));
        let af = on_sphere(Affine::from_range(u0, u1), Affine::from_range(v0, v1));
        let ra = on_sphere(Raa::from_range_u(u0, u1), Raa::from_range_v(v0, v1));

        // Dividing the same enclosure of N by its length, as before.
        let g = sphere.globals(
            &Affine::from_range(u0, u1),
            &Affine::from_range(v0, v1),
            DU,
            DV,
            every(),
        );
        let divided = g.n.normalize();
        let divided = [divided.x, divided.y, divided.z];
        let mut narrower = false;
        for c in 0..3 {
            let (w, wd) = (af[c].bounds().width(), divided[c].bounds().width());
            assert!(
                w <= wd + 1e-12,
                "{k}: channel {c}: {w} wider than dividing's {wd}"
            );
            narrower |= w < 0.99 * wd;
        }
        narrower_regions += narrower as usize;
        for _ in 0..25 {
            let (u, v) = (rng.range(u0, u1), rng.range(v0, v1));
            let n = sphere.globals(&u, &v, DU, DV, every()).n;
            let n = [n.x, n.y, n.z];
            for (c, x) in on_sphere(u, v).into_iter().enumerate() {
                assert!(
                    (x - n[c]).abs() < 1e-12,
                    "{k}: the point value {x} is not N's {}",
                    n[c]
                );
                assert!(
                    encloses(iv[c], x),
                    "{k}: interval channel {c} {:?} misses {x}",
                    iv[c]
                );
                assert!(
                    encloses(af[c].bounds(), x),
                    "{k}: affine channel {c} misses {x}"
                );
                assert!(
                    encloses(ra[c].bounds(), x),
                    "{k}: raa channel {c} misses {x}"
                );
            }
        }
    }
    // Taking N itself is what makes the enclosures narrower than dividing.
    assert!(
        narrower_regions > 150,
        "narrower on only {narrower_regions} of 300 regions"
    );
}

#[test]
fn a_surface_that_promises_nothing_is_divided_by_its_length() {
    let lights = Lights::default();
    let p = rgb(&shade(&UnitN, &LongNormal, 0.3f64, 0.4, DU, DV, &lights));
    assert_eq!(p, [0.0, 0.0, 1.0]);
    let r = rgb(&shade(
        &UnitN,
        &LongNormal,
        Affine::from_range(0.3, 0.4),
        Affine::from_range(0.4, 0.5),
        DU,
        DV,
        &lights,
    ));
    assert!(
        r[2].bounds().contains(1.0) && r[2].bounds().hi() < 1.5,
        "{:?}",
        r[2].bounds()
    );
}
