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
//! variation the divided difference's enclosure is, octave by octave. With
//! `--fit`, two more columns: what a form of first and of second order in the
//! texel's `(s, t)` could reach at best, the median over the same texels of
//! the least-squares polynomial's range over the grid plus twice its largest
//! residual, over the sampled variation (a first-order form with an error
//! term, as `raa`, is at least about the first; a quadratic one could reach
//! about the second).
//!
//! ```text
//! cargo run --release --example noise_octaves -- [--size N] [--method M] [--difference] [--fit]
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

/// The monomials of total degree up to `order` (1 or 2) at `(s, t)`.
fn monomials(order: usize, s: f64, t: f64) -> Vec<f64> {
    let mut m = vec![1.0, s, t];
    if order >= 2 {
        m.extend([s * s, s * t, t * t]);
    }
    m
}

/// The least-squares polynomial of degree `order` through the samples
/// `(s, t, x)`: its range over the samples plus twice its largest residual,
/// the narrowest `model +- error` that a form of that order with these
/// coefficients holds the samples in.
fn fitted_width(order: usize, samples: &[(f64, f64, f64)]) -> f64 {
    let n = monomials(order, 0.0, 0.0).len();
    // The normal equations [A^T A | A^T x], solved by Gaussian elimination.
    let mut m = vec![vec![0.0f64; n + 1]; n];
    for &(s, t, x) in samples {
        let b = monomials(order, s, t);
        for (row, &br) in m.iter_mut().zip(&b) {
            for (cell, &bc) in row.iter_mut().zip(b.iter().chain([&x])) {
                *cell += br * bc;
            }
        }
    }
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&a, &b| m[a][col].abs().total_cmp(&m[b][col].abs()))
            .expect("a row");
        m.swap(col, pivot);
        let pivot_row = m[col].clone();
        for (r, row) in m.iter_mut().enumerate() {
            if r != col {
                let f = row[col] / pivot_row[col];
                for (cell, p) in row.iter_mut().zip(&pivot_row).skip(col) {
                    *cell -= f * p;
                }
            }
        }
    }
    let coef: Vec<f64> = (0..n).map(|r| m[r][n] / m[r][r]).collect();
    let (mut lo, mut hi, mut res) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for &(s, t, x) in samples {
        let y: f64 = monomials(order, s, t)
            .iter()
            .zip(&coef)
            .map(|(b, c)| b * c)
            .sum();
        lo = lo.min(y);
        hi = hi.max(y);
        res = res.max((x - y).abs());
    }
    hi - lo + 2.0 * res
}

fn run() -> Result<(), String> {
    let (mut n, mut method, mut difference, mut fit) = (512u32, Method::Affine, 0.0f32, false);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        if a == "--difference" {
            difference = 1.0;
            continue;
        }
        if a == "--fit" {
            fit = true;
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
    if fit {
        println!("| size | cells per texel (u) | median width | median variation | median width / variation | first order at best | second order at best | seconds |");
        println!("|---|---|---|---|---|---|---|---|");
    } else {
        println!("| size | cells per texel (u) | median width | median variation | median width / variation | seconds |");
        println!("|---|---|---|---|---|---|");
    }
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
        let (mut first, mut second) = (Vec::new(), Vec::new());
        let k = 12;
        let step = 1.0 / n as f32;
        for idx in (0..n * n).step_by(97) {
            let (i, j) = (idx % n, idx / n);
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            let mut samples = Vec::with_capacity(k * k);
            for a in 0..k {
                for c in 0..k {
                    let u = (i as f64 + a as f64 / (k - 1) as f64) / n as f64;
                    let v = (j as f64 + c as f64 / (k - 1) as f64) / n as f64;
                    let x = scene.shade_dyn::<f64>(&sh, &u, &v, step, step).ci.r;
                    lo = lo.min(x);
                    hi = hi.max(x);
                    // (s, t) over the texel in [-1, 1].
                    let at = |q: usize| 2.0 * q as f64 / (k - 1) as f64 - 1.0;
                    samples.push((at(a), at(c), x));
                }
            }
            let w = b.cell(i, j).error()[0];
            var.push(hi - lo);
            width.push(w);
            if hi - lo > 1e-6 {
                ratio.push(w / (hi - lo));
                if fit {
                    // A quadratic form can be the linear one too (least
                    // squares is not minimax: past a cell its fit can hold
                    // the samples less tightly).
                    let w1 = fitted_width(1, &samples);
                    first.push(w1 / (hi - lo));
                    second.push(fitted_width(2, &samples).min(w1) / (hi - lo));
                }
            }
        }
        let fits = if fit {
            format!(" {:.2} | {:.2} |", median(&mut first), median(&mut second))
        } else {
            String::new()
        };
        println!(
            "| {size} | {:.2} | {:.4} | {:.4} | {:.2} |{fits} {:.1} |",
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
