//! The distinct entries of the noise's symmetric derivative tensors over
//! `D <= 4` axes: the Hessian's pairs `l <= q` and the third derivatives'
//! triples `a <= b <= c`, packed in the order of the nested loops
//! `for l in 0..D { for q in l..D { .. } }` (and likewise for triples), with
//! the packed position of every pair and triple in any order.
//!
//! The in-cell recurrences ([`super::perlin::raw_hess_in_cell`],
//! [`super::perlin::raw_third_in_cell`]) compute each distinct entry once
//! (10 of the 27 third derivatives for `D = 3`) in that order and unpack at
//! the end.

/// Distinct Hessian entries for `D = 4` (`4 * 5 / 2`), the most there are.
pub(crate) const MAX_PAIRS: usize = 10;
/// Distinct third derivatives for `D = 4` (`4 * 5 * 6 / 6`).
pub(crate) const MAX_TRIPLES: usize = 20;

/// The packing of `D` axes' pairs and triples.
pub(crate) struct Symmetric<const D: usize> {
    /// The pairs `[l, q]` in that order (the first `n_pairs`).
    pub pairs: [[usize; 2]; MAX_PAIRS],
    /// How many pairs `D` axes have.
    pub n_pairs: usize,
    /// The triples `[a, b, c]` in that order (the first `n_triples`).
    pub triples: [[usize; 3]; MAX_TRIPLES],
    /// How many triples `D` axes have.
    pub n_triples: usize,
    /// `pair_at[l][q]`: the position of the pair of `l` and `q` in either order.
    pub pair_at: [[usize; 4]; 4],
    /// `triple_at[a][b][c]`: the position of the triple in any order.
    pub triple_at: [[[usize; 4]; 4]; 4],
}

impl<const D: usize> Symmetric<D> {
    /// The packing, built at compile time.
    pub const TABLE: Symmetric<D> = Self::build();

    const fn build() -> Symmetric<D> {
        assert!(D >= 1 && D <= 4, "noise has one to four dimensions");
        let mut s = Symmetric {
            pairs: [[0; 2]; MAX_PAIRS],
            n_pairs: 0,
            triples: [[0; 3]; MAX_TRIPLES],
            n_triples: 0,
            pair_at: [[0; 4]; 4],
            triple_at: [[[0; 4]; 4]; 4],
        };
        let mut l = 0;
        while l < D {
            let mut q = l;
            while q < D {
                s.pairs[s.n_pairs] = [l, q];
                s.pair_at[l][q] = s.n_pairs;
                s.pair_at[q][l] = s.n_pairs;
                s.n_pairs += 1;
                let mut r = q;
                while r < D {
                    let e = s.n_triples;
                    s.triples[e] = [l, q, r];
                    // The six orders of (l, q, r).
                    s.triple_at[l][q][r] = e;
                    s.triple_at[l][r][q] = e;
                    s.triple_at[q][l][r] = e;
                    s.triple_at[q][r][l] = e;
                    s.triple_at[r][l][q] = e;
                    s.triple_at[r][q][l] = e;
                    s.n_triples += 1;
                    r += 1;
                }
                q += 1;
            }
            l += 1;
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The positions follow the nested loops' order, every order of a pair or
    /// triple maps to the same position, and the counts are `D (D + 1) / 2`
    /// and `D (D + 1) (D + 2) / 6`.
    fn check<const D: usize>() {
        let s = &Symmetric::<D>::TABLE;
        assert_eq!(s.n_pairs, D * (D + 1) / 2);
        assert_eq!(s.n_triples, D * (D + 1) * (D + 2) / 6);
        let (mut p, mut t) = (0, 0);
        for a in 0..D {
            for b in a..D {
                assert_eq!((s.pair_at[a][b], s.pair_at[b][a]), (p, p));
                assert_eq!(s.pairs[p], [a, b]);
                p += 1;
                for c in b..D {
                    for [x, y, z] in [
                        [a, b, c],
                        [a, c, b],
                        [b, a, c],
                        [b, c, a],
                        [c, a, b],
                        [c, b, a],
                    ] {
                        assert_eq!(s.triple_at[x][y][z], t);
                    }
                    assert_eq!(s.triples[t], [a, b, c]);
                    t += 1;
                }
            }
        }
    }

    #[test]
    fn positions_follow_the_loops_in_every_order() {
        check::<1>();
        check::<2>();
        check::<3>();
        check::<4>();
    }
}
