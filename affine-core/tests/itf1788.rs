//! The IEEE 1788 test vectors on [`Interval`]: libieeep1788's elementary-function
//! unit tests in the ITF1788 format (`tests/itf1788/libieeep1788_elem.itl`,
//! Apache 2.0, its `LICENSE` and `NOTICE` beside it), parsed here so that the
//! test needs nothing outside the repository.
//!
//! # What runs
//! Every case of the functions `Interval` has: `exp log sin cos tan asin acos
//! atan atan2 pow pown`, the logarithms `log2 log10` (as `Interval::log(x, 2)`
//! and `log(x, 10)`), `exp2 exp10` (as `pow` with the constant base 2 or 10),
//! and the powers and roots `sqr sqrt recip`. The other operations of the file
//! (arithmetic, `fma`, rounding, hyperbolic functions) are not run.
//!
//! # What is checked
//! - **Soundness, every case:** our result contains the file's tight result
//!   (IEEE 1788's "tightest": the exact range rounded outward to floats).
//! - **Tightness:** each of our endpoints is within one float of the tight one
//!   (a correctly rounded point value stepped one float outward is at most one
//!   float beyond the rounded-outward exact value). The cases wider than that
//!   are counted per function and asserted against [`WIDER_BY_DESIGN`] and
//!   [`WIDER_OTHER`], the measured counts, as upper bounds; all of them are
//!   semantic choices of ours, listed below.
//! - **Decorations** (the `_dec` test cases): IEEE's `trv` (some input was
//!   outside the domain, or already `trv`) must come out as our
//!   `OutsideDomain`; `com`, `dac` and `def` should come out `Defined` (ours
//!   `OutsideDomain` there is conservative and only counted). Input decorations
//!   map the same way (`trv` to `OutsideDomain`, the others to `Defined`).
//!
//! # Cases skipped or judged differently, with the reason
//! - An `[empty]` or `[nai]` argument: our `Interval` has no empty set and no
//!   ill-formed interval. Skipped and counted.
//! - A tight result `[empty]` for a non-empty input (entirely outside the
//!   domain: `log [-1, 0]`, `pown [0, 0] -2`, ...): ours is the entire line
//!   decorated `OutsideDomain` (the crate's rule); checked as such, except
//!   for the `pow` cases below, which hold C's values, decorated.
//! - Wider than one float by design (counted as `design`):
//!   - `atan2` on a box holding the origin: ours is `[-pi, pi]`, decorated,
//!     because it holds the values the point types compute there (`0` and
//!     `pi`, and IEEE 754's `-pi` for `atan2(-0, -0)`); IEEE 1788 drops the
//!     origin (e.g. `atan2 [0, 0] [0, 1] = [0, 0]`).
//!   - `pow` with a base range reaching below 0, or reaching 0 with an
//!     exponent range reaching 0 or below: ours also holds C's `pow` values
//!     outside IEEE 1788's domain (`pow(-2, 3) = -8`, `0^0 = 1`,
//!     `0^-1 = inf`), which the point types compute.
//!
//!   A case counts as `design` by the shape of its inputs (the predicate
//!   `by_design`); the listing of `ITF1788_VERBOSE=1` shows each, with our
//!   result and the tight one.
//! - Decimal literals of the file are read as the nearest float, as the C++
//!   literals of libieeep1788's original tests were, in the arguments and the
//!   results alike (the file says so: `pow [0.1, 0.5] [1, 1]` has the lower
//!   bound `0x1.999999999999AP-4`, the nearest float to 0.1, not the float
//!   below it, and `pown [13.1, 13.1] 1 = [13.1, 13.1]`).

//!
//! # Results
//! `cargo test --release -p affine-core --test itf1788 -- --nocapture` prints
//! the table per function. Of the 2367 cases run (116 skipped): 0 unsound, no
//! `trv` missed, 510 wider than one float, all by design (atan2 136, pow 374),
//! none for any other reason. Before `affine_core::correct` (glibc's values
//! widened by 2 floats, a pole test in units of pi only, `log2`/`log10` as
//! `ln x / ln b`, `atan2` of a `y` range starting at 0 with `x < 0` as
//! `[-pi, pi]`), 350 more: exp 3, log 5, sin 17, cos 16, tan 20, asin 4,
//! acos 11, atan 2, atan2 48, pow 145, pown 29, log2 14, log10 13, exp2 11,
//! exp10 12.

mod ulps;
use ulps::steps;

