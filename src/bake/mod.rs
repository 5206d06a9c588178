//! Baking a shader into a texture with guaranteed per-texel bounds.
//!
//! An `N x N` texture over `(s, t)` in `[0, 1]^2`: texel `(i, j)` covers
//! `[i/N, (i+1)/N] x [j/N, (j+1)/N]` (`j` along `t`). Each texel is evaluated on a
//! [`Method`] (by default the cascade: [`Raa`], then [`Affine`] where it can still
//! help) and stored as a [`Texel`]: its value (the affine centre, or where the mean
//! bound is wide the average of stratified point samples clamped into it: see
//! [`estimate`]), its enclosure, and a guaranteed bound on its *mean* (see [`restrict`]).
//!
//! - **Flat mode** evaluates every cell. With `rate = R > 1` every texel is split into
//!   `R x R` sample cells (the paper's "sampled at twice the rate" is `R = 2`); the
//!   statistics count the sample cells and the texel merges its cells
//!   ([`Texel::merge`]). The derivative steps stay one texel, `du = dv = 1/N`, so the
//!   shaded function (e.g. blue marble's octave count) does not change with `R`.
//! - **Hierarchical mode** (`threshold = Some(E)`, paper section 1) starts from blocks
//!   of `16 x 16` sample cells and evaluates each over its whole area; every cell whose
//!   *restricted* form (tighter than the block's enclosure) has every channel's error
//!   below `E` takes it, and the others go on in smaller blocks, down to single sample
//!   cells (evaluated exactly as in flat mode); a coarse interval block gives every
//!   cell its own enclosure. `hier.rs` has the split rule;
//!   [`Stats::evaluations_saved`] counts what it saved.
//! - Tiles of `16 x 16` sample cells run in parallel (rayon); every value depends
//!   only on its cell's coordinates and the seed, so 1 and N threads give the same
//!   bake bit for bit. A progress bar shows on a terminal when asked for.
//! - **Shards** ([`shard`]): the same tiles dealt to `N` processes or machines in
//!   contiguous ranges, each baked on its own, then merged into the same bake bit
//!   for bit ([`fingerprint`] tells the shards of one bake from another's).
//! - The **soundness check** takes `check_samples` random `f64` point samples per
//!   sample cell (with the bake's `du`, `dv`) and counts the colour values inside the
//!   cell's enclosure, widened by `1e-9 * (1 + |x|)` for the `f64` evaluation's own
//!   rounding. `f64` rather than `f32` samples: `f32` rounding differs from the exact
//!   real result by about `1e-7` relative, more than a tight enclosure's width.

mod check;
pub mod estimate;
pub mod fingerprint;
pub mod floor;
mod hier;
mod memo;
pub mod mips;
mod pilot;
mod refine;
pub mod rng;
mod run;
pub mod shard;
mod spread;
mod texel;

use std::fmt;
use std::io::IsTerminal;
use std::str::FromStr;
use std::sync::Mutex;

use affine_core::{affine::Affine, Interval, Raa};
use serde::Serialize;
use shaders_stdlib::{AngleMemo, DynShader};

use crate::Scene;
use spread::LazySpread;
pub use texel::{affine_texel, interval_texel, raa_texel, restrict, InputSymbol, Texel};

/// How a texel is evaluated.
///
/// Spelled as on the command line:
///
/// ```
/// use affine_shaders::Method;
/// assert_eq!("mc:16".parse::<Method>(), Ok(Method::MonteCarlo(16)));
/// assert_eq!(Method::Affine.to_string(), "affine");
/// assert!(Method::Interval.guaranteed() && !Method::Point.guaranteed());
/// assert!("fast".parse::<Method>().unwrap_err().contains("valid methods"));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// One `f32` point sample at the cell centre (no bound at all).
    Point,
    /// `K` random `f32` point samples: their average and their range (estimates).
    MonteCarlo(u32),
    /// Interval arithmetic: guaranteed, no correlations.
    Interval,
    /// Affine arithmetic: guaranteed, first-order correlations kept.
    Affine,
    /// The fixed-size affine form [`Raa`]: guaranteed, the correlation with the
    /// texel's `u` and `v` kept, every other error in one term.
    Raa,
    /// `raa` on every cell; on the cells where some channel's enclosure is at
    /// least [`CASCADE_THRESHOLD`] wide (or the bake's threshold when
    /// hierarchical), `interval` where the form's error term is a quarter of
    /// that width or more (intervals carry no linearization error: on high
    /// octaves of turbulence they are often the narrower), then `affine` where
    /// some channel is still at least the threshold (or 5 times it) wide and the
    /// sparse form may get it under that (its part along the inputs is not
    /// already at the limit, and the `f64` values at a 3 x 3 grid over the
    /// cell do not already spread over it: [`spread`]); per channel the
    /// intersection of the guaranteed results. The default.
    ///
    /// Shaders whose derivatives are divided differences (`Deriv`, the default
    /// of `calculatenormal`, `Du`, ...) go to `affine` directly (then `interval`
    /// where it is still too wide): `f(u + du) - f(u)`
    /// divides the *uncorrelated* error of two evaluations by `du`, and `raa` keeps
    /// every intermediate error uncorrelated. Measured at 512^2: `raa` alone gives
    /// `within_5` 0.57 on bump and 0.03 on eroded where `affine` gives 0.93 and
    /// 0.09, so its stage would cost time and almost never pass. `Grad` shaders
    /// (blue marble) keep both stages.
    Cascade,
}

/// The enclosure width from which a cascade bake re-evaluates a flat cell with
/// the sparse affine form (the `within_1` limit of the statistics).
pub const CASCADE_THRESHOLD: f64 = 0.01;

impl Method {
    /// The valid spellings, for messages.
    pub const CHOICES: &'static str =
        "point, mc:K (K from 1 to 65536), interval, affine, raa, cascade";

    /// Whether the method's enclosures are guaranteed.
    pub fn guaranteed(&self) -> bool {
        matches!(
            self,
            Method::Interval | Method::Affine | Method::Raa | Method::Cascade
        )
    }

