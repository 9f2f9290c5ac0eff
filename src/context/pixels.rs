//! glClear, glReadPixels and the pixel-storage modes they use.

use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use super::pixel_formats::{Component, ImageLayout, PixelFormat};
use crate::raster::DEPTH_MAX;
use std::ffi::c_void;
use std::ops::Range;

/// glPixelStore's state for packing (reads) and unpacking (draws).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelStore {
    pub pack: PixelLayout,
    pub unpack: PixelLayout,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelLayout {
    pub alignment: i32,
    pub row_length: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub swap_bytes: bool,
    pub lsb_first: bool,
    /// GL 1.2's GL_*_IMAGE_HEIGHT and GL_*_SKIP_IMAGES, for 3D images.
    pub image_height: i32,
    pub skip_images: i32,
}

impl Default for PixelLayout {
    fn default() -> Self {
        PixelLayout { alignment: 4, row_length: 0, skip_rows: 0, skip_pixels: 0, swap_bytes: false, lsb_first: false, image_height: 0, skip_images: 0 }
    }
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore { pack: PixelLayout::default(), unpack: PixelLayout::default() }
    }
}

impl Context {
    pub fn pixel_store(&mut self, pname: GLenum, value: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let (layout, key) = match pname {
            GL_PACK_ALIGNMENT | GL_PACK_ROW_LENGTH | GL_PACK_SKIP_ROWS | GL_PACK_SKIP_PIXELS | GL_PACK_SWAP_BYTES
            | GL_PACK_LSB_FIRST | GL_PACK_IMAGE_HEIGHT | GL_PACK_SKIP_IMAGES => (&mut self.pixel_store.pack, pname),
            GL_UNPACK_ALIGNMENT | GL_UNPACK_ROW_LENGTH | GL_UNPACK_SKIP_ROWS | GL_UNPACK_SKIP_PIXELS
            | GL_UNPACK_SWAP_BYTES | GL_UNPACK_LSB_FIRST | GL_UNPACK_IMAGE_HEIGHT | GL_UNPACK_SKIP_IMAGES => (&mut self.pixel_store.unpack, pname),
            _ => return self.record_error(GL_INVALID_ENUM),
        };
        let valid = match key {
            GL_PACK_ALIGNMENT | GL_UNPACK_ALIGNMENT => matches!(value, 1 | 2 | 4 | 8),
            GL_PACK_SWAP_BYTES | GL_UNPACK_SWAP_BYTES | GL_PACK_LSB_FIRST | GL_UNPACK_LSB_FIRST => true,
            _ => value >= 0,
        };
        if !valid {
            return self.record_error(GL_INVALID_VALUE);
        }
        match key {
            GL_PACK_ALIGNMENT | GL_UNPACK_ALIGNMENT => layout.alignment = value,
            GL_PACK_ROW_LENGTH | GL_UNPACK_ROW_LENGTH => layout.row_length = value,
            GL_PACK_SKIP_ROWS | GL_UNPACK_SKIP_ROWS => layout.skip_rows = value,
            GL_PACK_SKIP_PIXELS | GL_UNPACK_SKIP_PIXELS => layout.skip_pixels = value,
            GL_PACK_SWAP_BYTES | GL_UNPACK_SWAP_BYTES => layout.swap_bytes = value != 0,
            GL_PACK_IMAGE_HEIGHT | GL_UNPACK_IMAGE_HEIGHT => layout.image_height = value,
            GL_PACK_SKIP_IMAGES | GL_UNPACK_SKIP_IMAGES => layout.skip_images = value,
            _ => layout.lsb_first = value != 0,
        }
    }

    pub fn clear(&mut self, mask: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let known = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT;
        if mask & !known != 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        let scissor = self.scissor_rect();
        if mask & GL_COLOR_BUFFER_BIT != 0 {
            self.framebuffer.clear_color(self.state.clear_color, self.state.color_mask, scissor);
        }
        if mask & GL_DEPTH_BUFFER_BIT != 0 && self.state.depth_mask {
            self.framebuffer.clear_depth(self.state.clear_depth, scissor);
        }
        if mask & GL_STENCIL_BUFFER_BIT != 0 {
            self.framebuffer.clear_stencil(self.state.clear_stencil as u8, self.stencil_write_mask(), scissor);
        }
        if mask & GL_ACCUM_BUFFER_BIT != 0 {
            self.clear_accum_buffer();
        }
    }

    /// Presents the frame as a window system does (glutSwapBuffers): a copy of the colour
    /// buffer is queued behind what is queued already, not read back now. False, nothing
    /// queued, where glReadPixels would not give the stored bytes (inside glBegin/glEnd, or
    /// with pixel transfer set) or when there is no memory for the copy: the caller reads the
    /// frame back then, as the reference GL's frames are read.
    pub fn present(&mut self) -> bool {
        if self.in_begin_end() || self.pixel_transfer != super::draw_pixels::PixelTransfer::default() {
            return false;
        }
        self.framebuffer.present()
    }

