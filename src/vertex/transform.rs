//! The per-vertex stages run over a batch: position transform, and the colour stage the plan
//! chose (pass-through, per-vertex lighting, or per-pixel lighting inputs).

use super::lighting::{LightingPlan, LitColors, Vec3Lanes};
use super::normals::NormalTransform;
use super::{layout, AttribLayout, ClipVertex, ObjectVertex};
use glam::{Mat4, Vec4};

/// How many vertices are lit together: one AVX2 register per value, or two SSE ones (which
/// measured fewer instructions per vertex than groups of 4: lights8 1.34G against 1.45G).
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

/// The vertex stages for the current state.
#[derive(Clone, Debug, PartialEq)]
pub struct VertexPlan {
    pub modelview: Mat4,
    /// projection * modelview: positions go to clip space in one product, as Mesa does when it
    /// does not need eye coordinates for the position itself.
    pub modelview_projection: Mat4,
    pub normals: NormalTransform,
    pub color: ColorStage,
    /// Whether a fog coordinate follows the other attributes (see `fog.rs`).
    pub fog: bool,
}

impl VertexPlan {
    pub fn layout(&self) -> AttribLayout {
        let layout = self.color_layout();
        if self.fog { super::fog::with_fog(layout) } else { layout }
    }

    fn color_layout(&self) -> AttribLayout {
        match &self.color {
            ColorStage::PassThrough => AttribLayout { carried: 4, rasterized: 4, two_sided: false, secondary: false, per_pixel_lighting: false },
            ColorStage::PerVertex(plan) => {
                let secondary = plan.separate_specular();
                let rasterized = if secondary { 8 } else { 4 };
                let two_sided = plan.two_sided();
                let carried = if two_sided { 16 } else { rasterized };
                AttribLayout { carried, rasterized, two_sided, secondary, per_pixel_lighting: false }
            }
            ColorStage::PerPixel(_) => AttribLayout { carried: 10, rasterized: 10, two_sided: false, secondary: false, per_pixel_lighting: true },
        }
    }

    /// Runs the per-vertex stages over `input`, replacing the contents of `out`.
    pub fn run(&self, input: &[ObjectVertex], out: &mut Vec<ClipVertex>) {
        out.clear();
        self.run_appending(input, out);
    }

    /// Runs the per-vertex stages over `input`, appending to `out`.
    pub fn run_appending(&self, input: &[ObjectVertex], out: &mut Vec<ClipVertex>) {
        out.reserve(input.len());
        let first = out.len();
        match &self.color {
            ColorStage::PassThrough => out.extend(input.iter().map(|v| self.pass_through(v))),
            ColorStage::PerVertex(plan) if plan.lights_in_lanes() => self.lit_in_groups(plan, input, out),
            ColorStage::PerVertex(plan) => out.extend(input.iter().map(|v| self.lit(plan, v))),
            ColorStage::PerPixel(_) => out.extend(input.iter().map(|v| self.per_pixel_inputs(v))),
        }
        if self.fog {
            super::fog::write_coordinates(&self.modelview, input, &mut out[first..], self.layout().carried - 1);
        }
    }

    #[inline]
    fn pass_through(&self, v: &ObjectVertex) -> ClipVertex {
        let mut out = ClipVertex { clip: self.modelview_projection * v.position, ..Default::default() };
        put(&mut out.attrs, layout::FRONT_PRIMARY, clamp01(v.color));
        out
    }

