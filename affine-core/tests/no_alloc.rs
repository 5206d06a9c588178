//! Affine operations on forms within the inline capacity never touch the heap.
//!
//! A counting global allocator counts allocations made by this thread; the
//! test builds forms of up to 16 terms, warms the symbol source up, then runs
//! every kind of operation and expects zero allocations.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use affine_core::{Affine, Raa, Scalar};

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: every call is forwarded unchanged to the system allocator; the
// counter is a const-initialised thread-local without a destructor, so
// touching it never allocates or re-enters the allocator.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static COUNTING: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(|n| n.get())
}

/// A form with `n` terms: the sum of `n` independent inputs.
fn form(n: usize, scale: f64) -> Affine {
    let mut x = Affine::constant(0.5 * scale);
    for k in 0..n {
        x += Affine::from_range(0.0, scale / (k + 1) as f64);
    }
    x
}

fn every_kind_of_op<S: Scalar>(x: &S, y: &S) -> f64 {
    let p = S::cst(0.75);
    let ops = [
        x.clone() + y.clone(),
        x.clone() - y.clone(),
        x.clone() * y.clone(),
        x.clone() / y.add_f32(3.0),
        x.sqr(),
        x.mul_f32(2.5).add_f32(1.0),
        y.add_f32(0.1).sqrt(),
        y.add_f32(0.1).ln(),
        x.exp(),
        x.sin(),
        x.cos(),
        x.atan(),
        x.abs(),
        x.floor(),
        x.modulo(0.25),
        x.min(y),
        x.max(y),
        x.clamp(0.1, 0.9),
        S::step(&p, x),
        S::smoothstep(&S::cst(0.0), &S::cst(1.0), x),
        S::mix(x, y, &p),
        x.powf(10.0),
        S::select(&S::step(&p, x), x, y),
    ];
    ops.iter().map(|r| r.bounds().width()).sum()
}

#[test]
fn affine_ops_within_the_inline_capacity_do_not_allocate() {
    // Warm up: the first fresh symbol on a thread may set up its block.
    let _ = Affine::from_range(0.0, 1.0);
    for n in [1, 2, 4, 7] {
        // operands of up to 7 terms: results with their new symbols stay within 16
        let (x, y) = (form(n, 1.0), form(n, 0.5));
        let before = allocations();
        let mut total = 0.0;
        for _ in 0..100 {
            total += every_kind_of_op(&x, &y);
        }
        let made = allocations() - before;
        assert!(total.is_finite());
        assert_eq!(made, 0, "{made} heap allocations for {n}-term forms");
    }
    // building the forms themselves (16 terms) does not allocate either
    let before = allocations();
    let f = form(16, 1.0);
    assert!(f.len() <= 16 && f.len() >= 8, "{} terms", f.len());
    assert_eq!(allocations() - before, 0);
}

#[test]
fn fixed_size_forms_never_allocate() {
    let (x, y) = (
        Raa::from_range_u(0.1, 0.6) + Raa::from_range(0.0, 0.01),
        Raa::from_range_v(0.2, 0.4),
    );
    let before = allocations();
    let mut total = 0.0;
    for _ in 0..100 {
        total += every_kind_of_op(&x, &y);
    }
    assert!(total.is_finite());
    assert_eq!(allocations() - before, 0);
}
