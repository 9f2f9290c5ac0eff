//! Buffers whose size a program chooses (a window's pixels, an accumulation buffer, a texture)
//! are allocated fallibly: a request the machine cannot meet becomes GL_OUT_OF_MEMORY or a
//! refused window, where an infallible allocation would abort the program.

use std::fmt;

/// The memory for a buffer of `bytes` could not be had.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutOfMemory {
    pub bytes: usize,
}

impl fmt::Display for OutOfMemory {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "cannot allocate {} MiB", self.bytes.div_ceil(1 << 20))
    }
}

/// `len` copies of `value`, or [`OutOfMemory`] when the memory cannot be allocated.
pub fn try_filled<T: Clone>(len: usize, value: T) -> Result<Vec<T>, OutOfMemory> {
    let mut buffer = Vec::new();
    buffer.try_reserve_exact(len).map_err(|_| OutOfMemory { bytes: len.saturating_mul(std::mem::size_of::<T>()) })?;
    buffer.resize(len, value);
    Ok(buffer)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_request_beyond_the_address_space_is_refused() {
        let err = try_filled(usize::MAX / 8, [0u8; 4]).unwrap_err();
        assert_eq!(err.bytes, usize::MAX / 8 * 4);
        assert_eq!(try_filled(3, 7u32).unwrap(), vec![7, 7, 7]);
    }
}
