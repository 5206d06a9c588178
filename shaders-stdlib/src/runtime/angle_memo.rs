//! The sphere's angle functions, kept between evaluations.
//!
//! The sphere's globals start from `sin` and `cos` of `theta = 2 PI (u - 1/2)`
//! and of `phi = PI (v - 1/2)`: one function of `u` only and one of `v` only. A
//! bake's texels of one row share their `v` range and those of one column their
//! `u` range, so of the two `sin_cos` a texel pays (a fifth of a cheap shader's
//! `raa` texel), nearly all were computed before. [`AngleMemo`] keeps the last
//! results per input, and [`Sphere::shade_memo`](super::Sphere::shade_memo)
//! takes them from it.

use affine_core::{Interval, Raa};

use super::Real;

/// The number types whose operations are pure functions of their operands: the
/// same input gives the same output, bit for bit, whenever it is computed, so a
/// result kept from an earlier evaluation is the one a new evaluation would
/// compute. `f32`, `f64`, [`Interval`] and [`Raa`] (its slots are the inputs' and
/// its error term is private to each value).
///
/// Not the sparse `Affine` form: its nonlinear operations mint noise symbols, so
/// a form kept from an earlier evaluation could share a symbol with an
/// unrelated value of the next one, which would correlate what is independent.
pub trait PureCarrier: Real + PartialEq {
    /// A hash of the value's parts, to pick its set (values equal bit for bit
    /// hash alike; any other difference only costs a recomputation).
    fn memo_hash(&self) -> u64;
}

impl PureCarrier for f32 {
    fn memo_hash(&self) -> u64 {
        u64::from(self.to_bits())
    }
}

impl PureCarrier for f64 {
    fn memo_hash(&self) -> u64 {
        self.to_bits()
    }
}

impl PureCarrier for Interval {
    fn memo_hash(&self) -> u64 {
        self.lo().to_bits() ^ self.hi().to_bits().rotate_left(29)
    }
}

impl PureCarrier for Raa {
    fn memo_hash(&self) -> u64 {
        // A texel's input is its centre and one coefficient (the other is 0).
        self.center().to_bits() ^ (self.coeff_u() + self.coeff_v()).to_bits().rotate_left(29)
    }
}

/// Sets per angle, of two entries each: a bake tile is 16 cells wide and
/// high, and the hierarchy's blocks add a few ranges of their own; with 64
/// sets three of a tile's 16 columns rarely share one.
const SETS: usize = 64;

/// One kept result: the input and its `(sin, cos)` of the angle.
type Entry<S> = Option<(S, (S, S))>;

/// The two entries of a set, the more recent first.
type Set<S> = [Entry<S>; 2];

/// `sin` and `cos` of the sphere's angles for recently seen parameter values,
/// two-way set-associative on a hash of the input: an entry is used only for
/// an input equal (`==`, every part of the value) to the one it was computed
/// from, and on a [`PureCarrier`] that gives exactly what computing it again
/// would. A miss computes it and replaces the set's older entry.
///
/// ```
/// use shaders_stdlib::{AngleMemo, GlobalSet, Needs, Raa, Sphere, Lights, Surface};
///
/// let (sphere, lights) = (Sphere::default(), Lights::default());
/// let mut memo = AngleMemo::new();
/// let needs = Needs { read: GlobalSet::N, ..Needs::default() };
/// let (u, v) = (Raa::from_range_u(0.25, 0.26), Raa::from_range_v(0.5, 0.51));
/// let normal = |i: &shaders_stdlib::ShadeInput<'_, Raa>| i.globals.n;
/// let kept = sphere.shade_memo(needs, (u, v), (0.01, 0.01), &lights, &mut memo, normal);
/// let again = sphere.shade_memo(needs, (u, v), (0.01, 0.01), &lights, &mut memo, normal);
/// let fresh = sphere.input(needs, u, v, 0.01, 0.01, &lights).globals.n;
/// assert_eq!(kept, fresh);
/// assert_eq!(again, fresh);
/// assert_eq!(memo.hits(), 2); // the second call found both angles
/// ```
#[derive(Clone, Debug)]
pub struct AngleMemo<S> {
    theta: [Set<S>; SETS],
    phi: [Set<S>; SETS],
    hits: u64,
}

impl<S> Default for AngleMemo<S> {
    fn default() -> Self {
        AngleMemo {
            theta: [const { [None, None] }; SETS],
            phi: [const { [None, None] }; SETS],
            hits: 0,
        }
    }
}

impl<S: PureCarrier> AngleMemo<S> {
    /// An empty memo.
    pub fn new() -> Self {
        Self::default()
    }

    /// How many angle results were taken from the memo instead of computed.
    pub fn hits(&self) -> u64 {
        self.hits
    }

    /// `(sin, cos)` of `theta(u)` (`theta` computed and its `sin_cos` taken by
    /// `f` on a miss).
    pub(crate) fn theta(&mut self, u: &S, f: impl FnOnce(&S) -> (S, S)) -> (S, S) {
        Self::look_up(&mut self.theta, &mut self.hits, u, f)
    }

    /// `(sin, cos)` of `phi(v)`, as [`AngleMemo::theta`].
    pub(crate) fn phi(&mut self, v: &S, f: impl FnOnce(&S) -> (S, S)) -> (S, S) {
        Self::look_up(&mut self.phi, &mut self.hits, v, f)
    }

    fn look_up(
        sets: &mut [Set<S>; SETS],
        hits: &mut u64,
        x: &S,
        f: impl FnOnce(&S) -> (S, S),
    ) -> (S, S) {
        let set = &mut sets[set_of(x.memo_hash())];
        for (key, value) in set.iter().flatten() {
            if key == x {
                *hits += 1;
                return value.clone();
            }
        }
        let value = f(x);
        set[1] = set[0].take();
        set[0] = Some((x.clone(), value.clone()));
        value
    }
}

/// The set of an input of hash `h`: its multiplicative hash's top bits
/// (neighbouring texels' ranges differ in their low bits).
fn set_of(h: u64) -> usize {
    (h.wrapping_mul(0x9E37_79B9_7F4A_7C15) >> (64 - SETS.trailing_zeros())) as usize
}
