//! The fog coordinate: computed per vertex as Mesa's fixed-function vertex program does by
//! default (GL_EYE_PLANE_ABS_NV: the absolute eye-space z, not the radial distance), carried
//! through clipping as one more attribute after the others, and interpolated perspective-
//! correctly to each fragment, where the rasterizer's fog stage turns it into a fog factor.
//!
//! It sits at index `carried - 1` of a clip vertex. After facing selection it must sit at
//! `rasterized - 1` of the window vertex, which differs only for two-sided lighting (whose back
//! colours come between).

use super::{AttribLayout, ClipVertex, ObjectVertex};
use crate::raster::MAX_VARYINGS;
use glam::Mat4;

/// The layout with the fog coordinate added after every other attribute.
pub fn with_fog(layout: AttribLayout) -> AttribLayout {
    AttribLayout { carried: layout.carried + 1, rasterized: layout.rasterized + 1, ..layout }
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

/// Moves the fog coordinate from its clip-vertex slot to its rasterizer slot.
#[inline]
pub fn place_for_raster(varyings: &mut [f32; MAX_VARYINGS], layout: &AttribLayout) {
    let (from, to) = (layout.carried.wrapping_sub(1), layout.rasterized.wrapping_sub(1));
    if from != to && from < MAX_VARYINGS && to < MAX_VARYINGS {
        varyings[to] = varyings[from];
    }
}

/// GL_FLAT with fog: the provoking vertex's colours on every vertex, but each vertex keeps its
/// own fog coordinate, which GL interpolates whatever the shade model.
#[inline]
pub fn copy_flat_colors(varyings: &mut [f32; MAX_VARYINGS], flat: &[f32; MAX_VARYINGS], layout: &AttribLayout) {
    let colors = layout.rasterized.saturating_sub(1).min(MAX_VARYINGS);
    varyings[..colors].copy_from_slice(&flat[..colors]);
}
