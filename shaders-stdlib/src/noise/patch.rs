//! The range of `snoise` over a *patch*: the surface piece a texel's input
//! covers, split where the range is loose (branch and bound).
//!
//! An affine input `x_k = c_k + a_k s + b_k t + r_k e` (`s`, `t` the texel's
//! two symbols, `e` everything else, all in `[-1, 1]`) covers a two-sided
//! patch of the lattice, but its bounds are the axis-aligned box around it:
//! on a sphere's texel the box is as thick as it is wide, and past a quarter
//! cell the box's interval range ([`snoise_box`]) is all the noise forms
//! have (their correlated parts no longer pay, `super::affine`). Here the
//! square `(s, t)` is split instead: each piece's box hugs its part of the
//! patch, and the hull of the pieces' ranges encloses the noise of the whole
//! patch (the pieces cover the square, every `e` is kept in each piece's box).
//!
//! Which piece to split: the value at each piece's centre is a point of the
//! range, so `M = max` of the centre values is a lower bound of the maximum
//! and `m = min` an upper bound of the minimum; the piece whose range reaches
//! past `[m, M]` by the most is split into four, while fewer than
//! [`MAX_PIECES`] pieces are made and some piece reaches past by more than
//! [`SPLIT_SLACK`]. The whole square starts as the proved range `[-1, 1]` of
//! `snoise`, so it is always split and its own box never evaluated: one split
//! costs four box ranges where the unsplit box cost one, over boxes a quarter
//! the size (fewer cells each).
//!
//! Measured on eroded's octaves (the figures' sphere at 512^2, median
//! enclosure width of `2 |0.5 - noise|` over the texels, against the unsplit
//! box): see BENCHMARKS.md, "Noise of wide patches".

use affine_core::affine::{Affine, Symbol};
use affine_core::round::add_up;
use affine_core::{AffineCarrier, Raa};

use super::perlin::Lattice;
use super::range::snoise_box;
use super::rig::R;
use super::Noise;

/// Pieces at most (each one box range and one point value): 4 is one split
/// into quarters. Every further split (3 more pieces) narrowed the wide
/// octaves a little more at about a tenth more of a turbulence shader's time
/// (BENCHMARKS.md, "Noise of wide patches").
pub const MAX_PIECES: usize = 4;

/// Boxes whose widest side (in lattice cells) is at most this are not split:
/// below a quarter cell the noise forms' own enclosures are about as tight.
pub const SPLIT_MIN_SIDE: f64 = 0.25;

/// A piece that reaches past the sampled range by less than this (in snoise
/// units, whose full range is 2) is not split.
pub const SPLIT_SLACK: f64 = 0.02;

/// A patch `x_k = c_k + a_k s + b_k t + [-r_k, r_k]` over `(s, t)` in
/// `[-1, 1]^2`, inside the bounds `[lo_k, hi_k]` of the input.
#[derive(Clone, Copy, Debug)]
pub struct Patch<const D: usize> {
    /// Centres.
    pub c: [f64; D],
    /// Coefficients of `s`.
    pub a: [f64; D],
    /// Coefficients of `t`.
    pub b: [f64; D],
    /// Radii of everything else (rounded up).
    pub r: [f64; D],
    /// The input's bounds (every sub-box is clipped to them).
    pub lo: [f64; D],
    /// The input's bounds.
    pub hi: [f64; D],
}

impl<const D: usize> Patch<D> {
    /// The box of the piece `s in [s0, s1]`, `t in [t0, t1]`, outward rounded
    /// and clipped to the input's bounds.
    fn piece_box(&self, (s0, s1): (f64, f64), (t0, t1): (f64, f64)) -> ([f64; D], [f64; D]) {
        let (s, t) = (R::new(s0, s1), R::new(t0, t1));
        let mut lo = [0.0; D];
        let mut hi = [0.0; D];
        for k in 0..D {
            let x = R::point(self.c[k])
                + R::point(self.a[k]) * s
                + R::point(self.b[k]) * t
                + R::new(-self.r[k], self.r[k]);
            lo[k] = x.lo.max(self.lo[k]);
            hi[k] = x.hi.min(self.hi[k]);
            if lo[k] > hi[k] {
                // Only rounding can cross them; the input's bounds are sound.
                (lo[k], hi[k]) = (self.lo[k], self.hi[k]);
            }
        }
        (lo, hi)
    }

