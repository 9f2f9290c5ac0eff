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

/// Where a window system shows frames: each frame completed, per top-level window, as a
/// screen shows it (the window with its subwindows on top).
pub trait FrameSink: Send {
    fn show(&mut self, window: i32, picture: &RgbaImage);
}

/// What a window shows on the screen.
pub enum Presented {
    /// Nothing presented yet: a double-buffered window shows black (its front buffer was
    /// never drawn), a single-buffered one what it holds.
    Nothing,
    /// The frame last presented, read back through the GL in use (a reference GL's).
    ReadBack(Frame),
    /// The frame last presented is held by glint's context (queued, see `raster/presented.rs`).
    ByBackend,
}

/// Frames as a display shows them, and where they go.
pub struct Capture {
    /// Frames to present before writing and exiting (GLINT_FRAMES; a script's last frame;
    /// default 1).
    pub frames_wanted: u32,
    /// Whether the number of frames was asked for (GLINT_FRAMES), not defaulted.
    pub frames_asked: bool,
    /// Frames completed: every glutSwapBuffers (or single-buffered display) is one; the windows
    /// presenting within one step of the loop (a top window and its subwindows) make one.
    pub frames_done: u32,
    /// The windows that presented in the frame under way.
    pub presenting: Vec<i32>,
    /// GLINT_EVERY: write every Kth frame (to the numbered --out pattern).
    pub every: Option<u32>,
    /// The frame numbers already written (the last frame is not written twice).
    pub last_written: Option<u32>,
    pub written: bool,
    /// A frame could not be written: the process then ends with FRAME_NOT_WRITTEN.
    pub write_failed: bool,
}

/// The exit status of a run whose frame could not be written (sysexits' EX_IOERR), whatever
/// status the program itself ended with, so that a script never mistakes it for a good run.
pub const FRAME_NOT_WRITTEN: i32 = 74;

impl Capture {
    pub const fn new() -> Self {
        Capture { frames_wanted: 1, frames_asked: false, frames_done: 0, presenting: Vec::new(), every: None, last_written: None, written: false, write_failed: false }
    }
}

/// GLINT_FRAMES, when set to a positive number.
pub fn frames_from_env() -> Option<u32> {
    std::env::var("GLINT_FRAMES").ok().and_then(|v| v.trim().parse().ok()).filter(|&n| n > 0)
}

