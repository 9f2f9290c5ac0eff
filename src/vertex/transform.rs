//! The per-vertex stages, chosen once per state change and run over whole batches in turn, as
//! Mesa's tnl pipeline runs its stages over a vertex buffer: the position transform, the
//! colour stage the plan chose (pass-through, per-vertex lighting, or per-pixel lighting's
//! inputs), texture coordinates and the fog coordinate, each writing its attributes of the
//! plan's [`VaryingLayout`]. A stage the state does not need is not in the plan.

use super::layout::{pixel_lighting, ColorVaryings, VaryingLayout, VaryingRequest, MAX_TEXTURE_SETS, PRIMARY};
use super::lighting::{LightingPlan, LitColors, Vec3Lanes};
use super::normals::NormalTransform;
use super::points::PointSizeStage;
use super::texgen::TexGen;
use super::{ClipVertex, ClipVertices, MoreAttribs, ObjectVertex};
use glam::{Mat4, Vec4};

/// How many vertices are lit together: one AVX2 register per value, or two SSE ones (fewer
/// instructions per vertex than groups of 4, docs/performance.md).
const LIT_LANES: usize = 8;

/// What happens to colour, chosen once per state change.
#[derive(Clone, Debug, PartialEq)]
pub enum ColorStage {
    /// Lighting off: the current colour passes through.
    PassThrough,
    /// Lighting evaluated at each vertex (GL_FLAT and GL_SMOOTH).
    PerVertex(LightingPlan),
    /// Lighting evaluated at each pixel (GL_PHONG_WIN): the vertex stage only prepares the inputs.
    PerPixel(LightingPlan),
}

impl ColorStage {
    /// The colour varyings this stage writes.
    pub fn varyings(&self) -> ColorVaryings {
        match self {
            ColorStage::PassThrough => ColorVaryings::Colors { secondary: false, two_sided: false },
            ColorStage::PerVertex(plan) => ColorVaryings::Colors { secondary: plan.separate_specular(), two_sided: plan.two_sided() },
            ColorStage::PerPixel(_) => ColorVaryings::PixelLighting,
        }
    }
}

/// The vertex stages for the current state.
#[derive(Clone, Debug, PartialEq)]
pub struct VertexPlan {
    pub modelview: Mat4,
    /// projection * modelview: positions go to clip space in one product, as Mesa does when it
    /// does not need eye coordinates for the position itself.
    pub modelview_projection: Mat4,
    pub normals: NormalTransform,
    pub color: ColorStage,
    /// The texture matrix of each unit whose coordinates are carried (`None`: the identity,
    /// whose product is left out: it would turn a -0 into +0).
    pub texture_matrices: [Option<Mat4>; MAX_TEXTURE_SETS],
    /// The texture coordinate generation of each carried unit that generates some (none
    /// unless set after [`VertexPlan::new`]).
    pub texgen: [Option<TexGen>; MAX_TEXTURE_SETS],
    /// The point size of point parameters' distance attenuation, when on.
    pub point_size: Option<PointSizeStage>,
    /// The fog coordinate is glFogCoord's, not the eye distance.
    pub fog_from_coordinate: bool,
    /// Where the stages write each attribute.
    pub layout: VaryingLayout,
    /// The stages, in the order they run.
    pub stages: Vec<VertexStage>,
}

/// One per-vertex stage (see the module's comment).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VertexStage {
    /// Object positions to clip coordinates.
    Position,
    /// The plan's [`ColorStage`].
    Color,
    /// Each carried unit's texture coordinates through its texture matrix.
    TextureCoordinates,
    /// The fog coordinate (see `fog.rs`).
    FogCoordinate,
    /// Each vertex's point size (see `points.rs`).
    PointSize,
}

/// What the vertex stages produce besides position and colour.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ExtraOutputs {
    /// Bit `u`: unit `u`'s texture coordinates.
    pub texture_sets: u8,
    /// The fog coordinate (see `fog.rs`).
    pub fog: bool,
    /// The fog coordinate is glFogCoord's (GL_FOG_COORDINATE_SOURCE GL_FOG_COORDINATE).
    pub fog_from_coordinate: bool,
    /// GL_COLOR_SUM: without lighting, glSecondaryColor's colour is carried and added.
    pub color_sum: bool,
    /// A point size per vertex (see `points.rs`).
    pub point_size: Option<PointSizeStage>,
}

