//! A texel loop to profile: `N` affine (or raa, interval, point) texels of one shader
//! on `Scene::default()`, texels of 1/512 marching over the sphere, single-threaded.
//!
//! ```text
//! cargo build --release --example bench_texel_loop
//! valgrind --tool=callgrind target/release/examples/bench_texel_loop wood affine 200
//! ```
//!
//! Instruction counts per texel: run at two `N` and divide the difference.

use affine_shaders::shaders_stdlib::shaders::find;
use affine_shaders::{Affine, Interval, Raa, Scene};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map_or("wood", String::as_str);
    let method = args.get(1).map_or("affine", String::as_str);
    let n: u32 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(100);
    let Some(entry) = find(name) else {
        eprintln!("unknown shader '{name}'");
        std::process::exit(2);
    };
    let shader = (entry.make)();
    let sh = shader.as_ref();
    let scene = Scene::default();
    let h = 1.0 / 512.0;
    let mut sink = 0.0f64;
    for k in 0..n {
        // Texel (i, j) of a 512 x 512 texture along a diagonal-ish path.
        let (i, j) = ((37 * k + 11) % 512, (17 * k + 101) % 512);
        let (a0, b0) = (i as f64 * h, j as f64 * h);
        sink += match method {
            "point" => {
                let (u, v) = ((a0 + 0.5 * h) as f32, (b0 + 0.5 * h) as f32);
                scene.shade_dyn::<f32>(sh, &u, &v, h as f32, h as f32).ci.r as f64
            }
            "interval" => {
                let (u, v) = (Interval::new(a0, a0 + h), Interval::new(b0, b0 + h));
                scene.shade_dyn(sh, &u, &v, h as f32, h as f32).ci.r.width()
            }
            "raa" => {
                let u = Raa::from_range_u(a0, a0 + h);
                let v = Raa::from_range_v(b0, b0 + h);
                let r = scene.shade_dyn(sh, &u, &v, h as f32, h as f32);
                r.ci.r.bounds().width()
            }
            _ => {
                let u = Affine::from_range(a0, a0 + h);
                let v = Affine::from_range(b0, b0 + h);
                let r = scene.shade_dyn(sh, &u, &v, h as f32, h as f32);
                r.ci.r.bounds().width()
            }
        };
    }
    println!("{name} {method} x{n}: {sink}");
}
