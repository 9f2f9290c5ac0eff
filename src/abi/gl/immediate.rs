//! glBegin/glEnd and the per-vertex calls, in every type and vector variant GL 1.x has.
//! Each entry point is one line over a generic helper; they stay plain items so that cbindgen
//! sees every one of them.
//!
//! Integer colours and normals are normalised as GL says (unsigned: x / max; signed:
//! (2x + 1) / (2^b - 1)), with Mesa's float expressions so values match it bit for bit.
//! Positions and texture coordinates convert by value.

use crate::gl::types::*;
use super::submit;
use crate::abi::dispatch::try_with_context;
use crate::gl::convert::{ByValue, Normalized};
use crate::context::command::Command;
use glam::{Vec3, Vec4};

/// Reads `N` values from a C array; a null pointer reads nothing (the call is ignored).
#[inline]
unsafe fn read<T: Copy, const N: usize>(v: *const T) -> Option<[T; N]> {
    if v.is_null() { None } else { Some(std::ptr::read_unaligned(v as *const [T; N])) }
}

/// Fills the coordinates a call gives into `default` (GL: missing y and z are 0, w is 1).
#[inline]
fn padded<T: ByValue, const N: usize>(a: [T; N], default: Vec4) -> Vec4 {
    let mut v = default.to_array();
    for (slot, x) in v.iter_mut().zip(a) {
        *slot = x.value();
    }
    Vec4::from_array(v)
}

/// The way of a per-vertex call that its fast path does not take (a list being compiled, a
/// full batch, no batch, no context, a call in flight): out of line, so that the fast path
/// saves no registers for it.
#[cold]
#[inline(never)]
fn submit_slowly(command: Command) {
    submit!(command)
}

#[inline(always)]
fn vertex<T: ByValue, const N: usize>(a: [T; N]) {
    let position = padded(a, Vec4::new(0.0, 0.0, 0.0, 1.0));
    if !try_with_context(|c| c.try_vertex(position)) {
        submit_slowly(Command::Vertex { position })
    }
}
#[inline]
unsafe fn vertex_v<T: ByValue, const N: usize>(v: *const T) {
    if let Some(a) = read::<T, N>(v) { vertex(a) }
}
#[inline]
fn texcoord<T: ByValue, const N: usize>(a: [T; N]) {
    submit!(Command::TexCoord { coords: padded(a, Vec4::new(0.0, 0.0, 0.0, 1.0)) })
}
#[inline]
unsafe fn texcoord_v<T: ByValue, const N: usize>(v: *const T) {
    if let Some(a) = read::<T, N>(v) { texcoord(a) }
}
#[inline]
fn color<T: Normalized, const N: usize>(a: [T; N]) {
    let mut rgba = [1.0f32; 4];
    for (slot, x) in rgba.iter_mut().zip(a) {
        *slot = x.normalized();
    }
    submit!(Command::Color { rgba: Vec4::from_array(rgba) })
}
#[inline]
unsafe fn color_v<T: Normalized, const N: usize>(v: *const T) {
    if let Some(a) = read::<T, N>(v) { color(a) }
}
#[inline(always)]
fn normal<T: Normalized>(a: [T; 3]) {
    let normal = Vec3::new(a[0].normalized(), a[1].normalized(), a[2].normalized());
    if !try_with_context(|c| c.try_normal(normal)) {
        submit_slowly(Command::Normal { normal })
    }
}
#[inline]
unsafe fn normal_v<T: Normalized>(v: *const T) {
    if let Some(a) = read::<T, 3>(v) { normal(a) }
}
#[inline]
fn rect<T: ByValue>(a: [T; 4]) {
    submit!(Command::Rect { x1: a[0].value(), y1: a[1].value(), x2: a[2].value(), y2: a[3].value() })
}
#[inline]
unsafe fn rect_v<T: ByValue>(v1: *const T, v2: *const T) {
    if let (Some(a), Some(b)) = (read::<T, 2>(v1), read::<T, 2>(v2)) { rect([a[0], a[1], b[0], b[1]]) }
}

#[no_mangle]
pub extern "C" fn glBegin(mode: GLenum) {
    submit!(Command::Begin { mode })
}

#[no_mangle]
pub extern "C" fn glEnd() {
    submit!(Command::End {})
}

