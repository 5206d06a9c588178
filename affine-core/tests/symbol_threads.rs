//! Fresh noise symbols under contention: no live symbol is ever handed out
//! twice, whether threads allocate at once, come and go, or pass forms to
//! each other (see `affine-core/src/affine/symbols.rs`: each thread claims
//! blocks of ids from one global atomic counter).

use std::collections::HashSet;
use std::sync::{Arc, Barrier};
use std::thread;

use affine_core::affine::{fresh_symbol, Symbol};
use affine_core::{Affine, Scalar};

/// More than three blocks of ids per thread (a block is 4096 ids), so every
/// thread claims several blocks while the others claim theirs.
const PER_THREAD: usize = 3 * 4096 + 17;

fn assert_unique(all: impl IntoIterator<Item = Symbol>) -> usize {
    let mut seen = HashSet::new();
    for s in all {
        assert_ne!(s.id(), 0, "id 0 is never handed out");
        assert!(seen.insert(s), "symbol {s:?} handed out twice");
    }
    seen.len()
}

#[test]
fn many_threads_starting_together_never_share_a_symbol() {
    let threads = 16;
    let barrier = Arc::new(Barrier::new(threads));
    let handles: Vec<_> = (0..threads)
        .map(|_| {
            let barrier = Arc::clone(&barrier);
            thread::spawn(move || {
                barrier.wait();
                let v: Vec<Symbol> = (0..PER_THREAD).map(|_| fresh_symbol()).collect();
                // within a thread fresh symbols increase
                assert!(v.windows(2).all(|w| w[0] < w[1]));
                v
            })
        })
        .collect();
    let all: Vec<Symbol> = handles
        .into_iter()
        .flat_map(|h| h.join().unwrap())
        .collect();
    assert_eq!(assert_unique(all), threads * PER_THREAD);
}

#[test]
fn short_lived_threads_never_reuse_the_symbols_of_live_forms() {
    // Forms made by threads that have since exited stay alive here; the
    // threads' unused ids are abandoned, never handed out again.
    let mut live: Vec<Affine> = Vec::new();
    for round in 0..8 {
        let handles: Vec<_> = (0..8)
            .map(|k| {
                thread::spawn(move || {
                    let x = Affine::from_range(k as f64, k as f64 + 1.0 + round as f64);
                    // a few non-affine operations, each with a fresh symbol
                    let y = x.sqr() + x.sin() * x.exp();
                    (x, y)
                })
            })
            .collect();
        for h in handles {
            let (x, y) = h.join().unwrap();
            live.push(x);
            live.push(y);
        }
    }
    // every input has its own symbol
    let inputs: Vec<Symbol> = live.iter().step_by(2).map(|x| x.terms()[0].0).collect();
    assert_unique(inputs);
    // a result's symbols are its input's plus fresh ones nobody else has
    let mut fresh = Vec::new();
    for pair in live.chunks(2) {
        let input = pair[0].terms()[0].0;
        fresh.extend(pair[1].terms().iter().map(|t| t.0).filter(|s| *s != input));
    }
    let inputs: HashSet<Symbol> = live.iter().step_by(2).map(|x| x.terms()[0].0).collect();
    assert!(fresh.iter().all(|s| !inputs.contains(s)));
    assert_unique(fresh);
}

#[test]
fn forms_from_different_threads_are_independent() {
    // If two threads handed out the same symbol, x - y would cancel part of
    // the range: with independent symbols its radius is the sum of radii.
    let threads = 12;
    let barrier = Arc::new(Barrier::new(threads));
    let handles: Vec<_> = (0..threads)
        .map(|k| {
            let barrier = Arc::clone(&barrier);
            thread::spawn(move || {
                barrier.wait();
                (0..2000)
                    .map(|i| Affine::from_range(0.0, 1.0 + (k * 2000 + i) as f64))
                    .collect::<Vec<_>>()
            })
        })
        .collect();
    let forms: Vec<Affine> = handles
        .into_iter()
        .flat_map(|h| h.join().unwrap())
        .collect();
    assert_unique(forms.iter().map(|x| x.terms()[0].0));
    for w in forms.windows(2) {
        let d = w[0].clone() - w[1].clone();
        assert_eq!(d.len(), 2, "{:?} - {:?} = {d:?}", w[0], w[1]);
        let expect = w[0].radius() + w[1].radius();
        assert!(d.radius() >= expect, "{d:?}: radius below {expect}");
    }
}

#[test]
fn threads_passing_forms_around_make_fresh_symbols_only() {
    // A chain of threads, each taking the previous thread's form and
    // applying non-affine operations: every new term is a fresh symbol, so
    // the symbols of the final form are all distinct and the bound holds.
    let mut x = Affine::from_range(0.25, 0.75);
    let mut made = vec![x.terms()[0].0];
    for _ in 0..32 {
        let prev: HashSet<Symbol> = x.terms().iter().map(|t| t.0).collect();
        let y = thread::spawn(move || (x.sqr() * x.cos()).add_f32(0.1).clamp(0.0, 1.0))
            .join()
            .unwrap();
        made.extend(y.terms().iter().map(|t| t.0).filter(|s| !prev.contains(s)));
        x = y;
    }
    assert_unique(made);
    let b = x.bounds();
    assert!(b.lo() >= 0.0 && b.hi() <= 1.0 + 1e-12, "{b:?}");
}
