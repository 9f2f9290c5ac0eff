//! Pixel rectangles drawn at the raster position: glBitmap, glDrawPixels and glCopyPixels, with
//! glPixelZoom and glPixelTransfer's scale, bias, shift and offset, their fragments textured
//! at the raster position's texture coordinates.
//!
//! softpipe draws these as a screen-aligned quad textured with the image, so a pixel is written
//! when its centre lies in the zoomed rectangle (left and top edges in, right and bottom edges
//! out in its y-down raster space: in GL's y-up space a centre on the lower edge is out, one on
//! the upper edge in), and takes the image pixel under that centre.

use super::pixel_formats::{unorm8_to_float, Component, ImageLayout, PixelFormat};
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::context::get::Values;
use crate::raster::{write_pixel_fragment, write_pixel_stencil, PixelFragment, DEPTH_MAX, MAX_VARYINGS};
use crate::vertex::texturing::RectangleTexturing;
use super::pixels::{inside_framebuffer, PixelLayout};
use std::ffi::c_void;
use std::ops::Range;
use std::sync::Arc;

/// `fragment` textured by `texturing`, if any.
fn textured(texturing: &Option<RectangleTexturing>, fragment: PixelFragment) -> PixelFragment {
    match texturing {
        Some(texturing) => PixelFragment { color: texturing.apply(fragment.color), ..fragment },
        None => fragment,
    }
}

/// glPixelTransfer and glPixelZoom state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelTransfer {
    pub zoom: [f32; 2],
    /// RGBA scale and bias.
    pub scale: [f32; 4],
    pub bias: [f32; 4],
    pub depth_scale: f32,
    pub depth_bias: f32,
    pub index_shift: i32,
    pub index_offset: i32,
    pub map_color: bool,
    pub map_stencil: bool,
}

impl Default for PixelTransfer {
    fn default() -> Self {
        PixelTransfer {
            zoom: [1.0, 1.0],
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth_scale: 1.0,
            depth_bias: 0.0,
            index_shift: 0,
            index_offset: 0,
            map_color: false,
            map_stencil: false,
        }
    }
}

impl PixelTransfer {
    /// Scale and bias, then the clamp to [0, 1] of a fixed-point framebuffer.
    pub fn color(&self, rgba: [f32; 4]) -> [f32; 4] {
        std::array::from_fn(|i| (rgba[i] * self.scale[i] + self.bias[i]).clamp(0.0, 1.0))
    }

    pub fn depth(&self, z: f64) -> f64 {
        (z * self.depth_scale as f64 + self.depth_bias as f64).clamp(0.0, 1.0)
    }

    /// Index shift (left for positive, right for negative) and offset.
    pub fn stencil(&self, index: i64) -> i64 {
        let shifted = match self.index_shift {
            s if s >= 0 => index.checked_shl(s as u32).unwrap_or(0),
            s => index >> (-s).min(63),
        };
        shifted.wrapping_add(self.index_offset as i64)
    }
}

/// A client image copied out of the program's memory when the call that names it is made (GL
/// unpacks a compiled glBitmap or glDrawPixels image at compile time).
#[derive(Clone, Debug, PartialEq)]
pub struct ClientImage {
    layout: ImageLayout,
    bytes: Arc<[u8]>,
    /// The pixels it holds, `width` x `height`.
    width: usize,
    height: usize,
}

impl ClientImage {
    /// Copies the `width` x `height` image of `format` at `pixels` as `store` lays it out; None
    /// for a null pointer, an empty image or one whose size overflows.
    ///
    /// # Safety
    /// `pixels` must hold the image as `store` lays it out (or be null).
    pub unsafe fn copy(store: &PixelLayout, format: PixelFormat, width: i32, height: i32, pixels: *const c_void) -> Option<ClientImage> {
        if pixels.is_null() || width <= 0 || height <= 0 {
            return None;
        }
        let layout = ImageLayout::new(store, format, width);
        let (layout, bytes) = layout.copy_image(pixels as *const u8, width as usize, height as usize)?;
        Some(ClientImage { layout, bytes: bytes.into(), width: width as usize, height: height as usize })
    }

