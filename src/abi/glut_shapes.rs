//! Exported GLUT geometric shapes, with freeglut's C signatures (freeglut_std.h / freeglut_ext.h).
//!
//! Each builds freeglut's mesh (see `crate::glut::shapes`) and draws it through the GL the
//! program uses. Sizes arrive as doubles and, as in freeglut, are narrowed to float first.
//! A panic while building a mesh is caught here so it never unwinds into C.

use crate::abi::dispatch::{report_caught_panic, report_once};
use crate::gl::types::*;
use crate::glut::shapes::{self, Mesh};
use crate::glut::shapes_polyhedra::{self as polyhedra, Polyhedron};
use crate::glut::teapot::{teaset_mesh_for_call, Teaset};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Builds a mesh and draws it, never letting a panic cross the C boundary.
fn draw_shape(name: &str, build: impl FnOnce() -> Option<Mesh>) {
    match catch_unwind(AssertUnwindSafe(build)) {
        Ok(mesh) => shapes::draw(mesh),
        Err(_) => report_caught_panic(&format!("internal error in {name} (caught; nothing drawn)")),
    }
}

#[no_mangle]
pub extern "C" fn glutSolidSphere(radius: GLdouble, slices: GLint, stacks: GLint) {
    draw_shape("glutSolidSphere", || {
        shapes::sphere(radius as f32, slices, stacks, false)
    });
}

#[no_mangle]
pub extern "C" fn glutWireSphere(radius: GLdouble, slices: GLint, stacks: GLint) {
    draw_shape("glutWireSphere", || {
        shapes::sphere(radius as f32, slices, stacks, true)
    });
}

#[no_mangle]
pub extern "C" fn glutSolidCone(base: GLdouble, height: GLdouble, slices: GLint, stacks: GLint) {
    draw_shape("glutSolidCone", || {
        shapes::cone(base as f32, height as f32, slices, stacks, false)
    });
}

#[no_mangle]
pub extern "C" fn glutWireCone(base: GLdouble, height: GLdouble, slices: GLint, stacks: GLint) {
    draw_shape("glutWireCone", || {
        shapes::cone(base as f32, height as f32, slices, stacks, true)
    });
}

#[no_mangle]
pub extern "C" fn glutSolidCylinder(
    radius: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    draw_shape("glutSolidCylinder", || {
        shapes::cylinder(radius as f32, height as f32, slices, stacks, false)
    });
}

#[no_mangle]
pub extern "C" fn glutWireCylinder(
    radius: GLdouble,
    height: GLdouble,
    slices: GLint,
    stacks: GLint,
) {
    draw_shape("glutWireCylinder", || {
        shapes::cylinder(radius as f32, height as f32, slices, stacks, true)
    });
}

#[no_mangle]
pub extern "C" fn glutSolidTorus(
    inner_radius: GLdouble,
    outer_radius: GLdouble,
    sides: GLint,
    rings: GLint,
) {
    draw_shape("glutSolidTorus", || {
        shapes::torus(
            inner_radius as f32,
            outer_radius as f32,
            sides,
            rings,
            false,
        )
    });
}

#[no_mangle]
pub extern "C" fn glutWireTorus(
    inner_radius: GLdouble,
    outer_radius: GLdouble,
    sides: GLint,
    rings: GLint,
) {
    draw_shape("glutWireTorus", || {
        shapes::torus(inner_radius as f32, outer_radius as f32, sides, rings, true)
    });
}

#[no_mangle]
pub extern "C" fn glutSolidCube(size: GLdouble) {
    draw_shape("glutSolidCube", || {
        Some(polyhedra::CUBE.mesh(Some(size as f32), false))
    });
}

#[no_mangle]
pub extern "C" fn glutWireCube(size: GLdouble) {
    draw_shape("glutWireCube", || {
        Some(polyhedra::CUBE.mesh(Some(size as f32), true))
    });
}

/// Draws a unit-size polyhedron.
fn polyhedron(name: &str, shape: &Polyhedron, wire: bool) {
    draw_shape(name, || Some(shape.mesh(None, wire)));
}

#[no_mangle]
pub extern "C" fn glutSolidTetrahedron() {
    polyhedron("glutSolidTetrahedron", &polyhedra::TETRAHEDRON, false);
}

