//! The compare harness: run time against error, method by method.
//!
//! [`compare`] bakes one shader on [`Scene::default`](crate::Scene::default) at
//! `size x size` texels with
//! every method the issue lists (see [`variants`]): one `f32` point sample, Monte
//! Carlo with 4 to 1024 samples per texel, interval arithmetic, affine arithmetic with
//! the term caps 8 / 16 (the default) / 32 / unbounded, affine in hierarchical mode,
//! and, for the derivative shaders (`bump`, `eroded`, `bluemarble`), affine with
//! divided differences (`Deriv`) against automatic differentiation (`Grad`). Each
//! row holds the time per texel, `within_5`, `within_1`, `sound` (the bake's check
//! with 16 random `f64` point samples per texel) and the mean range width.
//!
//! Point and Monte Carlo ranges are estimates. Their row also says how much of the
//! true range they miss: a dense reference of `16 x 16` `f32` point samples per
//! texel (a grid over the closed texel, corners included) is taken as the true
//! range `R` (hulled with the estimate itself), and the missed fraction of a texel
//! channel is `1 - width(estimate) / width(R)`, averaged over the texel channels
//! whose `R` is not a single value. The reference is `f32`, the precision Monte
//! Carlo samples in, so a constant region is constant in both and misses nothing.
//!
//! [`write_report`] puts the tables into a Markdown file between two marker
//! comments (replacing what was there) and draws one error-against-time plot per
//! shader ([`plot`]) into `bench-plots/SHADER.png` beside it.
//!
//! The carrier of a shader is fixed when `shader!` expands it (`#[derivatives(grad)]`
//! or the default `Deriv`), so the other carrier runs a twin: [`twins`] names the
//! stdlib's second expansions of `bump`, `eroded` and `bluemarble`, made from the
//! same source with only that attribute switched.
//!
//! One concern per file: `experiment.rs` runs the methods and measures the rows,
//! `report.rs` writes the tables and the report file, `plot.rs` draws the plots; this
//! file re-exports them and holds [`run`], which drives all three.

use std::path::Path;

use shaders_stdlib::shaders::Entry;

mod experiment;
mod plot;
mod report;

pub use experiment::{
    carriers, compare, twins, variants, Kind, Report, Row, CHECK_SAMPLES, HIER_THRESHOLD,
    REFERENCE_SIDE,
};
pub use plot::plot;
pub use report::{machine_line, splice, summary, table, write_report, BEGIN, END};

/// Runs [`compare`] on each entry, printing each table as it finishes; with
/// `report`, writes them there too ([`write_report`]), naming `command`.
pub fn run(
    entries: &[&Entry],
    size: u32,
    report: Option<&Path>,
    command: &str,
) -> std::io::Result<Vec<Report>> {
    let mut reports = Vec::new();
    for e in entries {
        let r = compare(e, size, true);
        println!("{}", table(&r));
        reports.push(r);
    }
    println!("point and mc:K give estimates, not bounds: their 'sound' is how often the estimated range holds the samples, 'range missed' how much of the dense reference range they miss.");
    if let Some(file) = report {
        for f in write_report(file, &reports, command, &machine_line())? {
            println!("wrote {}", f.display());
        }
    }
    Ok(reports)
}

#[cfg(test)]
mod tests {
    use super::experiment::missed;
    use super::*;
    use crate::Scene;

    #[test]
    fn splice_replaces_between_markers_and_appends_otherwise() {
        let once = splice("# B\n\ntext\n", "table 1");
        assert!(once.starts_with("# B\n\ntext\n\n"));
        assert!(once.contains(&format!("{BEGIN}\ntable 1\n{END}")));
        let twice = splice(&format!("{once}after\n"), "table 2");
        assert!(twice.contains("table 2") && !twice.contains("table 1"));
        assert!(twice.starts_with("# B\n\ntext\n\n") && twice.ends_with("after\n"));
        assert_eq!(twice.matches(BEGIN).count(), 1);
    }

    #[test]
    fn missed_fraction_of_the_reference() {
        let mut t = crate::Texel::exact([0.5; 3]);
        t.lo = [0.0, 0.5, 0.25];
        t.hi = [1.0, 0.5, 0.75];
        // Channel 0 holds the whole reference; channel 1 is a point inside a
        // width-1 reference (misses all); channel 2 holds half of it.
        let r = [[[0.0, 1.0]; 3]];
        assert!((missed(&[t], &r) - 0.5).abs() < 1e-12);
        // A constant reference (width 0) the estimate holds counts nothing.
        let r = [[[0.5, 0.5], [0.5, 0.5], [0.5, 0.5]]];
        let e = crate::Texel::exact([0.5; 3]);
        assert_eq!(missed(&[e], &r), 0.0);
    }

    #[test]
    fn carriers_are_deriv_then_grad() {
        use shaders_stdlib::DerivKind;
        for name in ["bump", "eroded", "bluemarble"] {
            let [(d, ds), (g, gs)] = carriers(name).unwrap();
            assert_eq!((d, g), ("Deriv", "Grad"));
            assert_eq!(ds.needs().kind, DerivKind::Deriv, "{name}");
            assert_eq!(gs.needs().kind, DerivKind::Grad, "{name}");
            assert!(!ds.needs().deriv.is_empty() && !gs.needs().deriv.is_empty());
        }
        assert!(carriers("wood").is_none());
    }

    #[test]
    fn twins_match_their_originals_on_points() {
        let scene = Scene::default();
        for name in ["bump", "eroded", "bluemarble"] {
            let [(_, d), (_, g)] = carriers(name).unwrap();
            for k in 0..20 {
                let (u, v) = (0.05 + 0.045 * k as f32, 0.1 + 0.04 * k as f32);
                let (u, v, h) = (u as f64, v as f64, 1.0 / 8192.0);
                let a = scene.shade_dyn::<f64>(d.as_ref(), &u, &v, h, h).ci;
                let b = scene.shade_dyn::<f64>(g.as_ref(), &u, &v, h, h).ci;
                // Divided differences and exact derivatives differ by O(du): with a
                // small step the shaded colours agree closely, not bit for bit.
                for (x, y) in [(a.r, b.r), (a.g, b.g), (a.b, b.b)] {
                    assert!((x - y).abs() < 0.02, "{name} at ({u}, {v}): {x} vs {y}");
                }
            }
        }
    }

    #[test]
    fn compare_rows_are_sound_and_estimates_miss() {
        let e = shaders_stdlib::shaders::find("bump").unwrap();
        let r = compare(e, 4, false);
        assert_eq!(r.rows.len(), variants("bump").len());
        for row in &r.rows {
            if row.kind.estimate() {
                let m = row.missed.unwrap();
                assert!((0.0..=1.0).contains(&m), "{:?}", row);
            } else {
                assert_eq!(row.sound, Some(1.0), "{:?}", row);
                assert!(row.missed.is_none());
            }
        }
        // One sample per texel cannot see the range; 1024 see most of it.
        let m = |k| r.row(k).unwrap().missed.unwrap();
        assert!(m(Kind::Point) > m(Kind::MonteCarlo(1024)));
        let png = plot(&r).png().unwrap();
        assert_eq!(&png[1..4], b"PNG");
    }
}