    /// Copies the `size` (width, height, depth) 3D image of `format` at `pixels` as `store`
    /// lays it out, its images GL_*_IMAGE_HEIGHT rows apart after GL_*_SKIP_IMAGES of them:
    /// the slices one below the other, each `size[1]` rows. None as for [`Self::copy`], or
    /// when the copy cannot be allocated.
    ///
    /// # Safety
    /// `pixels` must hold the image as `store` lays it out (or be null).
    pub unsafe fn copy_volume(store: &PixelLayout, format: PixelFormat, size: [i32; 3], pixels: *const c_void) -> Option<ClientImage> {
        let [width, height, depth] = size;
        if pixels.is_null() || width <= 0 || height <= 0 || depth <= 0 {
            return None;
        }
        let image_rows = if store.image_height > 0 { store.image_height } else { height } as usize;
        let mut bytes: Vec<u8> = Vec::new();
        let mut tight = None;
        for slice in 0..depth as usize {
            let skip_rows = (store.skip_images.max(0) as usize + slice).checked_mul(image_rows)?.checked_add(store.skip_rows.max(0) as usize)?;
            let store = PixelLayout { skip_rows: i32::try_from(skip_rows).ok()?, ..*store };
            let (layout, slice_bytes) = ImageLayout::new(&store, format, width).copy_image(pixels as *const u8, width as usize, height as usize)?;
            bytes.try_reserve(slice_bytes.len()).ok()?;
            bytes.extend_from_slice(&slice_bytes);
            tight = Some(layout);
        }
        Some(ClientImage { layout: tight?, bytes: bytes.into(), width: width as usize, height: height as usize * depth as usize })
    }

    /// The pixel at (col, row), as [`ImageLayout::read`] gives it (zeros outside the image).
    pub fn read(&self, col: usize, row: usize) -> [f32; 4] {
        if col >= self.width || row >= self.height {
            return [0.0; 4];
        }
        // SAFETY: the copy holds every pixel of the image, and (col, row) is one of them.
        unsafe { self.layout.read(self.bytes.as_ptr(), col, row) }
    }
}

/// glBitmap's arguments with its image copied.
#[derive(Clone, Debug, PartialEq)]
pub struct BitmapImage {
    pub width: i32,
    pub height: i32,
    pub origin: [f32; 2],
    pub moves: [f32; 2],
    pub image: Option<ClientImage>,
}

/// glDrawPixels' arguments with its image copied.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelImage {
    pub width: i32,
    pub height: i32,
    /// The format and type, or the error they give.
    pub format: Result<PixelFormat, GLenum>,
    /// GL_COLOR_INDEX: the image holds indices, read as stencil indices are.
    pub color_index: bool,
    pub image: Option<ClientImage>,
}

impl Context {
    /// glBitmap's image, read now under the unpack state.
    ///
    /// # Safety
    /// `bitmap` must hold the image as the unpack state lays it out (or be null).
    pub unsafe fn read_bitmap(&self, width: i32, height: i32, origin: [f32; 2], moves: [f32; 2], bitmap: *const u8) -> BitmapImage {
        let image = PixelFormat::new(GL_STENCIL_INDEX, GL_BITMAP)
            .ok()
            .filter(|_| !self.refuses_here())
            .and_then(|format| ClientImage::copy(&self.pixel_store.unpack, format, width, height, bitmap as *const c_void));
        BitmapImage { width, height, origin, moves, image }
    }

    /// glDrawPixels' image, read now under the unpack state.
    ///
    /// # Safety
    /// `pixels` must hold the image as the unpack state lays it out (or be null).
    pub unsafe fn read_pixel_image(&self, width: i32, height: i32, format: GLenum, ty: GLenum, pixels: *const c_void) -> PixelImage {
        let color_index = format == GL_COLOR_INDEX;
        let format = PixelFormat::new(if color_index { GL_STENCIL_INDEX } else { format }, ty);
        let image = format.ok().filter(|_| !self.refuses_here()).and_then(|f| ClientImage::copy(&self.pixel_store.unpack, f, width, height, pixels));
        PixelImage { width, height, format, color_index, image }
    }
}

