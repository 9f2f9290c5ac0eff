//! The matrices the matrix calls read from the program (glLoadMatrix, glMultMatrix and their
//! transpose forms).

use crate::context::matrix::from_column_major;
use glam::Mat4;

/// Reads a column-major 4x4 matrix of floats or doubles; a null pointer reads nothing.
pub(super) unsafe fn read_matrix<T: Copy + Into<f64>>(m: *const T) -> Option<Mat4> {
    (!m.is_null()).then(|| from_column_major(&std::ptr::read_unaligned(m as *const [T; 16])))
}
