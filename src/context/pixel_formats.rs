//! Client pixel images: the formats and types of glDrawPixels/glReadPixels, where each pixel of
//! an image lies under the glPixelStore modes (GL 1.3 section 3.6.4), and the conversion of
//! components between client types and floats (tables 3.8 and 4.7).

use super::pixels::PixelLayout;
use crate::gl::enums::*;
use crate::gl::types::GLenum;

/// What one component of a client pixel holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Component {
    Red,
    Green,
    Blue,
    Alpha,
    /// Luminance: spreads to R, G and B when drawn, is R + G + B (clamped) when read.
    Luminance,
    Depth,
    Stencil,
}

use Component::*;

/// The components of a pixel of `format`, in memory order.
pub fn format_components(format: GLenum) -> Option<&'static [Component]> {
    Some(match format {
        GL_RGBA => &[Red, Green, Blue, Alpha],
        GL_RGB => &[Red, Green, Blue],
        GL_BGRA => &[Blue, Green, Red, Alpha],
        GL_BGR => &[Blue, Green, Red],
        GL_RED => &[Red],
        GL_GREEN => &[Green],
        GL_BLUE => &[Blue],
        GL_ALPHA => &[Alpha],
        GL_LUMINANCE => &[Luminance],
        GL_LUMINANCE_ALPHA => &[Luminance, Alpha],
        GL_DEPTH_COMPONENT => &[Depth],
        GL_STENCIL_INDEX => &[Stencil],
        _ => return None,
    })
}

/// How components are stored in client memory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DataType {
    /// One component per element of `size` bytes.
    Scalar { ty: GLenum, size: usize },
    /// A whole pixel in one element of `size` bytes, components in bit fields of the given widths;
    /// the first component is in the most significant bits, or in the least with `reversed`.
    Packed { bits: &'static [u32], reversed: bool, size: usize },
    /// One bit per pixel (stencil indices only).
    Bitmap,
}

pub fn data_type(ty: GLenum) -> Option<DataType> {
    let scalar = |size| DataType::Scalar { ty, size };
    let packed = |bits, reversed, size| DataType::Packed { bits, reversed, size };
    Some(match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => scalar(1),
        GL_UNSIGNED_SHORT | GL_SHORT => scalar(2),
        GL_UNSIGNED_INT | GL_INT | GL_FLOAT => scalar(4),
        GL_BITMAP => DataType::Bitmap,
        GL_UNSIGNED_BYTE_3_3_2 => packed(&[3, 3, 2], false, 1),
        GL_UNSIGNED_BYTE_2_3_3_REV => packed(&[3, 3, 2], true, 1),
        GL_UNSIGNED_SHORT_5_6_5 => packed(&[5, 6, 5], false, 2),
        GL_UNSIGNED_SHORT_5_6_5_REV => packed(&[5, 6, 5], true, 2),
        GL_UNSIGNED_SHORT_4_4_4_4 => packed(&[4, 4, 4, 4], false, 2),
        GL_UNSIGNED_SHORT_4_4_4_4_REV => packed(&[4, 4, 4, 4], true, 2),
        GL_UNSIGNED_SHORT_5_5_5_1 => packed(&[5, 5, 5, 1], false, 2),
        GL_UNSIGNED_SHORT_1_5_5_5_REV => packed(&[5, 5, 5, 1], true, 2),
        GL_UNSIGNED_INT_8_8_8_8 => packed(&[8, 8, 8, 8], false, 4),
        GL_UNSIGNED_INT_8_8_8_8_REV => packed(&[8, 8, 8, 8], true, 4),
        GL_UNSIGNED_INT_10_10_10_2 => packed(&[10, 10, 10, 2], false, 4),
        GL_UNSIGNED_INT_2_10_10_10_REV => packed(&[10, 10, 10, 2], true, 4),
        _ => return None,
    })
}

/// A format and type pair that GL accepts together.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelFormat {
    pub components: &'static [Component],
    pub data: DataType,
}

