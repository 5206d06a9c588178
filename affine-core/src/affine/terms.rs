//! Sparse sorted term storage: merges, the rounding-error accumulator, the
//! term cap and condensation, and the assembly of a finished form.
//!
//! Terms live in a `SmallVec<[(Symbol, f64); 16]>`: forms of up to 16 terms
//! never touch the heap. A merge of two forms whose lengths add up to at most
//! 16 writes straight into the result; a longer merge goes through a 33-term
//! inline scratch buffer and is condensed back under the cap, so with the
//! default cap no operation allocates.

use core::mem::MaybeUninit;
use core::sync::atomic::{AtomicUsize, Ordering};

use smallvec::{Array, SmallVec};

use super::eft::add_hi;
use super::symbols::{fresh_symbol, Symbol};
use super::Affine;
use crate::interval::Decoration;
use crate::round::{up_finite, MIN_SUBNORMAL, UNIT_ROUNDOFF};

/// One noise term: `(symbol, coefficient)`.
pub(crate) type Term = (Symbol, f64);

/// Terms stored inline without allocation.
pub(crate) const INLINE: usize = 16;

/// The storage of a form's terms.
pub(crate) type Terms = SmallVec<[Term; INLINE]>;

/// Scratch storage for merges of two full forms (plus one new term).
pub(crate) type Wide = SmallVec<[Term; 2 * INLINE + 1]>;

/// The default term cap: the inline capacity, so the default never spills.
pub const DEFAULT_MAX_TERMS: usize = INLINE;

static MAX_TERMS: AtomicUsize = AtomicUsize::new(DEFAULT_MAX_TERMS);

/// Sets the process-wide cap on the number of noise terms of a form.
///
/// When an operation's result would have more than `n` terms, its smallest
/// terms (by magnitude) are condensed, with its new error, into one fresh
/// symbol whose coefficient is the sum of their magnitudes rounded up. This
/// keeps the cost of every operation bounded at some loss of correlation.
/// `n = 0` (or `usize::MAX`) means no cap. Caps above 16 let forms spill to
/// the heap. Forms already made keep their length until their next operation.
///
/// ```
/// use affine_core::affine::{max_terms, set_max_terms, DEFAULT_MAX_TERMS};
/// assert_eq!(max_terms(), DEFAULT_MAX_TERMS);
/// set_max_terms(24);
/// assert_eq!(max_terms(), 24);
/// set_max_terms(DEFAULT_MAX_TERMS);
/// ```
pub fn set_max_terms(n: usize) {
    MAX_TERMS.store(if n == 0 { usize::MAX } else { n }, Ordering::Relaxed);
}

/// The current cap on the number of noise terms (`usize::MAX` when unbounded).
#[inline]
pub fn max_terms() -> usize {
    MAX_TERMS.load(Ordering::Relaxed)
}

/// Accumulates an upper bound on a sum of non-negative error magnitudes.
///
/// Three round-to-nearest sums: `rn` of exact errors `|e|` (TwoSum
/// remainders), `abs` of the magnitudes `|r|` of rounded results, and the
/// count `n` of those results. The rounding error of one round-to-nearest
/// result `r` is at most `u |r|` (`u = 2^-53`, relative to the computed
/// value) plus half the smallest subnormal (underflow), so the errors are
/// bounded by `rn + u abs + n eta` (`eta = MIN_SUBNORMAL`; the spare half
/// `eta` per result also covers an underflow of `u abs`). For `m`
/// non-negative terms a round-to-nearest sum is at least `S / (1 + gamma_m)`,
/// `gamma_m = m u / (1 - m u)`, so multiplying the combination by
/// `1 + 2^-20` and stepping up bounds it for every `m < 2^31` terms. `hi`
/// collects bounds that are already rounded up. A NaN or infinite
/// contribution makes the total non-finite, which the form assembly turns
/// into the entire form.
///
/// Summing `|r|` and multiplying by `u` once (instead of adding
/// `u |r| + eta` per result) saves two flops per coefficient.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct ErrAcc {
    rn: f64,
    abs: f64,
    n: u64,
    hi: f64,
}

