//! Fragments of pixel rectangles (glBitmap, glDrawPixels, glCopyPixels): one fragment per
//! pixel with a colour and a depth of its own, through the same per-fragment operations as
//! primitives. Coordinates here are GL window coordinates (row 0 at the bottom).

use super::fragment_ops::{compare_alpha, stencil_and_depth, write_fragment};
use super::{fragment_depth_to_u24, FragmentOps, Framebuffer};

/// What a pixel-rectangle fragment carries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelFragment {
    /// RGBA, clamped to [0, 1] on conversion.
    pub color: [f32; 4],
    /// Window depth in [0, 1].
    pub depth: f32,
}

/// The index of window pixel (x, y) if it is inside the framebuffer and the scissor box.
fn writable_index(fb: &Framebuffer, ops: &FragmentOps, x: i32, y: i32) -> Option<usize> {
    let (w, h) = (fb.width() as i32, fb.height() as i32);
    if x < 0 || y < 0 || x >= w || y >= h {
        return None;
    }
    if let Some(s) = ops.scissor {
        if x < s.x0 || x >= s.x1 || y < s.y0 || y >= s.y1 {
            return None;
        }
    }
    Some(y as usize * w as usize + x as usize)
}

/// Writes one fragment at window pixel (x, y) through the per-fragment operations a primitive's
/// fragment meets after shading: scissor, alpha test, stencil and depth tests against the
/// fragment's depth (converted as a primitive's would be), then blending or the logic op and the
/// colour mask. Fog and polygon stipple do not apply to pixel rectangles here. True when the
/// fragment passed the depth and stencil tests (an occlusion query counts it).
pub fn write_pixel_fragment(fb: &mut Framebuffer, ops: &FragmentOps, x: i32, y: i32, fragment: &PixelFragment) -> bool {
    // After the primitives queued before it.
    fb.finish();
    let Some(idx) = writable_index(fb, ops, x, y) else { return false };
    if let Some((func, reference)) = ops.alpha_test {
        if !compare_alpha(func, fragment.color[3].clamp(0.0, 1.0), reference) {
            return false;
        }
    }
    if !stencil_and_depth(&mut fb.stencil, &mut fb.depth, ops, idx, fragment_depth_to_u24(fragment.depth)) {
        return false;
    }
    write_fragment(&mut fb.color[idx], fragment.color, ops);
    true
}

/// Writes a stencil value at window pixel (x, y) through `write_mask` (glDrawPixels and
/// glCopyPixels of GL_STENCIL_INDEX, which replace stencil values and touch nothing else).
pub fn write_pixel_stencil(fb: &mut Framebuffer, ops: &FragmentOps, x: i32, y: i32, value: u8, write_mask: u8) {
    fb.finish();
    let Some(idx) = writable_index(fb, ops, x, y) else { return };
    let s = &mut fb.stencil[idx];
    *s = (*s & !write_mask) | (value & write_mask);
}