    /// Shader evaluations per cell.
    pub fn evaluations_per_cell(&self) -> u64 {
        match self {
            Method::MonteCarlo(k) => *k as u64,
            _ => 1,
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Method::Point => write!(f, "point"),
            Method::MonteCarlo(k) => write!(f, "mc:{k}"),
            Method::Interval => write!(f, "interval"),
            Method::Affine => write!(f, "affine"),
            Method::Raa => write!(f, "raa"),
            Method::Cascade => write!(f, "cascade"),
        }
    }
}

impl FromStr for Method {
    type Err = String;

    /// `point`, `mc:K` (`1 <= K <= 65536`), `interval`, `affine`, `raa`,
    /// `cascade`; the error names
    /// the valid choices.
    fn from_str(s: &str) -> Result<Method, String> {
        let bad = || {
            format!(
                "invalid method '{s}': valid methods are {}",
                Method::CHOICES
            )
        };
        match s {
            "point" => Ok(Method::Point),
            "interval" => Ok(Method::Interval),
            "affine" => Ok(Method::Affine),
            "raa" => Ok(Method::Raa),
            "cascade" => Ok(Method::Cascade),
            _ => {
                let k = s.strip_prefix("mc:").ok_or_else(bad)?;
                match k.parse::<u32>() {
                    Ok(k) if (1..=65536).contains(&k) => Ok(Method::MonteCarlo(k)),
                    _ => Err(bad()),
                }
            }
        }
    }
}

/// What to bake and how.
///
/// Hierarchical mode needs a guaranteed method; [`BakeOptions::validate`] says why
/// options cannot be baked:
///
/// ```
/// use affine_shaders::prelude::*;
/// use affine_shaders::shaders_stdlib::shaders::find;
///
/// let flat = BakeOptions { size: 32, check_samples: 0, ..BakeOptions::default() };
/// let hier = BakeOptions { threshold: Some(0.01), ..flat.clone() };
/// assert!(hier.validate().is_ok());
/// assert!(BakeOptions { method: Method::Point, ..hier.clone() }.validate().is_err());
///
/// let screen = (find("screen").unwrap().make)();
/// let b = bake(&Scene::default(), screen.as_ref(), &hier);
/// assert_eq!(b.stats.mode, "hierarchical");
/// assert_eq!(b.stats.flat_evaluations, 32 * 32);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct BakeOptions {
    /// Texels per side, `N`.
    pub size: u32,
    /// The method.
    pub method: Method,
    /// `Some(E)`: hierarchical mode with error threshold `E` (guaranteed methods only).
    pub threshold: Option<f64>,
    /// Sample cells per texel side (1 = one evaluation region per texel).
    pub rate: u32,
    /// Random `f64` point samples per sample cell for the soundness check (0: none).
    pub check_samples: u32,
    /// Worker threads (`None`: rayon's default).
    pub threads: Option<usize>,
    /// Show a progress bar (only when stderr is a terminal).
    pub progress: bool,
    /// The seed of every random sample (Monte Carlo and the check).
    pub seed: u64,
    /// Sub-texel refinement: the most sub-cells per cell side (1: none; 2, 4 or
    /// 8, guaranteed methods only). A cell whose enclosure misses the limit (the
    /// threshold, else [`CASCADE_THRESHOLD`]) is re-evaluated as `2 x 2` parts with
    /// its own derivative step, those that miss again likewise, down to this many
    /// per side (see `refine.rs` for the rule).
    pub refine: u32,
    /// Also build the mip pyramid ([`mips`]): every level from the bake's
    /// `size x size` down to `1 x 1`, each texel with its enclosure and the
    /// guaranteed bound on its mean. Needs a power-of-two size.
    pub mips: bool,
}

impl Default for BakeOptions {
    /// 64 x 64, cascade, flat, rate 1, 4 check samples per texel, seed 1, no
    /// refinement, no pyramid.
    fn default() -> BakeOptions {
        BakeOptions {
            size: 64,
            method: Method::Cascade,
            threshold: None,
            rate: 1,
            check_samples: 4,
            threads: None,
            progress: false,
            seed: 1,
            refine: 1,
            mips: false,
        }
    }
}

impl BakeOptions {
    /// Why these options cannot be baked, if they cannot.
    pub fn validate(&self) -> Result<(), String> {
        if !(1..=MAX_SIZE).contains(&self.size) {
            return Err(format!(
                "size {} is out of range: use 1 to {MAX_SIZE}",
                self.size
            ));
        }
        if ![1, 2, 4, 8].contains(&self.refine) {
            return Err(format!(
                "refine {} is out of range: use 1 (none), 2, 4 or 8",
                self.refine
            ));
        }
        if self.refine > 1 && !self.method.guaranteed() {
            return Err(format!(
                "refine needs a guaranteed method (interval, affine, raa, cascade), not {}",
                self.method
            ));
        }
        if !(1..=8).contains(&self.rate) {
            return Err(format!("rate {} is out of range: use 1 to 8", self.rate));
        }
        if self.size as u64 * self.rate as u64 > MAX_SIZE as u64 * 2 {
            return Err(format!(
                "size {} at rate {} is too many samples: size x rate must be at most {}",
                self.size,
                self.rate,
                MAX_SIZE * 2
            ));
        }
        if let Some(e) = self.threshold {
            if !(e.is_finite() && e > 0.0) {
                return Err(format!(
                    "invalid threshold '{e}': use a positive number such as 0.01"
                ));
            }
            if !self.method.guaranteed() {
                return Err(format!(
                    "a threshold (hierarchical mode) needs a guaranteed method: interval, affine, raa or cascade, not {}",
                    self.method
                ));
            }
        }
        if self.mips && !mips::pyramid_size_ok(self.size) {
            return Err(format!(
                "mips need a power-of-two size (such as 256 or 512), not {}",
                self.size
            ));
        }
        if self.threads == Some(0) {
            return Err("threads must be at least 1".to_string());
        }
        Ok(())
    }
}