impl PixelFormat {
    /// Validates `format` and `ty` as glDrawPixels and glReadPixels do: unknown names give
    /// GL_INVALID_ENUM, GL_BITMAP with a non-index format GL_INVALID_ENUM, a packed type whose
    /// component count differs from the format's GL_INVALID_OPERATION.
    pub fn new(format: GLenum, ty: GLenum) -> Result<PixelFormat, GLenum> {
        let components = format_components(format).ok_or(GL_INVALID_ENUM)?;
        let data = data_type(ty).ok_or(GL_INVALID_ENUM)?;
        match data {
            DataType::Bitmap if components != [Stencil] => return Err(GL_INVALID_ENUM),
            DataType::Packed { bits, .. } if bits.len() != components.len() || !matches!(format, GL_RGB | GL_BGR | GL_RGBA | GL_BGRA) => {
                return Err(GL_INVALID_OPERATION)
            }
            _ => {}
        }
        Ok(PixelFormat { components, data })
    }

    pub fn is_depth(&self) -> bool {
        self.components == [Depth]
    }

    pub fn is_stencil(&self) -> bool {
        self.components == [Stencil]
    }
}

/// Where the pixels of a `width` x `height` client image lie, under one set of pixel-store modes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImageLayout {
    format: PixelFormat,
    /// Bytes from one row to the next.
    row_stride: usize,
    /// Bytes per pixel (unused for bitmaps).
    pixel_bytes: usize,
    skip_rows: usize,
    skip_pixels: usize,
    swap_bytes: bool,
    lsb_first: bool,
}

impl ImageLayout {
    pub fn new(store: &PixelLayout, format: PixelFormat, width: i32) -> ImageLayout {
        let row_pixels = if store.row_length > 0 { store.row_length } else { width }.max(0) as usize;
        let align = store.alignment.max(1) as usize;
        let (element, per_pixel) = match format.data {
            DataType::Scalar { size, .. } => (size, format.components.len()),
            DataType::Packed { size, .. } => (size, 1),
            DataType::Bitmap => (0, 0),
        };
        let row_stride = match format.data {
            DataType::Bitmap => row_pixels.div_ceil(8 * align) * align,
            _ if element >= align => row_pixels * per_pixel * element,
            _ => (row_pixels * per_pixel * element).div_ceil(align) * align,
        };
        ImageLayout {
            format,
            row_stride,
            pixel_bytes: element * per_pixel,
            skip_rows: store.skip_rows.max(0) as usize,
            skip_pixels: store.skip_pixels.max(0) as usize,
            swap_bytes: store.swap_bytes,
            lsb_first: store.lsb_first,
        }
    }

    /// Copies the `width` x `height` image at `base` into memory of its own, packed tightly
    /// (rows one byte aligned, nothing skipped, bitmaps most significant bit first; bytes keep
    /// their order and the layout returned still swaps them if this one does), for a display
    /// list to keep. None when the image could not be addressed (its size overflows).
    ///
    /// # Safety
    /// The image at `base` must cover every pixel as this layout places it.
    pub unsafe fn copy_image(&self, base: *const u8, width: usize, height: usize) -> Option<(ImageLayout, Vec<u8>)> {
        let row_stride = match self.format.data {
            DataType::Bitmap => width.div_ceil(8),
            _ => width.checked_mul(self.pixel_bytes)?,
        };
        let tight = ImageLayout { row_stride, skip_rows: 0, skip_pixels: 0, lsb_first: false, ..*self };
        let mut bytes = vec![0u8; row_stride.checked_mul(height)?];
        for row in 0..height {
            let to = &mut bytes[row * row_stride..][..row_stride];
            if self.format.data == DataType::Bitmap {
                for col in 0..width {
                    if self.read(base, col, row)[0] != 0.0 {
                        to[col / 8] |= 0x80 >> (col % 8);
                    }
                }
            } else {
                std::ptr::copy_nonoverlapping(base.add(self.pixel_offset(0, row)), to.as_mut_ptr(), row_stride);
            }
        }
        Some((tight, bytes))
    }

    /// Where pixel (col, row) starts, in bytes from the image's base.
    pub fn pixel_offset(&self, col: usize, row: usize) -> usize {
        (row + self.skip_rows) * self.row_stride + (col + self.skip_pixels) * self.pixel_bytes
    }

