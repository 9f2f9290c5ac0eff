//! glutGetProcAddress: GLUT's own functions (the table build.rs writes from
//! src/glut/glut.api), then every GL and GLX function glint exports, as freeglut answers. Part
//! of the window-system glue, so it may ask abi for the GL table.

use super::api::*;
use super::enums::GLUTproc;
use crate::abi::proc_address::{self, Proc};
use std::ffi::{c_char, CStr};

include!(concat!(env!("OUT_DIR"), "/glut_procs.rs"));

/// # Safety
/// `name` is NULL or a NUL-terminated string.
pub unsafe fn lookup(name: *const c_char) -> GLUTproc {
    if name.is_null() {
        return None;
    }
    let name = CStr::from_ptr(name);
    proc_address::find(&PROCS, name).or_else(|| proc_address::lookup(name))
}
