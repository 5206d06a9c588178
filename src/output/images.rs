//! The texture, the error plot with its legend, and the render on a sphere.

use super::raster::{to_u8, Canvas};
use crate::bake::mips::MipLevel;
use crate::{Bake, Scene, Sphere, Texel};

/// Image row of texel row `j` of `n`: the images show `t` upward (the north pole
/// of the figures' sphere at the top), like a map.
pub fn row_of(j: u32, n: u32) -> u32 {
    n - 1 - j
}

/// The baked texture: each texel's mean, clamped to `[0, 1]`, 8 bits per channel
/// (linear, no gamma), `t` upward.
pub fn texture(bake: &Bake) -> Canvas {
    texture_of(bake.size(), &bake.texels())
}

/// One level of a bake's mip pyramid as [`texture`] draws the bake.
pub fn mip_texture(level: &MipLevel) -> Canvas {
    texture_of(level.size, &level.texels)
}

/// `n x n` texels (row-major, row `j` along `t`) as [`texture`] draws them.
fn texture_of(n: u32, texels: &[Texel]) -> Canvas {
    let mut c = Canvas::new(n, n, [0; 3]);
    for (k, t) in texels.iter().enumerate() {
        let (i, j) = (k as u32 % n, k as u32 / n);
        c.set(i as i64, row_of(j, n) as i64, t.mean.map(to_u8));
    }
    c
}

/// The error bins of the error plot: upper end (exclusive), colour, label.
pub const ERROR_BINS: [(f64, [u8; 3], &str); 7] = [
    (0.001, [0, 0, 0], "< 0.001"),
    (0.01, [40, 70, 210], "< 0.01"),
    (0.05, [40, 170, 70], "< 0.05"),
    (0.1, [235, 215, 40], "< 0.1"),
    (0.5, [240, 125, 30], "< 0.5"),
    (f64::INFINITY, [210, 30, 30], ">= 0.5"),
    (f64::NAN, [255, 0, 255], "unbounded"),
];

/// The bin of an error (the largest channel's enclosure width).
pub fn error_bin(e: f64) -> usize {
    if !e.is_finite() {
        return ERROR_BINS.len() - 1;
    }
    ERROR_BINS
        .iter()
        .position(|(hi, _, _)| e < *hi)
        .unwrap_or(ERROR_BINS.len() - 2)
}

/// The error plot (the paper's left images): each texel coloured by the bin of its
/// error (the largest enclosure width over its channels and sample cells), with a
/// legend below giving each bin's colour and share of the texels.
pub fn error_plot(bake: &Bake) -> Canvas {
    let n = bake.size();
    let r = bake.options.rate;
    let scale: i64 = if n >= 384 { 2 } else { 1 };
    let line = 10 * scale;
    let width = n.max((30 * 8 * scale) as u32);
    let legend_h = (ERROR_BINS.len() as i64 + 2) * line + 4;
    let mut c = Canvas::new(width, n + legend_h as u32, [255; 3]);
    let mut counts = [0u64; ERROR_BINS.len()];
    for j in 0..n {
        for i in 0..n {
            let mut e: f64 = 0.0;
            for k in 0..r * r {
                let m = bake.cell(i * r + k % r, j * r + k / r).max_error();
                e = if m.is_nan() { f64::INFINITY } else { e.max(m) };
            }
            let b = error_bin(e);
            counts[b] += 1;
            c.set(i as i64, row_of(j, n) as i64, ERROR_BINS[b].1);
        }
    }
    let total = (n * n) as f64;
    let y0 = n as i64 + 4;
    let ink = [0u8; 3];
    c.text(2, y0, "error (range size) of texels", scale, ink);
    for (k, (_, colour, label)) in ERROR_BINS.iter().enumerate() {
        let y = y0 + (k as i64 + 1) * line;
        c.fill(2, y, 8 * scale, 8 * scale, *colour);
        c.line(2.0, y as f64, (1 + 8 * scale) as f64, y as f64, [128; 3]);
        let share = 100.0 * counts[k] as f64 / total;
        c.text(
            2 + 12 * scale,
            y,
            &format!("{label:<10}{share:6.2} %"),
            scale,
            ink,
        );
    }
    c
}

