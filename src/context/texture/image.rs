//! Texture images: glTexImage1D/2D/3D and glTexSubImage1D/2D/3D, with the errors Mesa raises in its
//! order, the internal formats of GL 1.x and their base formats, and the unpacking of client
//! images through the pixel-store and pixel-transfer state that glDrawPixels uses.
//!
//! Images are stored as softpipe stores the common formats, 8 bits a channel, and expanded by
//! their base format (a luminance texel is (L, L, L, 1)); a border (border 1) is stripped, as
//! Mesa strips it for gallium drivers, so the level then answers its inner size and border 0.

use super::{ImageTarget, Level, Target, MAX_IMAGE_BYTES, MAX_TEXTURE_SIZE};
use crate::context::plans::Derived;
use crate::context::draw_pixels::{client_rgba, ClientImage};
use crate::context::pixel_formats::{Component, PixelFormat};
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::raster::{channel_to_u8, Image, SharedImage};
use crate::vertex::texturing::BaseFormat;
use std::ffi::c_void;

/// glTexImage's arguments, with the client image copied when the call was made (a display list
/// keeps the image as it was unpacked at compile time).
#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    pub dims: usize,
    pub target: GLenum,
    pub level: i32,
    pub internal_format: i32,
    /// Width, height and depth (1 below 3D).
    pub size: [i32; 3],
    pub border: i32,
    pub format: GLenum,
    pub ty: GLenum,
    /// None for a NULL pointer (the image is allocated without data) or arguments that are in
    /// error (nothing was read).
    pub image: Option<ClientImage>,
}

/// glTexSubImage's arguments, the client image copied.
#[derive(Clone, Debug, PartialEq)]
pub struct TexSubImage {
    pub dims: usize,
    pub target: GLenum,
    pub level: i32,
    pub offset: [i32; 3],
    pub size: [i32; 3],
    pub format: GLenum,
    pub ty: GLenum,
    pub image: Option<ClientImage>,
}

/// The base format of an internal format (GL 1.4 tables 3.15 and 3.16), None for one GL does
/// not know.
pub fn base_format(internal_format: i32) -> Option<BaseFormat> {
    use BaseFormat::*;
    Some(match internal_format as GLenum {
        GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_ALPHA12 | GL_ALPHA16 | GL_COMPRESSED_ALPHA => Alpha,
        1 | GL_LUMINANCE | GL_LUMINANCE4 | GL_LUMINANCE8 | GL_LUMINANCE12 | GL_LUMINANCE16 | GL_COMPRESSED_LUMINANCE => Luminance,
        2 | GL_LUMINANCE_ALPHA | GL_LUMINANCE4_ALPHA4 | GL_LUMINANCE6_ALPHA2 | GL_LUMINANCE8_ALPHA8 | GL_LUMINANCE12_ALPHA4 | GL_LUMINANCE12_ALPHA12
        | GL_LUMINANCE16_ALPHA16 | GL_COMPRESSED_LUMINANCE_ALPHA => LuminanceAlpha,
        GL_INTENSITY | GL_INTENSITY4 | GL_INTENSITY8 | GL_INTENSITY12 | GL_INTENSITY16 | GL_COMPRESSED_INTENSITY => Intensity,
        3 | GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12 | GL_RGB16 | GL_COMPRESSED_RGB => Rgb,
        4 | GL_RGBA | GL_RGBA2 | GL_RGBA4 | GL_RGB5_A1 | GL_RGBA8 | GL_RGB10_A2 | GL_RGBA12 | GL_RGBA16 | GL_COMPRESSED_RGBA => Rgba,
        _ => return None,
    })
}

/// The depth bits of a depth internal format (GL 1.4), stored as softpipe stores them
/// (GL_DEPTH_COMPONENT as 24 bits); `None` for any other format.
pub fn depth_bits(internal_format: i32) -> Option<u32> {
    Some(match internal_format as GLenum {
        GL_DEPTH_COMPONENT16 => 16,
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT24 => 24,
        GL_DEPTH_COMPONENT32 => 32,
        _ => return None,
    })
}

