//! Noise over a texel's patch too wide for one second-order expansion
//! ([`TAYLOR_RADIUS_MAX`]) but under a cell or so: the patch's square
//! `(s, t)` split into `ns x nt` pieces, the expansion ([`super::taylor`]) on
//! each piece, and one affine form that encloses every piece's.
//!
//! # The merge
//! The input `x_k = c_k + a_k s + b_k t +- r_k` restricted to the piece
//! `s = sm + hs s'`, `t = tm + ht t'` (`hs = 1/ns`, `ht = 1/nt`, `s', t'` in
//! `[-1, 1]`) is the input `c_k + a_k sm + b_k tm + (a_k hs) s' + (b_k ht) t'
//! +- r_k` (the centre's rounding in the error term; `hs`, `ht` are powers of
//! two, so the slopes are exact), clipped to the whole input's box. Its
//! expansion is `C + A s' + B t' +- E`, which in the patch's own symbols is
//!
//! ```text
//! alpha + beta s + gamma t +- E,   beta = A / hs, gamma = B / ht,
//! alpha = C - beta sm - gamma tm        (s, t in the piece)
//! ```
//!
//! With the pieces' mean slopes `a`, `b`, the residual `noise - a s - b t` is,
//! on piece `q`, within `E_q` of the linear `alpha_q + (beta_q - a) s +
//! (gamma_q - b) t`, whose extremes over the piece are at its corners. The
//! residual's range over every piece's corners, `[lo, hi]`, gives the merged
//! form `mid + a s + b t +- rad`. The pieces cover the square, so it encloses
//! the noise of the whole patch; it is also clipped to the hull of the pieces'
//! own bounds (mixed mode).
//!
//! Why it pays: one expansion over the whole patch needs the cubic remainder
//! `C_3 r^3 / 6` of the whole radius (past a tenth of a cell it outgrows the
//! value's range), the cells' polynomials lose the correlation in their
//! products, and the box range keeps none. The pieces' remainders are the cube
//! of their size smaller; what the merge adds is the change of the slope
//! across the patch, about `|H| r^2` (a quadratic's distance from its best
//! line). Measured in BENCHMARKS.md, "Noise of wide patches by pieces".

use affine_core::affine::{fresh_symbol, Affine};
use affine_core::round::add_up;
use affine_core::{Interval, Raa};

use super::affine::{boxed, Boxed};
use super::patch::Patch;
use super::perlin::Lattice;
use super::rig::R;
use super::taylor::{snoise_taylor_in, TAYLOR_RADIUS_MAX};

/// The most pieces along `s` and along `t`, powers of two (so that the
/// pieces' centres and half-sides are exact): 8 along `s`, where a sphere's
/// texel is about twice as long as along `t` near the equator, 4 along `t`.
/// Measured against square splits of 4 and of 8 per side in BENCHMARKS.md,
/// "Noise of wide patches by pieces".
pub const MOST_PIECES: (usize, usize) = (8, 4);

/// The expansion's limit a piece is sized against, with room for the
/// expansion point's move onto its grid.
const PIECE_RADIUS: f64 = 0.95 * TAYLOR_RADIUS_MAX;

/// The fewest pieces `ns x nt` (powers of two up to [`MOST_PIECES`], not both
/// 1: that is the plain expansion) whose every piece reaches at most
/// [`PIECE_RADIUS`] from its centre along every axis:
/// `|a_k| / ns + |b_k| / nt + r_k`.
fn split_of<const D: usize>(patch: &Patch<D>) -> Option<(usize, usize)> {
    let sides = [1usize, 2, 4, 8];
    let fits = |ns: usize, nt: usize| {
        (0..D).all(|k| {
            let reach = add_up(
                add_up(patch.a[k].abs() / ns as f64, patch.b[k].abs() / nt as f64),
                patch.r[k],
            );
            reach <= PIECE_RADIUS
        })
    };
    let mut best: Option<(usize, usize)> = None;
    for ns in sides.into_iter().filter(|&n| n <= MOST_PIECES.0) {
        for nt in sides.into_iter().filter(|&n| n <= MOST_PIECES.1) {
            if ns * nt == 1 || !fits(ns, nt) {
                continue;
            }
            if best.is_none_or(|(bs, bt)| ns * nt < bs * bt) {
                best = Some((ns, nt));
            }
        }
    }
    best
}

/// The input's axis `k` over the piece `s = sm + hs s'`, `t = tm + ht t'`:
/// `c + a sm + b tm` (its rounding in the error term) `+ (a hs) s' + (b ht) t'
/// +- r`, clipped to the input's box `bx`. `hs`, `ht` are powers of two, so
/// the slopes are exact but for an underflow, which the smallest normal
/// number in the error term covers.
fn piece_input<const D: usize>(
    patch: &Patch<D>,
    bx: &Boxed<D>,
    k: usize,
    (sm, hs): (f64, f64),
    (tm, ht): (f64, f64),
) -> Raa {
    let x0 = R::point(patch.c[k])
        + R::point(patch.a[k]) * R::point(sm)
        + R::point(patch.b[k]) * R::point(tm);
    let err = add_up(add_up(patch.r[k], x0.rad()), f64::MIN_POSITIVE);
    Raa::from_parts(x0.mid(), patch.a[k] * hs, patch.b[k] * ht, err)
        .clip(Interval::new(bx.lo[k], bx.hi[k]))
}

/// The merged form `c + a s + b t +- err` over a patch's symbols `s`, `t`,
/// and a range of the noise beside it.
#[derive(Clone, Copy, Debug)]
struct Merged {
    c: f64,
    a: f64,
    b: f64,
    err: f64,
    /// The hull of the pieces' bounds (mixed mode: the merged form is
    /// clipped to it).
    range: R,
}