impl VertexPlan {
    /// The plan for these stages, its layout holding what `color` and `extra` produce.
    pub fn new(modelview: Mat4, projection: Mat4, normals: NormalTransform, color: ColorStage, texture_matrices: [Option<Mat4>; MAX_TEXTURE_SETS], extra: ExtraOutputs) -> Self {
        let colors = match (&color, extra.color_sum) {
            (ColorStage::PassThrough, true) => ColorVaryings::Colors { secondary: true, two_sided: false },
            _ => color.varyings(),
        };
        let request = VaryingRequest { colors, texture_sets: extra.texture_sets, fog: extra.fog, point_size: extra.point_size.is_some() };
        let layout = VaryingLayout::new(&request);
        let mut stages = vec![VertexStage::Position, VertexStage::Color];
        if layout.texture_sets != 0 {
            stages.push(VertexStage::TextureCoordinates);
        }
        if layout.fog.is_some() {
            stages.push(VertexStage::FogCoordinate);
        }
        if layout.point_size.is_some() {
            stages.push(VertexStage::PointSize);
        }
        let texgen = [None; MAX_TEXTURE_SETS];
        VertexPlan { modelview, modelview_projection: projection * modelview, normals, color, texture_matrices, texgen, point_size: extra.point_size, fog_from_coordinate: extra.fog_from_coordinate, layout, stages }
    }