/// `1 + 2^-20`: covers the round-to-nearest summation error of `rn`.
const SUM_SLACK: f64 = 1.0 + 1.0 / 1048576.0;

impl ErrAcc {
    /// An error known exactly (a TwoSum remainder): adds `|e|`.
    #[inline(always)]
    pub(crate) fn exact(&mut self, e: f64) {
        self.rn += e.abs();
    }

    /// The result `r` of one round-to-nearest operation: its error is at most
    /// `u |r|` (relative to the computed value) plus half the smallest
    /// subnormal (underflow).
    #[inline(always)]
    pub(crate) fn rounded(&mut self, r: f64) {
        self.abs += r.abs();
        self.n += 1;
    }

    /// A bound `b >= 0` already rounded up (an approximation error).
    #[inline]
    pub(crate) fn bound(&mut self, b: f64) {
        // The first bound is taken as is (0 + b is exact).
        self.hi = if self.hi == 0.0 {
            b
        } else {
            add_hi(self.hi, b)
        };
    }

    /// The accumulated bound (0 when nothing was added).
    #[inline]
    pub(crate) fn total(&self) -> f64 {
        // `abs * u` is exact unless it underflows (covered by the spare half
        // eta per result); `n * eta` is exact for n < 2^53 (no
        // process makes 2^53 coefficients in one operation).
        let rn = self.rn + (self.abs * UNIT_ROUNDOFF + underflow_floor(self.n));
        if rn == 0.0 {
            self.hi
        } else if self.hi == 0.0 {
            // Non-negative (or +inf): the branch-free step holds.
            up_finite(rn * SUM_SLACK)
        } else {
            add_hi(up_finite(rn * SUM_SLACK), self.hi)
        }
    }
}

/// `n * eta` (`eta` the smallest subnormal) without a floating-point
/// multiply: below `2^52` the subnormal with bit pattern `n` is exactly
/// `n * eta`. A multiply with a subnormal result costs a microcode assist
/// (a hundred cycles or more on x86) on every operation; adding the
/// subnormal to a normal number does not.
#[inline(always)]
pub(crate) fn underflow_floor(n: u64) -> f64 {
    if n < 1 << 52 {
        f64::from_bits(n)
    } else {
        n as f64 * MIN_SUBNORMAL
    }
}

/// Whether `c` is `+-2^k` with a normal result for any normal operand: scaling
/// by it is exact as long as the product stays normal.
#[inline]
pub(crate) fn is_pow2(c: f64) -> bool {
    c.is_normal() && c.to_bits() & ((1u64 << 52) - 1) == 0
}

/// The product `c * x` for a power-of-two `c`: exact unless it leaves the
/// normal range, in which case its rounding is recorded.
#[inline(always)]
pub(crate) fn scale_pow2(c: f64, x: f64, acc: &mut ErrAcc) -> f64 {
    let p = c * x;
    // `x = 0` gives an exact 0 (no underflow floor: scaling a zero-centred
    // form by 0.5 must not make a fresh symbol).
    if !(p.abs() >= f64::MIN_POSITIVE && p.abs() < f64::INFINITY) && x != 0.0 {
        acc.rounded(p);
    }
    p
}

