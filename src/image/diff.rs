//! Pixel-by-pixel comparison of a glint frame with a reference frame.
//!
//! Each pixel's difference is the largest absolute difference over its four channels (R, G, B
//! and A: alpha is part of what GL computes, and blending can read it back). Pixels fall into
//! four classes: identical, off by 1, off by 2..=8, off by more than 8. PSNR is computed over
//! the R, G and B channels only and is infinite when they are all equal.
//!
//! The heat map shows where the differences are:
//! - identical pixels: the glint image in dimmed greyscale (so the scene stays recognisable);
//! - off by 1: blue `#286EFF`;
//! - off by 2..=8: yellow `#FFD200`;
//! - off by more than 8: red `#FF0000`.

use super::RgbaImage;

/// Heat map colour of pixels off by exactly 1.
pub const OFF_BY_1_COLOUR: [u8; 4] = [0x28, 0x6E, 0xFF, 0xFF];
/// Heat map colour of pixels off by 2 to 8.
pub const OFF_BY_2_TO_8_COLOUR: [u8; 4] = [0xFF, 0xD2, 0x00, 0xFF];
/// Heat map colour of pixels off by more than 8.
pub const OFF_BEYOND_8_COLOUR: [u8; 4] = [0xFF, 0x00, 0x00, 0xFF];

/// How far one pixel is from its counterpart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DifferenceClass {
    Identical,
    OffBy1,
    OffBy2To8,
    OffBeyond8,
}

impl DifferenceClass {
    pub fn of(difference: u8) -> DifferenceClass {
        match difference {
            0 => DifferenceClass::Identical,
            1 => DifferenceClass::OffBy1,
            2..=8 => DifferenceClass::OffBy2To8,
            _ => DifferenceClass::OffBeyond8,
        }
    }
}

/// The largest absolute channel difference between two RGBA pixels.
pub fn pixel_difference(a: [u8; 4], b: [u8; 4]) -> u8 {
    a.iter().zip(b.iter()).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0)
}

/// Summary figures of one comparison.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Comparison {
    pub width: u32,
    pub height: u32,
    pub identical: u64,
    pub off_by_1: u64,
    pub off_by_2_to_8: u64,
    pub off_beyond_8: u64,
    /// The largest channel difference of any pixel.
    pub max_difference: u8,
    /// Sum of squared R, G and B differences, for PSNR.
    pub squared_error_rgb: u64,
}

/// How many pixels may differ, in percent of all pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// The most pixels that may be off by more than 1.
    pub max_beyond1_pct: f64,
    /// The most pixels that may be off by more than 8.
    pub max_beyond8_pct: f64,
}

impl Default for Tolerance {
    /// At least 99.9% of pixels within 1, at most 0.1% off by more than 8.
    fn default() -> Tolerance {
        Tolerance { max_beyond1_pct: 0.1, max_beyond8_pct: 0.1 }
    }
}

/// Compares two images of the same size; `glint` is the image under test.
pub fn compare(glint: &RgbaImage, reference: &RgbaImage) -> Result<Comparison, String> {
    check_same_size(glint, reference)?;
    let mut comparison = Comparison {
        width: glint.width(),
        height: glint.height(),
        identical: 0,
        off_by_1: 0,
        off_by_2_to_8: 0,
        off_beyond_8: 0,
        max_difference: 0,
        squared_error_rgb: 0,
    };
    for (a, b) in glint.pixels().zip(reference.pixels()) {
        let difference = pixel_difference(a, b);
        comparison.max_difference = comparison.max_difference.max(difference);
        *comparison.class_count_mut(DifferenceClass::of(difference)) += 1;
        comparison.squared_error_rgb +=
            (0..3).map(|c| u64::from(a[c].abs_diff(b[c])).pow(2)).sum::<u64>();
    }
    Ok(comparison)
}

impl Comparison {
    pub fn pixel_count(&self) -> u64 {
        u64::from(self.width) * u64::from(self.height)
    }

    pub fn is_identical(&self) -> bool {
        self.identical == self.pixel_count()
    }

    pub fn beyond_1(&self) -> u64 {
        self.off_by_2_to_8 + self.off_beyond_8
    }

    /// `count` as a percentage of all pixels (0 for an empty image).
    pub fn percent(&self, count: u64) -> f64 {
        if self.pixel_count() == 0 {
            0.0
        } else {
            count as f64 * 100.0 / self.pixel_count() as f64
        }
    }

    pub fn identical_pct(&self) -> f64 {
        self.percent(self.identical)
    }

    pub fn within1_pct(&self) -> f64 {
        self.percent(self.identical + self.off_by_1)
    }

    pub fn beyond1_pct(&self) -> f64 {
        self.percent(self.beyond_1())
    }

    pub fn beyond8_pct(&self) -> f64 {
        self.percent(self.off_beyond_8)
    }

