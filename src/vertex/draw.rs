//! The primitive stages: assembly, facing and culling, clipping, perspective division and the
//! viewport transform, then the rasterizer. Everything here is chosen per batch from a
//! [`DrawState`] the GL layer builds once per state change.

use super::assemble::{assemble, Assembled, Mode};
use super::clip::{clip_line, clip_triangle, outcode, ClipPolygon};
use super::lighting::LightingPlan;
use super::{layout, AttribLayout, ClipVertex};
use crate::raster::{ColorShader, FragmentOps, FragmentShader, Framebuffer, Lanes, RasterState, RasterVertex, Rasterizer, ShaderProgram, Shading, StateId, MAX_VARYINGS};
use std::sync::Arc;
use glam::Vec3;

/// Which faces glCullFace discards.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CullFace {
    Front,
    Back,
    FrontAndBack,
}

/// x_w = x_ndc * scale + translate, and likewise for y and z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewportTransform {
    pub scale: Vec3,
    pub translate: Vec3,
}

impl ViewportTransform {
    /// The transform for glViewport(x, y, width, height) and glDepthRange(near, far).
    pub fn new(x: i32, y: i32, width: i32, height: i32, near: f64, far: f64) -> Self {
        let (hw, hh) = (width as f32 / 2.0, height as f32 / 2.0);
        ViewportTransform {
            scale: Vec3::new(hw, hh, ((far - near) / 2.0) as f32),
            translate: Vec3::new(x as f32 + hw, y as f32 + hh, ((near + far) / 2.0) as f32),
        }
    }

    /// Perspective division and viewport, multiplying by 1/w as gallium's draw module does.
    #[inline]
    fn to_window(&self, v: &ClipVertex, n: usize) -> RasterVertex {
        let inv_w = 1.0 / v.clip.w;
        let mut out = RasterVertex {
            x: v.clip.x * inv_w * self.scale.x + self.translate.x,
            y: v.clip.y * inv_w * self.scale.y + self.translate.y,
            z: v.clip.z * inv_w * self.scale.z + self.translate.z,
            inv_w,
            varyings: [0.0; MAX_VARYINGS],
        };
        out.varyings[..n].copy_from_slice(&v.attrs[..n]);
        out
    }
}

/// The state the primitive stages need, derived from GL state once per change.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawState {
    pub viewport: ViewportTransform,
    pub cull: Option<CullFace>,
    pub front_face_ccw: bool,
    pub flat: bool,
    pub layout: AttribLayout,
    pub ops: FragmentOps,
    pub line_width: f32,
    pub point_size: f32,
    /// The lighting evaluated per pixel, for GL_PHONG_WIN.
    pub pixel_lighting: Option<LightingPlan>,
}

/// Scratch storage reused across batches.
#[derive(Default)]
pub struct PrimitiveStages {
    clipped: ClipPolygon,
    scratch: ClipPolygon,
    outcodes: Vec<u8>,
    /// The window coordinates of the batch's vertices that are inside the view volume, each
    /// computed once however many primitives share it.
    window: Vec<RasterVertex>,
    registered: Option<RegisteredStates>,
}

/// The rasterizer states registered for the last [`DrawState`] drawn.
struct RegisteredStates {
    draw: DrawState,
    front: StateId,
    back: StateId,
}

/// The shader for a primitive: plain colour, colour plus separate specular, or per-pixel lighting.
struct ColorSumShader;

impl FragmentShader for ColorSumShader {
    #[inline]
    fn shade(&self, v: &[f32; MAX_VARYINGS]) -> [f32; 4] {
        // The secondary colour adds to RGB only; alpha comes from the primary colour.
        [v[0] + v[4], v[1] + v[5], v[2] + v[6], v[3]]
    }

    #[inline(always)]
    fn shade_lanes<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], _count: usize, rgba: &mut [Lanes<L>; 4]) {
        for c in 0..3 {
            for k in 0..L {
                rgba[c][k] = v[c][k] + v[c + 4][k];
            }
        }
        rgba[3] = v[3];
    }
}

struct PixelLightingShader {
    plan: Arc<LightingPlan>,
    back_facing: bool,
}

impl FragmentShader for PixelLightingShader {
    #[inline]
    fn shade(&self, v: &[f32; MAX_VARYINGS]) -> [f32; 4] {
        self.plan.shade_pixel(v, self.back_facing)
    }
}

/// Everything one batch draws into.
pub struct Target<'a> {
    pub fb: &'a mut Framebuffer,
    pub raster: &'a mut Rasterizer,
}

impl PrimitiveStages {
    /// Draws `verts` (already through the per-vertex stages) as primitives of `mode`: they are
    /// queued on the framebuffer, which draws them before anything reads it.
    pub fn draw(&mut self, mode: Mode, verts: &[ClipVertex], state: &DrawState, target: &mut Target) {
        let ids = self.register(state, target.fb);
        let n = state.layout.carried;
        self.outcodes.clear();
        self.outcodes.extend(verts.iter().map(|v| outcode(v.clip)));
        self.window.clear();
        self.window.extend(verts.iter().zip(&self.outcodes).map(|(v, &code)| {
            if code == 0 { state.viewport.to_window(v, n) } else { RasterVertex::default() }
        }));
        let codes = std::mem::take(&mut self.outcodes);
        assemble(mode, verts.len(), |prim| match prim {
            Assembled::Triangle { v, provoking } => self.triangle(verts, &codes, v, provoking, state, ids, target.fb),
            Assembled::Line { v, provoking } => self.line(verts, &codes, v, provoking, state, ids, target.fb),
            Assembled::Point(i) => self.point(i, codes[i], state, ids, target.fb),
        });
        self.outcodes = codes;
    }

