//! `SHADER_bounds.exr`: the bounds of every texel as 32-bit float channels.

use exr::prelude::*;

use super::images::row_of;
use crate::Bake;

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
    let pixel = |k: usize| {
        let (i, j) = (k % n, k / n);
        // Output pixel k is at image row j, column i; it shows texel row row_of(j).
        &texels[row_of(j as u32, n as u32) as usize * n + i]
    };
    let names = ["R", "G", "B"];
    let mut channels = Vec::new();
    type Get = fn(&crate::Texel, usize) -> f32;
    let fields: [(&str, Get); 5] = [
        ("lo", |t, c| f32_down(t.lo[c])),
        ("hi", |t, c| f32_up(t.hi[c])),
        ("mean", |t, c| t.mean[c] as f32),
        ("mean_lo", |t, c| f32_down(t.mean_lo[c])),
        ("mean_hi", |t, c| f32_up(t.mean_hi[c])),
    ];
    for (field, get) in fields {
        for (c, name) in names.iter().enumerate() {
            let samples: Vec<f32> = (0..n * n).map(|k| get(pixel(k), c)).collect();
            channels.push(AnyChannel::new(
                format!("{field}.{name}").as_str(),
                FlatSamples::F32(samples),
            ));
        }
    }
    let layer = Layer::new(
        (n, n),
        LayerAttributes::named(bake.stats.shader.as_str()),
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