use affine_core::{Decoration, Interval};

// ---------------------------------------------------------------------------
// The .itl parser
// ---------------------------------------------------------------------------

/// IEEE 1788 decorations as the file writes them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Dec {
    Com,
    Dac,
    Def,
    Trv,
    Ill,
}

/// An interval literal: `[empty]`, `[entire]`, `[nai]` or `[lo, hi]`.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Lit {
    Empty,
    Entire,
    Nai,
    Bounds(f64, f64),
}

/// A literal with its decoration (`None` in the bare test cases).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Iv {
    lit: Lit,
    dec: Option<Dec>,
}

/// One argument of an operation: an interval or an integer (`pown`'s exponent).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Arg {
    Iv(Iv),
    Int(i64),
}

/// One line `op arg... = result;` of a `testcase` block.
#[derive(Clone, Debug)]
struct Case {
    line: usize,
    op: String,
    args: Vec<Arg>,
    result: Iv,
    text: String,
}

/// Blanks out `/* ... */` and `// ...` comments, keeping every newline so that
/// line numbers stay right.
fn strip_comments(src: &str) -> String {
    let b = src.as_bytes();
    let mut out = String::with_capacity(src.len());
    let mut i = 0;
    while i < b.len() {
        if b[i..].starts_with(b"/*") {
            let end = src[i + 2..].find("*/").map_or(b.len(), |e| i + 2 + e + 2);
            out.extend(
                src[i..end]
                    .chars()
                    .map(|c| if c == '\n' { '\n' } else { ' ' }),
            );
            i = end;
        } else if b[i..].starts_with(b"//") {
            let end = src[i..].find('\n').map_or(b.len(), |e| i + e);
            out.extend(std::iter::repeat_n(' ', end - i));
            i = end;
        } else {
            let c = src[i..].chars().next().unwrap();
            out.push(c);
            i += c.len_utf8();
        }
    }
    out
}

/// `x * 2^k`, exactly whenever the result is representable.
fn ldexp(mut x: f64, mut k: i32) -> f64 {
    let big = f64::from_bits(((1023 + 512) as u64) << 52); // 2^512
    let small = f64::from_bits(((1023 - 512) as u64) << 52); // 2^-512
    while k > 512 {
        x *= big;
        k -= 512;
    }
    while k < -512 && x != 0.0 && (x.abs() * small).is_normal() {
        x *= small;
        k += 512;
    }
    // One last scaling: exact when the result is representable (one rounding).
    if k < -1022 {
        // 2^k is not normal itself: two steps, the first exact (stays normal).
        x *= f64::from_bits(1u64 << 52); // 2^-1022
        k += 1022;
    }
    x * f64::from_bits(((1023 + k) as u64) << 52)
}

/// A hexadecimal float literal such as `-0X1.921FB54442D18P+1`, exactly.
fn parse_hex(s: &str) -> f64 {
    let (neg, body) = match s.as_bytes()[0] {
        b'-' => (true, &s[1..]),
        b'+' => (false, &s[1..]),
        _ => (false, s),
    };
    let body = body.to_ascii_uppercase();
    let body = body.strip_prefix("0X").expect("hex literal");
    let (mant, exp) = body
        .split_once('P')
        .expect("hex literal needs a P exponent");
    let exp: i32 = exp.parse().expect("hex exponent");
    let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
    let digits = format!("{int}{frac}");
    let m = u64::from_str_radix(&digits, 16).expect("hex digits");
    assert!(m < 1 << 53, "{s}: more than 53 significant bits");
    let v = ldexp(m as f64, exp - 4 * frac.len() as i32);
    assert!(v != 0.0 || m == 0, "{s}: underflows");
    if neg {
        -v
    } else {
        v
    }
}

/// One endpoint: `infinity`, a hexadecimal or a decimal float.
fn parse_number(s: &str) -> f64 {
    let t = s.trim();
    let lower = t.to_ascii_lowercase();
    match lower.trim_start_matches('+') {
        "infinity" | "inf" => return f64::INFINITY,
        "-infinity" | "-inf" => return f64::NEG_INFINITY,
        _ => {}
    }
    if lower.trim_start_matches(['+', '-']).starts_with("0x") {
        return parse_hex(t);
    }
    // A decimal: the nearest float (see the module docs).
    t.parse().unwrap_or_else(|_| panic!("bad number {t:?}"))
}

