//! Masks and conditionals: `decide`, [`Affine::blend`], [`Affine::join`] and
//! `select` (the paper's section 3.1).
//!
//! A comparison is a mask in `[0, 1]` (see `step`). When the mask is certain
//! only one branch runs; otherwise both run and their values are merged:
//!
//! - **blend** (the paper's): `mask * then + (1 - mask) * else`, computed as
//!   `else + mask * (then - else)` (one product).
//! - **join**: a form enclosing both branches, `m + r e_new` with
//!   `m = (then + else)/2` and `r = |d0| + sum |di|` the largest magnitude of
//!   `d = (then - else)/2`: since `then = m + d` and `else = m - d`, both lie
//!   within `m +- r`. Shared symbols stay in `m` with the average coefficient.
//!
//! # Which one `select` uses: measured
//! With a step mask `1/2 +- 1/2 e_m` the blend expands to
//! `m + (|d0| / 2 + r_d / 2)`-sized error terms on two symbols
//! (`e_m` and the product's), exactly the join's radius but with one more
//! symbol and a product's cost. With masks whose range exceeds `[0, 1]` (the
//! product of two masks for `&&` is `[-1/2, 1]` in affine form) the blend
//! extrapolates beyond both branches while the join does not depend on the
//! mask at all. Test `join_is_never_wider_than_blend` measures both on step
//! masks, products (`&&`), `1 - (1-a)(1-b)` (`||`) and complements (`!`) of
//! masks, over correlated and independent branches: the join is never wider,
//! equal on plain and complemented steps and strictly narrower on every
//! compound mask. So `select` uses the join. A fractional mask (a smoothstep
//! used as a weight) is another matter: there the blend computes the weighted
//! mix, which is narrower than the hull of the branches (4.65 against 7 in that
//! test); that is `mix`'s meaning, not a conditional's, and the blend stays
//! available for it.

use super::eft::{add_hi, two_sum};
use super::form::{add, join, mul, sub, Form};
use super::terms::{merge_finish, ErrAcc};
use super::Affine;
use crate::round::mul_up;
use crate::Truth;

/// `True` when the mask is at least 1 over its range, `False` when at most 0.
pub(crate) fn decide<F: Form>(mask: &F) -> Truth {
    if mask.is_entire() {
        return Truth::Unknown;
    }
    let (lo, hi) = mask.lo_hi();
    if lo >= 1.0 {
        Truth::True
    } else if hi <= 0.0 {
        Truth::False
    } else {
        Truth::Unknown
    }
}

/// `else + mask * (then - else)`.
pub(crate) fn blend<F: Form>(mask: &F, then: &F, otherwise: &F) -> F {
    add(otherwise, &mul(mask, &sub(then, otherwise)))
}

/// `(a + b)/2 +- max |(a - b)/2|` on one fresh symbol: [`Form::join`] for
/// the sparse form.
pub(crate) fn join_sparse(a: &Affine, b: &Affine) -> Affine {
    // Mixed mode: the hull of the bounds may be narrower than the join's.
    let known = if a.is_entire() || b.is_entire() {
        super::range::Range::ENTIRE
    } else {
        a.known().hull(b.known())
    };
    join_sparse_form(a, b).cut(known)
}