/// Merges two sorted term lists into `out`: `fx` maps a coefficient found only
/// in `x`, `fy` one only in `y`, `fxy` a shared one; each records its rounding
/// in `acc`. Zero results are dropped.
///
/// The kernel reserves room for every term once and then writes through a
/// raw pointer: each result is stored unconditionally and the length moves
/// on only when it is non-zero (no capacity check or branch per term).
#[inline(always)]
pub(crate) fn merge_into<A: Array<Item = Term>>(
    x: &[Term],
    y: &[Term],
    out: &mut SmallVec<A>,
    acc: &mut ErrAcc,
    mut fx: impl FnMut(f64, &mut ErrAcc) -> f64,
    mut fy: impl FnMut(f64, &mut ErrAcc) -> f64,
    mut fxy: impl FnMut(f64, f64, &mut ErrAcc) -> f64,
) {
    out.reserve(x.len() + y.len());
    let mut n = out.len();
    let p = out.as_mut_ptr();
    let (mut i, mut j) = (0, 0);
    // SAFETY: `reserve` made room for `n + x.len() + y.len()` terms, and every
    // iteration writes at index `n` after consuming at least one input term,
    // so `n < n0 + i + j + 1 <= capacity` at each write. `Term` is `Copy`, so
    // the unused slots written past the final length need no drop, and the
    // first `n` slots are initialised when `set_len` runs. `i < x.len()` and
    // `j < y.len()` guard every unchecked read.
    unsafe {
        while i < x.len() && j < y.len() {
            let (sx, cx) = *x.get_unchecked(i);
            let (sy, cy) = *y.get_unchecked(j);
            let t = if sx < sy {
                i += 1;
                (sx, fx(cx, acc))
            } else if sy < sx {
                j += 1;
                (sy, fy(cy, acc))
            } else {
                i += 1;
                j += 1;
                (sx, fxy(cx, cy, acc))
            };
            p.add(n).write(t);
            n += usize::from(t.1 != 0.0);
        }
        while i < x.len() {
            let (s, c) = *x.get_unchecked(i);
            let c = fx(c, acc);
            p.add(n).write((s, c));
            n += usize::from(c != 0.0);
            i += 1;
        }
        while j < y.len() {
            let (s, c) = *y.get_unchecked(j);
            let c = fy(c, acc);
            p.add(n).write((s, c));
            n += usize::from(c != 0.0);
            j += 1;
        }
        out.set_len(n);
    }
}

/// Maps one sorted term list into `out`, dropping zero results (the
/// one-list [`merge_into`], with the same unchecked writes).
#[inline(always)]
pub(crate) fn map_into<A: Array<Item = Term>>(
    x: &[Term],
    out: &mut SmallVec<A>,
    acc: &mut ErrAcc,
    mut f: impl FnMut(f64, &mut ErrAcc) -> f64,
) {
    out.reserve(x.len());
    let mut n = out.len();
    let p = out.as_mut_ptr();
    // SAFETY: as in `merge_into`: room for `n + x.len()` terms, one write per
    // input term at index `n <= n0 + k`, `Term` is `Copy`.
    unsafe {
        for &(s, c) in x {
            let c = f(c, acc);
            p.add(n).write((s, c));
            n += usize::from(c != 0.0);
        }
        out.set_len(n);
    }
}

/// Inserts `(s, c)` keeping the list sorted (a fresh symbol usually goes last).
#[inline]
fn insert_sorted<A: Array<Item = Term>>(terms: &mut SmallVec<A>, s: Symbol, c: f64) {
    match terms.last() {
        Some(&(last, _)) if last > s => {
            let pos = terms.partition_point(|t| t.0 < s);
            terms.insert(pos, (s, c));
        }
        _ => terms.push((s, c)),
    }
}

