//! glLight, glLightModel, glMaterial, glColorMaterial and their glGet forms, with GL's
//! validation; and glMaterial between glBegin and glEnd, which changes the material from the
//! next vertex on.

use super::get::Values;
use super::plans::Derived;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::vertex::lighting::{LightEnables, LightingInputs, Material, Tracked, BACK, FRONT, MAX_LIGHTS};
use glam::{Mat3, Vec3, Vec4};

/// GL's largest shininess and spot exponent.
pub const MAX_EXPONENT: f32 = 128.0;

/// glColorMaterial(face, mode).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColorMaterial {
    pub face: GLenum,
    pub mode: GLenum,
}

impl Default for ColorMaterial {
    fn default() -> Self {
        ColorMaterial { face: GL_FRONT_AND_BACK, mode: GL_AMBIENT_AND_DIFFUSE }
    }
}

impl ColorMaterial {
    /// The colours that track the current colour on face `face` (FRONT or BACK).
    pub fn tracked(&self, face: usize) -> Tracked {
        let on_face = match self.face {
            GL_FRONT => face == FRONT,
            GL_BACK => face == BACK,
            _ => true,
        };
        if !on_face {
            return Tracked::default();
        }
        Tracked {
            ambient: matches!(self.mode, GL_AMBIENT | GL_AMBIENT_AND_DIFFUSE),
            diffuse: matches!(self.mode, GL_DIFFUSE | GL_AMBIENT_AND_DIFFUSE),
            specular: self.mode == GL_SPECULAR,
            emission: self.mode == GL_EMISSION,
        }
    }
}

/// The lighting state, except the enables (which live with the other capabilities).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LightingState {
    /// Lights, materials and light model, as the lighting equation reads them.
    pub inputs: LightingInputs,
    pub color_material: ColorMaterial,
}

impl LightingState {
    /// GL_COLOR_MATERIAL: copies `color` into the material colours glColorMaterial names, as GL
    /// does whenever the current colour changes while it is enabled.
    pub fn track_color(&mut self, color: Vec4) {
        for face in [FRONT, BACK] {
            let tracked = self.color_material.tracked(face);
            self.inputs.materials[face] = tracked.apply(&self.inputs.materials[face], color);
        }
    }

    /// The value of a lighting pname for glGet, or `None` when it is not lighting state.
    pub fn get(&self, pname: u32) -> Option<Values> {
        let enum_value = |e: GLenum| Values::ints(&[e as i32]);
        let model = &self.inputs.model;
        Some(match pname {
            GL_LIGHT_MODEL_AMBIENT => Values::normalized(&model.ambient.to_array().map(f64::from)),
            GL_LIGHT_MODEL_LOCAL_VIEWER => Values::bools(&[model.local_viewer]),
            GL_LIGHT_MODEL_TWO_SIDE => Values::bools(&[model.two_side]),
            GL_LIGHT_MODEL_COLOR_CONTROL => enum_value(if model.separate_specular { GL_SEPARATE_SPECULAR_COLOR } else { GL_SINGLE_COLOR }),
            GL_COLOR_MATERIAL_FACE => enum_value(self.color_material.face),
            GL_COLOR_MATERIAL_PARAMETER => enum_value(self.color_material.mode),
            GL_MAX_LIGHTS => Values::ints(&[MAX_LIGHTS as i32]),
            _ => return None,
        })
    }
}

/// How many values a pname takes and whether integer forms map them linearly like colours
/// (GL 1.5 section 2.14.1) or convert them by value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParamShape {
    pub count: usize,
    pub color: bool,
}

const COLOR4: ParamShape = ParamShape { count: 4, color: true };
const VALUE4: ParamShape = ParamShape { count: 4, color: false };
const VALUE3: ParamShape = ParamShape { count: 3, color: false };
const VALUE1: ParamShape = ParamShape { count: 1, color: false };

/// The shape of a glLight pname; `None` for a pname glLight does not take.
pub fn light_param(pname: GLenum) -> Option<ParamShape> {
    Some(match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR => COLOR4,
        GL_POSITION => VALUE4,
        GL_SPOT_DIRECTION => VALUE3,
        GL_SPOT_EXPONENT | GL_SPOT_CUTOFF | GL_CONSTANT_ATTENUATION | GL_LINEAR_ATTENUATION | GL_QUADRATIC_ATTENUATION => VALUE1,
        _ => return None,
    })
}