    /// The names of the plan's stages, in order.
    pub fn stage_names(&self) -> Vec<&'static str> {
        let color = match self.color {
            ColorStage::PassThrough => "current colour",
            ColorStage::PerVertex(_) => "lighting",
            ColorStage::PerPixel(_) => "per-pixel lighting inputs",
        };
        let name = |stage: &VertexStage| match stage {
            VertexStage::Position => "position",
            VertexStage::Color => color,
            VertexStage::TextureCoordinates => "texture coordinates",
            VertexStage::FogCoordinate => "fog coordinate",
            VertexStage::PointSize => "point size",
        };
        self.stages.iter().map(name).collect()
    }

    /// Runs the per-vertex stages over `input`, replacing the contents of `out`.
    pub fn run(&self, input: &[ObjectVertex], out: &mut ClipVertices) {
        out.clear();
        self.run_appending(input, &[], out);
    }

    /// Runs the per-vertex stages over `input`, appending to `out`. `more` holds each vertex's
    /// [`MoreAttribs`], or is empty when every vertex has their initial values.
    pub fn run_appending(&self, input: &[ObjectVertex], more: &[MoreAttribs], out: &mut ClipVertices) {
        let out = out.extend_by(input.len());
        for stage in &self.stages {
            match stage {
                VertexStage::Position => out.iter_mut().zip(input).for_each(|(o, v)| o.clip = self.modelview_projection * v.position),
                VertexStage::Color => self.colors(input, more, out),
                VertexStage::TextureCoordinates => self.texture_coordinates(input, more, out),
                VertexStage::FogCoordinate => self.fog_coordinates(input, more, out),
                VertexStage::PointSize => {
                    if let (Some(stage), Some(at)) = (&self.point_size, self.layout.point_size) {
                        stage.write_sizes(&self.modelview, input, out, at);
                    }
                }
            }
        }
    }

    /// The colour stage.
    fn colors(&self, input: &[ObjectVertex], more: &[MoreAttribs], out: &mut [ClipVertex]) {
        match &self.color {
            ColorStage::PassThrough => {
                out.iter_mut().zip(input).for_each(|(o, v)| put(&mut o.attrs, PRIMARY, clamp_color(v.color)));
                if let Some(at) = self.layout.secondary {
                    write_secondary_colors(more, out, at);
                }
            }
            ColorStage::PerVertex(plan) if plan.lights_in_lanes() => self.lit_in_groups(plan, input, out),
            ColorStage::PerVertex(plan) => out.iter_mut().zip(input).for_each(|(o, v)| self.lit(plan, v, o)),
            ColorStage::PerPixel(_) => out.iter_mut().zip(input).for_each(|(o, v)| self.per_pixel_inputs(v, o)),
        }
    }

    /// The texture stage: each carried unit's coordinates, generated where its plan says,
    /// through its texture matrix.
    fn texture_coordinates(&self, input: &[ObjectVertex], more: &[MoreAttribs], out: &mut [ClipVertex]) {
        for (unit, ((at, matrix), texgen)) in self.layout.texcoords.iter().zip(&self.texture_matrices).zip(&self.texgen).enumerate() {
            let Some(at) = *at else { continue };
            if unit == 0 {
                self.unit_coordinates(input, |v, _| v.texcoord, at, matrix, texgen, out);
            } else if more.len() == input.len() {
                self.unit_coordinates(input, |_, i| more[i].texcoords[unit - 1], at, matrix, texgen, out);
            } else {
                self.unit_coordinates(input, |_, _| Vec4::W, at, matrix, texgen, out);
            }
        }
    }

    /// The fog coordinate: glFogCoord's when the plan says so, else the eye distance.
    fn fog_coordinates(&self, input: &[ObjectVertex], more: &[MoreAttribs], out: &mut [ClipVertex]) {
        let Some(at) = self.layout.fog else { return };
        match self.fog_from_coordinate {
            true => super::fog::write_given_coordinates(more, out, at),
            false => super::fog::write_coordinates(&self.modelview, input, out, at),
        }
    }

    /// One unit's coordinates, `given` those of the vertex at an index, to varying `at`.
    #[inline(always)]
    fn unit_coordinates(&self, input: &[ObjectVertex], given: impl Fn(&ObjectVertex, usize) -> Vec4, at: usize, matrix: &Option<Mat4>, texgen: &Option<TexGen>, out: &mut [ClipVertex]) {
        match texgen {
            None => out.iter_mut().zip(input).enumerate().for_each(|(i, (o, v))| put(&mut o.attrs, at, transformed(matrix, given(v, i)))),
            Some(texgen) => out.iter_mut().zip(input).enumerate().for_each(|(i, (o, v))| {
                let generated = texgen.generate(v, given(v, i), &self.modelview, &self.normals);
                put(&mut o.attrs, at, transformed(matrix, generated));
            }),
        }
    }

    /// Lights the vertices [`LIT_LANES`] at a time, with AVX2 where the CPU has it (the same
    /// operations on wider registers: no FMA, so the same bits).
    fn lit_in_groups(&self, plan: &LightingPlan, input: &[ObjectVertex], out: &mut [ClipVertex]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU runs AVX2.
            return unsafe { self.lit_in_lanes_avx2(plan, input, out) };
        }
        self.lit_in_lanes::<LIT_LANES>(plan, input, out)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn lit_in_lanes_avx2(&self, plan: &LightingPlan, input: &[ObjectVertex], out: &mut [ClipVertex]) {
        self.lit_in_lanes::<LIT_LANES>(plan, input, out)
    }

    /// Lights the vertices L at a time (a plan without colour material), the last few one by
    /// one: the same colours as [`Self::lit`] gives each.
    #[inline(always)]
    fn lit_in_lanes<const L: usize>(&self, plan: &LightingPlan, input: &[ObjectVertex], out: &mut [ClipVertex]) {
        // Eye positions stay zero for plans that do not read them.
        let reads_eye = plan.reads_eye_position();
        let mut groups = input.chunks_exact(L).zip(out.chunks_exact_mut(L));
        for (group, outs) in &mut groups {
            let mut eye: Vec3Lanes<L> = [[0.0; L]; 3];
            let mut object_normal: Vec3Lanes<L> = [[0.0; L]; 3];
            for (k, v) in group.iter().enumerate() {
                if reads_eye {
                    let e = (self.modelview * v.position).to_array();
                    (0..3).for_each(|axis| eye[axis][k] = e[axis]);
                }
                let n = v.normal.to_array();
                (0..3).for_each(|axis| object_normal[axis][k] = n[axis]);
            }
            let lit = plan.light_lanes(&eye, &self.normals.apply_lanes(&object_normal));
            // A plain loop: an iterator adapter's call stays out of line, compiled without AVX2.
            for (lit, o) in lit.iter().zip(outs) {
                self.with_lit_colors(lit, o);
            }
        }
        let done = input.len() / L * L;
        for (v, o) in input[done..].iter().zip(&mut out[done..]) {
            self.lit(plan, v, o);
        }
    }

    #[inline]
    fn lit(&self, plan: &LightingPlan, v: &ObjectVertex, out: &mut ClipVertex) {
        let eye = self.modelview * v.position;
        let normal = self.normals.apply(v.normal);
        let mut lit = LitColors::default();
        plan.light(eye, normal, v.color, &mut lit);
        self.with_lit_colors(&lit, out)
    }

    /// Lighting's colours, those the layout holds.
    #[inline]
    fn with_lit_colors(&self, lit: &LitColors, out: &mut ClipVertex) {
        let layout = &self.layout;
        put(&mut out.attrs, PRIMARY, lit.front);
        if let Some(at) = layout.secondary {
            put(&mut out.attrs, at, lit.front_secondary);
        }
        if let Some(back) = layout.back {
            put(&mut out.attrs, back.primary, lit.back);
            if let Some(at) = back.secondary {
                put(&mut out.attrs, at, lit.back_secondary);
            }
        }
    }

    #[inline]
    fn per_pixel_inputs(&self, v: &ObjectVertex, out: &mut ClipVertex) {
        use pixel_lighting::*;
        let eye = self.modelview * v.position;
        let normal = self.normals.apply(v.normal);
        out.attrs[EYE_POSITION..EYE_POSITION + 3].copy_from_slice(&eye.truncate().to_array());
        out.attrs[EYE_NORMAL..EYE_NORMAL + 3].copy_from_slice(&normal.to_array());
        put(&mut out.attrs, VERTEX_COLOR, v.color);
    }
}

