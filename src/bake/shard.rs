//! Bakes that outgrow one machine: a bake split into shards by tiles.
//!
//! A bake's tiles ([`TILE`] x [`TILE`] sample cells, row-major over the texture:
//! [`tile_count`] of them) are dealt to `N` shards in contiguous ranges: shard `I`
//! (0-based, `0 <= I < N`, `1 <= N <=` the tiles) takes tiles `[I T / N, (I + 1) T / N)`
//! of the `T` ([`ShardSpec::tiles`]). [`bake_shard`] computes one shard's cells, their
//! texel values and their soundness check, exactly as the whole bake computes
//! them for those tiles (every random sample is seeded per cell); [`merge`]
//! assembles the shards into the [`Bake`] the whole run gives, bit for bit, with
//! the statistics computed over the assembled cells by the same code. Only the
//! timings are the run's own: a merged bake's `seconds` and `check_seconds` are
//! the sums over its shards (the work of the bake) and its `threads` the most
//! any shard used.
//!
//! ```
//! use affine_shaders::bake::shard::{bake_shard, merge, tile_count, ShardSpec};
//! use affine_shaders::prelude::*;
//! use affine_shaders::shaders_stdlib::shaders::find;
//!
//! let scene = Scene::default();
//! let matte = (find("matte").unwrap().make)();
//! let options = BakeOptions { size: 40, ..BakeOptions::default() };
//! assert_eq!(tile_count(&options), 9); // 3 x 3 tiles of 16 x 16 cells
//! let shards: Vec<_> = (0..2)
//!     .map(|i| bake_shard(&scene, matte.as_ref(), &options, ShardSpec::new(i, 2, 9).unwrap()))
//!     .collect();
//! assert_eq!(shards[0].spec.tiles(9), 0..4);
//! let merged = merge(shards).unwrap();
//! let whole = bake(&scene, matte.as_ref(), &options);
//! assert_eq!(merged.cells, whole.cells);
//! assert_eq!(merged.stats.within_5, whole.stats.within_5);
//! ```

use std::fmt;
use std::ops::Range;

use shaders_stdlib::DynShader;

use super::fingerprint::Fingerprint;
use super::run::{assemble, cells_in, run_tiles, TileRun};
use super::{in_pool, tiles, Bake, BakeOptions, Ctx, Evals, Texel, TILE};
use crate::Scene;

/// Which shard of how many: shard `index` of `count`, 0-based.
///
/// Spelled `I/N` as on the command line (`--shard I/N`), where Slurm's
/// `$SLURM_ARRAY_TASK_ID` (with `--array=0-(N-1)`) and Kubernetes'
/// `$JOB_COMPLETION_INDEX` give `I`:
///
/// ```
/// use affine_shaders::bake::shard::ShardSpec;
///
/// let s = ShardSpec::parse("2/3", 9).unwrap(); // a bake of 9 tiles
/// assert_eq!((s.index, s.count), (2, 3));
/// assert_eq!(s.tiles(9), 6..9);
/// assert_eq!(s.to_string(), "2/3");
/// for bad in ["3/3", "x/2", "1/0", "-1/2", "0/10", "1", "1/2/3", "+1/2"] {
///     assert!(ShardSpec::parse(bad, 9).unwrap_err().starts_with("invalid shard"));
/// }
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ShardSpec {
    /// `I`, from 0 to `count - 1`.
    pub index: u32,
    /// `N`, from 1 to the bake's tiles.
    pub count: u32,
}

impl ShardSpec {
    /// Shard `index` of `count` of a bake of `tiles` tiles; the error says why not.
    pub fn new(index: u32, count: u32, tiles: usize) -> Result<ShardSpec, String> {
        if count == 0 || count as usize > tiles || index >= count {
            return Err(format!(
                "invalid shard '{index}/{count}': {}",
                ShardSpec::rule(tiles)
            ));
        }
        Ok(ShardSpec { index, count })
    }

    /// Parses `I/N` (two whole numbers) for a bake of `tiles` tiles.
    pub fn parse(s: &str, tiles: usize) -> Result<ShardSpec, String> {
        let bad = || format!("invalid shard '{s}': {}", ShardSpec::rule(tiles));
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let num = |x: &str| {
            if x.is_empty() || !x.bytes().all(|b| b.is_ascii_digit()) {
                return None;
            }
            x.parse::<u32>().ok()
        };
        match (num(i), num(n)) {
            (Some(i), Some(n)) => ShardSpec::new(i, n, tiles).map_err(|_| bad()),
            _ => Err(bad()),
        }
    }

