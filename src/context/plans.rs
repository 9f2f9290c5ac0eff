//! The stage plans derived from GL state, and the draw of a batch through them.
//!
//! Two plans are derived, each once per change of the state it reads: the vertex stages
//! ([`VertexPlan`]: matrices, lighting, which coordinates are carried) and a snapshot of what
//! the primitive and fragment stages read ([`DrawState`]: viewport, faces, fragment operations,
//! fragment programs...). A state call names the plan its change makes stale ([`Derived`]), and
//! only that one is derived again, at the next draw: a glTranslate between two objects derives
//! the vertex stages alone. The snapshot is shared as an `Arc` whose identity stands for its
//! value: one derived again equal to the last is dropped for the last, so the primitive stages
//! tell "the same state" per draw by comparing pointers, and keep the framebuffer states they
//! registered for it.

use super::{get, select, Batch, Context};
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::raster::{DepthFunc, FragmentOps};
use crate::vertex::draw::{CullFace, DrawState, ShadeModel, ViewportTransform};
use crate::vertex::fragment::{FragmentPrograms, FragmentStages};
use crate::vertex::layout::{VaryingLayout, MAX_TEXTURE_SETS};
use crate::vertex::lighting::LightingPlan;
use crate::vertex::normals::NormalTransform;
use crate::vertex::texgen::TexGen;
use crate::vertex::transform::{ColorStage, ExtraOutputs, VertexPlan};
use crate::vertex::{MoreAttribs, ObjectVertex};
use glam::Mat4;
use std::sync::Arc;

/// Which derived plans a state change makes stale.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Derived {
    /// The vertex stages: matrices, lighting, normal scaling, the texture and fog coordinates
    /// carried. (A change there that changes the varyings or the fragment stages makes the
    /// draw state stale too, found when the vertex stages are derived again.)
    VertexStages,
    /// The draw state: everything else the primitive and fragment stages read.
    DrawState,
    /// Both (a change of several kinds of state at once, such as glPopAttrib).
    All,
}

/// The capabilities the vertex stages read; every other one is the draw state's.
const VERTEX_CAPS: [GLenum; 22] = [
    GL_LIGHTING,
    GL_LIGHT0,
    GL_LIGHT1,
    GL_LIGHT2,
    GL_LIGHT3,
    GL_LIGHT4,
    GL_LIGHT5,
    GL_LIGHT6,
    GL_LIGHT7,
    GL_COLOR_MATERIAL,
    GL_NORMALIZE,
    GL_RESCALE_NORMAL,
    GL_FOG,
    GL_COLOR_SUM,
    GL_TEXTURE_1D,
    GL_TEXTURE_2D,
    GL_TEXTURE_3D,
    GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_GEN_S,
    GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R,
    GL_TEXTURE_GEN_Q,
];

impl Derived {
    /// The plan glEnable or glDisable of `cap` makes stale.
    pub fn by_capability(cap: GLenum) -> Derived {
        if VERTEX_CAPS.contains(&cap) {
            Derived::VertexStages
        } else {
            Derived::DrawState
        }
    }
}

/// The plans as last derived.
#[derive(Default)]
pub(super) struct Plans {
    /// `None` when stale.
    vertex: Option<VertexPlan>,
    /// The last snapshot, kept while stale to compare the next one with.
    draw: Option<Arc<DrawState>>,
    draw_stale: bool,
    /// The last fragment stages and their programs, kept across state changes so that a
    /// change that keeps the stages keeps the programs (and the snapshot, equal, its identity).
    fragment: Option<(FragmentStages, FragmentPrograms)>,
}

impl Plans {
    fn stale(&mut self, derived: Derived) {
        if derived != Derived::DrawState {
            self.vertex = None;
        }
        if derived != Derived::VertexStages {
            self.draw_stale = true;
        }
    }

    /// Both plans, when derived and not stale.
    pub(super) fn current(&self) -> Option<(&VertexPlan, &Arc<DrawState>)> {
        match (&self.vertex, &self.draw) {
            (Some(vertex), Some(draw)) if !self.draw_stale => Some((vertex, draw)),
            _ => None,
        }
    }
}

impl Context {
    /// Marks the plans that a state change makes stale; they are derived again at the next draw.
    pub fn invalidate(&mut self, derived: Derived) {
        self.plans.stale(derived);
    }