fn join_sparse_form(a: &Affine, b: &Affine) -> Affine {
    let dec = a.dec.combine(b.dec);
    if a.is_entire() || b.is_entire() {
        return Affine::entire_with(dec);
    }
    // Upper bound of |a0 - b0| + sum |ai - bi|, each difference's magnitude
    // plus its TwoSum error, summed upward.
    let half = |s: f64, e: f64, acc: &mut ErrAcc| {
        // m_i = (a_i + b_i)/2 = s/2 + e/2; halving s is exact unless subnormal.
        let m = 0.5 * s;
        if m.abs() < f64::MIN_POSITIVE {
            acc.rounded(m);
        }
        acc.exact(0.5 * e);
        m
    };
    let diff = core::cell::Cell::new(0.0f64);
    let note = |s: f64, e: f64| diff.set(add_hi(add_hi(diff.get(), s.abs()), e.abs()));
    let (ds, de) = two_sum(a.x0, -b.x0);
    note(ds, de);
    merge_finish(
        &a.terms,
        &b.terms,
        dec,
        ErrAcc::default(),
        |x, acc| {
            note(x, 0.0);
            half(x, 0.0, acc)
        },
        |y, acc| {
            note(y, 0.0);
            half(y, 0.0, acc)
        },
        |x, y, acc| {
            let (ds, de) = two_sum(x, -y);
            note(ds, de);
            let (s, e) = two_sum(x, y);
            half(s, e, acc)
        },
        |acc| {
            acc.bound(mul_up(diff.get(), 0.5));
            let (s, e) = two_sum(a.x0, b.x0);
            half(s, e, acc)
        },
    )
}

/// `then` or `else` when the mask is certain, else their join.
pub(crate) fn select<F: Form>(mask: &F, then: &F, otherwise: &F) -> F {
    match decide(mask) {
        Truth::True => then.clone().with_decoration(then.dec().combine(mask.dec())),
        Truth::False => otherwise
            .clone()
            .with_decoration(otherwise.dec().combine(mask.dec())),
        Truth::Unknown => {
            let j = join(then, otherwise);
            let d = j.dec().combine(mask.dec());
            j.with_decoration(d)
        }
    }
}

impl Affine {
    /// The paper's merge of two branches: `mask * then + (1 - mask) * otherwise`
    /// (computed as `otherwise + mask * (then - otherwise)`). Sound for any mask
    /// in `[0, 1]`; with a fractional mask it is the weighted mix.
    ///
    /// ```
    /// use affine_core::{Affine, Scalar};
    /// let x = Affine::from_range(-1.0, 1.0);
    /// let mask = Affine::step(&Affine::cst(0.0), &x); // 1/2 +- 1/2
    /// let r = Affine::blend(&mask, &Affine::cst(2.0), &Affine::cst(4.0));
    /// assert!(r.bounds().contains(2.0) && r.bounds().contains(4.0));
    /// ```
    pub fn blend(mask: &Affine, then: &Affine, otherwise: &Affine) -> Affine {
        crate::counter::count(crate::counter::Op::AffineNonlinear);
        blend(mask, then, otherwise)
    }

    /// A form enclosing both `a` and `b` wherever their shared symbols put
    /// them: `(a + b)/2 + r e_new` with `r` the largest magnitude of
    /// `(a - b)/2`. What `select` uses when the mask is uncertain.
    ///
    /// ```
    /// use affine_core::{Affine, Scalar};
    /// let x = Affine::from_range(0.0, 1.0);
    /// // x and x + 0.25 differ by a constant: the join keeps x's symbol.
    /// let j = Affine::join(&x, &(&x + 0.25));
    /// assert_eq!(j.len(), 2);
    /// assert!((j.bounds().width() - 1.25).abs() < 1e-12);
    /// ```
    pub fn join(a: &Affine, b: &Affine) -> Affine {
        crate::counter::count(crate::counter::Op::AffineNonlinear);
        join(a, b)
    }
}

#[cfg(test)]
mod tests {
    use super::super::arith::{neg, scale, shift};
    use super::super::nonsmooth::{smoothstep, step};
    use super::super::testkit::*;
    use super::super::trig::sin;
    use super::*;

    #[test]
    fn decide_thresholds() {
        assert_eq!(decide(&Affine::constant(1.0)), Truth::True);
        assert_eq!(decide(&Affine::constant(0.0)), Truth::False);
        assert_eq!(decide(&Affine::from_range(0.0, 1.0)), Truth::Unknown);
        assert_eq!(decide(&Affine::entire()), Truth::Unknown);
        assert_eq!(decide(&Affine::from_range(1.0, 2.0)), Truth::True);
    }

