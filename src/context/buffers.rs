//! Buffer objects (GL 1.5, GL_ARB_vertex_buffer_object): glGenBuffers, glBindBuffer,
//! glBufferData and the rest. The arrays read them when drawing (context::arrays); here is their
//! storage, their names and the calls that fill, map and query them. Errors, their order and
//! the names given out are Mesa 22's, measured with c_tests/buffer_errors.c.

use super::get::Values;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::{GLenum, GLintptr, GLsizeiptr, GLuint};
use std::collections::HashMap;
use std::ffi::c_void;

/// A data store: zeroed bytes in memory aligned for any GL type, so that a program may read a
/// mapped pointer as doubles.
struct Store {
    words: Vec<u128>,
    len: usize,
}

impl Store {
    const EMPTY: Store = Store { words: Vec::new(), len: 0 };

    /// `len` zero bytes, or None when the memory cannot be had. The pages come from the
    /// allocator already zeroed, so a large buffer the program never fills costs no time.
    fn zeroed(len: usize) -> Option<Store> {
        let words = len.div_ceil(std::mem::size_of::<u128>());
        if words == 0 {
            return Some(Store::EMPTY);
        }
        let layout = std::alloc::Layout::array::<u128>(words).ok()?;
        // SAFETY: the layout has a non-zero size; the memory is zeroed, which is a valid u128,
        // and allocated by the global allocator with the layout Vec<u128> of capacity `words` uses.
        unsafe {
            let memory = std::alloc::alloc_zeroed(layout) as *mut u128;
            if memory.is_null() {
                return None;
            }
            Some(Store { words: Vec::from_raw_parts(memory, words, words), len })
        }
    }

    fn bytes(&self) -> &[u8] {
        // SAFETY: `words` holds at least `len` initialized bytes.
        unsafe { std::slice::from_raw_parts(self.words.as_ptr() as *const u8, self.len) }
    }

    fn bytes_mut(&mut self) -> &mut [u8] {
        // SAFETY: as in `bytes`, borrowed mutably.
        unsafe { std::slice::from_raw_parts_mut(self.words.as_mut_ptr() as *mut u8, self.len) }
    }
}

/// One buffer object.
pub struct BufferObject {
    store: Store,
    usage: GLenum,
    /// The access of glMapBuffer while the buffer is mapped.
    mapped: Option<GLenum>,
}

impl BufferObject {
    fn new() -> BufferObject {
        BufferObject { store: Store::EMPTY, usage: GL_STATIC_DRAW, mapped: None }
    }

    /// The bytes glBufferSubData and glGetBufferSubData may touch: inside the store, and not
    /// while it is mapped.
    fn sub_data_range(&self, offset: GLintptr, size: GLsizeiptr) -> Result<std::ops::Range<usize>, GLenum> {
        let range = byte_range(offset, size, self.store.len)?;
        match self.mapped {
            Some(_) => Err(GL_INVALID_OPERATION),
            None => Ok(range),
        }
    }

    /// The data store (what the arrays read when drawing).
    pub fn bytes(&self) -> &[u8] {
        self.store.bytes()
    }
}

/// Every buffer name of a context and the objects behind them.
#[derive(Default)]
pub struct BufferObjects {
    /// The names in use: `None` for one glGenBuffers gave that no glBindBuffer has made an
    /// object of yet (glIsBuffer is false for it, as GL says).
    names: HashMap<GLuint, Option<BufferObject>>,
    /// The highest name ever used. Mesa gives out the names above it and never reuses a
    /// deleted one, so glint does too.
    highest: GLuint,
}

impl BufferObjects {
    /// The object named `name`, when it exists.
    pub fn object(&self, name: GLuint) -> Option<&BufferObject> {
        self.names.get(&name).and_then(Option::as_ref)
    }

    fn object_mut(&mut self, name: GLuint) -> Option<&mut BufferObject> {
        self.names.get_mut(&name).and_then(Option::as_mut)
    }
}

fn valid_usage(usage: GLenum) -> bool {
    matches!(
        usage,
        GL_STREAM_DRAW | GL_STREAM_READ | GL_STREAM_COPY | GL_STATIC_DRAW | GL_STATIC_READ | GL_STATIC_COPY | GL_DYNAMIC_DRAW | GL_DYNAMIC_READ | GL_DYNAMIC_COPY
    )
}

