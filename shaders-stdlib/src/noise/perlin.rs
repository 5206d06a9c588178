//! The point formula of gradient noise: Perlin's improved noise (2002).
//!
//! # The formula
//! A point `p` in `D` dimensions lies in the lattice cell with integer corner
//! `i = floor(p)`; its local coordinates are `t = p - i` in `[0, 1)^D`. Each of
//! the `2^D` cell corners `c = i + b` (`b` in `{0, 1}^D`) gets a pseudo-random
//! gradient `g_c` from the hash of its coordinates and contributes the linear
//! function `g_c . (t - b)`. The raw noise is the tensor-product blend
//!
//! ```text
//! n(p) = sum_b  W_b(t) * g_c . (t - b),     W_b(t) = prod_k (b_k ? u_k : 1 - u_k),   u_k = fade(t_k)
//! ```
//!
//! computed as nested linear interpolations along axis 0, then 1, ... The
//! weights are non-negative and sum to 1 for every `t`.
//!
//! # The fade: quintic
//! `fade(t) = 6t^5 - 15t^4 + 10t^3` (Perlin 2002), not the paper's cubic
//! `3t^2 - 2t^3`: the quintic has zero first *and* second derivatives at 0 and
//! 1, so the noise is C2 across cell borders (the cubic leaves a jump in the
//! second derivative, visible in bump-mapped and displaced shading such as
//! `eroded`, and a discontinuous gradient derivative for [`Grad`] carriers).
//! `fade` is increasing on [0, 1] (`fade'(t) = 30 t^2 (1-t)^2 >= 0`), which the
//! range versions use, and `fade(1 - t) = 1 - fade(t)`, which the bound uses.
//!
//! # The hash
//! The standard 256-entry permutation `P` of Perlin's reference code; a corner
//! `(c_0, ..., c_{D-1})` hashes to `P[... P[P[c_0] + c_1] ... + c_{D-1}]` with
//! every coordinate wrapped to `0..256` (`c & 255`; for periodic noise first
//! `c mod period`) and `P` doubled to 512 entries so the sums index directly.
//! For `D = 3` this is exactly Perlin's `p[p[p[X]+Y]+Z]`.
//!
//! # The gradient sets (each component in `[-1, 1]`, each set closed under negation)
//! - 1-D: the 16 values `±k/8`, `k = 1..8` (`h & 15`), a spread of slopes as in
//!   Gustavson's `grad1`; `±1` is in the set, so the 1-D bound is reached.
//! - 2-D: the 8 directions `(±1, ±1), (±1, 0), (0, ±1)` (`h & 7`).
//! - 3-D: Perlin's 12 cube-edge gradients (two components `±1`, one `0`), as a
//!   16-entry table with 4 of them repeated (`h & 15`), exactly his `grad`.
//! - 4-D: the 32 hypercube-edge gradients (three components `±1`, one `0`), as
//!   in Perlin's and Gustavson's 4-D noise (`h & 31`).
//!
//! [`Grad`]: affine_core::Grad

use core::ops::{Add, Mul, Neg, Sub};

use super::symmetric::{Symmetric, MAX_PAIRS, MAX_TRIPLES};

/// Perlin's reference permutation of `0..256` (the 2002 improved-noise table).
pub const PERM: [u8; 256] = [
    151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225, 140, 36, 103, 30, 69,
    142, 8, 99, 37, 240, 21, 10, 23, 190, 6, 148, 247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219,
    203, 117, 35, 11, 32, 57, 177, 33, 88, 237, 149, 56, 87, 174, 20, 125, 136, 171, 168, 68, 175,
    74, 165, 71, 134, 139, 48, 27, 166, 77, 146, 158, 231, 83, 111, 229, 122, 60, 211, 133, 230,
    220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54, 65, 25, 63, 161, 1, 216, 80, 73, 209, 76,
    132, 187, 208, 89, 18, 169, 200, 196, 135, 130, 116, 188, 159, 86, 164, 100, 109, 198, 173,
    186, 3, 64, 52, 217, 226, 250, 124, 123, 5, 202, 38, 147, 118, 126, 255, 82, 85, 212, 207, 206,
    59, 227, 47, 16, 58, 17, 182, 189, 28, 42, 223, 183, 170, 213, 119, 248, 152, 2, 44, 154, 163,
    70, 221, 153, 101, 155, 167, 43, 172, 9, 129, 22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232,
    178, 185, 112, 104, 218, 246, 97, 228, 251, 34, 242, 193, 238, 210, 144, 12, 191, 179, 162,
    241, 81, 51, 145, 235, 249, 14, 239, 107, 49, 192, 214, 31, 181, 199, 106, 157, 184, 84, 204,
    176, 115, 121, 50, 45, 127, 4, 150, 254, 138, 236, 205, 93, 222, 114, 67, 29, 24, 72, 243, 141,
    128, 195, 78, 66, 215, 61, 156, 180,
];