/// A depth in [0, 1] as a depth texel of `bits`, truncated as Mesa packs depths (0.5 is
/// 0x7FFFFF of 24 bits, measured through glGetTexImage).
pub(super) fn depth_texel(bits: u32, depth: f64) -> [u8; 4] {
    let max = ((1u64 << bits) - 1) as f64;
    // The guard keeps a depth buffer's own integer (z / max * max a hair below z) whole.
    ((depth.clamp(0.0, 1.0) * max + 1e-7) as u32).to_le_bytes()
}

/// What a level stores: the base format of its colours, or the bits of its depths.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Stored {
    pub base: BaseFormat,
    pub depth_bits: u32,
}

impl Stored {
    pub fn of(level: &Level) -> Stored {
        Stored { base: level.base, depth_bits: level.depth_bits }
    }

    /// The stored format of `internal_format`: GL_INVALID_VALUE for one GL does not know,
    /// GL_INVALID_OPERATION when a depth format meets colour data or colours depth data.
    fn of_internal(internal_format: i32, format: PixelFormat) -> Result<Stored, GLenum> {
        let stored = match depth_bits(internal_format) {
            Some(depth_bits) => Stored { base: BaseFormat::Luminance, depth_bits },
            None => Stored { base: base_format(internal_format).ok_or(GL_INVALID_VALUE)?, depth_bits: 0 },
        };
        stored.accepts(format).then_some(stored).ok_or(GL_INVALID_OPERATION)
    }

    /// Whether client data of `format` may fill it: depths a depth level, colours the others.
    pub fn accepts(self, format: PixelFormat) -> bool {
        !format.is_stencil() && format.is_depth() == (self.depth_bits > 0)
    }
}

impl Context {
    /// glTexImage's image, read now under the unpack state. Nothing is read for arguments GL
    /// refuses before reading (a size beyond the largest texture, a bad format or type).
    ///
    /// # Safety
    /// `pixels` must hold the image as the unpack state lays it out (or be null).
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn read_tex_image(&self, dims: usize, target: GLenum, level: i32, internal_format: i32, size: [i32; 3], border: i32, format: GLenum, ty: GLenum, pixels: *const c_void) -> TexImage {
        let image = self.read_client_texels(dims, size, format, ty, pixels);
        TexImage { dims, target, level, internal_format, size, border, format, ty, image }
    }

    /// glTexSubImage's image, read now under the unpack state.
    ///
    /// # Safety
    /// As [`Self::read_tex_image`].
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn read_tex_sub_image(&self, dims: usize, target: GLenum, level: i32, offset: [i32; 3], size: [i32; 3], format: GLenum, ty: GLenum, pixels: *const c_void) -> TexSubImage {
        let image = self.read_client_texels(dims, size, format, ty, pixels);
        TexSubImage { dims, target, level, offset, size, format, ty, image }
    }

    /// A call's client image of `dims` dimensions; a 3D image's slices one below the other.
    /// Nothing is read for a size no level can take.
    unsafe fn read_client_texels(&self, dims: usize, size: [i32; 3], format: GLenum, ty: GLenum, pixels: *const c_void) -> Option<ClientImage> {
        let format = PixelFormat::new(format, ty).ok()?;
        let readable = size.iter().all(|&n| (0..=MAX_TEXTURE_SIZE + 2).contains(&n));
        if !readable || format.is_stencil() || self.refuses_here() {
            return None;
        }
        if dims < 3 {
            return ClientImage::copy(&self.pixel_store.unpack, format, size[0], size[1], pixels);
        }
        // A border adds at most 2 texels a side to an image of at most MAX_IMAGE_BYTES.
        let texels = size.iter().map(|&n| (n as usize).saturating_sub(2)).product::<usize>();
        (texels <= MAX_IMAGE_BYTES / 4).then(|| ClientImage::copy_volume(&self.pixel_store.unpack, format, size, pixels)).flatten()
    }

