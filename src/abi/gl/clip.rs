//! glClipPlane and glGetClipPlane.

use super::super::dispatch::with_context;
use super::submit;
use crate::context::command::Command;
use crate::gl::types::*;

/// # Safety
/// `equation` must point to four doubles (or be null, which is ignored).
#[no_mangle]
pub unsafe extern "C" fn glClipPlane(plane: GLenum, equation: *const GLdouble) {
    if equation.is_null() {
        return;
    }
    let eq = [*equation, *equation.add(1), *equation.add(2), *equation.add(3)];
    submit!(Command::ClipPlane { plane, equation: eq })
}

/// # Safety
/// `equation` must point to room for four doubles (or be null, which is ignored).
#[no_mangle]
pub unsafe extern "C" fn glGetClipPlane(plane: GLenum, equation: *mut GLdouble) {
    if equation.is_null() {
        return;
    }
    if let Some(eq) = with_context(|c| c.get_clip_plane(plane)) {
        std::ptr::copy_nonoverlapping(eq.as_ptr(), equation, 4);
    }
}