    /// Derives again what is stale (then `self.plans.current()` has both plans).
    pub(super) fn derive_plans(&mut self) {
        self.derive_vertex_stages();
        self.derive_draw_state();
    }

    fn derive_vertex_stages(&mut self) {
        if self.plans.vertex.is_some() {
            return;
        }
        let vertex = self.vertex_plan();
        // The snapshot holds the varying layout and the fragment programs made for the
        // vertex stages' colour stage: when either changes, it is stale too.
        let layout_changed = self.plans.draw.as_ref().is_some_and(|draw| draw.layout != vertex.layout);
        let stages = self.fragment_stages(&vertex);
        let stages_changed = self.plans.fragment.as_ref().is_none_or(|(last, _)| *last != stages);
        if layout_changed || stages_changed {
            self.plans.draw_stale = true;
        }
        self.plans.vertex = Some(vertex);
    }

    fn derive_draw_state(&mut self) {
        if !self.plans.draw_stale && self.plans.draw.is_some() {
            return;
        }
        let Some(vertex) = &self.plans.vertex else { return };
        let (layout, stages) = (vertex.layout, self.fragment_stages(vertex));
        let draw = self.draw_state(layout, stages);
        let plans = &mut self.plans;
        if plans.draw.as_deref() != Some(&draw) {
            plans.draw = Some(Arc::new(draw));
        }
        plans.draw_stale = false;
    }

    fn vertex_plan(&self) -> VertexPlan {
        let modelview = *self.matrices.modelview.top();
        let projection = *self.matrices.projection.top();
        let lighting = self.caps.is_on(GL_LIGHTING);
        let phong = self.state.shade_model == GL_PHONG_WIN;
        let color = match (lighting, phong) {
            (false, _) => ColorStage::PassThrough,
            (true, false) => ColorStage::PerVertex(LightingPlan::new(&self.lighting.inputs, &self.light_enables())),
            (true, true) => ColorStage::PerPixel(LightingPlan::new(&self.lighting.inputs, &self.light_enables())),
        };
        let normals = NormalTransform::new(&modelview, self.caps.is_on(GL_NORMALIZE), self.caps.is_on(GL_RESCALE_NORMAL));
        let texture_sets = self.texture_sets();
        let extra = ExtraOutputs {
            texture_sets,
            fog: self.fog_enabled(),
            fog_from_coordinate: self.fog.coord_source == GL_FOG_COORDINATE,
            color_sum: self.caps.is_on(GL_COLOR_SUM),
            point_size: self.point_size_stage(),
        };
        let mut plan = VertexPlan::new(modelview, projection, normals, color, self.texture_matrices(), extra);
        if texture_sets != 0 {
            plan.texgen = self.texgens(texture_sets);
        }
        plan
    }

    /// The fragment stages that go with `vertex` in the current state.
    fn fragment_stages(&self, vertex: &VertexPlan) -> FragmentStages {
        let texturing = if vertex.layout.texture_sets == 0 { Vec::new() } else { self.texturing_stages(&vertex.layout.texcoords) };
        FragmentStages::new(&vertex.color, &vertex.layout).with_texturing(texturing)
    }

    /// The snapshot for the current state, with the vertex stages' `layout` and fragment `stages`.
    fn draw_state(&mut self, layout: VaryingLayout, stages: FragmentStages) -> DrawState {
        let programs = self.fragment_programs(stages);
        let ops = self.fragment_ops(layout.fog);
        DrawState {
            polygon_ops: FragmentOps { polygon_stipple: self.polygon_stipple_pattern(), ..ops },
            viewport: self.viewport_transform(),
            cull: self.cull_mode(),
            front_face_ccw: self.state.front_face == GL_CCW,
            shade: ShadeModel::new(self.state.shade_model == GL_FLAT, &layout),
            layout,
            ops,
            line_width: drawn_size(self.state.line_width),
            point_size: drawn_size(self.clamped_point_size()),
            programs,
            user_clip: self.user_clip_planes(),
            polygon_modes: self.polygon_modes(),
            offset: self.polygon_offset_stage(),
            line_stipple: self.line_stipple(),
            samples: self.queries.active_counter(),
            points: self.point_shape(),
        }
    }

    /// The texture units whose coordinates the vertex stages carry: those that texture (an
    /// enabled target with a complete texture).
    fn texture_sets(&self) -> u8 {
        self.texturing_units()
    }