/// The largest texture side accepted.
pub const MAX_SIZE: u32 = 4096;

/// Sample cells per tile side (and the hierarchical root cell).
pub const TILE: u32 = 16;

/// The statistics of a bake (`SHADER_stats.json`; README.md, *Baking*).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Stats {
    /// The shader's name.
    pub shader: String,
    /// The method, as spelled on the command line.
    pub method: String,
    /// `"flat"` or `"hierarchical"`.
    pub mode: String,
    /// Texels per side.
    pub size: u32,
    /// Sample cells per texel side.
    pub rate: u32,
    /// The most sub-cells per cell side of the refinement (1: none).
    pub refine: u32,
    /// The hierarchical threshold, if any.
    pub threshold: Option<f64>,
    /// Fraction of colour values (sample cells x channels) with error `< 0.05`.
    pub within_5: f64,
    /// Fraction of colour values with error `< 0.01`.
    pub within_1: f64,
    /// Fraction of checked point samples (colour values) inside their cell's
    /// enclosure; `null` when no sample was checked.
    pub sound: Option<f64>,
    /// The precision of the soundness check's point samples.
    pub sound_precision: String,
    /// How many colour values the check compared.
    pub checked: u64,
    /// Mean enclosure width over the bounded colour values.
    pub mean_error: f64,
    /// Mean width of the bound on the texel mean over the bounded colour values.
    pub mean_bound_width: f64,
    /// Colour values whose enclosure is unbounded.
    pub unbounded: u64,
    /// Shader evaluations done (every stage).
    pub evaluations: u64,
    /// Of those, the cascade's second-stage evaluations on the sparse affine
    /// form (0 for the other methods).
    pub fallback_evaluations: u64,
    /// Of those, the cascade's interval-stage evaluations (0 for the other methods).
    pub interval_evaluations: u64,
    /// Of those, the evaluations of sub-cells (refinement; 0 without it).
    pub refine_evaluations: u64,
    /// Shader evaluations flat mode would do (cells x evaluations per cell).
    pub flat_evaluations: u64,
    /// `f32` point samples taken for the texel values where the mean bound is wide
    /// ([`estimate`]; included in `seconds`).
    pub estimate_samples: u64,
    /// `flat_evaluations - evaluations` (negative when subdivision cost more).
    pub evaluations_saved: i64,
    /// Wall time of the bake (not the check), seconds; for a merged sharded bake
    /// ([`shard::merge`]) the sum over its shards. This and the next three fields
    /// are the run's own: the only ones that differ between two runs of a bake.
    pub seconds: f64,
    /// `seconds` per sample cell, in microseconds (the run's own).
    pub micros_per_cell: f64,
    /// Wall time of the soundness check, seconds; for a merged bake the sum over
    /// its shards (the run's own).
    pub check_seconds: f64,
    /// Worker threads used; for a merged bake the most any shard used (the run's own).
    pub threads: usize,
    /// With [`BakeOptions::mips`], the statistics of every level of the pyramid,
    /// finest first (absent from the file otherwise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub levels: Option<Vec<mips::LevelStats>>,
}

/// A baked texture.
#[derive(Clone, Debug)]
pub struct Bake {
    /// The options it was baked with.
    pub options: BakeOptions,
    /// `M x M` sample cells (`M = size * rate`), row-major, row `j` along `t`.
    pub cells: Vec<Texel>,
    /// Its statistics.
    pub stats: Stats,
    /// With [`BakeOptions::mips`], the pyramid's levels, finest (`size x size`)
    /// first, `1 x 1` last; empty otherwise.
    pub mips: Vec<mips::MipLevel>,
}

impl Bake {
    /// Texels per side.
    pub fn size(&self) -> u32 {
        self.options.size
    }

    /// Sample cells per side.
    pub fn cells_per_side(&self) -> u32 {
        self.options.size * self.options.rate
    }

    /// Sample cell `(i, j)`.
    pub fn cell(&self, i: u32, j: u32) -> &Texel {
        &self.cells[(j * self.cells_per_side() + i) as usize]
    }

    /// Texel `(i, j)`: its sample cells merged ([`Texel::merge`]).
    pub fn texel(&self, i: u32, j: u32) -> Texel {
        let r = self.options.rate;
        let parts: Vec<Texel> = (0..r * r)
            .map(|k| *self.cell(i * r + k % r, j * r + k / r))
            .collect();
        Texel::merge(&parts)
    }

    /// Every texel, row-major.
    pub fn texels(&self) -> Vec<Texel> {
        let n = self.size();
        (0..n * n).map(|k| self.texel(k % n, k / n)).collect()
    }
}

/// The evaluation context of one bake.
pub(crate) struct Ctx<'a> {
    pub scene: &'a Scene,
    pub shader: &'a dyn DynShader,
    /// Sample cells per side.
    pub m: u32,
    /// The derivative step, one texel.
    pub du: f32,
    pub method: Method,
    pub seed: u64,
    /// The width from which a cascade cell gets its second stage.
    pub cascade_threshold: f64,
    /// Whether a cascade skips its first stage: shaders whose derivatives are
    /// divided differences (see [`Method::Cascade`]).
    pub cascade_sparse_only: bool,
    /// Sub-cells per side a cell may be refined into (1: none).
    pub refine: u32,
    /// The enclosure width a refined cell aims under.
    pub refine_limit: f64,
    /// The sphere's angle functions of the `raa` stage's recent rows and columns
    /// (the same results, computed once: [`AngleMemo`]). Each worker thread
    /// takes its own context ([`Ctx::for_worker`]), so the lock is never
    /// contended.
    pub angles: Mutex<AngleMemo<Raa>>,
    /// The cells' staged results already made by a bake of the same cells
    /// ([`memo`]): looked up, and filled, by [`Ctx::cell_counted`].
    pub memo: Option<&'a memo::CellMemo>,
    /// The pilot sample of the cells ([`pilot`]): the fraction of a `raa`
    /// error term the cascade's gate supposes its sparse stage leaves on a
    /// whole cell (0, the whole term removable, where none was measured).
    pub pilot: pilot::Pilot,
}

