//! The GLX functions glint exports: the ones a program or a loader calls to find GL functions
//! (the `[glx ...]` sections of src/abi/gl.api, generated into OUT_DIR/glx_entry_points.rs).
//! They work with no current context, and the system's glx.h declares them, not glint's gl.h.

use super::proc_address;
use crate::gl::types::*;

/// What glXGetProcAddress returns (glx.h's __GLXextFuncPtr): any function, to be cast.
pub type GLXextFuncPtr = Option<unsafe extern "C" fn()>;

include!(concat!(env!("OUT_DIR"), "/glx_entry_points.rs"));