    /// The coordinate generation of each unit of `texture_sets` (those carried) that generates.
    fn texgens(&self, texture_sets: u8) -> [Option<TexGen>; MAX_TEXTURE_SETS] {
        std::array::from_fn(|unit| if texture_sets & (1 << unit) != 0 { self.texgen_plan(unit) } else { None })
    }

    /// The texture matrix of each unit, `None` where it is the identity.
    fn texture_matrices(&self) -> [Option<Mat4>; MAX_TEXTURE_SETS] {
        std::array::from_fn(|unit| Some(*self.matrices.texture[unit].top()).filter(|m| *m != Mat4::IDENTITY))
    }

    /// The programs of `stages`: the last ones when the stages are the same.
    fn fragment_programs(&mut self, stages: FragmentStages) -> FragmentPrograms {
        if let Some((last, programs)) = &self.plans.fragment {
            if *last == stages {
                return programs.clone();
            }
        }
        let programs = stages.programs();
        self.plans.fragment = Some((stages, programs.clone()));
        programs
    }

    fn viewport_transform(&self) -> ViewportTransform {
        let [x, y, w, h] = self.state.viewport;
        let [n, f] = self.state.depth_range;
        ViewportTransform::new(x, y, w, h, n, f)
    }

    fn cull_mode(&self) -> Option<CullFace> {
        if !self.caps.is_on(GL_CULL_FACE) {
            return None;
        }
        Some(match self.state.cull_face {
            GL_FRONT => CullFace::Front,
            GL_BACK => CullFace::Back,
            _ => CullFace::FrontAndBack,
        })
    }

    /// The per-fragment operations; the fog coordinate, when fog is on, is varying `fog`.
    pub(super) fn fragment_ops(&self, fog: Option<usize>) -> FragmentOps {
        FragmentOps {
            depth_test: self.caps.is_on(GL_DEPTH_TEST).then(|| depth_func(self.state.depth_func)),
            depth_write: self.state.depth_mask,
            color_mask: self.state.color_mask,
            scissor: self.scissor_rect(),
            fog: fog.map(|coordinate| self.fog.stage(coordinate)),
            count_samples: self.queries.active_counter().is_some(),
            ..self.fragment_test_ops()
        }
    }

    /// Runs a batch's vertices through the vertex stages, then its first `drawn` through the
    /// primitive stages into the framebuffer (or, in GL_SELECT and GL_FEEDBACK, into their
    /// buffers).
    pub(super) fn draw_batch(&mut self, batch: &Batch, drawn: usize) {
        self.run_vertex_stages(&batch.vertices, &batch.more, batch.carried);
        self.derive_plans();
        let Some((_, draw)) = self.plans.current() else { return };
        let vertices = &batch.vertices[..drawn.min(batch.vertices.len())];
        if self.render_modes.mode() != select::RenderMode::Render {
            let draw = draw.clone();
            return self.select_or_feedback_batch(batch.mode, batch.part, vertices, &draw);
        }
        self.stages.capture_edge_flags(draw, vertices.iter().map(|v| v.edge_flag));
        let clip = self.clip_vertices.as_slice();
        self.stages.draw(batch.mode, batch.part, &clip[..vertices.len().min(clip.len())], draw, &mut self.framebuffer);
    }

    /// The vertex stages over `vertices` but the first `carried` (whose clip vertices are
    /// there already), into `self.clip_vertices`: each run of vertices lit with the material
    /// glMaterial gave it between glBegin and glEnd, when it did (per-pixel lighting, which
    /// lights in the fragment stage, uses the last material for them all).
    fn run_vertex_stages(&mut self, vertices: &[ObjectVertex], more: &[MoreAttribs], carried: usize) {
        // The stages read `more` only when it holds every vertex's (see `Batch`).
        let more_of = |start: usize, end: usize| if more.len() == vertices.len() { &more[start..end] } else { &[][..] };
        self.clip_vertices.truncate(carried);
        let segments = std::mem::take(&mut self.material_segments);
        let final_materials = self.lighting.inputs.materials;
        for (k, segment) in segments.iter().enumerate() {
            let end = segments.get(k + 1).map_or(vertices.len(), |s| s.first_vertex).min(vertices.len());
            let start = segment.first_vertex.max(carried).min(end);
            self.lighting.inputs.materials = segment.materials;
            self.invalidate(Derived::VertexStages);
            self.append_vertex_stages(&vertices[start..end], more_of(start, end));
        }
        if !segments.is_empty() {
            self.lighting.inputs.materials = final_materials;
            self.invalidate(Derived::VertexStages);
            self.derive_vertex_stages();
        } else {
            let start = carried.min(vertices.len());
            self.append_vertex_stages(&vertices[start..], more_of(start, vertices.len()));
        }
        self.material_segments = segments;
        self.material_segments.clear();
    }

