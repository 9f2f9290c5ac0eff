//! Texture state: texture objects and their images, parameters, the texture units (each with
//! its bindings, environment and coordinate generation; glActiveTexture selects the one the
//! calls act on), and what the fragment stages are given of them (each unit's texture of its
//! enabled target, when it is complete). GL 1.1 texture objects with GL 1.2-1.4's parameters,
//! for the 1D, 2D, 3D and cube-map targets; the calls are in `objects.rs`, `image.rs` (with depth
//! textures), `copy.rs`, `get_image.rs`, `mipmap.rs` (GL_GENERATE_MIPMAP), `params.rs`, `env.rs`
//! and `texgen.rs`, the derivation of the fragment stages in `stage.rs`. A unit's enables are
//! capabilities (`caps.rs`), its texture matrix stack is with the others (`matrix.rs`), its
//! current coordinates with the current values and its array with the arrays.

pub mod copy;
pub mod env;
pub mod get_image;
pub mod image;
pub mod mipmap;
pub mod objects;
pub mod params;
pub mod stage;
pub mod texgen;
pub mod units;

use crate::context::get::Values;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::raster::SharedImage;
use crate::vertex::texturing::BaseFormat;
use std::collections::HashMap;

/// GL_MAX_TEXTURE_UNITS, as softpipe reports it (and its GL_MAX_TEXTURE_COORDS).
pub const MAX_TEXTURE_UNITS: usize = crate::vertex::layout::MAX_TEXTURE_SETS;

/// GL_MAX_TEXTURE_SIZE, as softpipe reports it, and the levels it allows (16384 = 2^14).
pub const MAX_TEXTURE_SIZE: i32 = 16384;
pub const MAX_LEVELS: usize = 15;
/// GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT (softpipe's).
pub const MAX_ANISOTROPY: f32 = 16.0;
/// GL_MAX_TEXTURE_LOD_BIAS (softpipe's).
pub const MAX_LOD_BIAS: f32 = 16.0;
/// The most texel bytes one image may take (softpipe refuses resources beyond 1 GiB).
const MAX_IMAGE_BYTES: usize = 1 << 30;

/// The values a vector form of glTexParameter or glTexEnv reads: four colour components for
/// its colour pname `color` (integers normalized), one value by value for the others.
fn vector_shape(pname: GLenum, color: GLenum) -> crate::context::lighting::ParamShape {
    let is_color = pname == color;
    crate::context::lighting::ParamShape { count: if is_color { 4 } else { 1 }, color: is_color }
}

/// The texture targets glint keeps images for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    Texture1D,
    Texture2D,
    /// GL_TEXTURE_CUBE_MAP (GL 1.3): six square faces, each a 2D image chain.
    TextureCube,
    /// GL_TEXTURE_3D (GL 1.2): each level a stack of slices.
    Texture3D,
}

/// How many targets there are (the length of a unit's bindings).
pub const TARGETS: usize = 4;

/// GL_MAX_CUBE_MAP_TEXTURE_SIZE, as softpipe reports it (4096 = 2^12).
pub const MAX_CUBE_MAP_SIZE: i32 = 4096;

/// GL_MAX_3D_TEXTURE_SIZE, as softpipe reports it (2048 = 2^11).
pub const MAX_3D_SIZE: i32 = 2048;

impl Target {
    const ALL: [Target; TARGETS] = [Target::Texture1D, Target::Texture2D, Target::TextureCube, Target::Texture3D];

    /// The target a GL enum names for binding, parameters and enables, and whether it is its
    /// proxy (a cube face is none of these: see [`ImageTarget`]).
    pub fn from_gl(target: GLenum) -> Option<(Target, bool)> {
        Some(match target {
            GL_TEXTURE_1D => (Target::Texture1D, false),
            GL_TEXTURE_2D => (Target::Texture2D, false),
            GL_TEXTURE_CUBE_MAP => (Target::TextureCube, false),
            GL_TEXTURE_3D => (Target::Texture3D, false),
            GL_PROXY_TEXTURE_1D => (Target::Texture1D, true),
            GL_PROXY_TEXTURE_2D => (Target::Texture2D, true),
            GL_PROXY_TEXTURE_CUBE_MAP => (Target::TextureCube, true),
            GL_PROXY_TEXTURE_3D => (Target::Texture3D, true),
            _ => return None,
        })
    }

