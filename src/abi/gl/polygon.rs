//! glPolygonMode, glPolygonOffset, glLineStipple, glEdgeFlag(v), glPolygonStipple and
//! glGetPolygonStipple.

use super::super::dispatch::with_context;
use super::submit;
use crate::context::command::Command;
use std::sync::Arc;
use crate::gl::types::*;

/// # Safety
/// `mask` must point to 128 bytes (or be null, which is ignored).
#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    if mask.is_null() {
        return;
    }
    let bytes = std::ptr::read_unaligned(mask as *const [u8; 128]);
    submit!(Command::PolygonStipple { mask: Arc::new(bytes) })
}

/// # Safety
/// `mask` must point to room for 128 bytes (or be null, which is ignored).
#[no_mangle]
pub unsafe extern "C" fn glGetPolygonStipple(mask: *mut GLubyte) {
    if mask.is_null() {
        return;
    }
    if let Some(bytes) = with_context(|c| c.get_polygon_stipple()) {
        std::ptr::copy_nonoverlapping(bytes.as_ptr(), mask, bytes.len());
    }
}

#[no_mangle]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    submit!(Command::PolygonMode { face, mode })
}

#[no_mangle]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    submit!(Command::PolygonOffset { factor, units })
}

#[no_mangle]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    submit!(Command::LineStipple { factor, pattern })
}

#[no_mangle]
pub extern "C" fn glEdgeFlag(flag: GLboolean) {
    submit!(Command::EdgeFlag { flag: flag != 0 })
}

/// # Safety
/// `flag` must point to one GLboolean (or be null, which is ignored).
#[no_mangle]
pub unsafe extern "C" fn glEdgeFlagv(flag: *const GLboolean) {
    if flag.is_null() {
        return;
    }
    glEdgeFlag(*flag)
}
