//! Splitting a range into lattice cells.
//!
//! A range `[lo, hi]` on one axis touches the closed cells `[i, i + 1]` for
//! `i = floor(lo) ..= floor(hi)`, except that a range ending exactly on an
//! integer `hi > lo` does not need the cell `[hi, hi + 1]`: the noise is
//! continuous, so its value at `hi` is already the value at `t = 1` of the cell
//! below. Inside a cell the local coordinate is `t = x - i`, clamped to
//! `[0, 1]` (the part of the range in that cell).
//!
//! The range versions enumerate the product of the axes' cells when there are
//! at most [`MAX_CELLS`] of them (beyond the paper's two per axis, which is
//! where its method stops), and fall back to the proved full range otherwise.

use affine_core::round::{sub_down, sub_up};

use super::rig::R;

/// The most cells a range is split into before the full range is returned.
pub const MAX_CELLS: u64 = 64;

/// Integers beyond this magnitude are not split (every float there is an integer).
const HUGE: f64 = 4.0e15;

/// The first and last cell index of `[lo, hi]` on one axis, or `None` for an
/// unbounded or huge range.
#[inline]
pub fn axis_cells(lo: f64, hi: f64) -> Option<(i64, i64)> {
    if !(lo.is_finite() && hi.is_finite()) || lo.abs() > HUGE || hi.abs() > HUGE {
        return None;
    }
    let first = lo.floor();
    let mut last = hi.floor();
    if last == hi && last > first {
        last -= 1.0;
    }
    Some((first as i64, last as i64))
}

/// The cells of a box, as per-axis `(first, last)`, if there are at most
/// [`MAX_CELLS`] of them.
#[inline]
pub fn box_cells<const D: usize>(lo: &[f64; D], hi: &[f64; D]) -> Option<[(i64, i64); D]> {
    let mut out = [(0i64, 0i64); D];
    let mut total: u64 = 1;
    for k in 0..D {
        out[k] = axis_cells(lo[k], hi[k])?;
        total = total.saturating_mul((out[k].1 - out[k].0 + 1) as u64);
        if total > MAX_CELLS {
            return None;
        }
    }
    Some(out)
}

/// Every cell corner of the product of per-axis ranges, in lexicographic order.
#[inline]
pub fn for_each_cell<const D: usize>(cells: &[(i64, i64); D], mut f: impl FnMut(&[i64; D])) {
    for_each_cell_until(cells, |i| {
        f(i);
        false
    });
}

/// The cells as [`for_each_cell`] visits them, until `f` returns `true`
/// (the enclosure it accumulates can no longer grow).
pub fn for_each_cell_until<const D: usize>(
    cells: &[(i64, i64); D],
    mut f: impl FnMut(&[i64; D]) -> bool,
) {
    let mut i = [0i64; D];
    for k in 0..D {
        i[k] = cells[k].0;
    }
    loop {
        if f(&i) {
            return;
        }
        let mut k = 0;
        loop {
            if k == D {
                return;
            }
            if i[k] < cells[k].1 {
                i[k] += 1;
                break;
            }
            i[k] = cells[k].0;
            k += 1;
        }
    }
}

/// The local coordinates `t = x - i` of `[lo, hi]` inside the cell `i`,
/// rounded outward and clamped to `[0, 1]` (the part of the range in the cell).
#[inline]
pub fn local(lo: f64, hi: f64, i: i64) -> R {
    let fi = i as f64;
    R::new(sub_down(lo, fi), sub_up(hi, fi)).clamp(0.0, 1.0)
}

/// The number of cells per axis, for reporting and method selection.
#[inline]
pub fn counts<const D: usize>(cells: &[(i64, i64); D]) -> [u64; D] {
    let mut c = [0u64; D];
    for k in 0..D {
        c[k] = (cells[k].1 - cells[k].0 + 1) as u64;
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_of_ranges() {
        assert_eq!(axis_cells(0.2, 0.7), Some((0, 0)));
        assert_eq!(axis_cells(0.2, 1.0), Some((0, 0)));
        assert_eq!(axis_cells(1.0, 1.0), Some((1, 1)));
        assert_eq!(axis_cells(-0.5, 0.5), Some((-1, 0)));
        assert_eq!(axis_cells(-3.5, 2.0), Some((-4, 1)));
        assert_eq!(axis_cells(f64::NEG_INFINITY, 0.0), None);
        let mut n = 0;
        for_each_cell(&[(0, 1), (-1, 1), (5, 5)], |_| n += 1);
        assert_eq!(n, 6);
        let mut seen = 0;
        for_each_cell_until(&[(0, 1), (-1, 1), (5, 5)], |_| {
            seen += 1;
            seen == 4
        });
        assert_eq!(seen, 4);
        assert!(box_cells(&[0.0, 0.0], &[100.0, 0.5]).is_none());
    }
}
