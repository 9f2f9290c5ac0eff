//! Client-side vertex arrays: the gl*Pointer calls, glArrayElement, glDrawArrays,
//! glDrawElements and glInterleavedArrays.
//!
//! An array draw builds the same [`ObjectVertex`] batch that glBegin/glVertex/glEnd would, so the
//! two paths draw identical pixels. As in Mesa, glDrawArrays and glDrawElements leave the current
//! colour, normal and texture coordinates alone (GL calls them indeterminate afterwards), while
//! glArrayElement behaves like the glColor/glNormal/glTexCoord/glVertex calls it stands for.
//!
//! An array set while a buffer object is bound to GL_ARRAY_BUFFER reads that buffer, its
//! pointer an offset into it (GL 1.5); so do glDrawElements' indices with one bound to
//! GL_ELEMENT_ARRAY_BUFFER. Each draw finds where its arrays' data starts once ([`DrawSources`]),
//! and refuses to read past the end of a buffer.

use super::command::Command;
use super::Context;
use crate::gl::enums::*;
use crate::gl::convert::{byte_to_float, int_to_float, short_to_float, ubyte_to_float, uint_to_float, ushort_to_float};
use crate::gl::types::{GLenum, GLuint};
use crate::context::get::Values;
use crate::vertex::assemble::Mode;
use crate::vertex::{MoreAttribs, ObjectVertex};
use super::texture::MAX_TEXTURE_UNITS;
use glam::Vec4;
use std::ffi::c_void;

/// Where an array's data lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArraySource {
    /// Client memory: the pointer is an address.
    Client,
    /// A buffer object (bound to GL_ARRAY_BUFFER when the pointer was set): the pointer is an
    /// offset into it.
    Buffer(GLuint),
    /// A buffer since deleted. GL unbinds it, which would leave the offset to be read as an
    /// address; glint ignores the array instead.
    DeletedBuffer,
}

/// What one gl*Pointer call recorded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrayPointer {
    pub size: i32,
    pub ty: GLenum,
    /// The stride the program gave (0: tightly packed).
    pub stride: i32,
    pub pointer: usize,
    pub source: ArraySource,
}

impl ArrayPointer {
    const fn new(size: i32, ty: GLenum) -> ArrayPointer {
        ArrayPointer { size, ty, stride: 0, pointer: 0, source: ArraySource::Client }
    }

    /// The buffer name glGet answers for the array (0: none).
    fn buffer_binding(&self) -> GLuint {
        match self.source {
            ArraySource::Buffer(name) => name,
            _ => 0,
        }
    }

    /// How many elements a data store of `len` bytes holds from the array's offset.
    fn elements_in(&self, len: usize) -> usize {
        let element = self.size.clamp(0, 4) as usize * type_size(self.ty);
        match len.checked_sub(self.pointer).and_then(|room| room.checked_sub(element)) {
            Some(after_first) => after_first / self.step().max(1) + 1,
            None => 0,
        }
    }

    /// The distance between consecutive elements in bytes.
    fn step(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.size as usize * type_size(self.ty)
        }
    }

    /// Reads element `index` as up to four floats, each converted by `convert`; unread slots keep
    /// `default`.
    ///
    /// # Safety
    /// The program promised, by enabling the array, that element `index` is readable.
    unsafe fn fetch(&self, index: usize, default: Vec4, convert: Conversion) -> Vec4 {
        let mut out = default.to_array();
        let base = (self.pointer as *const u8).add(index * self.step());
        let n = (self.size.clamp(0, 4)) as usize;
        for (k, slot) in out.iter_mut().enumerate().take(n) {
            *slot = read_component(base, k, self.ty, convert);
        }
        Vec4::from_array(out)
    }
}

/// How an array component becomes a float.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Conversion {
    /// Positions and texture coordinates: the value itself.
    ByValue,
    /// Colours and normals drawn by glDrawArrays/glDrawElements: integers map onto [0, 1]
    /// (unsigned) or [-1, 1] (signed), signed ones as x / (2^(b-1) - 1), gallium's SNORM vertex
    /// fetch, which is what softpipe draws.
    Normalized,
    /// Colours and normals of glArrayElement, which Mesa turns into glColor3bv-style calls:
    /// signed integers as GL 1.x's (2x + 1) / (2^b - 1), like immediate mode (measured with
    /// c_tests/array_draw.c, where the two differ by one step for GL_BYTE colours).
    Immediate,
}

