//! Stress and fuzz harness for `affine-core`.
//!
//! A byte string decodes ([`decode`]) into a random expression tree over every
//! `Scalar` operation, an input box `x` by `y` and sample positions;
//! [`check`] evaluates the tree on [`Interval`], [`Affine`],
//! `Deriv<Affine>`, `Grad<Affine>`, [`Raa`], `Deriv<Raa>` and `Grad<Raa>` and returns a [`Violation`] if any
//! enclosure misses the f64 point value at a sample, or (Affine) the value at
//! a random assignment of the input noise symbols, or if an evaluation
//! panics. The same decoder serves the libFuzzer target (`fuzz/`, which feeds
//! it mutated bytes) and the seeded runs of [`run`] (which feed it random
//! bytes): a failing input is a byte string either way, replayable with
//! [`decode`] + [`check`].
//!
//! The operation table ([`ops`]), the carriers' oracles ([`cases`]), the input
//! ranges ([`ranges`]) and the trees with their checks ([`expr`]) live here, and
//! affine-core's own integration tests use them too (a dev-dependency).
//!
//! ```
//! let input = affine_stress::decode(&[12, 3, 200, 7, 1, 2, 3, 4, 5, 6, 7, 8, 9]);
//! assert!(affine_stress::check(&input).is_ok());
//! ```
#![deny(missing_docs)]

pub mod cases;
pub mod expr;
pub mod ops;
pub mod ranges;

use std::fmt;
use std::panic::{catch_unwind, AssertUnwindSafe};

use affine_core::{Affine, Deriv, Grad, Interval, Raa};
use expr::{affine_assignments, contains_samples, raa_assignments, Expr};
use ops::{BINARY, TERNARY, UNARY};
use test_rng::{Random, SplitMix64};

/// Deepest tree [`decode`] builds.
pub const MAX_DEPTH: usize = 7;
/// Most operation nodes [`decode`] builds in one tree.
pub const MAX_OPS: usize = 32;
/// Random assignments of the input symbols checked per Affine evaluation.
pub const ASSIGNMENTS: usize = 8;

/// One decoded test case.
#[derive(Clone, Debug, PartialEq)]
pub struct Input {
    /// The expression in `x` and `y`.
    pub expr: Expr,
    /// The range of `x`.
    pub x: (f64, f64),
    /// The range of `y`.
    pub y: (f64, f64),
    /// Relative positions `(tx, ty)` in `[0, 1]^2` of the point samples.
    pub samples: Vec<(f64, f64)>,
    /// Seed of the random symbol assignments.
    pub seed: u64,
}

/// A soundness failure: which carrier, what was evaluated, what went wrong.
#[derive(Clone, Debug)]
pub struct Violation {
    /// The carrier (`Interval`, `Affine`, `Deriv`, `Grad`, or `Affine symbols`).
    pub carrier: &'static str,
    /// What failed (an enclosure missing a value, a malformed bound, a panic).
    pub message: String,
    /// The decoded input, to replay.
    pub input: Box<Input>,
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: {}\ninput: {:?}",
            self.carrier, self.message, self.input
        )
    }
}

/// Reads bytes, then zeros once they run out (so every byte string decodes,
/// and a short one decodes to a small tree).
struct Reader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl Reader<'_> {
    fn byte(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }
    /// A value in `[0, 1]` from two bytes.
    fn unit(&mut self) -> f64 {
        let v = u16::from_le_bytes([self.byte(), self.byte()]);
        v as f64 / u16::MAX as f64
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.byte(), self.byte(), self.byte(), self.byte()])
    }
}

/// Constants a tree may use: ordinary ones, the special points of the
/// operations (0, +-1, pi/2), and the extremes of f32.
const CONSTS: &[f32] = &[
    0.0,
    -0.0,
    0.5,
    1.0,
    -1.0,
    2.0,
    3.25,
    1e-3,
    100.0,
    core::f32::consts::FRAC_PI_2,
    core::f32::consts::PI,
    1e30,
    -1e-30,
    f32::MAX,
    f32::MIN_POSITIVE,
    1e-45,
];

