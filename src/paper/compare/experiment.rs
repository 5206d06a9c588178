//! The experiment: the methods a comparison runs ([`variants`]), the dense reference,
//! and [`compare`], which bakes a shader with each method and measures every row.

use affine_core::affine::{max_terms, set_max_terms, DEFAULT_MAX_TERMS};
use rayon::prelude::*;
use shaders_stdlib::shaders::Entry;
use shaders_stdlib::DynShader;

use crate::bake::{bake, edge, BakeOptions, Method};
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
pub(super) fn missed(cells: &[crate::Texel], reference: &[[[f64; 2]; 3]]) -> f64 {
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