#[no_mangle]
pub extern "C" fn glutWireTetrahedron() {
    polyhedron("glutWireTetrahedron", &polyhedra::TETRAHEDRON, true);
}

#[no_mangle]
pub extern "C" fn glutSolidOctahedron() {
    polyhedron("glutSolidOctahedron", &polyhedra::OCTAHEDRON, false);
}

#[no_mangle]
pub extern "C" fn glutWireOctahedron() {
    polyhedron("glutWireOctahedron", &polyhedra::OCTAHEDRON, true);
}

#[no_mangle]
pub extern "C" fn glutSolidIcosahedron() {
    polyhedron("glutSolidIcosahedron", &polyhedra::ICOSAHEDRON, false);
}

#[no_mangle]
pub extern "C" fn glutWireIcosahedron() {
    polyhedron("glutWireIcosahedron", &polyhedra::ICOSAHEDRON, true);
}

#[no_mangle]
pub extern "C" fn glutSolidDodecahedron() {
    polyhedron("glutSolidDodecahedron", &polyhedra::DODECAHEDRON, false);
}

#[no_mangle]
pub extern "C" fn glutWireDodecahedron() {
    polyhedron("glutWireDodecahedron", &polyhedra::DODECAHEDRON, true);
}

#[no_mangle]
pub extern "C" fn glutSolidRhombicDodecahedron() {
    polyhedron(
        "glutSolidRhombicDodecahedron",
        &polyhedra::RHOMBIC_DODECAHEDRON,
        false,
    );
}

#[no_mangle]
pub extern "C" fn glutWireRhombicDodecahedron() {
    polyhedron(
        "glutWireRhombicDodecahedron",
        &polyhedra::RHOMBIC_DODECAHEDRON,
        true,
    );
}

/// Reads the sponge's `double offset[3]`; freeglut would crash on NULL, glint draws nothing.
fn sponge(name: &str, levels: GLint, offset: *const GLdouble, scale: GLdouble, wire: bool) {
    if offset.is_null() {
        report_once(&format!("{name}: offset is NULL; nothing drawn"));
        return;
    }
    // SAFETY: the caller passes `double offset[3]`, as the C prototype requires.
    let offset = unsafe { [*offset, *offset.add(1), *offset.add(2)] };
    draw_shape(name, || {
        polyhedra::sierpinski_sponge(levels, offset, scale as f32, wire)
    });
}

#[no_mangle]
pub extern "C" fn glutSolidSierpinskiSponge(
    levels: GLint,
    offset: *mut GLdouble,
    scale: GLdouble,
) {
    sponge("glutSolidSierpinskiSponge", levels, offset as *const GLdouble, scale, false);
}

#[no_mangle]
pub extern "C" fn glutWireSierpinskiSponge(
    levels: GLint,
    offset: *mut GLdouble,
    scale: GLdouble,
) {
    sponge("glutWireSierpinskiSponge", levels, offset as *const GLdouble, scale, true);
}

/// Draws a teaset object of `size`.
fn teaset(name: &str, set: Teaset, size: GLdouble, wire: bool) {
    draw_shape(name, || Some(teaset_mesh_for_call(set, wire, size)));
}

#[no_mangle]
pub extern "C" fn glutSolidTeapot(size: GLdouble) {
    teaset("glutSolidTeapot", Teaset::Teapot, size, false);
}

#[no_mangle]
pub extern "C" fn glutWireTeapot(size: GLdouble) {
    teaset("glutWireTeapot", Teaset::Teapot, size, true);
}

#[no_mangle]
pub extern "C" fn glutSolidTeacup(size: GLdouble) {
    teaset("glutSolidTeacup", Teaset::Teacup, size, false);
}

#[no_mangle]
pub extern "C" fn glutWireTeacup(size: GLdouble) {
    teaset("glutWireTeacup", Teaset::Teacup, size, true);
}

#[no_mangle]
pub extern "C" fn glutSolidTeaspoon(size: GLdouble) {
    teaset("glutSolidTeaspoon", Teaset::Teaspoon, size, false);
}

#[no_mangle]
pub extern "C" fn glutWireTeaspoon(size: GLdouble) {
    teaset("glutWireTeaspoon", Teaset::Teaspoon, size, true);
}
