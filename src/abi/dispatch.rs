//! How a C call reaches the current context.
//!
//! GL's current context is a property of the calling thread: each thread has at most one, and
//! a context is current on at most one thread at a time. A thread with no current context gets
//! no-ops (nothing is drawn or changed, glGetString returns NULL, glGetError 0, glGet* leave
//! their outputs alone), never another thread's context. Contexts live in [`ContextHandle`]s
//! (one per GLUT window, per OSMesa context), or are owned by the thread that made them
//! current with [`make_current`] (tests, the demo). Every entry point goes through
//! [`with_context`], which also makes sure no Rust panic ever unwinds into the caller's C
//! frames.

use crate::context::Context;
use std::cell::{Cell, UnsafeCell};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::NonNull;
use std::sync::atomic::{AtomicU8, Ordering};

/// What a window system shows of a context's colour buffer (an OSMesa client buffer). Told
/// when the program flushes (glFlush, glFinish) and when the context stops being current, as
/// the window system's front buffer is updated then.
pub trait Surface: Send {
    fn flush(&mut self, context: &mut Context);
}

/// [`Slot::state`]: current on some thread.
const BOUND: u8 = 1;
/// [`Slot::state`]: its handle was destroyed; freed by whoever clears the last bit.
const DESTROYED: u8 = 2;

/// A context and what it takes to be current on one thread at a time.
struct Slot {
    context: UnsafeCell<Context>,
    surface: UnsafeCell<Option<Box<dyn Surface>>>,
    /// A call runs on the context. Only the thread the context is current on touches it: a
    /// second call starting meanwhile can only be re-entry from inside glint (GL never calls
    /// back), and is refused.
    in_call: Cell<bool>,
    /// [`BOUND`] and [`DESTROYED`], changed by single atomic operations so that two threads
    /// can never have the context current at once, and the memory is freed exactly once: by
    /// the destroyer when it was not current, or else by the thread that releases it (as GLX
    /// destroys a context current elsewhere only once it is released).
    state: AtomicU8,
}

// SAFETY: the context and the surface are touched only by the one thread the slot is bound to
// (BOUND is taken by a compare-exchange), or, unbound, by the handle's owner; `state` is atomic.
// A Context holds nothing tied to the thread that made it.
unsafe impl Sync for Slot {}
unsafe impl Send for Slot {}

/// Owns a context that threads can make current ([`bind`]). Dropping the handle destroys the
/// context, at once or, when it is current on some thread, once that thread releases it.
pub struct ContextHandle(NonNull<Slot>);

// SAFETY: see `Slot`; the handle is an owning pointer.
unsafe impl Send for ContextHandle {}
unsafe impl Sync for ContextHandle {}

/// Which context a [`ContextHandle`] holds, comparable with [`current_id`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ContextId(usize);

impl ContextHandle {
    pub fn new(context: Context) -> ContextHandle {
        let slot = Box::new(Slot {
            context: UnsafeCell::new(context),
            surface: UnsafeCell::new(None),
            in_call: Cell::new(false),
            state: AtomicU8::new(0),
        });
        ContextHandle(NonNull::from(Box::leak(slot)))
    }

    pub fn id(&self) -> ContextId {
        ContextId(self.0.as_ptr() as usize)
    }

    /// Whether the context is current on the calling thread.
    pub fn is_current(&self) -> bool {
        current::get() == self.0.as_ptr().cast_const()
    }
}

impl Drop for ContextHandle {
    fn drop(&mut self) {
        if self.is_current() {
            // The calling thread lets it go first, without a flush (OSMesa's
            // OSMesaDestroyContext does not copy the colour buffer out either).
            release(false);
        }
        // SAFETY: the slot lives until both bits are clear, and this handle holds DESTROYED's
        // right to it.
        let before = unsafe { self.0.as_ref() }.state.fetch_or(DESTROYED, Ordering::AcqRel);
        if before & BOUND == 0 {
            // SAFETY: not current anywhere, and no other handle exists: ours to free.
            drop(unsafe { Box::from_raw(self.0.as_ptr()) });
        }
    }
}