    fn rule(tiles: usize) -> String {
        format!(
            "use I/N with N from 1 to {tiles} (this bake's tiles of {TILE} x {TILE} cells) and I from 0 to N - 1"
        )
    }

    /// The shard's tiles among the `total` of the bake, as indices into their
    /// row-major list: `[I T / N, (I + 1) T / N)`.
    pub fn tiles(&self, total: usize) -> Range<usize> {
        let part = |k: u32| (k as u64 * total as u64 / self.count as u64) as usize;
        part(self.index)..part(self.index + 1)
    }
}

impl fmt::Display for ShardSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// The tiles of a bake with `options`: `ceil(size * rate / TILE)^2`.
pub fn tile_count(options: &BakeOptions) -> usize {
    let side = (options.size * options.rate).div_ceil(TILE) as usize;
    side * side
}

/// What computing a shard counted: the parts of the bake's statistics that are
/// sums over its cells, and its timings.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShardCounts {
    /// Shader evaluations (every stage).
    pub evaluations: u64,
    /// Of those, the cascade's sparse-form ones.
    pub fallback_evaluations: u64,
    /// Of those, the cascade's interval-stage ones.
    pub interval_evaluations: u64,
    /// Of those, the sub-cells' (refinement).
    pub refine_evaluations: u64,
    /// Point samples of the texel values.
    pub estimate_samples: u64,
    /// Colour values the soundness check compared.
    pub checked: u64,
    /// Of those, the ones inside their cell's enclosure.
    pub inside: u64,
    /// Wall time of the cells and their values, seconds.
    pub seconds: f64,
    /// Wall time of the soundness check, seconds.
    pub check_seconds: f64,
    /// Worker threads.
    pub threads: u64,
}

/// One shard of a bake: its tiles' cells and counts.
#[derive(Clone, Debug)]
pub struct Shard {
    /// The bake it belongs to.
    pub fingerprint: Fingerprint,
    /// Which shard it is.
    pub spec: ShardSpec,
    /// The cells of its tiles, tile after tile, each tile's row-major.
    pub cells: Vec<Texel>,
    /// What computing them counted.
    pub counts: ShardCounts,
}

impl Shard {
    /// The number of cells shard `spec` of a bake with `options` holds.
    pub fn cells_of(options: &BakeOptions, spec: ShardSpec) -> usize {
        let all = tiles(options.size * options.rate);
        cells_in(&all[spec.tiles(all.len())])
    }

    fn from_run(fingerprint: Fingerprint, spec: ShardSpec, run: TileRun) -> Shard {
        let counts = ShardCounts {
            evaluations: run.evals.total,
            fallback_evaluations: run.evals.fallback,
            interval_evaluations: run.evals.interval,
            refine_evaluations: run.evals.refine,
            estimate_samples: run.estimate_samples,
            checked: run.checked,
            inside: run.inside,
            seconds: run.seconds,
            check_seconds: run.check_seconds,
            threads: run.threads as u64,
        };
        Shard {
            fingerprint,
            spec,
            cells: run.cells,
            counts,
        }
    }

    fn into_run(self) -> TileRun {
        let c = self.counts;
        TileRun {
            cells: self.cells,
            evals: Evals {
                total: c.evaluations,
                fallback: c.fallback_evaluations,
                interval: c.interval_evaluations,
                refine: c.refine_evaluations,
            },
            estimate_samples: c.estimate_samples,
            checked: c.checked,
            inside: c.inside,
            seconds: c.seconds,
            check_seconds: c.check_seconds,
            threads: c.threads as usize,
        }
    }
}

