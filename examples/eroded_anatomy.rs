//! Where does `eroded` lose its width? (BENCHMARKS.md, "Noise of wide patches".)
//!
//! The stdlib's `eroded` cut after each stage of its source: one shader whose
//! uniform `stage` parameter picks the value it outputs as `Ci` (vectors as
//! `0.5 + 0.5 v`): the turbulence sum, its cube, the opacity, the normal, the
//! specular term; then the whole shader. Each is baked flat at `--size N`
//! (default 256) with `--method M` (default `affine`, what the cascade uses on
//! eroded) and compared with its sampled floor on the same cells, so a stage
//! whose fraction falls far below its floor is where the enclosure is lost.
//!
//! ```text
//! cargo run --release --example eroded_anatomy -- [--size N] [--method M] [--scale S] [--stage NAME ...]
//! ```

use std::process::ExitCode;

#[path = "support/anatomy.rs"]
mod anatomy;

use affine_shaders::bake::floor::sampled_floor;
use affine_shaders::paper::figures::{FLOOR_CELLS, FLOOR_GRID};
use affine_shaders::prelude::*;

shader! {
    /// `eroded`'s source up to stage `stage` (0 the sum, 1 its cube, 2 the
    /// opacity, 3 the normal, 4 the specular term), that stage's value as `Ci`.
    pub surface eroded_stage(stage: f32 = 0.0, Ks: f32 = 0.4, Km: f32 = 0.3,
                             roughness: f32 = 0.25, scale: f32 = 4.0) {
        let W = transform("object", P);
        let mut size = scale;
        let mut magnitude = 0.0;
        for i in 0..6 {
            magnitude = magnitude + 4.0 * abs(0.5 - noise(W * size)) / size;
            size = size * 2.0;
        }
        if stage < 0.5 {
            Ci = color(magnitude, magnitude, magnitude);
        } else {
            magnitude = magnitude * magnitude * magnitude * Km;
            if stage < 1.5 {
                Ci = color(magnitude, magnitude, magnitude);
            } else if stage < 2.5 {
                let o = smoothstep(0.0001, 0.003, magnitude);
                Ci = color(o, o, o);
            } else {
                let Nn = calculatenormal(P - magnitude * normalize(N));
                let Nf = faceforward(normalize(Nn), I);
                if stage < 3.5 {
                    Ci = color(0.5 + 0.5 * xcomp(Nf), 0.5 + 0.5 * ycomp(Nf), 0.5 + 0.5 * zcomp(Nf));
                } else {
                    let V = -normalize(I);
                    Ci = Ks * specular(Nf, V, roughness);
                }
            }
        }
    }
}

fn run() -> Result<(), String> {
    let (mut size, mut method, mut scale) = (256u32, Method::Affine, 4.0f32);
    let mut only: Vec<String> = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--size" => size = anatomy::parse("--size", args.next())?,
            "--scale" => scale = anatomy::parse("--scale", args.next())?,
            "--stage" => only.push(anatomy::parse("--stage", args.next())?),
            "--method" => method = anatomy::method(args.next())?,
            _ => return Err(format!("error: unknown argument '{a}'")),
        }
    }
    let size = anatomy::check_size(size)?;
    let eroded = affine_shaders::shaders_stdlib::shaders::eroded::Eroded {
        scale,
        ..Default::default()
    };
    let mut stages: Vec<(&str, Box<dyn DynShader>)> =
        ["sum", "cube", "opacity", "normal", "specular"]
            .into_iter()
            .enumerate()
            .map(|(k, name)| {
                let cut = ErodedStage {
                    stage: k as f32,
                    scale,
                    ..Default::default()
                };
                (name, Box::new(cut) as Box<dyn DynShader>)
            })
            .collect();
    stages.push(("eroded", Box::new(eroded)));
    let scene = Scene::default();
    println!("| stage | ours < 5 % / < 1 % | floor | ours / floor | median width | seconds |");
    println!("|---|---|---|---|---|---|");
    for (name, shader) in &stages {
        if !only.is_empty() && !only.iter().any(|o| o == name) {
            continue;
        }
        let b = bake(
            &scene,
            shader.as_ref(),
            &BakeOptions {
                size,
                method,
                check_samples: 0,
                threads: Some(2),
                ..BakeOptions::default()
            },
        );
        let f = sampled_floor(&scene, shader.as_ref(), &b, FLOOR_CELLS, FLOOR_GRID);
        let mut widths: Vec<f64> = b.cells.iter().flat_map(|t| t.error()).collect();
        widths.sort_by(f64::total_cmp);
        println!(
            "| {name} | {} | {:.4} | {:.1} |",
            anatomy::floor_columns(&f),
            widths[widths.len() / 2],
            b.stats.seconds
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    anatomy::exit(run())
}