    /// The patch of sparse affine inputs inside their bounds: `s`, `t` are
    /// the two symbols with the largest coefficients summed over the axes (a
    /// texel's `u` and `v`), every other symbol goes into `r`. The bounds must
    /// be finite (the noise of an unbounded input is the full range anyway).
    pub fn of_affine(p: &[Affine; D]) -> Patch<D> {
        Patch::of_affine_symbols(p).0
    }

    /// [`Patch::of_affine`] with the symbols taken as `s` and `t` (`None`
    /// where the inputs have fewer symbols).
    pub fn of_affine_symbols(p: &[Affine; D]) -> (Patch<D>, [Option<Symbol>; 2]) {
        let (mut s, mut t) = ((None::<Symbol>, 0.0f64), (None::<Symbol>, 0.0f64));
        for x in p {
            for &(sym, _) in x.terms() {
                if s.0 == Some(sym) || t.0 == Some(sym) {
                    continue;
                }
                let w: f64 = p.iter().map(|y| coefficient(y, sym).abs()).sum();
                if w > s.1 {
                    t = s;
                    s = (Some(sym), w);
                } else if w > t.1 {
                    t = (Some(sym), w);
                }
            }
        }
        let mut patch = Patch {
            c: [0.0; D],
            a: [0.0; D],
            b: [0.0; D],
            r: [0.0; D],
            lo: core::array::from_fn(|k| p[k].bounds().lo()),
            hi: core::array::from_fn(|k| p[k].bounds().hi()),
        };
        for k in 0..D {
            patch.c[k] = p[k].center();
            for &(sym, coef) in p[k].terms() {
                if Some(sym) == s.0 {
                    patch.a[k] = coef;
                } else if Some(sym) == t.0 {
                    patch.b[k] = coef;
                } else {
                    patch.r[k] = add_up(patch.r[k], coef.abs());
                }
            }
        }
        (patch, [s.0, t.0])
    }

    /// The patch of fixed-size inputs: `s`, `t` are the slots `u`, `v`, the
    /// error term is `r`; inside the inputs' (finite) bounds.
    pub fn of_raa(p: &[Raa; D]) -> Patch<D> {
        Patch::of_raa_within(
            p,
            core::array::from_fn(|k| p[k].bounds().lo()),
            core::array::from_fn(|k| p[k].bounds().hi()),
        )
    }

    /// [`Patch::of_raa`] with the inputs' bounds `[lo, hi]` already at hand.
    pub(crate) fn of_raa_within(p: &[Raa; D], lo: [f64; D], hi: [f64; D]) -> Patch<D> {
        Patch {
            c: core::array::from_fn(|k| p[k].center()),
            a: core::array::from_fn(|k| p[k].coeff_u()),
            b: core::array::from_fn(|k| p[k].coeff_v()),
            r: core::array::from_fn(|k| p[k].err()),
            lo,
            hi,
        }
    }

    /// The point of the patch at `(s, t)` with the other symbols at 0 (only
    /// steers the splitting: it lies in the patch up to rounding).
    fn point(&self, s: f64, t: f64) -> [f64; D] {
        core::array::from_fn(|k| {
            (self.c[k] + self.a[k] * s + self.b[k] * t).clamp(self.lo[k], self.hi[k])
        })
    }
}

/// The affine carriers whose inputs give their [`Patch`]: the fixed-size
/// form by its slots ([`Patch::of_raa`]), the sparse form by its two symbols
/// of largest weight ([`Patch::of_affine`]). The inputs' bounds must be
/// finite.
pub trait OnPatch: AffineCarrier {
    /// The patch of the inputs `p`.
    fn patch<const D: usize>(p: &[Self; D]) -> Patch<D>;
}

