//! glClipPlane and glGetClipPlane: planes are stored in eye coordinates, transformed by the
//! inverse of the modelview matrix current at the call (as GL says), and carried into clip
//! coordinates through the inverse projection when the stages are planned (as Mesa does).

use super::plans::Derived;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::vertex::user_clip::{UserPlanes, MAX_USER_PLANES};
use glam::{Mat4, Vec4};

/// Which user plane a GL_CLIP_PLANEi names.
fn plane_index(plane: GLenum) -> Option<usize> {
    let i = plane.wrapping_sub(GL_CLIP_PLANE0) as usize;
    (i < MAX_USER_PLANES).then_some(i)
}

/// `plane` as a row vector times `m`: how a plane equation transforms when points transform
/// by the inverse of `m`.
fn plane_times(plane: Vec4, m: &Mat4) -> Vec4 {
    m.transpose() * plane
}

impl Context {
    pub fn clip_plane(&mut self, plane: GLenum, equation: [f64; 4]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(i) = plane_index(plane) else { return self.record_error(GL_INVALID_ENUM) };
        let object = Vec4::from_array(equation.map(|c| c as f32));
        self.eye_clip_planes[i] = plane_times(object, &self.matrices.modelview.top().inverse());
        self.invalidate(Derived::DrawState);
    }

    /// glGetClipPlane: the plane in eye coordinates; `None` (GL_INVALID_ENUM recorded) for a bad name.
    pub fn get_clip_plane(&mut self, plane: GLenum) -> Option<[f64; 4]> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        let Some(i) = plane_index(plane) else {
            self.record_error(GL_INVALID_ENUM);
            return None;
        };
        Some(self.eye_clip_planes[i].to_array().map(f64::from))
    }

    /// The enabled planes in clip coordinates for the current projection.
    pub fn user_clip_planes(&self) -> UserPlanes {
        let mut enabled = 0u8;
        for i in 0..MAX_USER_PLANES {
            if self.caps.is_on(GL_CLIP_PLANE0 + i as GLenum) {
                enabled |= 1 << i;
            }
        }
        if enabled == 0 {
            return UserPlanes::default();
        }
        let inverse_projection = self.matrices.projection.top().inverse();
        UserPlanes::new(self.eye_clip_planes.map(|p| plane_times(p, &inverse_projection)), enabled)
    }
}