/// [`PERM`] twice over, so `P2[a + b]` with `a, b < 256` needs no wrap.
pub(crate) static P2: [u8; 512] = {
    let mut t = [0u8; 512];
    let mut i = 0;
    while i < 512 {
        t[i] = PERM[i & 255];
        i += 1;
    }
    t
};

/// The 1-D gradients, indexed by `h & 15`: `±k/8` (exact in binary).
pub const GRAD1: [f32; 16] = [
    0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875, 1.0, -0.125, -0.25, -0.375, -0.5, -0.625, -0.75,
    -0.875, -1.0,
];

/// The 2-D gradients, indexed by `h & 7`.
pub const GRAD2: [[f32; 2]; 8] = [
    [1.0, 1.0],
    [-1.0, 1.0],
    [1.0, -1.0],
    [-1.0, -1.0],
    [1.0, 0.0],
    [-1.0, 0.0],
    [0.0, 1.0],
    [0.0, -1.0],
];

/// The 3-D gradients, indexed by `h & 15`: Perlin's 12 edges plus 4 repeats.
pub const GRAD3: [[f32; 3]; 16] = [
    [1.0, 1.0, 0.0],
    [-1.0, 1.0, 0.0],
    [1.0, -1.0, 0.0],
    [-1.0, -1.0, 0.0],
    [1.0, 0.0, 1.0],
    [-1.0, 0.0, 1.0],
    [1.0, 0.0, -1.0],
    [-1.0, 0.0, -1.0],
    [0.0, 1.0, 1.0],
    [0.0, -1.0, 1.0],
    [0.0, 1.0, -1.0],
    [0.0, -1.0, -1.0],
    [1.0, 1.0, 0.0],
    [0.0, -1.0, 1.0],
    [-1.0, 1.0, 0.0],
    [0.0, -1.0, -1.0],
];

/// The 4-D gradients, indexed by `h & 31`: the 32 edges of the 4-cube.
pub const GRAD4: [[f32; 4]; 32] = {
    let mut t = [[0.0f32; 4]; 32];
    let mut i = 0;
    while i < 32 {
        // Block `i / 8` says which component is zero; the three low bits give
        // the signs of the other three.
        let zero = i / 8;
        let mut s = 0;
        let mut k = 0;
        while k < 4 {
            if k != zero {
                t[i][k] = if (i >> s) & 1 == 1 { -1.0 } else { 1.0 };
                s += 1;
            }
            k += 1;
        }
        i += 1;
    }
    t
};

/// The gradient of dimension `D` (1 to 4) for the hash `h`, padded with zeros.
#[inline(always)]
pub fn gradient<const D: usize>(h: usize) -> [f32; 4] {
    match D {
        1 => [GRAD1[h & 15], 0.0, 0.0, 0.0],
        2 => {
            let g = GRAD2[h & 7];
            [g[0], g[1], 0.0, 0.0]
        }
        3 => {
            let g = GRAD3[h & 15];
            [g[0], g[1], g[2], 0.0]
        }
        _ => GRAD4[h & 31],
    }
}

