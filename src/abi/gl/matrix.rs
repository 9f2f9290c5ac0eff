//! The matrix calls, in their f and d forms.

use crate::gl::types::*;
use super::submit;
use crate::context::command::Command;
use crate::context::matrix::from_column_major;
use glam::Vec3;

#[no_mangle]
pub extern "C" fn glMatrixMode(mode: GLenum) {
    submit!(Command::MatrixMode { mode })
}

#[no_mangle]
pub extern "C" fn glLoadIdentity() {
    submit!(Command::LoadMatrix { m: glam::Mat4::IDENTITY })
}

/// Reads a column-major 4x4 matrix; null reads nothing.
unsafe fn read_matrix<T: Copy + Into<f64>>(m: *const T) -> Option<glam::Mat4> {
    (!m.is_null()).then(|| from_column_major(&std::ptr::read_unaligned(m as *const [T; 16])))
}

#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixf(m: *const GLfloat) {
    if let Some(m) = read_matrix(m) {
        submit!(Command::LoadMatrix { m })
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLoadMatrixd(m: *const GLdouble) {
    if let Some(m) = read_matrix(m) {
        submit!(Command::LoadMatrix { m })
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultMatrixf(m: *const GLfloat) {
    if let Some(m) = read_matrix(m) {
        submit!(Command::MultMatrix { m })
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMultMatrixd(m: *const GLdouble) {
    if let Some(m) = read_matrix(m) {
        submit!(Command::MultMatrix { m })
    }
}

#[no_mangle]
pub extern "C" fn glTranslatef(x: GLfloat, y: GLfloat, z: GLfloat) {
    submit!(Command::Translate { v: Vec3::new(x, y, z) })
}

#[no_mangle]
pub extern "C" fn glTranslated(x: GLdouble, y: GLdouble, z: GLdouble) {
    glTranslatef(x as f32, y as f32, z as f32)
}

#[no_mangle]
pub extern "C" fn glScalef(x: GLfloat, y: GLfloat, z: GLfloat) {
    submit!(Command::Scale { v: Vec3::new(x, y, z) })
}

#[no_mangle]
pub extern "C" fn glScaled(x: GLdouble, y: GLdouble, z: GLdouble) {
    glScalef(x as f32, y as f32, z as f32)
}

#[no_mangle]
pub extern "C" fn glRotatef(angle: GLfloat, x: GLfloat, y: GLfloat, z: GLfloat) {
    submit!(Command::Rotate { degrees: angle, axis: Vec3::new(x, y, z) })
}

#[no_mangle]
pub extern "C" fn glRotated(angle: GLdouble, x: GLdouble, y: GLdouble, z: GLdouble) {
    glRotatef(angle as f32, x as f32, y as f32, z as f32)
}

#[no_mangle]
pub extern "C" fn glFrustum(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, near: GLdouble, far: GLdouble) {
    submit!(Command::Frustum { planes: [left, right, bottom, top, near, far] })
}

#[no_mangle]
pub extern "C" fn glOrtho(left: GLdouble, right: GLdouble, bottom: GLdouble, top: GLdouble, near: GLdouble, far: GLdouble) {
    submit!(Command::Ortho { planes: [left, right, bottom, top, near, far] })
}

#[no_mangle]
pub extern "C" fn glPushMatrix() {
    submit!(Command::PushMatrix {})
}

#[no_mangle]
pub extern "C" fn glPopMatrix() {
    submit!(Command::PopMatrix {})
}