/// An interval literal with an optional decoration suffix, e.g.
/// `[1.0, 0X1P+1]_com`; returns it and the rest of the input.
fn parse_interval(s: &str) -> (Iv, &str) {
    let s = s.trim_start();
    assert!(s.starts_with('['), "expected an interval at {s:?}");
    let close = s.find(']').expect("unclosed interval");
    let inner = s[1..close].trim();
    let lit = match inner.to_ascii_lowercase().as_str() {
        "empty" => Lit::Empty,
        "entire" => Lit::Entire,
        "nai" => Lit::Nai,
        _ => match inner.split_once(',') {
            Some((a, b)) => Lit::Bounds(parse_number(a), parse_number(b)),
            None => {
                let v = parse_number(inner);
                Lit::Bounds(v, v)
            }
        },
    };
    let mut rest = &s[close + 1..];
    let mut dec = None;
    if let Some(r) = rest.strip_prefix('_') {
        let end = r
            .find(|c: char| !c.is_ascii_alphabetic())
            .unwrap_or(r.len());
        dec = Some(match &r[..end] {
            "com" => Dec::Com,
            "dac" => Dec::Dac,
            "def" => Dec::Def,
            "trv" => Dec::Trv,
            "ill" => Dec::Ill,
            d => panic!("unknown decoration {d:?}"),
        });
        rest = &r[end..];
    }
    (Iv { lit, dec }, rest)
}

/// Every `op args = result;` line of every `testcase NAME { ... }` block.
fn parse_itl(src: &str) -> Vec<Case> {
    let text = strip_comments(src);
    let mut cases = Vec::new();
    let mut rest = text.as_str();
    // The line of a slice of `text`, from its offset.
    let line_of = |at: &str| {
        let offset = at.as_ptr() as usize - text.as_ptr() as usize;
        text[..offset].matches('\n').count() + 1
    };
    while let Some(p) = rest.find("testcase") {
        let open = rest[p..].find('{').expect("testcase without a block") + p;
        let close = rest[open..].find('}').expect("unclosed testcase") + open;
        let mut body = &rest[open + 1..close];
        while let Some(semi) = body.find(';') {
            let stmt = &body[..semi];
            let line = line_of(&body[stmt.len() - stmt.trim_start().len()..]);
            body = &body[semi + 1..];
            let stmt = stmt.trim();
            if stmt.is_empty() {
                continue;
            }
            let (lhs, rhs) = stmt.split_once('=').expect("a case needs '='");
            let lhs = lhs.trim();
            let op_end = lhs.find(char::is_whitespace).unwrap_or(lhs.len());
            let op = lhs[..op_end].to_string();
            let mut a = lhs[op_end..].trim_start();
            let mut args = Vec::new();
            while !a.is_empty() {
                if a.starts_with('[') {
                    let (iv, r) = parse_interval(a);
                    args.push(Arg::Iv(iv));
                    a = r.trim_start();
                } else {
                    let end = a.find(char::is_whitespace).unwrap_or(a.len());
                    args.push(Arg::Int(a[..end].parse().expect("integer argument")));
                    a = a[end..].trim_start();
                }
            }
            let (result, tail) = parse_interval(rhs);
            assert!(tail.trim().is_empty(), "line {line}: unparsed {tail:?}");
            cases.push(Case {
                line,
                op,
                args,
                result,
                text: stmt.split_whitespace().collect::<Vec<_>>().join(" "),
            });
        }
        rest = &rest[close + 1..];
    }
    cases
}

// ---------------------------------------------------------------------------
// Running a case
// ---------------------------------------------------------------------------

/// The functions run, in the order of the report.
const OPS: [&str; 18] = [
    "exp", "log", "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "pow", "pown", "log2",
    "log10", "exp2", "exp10", "sqr", "sqrt", "recip",
];

/// Measured numbers of cases wider than one float by design (see the module
/// docs), per function; asserted as upper bounds.
const WIDER_BY_DESIGN: [(&str, usize); 2] = [("atan2", 136), ("pow", 374)];

/// Measured numbers of cases wider than one float for any other reason, per
/// function; asserted as upper bounds (the target is none).
const WIDER_OTHER: [(&str, usize); 0] = [];

fn bound_for(table: &[(&str, usize)], op: &str) -> usize {
    table.iter().find(|(o, _)| *o == op).map_or(0, |t| t.1)
}