/// How the lattice coordinates are wrapped before hashing: an integer shift
/// (which decorrelates the channels of vector noise) and, for `pnoise`, a
/// period per axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Lattice<const D: usize> {
    /// Added to the integer cell coordinate of each axis before wrapping:
    /// `noise` with shift `s` at `p` is `noise` at `p + s`.
    pub shift: [i64; D],
    /// A period per axis (`>= 1`), or `None` for the 256-periodic plain noise.
    pub period: Option<[i64; D]>,
}

impl<const D: usize> Lattice<D> {
    /// The plain lattice: no shift, no period.
    pub const PLAIN: Lattice<D> = Lattice {
        shift: [0; D],
        period: None,
    };

    /// A lattice shifted by `shift` cells.
    pub const fn shifted(shift: [i64; D]) -> Self {
        Lattice {
            shift,
            period: None,
        }
    }

    /// The lattice of periodic noise, with periods rounded to integers `>= 1`
    /// (RenderMan asks for integer periods; non-finite periods count as 1).
    pub fn periodic(period: [f32; D]) -> Self {
        let mut p = [1i64; D];
        for k in 0..D {
            let r = period[k].round();
            p[k] = if r.is_finite() && r >= 1.0 {
                r.min(1.0e15) as i64
            } else {
                1
            };
        }
        Lattice {
            shift: [0; D],
            period: Some(p),
        }
    }

    /// The table index (`0..256`) of integer coordinate `c` on axis `k`.
    #[inline(always)]
    pub fn wrap(&self, k: usize, c: i64) -> usize {
        let c = c.wrapping_add(self.shift[k]);
        let c = match self.period {
            Some(p) => c.rem_euclid(p[k]),
            None => c,
        };
        (c & 255) as usize
    }

    /// The hash of the corner `b` (bit `k` = offset along axis `k`) of the cell
    /// whose wrapped corner coordinates are `w[k] = [wrap(i_k), wrap(i_k + 1)]`.
    #[inline(always)]
    pub fn corner_hash(w: &[[usize; 2]; D], b: usize) -> usize {
        let mut h = 0usize;
        for k in 0..D {
            h = P2[h + w[k][(b >> k) & 1]] as usize;
        }
        h
    }

    /// The hashes of all `2^D` corners (index bit `k` = offset along axis `k`),
    /// sharing the prefixes of the hash chain: `2 + 4 + ... + 2^D` table reads
    /// instead of `D 2^D`.
    #[inline(always)]
    pub fn corner_hashes(w: &[[usize; 2]; D]) -> [usize; 16] {
        let mut h = [0usize; 16];
        let mut m = 1usize;
        for wk in w.iter() {
            // Fill the upper half first so the lower half still reads the
            // previous level.
            for j in 0..m {
                h[j + m] = P2[h[j] + wk[1]] as usize;
                h[j] = P2[h[j] + wk[0]] as usize;
            }
            m *= 2;
        }
        h
    }

    /// The wrapped corner coordinates of the cell with integer corner `i`.
    #[inline(always)]
    pub fn cell(&self, i: &[i64; D]) -> [[usize; 2]; D] {
        let mut w = [[0usize; 2]; D];
        for k in 0..D {
            w[k] = [self.wrap(k, i[k]), self.wrap(k, i[k].wrapping_add(1))];
        }
        w
    }
}

/// The integer cell coordinate of an f64 coordinate: `floor(x)` as `i64`
/// (saturating; NaN gives 0). The range types use the same rule.
#[inline(always)]
pub fn cell_index(x: f64) -> i64 {
    x.floor() as i64
}

