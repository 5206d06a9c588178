//! A small deterministic random source: SplitMix64, seeded per texel, so a bake's
//! random samples do not depend on which thread takes which tile.

/// SplitMix64 (Steele, Lea and Flood, 2014): a 64-bit state advanced by a constant,
/// the output mixed by two multiply-xorshift rounds.
#[derive(Clone, Debug)]
pub struct SplitMix(u64);

impl SplitMix {
    /// The stream for `(seed, index, salt)`: the three are mixed into the state.
    pub fn new(seed: u64, index: u64, salt: u64) -> SplitMix {
        let mut s = SplitMix(seed ^ 0x9e37_79b9_7f4a_7c15);
        s.0 ^= s.next_u64() ^ index.wrapping_mul(0xbf58_476d_1ce4_e5b9);
        s.0 ^= s.next_u64() ^ salt.wrapping_mul(0x94d0_49bb_1331_11eb);
        s
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A uniform double in `[0, 1)` (53 random bits).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_are_reproducible_and_distinct() {
        let a: Vec<u64> = (0..4).map(|_| SplitMix::new(1, 7, 0).next_u64()).collect();
        assert!(a.windows(2).all(|w| w[0] == w[1]));
        assert_ne!(
            SplitMix::new(1, 7, 0).next_u64(),
            SplitMix::new(1, 8, 0).next_u64()
        );
        assert_ne!(
            SplitMix::new(1, 7, 0).next_u64(),
            SplitMix::new(1, 7, 1).next_u64()
        );
        let mut r = SplitMix::new(3, 3, 3);
        let mean = (0..10_000).map(|_| r.unit()).sum::<f64>() / 10_000.0;
        assert!((mean - 0.5).abs() < 0.02, "{mean}");
    }
}
