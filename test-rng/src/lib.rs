//! The deterministic random generators of the workspace's tests, so that a
//! failure reproduces from its seed. Three, because recorded results depend on
//! the exact sequence of each (oracle inputs, width tables, tuned seeds):
//!
//! - [`XorShift64Star`]: Vigna's xorshift64* (shifts 12, 25, 27, output times
//!   `0x2545_f491_4f6c_dd1d`); the default choice.
//! - [`XorShift64`]: Marsaglia's xorshift64 (shifts 13, 7, 17, output the
//!   state); the generator of `affine-core/tests/oracle/gen.py` and of the
//!   noise tests' width tables.
//! - [`SplitMix64`]: Steele, Lea and Flood's SplitMix64; any seed, 0 included.
//!
//! Everything else comes from the 64 bits of [`Random::next_u64`], the same way
//! for all three. (The production bake has its own SplitMix64,
//! `affine-shaders`' `bake::rng`, seeded per texel.)
//!
//! ```
//! use test_rng::{Random, XorShift64Star};
//! let mut rng = XorShift64Star::new(7);
//! let x = rng.range(-1.0, 1.0);
//! assert!((-1.0..1.0).contains(&x));
//! ```

/// What every generator offers on top of its 64-bit output.
pub trait Random {
    /// The next 64 random bits.
    fn next_u64(&mut self) -> u64;

    /// Uniform in `[0, 1)`: the top 53 bits of [`Random::next_u64`] over `2^53`.
    fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[lo, hi)`: `lo + (hi - lo) * next_f64()`.
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }

    /// Uniform in `0..n` (`n > 0`): [`Random::next_u64`] modulo `n`.
    fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// True with probability `1 / n`.
    fn one_in(&mut self, n: usize) -> bool {
        self.below(n) == 0
    }

    /// A uniformly chosen element of `xs` (not empty).
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }

    /// Fill `buf` with random bytes, 8 per [`Random::next_u64`] (little-endian).
    fn fill(&mut self, buf: &mut [u8]) {
        for chunk in buf.chunks_mut(8) {
            let v = self.next_u64().to_le_bytes();
            chunk.copy_from_slice(&v[..chunk.len()]);
        }
    }
}

/// xorshift64* (Vigna, 2016): the state is xorshifted by 12, 25 and 27, and
/// the output is the new state times `0x2545_f491_4f6c_dd1d`.
#[derive(Clone, Debug)]
pub struct XorShift64Star(u64);

impl XorShift64Star {
    /// The generator whose state is `seed` (1 for a seed of 0: the state of a
    /// xorshift must not be 0).
    pub fn new(seed: u64) -> XorShift64Star {
        XorShift64Star(seed.max(1))
    }
}

impl Random for XorShift64Star {
    fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
}

/// xorshift64 (Marsaglia, 2003): the state is xorshifted by 13, 7 and 17, and
/// the output is the new state.
#[derive(Clone, Debug)]
pub struct XorShift64(u64);

impl XorShift64 {
    /// The generator whose state is `seed` (1 for a seed of 0: the state of a
    /// xorshift must not be 0).
    pub fn new(seed: u64) -> XorShift64 {
        XorShift64(seed.max(1))
    }
}

impl Random for XorShift64 {
    fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        self.0 = x;
        x
    }
}

/// SplitMix64 (Steele, Lea and Flood, 2014): the state advances by
/// `0x9e37_79b9_7f4a_7c15`, the output is it mixed by two multiply-xorshift
/// rounds.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// The generator whose state is `seed` (any value).
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64(seed)
    }
}

impl Random for SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn first<R: Random>(mut r: R) -> [u64; 3] {
        [r.next_u64(), r.next_u64(), r.next_u64()]
    }

    /// The first outputs, computed independently (Python, from the papers'
    /// definitions): recorded test results depend on these exact sequences.
    #[test]
    fn the_sequences_are_the_published_ones() {
        assert_eq!(
            first(XorShift64Star::new(1)),
            [
                0x47e4_ce4b_896c_dd1d,
                0xabcf_a6a8_e079_651d,
                0xb9d1_0d8f_eb73_1f57
            ]
        );
        assert_eq!(
            first(XorShift64::new(1)),
            [0x4082_2041, 0x1000_4106_0c01_1441, 0x9b1e_842f_6e86_2629]
        );
        // SplitMix64's reference values from seed 0.
        assert_eq!(
            first(SplitMix64::new(0)),
            [
                0xe220_a839_7b1d_cdaf,
                0x6e78_9e6a_a1b9_65f4,
                0x06c4_5d18_8009_454f
            ]
        );
        assert_eq!(first(XorShift64::new(0)), first(XorShift64::new(1)));
    }

    #[test]
    fn the_derived_draws_come_from_next_u64() {
        let (mut a, mut b) = (XorShift64Star::new(9), XorShift64Star::new(9));
        let u = a.next_f64();
        assert_eq!(u, (b.next_u64() >> 11) as f64 / (1u64 << 53) as f64);
        assert!((0.0..1.0).contains(&u));
        assert_eq!(a.range(2.0, 4.0), 2.0 + 2.0 * b.next_f64());
        assert_eq!(a.below(10), (b.next_u64() % 10) as usize);
        let mut buf = [0u8; 11];
        a.fill(&mut buf);
        let (x, y) = (b.next_u64().to_le_bytes(), b.next_u64().to_le_bytes());
        assert_eq!(buf[..8], x);
        assert_eq!(buf[8..], y[..3]);
    }
}