    /// Peak signal-to-noise ratio over R, G and B, in dB; infinite when they are all equal.
    pub fn psnr_db(&self) -> f64 {
        let samples = self.pixel_count() * 3;
        if self.squared_error_rgb == 0 || samples == 0 {
            return f64::INFINITY;
        }
        let mean_squared_error = self.squared_error_rgb as f64 / samples as f64;
        10.0 * (255.0f64 * 255.0 / mean_squared_error).log10()
    }

    /// Whether the differences stay within `tolerance`.
    pub fn is_within(&self, tolerance: &Tolerance) -> bool {
        self.beyond1_pct() <= tolerance.max_beyond1_pct && self.beyond8_pct() <= tolerance.max_beyond8_pct
    }

    /// The one-line summary `glint diff` prints, without the trailing label, e.g.
    /// `identical 99.71%  within1 99.98%  beyond8 0.00%  max 3  PSNR 58.2 dB`.
    pub fn summary(&self) -> String {
        format!(
            "identical {}%  within1 {}%  beyond8 {}%  max {}  PSNR {}",
            format_percent(self.identical, self.pixel_count()),
            format_percent(self.identical + self.off_by_1, self.pixel_count()),
            format_percent(self.off_beyond_8, self.pixel_count()),
            self.max_difference,
            format_psnr(self.psnr_db()),
        )
    }

    fn class_count_mut(&mut self, class: DifferenceClass) -> &mut u64 {
        match class {
            DifferenceClass::Identical => &mut self.identical,
            DifferenceClass::OffBy1 => &mut self.off_by_1,
            DifferenceClass::OffBy2To8 => &mut self.off_by_2_to_8,
            DifferenceClass::OffBeyond8 => &mut self.off_beyond_8,
        }
    }
}

/// A percentage with two decimals that never rounds to a misleading end point: "100.00" means
/// every pixel and "0.00" means none.
pub fn format_percent(count: u64, total: u64) -> String {
    if total == 0 || count == 0 {
        return "0.00".to_string();
    }
    if count == total {
        return "100.00".to_string();
    }
    let percent = (count as f64 * 100.0 / total as f64).clamp(0.01, 99.99);
    format!("{percent:.2}")
}

/// PSNR for the summary line: "inf" when the images are equal, else dB with one decimal.
pub fn format_psnr(psnr_db: f64) -> String {
    if psnr_db.is_infinite() {
        "inf".to_string()
    } else {
        format!("{psnr_db:.1} dB")
    }
}

/// The heat map of `glint` against `reference` (colours in the module documentation).
pub fn heat_map(glint: &RgbaImage, reference: &RgbaImage) -> Result<RgbaImage, String> {
    check_same_size(glint, reference)?;
    let mut map = RgbaImage::new(glint.width(), glint.height());
    for y in 0..glint.height() {
        for x in 0..glint.width() {
            let a = glint.pixel(x, y);
            let colour = match DifferenceClass::of(pixel_difference(a, reference.pixel(x, y))) {
                DifferenceClass::Identical => dimmed_grey(a),
                DifferenceClass::OffBy1 => OFF_BY_1_COLOUR,
                DifferenceClass::OffBy2To8 => OFF_BY_2_TO_8_COLOUR,
                DifferenceClass::OffBeyond8 => OFF_BEYOND_8_COLOUR,
            };
            map.set_pixel(x, y, colour);
        }
    }
    Ok(map)
}

/// A dark grey (24..=87) following the pixel's luma, so marked pixels stand out.
fn dimmed_grey([r, g, b, _]: [u8; 4]) -> [u8; 4] {
    let luma = (77 * u32::from(r) + 150 * u32::from(g) + 29 * u32::from(b)) >> 8;
    let grey = (24 + luma / 4) as u8;
    [grey, grey, grey, 255]
}