/// The shape of a glLightModel pname.
pub fn light_model_param(pname: GLenum) -> Option<ParamShape> {
    Some(match pname {
        GL_LIGHT_MODEL_AMBIENT => COLOR4,
        GL_LIGHT_MODEL_LOCAL_VIEWER | GL_LIGHT_MODEL_TWO_SIDE | GL_LIGHT_MODEL_COLOR_CONTROL => VALUE1,
        _ => return None,
    })
}

/// The shape of a glMaterial pname.
pub fn material_param(pname: GLenum) -> Option<ParamShape> {
    Some(match pname {
        GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_EMISSION | GL_AMBIENT_AND_DIFFUSE => COLOR4,
        GL_SHININESS => VALUE1,
        GL_COLOR_INDEXES => VALUE3,
        _ => return None,
    })
}

/// The material in effect from vertex `first_vertex` of the open batch on.
#[derive(Clone, Debug, PartialEq)]
pub struct MaterialSegment {
    pub first_vertex: usize,
    pub materials: [Material; 2],
}

fn light_index(light: GLenum) -> Option<usize> {
    let i = light.wrapping_sub(GL_LIGHT0) as usize;
    (i < MAX_LIGHTS).then_some(i)
}

/// The material indices a glMaterial or glColorMaterial face names.
fn faces(face: GLenum) -> Option<&'static [usize]> {
    match face {
        GL_FRONT => Some(&[FRONT]),
        GL_BACK => Some(&[BACK]),
        GL_FRONT_AND_BACK => Some(&[FRONT, BACK]),
        _ => None,
    }
}

fn vec4(v: &[f32]) -> Vec4 {
    Vec4::new(v[0], v[1], v[2], v[3])
}

fn vec3(v: &[f32]) -> Vec3 {
    Vec3::new(v[0], v[1], v[2])
}

fn colour_values(c: Vec4) -> Values {
    Values::normalized(&c.to_array().map(f64::from))
}

/// Whether `v` holds exactly the values `shape` asks for (the scalar entry points pass one value,
/// so a vector pname given to glLightf is rejected here, as GL says).
fn fits(shape: Option<ParamShape>, v: &[f32]) -> bool {
    shape.is_some_and(|s| s.count == v.len())
}

impl Context {
    /// The lights on and the colours GL_COLOR_MATERIAL tracks, for
    /// [`crate::vertex::lighting::LightingPlan`].
    pub fn light_enables(&self) -> LightEnables {
        let tracking = self.caps.is_on(GL_COLOR_MATERIAL);
        LightEnables {
            lights: std::array::from_fn(|i| self.caps.is_on(GL_LIGHT0 + i as GLenum)),
            tracked: [FRONT, BACK].map(|f| if tracking { self.lighting.color_material.tracked(f) } else { Tracked::default() }),
        }
    }

    /// glLight*: `v` holds the values already converted to float.
    pub fn light(&mut self, light: GLenum, pname: GLenum, v: &[f32]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(index) = light_index(light) else { return self.record_error(GL_INVALID_ENUM) };
        if !fits(light_param(pname), v) {
            return self.record_error(GL_INVALID_ENUM);
        }
        let modelview = *self.matrices.modelview.top();
        let l = &mut self.lighting.inputs.lights[index];
        match pname {
            GL_AMBIENT => l.ambient = vec4(v),
            GL_DIFFUSE => l.diffuse = vec4(v),
            GL_SPECULAR => l.specular = vec4(v),
            GL_POSITION => l.position = modelview * vec4(v),
            GL_SPOT_DIRECTION => l.spot_direction = Mat3::from_mat4(modelview) * vec3(v),
            GL_SPOT_EXPONENT if (0.0..=MAX_EXPONENT).contains(&v[0]) => l.spot_exponent = v[0],
            GL_SPOT_CUTOFF if (0.0..=90.0).contains(&v[0]) || v[0] == 180.0 => l.spot_cutoff = v[0],
            GL_CONSTANT_ATTENUATION if v[0] >= 0.0 => l.attenuation.x = v[0],
            GL_LINEAR_ATTENUATION if v[0] >= 0.0 => l.attenuation.y = v[0],
            GL_QUADRATIC_ATTENUATION if v[0] >= 0.0 => l.attenuation.z = v[0],
            _ => return self.record_error(GL_INVALID_VALUE),
        }
        self.invalidate(Derived::VertexStages);
    }

