//! glCopyTexImage1D/2D and glCopyTexSubImage1D/2D/3D: texture images taken from the read buffer,
//! through pixel transfer as glCopyPixels takes them, with Mesa's errors in Mesa's order.
//!
//! Only the part of the rectangle inside the framebuffer is read: GL leaves texels copied from
//! outside it undefined; glint leaves them as they were (zero in a new image), as Mesa, which
//! clips the rectangle to the read buffer, does.

use super::image::{allocate_texels, base_format, depth_bits, depth_texel, inner_size, rectangle_inside, Stored};
use super::{ImageTarget, Level, Target};
use crate::context::pixel_formats::{unorm8_to_float, Component};
use crate::context::plans::Derived;
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::raster::{Image, SharedImage, DEPTH_MAX};

const RGBA: &[Component] = &[Component::Red, Component::Green, Component::Blue, Component::Alpha];

/// Where a copy goes and what it reads: `size` texels from read-buffer pixel `origin` on,
/// into level `level` of the bound texture at texel `offset` (x, y and a 3D level's slice).
#[derive(Clone, Copy, Debug)]
struct CopyRegion {
    target: Target,
    face: usize,
    level: usize,
    offset: [i64; 3],
    origin: [i64; 2],
    size: [i64; 2],
}

/// The texture target and face of a copy: a non-proxy image target of `dims` dimensions.
fn copy_target(dims: usize, target: GLenum) -> Option<(Target, usize)> {
    ImageTarget::of_dims(target, dims).filter(|t| !t.proxy).map(|t| (t.target, t.face))
}

impl Context {
    /// glCopyTexImage1D (`dims` 1, `size[1]` 1) and glCopyTexImage2D.
    pub fn copy_tex_image(&mut self, dims: usize, target: GLenum, level: i32, internal_format: GLenum, origin: [i32; 2], size: [i32; 2], border: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some((target, face)) = copy_target(dims, target) else { return self.record_error(GL_INVALID_ENUM) };
        let checked = self.check_copy_tex_image(target, level, internal_format, size, border);
        let (stored, inner) = match checked {
            Ok(found) => found,
            Err(error) => return self.record_error(error),
        };
        let texels = match allocate_texels(inner[0] * inner[1]) {
            Ok(texels) => texels,
            Err(error) => return self.record_error(error),
        };
        let image = SharedImage::new(Image::new(inner[0], inner[1], texels));
        let Stored { base, depth_bits } = stored;
        let new_level = Level { width: inner[0], height: inner[1], slices: 1, internal_format, base, depth_bits, image: Some(image) };
        *self.textures.bound_mut(target, false).slot_mut(face, level as usize) = Some(new_level);
        // The border is read and dropped, as the image's own border is (see image.rs).
        let skip = [border as i64, if dims == 2 { border as i64 } else { 0 }];
        let origin = [origin[0] as i64 + skip[0], origin[1] as i64 + skip[1]];
        let size = [inner[0] as i64, inner[1] as i64];
        self.copy_framebuffer_texels(CopyRegion { target, face, level: level as usize, offset: [0; 3], origin, size });
        self.generate_mipmaps_after(target, face, level as usize);
        self.invalidate(Derived::All);
    }

    /// The base format and inner size of the level a copy makes, or the error, in Mesa's
    /// order: the level, the border, the internal format (the numbers 1 to 4 are not one
    /// here, as GL says), then the size.
    fn check_copy_tex_image(&self, target: Target, level: i32, internal_format: GLenum, size: [i32; 2], border: i32) -> Result<(Stored, [usize; 2]), GLenum> {
        if !(0..target.max_levels() as i32).contains(&level) || !(0..=1).contains(&border) {
            return Err(GL_INVALID_VALUE);
        }
        let stored = match depth_bits(internal_format as i32) {
            Some(depth_bits) => Stored { base: crate::vertex::texturing::BaseFormat::Luminance, depth_bits },
            None => Stored { base: (internal_format > 4).then(|| base_format(internal_format as i32)).flatten().ok_or(GL_INVALID_ENUM)?, depth_bits: 0 },
        };
        let [width, height, _] = inner_size(target, level, border, [size[0], size[1], 1])?;
        Ok((stored, [width, height]))
    }

