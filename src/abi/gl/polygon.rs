//! glPolygonStipple and glGetPolygonStipple.

use super::super::dispatch::with_context;
use super::super::types::*;

/// # Safety
/// `mask` must point to 128 bytes (or be null, which is ignored).
#[no_mangle]
pub unsafe extern "C" fn glPolygonStipple(mask: *const GLubyte) {
    if mask.is_null() {
        return;
    }
    let bytes = std::slice::from_raw_parts(mask, 128);
    with_context(|c| c.polygon_stipple(bytes))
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
