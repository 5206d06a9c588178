//! Seeded stress runs of the expression-tree checker.
//!
//! `bounded_run_is_sound` is the CI run (`STRESS_EXECS` cases, default
//! 50 000, on every core). The long run is ignored by default:
//!
//! ```text
//! STRESS_EXECS=10000000 cargo test -p affine-stress --release -- --ignored --nocapture
//! ```
//!
//! prints executions, violations and executions per second; `STRESS_SEED`
//! picks another stream of cases.

use std::time::Instant;

use affine_stress::{run, Report};

fn env_u64(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.replace('_', "").parse::<f64>().ok())
        .map(|v| v as u64)
        .unwrap_or(default)
}

fn threads() -> usize {
    std::thread::available_parallelism().map_or(2, |n| n.get())
}

fn run_and_report(default_execs: u64, default_seed: u64) -> Report {
    let execs = env_u64("STRESS_EXECS", default_execs);
    let seed = env_u64("STRESS_SEED", default_seed);
    let t = Instant::now();
    let rep = run(execs, seed, threads());
    let s = t.elapsed().as_secs_f64();
    println!(
        "affine-stress: seed {seed}, {} executions ({} tree nodes), {} violations, {} f64-oracle misses overlapping the exact point enclosure, {:.1} s on {} threads, {:.0} executions/s",
        rep.executions,
        rep.ops,
        rep.violation_count,
        rep.oracle_misses,
        s,
        threads(),
        rep.executions as f64 / s
    );
    for v in &rep.violations {
        println!("{v}\n");
    }
    rep
}

#[test]
fn bounded_run_is_sound() {
    let rep = run_and_report(50_000, 1);
    assert!(rep.executions > 0);
    assert_eq!(rep.violation_count, 0, "first: {}", rep.violations[0]);
}

#[test]
#[ignore = "long run: STRESS_EXECS=10000000 cargo test -p affine-stress --release -- --ignored"]
fn long_run_is_sound() {
    let rep = run_and_report(10_000_000, 0x5eed_2026);
    assert_eq!(rep.violation_count, 0, "first: {}", rep.violations[0]);
}
