//! The vertex stages, in the order a vertex meets them, after Mesa's tnl pipeline:
//! transform (object -> eye -> clip), normals, colour (pass-through, per-vertex lighting, or the
//! inputs of per-pixel lighting), primitive assembly, clipping, perspective division and viewport.
//! Which colour stage runs is decided once per state change ([`VertexPlan`]), not per vertex.

pub mod assemble;
pub mod clip;
pub mod draw;
pub mod feedback;
pub mod fog;
pub mod lighting;
mod meshes;
pub mod normals;
pub mod offset;
pub mod transform;
pub mod unfilled;
pub mod user_clip;
pub mod window;

use crate::raster::MAX_VARYINGS;
use glam::{Vec3, Vec4};

/// What glVertex captures: the position and the current attributes at that moment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObjectVertex {
    pub position: Vec4,
    pub normal: Vec3,
    pub color: Vec4,
    pub texcoord: Vec4,
    /// glEdgeFlag: whether the polygon edge starting at this vertex is a boundary edge.
    pub edge_flag: bool,
}

/// A vertex after the per-vertex stages: clip coordinates and the attributes that are
/// interpolated across primitives (laid out as [`AttribLayout`] says).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVertex {
    pub clip: Vec4,
    pub attrs: [f32; MAX_VARYINGS],
}

impl Default for ClipVertex {
    fn default() -> Self {
        ClipVertex { clip: Vec4::ZERO, attrs: [0.0; MAX_VARYINGS] }
    }
}

/// Where the colours sit in [`ClipVertex::attrs`]. Front colours first, so that the rasterizer
/// always reads the primary colour at 0..4 and the secondary at 4..8; a back-facing two-sided
/// primitive has its back colours copied over them after facing is known.
pub mod layout {
    pub const FRONT_PRIMARY: usize = 0;
    pub const FRONT_SECONDARY: usize = 4;
    pub const BACK_PRIMARY: usize = 8;
    pub const BACK_SECONDARY: usize = 12;
    /// Per-pixel lighting: eye position, eye normal and the vertex colour.
    pub const EYE_POSITION: usize = 0;
    pub const EYE_NORMAL: usize = 3;
    pub const VERTEX_COLOR: usize = 6;
}

/// How many attributes a plan produces and how the rasterizer should combine them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AttribLayout {
    /// Attributes carried through clipping.
    pub carried: usize,
    /// Attributes handed to the rasterizer after facing selection.
    pub rasterized: usize,
    /// Back colours are present and replace the front ones on back-facing primitives.
    pub two_sided: bool,
    /// The secondary colour (separate specular) is present at 4..8 and added per fragment.
    pub secondary: bool,
    /// The attributes are per-pixel lighting inputs, not colours.
    pub per_pixel_lighting: bool,
}