unsafe fn read_component(base: *const u8, k: usize, ty: GLenum, convert: Conversion) -> f32 {
    let norm = convert != Conversion::ByValue;
    let immediate = convert == Conversion::Immediate;
    let snorm = |v: f64, max: f64| ((v / max) as f32).max(-1.0);
    match ty {
        GL_BYTE => {
            let v = *(base.add(k) as *const i8);
            if immediate { byte_to_float(v) } else if norm { snorm(v as f64, 127.0) } else { v as f32 }
        }
        GL_UNSIGNED_BYTE => {
            let v = *base.add(k);
            if norm { ubyte_to_float(v) } else { v as f32 }
        }
        GL_SHORT => {
            let v = (base as *const i16).add(k).read_unaligned();
            if immediate { short_to_float(v) } else if norm { snorm(v as f64, 32767.0) } else { v as f32 }
        }
        GL_UNSIGNED_SHORT => {
            let v = (base as *const u16).add(k).read_unaligned();
            if norm { ushort_to_float(v) } else { v as f32 }
        }
        GL_INT => {
            let v = (base as *const i32).add(k).read_unaligned();
            if immediate { int_to_float(v) } else if norm { snorm(v as f64, 2_147_483_647.0) } else { v as f32 }
        }
        GL_UNSIGNED_INT => {
            let v = (base as *const u32).add(k).read_unaligned();
            if norm { uint_to_float(v) } else { v as f32 }
        }
        GL_DOUBLE => (base as *const f64).add(k).read_unaligned() as f32,
        _ => (base as *const f32).add(k).read_unaligned(),
    }
}

/// GL_MAX_ELEMENTS_VERTICES and GL_MAX_ELEMENTS_INDICES: only a hint of what draws fastest
/// with glDrawRangeElements; glint answers Mesa's figure, as programs size their batches by it.
const MAX_ELEMENTS: i32 = 3000;

/// The size in bytes of one component of a GL type (validated on entry).
pub fn type_size(ty: GLenum) -> usize {
    match ty {
        GL_BYTE | GL_UNSIGNED_BYTE => 1,
        GL_SHORT | GL_UNSIGNED_SHORT => 2,
        GL_DOUBLE => 8,
        _ => 4,
    }
}

/// The arrays of GL 1.1 with their initial values (GL table 6.6).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VertexArrays {
    pub vertex: ArrayPointer,
    pub normal: ArrayPointer,
    pub color: ArrayPointer,
    pub index: ArrayPointer,
    /// Each texture unit's coordinates.
    pub texcoords: [ArrayPointer; MAX_TEXTURE_UNITS],
    pub edge_flag: ArrayPointer,
    /// glClientActiveTexture's unit: the one glTexCoordPointer, GL_TEXTURE_COORD_ARRAY and
    /// their queries act on.
    pub client_active: usize,
    /// GL 1.4's glSecondaryColorPointer and glFogCoordPointer.
    pub secondary_color: ArrayPointer,
    pub fog_coord: ArrayPointer,
    /// glLockArraysEXT's range (count 0: unlocked). glint reads the arrays at every draw, so
    /// the promise that they stay unchanged needs nothing of it; the range only answers glGet.
    /// It is client vertex-array state, saved and restored with the arrays, as Mesa does.
    pub locked: LockedRange,
    /// The buffers bound to GL_ARRAY_BUFFER and GL_ELEMENT_ARRAY_BUFFER (0: none), which
    /// glPushClientAttrib saves with the arrays, as GL 1.5 says.
    pub array_buffer: GLuint,
    pub element_buffer: GLuint,
}

/// GL_EXT_compiled_vertex_array's locked elements: `first` and `count` as glLockArraysEXT
/// gave them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LockedRange {
    pub first: i32,
    pub count: i32,
}

impl Default for VertexArrays {
    fn default() -> Self {
        VertexArrays {
            vertex: ArrayPointer::new(4, GL_FLOAT),
            normal: ArrayPointer::new(3, GL_FLOAT),
            color: ArrayPointer::new(4, GL_FLOAT),
            index: ArrayPointer::new(1, GL_FLOAT),
            texcoords: [ArrayPointer::new(4, GL_FLOAT); MAX_TEXTURE_UNITS],
            edge_flag: ArrayPointer::new(1, GL_UNSIGNED_BYTE),
            client_active: 0,
            secondary_color: ArrayPointer::new(3, GL_FLOAT),
            fog_coord: ArrayPointer::new(1, GL_FLOAT),
            locked: LockedRange::default(),
            array_buffer: 0,
            element_buffer: 0,
        }
    }
}

