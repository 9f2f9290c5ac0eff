//! The primitive stages: assembly, facing and culling, clipping, perspective division and the
//! viewport transform, then the rasterizer. Everything here is chosen per batch from a
//! [`DrawState`] the GL layer builds once per state change.

use super::assemble::{assemble, triangles, Assembled, Mode, Part};
use super::clip::{clip_line, clip_triangle_with_edges, ClipCode, ClipPolygon};
use super::offset::PolygonOffset;
use super::unfilled::{self, FillMode, Piece, PolygonModes, TriangleEdges};
use super::user_clip::UserPlanes;
use super::window::outcodes_and_window;
use super::layout::VaryingLayout;
use super::fragment::FragmentPrograms;
use super::meshes::GatheredMesh;
use super::points::{smooth_corners, smooth_radius, PointShape};
use super::ClipVertex;
use crate::raster::{
    copy_varyings, Coverage, FragmentOps, Framebuffer, LineStipple, Primitive, RasterState, RasterVertex, SampleCounter, ShaderProgram,
    Shading, StateId, StippleCounter,
};
use glam::{Vec3, Vec4};
use std::sync::Arc;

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

    /// Perspective division and viewport, multiplying by 1/w as gallium's draw module does,
    /// into `out`, with the first `carried` attributes (see [`copy_varyings`]: the others keep
    /// stale values, which neither the stages nor the rasterizer read). x, y and z are
    /// computed side by side, each lane with the same two products and sum as one at a time.
    #[inline(always)]
    pub(super) fn to_window_into(&self, v: &ClipVertex, out: &mut RasterVertex, carried: usize) {
        let inv_w = 1.0 / v.clip.w;
        let scale = Vec4::new(self.scale.x, self.scale.y, self.scale.z, 0.0);
        let translate = Vec4::new(self.translate.x, self.translate.y, self.translate.z, 0.0);
        let p = v.clip * inv_w * scale + translate;
        (out.x, out.y, out.z, out.inv_w) = (p.x, p.y, p.z, inv_w);
        copy_varyings(&mut out.varyings, &v.attrs, carried);
    }
}

impl ViewportTransform {
    /// [`Self::to_window_into`] a new vertex (whose attributes past `carried` are zero).
    fn to_window(&self, v: &ClipVertex, carried: usize) -> RasterVertex {
        let mut out = RasterVertex::default();
        self.to_window_into(v, &mut out, carried);
        out
    }
}

/// Copies a window vertex's position and first `carried` attributes.
#[inline(always)]
fn copy_window_vertex(to: &mut RasterVertex, from: &RasterVertex, carried: usize) {
    (to.x, to.y, to.z, to.inv_w) = (from.x, from.y, from.z, from.inv_w);
    copy_varyings(&mut to.varyings, &from.varyings, carried);
}

/// What GL_FLAT makes of a primitive's varyings, decided once per state change.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShadeModel {
    /// Every varying interpolated.
    Smooth,
    /// Every varying the provoking vertex's: the rasterizer reads vertex 0's alone
    /// ([`Shading::Flat`]), where the provoking vertex's are put.
    Flat,
    /// The colours the provoking vertex's, copied onto every vertex, the varyings GL
    /// interpolates whatever the shade model (texture and fog coordinates) interpolated.
    FlatColors,
}

impl ShadeModel {
    /// The shade model for GL_FLAT (`flat`) or not, with `layout`'s varyings.
    pub fn new(flat: bool, layout: &VaryingLayout) -> Self {
        match (flat, layout.has_smooth_only()) {
            (false, _) => ShadeModel::Smooth,
            (true, false) if !layout.per_pixel_lighting() => ShadeModel::Flat,
            (true, false) => ShadeModel::Smooth,
            (true, true) => ShadeModel::FlatColors,
        }
    }

    /// How the rasterizer interpolates.
    fn shading(self) -> Shading {
        if self == ShadeModel::Flat { Shading::Flat } else { Shading::Smooth }
    }
}

/// The state the primitive stages need, derived from GL state once per change. The stages
/// take it shared (`Arc<DrawState>`), as a snapshot that nothing changes: they know the state
/// they registered framebuffer states for by the snapshot's identity, so the GL layer hands
/// them the same one for as long as the state is the same.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawState {
    pub viewport: ViewportTransform,
    pub cull: Option<CullFace>,
    pub front_face_ccw: bool,
    pub shade: ShadeModel,
    pub layout: VaryingLayout,
    pub ops: FragmentOps,
    /// `ops` plus what applies to polygons only (the polygon stipple).
    pub polygon_ops: FragmentOps,
    pub line_width: f32,
    pub point_size: f32,
    /// The fragment stages' programs, for front- and back-facing primitives.
    pub programs: FragmentPrograms,
    /// The enabled glClipPlane planes, in clip coordinates.
    pub user_clip: UserPlanes,
    /// glPolygonMode for each face.
    pub polygon_modes: PolygonModes,
    /// glPolygonOffset, when enabled for some polygon mode.
    pub offset: Option<PolygonOffset>,
    /// glLineStipple, when GL_LINE_STIPPLE is on.
    pub line_stipple: Option<LineStipple>,
    /// The active occlusion query's count (with `ops.count_samples`).
    pub samples: Option<SampleCounter>,
    /// What points are drawn as: squares, sprites or smooth discs.
    pub points: PointShape,
}