    /// Lights the vertices [`LIT_LANES`] at a time, with AVX2 where the CPU has it (the same
    /// operations on wider registers: no FMA, so the same bits).
    fn lit_in_groups(&self, plan: &LightingPlan, input: &[ObjectVertex], out: &mut Vec<ClipVertex>) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU runs AVX2.
            return unsafe { self.lit_in_lanes_avx2(plan, input, out) };
        }
        self.lit_in_lanes::<LIT_LANES>(plan, input, out)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    unsafe fn lit_in_lanes_avx2(&self, plan: &LightingPlan, input: &[ObjectVertex], out: &mut Vec<ClipVertex>) {
        self.lit_in_lanes::<LIT_LANES>(plan, input, out)
    }

    /// Lights the vertices L at a time (a plan without colour material), the last few one by
    /// one: the same colours as [`Self::lit`] gives each.
    #[inline(always)]
    fn lit_in_lanes<const L: usize>(&self, plan: &LightingPlan, input: &[ObjectVertex], out: &mut Vec<ClipVertex>) {
        // Eye positions stay zero for plans that do not read them.
        let reads_eye = plan.reads_eye_position();
        let mut groups = input.chunks_exact(L);
        for group in &mut groups {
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
            // Pushed in a plain loop: `extend` over an iterator adapter stays a call of its
            // own, compiled without AVX2. `run_appending` reserved the room.
            for (v, lit) in group.iter().zip(&lit) {
                out.push(self.with_lit_colors(v, lit));
            }
        }
        for v in groups.remainder() {
            out.push(self.lit(plan, v));
        }
    }

    #[inline]
    fn lit(&self, plan: &LightingPlan, v: &ObjectVertex) -> ClipVertex {
        let eye = self.modelview * v.position;
        let normal = self.normals.apply(v.normal);
        let mut lit = LitColors::default();
        plan.light(eye, normal, v.color, &mut lit);
        self.with_lit_colors(v, &lit)
    }

    /// The clip-space vertex carrying lighting's colours.
    #[inline]
    fn with_lit_colors(&self, v: &ObjectVertex, lit: &LitColors) -> ClipVertex {
        let mut out = ClipVertex { clip: self.modelview_projection * v.position, ..Default::default() };
        put(&mut out.attrs, layout::FRONT_PRIMARY, lit.front);
        put(&mut out.attrs, layout::FRONT_SECONDARY, lit.front_secondary);
        put(&mut out.attrs, layout::BACK_PRIMARY, lit.back);
        put(&mut out.attrs, layout::BACK_SECONDARY, lit.back_secondary);
        out
    }

    #[inline]
    fn per_pixel_inputs(&self, v: &ObjectVertex) -> ClipVertex {
        let mut out = ClipVertex { clip: self.modelview_projection * v.position, ..Default::default() };
        let eye = self.modelview * v.position;
        let normal = self.normals.apply(v.normal);
        out.attrs[layout::EYE_POSITION..layout::EYE_POSITION + 3].copy_from_slice(&eye.truncate().to_array());
        out.attrs[layout::EYE_NORMAL..layout::EYE_NORMAL + 3].copy_from_slice(&normal.to_array());
        put(&mut out.attrs, layout::VERTEX_COLOR, v.color);
        out
    }
}

#[inline]
fn put(attrs: &mut [f32], at: usize, v: Vec4) {
    attrs[at..at + 4].copy_from_slice(&v.to_array());
}

/// GL clamps the current colour to [0, 1] before it is interpolated when lighting is off.
#[inline]
pub fn clamp01(c: Vec4) -> Vec4 {
    // max/min with a NaN operand return the other operand, so NaN becomes 0 here.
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
        VertexPlan {
            modelview,
            modelview_projection: projection * modelview,
            normals: NormalTransform::new(&modelview, normalize, false),
            color: ColorStage::PerVertex(plan),
            fog: false,
        }
    }

    fn bits(vertices: &[ClipVertex]) -> Vec<[u32; 4 + crate::raster::MAX_VARYINGS]> {
        vertices.iter().map(|v| std::array::from_fn(|i| if i < 4 { v.clip[i] } else { v.attrs[i - 4] }.to_bits())).collect()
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
                let one_by_one: Vec<ClipVertex> = input.iter().map(|v| stages.lit(plan, v)).collect();
                let mut out = Vec::new();
                stages.run(&input, &mut out);
                assert_eq!(bits(&out), bits(&one_by_one), "plan {i}, normalize {normalize}, as run");
                for lanes in [4, 8] {
                    out.clear();
                    match lanes {
                        4 => stages.lit_in_lanes::<4>(plan, &input, &mut out),
                        _ => stages.lit_in_lanes::<8>(plan, &input, &mut out),
                    }
                    assert_eq!(bits(&out), bits(&one_by_one), "plan {i}, normalize {normalize}, {lanes} lanes");
                }
            }
        }
    }
}