    /// glTexImage1D/2D of an image read when the call was made.
    pub fn tex_image(&mut self, args: TexImage) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(image_target) = ImageTarget::of_dims(args.target, args.dims) else { return self.record_unsupported_target(args.target) };
        let ImageTarget { target, face, proxy } = image_target;
        let checked = self.check_tex_image(image_target, &args);
        let level = args.level as usize;
        match checked {
            Ok(new_level) => {
                *self.textures.bound_mut(target, proxy).slot_mut(face, level) = Some(new_level);
                if !proxy {
                    self.generate_mipmaps_after(target, face, level);
                }
            }
            // A proxy answers a size it cannot hold with an empty level, and no error.
            Err(GL_INVALID_VALUE | GL_OUT_OF_MEMORY) if proxy && level < target.max_levels() => *self.textures.bound_mut(target, true).slot_mut(face, level) = None,
            Err(error) => return self.record_error(error),
        }
        self.invalidate(Derived::All);
    }

    /// The level `args` makes, or the error GL raises, in Mesa's order of checks.
    fn check_tex_image(&self, image_target: ImageTarget, args: &TexImage) -> Result<Level, GLenum> {
        let TexImage { level, border, size, .. } = *args;
        let target = image_target.target;
        if !(0..target.max_levels() as i32).contains(&level) || !(0..=1).contains(&border) {
            return Err(GL_INVALID_VALUE);
        }
        if size.iter().any(|&n| n < 0) {
            return Err(GL_INVALID_VALUE);
        }
        let format = PixelFormat::new(args.format, args.ty)?;
        let stored = Stored::of_internal(args.internal_format, format)?;
        // Depth textures are 1D, 2D and cube maps (GL 1.4).
        if stored.depth_bits > 0 && target == Target::Texture3D {
            return Err(GL_INVALID_OPERATION);
        }
        let inner = inner_size(target, level, border, size)?;
        let borders = std::array::from_fn(|axis| if axis < target.dims() { border as usize } else { 0 });
        let image = if image_target.proxy { None } else { Some(self.unpack_texels(inner, borders, stored, args.image.as_ref(), format)?) };
        let Stored { base, depth_bits } = stored;
        Ok(Level { width: inner[0], height: inner[1], slices: inner[2], internal_format: args.internal_format as GLenum, base, depth_bits, image })
    }

    /// The `size` texels of a level from `client` (the `border` texels of each axis
    /// skipped; a 3D image's slices one below the other), converted and expanded; zeros without
    /// a client image. GL_OUT_OF_MEMORY when the texels cannot be allocated.
    fn unpack_texels(&self, size: [usize; 3], border: [usize; 3], stored: Stored, client: Option<&ClientImage>, format: PixelFormat) -> Result<SharedImage, GLenum> {
        let [width, height, slices] = size;
        let mut texels = allocate_texels(width * height * slices)?;
        if let Some(client) = client {
            let client_height = height + 2 * border[1];
            for slice in 0..slices {
                for row in 0..height {
                    let from = (slice + border[2]) * client_height + row + border[1];
                    for col in 0..width {
                        texels[(slice * height + row) * width + col] = self.texel(stored, format.components, client.read(col + border[0], from));
                    }
                }
            }
        }
        Ok(SharedImage::new(Image::new(width, height * slices, texels)))
    }

    /// A client pixel as a stored texel: pixel transfer's scale and bias, the base format's
    /// channels, 8 bits each rounded to nearest even (as Mesa's float-to-unorm conversion); or
    /// a depth, through GL_DEPTH_SCALE and GL_DEPTH_BIAS.
    pub(super) fn texel(&self, stored: Stored, components: &[Component], values: [f32; 4]) -> [u8; 4] {
        if stored.depth_bits > 0 {
            return depth_texel(stored.depth_bits, self.pixel_transfer.depth(values[0] as f64));
        }
        let rgba = self.pixel_transfer.color(client_rgba(components, values));
        stored.base.expand(rgba).map(channel_to_u8)
    }

    /// glTexSubImage1D/2D of an image read when the call was made.
    pub fn tex_sub_image(&mut self, args: TexSubImage) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(ImageTarget { target, face, proxy: false }) = ImageTarget::of_dims(args.target, args.dims) else { return self.record_error(GL_INVALID_ENUM) };
        if let Err(error) = self.check_tex_sub_image(target, face, &args) {
            return self.record_error(error);
        }
        let Ok(format) = PixelFormat::new(args.format, args.ty) else { return };
        let Some(client) = args.image else { return };
        let [x0, y0, z0] = args.offset.map(|o| o as usize);
        let [width, height, slices] = args.size.map(|n| n as usize);
        let object = self.textures.bound(target, false);
        let Some(level) = object.face_level(face, args.level as usize) else { return };
        let stored = Stored::of(level);
        // The client's rows: a 3D image's slices one below the other.
        let rows = height * slices;
        let texels: Vec<[u8; 4]> = (0..rows).flat_map(|row| (0..width).map(move |col| (col, row))).map(|(col, row)| self.texel(stored, format.components, client.read(col, row))).collect();
        let (level_width, level_height) = (level.width, level.height);
        let object = self.textures.bound_mut(target, false);
        let Some(image) = object.slot_mut(face, args.level as usize).as_mut().and_then(|l| l.image.as_mut()) else { return };
        let stored = image.edit().texels_mut();
        for (row, line) in texels.chunks(width.max(1)).enumerate() {
            let (slice, row) = (row / height.max(1), row % height.max(1));
            let start = ((z0 + slice) * level_height + y0 + row) * level_width + x0;
            if let Some(to) = stored.get_mut(start..start + line.len()) {
                to.copy_from_slice(line);
            }
        }
        self.generate_mipmaps_after(target, face, args.level as usize);
        self.invalidate(Derived::All);
    }

    /// The error glTexSubImage raises, in Mesa's order: the level's range, the size's sign, the
    /// level's existence, the format and type, then the rectangle inside the image.
    fn check_tex_sub_image(&self, target: Target, face: usize, args: &TexSubImage) -> Result<(), GLenum> {
        if !(0..target.max_levels() as i32).contains(&args.level) {
            return Err(GL_INVALID_VALUE);
        }
        if args.size.iter().any(|&n| n < 0) {
            return Err(GL_INVALID_VALUE);
        }
        let level = self.textures.bound(target, false).face_level(face, args.level as usize).ok_or(GL_INVALID_OPERATION)?;
        let format = PixelFormat::new(args.format, args.ty)?;
        if !Stored::of(level).accepts(format) {
            return Err(GL_INVALID_OPERATION);
        }
        rectangle_inside(level, target.dims(), args.offset, args.size)
    }
}

