//! The op counter: how many range, affine and derivative operations ran on
//! this thread, and how many fresh noise symbols were made.
//!
//! Counting is compiled in only with the `op-counter` feature; without it
//! [`count`] does nothing and [`snapshot`] returns zeros, so the hot paths pay
//! nothing. Tests use it to prove that uniform code computes in plain `f32`
//! and that derivative-free shaders never touch `Deriv`/`Grad`.

/// Per-thread operation counts since the last [`reset`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCounts {
    /// Operations on [`Interval`](crate::Interval) values.
    pub interval_ops: u64,
    /// Operations on [`Affine`](crate::Affine) values, affine or not.
    pub affine_ops: u64,
    /// The non-affine subset of `affine_ops` (those that approximate).
    pub affine_nonlinear: u64,
    /// Fresh noise symbols handed out.
    pub fresh_symbols: u64,
    /// Operations on [`Deriv`](crate::Deriv) triples.
    pub deriv_ops: u64,
    /// Operations on [`Grad`](crate::Grad) values.
    pub grad_ops: u64,
}

/// What one counted event was.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    /// An interval operation.
    Interval,
    /// An affine operation that is exact in the algebra (add, scale, ...).
    Affine,
    /// An affine operation that approximates (and so also counts as `Affine`).
    AffineNonlinear,
    /// A fresh noise symbol.
    FreshSymbol,
    /// A divided-difference triple operation.
    Deriv,
    /// An automatic-differentiation operation.
    Grad,
}

/// Whether this build counts (the `op-counter` feature).
pub const ENABLED: bool = cfg!(feature = "op-counter");

#[cfg(feature = "op-counter")]
thread_local! {
    static COUNTS: core::cell::Cell<OpCounts> = const {
        core::cell::Cell::new(OpCounts {
            interval_ops: 0,
            affine_ops: 0,
            affine_nonlinear: 0,
            fresh_symbols: 0,
            deriv_ops: 0,
            grad_ops: 0,
        })
    };
}

/// Record one event (a no-op without the `op-counter` feature).
#[inline(always)]
pub fn count(op: Op) {
    #[cfg(feature = "op-counter")]
    COUNTS.with(|c| {
        let mut n = c.get();
        match op {
            Op::Interval => n.interval_ops += 1,
            Op::Affine => n.affine_ops += 1,
            Op::AffineNonlinear => {
                n.affine_ops += 1;
                n.affine_nonlinear += 1;
            }
            Op::FreshSymbol => n.fresh_symbols += 1,
            Op::Deriv => n.deriv_ops += 1,
            Op::Grad => n.grad_ops += 1,
        }
        c.set(n);
    });
    #[cfg(not(feature = "op-counter"))]
    let _ = op;
}

/// The counts on this thread since the last [`reset`] (zeros without the feature).
pub fn snapshot() -> OpCounts {
    #[cfg(feature = "op-counter")]
    return COUNTS.with(|c| c.get());
    #[cfg(not(feature = "op-counter"))]
    OpCounts::default()
}

/// Zero this thread's counts.
pub fn reset() {
    #[cfg(feature = "op-counter")]
    COUNTS.with(|c| c.set(OpCounts::default()));
}

/// Run `f` and return its result with the counts it caused on this thread.
pub fn measure<R>(f: impl FnOnce() -> R) -> (R, OpCounts) {
    let before = snapshot();
    let r = f();
    let after = snapshot();
    let d = OpCounts {
        interval_ops: after.interval_ops - before.interval_ops,
        affine_ops: after.affine_ops - before.affine_ops,
        affine_nonlinear: after.affine_nonlinear - before.affine_nonlinear,
        fresh_symbols: after.fresh_symbols - before.fresh_symbols,
        deriv_ops: after.deriv_ops - before.deriv_ops,
        grad_ops: after.grad_ops - before.grad_ops,
    };
    (r, d)
}
