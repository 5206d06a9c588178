//! `SHADER_bounds.exr`: the bounds of every texel as 32-bit float channels.

use exr::math::RoundingMode;
use exr::prelude::*;

use super::images::row_of;
use crate::{Bake, Texel};

/// `x` rounded down to an `f32` (so a lower bound stays a lower bound).
pub fn f32_down(x: f64) -> f32 {
    let y = x as f32;
    if (y as f64) > x {
        y.next_down()
    } else {
        y
    }
}

/// `x` rounded up to an `f32`.
pub fn f32_up(x: f64) -> f32 {
    let y = x as f32;
    if (y as f64) < x {
        y.next_up()
    } else {
        y
    }
}

/// The EXR file of a bake, one layer of `N x N` pixels (`t` upward, as the PNGs)
/// with 15 `f32` channels: `lo.R lo.G lo.B` and `hi.*` (the enclosure, rounded
/// outward), `mean.*` (the estimate), `mean_lo.*` and `mean_hi.*` (the bound on the
/// texel mean, rounded outward). Unbounded ends are infinities.
pub fn bounds_exr(bake: &Bake) -> std::io::Result<Vec<u8>> {
    let n = bake.size() as usize;
    let texels = bake.texels();
    let texels = &texels;
    let channels = FIELDS
        .iter()
        .flat_map(|&(field, get)| {
            CHANNELS.iter().enumerate().map(move |(c, name)| {
                let samples = level_samples(n, texels, |t| get(t, c));
                AnyChannel::new(
                    format!("{field}.{name}").as_str(),
                    Levels::Singular(FlatSamples::F32(samples)),
                )
            })
        })
        .collect::<Vec<_>>();
    encode(n, bake.stats.shader.as_str(), channels)
}

/// `SHADER_mips.exr`: the bake's mip pyramid ([`Bake::mips`]) as one mip-mapped
/// layer of `N x N` pixels with the 15 channels of [`bounds_exr`], level 0 the
/// bake's texels and each further level half the side, down to `1 x 1`.
///
/// # Errors
/// If the bake has no pyramid (baked without [`BakeOptions::mips`](crate::BakeOptions::mips)).
pub fn mips_exr(bake: &Bake) -> std::io::Result<Vec<u8>> {
    if bake.mips.is_empty() {
        return Err(std::io::Error::other(
            "the bake has no mip pyramid (bake it with mips)",
        ));
    }
    let n = bake.size() as usize;
    let channels = FIELDS
        .iter()
        .flat_map(|&(field, get)| {
            CHANNELS.iter().enumerate().map(move |(c, name)| {
                let levels = bake
                    .mips
                    .iter()
                    .map(|l| {
                        FlatSamples::F32(level_samples(l.size as usize, &l.texels, |t| get(t, c)))
                    })
                    .collect();
                AnyChannel::new(
                    format!("{field}.{name}").as_str(),
                    Levels::Mip {
                        level_data: levels,
                        rounding_mode: RoundingMode::Down,
                    },
                )
            })
        })
        .collect::<Vec<_>>();
    encode(n, bake.stats.shader.as_str(), channels)
}

/// The colour channels' names.
const CHANNELS: [&str; 3] = ["R", "G", "B"];

/// One `f32` sample of a texel's channel.
type Get = fn(&Texel, usize) -> f32;

/// The five fields of a texel, each rounded so that a bound stays a bound.
const FIELDS: [(&str, Get); 5] = [
    ("lo", |t, c| f32_down(t.lo[c])),
    ("hi", |t, c| f32_up(t.hi[c])),
    ("mean", |t, c| t.mean[c] as f32),
    ("mean_lo", |t, c| f32_down(t.mean_lo[c])),
    ("mean_hi", |t, c| f32_up(t.mean_hi[c])),
];

/// The samples of `n x n` texels (row-major, row `j` along `t`) in image order:
/// pixel `k` is at image row `j`, column `i`, and shows texel row `row_of(j)`.
fn level_samples(n: usize, texels: &[Texel], get: impl Fn(&Texel) -> f32) -> Vec<f32> {
    (0..n * n)
        .map(|k| {
            let (i, j) = (k % n, k / n);
            get(&texels[row_of(j as u32, n as u32) as usize * n + i])
        })
        .collect()
}

/// One layer of `n x n` pixels named `name` with `channels`, encoded.
fn encode(
    n: usize,
    name: &str,
    channels: Vec<AnyChannel<Levels<FlatSamples>>>,
) -> std::io::Result<Vec<u8>> {
    let layer = Layer::new(
        (n, n),
        LayerAttributes::named(name),
        // RLE in 64 x 64 tiles, compressed in parallel but stored in increasing
        // line order (not in the order the tiles finished): the same bake, the
        // same bytes.
        Encoding {
            line_order: LineOrder::Increasing,
            ..Encoding::FAST_LOSSLESS
        },
        AnyChannels::sort(channels.into()),
    );
    let mut out = std::io::Cursor::new(Vec::new());
    Image::from_layer(layer)
        .write()
        .to_buffered(&mut out)
        .map_err(std::io::Error::other)?;
    Ok(out.into_inner())
}