/// Removes all but the `keep` largest terms (by magnitude, ties broken by
/// position) and returns an upper bound on the sum of the removed magnitudes.
/// The kept terms stay sorted. No allocation for up to 33 terms.
///
/// The threshold is found by a selection on the bit patterns of the
/// magnitudes (for non-negative floats the integer order is the float
/// order, so each comparison is one integer compare), and the removed
/// magnitudes are summed in round-to-nearest with their TwoSum errors
/// collected and added once at the end (as in `Affine::radius`), instead of
/// one directed rounding per removed term.
pub(crate) fn condense<A: Array<Item = Term>>(terms: &mut SmallVec<A>, keep: usize) -> f64 {
    let m = terms.len();
    if m <= keep {
        return 0.0;
    }
    let k = m - keep; // how many to remove: the k smallest
    let bits = |t: &Term| t.1.abs().to_bits();
    // `t`: the k-th smallest magnitude (with multiplicity). A merge usually
    // goes one or two terms over the cap, and then one scan keeping the two
    // smallest finds it; larger k take a selection.
    let t = if k <= 2 {
        let (mut m1, mut m2) = (u64::MAX, u64::MAX);
        for b in terms.iter().map(bits) {
            if b < m1 {
                m2 = m1;
                m1 = b;
            } else if b < m2 {
                m2 = b;
            }
        }
        if k == 1 {
            m1
        } else {
            m2
        }
    } else {
        kth_smallest(|| terms.iter().map(bits), k)
    };
    let less = terms.iter().filter(|x| bits(x) < t).count();
    let mut ties = k - less; // how many of the magnitude-t terms go
    let (mut sum, mut err) = (0.0f64, 0.0f64);
    let mut w = 0;
    let v = terms.as_mut_slice();
    for r in 0..m {
        let (s, c) = v[r];
        let b = c.abs().to_bits();
        let go = b < t || (b == t && ties > 0);
        if go {
            ties -= usize::from(b == t);
            let (s2, e) = super::eft::two_sum(sum, c.abs());
            sum = s2;
            err += e.abs();
        } else {
            v[w] = (s, c);
            w += 1;
        }
    }
    terms.truncate(w);
    // The exact removed sum is sum + (signed errors), at most sum + up(err (1 +
    // 2^-20)) with err summed in round-to-nearest (see ErrAcc). Finite terms
    // cannot overflow the sum past what `add_hi` turns into +inf.
    if err == 0.0 {
        sum
    } else {
        add_hi(sum, up_finite(err * SUM_SLACK))
    }
}

/// The `k`-th smallest (with multiplicity, `k >= 1`, at most their number) of
/// the values `v()` yields, bit patterns of non-negative floats (their integer
/// order is the float order). A count per binade below the largest (64 bins,
/// the last holding everything 63 or more binades down) finds the binade of the
/// answer; only its values are then collected and selected among (a merge's
/// magnitudes spread over many binades, so that is a handful, not all of them).
fn kth_smallest<I: Iterator<Item = u64>>(v: impl Fn() -> I, k: usize) -> u64 {
    let top = v().fold(0, |m, b| m.max(b >> 52));
    let bin = |b: u64| (top - (b >> 52)).min(63) as usize;
    let mut count = [0u32; 64];
    for b in v() {
        count[bin(b)] += 1;
    }
    // The smallest values sit in the highest bins.
    let (mut below, mut j) = (0usize, 63usize);
    while below + (count[j] as usize) < k {
        below += count[j] as usize;
        j -= 1;
    }
    let mut same: SmallVec<[u64; 2 * INLINE + 1]> = v().filter(|&b| bin(b) == j).collect();
    *same.select_nth_unstable(k - below - 1).1
}

/// Completes a form built in place: appends `err*e_new` with the cap
/// enforced, or turns it into the entire form if its centre or `err` is not
/// finite. `err` bounds everything the terms do not represent exactly
/// (rounding and approximation errors).
#[inline(always)]
pub(crate) fn finish_in_place(out: &mut Affine, err: f64) {
    if !(out.x0.is_finite() && err.is_finite()) {
        out.x0 = 0.0;
        out.terms.clear();
        out.entire = true;
        return;
    }
    cap_and_insert(&mut out.terms, err, max_terms());
}

/// Assembles a form from the wide scratch buffer (long merges): the cap is
/// enforced there, then the terms move into inline storage.
pub(crate) fn finish_wide(x0: f64, mut terms: Wide, err: f64, dec: Decoration) -> Affine {
    let mut out = Affine::empty(dec);
    finish_wide_into(&mut out, x0, &mut terms, err);
    out
}