/// The bilinear lookup of the texture means at `(u, v)`, wrapping in `u`, clamped in `v`.
fn lookup(means: &[[f64; 3]], n: u32, u: f64, v: f64) -> [f64; 3] {
    let x = u * n as f64 - 0.5;
    let y = (v * n as f64 - 0.5).clamp(0.0, n as f64 - 1.0);
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let wrap = |i: f64| (i as i64).rem_euclid(n as i64) as u32;
    let (xa, xb) = (wrap(x0), wrap(x0 + 1.0));
    let (ya, yb) = (y0 as u32, (y0 as u32 + 1).min(n - 1));
    let at = |i: u32, j: u32| means[(j * n + i) as usize];
    let mut out = [0.0; 3];
    for (c, o) in out.iter_mut().enumerate() {
        let top = at(xa, ya)[c] * (1.0 - fx) + at(xb, ya)[c] * fx;
        let bot = at(xa, yb)[c] * (1.0 - fx) + at(xb, yb)[c] * fx;
        *o = top * (1.0 - fy) + bot * fy;
    }
    out
}

/// The baked texture on a unit sphere seen from the scene's eye (the paper's right
/// images): a ray caster with 2 x 2 samples per pixel, the texture looked up
/// bilinearly at the hit's `(u, v)` (the shading, lighting included, is in the
/// texture). `size` pixels square; the sphere fills about 85 % of the height.
pub fn sphere_render(scene: &Scene, bake: &Bake, size: u32) -> Canvas {
    let n = bake.size();
    let means: Vec<[f64; 3]> = bake.texels().iter().map(|t| t.mean).collect();
    let sphere = Sphere::default();
    let e = scene.eye().map(|x| x as f64);
    let dist = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
    let fwd = e.map(|x| -x / dist);
    // right = fwd x up(0,1,0), normalized; up' = right x fwd.
    let r = [-fwd[2], 0.0, fwd[0]];
    let rl = (r[0] * r[0] + r[2] * r[2]).sqrt().max(1e-12);
    let right = r.map(|x| x / rl);
    let up = [
        right[1] * fwd[2] - right[2] * fwd[1],
        right[2] * fwd[0] - right[0] * fwd[2],
        right[0] * fwd[1] - right[1] * fwd[0],
    ];
    let half = (1.0 / dist).asin().tan() / 0.85;
    let bg = [0.16; 3];
    let mut c = Canvas::new(size, size, [0; 3]);
    for py in 0..size {
        for px in 0..size {
            let mut acc = [0.0; 3];
            for sub in 0..4 {
                let sx = (px as f64 + 0.25 + 0.5 * (sub % 2) as f64) / size as f64 * 2.0 - 1.0;
                let sy = 1.0 - (py as f64 + 0.25 + 0.5 * (sub / 2) as f64) / size as f64 * 2.0;
                let d: [f64; 3] = [0, 1, 2].map(|k| fwd[k] + (sx * right[k] + sy * up[k]) * half);
                let dl = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                let d = d.map(|x| x / dl);
                // |e + s d|^2 = 1: s^2 + 2 (e.d) s + |e|^2 - 1 = 0.
                let b = e[0] * d[0] + e[1] * d[1] + e[2] * d[2];
                let disc = b * b - (dist * dist - 1.0);
                let col = if disc < 0.0 {
                    bg
                } else {
                    let s = -b - disc.sqrt();
                    let p = [0, 1, 2].map(|k| e[k] + s * d[k]);
                    let (u, v) = sphere.uv_of(p);
                    lookup(&means, n, u, v)
                };
                for k in 0..3 {
                    acc[k] += col[k].clamp(0.0, 1.0) / 4.0;
                }
            }
            c.set(px as i64, py as i64, acc.map(to_u8));
        }
    }
    c
}