impl VertexArrays {
    fn all_mut(&mut self) -> impl Iterator<Item = &mut ArrayPointer> {
        [&mut self.vertex, &mut self.normal, &mut self.color, &mut self.index, &mut self.edge_flag, &mut self.secondary_color, &mut self.fog_coord]
            .into_iter()
            .chain(&mut self.texcoords)
    }

    /// The client-active unit's texture-coordinate array.
    pub fn texcoord(&self) -> &ArrayPointer {
        &self.texcoords[self.client_active]
    }

    /// Unbinds the deleted buffer `name` from the targets and the arrays.
    pub fn forget_buffer(&mut self, name: GLuint) {
        for binding in [&mut self.array_buffer, &mut self.element_buffer] {
            if *binding == name {
                *binding = 0;
            }
        }
        for array in self.all_mut() {
            if array.source == ArraySource::Buffer(name) {
                array.source = ArraySource::DeletedBuffer;
            }
        }
    }
}

/// An enabled array of one draw, its pointer made an address, with how many elements it has
/// (as many as asked for in client memory, which GL cannot know).
#[derive(Clone, Copy)]
struct Source {
    array: ArrayPointer,
    elements: usize,
}

/// The arrays one draw reads (None: disabled, or with nothing to read).
#[derive(Clone, Copy)]
pub struct DrawSources {
    vertex: Option<Source>,
    normal: Option<Source>,
    color: Option<Source>,
    texcoords: [Option<Source>; MAX_TEXTURE_UNITS],
    edge_flag: Option<Source>,
    secondary_color: Option<Source>,
    fog_coord: Option<Source>,
    /// Whether an array feeds [`MoreAttribs`] (a unit but the first's, the secondary colour's or
    /// the fog coordinate's).
    more: bool,
}

impl DrawSources {
    /// How many elements every enabled array has.
    fn elements(&self) -> usize {
        [self.vertex, self.normal, self.color, self.edge_flag, self.secondary_color, self.fog_coord]
            .iter()
            .chain(&self.texcoords)
            .flatten()
            .map(|s| s.elements)
            .min()
            .unwrap_or(usize::MAX)
    }

    /// Whether every enabled array has element `index`; says once when one has not.
    fn has(&self, index: usize) -> bool {
        index < self.elements() || overrun()
    }
}

/// Says once that a draw was refused for reading past the end of a buffer: false.
fn overrun() -> bool {
    crate::gl::report_once("a draw reads past the end of a buffer object: it is not drawn");
    false
}

/// Which array a gl*Pointer call sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrayKind {
    Vertex,
    Normal,
    Color,
    Index,
    TexCoord,
    EdgeFlag,
    SecondaryColor,
    FogCoord,
}