/// The RGBA colour of a client pixel's colour `values` of `components`: luminance spreads to
/// R, G and B, missing colour components are 0 and a missing alpha 1 (GL 1.4 section 3.6.5).
pub fn client_rgba(components: &[Component], values: [f32; 4]) -> [f32; 4] {
    let mut rgba = [0.0, 0.0, 0.0, 1.0];
    for (c, v) in components.iter().zip(values) {
        match c {
            Component::Red => rgba[0] = v,
            Component::Green => rgba[1] = v,
            Component::Blue => rgba[2] = v,
            Component::Alpha => rgba[3] = v,
            _ => rgba[..3].fill(v),
        }
    }
    rgba
}

/// What a source pixel of a rectangle turns into.
/// GL_EXT_packed_depth_stencil's format (GL 3.0; Mesa accepts it in glCopyPixels); from glext.h.
const GL_DEPTH_STENCIL: GLenum = 0x84F9;

enum SourcePixel {
    Fragment(PixelFragment),
    Stencil(u8),
    /// glCopyPixels(GL_DEPTH_STENCIL)'s.
    DepthStencil(PixelFragment, u8),
}

/// The pixels `lo <= i < hi` whose centres lie in [a, b) (`upper_edge_in`: in (a, b]), in
/// i64 so that a rectangle zoomed past the largest int still ends where it ends.
fn covered_pixels(a: f32, b: f32, upper_edge_in: bool) -> (i64, i64) {
    let (a, b) = if a <= b { (a, b) } else { (b, a) };
    let (a, b) = (a as f64 - 0.5, b as f64 - 0.5);
    if upper_edge_in {
        ((a.floor() as i64).saturating_add(1), (b.floor() as i64).saturating_add(1))
    } else {
        (a.ceil() as i64, b.ceil() as i64)
    }
}

/// The image pixel along one axis whose zoomed footprint holds `centre`. A centre exactly on
/// the boundary of two image pixels (fractional zooms) is where softpipe's choice depends on the
/// last bits of its texture-coordinate interpolation, which this does not reproduce.
fn image_index(centre: f32, origin: f32, zoom: f32, n: i32) -> usize {
    let at = (centre - origin) / zoom;
    (at.floor() as i32).clamp(0, n - 1) as usize
}

impl Context {
    pub fn pixel_zoom(&mut self, x: f32, y: f32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.pixel_transfer.zoom = [x, y];
    }

    /// glPixelTransfer{f,i}.
    pub fn set_pixel_transfer(&mut self, pname: GLenum, value: f32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let t = &mut self.pixel_transfer;
        match pname {
            GL_RED_SCALE => t.scale[0] = value,
            GL_GREEN_SCALE => t.scale[1] = value,
            GL_BLUE_SCALE => t.scale[2] = value,
            GL_ALPHA_SCALE => t.scale[3] = value,
            GL_RED_BIAS => t.bias[0] = value,
            GL_GREEN_BIAS => t.bias[1] = value,
            GL_BLUE_BIAS => t.bias[2] = value,
            GL_ALPHA_BIAS => t.bias[3] = value,
            GL_DEPTH_SCALE => t.depth_scale = value,
            GL_DEPTH_BIAS => t.depth_bias = value,
            GL_INDEX_SHIFT => t.index_shift = value.round() as i32,
            GL_INDEX_OFFSET => t.index_offset = value.round() as i32,
            GL_MAP_COLOR => t.map_color = value != 0.0,
            GL_MAP_STENCIL => t.map_stencil = value != 0.0,
            _ => return self.record_error(GL_INVALID_ENUM),
        }
        if t.map_color || t.map_stencil {
            crate::gl::report_once("GL_MAP_COLOR / GL_MAP_STENCIL are accepted but pixel maps are not applied");
        }
    }

