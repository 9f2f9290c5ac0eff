//! The conversions of the per-vertex calls (glVertex, glColor, glNormal, glTexCoord, glRect,
//! glRasterPos and the rest) from their C arguments, in every type and vector form GL 1.x has.
//!
//! Integer colours and normals are normalised as GL says (unsigned: x / max; signed:
//! (2x + 1) / (2^b - 1)), with Mesa's float expressions so values match it bit for bit.
//! Positions and texture coordinates convert by value.

use crate::gl::convert::{ByValue, Normalized};
use crate::gl::types::GLboolean;
use glam::{Vec3, Vec4};

/// Reads `N` values from a C array; a null pointer reads nothing (the call does nothing).
#[inline(always)]
pub(super) unsafe fn read<const N: usize, T: Copy>(v: *const T) -> Option<[T; N]> {
    if v.is_null() { None } else { Some(std::ptr::read_unaligned(v as *const [T; N])) }
}

/// Coordinates by value, the missing ones as GL fills them in: y and z 0, w 1.
#[inline(always)]
pub(super) fn xyzw<T: ByValue, const N: usize>(a: [T; N]) -> Vec4 {
    let mut v = [0.0, 0.0, 0.0, 1.0];
    for (slot, x) in v.iter_mut().zip(a) {
        *slot = x.value();
    }
    Vec4::from_array(v)
}

/// A colour, normalised; alpha 1 when the call gives three components.
#[inline(always)]
pub(super) fn rgba<T: Normalized, const N: usize>(a: [T; N]) -> Vec4 {
    let mut rgba = [1.0f32; 4];
    for (slot, x) in rgba.iter_mut().zip(a) {
        *slot = x.normalized();
    }
    Vec4::from_array(rgba)
}

/// A normal, normalised as a colour component is (not to unit length).
#[inline(always)]
pub(super) fn normal3<T: Normalized>(a: [T; 3]) -> Vec3 {
    Vec3::new(a[0].normalized(), a[1].normalized(), a[2].normalized())
}

/// Values by value, as floats.
#[inline(always)]
pub(super) fn values<T: ByValue, const N: usize>(a: [T; N]) -> [f32; N] {
    a.map(ByValue::value)
}

/// glRect's two corners as x1, y1, x2, y2.
#[inline(always)]
pub(super) fn corners<T: ByValue>(a: [T; 2], b: [T; 2]) -> [f32; 4] {
    values([a[0], a[1], b[0], b[1]])
}

/// A C GLboolean: any value but GL_FALSE is true.
pub(super) fn gl_bool(b: GLboolean) -> bool {
    b != 0
}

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
