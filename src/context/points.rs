//! glPointParameter{f,i}{,v} (GL 1.4, ARB/EXT_point_parameters): the size bounds, the distance
//! attenuation and the fade threshold, their glGet values, and the point sizes they derive.
//!
//! The fade threshold is kept for glGet alone: GL fades points below it only when
//! multisampling, which a single-sample framebuffer never does (nor does softpipe's).

use super::get::{Values, SIZE_RANGE};
use super::plans::Derived;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::vertex::points::{PointShape, PointSizeStage, PointSprite};

#[derive(Clone, Debug, PartialEq)]
pub struct PointParams {
    pub min: f32,
    pub max: f32,
    pub fade_threshold: f32,
    pub attenuation: [f32; 3],
    /// GL_POINT_SPRITE_COORD_ORIGIN.
    pub sprite_origin: GLenum,
    /// Bit `u`: texture unit `u`'s GL_COORD_REPLACE.
    pub coord_replace: u8,
}

impl Default for PointParams {
    fn default() -> Self {
        PointParams { min: 0.0, max: SIZE_RANGE[1], fade_threshold: 1.0, attenuation: [1.0, 0.0, 0.0], sprite_origin: GL_UPPER_LEFT, coord_replace: 0 }
    }
}

impl PointParams {
    fn attenuated(&self) -> bool {
        self.attenuation != [1.0, 0.0, 0.0]
    }

    /// `size` clamped to the bounds, `max` after `min` as Mesa clamps (NaN stays NaN).
    fn clamped(&self, size: f32) -> f32 {
        size.max(self.min).min(self.max.min(SIZE_RANGE[1]))
    }
}

impl Context {
    /// glPointParameter with its values (three for GL_POINT_DISTANCE_ATTENUATION) as floats.
    pub fn point_parameter(&mut self, pname: GLenum, values: &[f32]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(&first) = values.first() else { return self.record_error(GL_INVALID_VALUE) };
        let p = &mut self.points;
        match pname {
            GL_POINT_SIZE_MIN | GL_POINT_SIZE_MAX | GL_POINT_FADE_THRESHOLD_SIZE if first < 0.0 => {
                return self.record_error(GL_INVALID_VALUE)
            }
            GL_POINT_SIZE_MIN => p.min = first,
            GL_POINT_SIZE_MAX => p.max = first,
            GL_POINT_FADE_THRESHOLD_SIZE => p.fade_threshold = first,
            GL_POINT_DISTANCE_ATTENUATION if values.len() >= 3 => p.attenuation.copy_from_slice(&values[..3]),
            GL_POINT_SPRITE_COORD_ORIGIN => match first as GLenum {
                origin @ (GL_LOWER_LEFT | GL_UPPER_LEFT) => p.sprite_origin = origin,
                _ => return self.record_error(GL_INVALID_VALUE),
            },
            _ => return self.record_error(GL_INVALID_ENUM),
        }
        // The attenuation decides the vertex stages, the bounds the draw state's size too.
        self.invalidate(Derived::All);
    }

    /// The vertex stage of attenuated point sizes, when the attenuation is not (1, 0, 0): the
    /// point size attenuated, then clamped to the bounds taken within the sizes the rasterizer
    /// draws (as Mesa's program clamps, so that no other clamp is needed).
    pub fn point_size_stage(&self) -> Option<PointSizeStage> {
        let p = &self.points;
        let [smallest, largest] = SIZE_RANGE;
        let (min, max) = (p.min.max(smallest), p.max.min(largest));
        p.attenuated().then(|| PointSizeStage { size: self.state.point_size, min, max, attenuation: p.attenuation })
    }

    /// The size of every point when the attenuation is off: glPointSize within the bounds.
    pub fn clamped_point_size(&self) -> f32 {
        self.points.clamped(self.state.point_size)
    }

    /// glTexEnv(GL_POINT_SPRITE, GL_COORD_REPLACE) for the active unit.
    pub fn set_coord_replace(&mut self, unit: usize, value: f32) -> Result<(), GLenum> {
        let bit = 1 << unit;
        match value as GLenum {
            GL_TRUE => self.points.coord_replace |= bit,
            GL_FALSE => self.points.coord_replace &= !bit,
            _ => return Err(GL_INVALID_VALUE),
        }
        Ok(())
    }

    /// What the primitive stages make of points: sprites under GL_POINT_SPRITE (even when
    /// smooth, as Mesa turns smoothing off for sprites), discs under GL_POINT_SMOOTH.
    pub fn point_shape(&self) -> PointShape {
        let p = &self.points;
        if self.caps.is_on(GL_POINT_SPRITE) {
            PointShape::Sprite(PointSprite { replace: p.coord_replace, lower_left: p.sprite_origin == GL_LOWER_LEFT })
        } else if self.caps.is_on(GL_POINT_SMOOTH) {
            PointShape::Smooth
        } else {
            PointShape::Square
        }
    }

    pub fn get_point_params(&self, pname: GLenum) -> Option<Values> {
        let p = &self.points;
        Some(match pname {
            GL_POINT_SIZE_MIN => Values::floats(&[p.min]),
            GL_POINT_SIZE_MAX => Values::floats(&[p.max]),
            GL_POINT_FADE_THRESHOLD_SIZE => Values::floats(&[p.fade_threshold]),
            GL_POINT_DISTANCE_ATTENUATION => Values::floats(&p.attenuation),
            GL_POINT_SPRITE_COORD_ORIGIN => Values::ints(&[p.sprite_origin as i32]),
            _ => return None,
        })
    }
}
