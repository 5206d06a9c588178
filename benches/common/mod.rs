//! What the facade's benches share: the classic shaders, the fixed texel regions of
//! the per-texel benches, one texel on each number type, and criterion settings.
// Each bench binary uses a different part of this module.
#![allow(dead_code)]

use std::time::Duration;

use affine_shaders::paper::compare::carriers;
use affine_shaders::shaders_stdlib::shaders::{registry, Entry};
use affine_shaders::{Affine, DynShader, Interval, Raa, Scene};
use criterion::Criterion;

/// The texture side the texel regions are cut from: texels of `1/512`, the
/// figures' resolution.
pub const SIDE: u32 = 512;

/// Every classic shader of the registry.
pub fn classic() -> &'static [Entry] {
    registry()
}

/// A fixed set of 16 texels `[i/512, (i+1)/512] x [j/512, (j+1)/512]` on a 4 x 4
/// grid over the sphere (front and back halves, both hemispheres), as
/// `([s0, s1], [t0, t1])`.
pub fn regions() -> Vec<([f64; 2], [f64; 2])> {
    let picks = [70u32, 190, 300, 430];
    let side = SIDE as f64;
    let mut out = Vec::new();
    for &j in &picks {
        for &i in &picks {
            out.push((
                [i as f64 / side, (i + 1) as f64 / side],
                [j as f64 / side, (j + 1) as f64 / side],
            ));
        }
    }
    out
}

/// The derivative step of every region: one texel.
pub fn step() -> f32 {
    1.0 / SIDE as f32
}

/// The `f32` point sample at the region's centre; returns `Ci.r` (so the work
/// cannot be dropped).
pub fn point(scene: &Scene, shader: &dyn DynShader, (a, b): &([f64; 2], [f64; 2])) -> f32 {
    let u = (0.5 * (a[0] + a[1])) as f32;
    let v = (0.5 * (b[0] + b[1])) as f32;
    scene.shade_dyn::<f32>(shader, &u, &v, step(), step()).ci.r
}

/// The interval texel; returns the width of `Ci.r`.
pub fn interval(scene: &Scene, shader: &dyn DynShader, (a, b): &([f64; 2], [f64; 2])) -> f64 {
    let u = Interval::new(a[0], a[1]);
    let v = Interval::new(b[0], b[1]);
    scene
        .shade_dyn::<Interval>(shader, &u, &v, step(), step())
        .ci
        .r
        .width()
}

/// The affine texel (inputs over two fresh symbols, as the bake makes them);
/// returns the width of `Ci.r`'s bounds.
pub fn affine(scene: &Scene, shader: &dyn DynShader, (a, b): &([f64; 2], [f64; 2])) -> f64 {
    let u = Affine::from_range(a[0], a[1]);
    let v = Affine::from_range(b[0], b[1]);
    scene
        .shade_dyn::<Affine>(shader, &u, &v, step(), step())
        .ci
        .r
        .bounds()
        .width()
}

/// The fixed-size texel (inputs in the `u` and `v` slots, as the bake makes
/// them); returns the width of `Ci.r`'s bounds.
pub fn raa(scene: &Scene, shader: &dyn DynShader, (a, b): &([f64; 2], [f64; 2])) -> f64 {
    let u = Raa::from_range_u(a[0], a[1]);
    let v = Raa::from_range_v(b[0], b[1]);
    scene
        .shade_dyn::<Raa>(shader, &u, &v, step(), step())
        .ci
        .r
        .bounds()
        .width()
}

/// The number types (and derivative carriers) a shader's texel bench runs:
/// `(label, shader)`; `point`, `interval` and `affine` on the registry's shader,
/// and for the derivative shaders `affine_deriv` / `affine_grad` on both carriers
/// ([`carriers`]).
pub fn carrier_variants(e: &Entry) -> Vec<(String, Box<dyn DynShader>)> {
    carriers(e.name)
        .map(|pair| {
            pair.into_iter()
                .map(|(c, s)| (format!("affine_{}", c.to_lowercase()), s))
                .collect()
        })
        .unwrap_or_default()
}

/// Short criterion runs for a 2-core machine shared with builds; the command
/// line (`-- --measurement-time 5`, ...) overrides them.
pub fn quick() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(20)
        .without_plots()
}

/// `criterion_group!` with [`quick`] settings: `quick_group!(name, target, ...)`.
#[macro_export]
macro_rules! quick_group {
    ($name:ident, $($target:path),+ $(,)?) => {
        criterion::criterion_group! {
            name = $name;
            config = common::quick();
            targets = $($target),+
        }
    };
}
