//! The mip pyramid against the usual pipeline (BENCHMARKS.md, "Mip pyramids").
//!
//! For each shader named (default: wood, matte, bluemarble), at `--size N`
//! (default 512, a power of two), on 2 threads:
//!
//! - the default bake without and with its pyramid (`BakeOptions::mips`): wall
//!   time of each, and their ratio (the pyramid's cost over its finest level);
//! - the usual pipeline: the finest level baked with `mc:256` and box-filtered
//!   down (the same merges, so each level's value is the average of its
//!   children's Monte Carlo means): its time, and per level the fraction of colour
//!   values whose box-filtered Monte Carlo mean lies outside our guaranteed bound
//!   on that texel's mean, and how far outside at most.
//!
//! A Monte Carlo mean outside the guaranteed bound is a Monte Carlo error (the
//! bound holds the exact mean), so the fractions say how often the usual
//! pipeline's coarse levels are provably wrong, and by how much.
//!
//! ```text
//! cargo run --release --example mips_vs_mc -- [--size N] [SHADER ...]
//! ```

use std::process::ExitCode;
use std::time::Instant;

use affine_shaders::bake::{bake, BakeOptions, Method};
use affine_shaders::shaders_stdlib::shaders::find;
use affine_shaders::Scene;

fn main() -> ExitCode {
    let mut size = 512u32;
    let mut shaders = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--size" {
            match args.next().and_then(|s| s.parse::<u32>().ok()) {
                Some(n) if n.is_power_of_two() && n <= 4096 => size = n,
                _ => {
                    eprintln!("error: --size needs a power of two up to 4096");
                    return ExitCode::from(2);
                }
            }
        } else if find(&a).is_some() {
            shaders.push(a);
        } else {
            eprintln!("error: unknown shader '{a}' (see `affine-shaders list`)");
            return ExitCode::from(2);
        }
    }
    if shaders.is_empty() {
        shaders = ["wood", "matte", "bluemarble"].map(String::from).to_vec();
    }
    let scene = Scene::default();
    println!("| shader | N | bake (s) | bake + pyramid (s) | ratio | mc:256 + box filter (s) | mc:256 / ours |");
    println!("|---|---|---|---|---|---|---|");
    let mut misses = Vec::new();
    for name in &shaders {
        let shader = (find(name).expect("checked above").make)();
        let base = BakeOptions {
            size,
            threads: Some(2),
            ..BakeOptions::default()
        };
        let timed = |o: &BakeOptions| {
            let start = Instant::now();
            let b = bake(&scene, shader.as_ref(), o);
            (b, start.elapsed().as_secs_f64())
        };
        let (_, flat) = timed(&base);
        let (ours, pyramid) = timed(&BakeOptions {
            mips: true,
            ..base.clone()
        });
        let (mc, mc_time) = timed(&BakeOptions {
            method: Method::MonteCarlo(256),
            mips: true,
            ..base.clone()
        });
        println!(
            "| {name} | {size} | {flat:.2} | {pyramid:.2} | {:.3} | {mc_time:.2} | {:.2}x |",
            pyramid / flat,
            mc_time / pyramid
        );
        for (g, m) in ours.mips.iter().zip(&mc.mips) {
            let (mut outside, mut worst) = (0u64, 0.0f64);
            for (t, x) in g.texels.iter().zip(&m.texels) {
                for c in 0..3 {
                    let v = x.mean[c];
                    let d = (t.mean_lo[c] - v).max(v - t.mean_hi[c]);
                    if d > 0.0 {
                        outside += 1;
                        worst = worst.max(d);
                    }
                }
            }
            let values = 3 * g.texels.len() as u64;
            let width = g
                .texels
                .iter()
                .flat_map(|t| t.mean_width())
                .filter(|w| w.is_finite());
            let (sum, count) = width.fold((0.0, 0u64), |(s, k), w| (s + w, k + 1));
            let width = sum / count.max(1) as f64;
            misses.push((name.clone(), g.size, outside, values, worst, width));
        }
    }
    println!();
    println!("| shader | level side | mc:256 box-filtered means outside our mean bound | worst distance | our mean bound, mean width |");
    println!("|---|---|---|---|---|");
    for (name, side, outside, values, worst, width) in misses {
        println!(
            "| {name} | {side} | {outside} / {values} ({:.2} %) | {worst:.2e} | {width:.2e} |",
            100.0 * outside as f64 / values as f64
        );
    }
    ExitCode::SUCCESS
}
