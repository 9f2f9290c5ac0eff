//! glLight, glLightModel, glMaterial, glColorMaterial, glGetLight and glGetMaterial in every
//! type and vector form GL 1.x has.
//!
//! Integer parameters convert as GL 1.5 section 2.14.1 says: colours map linearly from the whole
//! integer range onto [-1, 1] like glColor*i; positions, directions, exponents and the rest
//! convert by value. A null pointer makes the call do nothing.

use super::super::dispatch::with_context;
use crate::gl::types::*;
use crate::gl::convert::int_to_float;
use super::submit;
use crate::context::command::{Command, Params};
use crate::context::get::Values;
use crate::context::lighting::{light_model_param, light_param, material_param, ParamShape};

/// A C scalar given to the lighting calls.
trait LightingScalar: Copy {
    fn as_color(self) -> f32;
    fn as_value(self) -> f32;
}

impl LightingScalar for GLfloat {
    fn as_color(self) -> f32 { self }
    fn as_value(self) -> f32 { self }
}

impl LightingScalar for GLint {
    fn as_color(self) -> f32 { int_to_float(self) }
    fn as_value(self) -> f32 { self as f32 }
}

/// Reads the values `shape` says from `params`, converted to float. An unknown pname reads
/// nothing (the context records the error).
unsafe fn read_params<T: LightingScalar>(shape: Option<ParamShape>, params: *const T, out: &mut [f32; 4]) -> usize {
    let Some(shape) = shape else { return 0 };
    for (i, slot) in out.iter_mut().enumerate().take(shape.count) {
        let x = params.add(i).read_unaligned();
        *slot = if shape.color { x.as_color() } else { x.as_value() };
    }
    shape.count
}

/// The vector forms: the values `pname` takes, read and converted now (a list keeps values, not
/// pointers); `None` for a null pointer, which makes the call do nothing.
unsafe fn read_v<T: LightingScalar>(pname: GLenum, params: *const T, shape_of: fn(GLenum) -> Option<ParamShape>) -> Option<Params> {
    if params.is_null() {
        return None;
    }
    let mut v = [0.0f32; 4];
    let n = read_params(shape_of(pname), params, &mut v);
    Some(Params::new(&v[..n]))
}

/// Writes `values` through `out` (the count the pname has), converted by `convert`.
unsafe fn write_values<T>(values: Option<Values>, out: *mut T, convert: impl Fn(&Values, usize) -> T) {
    if let (Some(v), false) = (values, out.is_null()) {
        for i in 0..v.len {
            out.add(i).write_unaligned(convert(&v, i));
        }
    }
}

#[no_mangle]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    submit!(Command::Light { light, pname, params: Params::new(&[param]) })
}

#[no_mangle]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    submit!(Command::Light { light, pname, params: Params::new(&[param as f32]) })
}

#[no_mangle]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    if let Some(params) = read_v(pname, params, light_param) {
        submit!(Command::Light { light, pname, params })
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    if let Some(params) = read_v(pname, params, light_param) {
        submit!(Command::Light { light, pname, params })
    }
}

#[no_mangle]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    submit!(Command::LightModel { pname, params: Params::new(&[param]) })
}

#[no_mangle]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    submit!(Command::LightModel { pname, params: Params::new(&[param as f32]) })
}

#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    if let Some(params) = read_v(pname, params, light_model_param) {
        submit!(Command::LightModel { pname, params })
    }
}

#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    if let Some(params) = read_v(pname, params, light_model_param) {
        submit!(Command::LightModel { pname, params })
    }
}

#[no_mangle]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    submit!(Command::Material { face, pname, params: Params::new(&[param]) })
}

#[no_mangle]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    submit!(Command::Material { face, pname, params: Params::new(&[param as f32]) })
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    if let Some(params) = read_v(pname, params, material_param) {
        submit!(Command::Material { face, pname, params })
    }
}

#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    if let Some(params) = read_v(pname, params, material_param) {
        submit!(Command::Material { face, pname, params })
    }
}

#[no_mangle]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    submit!(Command::ColorMaterial { face, mode })
}

#[no_mangle]
pub unsafe extern "C" fn glGetLightfv(light: GLenum, pname: GLenum, params: *mut GLfloat) {
    let values = with_context(|c| c.get_light(light, pname));
    write_values(values, params, |v, i| v.data[i] as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glGetLightiv(light: GLenum, pname: GLenum, params: *mut GLint) {
    let values = with_context(|c| c.get_light(light, pname));
    write_values(values, params, |v, i| v.to_int(i))
}

#[no_mangle]
pub unsafe extern "C" fn glGetMaterialfv(face: GLenum, pname: GLenum, params: *mut GLfloat) {
    let values = with_context(|c| c.get_material(face, pname));
    write_values(values, params, |v, i| v.data[i] as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glGetMaterialiv(face: GLenum, pname: GLenum, params: *mut GLint) {
    let values = with_context(|c| c.get_material(face, pname));
    write_values(values, params, |v, i| v.to_int(i))
}
