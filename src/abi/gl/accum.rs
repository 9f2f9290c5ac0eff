//! The accumulation buffer: glAccum and glClearAccum.

use super::super::dispatch::with_context;
use super::super::types::*;

#[no_mangle]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    with_context(|c| c.accum(op, value))
}

#[no_mangle]
pub extern "C" fn glClearAccum(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) {
    with_context(|c| c.clear_accum([red, green, blue, alpha]))
}
