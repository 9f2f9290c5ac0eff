//! Enables, viewport, depth, masks, faces, shading, sizes, hints, flush and errors.
//! Everything but glIsEnabled, glFlush/glFinish, glGetError and the client state is recorded
//! in display lists (GL executes those at once even while compiling).

use super::super::dispatch::with_context;
use crate::gl::types::*;
use super::submit;
use crate::context::command::Command;

fn gl_bool(b: GLboolean) -> bool {
    b != 0
}

#[no_mangle]
pub extern "C" fn glEnable(cap: GLenum) {
    submit!(Command::SetCapability { cap, on: true })
}

#[no_mangle]
pub extern "C" fn glDisable(cap: GLenum) {
    submit!(Command::SetCapability { cap, on: false })
}

#[no_mangle]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    with_context(|c| c.is_enabled(cap) as GLboolean)
}

#[no_mangle]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    submit!(Command::Viewport { x, y, width, height })
}

#[no_mangle]
pub extern "C" fn glDepthRange(near: GLclampd, far: GLclampd) {
    submit!(Command::DepthRange { near, far })
}

#[no_mangle]
pub extern "C" fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    submit!(Command::ClearColor { rgba: [red, green, blue, alpha] })
}

#[no_mangle]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    submit!(Command::ClearDepth { depth })
}

#[no_mangle]
pub extern "C" fn glClearStencil(s: GLint) {
    submit!(Command::ClearStencil { s })
}

#[no_mangle]
pub extern "C" fn glClear(mask: GLbitfield) {
    submit!(Command::Clear { mask })
}

#[no_mangle]
pub extern "C" fn glDepthFunc(func: GLenum) {
    submit!(Command::DepthFunc { func })
}

#[no_mangle]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    submit!(Command::DepthMask { on: gl_bool(flag) })
}

#[no_mangle]
pub extern "C" fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
    submit!(Command::ColorMask { mask: [red, green, blue, alpha].map(gl_bool) })
}

#[no_mangle]
pub extern "C" fn glCullFace(mode: GLenum) {
    submit!(Command::CullFace { mode })
}

#[no_mangle]
pub extern "C" fn glFrontFace(mode: GLenum) {
    submit!(Command::FrontFace { mode })
}

#[no_mangle]
pub extern "C" fn glShadeModel(mode: GLenum) {
    submit!(Command::ShadeModel { mode })
}

#[no_mangle]
pub extern "C" fn glLineWidth(width: GLfloat) {
    submit!(Command::LineWidth { width })
}

#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    submit!(Command::PointSize { size })
}

#[no_mangle]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    submit!(Command::Scissor { x, y, width, height })
}

#[no_mangle]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    submit!(Command::Hint { target, mode })
}

#[no_mangle]
pub extern "C" fn glFlush() {
    crate::abi::dispatch::finish_current()
}

#[no_mangle]
pub extern "C" fn glFinish() {
    crate::abi::dispatch::finish_current()
}

#[no_mangle]
pub extern "C" fn glGetError() -> GLenum {
    with_context(|c| c.take_error())
}

#[no_mangle]
pub extern "C" fn glEnableClientState(array: GLenum) {
    with_context(|c| c.set_client_state(array, true))
}

#[no_mangle]
pub extern "C" fn glDisableClientState(array: GLenum) {
    with_context(|c| c.set_client_state(array, false))
}

#[no_mangle]
pub extern "C" fn glDrawBuffer(mode: GLenum) {
    submit!(Command::SelectBuffer { buffer: mode, for_drawing: true })
}

#[no_mangle]
pub extern "C" fn glReadBuffer(mode: GLenum) {
    submit!(Command::SelectBuffer { buffer: mode, for_drawing: false })
}
