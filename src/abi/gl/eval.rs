//! Evaluators: glMap1/2, glEvalCoord1/2, glMapGrid1/2, glEvalMesh1/2, glEvalPoint1/2, glGetMap.

use super::super::dispatch::with_context;
use crate::gl::types::*;
use super::submit;
use crate::context::command::Command;
use crate::context::eval::{read_map, ControlPoints};

/// A glMap call with control points from a C array of `T`, copied now (null: GL_INVALID_VALUE).
unsafe fn map<T: Copy + Into<f64>>(target: GLenum, domain: [f64; 4], stride: [GLint; 2], order: [GLint; 2], points: *const T) {
    let command = if points.is_null() {
        Command::Error { error: crate::gl::enums::GL_INVALID_VALUE }
    } else {
        // SAFETY: the application promises `order` points `stride` values apart.
        let read = |i: usize| unsafe { points.add(i).read_unaligned() }.into() as f32;
        let domain = domain.map(|d| d as f32);
        Command::Map { map: read_map(target, &ControlPoints { read: &read, stride, order, domain }) }
    };
    submit!(command)
}

/// Writes the values of glGetMap through `out`.
unsafe fn get_map<T>(target: GLenum, query: GLenum, out: *mut T, convert: impl Fn(f64) -> T) {
    with_context(|c| {
        if let Some(values) = c.get_map(target, query) {
            if !out.is_null() {
                for (i, v) in values.into_iter().enumerate() {
                    out.add(i).write_unaligned(convert(v));
                }
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glMap1f(target: GLenum, u1: GLfloat, u2: GLfloat, stride: GLint, order: GLint, points: *const GLfloat) {
    map(target, [u1 as f64, u2 as f64, 0.0, 1.0], [stride, 0], [order, 1], points)
}

#[no_mangle]
pub unsafe extern "C" fn glMap1d(target: GLenum, u1: GLdouble, u2: GLdouble, stride: GLint, order: GLint, points: *const GLdouble) {
    map(target, [u1, u2, 0.0, 1.0], [stride, 0], [order, 1], points)
}

#[no_mangle]
pub unsafe extern "C" fn glMap2f(
    target: GLenum, u1: GLfloat, u2: GLfloat, ustride: GLint, uorder: GLint,
    v1: GLfloat, v2: GLfloat, vstride: GLint, vorder: GLint, points: *const GLfloat,
) {
    map(target, [u1, u2, v1, v2].map(f64::from), [ustride, vstride], [uorder, vorder], points)
}

#[no_mangle]
pub unsafe extern "C" fn glMap2d(
    target: GLenum, u1: GLdouble, u2: GLdouble, ustride: GLint, uorder: GLint,
    v1: GLdouble, v2: GLdouble, vstride: GLint, vorder: GLint, points: *const GLdouble,
) {
    map(target, [u1, u2, v1, v2], [ustride, vstride], [uorder, vorder], points)
}

#[no_mangle] pub extern "C" fn glEvalCoord1f(u: GLfloat) { submit!(Command::EvalCoord1 { u }) }
#[no_mangle] pub extern "C" fn glEvalCoord1d(u: GLdouble) { glEvalCoord1f(u as f32) }
#[no_mangle] pub unsafe extern "C" fn glEvalCoord1fv(u: *const GLfloat) { if !u.is_null() { glEvalCoord1f(u.read_unaligned()) } }
#[no_mangle] pub unsafe extern "C" fn glEvalCoord1dv(u: *const GLdouble) { if !u.is_null() { glEvalCoord1d(u.read_unaligned()) } }
#[no_mangle] pub extern "C" fn glEvalCoord2f(u: GLfloat, v: GLfloat) { submit!(Command::EvalCoord2 { u, v }) }
#[no_mangle] pub extern "C" fn glEvalCoord2d(u: GLdouble, v: GLdouble) { glEvalCoord2f(u as f32, v as f32) }
#[no_mangle] pub unsafe extern "C" fn glEvalCoord2fv(u: *const GLfloat) { if !u.is_null() { glEvalCoord2f(u.read_unaligned(), u.add(1).read_unaligned()) } }
#[no_mangle] pub unsafe extern "C" fn glEvalCoord2dv(u: *const GLdouble) { if !u.is_null() { glEvalCoord2d(u.read_unaligned(), u.add(1).read_unaligned()) } }

#[no_mangle]
pub extern "C" fn glMapGrid1f(un: GLint, u1: GLfloat, u2: GLfloat) {
    submit!(Command::MapGrid { dims: 0, n: [un, 1], from: [u1, 0.0], to: [u2, 1.0] })
}

#[no_mangle]
pub extern "C" fn glMapGrid1d(un: GLint, u1: GLdouble, u2: GLdouble) {
    glMapGrid1f(un, u1 as f32, u2 as f32)
}

#[no_mangle]
pub extern "C" fn glMapGrid2f(un: GLint, u1: GLfloat, u2: GLfloat, vn: GLint, v1: GLfloat, v2: GLfloat) {
    submit!(Command::MapGrid { dims: 1, n: [un, vn], from: [u1, v1], to: [u2, v2] })
}

#[no_mangle]
pub extern "C" fn glMapGrid2d(un: GLint, u1: GLdouble, u2: GLdouble, vn: GLint, v1: GLdouble, v2: GLdouble) {
    glMapGrid2f(un, u1 as f32, u2 as f32, vn, v1 as f32, v2 as f32)
}

#[no_mangle]
pub extern "C" fn glEvalMesh1(mode: GLenum, i1: GLint, i2: GLint) {
    submit!(Command::EvalMesh1 { mode, i1, i2 })
}

#[no_mangle]
pub extern "C" fn glEvalMesh2(mode: GLenum, i1: GLint, i2: GLint, j1: GLint, j2: GLint) {
    submit!(Command::EvalMesh2 { mode, i1, i2, j1, j2 })
}

#[no_mangle]
pub extern "C" fn glEvalPoint1(i: GLint) {
    submit!(Command::EvalPoint1 { i })
}

#[no_mangle]
pub extern "C" fn glEvalPoint2(i: GLint, j: GLint) {
    submit!(Command::EvalPoint2 { i, j })
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapfv(target: GLenum, query: GLenum, v: *mut GLfloat) {
    get_map(target, query, v, |x| x as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapdv(target: GLenum, query: GLenum, v: *mut GLdouble) {
    get_map(target, query, v, |x| x)
}

#[no_mangle]
pub unsafe extern "C" fn glGetMapiv(target: GLenum, query: GLenum, v: *mut GLint) {
    get_map(target, query, v, |x| x.round() as GLint)
}