/// Our interval for a literal, or `None` for `[empty]` and `[nai]`.
fn ours(iv: Iv) -> Option<Interval> {
    let x = match iv.lit {
        Lit::Empty | Lit::Nai => return None,
        Lit::Entire => Interval::entire(),
        Lit::Bounds(a, b) => Interval::new(a, b),
    };
    Some(match iv.dec {
        Some(Dec::Trv) | Some(Dec::Ill) => x.with_decoration(Decoration::OutsideDomain),
        _ => x,
    })
}

/// `op(args)` on our `Interval`.
fn run(op: &str, args: &[Interval], int: Option<i64>) -> Interval {
    let x = args[0];
    match op {
        "exp" => x.exp(),
        "log" => x.ln(),
        "sin" => x.sin(),
        "cos" => x.cos(),
        "tan" => x.tan(),
        "asin" => x.asin(),
        "acos" => x.acos(),
        "atan" => x.atan(),
        "atan2" => x.atan2(args[1]),
        "pow" => x.pow(args[1]),
        "pown" => x.powf(int.expect("pown's exponent") as f64),
        "log2" => x.log(2.0),
        "log10" => x.log(10.0),
        "exp2" => Interval::point(2.0).pow(x),
        "exp10" => Interval::point(10.0).pow(x),
        "sqr" => x.sqr(),
        "sqrt" => x.sqrt(),
        "recip" => x.recip(),
        _ => unreachable!("{op}"),
    }
}

/// Whether a case's extra width is one of the documented semantic choices.
fn by_design(op: &str, args: &[Interval]) -> bool {
    match op {
        "atan2" => args.iter().all(|c| c.lo() <= 0.0 && 0.0 <= c.hi()),
        "pow" => {
            let (x, y) = (args[0], args[1]);
            x.lo() < 0.0 || (x.lo() <= 0.0 && y.lo() <= 0.0)
        }
        _ => false,
    }
}

/// Counts for one function.
#[derive(Default, Debug)]
struct Tally {
    cases: usize,
    skipped: usize,
    empty_ok: usize,
    exact: usize,
    one: usize,
    design: usize,
    other: usize,
    unsound: usize,
    dec_conservative: usize,
    dec_wrong: usize,
}

#[test]
fn parser_reads_the_literal_forms() {
    assert_eq!(parse_hex("0X1.921FB54442D18P+1"), std::f64::consts::PI);
    assert_eq!(parse_hex("-0X1P-1074"), -f64::from_bits(1));
    assert_eq!(parse_hex("0X1.FFFFFFFFFFFFFP+1023"), f64::MAX);
    assert_eq!(parse_hex("0x1p-1022"), f64::MIN_POSITIVE);
    let cases = parse_itl(
        "/* c */ testcase t {\n  pown [-1.5, infinity]_dac -2 = [0.0,0X1P+0]_trv; // x\n  sin [empty] = [empty];\n}",
    );
    assert_eq!(cases.len(), 2);
    assert_eq!(cases[0].line, 2);
    assert_eq!(cases[0].op, "pown");
    assert_eq!(
        cases[0].args,
        vec![
            Arg::Iv(Iv {
                lit: Lit::Bounds(-1.5, f64::INFINITY),
                dec: Some(Dec::Dac)
            }),
            Arg::Int(-2)
        ]
    );
    assert_eq!(
        cases[0].result,
        Iv {
            lit: Lit::Bounds(0.0, 1.0),
            dec: Some(Dec::Trv)
        }
    );
    assert_eq!(cases[1].result.lit, Lit::Empty);
}

