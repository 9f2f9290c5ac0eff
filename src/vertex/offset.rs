//! glPolygonOffset as softpipe's draw module applies it: once per triangle (after clipping,
//! before glPolygonMode turns it into lines or points), the same offset added to each vertex's
//! window depth and the result clamped to [0, 1].

use super::unfilled::FillMode;
use crate::raster::{clamp01, RasterVertex};

/// The minimum resolvable depth difference of the 24-bit depth buffer, 1 / (2^24 - 1), as
/// Mesa's `util_get_depth_format_mrd` gives it for a 24-bit unsigned normalized depth.
const MRD_24: f64 = 1.0 / 16_777_215.0;

/// The offset and the polygon modes it is enabled for (GL_POLYGON_OFFSET_FILL/LINE/POINT).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolygonOffset {
    pub factor: f32,
    /// `units` times the depth buffer's resolvable difference, doubled as the draw module does.
    pub scaled_units: f32,
    pub fill: bool,
    pub line: bool,
    pub point: bool,
}

impl PolygonOffset {
    /// The offset state, or `None` when no polygon mode has it enabled.
    pub fn new(factor: f32, units: f32, fill: bool, line: bool, point: bool) -> Option<PolygonOffset> {
        (fill || line || point).then(|| PolygonOffset { factor, scaled_units: (units as f64 * MRD_24 * 2.0) as f32, fill, line, point })
    }

    pub fn applies_to(&self, mode: FillMode) -> bool {
        match mode {
            FillMode::Fill => self.fill,
            FillMode::Line => self.line,
            FillMode::Point => self.point,
        }
    }

    /// Offsets a triangle given in the draw module's vertex order (that order decides the float
    /// rounding of the depth slopes): `units + max(|dz/dx|, |dz/dy|) * factor`.
    pub fn apply(&self, tri: &mut [RasterVertex; 3]) {
        let [v0, v1, v2] = &*tri;
        let (ex, ey, ez) = (v0.x - v2.x, v0.y - v2.y, v0.z - v2.z);
        let (fx, fy, fz) = (v1.x - v2.x, v1.y - v2.y, v1.z - v2.z);
        let inv_det = 1.0 / (ex * fy - ey * fx);
        let a = ey * fz - ez * fy;
        let b = ez * fx - ex * fz;
        let dzdx = (a * inv_det).abs();
        let dzdy = (b * inv_det).abs();
        let offset = self.scaled_units + dzdx.max(dzdy) * self.factor;
        for v in tri.iter_mut() {
            // Clamped, a NaN to 0, as Mesa's SATURATE does.
            v.z = clamp01(v.z + offset);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f32, y: f32, z: f32) -> RasterVertex {
        RasterVertex { x, y, z, ..Default::default() }
    }

    #[test]
    fn units_move_a_flat_triangle_by_whole_depth_steps() {
        let off = PolygonOffset::new(0.0, 1.0, true, false, false).unwrap();
        let mut tri = [at(0.0, 0.0, 0.5), at(4.0, 0.0, 0.5), at(0.0, 4.0, 0.5)];
        off.apply(&mut tri);
        assert!((tri[0].z - 0.5 - 2.0 / 16_777_215.0).abs() < 1e-7);
    }

    #[test]
    fn factor_scales_the_steeper_slope_and_result_is_clamped() {
        let off = PolygonOffset::new(2.0, 0.0, true, false, false).unwrap();
        // z rises 0.1 per pixel in x and 0.05 in y.
        let mut tri = [at(0.0, 0.0, 0.0), at(2.0, 0.0, 0.2), at(0.0, 2.0, 0.1)];
        off.apply(&mut tri);
        assert!((tri[0].z - 0.2).abs() < 1e-6);
        assert_eq!(tri[1].z, 0.4);
        let mut high = [at(0.0, 0.0, 0.9), at(2.0, 0.0, 1.0), at(0.0, 2.0, 1.0)];
        PolygonOffset::new(10.0, 0.0, true, false, false).unwrap().apply(&mut high);
        assert_eq!(high[1].z, 1.0);
    }

    #[test]
    fn no_mode_enabled_means_no_offset_stage() {
        assert_eq!(PolygonOffset::new(1.0, 1.0, false, false, false), None);
    }
}
