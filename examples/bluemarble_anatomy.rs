//! Where does blue marble lose its width? (BENCHMARKS.md, "Blue marble, stage by stage".)
//!
//! The stdlib's `bluemarble` cut after each stage of its source: one shader whose
//! uniform `stage` parameter picks the value it outputs as `Ci` (the turbulence
//! sum and the spline's argument `csp` scaled by 1/4 into the colour range, the
//! spline's colour, the diffuse factor, the specular term, their products, the
//! whole shader). Each is baked flat at `--size N` (default 512) with `--method M`
//! (default the cascade) and compared with its sampled floor on the figures'
//! cells. Then the turbulence's enclosure width over its sampled variation (a 12 x
//! 12 grid of `f64` points, every 97th texel): how much wider than the truth the
//! sum of octaves is before the spline amplifies it.
//!
//! ```text
//! cargo run --release --example bluemarble_anatomy -- [--size N] [--method M]
//! ```

use std::process::ExitCode;

#[path = "support/anatomy.rs"]
mod anatomy;

use affine_shaders::bake::floor::sampled_floor;
use affine_shaders::paper::figures::{FLOOR_CELLS, FLOOR_GRID};
use affine_shaders::prelude::*;

shader! {
    /// `bluemarble`'s source with its stages as `Ci` (`stage` 0 the turbulence / 4,
    /// 1 `csp` / 4, 2 the spline's colour, 3 `Ka ambient + Kd diffuse`, 4 `Ks
    /// specular`, 5 the colour times the diffuse factor, 6 the whole shader).
    #[derivatives(grad)]
    pub surface bluemarble_stage(stage: f32 = 0.0, Ks: f32 = 0.4, Kd: f32 = 0.6, Ka: f32 = 0.1,
                                 roughness: f32 = 0.1, txtscale: f32 = 1.0,
                                 minpixel: f32 = 0.00001) {
        let Nf = faceforward(normalize(N), I);
        let V = -normalize(I);
        let PP = transform("shader", P) * txtscale;
        let pixelsize = max(sqrt(area(PP) * du * dv), minpixel);
        let twice = 2.0 * pixelsize;
        let mut turb = 0.0;
        let mut scale = 1.0;
        while scale > twice && scale > minpixel {
            turb = turb + scale * noise(PP / scale);
            scale = scale / 2.0;
        }
        if scale > pixelsize {
            let weight = clamp(scale / pixelsize - 1.0, 0.0, 1.0);
            turb = turb + weight * scale * noise(PP / scale);
        }
        let csp = clamp(4.0 * turb - 3.0, 0.0, 1.0);
        let c = spline(csp,
            color(0.25, 0.25, 0.35), color(0.25, 0.25, 0.35), color(0.20, 0.20, 0.30),
            color(0.20, 0.20, 0.30), color(0.20, 0.20, 0.30), color(0.25, 0.25, 0.35),
            color(0.25, 0.25, 0.35), color(0.15, 0.15, 0.26), color(0.15, 0.15, 0.26),
            color(0.10, 0.10, 0.20), color(0.10, 0.10, 0.20), color(0.25, 0.25, 0.35),
            color(0.10, 0.10, 0.20));
        let lit = Ka * ambient() + Kd * diffuse(Nf);
        let highlight = Ks * specular(Nf, V, roughness);
        if stage < 0.5 {
            Ci = color(turb, turb, turb) * 0.25;
        } else if stage < 1.5 {
            Ci = color(csp, csp, csp) * 0.25;
        } else if stage < 2.5 {
            Ci = c;
        } else if stage < 3.5 {
            Ci = lit;
        } else if stage < 4.5 {
            Ci = highlight;
        } else if stage < 5.5 {
            Ci = c * lit;
        } else {
            Ci = c * lit * Os + highlight;
        }
    }
}

/// The turbulence's enclosure width over its sampled variation, every 97th
/// texel of `b` (a bake of stage 0) where the variation is not 0: the 10th,
/// 50th and 90th percentiles.
fn turbulence_over_variation(scene: &Scene, b: &Bake, size: u32) -> [f64; 3] {
    let sh = BluemarbleStage::default();
    let du = 1.0 / size as f32;
    let n = size as usize;
    let mut ratios: Vec<f64> = (0..b.cells.len())
        .step_by(97)
        .filter_map(|k| {
            let (i, j) = ((k % n) as f64, (k / n) as f64);
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for y in 0..12 {
                for x in 0..12 {
                    let u = (i + x as f64 / 11.0) / size as f64;
                    let v = (j + y as f64 / 11.0) / size as f64;
                    let p = scene.shade_dyn::<f64>(&sh, &u, &v, du, du).ci.r;
                    lo = lo.min(p);
                    hi = hi.max(p);
                }
            }
            let t = &b.cells[k];
            (hi > lo).then(|| (t.hi[0] - t.lo[0]) / (hi - lo))
        })
        .collect();
    ratios.sort_by(f64::total_cmp);
    let q = |f: f64| ratios[((ratios.len() - 1) as f64 * f) as usize];
    [q(0.1), q(0.5), q(0.9)]
}

fn run() -> Result<(), String> {
    let (mut size, mut method) = (512u32, Method::Cascade);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--size" => size = anatomy::parse("--size", args.next())?,
            "--method" => method = anatomy::method(args.next())?,
            _ => return Err(format!("error: unknown argument '{a}'")),
        }
    }
    let size = anatomy::check_size(size)?;
    if !method.guaranteed() {
        return Err("error: --method needs a guaranteed method".into());
    }
    let scene = Scene::default();
    let stages = [
        "turbulence / 4",
        "csp / 4",
        "the spline's colour",
        "Ka ambient + Kd diffuse",
        "Ks specular",
        "colour times diffuse",
        "blue marble",
    ];
    println!("| stage | ours < 5 % / < 1 % | floor | ours / floor |");
    println!("|---|---|---|---|");
    let mut turbulence = None;
    for (k, name) in stages.iter().enumerate() {
        let sh = BluemarbleStage {
            stage: k as f32,
            ..Default::default()
        };
        let options = BakeOptions {
            size,
            method,
            check_samples: 0,
            threads: Some(2),
            ..BakeOptions::default()
        };
        let b = bake(&scene, &sh, &options);
        let f = sampled_floor(&scene, &sh, &b, FLOOR_CELLS, FLOOR_GRID);
        println!("| {name} | {} |", anatomy::floor_columns(&f));
        if k == 0 {
            turbulence = Some(b);
        }
    }
    if let Some(b) = turbulence {
        let [p10, p50, p90] = turbulence_over_variation(&scene, &b, size);
        println!(
            "\nturbulence width / sampled variation: 10th percentile {p10:.2}, median {p50:.2}, 90th {p90:.2}"
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    anatomy::exit(run())
}