/// The numbers the noise formula runs on: `f32`, `f64`, and the rigorous
/// interval of [`super::rig`]. Only ring operations, the fade and a lerp.
pub trait Num:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    /// The exact small constant `x` (gradient components, 0, 1).
    fn k(x: f32) -> Self;
    /// `fade(t) = 6t^5 - 15t^4 + 10t^3` for `t` in `[0, 1]`.
    fn fade(self) -> Self;
    /// `fade'(t) = 30 t^2 (1 - t)^2`.
    fn dfade(self) -> Self;
    /// `fade''(t) = 60 t (1 - t) (1 - 2t)`.
    #[inline(always)]
    fn ddfade(self) -> Self {
        let one = Self::k(1.0);
        Self::k(60.0) * self * (one - self) * (one - self - self)
    }
    /// `fade'''(t) = 60 (1 - 6 t (1 - t))`.
    #[inline(always)]
    fn dddfade(self) -> Self {
        let one = Self::k(1.0);
        Self::k(60.0) * (one - Self::k(6.0) * self * (one - self))
    }
    /// `a + u (b - a)` for `u` in `[0, 1]`.
    #[inline(always)]
    fn lerp(u: Self, a: Self, b: Self) -> Self {
        a + u * (b - a)
    }
    /// `g . d` for a gradient `g` with components in `{0, ±k/8}`.
    #[inline(always)]
    fn dot<const D: usize>(g: &[f32; 4], d: &[Self; D]) -> Self {
        let mut s = Self::k(0.0);
        for k in 0..D {
            if g[k] == 1.0 {
                s = s + d[k];
            } else if g[k] == -1.0 {
                s = s - d[k];
            } else if g[k] != 0.0 {
                s = s + Self::k(g[k]) * d[k];
            }
        }
        s
    }
}

macro_rules! num_float {
    ($t:ty) => {
        impl Num for $t {
            #[inline(always)]
            fn k(x: f32) -> Self {
                x as $t
            }
            #[inline(always)]
            fn fade(self) -> Self {
                self * self * self * (self * (self * 6.0 - 15.0) + 10.0)
            }
            #[inline(always)]
            fn dfade(self) -> Self {
                let q = self * (1.0 - self);
                30.0 * q * q
            }
            /// Branch-free: the gradient components are exact, so a plain
            /// multiply-add equals the exact-case arithmetic.
            #[inline(always)]
            fn dot<const D: usize>(g: &[f32; 4], d: &[Self; D]) -> Self {
                let mut s = 0.0;
                for k in 0..D {
                    s += (g[k] as $t) * d[k];
                }
                s
            }
        }
    };
}
num_float!(f32);
num_float!(f64);

/// The raw noise `n` (bounded by [`super::bound::RAW_BOUND`]) of the cell with
/// wrapped corners `w` at local coordinates `t` (each in `[0, 1]`).
#[inline(always)]
pub fn raw_in_cell<T: Num, const D: usize>(w: &[[usize; 2]; D], t: &[T; D]) -> T {
    let one = T::k(1.0);
    let mut v = [T::k(0.0); 16];
    let n = 1usize << D;
    let hs = Lattice::<D>::corner_hashes(w);
    let mut b = 0;
    while b < n {
        let g = gradient::<D>(hs[b]);
        let mut d = *t;
        for k in 0..D {
            if (b >> k) & 1 == 1 {
                d[k] = t[k] - one;
            }
        }
        v[b] = T::dot::<D>(&g, &d);
        b += 1;
    }
    // Reduce along axis 0, then 1, ...: the pair (2j, 2j+1) differs in the
    // lowest remaining axis bit.
    let mut m = n;
    for tk in t.iter() {
        let u = tk.fade();
        m /= 2;
        for j in 0..m {
            v[j] = T::lerp(u, v[2 * j], v[2 * j + 1]);
        }
    }
    v[0]
}

/// The corner terms of a cell: per corner `b` the value `g_b . (t - b)` and its
/// gradient `g_b` (the linear functions the derivative recursions start from).
#[inline(always)]
fn corner_terms<T: Num, const D: usize>(
    w: &[[usize; 2]; D],
    t: &[T; D],
) -> ([T; 16], [[T; D]; 16]) {
    let one = T::k(1.0);
    let zero = T::k(0.0);
    let mut v = [zero; 16];
    let mut gr = [[zero; D]; 16];
    let hashes = Lattice::<D>::corner_hashes(w);
    for b in 0..1usize << D {
        let g = gradient::<D>(hashes[b]);
        let mut d = *t;
        for k in 0..D {
            if (b >> k) & 1 == 1 {
                d[k] = t[k] - one;
            }
            gr[b][k] = T::k(g[k]);
        }
        v[b] = T::dot::<D>(&g, &d);
    }
    (v, gr)
}

