//! Images as glint reads and writes them: RGBA8, top row first.
//!
//! - [`RgbaImage`]: the pixel container (and conversion from GL's bottom-row-first order);
//! - [`png`] / [`ppm`]: file formats (PNG through the `png` crate, binary PPM P6 by hand);
//! - [`diff`]: pixel-by-pixel comparison, the figures `glint diff` prints, and the heat map.

pub mod diff;
pub mod png;
pub mod ppm;

use std::path::Path;

/// An 8-bit RGBA image stored row by row, top row first, 4 bytes per pixel.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RgbaImage {
    width: u32,
    height: u32,
    pixels: Vec<u8>,
}

impl RgbaImage {
    /// A fully transparent black image.
    pub fn new(width: u32, height: u32) -> RgbaImage {
        RgbaImage { width, height, pixels: vec![0; byte_len(width, height)] }
    }

    /// Wraps `pixels` (top row first, RGBA8); fails when the length does not match the size.
    pub fn from_rgba(width: u32, height: u32, pixels: Vec<u8>) -> Result<RgbaImage, String> {
        if pixels.len() != byte_len(width, height) {
            return Err(format!(
                "{}x{} RGBA image needs {} bytes, got {}",
                width,
                height,
                byte_len(width, height),
                pixels.len()
            ));
        }
        Ok(RgbaImage { width, height, pixels })
    }

    /// Builds an image from rows stored bottom row first, as glReadPixels returns them.
    pub fn from_bottom_up_rgba(width: u32, height: u32, pixels: &[u8]) -> Result<RgbaImage, String> {
        let image = RgbaImage::from_rgba(width, height, pixels.to_vec())?;
        Ok(image.flipped_vertically())
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    /// The RGBA bytes, top row first.
    pub fn as_bytes(&self) -> &[u8] {
        &self.pixels
    }

    pub fn into_bytes(self) -> Vec<u8> {
        self.pixels
    }

    /// The pixel at column `x`, row `y` counted from the top. Panics when out of bounds.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = self.offset(x, y);
        [self.pixels[i], self.pixels[i + 1], self.pixels[i + 2], self.pixels[i + 3]]
    }

    /// Sets the pixel at column `x`, row `y` counted from the top. Panics when out of bounds.
    pub fn set_pixel(&mut self, x: u32, y: u32, rgba: [u8; 4]) {
        let i = self.offset(x, y);
        self.pixels[i..i + 4].copy_from_slice(&rgba);
    }

    /// Iterates over the pixels in storage order (top row first, left to right).
    pub fn pixels(&self) -> impl Iterator<Item = [u8; 4]> + '_ {
        self.pixels.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]])
    }

    /// The same image upside down (turns GL's bottom-up rows into top-down ones and back).
    pub fn flipped_vertically(&self) -> RgbaImage {
        let row = self.width as usize * 4;
        let mut pixels = Vec::with_capacity(self.pixels.len());
        if row > 0 {
            for source_row in self.pixels.chunks_exact(row).rev() {
                pixels.extend_from_slice(source_row);
            }
        }
        RgbaImage { width: self.width, height: self.height, pixels }
    }

    /// Writes the image as PNG, or as binary PPM when the file name ends in `.ppm`
    /// (PPM has no alpha channel; it is dropped).
    pub fn save(&self, path: &Path) -> Result<(), String> {
        let bytes = match ImageFormat::of_path(path) {
            ImageFormat::Png => png::encode(self)?,
            ImageFormat::Ppm => ppm::encode(self),
        };
        std::fs::write(path, bytes).map_err(|e| format!("cannot write {}: {}", path.display(), e))
    }

    /// Reads a PNG or binary PPM file, recognised by its first bytes rather than its name.
    pub fn load(path: &Path) -> Result<RgbaImage, String> {
        let bytes =
            std::fs::read(path).map_err(|e| format!("cannot read {}: {}", path.display(), e))?;
        let decoded = if bytes.starts_with(ppm::MAGIC) {
            ppm::decode(&bytes)
        } else {
            png::decode(&bytes)
        };
        decoded.map_err(|e| format!("{}: {}", path.display(), e))
    }

    fn offset(&self, x: u32, y: u32) -> usize {
        assert!(x < self.width && y < self.height, "pixel ({x}, {y}) outside {}x{}", self.width, self.height);
        (y as usize * self.width as usize + x as usize) * 4
    }
}

