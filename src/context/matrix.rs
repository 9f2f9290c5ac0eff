//! The three matrix stacks and the matrix calls that act on the current one (glMatrixMode,
//! glLoadMatrix, glMultMatrix and the calls that multiply by a matrix they build, glPushMatrix,
//! glPopMatrix), with GL's validation.

use super::plans::Derived;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use super::texture::MAX_TEXTURE_UNITS;
use glam::{Mat4, Vec3, Vec4};

/// The deepest each stack may grow: GL asks at least 32 for modelview, 2 for the others; Mesa
/// allows 32 for modelview and projection and 10 for texture.
pub const MODELVIEW_DEPTH: usize = 32;
pub const PROJECTION_DEPTH: usize = 32;
pub const TEXTURE_DEPTH: usize = 10;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixMode {
    Modelview,
    Projection,
    Texture,
}

/// A stack whose last element is the current matrix; never empty.
#[derive(Clone, Debug)]
pub struct MatrixStack {
    stack: Vec<Mat4>,
    max_depth: usize,
}

/// Why a push or pop did nothing.
#[derive(Debug, PartialEq, Eq)]
pub enum StackError {
    Overflow,
    Underflow,
}

impl MatrixStack {
    pub fn new(max_depth: usize) -> Self {
        let mut stack = Vec::with_capacity(max_depth);
        stack.push(Mat4::IDENTITY);
        MatrixStack { stack, max_depth }
    }

    pub fn top(&self) -> &Mat4 {
        // The stack is never empty: pop refuses to remove the last element.
        &self.stack[self.stack.len() - 1]
    }

    pub fn top_mut(&mut self) -> &mut Mat4 {
        let last = self.stack.len() - 1;
        &mut self.stack[last]
    }

    pub fn depth(&self) -> usize {
        self.stack.len()
    }

    pub fn max_depth(&self) -> usize {
        self.max_depth
    }

    pub fn push(&mut self) -> Result<(), StackError> {
        if self.stack.len() >= self.max_depth {
            return Err(StackError::Overflow);
        }
        let top = *self.top();
        self.stack.push(top);
        Ok(())
    }

    pub fn pop(&mut self) -> Result<(), StackError> {
        if self.stack.len() <= 1 {
            return Err(StackError::Underflow);
        }
        self.stack.pop();
        Ok(())
    }
}

/// The stacks (a texture stack for each texture unit) and which one the matrix calls act on.
#[derive(Clone, Debug)]
pub struct Matrices {
    pub mode: MatrixMode,
    pub modelview: MatrixStack,
    pub projection: MatrixStack,
    pub texture: [MatrixStack; MAX_TEXTURE_UNITS],
}

impl Default for Matrices {
    fn default() -> Self {
        Matrices {
            mode: MatrixMode::Modelview,
            modelview: MatrixStack::new(MODELVIEW_DEPTH),
            projection: MatrixStack::new(PROJECTION_DEPTH),
            texture: std::array::from_fn(|_| MatrixStack::new(TEXTURE_DEPTH)),
        }
    }
}

impl Matrices {
    /// The stack the matrix calls act on, GL_TEXTURE's being that of unit `active_texture`.
    pub fn current(&mut self, active_texture: usize) -> &mut MatrixStack {
        match self.mode {
            MatrixMode::Modelview => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.texture[active_texture],
        }
    }

    /// Post-multiplies the current matrix: C = C * m, as every GL matrix call does.
    pub fn multiply(&mut self, m: &Mat4, active_texture: usize) {
        let top = self.current(active_texture).top_mut();
        *top = *top * *m;
    }
}

impl Context {
    pub fn matrix_mode(&mut self, mode: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.matrices.mode = match mode {
            GL_MODELVIEW => MatrixMode::Modelview,
            GL_PROJECTION => MatrixMode::Projection,
            GL_TEXTURE => MatrixMode::Texture,
            _ => return self.record_error(GL_INVALID_ENUM),
        };
    }

    /// Replaces the current matrix.
    pub fn load_matrix(&mut self, m: Mat4) {
        if self.refuse_inside_begin_end() {
            return;
        }
        *self.matrices.current(self.textures.active).top_mut() = m;
        self.invalidate(Derived::VertexStages);
    }