#[test]
fn itf1788_elementary_functions() {
    let src = include_str!("itf1788/libieeep1788_elem.itl");
    let cases = parse_itl(src);
    // Every line of the file with a `;` but one (in the licence header) is a case.
    assert_eq!(cases.len(), 3818, "cases parsed");
    let mut tally: Vec<(&str, Tally)> = OPS.iter().map(|o| (*o, Tally::default())).collect();
    let mut failures = Vec::new();
    let mut wider = Vec::new();
    for case in &cases {
        let Some((_, t)) = tally.iter_mut().find(|(o, _)| *o == case.op) else {
            continue;
        };
        t.cases += 1;
        let mut inputs = Vec::new();
        let mut int = None;
        let mut skip = false;
        for a in &case.args {
            match *a {
                Arg::Iv(iv) => match ours(iv) {
                    Some(x) => inputs.push(x),
                    None => skip = true,
                },
                Arg::Int(n) => int = Some(n),
            }
        }
        if skip || case.result.lit == Lit::Nai {
            t.skipped += 1;
            continue;
        }
        let r = run(&case.op, &inputs, int);
        let what = format!(
            "line {}: {} gave [{:e}, {:e}]",
            case.line,
            case.text,
            r.lo(),
            r.hi()
        );
        // Decorations, where the case has them.
        if let Some(d) = case.result.dec {
            match (d, r.decoration()) {
                (Dec::Trv | Dec::Ill, Decoration::Defined) => {
                    t.dec_wrong += 1;
                    failures.push(format!("{what}: decorated Defined, IEEE says trv"));
                }
                (Dec::Com | Dec::Dac | Dec::Def, Decoration::OutsideDomain) => {
                    t.dec_conservative += 1
                }
                _ => {}
            }
        }
        let (lo, hi) = match case.result.lit {
            Lit::Empty => {
                if r.is_entire() && r.decoration() == Decoration::OutsideDomain {
                    t.empty_ok += 1;
                } else if by_design(&case.op, &inputs)
                    && r.decoration() == Decoration::OutsideDomain
                {
                    t.design += 1;
                    wider.push(format!("design {what} (tight [empty])"));
                } else {
                    t.unsound += 1;
                    failures.push(format!(
                        "{what}: IEEE says empty; ours should be entire, decorated"
                    ));
                }
                continue;
            }
            Lit::Entire => (f64::NEG_INFINITY, f64::INFINITY),
            Lit::Bounds(a, b) => (a, b),
            Lit::Nai => unreachable!(),
        };
        if !(r.lo() <= lo && hi <= r.hi()) {
            t.unsound += 1;
            failures.push(format!(
                "{what}: does not contain the tight [{lo:e}, {hi:e}]"
            ));
            continue;
        }
        let d = steps(r.lo(), lo).max(steps(hi, r.hi()));
        if d == 0 {
            t.exact += 1;
        } else if d == 1 {
            t.one += 1;
        } else {
            let design = by_design(&case.op, &inputs);
            if design {
                t.design += 1;
            } else {
                t.other += 1;
            }
            let far = if d == u64::MAX {
                "inf".to_string()
            } else {
                d.to_string()
            };
            wider.push(format!(
                "{} {what} (tight [{lo:e}, {hi:e}], {far} floats)",
                if design { "design" } else { "OTHER " }
            ));
        }
    }
    println!(
        "ITF1788 libieeep1788_elem.itl on Interval: {} cases parsed",
        cases.len()
    );
    println!(
        "{:8} {:>6} {:>7} {:>6} {:>6} {:>6} {:>7} {:>6} {:>8} {:>9} {:>6}",
        "function",
        "cases",
        "skipped",
        "empty",
        "tight",
        "1ulp",
        "design",
        "other",
        "unsound",
        "dec-cons",
        "dec-bad"
    );
    let mut total = Tally::default();
    for (op, t) in &tally {
        println!(
            "{:8} {:>6} {:>7} {:>6} {:>6} {:>6} {:>7} {:>6} {:>8} {:>9} {:>6}",
            op,
            t.cases,
            t.skipped,
            t.empty_ok,
            t.exact,
            t.one,
            t.design,
            t.other,
            t.unsound,
            t.dec_conservative,
            t.dec_wrong
        );
        total.cases += t.cases;
        total.skipped += t.skipped;
        total.empty_ok += t.empty_ok;
        total.exact += t.exact;
        total.one += t.one;
        total.design += t.design;
        total.other += t.other;
        total.unsound += t.unsound;
        total.dec_conservative += t.dec_conservative;
        total.dec_wrong += t.dec_wrong;
    }
    println!("{total:?}");
    if std::env::var_os("ITF1788_VERBOSE").is_some() {
        for w in &wider {
            println!("{w}");
        }
    }
    assert!(
        failures.is_empty(),
        "{} unsound:\n{}",
        failures.len(),
        failures.join("\n")
    );
    for (op, t) in &tally {
        assert!(
            t.design <= bound_for(&WIDER_BY_DESIGN, op),
            "{op}: {} cases wider than one float by design, more than measured",
            t.design
        );
        assert!(
            t.other <= bound_for(&WIDER_OTHER, op),
            "{op}: {} cases wider than one float, more than measured:\n{}",
            t.other,
            wider
                .iter()
                .filter(|w| w.starts_with("OTHER") && w.contains(&format!(": {op} ")))
                .cloned()
                .collect::<Vec<_>>()
                .join("\n")
        );
    }
}
