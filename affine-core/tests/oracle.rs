//! A higher-precision oracle for the transcendental functions, beyond the
//! IEEE 1788 vectors (`itf1788.rs`, which has a few dozen mostly special
//! inputs per function): 1000 inputs per function, reference values from
//! mpmath at 256 or more bits (`tests/oracle/values.txt`, written by
//! `tests/oracle/gen.py`, which says how).
//!
//! The inputs are not stored: the same xorshift64 generator, with the same
//! exact float operations, makes them here and in `gen.py` (a mismatch would
//! show as wrong values, not pass silently). Each reference line holds the
//! f64 nearest the exact value and on which side of it the exact value lies,
//! so it gives the tight enclosure too.
//!
//! Checked, for `exp ln log2 log10 sin cos tan asin acos atan atan2 pow`:
//! - [`affine_core::correct`] returns exactly the reference (correct
//!   rounding, against an independent computation);
//! - `Interval`'s function of the point input contains the tight enclosure
//!   of the exact value and is at most one float wider at each end.

mod ulps;
use ulps::steps;

use affine_core::{correct, Interval};
use test_rng::{Random, XorShift64};

/// The rest of `gen.py`'s draws over its generator, xorshift64 (its `next`,
/// `unit` and `uni` are [`Random`]'s `next_u64`, `next_f64` and `range`; scaling
/// by `2^-53` or dividing by `2^53` is the same exact operation).
trait GenPy {
    /// Random bits as an f64, drawn again until finite.
    fn bits(&mut self) -> f64;
    /// `2^-k` for `k` uniform in `lo..=hi`.
    fn tiny(&mut self, lo: u64, hi: u64) -> f64;
}

impl GenPy for XorShift64 {
    fn bits(&mut self) -> f64 {
        loop {
            let v = f64::from_bits(self.next_u64());
            if v.is_finite() {
                return v;
            }
        }
    }
    fn tiny(&mut self, lo: u64, hi: u64) -> f64 {
        let k = lo + self.next_u64() % (hi - lo + 1);
        if k <= 1022 {
            f64::from_bits((1023 - k) << 52)
        } else {
            f64::from_bits(1u64 << (52 - (k - 1022)))
        }
    }
}

/// The `i`-th input of `name` (`gen.py`'s `inputs`).
fn input(name: &str, i: usize, r: &mut XorShift64) -> (f64, f64) {
    use std::f64::consts::FRAC_PI_2;
    let c = i % 4;
    match name {
        "exp" => match c {
            0 => (r.range(-745.5, 709.9), 0.0),
            1 => (r.bits(), 0.0),
            2 => (r.range(-1.0, 1.0) * r.tiny(0, 60), 0.0),
            _ => (r.range(-20.0, 20.0), 0.0),
        },
        "ln" | "log2" | "log10" => match c {
            0 => (r.bits().abs(), 0.0),
            1 => (1.0 + r.range(-1.0, 1.0) * r.tiny(1, 52), 0.0),
            2 => (r.range(0.0, 100.0), 0.0),
            _ => (r.range(0.0, 1.0) * r.tiny(0, 1000), 0.0),
        },
        "sin" | "cos" | "tan" => match c {
            0 => (r.bits(), 0.0),
            1 => (r.range(-1e4, 1e4), 0.0),
            2 => {
                let k = (r.next_u64() % 2001) as f64 - 1000.0;
                (k * FRAC_PI_2 + r.range(-1.0, 1.0) * r.tiny(20, 60), 0.0)
            }
            _ => (r.range(-1.0, 1.0) * r.tiny(0, 1000), 0.0),
        },
        "asin" | "acos" => match c {
            0 => (r.range(-1.0, 1.0), 0.0),
            1 => (1.0 - r.next_f64() * r.tiny(0, 52), 0.0),
            2 => (-1.0 + r.next_f64() * r.tiny(0, 52), 0.0),
            _ => (r.range(-1.0, 1.0) * r.tiny(0, 1000), 0.0),
        },
        "atan" => match c {
            0 => (r.bits(), 0.0),
            1 => (r.range(-10.0, 10.0), 0.0),
            2 => (r.range(-1.0, 1.0) * r.tiny(0, 1000), 0.0),
            _ => (r.range(-1e17, 1e17), 0.0),
        },
        "atan2" => match c {
            0 => (r.bits(), r.bits()),
            1 => (r.range(-10.0, 10.0), r.range(-10.0, 10.0)),
            2 => (r.range(-1.0, 1.0) * r.tiny(0, 60), r.range(-1.0, 1.0)),
            _ => (r.range(-1.0, 1.0), r.range(-1.0, 1.0) * r.tiny(0, 60)),
        },
        "pow" => match c {
            0 => (r.range(0.0, 10.0), r.range(-50.0, 50.0)),
            1 => (
                1.0 + r.range(-1.0, 1.0) * r.tiny(10, 40),
                r.range(-1.0, 1.0) / r.tiny(20, 40),
            ),
            2 => (r.range(-10.0, -0.01), (r.next_u64() % 41) as f64 - 20.0),
            _ => (r.bits().abs(), r.range(-2.0, 2.0)),
        },
        _ => unreachable!("{name}"),
    }
}