    /// Post-multiplies the current matrix by `m`.
    pub fn mult_matrix(&mut self, m: Mat4) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.matrices.multiply(&m, self.textures.active);
        self.invalidate(Derived::VertexStages);
    }

    pub fn translate(&mut self, v: Vec3) {
        self.mult_matrix(Mat4::from_translation(v));
    }

    pub fn scale(&mut self, v: Vec3) {
        self.mult_matrix(Mat4::from_scale(v));
    }

    pub fn rotate(&mut self, degrees: f32, axis: Vec3) {
        self.mult_matrix(rotation(degrees, axis));
    }

    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if invalid_volume(l, r, b, t, n, f) || n as f32 <= 0.0 || f as f32 <= 0.0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        self.mult_matrix(frustum(l, r, b, t, n, f));
    }

    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if invalid_volume(l, r, b, t, n, f) {
            return self.record_error(GL_INVALID_VALUE);
        }
        self.mult_matrix(ortho(l, r, b, t, n, f));
    }

    pub fn push_matrix(&mut self) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if let Err(StackError::Overflow) = self.matrices.current(self.textures.active).push() {
            self.record_error(GL_STACK_OVERFLOW);
        }
    }

    pub fn pop_matrix(&mut self) {
        if self.refuse_inside_begin_end() {
            return;
        }
        match self.matrices.current(self.textures.active).pop() {
            Err(_) => self.record_error(GL_STACK_UNDERFLOW),
            Ok(()) => self.invalidate(Derived::VertexStages),
        }
    }
}

/// The matrix glRotate builds: a rotation by `degrees` about `axis` (normalised here; a zero
/// axis gives the identity, as Mesa does).
pub fn rotation(degrees: f32, axis: Vec3) -> Mat4 {
    let len = axis.length();
    // Mesa treats an axis shorter than 1e-4 as no rotation at all.
    if !(len > 1.0e-4) || !len.is_finite() {
        return Mat4::IDENTITY;
    }
    let a = axis / len;
    // The angle is converted to radians in double, as C code passing `angle * M_PI / 180.0` to
    // sinf/cosf does.
    let radians = (degrees as f64 * std::f64::consts::PI / 180.0) as f32;
    let (s, c) = (radians.sin(), radians.cos());
    let t = 1.0 - c;
    Mat4::from_cols(
        Vec4::new(a.x * a.x * t + c, a.y * a.x * t + a.z * s, a.z * a.x * t - a.y * s, 0.0),
        Vec4::new(a.x * a.y * t - a.z * s, a.y * a.y * t + c, a.z * a.y * t + a.x * s, 0.0),
        Vec4::new(a.x * a.z * t + a.y * s, a.y * a.z * t - a.x * s, a.z * a.z * t + c, 0.0),
        Vec4::W,
    )
}

/// glFrustum's perspective matrix, computed in f64 like the call's arguments.
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
    let m = [
        [2.0 * n / (r - l), 0.0, 0.0, 0.0],
        [0.0, 2.0 * n / (t - b), 0.0, 0.0],
        [(r + l) / (r - l), (t + b) / (t - b), -(f + n) / (f - n), -1.0],
        [0.0, 0.0, -2.0 * f * n / (f - n), 0.0],
    ];
    mat4_from_f64_cols(&m)
}

/// Whether glFrustum's or glOrtho's volume has no extent in some direction. Mesa takes the
/// bounds to float first (glFrustum's near of 1e-300 is 0 there), and so does this test.
fn invalid_volume(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> bool {
    let [l, r, b, t, n, f] = [l, r, b, t, n, f].map(|v| v as f32);
    l == r || b == t || n == f
}

/// glOrtho's parallel projection.
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Mat4 {
    let m = [
        [2.0 / (r - l), 0.0, 0.0, 0.0],
        [0.0, 2.0 / (t - b), 0.0, 0.0],
        [0.0, 0.0, -2.0 / (f - n), 0.0],
        [-(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1.0],
    ];
    mat4_from_f64_cols(&m)
}

fn mat4_from_f64_cols(m: &[[f64; 4]; 4]) -> Mat4 {
    Mat4::from_cols_array_2d(&m.map(|col| col.map(|v| v as f32)))
}

/// A column-major matrix from C's 16 values.
pub fn from_column_major<T: Copy + Into<f64>>(v: &[T; 16]) -> Mat4 {
    Mat4::from_cols_array(&v.map(|x| x.into() as f32))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn push_pop_limits() {
        let mut s = MatrixStack::new(2);
        assert_eq!(s.pop(), Err(StackError::Underflow));
        assert_eq!(s.push(), Ok(()));
        assert_eq!(s.push(), Err(StackError::Overflow));
        assert_eq!(s.depth(), 2);
    }

    #[test]
    fn rotation_about_z_turns_x_into_y() {
        let v = rotation(90.0, Vec3::Z) * Vec4::X;
        assert!((v - Vec4::Y).length() < 1e-6);
    }
}