/// Texture coordinates through a texture matrix (`None`: the identity).
#[inline]
fn transformed(matrix: &Option<Mat4>, coords: Vec4) -> Vec4 {
    matrix.map_or(coords, |m| m * coords)
}

#[inline]
/// Writes each vertex's glSecondaryColor at varying `at`, with no alpha: only its red, green
/// and blue are added, as lighting's secondary colour. Without `more` every vertex has the
/// initial black.
fn write_secondary_colors(more: &[MoreAttribs], out: &mut [ClipVertex], at: usize) {
    if more.len() < out.len() {
        return out.iter_mut().for_each(|o| put(&mut o.attrs, at, Vec4::ZERO));
    }
    for (o, m) in out.iter_mut().zip(more) {
        let [r, g, b] = m.secondary;
        put(&mut o.attrs, at, clamp_color(Vec4::new(r, g, b, 0.0)));
    }
}

fn put(attrs: &mut [f32], at: usize, v: Vec4) {
    attrs[at..at + 4].copy_from_slice(&v.to_array());
}

/// [`crate::raster::clamp01`] on each channel, in one vector `max` and `min` (the same bits):
/// GL clamps the current colour this way before it is interpolated when lighting is off, and
/// lit colours too.
#[inline]
pub fn clamp_color(c: Vec4) -> Vec4 {
    c.max(Vec4::ZERO).min(Vec4::ONE)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vertex::lighting::fixtures::*;
    use glam::{Vec3, Vec4};

    fn random_vertices(r: &mut Random, count: usize) -> Vec<ObjectVertex> {
        let mut coordinate = || r.range(-2.0, 2.0);
        let positions: Vec<Vec4> = (0..count).map(|_| Vec4::new(coordinate(), coordinate(), coordinate(), 1.0)).collect();
        positions
            .into_iter()
            .map(|position| ObjectVertex {
                position,
                normal: Vec3::new(r.normal_component(), r.normal_component(), r.normal_component()),
                color: Vec4::ONE,
                texcoord: Vec4::ZERO,
                edge_flag: true,
            })
            .collect()
    }

    /// A rotated, scaled object in front of the eye, its normals normalized or not.
    fn stages(plan: LightingPlan, normalize: bool) -> VertexPlan {
        let modelview = Mat4::from_translation(Vec3::new(0.3, -0.2, -6.0))
            * Mat4::from_axis_angle(Vec3::new(0.3, 1.0, 0.2).normalize(), 0.7)
            * Mat4::from_scale(Vec3::splat(1.5));
        let projection = Mat4::perspective_rh_gl(0.8, 1.3, 1.0, 30.0);
        let normals = NormalTransform::new(&modelview, normalize, false);
        VertexPlan::new(modelview, projection, normals, ColorStage::PerVertex(plan), [None; MAX_TEXTURE_SETS], ExtraOutputs::default())
    }

    /// The bits of each vertex's first `carried` attributes.
    fn bits(vertices: &[ClipVertex], carried: usize) -> Vec<Vec<u32>> {
        vertices.iter().map(|v| v.attrs[..carried].iter().map(|f| f.to_bits()).collect()).collect()
    }

    #[test]
    fn vertices_lit_in_groups_equal_vertices_lit_one_by_one() {
        let mut r = Random(0x6A09_E667_F3BC_C908);
        let plans = [bench_like(), lights8(), several_lights(&mut r), two_sided_spots(&mut r)];
        for (i, (state, enables)) in plans.into_iter().enumerate() {
            for normalize in [false, true] {
                let stages = stages(LightingPlan::new(&state, &enables), normalize);
                let ColorStage::PerVertex(plan) = &stages.color else { unreachable!() };
                // Groups of 8 and of 4 and a remainder.
                let input = random_vertices(&mut r, 8 * 60 + 5);
                let carried = stages.layout.carried;
                let mut one_by_one = vec![ClipVertex::default(); input.len()];
                input.iter().zip(&mut one_by_one).for_each(|(v, o)| stages.lit(plan, v, o));
                let mut run = ClipVertices::default();
                stages.run(&input, &mut run);
                assert_eq!(bits(run.as_slice(), carried), bits(&one_by_one, carried), "plan {i}, normalize {normalize}, as run");
                assert!(run.as_slice().iter().zip(&input).all(|(o, v)| o.clip == stages.modelview_projection * v.position));
                assert_eq!(stages.stage_names(), ["position", "lighting"]);
                for lanes in [4, 8] {
                    let mut out = vec![ClipVertex::default(); input.len()];
                    match lanes {
                        4 => stages.lit_in_lanes::<4>(plan, &input, &mut out),
                        _ => stages.lit_in_lanes::<8>(plan, &input, &mut out),
                    }
                    assert_eq!(bits(&out, carried), bits(&one_by_one, carried), "plan {i}, normalize {normalize}, {lanes} lanes");
                }
            }
        }
    }
}