    /// The colour buffer's width and height.
    pub fn framebuffer_size(&self) -> (usize, usize) {
        (self.framebuffer.width(), self.framebuffer.height())
    }

    /// The frame last presented, as RGBA bytes with rows bottom first (as glReadPixels gives
    /// them), and its width and height; once everything queued is drawn.
    pub fn presented_frame(&mut self) -> Option<(usize, usize, Vec<u8>)> {
        let (width, height, color) = self.framebuffer.presented()?;
        Some((width, height, color.as_flattened().to_vec()))
    }

    /// glReadPixels in every format and type of GL 1.3, through the pack modes and the pixel
    /// transfer scale and bias. Pixels outside the framebuffer leave their destination untouched.
    ///
    /// # Safety
    /// `dest` must point to enough memory for the image as the pack state lays it out.
    pub unsafe fn read_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, format: GLenum, ty: GLenum, dest: *mut c_void) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let pixel_format = match PixelFormat::new(format, ty) {
            Ok(f) => f,
            // An RGBA framebuffer has no indices to read: a valid index type is Mesa's
            // GL_INVALID_OPERATION.
            Err(_) if format == GL_COLOR_INDEX && PixelFormat::new(GL_STENCIL_INDEX, ty).is_ok() => {
                return self.record_error(GL_INVALID_OPERATION)
            }
            Err(error) => return self.record_error(error),
        };
        if width < 0 || height < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        if dest.is_null() {
            return;
        }
        // Queued primitives are drawn before their pixels are read.
        self.framebuffer.finish();
        let layout = ImageLayout::new(&self.pixel_store.pack, pixel_format, width);
        let (fw, fh) = (self.framebuffer.width() as i64, self.framebuffer.height() as i64);
        // RGBA bytes without pixel transfer are the stored bytes (c / 255 * 255 rounds back to
        // c): each row's part inside the framebuffer is copied as it is. GLUT reads every frame
        // this way.
        let plain_bytes = pixel_format.components == [Component::Red, Component::Green, Component::Blue, Component::Alpha]
            && ty == GL_UNSIGNED_BYTE
            && self.pixel_transfer == super::draw_pixels::PixelTransfer::default();
        // Only the part inside the framebuffer is read: the rest of the destination is left as
        // it is, so a request far outside costs nothing.
        let (cols, rows) = inside_framebuffer(x, y, width, height, fw, fh);
        for row in rows {
            let sy = y as i64 + row;
            if plain_bytes {
                if !cols.is_empty() {
                    let x0 = x as i64 + cols.start;
                    let src = &self.framebuffer.color[(sy * fw + x0) as usize..(sy * fw + x0) as usize + cols.clone().count()];
                    let at = (dest as *mut u8).add(layout.pixel_offset(cols.start as usize, row as usize));
                    std::ptr::copy_nonoverlapping(src.as_ptr().cast::<u8>(), at, src.len() * 4);
                }
                continue;
            }
            for col in cols.clone() {
                let sx = x as i64 + col;
                let values = self.packed_values(pixel_format.components, (sy * fw + sx) as usize);
                layout.write(dest as *mut u8, col as usize, row as usize, values);
            }
        }
    }

    /// The components glReadPixels stores for framebuffer pixel `idx`, after pixel transfer.
    fn packed_values(&self, components: &[Component], idx: usize) -> [f64; 4] {
        let fb = &self.framebuffer;
        let transfer = &self.pixel_transfer;
        let rgba = transfer.color(fb.color[idx].map(|c| c as f32 / 255.0));
        let mut out = [0.0f64; 4];
        for (slot, c) in out.iter_mut().zip(components) {
            *slot = match c {
                Component::Red => rgba[0] as f64,
                Component::Green => rgba[1] as f64,
                Component::Blue => rgba[2] as f64,
                Component::Alpha => rgba[3] as f64,
                Component::Luminance => (rgba[0] + rgba[1] + rgba[2]).min(1.0) as f64,
                Component::Depth => transfer.depth(fb.depth[idx] as f64 / DEPTH_MAX as f64),
                Component::Stencil => transfer.stencil(fb.stencil[idx] as i64) as f64,
            };
        }
        out
    }
}


/// The columns and rows (counted from the rectangle's corner) of the `width` x `height`
/// rectangle at (x, y) that lie inside a `fw` x `fh` framebuffer.
pub(super) fn inside_framebuffer(x: i32, y: i32, width: i32, height: i32, fw: i64, fh: i64) -> (Range<i64>, Range<i64>) {
    let axis = |at: i32, len: i32, size: i64| {
        let start = (-(at as i64)).max(0);
        let end = (size - at as i64).min(len as i64);
        start..end.max(start)
    };
    (axis(x, width, fw), axis(y, height, fh))
}
