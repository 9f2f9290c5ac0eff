//! The presented frame: a copy of the colour buffer as it was where the frame was presented
//! (glutSwapBuffers) in the stream of queued primitives. The copy is queued like a clear, into
//! every band, and each band copies its rows when it is drawn, on whichever thread draws it; so
//! presenting a frame does not wait for it to be drawn, and the next frame is queued while the
//! drawer finishes this one, as a GPU driver lets a program run ahead of the display.

/// A frame's colour, rows bottom first (as the framebuffer keeps them), written band by band.
pub struct PresentedFrame {
    color: Vec<[u8; 4]>,
    /// `color`'s buffer, written through by the bands (a Vec's buffer stays put when the Vec
    /// moves, and this one is never resized).
    pixels: *mut [u8; 4],
    width: usize,
    height: usize,
}

// SAFETY: the pixels are written through `copy_rows` only, each band's rows by the one thread
// drawing that band, and read (`color`, through `&mut self`) only once no queued copy holds the
// frame any more.
unsafe impl Send for PresentedFrame {}
unsafe impl Sync for PresentedFrame {}

impl PresentedFrame {
    pub fn try_new(width: usize, height: usize) -> Result<Self, super::OutOfMemory> {
        let mut color = super::try_filled(width.saturating_mul(height), [0; 4])?;
        let pixels = color.as_mut_ptr();
        Ok(PresentedFrame { color, pixels, width, height })
    }

    pub fn size(&self) -> (usize, usize) {
        (self.width, self.height)
    }

    /// Copies `rows` (whole framebuffer rows from `first_row` on) into the frame.
    ///
    /// # Safety
    /// No other thread reads or writes these rows meanwhile: the caller draws the band they
    /// belong to.
    pub(crate) unsafe fn copy_rows(&self, first_row: usize, rows: &[[u8; 4]]) {
        let start = first_row * self.width;
        if start + rows.len() <= self.color.len() {
            // SAFETY: inside the buffer (checked), and these rows are the caller's alone.
            unsafe { std::ptr::copy_nonoverlapping(rows.as_ptr(), self.pixels.add(start), rows.len()) };
        }
    }

    /// The frame's pixels, rows bottom first.
    pub fn color(&mut self) -> &[[u8; 4]] {
        &self.color
    }
}