impl OnPatch for Raa {
    fn patch<const D: usize>(p: &[Raa; D]) -> Patch<D> {
        Patch::of_raa(p)
    }
}

impl OnPatch for Affine {
    fn patch<const D: usize>(p: &[Affine; D]) -> Patch<D> {
        Patch::of_affine(p)
    }
}

/// The coefficient of `sym` in `x` (0 if absent).
fn coefficient(x: &Affine, sym: Symbol) -> f64 {
    x.terms().iter().find(|t| t.0 == sym).map_or(0.0, |t| t.1)
}

/// One piece of the square: its sides and its range.
#[derive(Clone, Copy)]
struct Piece {
    s: (f64, f64),
    t: (f64, f64),
    range: R,
}

/// `snoise` over the input box `[lo, hi]`: where its widest side passes
/// [`SPLIT_MIN_SIDE`], the hull of the box ranges of the pieces of the patch
/// `patch()` builds (split as the module docs say); otherwise the box's own
/// range, and the patch is never built (the narrow case is the common one).
pub fn snoise_patch<const D: usize>(
    lo: &[f64; D],
    hi: &[f64; D],
    lattice: &Lattice<D>,
    patch: impl FnOnce() -> Patch<D>,
) -> R {
    let widest = (0..D).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
    if widest <= SPLIT_MIN_SIDE {
        return snoise_box(lo, hi, lattice);
    }
    let patch = &patch();
    // The root piece is the proved range of snoise: it is always split, so
    // its own box is never evaluated.
    let root = R::new(-1.0, 1.0);
    let mut pieces: [Option<Piece>; MAX_PIECES] = [None; MAX_PIECES];
    pieces[0] = Some(Piece {
        s: (-1.0, 1.0),
        t: (-1.0, 1.0),
        range: root,
    });
    let mut made = 1;
    let centre = <f64 as Noise>::snoise_on(&patch.point(0.0, 0.0), lattice);
    let (mut m, mut big_m) = (centre, centre);
    while made + 3 <= MAX_PIECES {
        // The piece reaching farthest past the sampled range [m, M].
        let mut worst = None;
        let mut excess = SPLIT_SLACK;
        for (i, p) in pieces[..made].iter().enumerate() {
            let p = p.as_ref().expect("made pieces are set");
            let e = (p.range.hi - big_m).max(m - p.range.lo);
            if e > excess {
                excess = e;
                worst = Some(i);
            }
        }
        let Some(i) = worst else { break };
        let p = pieces[i].take().expect("made pieces are set");
        let sm = 0.5 * p.s.0 + 0.5 * p.s.1;
        let tm = 0.5 * p.t.0 + 0.5 * p.t.1;
        let quarters = [
            ((p.s.0, sm), (p.t.0, tm)),
            ((sm, p.s.1), (p.t.0, tm)),
            ((p.s.0, sm), (tm, p.t.1)),
            ((sm, p.s.1), (tm, p.t.1)),
        ];
        for (q, &(s, t)) in quarters.iter().enumerate() {
            let (lo, hi) = patch.piece_box(s, t);
            // A quarter's range is inside its parent's (both sound).
            let range = snoise_box(&lo, &hi, lattice).meet(p.range);
            let v = <f64 as Noise>::snoise_on(
                &patch.point(0.5 * s.0 + 0.5 * s.1, 0.5 * t.0 + 0.5 * t.1),
                lattice,
            );
            m = m.min(v);
            big_m = big_m.max(v);
            let slot = if q == 0 { i } else { made + q - 1 };
            pieces[slot] = Some(Piece { s, t, range });
        }
        made += 3;
    }
    pieces[..made]
        .iter()
        .map(|p| p.expect("made pieces are set").range)
        .reduce(R::hull)
        .unwrap_or(root)
}
