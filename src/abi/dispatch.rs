//! How a C call reaches the current context.
//!
//! GL has one current context per thread; a headless GLUT program has one window, so glint keeps
//! one process-wide current context. Every entry point goes through [`with_context`], which also
//! makes sure no Rust panic ever unwinds into the caller's C frames.

use crate::context::Context;
use std::cell::UnsafeCell;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

struct CurrentContext(UnsafeCell<Option<Box<Context>>>);

// SAFETY: GL forbids using one context from two threads at once; programs that do so get
// undefined behaviour on every GL implementation. glint documents the same contract.
unsafe impl Sync for CurrentContext {}

static CURRENT: CurrentContext = CurrentContext(UnsafeCell::new(None));
static IN_CALL: AtomicBool = AtomicBool::new(false);
static CAUGHT_PANICS: AtomicU64 = AtomicU64::new(0);

/// Makes `context` the current one, dropping any previous context.
pub fn make_current(context: Option<Context>) {
    // SAFETY: see `CurrentContext`; nothing holds a borrow across this call.
    unsafe { *CURRENT.0.get() = context.map(Box::new) };
}

/// Runs `f` on the current context. With no current context the call is ignored, as GL leaves
/// such calls undefined; a panic inside `f` is caught, reported once, and turned into the
/// default value so the user's program goes on.
#[inline]
pub fn with_context<R: Default>(f: impl FnOnce(&mut Context) -> R) -> R {
    // A load and a store rather than a swap: the guard catches re-entry on the calling thread
    // (GL contexts are used from one thread at a time), and plain moves cost nothing next to
    // the locked exchange a swap compiles to, on every glVertex.
    if IN_CALL.load(Ordering::Relaxed) {
        // A re-entrant call can only come from a bug in glint itself (GL never calls back).
        report_once("re-entrant GL call ignored");
        return R::default();
    }
    IN_CALL.store(true, Ordering::Relaxed);
    // SAFETY: IN_CALL guarantees no other borrow of the context is live.
    let slot = unsafe { &mut *CURRENT.0.get() };
    let result = match slot.as_deref_mut() {
        Some(ctx) => match catch_unwind(AssertUnwindSafe(|| f(ctx))) {
            Ok(r) => r,
            Err(_) => {
                report_caught_panic("internal error in a GL call (caught; the call had no effect)");
                R::default()
            }
        },
        None => {
            report_once("GL call with no current context ignored (call glutCreateWindow first)");
            R::default()
        }
    };
    IN_CALL.store(false, Ordering::Relaxed);
    result
}

/// The fast path of the per-vertex calls: runs `f` on the current context, unless there is
/// none or a call is in flight, and says whether it did and `f` handled the call (when not,
/// the caller goes through [`with_context`]). Without the panic guard and the re-entry flag,
/// which cost more than the call itself: `f` must be a few plain moves that cannot panic and
/// call nothing (the guard exists for everything else).
#[inline(always)]
pub fn try_with_context(f: impl FnOnce(&mut Context) -> bool) -> bool {
    if IN_CALL.load(Ordering::Relaxed) {
        return false;
    }
    // SAFETY: no call is in flight, so no other borrow of the context is live, and `f` calls
    // nothing that could start one.
    match unsafe { (*CURRENT.0.get()).as_deref_mut() } {
        Some(ctx) => f(ctx),
        None => false,
    }
}

/// Whether a context is current.
pub fn has_context() -> bool {
    // SAFETY: a read of the Option's discriminant while no call is in flight.
    unsafe { (*CURRENT.0.get()).is_some() }
}

/// Counts a panic caught at the C boundary and reports it once. The program goes on, but a
/// caught panic is still a bug in glint: tests read [`caught_panics`] to find them.
pub fn report_caught_panic(message: &str) {
    CAUGHT_PANICS.fetch_add(1, Ordering::Relaxed);
    report_once(message);
}

/// How many panics the C boundary has caught in this process so far.
pub fn caught_panics() -> u64 {
    CAUGHT_PANICS.load(Ordering::Relaxed)
}

pub use crate::gl::report_once;
