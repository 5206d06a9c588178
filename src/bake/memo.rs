//! A bake's staged cells, kept for the later bakes of the same cells.
//!
//! The figures job bakes each figure flat, then hierarchically at the cascade's
//! own threshold to count the evaluations hierarchical mode would take, and,
//! with `--refine R`, refined. [`Ctx::cell_counted`] is a cell's *staged*
//! result (its cascade, [`Ctx::staged`]), then its refinement: the staged part
//! is a function of the cell's coordinates and of the context alone (the
//! random samples are seeded per cell, the angle memo returns the same
//! results), and every one of those bakes makes it for the same cells. Where
//! two contexts stage a cell alike ([`Key`]: refinement is not part of it),
//! the first bake stores each cell's staged texel and evaluations here and
//! the later ones take them instead of computing them again: the same texels,
//! the same evaluations counted (each bake's own, which it would have made),
//! less time. Only the later bakes' `seconds` show it; `tests/bake_memo.rs`
//! checks that every bake is otherwise bit for bit the bake made without it.

use std::sync::OnceLock;

use super::{Ctx, Evals, Method, Texel};

/// What a cell's staged result depends on besides the cell (the scene and the
/// shader are the caller's to keep the same: [`super::bake_sharing`] passes
/// one of each to every bake).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Key {
    m: u32,
    du: u32,
    method: Method,
    seed: u64,
    cascade_threshold: u64,
    cascade_sparse_only: bool,
    sparse_remainder: u64,
    skip_interval: bool,
}

impl Key {
    pub(crate) fn of(ctx: &Ctx<'_>) -> Key {
        Key {
            m: ctx.m,
            du: ctx.du.to_bits(),
            method: ctx.method,
            seed: ctx.seed,
            cascade_threshold: ctx.cascade_threshold.to_bits(),
            cascade_sparse_only: ctx.cascade_sparse_only,
            sparse_remainder: ctx.pilot.remainder.to_bits(),
            skip_interval: ctx.pilot.skip_interval,
        }
    }
}

/// Every sample cell's staged `(texel, evaluations)` ([`Ctx::staged`]), once
/// made (row-major, `m x m`). Each cell is written by the one worker whose
/// tile holds it, so the locks are never contended.
pub(crate) struct CellMemo {
    key: Key,
    cells: Vec<OnceLock<(Texel, Evals)>>,
}

/// The most sample cells a memo holds (about 160 bytes each: 340 MB). The
/// figures at 512^2 make at most 1M (blue marble at twice the rate); larger
/// bakes go without one rather than hold gigabytes.
pub(crate) const MOST_CELLS: usize = 1 << 21;

impl CellMemo {
    /// An empty memo for the cells of contexts like `ctx`, or `None` past
    /// [`MOST_CELLS`].
    pub(crate) fn for_context(ctx: &Ctx<'_>) -> Option<CellMemo> {
        let cells = ctx.m as usize * ctx.m as usize;
        (cells <= MOST_CELLS).then(|| CellMemo {
            key: Key::of(ctx),
            cells: (0..cells).map(|_| OnceLock::new()).collect(),
        })
    }

    /// Whether `ctx` stages every cell as the context this memo was made for.
    pub(crate) fn fits(&self, ctx: &Ctx<'_>) -> bool {
        self.key == Key::of(ctx)
    }

    fn index(&self, i: u32, j: u32) -> usize {
        j as usize * self.key.m as usize + i as usize
    }

    /// Cell `(i, j)`'s staged result, if made.
    pub(crate) fn get(&self, i: u32, j: u32) -> Option<(Texel, Evals)> {
        self.cells[self.index(i, j)].get().copied()
    }

    /// Keeps cell `(i, j)`'s staged result (a second one for the same cell is
    /// the same value, and is dropped).
    pub(crate) fn put(&self, i: u32, j: u32, cell: (Texel, Evals)) {
        let _ = self.cells[self.index(i, j)].set(cell);
    }
}
