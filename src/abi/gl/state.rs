//! Enables, viewport, depth, masks, faces, shading, sizes, hints, flush and errors.

use super::super::dispatch::with_context;
use super::super::types::*;

fn gl_bool(b: GLboolean) -> bool {
    b != 0
}

#[no_mangle]
pub extern "C" fn glEnable(cap: GLenum) {
    with_context(|c| c.set_capability(cap, true))
}

#[no_mangle]
pub extern "C" fn glDisable(cap: GLenum) {
    with_context(|c| c.set_capability(cap, false))
}

#[no_mangle]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    with_context(|c| c.is_enabled(cap) as GLboolean)
}

#[no_mangle]
pub extern "C" fn glViewport(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    with_context(|c| c.viewport(x, y, width, height))
}

#[no_mangle]
pub extern "C" fn glDepthRange(near: GLclampd, far: GLclampd) {
    with_context(|c| c.depth_range(near, far))
}

#[no_mangle]
pub extern "C" fn glClearColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    with_context(|c| c.clear_color([red, green, blue, alpha]))
}

#[no_mangle]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    with_context(|c| c.clear_depth(depth))
}

#[no_mangle]
pub extern "C" fn glClearStencil(s: GLint) {
    with_context(|c| c.clear_stencil(s))
}

#[no_mangle]
pub extern "C" fn glClear(mask: GLbitfield) {
    with_context(|c| c.clear(mask))
}

#[no_mangle]
pub extern "C" fn glDepthFunc(func: GLenum) {
    with_context(|c| c.depth_func(func))
}

#[no_mangle]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    with_context(|c| c.depth_mask(gl_bool(flag)))
}

#[no_mangle]
pub extern "C" fn glColorMask(red: GLboolean, green: GLboolean, blue: GLboolean, alpha: GLboolean) {
    with_context(|c| c.color_mask([red, green, blue, alpha].map(gl_bool)))
}

#[no_mangle]
pub extern "C" fn glCullFace(mode: GLenum) {
    with_context(|c| c.cull_face(mode))
}

#[no_mangle]
pub extern "C" fn glFrontFace(mode: GLenum) {
    with_context(|c| c.front_face(mode))
}

#[no_mangle]
pub extern "C" fn glShadeModel(mode: GLenum) {
    with_context(|c| c.shade_model(mode))
}

#[no_mangle]
pub extern "C" fn glLineWidth(width: GLfloat) {
    with_context(|c| c.line_width(width))
}

#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    with_context(|c| c.point_size(size))
}

#[no_mangle]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    with_context(|c| c.scissor(x, y, width, height))
}

#[no_mangle]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    with_context(|c| c.hint(target, mode))
}

#[no_mangle]
pub extern "C" fn glFlush() {
    with_context(|c| c.finish())
}

#[no_mangle]
pub extern "C" fn glFinish() {
    with_context(|c| c.finish())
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
