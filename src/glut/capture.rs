//! Frame capture: reading the presented frame back through the GL in use and writing it to the
//! output file (GLINT_OUT, or PROGRAM.png in the working directory).

use super::gl_api::gl;
use crate::abi::enums::*;
use crate::image::RgbaImage;
use std::path::PathBuf;

/// A captured frame, rows top first (as image files store them).
pub type Frame = RgbaImage;

pub struct Capture {
    /// Frames to present before writing and exiting (GLINT_FRAMES, default 1).
    pub frames_wanted: u32,
    pub frames_done: u32,
    pub last_presented: Option<Frame>,
    pub written: bool,
}

impl Capture {
    pub const fn new() -> Self {
        Capture { frames_wanted: 1, frames_done: 0, last_presented: None, written: false }
    }
}

/// GLINT_FRAMES, when set to a positive number.
pub fn frames_from_env() -> u32 {
    std::env::var("GLINT_FRAMES").ok().and_then(|v| v.trim().parse().ok()).filter(|&n| n > 0).unwrap_or(1)
}

/// Reads the current GL's colour buffer (`width` x `height` from the origin) with the pack
/// state reset to GL's defaults and restored afterwards, whatever the program set. The pixels
/// go into `reuse`'s storage when there is one: every glutSwapBuffers captures a frame, and
/// allocating and zeroing a new one each time cost more than reading it.
pub fn read_frame(width: usize, height: usize, reuse: Option<Frame>) -> Result<Frame, String> {
    let gl = gl()?;
    let row = width * 4;
    let mut rgba = reuse.map(Frame::into_bytes).unwrap_or_default();
    // glReadPixels writes every byte (the pack alignment of 4 divides any RGBA8 row).
    rgba.resize(row * height, 0);
    let pack = [GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST];
    let mut saved = [0i32; 6];
    // SAFETY: valid pointers to buffers of the sizes GL writes.
    unsafe {
        for (name, slot) in pack.iter().zip(saved.iter_mut()) {
            (gl.get_integerv)(*name, slot);
        }
        for name in pack {
            (gl.pixel_storei)(name, if name == GL_PACK_ALIGNMENT { 4 } else { 0 });
        }
        (gl.read_pixels)(0, 0, width as i32, height as i32, GL_RGBA, GL_UNSIGNED_BYTE, rgba.as_mut_ptr().cast());
        for (name, value) in pack.iter().zip(saved) {
            (gl.pixel_storei)(*name, value);
        }
    }
    flip_rows(&mut rgba, row);
    RgbaImage::from_rgba(width as u32, height as u32, rgba)
}

/// Reverses the order of the `row`-byte rows of `pixels` in place: GL reads the bottom row
/// first, image files store the top row first.
fn flip_rows(pixels: &mut [u8], row: usize) {
    if row == 0 {
        return;
    }
    let rows = pixels.len() / row;
    let (top, rest) = pixels.split_at_mut(rows / 2 * row);
    // With an odd number of rows the middle one stays where it is.
    let bottom = &mut rest[rows % 2 * row..];
    for (a, b) in top.chunks_exact_mut(row).zip(bottom.chunks_exact_mut(row).rev()) {
        a.swap_with_slice(b);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flipping_reverses_whole_rows_and_keeps_a_middle_one() {
        let mut odd = [1, 1, 2, 2, 3, 3];
        flip_rows(&mut odd, 2);
        assert_eq!(odd, [3, 3, 2, 2, 1, 1]);
        let mut even = [1, 2, 3, 4];
        flip_rows(&mut even, 1);
        assert_eq!(even, [4, 3, 2, 1]);
        flip_rows(&mut [], 0);
    }
}

/// Where the frame goes: GLINT_OUT, or PROGRAM.png in the working directory (and then one line
/// on stderr says so).
pub fn output_path(program_name: &str) -> (PathBuf, bool) {
    match std::env::var_os("GLINT_OUT").filter(|v| !v.is_empty()) {
        Some(p) => (PathBuf::from(p), false),
        None => (PathBuf::from(format!("{}.png", if program_name.is_empty() { "glint" } else { program_name })), true),
    }
}

/// Writes `frame` as PPM when the name ends in .ppm, PNG otherwise.
pub fn write_frame(frame: &Frame, path: &std::path::Path) -> Result<(), String> {
    frame.save(path)
}
