//! The size of each point under GL 1.4's point parameters (section 3.3): the point size
//! attenuated by the vertex's distance d from the eye, `size / sqrt(a + b d + c d^2)`, clamped to
//! [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX]. The stage runs only when the attenuation is not
//! (1, 0, 0); otherwise every point has the one clamped size of the draw state. And the shapes
//! points are drawn as: squares, sprites or smooth discs.

use super::layout::VaryingLayout;
use super::{ClipVertex, ObjectVertex};
use crate::raster::{RasterVertex, MAX_VARYINGS};
use glam::Mat4;

/// GL_POINT_SPRITE (ARB_point_sprite): a point drawn as the square softpipe's draw module
/// makes of it, two triangles whose texture coordinates, on the units that replace them, run
/// from (0, 0) at the top left corner to (1, 1) at the bottom right (t upward under
/// GL_LOWER_LEFT); the other units keep the point's own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PointSprite {
    /// Bit `u`: unit `u`'s GL_COORD_REPLACE.
    pub replace: u8,
    /// GL_POINT_SPRITE_COORD_ORIGIN GL_LOWER_LEFT.
    pub lower_left: bool,
}

/// The draw module's offset of a sprite's corners for GL's pixel centres, in GL window
/// coordinates (y up): 1/8 pixel right and up.
const SPRITE_BIAS: f32 = 0.125;

impl PointSprite {
    /// The corners of the sprite of `p` of `size`: top left, bottom left, top right, bottom
    /// right; drawn as the triangles (0, 2, 3) and (0, 3, 1).
    pub fn corners(&self, p: &RasterVertex, size: f32, layout: &VaryingLayout) -> [RasterVertex; 4] {
        let half = 0.5 * size;
        let (left, right) = (p.x - half + SPRITE_BIAS, p.x + half + SPRITE_BIAS);
        let (top, bottom) = (p.y + half + SPRITE_BIAS, p.y - half + SPRITE_BIAS);
        [(left, top, 0.0, 0.0), (left, bottom, 0.0, 1.0), (right, top, 1.0, 0.0), (right, bottom, 1.0, 1.0)].map(|(x, y, s, t)| {
            let mut corner = RasterVertex { x, y, ..*p };
            let t = if self.lower_left { 1.0 - t } else { t };
            for (unit, at) in layout.texcoords.iter().enumerate() {
                if let Some(at) = at.filter(|_| self.replace & (1 << unit) != 0) {
                    corner.varyings[at..at + 4].copy_from_slice(&[s, t, 0.0, 1.0]);
                }
            }
            corner
        })
    }
}

/// How points are drawn, chosen once per state change.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointShape {
    /// Squares, placed as softpipe places them.
    Square,
    /// GL_POINT_SPRITE, which wins over GL_POINT_SMOOTH (as in Mesa).
    Sprite(PointSprite),
    /// GL_POINT_SMOOTH: the square of the draw module's smooth point (see [`smooth_corners`]),
    /// whose coverage the rasterizer works out ([`crate::raster::Coverage::Point`]).
    Smooth,
}

/// The radius the draw module gives a smooth point of `size`: half of it, but at least 1 for
/// the one size of the state (a size given per vertex is taken as it is).
pub fn smooth_radius(size: f32, per_vertex: bool) -> f32 {
    if !per_vertex && size <= 2.0 { 1.0 } else { 0.5 * size }
}

