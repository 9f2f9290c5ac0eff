//! GLUT's geometric shapes as its entry points call them (glutSolidSphere, glutWireCube...;
//! see glut.api): each builds freeglut's mesh (see [`super::shapes`]) and draws it through the
//! GL the program uses. Sizes arrive as doubles and, as in freeglut, are narrowed to float first.

use super::shapes;
use super::shapes_polyhedra::{self as polyhedra, Polyhedron};
use super::teapot::{teaset_mesh_for_call, Teaset};
use crate::gl::report_once;
use crate::gl::types::*;

pub fn sphere(radius: GLdouble, slices: GLint, stacks: GLint, wire: bool) {
    shapes::draw(shapes::sphere(radius as f32, slices, stacks, wire))
}

pub fn cone(base: GLdouble, height: GLdouble, slices: GLint, stacks: GLint, wire: bool) {
    shapes::draw(shapes::cone(base as f32, height as f32, slices, stacks, wire))
}

pub fn cylinder(radius: GLdouble, height: GLdouble, slices: GLint, stacks: GLint, wire: bool) {
    shapes::draw(shapes::cylinder(radius as f32, height as f32, slices, stacks, wire))
}

pub fn torus(inner_radius: GLdouble, outer_radius: GLdouble, sides: GLint, rings: GLint, wire: bool) {
    shapes::draw(shapes::torus(inner_radius as f32, outer_radius as f32, sides, rings, wire))
}

pub fn cube(size: GLdouble, wire: bool) {
    shapes::draw(Some(polyhedra::CUBE.mesh(Some(size as f32), wire)))
}

/// A unit-size polyhedron.
pub fn polyhedron(shape: &Polyhedron, wire: bool) {
    shapes::draw(Some(shape.mesh(None, wire)))
}

/// The sponge at `offset`, read from the call's `double offset[3]`: None when the program
/// passed NULL, on which freeglut would crash and glint draws nothing.
pub fn sponge(levels: GLint, offset: Option<[GLdouble; 3]>, scale: GLdouble, wire: bool) {
    let Some(offset) = offset else {
        let name = if wire { "glutWireSierpinskiSponge" } else { "glutSolidSierpinskiSponge" };
        return report_once(&format!("{name}: offset is NULL; nothing drawn"));
    };
    shapes::draw(polyhedra::sierpinski_sponge(levels, offset, scale as f32, wire))
}

/// A teaset object of `size`.
pub fn teaset(set: Teaset, size: GLdouble, wire: bool) {
    shapes::draw(Some(teaset_mesh_for_call(set, wire, size)))
}