impl DrawState {
    /// The size of point `p`: its own under point parameters' attenuation (clamped by the
    /// vertex stage to sizes the rasterizer draws), else the state's.
    fn size_of_point(&self, p: &RasterVertex) -> f32 {
        self.layout.point_size.map_or(self.point_size, |at| p.varyings[at])
    }
}

/// Scratch storage reused across batches.
#[derive(Default)]
pub struct PrimitiveStages {
    clipped: ClipPolygon,
    scratch: ClipPolygon,
    outcodes: Vec<ClipCode>,
    /// glEdgeFlag of each vertex of the batch (empty when every polygon is filled).
    edge_flags: Vec<bool>,
    stipple: StippleCounter,
    /// The window coordinates of the batch's vertices that are inside the view volume, each
    /// computed once however many primitives share it.
    window: Vec<RasterVertex>,
    /// The triangle being drawn, as [`copy_window_vertex`] fills it.
    triangle: [RasterVertex; 3],
    registered: Option<RegisteredStates>,
    /// The framebuffer states of the batch being drawn.
    ids: StateIds,
}

/// The framebuffer states for one [`DrawState`]: polygons (whose fragment operations include
/// the polygon stipple), lines and points (which smooth ones give a coverage and its
/// varyings; else lines' and points' are one), each front- and back-facing (which only
/// per-pixel lighting tells apart).
#[derive(Clone, Copy, Debug, Default)]
struct StateIds {
    polygon: [Option<StateId>; 2],
    other: [Option<StateId>; 2],
    point: [Option<StateId>; 2],
}

impl StateIds {
    fn polygon(&self, back_facing: bool) -> Option<StateId> {
        self.polygon[back_facing as usize]
    }

    fn other(&self, back_facing: bool) -> Option<StateId> {
        self.other[back_facing as usize]
    }

    fn point(&self, back_facing: bool) -> Option<StateId> {
        self.point[back_facing as usize]
    }

    fn all_valid(&self, fb: &Framebuffer) -> bool {
        self.polygon.iter().chain(&self.other).chain(&self.point).all(|id| id.is_some_and(|id| fb.is_state_valid(id)))
    }
}

/// The states registered for the last [`DrawState`] drawn: that very snapshot (see
/// [`DrawState`]), held so that its identity is not reused.
struct RegisteredStates {
    draw: Arc<DrawState>,
    ids: StateIds,
}

impl PrimitiveStages {
    /// Keeps the batch's edge flags for glPolygonMode(GL_LINE / GL_POINT); call before [`Self::draw`].
    pub fn capture_edge_flags(&mut self, state: &DrawState, flags: impl Iterator<Item = bool>) {
        self.edge_flags.clear();
        if !state.polygon_modes.all_filled() {
            self.edge_flags.extend(flags);
        }
    }