/// The raw noise and its gradient with respect to `t` (equal to the gradient
/// with respect to `p`, since `t = p - i`).
///
/// Differentiating one lerp `r = a + u (b - a)` along axis `k` (`u = fade(t_k)`):
/// `dr/dt_j = da/dt_j + u (db/dt_j - da/dt_j)` for `j != k`, plus
/// `fade'(t_k) (b - a)` for `j = k`; each corner term has gradient `g_c`.
#[inline(always)]
pub fn raw_grad_in_cell<T: Num, const D: usize>(w: &[[usize; 2]; D], t: &[T; D]) -> (T, [T; D]) {
    let zero = T::k(0.0);
    let n = 1usize << D;
    let (mut v, mut gr) = corner_terms(w, t);
    let mut m = n;
    for k in 0..D {
        let u = t[k].fade();
        let du = t[k].dfade();
        m /= 2;
        for j in 0..m {
            let (a, bb) = (v[2 * j], v[2 * j + 1]);
            let (ga, gb) = (gr[2 * j], gr[2 * j + 1]);
            let mut gj = [zero; D];
            for l in 0..D {
                gj[l] = T::lerp(u, ga[l], gb[l]);
            }
            gj[k] = gj[k] + du * (bb - a);
            v[j] = T::lerp(u, a, bb);
            gr[j] = gj;
        }
    }
    (v[0], gr[0])
}

/// The raw noise, its gradient and its Hessian with respect to `t`.
///
/// Differentiating `r = a + u (b - a)` (`u = fade(t_k)`) twice:
///
/// ```text
/// d2r/dt_j dt_l = lerp(u, Ha_jl, Hb_jl) + [j = k] u' (db/dt_l - da/dt_l)
///               + [l = k] u' (db/dt_j - da/dt_j) + [j = l = k] u'' (b - a)
/// ```
///
/// The corner terms are linear (zero Hessian). The Hessian is symmetric, so
/// each distinct entry `j <= l` is computed once ([`Symmetric`]).
#[inline(always)]
pub fn raw_hess_in_cell<T: Num, const D: usize>(
    w: &[[usize; 2]; D],
    t: &[T; D],
) -> (T, [T; D], [[T; D]; D]) {
    let cells = Cells::<T, D, 0>::reduced(w, t);
    (cells.v[0], cells.gr[0], unpack_pairs(&cells.hs[0]))
}

/// The full Hessian from its distinct entries.
#[inline(always)]
fn unpack_pairs<T: Num, const D: usize>(h: &[T; MAX_PAIRS]) -> [[T; D]; D] {
    let sym = &Symmetric::<D>::TABLE;
    let mut full = [[h[0]; D]; D];
    for l in 0..D {
        for q in 0..D {
            full[l][q] = h[sym.pair_at[l][q]];
        }
    }
    full
}

/// The raw noise's third derivatives with respect to `t` (with the value,
/// gradient and Hessian of [`raw_hess_in_cell`]). Differentiating
/// `r = a + u (b - a)` (`u = fade(t_k)`) three times by Leibniz's rule, with
/// `D = b - a` and its derivatives:
///
/// ```text
/// T_jlq = lerp(u, Ta, Tb)_jlq + u' (sum over the indices equal to k of D's Hessian in the other two)
///       + u'' (sum over the pairs equal to k of D's gradient in the third) + [j = l = q = k] u''' D
/// ```
///
/// Each distinct entry `j <= l <= q` is computed once ([`Symmetric`]), its
/// terms added in the order of the formula.
#[allow(clippy::type_complexity)]
pub fn raw_third_in_cell<T: Num, const D: usize>(
    w: &[[usize; 2]; D],
    t: &[T; D],
) -> (T, [T; D], [[T; D]; D], [[[T; D]; D]; D]) {
    let sym = &Symmetric::<D>::TABLE;
    let cells = Cells::<T, D, MAX_TRIPLES>::reduced(w, t);
    let mut third = [[[T::k(0.0); D]; D]; D];
    for a in 0..D {
        for b in 0..D {
            for c in 0..D {
                third[a][b][c] = cells.th[0][sym.triple_at[a][b][c]];
            }
        }
    }
    (cells.v[0], cells.gr[0], unpack_pairs(&cells.hs[0]), third)
}