    /// The glGet values of the pixel transfer and zoom state.
    pub fn get_pixel_transfer(&self, pname: GLenum) -> Option<Values> {
        let t = &self.pixel_transfer;
        let f = |v: f32| Some(Values::floats(&[v]));
        match pname {
            GL_ZOOM_X => f(t.zoom[0]),
            GL_ZOOM_Y => f(t.zoom[1]),
            GL_RED_SCALE => f(t.scale[0]),
            GL_GREEN_SCALE => f(t.scale[1]),
            GL_BLUE_SCALE => f(t.scale[2]),
            GL_ALPHA_SCALE => f(t.scale[3]),
            GL_RED_BIAS => f(t.bias[0]),
            GL_GREEN_BIAS => f(t.bias[1]),
            GL_BLUE_BIAS => f(t.bias[2]),
            GL_ALPHA_BIAS => f(t.bias[3]),
            GL_DEPTH_SCALE => f(t.depth_scale),
            GL_DEPTH_BIAS => f(t.depth_bias),
            GL_INDEX_SHIFT => Some(Values::ints(&[t.index_shift])),
            GL_INDEX_OFFSET => Some(Values::ints(&[t.index_offset])),
            GL_MAP_COLOR => Some(Values::bools(&[t.map_color])),
            GL_MAP_STENCIL => Some(Values::bools(&[t.map_stencil])),
            _ => None,
        }
    }

    /// The per-fragment operations of pixel rectangles: those of primitives without fog or
    /// polygon stipple.
    fn pixel_fragment_ops(&self) -> crate::raster::FragmentOps {
        let ops = self.fragment_ops(None);
        crate::raster::FragmentOps { fog: None, polygon_stipple: None, ..ops }
    }

    /// Writes a pixel rectangle's fragment; an active occlusion query counts it when it passes
    /// the depth and stencil tests.
    fn write_counted_fragment(&mut self, ops: &crate::raster::FragmentOps, x: i32, y: i32, fragment: &PixelFragment) {
        if write_pixel_fragment(&mut self.framebuffer, ops, x, y, fragment) {
            self.queries.count_samples(1);
        }
    }

    /// A fragment with the raster position's colour and depth.
    fn raster_fragment(&self) -> PixelFragment {
        PixelFragment { color: self.raster.color.to_array(), depth: self.raster.window.z }
    }

    /// How a pixel rectangle's fragments are textured, at the raster position's texture
    /// coordinates; `None` when no unit textures.
    fn rectangle_texturing(&self) -> Option<RectangleTexturing> {
        if self.texturing_units() == 0 {
            return None;
        }
        let mut coords = [0.0; MAX_VARYINGS];
        for (unit, texcoords) in self.raster.texcoords.iter().enumerate() {
            coords[4 * unit..4 * unit + 4].copy_from_slice(&texcoords.to_array());
        }
        let at = std::array::from_fn(|unit| Some(4 * unit));
        Some(RectangleTexturing::new(self.texturing_stages(&at), &coords))
    }

