//! Binary PPM (P6): a text header, then RGB bytes, top row first. There is no alpha channel:
//! writing drops it, reading makes every pixel opaque.

use super::RgbaImage;

/// The first two bytes of every binary PPM file.
pub const MAGIC: &[u8] = b"P6";

/// Encodes the image as `P6`, maxval 255.
pub fn encode(image: &RgbaImage) -> Vec<u8> {
    let mut bytes = format!("P6\n{} {}\n255\n", image.width(), image.height()).into_bytes();
    bytes.reserve(image.width() as usize * image.height() as usize * 3);
    for [r, g, b, _] in image.pixels() {
        bytes.extend_from_slice(&[r, g, b]);
    }
    bytes
}

/// Decodes a `P6` file with a maxval of at most 255 (one byte per sample), scaling samples to
/// the 0..=255 range when the maxval is smaller.
pub fn decode(bytes: &[u8]) -> Result<RgbaImage, String> {
    let mut header = HeaderReader { bytes, position: 0 };
    if header.token()? != "P6" {
        return Err("not a binary PPM (P6) file".to_string());
    }
    let width: u32 = header.number("width")?;
    let height: u32 = header.number("height")?;
    let maxval: u32 = header.number("maxval")?;
    if maxval == 0 || maxval > 255 {
        return Err(format!("PPM maxval {maxval} is not supported (1..=255)"));
    }
    // Exactly one whitespace byte separates the header from the samples.
    let data = bytes.get(header.position + 1..).unwrap_or(&[]);
    let expected = width as usize * height as usize * 3;
    if data.len() < expected {
        return Err(format!("PPM data is {} bytes, {}x{} needs {}", data.len(), width, height, expected));
    }
    let scale = |sample: u8| ((sample as u32 * 255 + maxval / 2) / maxval).min(255) as u8;
    let mut rgba = Vec::with_capacity(width as usize * height as usize * 4);
    for rgb in data[..expected].chunks_exact(3) {
        rgba.extend_from_slice(&[scale(rgb[0]), scale(rgb[1]), scale(rgb[2]), 255]);
    }
    RgbaImage::from_rgba(width, height, rgba)
}

/// Reads whitespace-separated header tokens, skipping `#` comments.
struct HeaderReader<'a> {
    bytes: &'a [u8],
    position: usize,
}

impl HeaderReader<'_> {
    fn token(&mut self) -> Result<String, String> {
        self.skip_whitespace_and_comments();
        let start = self.position;
        while self.position < self.bytes.len() && !self.bytes[self.position].is_ascii_whitespace() {
            self.position += 1;
        }
        if start == self.position {
            return Err("PPM header ends early".to_string());
        }
        Ok(String::from_utf8_lossy(&self.bytes[start..self.position]).into_owned())
    }

    fn number(&mut self, what: &str) -> Result<u32, String> {
        let token = self.token()?;
        token.parse().map_err(|_| format!("PPM {what} {token:?} is not a number"))
    }

    fn skip_whitespace_and_comments(&mut self) {
        while let Some(&byte) = self.bytes.get(self.position) {
            if byte == b'#' {
                while self.bytes.get(self.position).is_some_and(|&b| b != b'\n') {
                    self.position += 1;
                }
            } else if byte.is_ascii_whitespace() {
                self.position += 1;
            } else {
                break;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_is_the_standard_one() {
        let image = RgbaImage::from_rgba(1, 1, vec![1, 2, 3, 4]).unwrap();
        assert_eq!(encode(&image), b"P6\n1 1\n255\n\x01\x02\x03".to_vec());
    }

    #[test]
    fn comments_and_odd_whitespace_are_accepted() {
        let bytes = b"P6 # made by hand\n2\t1 # size\n255\n\x01\x02\x03\x04\x05\x06";
        let image = decode(bytes).unwrap();
        assert_eq!(image.pixel(0, 0), [1, 2, 3, 255]);
        assert_eq!(image.pixel(1, 0), [4, 5, 6, 255]);
    }

    #[test]
    fn small_maxval_is_scaled_to_full_range() {
        let image = decode(b"P6\n1 1\n15\n\x0f\x00\x07").unwrap();
        assert_eq!(image.pixel(0, 0), [255, 0, 119, 255]);
    }

    #[test]
    fn bad_files_are_errors() {
        assert!(decode(b"P3\n1 1\n255\n1 2 3").is_err(), "ASCII PPM is not supported");
        assert!(decode(b"P6\n2 2\n255\n\x00\x00\x00").is_err(), "short data");
        assert!(decode(b"P6\n1 1\n65535\n\x00\x00\x00\x00\x00\x00").is_err(), "16-bit samples");
        assert!(decode(b"P6\n").is_err(), "no size");
    }
}
