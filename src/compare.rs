//! The compare harness: run time against error, method by method.
//!
//! [`compare`] bakes one shader on [`Scene::default`] at `size x size` texels with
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

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use affine_core::affine::{max_terms, set_max_terms, DEFAULT_MAX_TERMS};
use plotters::prelude::*;
use rayon::prelude::*;
use shaders_stdlib::shaders::Entry;
use shaders_stdlib::DynShader;

use crate::bake::{bake, edge, BakeOptions, Method};
use crate::output::{write_atomic, Canvas};
use crate::Scene;

/// The stdlib's derivative shaders with the other derivative carrier. Each is made
/// by the same `macro_rules!` source as its registry shader (in
/// `shaders_stdlib::shaders::{bump, eroded, bluemarble}`), parameters and defaults
/// included, with only `#[derivatives(...)]` switched.
pub mod twins {
    pub use shaders_stdlib::shaders::bluemarble::BluemarbleDeriv;
    pub use shaders_stdlib::shaders::bump::BumpGrad;
    pub use shaders_stdlib::shaders::eroded::ErodedGrad;
}

/// The derivative carriers of a stdlib shader that takes derivatives:
/// `[("Deriv", shader), ("Grad", shader)]`, one of them the registry's own and the
/// other its [`twins`] expansion; `None` for the shaders without a twin.
pub fn carriers(name: &str) -> Option<[(&'static str, Box<dyn DynShader>); 2]> {
    use shaders_stdlib::shaders::{bluemarble, bump, eroded};
    let pair: [(&'static str, Box<dyn DynShader>); 2] = match name {
        "bump" => [
            ("Deriv", Box::new(bump::Bump::default())),
            ("Grad", Box::new(twins::BumpGrad::default())),
        ],
        "eroded" => [
            ("Deriv", Box::new(eroded::Eroded::default())),
            ("Grad", Box::new(twins::ErodedGrad::default())),
        ],
        "bluemarble" => [
            ("Deriv", Box::new(twins::BluemarbleDeriv::default())),
            ("Grad", Box::new(bluemarble::Bluemarble::default())),
        ],
        _ => return None,
    };
    Some(pair)
}

/// What a row measures (and how the plot draws it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// One `f32` point sample per texel.
    Point,
    /// Monte Carlo with this many `f32` samples per texel.
    MonteCarlo(u32),
    /// Interval arithmetic.
    Interval,
    /// Affine arithmetic, flat, with this term cap (`0`: unbounded).
    Affine(usize),
    /// Affine arithmetic in hierarchical mode (default cap).
    Hierarchical,
    /// Affine arithmetic (default cap) with this derivative carrier (`"Deriv"` / `"Grad"`).
    Carrier(&'static str),
    /// The fixed-size affine form.
    Raa,
    /// The fixed-size form with this derivative carrier (`"Deriv"` / `"Grad"`).
    RaaCarrier(&'static str),
    /// The cascade (the default bake): `raa`, then `affine` where `raa` misses 0.01.
    Cascade,
}

impl Kind {
    /// The row's label in the table.
    pub fn label(&self) -> String {
        match self {
            Kind::Point => "point".into(),
            Kind::MonteCarlo(k) => format!("mc:{k}"),
            Kind::Interval => "interval".into(),
            Kind::Affine(0) => "affine, unbounded".into(),
            Kind::Affine(n) if *n == DEFAULT_MAX_TERMS => format!("affine, cap {n} (default)"),
            Kind::Affine(n) => format!("affine, cap {n}"),
            Kind::Hierarchical => format!("affine, hier. {HIER_THRESHOLD}"),
            Kind::Carrier(c) => format!("affine, {c}"),
            Kind::Raa => "raa".into(),
            Kind::RaaCarrier(c) => format!("raa, {c}"),
            Kind::Cascade => "cascade (default)".into(),
        }
    }

    /// Whether the row's ranges are estimates (point, Monte Carlo), not bounds.
    pub fn estimate(&self) -> bool {
        matches!(self, Kind::Point | Kind::MonteCarlo(_))
    }
}

/// The hierarchical rows' threshold.
pub const HIER_THRESHOLD: f64 = 0.01;

/// Random `f64` point samples per texel of the soundness check.
pub const CHECK_SAMPLES: u32 = 16;

/// Reference samples per texel side for the Monte Carlo miss (`16 x 16` per texel).
pub const REFERENCE_SIDE: u32 = 16;

/// The rows [`compare`] bakes for the shader called `name`, in table order.
pub fn variants(name: &str) -> Vec<Kind> {
    let mut v = vec![Kind::Point];
    v.extend([4, 16, 64, 256, 1024].map(Kind::MonteCarlo));
    v.push(Kind::Interval);
    v.extend([8, DEFAULT_MAX_TERMS, 32, 0].map(Kind::Affine));
    v.push(Kind::Hierarchical);
    v.push(Kind::Raa);
    v.push(Kind::Cascade);
    if carriers(name).is_some() {
        v.extend(["Deriv", "Grad"].map(Kind::Carrier));
        v.extend(["Deriv", "Grad"].map(Kind::RaaCarrier));
    }
    v
}

/// One row of a comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// What was measured.
    pub kind: Kind,
    /// Wall time of the bake per texel, microseconds (all threads).
    pub micros_per_texel: f64,
    /// Fraction of colour values with error `< 0.05`.
    pub within_5: f64,
    /// Fraction of colour values with error `< 0.01`.
    pub within_1: f64,
    /// Fraction of checked `f64` point samples inside their texel's range.
    pub sound: Option<f64>,
    /// Mean range width per colour value, each width clipped to 1 (colours lie in
    /// `[0, 1]`, so a wider range says no more; an unbounded one counts 1).
    pub mean_width: f64,
    /// Fraction of colour values whose range is unbounded.
    pub unbounded: f64,
    /// For estimates: the mean fraction of the dense reference range they miss.
    pub missed: Option<f64>,
    /// Shader evaluations.
    pub evaluations: u64,
    /// The RMS of the texture a user sees against the dense reference's texel
    /// means (see `rms_from_mean`).
    pub rms: f64,
}

/// The comparison of one shader.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The shader's name.
    pub shader: String,
    /// Texels per side.
    pub size: u32,
    /// The rows, in [`variants`] order.
    pub rows: Vec<Row>,
    /// Mean width of the dense reference range per texel channel.
    pub reference_width: f64,
    /// Worker threads of the bakes.
    pub threads: usize,
}

impl Report {
    /// The row of `kind`, if it was measured.
    pub fn row(&self, kind: Kind) -> Option<&Row> {
        self.rows.iter().find(|r| r.kind == kind)
    }
}

/// The dense reference of a shader: per texel and channel the `[lo, hi]` and the
/// mean of `REFERENCE_SIDE^2` `f32` point samples on a grid over the closed texel
/// (the bake's step `du = dv = 1/size`).
struct Reference {
    ranges: Vec<[[f64; 2]; 3]>,
    means: Vec<[f64; 3]>,
}

fn reference(scene: &Scene, shader: &dyn DynShader, size: u32) -> Reference {
    let du = 1.0 / size as f32;
    let q = REFERENCE_SIDE;
    let per_texel: Vec<([[f64; 2]; 3], [f64; 3])> = (0..size * size)
        .into_par_iter()
        .map(|k| {
            let (i, j) = (k % size, k / size);
            let (a0, a1) = (edge(i, size), edge(i + 1, size));
            let (b0, b1) = (edge(j, size), edge(j + 1, size));
            let mut r = [[f64::INFINITY, f64::NEG_INFINITY]; 3];
            let mut sum = [0.0; 3];
            for y in 0..q {
                for x in 0..q {
                    let u = (a0 + (a1 - a0) * x as f64 / (q - 1) as f64) as f32;
                    let v = (b0 + (b1 - b0) * y as f64 / (q - 1) as f64) as f32;
                    let c = scene.shade_dyn::<f32>(shader, &u, &v, du, du).ci;
                    for ((rc, sc), x) in r.iter_mut().zip(sum.iter_mut()).zip([c.r, c.g, c.b]) {
                        rc[0] = rc[0].min(x as f64);
                        rc[1] = rc[1].max(x as f64);
                        *sc += x as f64;
                    }
                }
            }
            (r, sum.map(|x| x / (q * q) as f64))
        })
        .collect();
    Reference {
        ranges: per_texel.iter().map(|t| t.0).collect(),
        means: per_texel.iter().map(|t| t.1).collect(),
    }
}

/// The RMS over texels and channels of the displayed texel value (its mean,
/// clipped to `[0, 1]`) minus the reference mean (clipped likewise); a NaN value
/// counts as 1 off.
fn rms_from_mean(cells: &[crate::Texel], means: &[[f64; 3]]) -> f64 {
    let (mut sum, mut n) = (0.0, 0u64);
    for (t, m) in cells.iter().zip(means) {
        for (x, r) in t.mean.iter().zip(m) {
            let d = x.clamp(0.0, 1.0) - r.clamp(0.0, 1.0);
            sum += if d.is_nan() { 1.0 } else { d * d };
            n += 1;
        }
    }
    (sum / n.max(1) as f64).sqrt()
}

/// The mean fraction of the true range an estimate misses: per texel channel with
/// `R = hull(reference, estimate)` of positive width, `1 - width(estimate) / width(R)`.
fn missed(cells: &[crate::Texel], reference: &[[[f64; 2]; 3]]) -> f64 {
    let (mut sum, mut n) = (0.0, 0u64);
    for (t, r) in cells.iter().zip(reference) {
        for ((rc, tlo), thi) in r.iter().zip(t.lo).zip(t.hi) {
            let lo = rc[0].min(tlo);
            let hi = rc[1].max(thi);
            let w = hi - lo;
            if w > 0.0 && w.is_finite() {
                sum += (1.0 - (thi - tlo) / w).max(0.0);
                n += 1;
            }
        }
    }
    if n == 0 {
        0.0
    } else {
        sum / n as f64
    }
}

/// The mean over cells and channels of `min(hi - lo, 1)` (NaN counts 1).
fn clipped_width(cells: &[crate::Texel]) -> f64 {
    let sum: f64 = cells
        .iter()
        .flat_map(|t| t.error())
        .map(|w| if w < 1.0 { w } else { 1.0 })
        .sum();
    sum / (cells.len() as f64 * 3.0).max(1.0)
}

/// Restores the term cap when dropped (also on a panic).
struct CapGuard(usize);

impl Drop for CapGuard {
    fn drop(&mut self) {
        set_max_terms(self.0);
    }
}

/// Bakes `entry` at `size x size` with every row of [`variants`] (progress bars on a
/// terminal when `progress`). The term cap is process-wide: it is set for the
/// capped rows and restored afterwards.
pub fn compare(entry: &Entry, size: u32, progress: bool) -> Report {
    let scene = Scene::default();
    let shader = (entry.make)();
    let dense = reference(&scene, shader.as_ref(), size);
    let reference = &dense.ranges;
    let reference_width = {
        let w: Vec<f64> = reference
            .iter()
            .flatten()
            .map(|r| (r[1] - r[0]).min(1.0))
            .filter(|w| w.is_finite())
            .collect();
        w.iter().sum::<f64>() / w.len().max(1) as f64
    };
    let pair = carriers(entry.name);
    let mut rows = Vec::new();
    let mut threads = 0;
    for kind in variants(entry.name) {
        let (method, threshold, cap) = match kind {
            Kind::Point => (Method::Point, None, DEFAULT_MAX_TERMS),
            Kind::MonteCarlo(k) => (Method::MonteCarlo(k), None, DEFAULT_MAX_TERMS),
            Kind::Interval => (Method::Interval, None, DEFAULT_MAX_TERMS),
            Kind::Affine(n) => (Method::Affine, None, n),
            Kind::Hierarchical => (Method::Affine, Some(HIER_THRESHOLD), DEFAULT_MAX_TERMS),
            Kind::Carrier(_) => (Method::Affine, None, DEFAULT_MAX_TERMS),
            Kind::Raa | Kind::RaaCarrier(_) => (Method::Raa, None, DEFAULT_MAX_TERMS),
            Kind::Cascade => (Method::Cascade, None, DEFAULT_MAX_TERMS),
        };
        let sh: &dyn DynShader = match (kind, &pair) {
            (Kind::Carrier(c) | Kind::RaaCarrier(c), Some(p)) => p
                .iter()
                .find(|(name, _)| *name == c)
                .map_or(shader.as_ref(), |(_, s)| s.as_ref()),
            _ => shader.as_ref(),
        };
        let o = BakeOptions {
            size,
            method,
            threshold,
            check_samples: CHECK_SAMPLES,
            progress,
            ..BakeOptions::default()
        };
        let b = {
            let _restore = CapGuard(max_terms());
            set_max_terms(cap);
            bake(&scene, sh, &o)
        };
        let s = &b.stats;
        threads = s.threads;
        rows.push(Row {
            kind,
            micros_per_texel: s.micros_per_cell,
            within_5: s.within_5,
            within_1: s.within_1,
            sound: s.sound,
            mean_width: clipped_width(&b.cells),
            unbounded: s.unbounded as f64 / (b.cells.len() as f64 * 3.0),
            missed: kind.estimate().then(|| missed(&b.cells, reference)),
            evaluations: s.evaluations,
            rms: rms_from_mean(&b.cells, &dense.means),
        });
    }
    Report {
        shader: entry.name.to_string(),
        size,
        rows,
        reference_width,
        threads,
    }
}

fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or("-".to_string(), |x| format!("{x:.digits$}"))
}

