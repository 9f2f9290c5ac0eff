//! The fog coordinate: computed per vertex as Mesa's fixed-function vertex program does by
//! default (GL_EYE_PLANE_ABS_NV: the absolute eye-space z, not the radial distance), carried
//! through clipping as one more attribute at the layout's place for it, and interpolated
//! perspective-correctly to each fragment, where the rasterizer's fog stage turns it into a
//! fog factor. GL interpolates it whatever the shade model.

use super::{ClipVertex, MoreAttribs, ObjectVertex};
use crate::raster::MAX_VARYINGS;
use glam::Mat4;

/// Writes each vertex's glFogCoord at index `slot` of its attributes, as its magnitude: Mesa's
/// fixed-function program takes the absolute value of whichever coordinate it uses. Without
/// `more` every vertex has the initial 0.
pub fn write_given_coordinates(more: &[MoreAttribs], out: &mut [ClipVertex], slot: usize) {
    if slot >= MAX_VARYINGS {
        return;
    }
    if more.len() < out.len() {
        return out.iter_mut().for_each(|o| o.attrs[slot] = 0.0);
    }
    for (m, o) in more.iter().zip(out.iter_mut()) {
        o.attrs[slot] = m.fog_coord.abs();
    }
}

/// Writes the fog coordinate |z_eye| of each vertex at index `slot` of its attributes.
pub fn write_coordinates(modelview: &Mat4, input: &[ObjectVertex], out: &mut [ClipVertex], slot: usize) {
    if slot >= MAX_VARYINGS {
        return;
    }
    for (v, o) in input.iter().zip(out.iter_mut()) {
        o.attrs[slot] = (*modelview * v.position).z.abs();
    }
}
