//! What a display window shows: the frame the program last presented, as the window system
//! takes it (0x00RRGGBB, rows top first), kept so that the window can be drawn again (when it
//! is uncovered, resized, or a menu over it changes) without asking the program.

use crate::image::RgbaImage;

/// A presented frame in the window system's layout.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Picture {
    pub width: usize,
    pub height: usize,
    /// 0x00RRGGBB, rows top first.
    pub pixels: Vec<u32>,
}

impl Picture {
    /// A frame as an image (rows top first); alpha is not shown, as on a screen.
    pub fn from_image(image: &RgbaImage) -> Picture {
        let pixels = image.pixels().map(|[r, g, b, _]| (r as u32) << 16 | (g as u32) << 8 | b as u32).collect();
        Picture { width: image.width() as usize, height: image.height() as usize, pixels }
    }

    /// Copies the picture into a window buffer of `width` pixels a row, at its top-left corner,
    /// and black where the window is larger (a resize the program has not drawn yet).
    pub fn copy_into(&self, buffer: &mut [u32], width: usize) {
        let copied = self.width.min(width);
        for (y, out) in buffer.chunks_exact_mut(width.max(1)).enumerate() {
            if y < self.height && copied > 0 {
                out[..copied].copy_from_slice(&self.pixels[y * self.width..y * self.width + copied]);
                out[copied..].fill(0);
            } else {
                out.fill(0);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn images_lose_their_alpha() {
        // Top row red, bottom row green (alpha 0, never shown).
        let rgba = vec![255, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0];
        let picture = Picture::from_image(&RgbaImage::from_rgba(2, 2, rgba).unwrap());
        assert_eq!(picture.pixels, vec![0xFF0000, 0xFF0000, 0x00FF00, 0x00FF00]);
    }

    #[test]
    fn a_larger_window_is_black_beyond_the_picture() {
        let picture = Picture { width: 1, height: 1, pixels: vec![0xABCDEF] };
        let mut buffer = vec![7u32; 4];
        picture.copy_into(&mut buffer, 2);
        assert_eq!(buffer, vec![0xABCDEF, 0, 0, 0]);
    }
}