/// The calling thread's current context, as a pointer to its slot (null: none). Every GL call
/// reads it, every glVertex too, so it is one load where the platform allows.
///
/// A `thread_local!` in a shared library uses the general-dynamic TLS model: each read calls
/// `__tls_get_addr` through the PLT, about as much again as the rest of glVertex3f's fast path.
/// On x86-64 Linux the pointer is instead a TLS variable of the initial-exec model (as Mesa's
/// libGL keeps its current dispatch table): its offset from the thread pointer is fixed when
/// the library is loaded, and a read is two moves. The variable is declared in assembly because
/// Rust has no stable way to choose a TLS model. Initial-exec TLS in a library loaded with
/// dlopen comes from the static TLS block's reserve, which glibc keeps for such libraries;
/// eight bytes fit in it.
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
mod current {
    use super::Slot;

    // A hidden global (not local): `get` is inlined into other codegen units, whose objects
    // must be able to name it; hidden keeps it out of the library's exported symbols.
    std::arch::global_asm!(
        ".pushsection .tbss._glint_current_context,\"awT\",@nobits",
        ".globl _glint_current_context",
        ".hidden _glint_current_context",
        ".type _glint_current_context,@object",
        ".size _glint_current_context,8",
        ".p2align 3",
        "_glint_current_context:",
        ".zero 8",
        ".popsection",
    );

    #[inline(always)]
    pub(super) fn get() -> *const Slot {
        let slot: *const Slot;
        // SAFETY: reads the calling thread's own copy of the variable above: its offset from
        // the thread pointer (fs) is in the GOT, filled in by the loader.
        unsafe {
            std::arch::asm!(
                "mov {slot}, qword ptr [rip + _glint_current_context@GOTTPOFF]",
                "mov {slot}, qword ptr fs:[{slot}]",
                slot = out(reg) slot,
                options(nostack, preserves_flags, readonly, pure),
            );
        }
        slot
    }

    pub(super) fn set(slot: *const Slot) {
        // SAFETY: writes the calling thread's own copy, as `get` reads it.
        unsafe {
            std::arch::asm!(
                "mov {offset}, qword ptr [rip + _glint_current_context@GOTTPOFF]",
                "mov qword ptr fs:[{offset}], {slot}",
                offset = out(reg) _,
                slot = in(reg) slot,
                options(nostack, preserves_flags),
            );
        }
    }
}

/// Elsewhere, a plain thread-local.
#[cfg(not(all(target_arch = "x86_64", target_os = "linux")))]
mod current {
    use super::Slot;
    use std::cell::Cell;

    thread_local! {
        static CURRENT: Cell<*const Slot> = const { Cell::new(std::ptr::null()) };
    }

    #[inline(always)]
    pub(super) fn get() -> *const Slot {
        CURRENT.with(Cell::get)
    }

    pub(super) fn set(slot: *const Slot) {
        CURRENT.with(|c| c.set(slot))
    }
}

/// Why a context could not be made current.
#[derive(Debug, PartialEq, Eq)]
pub enum BindError {
    /// It is current on another thread.
    CurrentElsewhere,
    /// The calling thread is inside a GL call (only glint itself could ask this).
    InCall,
}

impl std::fmt::Display for BindError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(match self {
            BindError::CurrentElsewhere => "the context is current on another thread",
            BindError::InCall => "a context cannot change inside a GL call",
        })
    }
}