/// The corners of the square of side `2 radius` around `p` that a smooth point is drawn as:
/// top left, top right, bottom right, bottom left, drawn as the triangles (0, 1, 2) and
/// (0, 2, 3). Each carries at `at` the coverage's varyings: s and t from -1 to 1 across the
/// square, and k, the inner radius (where the coverage starts to fall) squared, in those units.
pub fn smooth_corners(p: &RasterVertex, radius: f32, at: usize) -> [RasterVertex; 4] {
    let inverse = 1.0 / radius;
    let k = 1.0 - 2.0 * inverse + inverse * inverse;
    [(-1.0, 1.0), (1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)].map(|(s, t)| {
        let mut corner = RasterVertex { x: p.x + s * radius, y: p.y + t * radius, ..*p };
        if let Some(coverage) = corner.varyings.get_mut(at..at + 3) {
            coverage.copy_from_slice(&[s, t, k]);
        }
        corner
    })
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointSizeStage {
    /// glPointSize.
    pub size: f32,
    pub min: f32,
    pub max: f32,
    /// GL_POINT_DISTANCE_ATTENUATION: a, b, c.
    pub attenuation: [f32; 3],
}

impl PointSizeStage {
    /// The derived size of a point at eye-space position `eye` (w = 1). The factor is
    /// evaluated as Mesa's fixed-function program does, `(c d + b) d + a`, and its reciprocal
    /// square root taken of its magnitude (the RSQ instruction's rule), so that a negative
    /// factor gives a size, not NaN. GL's distance is the eye distance, not |z| as Mesa
    /// approximates it.
    pub fn size_at(&self, eye: glam::Vec3) -> f32 {
        let d = eye.length();
        let [a, b, c] = self.attenuation;
        let factor = (c * d + b) * d + a;
        let size = self.size * (1.0 / factor.abs().sqrt());
        // `max` then `min`, as Mesa's program clamps: a NaN size becomes the minimum.
        size.max(self.min).min(self.max)
    }

    /// Writes the derived size of each vertex at index `slot` of its attributes.
    pub fn write_sizes(&self, modelview: &Mat4, input: &[ObjectVertex], out: &mut [ClipVertex], slot: usize) {
        if slot >= MAX_VARYINGS {
            return;
        }
        for (v, o) in input.iter().zip(out.iter_mut()) {
            let eye = *modelview * v.position;
            o.attrs[slot] = self.size_at(eye.truncate() / eye.w);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn a_smooth_point_is_a_square_of_twice_its_radius_with_its_coverage_varyings() {
        assert_eq!((smooth_radius(0.5, false), smooth_radius(2.0, false), smooth_radius(3.0, false)), (1.0, 1.0, 1.5));
        assert_eq!(smooth_radius(1.0, true), 0.5);
        let p = RasterVertex { x: 10.5, y: 20.5, ..RasterVertex::default() };
        let corners = smooth_corners(&p, 4.0, 5);
        assert_eq!(corners.map(|c| (c.x, c.y)), [(6.5, 24.5), (14.5, 24.5), (14.5, 16.5), (6.5, 16.5)]);
        assert_eq!(corners[0].varyings[5..8], [-1.0, 1.0, 0.5625]);
        // No room past the varyings: the corners are made without them.
        let _ = smooth_corners(&p, 4.0, MAX_VARYINGS - 1);
    }

    #[test]
    fn size_falls_with_the_eye_distance_and_is_clamped() {
        let stage = PointSizeStage { size: 8.0, min: 1.5, max: 6.0, attenuation: [0.0, 0.0, 1.0] };
        // 8 / 2 at distance 2, on the axis or off it (the distance, not |z|).
        assert_eq!(stage.size_at(Vec3::new(0.0, 0.0, -2.0)), 4.0);
        assert_eq!(stage.size_at(Vec3::new(1.2, 0.0, -1.6)), 4.0);
        assert_eq!(stage.size_at(Vec3::new(0.0, 0.0, -1.0)), 6.0);
        assert_eq!(stage.size_at(Vec3::new(0.0, 0.0, -100.0)), 1.5);
        // At the eye the factor is 0: an infinite size, clamped.
        assert_eq!(stage.size_at(Vec3::ZERO), 6.0);
        let linear = PointSizeStage { attenuation: [1.0, 0.5, 0.0], max: 100.0, ..stage };
        assert_eq!(linear.size_at(Vec3::new(0.0, 0.0, -6.0)), 4.0);
    }
}
