//! The current raster position (glRasterPos, glWindowPos): where glBitmap, glDrawPixels and
//! glCopyPixels put their lower left corner, with the colour, depth and texture coordinates
//! their fragments take.

use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::context::get::Values;
use crate::vertex::lighting::LitColors;
use crate::vertex::transform::{clamp_color, ColorStage};
use super::texture::MAX_TEXTURE_UNITS;
use glam::Vec4;

/// GL's current raster position state (GL 1.3 section 2.12).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterPos {
    /// Window x, y and z, and the clip w.
    pub window: Vec4,
    pub valid: bool,
    /// The colour (lit, if lighting was on when it was set), clamped to [0, 1].
    pub color: Vec4,
    /// The eye-space distance from the eye to the point (used by fog).
    pub distance: f32,
    /// Each texture unit's coordinates.
    pub texcoords: [Vec4; MAX_TEXTURE_UNITS],
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos { window: Vec4::new(0.0, 0.0, 0.0, 1.0), valid: true, color: Vec4::ONE, distance: 0.0, texcoords: [Vec4::W; MAX_TEXTURE_UNITS] }
    }
}

impl Context {
    /// glRasterPos: transforms `position` as a vertex would be and, unless it is clipped, makes
    /// it the current raster position. A clipped position only clears the valid flag.
    pub fn set_raster_pos(&mut self, position: Vec4) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.derive_plans();
        let Some((vertex, draw)) = self.plans.current() else { return };
        let clip = vertex.modelview_projection * position;
        if !inside_view_volume(clip) {
            self.raster.valid = false;
            return;
        }
        let eye = vertex.modelview * position;
        let color = match &vertex.color {
            ColorStage::PassThrough => clamp_color(self.current.color),
            ColorStage::PerVertex(plan) | ColorStage::PerPixel(plan) => {
                let mut lit = LitColors::default();
                plan.light(eye, vertex.normals.apply(self.current.normal), self.current.color, &mut lit);
                clamp_color(lit.front)
            }
        };
        let texcoords = self.raster_texcoords(&self.current.vertex_at(position), &vertex.normals);
        let viewport = &draw.viewport;
        let inv_w = 1.0 / clip.w;
        let window = Vec4::new(
            clip.x * inv_w * viewport.scale.x + viewport.translate.x,
            clip.y * inv_w * viewport.scale.y + viewport.translate.y,
            clip.z * inv_w * viewport.scale.z + viewport.translate.z,
            clip.w,
        );
        let distance = self.raster_distance(eye.truncate().length());
        self.raster = RasterPos { window, valid: true, color, distance, texcoords };
    }

    /// glWindowPos (GL 1.4 section 2.13): `position` is in window coordinates already, its z
    /// clamped to [0, 1] and mapped into the depth range; the position is valid, and takes the
    /// current colour (lighting does not apply) and texture coordinates as they are.
    pub fn set_window_pos(&mut self, position: Vec4) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let [near, far] = self.state.depth_range;
        let z = (position.z.clamp(0.0, 1.0) as f64 * (far - near) + near) as f32;
        let window = Vec4::new(position.x, position.y, z, position.w);
        let distance = self.raster_distance(0.0);
        let current = &self.current;
        self.raster = RasterPos { window, valid: true, color: clamp_color(current.color), distance, texcoords: current.texcoords };
    }

    /// The raster distance: the current fog coordinate under GL_FOG_COORDINATE_SOURCE
    /// GL_FOG_COORDINATE (GL 1.4 sections 2.13 and 2.14.9), else the eye's distance.
    fn raster_distance(&self, eye_distance: f32) -> f32 {
        if self.fog.coord_source == GL_FOG_COORDINATE { self.current.fog_coord } else { eye_distance }
    }

    /// Moves the raster position by (dx, dy) pixels, as glBitmap does after drawing.
    pub fn advance_raster_pos(&mut self, dx: f32, dy: f32) {
        if self.raster.valid {
            self.raster.window.x += dx;
            self.raster.window.y += dy;
        }
    }

    /// The glGet values of the raster position state.
    pub fn get_raster_pos(&self, pname: GLenum) -> Option<Values> {
        let r = &self.raster;
        Some(match pname {
            GL_CURRENT_RASTER_POSITION => Values::floats(&r.window.to_array()),
            GL_CURRENT_RASTER_POSITION_VALID => Values::bools(&[r.valid]),
            GL_CURRENT_RASTER_COLOR => Values::normalized(&r.color.to_array().map(f64::from)),
            GL_CURRENT_RASTER_DISTANCE => Values::floats(&[r.distance]),
            GL_CURRENT_RASTER_TEXTURE_COORDS => Values::floats(&r.texcoords[self.textures.active].to_array()),
            GL_CURRENT_RASTER_INDEX => Values::ints(&[1]),
            _ => return None,
        })
    }
}

/// Whether a clip-space point lies inside -w <= x, y, z <= w (a raster position is either
/// wholly in or wholly out).
fn inside_view_volume(c: Vec4) -> bool {
    let w = c.w;
    -w <= c.x && c.x <= w && -w <= c.y && c.y <= w && -w <= c.z && c.z <= w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_pos_is_untransformed_valid_and_maps_z_into_the_depth_range() {
        let mut c = Context::new(8, 8);
        c.rotate(30.0, glam::Vec3::Z);
        c.set_raster_pos(Vec4::new(5.0, 5.0, 0.0, 1.0));
        assert!(!c.raster.valid);
        c.depth_range(0.2, 0.6);
        c.color(Vec4::new(2.0, 0.5, -1.0, 1.0));
        c.set_window_pos(Vec4::new(3.5, -2.0, 0.5, 1.0));
        assert_eq!(c.raster, RasterPos { window: Vec4::new(3.5, -2.0, 0.4, 1.0), valid: true, color: Vec4::new(1.0, 0.5, 0.0, 1.0), distance: 0.0, texcoords: [Vec4::W; MAX_TEXTURE_UNITS] });
        // glWindowPos4*MESA's w is kept; z outside [0, 1] is clamped first.
        c.set_window_pos(Vec4::new(1.0, 2.0, 7.0, 0.25));
        assert_eq!(c.raster.window, Vec4::new(1.0, 2.0, 0.6, 0.25));
    }
}
