//! Run-time diagnostics of generated code: the cap on loops with varying conditions.
//!
//! A `while` whose condition is varying runs while the condition *may* hold. Over a
//! range the mask can stay uncertain forever, so the loop stops after [`LOOP_CAP`]
//! iterations. Stopping there is a loss of soundness for the points whose loop would
//! have gone on, so it is reported: a process-wide counter ([`loop_cap_hits`]) the
//! caller can read after a bake, and one `eprintln!` per process.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// The most iterations a loop with a varying condition runs.
pub const LOOP_CAP: u32 = 1024;

static HITS: AtomicU64 = AtomicU64::new(0);
static WARNED: AtomicBool = AtomicBool::new(false);

/// How many evaluations stopped a varying loop at [`LOOP_CAP`] since the last reset.
///
/// ```
/// use shaders_stdlib::{loop_cap_hits, reset_loop_cap_hits, shade, shader, Lights, Plane, Shaded};
///
/// shader! {
///     /// A loop that never ends on its own.
///     pub surface forever() {
///         let mut x = s;
///         while x < 2.0 { x = x * 1.0; }
///         Ci = color(x, x, x);
///     }
/// }
/// reset_loop_cap_hits();
/// let _: Shaded<f32> = shade(&Forever::default(), &Plane::default(), 0.5f32, 0.5f32, 0.01, 0.01, &Lights::default());
/// assert_eq!(loop_cap_hits(), 1);
/// ```
pub fn loop_cap_hits() -> u64 {
    HITS.load(Ordering::Relaxed)
}

/// Zero the counter of [`loop_cap_hits`].
pub fn reset_loop_cap_hits() {
    HITS.store(0, Ordering::Relaxed);
}

/// Called by generated code when a loop reaches the cap.
#[doc(hidden)]
pub fn report_loop_cap(shader: &str, line: u32) {
    HITS.fetch_add(1, Ordering::Relaxed);
    if !WARNED.swap(true, Ordering::Relaxed) {
        eprintln!(
            "warning: shader `{shader}`: a loop with a varying condition (line {line}) stopped after \
             {LOOP_CAP} iterations; the result may not enclose every point \
             (shaders_stdlib::loop_cap_hits() counts these)"
        );
    }
}
