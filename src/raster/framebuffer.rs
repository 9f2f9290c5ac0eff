//! The pixels a context draws into: RGBA8 colour, 24-bit depth and 8-bit stencil.

use super::{channel_to_u8, clear_depth_to_u24, PixelRect};

/// Row 0 is the bottom row, as in GL window coordinates.
pub struct Framebuffer {
    width: usize,
    height: usize,
    pub color: Vec<[u8; 4]>,
    pub depth: Vec<u32>,
    pub stencil: Vec<u8>,
}

impl Framebuffer {
    pub fn new(width: usize, height: usize) -> Self {
        let n = width * height;
        Framebuffer { width, height, color: vec![[0; 4]; n], depth: vec![0xFF_FFFF; n], stencil: vec![0; n] }
    }

    pub fn width(&self) -> usize {
        self.width
    }

    pub fn height(&self) -> usize {
        self.height
    }

    /// Changes the size; the contents become undefined (here: cleared), as with a resized window.
    pub fn resize(&mut self, width: usize, height: usize) {
        *self = Framebuffer::new(width, height);
    }

    /// The rectangle a clear touches: the whole buffer, cut by the scissor box when it is on.
    fn clear_rect(&self, scissor: Option<PixelRect>) -> PixelRect {
        let full = PixelRect { x0: 0, y0: 0, x1: self.width as i32, y1: self.height as i32 };
        match scissor {
            None => full,
            Some(s) => PixelRect {
                x0: s.x0.clamp(0, full.x1),
                y0: s.y0.clamp(0, full.y1),
                x1: s.x1.clamp(0, full.x1),
                y1: s.y1.clamp(0, full.y1),
            },
        }
    }

    fn for_each_in<T: Copy>(buf: &mut [T], width: usize, r: PixelRect, mut f: impl FnMut(&mut T)) {
        for y in r.y0.max(0)..r.y1 {
            let row = y as usize * width;
            for x in r.x0.max(0)..r.x1 {
                f(&mut buf[row + x as usize]);
            }
        }
    }

    pub fn clear_color(&mut self, rgba: [f32; 4], mask: [bool; 4], scissor: Option<PixelRect>) {
        let value = rgba.map(channel_to_u8);
        let r = self.clear_rect(scissor);
        Self::for_each_in(&mut self.color, self.width, r, |px| {
            for c in 0..4 {
                if mask[c] {
                    px[c] = value[c];
                }
            }
        });
    }

    pub fn clear_depth(&mut self, depth: f64, scissor: Option<PixelRect>) {
        let value = clear_depth_to_u24(depth);
        let r = self.clear_rect(scissor);
        Self::for_each_in(&mut self.depth, self.width, r, |d| *d = value);
    }

    pub fn clear_stencil(&mut self, value: u8, write_mask: u8, scissor: Option<PixelRect>) {
        let r = self.clear_rect(scissor);
        Self::for_each_in(&mut self.stencil, self.width, r, |s| *s = (*s & !write_mask) | (value & write_mask));
    }

    /// The colour of pixel (x, y), or `None` outside the buffer.
    pub fn pixel(&self, x: usize, y: usize) -> Option<[u8; 4]> {
        (x < self.width && y < self.height).then(|| self.color[y * self.width + x])
    }
}
