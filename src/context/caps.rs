//! The capabilities glEnable/glDisable/glIsEnabled accept.

use crate::gl::enums::*;
use crate::gl::types::GLenum;
use super::texture::MAX_TEXTURE_UNITS;

/// Every capability of GL 1.3 that glint accepts, with whether glint's drawing honours it yet.
/// Enabling one that is accepted but not drawn yet says so once on stderr.
const CAPS: &[(GLenum, bool)] = &[
    (GL_DEPTH_TEST, true),
    (GL_CULL_FACE, true),
    (GL_LIGHTING, true),
    (GL_LIGHT0, true),
    (GL_LIGHT1, true),
    (GL_LIGHT2, true),
    (GL_LIGHT3, true),
    (GL_LIGHT4, true),
    (GL_LIGHT5, true),
    (GL_LIGHT6, true),
    (GL_LIGHT7, true),
    (GL_NORMALIZE, true),
    (GL_RESCALE_NORMAL, true),
    (GL_COLOR_MATERIAL, true),
    (GL_SCISSOR_TEST, true),
    (GL_DITHER, true),
    (GL_BLEND, true),
    (GL_ALPHA_TEST, true),
    (GL_STENCIL_TEST, true),
    (GL_FOG, true),
    (GL_COLOR_SUM, true),
    (GL_LINE_SMOOTH, false),
    (GL_POLYGON_SMOOTH, false),
    (GL_POINT_SMOOTH, true),
    (GL_POINT_SPRITE, true),
    (GL_LINE_STIPPLE, true),
    (GL_POLYGON_STIPPLE, true),
    (GL_POLYGON_OFFSET_FILL, true),
    (GL_POLYGON_OFFSET_LINE, true),
    (GL_POLYGON_OFFSET_POINT, true),
    (GL_COLOR_LOGIC_OP, true),
    (GL_INDEX_LOGIC_OP, false),
    (GL_CLIP_PLANE0, true),
    (GL_CLIP_PLANE1, true),
    (GL_CLIP_PLANE2, true),
    (GL_CLIP_PLANE3, true),
    (GL_CLIP_PLANE4, true),
    (GL_CLIP_PLANE5, true),
    (GL_AUTO_NORMAL, true),
    (GL_MAP1_VERTEX_3, true),
    (GL_MAP1_VERTEX_4, true),
    (GL_MAP1_COLOR_4, true),
    (GL_MAP1_NORMAL, true),
    (GL_MAP1_INDEX, true),
    (GL_MAP1_TEXTURE_COORD_1, true),
    (GL_MAP1_TEXTURE_COORD_2, true),
    (GL_MAP1_TEXTURE_COORD_3, true),
    (GL_MAP1_TEXTURE_COORD_4, true),
    (GL_MAP2_VERTEX_3, true),
    (GL_MAP2_VERTEX_4, true),
    (GL_MAP2_COLOR_4, true),
    (GL_MAP2_NORMAL, true),
    (GL_MAP2_INDEX, true),
    (GL_MAP2_TEXTURE_COORD_1, true),
    (GL_MAP2_TEXTURE_COORD_2, true),
    (GL_MAP2_TEXTURE_COORD_3, true),
    (GL_MAP2_TEXTURE_COORD_4, true),
    (GL_MULTISAMPLE, true),
    (GL_SAMPLE_ALPHA_TO_COVERAGE, false),
    (GL_SAMPLE_ALPHA_TO_ONE, false),
    (GL_SAMPLE_COVERAGE, false),
];

/// The capabilities each texture unit has of its own: glEnable and glIsEnabled act on the
/// active unit's (GL 1.3 section 3.8.15), with whether glint draws them yet.
pub const UNIT_CAPS: [(GLenum, bool); 8] = [
    (GL_TEXTURE_1D, true),
    (GL_TEXTURE_2D, true),
    (GL_TEXTURE_3D, true),
    (GL_TEXTURE_CUBE_MAP, true),
    (GL_TEXTURE_GEN_S, true),
    (GL_TEXTURE_GEN_T, true),
    (GL_TEXTURE_GEN_R, true),
    (GL_TEXTURE_GEN_Q, true),
];

/// The on/off state of every capability in [`CAPS`], and of every unit's [`UNIT_CAPS`].
#[derive(Clone, Debug, PartialEq)]
pub struct Caps {
    on: Vec<bool>,
    /// Bit `i` of unit `u`'s entry: `UNIT_CAPS[i]` is on for unit `u`.
    pub units: [u8; MAX_TEXTURE_UNITS],
}

impl Default for Caps {
    fn default() -> Self {
        let mut caps = Caps { on: vec![false; CAPS.len()], units: [0; MAX_TEXTURE_UNITS] };
        // GL's initial state: only dithering and multisampling are on.
        caps.set(GL_DITHER, true, 0);
        caps.set(GL_MULTISAMPLE, true, 0);
        caps
    }
}

impl Caps {
    fn index(cap: GLenum) -> Option<usize> {
        CAPS.iter().position(|&(c, _)| c == cap)
    }

    fn unit_bit(cap: GLenum) -> Option<u8> {
        UNIT_CAPS.iter().position(|&(c, _)| c == cap).map(|i| 1 << i)
    }

    /// Whether `cap` is a capability at all.
    pub fn is_valid(cap: GLenum) -> bool {
        Self::index(cap).is_some() || Self::unit_bit(cap).is_some()
    }

    /// Whether glint's drawing honours `cap` yet.
    pub fn is_drawn(cap: GLenum) -> bool {
        Self::index(cap).map(|i| CAPS[i].1).or_else(|| UNIT_CAPS.iter().find(|&&(c, _)| c == cap).map(|&(_, drawn)| drawn)) == Some(true)
    }

    /// Sets `cap` (texture unit `unit`'s, for a capability of [`UNIT_CAPS`]); false when it is
    /// not a capability.
    pub fn set(&mut self, cap: GLenum, on: bool, unit: usize) -> bool {
        if let Some(bit) = Self::unit_bit(cap) {
            let bits = &mut self.units[unit];
            *bits = if on { *bits | bit } else { *bits & !bit };
            return true;
        }
        match Self::index(cap) {
            Some(i) => {
                self.on[i] = on;
                true
            }
            None => false,
        }
    }

    /// The state of `cap` (unit `unit`'s, for a capability of [`UNIT_CAPS`]).
    pub fn get(&self, cap: GLenum, unit: usize) -> Option<bool> {
        if let Some(bit) = Self::unit_bit(cap) {
            return Some(self.units[unit] & bit != 0);
        }
        Self::index(cap).map(|i| self.on[i])
    }

    /// The state of a capability glint knows (unit 0's, for a unit's); false for anything else.
    pub fn is_on(&self, cap: GLenum) -> bool {
        self.get(cap, 0).unwrap_or(false)
    }

    /// Whether texture unit `unit` has `cap` of [`UNIT_CAPS`] on.
    pub fn unit_is_on(&self, unit: usize, cap: GLenum) -> bool {
        self.get(cap, unit).unwrap_or(false)
    }
}
