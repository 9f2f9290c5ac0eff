//! PNG files through the `png` crate: RGBA8 out; any colour type and depth in.

use super::RgbaImage;

/// Encodes the image as an 8-bit RGBA PNG.
pub fn encode(image: &RgbaImage) -> Result<Vec<u8>, String> {
    let mut bytes = Vec::new();
    {
        let mut encoder = ::png::Encoder::new(&mut bytes, image.width(), image.height());
        encoder.set_color(::png::ColorType::Rgba);
        encoder.set_depth(::png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(|e| format!("PNG encoding failed: {e}"))?;
        writer
            .write_image_data(image.as_bytes())
            .map_err(|e| format!("PNG encoding failed: {e}"))?;
    }
    Ok(bytes)
}

/// Decodes a PNG of any colour type, palette or bit depth into RGBA8 (16-bit samples keep their
/// high byte; images without alpha become opaque).
pub fn decode(bytes: &[u8]) -> Result<RgbaImage, String> {
    let mut decoder = ::png::Decoder::new(bytes);
    decoder.set_transformations(::png::Transformations::normalize_to_color8());
    let mut reader = decoder.read_info().map_err(|e| format!("not a readable PNG: {e}"))?;
    let mut buffer = vec![0; reader.output_buffer_size()];
    let frame = reader.next_frame(&mut buffer).map_err(|e| format!("not a readable PNG: {e}"))?;
    let samples_per_pixel = frame.color_type.samples();
    let mut rgba = Vec::with_capacity(frame.width as usize * frame.height as usize * 4);
    for row in buffer.chunks_exact(frame.line_size).take(frame.height as usize) {
        let row = &row[..frame.width as usize * samples_per_pixel];
        for sample in row.chunks_exact(samples_per_pixel) {
            rgba.extend_from_slice(&to_rgba(frame.color_type, sample));
        }
    }
    RgbaImage::from_rgba(frame.width, frame.height, rgba)
}

/// One pixel of an 8-bit decoded row as RGBA (palettes are already expanded to RGB(A)).
fn to_rgba(color_type: ::png::ColorType, sample: &[u8]) -> [u8; 4] {
    match color_type {
        ::png::ColorType::Grayscale => [sample[0], sample[0], sample[0], 255],
        ::png::ColorType::GrayscaleAlpha => [sample[0], sample[0], sample[0], sample[1]],
        ::png::ColorType::Rgb | ::png::ColorType::Indexed => [sample[0], sample[1], sample[2], 255],
        ::png::ColorType::Rgba => [sample[0], sample[1], sample[2], sample[3]],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::image::tests::gradient;

    #[test]
    fn rgba_round_trip_is_exact() {
        let image = gradient(7, 4);
        assert_eq!(decode(&encode(&image).unwrap()).unwrap(), image);
    }

    #[test]
    fn greyscale_and_rgb_pngs_become_opaque_rgba() {
        let encode_as = |color: ::png::ColorType, data: &[u8]| {
            let mut bytes = Vec::new();
            let mut encoder = ::png::Encoder::new(&mut bytes, 2, 1);
            encoder.set_color(color);
            encoder.set_depth(::png::BitDepth::Eight);
            encoder.write_header().unwrap().write_image_data(data).unwrap();
            bytes
        };
        let grey = decode(&encode_as(::png::ColorType::Grayscale, &[10, 20])).unwrap();
        assert_eq!(grey.pixel(1, 0), [20, 20, 20, 255]);
        let rgb = decode(&encode_as(::png::ColorType::Rgb, &[1, 2, 3, 4, 5, 6])).unwrap();
        assert_eq!(rgb.pixel(1, 0), [4, 5, 6, 255]);
    }

    #[test]
    fn garbage_is_an_error_not_a_panic() {
        assert!(decode(b"definitely not a png").is_err());
    }
}
