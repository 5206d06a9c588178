//! The sphere's angle memo changes nothing: every registered shader shaded over
//! a texture's texel ranges (row by row, as a bake visits them) with the memo
//! gives the same colour and opacity, bit for bit, as without it, on `raa` and
//! on intervals; and the memo does find the angles of repeated rows and columns.

use shaders_stdlib::shaders::registry;
use shaders_stdlib::{
    AngleMemo, DynShader, Interval, Lights, PureCarrier, Raa, Shaded, Sphere, Surface,
};
use test_rng::{Random, XorShift64Star};

/// The texel ranges of rows `j0..j1` of an `n x n` texture, row by row.
fn texels(n: u32, j0: u32, j1: u32) -> impl Iterator<Item = ([f64; 2], [f64; 2])> {
    let e = move |k: u32| f64::from(k) / f64::from(n);
    (j0..j1).flat_map(move |j| (0..n).map(move |i| ([e(i), e(i + 1)], [e(j), e(j + 1)])))
}

/// Shades `shader` over the texels with and without `memo` and asserts equality.
fn same_with_memo<S: PureCarrier + std::fmt::Debug>(
    shader: &dyn DynShader,
    make: impl Fn([f64; 2], [f64; 2]) -> (S, S),
    run: impl Fn(&dyn DynShader, &shaders_stdlib::ShadeInput<'_, S>) -> [S; 6],
    memo: &mut AngleMemo<S>,
) {
    let (sphere, lights) = (Sphere::default(), Lights::default());
    let needs = shader.needs();
    let du = 1.0 / 24.0;
    for (a, b) in texels(24, 9, 15) {
        let (u, v) = make(a, b);
        let plain = run(
            shader,
            &sphere.input(needs, u.clone(), v.clone(), du, du, &lights),
        );
        let kept = sphere.shade_memo(needs, (u, v), (du, du), &lights, memo, |i| run(shader, i));
        assert!(
            plain == kept,
            "{} at {a:?} x {b:?}: {plain:?} != {kept:?}",
            shader.name()
        );
    }
}

/// A shaded value's colour and opacity.
fn colour<S>(s: Shaded<S>) -> [S; 6] {
    [s.ci.r, s.ci.g, s.ci.b, s.oi.r, s.oi.g, s.oi.b]
}

#[test]
fn every_shader_shades_the_same_with_the_memo() {
    for entry in registry() {
        let shader = (entry.make)();
        let mut raa = AngleMemo::new();
        same_with_memo(
            shader.as_ref(),
            |a, b| (Raa::from_range_u(a[0], a[1]), Raa::from_range_v(b[0], b[1])),
            |sh, input| colour(sh.shade_raa(input)),
            &mut raa,
        );
        let mut interval = AngleMemo::new();
        same_with_memo(
            shader.as_ref(),
            |a, b| (Interval::new(a[0], a[1]), Interval::new(b[0], b[1])),
            |sh, input| colour(sh.shade_interval(input)),
            &mut interval,
        );
        // Shaders with divided differences over ranges take their own path (the
        // rotation of `with_derivs`); every other one that reads the geometry
        // finds most of its angles kept: 6 rows of 24 texels, so each row's
        // `phi` is computed once and each column's `theta` once.
        let needs = shader.needs();
        let divided = needs.kind == shaders_stdlib::DerivKind::Deriv && !needs.deriv.is_empty();
        if !divided && raa.hits() > 0 {
            let lookups = 2 * 6 * 24;
            let misses = 6 + 24;
            assert!(
                raa.hits() >= lookups - misses,
                "{}: {} hits",
                entry.name,
                raa.hits()
            );
        }
    }
}

/// A memo shared by many ranges whose slots collide keeps giving the right
/// values: ranges of every size from a cell to the whole square, in an order
/// that revisits them.
#[test]
fn colliding_and_revisited_ranges_give_what_computing_them_gives() {
    let (sphere, lights) = (Sphere::default(), Lights::default());
    let shader = (registry()[0].make)();
    let needs = shader.needs();
    let mut memo = AngleMemo::new();
    let mut rng = XorShift64Star::new(11);
    let mut seen = Vec::new();
    for k in 0..600 {
        let range = |x: f64, w: f64| [x * (1.0 - w), x * (1.0 - w) + w];
        let (a, b) = if k % 3 == 2 && !seen.is_empty() {
            seen[rng.below(seen.len())]
        } else {
            let w = 10f64.powf(-3.0 * rng.next_f64());
            (range(rng.next_f64(), w), range(rng.next_f64(), w))
        };
        seen.push((a, b));
        let (u, v) = (Raa::from_range_u(a[0], a[1]), Raa::from_range_v(b[0], b[1]));
        let plain = sphere.input(needs, u, v, 0.01, 0.01, &lights);
        let kept = sphere.shade_memo(needs, (u, v), (0.01, 0.01), &lights, &mut memo, |i| {
            [i.globals.p, i.globals.n, i.globals.i]
        });
        let g = &plain.globals;
        assert_eq!([g.p, g.n, g.i], kept, "{a:?} x {b:?}");
    }
    assert!(memo.hits() > 0);
}

/// The input made in place and lent (`Sphere::shade_lent`, what the scene
/// shades through) is the returned one: every registered shader gives the same
/// colour and opacity either way, on `f32` points and `f64` points (whose
/// derivative copies are the divided differences or the gradient, as the
/// shader asks) and on `raa` ranges.
#[test]
fn the_lent_input_is_the_returned_one() {
    let (sphere, lights) = (Sphere::default(), Lights::default());
    let du = 1.0 / 24.0;
    for entry in registry() {
        let shader = (entry.make)();
        let needs = shader.needs();
        for (a, b) in texels(24, 3, 21).step_by(7) {
            let (s, t) = (a[0] as f32, b[0] as f32);
            let plain = colour(shader.shade_f32(&sphere.input(needs, s, t, du, du, &lights)));
            let lent = sphere.shade_lent(needs, (s, t), (du, du), &lights, |i| {
                colour(shader.shade_f32(i))
            });
            assert!(plain == lent, "{} f32 at {s} {t}", entry.name);
            let (s, t) = (a[0], b[0]);
            let plain = colour(shader.shade_f64(&sphere.input(needs, s, t, du, du, &lights)));
            let lent = sphere.shade_lent(needs, (s, t), (du, du), &lights, |i| {
                colour(shader.shade_f64(i))
            });
            assert!(plain == lent, "{} f64 at {s} {t}", entry.name);
            let (u, v) = (Raa::from_range_u(a[0], a[1]), Raa::from_range_v(b[0], b[1]));
            let plain = colour(shader.shade_raa(&sphere.input(needs, u, v, du, du, &lights)));
            let lent = sphere.shade_lent(needs, (u, v), (du, du), &lights, |i| {
                colour(shader.shade_raa(i))
            });
            assert!(plain == lent, "{} raa at {a:?} x {b:?}", entry.name);
        }
    }
}