fn check_same_size(glint: &RgbaImage, reference: &RgbaImage) -> Result<(), String> {
    if glint.width() != reference.width() || glint.height() != reference.height() {
        return Err(format!(
            "the images differ in size: {}x{} vs {}x{}",
            glint.width(),
            glint.height(),
            reference.width(),
            reference.height()
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::image::tests::gradient;

    /// A 10x10 copy of `base` with pixel differences 1, 2, 8, 9 and 255 at known places.
    fn with_known_differences(base: &RgbaImage) -> RgbaImage {
        let mut changed = base.clone();
        let bump = |image: &mut RgbaImage, x, y, channel: usize, by: i32| {
            let mut p = image.pixel(x, y);
            p[channel] = (p[channel] as i32 + by).clamp(0, 255) as u8;
            image.set_pixel(x, y, p);
        };
        bump(&mut changed, 0, 0, 0, 1);
        bump(&mut changed, 1, 0, 1, 2);
        bump(&mut changed, 2, 0, 2, 8);
        bump(&mut changed, 3, 0, 0, 9);
        changed.set_pixel(4, 0, [255, 255, 255, 255]);
        changed
    }

    fn black(width: u32, height: u32) -> RgbaImage {
        RgbaImage::from_rgba(width, height, [0, 0, 0, 255].repeat((width * height) as usize)).unwrap()
    }

    #[test]
    fn identical_images() {
        let image = gradient(10, 10);
        let comparison = compare(&image, &image).unwrap();
        assert!(comparison.is_identical());
        assert_eq!(comparison.max_difference, 0);
        assert!(comparison.psnr_db().is_infinite());
        assert_eq!(
            comparison.summary(),
            "identical 100.00%  within1 100.00%  beyond8 0.00%  max 0  PSNR inf"
        );
    }

    #[test]
    fn pixels_are_classified_by_largest_channel_difference() {
        let base = black(10, 10);
        let comparison = compare(&base, &with_known_differences(&base)).unwrap();
        assert_eq!(comparison.identical, 95);
        assert_eq!(comparison.off_by_1, 1);
        assert_eq!(comparison.off_by_2_to_8, 2);
        assert_eq!(comparison.off_beyond_8, 2);
        assert_eq!(comparison.max_difference, 255);
        assert_eq!(comparison.within1_pct(), 96.0);
        assert_eq!(comparison.beyond1_pct(), 4.0);
        assert_eq!(comparison.beyond8_pct(), 2.0);
    }

    #[test]
    fn alpha_differences_count_but_not_in_psnr() {
        let a = RgbaImage::from_rgba(1, 1, vec![10, 10, 10, 255]).unwrap();
        let b = RgbaImage::from_rgba(1, 1, vec![10, 10, 10, 0]).unwrap();
        let comparison = compare(&a, &b).unwrap();
        assert_eq!(comparison.off_beyond_8, 1);
        assert!(comparison.psnr_db().is_infinite());
    }

    #[test]
    fn psnr_matches_the_definition() {
        // One pixel of four off by 4 in R only: MSE = 16 / 12, PSNR = 10 log10(65025 * 12 / 16).
        let a = black(2, 2);
        let mut b = a.clone();
        b.set_pixel(0, 0, [4, 0, 0, 255]);
        let psnr = compare(&a, &b).unwrap().psnr_db();
        assert!((psnr - 10.0 * (65025.0f64 * 12.0 / 16.0).log10()).abs() < 1e-9);
        assert!((psnr - 46.9).abs() < 0.05);
    }

    #[test]
    fn tolerance_bounds_are_inclusive() {
        let base = black(10, 10);
        let comparison = compare(&base, &with_known_differences(&base)).unwrap();
        assert!(comparison.is_within(&Tolerance { max_beyond1_pct: 4.0, max_beyond8_pct: 2.0 }));
        assert!(!comparison.is_within(&Tolerance { max_beyond1_pct: 3.9, max_beyond8_pct: 2.0 }));
        assert!(!comparison.is_within(&Tolerance { max_beyond1_pct: 4.0, max_beyond8_pct: 1.9 }));
        assert!(!comparison.is_within(&Tolerance::default()));
    }

    #[test]
    fn different_sizes_are_an_error() {
        let error = compare(&black(2, 3), &black(3, 2)).unwrap_err();
        assert!(error.contains("2x3 vs 3x2"), "{error}");
        assert!(heat_map(&black(2, 3), &black(3, 2)).is_err());
    }

    #[test]
    fn percentages_do_not_round_to_misleading_end_points() {
        assert_eq!(format_percent(999_999, 1_000_000), "99.99");
        assert_eq!(format_percent(1, 1_000_000), "0.01");
        assert_eq!(format_percent(2, 3), "66.67");
        assert_eq!(format_percent(0, 0), "0.00");
    }

    #[test]
    fn heat_map_marks_each_class() {
        let base = gradient(10, 10);
        let map = heat_map(&base, &with_known_differences(&base)).unwrap();
        assert_eq!(map.pixel(0, 0), OFF_BY_1_COLOUR);
        assert_eq!(map.pixel(1, 0), OFF_BY_2_TO_8_COLOUR);
        assert_eq!(map.pixel(2, 0), OFF_BY_2_TO_8_COLOUR);
        assert_eq!(map.pixel(3, 0), OFF_BEYOND_8_COLOUR);
        assert_eq!(map.pixel(4, 0), OFF_BEYOND_8_COLOUR);
        let unchanged = map.pixel(5, 5);
        assert_eq!(unchanged, dimmed_grey(base.pixel(5, 5)));
        assert!(unchanged[0] == unchanged[1] && unchanged[1] == unchanged[2] && unchanged[0] < 88);
    }
}
