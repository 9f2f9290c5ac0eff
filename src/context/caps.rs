//! The capabilities glEnable/glDisable/glIsEnabled accept.

use crate::gl::enums::*;
use crate::gl::types::GLenum;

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
    (GL_TEXTURE_1D, true),
    (GL_TEXTURE_2D, true),
    (GL_TEXTURE_3D, false),
    (GL_TEXTURE_CUBE_MAP, false),
    (GL_TEXTURE_GEN_S, true),
    (GL_TEXTURE_GEN_T, true),
    (GL_TEXTURE_GEN_R, true),
    (GL_TEXTURE_GEN_Q, true),
    (GL_LINE_SMOOTH, false),
    (GL_POLYGON_SMOOTH, false),
    (GL_POINT_SMOOTH, false),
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

/// The on/off state of every capability in [`CAPS`].
#[derive(Clone, Debug, PartialEq)]
pub struct Caps {
    on: Vec<bool>,
}

impl Default for Caps {
    fn default() -> Self {
        let mut caps = Caps { on: vec![false; CAPS.len()] };
        // GL's initial state: only dithering and multisampling are on.
        caps.set(GL_DITHER, true);
        caps.set(GL_MULTISAMPLE, true);
        caps
    }
}

impl Caps {
    fn index(cap: GLenum) -> Option<usize> {
        CAPS.iter().position(|&(c, _)| c == cap)
    }

    /// Whether `cap` is a capability at all.
    pub fn is_valid(cap: GLenum) -> bool {
        Self::index(cap).is_some()
    }

    /// Whether glint's drawing honours `cap` yet.
    pub fn is_drawn(cap: GLenum) -> bool {
        Self::index(cap).is_some_and(|i| CAPS[i].1)
    }

    /// Sets `cap`; false when it is not a capability.
    pub fn set(&mut self, cap: GLenum, on: bool) -> bool {
        match Self::index(cap) {
            Some(i) => {
                self.on[i] = on;
                true
            }
            None => false,
        }
    }

    pub fn get(&self, cap: GLenum) -> Option<bool> {
        Self::index(cap).map(|i| self.on[i])
    }

    /// The state of a capability glint knows; false for anything else.
    pub fn is_on(&self, cap: GLenum) -> bool {
        self.get(cap).unwrap_or(false)
    }
}