/// The cells of the derivative recurrences ([`raw_hess_in_cell`],
/// [`raw_third_in_cell`]): values, gradients and the distinct Hessian entries
/// ([`Symmetric`]), and the distinct third derivatives where `NT` (their
/// capacity) is not 0.
struct Cells<T, const D: usize, const NT: usize> {
    v: [T; 16],
    gr: [[T; D]; 16],
    hs: [[T; MAX_PAIRS]; 8],
    th: [[T; NT]; 8],
}

impl<T: Num, const D: usize, const NT: usize> Cells<T, D, NT> {
    /// The corner terms reduced along every axis into cell 0: one level per
    /// axis, the axis a constant of each (so that which indices of an entry
    /// equal it is known where the level is compiled).
    #[inline(always)]
    fn reduced(w: &[[usize; 2]; D], t: &[T; D]) -> Self {
        let zero = T::k(0.0);
        let (v, gr) = corner_terms(w, t);
        let mut cells = Cells {
            v,
            gr,
            // After the first level at most 8 cells remain (`D <= 4`).
            hs: [[zero; MAX_PAIRS]; 8],
            th: [[zero; NT]; 8],
        };
        cells.level::<0>(t);
        if D > 1 {
            cells.level::<1>(t);
        }
        if D > 2 {
            cells.level::<2>(t);
        }
        if D > 3 {
            cells.level::<3>(t);
        }
        cells
    }

    /// The lerps along axis `K`: the `2^(D - K - 1)` cell pairs `(2j, 2j + 1)`
    /// left after the axes below `K` merge into cell `j`. Each entry `e` of
    /// cell `j` is written in place: it reads only entry `e` of cells `2j` and
    /// `2j + 1`, which no earlier entry or cell overwrote. The corner terms
    /// are linear, so before the first level (`K = 0`) the Hessian and the
    /// third derivatives are 0.
    #[inline(always)]
    fn level<const K: usize>(&mut self, t: &[T; D]) {
        let sym = &Symmetric::<D>::TABLE;
        let zero = T::k(0.0);
        let first = K == 0;
        let tk = t[K];
        let (u, du, ddu, dddu) = (tk.fade(), tk.dfade(), tk.ddfade(), tk.dddfade());
        for j in 0..(1usize << (D - K - 1)) {
            let (lo, hi) = (2 * j, 2 * j + 1);
            let dv = self.v[hi] - self.v[lo];
            let dg: [T; D] = core::array::from_fn(|l| self.gr[hi][l] - self.gr[lo][l]);
            let before = |h: &[[T; MAX_PAIRS]; 8], e: usize| {
                if first {
                    (zero, zero)
                } else {
                    (h[lo][e], h[hi][e])
                }
            };
            let mut dh = [zero; MAX_PAIRS];
            for (e, d) in dh.iter_mut().enumerate().take(sym.n_pairs) {
                let (a, b) = before(&self.hs, e);
                *d = b - a;
            }
            let dh_at = |l: usize, q: usize| dh[sym.pair_at[l][q]];
            for e in 0..if NT > 0 { sym.n_triples } else { 0 } {
                let [a, b, c] = sym.triples[e];
                let (ta, tb) = if first {
                    (zero, zero)
                } else {
                    (self.th[lo][e], self.th[hi][e])
                };
                let mut x = T::lerp(u, ta, tb);
                if a == K {
                    x = x + du * dh_at(b, c);
                }
                if b == K {
                    x = x + du * dh_at(a, c);
                }
                if c == K {
                    x = x + du * dh_at(a, b);
                }
                if a == K && b == K {
                    x = x + ddu * dg[c];
                }
                if a == K && c == K {
                    x = x + ddu * dg[b];
                }
                if b == K && c == K {
                    x = x + ddu * dg[a];
                }
                if a == K && b == K && c == K {
                    x = x + dddu * dv;
                }
                self.th[j][e] = x;
            }
            for e in 0..sym.n_pairs {
                let [l, q] = sym.pairs[e];
                let (ha, hb) = before(&self.hs, e);
                let mut x = T::lerp(u, ha, hb);
                if l == K {
                    x = x + du * dg[q];
                }
                if q == K {
                    x = x + du * dg[l];
                }
                if l == K && q == K {
                    x = x + ddu * dv;
                }
                self.hs[j][e] = x;
            }
            let mut gj: [T; D] =
                core::array::from_fn(|l| T::lerp(u, self.gr[lo][l], self.gr[hi][l]));
            gj[K] = gj[K] + du * dv;
            self.v[j] = T::lerp(u, self.v[lo], self.v[hi]);
            self.gr[j] = gj;
        }
    }
}