/// [`finish_wide`] into an empty form `out` (which keeps its decoration).
fn finish_wide_into(out: &mut Affine, x0: f64, terms: &mut Wide, err: f64) {
    if !(x0.is_finite() && err.is_finite()) {
        out.entire = true;
        return;
    }
    cap_and_insert(terms, err, max_terms());
    out.x0 = x0;
    out.terms.extend_from_slice(terms);
}

/// Appends the error term (if `err > 0`) and enforces the cap `cap >= 1`:
/// if the result would be longer, keeps the `cap - 1` largest terms and puts
/// the rest, with `err`, into one fresh symbol.
#[inline(always)]
pub(crate) fn cap_and_insert<A: Array<Item = Term>>(terms: &mut SmallVec<A>, err: f64, cap: usize) {
    let extra = usize::from(err > 0.0);
    if terms.len() + extra <= cap {
        if extra == 1 {
            insert_sorted(terms, fresh_symbol(), err);
        }
        return;
    }
    condense_and_insert(terms, err, cap);
}

/// The over-the-cap path of [`cap_and_insert`], out of line.
#[inline(never)]
fn condense_and_insert<A: Array<Item = Term>>(terms: &mut SmallVec<A>, err: f64, cap: usize) {
    let removed = condense(terms, cap.max(1) - 1);
    insert_sorted(terms, fresh_symbol(), add_hi(removed, err));
}

/// Merges `x` and `y` and finishes the form, using the inline result directly
/// when the merge fits and the wide scratch buffer otherwise. The centre and
/// its rounding come from `center`, which runs after the merge (so it can use
/// what the coefficient closures gathered).
#[allow(clippy::too_many_arguments)] // reason: the three coefficient maps and the centre are the kernel's whole interface
#[inline(always)]
pub(crate) fn merge_finish(
    x: &[Term],
    y: &[Term],
    dec: Decoration,
    acc: ErrAcc,
    fx: impl FnMut(f64, &mut ErrAcc) -> f64,
    fy: impl FnMut(f64, &mut ErrAcc) -> f64,
    fxy: impl FnMut(f64, f64, &mut ErrAcc) -> f64,
    center: impl FnOnce(&mut ErrAcc) -> f64,
) -> Affine {
    let mut out = MaybeUninit::<Affine>::uninit();
    merge_finish_into(&mut out, x, y, dec, acc, fx, fy, fxy, center);
    // SAFETY: `merge_finish_into` always initialises `out` (its first statement).
    unsafe { out.assume_init() }
}

/// [`merge_finish`] writing into the caller's slot. Out of line on purpose:
/// a call that fills a `&mut MaybeUninit` is what lets the optimizer build
/// the form straight in the caller's return place, instead of in a local
/// copied out on return (a 280-byte copy, about a fifth of a short `+`).
#[allow(clippy::too_many_arguments)] // reason: as merge_finish
#[inline(never)]
fn merge_finish_into(
    slot: &mut MaybeUninit<Affine>,
    x: &[Term],
    y: &[Term],
    dec: Decoration,
    mut acc: ErrAcc,
    fx: impl FnMut(f64, &mut ErrAcc) -> f64,
    fy: impl FnMut(f64, &mut ErrAcc) -> f64,
    fxy: impl FnMut(f64, f64, &mut ErrAcc) -> f64,
    center: impl FnOnce(&mut ErrAcc) -> f64,
) {
    let out = slot.write(Affine::empty(dec));
    if x.len() + y.len() <= INLINE {
        merge_into(x, y, &mut out.terms, &mut acc, fx, fy, fxy);
        out.x0 = center(&mut acc);
        finish_in_place(out, acc.total());
    } else {
        merge_wide(out, x, y, acc, fx, fy, fxy, center);
    }
}