    /// Reads the pixel at (col, row) of the image at `base`: one float per component, colours
    /// and depths normalised to [0, 1] (signed types to [-1, 1]), stencil indices by value.
    ///
    /// # Safety
    /// The image at `base` must cover the pixel as this layout places it.
    pub unsafe fn read(&self, base: *const u8, col: usize, row: usize) -> [f32; 4] {
        let mut out = [0.0f32; 4];
        let comps = self.format.components;
        match self.format.data {
            DataType::Bitmap => {
                let bit = col + self.skip_pixels;
                let byte = *base.add((row + self.skip_rows) * self.row_stride + bit / 8);
                let shift = if self.lsb_first { bit % 8 } else { 7 - bit % 8 };
                out[0] = ((byte >> shift) & 1) as f32;
            }
            DataType::Scalar { ty, size } => {
                let at = base.add(self.pixel_offset(col, row));
                for (k, (slot, c)) in out.iter_mut().zip(comps).enumerate() {
                    let raw = read_element(at.add(k * size), size, self.swap_bytes);
                    *slot = scalar_to_float(raw, ty, *c == Stencil);
                }
            }
            DataType::Packed { bits, reversed, size } => {
                let raw = read_element(base.add(self.pixel_offset(col, row)), size, self.swap_bytes);
                for (k, field) in packed_fields(bits, reversed, size).enumerate() {
                    out[k] = ((raw >> field.shift) & field.max) as f32 / field.max as f32;
                }
            }
        }
        out
    }

    /// Writes the pixel at (col, row): `values` holds one float per component, as [`read`]
    /// returns them (colours already clamped by the caller).
    ///
    /// # Safety
    /// The image at `base` must cover the pixel as this layout places it.
    pub unsafe fn write(&self, base: *mut u8, col: usize, row: usize, values: [f64; 4]) {
        let comps = self.format.components;
        match self.format.data {
            DataType::Bitmap => {
                let bit = col + self.skip_pixels;
                let at = base.add((row + self.skip_rows) * self.row_stride + bit / 8);
                let shift = if self.lsb_first { bit % 8 } else { 7 - bit % 8 };
                let on = (values[0] as u32) & 1 != 0;
                *at = if on { *at | (1 << shift) } else { *at & !(1 << shift) };
            }
            DataType::Scalar { ty, size } => {
                let at = base.add(self.pixel_offset(col, row));
                for (k, c) in comps.iter().enumerate() {
                    let raw = float_to_scalar(values[k], ty, *c == Stencil);
                    write_element(at.add(k * size), size, raw, self.swap_bytes);
                }
            }
            DataType::Packed { bits, reversed, size } => {
                let mut raw = 0u32;
                for (k, field) in packed_fields(bits, reversed, size).enumerate() {
                    raw |= (((values[k] * field.max as f64).round() as u32) & field.max) << field.shift;
                }
                write_element(base.add(self.pixel_offset(col, row)), size, raw, self.swap_bytes);
            }
        }
    }
}

/// One bit field of a packed pixel.
struct Field {
    shift: u32,
    max: u32,
}

/// The fields of a packed type in component order.
fn packed_fields(bits: &'static [u32], reversed: bool, size: usize) -> impl Iterator<Item = Field> {
    let total = size as u32 * 8;
    let mut used = 0;
    bits.iter().map(move |&b| {
        let shift = if reversed { used } else { total - used - b };
        used += b;
        Field { shift, max: (1u32 << b) - 1 }
    })
}

unsafe fn read_element(at: *const u8, size: usize, swap: bool) -> u32 {
    let mut bytes = [0u8; 4];
    std::ptr::copy_nonoverlapping(at, bytes.as_mut_ptr(), size);
    if swap {
        bytes[..size].reverse();
    }
    match size {
        1 => bytes[0] as u32,
        2 => u16::from_ne_bytes([bytes[0], bytes[1]]) as u32,
        _ => u32::from_ne_bytes(bytes),
    }
}

unsafe fn write_element(at: *mut u8, size: usize, raw: u32, swap: bool) {
    let mut bytes = match size {
        1 => [raw as u8, 0, 0, 0],
        2 => {
            let b = (raw as u16).to_ne_bytes();
            [b[0], b[1], 0, 0]
        }
        _ => raw.to_ne_bytes(),
    };
    if swap {
        bytes[..size].reverse();
    }
    std::ptr::copy_nonoverlapping(bytes.as_ptr(), at, size);
}