impl ArrayKind {
    /// Whether `size` components of `ty` are allowed for this array (GL 1.1 section 2.8).
    fn accepts(self, size: i32, ty: GLenum) -> Result<(), GLenum> {
        let (sizes, types): (&[i32], &[GLenum]) = match self {
            ArrayKind::Vertex => (&[2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            ArrayKind::Normal => (&[3], &[GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            ArrayKind::Color => (
                &[3, 4],
                &[GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE],
            ),
            ArrayKind::Index => (&[1], &[GL_UNSIGNED_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            ArrayKind::TexCoord => (&[1, 2, 3, 4], &[GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE]),
            ArrayKind::EdgeFlag => (&[1], &[GL_UNSIGNED_BYTE]),
            ArrayKind::SecondaryColor => (
                &[3],
                &[GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE],
            ),
            ArrayKind::FogCoord => (&[1], &[GL_FLOAT, GL_DOUBLE]),
        };
        // The type first, as Mesa checks them.
        if !types.contains(&ty) {
            return Err(GL_INVALID_ENUM);
        }
        if !sizes.contains(&size) {
            return Err(GL_INVALID_VALUE);
        }
        Ok(())
    }
}

/// One of the 14 layouts of glInterleavedArrays: component counts (0: absent) and whether the
/// colour is four unsigned bytes.
struct InterleavedLayout {
    texcoords: i32,
    colors: i32,
    ubyte_color: bool,
    normal: bool,
    vertices: i32,
}

fn interleaved_layout(format: GLenum) -> Option<InterleavedLayout> {
    let l = |texcoords, colors, ubyte_color, normal, vertices| InterleavedLayout { texcoords, colors, ubyte_color, normal, vertices };
    Some(match format {
        GL_V2F => l(0, 0, false, false, 2),
        GL_V3F => l(0, 0, false, false, 3),
        GL_C4UB_V2F => l(0, 4, true, false, 2),
        GL_C4UB_V3F => l(0, 4, true, false, 3),
        GL_C3F_V3F => l(0, 3, false, false, 3),
        GL_N3F_V3F => l(0, 0, false, true, 3),
        GL_C4F_N3F_V3F => l(0, 4, false, true, 3),
        GL_T2F_V3F => l(2, 0, false, false, 3),
        GL_T4F_V4F => l(4, 0, false, false, 4),
        GL_T2F_C4UB_V3F => l(2, 4, true, false, 3),
        GL_T2F_C3F_V3F => l(2, 3, false, false, 3),
        GL_T2F_N3F_V3F => l(2, 0, false, true, 3),
        GL_T2F_C4F_N3F_V3F => l(2, 4, false, true, 3),
        GL_T4F_C4F_N3F_V4F => l(4, 4, false, true, 4),
        _ => return None,
    })
}

impl Context {
    /// glVertexPointer, glNormalPointer, ...: records where an array lives.
    pub fn array_pointer(&mut self, kind: ArrayKind, size: i32, ty: GLenum, stride: i32, pointer: *const c_void) {
        if self.refuse_inside_begin_end() {
            return;
        }
        // A negative stride before the type and size, as in Mesa.
        if stride < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        if let Err(error) = kind.accepts(size, ty) {
            return self.record_error(error);
        }
        let source = match self.arrays.array_buffer {
            0 => ArraySource::Client,
            name => ArraySource::Buffer(name),
        };
        let slot = match kind {
            ArrayKind::Vertex => &mut self.arrays.vertex,
            ArrayKind::Normal => &mut self.arrays.normal,
            ArrayKind::Color => &mut self.arrays.color,
            ArrayKind::Index => &mut self.arrays.index,
            ArrayKind::TexCoord => &mut self.arrays.texcoords[self.arrays.client_active],
            ArrayKind::EdgeFlag => &mut self.arrays.edge_flag,
            ArrayKind::SecondaryColor => &mut self.arrays.secondary_color,
            ArrayKind::FogCoord => &mut self.arrays.fog_coord,
        };
        *slot = ArrayPointer { size, ty, stride, pointer: pointer as usize, source };
    }

    /// glLockArraysEXT. The errors are those Mesa's softpipe gives (the extension's text lists
    /// none): a negative first or a count of 0 or less, and locking again before unlocking.
    pub fn lock_arrays(&mut self, first: i32, count: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if first < 0 || count <= 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        if self.arrays.locked.count != 0 {
            return self.record_error(GL_INVALID_OPERATION);
        }
        self.arrays.locked = LockedRange { first, count };
    }

    /// glUnlockArraysEXT: GL_INVALID_OPERATION when nothing is locked, as in Mesa.
    pub fn unlock_arrays(&mut self) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if self.arrays.locked.count == 0 {
            return self.record_error(GL_INVALID_OPERATION);
        }
        self.arrays.locked = LockedRange::default();
    }

    /// glInterleavedArrays: sets and enables the arrays of one of GL's packed layouts.
    pub fn interleaved_arrays(&mut self, format: GLenum, stride: i32, pointer: *const c_void) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(layout) = interleaved_layout(format) else { return self.record_error(GL_INVALID_ENUM) };
        if stride < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        let float = std::mem::size_of::<f32>() as i32;
        let color_bytes = if layout.ubyte_color { 4 } else { layout.colors * float };
        let normal_bytes = if layout.normal { 3 * float } else { 0 };
        let texcoord_bytes = layout.texcoords * float;
        let packed = texcoord_bytes + color_bytes + normal_bytes + layout.vertices * float;
        let stride = if stride == 0 { packed } else { stride };
        let base = pointer as usize;
        let at = |offset: i32| (base + offset as usize) as *const c_void;
        let unit = self.arrays.client_active;
        for array in [GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY] {
            self.client_arrays.set(array, false, unit);
        }
        self.client_arrays.set(GL_TEXTURE_COORD_ARRAY, layout.texcoords > 0, unit);
        if layout.texcoords > 0 {
            self.array_pointer(ArrayKind::TexCoord, layout.texcoords, GL_FLOAT, stride, at(0));
        }
        self.client_arrays.set(GL_COLOR_ARRAY, layout.colors > 0, unit);
        if layout.colors > 0 {
            let ty = if layout.ubyte_color { GL_UNSIGNED_BYTE } else { GL_FLOAT };
            self.array_pointer(ArrayKind::Color, layout.colors, ty, stride, at(texcoord_bytes));
        }
        self.client_arrays.set(GL_NORMAL_ARRAY, layout.normal, unit);
        if layout.normal {
            self.array_pointer(ArrayKind::Normal, 3, GL_FLOAT, stride, at(texcoord_bytes + color_bytes));
        }
        self.client_arrays.set(GL_VERTEX_ARRAY, true, unit);
        self.array_pointer(ArrayKind::Vertex, layout.vertices, GL_FLOAT, stride, at(texcoord_bytes + color_bytes + normal_bytes));
    }

    /// Where `array` is read from when drawing, if it is: enabled, and pointing somewhere.
    /// A NULL client pointer can only be a mistake; GL leaves the draw undefined (Mesa
    /// crashes), glint ignores the array and says so once. So it does for an array whose
    /// buffer was deleted.
    fn source(&self, array: GLenum, unit: usize, pointer: &ArrayPointer) -> Option<Source> {
        if !self.client_arrays.get(array, unit).unwrap_or(false) {
            return None;
        }
        let (base, elements) = match pointer.source {
            ArraySource::Client if pointer.pointer == 0 => {
                crate::gl::report_once("an enabled client array has a NULL pointer: it is ignored");
                return None;
            }
            ArraySource::Client => (0, usize::MAX),
            ArraySource::Buffer(name) => match self.buffers.object(name) {
                Some(buffer) => (buffer.bytes().as_ptr() as usize, pointer.elements_in(buffer.bytes().len())),
                None => return self.deleted_buffer_array(),
            },
            ArraySource::DeletedBuffer => return self.deleted_buffer_array(),
        };
        let array = ArrayPointer { pointer: base.wrapping_add(pointer.pointer), ..*pointer };
        Some(Source { array, elements })
    }

    fn deleted_buffer_array(&self) -> Option<Source> {
        crate::gl::report_once("an enabled array's buffer object was deleted: the array is ignored");
        None
    }

    /// The arrays a draw starting now reads.
    fn draw_sources(&self) -> DrawSources {
        let a = &self.arrays;
        let texcoords: [Option<Source>; MAX_TEXTURE_UNITS] = std::array::from_fn(|unit| self.source(GL_TEXTURE_COORD_ARRAY, unit, &a.texcoords[unit]));
        let secondary_color = self.source(GL_SECONDARY_COLOR_ARRAY, 0, &a.secondary_color);
        let fog_coord = self.source(GL_FOG_COORDINATE_ARRAY, 0, &a.fog_coord);
        DrawSources {
            vertex: self.source(GL_VERTEX_ARRAY, 0, &a.vertex),
            normal: self.source(GL_NORMAL_ARRAY, 0, &a.normal),
            color: self.source(GL_COLOR_ARRAY, 0, &a.color),
            texcoords,
            edge_flag: self.source(GL_EDGE_FLAG_ARRAY, 0, &a.edge_flag),
            secondary_color,
            fog_coord,
            more: texcoords[1..].iter().any(Option::is_some) || secondary_color.is_some() || fog_coord.is_some(),
        }
    }

    /// The vertex element `index` of the enabled arrays makes, with the current values standing
    /// in for disabled arrays; colours and normals converted by `normalized`.
    ///
    /// # Safety
    /// Every array of `sources` must have element `index`.
    unsafe fn array_vertex(&self, sources: &DrawSources, index: usize, normalized: Conversion) -> ObjectVertex {
        let current = &self.current;
        let fetch = |source: Option<Source>, default: Vec4, convert| source.map(|s| s.array.fetch(index, default, convert));
        let normal = fetch(sources.normal, current.normal.extend(0.0), normalized).map_or(current.normal, Vec4::truncate);
        let color = fetch(sources.color, Vec4::ONE, normalized).unwrap_or(current.color);
        let texcoord = fetch(sources.texcoords[0], Vec4::W, Conversion::ByValue).unwrap_or(current.texcoords[0]);
        let edge_flag = fetch(sources.edge_flag, Vec4::ZERO, Conversion::ByValue).map_or(current.edge_flag, |f| f.x != 0.0);
        // Without a vertex array no vertex is emitted (glArrayElement sets attributes only).
        let position = fetch(sources.vertex, Vec4::W, Conversion::ByValue).unwrap_or(Vec4::W);
        ObjectVertex { position, normal, color, texcoord, edge_flag }
    }

    /// The [`MoreAttribs`] of element `index`: each from its array, or the current value
    /// where it has none.
    ///
    /// # Safety
    /// Every array of `sources` must have element `index`.
    unsafe fn array_more(&self, sources: &DrawSources, index: usize, normalized: Conversion) -> MoreAttribs {
        let current = &self.current;
        let fetch = |source: Option<Source>, default: Vec4, convert| source.map(|s| s.array.fetch(index, default, convert));
        MoreAttribs {
            texcoords: std::array::from_fn(|i| fetch(sources.texcoords[i + 1], Vec4::W, Conversion::ByValue).unwrap_or(current.texcoords[i + 1])),
            secondary: fetch(sources.secondary_color, Vec4::ONE, normalized).map_or(current.secondary, |c| c.truncate().to_array()),
            fog_coord: fetch(sources.fog_coord, Vec4::ZERO, Conversion::ByValue).map_or(current.fog_coord, |f| f.x),
        }
    }

    /// glClientActiveTexture: GL_INVALID_ENUM beyond the units that have coordinates.
    pub fn client_active_texture(&mut self, texture: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        match super::texture::units::unit_of(texture) {
            Some(unit) => self.arrays.client_active = unit,
            None => self.record_error(GL_INVALID_ENUM),
        }
    }

    /// glArrayElement: the attribute calls for element `index`, then glVertex if the vertex array
    /// is on. Like those calls, it updates the current values, and a display list records it as
    /// those calls with the values read now.
    ///
    /// # Safety
    /// Every enabled array must have element `index`.
    pub unsafe fn array_element(&mut self, index: i32) {
        if index < 0 {
            return self.submit(Command::Error { error: GL_INVALID_VALUE });
        }
        let sources = self.draw_sources();
        if sources.has(index as usize) {
            self.submit_element(&sources, index as usize);
        }
    }

    /// Submits the calls element `index` of the enabled arrays stands for.
    unsafe fn submit_element(&mut self, sources: &DrawSources, index: usize) {
        let v = self.array_vertex(sources, index, Conversion::Immediate);
        if sources.normal.is_some() {
            self.submit(Command::Normal { normal: v.normal });
        }
        if sources.color.is_some() {
            self.submit(Command::Color { rgba: v.color });
        }
        if sources.texcoords[0].is_some() {
            self.submit(Command::TexCoord { coords: v.texcoord });
        }
        if sources.more {
            self.submit_more(sources, &self.array_more(sources, index, Conversion::Immediate));
        }
        if sources.edge_flag.is_some() {
            self.submit(Command::EdgeFlag { flag: v.edge_flag });
        }
        if sources.vertex.is_some() {
            self.submit(Command::Vertex { position: v.position });
        }
    }

    /// Submits the calls the [`MoreAttribs`] arrays of an element stand for.
    fn submit_more(&mut self, sources: &DrawSources, more: &MoreAttribs) {
        for (unit, &coords) in (1..).zip(&more.texcoords) {
            if sources.texcoords[unit].is_some() {
                self.submit(Command::MultiTexCoord { target: GL_TEXTURE0 + unit as GLenum, coords });
            }
        }
        if sources.secondary_color.is_some() {
            let [r, g, b] = more.secondary;
            self.submit(Command::SecondaryColor { rgba: Vec4::new(r, g, b, 1.0) });
        }
        if sources.fog_coord.is_some() {
            self.submit(Command::FogCoord { coord: more.fog_coord });
        }
    }

    /// Validates a draw call's mode and count; None after raising the error (recorded in the list
    /// being compiled, as GL records a compiled call's errors).
    fn array_draw_mode(&mut self, mode: GLenum, count: i32) -> Option<Mode> {
        let Some(prim) = Mode::from_gl(mode) else {
            self.submit(Command::Error { error: GL_INVALID_ENUM });
            return None;
        };
        if count < 0 {
            self.submit(Command::Error { error: GL_INVALID_VALUE });
            return None;
        }
        if self.refuse_inside_begin_end() {
            return None;
        }
        Some(prim)
    }

    /// Draws the elements `indices` yields as one batch of `mode` (`prim` is the same mode).
    /// While a list is compiled the draw is recorded, as GL says, as glBegin, each element's
    /// glArrayElement calls with the array data read now, and glEnd; so playing the list back
    /// draws the compile-time data and leaves the current values where the last element put them
    /// (as Mesa's playback does).
    unsafe fn draw_array_elements(&mut self, mode: GLenum, prim: Mode, sources: &DrawSources, indices: impl Iterator<Item = usize>) {
        if sources.vertex.is_none() {
            return;
        }
        if self.lists.is_compiling() {
            self.submit(Command::Begin { mode });
            indices.for_each(|i| self.submit_element(sources, i));
            return self.submit(Command::End {});
        }
        self.open_batch(prim);
        if sources.more {
            self.start_carrying_more();
        }
        for i in indices {
            let vertex = self.array_vertex(sources, i, Conversion::Normalized);
            let more = if sources.more { Some(self.array_more(sources, i, Conversion::Normalized)) } else { None };
            self.push_vertex(vertex, more);
        }
        self.end();
    }

    /// glDrawArrays.
    ///
    /// # Safety
    /// Every enabled array in client memory must have elements `first .. first + count`.
    pub unsafe fn draw_arrays(&mut self, mode: GLenum, first: i32, count: i32) {
        let Some(prim) = self.array_draw_mode(mode, count) else { return };
        if first < 0 {
            return self.submit(Command::Error { error: GL_INVALID_VALUE });
        }
        let (first, count) = (first as usize, count as usize);
        let sources = self.draw_sources();
        if count > 0 && !sources.has(first + count - 1) {
            return;
        }
        self.draw_array_elements(mode, prim, &sources, first..first + count);
    }

    /// glDrawElements with indices of type `ty`.
    ///
    /// # Safety
    /// `indices` must hold `count` indices (when no buffer is bound to
    /// GL_ELEMENT_ARRAY_BUFFER), each naming an element every enabled array in client memory has.
    pub unsafe fn draw_elements(&mut self, mode: GLenum, count: i32, ty: GLenum, indices: *const c_void) {
        let Some(prim) = self.array_draw_mode(mode, count) else { return };
        let read: unsafe fn(*const c_void, usize) -> usize = match ty {
            GL_UNSIGNED_BYTE => |p, i| *(p as *const u8).add(i) as usize,
            GL_UNSIGNED_SHORT => |p, i| (p as *const u16).add(i).read_unaligned() as usize,
            GL_UNSIGNED_INT => |p, i| (p as *const u32).add(i).read_unaligned() as usize,
            _ => return self.submit(Command::Error { error: GL_INVALID_ENUM }),
        };
        let count = count as usize;
        let Some(indices) = self.element_indices(indices, count * type_size(ty)) else { return };
        let sources = self.draw_sources();
        let elements = sources.elements();
        if elements != usize::MAX && (0..count).any(|i| read(indices, i) >= elements) {
            overrun();
            return;
        }
        self.draw_array_elements(mode, prim, &sources, (0..count).map(|i| read(indices, i)));
    }

    /// Where a draw's `bytes` of indices start: `indices` itself, or with a buffer bound to
    /// GL_ELEMENT_ARRAY_BUFFER that offset into it. None (said once) when they are not there.
    fn element_indices(&self, indices: *const c_void, bytes: usize) -> Option<*const c_void> {
        if self.arrays.element_buffer == 0 {
            return (!indices.is_null()).then_some(indices);
        }
        let offset = indices as usize;
        let store = self.buffers.object(self.arrays.element_buffer).map_or(&[][..], |b| b.bytes());
        if offset.checked_add(bytes).is_none_or(|end| end > store.len()) {
            crate::gl::report_once("glDrawElements reads indices past the end of the element buffer: it is not drawn");
            return None;
        }
        Some(store[offset..].as_ptr() as *const c_void)
    }

    /// glGetPointerv for the array pointers; None for other names.
    pub fn array_pointer_value(&self, pname: GLenum) -> Option<usize> {
        let a = &self.arrays;
        Some(match pname {
            GL_VERTEX_ARRAY_POINTER => a.vertex.pointer,
            GL_NORMAL_ARRAY_POINTER => a.normal.pointer,
            GL_COLOR_ARRAY_POINTER => a.color.pointer,
            GL_INDEX_ARRAY_POINTER => a.index.pointer,
            GL_TEXTURE_COORD_ARRAY_POINTER => a.texcoord().pointer,
            GL_EDGE_FLAG_ARRAY_POINTER => a.edge_flag.pointer,
            GL_SECONDARY_COLOR_ARRAY_POINTER => a.secondary_color.pointer,
            GL_FOG_COORDINATE_ARRAY_POINTER => a.fog_coord.pointer,
            _ => return None,
        })
    }

    /// The glGet values of the arrays' sizes, types and strides.
    pub fn get_arrays(&self, pname: GLenum) -> Option<Values> {
        let a = &self.arrays;
        let int = |v: i32| Some(Values::ints(&[v]));
        match pname {
            GL_VERTEX_ARRAY_SIZE => int(a.vertex.size),
            GL_VERTEX_ARRAY_TYPE => int(a.vertex.ty as i32),
            GL_VERTEX_ARRAY_STRIDE => int(a.vertex.stride),
            GL_NORMAL_ARRAY_TYPE => int(a.normal.ty as i32),
            GL_NORMAL_ARRAY_STRIDE => int(a.normal.stride),
            GL_COLOR_ARRAY_SIZE => int(a.color.size),
            GL_COLOR_ARRAY_TYPE => int(a.color.ty as i32),
            GL_COLOR_ARRAY_STRIDE => int(a.color.stride),
            GL_INDEX_ARRAY_TYPE => int(a.index.ty as i32),
            GL_INDEX_ARRAY_STRIDE => int(a.index.stride),
            GL_TEXTURE_COORD_ARRAY_SIZE => int(a.texcoord().size),
            GL_TEXTURE_COORD_ARRAY_TYPE => int(a.texcoord().ty as i32),
            GL_TEXTURE_COORD_ARRAY_STRIDE => int(a.texcoord().stride),
            GL_CLIENT_ACTIVE_TEXTURE => int((GL_TEXTURE0 as usize + a.client_active) as i32),
            GL_EDGE_FLAG_ARRAY_STRIDE => int(a.edge_flag.stride),
            GL_SECONDARY_COLOR_ARRAY_SIZE => int(a.secondary_color.size),
            GL_SECONDARY_COLOR_ARRAY_TYPE => int(a.secondary_color.ty as i32),
            GL_SECONDARY_COLOR_ARRAY_STRIDE => int(a.secondary_color.stride),
            GL_FOG_COORDINATE_ARRAY_TYPE => int(a.fog_coord.ty as i32),
            GL_FOG_COORDINATE_ARRAY_STRIDE => int(a.fog_coord.stride),
            GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING => int(a.secondary_color.buffer_binding() as i32),
            GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING => int(a.fog_coord.buffer_binding() as i32),
            GL_ARRAY_ELEMENT_LOCK_FIRST_EXT => int(a.locked.first),
            GL_ARRAY_ELEMENT_LOCK_COUNT_EXT => int(a.locked.count),
            GL_ARRAY_BUFFER_BINDING => int(a.array_buffer as i32),
            GL_ELEMENT_ARRAY_BUFFER_BINDING => int(a.element_buffer as i32),
            GL_VERTEX_ARRAY_BUFFER_BINDING => int(a.vertex.buffer_binding() as i32),
            GL_NORMAL_ARRAY_BUFFER_BINDING => int(a.normal.buffer_binding() as i32),
            GL_COLOR_ARRAY_BUFFER_BINDING => int(a.color.buffer_binding() as i32),
            GL_INDEX_ARRAY_BUFFER_BINDING => int(a.index.buffer_binding() as i32),
            GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => int(a.texcoord().buffer_binding() as i32),
            GL_EDGE_FLAG_ARRAY_BUFFER_BINDING => int(a.edge_flag.buffer_binding() as i32),
            GL_MAX_ELEMENTS_VERTICES | GL_MAX_ELEMENTS_INDICES => int(MAX_ELEMENTS),
            _ => None,
        }
    }
}