/// GLINT_EVERY, when set to a positive number.
pub fn every_from_env() -> Option<u32> {
    std::env::var("GLINT_EVERY").ok().and_then(|v| v.trim().parse().ok()).filter(|&n| n > 0)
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
    let bytes = row * height;
    rgba.try_reserve_exact(bytes.saturating_sub(rgba.len())).map_err(|_| format!("a {width} x {height} frame: {}", crate::raster::OutOfMemory { bytes }))?;
    rgba.resize(bytes, 0);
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

/// Where the frame of top-level window `window` goes: GLINT_OUT, or PROGRAM.png in the working
/// directory (and then one line on stderr says so). A `%d` (or `%03d`...) in the name is the
/// frame number; a `%w` the window's number; without `%w`, a window other than the first
/// (number 1) gets `-N` before the extension (PROGRAM-2.png).
pub fn output_path(program_name: &str, window: i32, frame: u32) -> (PathBuf, bool) {
    let (name, defaulted) = match std::env::var("GLINT_OUT").ok().filter(|v| !v.is_empty()) {
        Some(p) => (p, false),
        None => (format!("{}.png", if program_name.is_empty() { "glint" } else { program_name }), true),
    };
    (PathBuf::from(numbered_name(&name, window, frame)), defaulted)
}

/// The frame-number placeholder of an output name: where it is and its zero-padded width.
pub fn frame_placeholder(name: &str) -> Option<(std::ops::Range<usize>, usize)> {
    name.match_indices('%').find_map(|(at, _)| {
        let digits = name[at + 1..].bytes().take_while(u8::is_ascii_digit).count();
        let end = at + 1 + digits;
        (name.as_bytes().get(end) == Some(&b'd')).then(|| (at..end + 1, name[at + 1..end].parse().unwrap_or(0)))
    })
}

fn numbered_name(name: &str, window: i32, frame: u32) -> String {
    let mut name = match frame_placeholder(name) {
        Some((range, width)) => format!("{}{frame:0width$}{}", &name[..range.start], &name[range.end..]),
        None => name.to_string(),
    };
    if name.contains("%w") {
        return name.replace("%w", &window.to_string());
    }
    if window != 1 {
        let path = std::path::Path::new(&name);
        let stem_end = match (path.extension(), name.rfind('.')) {
            (Some(_), Some(dot)) => dot,
            _ => name.len(),
        };
        name.insert_str(stem_end, &format!("-{window}"));
    }
    name
}

/// Writes `image` (top row first) as PPM when the name ends in .ppm, PNG otherwise, opaque:
/// a screen shows the colours, not the framebuffer's alpha.
pub fn write_image(image: RgbaImage, path: &std::path::Path) -> Result<(), String> {
    opaque(image)?.save(path)
}

/// The one colour of a picture every pixel of which is the same (a program that drew nothing).
pub fn single_colour(image: &RgbaImage) -> Option<[u8; 3]> {
    let rgb = |x, y| {
        let [r, g, b, _] = image.pixel(x, y);
        [r, g, b]
    };
    if image.width() == 0 || image.height() == 0 {
        return None;
    }
    let first = rgb(0, 0);
    (0..image.height()).all(|y| (0..image.width()).all(|x| rgb(x, y) == first)).then_some(first)
}

/// The picture with every alpha set to 255, as a display shows it.
fn opaque(image: RgbaImage) -> Result<RgbaImage, String> {
    let (width, height) = (image.width(), image.height());
    let mut bytes = image.into_bytes();
    for pixel in bytes.chunks_exact_mut(4) {
        pixel[3] = 255;
    }
    RgbaImage::from_rgba(width, height, bytes)
}

/// Draws `child` (top row first) over `parent` with its top-left corner at `at`, clipped to
/// the parent, as a subwindow lies over its parent on the screen.
pub fn overlay(parent: &mut RgbaImage, child: &RgbaImage, at: (i32, i32)) {
    let (pw, ph) = (parent.width() as i64, parent.height() as i64);
    for y in 0..child.height() {
        let py = at.1 as i64 + y as i64;
        if !(0..ph).contains(&py) {
            continue;
        }
        for x in 0..child.width() {
            let px = at.0 as i64 + x as i64;
            if (0..pw).contains(&px) {
                parent.set_pixel(px as u32, py as u32, child.pixel(x, y));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn output_names_take_frame_and_window_numbers() {
        assert_eq!(numbered_name("shot-%03d.png", 1, 7), "shot-007.png");
        assert_eq!(numbered_name("shot-%d.png", 2, 12), "shot-12-2.png");
        assert_eq!(numbered_name("w%w-%02d.ppm", 3, 5), "w3-05.ppm");
        assert_eq!(numbered_name("prog.png", 2, 1), "prog-2.png");
        assert_eq!(numbered_name("dir.v2/prog", 2, 1), "dir.v2/prog-2");
        assert_eq!(numbered_name("100%.png", 1, 1), "100%.png", "a % that is no placeholder stays");
    }

    #[test]
    fn a_child_is_clipped_to_its_parent() {
        let mut parent = RgbaImage::new(4, 3);
        let mut child = RgbaImage::new(3, 2);
        for (x, y) in [(0, 0), (1, 0), (2, 0), (0, 1), (1, 1), (2, 1)] {
            child.set_pixel(x, y, [9, 9, 9, 9]);
        }
        overlay(&mut parent, &child, (2, -1));
        let painted: Vec<(u32, u32)> = (0..3).flat_map(|y| (0..4).map(move |x| (x, y))).filter(|&(x, y)| parent.pixel(x, y)[0] == 9).collect();
        assert_eq!(painted, vec![(2, 0), (3, 0)]);
    }
}