    fn append_vertex_stages(&mut self, vertices: &[ObjectVertex], more: &[MoreAttribs]) {
        self.derive_vertex_stages();
        if let Some(vertex) = &self.plans.vertex {
            vertex.run_appending(vertices, more, &mut self.clip_vertices);
        }
    }
}

/// A line width or point size as drawn: at most the largest of the range glGet reports (GL
/// clamps to it, so FLT_MAX and infinity draw as Mesa draws them), and NaN the smallest.
fn drawn_size(size: f32) -> f32 {
    let [smallest, largest] = get::SIZE_RANGE;
    if size.is_nan() { smallest } else { size.min(largest) }
}

/// The rasterizer's depth comparison for a GL depth function (validated on entry).
pub(super) fn depth_func(func: GLenum) -> DepthFunc {
    match func {
        GL_NEVER => DepthFunc::Never,
        GL_LESS => DepthFunc::Less,
        GL_EQUAL => DepthFunc::Equal,
        GL_LEQUAL => DepthFunc::LessEqual,
        GL_GREATER => DepthFunc::Greater,
        GL_NOTEQUAL => DepthFunc::NotEqual,
        GL_GEQUAL => DepthFunc::GreaterEqual,
        _ => DepthFunc::Always,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{Vec3, Vec4};

    fn draw_triangle(c: &mut Context) {
        c.begin(GL_TRIANGLES);
        for (x, y) in [(-0.5, -0.5), (0.5, -0.5), (0.0, 0.5)] {
            c.vertex(Vec4::new(x, y, 0.0, 1.0));
        }
        c.end();
    }

    /// The snapshot the last draw used.
    fn snapshot(c: &Context) -> Arc<DrawState> {
        c.plans.current().map(|(_, draw)| draw.clone()).expect("derived by the draw")
    }

    #[test]
    fn a_change_derives_again_only_what_it_makes_stale() {
        let mut c = Context::new(8, 8);
        draw_triangle(&mut c);
        let first = snapshot(&c);
        c.translate(Vec3::X);
        assert!(c.plans.current().is_none(), "the vertex stages are stale");
        draw_triangle(&mut c);
        assert!(Arc::ptr_eq(&snapshot(&c), &first), "a matrix keeps the draw state");
        // Per-vertex lighting without a secondary colour or two sides writes the varyings the
        // current colour did: the draw state stays.
        c.set_capability(GL_LIGHTING, true);
        draw_triangle(&mut c);
        assert!(Arc::ptr_eq(&snapshot(&c), &first), "the same varyings and fragment stages");
        c.light_model(GL_LIGHT_MODEL_TWO_SIDE, &[1.0]);
        draw_triangle(&mut c);
        let two_sided = snapshot(&c);
        assert!(!Arc::ptr_eq(&two_sided, &first) && two_sided.layout.two_sided(), "back colours: a new layout");
        c.set_capability(GL_DEPTH_TEST, true);
        draw_triangle(&mut c);
        let depth_tested = snapshot(&c);
        assert!(!Arc::ptr_eq(&depth_tested, &two_sided) && depth_tested.ops.depth_test.is_some());
        // A call that leaves the state as it was derives an equal snapshot: the last one.
        c.depth_func(GL_LESS);
        draw_triangle(&mut c);
        assert!(Arc::ptr_eq(&snapshot(&c), &depth_tested));
    }

    #[test]
    fn capabilities_name_the_plan_they_change() {
        assert_eq!(Derived::by_capability(GL_LIGHT3), Derived::VertexStages);
        assert_eq!(Derived::by_capability(GL_TEXTURE_2D), Derived::VertexStages);
        assert_eq!(Derived::by_capability(GL_BLEND), Derived::DrawState);
        assert_eq!(Derived::by_capability(GL_CLIP_PLANE0), Derived::DrawState);
    }
}