/// The inner size of a level `level` of `size` texels with `border` (1 in the axes the
/// target does not have): GL_INVALID_VALUE for a size below the border or beyond the level's
/// largest, GL_OUT_OF_MEMORY beyond what one image may take. A cube map's faces must be
/// square.
pub(super) fn inner_size(target: Target, level: i32, border: i32, size: [i32; 3]) -> Result<[usize; 3], GLenum> {
    let max = target.max_size() >> level;
    let dims = target.dims();
    let legal = |n: i32| n >= 2 * border && n - 2 * border <= max;
    if size[..dims].iter().any(|&n| !legal(n)) || (target == Target::TextureCube && size[0] != size[1]) {
        return Err(GL_INVALID_VALUE);
    }
    let inner: [usize; 3] = std::array::from_fn(|axis| if axis < dims { (size[axis] - 2 * border) as usize } else { 1 });
    let bytes = inner.iter().try_fold(4usize, |bytes, &n| bytes.checked_mul(n)).ok_or(GL_OUT_OF_MEMORY)?;
    if bytes > MAX_IMAGE_BYTES {
        return Err(GL_OUT_OF_MEMORY);
    }
    Ok(inner)
}

/// `count` transparent black texels, or GL_OUT_OF_MEMORY when they cannot be allocated.
pub(super) fn allocate_texels(count: usize) -> Result<Vec<[u8; 4]>, GLenum> {
    let mut texels: Vec<[u8; 4]> = Vec::new();
    texels.try_reserve_exact(count).map_err(|_| GL_OUT_OF_MEMORY)?;
    texels.resize(count, [0; 4]);
    Ok(texels)
}

/// Whether the `size` box at `offset` lies inside `level` (in its first `dims` axes):
/// GL_INVALID_VALUE when it does not.
pub(super) fn rectangle_inside(level: &Level, dims: usize, offset: [i32; 3], size: [i32; 3]) -> Result<(), GLenum> {
    let extent = [level.width, level.height, level.slices];
    for axis in 0..dims {
        let (offset, size) = (offset[axis] as i64, size[axis] as i64);
        if offset < 0 || offset + size > extent[axis] as i64 {
            return Err(GL_INVALID_VALUE);
        }
    }
    Ok(())
}