    pub fn gl(self) -> GLenum {
        match self {
            Target::Texture1D => GL_TEXTURE_1D,
            Target::Texture2D => GL_TEXTURE_2D,
            Target::TextureCube => GL_TEXTURE_CUBE_MAP,
            Target::Texture3D => GL_TEXTURE_3D,
        }
    }

    fn index(self) -> usize {
        self as usize
    }

    fn dims(self) -> usize {
        match self {
            Target::Texture1D => 1,
            Target::Texture2D | Target::TextureCube => 2,
            Target::Texture3D => 3,
        }
    }

    /// The largest image side, as softpipe reports it.
    fn max_size(self) -> i32 {
        match self {
            Target::TextureCube => MAX_CUBE_MAP_SIZE,
            Target::Texture3D => MAX_3D_SIZE,
            _ => MAX_TEXTURE_SIZE,
        }
    }

    /// How many levels an image may have (log2 of the largest side, plus one).
    pub fn max_levels(self) -> usize {
        self.max_size().ilog2() as usize + 1
    }

    pub fn faces(self) -> usize {
        match self {
            Target::TextureCube => FACES,
            _ => 1,
        }
    }
}

/// The cube-map faces.
pub const FACES: usize = 6;

/// What an image call (glTexImage, glTexSubImage, glCopyTex*, glGetTexImage,
/// glGetTexLevelParameter) names: a target's image, a cube map's face (GL_TEXTURE_CUBE_MAP
/// itself names none), or a proxy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageTarget {
    pub target: Target,
    pub face: usize,
    pub proxy: bool,
}

impl ImageTarget {
    pub fn from_gl(target: GLenum) -> Option<ImageTarget> {
        if (GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target) {
            let face = (target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize;
            return Some(ImageTarget { target: Target::TextureCube, face, proxy: false });
        }
        match Target::from_gl(target)? {
            (Target::TextureCube, false) => None,
            (target, proxy) => Some(ImageTarget { target, face: 0, proxy }),
        }
    }

    /// As [`Self::from_gl`], for a call of `dims` dimensions (glTexImage1D takes 1D targets).
    pub fn of_dims(target: GLenum, dims: usize) -> Option<ImageTarget> {
        Self::from_gl(target).filter(|t| t.target.dims() == dims)
    }
}

/// One mipmap level's image.
#[derive(Clone, Debug)]
pub struct Level {
    pub width: usize,
    pub height: usize,
    /// GL_TEXTURE_DEPTH: a 3D level's slices, each `width` x `height` (1 for the other
    /// targets).
    pub slices: usize,
    /// The internal format as the program named it (what GL_TEXTURE_INTERNAL_FORMAT answers).
    pub internal_format: GLenum,
    pub base: BaseFormat,
    /// The bits of a depth texture's depths (GL 1.4), 0 for colours.
    pub depth_bits: u32,
    /// The texels, RGBA 8 bits each, expanded by the base format (a depth texture's depth as
    /// a little-endian integer of `depth_bits` in each texel's four bytes), a 3D level's
    /// slices one below the other; none for a proxy.
    pub image: Option<SharedImage>,
}

impl Level {
    pub fn is_depth(&self) -> bool {
        self.depth_bits > 0
    }
}

/// glTexParameter's state of a texture object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexParams {
    pub min_filter: GLenum,
    pub mag_filter: GLenum,
    pub wrap: [GLenum; 3],
    pub border_color: [f32; 4],
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: i32,
    pub max_level: i32,
    pub lod_bias: f32,
    pub priority: f32,
    pub generate_mipmap: bool,
    /// GL_TEXTURE_COMPARE_MODE is GL_COMPARE_R_TO_TEXTURE.
    pub compare: bool,
    pub compare_func: GLenum,
    pub depth_mode: GLenum,
    /// GL_TEXTURE_MAX_ANISOTROPY_EXT.
    pub max_anisotropy: f32,
}

