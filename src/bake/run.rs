//! A run of tiles: the cells of some of a bake's tiles with their texel values and
//! their soundness check, and a bake assembled from the run of all of them.
//!
//! A whole bake is the run of every tile; a shard ([`shard`](super::shard)) is the run
//! of a contiguous range of them. Every value depends only on its cell's
//! coordinates and the options (the random samples of the estimate and of the
//! check are seeded per cell), so a tile gives the same cells and counts in
//! either, and the runs of a bake's shards, appended in order, are the run of
//! the whole bake but for the timings.

use std::time::Instant;

use rayon::prelude::*;

use super::{check, estimate, flat_tile, hier, progress_bar, stats_of};
use super::{Bake, BakeOptions, Ctx, Evals, Texel, Tile};

/// The cells of a run of tiles and what computing them counted.
#[derive(Clone, Debug, Default)]
pub(crate) struct TileRun {
    /// The tiles' cells, tile after tile in the run's order, each tile row-major.
    pub cells: Vec<Texel>,
    /// The shader evaluations.
    pub evals: Evals,
    /// The point samples of the texel values ([`estimate`]).
    pub estimate_samples: u64,
    /// The colour values the soundness check compared.
    pub checked: u64,
    /// Of those, the ones inside their cell's enclosure.
    pub inside: u64,
    /// Wall time of the cells and their values (not the check), seconds.
    pub seconds: f64,
    /// Wall time of the check, seconds.
    pub check_seconds: f64,
    /// Worker threads.
    pub threads: usize,
}

impl TileRun {
    /// The cascade's pilot ([`super::pilot`]) counted in: its evaluations, in
    /// the total only (the stages' own counts are the cells'), and its wall
    /// time, which the bake spent before its tiles.
    pub(crate) fn add_pilot(&mut self, pilot: &super::pilot::Pilot) {
        self.evals.total += pilot.evals.total;
        self.seconds += pilot.seconds;
    }

    /// `next`, the run of the tiles after this run's, appended: the cells after
    /// these, the counts and the times added (the work of both), the threads the
    /// larger.
    pub(crate) fn append(&mut self, next: TileRun) {
        self.cells.extend(next.cells);
        self.evals.add(next.evals);
        self.estimate_samples += next.estimate_samples;
        self.checked += next.checked;
        self.inside += next.inside;
        self.seconds += next.seconds;
        self.check_seconds += next.check_seconds;
        self.threads = self.threads.max(next.threads);
    }
}

/// The sample cells in `tiles`.
pub(crate) fn cells_in(tiles: &[Tile]) -> usize {
    tiles
        .iter()
        .map(|t| ((t.i[1] - t.i[0]) * (t.j[1] - t.j[0])) as usize)
        .sum()
}

/// Computes the cells of `tiles` (in parallel, on the current rayon pool), their
/// texel values and their soundness check.
pub(crate) fn run_tiles(ctx: &Ctx<'_>, options: &BakeOptions, tiles: &[Tile]) -> TileRun {
    let bar = progress_bar(options.progress, tiles.len(), ctx.shader.name());
    let start = Instant::now();
    let results: Vec<(Vec<Texel>, Evals, u64)> = tiles
        .par_iter()
        .map_init(
            || ctx.for_worker(),
            |ctx, tile| {
                let (mut cells, evals) = match options.threshold {
                    Some(e) => hier::tile(ctx, tile, e),
                    None => flat_tile(ctx, tile),
                };
                // The value a user sees: point samples where the mean bound is wide.
                let samples = if options.method.guaranteed() {
                    estimate::refine_means(ctx, tile, &mut cells)
                } else {
                    0
                };
                bar.inc(1);
                (cells, evals, samples)
            },
        )
        .collect();
    bar.finish_and_clear();
    let seconds = start.elapsed().as_secs_f64();

    let check_start = Instant::now();
    let (checked, inside) = tiles
        .par_iter()
        .zip(results.par_iter())
        .map(|(tile, (cells, _, _))| check::check(ctx, tile, cells, options.check_samples))
        .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
    let check_seconds = check_start.elapsed().as_secs_f64();

    let mut run = TileRun {
        cells: Vec::with_capacity(cells_in(tiles)),
        checked,
        inside,
        seconds,
        check_seconds,
        threads: rayon::current_num_threads(),
        ..TileRun::default()
    };
    for (cells, evals, samples) in results {
        run.cells.extend(cells);
        run.evals.add(evals);
        run.estimate_samples += samples;
    }
    run
}

/// The bake of the shader named `name` from `run`, the run of `tiles`, every
/// tile of the bake in order: its cells put in place, its statistics computed
/// over them (so the same cells give the same statistics bit for bit).
///
/// # Panics
/// If the run does not hold one cell for each cell of `tiles`.
pub(crate) fn assemble(name: &str, options: &BakeOptions, tiles: &[Tile], run: TileRun) -> Bake {
    let m = options.size * options.rate;
    assert_eq!(run.cells.len(), (m * m) as usize, "a cell for every cell");
    let mut cells = vec![Texel::exact([0.0; 3]); (m * m) as usize];
    let mut from = run.cells.into_iter();
    for tile in tiles {
        for j in tile.j[0]..tile.j[1] {
            for i in tile.i[0]..tile.i[1] {
                cells[(j * m + i) as usize] = from.next().expect("a cell for every cell");
            }
        }
    }
    let mut stats = stats_of(
        name,
        options,
        &cells,
        run.evals,
        run.seconds,
        (run.checked, run.inside, run.check_seconds),
    );
    stats.estimate_samples = run.estimate_samples;
    stats.threads = run.threads;
    Bake {
        options: options.clone(),
        cells,
        stats,
        mips: Vec::new(),
    }
}