/// The file formats glint writes, chosen by file name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    Png,
    Ppm,
}

impl ImageFormat {
    /// PPM for names ending in `.ppm` (any case), PNG for everything else.
    pub fn of_path(path: &Path) -> ImageFormat {
        let is_ppm = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("ppm"));
        if is_ppm {
            ImageFormat::Ppm
        } else {
            ImageFormat::Png
        }
    }
}

fn byte_len(width: u32, height: u32) -> usize {
    width as usize * height as usize * 4
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small image whose every pixel differs from every other one.
    pub(crate) fn gradient(width: u32, height: u32) -> RgbaImage {
        let mut image = RgbaImage::new(width, height);
        for y in 0..height {
            for x in 0..width {
                image.set_pixel(x, y, [(x * 40) as u8, (y * 50) as u8, (x + y) as u8, 200 + x as u8]);
            }
        }
        image
    }

    #[test]
    fn pixels_are_addressed_from_the_top_row() {
        let image = RgbaImage::from_rgba(2, 2, (0..16).collect()).unwrap();
        assert_eq!(image.pixel(0, 0), [0, 1, 2, 3]);
        assert_eq!(image.pixel(1, 0), [4, 5, 6, 7]);
        assert_eq!(image.pixel(0, 1), [8, 9, 10, 11]);
    }

    #[test]
    fn bottom_up_rows_are_flipped() {
        // glReadPixels order: the first row in memory is the bottom row of the picture.
        let bottom_up: Vec<u8> = [[1u8; 4], [1; 4], [2; 4], [2; 4]].concat();
        let image = RgbaImage::from_bottom_up_rgba(2, 2, &bottom_up).unwrap();
        assert_eq!(image.pixel(0, 0), [2; 4]);
        assert_eq!(image.pixel(1, 1), [1; 4]);
        // With an odd number of rows the middle one stays where it is.
        let odd = RgbaImage::from_bottom_up_rgba(1, 3, &[[1u8; 4], [2; 4], [3; 4]].concat()).unwrap();
        assert_eq!([0, 1, 2].map(|y| odd.pixel(0, y)), [[3; 4], [2; 4], [1; 4]]);
    }

    #[test]
    fn wrong_buffer_length_is_an_error() {
        assert!(RgbaImage::from_rgba(3, 2, vec![0; 23]).is_err());
    }

    #[test]
    fn empty_images_are_allowed() {
        let image = RgbaImage::new(0, 5);
        assert_eq!(image.flipped_vertically(), image);
    }

    #[test]
    fn format_follows_the_extension() {
        assert_eq!(ImageFormat::of_path(Path::new("a/frame.PPM")), ImageFormat::Ppm);
        assert_eq!(ImageFormat::of_path(Path::new("frame.png")), ImageFormat::Png);
        assert_eq!(ImageFormat::of_path(Path::new("frame")), ImageFormat::Png);
    }

    #[test]
    fn save_and_load_round_trip_both_formats() {
        let dir = std::env::temp_dir().join(format!("glint-image-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let image = gradient(5, 3);
        let png_path = dir.join("a.png");
        image.save(&png_path).unwrap();
        assert_eq!(RgbaImage::load(&png_path).unwrap(), image);

        let ppm_path = dir.join("a.ppm");
        image.save(&ppm_path).unwrap();
        let loaded = RgbaImage::load(&ppm_path).unwrap();
        for (got, want) in loaded.pixels().zip(image.pixels()) {
            assert_eq!(got, [want[0], want[1], want[2], 255], "PPM keeps RGB and reads alpha as opaque");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