/// The long-merge path of [`merge_finish`], kept out of line.
#[allow(clippy::too_many_arguments)] // reason: as merge_finish
#[inline(never)]
fn merge_wide(
    out: &mut Affine,
    x: &[Term],
    y: &[Term],
    mut acc: ErrAcc,
    fx: impl FnMut(f64, &mut ErrAcc) -> f64,
    fy: impl FnMut(f64, &mut ErrAcc) -> f64,
    fxy: impl FnMut(f64, f64, &mut ErrAcc) -> f64,
    center: impl FnOnce(&mut ErrAcc) -> f64,
) {
    let mut wide = Wide::new();
    merge_into(x, y, &mut wide, &mut acc, fx, fy, fxy);
    let x0 = center(&mut acc);
    finish_wide_into(out, x0, &mut wide, acc.total());
}

/// Maps `x`'s terms and finishes the form (the one-operand [`merge_finish`]).
#[inline(always)]
pub(crate) fn map_finish(
    x: &[Term],
    dec: Decoration,
    acc: ErrAcc,
    f: impl FnMut(f64, &mut ErrAcc) -> f64,
    center: impl FnOnce(&mut ErrAcc) -> f64,
) -> Affine {
    let mut out = MaybeUninit::<Affine>::uninit();
    map_finish_into(&mut out, x, dec, acc, f, center);
    // SAFETY: `map_finish_into` always initialises `out` (its first statement).
    unsafe { out.assume_init() }
}

/// [`map_finish`] into the caller's slot, out of line for the reason given
/// at [`merge_finish_into`].
#[inline(never)]
fn map_finish_into(
    slot: &mut MaybeUninit<Affine>,
    x: &[Term],
    dec: Decoration,
    mut acc: ErrAcc,
    f: impl FnMut(f64, &mut ErrAcc) -> f64,
    center: impl FnOnce(&mut ErrAcc) -> f64,
) {
    let out = slot.write(Affine::empty(dec));
    map_into(x, &mut out.terms, &mut acc, f);
    out.x0 = center(&mut acc);
    finish_in_place(out, acc.total());
}

/// A copy of `x` built in the caller's slot (see [`merge_finish_into`]):
/// [`Affine`]'s `Clone`.
#[inline(never)]
pub(crate) fn clone_into(slot: &mut MaybeUninit<Affine>, x: &Affine) {
    let out = slot.write(Affine::empty(x.dec));
    out.x0 = x.x0;
    out.entire = x.entire;
    out.terms.extend_from_slice(&x.terms);
    out.range = x.range;
}

#[cfg(test)]
mod tests {
    use super::*;
    use test_rng::{Random, XorShift64};

    fn syms(n: usize) -> Vec<Symbol> {
        (0..n).map(|_| fresh_symbol()).collect()
    }

    #[test]
    fn condense_keeps_the_largest_in_order() {
        let s = syms(6);
        let mut t: Terms = [
            (s[0], 1.0),
            (s[1], -5.0),
            (s[2], 0.5),
            (s[3], 3.0),
            (s[4], -0.25),
            (s[5], 2.0),
        ]
        .into_iter()
        .collect();
        let removed = condense(&mut t, 3);
        assert_eq!(t.as_slice(), &[(s[1], -5.0), (s[3], 3.0), (s[5], 2.0)]);
        assert_eq!(removed, 1.75);
    }

