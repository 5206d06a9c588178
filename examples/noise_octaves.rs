//! How tight is the noise of each of `eroded`'s octaves? (BENCHMARKS.md,
//! "Noise of wide patches".)
//!
//! One octave `2 |0.5 - noise(W size)|` (eroded's term, scaled to `[0, 1]`) for
//! `size = 4, 8, ..., 128`, baked flat at `--size N` (default 512) with
//! `--method M` (default `affine`); on every 97th texel the sampled variation
//! over a 12 x 12 grid of `f64` points. Prints the box width in noise cells
//! along `u`, the median enclosure width, the median sampled variation and
//! the median of their ratio. With `--difference`, the same for the octave's
//! difference across one texel along `u`, `Du(a) du` (what eroded's
//! `calculatenormal` divides by the step): how much wider than its sampled
//! variation the divided difference's enclosure is, octave by octave.
//!
//! ```text
//! cargo run --release --example noise_octaves -- [--size N] [--method M] [--difference]
//! ```

use std::process::ExitCode;

use affine_shaders::prelude::*;

shader! {
    /// One octave of eroded's sum, scaled to `[0, 1]`, or (`difference` 1) its
    /// difference across one texel along `u`.
    pub surface octave(size: f32 = 4.0, difference: f32 = 0.0) {
        let W = transform("object", P);
        let a = 2.0 * abs(0.5 - noise(W * size));
        if difference > 0.5 {
            let d = Du(a) * du;
            Ci = color(d, d, d);
        } else {
            Ci = color(a, a, a);
        }
    }
}

/// The median of `v` (sorted in place).
fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn run() -> Result<(), String> {
    let (mut n, mut method, mut difference) = (512u32, Method::Affine, 0.0f32);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--difference" {
            difference = 1.0;
            continue;
        }
        match (a.as_str(), args.next()) {
            ("--size", Some(v)) => {
                n = v
                    .parse()
                    .ok()
                    .filter(|n| (1..=4096).contains(n))
                    .ok_or("error: --size needs a whole number from 1 to 4096")?
            }
            ("--method", Some(v)) => method = v.parse().map_err(|e| format!("error: {e}"))?,
            _ => {
                return Err(format!(
                    "error: unknown argument '{a}' (or its value missing)"
                ))
            }
        }
    }
    let scene = Scene::default();
    println!("| size | cells per texel (u) | median width | median variation | median width / variation | seconds |");
    println!("|---|---|---|---|---|---|");
    for size in [4.0f32, 8.0, 16.0, 32.0, 64.0, 128.0] {
        let sh = Octave { size, difference };
        let options = BakeOptions {
            size: n,
            method,
            check_samples: 0,
            threads: Some(2),
            ..BakeOptions::default()
        };
        let b = bake(&scene, &sh, &options);
        let (mut var, mut width, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
        let k = 12;
        let step = 1.0 / n as f32;
        for idx in (0..n * n).step_by(97) {
            let (i, j) = (idx % n, idx / n);
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for a in 0..k {
                for c in 0..k {
                    let u = (i as f64 + a as f64 / (k - 1) as f64) / n as f64;
                    let v = (j as f64 + c as f64 / (k - 1) as f64) / n as f64;
                    let x = scene.shade_dyn::<f64>(&sh, &u, &v, step, step).ci.r;
                    lo = lo.min(x);
                    hi = hi.max(x);
                }
            }
            let w = b.cell(i, j).error()[0];
            var.push(hi - lo);
            width.push(w);
            if hi - lo > 1e-6 {
                ratio.push(w / (hi - lo));
            }
        }
        println!(
            "| {size} | {:.2} | {:.4} | {:.4} | {:.2} | {:.1} |",
            // The sphere's u runs once around: 2 pi object units per texture.
            size as f64 * std::f64::consts::TAU / n as f64,
            median(&mut width),
            median(&mut var),
            median(&mut ratio),
            b.stats.seconds
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::from(2)
        }
    }
}
