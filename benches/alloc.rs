//! Heap allocations per texel, counted by a global allocator that wraps the
//! system one: for every classic shader (and both derivative carriers of the
//! derivative shaders) the allocations of the 16 texels of `common::regions` on
//! `f32` points, intervals and affine forms, after one warm-up pass (the
//! thread's first fresh-symbol block and lazily built tables are not per texel).
//!
//! `cargo bench --bench alloc` prints a Markdown table; the target is 0 per
//! affine texel. Run without `--bench` (as `cargo test --benches` does) it checks
//! one shader only.

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicU64, Ordering};

use affine_shaders::{DynShader, Scene};

/// The system allocator, counting every allocation (`alloc`, `alloc_zeroed`,
/// `realloc`) and the bytes asked for.
struct Counting;

static ALLOCS: AtomicU64 = AtomicU64::new(0);
static BYTES: AtomicU64 = AtomicU64::new(0);

// SAFETY: every call is forwarded unchanged to `System`, which upholds the
// `GlobalAlloc` contract; the counters are only side effects.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        BYTES.fetch_add(layout.size() as u64, Ordering::Relaxed);
        // SAFETY: forwarded with the caller's layout.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        BYTES.fetch_add(layout.size() as u64, Ordering::Relaxed);
        // SAFETY: forwarded with the caller's layout.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
        BYTES.fetch_add(new_size as u64, Ordering::Relaxed);
        // SAFETY: `ptr` came from `System` with `layout`; forwarded unchanged.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

type TexelFn = fn(&Scene, &dyn DynShader, &([f64; 2], [f64; 2])) -> f64;

/// `(allocations, bytes)` per texel of `f` over the regions, after a warm-up pass.
fn per_texel(scene: &Scene, shader: &dyn DynShader, f: TexelFn) -> (f64, f64) {
    let regions = common::regions();
    let mut sink = 0.0;
    for r in &regions {
        sink += f(scene, shader, r);
    }
    let (a0, b0) = (
        ALLOCS.load(Ordering::Relaxed),
        BYTES.load(Ordering::Relaxed),
    );
    for r in &regions {
        sink += f(scene, shader, r);
    }
    let (a1, b1) = (
        ALLOCS.load(Ordering::Relaxed),
        BYTES.load(Ordering::Relaxed),
    );
    std::hint::black_box(sink);
    let n = regions.len() as f64;
    ((a1 - a0) as f64 / n, (b1 - b0) as f64 / n)
}

fn point(scene: &Scene, shader: &dyn DynShader, r: &([f64; 2], [f64; 2])) -> f64 {
    common::point(scene, shader, r) as f64
}

fn main() {
    let full = std::env::args().any(|a| a == "--bench");
    let scene = Scene::default();
    println!(
        "| shader | point allocs/texel | interval allocs/texel | affine allocs/texel (bytes) |"
    );
    println!("|---|---|---|---|");
    let mut worst: f64 = 0.0;
    for e in common::classic()
        .iter()
        .take(if full { usize::MAX } else { 1 })
    {
        let mut shaders = vec![(e.name.to_string(), (e.make)())];
        for (label, s) in common::carrier_variants(e) {
            shaders.push((format!("{} ({label})", e.name), s));
        }
        for (name, s) in shaders {
            let sh = s.as_ref();
            let (p, _) = per_texel(&scene, sh, point);
            let (i, _) = per_texel(&scene, sh, common::interval);
            let (a, ab) = per_texel(&scene, sh, common::affine);
            worst = worst.max(a);
            println!("| {name} | {p} | {i} | {a} ({ab:.0}) |");
        }
    }
    println!("most heap allocations per affine texel: {worst}");
}
