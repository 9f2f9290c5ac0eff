//! The matrices the matrix calls read from the program (glLoadMatrix, glMultMatrix and their
//! transpose forms).

use crate::context::matrix::from_column_major;
use glam::Mat4;

/// Reads a column-major 4x4 matrix of floats or doubles; a null pointer reads nothing.
pub(super) unsafe fn read_matrix<T: Copy + Into<f64>>(m: *const T) -> Option<Mat4> {
    (!m.is_null()).then(|| from_column_major(&std::ptr::read_unaligned(m as *const [T; 16])))
}

#[cfg(test)]
mod tests {
    use super::super::*;
    use crate::abi::dispatch::make_current;
    use crate::context::Context;

    /// A matrix with no symmetry, so that a transpose shows, in the order C gives it.
    const M: [f32; 16] = [1.0, 2.0, 3.0, 0.5, -1.0, 0.25, 4.0, 0.0, 0.5, -2.0, 1.5, 0.75, 3.0, -4.0, 2.5, 1.0];
    const N: [f32; 16] = [0.5, 0.0, 1.0, 0.0, 1.0, 2.0, 0.0, 0.0, 0.0, 0.25, 1.0, 0.0, -1.0, 1.0, 0.5, 1.0];

    fn transposed(m: [f32; 16]) -> [f32; 16] {
        std::array::from_fn(|i| m[(i % 4) * 4 + i / 4])
    }

    /// The modelview and projection matrices after `calls` on a fresh context, as
    /// glGetFloatv gives them, and the GL error.
    fn matrices_after(calls: impl Fn()) -> ([f32; 16], [f32; 16], GLenum) {
        make_current(Some(Context::new(4, 4)));
        calls();
        let (mut modelview, mut projection) = ([0.0f32; 16], [0.0f32; 16]);
        // SAFETY: room for 16 floats each.
        unsafe {
            glGetFloatv(GL_MODELVIEW_MATRIX, modelview.as_mut_ptr());
            glGetFloatv(GL_PROJECTION_MATRIX, projection.as_mut_ptr());
        }
        let error = glGetError();
        make_current(None);
        (modelview, projection, error)
    }

    /// Loads M (by `load`) on the modelview and N on the projection, then multiplies each by
    /// the other (by `mult`): every transpose form the calls have, f and d.
    fn load_and_mult(load_f: unsafe extern "C" fn(*const GLfloat), load_d: unsafe extern "C" fn(*const GLdouble), mult_f: unsafe extern "C" fn(*const GLfloat), mult_d: unsafe extern "C" fn(*const GLdouble), order: fn([f32; 16]) -> [f32; 16]) {
        let (m, n) = (order(M), order(N));
        // SAFETY: 16 values each.
        unsafe {
            glMatrixMode(GL_MODELVIEW);
            load_f(m.as_ptr());
            mult_d(n.map(f64::from).as_ptr());
            glMatrixMode(GL_PROJECTION);
            load_d(n.map(f64::from).as_ptr());
            mult_f(m.as_ptr());
        }
    }

    fn plain() {
        load_and_mult(glLoadMatrixf, glLoadMatrixd, glMultMatrixf, glMultMatrixd, transposed);
    }

    fn transpose_forms() {
        load_and_mult(glLoadTransposeMatrixf, glLoadTransposeMatrixd, glMultTransposeMatrixf, glMultTransposeMatrixd, |m| m);
    }

    #[test]
    fn the_transpose_calls_are_load_and_mult_of_the_transpose() {
        let expected = matrices_after(plain);
        assert_eq!(expected.2, GL_NO_ERROR);
        assert_ne!(expected.0, transposed(M), "the multiplication changed the loaded matrix");
        assert_eq!(matrices_after(transpose_forms), expected, "called");
        let arb_names = || load_and_mult(glLoadTransposeMatrixfARB, glLoadTransposeMatrixdARB, glMultTransposeMatrixfARB, glMultTransposeMatrixdARB, |m| m);
        assert_eq!(matrices_after(arb_names), expected, "the ARB names");
        let listed = || {
            glNewList(1, GL_COMPILE);
            transpose_forms();
            glEndList();
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glCallList(1);
        };
        assert_eq!(matrices_after(listed), expected, "compiled into a list, then called");
    }

    #[test]
    fn the_transposed_queries_give_the_rows() {
        let rows = |pname: GLenum| {
            let mut m = [0.0f32; 16];
            // SAFETY: room for 16 floats.
            unsafe { glGetFloatv(pname, m.as_mut_ptr()) };
            m
        };
        make_current(Some(Context::new(4, 4)));
        // SAFETY: 16 floats.
        unsafe { glLoadMatrixf(M.as_ptr()) };
        assert_eq!(rows(GL_TRANSPOSE_MODELVIEW_MATRIX), transposed(M));
        glMatrixMode(GL_PROJECTION);
        // SAFETY: 16 floats.
        unsafe { glLoadTransposeMatrixf(N.as_ptr()) };
        assert_eq!(rows(GL_PROJECTION_MATRIX), transposed(N));
        assert_eq!(rows(GL_TRANSPOSE_PROJECTION_MATRIX), N);
        assert_eq!(glGetError(), GL_NO_ERROR);
        make_current(None);
    }

    #[test]
    fn a_null_matrix_changes_nothing() {
        let untouched = matrices_after(|| {});
        let with_null = matrices_after(|| unsafe {
            glLoadTransposeMatrixf(std::ptr::null());
            glMultTransposeMatrixd(std::ptr::null());
        });
        assert_eq!(with_null, untouched);
    }
}