    /// glCopyTexSubImage1D (`dims` 1, `offset[1]` 0, `size[1]` 1), glCopyTexSubImage2D
    /// (`offset[2]` 0) and glCopyTexSubImage3D (into the slice `offset[2]`).
    pub fn copy_tex_sub_image(&mut self, dims: usize, target: GLenum, level: i32, offset: [i32; 3], origin: [i32; 2], size: [i32; 2]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some((target, face)) = copy_target(dims, target) else { return self.record_error(GL_INVALID_ENUM) };
        if let Err(error) = self.check_copy_tex_sub_image(target, face, level, offset, size) {
            return self.record_error(error);
        }
        let region = CopyRegion { target, face, level: level as usize, offset: offset.map(i64::from), origin: origin.map(i64::from), size: size.map(i64::from) };
        self.copy_framebuffer_texels(region);
        self.generate_mipmaps_after(target, face, level as usize);
        self.invalidate(Derived::All);
    }

    /// The error glCopyTexSubImage raises, in Mesa's order: the level's range, its existence,
    /// the size's sign, then the rectangle inside the image.
    fn check_copy_tex_sub_image(&self, target: Target, face: usize, level: i32, offset: [i32; 3], size: [i32; 2]) -> Result<(), GLenum> {
        if !(0..target.max_levels() as i32).contains(&level) {
            return Err(GL_INVALID_VALUE);
        }
        let level = self.textures.bound(target, false).face_level(face, level as usize).ok_or(GL_INVALID_OPERATION)?;
        if size.iter().any(|&n| n < 0) {
            return Err(GL_INVALID_VALUE);
        }
        rectangle_inside(level, target.dims(), offset, [size[0], size[1], 1])
    }

    /// Copies the part of `region` whose source pixels are inside the framebuffer into the
    /// level's texels, each through pixel transfer and the level's base format (a depth
    /// texture's from the depth buffer, through GL_DEPTH_SCALE and GL_DEPTH_BIAS).
    fn copy_framebuffer_texels(&mut self, region: CopyRegion) {
        // Queued primitives are drawn before their pixels are read.
        self.framebuffer.finish();
        let (fw, fh) = (self.framebuffer.width() as i64, self.framebuffer.height() as i64);
        let clip = |axis: usize, extent: i64| (region.origin[axis].max(0), (region.origin[axis] + region.size[axis]).min(extent));
        let ((x0, x1), (y0, y1)) = (clip(0, fw), clip(1, fh));
        let Some(level) = self.textures.bound(region.target, false).face_level(region.face, region.level) else { return };
        if x0 >= x1 || y0 >= y1 || level.image.is_none() {
            return;
        }
        let (stored, level_width) = (Stored::of(level), level.width);
        let first_row = region.offset[2] * level.height as i64 + region.offset[1];
        let rows: Vec<(usize, Vec<[u8; 4]>)> = (y0..y1)
            .map(|sy| {
                let texel_row = (first_row + sy - region.origin[1]) as usize;
                let span = (sy * fw + x0) as usize..(sy * fw + x1) as usize;
                let line = if stored.depth_bits > 0 {
                    let depth = |z: &u32| self.pixel_transfer.depth(*z as f64 / DEPTH_MAX as f64);
                    self.framebuffer.depth[span].iter().map(|z| depth_texel(stored.depth_bits, depth(z))).collect()
                } else {
                    self.framebuffer.color[span].iter().map(|p| self.texel(stored, RGBA, p.map(unorm8_to_float))).collect()
                };
                (texel_row, line)
            })
            .collect();
        let first_column = (region.offset[0] + x0 - region.origin[0]) as usize;
        let object = self.textures.bound_mut(region.target, false);
        let Some(image) = object.slot_mut(region.face, region.level).as_mut().and_then(|l| l.image.as_mut()) else { return };
        let stored = image.edit().texels_mut();
        for (row, line) in rows {
            let start = row * level_width + first_column;
            if let Some(to) = stored.get_mut(start..start + line.len()) {
                to.copy_from_slice(&line);
            }
        }
    }
}
