//! Diagnostics on stderr: each message once per process, so a call made every frame does not
//! flood the terminal; and the guard that keeps a panic from unwinding into the caller's C code.

use std::collections::HashSet;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

static CAUGHT_PANICS: AtomicU64 = AtomicU64::new(0);

/// Prints `message` on stderr, prefixed "glint: ", the first time it is seen.
pub fn report_once(message: &str) {
    static SEEN: Mutex<Option<HashSet<String>>> = Mutex::new(None);
    let Ok(mut seen) = SEEN.lock() else { return };
    if seen.get_or_insert_with(HashSet::new).insert(message.to_string()) {
        eprintln!("glint: {message}");
    }
}

/// Runs `f`, the body of the C entry point `call`. A panic is caught (unwinding into C would
/// abort the program), reported once, and turned into the default value so the program goes on.
pub fn guarded<R: Default>(call: &str, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| {
        report_caught_panic(&format!("internal error in {call} (caught; the call had no effect)"));
        R::default()
    })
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