/// Makes `handle`'s context current on the calling thread; `None` releases the current one.
/// The context current before is flushed to its surface first, unless it stays current (a
/// context rebound to itself is not flushed, as with OSMesa).
pub fn bind(handle: Option<&ContextHandle>) -> Result<(), BindError> {
    let new = handle.map_or(std::ptr::null(), |h| h.0.as_ptr().cast_const());
    let old = current::get();
    if old == new {
        return Ok(());
    }
    // SAFETY: a non-null current pointer is a live slot bound to this thread.
    if let Some(old) = unsafe { old.as_ref() } {
        if old.in_call.get() {
            return Err(BindError::InCall);
        }
    }
    if let Some(handle) = handle {
        // SAFETY: the handle keeps its slot alive.
        let slot = unsafe { handle.0.as_ref() };
        if slot.state.compare_exchange(0, BOUND, Ordering::AcqRel, Ordering::Acquire).is_err() {
            return Err(BindError::CurrentElsewhere);
        }
    }
    release(true);
    current::set(new);
    if !new.is_null() {
        thread_exit::watch();
    }
    Ok(())
}

/// Releases the calling thread's current context (flushing its surface first when `flush`),
/// freeing it when its handle was destroyed meanwhile.
fn release(flush: bool) {
    let Some(slot) = NonNull::new(current::get().cast_mut()) else { return };
    if flush {
        // SAFETY: the slot is bound to this thread and no call is in flight on it.
        unsafe { flush_surface(slot.as_ref()) };
    }
    current::set(std::ptr::null());
    // SAFETY: still alive: BOUND is ours until this clears it.
    let before = unsafe { slot.as_ref() }.state.fetch_and(!BOUND, Ordering::AcqRel);
    if before & DESTROYED != 0 {
        // SAFETY: the handle is gone and the slot was bound here alone: ours to free.
        drop(unsafe { Box::from_raw(slot.as_ptr()) });
    }
}

/// Hands the slot's colour buffer to its surface, if it has one. The caller has the slot bound
/// to its thread with no call in flight.
unsafe fn flush_surface(slot: &Slot) {
    // SAFETY: see the caller's contract.
    let (context, surface) = unsafe { (&mut *slot.context.get(), &mut *slot.surface.get()) };
    if let Some(surface) = surface.as_mut() {
        if catch_unwind(AssertUnwindSafe(|| surface.flush(context))).is_err() {
            report_caught_panic("internal error while flushing a context (caught)");
        }
    }
}

/// Makes `context` the calling thread's own current context, dropping the one it made current
/// this way before (if any); `None` just drops that. For code that has one context per thread
/// and no window system (tests, the demo, the bench tools).
pub fn make_current(context: Option<Context>) {
    let handle = context.map(ContextHandle::new);
    if let Some(handle) = &handle {
        if let Err(e) = bind(Some(handle)) {
            report_once(&format!("cannot make a new context current: {e}"));
            return;
        }
    } else if let Err(e) = bind(None) {
        report_once(&format!("cannot release the current context: {e}"));
        return;
    }
    thread_exit::own(handle);
}

/// Runs `f` on the current context. With no current context the call is ignored, as GL leaves
/// such calls undefined; a panic inside `f` is caught, reported once, and turned into the
/// default value so the user's program goes on.
#[inline]
pub fn with_context<R: Default>(f: impl FnOnce(&mut Context) -> R) -> R {
    // SAFETY: a non-null current pointer is a live slot bound to this thread.
    let Some(slot) = (unsafe { current::get().as_ref() }) else {
        report_once("GL call with no current context ignored (create a GLUT window or make an OSMesa context current first)");
        return R::default();
    };
    enter(slot, |context, _| f(context)).unwrap_or_default()
}

/// Runs `f` on the current context and its surface (which `f` may set). `None` when no context
/// is current, a call is in flight, or `f` panicked (reported).
pub fn with_current_surface<R>(f: impl FnOnce(&mut Context, &mut Option<Box<dyn Surface>>) -> R) -> Option<R> {
    // SAFETY: a non-null current pointer is a live slot bound to this thread.
    enter(unsafe { current::get().as_ref() }?, f)
}