    /// glBitmap: a fragment of the raster colour for every set bit, the image's lower left corner
    /// at floor(raster position - origin); then the raster position moves by (xmove, ymove).
    pub fn bitmap(&mut self, bitmap: BitmapImage) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let BitmapImage { width, height, origin, moves, image } = bitmap;
        if width < 0 || height < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        if !self.raster.valid {
            return;
        }
        if let Some(image) = image {
            // Mesa's nudge, so that a raster position a rounding error below an integer still
            // lands on that pixel.
            const EPSILON: f32 = 0.0001;
            let x0 = (self.raster.window.x + EPSILON - origin[0]).floor() as i32;
            let y0 = (self.raster.window.y + EPSILON - origin[1]).floor() as i32;
            let fragment = textured(&self.rectangle_texturing(), self.raster_fragment());
            let ops = self.pixel_fragment_ops();
            let (fw, fh) = (self.framebuffer.width() as i64, self.framebuffer.height() as i64);
            let (cols, rows) = inside_framebuffer(x0, y0, width, height, fw, fh);
            for row in rows {
                for col in cols.clone() {
                    if image.read(col as usize, row as usize)[0] != 0.0 {
                        self.write_counted_fragment(&ops, x0 + col as i32, y0 + row as i32, &fragment);
                    }
                }
            }
        }
        self.advance_raster_pos(moves[0], moves[1]);
    }

    /// Writes a `width` x `height` rectangle at the raster position, zoomed, taking each pixel
    /// from `source(col, row)`.
    fn draw_rectangle(&mut self, width: i32, height: i32, mut source: impl FnMut(&Self, usize, usize) -> Option<SourcePixel>) {
        let [zx, zy] = self.pixel_transfer.zoom;
        let (x0, y0) = (self.raster.window.x, self.raster.window.y);
        let (x1, y1) = (x0 + width as f32 * zx, y0 + height as f32 * zy);
        // A rectangle with no finite far corner (a NaN or infinite zoom) draws nothing, as in Mesa.
        if !(x1.is_finite() && y1.is_finite()) {
            return;
        }
        let (cols_lo, cols_hi) = covered_pixels(x0, x1, false);
        let (rows_lo, rows_hi) = covered_pixels(y0, y1, true);
        let (fw, fh) = (self.framebuffer.width() as i64, self.framebuffer.height() as i64);
        let ops = self.pixel_fragment_ops();
        let stencil_mask = self.stencil_write_mask();
        let texturing = self.rectangle_texturing();
        for y in rows_lo.max(0)..rows_hi.min(fh) {
            let y = y as i32;
            let row = image_index(y as f32 + 0.5, y0, zy, height);
            for x in cols_lo.max(0)..cols_hi.min(fw) {
                let x = x as i32;
                let col = image_index(x as f32 + 0.5, x0, zx, width);
                match source(self, col, row) {
                    Some(SourcePixel::Fragment(f)) => self.write_counted_fragment(&ops, x, y, &textured(&texturing, f)),
                    Some(SourcePixel::Stencil(s)) => write_pixel_stencil(&mut self.framebuffer, &ops, x, y, s, stencil_mask),
                    Some(SourcePixel::DepthStencil(f, s)) => {
                        self.write_counted_fragment(&ops, x, y, &textured(&texturing, f));
                        write_pixel_stencil(&mut self.framebuffer, &ops, x, y, s, stencil_mask);
                    }
                    None => {}
                }
            }
        }
    }

    /// The fragment (or stencil value) that client pixel `values` of `components` becomes.
    fn unpacked_pixel(&self, components: &[Component], values: [f32; 4]) -> SourcePixel {
        let t = &self.pixel_transfer;
        match components {
            [Component::Depth] => {
                let depth = t.depth(values[0] as f64) as f32;
                SourcePixel::Fragment(PixelFragment { depth, ..self.raster_fragment() })
            }
            [Component::Stencil] => SourcePixel::Stencil(t.stencil(values[0] as i64) as u8),
            [Component::Depth, Component::Stencil] => {
                let depth = t.depth(values[0] as f64) as f32;
                SourcePixel::DepthStencil(PixelFragment { depth, ..self.raster_fragment() }, t.stencil(values[1] as i64) as u8)
            }
            _ => SourcePixel::Fragment(PixelFragment { color: t.color(client_rgba(components, values)), depth: self.raster.window.z }),
        }
    }

    /// glDrawPixels of an image read when the call was made.
    pub fn draw_pixels(&mut self, pixels: PixelImage) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let PixelImage { width, height, format, color_index, image } = pixels;
        let format = match format {
            Ok(f) => f,
            Err(error) => return self.record_error(error),
        };
        if width < 0 || height < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        let Some(image) = image.filter(|_| self.raster.valid && width > 0 && height > 0) else { return };
        if color_index {
            // An RGBA framebuffer takes indices through the GL_PIXEL_MAP_I_TO_* maps, whose
            // one entry is 0 unless glPixelMap (not implemented) changed it: as in Mesa, every
            // index draws (0, 0, 0, 0).
            let fragment = PixelFragment { color: [0.0; 4], depth: self.raster.window.z };
            return self.draw_rectangle(width, height, |_, _, _| Some(SourcePixel::Fragment(fragment)));
        }
        self.draw_rectangle(width, height, |ctx, col, row| Some(ctx.unpacked_pixel(format.components, image.read(col, row))));
    }

    /// glCopyPixels: the framebuffer rectangle at (x, y) drawn again at the raster position, as
    /// if read with glReadPixels and drawn with glDrawPixels. Source pixels outside the
    /// framebuffer (undefined in GL) are not drawn.
    pub fn copy_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, ty: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let components: &'static [Component] = match ty {
            GL_COLOR => &[Component::Red, Component::Green, Component::Blue, Component::Alpha],
            GL_DEPTH => &[Component::Depth],
            GL_STENCIL => &[Component::Stencil],
            // GL_EXT_packed_depth_stencil: both, each pixel a depth fragment then a stencil value.
            GL_DEPTH_STENCIL => &[Component::Depth, Component::Stencil],
            _ => return self.record_error(GL_INVALID_ENUM),
        };
        if width < 0 || height < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        if !self.raster.valid {
            return;
        }
        // Queued primitives are drawn before the framebuffer is read.
        self.framebuffer.finish();
        let snapshot = self.read_rectangle(x, y, width, height, components);
        self.draw_rectangle(width, height, |ctx, col, row| snapshot.get(col, row).map(|values| ctx.unpacked_pixel(components, values)));
    }

    /// The framebuffer's values of the part of a rectangle inside the framebuffer, as
    /// glDrawPixels would receive them from a float image.
    fn read_rectangle(&self, x: i32, y: i32, width: i32, height: i32, components: &[Component]) -> RectangleSnapshot {
        let fb = &self.framebuffer;
        let fw = fb.width() as i64;
        let (cols, rows) = inside_framebuffer(x, y, width, height, fw, fb.height() as i64);
        let mut values = Vec::with_capacity(cols.clone().count() * rows.clone().count());
        for row in rows.clone() {
            for col in cols.clone() {
                let idx = ((y as i64 + row) * fw + x as i64 + col) as usize;
                values.push(match components {
                    [Component::Depth] => [(fb.depth[idx] as f64 / DEPTH_MAX as f64) as f32, 0.0, 0.0, 0.0],
                    [Component::Stencil] => [fb.stencil[idx] as f32, 0.0, 0.0, 0.0],
                    [Component::Depth, Component::Stencil] => [(fb.depth[idx] as f64 / DEPTH_MAX as f64) as f32, fb.stencil[idx] as f32, 0.0, 0.0],
                    _ => fb.color[idx].map(unorm8_to_float),
                });
            }
        }
        RectangleSnapshot { cols, rows, values }
    }
}

