//! The floor's sensitivity (BENCHMARKS.md, "The floor's sensitivity"): for screen,
//! wood, bump (amplitude and frequency) and eroded, the sampled floor (within_5 /
//! within_1 of the cells' sampled variation, no bake: 1024 cells x 81 point
//! samples) over 0.25x to 2x the parameter's default, as Markdown tables beside
//! the paper's numbers, and the value nearest the default whose floor reaches both
//! (for bump also the floor with no bump at all, amplitude 0: the sphere's light
//! alone).
//!
//! ```text
//! cargo run --release --example floor_sensitivity -- [--size N] [--bake SHADER.PARAM=VALUE ...]
//! ```
//!
//! `--size` is the texture's side (default 512, the figures'). With `--bake`
//! (repeatable; the parameter one of the swept ones, e.g. `screen.frequency=10`)
//! it prints no sweep but bakes the figure's shader with that value the way the
//! figures job bakes a figure (`figure_options`: the default cascade method,
//! flat) and prints its within_5 / within_1, the floor on the floor's cells and
//! the bake's seconds. A bad argument is one line and exit code 2.

use std::process::ExitCode;
use std::time::Instant;

use affine_shaders::bake::bake;
use affine_shaders::bake::floor::sampled_floor;
use affine_shaders::paper::figures::{
    figure_options, size_argument, Figure, FIGURES, FLOOR_CELLS, FLOOR_GRID,
};
use affine_shaders::paper::sensitivity::{
    closest_reaching, sweep, Param, BUMP_AMPLITUDE, FACTORS, PARAMS,
};
use affine_shaders::Scene;

/// The figure a parameter belongs to.
fn figure_of(p: &Param) -> &'static Figure {
    FIGURES
        .iter()
        .find(|f| f.stem == p.figure)
        .expect("every parameter names a figure")
}

/// `SHADER.PARAM=VALUE` as a swept parameter and a finite value.
fn bake_argument(a: &str) -> Result<(Param, f32), String> {
    let names = || {
        PARAMS
            .iter()
            .map(|p| format!("{}.{}", p.shader, p.name))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let (key, value) = a
        .split_once('=')
        .ok_or_else(|| format!("--bake needs SHADER.PARAM=VALUE, not '{a}'"))?;
    let p = PARAMS
        .iter()
        .find(|p| format!("{}.{}", p.shader, p.name) == key)
        .ok_or_else(|| format!("--bake: no swept parameter '{key}' (one of {})", names()))?;
    match value.parse::<f32>() {
        Ok(x) if x.is_finite() => Ok((*p, x)),
        _ => Err(format!("--bake: '{value}' is not a number")),
    }
}

fn main() -> ExitCode {
    let mut size = None;
    let mut bakes = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let parsed = match a.as_str() {
            "--size" if size.is_none() => {
                size_argument(Some(args.next().unwrap_or_default())).map(|n| size = Some(n))
            }
            "--size" => Err("--size given twice".to_string()),
            "--bake" => bake_argument(&args.next().unwrap_or_default()).map(|b| bakes.push(b)),
            _ => Err(format!(
                "unexpected argument '{a}' (usage: floor_sensitivity [--size N] [--bake SHADER.PARAM=VALUE ...])"
            )),
        };
        if let Err(e) = parsed {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    }
    let size = size.unwrap_or(512);
    let scene = Scene::default();
    if !bakes.is_empty() {
        println!("| shader | parameter | ours < 5 % | ours < 1 % | floor < 5 % | floor < 1 % | paper | bake (s) |");
        println!("|---|---|---|---|---|---|---|---|");
        for (p, value) in bakes {
            let fig = figure_of(&p);
            let shader = (p.with)(value);
            let b = bake(&scene, shader.as_ref(), &figure_options(fig, size, false));
            let f = sampled_floor(&scene, shader.as_ref(), &b, FLOOR_CELLS, FLOOR_GRID);
            let s = &b.stats;
            println!(
                "| {} | {} {value} | {:.2} % | {:.2} % | {:.1} % | {:.1} % | {:.0} / {:.0} % | {:.1} |",
                p.shader,
                p.name,
                100.0 * s.within_5,
                100.0 * s.within_1,
                100.0 * f.floor_5,
                100.0 * f.floor_1,
                100.0 * fig.paper.0,
                100.0 * fig.paper.1,
                s.seconds
            );
        }
        return ExitCode::SUCCESS;
    }
    let start = Instant::now();
    for p in PARAMS {
        let fig = figure_of(&p);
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