/// Runs `f` on `slot`, bound to this thread, as one GL call: refused while another is in
/// flight, a panic caught.
#[inline(always)]
fn enter<R>(slot: &Slot, f: impl FnOnce(&mut Context, &mut Option<Box<dyn Surface>>) -> R) -> Option<R> {
    if slot.in_call.get() {
        // A re-entrant call can only come from a bug in glint itself (GL never calls back).
        report_once("re-entrant GL call ignored");
        return None;
    }
    slot.in_call.set(true);
    // SAFETY: the slot is bound to this thread alone, and `in_call` rules out any other borrow.
    let (context, surface) = unsafe { (&mut *slot.context.get(), &mut *slot.surface.get()) };
    let result = catch_unwind(AssertUnwindSafe(|| f(context, surface)));
    slot.in_call.set(false);
    result.map_err(|_| report_caught_panic("internal error in a GL call (caught; the call had no effect)")).ok()
}

/// The fast path of the per-vertex calls: runs `f` on the current context, unless there is
/// none or a call is in flight, and says whether it did and `f` handled the call (when not,
/// the caller goes through [`with_context`]). Without the panic guard and the re-entry flag,
/// which cost more than the call itself: `f` must be a few plain moves that cannot panic and
/// call nothing (the guard exists for everything else).
#[inline(always)]
pub fn try_with_context(f: impl FnOnce(&mut Context) -> bool) -> bool {
    // SAFETY: a non-null current pointer is a live slot bound to this thread.
    match unsafe { current::get().as_ref() } {
        // SAFETY: no call is in flight, so no other borrow of the context is live, and `f`
        // calls nothing that could start one.
        Some(slot) if !slot.in_call.get() => f(unsafe { &mut *slot.context.get() }),
        _ => false,
    }
}

/// glFlush and glFinish: draws everything queued, and shows the colour buffer on the context's
/// surface, if it has one (the surface copies only when something was drawn since its last
/// copy, and then draws the queue to the end itself).
pub fn finish_current() {
    // SAFETY: a non-null current pointer is a live slot bound to this thread.
    let Some(slot) = (unsafe { current::get().as_ref() }) else {
        report_once("GL call with no current context ignored (create a GLUT window or make an OSMesa context current first)");
        return;
    };
    enter(slot, |context, surface| {
        if context.refuse_inside_begin_end() {
            return;
        }
        match surface {
            Some(surface) => surface.flush(context),
            None => context.finish(),
        }
    });
}

/// Whether a context is current on the calling thread.
pub fn has_context() -> bool {
    !current::get().is_null()
}

/// Which context is current on the calling thread.
pub fn current_id() -> Option<ContextId> {
    let slot = current::get();
    (!slot.is_null()).then_some(ContextId(slot as usize))
}

/// What the calling thread leaves behind when it ends: the context it made current with
/// [`make_current`] is dropped, and the context current on it is released (unflushed: the
/// program may already have freed the memory a surface writes to), so that another thread
/// can make it current and its handle can free it.
mod thread_exit {
    use super::ContextHandle;
    use std::cell::RefCell;

    struct AtExit {
        owned: Option<ContextHandle>,
    }

    impl Drop for AtExit {
        fn drop(&mut self) {
            // The main thread ends with the process, after atexit handlers that may still draw
            // (GLUT writes its last frame from one); glibc runs thread-local destructors before
            // them, so the main thread keeps its contexts.
            if is_main_thread() {
                std::mem::forget(self.owned.take());
                return;
            }
            super::release(false);
            drop(self.owned.take());
        }
    }

    thread_local! {
        static AT_EXIT: RefCell<AtExit> = const { RefCell::new(AtExit { owned: None }) };
    }

    fn is_main_thread() -> bool {
        // SAFETY: plain system calls.
        unsafe { libc::getpid() == libc::gettid() }
    }

    /// Registers the calling thread's exit handling (a context became current on it).
    pub(super) fn watch() {
        let _ = AT_EXIT.try_with(|_| ());
    }

