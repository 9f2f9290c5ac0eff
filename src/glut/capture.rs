//! Frame capture: the presented frame, queued by glint's backend (see `raster/presented.rs`) or
//! read back through the GL in use (a reference GL), written to the output file (GLINT_OUT, or
//! PROGRAM.png in the working directory).

use super::gl_api::gl;
use crate::gl::enums::*;
use crate::image::RgbaImage;
use std::path::PathBuf;

/// A captured frame as GL reads it, rows bottom first. It is turned the way image files store
/// it (top row first) only when it is written: every glutSwapBuffers captures a frame, and
/// most are never written.
pub struct Frame(RgbaImage);

impl Frame {
    /// A frame of RGBA bytes, rows bottom first.
    pub fn from_rgba(width: usize, height: usize, rgba: Vec<u8>) -> Result<Frame, String> {
        RgbaImage::from_rgba(width as u32, height as u32, rgba).map(Frame)
    }

    /// The frame, rows top first.
    pub fn to_image(&self) -> RgbaImage {
        self.0.flipped_vertically()
    }
}

pub struct Capture {
    /// Frames to present before writing and exiting (GLINT_FRAMES, default 1).
    pub frames_wanted: u32,
    pub frames_done: u32,
    /// The frame last presented, when it was read back (a reference GL's).
    pub last_presented: Option<Frame>,
    /// Whether the backend holds the frame last presented (glint's, queued).
    pub presented_by_backend: bool,
    pub written: bool,
}

impl Capture {
    pub const fn new() -> Self {
        Capture { frames_wanted: 1, frames_done: 0, last_presented: None, presented_by_backend: false, written: false }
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
    let mut rgba = reuse.map(|frame| frame.0.into_bytes()).unwrap_or_default();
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
    RgbaImage::from_rgba(width as u32, height as u32, rgba).map(Frame)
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
    frame.to_image().save(path)
}