/// One shader's table in Markdown.
pub fn table(r: &Report) -> String {
    let mut s = format!(
        "| {} {}x{} | us/texel | within_5 | within_1 | sound | range missed | mean width | unbounded | evaluations | rms vs mean |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
        r.shader, r.size, r.size
    );
    for row in &r.rows {
        let _ = writeln!(
            s,
            "| {} | {:.2} | {:.4} | {:.4} | {} | {} | {:.4} | {:.4} | {} | {:.4} |",
            row.kind.label(),
            row.micros_per_texel,
            row.within_5,
            row.within_1,
            opt(row.sound, 4),
            opt(row.missed, 4),
            row.mean_width,
            row.unbounded,
            row.evaluations,
            row.rms
        );
    }
    let _ = writeln!(
        s,
        "| dense reference ({q}x{q} f32 per texel) | | | | | | {:.4} | | {} | 0 |",
        r.reference_width,
        r.size as u64 * r.size as u64 * (REFERENCE_SIDE * REFERENCE_SIDE) as u64,
        q = REFERENCE_SIDE
    );
    s
}

/// The summary over shaders: times per texel of the main methods and the ratios
/// the targets name.
pub fn summary(reports: &[Report]) -> String {
    let mut s = String::from(
        "| shader | point us | mc:256 us | interval us | affine us | raa us | cascade us | raa / point | affine / point | mc:256 / cascade | mc:256 / affine | cascade sound | mc:256 missed |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in reports {
        let t = |k: Kind| r.row(k).map_or(f64::NAN, |x| x.micros_per_texel);
        let (p, mc, i, a, f, c) = (
            t(Kind::Point),
            t(Kind::MonteCarlo(256)),
            t(Kind::Interval),
            t(Kind::Affine(DEFAULT_MAX_TERMS)),
            t(Kind::Raa),
            t(Kind::Cascade),
        );
        let _ = writeln!(
            s,
            "| {} | {p:.2} | {mc:.2} | {i:.2} | {a:.2} | {f:.2} | {c:.2} | {:.1}x | {:.1}x | {:.2}x | {:.2}x | {} | {} |",
            r.shader,
            f / p,
            a / p,
            mc / c,
            mc / a,
            opt(r.row(Kind::Cascade).and_then(|x| x.sound), 6),
            opt(r.row(Kind::MonteCarlo(256)).and_then(|x| x.missed), 3),
        );
    }
    s
}