    /// Keeps `handle` as the calling thread's own context, dropping the one kept before.
    pub(super) fn own(handle: Option<ContextHandle>) {
        let previous = AT_EXIT.try_with(|at_exit| std::mem::replace(&mut at_exit.borrow_mut().owned, handle));
        // Dropped outside the borrow: dropping a handle may release the current context.
        drop(previous);
    }
}

pub use crate::gl::diag::{caught_panics, report_caught_panic};
pub use crate::gl::report_once;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::abi::gl::{glClearColor, glGetError, glGetFloatv, glGetString};
    use crate::gl::enums::*;

    fn clear_color() -> [f32; 4] {
        let mut rgba = [-1.0f32; 4];
        // SAFETY: room for the four values.
        unsafe { glGetFloatv(GL_COLOR_CLEAR_VALUE, rgba.as_mut_ptr()) };
        rgba
    }

    #[test]
    fn a_thread_without_a_context_changes_nothing_and_reads_nothing() {
        make_current(Some(Context::new(4, 4)));
        glClearColor(0.25, 0.5, 0.75, 1.0);
        std::thread::spawn(|| {
            assert!(!has_context());
            glClearColor(1.0, 1.0, 1.0, 1.0);
            assert_eq!(clear_color(), [-1.0; 4], "glGet* leaves its output alone");
            assert_eq!(glGetError(), GL_NO_ERROR);
            assert!(glGetString(GL_VERSION).is_null());
            assert!(!try_with_context(|_| true));
        })
        .join()
        .unwrap();
        assert_eq!(clear_color(), [0.25, 0.5, 0.75, 1.0]);
        assert!(!glGetString(GL_VERSION).is_null());
        make_current(None);
        assert!(!has_context());
    }

    #[test]
    fn a_context_is_current_on_one_thread_at_a_time() {
        let handle = std::sync::Arc::new(ContextHandle::new(Context::new(2, 2)));
        bind(Some(&handle)).unwrap();
        let elsewhere = handle.clone();
        let refused = std::thread::spawn(move || bind(Some(&elsewhere))).join().unwrap();
        assert_eq!(refused, Err(BindError::CurrentElsewhere));
        bind(None).unwrap();
        let taken = handle.clone();
        std::thread::spawn(move || {
            bind(Some(&taken)).unwrap();
            glClearColor(0.5, 0.5, 0.5, 0.5);
            // The thread ends with the context current: it is released, not lost.
        })
        .join()
        .unwrap();
        bind(Some(&handle)).unwrap();
        assert_eq!(clear_color(), [0.5; 4]);
        bind(None).unwrap();
    }

    #[test]
    fn a_context_destroyed_while_current_elsewhere_lives_until_released() {
        let (to_worker, worker_inbox) = std::sync::mpsc::channel::<ContextHandle>();
        let (bound_tx, bound) = std::sync::mpsc::channel::<()>();
        let (go_on_tx, go_on) = std::sync::mpsc::channel::<()>();
        let handle = ContextHandle::new(Context::new(2, 2));
        let shared = ContextId(handle.0.as_ptr() as usize);
        let worker = std::thread::spawn(move || {
            let handle = worker_inbox.recv().unwrap();
            bind(Some(&handle)).unwrap();
            // The handle goes back to be dropped while this thread still draws with it.
            bound_tx.send(()).unwrap();
            to_keep_alive(handle).join().unwrap();
            go_on.recv().unwrap();
            glClearColor(0.1, 0.2, 0.3, 0.4);
            assert_eq!(current_id(), Some(shared));
            bind(None).unwrap();
        });
        to_worker.send(handle).unwrap();
        bound.recv().unwrap();
        go_on_tx.send(()).unwrap();
        worker.join().unwrap();
    }

    /// Drops the handle on another thread than the one it is current on.
    fn to_keep_alive(handle: ContextHandle) -> std::thread::JoinHandle<()> {
        std::thread::spawn(move || drop(handle))
    }
}