    #[test]
    fn condense_removes_the_k_smallest_for_every_k() {
        // Against a sort: the kept terms are the `keep` largest magnitudes (ties
        // go by position, first ones removed), in symbol order, and the removed
        // bound is at least their exact sum. Small value sets make ties common.
        let mut rng = XorShift64::new(0x9E37_79B9_7F4A_7C15);
        let mut next = || rng.next_u64();
        for round in 0..3000 {
            let m = 2 + (next() % 32) as usize;
            let keep = m - 1 - (round % 4).min(m - 1);
            let s = syms(m);
            let mut t: Terms = s
                .iter()
                .map(|&x| {
                    let v = [0.25, 0.5, 1.0, 1.5, 3.0, 1e-300][(next() % 6) as usize];
                    (x, if next() % 2 == 0 { v } else { -v })
                })
                .collect();
            let mut order: Vec<usize> = (0..m).collect();
            order.sort_by(|&a, &b| t[a].1.abs().total_cmp(&t[b].1.abs()).then(a.cmp(&b)));
            let mut gone: Vec<usize> = order[..m - keep].to_vec();
            gone.sort_unstable();
            let exact: f64 = gone.iter().map(|&i| t[i].1.abs()).sum();
            let want: Vec<Term> = (0..m).filter(|i| !gone.contains(i)).map(|i| t[i]).collect();
            let removed = condense(&mut t, keep);
            assert_eq!(t.as_slice(), want.as_slice(), "m {m} keep {keep}");
            assert!(removed >= exact, "m {m} keep {keep}: {removed} < {exact}");
        }
    }

    #[test]
    fn kth_smallest_matches_a_sort() {
        let mut rng = XorShift64::new(0x1234_5678_9ABC_DEF1);
        for round in 0..5000 {
            let m = 1 + (rng.next_u64() % 40) as usize;
            let v: Vec<u64> = (0..m)
                .map(|_| {
                    // Magnitudes over a few binades or hundreds of them, ties, zeros.
                    let e = if round % 3 == 0 {
                        rng.next_u64() % 4
                    } else {
                        rng.next_u64() % 1500
                    };
                    let mant = if round % 5 == 0 {
                        0
                    } else {
                        rng.next_u64() >> 12
                    };
                    if rng.next_u64() % 17 == 0 {
                        0
                    } else {
                        (e + 100) << 52 | mant
                    }
                })
                .collect();
            let mut sorted = v.clone();
            sorted.sort_unstable();
            for k in 1..=m {
                assert_eq!(
                    kth_smallest(|| v.iter().copied(), k),
                    sorted[k - 1],
                    "round {round} k {k}"
                );
            }
        }
    }

    #[test]
    fn condense_breaks_ties_by_count() {
        let s = syms(4);
        let mut t: Terms = s.iter().map(|&x| (x, 1.0)).collect();
        let removed = condense(&mut t, 1);
        assert_eq!(t.len(), 1);
        assert_eq!(removed, 3.0);
    }

    #[test]
    fn cap_and_insert_respects_the_cap() {
        for cap in 1..6 {
            let s = syms(8);
            let mut t: Terms = s
                .iter()
                .enumerate()
                .map(|(i, &x)| (x, 1.0 + i as f64))
                .collect();
            let total: f64 = t.iter().map(|x| x.1).sum();
            cap_and_insert(&mut t, 0.125, cap);
            assert_eq!(t.len(), cap);
            // The radius never shrinks: condensation only moves magnitude around.
            let after: f64 = t.iter().map(|x| x.1.abs()).sum();
            assert!(after >= total + 0.125);
            assert!(t.windows(2).all(|w| w[0].0 < w[1].0));
        }
    }

    #[test]
    fn err_acc_bounds_its_sum() {
        let mut a = ErrAcc::default();
        assert_eq!(a.total(), 0.0);
        a.exact(-1e-17);
        a.rounded(1.0);
        a.bound(1e-20);
        assert!(a.total() >= 1e-17 + UNIT_ROUNDOFF + 1e-20);
        let mut b = ErrAcc::default();
        b.rounded(f64::INFINITY);
        assert!(!b.total().is_finite());
        let mut c = ErrAcc::default();
        c.exact(f64::NAN);
        assert!(!c.total().is_finite());
    }

