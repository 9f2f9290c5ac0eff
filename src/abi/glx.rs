//! The GLX functions glint exports: the ones a program or a loader calls to find GL functions
//! and to learn what GLX it has (the `[glx ...]` sections of src/abi/gl.api, generated into
//! OUT_DIR/glx_entry_points.rs). They work with no current context, and the system's glx.h
//! declares them, not glint's gl.h.

use super::dispatch::has_context;
use super::proc_address;
use crate::gl::types::*;
use crate::reference::BackendKind;
use std::ffi::{c_char, CStr};

/// What glXGetProcAddress returns (glx.h's __GLXextFuncPtr): any function, to be cast.
pub type GLXextFuncPtr = Option<unsafe extern "C" fn()>;

/// glx.h's GLXDrawable (an X resource id).
pub type GLXDrawable = std::ffi::c_ulong;

/// glXGetClientString's names (glx.h).
const GLX_VENDOR: GLint = 1;
const GLX_VERSION: GLint = 2;
const GLX_EXTENSIONS: GLint = 3;

include!(concat!(env!("OUT_DIR"), "/glx_entry_points.rs"));

/// glXGetProcAddress. Under the OSMesa reference backend a gl* name is Mesa's function (from
/// the preloaded libOSMesa), so that what a loader such as GLEW fetches draws with the GL
/// being compared with; the glX* names, which libOSMesa lacks, stay glint's.
///
/// # Safety
/// `name` is NULL or a NUL-terminated string.
unsafe fn get_proc_address(name: *const c_char) -> GLXextFuncPtr {
    if name.is_null() {
        return None;
    }
    if BackendKind::from_env() == Ok(BackendKind::Osmesa) {
        if let Ok(mesa) = crate::reference::osmesa::preloaded() {
            let symbol = mesa.library().symbol(CStr::from_ptr(name));
            if !symbol.is_null() {
                // SAFETY: a function of libOSMesa, cast back by the caller as from any lookup.
                return Some(std::mem::transmute::<*mut std::ffi::c_void, unsafe extern "C" fn()>(symbol));
            }
        }
    }
    proc_address::lookup_c(name)
}

/// The display glXGetCurrentDisplay gives: an address no X library will ever be handed by
/// glint, only glint's GLX calls, which never read it.
fn placeholder_display() -> *mut GLvoid {
    static PLACEHOLDER: u8 = 0;
    std::ptr::addr_of!(PLACEHOLDER) as *mut GLvoid
}

/// glXGetCurrentContext: GLX's answer only says whether one is current, so one placeholder
/// stands for every glint context.
fn current_context() -> *mut GLvoid {
    static PLACEHOLDER: u8 = 0;
    match has_context() {
        true => std::ptr::addr_of!(PLACEHOLDER) as *mut GLvoid,
        false => std::ptr::null_mut(),
    }
}

/// glXQueryVersion: GLX 1.4, whose glXGetProcAddress glint has.
unsafe fn query_version(major: *mut GLint, minor: *mut GLint) -> GLint {
    for (out, value) in [(major, 1), (minor, 4)] {
        if !out.is_null() {
            out.write_unaligned(value);
        }
    }
    1
}

/// glXQueryExtension: GLX is there; it raises no X errors or events of its own.
unsafe fn query_extension(error_base: *mut GLint, event_base: *mut GLint) -> GLint {
    for out in [error_base, event_base] {
        if !out.is_null() {
            out.write_unaligned(0);
        }
    }
    1
}

/// glXGetClientString and the server and extension strings: NULL for a name GLX has not.
fn glx_string(name: GLint) -> *const GLchar {
    let s: &CStr = match name {
        GLX_VENDOR => c"glint",
        GLX_VERSION => c"1.4",
        GLX_EXTENSIONS => c"GLX_ARB_get_proc_address",
        _ => return std::ptr::null(),
    };
    s.as_ptr()
}
