//! Selection and feedback: glRenderMode, glSelectBuffer, the name stack, glFeedbackBuffer and
//! glPassThrough.

use super::super::dispatch::with_context;
use super::super::types::*;

#[no_mangle]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    with_context(|c| c.render_mode(mode))
}

/// # Safety
/// `buffer` must hold `size` values for as long as selection mode writes to it.
#[no_mangle]
pub unsafe extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    with_context(|c| c.select_buffer(size, buffer))
}

/// # Safety
/// `buffer` must hold `size` values for as long as feedback mode writes to it.
#[no_mangle]
pub unsafe extern "C" fn glFeedbackBuffer(size: GLsizei, type_: GLenum, buffer: *mut GLfloat) {
    with_context(|c| c.feedback_buffer(size, type_, buffer))
}

#[no_mangle]
pub extern "C" fn glPassThrough(token: GLfloat) {
    with_context(|c| c.pass_through(token))
}

#[no_mangle]
pub extern "C" fn glInitNames() {
    with_context(|c| c.init_names())
}

#[no_mangle]
pub extern "C" fn glLoadName(name: GLuint) {
    with_context(|c| c.load_name(name))
}

#[no_mangle]
pub extern "C" fn glPushName(name: GLuint) {
    with_context(|c| c.push_name(name))
}

#[no_mangle]
pub extern "C" fn glPopName() {
    with_context(|c| c.pop_name())
}