/// A point type the fast path runs on (`f32` or `f64`).
pub trait PointFloat: Num + PartialOrd {
    /// Widen to f64.
    fn to_f64(self) -> f64;
    /// `floor`.
    fn floor_(self) -> Self;
    /// The integer cell coordinate (`floor` as an integer; saturating).
    fn cell_(self) -> i64;
}

impl PointFloat for f32 {
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self as f64
    }
    #[inline(always)]
    fn floor_(self) -> Self {
        self.floor()
    }
    #[inline(always)]
    fn cell_(self) -> i64 {
        self.floor() as i64
    }
}

impl PointFloat for f64 {
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self
    }
    #[inline(always)]
    fn floor_(self) -> Self {
        self.floor()
    }
    #[inline(always)]
    fn cell_(self) -> i64 {
        self.floor() as i64
    }
}

/// Split a point into its wrapped cell corners and local coordinates.
#[inline(always)]
fn locate<T: PointFloat, const D: usize>(
    p: &[T; D],
    lat: &Lattice<D>,
) -> ([[usize; 2]; D], [T; D]) {
    let mut i = [0i64; D];
    let mut t = *p;
    for k in 0..D {
        let f = p[k].floor_();
        i[k] = p[k].cell_();
        t[k] = p[k] - f;
    }
    (lat.cell(&i), t)
}

/// The raw gradient noise at a point (`f32` or `f64`); NaN in, NaN out.
#[inline(always)]
pub fn raw_point<T: PointFloat, const D: usize>(p: &[T; D], lat: &Lattice<D>) -> T {
    let (w, t) = locate(p, lat);
    raw_in_cell(&w, &t)
}