/// A range from four bytes: mostly moderate (centre in `[-4, 4]`, width
/// `1e-6` to `1e2`, the proptest suite's ranges), sometimes a spicy range of
/// the conformance table, sometimes extreme magnitudes and widths (centre up
/// to `1e300`, width from `1e-30` to `1e30`).
fn range(r: &mut Reader) -> (f64, f64) {
    let kind = r.byte();
    let (u, v) = (r.unit(), r.byte());
    match kind % 8 {
        0..=4 => {
            let c = -4.0 + 8.0 * u;
            let w = (1.0 + 9.0 * (v as f64 / 255.0)) * 10f64.powi((kind / 8) as i32 % 8 - 6);
            (c - w / 2.0, c + w / 2.0)
        }
        5 | 6 => {
            let table = ranges::spicy();
            table[(u * (table.len() - 1) as f64) as usize]
        }
        _ => {
            // centre +-10^k, k in [-300, 300]; width 10^j, j in [-30, 30]
            let k = (u * 600.0 - 300.0).round() as i32;
            let sign = if kind & 0x80 == 0 { 1.0 } else { -1.0 };
            let c = sign * 10f64.powi(k);
            let w = 10f64.powi(v as i32 % 61 - 30);
            let (lo, hi) = (c - w / 2.0, c + w / 2.0);
            if lo.is_finite() && hi.is_finite() && lo <= hi {
                (lo, hi)
            } else {
                (c, c)
            }
        }
    }
}

fn node(r: &mut Reader, depth: usize, ops: &mut usize) -> Expr {
    let b = r.byte();
    // kinds 0-4 are leaves, 5-15 operations; the top two levels are always
    // operations, so that no case is a bare input
    let kind = if depth >= MAX_DEPTH || *ops >= MAX_OPS {
        b % 5
    } else if depth < 2 {
        5 + b % 11
    } else {
        b % 16
    };
    let sel = r.byte() as usize;
    if kind >= 5 {
        *ops += 1;
    }
    match kind {
        0 | 1 => Expr::X,
        2 | 3 => Expr::Y,
        4 => {
            if sel >= 240 {
                // a raw f32 (NaN and infinities included)
                Expr::Const(f32::from_bits(r.u32()))
            } else {
                Expr::Const(CONSTS[sel % CONSTS.len()])
            }
        }
        5..=9 => Expr::Un(UNARY[sel % UNARY.len()], Box::new(node(r, depth + 1, ops))),
        10..=14 => {
            let a = node(r, depth + 1, ops);
            Expr::Bin(
                BINARY[sel % BINARY.len()],
                Box::new(a),
                Box::new(node(r, depth + 1, ops)),
            )
        }
        _ => {
            let a = node(r, depth + 1, ops);
            let b = node(r, depth + 1, ops);
            Expr::Tern(
                TERNARY[sel % TERNARY.len()],
                Box::new(a),
                Box::new(b),
                Box::new(node(r, depth + 1, ops)),
            )
        }
    }
}

/// Decode any byte string into a test case.
///
/// Layout: 4 bytes per input range, 2 bytes of seed, 1 byte for the number of
/// extra sample positions (0 to 7, 4 bytes each), then the tree in prefix
/// order (2 bytes per node, more for a raw constant). The samples always
/// include the four corners and the centre of the box.
pub fn decode(data: &[u8]) -> Input {
    let mut r = Reader { data, pos: 0 };
    let x = range(&mut r);
    let y = range(&mut r);
    let seed = u16::from_le_bytes([r.byte(), r.byte()]) as u64 + 1;
    let mut samples = vec![(0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (1.0, 1.0), (0.5, 0.5)];
    for _ in 0..r.byte() % 8 {
        samples.push((r.unit(), r.unit()));
    }
    let mut ops = 0;
    let expr = node(&mut r, 0, &mut ops);
    Input {
        expr,
        x,
        y,
        samples,
        seed,
    }
}

fn guarded(
    input: &Input,
    carrier: &'static str,
    f: impl FnOnce() -> Result<usize, String>,
) -> Result<usize, Violation> {
    let violation = |message| Violation {
        carrier,
        message,
        input: Box::new(input.clone()),
    };
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(n)) => Ok(n),
        Ok(Err(m)) => Err(violation(m)),
        Err(p) => {
            let what = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Err(violation(format!("panicked: {what}")))
        }
    }
}

