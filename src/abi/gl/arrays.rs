//! Vertex arrays: the gl*Pointer calls, glArrayElement, glDrawArrays, glDrawElements,
//! glInterleavedArrays and glGetPointerv. The pointer calls and glInterleavedArrays are client
//! state, which display lists never record; the draws are recorded by the context as the
//! per-vertex calls they stand for (see crate::context::arrays).

use super::super::dispatch::with_context;
use crate::gl::enums::*;
use crate::gl::types::*;
use crate::context::arrays::ArrayKind;

#[no_mangle]
pub extern "C" fn glVertexPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    with_context(|c| c.array_pointer(ArrayKind::Vertex, size, type_, stride, ptr))
}

#[no_mangle]
pub extern "C" fn glNormalPointer(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    with_context(|c| c.array_pointer(ArrayKind::Normal, 3, type_, stride, ptr))
}

#[no_mangle]
pub extern "C" fn glColorPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    with_context(|c| c.array_pointer(ArrayKind::Color, size, type_, stride, ptr))
}

#[no_mangle]
pub extern "C" fn glIndexPointer(type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    with_context(|c| c.array_pointer(ArrayKind::Index, 1, type_, stride, ptr))
}

#[no_mangle]
pub extern "C" fn glTexCoordPointer(size: GLint, type_: GLenum, stride: GLsizei, ptr: *const GLvoid) {
    with_context(|c| c.array_pointer(ArrayKind::TexCoord, size, type_, stride, ptr))
}

#[no_mangle]
pub extern "C" fn glEdgeFlagPointer(stride: GLsizei, ptr: *const GLvoid) {
    with_context(|c| c.array_pointer(ArrayKind::EdgeFlag, 1, GL_UNSIGNED_BYTE, stride, ptr))
}

#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut GLvoid) {
    with_context(|c| match c.array_pointer_value(pname) {
        None => c.record_error(GL_INVALID_ENUM),
        Some(_) if params.is_null() => {}
        Some(p) => params.write_unaligned(p as *mut GLvoid),
    })
}

#[no_mangle]
pub unsafe extern "C" fn glArrayElement(i: GLint) {
    with_context(|c| c.array_element(i))
}

#[no_mangle]
pub unsafe extern "C" fn glDrawArrays(mode: GLenum, first: GLint, count: GLsizei) {
    with_context(|c| c.draw_arrays(mode, first, count))
}

#[no_mangle]
pub unsafe extern "C" fn glDrawElements(mode: GLenum, count: GLsizei, type_: GLenum, indices: *const GLvoid) {
    with_context(|c| c.draw_elements(mode, count, type_, indices))
}

#[no_mangle]
pub extern "C" fn glInterleavedArrays(format: GLenum, stride: GLsizei, pointer: *const GLvoid) {
    with_context(|c| c.interleaved_arrays(format, stride, pointer))
}

/// glDrawRangeElements (GL 1.2): the range is only a promise about the indices, so this draws
/// exactly what glDrawElements would.
#[no_mangle]
pub unsafe extern "C" fn glDrawRangeElements(mode: GLenum, start: GLuint, end: GLuint, count: GLsizei, type_: GLenum, indices: *const GLvoid) {
    with_context(|c| {
        if end < start {
            return c.submit(crate::context::command::Command::Error { error: GL_INVALID_VALUE });
        }
        c.draw_elements(mode, count, type_, indices)
    })
}