/// The parameter value of grid line `k` of `m`: `k / m`, the same f64 everywhere
/// (flat and hierarchical cells share their edges bit for bit).
pub(crate) fn edge(k: u32, m: u32) -> f64 {
    k as f64 / m as f64
}

impl<'a> Ctx<'a> {
    /// The context of a bake of `shader` in `scene` with `options`, with its
    /// cascade's pilot measured.
    pub(crate) fn new(
        scene: &'a Scene,
        shader: &'a dyn DynShader,
        options: &BakeOptions,
    ) -> Ctx<'a> {
        let mut ctx = Ctx::unpiloted(scene, shader, options);
        ctx.measure_pilot();
        ctx
    }

    /// [`Ctx::new`] before its pilot.
    fn unpiloted(scene: &'a Scene, shader: &'a dyn DynShader, options: &BakeOptions) -> Ctx<'a> {
        Ctx {
            scene,
            shader,
            m: options.size * options.rate,
            du: 1.0 / options.size as f32,
            method: options.method,
            seed: options.seed,
            cascade_threshold: options.threshold.unwrap_or(CASCADE_THRESHOLD),
            cascade_sparse_only: {
                let needs = shader.needs();
                needs.kind == shaders_stdlib::DerivKind::Deriv && !needs.deriv.is_empty()
            },
            refine: options.refine,
            refine_limit: options.threshold.unwrap_or(CASCADE_THRESHOLD),
            angles: Mutex::new(AngleMemo::new()),
            memo: None,
            pilot: pilot::Pilot::default(),
        }
    }

    /// The cascade's pilot of these cells ([`pilot`]); none for other methods.
    fn measure_pilot(&mut self) {
        self.pilot = if self.method == Method::Cascade {
            pilot::measure(self)
        } else {
            pilot::Pilot::default()
        };
    }

    /// The same context taking and keeping its cells in `memo` (which fits it).
    fn with_memo(self, memo: Option<&'a memo::CellMemo>) -> Ctx<'a> {
        debug_assert!(memo.is_none_or(|m| m.fits(&self)));
        Ctx { memo, ..self }
    }

    /// The same context with an empty memo of its own, for one worker thread.
    pub(crate) fn for_worker(&self) -> Ctx<'a> {
        Ctx {
            angles: Mutex::new(AngleMemo::new()),
            ..*self
        }
    }
}