    /// The framebuffer states for `state`, front- and back-facing, registered again only when
    /// the state changed or the framebuffer freed them.
    fn register(&mut self, state: &DrawState, fb: &mut Framebuffer) -> [StateId; 2] {
        if let Some(r) = &self.registered {
            if fb.is_state_valid(r.front) && fb.is_state_valid(r.back) && r.draw == *state {
                return [r.front, r.back];
            }
        }
        let raster_state = |program: Arc<dyn ShaderProgram>| RasterState { ops: state.ops, varying_count: state.layout.rasterized, program };
        let (front, back) = match (&state.pixel_lighting, state.layout.secondary) {
            (Some(plan), _) => {
                let plan = Arc::new(plan.clone());
                let front = fb.register_state(raster_state(Arc::new(PixelLightingShader { plan: plan.clone(), back_facing: false })));
                let back = fb.register_state(raster_state(Arc::new(PixelLightingShader { plan, back_facing: true })));
                (front, back)
            }
            (None, true) => {
                let id = fb.register_state(raster_state(Arc::new(ColorSumShader)));
                (id, id)
            }
            (None, false) => {
                let id = fb.register_state(raster_state(Arc::new(ColorShader)));
                (id, id)
            }
        };
        self.registered = Some(RegisteredStates { draw: state.clone(), front, back });
        [front, back]
    }

    #[allow(clippy::too_many_arguments)]
    fn triangle(&mut self, verts: &[ClipVertex], codes: &[u8], v: [usize; 3], provoking: usize, state: &DrawState, ids: [StateId; 2], fb: &mut Framebuffer) {
        let c = v.map(|i| codes[i]);
        if c[0] & c[1] & c[2] != 0 {
            return; // wholly outside one plane
        }
        if c[0] | c[1] | c[2] == 0 {
            // Wholly inside: clipping would hand back the same three vertices.
            let mut window = v.map(|i| self.window[i]);
            return polygon(&mut window, &verts[provoking], state, ids, fb);
        }
        let n = state.layout.carried;
        clip_triangle([&verts[v[0]], &verts[v[1]], &verts[v[2]]], c, n, &mut self.clipped, &mut self.scratch);
        let poly = &self.clipped;
        if poly.len < 3 {
            return;
        }
        let mut window = [RasterVertex::default(); super::clip::MAX_CLIPPED];
        for (k, cv) in poly.as_slice().iter().enumerate() {
            window[k] = state.viewport.to_window(cv, n);
        }
        polygon(&mut window[..poly.len], &verts[provoking], state, ids, fb);
    }

    #[allow(clippy::too_many_arguments)]
    fn line(&mut self, verts: &[ClipVertex], codes: &[u8], v: [usize; 2], provoking: usize, state: &DrawState, ids: [StateId; 2], fb: &mut Framebuffer) {
        let n = state.layout.carried;
        let Some(seg) = clip_line(&verts[v[0]], &verts[v[1]], [codes[v[0]], codes[v[1]]], n) else { return };
        let mut w = seg.map(|cv| state.viewport.to_window(&cv, n));
        let shading = if state.flat {
            for x in w.iter_mut() {
                x.varyings = verts[provoking].attrs;
            }
            Shading::Flat
        } else {
            Shading::Smooth
        };
        fb.queue_line(&w, state.line_width, shading, ids[0]);
    }

    fn point(&mut self, i: usize, code: u8, state: &DrawState, ids: [StateId; 2], fb: &mut Framebuffer) {
        if code != 0 {
            return;
        }
        fb.queue_point(&self.window[i], state.point_size, Shading::Flat, ids[0]);
    }
}

/// Facing, culling, two-sided colour selection and flat shading for a convex polygon in window
/// coordinates (a triangle, or what clipping made of one), then its fan of triangles.
fn polygon(window: &mut [RasterVertex], provoking: &ClipVertex, state: &DrawState, ids: [StateId; 2], fb: &mut Framebuffer) {
    let area = signed_area(window);
    if !(area != 0.0) {
        return; // degenerate (or NaN) in window space
    }
    let front = (area > 0.0) == state.front_face_ccw;
    if let Some(cull) = state.cull {
        if cull == CullFace::FrontAndBack || (cull == CullFace::Front) == front {
            return;
        }
    }
    let back_colors = state.layout.two_sided && !front;
    if back_colors {
        for w in window.iter_mut() {
            select_back_colors(&mut w.varyings);
        }
    }
    let shading = if state.flat && !state.layout.per_pixel_lighting {
        let mut flat = provoking.attrs;
        if back_colors {
            select_back_colors(&mut flat);
        }
        for w in window.iter_mut() {
            w.varyings = flat;
        }
        Shading::Flat
    } else {
        Shading::Smooth
    };
    let id = if front { ids[0] } else { ids[1] };
    for k in 1..window.len() - 1 {
        fb.queue_triangle(&[window[0], window[k], window[k + 1]], shading, id);
    }
}

/// Twice the signed area of a window-space polygon (positive when counter-clockwise).
fn signed_area(poly: &[RasterVertex]) -> f32 {
    let n = poly.len();
    (0..n).map(|i| {
        let (a, b) = (&poly[i], &poly[(i + 1) % n]);
        a.x * b.y - b.x * a.y
    }).sum()
}

fn select_back_colors(attrs: &mut [f32; MAX_VARYINGS]) {
    attrs.copy_within(layout::BACK_PRIMARY..layout::BACK_SECONDARY + 4, layout::FRONT_PRIMARY);
}