/// The byte range `offset .. offset + size` of a store of `len` bytes, or GL_INVALID_VALUE.
fn byte_range(offset: GLintptr, size: GLsizeiptr, len: usize) -> Result<std::ops::Range<usize>, GLenum> {
    let (Ok(start), Ok(size)) = (usize::try_from(offset), usize::try_from(size)) else { return Err(GL_INVALID_VALUE) };
    match start.checked_add(size) {
        Some(end) if end <= len => Ok(start..end),
        _ => Err(GL_INVALID_VALUE),
    }
}

impl Context {
    /// The name bound to `target`, or GL_INVALID_ENUM for a target that is not a buffer's.
    fn buffer_binding(&self, target: GLenum) -> Result<GLuint, GLenum> {
        match target {
            GL_ARRAY_BUFFER => Ok(self.arrays.array_buffer),
            GL_ELEMENT_ARRAY_BUFFER => Ok(self.arrays.element_buffer),
            _ => Err(GL_INVALID_ENUM),
        }
    }

    /// The object bound to `target`: GL_INVALID_ENUM for a bad target, GL_INVALID_OPERATION
    /// when none is bound.
    fn bound_buffer(&mut self, target: GLenum) -> Result<&mut BufferObject, GLenum> {
        let name = self.buffer_binding(target)?;
        self.buffers.object_mut(name).ok_or(GL_INVALID_OPERATION)
    }

