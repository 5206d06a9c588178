//! The error-against-time plot of one report.

use plotters::prelude::*;

use super::{Kind, Report};
use crate::output::Canvas;

/// The plot's colour per kind of row.
fn colour(k: Kind) -> RGBColor {
    match k {
        Kind::Point | Kind::MonteCarlo(_) => RGBColor(30, 90, 200),
        Kind::Interval => RGBColor(210, 40, 40),
        Kind::Affine(_) => RGBColor(20, 150, 60),
        Kind::Hierarchical => RGBColor(140, 50, 170),
        Kind::Carrier(_) => RGBColor(230, 130, 0),
        Kind::Raa | Kind::RaaCarrier(_) => RGBColor(0, 170, 190),
        Kind::Cascade => RGBColor(0, 0, 0),
    }
}

/// The short label a plot puts beside a point.
fn short(k: Kind) -> String {
    match k {
        Kind::Point => "pt".into(),
        Kind::MonteCarlo(n) => format!("mc{n}"),
        Kind::Interval => "interval".into(),
        Kind::Affine(0) => "aa unb".into(),
        Kind::Affine(n) => format!("aa {n}"),
        Kind::Hierarchical => "hier".into(),
        Kind::Carrier(c) => c.to_lowercase(),
        Kind::Raa => "raa".into(),
        Kind::RaaCarrier(c) => format!("raa {}", c.to_lowercase()),
        Kind::Cascade => "cascade".into(),
    }
}