/// Bakes shard `spec` of the bake of `shader` in `scene` with `options` (on
/// `options.threads` workers, like [`bake`](super::bake)).
///
/// The fingerprint holds the shader's name and the options, not the scene: every
/// shard of a bake must be given the same scene (the command line always uses
/// [`Scene::default`]). A shard holds the finest level only: `options.mips` is
/// ignored (the pyramid needs every tile; the command line refuses `--mips`
/// with `--shard`).
///
/// # Panics
/// If the options are invalid ([`BakeOptions::validate`]) or the bake has fewer
/// tiles than `spec.count` ([`ShardSpec::new`] says so).
pub fn bake_shard(
    scene: &Scene,
    shader: &dyn DynShader,
    options: &BakeOptions,
    spec: ShardSpec,
) -> Shard {
    if let Err(e) = options.validate() {
        panic!("bake_shard: {e}");
    }
    if let Err(e) = ShardSpec::new(spec.index, spec.count, tile_count(options)) {
        panic!("bake_shard: {e}");
    }
    let fingerprint = Fingerprint::of(shader.name(), options);
    in_pool(options.threads, || {
        let ctx = Ctx::new(scene, shader, options);
        let all = tiles(ctx.m);
        let mut run = run_tiles(&ctx, options, &all[spec.tiles(all.len())]);
        // Every shard measures the same pilot; the first counts it, so that the
        // merged statistics are the whole bake's.
        if spec.index == 0 {
            run.add_pilot(&ctx.pilot);
        }
        Shard::from_run(fingerprint, spec, run)
    })
}

/// Assembles the shards of one bake, in any order, into the bake: its cells in
/// place, its counts summed, its statistics computed over the cells as the whole
/// bake computes them. The error (one line) names what is wrong: no shards,
/// shards of different bakes or splits, a shard twice or missing, a shard with
/// the wrong number of cells.
pub fn merge(mut shards: Vec<Shard>) -> Result<Bake, String> {
    let first = shards.first().ok_or("no shards to merge")?;
    let (fingerprint, count) = (first.fingerprint.clone(), first.spec.count);
    for s in &shards {
        if let Some((a, b)) = fingerprint.first_difference(&s.fingerprint) {
            return Err(format!(
                "shards of different bakes: shard {} has {b}, shard {} has {a}",
                s.spec, first.spec
            ));
        }
        if s.spec.count != count {
            return Err(format!(
                "shards of different splits: shard {} and shard {} of one bake",
                s.spec, first.spec
            ));
        }
    }
    shards.sort_by_key(|s| s.spec.index);
    for (k, s) in shards.iter().enumerate() {
        if s.spec.index as usize != k {
            let missing = ShardSpec {
                index: k as u32,
                count,
            };
            return Err(if (s.spec.index as usize) < k {
                format!("shard {} is there twice", s.spec)
            } else {
                format!("shard {missing} is missing")
            });
        }
    }
    if shards.len() < count as usize {
        return Err(format!(
            "shard {} is missing",
            ShardSpec {
                index: shards.len() as u32,
                count
            }
        ));
    }
    let options = fingerprint.options().clone();
    for s in &shards {
        let want = Shard::cells_of(&options, s.spec);
        if s.cells.len() != want {
            return Err(format!(
                "shard {} holds {} cells where its tiles have {want}",
                s.spec,
                s.cells.len()
            ));
        }
    }
    let mut run = TileRun::default();
    for s in shards {
        run.append(s.into_run());
    }
    let all = tiles(options.size * options.rate);
    Ok(assemble(fingerprint.shader(), &options, &all, run))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ranges_cover_every_tile_once() {
        for total in 1..40usize {
            for count in 1..=total as u32 {
                let mut next = 0;
                for index in 0..count {
                    let r = ShardSpec { index, count }.tiles(total);
                    assert_eq!(r.start, next, "{index}/{count} of {total}");
                    assert!(!r.is_empty(), "{index}/{count} of {total}: no tiles");
                    next = r.end;
                }
                assert_eq!(next, total);
            }
        }
    }

    #[test]
    fn tile_counts() {
        let o = |size, rate| BakeOptions {
            size,
            rate,
            ..BakeOptions::default()
        };
        assert_eq!(tile_count(&o(1, 1)), 1);
        assert_eq!(tile_count(&o(16, 1)), 1);
        assert_eq!(tile_count(&o(17, 1)), 4);
        assert_eq!(tile_count(&o(33, 1)), 9);
        assert_eq!(tile_count(&o(16, 2)), 4);
        assert_eq!(
            tile_count(&o(33, 1)),
            tiles(33).len(),
            "the count is the tile list's"
        );
    }

    #[test]
    fn specs_out_of_range_are_refused() {
        assert!(ShardSpec::new(0, 1, 1).is_ok());
        assert!(ShardSpec::new(0, 2, 1).is_err());
        assert!(ShardSpec::new(2, 2, 9).is_err());
        assert!(ShardSpec::new(0, 0, 9).is_err());
        assert!(ShardSpec::parse("4294967296/2", 9).is_err());
        assert!(ShardSpec::parse(" 1/2", 9).is_err());
        assert!(ShardSpec::parse("1/2 ", 9).is_err());
    }
}