    /// Runs `call` on the buffer bound to `target` unless glBegin is open or it is missing,
    /// recording its error; the common shape of the calls below.
    fn with_bound_buffer<R>(&mut self, target: GLenum, call: impl FnOnce(&mut BufferObject) -> Result<R, GLenum>) -> Option<R> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        match self.bound_buffer(target).and_then(call) {
            Ok(value) => Some(value),
            Err(error) => {
                self.record_error(error);
                None
            }
        }
    }

    /// glGenBuffers: `n` names above every name used so far.
    pub fn gen_buffers(&mut self, n: i32) -> Vec<GLuint> {
        if self.refuse_inside_begin_end() {
            return Vec::new();
        }
        let Ok(n) = u32::try_from(n) else {
            self.record_error(GL_INVALID_VALUE);
            return Vec::new();
        };
        if n == 0 {
            return Vec::new();
        }
        let first = self.buffers.highest.wrapping_add(1);
        let Some(last) = first.checked_add(n - 1).filter(|_| first != 0) else {
            self.record_error(GL_OUT_OF_MEMORY);
            return Vec::new();
        };
        let mut names = Vec::new();
        if names.try_reserve_exact(n as usize).is_err() || self.buffers.names.try_reserve(n as usize).is_err() {
            self.record_error(GL_OUT_OF_MEMORY);
            return names;
        }
        names.extend(first..=last);
        self.buffers.names.extend(names.iter().map(|&name| (name, None)));
        self.buffers.highest = last;
        names
    }

    /// glBindBuffer: binding a name makes its object, generated or not.
    pub fn bind_buffer(&mut self, target: GLenum, name: GLuint) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let binding = match target {
            GL_ARRAY_BUFFER => &mut self.arrays.array_buffer,
            GL_ELEMENT_ARRAY_BUFFER => &mut self.arrays.element_buffer,
            _ => return self.record_error(GL_INVALID_ENUM),
        };
        *binding = name;
        if name != 0 {
            self.buffers.names.entry(name).or_insert(None).get_or_insert_with(BufferObject::new);
            self.buffers.highest = self.buffers.highest.max(name);
        }
    }

    /// glDeleteBuffers: a deleted buffer is unmapped and unbound from the targets and arrays
    /// of this context.
    pub fn delete_buffers(&mut self, names: &[GLuint], n: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if n < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        for &name in names.iter().filter(|&&name| name != 0) {
            if self.buffers.names.remove(&name).is_some() {
                self.arrays.forget_buffer(name);
            }
        }
    }

    /// glIsBuffer: a name glBindBuffer has made an object of, not deleted since.
    pub fn is_buffer(&mut self, name: GLuint) -> bool {
        if self.refuse_inside_begin_end() {
            return false;
        }
        self.buffers.object(name).is_some()
    }

    /// glBufferData: a new data store of `size` bytes, copied from `data` unless it is NULL
    /// (zeroes then). A mapped buffer is unmapped first, as in Mesa.
    ///
    /// # Safety
    /// `data`, unless NULL, must hold `size` bytes.
    pub unsafe fn buffer_data(&mut self, target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) {
        self.with_bound_buffer(target, |buffer| {
            let size = usize::try_from(size).map_err(|_| GL_INVALID_VALUE)?;
            if !valid_usage(usage) {
                return Err(GL_INVALID_ENUM);
            }
            let mut store = Store::zeroed(size).ok_or(GL_OUT_OF_MEMORY)?;
            if !data.is_null() {
                store.bytes_mut().copy_from_slice(std::slice::from_raw_parts(data as *const u8, size));
            }
            *buffer = BufferObject { store, usage, mapped: None };
            Ok(())
        });
    }

    /// glBufferSubData: replaces `size` bytes from `offset`.
    ///
    /// # Safety
    /// `data`, unless NULL, must hold `size` bytes.
    pub unsafe fn buffer_sub_data(&mut self, target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) {
        self.with_bound_buffer(target, |buffer| {
            let range = buffer.sub_data_range(offset, size)?;
            if !data.is_null() {
                buffer.store.bytes_mut()[range.clone()].copy_from_slice(std::slice::from_raw_parts(data as *const u8, range.len()));
            }
            Ok(())
        });
    }

    /// glGetBufferSubData: copies `size` bytes from `offset` out.
    ///
    /// # Safety
    /// `out`, unless NULL, must have room for `size` bytes.
    pub unsafe fn get_buffer_sub_data(&mut self, target: GLenum, offset: GLintptr, size: GLsizeiptr, out: *mut c_void) {
        self.with_bound_buffer(target, |buffer| {
            let range = buffer.sub_data_range(offset, size)?;
            if !out.is_null() {
                std::slice::from_raw_parts_mut(out as *mut u8, range.len()).copy_from_slice(&buffer.store.bytes()[range]);
            }
            Ok(())
        });
    }

    /// glMapBuffer: the data store itself, until glUnmapBuffer. Mesa checks the access before
    /// the target, and refuses a buffer already mapped or without data.
    pub fn map_buffer(&mut self, target: GLenum, access: GLenum) -> *mut c_void {
        if !matches!(access, GL_READ_ONLY | GL_WRITE_ONLY | GL_READ_WRITE) {
            if !self.refuse_inside_begin_end() {
                self.record_error(GL_INVALID_ENUM);
            }
            return std::ptr::null_mut();
        }
        let mapped = self.with_bound_buffer(target, |buffer| {
            if buffer.mapped.is_some() || buffer.store.len == 0 {
                return Err(GL_INVALID_OPERATION);
            }
            buffer.mapped = Some(access);
            Ok(buffer.store.words.as_mut_ptr() as *mut c_void)
        });
        mapped.unwrap_or(std::ptr::null_mut())
    }

    /// glUnmapBuffer: GL_TRUE, as glint's stores never lose their contents.
    pub fn unmap_buffer(&mut self, target: GLenum) -> bool {
        let unmapped = self.with_bound_buffer(target, |buffer| buffer.mapped.take().map(|_| true).ok_or(GL_INVALID_OPERATION));
        unmapped.unwrap_or(false)
    }

    /// glGetBufferParameteriv.
    pub fn get_buffer_parameter(&mut self, target: GLenum, pname: GLenum) -> Option<Values> {
        self.with_bound_buffer(target, |buffer| {
            let value = match pname {
                GL_BUFFER_SIZE => i32::try_from(buffer.store.len).unwrap_or(i32::MAX),
                GL_BUFFER_USAGE => buffer.usage as i32,
                // Mesa answers GL_READ_WRITE while the buffer is not mapped.
                GL_BUFFER_ACCESS => buffer.mapped.unwrap_or(GL_READ_WRITE) as i32,
                GL_BUFFER_MAPPED => buffer.mapped.is_some() as i32,
                _ => return Err(GL_INVALID_ENUM),
            };
            Ok(Values::ints(&[value]))
        })
    }

    /// glGetBufferPointerv: where the buffer is mapped, NULL when it is not. Mesa checks the
    /// name before the target.
    pub fn get_buffer_pointer(&mut self, target: GLenum, pname: GLenum) -> Option<*mut c_void> {
        if pname != GL_BUFFER_MAP_POINTER {
            if !self.refuse_inside_begin_end() {
                self.record_error(GL_INVALID_ENUM);
            }
            return None;
        }
        self.with_bound_buffer(target, |buffer| {
            Ok(match buffer.mapped {
                Some(_) => buffer.store.words.as_mut_ptr() as *mut c_void,
                None => std::ptr::null_mut(),
            })
        })
    }
}