impl Merged {
    /// [`Merged::range`] as an [`Interval`].
    fn interval(&self) -> Interval {
        Interval::new(self.range.lo, self.range.hi)
    }
}

/// `snoise` over `patch` (inside the input box `bx`) by the pieces'
/// expansions (see the module docs), or `None` where no split within
/// [`MOST_PIECES`] brings every piece within the expansion's reach (or an
/// expansion fails).
fn merged_pieces<const D: usize>(
    patch: &Patch<D>,
    bx: &Boxed<D>,
    lattice: &Lattice<D>,
) -> Option<Merged> {
    if bx.entire {
        return None;
    }
    let (ns, nt) = split_of(patch)?;
    let (hs, ht) = (1.0 / ns as f64, 1.0 / nt as f64);
    // Per piece: (alpha, beta, gamma, E, sm, tm), alpha as an enclosure.
    let mut pieces = [(R::point(0.0), 0.0, 0.0, 0.0, 0.0, 0.0); { MOST_PIECES.0 * MOST_PIECES.1 }];
    // The hull of the pieces' own bounds: a range of the patch's noise.
    let mut hull = R::new(f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..ns {
        for j in 0..nt {
            let sm = -1.0 + (2 * i + 1) as f64 * hs;
            let tm = -1.0 + (2 * j + 1) as f64 * ht;
            let x: [Raa; D] =
                core::array::from_fn(|k| piece_input(patch, bx, k, (sm, hs), (tm, ht)));
            let bx = boxed(&x);
            let t = snoise_taylor_in(
                &x,
                &bx,
                lattice,
                Some(&Patch::of_raa_within(&x, bx.lo, bx.hi)),
            )?;
            if t.is_entire() {
                return None;
            }
            // In the patch's symbols: s' = (s - sm) / hs; hs is a power of
            // two, so the slopes are exact.
            let (beta, gamma) = (t.coeff_u() / hs, t.coeff_v() / ht);
            let alpha = R::point(t.center())
                - R::point(beta) * R::point(sm)
                - R::point(gamma) * R::point(tm);
            pieces[i * nt + j] = (alpha, beta, gamma, t.err(), sm, tm);
            let b = t.bounds();
            hull = hull.hull(R::new(b.lo(), b.hi()));
        }
    }
    let n = ns * nt;
    let pieces = &pieces[..n];
    let k = n as f64;
    let a = pieces.iter().map(|q| q.1).sum::<f64>() / k;
    let b = pieces.iter().map(|q| q.2).sum::<f64>() / k;
    // The residual `noise - a s - b t` over every piece: between `lo` and
    // `hi`; the merged form is its midpoint plus the slopes.
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &(alpha, beta, gamma, e, sm, tm) in pieces {
        let (db, dg) = (R::point(beta) - R::point(a), R::point(gamma) - R::point(b));
        let e = R::new(-e, e);
        for s in [sm - hs, sm + hs] {
            for t in [tm - ht, tm + ht] {
                let r = alpha + db * R::point(s) + dg * R::point(t) + e;
                lo = lo.min(r.lo);
                hi = hi.max(r.hi);
            }
        }
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let mid = R::new(lo, hi);
    Some(Merged {
        c: mid.mid(),
        a,
        b,
        err: mid.rad(),
        range: hull,
    })
}

/// `snoise` of the fixed-size inputs `p` by the merged pieces (`s`, `t` the
/// slots `u`, `v`), or `None` where the patch is too wide for [`MOST_PIECES`]
/// pieces per side (or an expansion fails). What [`Raa`]'s noise takes past
/// the expansion's radius.
pub fn snoise_split_taylor<const D: usize>(p: &[Raa; D], lattice: &Lattice<D>) -> Option<Raa> {
    snoise_split_taylor_raa(p, &boxed(p), lattice)
}

/// [`snoise_split_taylor`] on the sparse form (`s`, `t` the two symbols of
/// largest weight, [`Patch::of_affine_symbols`]).
pub fn snoise_split_taylor_sparse<const D: usize>(
    p: &[Affine; D],
    lattice: &Lattice<D>,
) -> Option<Affine> {
    snoise_split_taylor_affine(p, &boxed(p), lattice)
}

/// [`merged_pieces`] on the fixed-size form: `s`, `t` its slots `u`, `v`.
pub(crate) fn snoise_split_taylor_raa<const D: usize>(
    p: &[Raa; D],
    bx: &Boxed<D>,
    lattice: &Lattice<D>,
) -> Option<Raa> {
    let m = merged_pieces(&Patch::of_raa(p), bx, lattice)?;
    // Exactly the form the residual was bounded against.
    let out = Raa::from_parts(m.c, m.a, m.b, m.err);
    Some(out.clip(m.interval()).with_decoration(bx.dec))
}

/// [`merged_pieces`] on the sparse form: `s`, `t` the inputs' two symbols
/// of largest weight ([`Patch::of_affine_symbols`]), the error term one
/// fresh symbol.
pub(crate) fn snoise_split_taylor_affine<const D: usize>(
    p: &[Affine; D],
    bx: &Boxed<D>,
    lattice: &Lattice<D>,
) -> Option<Affine> {
    let (patch, [s, t]) = Patch::of_affine_symbols(p);
    let m = merged_pieces(&patch, bx, lattice)?;
    let terms = [(s, m.a), (t, m.b)]
        .into_iter()
        .filter_map(|(sym, c)| sym.map(|sym| (sym, c)))
        .chain([(fresh_symbol(), m.err)]);
    Some(
        Affine::from_terms(m.c, terms)
            .clip(m.interval())
            .with_decoration(bx.dec),
    )
}
