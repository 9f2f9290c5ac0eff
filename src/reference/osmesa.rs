//! Mesa's libOSMesa, found by path and used through its own handle only (see
//! [`crate::dynlib`]): glint exports the OSMesa API too, and a comparison must never reach it.

use crate::dynlib::{self, Library};
use crate::gl::types::*;
use std::ffi::c_void;
use std::sync::OnceLock;

/// `OSMESA_RGBA` from GL/osmesa.h (it is GL_RGBA).
pub const OSMESA_RGBA: GLenum = 0x1908;

/// An OSMesa context of Mesa's.
pub type MesaContext = *mut c_void;
type CreateContextExt = unsafe extern "C" fn(GLenum, GLint, GLint, GLint, MesaContext) -> MesaContext;
type MakeCurrent = unsafe extern "C" fn(MesaContext, *mut c_void, GLenum, GLsizei, GLsizei) -> GLboolean;
type GetCurrentContext = unsafe extern "C" fn() -> MesaContext;
type DestroyContext = unsafe extern "C" fn(MesaContext);

/// Mesa's OSMesa entry points, resolved in its library's handle.
pub struct MesaOsmesa {
    library: Library,
    create_context_ext: CreateContextExt,
    make_current: MakeCurrent,
    get_current_context: GetCurrentContext,
    destroy_context: DestroyContext,
}

impl MesaOsmesa {
    fn resolve(library: Library) -> Result<MesaOsmesa, String> {
        // SAFETY: each type is the function's C signature in GL/osmesa.h.
        unsafe {
            Ok(MesaOsmesa {
                create_context_ext: library.function(c"OSMesaCreateContextExt")?,
                make_current: library.function(c"OSMesaMakeCurrent")?,
                get_current_context: library.function(c"OSMesaGetCurrentContext")?,
                destroy_context: library.function(c"OSMesaDestroyContext")?,
                library,
            })
        }
    }

    /// The library, to look GL entry points up in.
    pub fn library(&self) -> &Library {
        &self.library
    }

    /// OSMesaCreateContextExt; no sharing.
    pub fn create_context(&self, format: GLenum, depth: GLint, stencil: GLint, accum: GLint) -> Result<MesaContext, String> {
        // SAFETY: a plain C call; a null share list means no sharing.
        let context = unsafe { (self.create_context_ext)(format, depth, stencil, accum, std::ptr::null_mut()) };
        if context.is_null() {
            return Err(format!("OSMesaCreateContextExt failed (format {format:#x}, depth {depth}, stencil {stencil}, accum {accum})"));
        }
        Ok(context)
    }

    /// OSMesaMakeCurrent with an RGBA8 buffer of `width` x `height`.
    ///
    /// # Safety
    /// `buffer` holds `width * height * 4` bytes and outlives the binding.
    pub unsafe fn make_current(&self, context: MesaContext, buffer: *mut u8, width: GLsizei, height: GLsizei) -> Result<(), String> {
        // SAFETY: the caller's contract.
        let ok = unsafe { (self.make_current)(context, buffer.cast(), crate::gl::enums::GL_UNSIGNED_BYTE, width, height) };
        if ok == 0 {
            return Err(format!("OSMesaMakeCurrent failed for {width}x{height}"));
        }
        Ok(())
    }

    pub fn current_context(&self) -> MesaContext {
        // SAFETY: a plain C call.
        unsafe { (self.get_current_context)() }
    }

    /// Leaves no OSMesa context current on this thread.
    pub fn release(&self) {
        // SAFETY: all nulls release, as GL/osmesa.h says.
        unsafe { (self.make_current)(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0) };
    }

    /// Releases `context` if it is current on this thread, then destroys it.
    ///
    /// # Safety
    /// `context` came from [`MesaOsmesa::create_context`] and is not used afterwards.
    pub unsafe fn destroy(&self, context: MesaContext) {
        // SAFETY: unbinding (all nulls) before destroying, so Mesa never sees a freed buffer.
        unsafe {
            if self.current_context() == context {
                self.release();
            }
            (self.destroy_context)(context);
        }
    }
}

/// Mesa's libOSMesa as the program's GL: preloaded by path ([`super::preload`]), so every gl*
/// call of the process reaches it; its OSMesa calls are looked up in its own handle.
pub fn preloaded() -> Result<&'static MesaOsmesa, String> {
    static PRELOADED: OnceLock<Result<MesaOsmesa, String>> = OnceLock::new();
    PRELOADED
        .get_or_init(|| {
            let path = dynlib::mesa_osmesa_path()?;
            let library = Library::already_loaded(&path).ok_or_else(|| {
                format!(
                    "GLINT_BACKEND=osmesa, but {} is not loaded: the program must be linked against glint's libGL (glint run does this)",
                    path.display()
                )
            })?;
            MesaOsmesa::resolve(library)
        })
        .as_ref()
        .map_err(Clone::clone)
}

/// A private copy of Mesa's libOSMesa, whose gl* symbols stay out of the global scope (tests,
/// and tools that render with Mesa next to glint); look them up in [`MesaOsmesa::library`].
pub fn private() -> Result<&'static MesaOsmesa, String> {
    static PRIVATE: OnceLock<Result<MesaOsmesa, String>> = OnceLock::new();
    PRIVATE
        .get_or_init(|| MesaOsmesa::resolve(Library::open_private(&dynlib::mesa_osmesa_path()?)?))
        .as_ref()
        .map_err(Clone::clone)
}