    /// Draws `verts` (already through the per-vertex stages), `part` of a primitive of `mode`:
    /// they are queued on the framebuffer, which draws them before anything reads it.
    pub fn draw(&mut self, mode: Mode, part: Part, verts: &[ClipVertex], state: &Arc<DrawState>, fb: &mut Framebuffer) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2.
            return unsafe { self.draw_avx2(mode, part, verts, state, fb) };
        }
        self.draw_primitives(mode, part, verts, state, fb)
    }

    /// [`Self::draw_primitives`] compiled for AVX2: the window transform, outcodes, assembly
    /// and queueing in three-operand form. Same operations, same bits (no fused multiply-add).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn draw_avx2(&mut self, mode: Mode, part: Part, verts: &[ClipVertex], state: &Arc<DrawState>, fb: &mut Framebuffer) {
        self.draw_primitives(mode, part, verts, state, fb)
    }

    #[inline(always)]
    fn draw_primitives(&mut self, mode: Mode, part: Part, verts: &[ClipVertex], state: &Arc<DrawState>, fb: &mut Framebuffer) {
        self.prepare(verts, state, fb);
        let codes = std::mem::take(&mut self.outcodes);
        // Which edges are boundary edges, and the draw module's vertex order, matter only to
        // glPolygonMode(GL_LINE / GL_POINT) and to the rounding of the polygon offset.
        let needs_edges = !state.polygon_modes.all_filled() || state.offset.is_some();
        if !needs_edges && mode.makes_triangles() {
            // A loop per mode, so that each works out its vertex indices without matching
            // the mode per triangle.
            match mode {
                Mode::QuadStrip => self.filled_triangles(Mode::QuadStrip, verts, &codes, state, fb),
                Mode::TriangleStrip => self.filled_triangles(Mode::TriangleStrip, verts, &codes, state, fb),
                Mode::Triangles => self.filled_triangles(Mode::Triangles, verts, &codes, state, fb),
                Mode::Quads => self.filled_triangles(Mode::Quads, verts, &codes, state, fb),
                _ => self.filled_triangles(mode, verts, &codes, state, fb),
            }
            self.outcodes = codes;
            return;
        }
        let mut triangle_index = 0;
        assemble(mode, verts.len(), part, |prim| match prim {
            Assembled::Triangle { v, provoking } => {
                let edges = if needs_edges {
                    unfilled::triangle_edges(mode, triangle_index, verts.len(), part, v, &self.edge_flags)
                } else {
                    TriangleEdges::FILLED
                };
                triangle_index += 1;
                self.triangle(verts, &codes, v, provoking, edges, state, fb)
            }
            Assembled::Line { v, provoking } => {
                let starts_primitive = mode == Mode::Lines || (part.first && v == [0, 1]);
                self.line(verts, &codes, v, provoking, starts_primitive, state, fb)
            }
            Assembled::Point(i) => self.point(i, codes[i], state, fb),
        });
        self.outcodes = codes;
    }

    /// The batch's framebuffer states, outcodes and window coordinates. Inlined so that they
    /// are compiled for AVX2 with [`Self::draw_avx2`].
    #[inline(always)]
    fn prepare(&mut self, verts: &[ClipVertex], state: &Arc<DrawState>, fb: &mut Framebuffer) {
        self.ids = self.register(state, fb);
        outcodes_and_window(verts, &state.user_clip, &state.viewport, state.layout.carried, &mut self.outcodes, &mut self.window);
    }

    /// The framebuffer states for `state`, registered again only when the state changed or the
    /// framebuffer freed them.
    fn register(&mut self, state: &Arc<DrawState>, fb: &mut Framebuffer) -> StateIds {
        if let Some(r) = &self.registered {
            if Arc::ptr_eq(&r.draw, state) && r.ids.all_valid(fb) {
                return r.ids;
            }
        }
        let programs = [&state.programs.front, &state.programs.back];
        let rasterized = state.layout.rasterized;
        let mut register = |ops: FragmentOps, program: &Arc<dyn ShaderProgram>| {
            let varying_count = rasterized + ops.coverage.map_or(0, |c| c.varyings());
            Some(fb.register_state(RasterState { ops, varying_count, program: program.clone(), samples: state.samples.clone() }))
        };
        let smooth_points = (state.points == PointShape::Smooth).then_some(Coverage::Point { at: rasterized });
        let mut ids = StateIds::default();
        for (back, program) in programs.into_iter().enumerate() {
            if back == 1 && state.programs.alike() {
                // Both faces drawn alike share their states, so that a band draws one run of
                // primitives across changes of facing (a sphere's front and back faces
                // alternate: docs/performance.md counts the runs).
                (ids.polygon[1], ids.other[1], ids.point[1]) = (ids.polygon[0], ids.other[0], ids.point[0]);
                break;
            }
            ids.polygon[back] = register(state.polygon_ops, program);
            ids.other[back] = register(state.ops, program);
            ids.point[back] = match smooth_points {
                Some(coverage) => register(FragmentOps { coverage: Some(coverage), ..state.ops }, program),
                None => ids.other[back],
            };
        }
        self.registered = Some(RegisteredStates { draw: state.clone(), ids });
        ids
    }

    /// The triangles `mode` makes of `verts`, every polygon filled without offset (see
    /// [`Self::filled_triangle`]). Always inlined: called with a constant mode, each copy's
    /// loop computes that mode's indices alone.
    #[inline(always)]
    fn filled_triangles(&mut self, mode: Mode, verts: &[ClipVertex], codes: &[ClipCode], state: &DrawState, fb: &mut Framebuffer) {
        // `prepare` made one code and one window vertex per vertex.
        if codes.len() != verts.len() || self.window.len() != verts.len() {
            return;
        }
        // Facing decides nothing when no face is culled, both faces are drawn alike (one
        // state) and lit alike: then the area is left to the rasterizer's set-up, which drops a
        // triangle with none as softpipe's does (from its sorted vertices).
        let facing_matters = state.cull.is_some() || state.layout.two_sided() || !state.programs.alike();
        // Then, when no vertex needs varyings of its own for a triangle (no back colours, no
        // flat colours copied), strips and lists (whose triangles name nearby vertices) are
        // queued as meshes.
        let nearby_vertices = matches!(mode, Mode::Triangles | Mode::TriangleStrip | Mode::Quads | Mode::QuadStrip);
        if !facing_matters && state.shade != ShadeModel::FlatColors && nearby_vertices && fb.takes_meshes() {
            // SAFETY: checked above.
            return unsafe { self.meshed_triangles(mode, verts, codes, state, fb) };
        }
        for (v, provoking) in triangles(mode, verts.len()) {
            // SAFETY: `triangles` gives indices below the count it is given (tested in
            // `assemble.rs`), here the length of `verts`, `codes` and `self.window`.
            unsafe { self.filled_triangle(verts, codes, v, provoking, facing_matters, state, fb) };
        }
    }

    /// [`Self::filled_triangles`] when each triangle is queued as it is, front-facing (when
    /// flat, with the varyings of its provoking vertex, which in these modes is its last, as
    /// a flat mesh draws it): those wholly inside gathered into meshes (unless they certainly
    /// draw nothing), each other one on the general path (the mesh gathered before it queued
    /// first, so that the order is kept).
    ///
    /// # Safety
    /// `codes` and `self.window` hold as many items as `verts` (read unchecked, as in
    /// [`Self::filled_triangle`]).
    #[inline(always)]
    unsafe fn meshed_triangles(&mut self, mode: Mode, verts: &[ClipVertex], codes: &[ClipCode], state: &DrawState, fb: &mut Framebuffer) {
        let Some(id) = self.ids.polygon(false) else { return };
        let shading = state.shade.shading();
        let mut mesh = GatheredMesh::new();
        for (v, provoking) in triangles(mode, verts.len()) {
            // SAFETY: `triangles` gives indices below the count it is given (tested in
            // `assemble.rs`), the length of `codes` and `self.window`.
            let code = |k: usize| *codes.get_unchecked(v[k]);
            if code(0) | code(1) | code(2) != 0 {
                self.queue_mesh(&mut mesh, shading, id, fb);
                self.triangle(verts, codes, v, provoking, TriangleEdges::FILLED, state, fb);
                continue;
            }
            let window = |k: usize| self.window.get_unchecked(v[k]);
            let bands = fb.triangle_bands([window(0), window(1), window(2)]);
            if bands.is_empty() {
                continue; // it draws nothing
            }
            debug_assert_eq!(provoking, v[2], "{mode:?}: a flat mesh takes the last vertex's varyings");
            if !mesh.add(v, &bands) {
                self.queue_mesh(&mut mesh, shading, id, fb);
                mesh.add(v, &bands);
            }
        }
        self.queue_mesh(&mut mesh, shading, id, fb);
    }

    /// Queues what `mesh` gathered, and empties it.
    #[inline(always)]
    fn queue_mesh(&self, mesh: &mut GatheredMesh, shading: Shading, id: StateId, fb: &mut Framebuffer) {
        if let Some(gathered) = mesh.take() {
            fb.queue_triangle_mesh(&self.window[gathered.vertices], gathered.triangles, gathered.bands, shading, id);
        }
    }

    /// A triangle when every polygon is filled without offset (so no edge flags matter): one
    /// wholly inside takes the straight path, any other the general one. On the straight path
    /// the window vertices are queued as they are when nothing changes their varyings; under
    /// GL_FLAT only vertex 0's are read (see [`Shading::Flat`]), so only it is copied.
    ///
    /// Without `facing_matters` every triangle counts as front-facing and its area is left
    /// to the set-up.
    ///
    /// # Safety
    /// `v` indexes `codes` and `self.window` (read unchecked: this runs for every triangle).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    unsafe fn filled_triangle(&mut self, verts: &[ClipVertex], codes: &[ClipCode], v: [usize; 3], provoking: usize, facing_matters: bool, state: &DrawState, fb: &mut Framebuffer) {
        let code = |k: usize| *codes.get_unchecked(v[k]);
        if code(0) | code(1) | code(2) != 0 {
            return self.triangle(verts, codes, v, provoking, TriangleEdges::FILLED, state, fb);
        }
        let window = &self.window;
        let tri = [window.get_unchecked(v[0]), window.get_unchecked(v[1]), window.get_unchecked(v[2])];
        let front = if facing_matters {
            let Some(front) = facing(signed_area(&tri), state) else { return };
            front
        } else {
            true
        };
        self.stipple.reset();
        let Some(id) = self.ids.polygon(!front) else { return };
        let back_colors = state.layout.two_sided() && !front;
        let carried = state.layout.carried;
        match state.shade {
            ShadeModel::Smooth if !back_colors => fb.queue_triangle(tri, Shading::Smooth, id),
            ShadeModel::Flat => {
                let first = &mut self.triangle[0];
                (first.x, first.y, first.z, first.inv_w) = (tri[0].x, tri[0].y, tri[0].z, tri[0].inv_w);
                state.layout.copy_colors(&mut first.varyings, &verts[provoking].attrs, back_colors);
                fb.queue_triangle([&self.triangle[0], tri[1], tri[2]], Shading::Flat, id);
            }
            _ => {
                let copies = &mut self.triangle;
                for (to, from) in copies.iter_mut().zip(tri) {
                    copy_window_vertex(to, from, carried);
                }
                let shading = prepare_varyings(copies, &verts[provoking], front, state);
                fb.queue_triangle(self.triangle.each_ref(), shading, id);
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    fn triangle(&mut self, verts: &[ClipVertex], codes: &[ClipCode], v: [usize; 3], provoking: usize, edges: TriangleEdges, state: &DrawState, fb: &mut Framebuffer) {
        let c = v.map(|i| codes[i]);
        if c[0] & c[1] & c[2] != 0 {
            return; // wholly outside one plane
        }
        if c[0] | c[1] | c[2] == 0 {
            // Wholly inside: clipping would hand back the same three vertices and edge flags.
            self.clipped.edges[..3].copy_from_slice(&edges.drawn);
            // Gathered in place (`v.map` would build the array twice).
            let mut window = [self.window[v[0]], self.window[v[1]], self.window[v[2]]];
            return self.polygon(&mut window, &verts[provoking], edges, state, fb);
        }
        let n = state.layout.carried;
        clip_triangle_with_edges([&verts[v[0]], &verts[v[1]], &verts[v[2]]], c, edges.drawn, n, &state.user_clip, &mut self.clipped, &mut self.scratch);
        let poly = &self.clipped;
        if poly.len < 3 {
            return;
        }
        let mut window = [RasterVertex::default(); super::clip::MAX_CLIPPED];
        for (w, cv) in window.iter_mut().zip(poly.as_slice()) {
            state.viewport.to_window_into(cv, w, n);
        }
        let len = poly.len;
        self.polygon(&mut window[..len], &verts[provoking], edges, state, fb);
    }

    /// Facing, culling, two-sided colours, fog, flat shading, polygon mode and offset for a
    /// convex polygon in window coordinates (a triangle, or what clipping made of one, whose
    /// edge flags are in `self.clipped`), then its fan of triangles.
    fn polygon(&mut self, window: &mut [RasterVertex], provoking: &ClipVertex, edges: TriangleEdges, state: &DrawState, fb: &mut Framebuffer) {
        let Some(front) = facing(signed_area(window), state) else { return };
        let shading = prepare_varyings(window, provoking, front, state);
        let fill_mode = state.polygon_modes.for_face(front);
        if fill_mode != FillMode::Fill {
            let prim = Primitive { varying_count: state.layout.rasterized, shading, ops: &state.ops };
            let drawn = self.clipped.edges;
            let pieces = |p: Piece| self.unfilled_piece(&p, &prim, state, !front, fb);
            return unfilled::decompose(window, &drawn[..window.len()], edges.order, edges.starts_primitive, fill_mode, state.offset.as_ref(), pieces);
        }
        self.stipple.reset();
        let Some(id) = self.ids.polygon(!front) else { return };
        let offset = state.offset.filter(|o| o.fill);
        let mut fill = |tri: &mut [RasterVertex; 3], order: [usize; 3]| {
            if let Some(off) = &offset {
                offset_in_order(off, tri, order);
            }
            fb.queue_triangle(tri.each_ref(), shading, id);
        };
        if let Ok(tri) = <&mut [RasterVertex; 3]>::try_from(&mut *window) {
            // A triangle is drawn from the caller's copy, as it is.
            return fill(tri, edges.order);
        }
        // What clipping made of a triangle, as the clipper's fan of (0, k, k+1).
        for k in 1..window.len() - 1 {
            fill(&mut [window[0], window[k], window[k + 1]], [1, 2, 0]);
        }
    }

    /// Draws a line or point of a glPolygonMode(GL_LINE / GL_POINT) polygon.
    fn unfilled_piece(&mut self, piece: &Piece, prim: &Primitive, state: &DrawState, back_facing: bool, fb: &mut Framebuffer) {
        match piece {
            Piece::RestartStipple => self.stipple.reset(),
            Piece::Line(w) => self.raster_line(w, prim, state, back_facing, fb),
            Piece::Point(p) => {
                if let Some(id) = self.ids.point(back_facing) {
                    raster_point(p, prim.shading, state, id, fb);
                }
            }
        }
    }

    /// Draws a window-space line, cut into its "on" pieces when the line stipple is on.
    fn raster_line(&mut self, w: &[RasterVertex; 2], prim: &Primitive, state: &DrawState, back_facing: bool, fb: &mut Framebuffer) {
        let Some(id) = self.ids.other(back_facing) else { return };
        match &state.line_stipple {
            Some(stipple) => stipple.split(w, &mut self.stipple, |piece| fb.queue_line(piece, state.line_width, prim.shading, id)),
            None => fb.queue_line(w, state.line_width, prim.shading, id),
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn line(&mut self, verts: &[ClipVertex], codes: &[ClipCode], v: [usize; 2], provoking: usize, starts_primitive: bool, state: &DrawState, fb: &mut Framebuffer) {
        let n = state.layout.carried;
        let Some(seg) = clip_line(&verts[v[0]], &verts[v[1]], [codes[v[0]], codes[v[1]]], n, &state.user_clip) else { return };
        // Only a line that is drawn restarts the stipple (as in the draw module, where the
        // restart travels with the line).
        if starts_primitive {
            self.stipple.reset();
        }
        let mut w = seg.map(|cv| state.viewport.to_window(&cv, n));
        if state.shade != ShadeModel::Smooth {
            // Lines have no facing: the front colours.
            w.iter_mut().for_each(|x| state.layout.copy_colors(&mut x.varyings, &verts[provoking].attrs, false));
        }
        let prim = Primitive { varying_count: state.layout.rasterized, shading: state.shade.shading(), ops: &state.ops };
        self.raster_line(&w, &prim, state, false, fb);
    }

    fn point(&mut self, i: usize, code: ClipCode, state: &DrawState, fb: &mut Framebuffer) {
        if code != 0 {
            return;
        }
        self.stipple.reset();
        if let Some(id) = self.ids.point(false) {
            let p = self.window[i];
            raster_point(&p, Shading::Flat, state, id, fb);
        }
    }
}

/// Draws a window-space point: a square, or the two triangles of a sprite's or a smooth
/// point's square.
fn raster_point(p: &RasterVertex, shading: Shading, state: &DrawState, id: StateId, fb: &mut Framebuffer) {
    let size = state.size_of_point(p);
    match &state.points {
        PointShape::Square => fb.queue_point(p, size, shading, id),
        PointShape::Sprite(sprite) => {
            let [a, b, c, d] = sprite.corners(p, size, &state.layout);
            fb.queue_triangle([&a, &c, &d], Shading::Smooth, id);
            fb.queue_triangle([&a, &d, &b], Shading::Smooth, id);
        }
        PointShape::Smooth => {
            let radius = smooth_radius(size, state.layout.point_size.is_some());
            let [a, b, c, d] = smooth_corners(p, radius, state.layout.rasterized);
            fb.queue_triangle([&a, &b, &c], Shading::Smooth, id);
            fb.queue_triangle([&a, &c, &d], Shading::Smooth, id);
        }
    }
}

/// Whether a polygon of twice-signed window area `area` is front-facing; `None` when it is
/// degenerate (or NaN) or culled.
#[inline(always)]
fn facing(area: f32, state: &DrawState) -> Option<bool> {
    if !(area != 0.0) {
        return None;
    }
    let front = (area > 0.0) == state.front_face_ccw;
    if let Some(cull) = state.cull {
        if cull == CullFace::FrontAndBack || (cull == CullFace::Front) == front {
            return None;
        }
    }
    Some(front)
}

/// Two-sided colours and flat shading on a polygon's window vertices: the varyings the
/// rasterizer reads, and how it should interpolate them.
#[inline(always)]
fn prepare_varyings(window: &mut [RasterVertex], provoking: &ClipVertex, front: bool, state: &DrawState) -> Shading {
    let layout = &state.layout;
    let back_colors = layout.two_sided() && !front;
    if back_colors {
        window.iter_mut().for_each(|w| layout.select_back_colors(&mut w.varyings));
    }
    if state.shade != ShadeModel::Smooth {
        window.iter_mut().for_each(|w| layout.copy_colors(&mut w.varyings, &provoking.attrs, back_colors));
    }
    state.shade.shading()
}

/// Offsets `tri` in the draw module's vertex `order` (which decides the rounding of the
/// slopes), keeping glint's vertex order.
fn offset_in_order(off: &PolygonOffset, tri: &mut [RasterVertex; 3], order: [usize; 3]) {
    let mut ordered = order.map(|i| tri[i]);
    off.apply(&mut ordered);
    for (i, o) in order.iter().zip(ordered.iter()) {
        tri[*i].z = o.z;
    }
}

/// Twice the signed area of a window-space polygon (positive when counter-clockwise): the
/// cross products of its edges summed in order, the closing edge last.
#[inline(always)]
fn signed_area<V: std::borrow::Borrow<RasterVertex>>(poly: &[V]) -> f32 {
    let cross = |a: &V, b: &V| {
        let (a, b) = (a.borrow(), b.borrow());
        a.x * b.y - b.x * a.y
    };
    let (Some(first), Some(last)) = (poly.first(), poly.last()) else { return 0.0 };
    poly.windows(2).fold(0.0, |sum, e| sum + cross(&e[0], &e[1])) + cross(last, first)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::DepthFunc;
    use crate::vertex::lighting::fixtures::Random;
    use crate::vertex::fragment::{ColorSource, FragmentStages};
    use crate::vertex::unfilled::FillMode;

    const SIZE: (usize, usize) = (48, 40);

    fn state(layout: VaryingLayout, flat: bool, cull: Option<CullFace>) -> DrawState {
        let ops = FragmentOps { depth_test: Some(DepthFunc::Less), ..FragmentOps::default() };
        DrawState {
            viewport: ViewportTransform::new(0, 0, SIZE.0 as i32, SIZE.1 as i32, 0.0, 1.0),
            cull,
            front_face_ccw: true,
            shade: ShadeModel::new(flat, &layout),
            layout,
            ops,
            polygon_ops: ops,
            line_width: 1.0,
            point_size: 1.0,
            programs: FragmentStages { color: ColorSource::Interpolated, texturing: Vec::new(), color_sum: layout.secondary.is_some() }.programs(),
            user_clip: UserPlanes::default(),
            polygon_modes: PolygonModes { front: FillMode::Fill, back: FillMode::Fill },
            offset: None,
            line_stipple: None,
            samples: None,
            points: PointShape::Square,
        }
    }

    /// A primary colour; two-sided with a secondary colour; a secondary colour; a colour, two
    /// units' texture coordinates and fog (which GL_FLAT leaves interpolated).
    fn test_layouts() -> [VaryingLayout; 4] {
        use crate::vertex::layout::{ColorVaryings, VaryingRequest};
        let colors = |secondary, two_sided| VaryingRequest { colors: ColorVaryings::Colors { secondary, two_sided }, ..VaryingRequest::COLOR };
        let textured = VaryingRequest { texture_sets: 0b11, fog: true, ..VaryingRequest::COLOR };
        [colors(false, false), colors(true, true), colors(true, false), textured].map(|r| VaryingLayout::new(&r))
    }

    /// A coordinate: mostly inside the view volume, sometimes outside it, huge, tiny, zero or
    /// not finite.
    fn coordinate(r: &mut Random) -> f32 {
        match r.next() % 48 {
            0 => f32::NAN,
            1 => f32::INFINITY,
            2 => f32::NEG_INFINITY,
            3 => 1e30,
            4 => -1e-30,
            5 => 0.0,
            6 => -0.0,
            7..=12 => r.range(-3.0, 3.0),
            _ => r.range(-1.0, 1.0),
        }
    }

    fn random_vertices(r: &mut Random, count: usize) -> Vec<ClipVertex> {
        (0..count)
            .map(|_| {
                let w = if r.next() % 16 == 0 { coordinate(r) } else { r.range(0.5, 2.0) };
                let clip = Vec4::new(coordinate(r) * w, coordinate(r) * w, r.range(-1.0, 1.0) * w, w);
                ClipVertex { clip, attrs: std::array::from_fn(|_| r.range(0.0, 1.0)) }
            })
            .collect()
    }

    fn pixels(fb: &mut Framebuffer) -> (Vec<[u8; 4]>, Vec<u32>) {
        fb.finish();
        (fb.color.clone(), fb.depth.clone())
    }

    /// Colours each fragment with the texture coordinates at `at`.
    struct TexCoordsAsColor {
        at: usize,
    }

    impl crate::raster::FragmentShader for TexCoordsAsColor {
        fn shade<const L: usize>(&self, varyings: &[crate::raster::Lanes<L>; crate::raster::MAX_VARYINGS], _: &crate::raster::Fragments<L>, rgba: &mut [crate::raster::Lanes<L>; 4]) {
            rgba.copy_from_slice(&varyings[self.at..self.at + 4]);
        }
    }

    /// Texture coordinates go through the texture matrix, clipping (some triangles cross the
    /// near plane) and the window transform to the fragments, interpolated as a colour is: a
    /// shader that takes them for its colour draws what the same values given as colours draw.
    #[test]
    fn texture_coordinates_reach_the_fragments() {
        use crate::vertex::layout::MAX_TEXTURE_SETS;
        use crate::vertex::normals::NormalTransform;
        use crate::vertex::transform::{ColorStage, ExtraOutputs, VertexPlan};
        use crate::vertex::{ClipVertices, ObjectVertex};
        use glam::Mat4;
        let mut r = Random(0x5851_F42D_4C95_7F2D);
        let texture_matrix = Mat4::from_translation(Vec3::splat(0.25)) * Mat4::from_scale(Vec3::splat(0.5));
        let (modelview, projection) = (Mat4::from_translation(Vec3::new(0.0, 0.0, -2.0)), Mat4::perspective_rh_gl(1.0, 1.2, 0.5, 10.0));
        let normals = NormalTransform::new(&modelview, false, false);
        let vertices: Vec<ObjectVertex> = (0..600)
            .map(|_| {
                // Eye z from -5 to -0.2: the near plane (0.5 away) cuts some triangles.
                let position = Vec4::new(r.range(-2.0, 2.0), r.range(-2.0, 2.0), r.range(-3.0, 1.8), 1.0);
                let texcoord = Vec4::new(r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0), r.range(0.0, 1.0));
                ObjectVertex { position, normal: Vec3::Z, color: Vec4::ONE, texcoord, edge_flag: true }
            })
            .collect();
        let as_colors: Vec<ObjectVertex> = vertices.iter().map(|v| ObjectVertex { color: texture_matrix * v.texcoord, ..*v }).collect();
        let mut matrices = [None; MAX_TEXTURE_SETS];
        matrices[0] = Some(texture_matrix);
        let textured = VertexPlan::new(modelview, projection, normals, ColorStage::PassThrough, matrices, ExtraOutputs { texture_sets: 1, ..ExtraOutputs::default() });
        let plain = VertexPlan::new(modelview, projection, normals, ColorStage::PassThrough, [None; MAX_TEXTURE_SETS], ExtraOutputs::default());
        assert_eq!(textured.stage_names(), ["position", "current colour", "texture coordinates"]);
        let draw = |plan: &VertexPlan, input: &[ObjectVertex], programs: Option<FragmentPrograms>| {
            let mut clip = ClipVertices::default();
            plan.run(input, &mut clip);
            let mut draw = state(plan.layout, false, None);
            draw.programs = programs.unwrap_or(draw.programs);
            let mut fb = Framebuffer::new(SIZE.0, SIZE.1);
            PrimitiveStages::default().draw(Mode::Triangles, Part::WHOLE, clip.as_slice(), &Arc::new(draw), &mut fb);
            pixels(&mut fb).0
        };
        let at = textured.layout.texcoords[0].expect("unit 0's coordinates");
        let program: Arc<dyn ShaderProgram> = Arc::new(TexCoordsAsColor { at });
        let from_texcoords = draw(&textured, &vertices, Some(FragmentPrograms { front: program.clone(), back: program }));
        let from_colors = draw(&plain, &as_colors, None);
        assert!(from_texcoords.iter().filter(|&&p| p != [0; 4]).count() > 500, "the triangles cover the frame");
        assert!(from_texcoords == from_colors);
    }

    /// Draws `verts` with [`PrimitiveStages::draw`] and again with every triangle on the
    /// general path (clipping, polygon); both images.
    fn drawn_both_ways(mode: Mode, verts: &[ClipVertex], state: &DrawState) -> [(Vec<[u8; 4]>, Vec<u32>); 2] {
        let state = &Arc::new(state.clone());
        let mut fast_fb = Framebuffer::new(SIZE.0, SIZE.1);
        let mut stages = PrimitiveStages::default();
        stages.draw(mode, Part::WHOLE, verts, state, &mut fast_fb);
        let mut general_fb = Framebuffer::new(SIZE.0, SIZE.1);
        let mut stages = PrimitiveStages::default();
        stages.prepare(verts, state, &mut general_fb);
        let codes = std::mem::take(&mut stages.outcodes);
        assemble(mode, verts.len(), Part::WHOLE, |prim| {
            if let Assembled::Triangle { v, provoking } = prim {
                stages.triangle(verts, &codes, v, provoking, TriangleEdges::FILLED, state, &mut general_fb);
            }
        });
        [pixels(&mut fast_fb), pixels(&mut general_fb)]
    }

    #[test]
    fn filled_triangles_draw_as_on_the_general_path() {
        let mut r = Random(0x3C6E_F372_FE94_F82B);
        let mut drawn = 0;
        let [color, two_sided, secondary, textured] = test_layouts();
        for layout in [color, two_sided, secondary, textured] {
            for (flat, cull) in [(false, None), (true, None), (false, Some(CullFace::Back)), (true, Some(CullFace::Front))] {
                let state = state(layout, flat, cull);
                for mode in [Mode::Triangles, Mode::TriangleStrip, Mode::Quads, Mode::QuadStrip, Mode::Polygon] {
                    let verts = random_vertices(&mut r, 200);
                    let [fast, general] = drawn_both_ways(mode, &verts, &state);
                    drawn += fast.0.iter().any(|&p| p != [0; 4]) as usize;
                    assert!(fast == general, "{layout:?}, flat {flat}, cull {cull:?}, {mode:?}");
                }
            }
        }
        // A culled fan of random vertices may draw nothing; nearly every other case draws.
        assert!(drawn >= 66, "only {drawn} of 80 cases drew anything");
    }

    /// Long strips and lists wholly inside the view volume, small triangles and large, smooth
    /// and flat, go into full meshes (see `meshes.rs`) that reach over both bands: drawn as on
    /// the general path, one triangle at a time.
    #[test]
    fn meshes_draw_as_on_the_general_path() {
        let mut r = Random(0x9E37_79B9_7F4A_7C15);
        let [color, _, secondary, textured] = test_layouts();
        for (layout, flat) in [(color, false), (secondary, false), (color, true), (secondary, true), (textured, false)] {
            let state = state(layout, flat, None);
            for mode in [Mode::Triangles, Mode::TriangleStrip, Mode::Quads, Mode::QuadStrip] {
                for spread in [0.05, 0.3, 1.0] {
                    let mut centre = [0.0f32; 2];
                    let verts: Vec<ClipVertex> = (0..700)
                        .map(|_| {
                            // A walk, so that nearby vertices make small triangles.
                            centre = centre.map(|c| (c + r.range(-spread, spread) * 0.5).clamp(-0.9, 0.9));
                            let (x, y) = (centre[0] + r.range(-spread, spread) * 0.1, centre[1] + r.range(-spread, spread) * 0.1);
                            ClipVertex { clip: Vec4::new(x, y, r.range(-0.9, 0.9), 1.0), attrs: std::array::from_fn(|_| r.range(0.0, 1.0)) }
                        })
                        .collect();
                    let [fast, general] = drawn_both_ways(mode, &verts, &state);
                    assert!(fast.0.iter().any(|&p| p != [0; 4]), "{mode:?}, spread {spread}: nothing drawn");
                    assert!(fast == general, "{layout:?}, flat {flat}, {mode:?}, spread {spread}");
                }
            }
        }
    }
}