/// The functions, in `gen.py`'s order: correctly rounded point value, and
/// `Interval`'s on the point input.
#[allow(clippy::type_complexity)] // reason: a table of function pairs
const FUNCTIONS: [(
    &str,
    fn(f64, f64) -> f64,
    fn(Interval, Interval) -> Interval,
); 12] = [
    ("exp", |x, _| correct::exp(x), |x, _| x.exp()),
    ("ln", |x, _| correct::ln(x), |x, _| x.ln()),
    ("log2", |x, _| correct::log2(x), |x, _| x.log(2.0)),
    ("log10", |x, _| correct::log10(x), |x, _| x.log(10.0)),
    ("sin", |x, _| correct::sin(x), |x, _| x.sin()),
    ("cos", |x, _| correct::cos(x), |x, _| x.cos()),
    ("tan", |x, _| correct::tan(x), |x, _| x.tan()),
    ("asin", |x, _| correct::asin(x), |x, _| x.asin()),
    ("acos", |x, _| correct::acos(x), |x, _| x.acos()),
    ("atan", |x, _| correct::atan(x), |x, _| x.atan()),
    ("atan2", correct::atan2, |y, x| y.atan2(x)),
    ("pow", correct::pow, |x, y| x.pow(y)),
];

#[test]
fn correctly_rounded_and_within_one_float_against_mpmath() {
    let text = include_str!("oracle/values.txt");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let mut failures = Vec::new();
    println!(
        "{:6} {:>6} {:>8} {:>6} {:>6}",
        "fn", "points", "correct", "tight", "1ulp"
    );
    for (fi, (name, point, range)) in FUNCTIONS.iter().enumerate() {
        let header = lines.next().expect("a function header");
        let (hname, count) = header.split_once(' ').expect("name count");
        assert_eq!(hname, *name, "functions out of order");
        let count: usize = count.parse().unwrap();
        let mut r = XorShift64::new(0x9E37_79B9_7F4A_7C15 ^ (fi as u64 + 1));
        let (mut ok, mut tight, mut one) = (0, 0, 0);
        for i in 0..count {
            let (x, y) = input(name, i, &mut r);
            let line = lines.next().expect("a value");
            let what = || format!("{name}({x:e}, {y:e}) [value {i}]");
            if line == "nan" {
                assert!(point(x, y).is_nan(), "{}: not NaN", what());
                continue;
            }
            let want = f64::from_bits(u64::from_str_radix(&line[..16], 16).unwrap());
            let got = point(x, y);
            if got.to_bits() == want.to_bits() || (got == 0.0 && want == 0.0) {
                ok += 1;
            } else {
                failures.push(format!("{}: {got:e}, reference {want:e}", what()));
            }
            // The tight enclosure of the exact value.
            let (lo, hi) = match &line[16..] {
                "=" => (want, want),
                "+" => (want, want.next_up()),
                "-" => (want.next_down(), want),
                d => panic!("bad direction {d:?}"),
            };
            let xi = Interval::new(x, x);
            let yi = Interval::new(y, y);
            let e = range(xi, yi);
            if !(e.lo() <= lo && hi <= e.hi()) {
                failures.push(format!(
                    "{}: Interval [{:e}, {:e}] misses the exact [{lo:e}, {hi:e}]",
                    what(),
                    e.lo(),
                    e.hi()
                ));
                continue;
            }
            match steps(e.lo(), lo).max(steps(hi, e.hi())) {
                0 => tight += 1,
                1 => one += 1,
                d => failures.push(format!(
                    "{}: Interval [{:e}, {:e}] is {d} floats from the tight [{lo:e}, {hi:e}]",
                    what(),
                    e.lo(),
                    e.hi()
                )),
            }
        }
        println!("{name:6} {count:>6} {ok:>8} {tight:>6} {one:>6}");
    }
    assert!(lines.next().is_none(), "values left over");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
