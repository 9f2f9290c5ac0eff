//! glutGetProcAddress: GLUT's own functions (the table build.rs writes from
//! src/glut/glut.api), then every GL and GLX function glint exports, as freeglut answers. Part
//! of the window-system glue, so it may ask abi for the GL table.

use super::api::*;
use super::enums::GLUTproc;
use std::ffi::{c_char, c_void, CStr};

/// A function's address. Function addresses never change and may be read from any thread.
struct Proc(*const c_void);

// SAFETY: an immutable address, never written through.
unsafe impl Sync for Proc {}

include!(concat!(env!("OUT_DIR"), "/glut_procs.rs"));

/// # Safety
/// `name` is NULL or a NUL-terminated string.
pub unsafe fn lookup(name: *const c_char) -> GLUTproc {
    if name.is_null() {
        return None;
    }
    let wanted = CStr::from_ptr(name).to_bytes();
    match PROCS.binary_search_by(|(entry, _)| entry.as_bytes().cmp(wanted)) {
        // SAFETY: the address of an exported `extern "C"` function, cast back by the caller.
        Ok(i) => Some(std::mem::transmute::<*const c_void, unsafe extern "C" fn()>(PROCS[i].1 .0)),
        Err(_) => crate::abi::proc_address::address_of(name),
    }
}