/// The marker lines that delimit the generated section of the report file.
pub const BEGIN: &str =
    "<!-- compare:begin (written by `compare --report`; edits inside are replaced) -->";
/// The closing marker.
pub const END: &str = "<!-- compare:end -->";

/// `text` with the part between [`BEGIN`] and [`END`] replaced by `section` (the
/// markers kept), or with the markers and `section` appended when absent.
pub fn splice(text: &str, section: &str) -> String {
    let body = format!("{BEGIN}\n{}\n{END}", section.trim_end());
    match (text.find(BEGIN), text.find(END)) {
        (Some(a), Some(b)) if a < b => {
            format!("{}{body}{}", &text[..a], &text[b + END.len()..])
        }
        _ => {
            let mut t = text.trim_end().to_string();
            if !t.is_empty() {
                t.push_str("\n\n");
            }
            t.push_str(&body);
            t.push('\n');
            t
        }
    }
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next().map(str::to_string))
        .unwrap_or_else(|| "unknown".to_string())
}

/// Writes `reports` into `file` between the markers (see [`splice`]; the file is
/// created when missing) with `command` as the command that made them and `machine`
/// as a line on the machine, and one plot per shader into `bench-plots/` beside
/// it. Returns the files written.
pub fn write_report(
    file: &Path,
    reports: &[Report],
    command: &str,
    machine: &str,
) -> std::io::Result<Vec<PathBuf>> {
    let dir = file.parent().unwrap_or(Path::new("."));
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let plots = dir.join("bench-plots");
    std::fs::create_dir_all(&plots)?;
    let mut written = Vec::new();
    let mut section = String::new();
    let _ = writeln!(
        section,
        "Command: `{command}`. {machine}\n\n\
         Time per texel is the bake's wall time over all {} worker threads divided by the texels \
         (the soundness check not included); `sound` is the fraction of {CHECK_SAMPLES} random f64 \
         point samples per texel inside its range; `range missed` (estimates only) is the mean \
         fraction of a dense {q}x{q} f32 reference range per texel that the estimate misses; \
         `mean width` is the mean range width per colour value with each width clipped to 1 \
         (colours lie in [0, 1]; an unbounded range counts 1), the error the plots show against time; \
         `unbounded` the fraction of colour values with an infinite range; `rms vs mean` the RMS of \
         the texture a user sees (texel values clipped to [0, 1]) against the dense reference's \
         texel means.\n",
        reports.first().map_or(0, |r| r.threads),
        q = REFERENCE_SIDE
    );
    section.push_str(&summary(reports));
    for r in reports {
        let png = plots.join(format!("{}.png", r.shader));
        written.push(write_atomic(&png, &plot(r).png()?)?);
        let _ = write!(
            section,
            "\n#### {}\n\n{}\n![{} error against time](bench-plots/{}.png)\n",
            r.shader,
            table(r),
            r.shader,
            r.shader
        );
    }
    let old = match std::fs::read_to_string(file) {
        Ok(s) => s,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        Err(e) => return Err(e),
    };
    written.push(write_atomic(file, splice(&old, &section).as_bytes())?);
    Ok(written)
}

/// The line on the machine a report states: threads, load average, OS and CPU.
pub fn machine_line() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_string());
    format!(
        "Machine: {cpu}, {} threads, load average {} when the report was written (other builds may share it).",
        rayon::current_num_threads(),
        load_average()
    )
}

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
/// to 1, [`Row::mean_width`]) against the time per texel, both on log scales; Monte Carlo as a line (its width grows towards the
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

#[cfg(test)]
mod tests {
    use super::*;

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