impl Default for TexParams {
    fn default() -> Self {
        TexParams {
            min_filter: GL_NEAREST_MIPMAP_LINEAR,
            mag_filter: GL_LINEAR,
            wrap: [GL_REPEAT; 3],
            border_color: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            priority: 1.0,
            generate_mipmap: false,
            compare: false,
            compare_func: GL_LEQUAL,
            depth_mode: GL_LUMINANCE,
            max_anisotropy: 1.0,
        }
    }
}

/// A texture object: its target once bound, its levels and parameters.
#[derive(Clone, Debug, Default)]
pub struct TextureObject {
    pub target: Option<Target>,
    pub levels: Vec<Option<Level>>,
    pub params: TexParams,
}

impl TextureObject {
    fn new(target: Option<Target>) -> Self {
        TextureObject { target, levels: vec![None; MAX_LEVELS], params: TexParams::default() }
    }

    /// Level `level` of face 0 (the image of a 1D or 2D texture).
    pub fn level(&self, level: usize) -> Option<&Level> {
        self.face_level(0, level)
    }

    pub fn face_level(&self, face: usize, level: usize) -> Option<&Level> {
        (level < MAX_LEVELS).then(|| self.levels.get(face * MAX_LEVELS + level)).flatten().and_then(Option::as_ref)
    }

    /// Where level `level` of face `face` is kept (both in range: the callers checked them);
    /// a cube map's other faces get their room when first given.
    pub fn slot_mut(&mut self, face: usize, level: usize) -> &mut Option<Level> {
        let index = face * MAX_LEVELS + level;
        if index >= self.levels.len() {
            self.levels.resize(MAX_LEVELS * FACES, None);
        }
        &mut self.levels[index]
    }
}

/// glTexEnv's state of a unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvState {
    pub mode: GLenum,
    pub color: [f32; 4],
    pub combine: env::CombineState,
    /// GL_TEXTURE_FILTER_CONTROL's GL_TEXTURE_LOD_BIAS.
    pub lod_bias: f32,
}

impl Default for EnvState {
    fn default() -> Self {
        EnvState { mode: GL_MODULATE, color: [0.0; 4], combine: env::CombineState::default(), lod_bias: 0.0 }
    }
}

/// The state of a texture unit: its bindings, environment and coordinate generation (what
/// GL_TEXTURE_BIT saves of it, with its enables).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct UnitState {
    /// The object bound to each target (0: the target's default object).
    pub bound: [u32; TARGETS],
    pub env: EnvState,
    pub texgen: texgen::TexGenState,
}

/// What glPushAttrib(GL_TEXTURE_BIT) saves: the active unit, every unit's bindings,
/// environment and generation, and the parameters of the objects bound then.
#[derive(Clone, Debug)]
pub struct TextureSnapshot {
    active: usize,
    units: [UnitState; MAX_TEXTURE_UNITS],
    bound_params: [[TexParams; TARGETS]; MAX_TEXTURE_UNITS],
}

/// Every texture object of a context and its units' state.
#[derive(Debug)]
pub struct TextureState {
    /// Named objects (generated or bound names).
    objects: HashMap<u32, TextureObject>,
    /// Each target's default object (name 0) and proxy.
    defaults: [TextureObject; TARGETS],
    proxies: [TextureObject; TARGETS],
    pub units: [UnitState; MAX_TEXTURE_UNITS],
    /// glActiveTexture's unit, which the texture calls act on.
    pub active: usize,
}

impl Default for TextureState {
    fn default() -> Self {
        TextureState {
            objects: HashMap::new(),
            defaults: Target::ALL.map(|t| TextureObject::new(Some(t))),
            proxies: Target::ALL.map(|t| TextureObject::new(Some(t))),
            units: [UnitState::default(); MAX_TEXTURE_UNITS],
            active: 0,
        }
    }
}