    /// glLightModel*.
    pub fn light_model(&mut self, pname: GLenum, v: &[f32]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if !fits(light_model_param(pname), v) {
            return self.record_error(GL_INVALID_ENUM);
        }
        let model = &mut self.lighting.inputs.model;
        match pname {
            GL_LIGHT_MODEL_AMBIENT => model.ambient = vec4(v),
            GL_LIGHT_MODEL_LOCAL_VIEWER => model.local_viewer = v[0] != 0.0,
            GL_LIGHT_MODEL_TWO_SIDE => model.two_side = v[0] != 0.0,
            _ => match v[0] as i64 as GLenum {
                GL_SINGLE_COLOR => model.separate_specular = false,
                GL_SEPARATE_SPECULAR_COLOR => model.separate_specular = true,
                _ => return self.record_error(GL_INVALID_ENUM),
            },
        }
        self.invalidate(Derived::VertexStages);
    }

    /// glMaterial*, also allowed between glBegin and glEnd. Colours that GL_COLOR_MATERIAL is
    /// tracking are left alone, as Mesa does.
    pub fn material(&mut self, face: GLenum, pname: GLenum, v: &[f32]) {
        let Some(faces) = faces(face) else { return self.record_error(GL_INVALID_ENUM) };
        if !fits(material_param(pname), v) {
            return self.record_error(GL_INVALID_ENUM);
        }
        if pname == GL_SHININESS && !(0.0..=MAX_EXPONENT).contains(&v[0]) {
            return self.record_error(GL_INVALID_VALUE);
        }
        if self.in_begin_end() {
            self.start_material_segment();
        }
        let tracked_by_face = self.light_enables().tracked;
        for &f in faces {
            let tracked = tracked_by_face[f];
            let m = &mut self.lighting.inputs.materials[f];
            match pname {
                GL_AMBIENT if !tracked.ambient => m.ambient = vec4(v),
                GL_DIFFUSE if !tracked.diffuse => m.diffuse = vec4(v),
                GL_SPECULAR if !tracked.specular => m.specular = vec4(v),
                GL_EMISSION if !tracked.emission => m.emission = vec4(v),
                GL_AMBIENT_AND_DIFFUSE => {
                    if !tracked.ambient {
                        m.ambient = vec4(v);
                    }
                    if !tracked.diffuse {
                        m.diffuse = vec4(v);
                    }
                }
                GL_SHININESS => m.shininess = v[0],
                GL_COLOR_INDEXES => m.color_indexes = vec3(v),
                _ => {}
            }
        }
        if let Some(last) = self.material_segments.last_mut() {
            last.materials = self.lighting.inputs.materials;
        }
        if !self.in_begin_end() {
            self.invalidate(Derived::VertexStages);
        }
    }

    /// glColorMaterial.
    pub fn color_material(&mut self, face: GLenum, mode: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if faces(face).is_none() || !matches!(mode, GL_EMISSION | GL_AMBIENT | GL_DIFFUSE | GL_SPECULAR | GL_AMBIENT_AND_DIFFUSE) {
            return self.record_error(GL_INVALID_ENUM);
        }
        self.lighting.color_material.face = face;
        self.lighting.color_material.mode = mode;
        self.color_material_changed();
    }