#[no_mangle] pub extern "C" fn glVertex2s(x: GLshort, y: GLshort) { vertex([x, y]) }
#[no_mangle] pub unsafe extern "C" fn glVertex2sv(v: *const GLshort) { vertex_v::<GLshort, 2>(v) }
#[no_mangle] pub extern "C" fn glVertex2i(x: GLint, y: GLint) { vertex([x, y]) }
#[no_mangle] pub unsafe extern "C" fn glVertex2iv(v: *const GLint) { vertex_v::<GLint, 2>(v) }
#[no_mangle] pub extern "C" fn glVertex2f(x: GLfloat, y: GLfloat) { vertex([x, y]) }
#[no_mangle] pub unsafe extern "C" fn glVertex2fv(v: *const GLfloat) { vertex_v::<GLfloat, 2>(v) }
#[no_mangle] pub extern "C" fn glVertex2d(x: GLdouble, y: GLdouble) { vertex([x, y]) }
#[no_mangle] pub unsafe extern "C" fn glVertex2dv(v: *const GLdouble) { vertex_v::<GLdouble, 2>(v) }
#[no_mangle] pub extern "C" fn glVertex3s(x: GLshort, y: GLshort, z: GLshort) { vertex([x, y, z]) }
#[no_mangle] pub unsafe extern "C" fn glVertex3sv(v: *const GLshort) { vertex_v::<GLshort, 3>(v) }
#[no_mangle] pub extern "C" fn glVertex3i(x: GLint, y: GLint, z: GLint) { vertex([x, y, z]) }
#[no_mangle] pub unsafe extern "C" fn glVertex3iv(v: *const GLint) { vertex_v::<GLint, 3>(v) }
#[no_mangle] pub extern "C" fn glVertex3f(x: GLfloat, y: GLfloat, z: GLfloat) { vertex([x, y, z]) }
#[no_mangle] pub unsafe extern "C" fn glVertex3fv(v: *const GLfloat) { vertex_v::<GLfloat, 3>(v) }
#[no_mangle] pub extern "C" fn glVertex3d(x: GLdouble, y: GLdouble, z: GLdouble) { vertex([x, y, z]) }
#[no_mangle] pub unsafe extern "C" fn glVertex3dv(v: *const GLdouble) { vertex_v::<GLdouble, 3>(v) }
#[no_mangle] pub extern "C" fn glVertex4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) { vertex([x, y, z, w]) }
#[no_mangle] pub unsafe extern "C" fn glVertex4sv(v: *const GLshort) { vertex_v::<GLshort, 4>(v) }
#[no_mangle] pub extern "C" fn glVertex4i(x: GLint, y: GLint, z: GLint, w: GLint) { vertex([x, y, z, w]) }
#[no_mangle] pub unsafe extern "C" fn glVertex4iv(v: *const GLint) { vertex_v::<GLint, 4>(v) }
#[no_mangle] pub extern "C" fn glVertex4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) { vertex([x, y, z, w]) }
#[no_mangle] pub unsafe extern "C" fn glVertex4fv(v: *const GLfloat) { vertex_v::<GLfloat, 4>(v) }
#[no_mangle] pub extern "C" fn glVertex4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) { vertex([x, y, z, w]) }
#[no_mangle] pub unsafe extern "C" fn glVertex4dv(v: *const GLdouble) { vertex_v::<GLdouble, 4>(v) }
#[no_mangle] pub extern "C" fn glColor3b(red: GLbyte, green: GLbyte, blue: GLbyte) { color([red, green, blue]) }
#[no_mangle] pub unsafe extern "C" fn glColor3bv(v: *const GLbyte) { color_v::<GLbyte, 3>(v) }
#[no_mangle] pub extern "C" fn glColor3s(red: GLshort, green: GLshort, blue: GLshort) { color([red, green, blue]) }
#[no_mangle] pub unsafe extern "C" fn glColor3sv(v: *const GLshort) { color_v::<GLshort, 3>(v) }
#[no_mangle] pub extern "C" fn glColor3i(red: GLint, green: GLint, blue: GLint) { color([red, green, blue]) }
#[no_mangle] pub unsafe extern "C" fn glColor3iv(v: *const GLint) { color_v::<GLint, 3>(v) }
#[no_mangle] pub extern "C" fn glColor3f(red: GLfloat, green: GLfloat, blue: GLfloat) { color([red, green, blue]) }
#[no_mangle] pub unsafe extern "C" fn glColor3fv(v: *const GLfloat) { color_v::<GLfloat, 3>(v) }
#[no_mangle] pub extern "C" fn glColor3d(red: GLdouble, green: GLdouble, blue: GLdouble) { color([red, green, blue]) }
#[no_mangle] pub unsafe extern "C" fn glColor3dv(v: *const GLdouble) { color_v::<GLdouble, 3>(v) }
#[no_mangle] pub extern "C" fn glColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte) { color([red, green, blue]) }
#[no_mangle] pub unsafe extern "C" fn glColor3ubv(v: *const GLubyte) { color_v::<GLubyte, 3>(v) }
#[no_mangle] pub extern "C" fn glColor3us(red: GLushort, green: GLushort, blue: GLushort) { color([red, green, blue]) }
#[no_mangle] pub unsafe extern "C" fn glColor3usv(v: *const GLushort) { color_v::<GLushort, 3>(v) }
#[no_mangle] pub extern "C" fn glColor3ui(red: GLuint, green: GLuint, blue: GLuint) { color([red, green, blue]) }
#[no_mangle] pub unsafe extern "C" fn glColor3uiv(v: *const GLuint) { color_v::<GLuint, 3>(v) }
#[no_mangle] pub extern "C" fn glColor4b(red: GLbyte, green: GLbyte, blue: GLbyte, alpha: GLbyte) { color([red, green, blue, alpha]) }
#[no_mangle] pub unsafe extern "C" fn glColor4bv(v: *const GLbyte) { color_v::<GLbyte, 4>(v) }
#[no_mangle] pub extern "C" fn glColor4s(red: GLshort, green: GLshort, blue: GLshort, alpha: GLshort) { color([red, green, blue, alpha]) }
#[no_mangle] pub unsafe extern "C" fn glColor4sv(v: *const GLshort) { color_v::<GLshort, 4>(v) }
#[no_mangle] pub extern "C" fn glColor4i(red: GLint, green: GLint, blue: GLint, alpha: GLint) { color([red, green, blue, alpha]) }
#[no_mangle] pub unsafe extern "C" fn glColor4iv(v: *const GLint) { color_v::<GLint, 4>(v) }
#[no_mangle] pub extern "C" fn glColor4f(red: GLfloat, green: GLfloat, blue: GLfloat, alpha: GLfloat) { color([red, green, blue, alpha]) }
#[no_mangle] pub unsafe extern "C" fn glColor4fv(v: *const GLfloat) { color_v::<GLfloat, 4>(v) }
#[no_mangle] pub extern "C" fn glColor4d(red: GLdouble, green: GLdouble, blue: GLdouble, alpha: GLdouble) { color([red, green, blue, alpha]) }
#[no_mangle] pub unsafe extern "C" fn glColor4dv(v: *const GLdouble) { color_v::<GLdouble, 4>(v) }
#[no_mangle] pub extern "C" fn glColor4ub(red: GLubyte, green: GLubyte, blue: GLubyte, alpha: GLubyte) { color([red, green, blue, alpha]) }
#[no_mangle] pub unsafe extern "C" fn glColor4ubv(v: *const GLubyte) { color_v::<GLubyte, 4>(v) }
#[no_mangle] pub extern "C" fn glColor4us(red: GLushort, green: GLushort, blue: GLushort, alpha: GLushort) { color([red, green, blue, alpha]) }
#[no_mangle] pub unsafe extern "C" fn glColor4usv(v: *const GLushort) { color_v::<GLushort, 4>(v) }
#[no_mangle] pub extern "C" fn glColor4ui(red: GLuint, green: GLuint, blue: GLuint, alpha: GLuint) { color([red, green, blue, alpha]) }
#[no_mangle] pub unsafe extern "C" fn glColor4uiv(v: *const GLuint) { color_v::<GLuint, 4>(v) }
#[no_mangle] pub extern "C" fn glNormal3b(nx: GLbyte, ny: GLbyte, nz: GLbyte) { normal([nx, ny, nz]) }
#[no_mangle] pub unsafe extern "C" fn glNormal3bv(v: *const GLbyte) { normal_v::<GLbyte>(v) }
#[no_mangle] pub extern "C" fn glNormal3s(nx: GLshort, ny: GLshort, nz: GLshort) { normal([nx, ny, nz]) }
#[no_mangle] pub unsafe extern "C" fn glNormal3sv(v: *const GLshort) { normal_v::<GLshort>(v) }
#[no_mangle] pub extern "C" fn glNormal3i(nx: GLint, ny: GLint, nz: GLint) { normal([nx, ny, nz]) }
#[no_mangle] pub unsafe extern "C" fn glNormal3iv(v: *const GLint) { normal_v::<GLint>(v) }
#[no_mangle] pub extern "C" fn glNormal3f(nx: GLfloat, ny: GLfloat, nz: GLfloat) { normal([nx, ny, nz]) }
#[no_mangle] pub unsafe extern "C" fn glNormal3fv(v: *const GLfloat) { normal_v::<GLfloat>(v) }
#[no_mangle] pub extern "C" fn glNormal3d(nx: GLdouble, ny: GLdouble, nz: GLdouble) { normal([nx, ny, nz]) }
#[no_mangle] pub unsafe extern "C" fn glNormal3dv(v: *const GLdouble) { normal_v::<GLdouble>(v) }
#[no_mangle] pub extern "C" fn glTexCoord1s(s: GLshort) { texcoord([s]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord1sv(v: *const GLshort) { texcoord_v::<GLshort, 1>(v) }
#[no_mangle] pub extern "C" fn glTexCoord1i(s: GLint) { texcoord([s]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord1iv(v: *const GLint) { texcoord_v::<GLint, 1>(v) }
#[no_mangle] pub extern "C" fn glTexCoord1f(s: GLfloat) { texcoord([s]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord1fv(v: *const GLfloat) { texcoord_v::<GLfloat, 1>(v) }
#[no_mangle] pub extern "C" fn glTexCoord1d(s: GLdouble) { texcoord([s]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord1dv(v: *const GLdouble) { texcoord_v::<GLdouble, 1>(v) }
#[no_mangle] pub extern "C" fn glTexCoord2s(s: GLshort, t: GLshort) { texcoord([s, t]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord2sv(v: *const GLshort) { texcoord_v::<GLshort, 2>(v) }
#[no_mangle] pub extern "C" fn glTexCoord2i(s: GLint, t: GLint) { texcoord([s, t]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord2iv(v: *const GLint) { texcoord_v::<GLint, 2>(v) }
#[no_mangle] pub extern "C" fn glTexCoord2f(s: GLfloat, t: GLfloat) { texcoord([s, t]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord2fv(v: *const GLfloat) { texcoord_v::<GLfloat, 2>(v) }
#[no_mangle] pub extern "C" fn glTexCoord2d(s: GLdouble, t: GLdouble) { texcoord([s, t]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord2dv(v: *const GLdouble) { texcoord_v::<GLdouble, 2>(v) }
#[no_mangle] pub extern "C" fn glTexCoord3s(s: GLshort, t: GLshort, r: GLshort) { texcoord([s, t, r]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord3sv(v: *const GLshort) { texcoord_v::<GLshort, 3>(v) }
#[no_mangle] pub extern "C" fn glTexCoord3i(s: GLint, t: GLint, r: GLint) { texcoord([s, t, r]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord3iv(v: *const GLint) { texcoord_v::<GLint, 3>(v) }
#[no_mangle] pub extern "C" fn glTexCoord3f(s: GLfloat, t: GLfloat, r: GLfloat) { texcoord([s, t, r]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord3fv(v: *const GLfloat) { texcoord_v::<GLfloat, 3>(v) }
#[no_mangle] pub extern "C" fn glTexCoord3d(s: GLdouble, t: GLdouble, r: GLdouble) { texcoord([s, t, r]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord3dv(v: *const GLdouble) { texcoord_v::<GLdouble, 3>(v) }
#[no_mangle] pub extern "C" fn glTexCoord4s(s: GLshort, t: GLshort, r: GLshort, q: GLshort) { texcoord([s, t, r, q]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord4sv(v: *const GLshort) { texcoord_v::<GLshort, 4>(v) }
#[no_mangle] pub extern "C" fn glTexCoord4i(s: GLint, t: GLint, r: GLint, q: GLint) { texcoord([s, t, r, q]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord4iv(v: *const GLint) { texcoord_v::<GLint, 4>(v) }
#[no_mangle] pub extern "C" fn glTexCoord4f(s: GLfloat, t: GLfloat, r: GLfloat, q: GLfloat) { texcoord([s, t, r, q]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord4fv(v: *const GLfloat) { texcoord_v::<GLfloat, 4>(v) }
#[no_mangle] pub extern "C" fn glTexCoord4d(s: GLdouble, t: GLdouble, r: GLdouble, q: GLdouble) { texcoord([s, t, r, q]) }
#[no_mangle] pub unsafe extern "C" fn glTexCoord4dv(v: *const GLdouble) { texcoord_v::<GLdouble, 4>(v) }
#[no_mangle] pub extern "C" fn glRects(x1: GLshort, y1: GLshort, x2: GLshort, y2: GLshort) { rect([x1, y1, x2, y2]) }
#[no_mangle] pub unsafe extern "C" fn glRectsv(v1: *const GLshort, v2: *const GLshort) { rect_v(v1, v2) }
#[no_mangle] pub extern "C" fn glRecti(x1: GLint, y1: GLint, x2: GLint, y2: GLint) { rect([x1, y1, x2, y2]) }
#[no_mangle] pub unsafe extern "C" fn glRectiv(v1: *const GLint, v2: *const GLint) { rect_v(v1, v2) }
#[no_mangle] pub extern "C" fn glRectf(x1: GLfloat, y1: GLfloat, x2: GLfloat, y2: GLfloat) { rect([x1, y1, x2, y2]) }
#[no_mangle] pub unsafe extern "C" fn glRectfv(v1: *const GLfloat, v2: *const GLfloat) { rect_v(v1, v2) }
#[no_mangle] pub extern "C" fn glRectd(x1: GLdouble, y1: GLdouble, x2: GLdouble, y2: GLdouble) { rect([x1, y1, x2, y2]) }
#[no_mangle] pub unsafe extern "C" fn glRectdv(v1: *const GLdouble, v2: *const GLdouble) { rect_v(v1, v2) }

