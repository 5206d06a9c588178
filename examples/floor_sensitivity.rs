//! The floor's sensitivity (BENCHMARKS.md, "The floor's sensitivity"): for screen,
//! wood, bump (amplitude and frequency) and eroded, the sampled floor (within_5 /
//! within_1 of the cells' sampled variation, no bake: 1024 cells x 81 point
//! samples) over 0.25x to 2x the parameter's default, as Markdown tables beside
//! the paper's numbers, and the value nearest the default whose floor reaches both
//! (for bump also the floor with no bump at all, amplitude 0: the sphere's light
//! alone).
//!
//! ```text
//! cargo run --release --example floor_sensitivity -- [--size N]
//! ```
//!
//! `--size` is the texture's side (default 512, the figures'). A bad argument is
//! one line and exit code 2.

use std::process::ExitCode;
use std::time::Instant;

use affine_shaders::paper::figures::{size_argument, FIGURES, FLOOR_CELLS};
use affine_shaders::paper::sensitivity::{
    closest_reaching, sweep, BUMP_AMPLITUDE, FACTORS, PARAMS,
};
use affine_shaders::Scene;

fn main() -> ExitCode {
    let mut size = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let parsed = match a.as_str() {
            "--size" if size.is_none() => size_argument(Some(args.next().unwrap_or_default())),
            "--size" => Err("--size given twice".to_string()),
            _ => Err(format!(
                "unexpected argument '{a}' (usage: floor_sensitivity [--size N])"
            )),
        };
        match parsed {
            Ok(n) => size = Some(n),
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::from(2);
            }
        }
    }
    let size = size.unwrap_or(512);
    let scene = Scene::default();
    let start = Instant::now();
    for p in PARAMS {
        let fig = FIGURES
            .iter()
            .find(|f| f.stem == p.figure)
            .expect("every parameter names a figure");
        let (p5, p1) = fig.paper;
        let rows = sweep(&scene, &p, &FACTORS, size, FLOOR_CELLS);
        println!(
            "\n{} (figure {}), `{}` (default {}), {size}x{size}; paper {:.0} % / {:.0} %:\n",
            p.shader,
            fig.number,
            p.name,
            p.default,
            100.0 * p5,
            100.0 * p1
        );
        println!(
            "| {} | x default | floor < 5 % | floor < 1 % | reaches the paper's |",
            p.name
        );
        println!("|---|---|---|---|---|");
        for r in &rows {
            let mark = |x: f64, paper: f64| {
                let s = format!("{:.1} %", 100.0 * x);
                if x >= paper {
                    format!("**{s}**")
                } else {
                    s
                }
            };
            println!(
                "| {} | {} | {} | {} | {} |",
                r.value,
                r.factor,
                mark(r.floor_5, p5),
                mark(r.floor_1, p1),
                if r.reaches(fig.paper) { "both" } else { "-" }
            );
        }
        if p == BUMP_AMPLITUDE {
            // No bump at all: the lit sphere alone, the most any amplitude or
            // frequency can leave.
            let flat = sweep(&scene, &p, &[0.0], size, FLOOR_CELLS)[0];
            println!(
                "\nWith amplitude 0 (no bump: the sphere in the bump's light alone) the floor is {:.1} % / {:.1} %.",
                100.0 * flat.floor_5,
                100.0 * flat.floor_1
            );
        }
        match closest_reaching(&rows, fig.paper) {
            Some(r) => println!(
                "\nNearest the default reaching both: {} {} ({}x): floor {:.1} % / {:.1} %.",
                p.name,
                r.value,
                r.factor,
                100.0 * r.floor_5,
                100.0 * r.floor_1
            ),
            None => println!(
                "\nNo value from {}x to {}x reaches both of the paper's numbers.",
                FACTORS[0],
                FACTORS[FACTORS.len() - 1]
            ),
        }
    }
    println!(
        "\n{} rows in {:.1} s.",
        PARAMS.len() * FACTORS.len(),
        start.elapsed().as_secs_f64()
    );
    ExitCode::SUCCESS
}