/// What glCopyPixels read: the values of the columns and rows (counted from the copied
/// rectangle's corner) that were inside the framebuffer, so that its size follows the window
/// however large the requested rectangle.
struct RectangleSnapshot {
    cols: Range<i64>,
    rows: Range<i64>,
    values: Vec<[f32; 4]>,
}

impl RectangleSnapshot {
    /// The values at (col, row) of the copied rectangle; None where it was outside.
    fn get(&self, col: usize, row: usize) -> Option<[f32; 4]> {
        let (col, row) = (col as i64, row as i64);
        if !self.cols.contains(&col) || !self.rows.contains(&row) {
            return None;
        }
        let width = self.cols.end - self.cols.start;
        Some(self.values[((row - self.rows.start) * width + col - self.cols.start) as usize])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4;

    /// A bitmap's fragments are textured at the raster position's texture coordinates, as GL
    /// says (softpipe departs: docs/differences.md), so every set bit takes the same texel.
    #[test]
    fn a_bitmap_is_textured_at_the_raster_texture_coordinates() {
        let mut c = Context::new(4, 4);
        let texels: Vec<u8> = (0..4u8).flat_map(|i| [60 * i, 200, 100, 255]).collect();
        // SAFETY: the image is 2x2 RGBA texels.
        let image = unsafe { c.read_tex_image(2, GL_TEXTURE_2D, 0, GL_RGBA as i32, [2, 2, 1], 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.as_ptr().cast()) };
        c.tex_image(image);
        c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &[GL_NEAREST as f32]);
        c.tex_parameter(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &[GL_NEAREST as f32]);
        c.set_capability(GL_TEXTURE_2D, true);
        c.raster.texcoords[0] = Vec4::new(0.75, 0.75, 0.0, 1.0);
        let bits = [0xFFu8; 8];
        // SAFETY: two rows of one byte, 4-byte aligned.
        let bitmap = unsafe { c.read_bitmap(2, 2, [0.0; 2], [0.0; 2], bits.as_ptr()) };
        c.bitmap(bitmap);
        c.framebuffer.finish();
        let texel = [180, 200, 100, 255];
        assert_eq!([c.framebuffer.color[0], c.framebuffer.color[1], c.framebuffer.color[4], c.framebuffer.color[5]], [texel; 4]);
        assert_eq!(c.take_error(), GL_NO_ERROR);
    }
}