    /// After GL_COLOR_MATERIAL is enabled or its target changes: GL copies the current colour into
    /// the tracked material colours at once.
    ///
    /// Mesa 22.3.6 (softpipe) deviates from this when glMaterial set a now-tracked colour and no
    /// vertex flush (a draw, glBegin/glEnd) came between that glMaterial and the glEnable: its
    /// vbo keeps the glMaterial value as a pending attribute, glEnable only copies pending values
    /// to current state (FLUSH_UPDATE_CURRENT) before applying the colour, and the next full
    /// flush (the following glBegin, or any glGet) copies the stale glMaterial value over the
    /// colour again; the colour only comes back once a glColor with a different value is
    /// flushed. Measured with a small OSMesa program (ambient-only light, so a pixel shows the
    /// ambient material): glMaterial(AMBIENT 0.2), glColorMaterial(FRONT, AMBIENT),
    /// glColor(1, 0.2, 0.2), glEnable -> pixel 51,51,51 and glGetMaterial 0.2 both before and
    /// after the draw; the same with glBegin(GL_POINTS); glEnd() after glMaterial or after
    /// glColor -> 255,51,51, as here. Which one Mesa gives depends on an unrelated flush, so glint
    /// keeps the spec's rule and differs from softpipe only in that unflushed order.
    pub fn color_material_changed(&mut self) {
        if self.caps.is_on(GL_COLOR_MATERIAL) {
            self.lighting.track_color(self.current.color);
        }
        self.invalidate(Derived::VertexStages);
    }

    /// glGetLight*: the value, or `None` with the error recorded.
    pub fn get_light(&mut self, light: GLenum, pname: GLenum) -> Option<Values> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        let Some(index) = light_index(light) else {
            self.record_error(GL_INVALID_ENUM);
            return None;
        };
        let l = &self.lighting.inputs.lights[index];
        Some(match pname {
            GL_AMBIENT => colour_values(l.ambient),
            GL_DIFFUSE => colour_values(l.diffuse),
            GL_SPECULAR => colour_values(l.specular),
            GL_POSITION => Values::floats(&l.position.to_array()),
            GL_SPOT_DIRECTION => Values::floats(&l.spot_direction.to_array()),
            GL_SPOT_EXPONENT => Values::floats(&[l.spot_exponent]),
            GL_SPOT_CUTOFF => Values::floats(&[l.spot_cutoff]),
            GL_CONSTANT_ATTENUATION => Values::floats(&[l.attenuation.x]),
            GL_LINEAR_ATTENUATION => Values::floats(&[l.attenuation.y]),
            GL_QUADRATIC_ATTENUATION => Values::floats(&[l.attenuation.z]),
            _ => {
                self.record_error(GL_INVALID_ENUM);
                return None;
            }
        })
    }

    /// glGetMaterial*: FRONT or BACK only.
    pub fn get_material(&mut self, face: GLenum, pname: GLenum) -> Option<Values> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        let index = match face {
            GL_FRONT => FRONT,
            GL_BACK => BACK,
            _ => {
                self.record_error(GL_INVALID_ENUM);
                return None;
            }
        };
        let m = &self.lighting.inputs.materials[index];
        Some(match pname {
            GL_AMBIENT => colour_values(m.ambient),
            GL_DIFFUSE => colour_values(m.diffuse),
            GL_SPECULAR => colour_values(m.specular),
            GL_EMISSION => colour_values(m.emission),
            GL_SHININESS => Values::floats(&[m.shininess]),
            GL_COLOR_INDEXES => Values::floats(&m.color_indexes.to_array()),
            _ => {
                self.record_error(GL_INVALID_ENUM);
                return None;
            }
        })
    }

    /// Records that the material changes at the next vertex of the open batch, keeping the
    /// material the earlier vertices were given.
    fn start_material_segment(&mut self) {
        let next_vertex = self.batch.as_ref().map_or(0, |b| b.vertices.len());
        if self.material_segments.is_empty() {
            self.material_segments.push(MaterialSegment { first_vertex: 0, materials: self.lighting.inputs.materials });
        }
        if self.material_segments.last().is_some_and(|s| s.first_vertex != next_vertex) {
            self.material_segments.push(MaterialSegment { first_vertex: next_vertex, materials: self.lighting.inputs.materials });
        }
    }
}

#[cfg(test)]
mod tests {
    //! Errors and state as the GL 1.5 specification fixes them (sections 2.14, 6.1).
    use super::*;
    use glam::Mat4;

    fn context() -> Context {
        Context::new(4, 4)
    }

    fn error_of(f: impl FnOnce(&mut Context)) -> GLenum {
        let mut c = context();
        f(&mut c);
        c.take_error()
    }