/// A stored element as a float: by value for indices, else normalised (signed types as
/// max(x / (2^(b-1) - 1), -1), the conversion Mesa uses).
fn scalar_to_float(raw: u32, ty: GLenum, index: bool) -> f32 {
    if ty == GL_UNSIGNED_BYTE && !index {
        return unorm8_to_float(raw as u8);
    }
    let (value, max): (f64, f64) = match ty {
        GL_UNSIGNED_BYTE => (raw as u8 as f64, 255.0),
        GL_BYTE => (raw as u8 as i8 as f64, 127.0),
        GL_UNSIGNED_SHORT => (raw as u16 as f64, 65535.0),
        GL_SHORT => (raw as u16 as i16 as f64, 32767.0),
        GL_UNSIGNED_INT => (raw as f64, 4_294_967_295.0),
        GL_INT => (raw as i32 as f64, 2_147_483_647.0),
        _ => return f32::from_bits(raw),
    };
    if index {
        value as f32
    } else {
        ((value / max) as f32).max(-1.0)
    }
}

/// An unsigned byte as softpipe's texture fetch turns it into a float: times 1/255 in single
/// precision (not a division, which differs in the last bit for some values and so can move a
/// blended result by one).
pub fn unorm8_to_float(b: u8) -> f32 {
    b as f32 * (1.0 / 255.0)
}

/// A float as a stored element: indices by value, else scaled to the type's range and rounded
/// to nearest.
fn float_to_scalar(v: f64, ty: GLenum, index: bool) -> u32 {
    let scaled = |max: f64| if index { v } else { (v * max).round() };
    match ty {
        GL_UNSIGNED_BYTE => scaled(255.0) as u8 as u32,
        GL_BYTE => scaled(127.0) as i8 as u8 as u32,
        GL_UNSIGNED_SHORT => scaled(65535.0) as u16 as u32,
        GL_SHORT => scaled(32767.0) as i16 as u16 as u32,
        GL_UNSIGNED_INT => scaled(4_294_967_295.0) as u32,
        GL_INT => scaled(2_147_483_647.0) as i32 as u32,
        _ => (v as f32).to_bits(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout(alignment: i32, row_length: i32, format: GLenum, ty: GLenum, width: i32) -> ImageLayout {
        let store = PixelLayout { alignment, row_length, ..PixelLayout::default() };
        ImageLayout::new(&store, PixelFormat::new(format, ty).expect("valid pair"), width)
    }

    #[test]
    fn rows_are_padded_to_the_alignment_as_gl_section_3_6_4_says() {
        assert_eq!(layout(4, 0, GL_RGB, GL_UNSIGNED_BYTE, 5).row_stride, 16);
        assert_eq!(layout(1, 0, GL_RGB, GL_UNSIGNED_BYTE, 5).row_stride, 15);
        assert_eq!(layout(8, 7, GL_LUMINANCE, GL_UNSIGNED_SHORT, 3).row_stride, 16);
        // Elements at least as large as the alignment are never padded.
        assert_eq!(layout(2, 0, GL_RGB, GL_FLOAT, 3).row_stride, 36);
        // Bitmaps: the bits of a row rounded up to whole alignment units.
        assert_eq!(layout(1, 0, GL_STENCIL_INDEX, GL_BITMAP, 12).row_stride, 2);
        assert_eq!(layout(4, 0, GL_STENCIL_INDEX, GL_BITMAP, 12).row_stride, 4);
    }

    #[test]
    fn packed_types_put_the_first_component_high_unless_reversed() {
        let mut buf = [0u8; 2];
        let plain = layout(1, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 1);
        unsafe { plain.write(buf.as_mut_ptr(), 0, 0, [1.0, 0.0, 0.0, 0.0]) };
        assert_eq!(u16::from_ne_bytes(buf), 0xF800);
        let reversed = layout(1, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV, 1);
        unsafe { reversed.write(buf.as_mut_ptr(), 0, 0, [1.0, 0.0, 0.0, 0.0]) };
        assert_eq!(u16::from_ne_bytes(buf), 0x001F);
        let back = unsafe { reversed.read(buf.as_ptr(), 0, 0) };
        assert_eq!(back[..3], [1.0, 0.0, 0.0]);
    }

    #[test]
    fn format_and_type_mismatches_are_the_errors_gl_names() {
        assert_eq!(PixelFormat::new(GL_RGBA, GL_UNSIGNED_SHORT_5_6_5).err(), Some(GL_INVALID_OPERATION));
        assert_eq!(PixelFormat::new(GL_RGB, GL_BITMAP).err(), Some(GL_INVALID_ENUM));
        assert_eq!(PixelFormat::new(0x1234, GL_UNSIGNED_BYTE).err(), Some(GL_INVALID_ENUM));
        assert_eq!(PixelFormat::new(GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE_3_3_2).err(), Some(GL_INVALID_OPERATION));
    }
}