impl TextureState {
    /// The active unit's state.
    pub fn unit(&self) -> &UnitState {
        &self.units[self.active]
    }

    pub fn unit_mut(&mut self) -> &mut UnitState {
        &mut self.units[self.active]
    }

    pub fn snapshot(&self) -> TextureSnapshot {
        let bound_params = std::array::from_fn(|unit| Target::ALL.map(|t| self.bound_on(unit, t).params));
        TextureSnapshot { active: self.active, units: self.units, bound_params }
    }

    /// Puts back a snapshot: the active unit, the bindings, the environments, and the
    /// parameters of the objects that were bound, where they still exist.
    pub fn restore(&mut self, saved: &TextureSnapshot) {
        self.units = saved.units;
        self.active = saved.active;
        for unit in 0..MAX_TEXTURE_UNITS {
            for target in Target::ALL {
                let name = self.units[unit].bound[target.index()];
                if name != 0 && !self.objects.contains_key(&name) {
                    self.units[unit].bound[target.index()] = 0;
                    continue;
                }
                self.bound_on_mut(unit, target).params = saved.bound_params[unit][target.index()];
            }
        }
    }

    /// glGet's texture state (the active unit's) and limits (softpipe's).
    pub fn get(&self, pname: GLenum) -> Option<Values> {
        Some(match pname {
            GL_TEXTURE_BINDING_1D => Values::ints(&[self.unit().bound[Target::Texture1D.index()] as i32]),
            GL_TEXTURE_BINDING_2D => Values::ints(&[self.unit().bound[Target::Texture2D.index()] as i32]),
            GL_TEXTURE_BINDING_CUBE_MAP => Values::ints(&[self.unit().bound[Target::TextureCube.index()] as i32]),
            GL_TEXTURE_BINDING_3D => Values::ints(&[self.unit().bound[Target::Texture3D.index()] as i32]),
            GL_ACTIVE_TEXTURE => Values::ints(&[(GL_TEXTURE0 as usize + self.active) as i32]),
            GL_MAX_TEXTURE_UNITS => Values::ints(&[MAX_TEXTURE_UNITS as i32]),
            GL_MAX_CUBE_MAP_TEXTURE_SIZE => Values::ints(&[MAX_CUBE_MAP_SIZE]),
            GL_MAX_3D_TEXTURE_SIZE => Values::ints(&[MAX_3D_SIZE]),
            GL_MAX_TEXTURE_SIZE => Values::ints(&[MAX_TEXTURE_SIZE]),
            GL_MAX_TEXTURE_LOD_BIAS => Values::floats(&[MAX_LOD_BIAS]),
            GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT => Values::floats(&[MAX_ANISOTROPY]),
            _ => return None,
        })
    }

    /// The object bound to `target` (or its proxy) on the active unit.
    pub fn bound(&self, target: Target, proxy: bool) -> &TextureObject {
        if proxy {
            return &self.proxies[target.index()];
        }
        self.bound_on(self.active, target)
    }

    pub fn bound_mut(&mut self, target: Target, proxy: bool) -> &mut TextureObject {
        if proxy {
            return &mut self.proxies[target.index()];
        }
        self.bound_on_mut(self.active, target)
    }

    /// The object bound to `target` on unit `unit`.
    pub fn bound_on(&self, unit: usize, target: Target) -> &TextureObject {
        match self.units[unit].bound[target.index()] {
            0 => &self.defaults[target.index()],
            name => self.objects.get(&name).unwrap_or(&self.defaults[target.index()]),
        }
    }

    fn bound_on_mut(&mut self, unit: usize, target: Target) -> &mut TextureObject {
        match self.units[unit].bound[target.index()] {
            0 => &mut self.defaults[target.index()],
            name => self.objects.entry(name).or_insert_with(|| TextureObject::new(Some(target))),
        }
    }
}

