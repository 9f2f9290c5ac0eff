//! The control points of glMap1 and glMap2, copied from the program when the call is made.

use crate::context::eval::{domain_and_order_valid, read_map, target_is_for, ControlPoints, NewMap};
use crate::gl::enums::{GL_INVALID_ENUM, GL_INVALID_VALUE};
use crate::gl::types::*;

/// The map a glMap`axes` call defines from its C array of `T` (null: GL_INVALID_VALUE, raised
/// when the command executes).
pub(super) unsafe fn read_control_points<T: Copy + Into<f64>>(axes: usize, target: GLenum, domain: [f64; 4], stride: [GLint; 2], order: [GLint; 2], points: *const T) -> NewMap {
    let domain = domain.map(|d| d as f32);
    // Mesa's order: the domain, the order and the pointer, then the target.
    if !domain_and_order_valid(axes, domain, order) || points.is_null() {
        return Err(GL_INVALID_VALUE);
    }
    if !target_is_for(axes, target) {
        return Err(GL_INVALID_ENUM);
    }
    // SAFETY: the application promises `order` points `stride` values apart.
    let read = |i: usize| unsafe { points.add(i).read_unaligned() }.into() as f32;
    read_map(target, &ControlPoints { read: &read, stride, order, domain })
}