    #[test]
    fn merge_drops_zeros_and_keeps_order() {
        let s = syms(4);
        let x: Terms = [(s[0], 1.0), (s[2], 2.0)].into_iter().collect();
        let y: Terms = [(s[1], 3.0), (s[2], -2.0), (s[3], 4.0)]
            .into_iter()
            .collect();
        let mut out = Terms::new();
        let mut acc = ErrAcc::default();
        merge_into(
            &x,
            &y,
            &mut out,
            &mut acc,
            |a, _| a,
            |b, _| b,
            |a, b, _| a + b,
        );
        assert_eq!(out.as_slice(), &[(s[0], 1.0), (s[1], 3.0), (s[3], 4.0)]);
    }

    /// A 10,000-operation chain: the cap holds at every step and the result
    /// still encloses the chain evaluated in f64 at sample inputs.
    #[test]
    fn long_chain_respects_the_cap_and_stays_sound() {
        use super::super::arith::{add, mul, scale, shift, sqr};
        use super::super::trig::sin;
        fn step_f(z: f64, x: f64, y: f64, i: usize) -> f64 {
            match i % 4 {
                0 => (z * 1.1 + x).sin(),
                1 => z * 0.5 + x * y,
                2 => z * z * 0.25 + 0.1 * y,
                _ => z - 0.3 * x,
            }
        }
        let x = Affine::from_range(0.1, 0.2);
        let y = Affine::from_range(-0.3, 0.1);
        let mut z = Affine::from_range(0.0, 0.05);
        let cap = max_terms();
        for i in 0..10_000 {
            z = match i % 4 {
                0 => sin(&add(&scale(&z, 1.1), &x)),
                1 => add(&scale(&z, 0.5), &mul(&x, &y)),
                2 => add(&scale(&sqr(&z), 0.25), &scale(&y, 0.1)),
                _ => sub_form(&z, &scale(&x, 0.3)),
            };
            assert!(z.len() <= cap, "step {i}: {} terms", z.len());
            assert!(!z.is_entire(), "step {i}");
        }
        let b = z.bounds();
        assert!(b.width() < 10.0, "{b:?}");
        for xs in [0.1, 0.15, 0.2, 0.1234] {
            for ys in [-0.3, 0.0, 0.1, -0.17] {
                for zs in [0.0, 0.05, 0.025] {
                    let mut v = zs;
                    for i in 0..10_000 {
                        v = step_f(v, xs, ys, i);
                    }
                    // The f64 chain has its own rounding; a little slack for it.
                    assert!(
                        b.lo() - 1e-9 <= v && v <= b.hi() + 1e-9,
                        "{v} outside {b:?}"
                    );
                }
            }
        }
        let _ = shift(&x, 0.0);
        fn sub_form(a: &Affine, b: &Affine) -> Affine {
            super::super::arith::sub(a, b)
        }
    }

    #[test]
    fn scaling_zero_by_a_power_of_two_is_exact() {
        let mut acc = ErrAcc::default();
        assert_eq!(scale_pow2(0.5, 0.0, &mut acc), 0.0);
        assert_eq!(scale_pow2(-4.0, -0.0, &mut acc), 0.0);
        assert_eq!(acc.total(), 0.0);
        // An underflow is still recorded.
        assert_eq!(scale_pow2(0.5, f64::from_bits(1), &mut acc), 0.0);
        assert!(acc.total() > 0.0);
    }

    #[test]
    fn underflow_floor_is_n_subnormals() {
        for n in [0u64, 1, 2, 3, 17, 1 << 40, (1 << 52) - 1, 1 << 52, 1 << 60] {
            assert_eq!(underflow_floor(n), n as f64 * MIN_SUBNORMAL, "{n}");
        }
    }

    #[test]
    fn powers_of_two() {
        assert!(is_pow2(2.0) && is_pow2(-0.5) && is_pow2(1.0));
        assert!(!is_pow2(3.0) && !is_pow2(0.0) && !is_pow2(f64::INFINITY) && !is_pow2(5e-324));
    }
}
