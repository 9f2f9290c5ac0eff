//! glGetTexImage: a level's texels written to client memory in any format and type
//! glReadPixels takes, under the pack modes (pixel transfer does not apply), with Mesa's errors
//! in Mesa's order.

use super::{ImageTarget, Target};
use crate::context::pixel_formats::{Component, DataType, ImageLayout, PixelFormat};
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::vertex::texturing::BaseFormat;
use std::ffi::c_void;

/// The target and face glGetTexImage reads (no proxy).
fn get_target(target: GLenum) -> Result<(Target, usize), GLenum> {
    match ImageTarget::from_gl(target) {
        Some(t) if !t.proxy => Ok((t.target, t.face)),
        _ => Err(GL_INVALID_ENUM),
    }
}

/// The R, G, B and A a stored texel returns (GL 1.5 table 6.1): luminance and intensity in
/// red alone, and the components the base format lacks 0 (colour) or 1 (alpha).
fn returned_rgba(base: BaseFormat, texel: [u8; 4]) -> [f64; 4] {
    let [r, g, b, a] = texel.map(|c| c as f64 / 255.0);
    match base {
        BaseFormat::Luminance | BaseFormat::Intensity => [r, 0.0, 0.0, 1.0],
        BaseFormat::LuminanceAlpha => [r, 0.0, 0.0, a],
        BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
        BaseFormat::Red => [r, 0.0, 0.0, 1.0],
        BaseFormat::Rgb => [r, g, b, 1.0],
        BaseFormat::Rgba => [r, g, b, a],
    }
}

/// The components of format `components` from `rgba`; luminance is red (not the sum
/// glReadPixels takes).
fn packed_components(components: &[Component], rgba: [f64; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for (slot, component) in out.iter_mut().zip(components) {
        *slot = match component {
            Component::Red | Component::Luminance => rgba[0],
            Component::Green => rgba[1],
            Component::Blue => rgba[2],
            _ => rgba[3],
        };
    }
    out
}

/// An 8-bit channel `v` (a multiple of 1/255) as a packed field of `bits` bits takes it: Mesa
/// widens unorm8 by repeating its high bits (200 gives 803 of 1023, not the nearest 802) and
/// narrows by rounding, which `ImageLayout::write` does.
fn widened(v: f64, bits: u32) -> f64 {
    if bits <= 8 {
        return v;
    }
    let b = (v * 255.0).round() as u32;
    let max = (1u32 << bits) - 1;
    ((b << (bits - 8)) | (b >> (16 - bits))) as f64 / max as f64
}

/// `values` adjusted so that packing them widens 8-bit channels as Mesa does.
fn as_mesa_packs(format: PixelFormat, values: [f64; 4]) -> [f64; 4] {
    match format.data {
        DataType::Packed { bits, .. } => std::array::from_fn(|k| bits.get(k).map_or(values[k], |&b| widened(values[k], b))),
        _ => values,
    }
}

impl Context {
    /// glGetTexImage.
    ///
    /// # Safety
    /// `pixels` must point to enough memory for the level as the pack state lays it out (or be
    /// null).
    pub unsafe fn get_tex_image(&mut self, target: GLenum, level: i32, format: GLenum, ty: GLenum, pixels: *mut c_void) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let target = match get_target(target) {
            Ok(target) => target,
            Err(error) => return self.record_error(error),
        };
        if !(0..target.0.max_levels() as i32).contains(&level) {
            return self.record_error(GL_INVALID_VALUE);
        }
        let pixel_format = match PixelFormat::new(format, ty) {
            Ok(f) if f.is_stencil() => return self.record_error(GL_INVALID_OPERATION),
            Ok(f) => f,
            Err(error) => return self.record_error(error),
        };
        let level = self.textures.bound(target.0, false).face_level(target.1, level as usize);
        // Depths are read from depth textures alone, colours from the others.
        if pixel_format.is_depth() != level.is_some_and(|l| l.is_depth()) {
            return self.record_error(GL_INVALID_OPERATION);
        }
        // A level without an image writes nothing, and is no error.
        let Some(level) = level else { return };
        let Some(image) = level.image.as_ref().filter(|_| !pixels.is_null()) else { return };
        let layout = ImageLayout::new(&self.pixel_store.pack, pixel_format, level.width as i32);
        let image = image.share();
        // A 3D level's slices go GL_PACK_IMAGE_HEIGHT rows apart, after GL_PACK_SKIP_IMAGES.
        let pack = &self.pixel_store.pack;
        let (image_rows, skipped) = match target.0 {
            Target::Texture3D => (if pack.image_height > 0 { pack.image_height as usize } else { level.height }, pack.skip_images.max(0) as usize),
            _ => (level.height, 0),
        };
        for row in 0..level.height * level.slices {
            let (slice, slice_row) = (row / level.height.max(1), row % level.height.max(1));
            let to_row = (skipped + slice) * image_rows + slice_row;
            for col in 0..level.width {
                let texel = image.texel(col, row).unwrap_or([0; 4]);
                if level.is_depth() {
                    let depth = packed_depth(unpacked_depth(u32::from_le_bytes(texel), level.depth_bits), ty);
                    layout.write(pixels as *mut u8, col, to_row, [depth, 0.0, 0.0, 0.0]);
                    continue;
                }
                let rgba = returned_rgba(level.base, texel);
                let values = as_mesa_packs(pixel_format, packed_components(pixel_format.components, rgba));
                layout.write(pixels as *mut u8, col, to_row, values);
            }
        }
    }
}

/// A stored depth of `bits` as Mesa unpacks it for glGetTexImage: a float, 16 bits scaled in
/// float arithmetic, 24 in double and rounded to float; 32 bits exactly (measured: a 16-bit
/// 0x73CE reads back as GL_UNSIGNED_INT 0x73CE73FF, a 24-bit 0x73CF3D as 0x73CF3D7F, a 32-bit
/// 0x73CF3D7F as itself).
fn unpacked_depth(z: u32, bits: u32) -> f64 {
    match bits {
        16 => (z as f32 * (1.0 / 65535.0f32)) as f64,
        24 => (z as f64 * (1.0 / 16_777_215.0)) as f32 as f64,
        _ => z as f64 / u32::MAX as f64,
    }
}

/// `depth` as the pixel writer should take it for `ty`: GL_UNSIGNED_INT truncated, as Mesa's
/// FLOAT_TO_UINT packs it (the writer rounds). The guard keeps an exact 32-bit depth whole.
fn packed_depth(depth: f64, ty: GLenum) -> f64 {
    const MAX: f64 = u32::MAX as f64;
    if ty == GL_UNSIGNED_INT { (depth * MAX + 1e-6).trunc() / MAX } else { depth }
}