/// The error-against-time plot of one report: the mean range width (each clipped
/// to 1, [`Row::mean_width`](super::Row::mean_width)) against the time per texel, both on log scales; Monte Carlo as a line (its width grows towards the
/// true width with the samples), the guaranteed methods as labelled points, the
/// dense reference's mean width as a dashed line. Rows with a zero or non-finite
/// width or time are left out (a log scale has no place for them).
pub fn plot(r: &Report) -> Canvas {
    const W: u32 = 800;
    const H: u32 = 520;
    let (left, right, top, bottom) = (80i32, 20i32, 40i32, 60i32);
    let pts: Vec<(Kind, f64, f64)> = r
        .rows
        .iter()
        .filter(|x| {
            x.mean_width > 0.0
                && x.mean_width.is_finite()
                && x.micros_per_texel > 0.0
                && x.micros_per_texel.is_finite()
        })
        .map(|x| (x.kind, x.micros_per_texel, x.mean_width))
        .collect();
    // Ranges from the decade below the smallest value to half a decade above the
    // largest, so that no point sits on the frame.
    let span = |vals: &mut dyn Iterator<Item = f64>| {
        let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        if lo.is_finite() && hi.is_finite() {
            (10f64.powf(lo.log10().floor()), hi * 3.0)
        } else {
            (1e-3, 1.0)
        }
    };
    let (x0, x1) = span(&mut pts.iter().map(|p| p.1));
    let refw = r.reference_width;
    let (y0, y1) = span(
        &mut pts
            .iter()
            .map(|p| p.2)
            .chain((refw > 0.0 && refw.is_finite()).then_some(refw)),
    );
    let mut buf = vec![255u8; (W * H * 3) as usize];
    let mut marks: Vec<(i32, i32, String, RGBColor)> = Vec::new();
    let mut ticks: Vec<(i32, i32, String, bool)> = Vec::new();
    {
        let root = BitMapBackend::with_buffer(&mut buf, (W, H)).into_drawing_area();
        let area = root.margin(top, bottom, left, right);
        let chart =
            ChartBuilder::on(&area).build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale());
        if let Ok(mut chart) = chart {
            let grey = RGBColor(225, 225, 225);
            let mut d = x0;
            while d <= x1 * 1.0001 {
                let _ = chart.draw_series(LineSeries::new([(d, y0), (d, y1)], grey));
                let (px, py) = chart.backend_coord(&(d, y0));
                ticks.push((px, py, decade(d), true));
                d *= 10.0;
            }
            let mut d = y0;
            while d <= y1 * 1.0001 {
                let _ = chart.draw_series(LineSeries::new([(x0, d), (x1, d)], grey));
                let (px, py) = chart.backend_coord(&(x0, d));
                ticks.push((px, py, decade(d), false));
                d *= 10.0;
            }
            let _ = chart.draw_series(LineSeries::new(
                [(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)],
                BLACK,
            ));
            if refw > 0.0 && refw.is_finite() {
                // Dashes: every other tenth of a decade of the x axis.
                let n = 10.0 * (x1 / x0).log10();
                let mut k = 0.0;
                while k < n {
                    let a = x0 * 10f64.powf(k / 10.0);
                    let b = x0 * 10f64.powf(((k + 0.5) / 10.0).min(n / 10.0));
                    let _ = chart.draw_series(LineSeries::new([(a, refw), (b, refw)], BLACK));
                    k += 1.0;
                }
                let (px, py) = chart.backend_coord(&(x0, refw));
                marks.push((px + 4, py - 10, "dense reference".into(), BLACK));
            }
            let mc: Vec<(f64, f64)> = pts
                .iter()
                .filter(|p| matches!(p.0, Kind::MonteCarlo(_)))
                .map(|p| (p.1, p.2))
                .collect();
            let _ = chart.draw_series(LineSeries::new(mc, colour(Kind::MonteCarlo(1))));
            let caps: Vec<(f64, f64)> = pts
                .iter()
                .filter(|p| matches!(p.0, Kind::Affine(_)))
                .map(|p| (p.1, p.2))
                .collect();
            let _ = chart.draw_series(LineSeries::new(caps, colour(Kind::Affine(0))));
            for (n, &(k, x, y)) in pts.iter().enumerate() {
                let c = colour(k);
                let _ = chart.draw_series(std::iter::once(Circle::new((x, y), 4, c.filled())));
                let (px, py) = chart.backend_coord(&(x, y));
                // Staggered, so that labels of nearby points overlap less.
                marks.push((px + 6, py - 7 + 10 * (n as i32 % 3), short(k), c));
            }
        }
        let _ = root.present();
    }
    let mut canvas = Canvas::new(W, H, [255; 3]);
    for (p, px) in canvas.pixels.iter_mut().zip(buf.chunks_exact(3)) {
        *p = [px[0], px[1], px[2]];
    }
    let rgb = |c: RGBColor| [c.0, c.1, c.2];
    for (x, y, s, below) in ticks {
        if below {
            canvas.text(x as i64 - 4 * s.len() as i64, y as i64 + 6, &s, 1, [0; 3]);
        } else {
            canvas.text(
                x as i64 - 8 * s.len() as i64 - 6,
                y as i64 - 4,
                &s,
                1,
                [0; 3],
            );
        }
    }
    for (x, y, s, c) in marks {
        canvas.text(x as i64, y as i64, &s, 1, rgb(c));
    }
    let title = format!("{} {}x{}", r.shader, r.size, r.size);
    canvas.text(left as i64, 10, &title, 2, [0; 3]);
    canvas.text(
        left as i64 + 16 * title.len() as i64 + 16,
        18,
        "mean range width (each clipped to 1) against time per texel",
        1,
        [0; 3],
    );
    canvas.text(
        (left + (W as i32 - left - right) / 2 - 100) as i64,
        H as i64 - 22,
        "microseconds per texel (log)",
        1,
        [0; 3],
    );
    canvas.text(4, (top - 14) as i64, "mean width (log)", 1, [0; 3]);
    let legend = [
        ("Monte Carlo (estimate)", Kind::MonteCarlo(1)),
        ("interval", Kind::Interval),
        ("affine caps", Kind::Affine(0)),
        ("hierarchical", Kind::Hierarchical),
        ("Deriv / Grad", Kind::Carrier("")),
        ("raa (fixed-size)", Kind::Raa),
        ("cascade (default)", Kind::Cascade),
    ];
    for (n, (s, k)) in legend.iter().enumerate() {
        let (x, y) = (W as i64 - 215, top as i64 + 8 + 12 * n as i64);
        canvas.fill(x, y, 8, 8, rgb(colour(*k)));
        canvas.text(x + 12, y, s, 1, rgb(colour(*k)));
    }
    canvas
}

/// `10^k` as a short label: `1e-3`, `0.01`, `0.1`, `1`, `10`, `100`, `1e3`.
fn decade(d: f64) -> String {
    let k = d.log10().round() as i32;
    match k {
        -2 => "0.01".into(),
        -1 => "0.1".into(),
        0 => "1".into(),
        1 => "10".into(),
        2 => "100".into(),
        _ => format!("1e{k}"),
    }
}