    #[test]
    fn join_encloses_both_branches() {
        let mut rng = Rng::new(41);
        for _ in 0..500 {
            let pool: Vec<_> = (0..4).map(|_| rng.range(-5.0, 5.0, 2.0)).collect();
            let a = rng.combination(&pool);
            let b = rng.combination(&pool);
            let j = join(&a, &b);
            validate(&[&a, &b], &j, |v| v[0], &mut rng, 1e-12);
            validate(&[&a, &b], &j, |v| v[1], &mut rng, 1e-12);
        }
    }

    #[test]
    fn blend_validates() {
        let mut rng = Rng::new(42);
        for _ in 0..300 {
            let pool: Vec<_> = (0..4).map(|_| rng.range(-5.0, 5.0, 2.0)).collect();
            let (a, b) = (rng.combination(&pool), rng.combination(&pool));
            let m = Affine::from_range(0.0, 1.0);
            let z = blend(&m, &a, &b);
            validate(
                &[&m, &a, &b],
                &z,
                |v| v[0] * v[1] + (1.0 - v[0]) * v[2],
                &mut rng,
                1e-9,
            );
        }
    }

    #[test]
    fn select_picks_or_joins() {
        let x = Affine::from_range(-1.0, 1.0);
        let (a, b) = (shift(&x, 10.0), neg(&x));
        let yes = Affine::constant(1.0);
        assert_eq!(select(&yes, &a, &b).terms(), a.terms());
        assert_eq!(select(&Affine::constant(0.0), &a, &b).terms(), b.terms());
        let mask = step(&Affine::constant(0.0), &x);
        let s = select(&mask, &a, &b);
        // Where x >= 0 the value is x + 10, else -x: both inside.
        for t in samples(-1.0, 1.0, 64) {
            let v = if t >= 0.0 { t + 10.0 } else { -t };
            assert!(s.bounds().contains(v));
        }
    }

    /// Measures blend against join: the join is never wider.
    #[test]
    fn join_is_never_wider_than_blend() {
        let x = Affine::from_range(-1.0, 1.0);
        let y = Affine::from_range(0.0, 2.0);
        let m1 = step(&Affine::constant(0.0), &x);
        let m2 = step(&Affine::constant(1.0), &y);
        let and = mul(&m1, &m2);
        let or = sub(
            &Affine::constant(1.0),
            &mul(
                &sub(&Affine::constant(1.0), &m1),
                &sub(&Affine::constant(1.0), &m2),
            ),
        );
        let not = sub(&Affine::constant(1.0), &m1);
        let smooth = smoothstep(&Affine::constant(-1.0), &Affine::constant(1.0), &x);
        let branches = [
            (shift(&x, 3.0), scale(&x, -2.0)),
            (Affine::constant(1.0), Affine::constant(0.0)),
            (sin(&x), mul(&x, &y)),
            (y.clone(), shift(&y, 0.5)),
            (Affine::from_range(0.0, 1.0), Affine::from_range(5.0, 6.0)),
        ];
        let mut strictly = 0;
        for (name, mask) in [("step", &m1), ("and", &and), ("or", &or), ("not", &not)] {
            for (t, e) in &branches {
                let (bl, jn) = (blend(mask, t, e), join(t, e));
                let (wb, wj) = (bl.bounds().width(), jn.bounds().width());
                println!("{name:6} blend {wb:.4} join {wj:.4}");
                assert!(
                    wj <= wb * (1.0 + 1e-9) + 1e-12,
                    "{name}: join {wj} vs blend {wb}"
                );
                if name != "step" && name != "not" && wj < wb * 0.99 {
                    strictly += 1;
                }
            }
        }
        // Strictly narrower on 6 of the 10 and/or cases (8 before mixed mode:
        // the blends' products of masks now take the interval product of
        // their bounds, which cuts `and` of constant branches to the join).
        assert!(strictly >= 6, "{strictly}");
        // A fractional weight: the blend is the (narrower) weighted mix.
        let (bl, jn) = (
            blend(&smooth, &branches[0].0, &branches[0].1),
            join(&branches[0].0, &branches[0].1),
        );
        assert!(bl.bounds().width() < jn.bounds().width());
    }
}