impl Ctx<'_> {
    fn span(&self, k0: u32, k1: u32) -> [f64; 2] {
        [edge(k0, self.m), edge(k1, self.m)]
    }

    /// The colour of a point sample in `f32`.
    fn point(&self, u: f64, v: f64) -> [f64; 3] {
        let r =
            self.scene
                .shade_dyn::<f32>(self.shader, &(u as f32), &(v as f32), self.du, self.du);
        [r.ci.r as f64, r.ci.g as f64, r.ci.b as f64]
    }

    /// The colour of a point sample in `f64` (the soundness check).
    pub(crate) fn point_f64(&self, u: f64, v: f64) -> [f64; 3] {
        let r = self
            .scene
            .shade_dyn::<f64>(self.shader, &u, &v, self.du, self.du);
        [r.ci.r, r.ci.g, r.ci.b]
    }

    /// The interval colour over cells `[i0, i1) x [j0, j1)`.
    pub(crate) fn interval(&self, i: [u32; 2], j: [u32; 2]) -> [Interval; 3] {
        self.interval_at(self.span(i[0], i[1]), self.span(j[0], j[1]))
    }

    /// The interval colour over the region `[a0, a1] x [b0, b1]`.
    fn interval_at(&self, [a0, a1]: [f64; 2], [b0, b1]: [f64; 2]) -> [Interval; 3] {
        let u = Interval::new(a0, a1);
        let v = Interval::new(b0, b1);
        let r = self.scene.shade_dyn(self.shader, &u, &v, self.du, self.du);
        [r.ci.r, r.ci.g, r.ci.b]
    }

    /// The affine colour over cells `[i0, i1) x [j0, j1)` and its input symbols.
    pub(crate) fn affine(
        &self,
        i: [u32; 2],
        j: [u32; 2],
    ) -> ([Affine; 3], InputSymbol, InputSymbol) {
        self.affine_at(self.span(i[0], i[1]), self.span(j[0], j[1]))
    }

    /// The affine colour over the region `[a0, a1] x [b0, b1]` and its input symbols.
    fn affine_at(
        &self,
        [a0, a1]: [f64; 2],
        [b0, b1]: [f64; 2],
    ) -> ([Affine; 3], InputSymbol, InputSymbol) {
        let u = Affine::from_range(a0, a1);
        let v = Affine::from_range(b0, b1);
        let (su, sv) = (InputSymbol::of(&u), InputSymbol::of(&v));
        let r = self.scene.shade_dyn(self.shader, &u, &v, self.du, self.du);
        let c = r.ci;
        ([c.r, c.g, c.b], su, sv)
    }

    /// The fixed-size colour over cells `[i0, i1) x [j0, j1)` and its inputs.
    pub(crate) fn raa(&self, i: [u32; 2], j: [u32; 2]) -> ([Raa; 3], InputSymbol, InputSymbol) {
        self.raa_at(self.span(i[0], i[1]), self.span(j[0], j[1]))
    }

    /// The fixed-size colour over the region `[a0, a1] x [b0, b1]` and its inputs.
    fn raa_at(
        &self,
        [a0, a1]: [f64; 2],
        [b0, b1]: [f64; 2],
    ) -> ([Raa; 3], InputSymbol, InputSymbol) {
        let u = Raa::from_range_u(a0, a1);
        let v = Raa::from_range_v(b0, b1);
        let (su, sv) = (InputSymbol::of_raa(&u), InputSymbol::of_raa(&v));
        let mut angles = self.angles.lock().unwrap_or_else(|e| e.into_inner());
        let r = self
            .scene
            .shade_dyn_memo(self.shader, &u, &v, self.du, self.du, &mut angles);
        let c = r.ci;
        ([c.r, c.g, c.b], su, sv)
    }

    /// The region `a x b` on the sparse affine form.
    fn affine_region(&self, a: [f64; 2], b: [f64; 2]) -> Texel {
        let (ci, su, sv) = self.affine_at(a, b);
        affine_texel([&ci[0], &ci[1], &ci[2]], &su, &sv, a, b)
    }

    /// The region `a x b` on the fixed-size form.
    fn raa_region(&self, a: [f64; 2], b: [f64; 2]) -> Texel {
        let (ci, su, sv) = self.raa_at(a, b);
        raa_texel([&ci[0], &ci[1], &ci[2]], &su, &sv, a, b)
    }

    /// The cascade's interval stage: where some channel of `t` is not below the
    /// cascade's threshold, the region on intervals as well, and per channel the
    /// tighter of the two (both are sound). Intervals lose every correlation but
    /// also carry none of the affine forms' linearization error, so on the
    /// turbulence of high octaves they are often the narrower (measured at 128^2:
    /// stripes `within_5` 0.388 on `interval` against 0.110 on the two affine
    /// stages), at a fraction of an affine evaluation's cost.
    fn with_interval(
        &self,
        t: Texel,
        mut evals: Evals,
        a: [f64; 2],
        b: [f64; 2],
    ) -> (Texel, Evals) {
        let misses = (0..3).any(|c| {
            let w = t.hi[c] - t.lo[c];
            w >= self.cascade_threshold || w.is_nan()
        });
        if !misses {
            return (t, evals);
        }
        evals.total += 1;
        evals.interval += 1;
        (
            Texel::tighter(&t, &interval_texel(self.interval_at(a, b))),
            evals,
        )
    }

    /// The region `a x b` (a cell or a part of one, with the bake's derivative
    /// step) on a guaranteed method, with the evaluations it took.
    pub(crate) fn region_counted(&self, a: [f64; 2], b: [f64; 2]) -> (Texel, Evals) {
        self.staged(a, b, None)
    }

    /// [`Ctx::region_counted`]; with a `gate` (the region's sampled spread, for
    /// whole cells) a cascade skips its sparse stage where the spread shows that
    /// stage cannot bring any bounded channel under a limit it misses
    /// ([`spread`]): there the `raa` and interval stages' sound result is kept
    /// (measured at 256^2: mean bound width granite +3 %, blue marble +0.5 %).
    /// Parts of a refined cell take no gate: a part that cannot pass on its own
    /// still narrows the cell's hull. Divided-difference shaders take none
    /// either: there `raa` and intervals are far looser than the sparse form
    /// (bump's mean bound width 0.107 -> 0.284 with `raa` on its gated cells,
    /// 6.6 with intervals), and the bounds' tightness comes first.
    fn staged(&self, a: [f64; 2], b: [f64; 2], gate: Option<&mut LazySpread>) -> (Texel, Evals) {
        let thr = self.cascade_threshold;
        match self.method {
            Method::Cascade if self.cascade_sparse_only => {
                // Whole cells skip the interval stage where the pilot found it
                // brings none under a limit.
                if gate.is_some() && self.pilot.skip_interval {
                    return (self.affine_region(a, b), Evals::sparse_cell());
                }
                let (sparse, tight, evals) = self.sparse_then_interval(a, b);
                (tight.unwrap_or(sparse), evals)
            }
            Method::Cascade => {
                let (ci, fast, mut evals) = self.first_stages(a, b);
                // Whole cells (those with a gate) take the pilot's estimate of
                // what the sparse stage leaves of the error term; parts of a
                // cell and hierarchical blocks suppose it could remove it all.
                let left = if gate.is_some() {
                    self.pilot.remainder
                } else {
                    0.0
                };
                let mut worth = [thr, 5.0 * thr].map(|limit| {
                    [0, 1, 2].map(|c| second_stage_may_pass(&ci[c], &fast, c, limit, left))
                });
                // An unbounded channel always gets the sparse stage (a bound at
                // all is worth it); a bounded one only where it may pass.
                if let Some(g) = gate {
                    if worth.iter().flatten().any(|&w| w) {
                        let s = g.get(self);
                        for (l, limit) in [thr, 5.0 * thr].into_iter().enumerate() {
                            for (c, w) in worth[l].iter_mut().enumerate() {
                                let bounded = (fast.hi[c] - fast.lo[c]).is_finite();
                                *w = *w && (s.below(c, limit) || !bounded);
                            }
                        }
                    }
                }
                if !worth.iter().flatten().any(|&w| w) {
                    return (fast, evals);
                }
                evals.total += 1;
                evals.fallback += 1;
                (Texel::tighter(&fast, &self.affine_region(a, b)), evals)
            }
            Method::Affine => (self.affine_region(a, b), Evals::cell(self.method, false)),
            Method::Raa => (self.raa_region(a, b), Evals::cell(self.method, false)),
            Method::Interval => (
                interval_texel(self.interval_at(a, b)),
                Evals::cell(self.method, false),
            ),
            Method::Point | Method::MonteCarlo(_) => unreachable!("not a guaranteed method"),
        }
    }

    /// The cascade's `raa` stage on the region `a x b`, and its interval stage
    /// where that may help: the `raa` colour, the texel and the evaluations.
    fn first_stages(&self, a: [f64; 2], b: [f64; 2]) -> ([Raa; 3], Texel, Evals) {
        let (ci, su, sv) = self.raa_at(a, b);
        let fast = raa_texel([&ci[0], &ci[1], &ci[2]], &su, &sv, a, b);
        let (fast, evals) = if (0..3).any(|c| interval_may_help(&ci[c], &fast, c)) {
            self.with_interval(fast, Evals::cell(self.method, false), a, b)
        } else {
            (fast, Evals::cell(self.method, false))
        };
        (ci, fast, evals)
    }

    /// For the [`pilot`]: the cascade's first stages on the region `a x b` and,
    /// where the gate that supposes the whole error term removable sends a
    /// channel on, the sparse stage (intersected with the first): the first
    /// stages' texel, the `raa` error terms and the tighter texel.
    #[allow(clippy::type_complexity)]
    pub(crate) fn both_stages(
        &self,
        a: [f64; 2],
        b: [f64; 2],
    ) -> (Option<(Texel, [f64; 3], Texel)>, Evals) {
        let (ci, fast, mut evals) = self.first_stages(a, b);
        let thr = self.cascade_threshold;
        let worth = [thr, 5.0 * thr]
            .into_iter()
            .any(|limit| (0..3).any(|c| second_stage_may_pass(&ci[c], &fast, c, limit, 0.0)));
        if !worth {
            return (None, evals);
        }
        evals.total += 1;
        evals.fallback += 1;
        let tight = Texel::tighter(&fast, &self.affine_region(a, b));
        (Some((fast, ci.map(|x| x.err()), tight)), evals)
    }

    /// A divided-difference shader's cascade on the region `a x b`: the sparse
    /// stage and, where it misses a limit, the interval stage too (intersected
    /// with it; `None` where it did not run), with the evaluations. The
    /// [`pilot`] compares the two.
    pub(crate) fn sparse_then_interval(
        &self,
        a: [f64; 2],
        b: [f64; 2],
    ) -> (Texel, Option<Texel>, Evals) {
        let t = self.affine_region(a, b);
        let (tight, evals) = self.with_interval(t, Evals::sparse_cell(), a, b);
        let ran = evals.interval > 0;
        (t, ran.then_some(tight), evals)
    }

    /// Cell `(i, j)` on the flat method, with the evaluations it took (and, when
    /// the bake refines, those of its sub-cells: see [`refine`]).
    pub(crate) fn cell_counted(&self, i: u32, j: u32) -> (Texel, Evals) {
        if !self.method.guaranteed() {
            return (self.cell(i, j), Evals::cell(self.method, false));
        }
        let (a, b) = (self.span(i, i + 1), self.span(j, j + 1));
        let mut spread = LazySpread::new(a, b);
        let (t, e) = match self.memo.and_then(|m| m.get(i, j)) {
            Some(staged) => staged,
            None => {
                let staged = self.staged(a, b, Some(&mut spread));
                if let Some(m) = self.memo {
                    m.put(i, j, staged);
                }
                staged
            }
        };
        refine::refined(self, a, b, t, e, &mut spread)
    }

    /// Cell `(i, j)` on the flat method.
    pub(crate) fn cell(&self, i: u32, j: u32) -> Texel {
        let a = self.span(i, i + 1);
        let b = self.span(j, j + 1);
        match self.method {
            Method::Point => Texel::exact(self.point(0.5 * (a[0] + a[1]), 0.5 * (b[0] + b[1]))),
            Method::MonteCarlo(k) => {
                let mut rng = rng::SplitMix::new(self.seed, (j as u64) << 32 | i as u64, 1);
                let mut t = Texel::exact([0.0; 3]);
                t.lo = [f64::INFINITY; 3];
                t.hi = [f64::NEG_INFINITY; 3];
                for _ in 0..k {
                    let u = a[0] + (a[1] - a[0]) * rng.unit();
                    let v = b[0] + (b[1] - b[0]) * rng.unit();
                    let x = self.point(u, v);
                    for (c, xc) in x.into_iter().enumerate() {
                        t.mean[c] += xc / k as f64;
                        t.lo[c] = t.lo[c].min(xc);
                        t.hi[c] = t.hi[c].max(xc);
                    }
                }
                t.mean_lo = t.lo;
                t.mean_hi = t.hi;
                t
            }
            Method::Interval | Method::Affine | Method::Raa | Method::Cascade => {
                self.cell_counted(i, j).0
            }
        }
    }
}