/// Evaluate the case on the seven carriers and check every enclosure.
///
/// Interval, Affine, `Deriv<Affine>`, `Grad<Affine>`, Raa, `Deriv<Raa>` and
/// `Grad<Raa>` must hold the f64
/// (resp. `Deriv<f64>`, `Grad<f64>`) value at every sample position where
/// every operation's input stayed in its domain, with no NaN or reversed
/// bound; Affine must also hold it at [`ASSIGNMENTS`] random assignments of
/// its input symbols, and Raa at as many values of its `u` and `v` slots. A miss counts as a violation only when the enclosure is
/// also disjoint from a rigorous enclosure of the exact value at that point
/// (the tree on point intervals; see `expr::contains_samples`): a deep f64
/// evaluation can be far off. A panic anywhere is a violation too.
///
/// `Ok(n)`: `n` samples where the f64 value missed but the exact enclosure
/// overlapped (the oracle's own error).
pub fn check(input: &Input) -> Result<usize, Violation> {
    let (e, x, y, ts) = (&input.expr, input.x, input.y, &input.samples[..]);
    let mut misses = guarded(input, "Interval", || {
        contains_samples::<Interval>(e, x, y, ts)
    })?;
    misses += guarded(input, "Affine", || contains_samples::<Affine>(e, x, y, ts))?;
    misses += guarded(input, "Affine symbols", || {
        affine_assignments(e, x, y, input.seed, ASSIGNMENTS)
    })?;
    misses += guarded(input, "Deriv", || {
        contains_samples::<Deriv<Affine>>(e, x, y, ts)
    })?;
    misses += guarded(input, "Grad", || {
        contains_samples::<Grad<Affine>>(e, x, y, ts)
    })?;
    misses += guarded(input, "Raa", || contains_samples::<Raa>(e, x, y, ts))?;
    misses += guarded(input, "Raa slots", || {
        raa_assignments(e, x, y, input.seed, ASSIGNMENTS)
    })?;
    misses += guarded(input, "Deriv<Raa>", || {
        contains_samples::<Deriv<Raa>>(e, x, y, ts)
    })?;
    misses += guarded(input, "Grad<Raa>", || {
        contains_samples::<Grad<Raa>>(e, x, y, ts)
    })?;
    Ok(misses)
}

/// What a [`run`] did.
#[derive(Debug, Default)]
pub struct Report {
    /// Test cases executed.
    pub executions: u64,
    /// Operation nodes evaluated over all cases (per carrier).
    pub ops: u64,
    /// The violations found (at most the first 16 are kept).
    pub violations: Vec<Violation>,
    /// How many violations there were in all.
    pub violation_count: u64,
    /// Samples where the f64 oracle missed an enclosure that still overlapped
    /// the exact point enclosure (oracle error, not violations).
    pub oracle_misses: u64,
}

/// Run `executions` cases from the seeded generator on `threads` threads
/// (case `k` of the run is the same whatever the thread count: its bytes
/// come from a `test_rng::SplitMix64` seeded with `seed` and `k`), returning
/// the counts and the first violations.
pub fn run(executions: u64, seed: u64, threads: usize) -> Report {
    let threads = threads.max(1) as u64;
    let parts: Vec<Report> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                s.spawn(move || {
                    let mut rep = Report::default();
                    let mut buf = Vec::with_capacity(160);
                    let mut k = t;
                    while k < executions {
                        let mut rng = SplitMix64::new(seed ^ k.wrapping_mul(0xa076_1d64_78bd_642f));
                        let len = 8 + (rng.next_u64() % 120) as usize;
                        buf.resize(len, 0);
                        rng.fill(&mut buf);
                        let input = decode(&buf);
                        rep.ops += input.expr.size() as u64;
                        rep.executions += 1;
                        match check(&input) {
                            Ok(n) => rep.oracle_misses += n as u64,
                            Err(v) => {
                                rep.violation_count += 1;
                                if rep.violations.len() < 16 {
                                    rep.violations.push(v);
                                }
                            }
                        }
                        k += threads;
                    }
                    rep
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let mut total = Report::default();
    for p in parts {
        total.executions += p.executions;
        total.ops += p.ops;
        total.violation_count += p.violation_count;
        total.oracle_misses += p.oracle_misses;
        total.violations.extend(p.violations);
    }
    total.violations.truncate(16);
    total
}
