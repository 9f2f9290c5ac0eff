//! The vertex stages, in the order a vertex meets them, after Mesa's tnl pipeline:
//! transform (object -> eye -> clip), normals, colour (pass-through, per-vertex lighting, or the
//! inputs of per-pixel lighting), primitive assembly, clipping, perspective division and viewport.
//! Which colour stage runs is decided once per state change ([`VertexPlan`]), not per vertex.

pub mod assemble;
pub mod clip;
pub mod combine;
pub mod draw;
pub mod feedback;
pub mod fog;
pub mod fragment;
pub mod layout;
pub mod lighting;
mod meshes;
pub mod normals;
pub mod offset;
pub mod points;
pub mod texgen;
pub mod texturing;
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
    /// Texture unit 0's coordinates (the other units' and GL 1.4's attributes are
    /// [`MoreAttribs`], kept beside the vertices only by programs that give them, so that a
    /// vertex stays this small).
    pub texcoord: Vec4,
    /// glEdgeFlag: whether the polygon edge starting at this vertex is a boundary edge.
    pub edge_flag: bool,
}

/// What a vertex carries beside its [`ObjectVertex`] once the program gives any of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MoreAttribs {
    /// The texture coordinates of units 1...
    pub texcoords: [Vec4; layout::MAX_TEXTURE_SETS - 1],
    /// glSecondaryColor's red, green and blue.
    pub secondary: [f32; 3],
    /// glFogCoord.
    pub fog_coord: f32,
}

impl MoreAttribs {
    /// GL's initial values, which a vertex has when its batch carries none.
    pub const INITIAL: MoreAttribs = MoreAttribs { texcoords: [Vec4::W; layout::MAX_TEXTURE_SETS - 1], secondary: [0.0; 3], fog_coord: 0.0 };
}

// ObjectVertex stays four 16-byte rows for every program.
const _: () = assert!(std::mem::size_of::<ObjectVertex>() == 64);

/// A vertex after the per-vertex stages: clip coordinates and the attributes that are
/// interpolated across primitives (laid out as their plan's [`layout::VaryingLayout`] says).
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

/// The vertices of a batch after the per-vertex stages, in storage kept from batch to batch.
/// The stages write only the attributes of their plan's layout; a vertex's other attributes
/// keep what an earlier batch left there, which nothing reads (every stage after reads no
/// further than the layout's `carried`). So a vertex costs what its layout holds, not the
/// capacity of [`ClipVertex::attrs`].
#[derive(Default)]
pub struct ClipVertices {
    slots: Vec<ClipVertex>,
    len: usize,
}

impl ClipVertices {
    pub fn as_slice(&self) -> &[ClipVertex] {
        &self.slots[..self.len]
    }

    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// Drops every vertex after the first `len`.
    pub fn truncate(&mut self, len: usize) {
        self.len = self.len.min(len);
    }

    /// Keeps the vertices at `indices` (increasing, each below the length), moved to the front
    /// in that order: what a long primitive's next part shares with the part drawn.
    pub fn keep(&mut self, indices: &[usize]) {
        if indices.iter().any(|&i| i >= self.len) {
            return self.clear();
        }
        for (to, &from) in indices.iter().enumerate() {
            self.slots[to] = self.slots[from];
        }
        self.len = indices.len();
    }

    /// `n` more vertices at the end, for the stages to write.
    pub fn extend_by(&mut self, n: usize) -> &mut [ClipVertex] {
        let (start, end) = (self.len, self.len + n);
        if self.slots.len() < end {
            self.slots.resize(end, ClipVertex::default());
        }
        self.len = end;
        &mut self.slots[start..end]
    }
}