/// Whether the cascade's second stage (the sparse form) may bring channel `c`
/// of a cell under `limit` (one of the bake's two, the threshold and 5 times
/// it: the `within_1` and `within_5` limits for the default threshold) that its
/// first stage misses.
///
/// The sparse form's gain is in the error term only: its coefficients along the
/// inputs are those of the same approximations (up to their slightly different
/// ranges), so a channel whose part along the inputs, `width - 2 err`, is
/// already at the limit cannot get under it. Measured at 128^2 on bump,
/// bluemarble, wood and eroded: `within_1` and `within_5` as with the second
/// stage on every failing cell, at 10 to 60 % of its second-stage evaluations.
/// A margin of 10 % covers the difference of the coefficients. Where the sparse
/// form is known to leave at least the fraction `left` of the error term (the
/// [`pilot`]'s measure), the width it could reach is `width - 2 err (1 - left)`.
fn second_stage_may_pass(x: &Raa, fast: &Texel, c: usize, limit: f64, left: f64) -> bool {
    let w = fast.hi[c] - fast.lo[c];
    if x.is_entire() || !w.is_finite() {
        // Unbounded here says nothing of the sparse form: try it.
        return true;
    }
    let reachable = w - 2.0 * x.err() * (1.0 - left);
    (w >= limit || w.is_nan()) && (0.9 * reachable < limit || reachable.is_nan())
}

/// Whether the interval stage may narrow channel `c` of a `raa` texel: only
/// where the form's error term is at least a quarter of its width. The rest of
/// the width is the form's part along the inputs, `|xu| + |xv|`, which the true
/// range spans but for the error (the form's centre line runs through it), so
/// an interval evaluation, which can only come closer to the true range, cannot
/// gain much there. Measured at 128^2 on matte: the interval stage on every
/// failing cell ran on 72 % of the cells and changed no `within_*` figure.
fn interval_may_help(x: &Raa, fast: &Texel, c: usize) -> bool {
    let w = fast.hi[c] - fast.lo[c];
    x.is_entire() || !w.is_finite() || 2.0 * x.err() >= 0.25 * w
}

