//! glClear, glReadPixels and the pixel-storage modes they use.

use super::Context;
use crate::abi::enums::*;
use crate::abi::types::GLenum;
use std::ffi::c_void;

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
}

impl Default for PixelLayout {
    fn default() -> Self {
        PixelLayout { alignment: 4, row_length: 0, skip_rows: 0, skip_pixels: 0, swap_bytes: false, lsb_first: false }
    }
}

impl Default for PixelStore {
    fn default() -> Self {
        PixelStore { pack: PixelLayout::default(), unpack: PixelLayout::default() }
    }
}

/// What one pixel of glReadPixels' output holds.
#[derive(Clone, Copy)]
enum ReadFormat {
    /// Indices into RGBA for each output component.
    Color(&'static [usize]),
    Depth,
    Stencil,
}

impl Context {
    pub fn pixel_store(&mut self, pname: GLenum, value: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let (layout, key) = match pname {
            GL_PACK_ALIGNMENT | GL_PACK_ROW_LENGTH | GL_PACK_SKIP_ROWS | GL_PACK_SKIP_PIXELS | GL_PACK_SWAP_BYTES
            | GL_PACK_LSB_FIRST => (&mut self.pixel_store.pack, pname),
            GL_UNPACK_ALIGNMENT | GL_UNPACK_ROW_LENGTH | GL_UNPACK_SKIP_ROWS | GL_UNPACK_SKIP_PIXELS
            | GL_UNPACK_SWAP_BYTES | GL_UNPACK_LSB_FIRST => (&mut self.pixel_store.unpack, pname),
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

    /// glReadPixels. Pixels outside the framebuffer leave their destination untouched.
    ///
    /// # Safety
    /// `dest` must point to enough memory for the image as the pack state lays it out.
    pub unsafe fn read_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, format: GLenum, ty: GLenum, dest: *mut c_void) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(read) = read_format(format) else { return self.record_error(GL_INVALID_ENUM) };
        let component_size = match ty {
            GL_UNSIGNED_BYTE | GL_BYTE => 1,
            GL_UNSIGNED_SHORT | GL_SHORT => 2,
            GL_UNSIGNED_INT | GL_INT | GL_FLOAT => 4,
            _ => return self.record_error(GL_INVALID_ENUM),
        };
        if width < 0 || height < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        if dest.is_null() || width == 0 || height == 0 {
            return;
        }
        let components = match read {
            ReadFormat::Color(c) => c.len(),
            _ => 1,
        };
        let pack = self.pixel_store.pack;
        let pixel_bytes = components * component_size;
        let row_pixels = if pack.row_length > 0 { pack.row_length as usize } else { width as usize };
        let align = pack.alignment as usize;
        let row_bytes = (row_pixels * pixel_bytes).div_ceil(align) * align;
        let base = dest as *mut u8;
        let (fw, fh) = (self.framebuffer.width() as i64, self.framebuffer.height() as i64);
        for j in 0..height as i64 {
            let sy = y as i64 + j;
            if sy < 0 || sy >= fh {
                continue;
            }
            let row = base.add((j as usize + pack.skip_rows as usize) * row_bytes);
            for i in 0..width as i64 {
                let sx = x as i64 + i;
                if sx < 0 || sx >= fw {
                    continue;
                }
                let at = row.add((i as usize + pack.skip_pixels as usize) * pixel_bytes);
                let idx = (sy * fw + sx) as usize;
                self.write_pixel(read, idx, ty, at);
            }
        }
    }

    unsafe fn write_pixel(&self, read: ReadFormat, idx: usize, ty: GLenum, at: *mut u8) {
        let fb = &self.framebuffer;
        match read {
            ReadFormat::Color(channels) => {
                let px = fb.color[idx];
                for (k, &c) in channels.iter().enumerate() {
                    write_component(at, k, ty, px[c] as f64 / 255.0);
                }
            }
            ReadFormat::Depth => write_component(at, 0, ty, fb.depth[idx] as f64 / 16_777_215.0),
            ReadFormat::Stencil => write_index(at, ty, fb.stencil[idx] as u32),
        }
    }
}

fn read_format(format: GLenum) -> Option<ReadFormat> {
    Some(match format {
        GL_RGBA => ReadFormat::Color(&[0, 1, 2, 3]),
        GL_RGB => ReadFormat::Color(&[0, 1, 2]),
        GL_RED => ReadFormat::Color(&[0]),
        GL_GREEN => ReadFormat::Color(&[1]),
        GL_BLUE => ReadFormat::Color(&[2]),
        GL_ALPHA => ReadFormat::Color(&[3]),
        GL_LUMINANCE => ReadFormat::Color(&[0]),
        GL_LUMINANCE_ALPHA => ReadFormat::Color(&[0, 3]),
        GL_DEPTH_COMPONENT => ReadFormat::Depth,
        GL_STENCIL_INDEX => ReadFormat::Stencil,
        _ => return None,
    })
}

/// Writes component `k` of a pixel from a value in [0, 1], converted as GL's table 4.7 says.
unsafe fn write_component(at: *mut u8, k: usize, ty: GLenum, v: f64) {
    match ty {
        GL_UNSIGNED_BYTE => *at.add(k) = (v * 255.0).round() as u8,
        GL_BYTE => *(at.add(k) as *mut i8) = (v * 127.0).round() as i8,
        GL_UNSIGNED_SHORT => (at as *mut u16).add(k).write_unaligned((v * 65535.0).round() as u16),
        GL_SHORT => (at as *mut i16).add(k).write_unaligned((v * 32767.0).round() as i16),
        GL_UNSIGNED_INT => (at as *mut u32).add(k).write_unaligned((v * 4_294_967_295.0).round() as u32),
        GL_INT => (at as *mut i32).add(k).write_unaligned((v * 2_147_483_647.0).round() as i32),
        _ => (at as *mut f32).add(k).write_unaligned(v as f32),
    }
}

unsafe fn write_index(at: *mut u8, ty: GLenum, v: u32) {
    match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => *at = v as u8,
        GL_UNSIGNED_SHORT | GL_SHORT => (at as *mut u16).write_unaligned(v as u16),
        GL_FLOAT => (at as *mut f32).write_unaligned(v as f32),
        _ => (at as *mut u32).write_unaligned(v),
    }
}
