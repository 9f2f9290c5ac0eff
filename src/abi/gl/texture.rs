//! The texture calls' arrays of names and priorities: read or written through the program's
//! pointers when the call is made.

use crate::gl::types::*;

/// The `n` values at `from`; none for a null pointer or a negative count (the context raises
/// GL_INVALID_VALUE for the count).
pub(super) unsafe fn read_n<T: Copy>(n: GLsizei, from: *const T) -> Vec<T> {
    if from.is_null() || n <= 0 {
        return Vec::new();
    }
    (0..n as usize).map(|i| from.add(i).read_unaligned()).collect()
}

/// Writes the generated `names` to `to` (nothing for a null pointer).
pub(super) unsafe fn write_names(names: Vec<GLuint>, to: *mut GLuint) {
    if to.is_null() {
        return;
    }
    for (i, name) in names.into_iter().enumerate() {
        to.add(i).write_unaligned(name);
    }
}