#[cfg(test)]
mod tests {
    use super::super::*;
    use crate::gl::types::*;
    use crate::context::command::Command;
    use glam::{Vec3, Vec4};
    use crate::abi::dispatch::{make_current, with_context};
    use crate::gl::enums::*;
    use crate::context::Context;

    const SIZE: usize = 24;

    /// How a test feeds the vertices: through the entry points (their fast path), or as
    /// commands submitted to the context (the path the fast one stands in for).
    #[derive(Clone, Copy, Debug)]
    enum Calls {
        EntryPoints,
        Submitted,
    }

    fn normal(calls: Calls, n: [f32; 3]) {
        match calls {
            Calls::EntryPoints => glNormal3f(n[0], n[1], n[2]),
            Calls::Submitted => with_context(|c| c.submit(Command::Normal { normal: Vec3::from_array(n) })),
        }
    }

    fn vertex(calls: Calls, p: [f32; 3]) {
        match calls {
            Calls::EntryPoints => glVertex3f(p[0], p[1], p[2]),
            Calls::Submitted => with_context(|c| c.submit(Command::Vertex { position: Vec4::new(p[0], p[1], p[2], 1.0) })),
        }
    }

    /// A lit strip of 150 vertices (more than a batch first holds), a vertex outside
    /// glBegin/glEnd (ignored) and a normal set there (it lights the next batch).
    fn lit_strip(calls: Calls) {
        glBegin(GL_TRIANGLE_STRIP);
        for i in 0..150 {
            let t = i as f32 / 149.0;
            normal(calls, [t - 0.5, 0.3, 1.0 - t]);
            vertex(calls, [2.0 * t - 1.0, if i % 2 == 0 { -0.6 } else { 0.1 }, 0.0]);
        }
        glEnd();
        vertex(calls, [0.0, 0.0, 0.0]);
        normal(calls, [0.0, -1.0, 0.3]);
        glBegin(GL_TRIANGLES);
        for p in [[-0.9, 0.3, 0.0], [0.9, 0.3, 0.0], [0.0, 0.95, 0.0]] {
            vertex(calls, p);
        }
        glEnd();
    }

