//! Are the affine enclosures ever wider than the interval ones? (BENCHMARKS.md,
//! "Mixed mode".)
//!
//! For every classic shader at `--size N` (default 64, the size the issue
//! measured at), flat bakes with `interval`, `affine` and `raa` (no soundness
//! check, 2 threads); per colour value with a finite interval width, the ratio
//! of each affine carrier's enclosure width to the interval one's. Prints the
//! median ratio, the fraction of values where the affine carrier is wider (by
//! more than 1e-9 relative), and each bake's seconds.
//!
//! ```text
//! cargo run --release --example affine_vs_interval -- [--size N] [SHADER ...]
//! ```

use std::process::ExitCode;

use affine_shaders::bake::{bake, Bake, BakeOptions, Method};
use affine_shaders::shaders_stdlib::shaders::{find, registry};
use affine_shaders::Scene;

/// The median of the ratios and the fraction above 1, over the colour values
/// whose interval width is finite and nonzero.
fn compare(ours: &Bake, iv: &Bake) -> (f64, f64) {
    let mut ratios = Vec::new();
    for (a, b) in ours.cells.iter().zip(&iv.cells) {
        for c in 0..3 {
            let wi = b.hi[c] - b.lo[c];
            if !(wi.is_finite() && wi > 0.0) {
                continue;
            }
            let wa = a.hi[c] - a.lo[c];
            ratios.push(if wa.is_finite() {
                wa / wi
            } else {
                f64::INFINITY
            });
        }
    }
    if ratios.is_empty() {
        return (f64::NAN, 0.0);
    }
    let wider = ratios.iter().filter(|&&r| r > 1.0 + 1e-9).count() as f64 / ratios.len() as f64;
    ratios.sort_by(f64::total_cmp);
    (ratios[ratios.len() / 2], wider)
}

fn main() -> ExitCode {
    let mut size = 64u32;
    let mut names = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--size" {
            match args.next().and_then(|s| s.parse::<u32>().ok()) {
                Some(n) if (1..=4096).contains(&n) => size = n,
                _ => {
                    eprintln!("error: --size needs a whole number from 1 to 4096");
                    return ExitCode::from(2);
                }
            }
        } else if find(&a).is_some() {
            names.push(a);
        } else {
            eprintln!("error: unknown shader '{a}' (see `affine-shaders list`)");
            return ExitCode::from(2);
        }
    }
    if names.is_empty() {
        names = registry().iter().map(|e| e.name.to_string()).collect();
    }
    let scene = Scene::default();
    println!("| shader | affine / interval, median | affine wider | raa / interval, median | raa wider | interval s | affine s | raa s |");
    println!("|---|---|---|---|---|---|---|---|");
    for name in &names {
        let shader = (find(name).expect("checked above").make)();
        let run = |method| {
            bake(
                &scene,
                shader.as_ref(),
                &BakeOptions {
                    size,
                    method,
                    check_samples: 0,
                    threads: Some(2),
                    ..BakeOptions::default()
                },
            )
        };
        let (iv, af, ra) = (run(Method::Interval), run(Method::Affine), run(Method::Raa));
        let (ma, wa) = compare(&af, &iv);
        let (mr, wr) = compare(&ra, &iv);
        println!(
            "| {name} | {ma:.3} | {:.1} % | {mr:.3} | {:.1} % | {:.2} | {:.2} | {:.2} |",
            100.0 * wa,
            100.0 * wr,
            iv.stats.seconds,
            af.stats.seconds,
            ra.stats.seconds
        );
    }
    ExitCode::SUCCESS
}