/// One tile's cells `[i0, i1) x [j0, j1)`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tile {
    pub i: [u32; 2],
    pub j: [u32; 2],
}

pub(crate) fn tiles(m: u32) -> Vec<Tile> {
    let mut out = Vec::new();
    for j0 in (0..m).step_by(TILE as usize) {
        for i0 in (0..m).step_by(TILE as usize) {
            out.push(Tile {
                i: [i0, (i0 + TILE).min(m)],
                j: [j0, (j0 + TILE).min(m)],
            });
        }
    }
    out
}

fn progress_bar(show: bool, len: usize, what: &str) -> indicatif::ProgressBar {
    if !(show && std::io::stderr().is_terminal()) {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(len as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{msg:>24} [{bar:40}] {pos}/{len} tiles ({eta} left)",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    bar
}

/// Bakes `shader` in `scene` with `options`.
///
/// ```
/// use affine_shaders::prelude::*;
/// use affine_shaders::shaders_stdlib::shaders::find;
///
/// let wood = (find("wood").unwrap().make)(); // a classic shader from the registry
/// let options = BakeOptions { size: 8, ..BakeOptions::default() }; // cascade, flat mode
/// let b = bake(&Scene::default(), wood.as_ref(), &options);
/// assert_eq!(b.texels().len(), 64);
/// assert_eq!(b.stats.sound, Some(1.0)); // every checked point sample inside its texel
/// let t = b.texel(3, 4);
/// assert!((0..3).all(|c| t.lo[c] <= t.mean[c] && t.mean[c] <= t.hi[c]));
/// ```
///
/// # Panics
/// If the options are invalid ([`BakeOptions::validate`] says why).
pub fn bake(scene: &Scene, shader: &dyn DynShader, options: &BakeOptions) -> Bake {
    if let Err(e) = options.validate() {
        panic!("bake: {e}");
    }
    in_pool(options.threads, || bake_here(scene, shader, options))
}

/// Runs `f` on a pool of `threads` workers (`None`: rayon's default pool).
pub(crate) fn in_pool<R: Send>(threads: Option<usize>, f: impl FnOnce() -> R + Send) -> R {
    match threads {
        Some(n) => match rayon::ThreadPoolBuilder::new().num_threads(n).build() {
            Ok(pool) => pool.install(f),
            Err(_) => f(),
        },
        None => f(),
    }
}

/// [`bake`] with `first`, then with each of `then`, sharing what they
/// share: where a later bake evaluates a cell alike before refinement (the
/// same size, rate, method, seed and cascade threshold: a hierarchical bake
/// at the cascade's own threshold, [`CASCADE_THRESHOLD`], or a refined one),
/// it takes the cell's staged result from the first bake instead of
/// computing it again (`src/bake/memo.rs`; up to 2M sample cells): a
/// hierarchical bake the cells it evaluates on their own, a refined bake every
/// cell before refining it. What the figures job makes of each figure (flat,
/// hierarchical to count the evaluations it takes, and refined with `figures
/// --refine R`). Every bake is bit for bit that of its own [`bake`] call,
/// evaluation counts included, but for the times. All run on `first`'s
/// worker threads.
///
/// ```
/// use affine_shaders::bake::{bake, bake_sharing, BakeOptions};
/// use affine_shaders::shaders_stdlib::shaders::find;
/// use affine_shaders::Scene;
///
/// let scene = Scene::default();
/// let matte = (find("matte").unwrap().make)();
/// let shader = matte.as_ref();
/// let flat = BakeOptions { size: 32, ..BakeOptions::default() };
/// let hier = BakeOptions { threshold: Some(0.01), check_samples: 0, ..flat.clone() };
/// let refined = BakeOptions { refine: 2, ..flat.clone() };
/// let (first, then) = bake_sharing(&scene, shader, &flat, &[hier.clone(), refined.clone()]);
/// assert_eq!(first.cells, bake(&scene, shader, &flat).cells);
/// let alone = bake(&scene, shader, &hier);
/// assert_eq!((&then[0].cells, then[0].stats.evaluations), (&alone.cells, alone.stats.evaluations));
/// assert_eq!(then[1].cells, bake(&scene, shader, &refined).cells);
/// ```
///
/// # Panics
/// As [`bake`], where any of the options do not validate.
pub fn bake_sharing(
    scene: &Scene,
    shader: &dyn DynShader,
    first: &BakeOptions,
    then: &[BakeOptions],
) -> (Bake, Vec<Bake>) {
    for o in std::iter::once(first).chain(then) {
        if let Err(e) = o.validate() {
            panic!("bake: {e}");
        }
    }
    in_pool(first.threads, || {
        let first_ctx = Ctx::new(scene, shader, first);
        let key = memo::Key::of(&first_ctx);
        // A later bake of the same cells has the same pilot: it takes the
        // first's (counted in its evaluations, not in its time).
        let contexts: Vec<Ctx<'_>> = then
            .iter()
            .map(|o| {
                let mut ctx = Ctx::unpiloted(scene, shader, o);
                ctx.pilot = pilot::Pilot {
                    seconds: 0.0,
                    ..first_ctx.pilot
                };
                if memo::Key::of(&ctx) != key {
                    ctx.measure_pilot();
                }
                ctx
            })
            .collect();
        // Which later bakes stage their cells as the first does.
        let shares: Vec<bool> = contexts.iter().map(|c| memo::Key::of(c) == key).collect();
        let memo = shares
            .contains(&true)
            .then(|| memo::CellMemo::for_context(&first_ctx))
            .flatten();
        let first_bake = bake_in(first_ctx.with_memo(memo.as_ref()), first);
        let later = contexts
            .into_iter()
            .zip(then.iter().zip(shares))
            .map(|(ctx, (o, share))| bake_in(ctx.with_memo(memo.as_ref().filter(|_| share)), o))
            .collect();
        (first_bake, later)
    })
}

fn bake_here(scene: &Scene, shader: &dyn DynShader, options: &BakeOptions) -> Bake {
    bake_in(Ctx::new(scene, shader, options), options)
}

/// The bake of `options` in the context `ctx` (made from them).
fn bake_in(ctx: Ctx<'_>, options: &BakeOptions) -> Bake {
    let shader = ctx.shader;
    let tiles = tiles(ctx.m);
    let mut run = run::run_tiles(&ctx, options, &tiles);
    run.add_pilot(&ctx.pilot);
    let finest_check = (run.checked, run.inside);
    let mut b = run::assemble(shader.name(), options, &tiles, run);
    if options.mips {
        let finest = mips::MipLevel {
            size: options.size,
            texels: b.texels(),
        };
        let (levels, level_stats) = mips::pyramid(
            &ctx,
            finest,
            finest_check,
            b.stats.evaluations,
            options.check_samples,
        );
        b.mips = levels;
        b.stats.levels = Some(level_stats);
    }
    b
}

/// Shader evaluations of a tile or a bake: all of them, and the cascade's
/// second-stage ones among them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Evals {
    pub total: u64,
    pub fallback: u64,
    /// The cascade's interval-stage ones.
    pub interval: u64,
    /// Those of sub-cells (refinement).
    pub refine: u64,
}

impl Evals {
    pub(crate) fn add(&mut self, o: Evals) {
        self.total += o.total;
        self.fallback += o.fallback;
        self.interval += o.interval;
        self.refine += o.refine;
    }

    /// One cell's evaluation on the sparse form alone (a divided-difference
    /// shader's cascade).
    pub(crate) fn sparse_cell() -> Evals {
        Evals {
            total: 1,
            fallback: 1,
            ..Evals::default()
        }
    }

    /// One cell's evaluations on `method` (with its second stage, if it ran).
    pub(crate) fn cell(method: Method, second: bool) -> Evals {
        Evals {
            total: method.evaluations_per_cell() + second as u64,
            fallback: second as u64,
            ..Evals::default()
        }
    }
}

fn flat_tile(ctx: &Ctx<'_>, tile: &Tile) -> (Vec<Texel>, Evals) {
    let mut out = Vec::with_capacity(((tile.i[1] - tile.i[0]) * (tile.j[1] - tile.j[0])) as usize);
    let mut evals = Evals::default();
    for j in tile.j[0]..tile.j[1] {
        for i in tile.i[0]..tile.i[1] {
            let (t, e) = ctx.cell_counted(i, j);
            evals.add(e);
            out.push(t);
        }
    }
    (out, evals)
}

fn stats_of(
    name: &str,
    o: &BakeOptions,
    cells: &[Texel],
    evaluations: Evals,
    seconds: f64,
    (checked, inside, check_seconds): (u64, u64, f64),
) -> Stats {
    let tally = Tally::of(cells);
    let flat_evaluations = cells.len() as u64 * o.method.evaluations_per_cell();
    Stats {
        shader: name.to_string(),
        method: o.method.to_string(),
        mode: if o.threshold.is_some() {
            "hierarchical"
        } else {
            "flat"
        }
        .to_string(),
        size: o.size,
        rate: o.rate,
        refine: o.refine,
        threshold: o.threshold,
        within_5: tally.within_5(),
        within_1: tally.within_1(),
        sound: (checked > 0).then(|| inside as f64 / checked as f64),
        sound_precision: "f64".to_string(),
        checked,
        mean_error: tally.mean_error(),
        mean_bound_width: tally.mean_bound_width(),
        unbounded: tally.unbounded,
        evaluations: evaluations.total,
        fallback_evaluations: evaluations.fallback,
        interval_evaluations: evaluations.interval,
        refine_evaluations: evaluations.refine,
        estimate_samples: 0,
        flat_evaluations,
        evaluations_saved: flat_evaluations as i64 - evaluations.total as i64,
        seconds,
        micros_per_cell: seconds * 1e6 / cells.len() as f64,
        check_seconds,
        threads: rayon::current_num_threads(),
        levels: None,
    }
}

/// The error counts of a set of texels (the definitions of [`Stats`]), summed in
/// the texels' order.
pub(crate) struct Tally {
    values: u64,
    w5: u64,
    w1: u64,
    pub unbounded: u64,
    err_sum: f64,
    mean_sum: f64,
    bounded: u64,
}

impl Tally {
    pub(crate) fn of(texels: &[Texel]) -> Tally {
        let mut t = Tally {
            values: texels.len() as u64 * 3,
            w5: 0,
            w1: 0,
            unbounded: 0,
            err_sum: 0.0,
            mean_sum: 0.0,
            bounded: 0,
        };
        for x in texels {
            for (e, mw) in x.error().into_iter().zip(x.mean_width()) {
                t.w5 += (e < 0.05) as u64;
                t.w1 += (e < 0.01) as u64;
                if e.is_finite() && mw.is_finite() {
                    t.err_sum += e;
                    t.mean_sum += mw;
                    t.bounded += 1;
                } else {
                    t.unbounded += 1;
                }
            }
        }
        t
    }

    pub(crate) fn within_5(&self) -> f64 {
        self.w5 as f64 / self.values as f64
    }

    pub(crate) fn within_1(&self) -> f64 {
        self.w1 as f64 / self.values as f64
    }

    pub(crate) fn mean_error(&self) -> f64 {
        self.err_sum / self.bounded.max(1) as f64
    }

    pub(crate) fn mean_bound_width(&self) -> f64 {
        self.mean_sum / self.bounded.max(1) as f64
    }
}

/// A single `f64` value of `x` is inside `[lo, hi]` up to the check's tolerance.
pub(crate) fn inside(x: f64, lo: f64, hi: f64) -> bool {
    let tol = 1e-9 * (1.0 + x.abs());
    x >= lo - tol && x <= hi + tol
}
