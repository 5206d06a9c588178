//! Quickstart: define a new shader inline, shade it at a point and over a texel, and
//! bake it into a 64 x 64 texture with guaranteed bounds (written to `out/quickstart/`).
//!
//! ```text
//! cargo run --release --example quickstart
//! ```

use affine_shaders::prelude::*;

shader! {
    /// Rings around the sphere's pole, lit like plastic.
    pub surface rings(freq: f32 = 8.0, Kd: f32 = 0.8, Ka: f32 = 0.2) {
        let Nf = faceforward(normalize(N), I);
        let x = 0.5 + 0.5 * sin(t * freq * 6.2831853);
        let base = mix(color(0.9, 0.4, 0.1), color(0.1, 0.2, 0.7), smoothstep(0.3, 0.7, x));
        Ci = base * (Ka * ambient() + Kd * diffuse(Nf));
    }
}

fn main() {
    let scene = Scene::default();
    let shader = Rings::default();

    // One point sample and one texel, in every number system.
    let p: Shaded<f32> = scene.shade_point(&shader, 0.5, 0.5);
    let i: Shaded<Interval> = scene.shade_region(&shader, [0.5, 0.51], [0.5, 0.51]);
    let a: Shaded<Affine> = scene.shade_region(&shader, [0.5, 0.51], [0.5, 0.51]);
    println!("point    Ci.r = {:.4}", p.ci.r);
    println!("interval Ci.r in {:.4}", i.ci.r.bounds());
    println!("affine   Ci.r in {:.4}", a.ci.r.bounds());

    // A 64 x 64 bake with the affine method.
    let options = BakeOptions {
        size: 64,
        ..BakeOptions::default()
    };
    let baked = bake(&scene, &shader, &options);
    let s = &baked.stats;
    println!(
        "baked {} at {}x{}: within_5 {:.3}, within_1 {:.3}, sound {:?}, {} evaluations in {:.2} s",
        s.shader, s.size, s.size, s.within_5, s.within_1, s.sound, s.evaluations, s.seconds
    );
    let dir = std::path::Path::new("out/quickstart");
    match affine_shaders::output::write_all(&scene, &baked, dir) {
        Ok(files) => {
            for f in files {
                println!("wrote {}", f.display());
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}