    #[test]
    fn bad_light_and_pname_are_invalid_enum() {
        assert_eq!(error_of(|c| c.light(GL_LIGHT0 + 8, GL_AMBIENT, &[0.0; 4])), GL_INVALID_ENUM);
        assert_eq!(error_of(|c| c.light(GL_LIGHT0, GL_SHININESS, &[1.0])), GL_INVALID_ENUM);
        // The scalar forms take single-valued pnames only.
        assert_eq!(error_of(|c| c.light(GL_LIGHT0, GL_POSITION, &[1.0])), GL_INVALID_ENUM);
        assert_eq!(error_of(|c| c.light_model(GL_LIGHT_MODEL_AMBIENT, &[1.0])), GL_INVALID_ENUM);
        assert_eq!(error_of(|c| c.light_model(GL_LIGHT_MODEL_COLOR_CONTROL, &[GL_FRONT as f32])), GL_INVALID_ENUM);
        assert_eq!(error_of(|c| c.material(GL_FRONT, GL_POSITION, &[0.0; 4])), GL_INVALID_ENUM);
        assert_eq!(error_of(|c| c.material(GL_LEFT, GL_SHININESS, &[1.0])), GL_INVALID_ENUM);
        assert_eq!(error_of(|c| c.color_material(GL_FRONT, GL_SHININESS)), GL_INVALID_ENUM);
        assert_eq!(error_of(|c| { c.get_material(GL_FRONT_AND_BACK, GL_DIFFUSE); }), GL_INVALID_ENUM);
        assert_eq!(error_of(|c| { c.get_material(GL_FRONT, GL_AMBIENT_AND_DIFFUSE); }), GL_INVALID_ENUM);
        assert_eq!(error_of(|c| { c.get_light(GL_LIGHT7 + 1, GL_DIFFUSE); }), GL_INVALID_ENUM);
    }

    #[test]
    fn out_of_range_values_are_invalid_value_and_change_nothing() {
        for (pname, bad, good) in [
            (GL_SPOT_EXPONENT, 128.5, 128.0),
            (GL_SPOT_EXPONENT, -0.5, 0.0),
            (GL_SPOT_CUTOFF, 90.5, 90.0),
            (GL_SPOT_CUTOFF, 179.0, 180.0),
            (GL_SPOT_CUTOFF, -1.0, 0.0),
            (GL_CONSTANT_ATTENUATION, -0.1, 0.0),
            (GL_LINEAR_ATTENUATION, -0.1, 0.0),
            (GL_QUADRATIC_ATTENUATION, -0.1, 0.0),
        ] {
            let mut c = context();
            let before = c.get_light(GL_LIGHT1, pname);
            c.light(GL_LIGHT1, pname, &[bad]);
            assert_eq!(c.take_error(), GL_INVALID_VALUE, "pname {} value {bad}", name(pname));
            assert_eq!(c.get_light(GL_LIGHT1, pname), before);
            c.light(GL_LIGHT1, pname, &[good]);
            assert_eq!(c.take_error(), GL_NO_ERROR, "pname {} value {good}", name(pname));
        }
        assert_eq!(error_of(|c| c.material(GL_FRONT, GL_SHININESS, &[128.5])), GL_INVALID_VALUE);
        assert_eq!(error_of(|c| c.material(GL_BACK, GL_SHININESS, &[-1.0])), GL_INVALID_VALUE);
        assert_eq!(error_of(|c| c.material(GL_BACK, GL_SHININESS, &[128.0])), GL_NO_ERROR);
    }

    #[test]
    fn only_material_is_allowed_between_begin_and_end() {
        let mut c = context();
        // Each call alone in a glBegin/glEnd, its error read after glEnd (glGetError itself
        // is refused inside, as in Mesa).
        let mut error_inside = |call: &dyn Fn(&mut Context)| {
            c.begin(GL_TRIANGLES);
            call(&mut c);
            c.end();
            c.take_error()
        };
        assert_eq!(error_inside(&|c| c.material(GL_FRONT, GL_SHININESS, &[5.0])), GL_NO_ERROR);
        assert_eq!(error_inside(&|c| c.light(GL_LIGHT0, GL_SPOT_EXPONENT, &[1.0])), GL_INVALID_OPERATION);
        assert_eq!(error_inside(&|c| c.light_model(GL_LIGHT_MODEL_TWO_SIDE, &[1.0])), GL_INVALID_OPERATION);
        assert_eq!(error_inside(&|c| c.color_material(GL_FRONT, GL_DIFFUSE)), GL_INVALID_OPERATION);
        assert_eq!(error_inside(&|c| assert_eq!(c.get_light(GL_LIGHT0, GL_DIFFUSE), None)), GL_INVALID_OPERATION);
        assert_eq!(c.get_material(GL_FRONT, GL_SHININESS).map(|v| v.data[0]), Some(5.0));
    }

