//! The fixed-function fragment stages, chosen once per state change: where a fragment's colour
//! comes from, then the colour sum. Texturing (issue 25) goes between the two, as GL puts it:
//! after the primary colour is interpolated or lit, before the secondary colour is added; fog
//! and the per-fragment operations follow in the rasterizer ([`crate::raster::FragmentOps`]).
//!
//! The stages are plain values ([`FragmentStages`]), compared when the state changes; each
//! set of stages becomes the programs the rasterizer runs ([`FragmentPrograms`]) once, here,
//! the one place that turns stages into shaders: a shader compiled for exactly its stages, so
//! that a stage a state does not have costs nothing.

use super::layout::VaryingLayout;
use super::lighting::{LightingPlan, PixelLightingShader};
use super::texturing::{CombinedShader, MultiTexturedShader, TexturedShader, TexturingStage};
use super::transform::ColorStage;
use crate::raster::{ColorShader, FragmentShader, Fragments, Lanes, ShaderProgram, MAX_VARYINGS};
use std::sync::Arc;

/// Where a fragment's colour comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum ColorSource {
    /// The interpolated primary colour (lighting off, or lit per vertex).
    Interpolated,
    /// Lighting evaluated per fragment from the interpolated inputs (GL_PHONG_WIN), which
    /// gives the secondary colour too.
    PixelLighting(Arc<LightingPlan>),
}

/// The fragment stages of a state, in GL's order.
#[derive(Clone, Debug, PartialEq)]
pub struct FragmentStages {
    pub color: ColorSource,
    /// The texturing of each unit with a complete texture enabled, in order (see
    /// `texturing.rs`).
    pub texturing: Vec<TexturingStage>,
    /// The interpolated secondary colour (separate specular) is added to RGB.
    pub color_sum: bool,
}

impl FragmentStages {
    /// The stages that go with the vertex stages' colour stage and layout.
    pub fn new(color: &ColorStage, layout: &VaryingLayout) -> Self {
        match color {
            ColorStage::PerPixel(plan) => FragmentStages { color: ColorSource::PixelLighting(Arc::new(plan.clone())), texturing: Vec::new(), color_sum: false },
            ColorStage::PassThrough | ColorStage::PerVertex(_) => FragmentStages { color: ColorSource::Interpolated, texturing: Vec::new(), color_sum: layout.secondary.is_some() },
        }
    }

    /// These stages with `texturing` between the colour and the colour sum. Per-pixel
    /// lighting is not textured yet (it sums its colours itself): it keeps its stages.
    pub fn with_texturing(self, texturing: Vec<TexturingStage>) -> Self {
        match self.color {
            ColorSource::Interpolated => FragmentStages { texturing, ..self },
            ColorSource::PixelLighting(_) => self,
        }
    }

    /// The stages' names, in order.
    pub fn names(&self) -> Vec<&'static str> {
        let color = match self.color {
            ColorSource::Interpolated => "interpolated colour",
            ColorSource::PixelLighting(_) => "per-pixel lighting",
        };
        let texturing = (!self.texturing.is_empty()).then_some("texturing");
        let sum = self.color_sum.then_some("colour sum");
        std::iter::once(color).chain(texturing).chain(sum).collect()
    }

    /// The programs that run these stages.
    pub fn programs(&self) -> FragmentPrograms {
        // The secondary colour follows the primary (`layout.rs`).
        let secondary = self.color_sum.then_some(4);
        let combines = self.texturing.iter().any(|stage| stage.combine.is_some());
        match (&self.color, &self.texturing[..]) {
            (ColorSource::Interpolated, [_, ..]) if combines => return FragmentPrograms::one(Arc::new(CombinedShader { stages: self.texturing.clone(), secondary })),
            (ColorSource::Interpolated, [stage]) => return FragmentPrograms::one(Arc::new(TexturedShader { stage: stage.clone(), secondary })),
            (ColorSource::Interpolated, [_, _, ..]) => return FragmentPrograms::one(Arc::new(MultiTexturedShader { stages: self.texturing.clone(), secondary })),
            _ => {}
        }
        match (&self.color, self.color_sum) {
            // Only two-sided lighting lights back faces differently.
            (ColorSource::PixelLighting(plan), _) if plan.two_sided() => {
                FragmentPrograms::two(Arc::new(PixelLightingShader::new(plan.clone(), false)), Arc::new(PixelLightingShader::new(plan.clone(), true)))
            }
            (ColorSource::PixelLighting(plan), _) => FragmentPrograms::one(Arc::new(PixelLightingShader::new(plan.clone(), false))),
            (ColorSource::Interpolated, true) => FragmentPrograms::one(Arc::new(ColorSumShader)),
            (ColorSource::Interpolated, false) => FragmentPrograms::one(Arc::new(ColorShader)),
        }
    }
}

/// The programs that shade front- and back-facing primitives: one and the same but for
/// two-sided per-pixel lighting.
#[derive(Clone)]
pub struct FragmentPrograms {
    pub front: Arc<dyn ShaderProgram>,
    pub back: Arc<dyn ShaderProgram>,
}

impl FragmentPrograms {
    fn one(program: Arc<dyn ShaderProgram>) -> Self {
        FragmentPrograms { front: program.clone(), back: program }
    }

    fn two(front: Arc<dyn ShaderProgram>, back: Arc<dyn ShaderProgram>) -> Self {
        FragmentPrograms { front, back }
    }

    /// Whether both faces are shaded alike (then they share their framebuffer states).
    pub fn alike(&self) -> bool {
        Arc::ptr_eq(&self.front, &self.back)
    }
}

impl std::fmt::Debug for FragmentPrograms {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.debug_struct("FragmentPrograms").field("alike", &self.alike()).finish()
    }
}

/// The same programs (the very ones, not equal ones: a state change that keeps the stages
/// keeps their programs, see `context/mod.rs`).
impl PartialEq for FragmentPrograms {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.front, &other.front) && Arc::ptr_eq(&self.back, &other.back)
    }
}

/// The interpolated primary colour plus the secondary colour (varyings 4..8), to RGB only.
struct ColorSumShader;

impl FragmentShader for ColorSumShader {
    const READS: usize = 8;

    #[inline(always)]
    fn shade<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], _: &Fragments<L>, rgba: &mut [Lanes<L>; 4]) {
        for c in 0..3 {
            for k in 0..L {
                rgba[c][k] = v[c][k] + v[c + 4][k];
            }
        }
        // Alpha comes from the primary colour.
        rgba[3] = v[3];
    }
}