/// The raw gradient noise and its gradient at a point.
#[inline(always)]
pub fn raw_grad_point<T: PointFloat, const D: usize>(p: &[T; D], lat: &Lattice<D>) -> (T, [T; D]) {
    let (w, t) = locate(p, lat);
    raw_grad_in_cell(&w, &t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perm_is_a_permutation() {
        let mut seen = [false; 256];
        for &p in PERM.iter() {
            assert!(!seen[p as usize]);
            seen[p as usize] = true;
        }
    }

    #[test]
    fn shared_hashes_match_the_chain() {
        let lat = Lattice::<4>::shifted([3, 77, 200, 9]);
        let w = lat.cell(&[5, -3, 250, 1000]);
        let hs = Lattice::<4>::corner_hashes(&w);
        for b in 0..16 {
            assert_eq!(hs[b], Lattice::<4>::corner_hash(&w, b));
        }
    }

    #[test]
    fn hessian_matches_finite_differences_of_the_gradient() {
        let mut s = 0.77f64;
        for _ in 0..500 {
            s = (s * 3.9 * (1.0 - s)).clamp(0.01, 0.99);
            let p = [
                s * 20.0 - 7.0,
                (s * 13.1).fract() * 9.0,
                (s * 7.7).fract() * 5.0 - 2.0,
                s * 3.0,
            ];
            let i: [i64; 4] = core::array::from_fn(|k| p[k].floor() as i64);
            let t: [f64; 4] = core::array::from_fn(|k| p[k] - p[k].floor());
            let w = Lattice::<4>::PLAIN.cell(&i);
            let (v, g, h) = raw_hess_in_cell::<f64, 4>(&w, &t);
            let (v2, g2) = raw_grad_in_cell::<f64, 4>(&w, &t);
            assert!((v - v2).abs() < 1e-14);
            let e = 1e-6;
            for l in 0..4 {
                assert!((g[l] - g2[l]).abs() < 1e-13);
                let mut a = t;
                let mut b = t;
                a[l] -= e;
                b[l] += e;
                let (_, ga) = raw_grad_in_cell::<f64, 4>(&w, &a);
                let (_, gb) = raw_grad_in_cell::<f64, 4>(&w, &b);
                for j in 0..4 {
                    let fd = (gb[j] - ga[j]) / (2.0 * e);
                    assert!(
                        (fd - h[j][l]).abs() < 1e-5,
                        "H[{j}][{l}] = {} vs {fd}",
                        h[j][l]
                    );
                }
            }
        }
    }

    #[test]
    fn grad4_has_the_32_edges() {
        for g in GRAD4.iter() {
            assert_eq!(g.iter().filter(|c| **c == 0.0).count(), 1);
        }
        for i in 0..32 {
            for j in 0..i {
                assert_ne!(GRAD4[i], GRAD4[j]);
            }
        }
    }

    #[test]
    fn matches_perlins_reference_3d() {
        // Perlin's reference `noise(x, y, z)` written out literally (2002 code).
        fn reference(x: f64, y: f64, z: f64) -> f64 {
            let p = |i: usize| P2[i] as usize;
            let w = |x: f64| (x.floor() as i64 & 255) as usize;
            let (xi, yi, zi) = (w(x), w(y), w(z));
            let (x, y, z) = (x - x.floor(), y - y.floor(), z - z.floor());
            let f = |t: f64| t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
            let (u, v, w) = (f(x), f(y), f(z));
            let grad = |h: usize, x: f64, y: f64, z: f64| {
                let h = h & 15;
                let u = if h < 8 { x } else { y };
                let v = if h < 4 {
                    y
                } else if h == 12 || h == 14 {
                    x
                } else {
                    z
                };
                (if h & 1 == 0 { u } else { -u }) + (if h & 2 == 0 { v } else { -v })
            };
            let l = |t: f64, a: f64, b: f64| a + t * (b - a);
            let a = p(xi) + yi;
            let aa = p(a) + zi;
            let ab = p(a + 1) + zi;
            let b = p(xi + 1) + yi;
            let ba = p(b) + zi;
            let bb = p(b + 1) + zi;
            l(
                w,
                l(
                    v,
                    l(u, grad(p(aa), x, y, z), grad(p(ba), x - 1.0, y, z)),
                    l(
                        u,
                        grad(p(ab), x, y - 1.0, z),
                        grad(p(bb), x - 1.0, y - 1.0, z),
                    ),
                ),
                l(
                    v,
                    l(
                        u,
                        grad(p(aa + 1), x, y, z - 1.0),
                        grad(p(ba + 1), x - 1.0, y, z - 1.0),
                    ),
                    l(
                        u,
                        grad(p(ab + 1), x, y - 1.0, z - 1.0),
                        grad(p(bb + 1), x - 1.0, y - 1.0, z - 1.0),
                    ),
                ),
            )
        }
        let mut s = 0.123f64;
        for _ in 0..2000 {
            s = (s * 9301.0 + 49297.0) % 233280.0;
            let x = s / 233280.0 * 40.0 - 3.0;
            let y = (x * 7.31).sin() * 9.0 + 2.5;
            let z = (x * 3.17).cos() * 5.0 + 0.7;
            let ours = raw_point(&[x, y, z], &Lattice::PLAIN);
            assert!((ours - reference(x, y, z)).abs() < 1e-12, "{x} {y} {z}");
        }
    }
}