    #[test]
    fn position_and_spot_direction_take_the_modelview_of_the_call() {
        let mut c = context();
        c.mult_matrix(Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0)) * Mat4::from_scale(Vec3::splat(2.0)));
        c.light(GL_LIGHT0, GL_POSITION, &[1.0, 0.0, 0.0, 1.0]);
        c.light(GL_LIGHT0, GL_SPOT_DIRECTION, &[0.0, 1.0, 0.0]);
        c.load_matrix(Mat4::IDENTITY); // later changes do not move the light
        assert_eq!(c.get_light(GL_LIGHT0, GL_POSITION).unwrap().as_slice(), &[3.0, 2.0, 3.0, 1.0]);
        // Directions ignore the translation.
        assert_eq!(c.get_light(GL_LIGHT0, GL_SPOT_DIRECTION).unwrap().as_slice(), &[0.0, 2.0, 0.0]);
    }

    #[test]
    fn initial_state_is_gl_s() {
        let mut c = context();
        let get = |c: &mut Context, l, p| c.get_light(l, p).unwrap().as_slice().to_vec();
        assert_eq!(get(&mut c, GL_LIGHT0, GL_DIFFUSE), [1.0; 4]);
        assert_eq!(get(&mut c, GL_LIGHT1, GL_DIFFUSE), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(get(&mut c, GL_LIGHT3, GL_POSITION), [0.0, 0.0, 1.0, 0.0]);
        assert_eq!(get(&mut c, GL_LIGHT3, GL_SPOT_CUTOFF), [180.0]);
        assert_eq!(c.get(GL_MAX_LIGHTS).unwrap().as_slice(), &[8.0]);
        assert_eq!(c.get(GL_LIGHT_MODEL_COLOR_CONTROL).unwrap().as_slice(), &[GL_SINGLE_COLOR as f64]);
        assert_eq!(c.get(GL_COLOR_MATERIAL_PARAMETER).unwrap().as_slice(), &[GL_AMBIENT_AND_DIFFUSE as f64]);
        let ambient = c.get(GL_LIGHT_MODEL_AMBIENT).unwrap();
        assert_eq!(ambient.as_slice(), &[0.2f32 as f64, 0.2f32 as f64, 0.2f32 as f64, 1.0]);
    }

    #[test]
    fn color_material_tracks_the_current_colour_and_shields_it_from_material() {
        let mut c = context();
        let red = Vec4::new(1.0, 0.0, 0.0, 1.0);
        c.color(red);
        c.color_material(GL_FRONT, GL_DIFFUSE);
        c.set_capability(GL_COLOR_MATERIAL, true); // copies the current colour at once
        let diffuse = |c: &mut Context, face| c.get_material(face, GL_DIFFUSE).unwrap().as_slice().to_vec();
        assert_eq!(diffuse(&mut c, GL_FRONT), [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(diffuse(&mut c, GL_BACK), [0.8f32 as f64, 0.8f32 as f64, 0.8f32 as f64, 1.0]);
        c.material(GL_FRONT_AND_BACK, GL_DIFFUSE, &[0.0, 0.0, 1.0, 1.0]);
        assert_eq!(diffuse(&mut c, GL_FRONT), [1.0, 0.0, 0.0, 1.0], "tracked: glMaterial leaves it");
        assert_eq!(diffuse(&mut c, GL_BACK), [0.0, 0.0, 1.0, 1.0]);
        c.color(Vec4::new(0.0, 1.0, 0.0, 1.0));
        assert_eq!(diffuse(&mut c, GL_FRONT), [0.0, 1.0, 0.0, 1.0]);
        c.set_capability(GL_COLOR_MATERIAL, false);
        c.color(red);
        assert_eq!(diffuse(&mut c, GL_FRONT), [0.0, 1.0, 0.0, 1.0], "no tracking once disabled");
    }
}
