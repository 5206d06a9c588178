//! Fresh noise symbols: globally unique, thread-safe, cheap.
//!
//! Every thread takes a block of [`BLOCK`] consecutive ids from one global
//! atomic counter and hands them out one by one from a thread-local cell, so
//! the common case is a thread-local read and write, and the atomic is touched
//! once per block. Ids are never reused: the global counter only grows, and it
//! refuses (panics) rather than wrap around after 2^64 ids.
//!
//! Within one thread fresh ids increase, so a symbol made by an operation is
//! usually larger than every symbol already in its inputs and is appended at
//! the end of the sorted term list.

use core::cell::Cell;
use core::sync::atomic::{AtomicU64, Ordering};

use crate::counter::{count, Op};

/// A noise symbol `e_i` of an affine form: an unknown real in `[-1, 1]`.
///
/// Two forms are correlated exactly through the symbols they share. Symbols are
/// made only by [`fresh_symbol`] (and the constructors that call it), and no
/// two calls anywhere in the process return the same one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(transparent)]
pub struct Symbol(u64);

impl Symbol {
    /// The numeric id (the sort key of terms).
    #[inline]
    pub fn id(self) -> u64 {
        self.0
    }
}

/// How many ids a thread takes from the global counter at a time.
pub(crate) const BLOCK: u64 = 4096;

/// The first id of the next unclaimed block. Id 0 is never handed out.
static NEXT_BLOCK: AtomicU64 = AtomicU64::new(1);

thread_local! {
    /// `(next, end)`: the ids `next..end` are this thread's to hand out.
    static LOCAL: Cell<(u64, u64)> = const { Cell::new((0, 0)) };
}

/// A noise symbol never returned before, by any thread.
///
/// Counted as [`Op::FreshSymbol`] by the op counter.
///
/// ```
/// use affine_core::affine::fresh_symbol;
/// let (a, b) = (fresh_symbol(), fresh_symbol());
/// assert_ne!(a, b);
/// ```
///
/// # Panics
/// After 2^64 - 1 symbols (the process would have to run for centuries).
#[inline]
pub fn fresh_symbol() -> Symbol {
    count(Op::FreshSymbol);
    LOCAL.with(|c| {
        let (next, end) = c.get();
        if next < end {
            c.set((next + 1, end));
            Symbol(next)
        } else {
            let start = claim_block();
            c.set((start + 1, start + BLOCK));
            Symbol(start)
        }
    })
}

/// Claims the next block from the global counter, refusing to wrap.
#[cold]
fn claim_block() -> u64 {
    match NEXT_BLOCK.fetch_update(Ordering::Relaxed, Ordering::Relaxed, |n| {
        n.checked_add(BLOCK)
    }) {
        Ok(start) => start,
        Err(_) => panic!("affine noise symbols exhausted (2^64 ids handed out)"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn fresh_symbols_increase_within_a_thread() {
        let mut last = fresh_symbol();
        for _ in 0..3 * BLOCK {
            let s = fresh_symbol();
            assert!(s > last, "{s:?} after {last:?}");
            last = s;
        }
    }

    #[test]
    fn fresh_symbols_are_unique_across_threads() {
        let handles: Vec<_> = (0..4)
            .map(|_| {
                std::thread::spawn(|| {
                    (0..2 * BLOCK + 7)
                        .map(|_| fresh_symbol())
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        let mut seen = HashSet::new();
        for h in handles {
            for s in h.join().unwrap() {
                assert!(seen.insert(s), "symbol {s:?} handed out twice");
                assert_ne!(s.id(), 0);
            }
        }
    }
}