    /// The frame `draw` makes on a fresh lit context, and the GL error after it.
    fn frame(draw: impl Fn()) -> (Vec<u8>, GLenum) {
        make_current(Some(Context::new(SIZE, SIZE)));
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        draw();
        let error = glGetError();
        let mut rgba = vec![0u8; SIZE * SIZE * 4];
        // SAFETY: room for SIZE x SIZE RGBA bytes.
        unsafe { glReadPixels(0, 0, SIZE as GLsizei, SIZE as GLsizei, GL_RGBA, GL_UNSIGNED_BYTE, rgba.as_mut_ptr().cast()) };
        make_current(None);
        (rgba, error)
    }

    #[test]
    fn fast_per_vertex_calls_draw_and_record_as_submitted_commands() {
        let submitted = frame(|| lit_strip(Calls::Submitted));
        assert_eq!(submitted.1, GL_NO_ERROR);
        let lit = submitted.0.chunks(4).filter(|p| p[..3] != [0, 0, 0]).count();
        assert!(lit > SIZE * SIZE / 4, "only {lit} pixels drawn");
        assert!(frame(|| lit_strip(Calls::EntryPoints)) == submitted, "immediate");
        let listed = |mode: GLenum, call: bool| {
            frame(|| {
                glNewList(1, mode);
                lit_strip(Calls::EntryPoints);
                glEndList();
                if call {
                    glCallList(1);
                }
            })
        };
        let blank = (vec![0u8; SIZE * SIZE * 4], GL_NO_ERROR);
        assert!(listed(GL_COMPILE, false) == blank, "compiled, not drawn");
        assert!(listed(GL_COMPILE, true) == submitted, "compiled, then called");
        assert!(listed(GL_COMPILE_AND_EXECUTE, false) == submitted, "compiled and executed");
    }
}
