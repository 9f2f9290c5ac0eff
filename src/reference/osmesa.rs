//! An OSMesa context as a GLUT backend.

use crate::gl::types::*;
use crate::glut::backend::Backend;
use std::ffi::{c_void, CStr};

/// The library glint loads for the reference backend (Debian: libosmesa6).
pub const OSMESA_SONAME: &CStr = c"libOSMesa.so.8";

/// `OSMESA_RGBA` from GL/osmesa.h (it is GL_RGBA).
const OSMESA_RGBA: GLenum = 0x1908;
/// Buffer depths of every OSMesa context glint creates: the GLUT defaults (24-bit depth, 8-bit
/// stencil) plus a 16-bit accumulation buffer, so programs asking for GLUT_ACCUM work.
const DEPTH_BITS: GLint = 24;
const STENCIL_BITS: GLint = 8;
const ACCUM_BITS: GLint = 16;

type OsmesaContext = *mut c_void;
type CreateContextExt =
    unsafe extern "C" fn(GLenum, GLint, GLint, GLint, OsmesaContext) -> OsmesaContext;
type MakeCurrent =
    unsafe extern "C" fn(OsmesaContext, *mut c_void, GLenum, GLsizei, GLsizei) -> GLboolean;
type DestroyContext = unsafe extern "C" fn(OsmesaContext);

/// Where OSMesa's symbols come from: the process's global scope (libOSMesa preloaded, the
/// normal case) or a private `dlopen` handle (tests, and tools that render next to glint).
pub struct OsmesaLibrary {
    handle: *mut c_void,
}

impl OsmesaLibrary {
    /// OSMesa as already loaded into the global scope (by LD_PRELOAD).
    pub fn global() -> Result<OsmesaLibrary, String> {
        let library = OsmesaLibrary { handle: libc::RTLD_DEFAULT };
        if library.symbol(c"OSMesaCreateContextExt").is_null() {
            return Err("GLINT_BACKEND=osmesa, but libOSMesa is not loaded: the program must be \
                        linked against glint's libGL (glint run does this)"
                .to_string());
        }
        Ok(library)
    }

    /// A private copy of libOSMesa, whose gl* symbols stay out of the global scope; look them
    /// up with [`OsmesaLibrary::symbol`].
    pub fn open_private() -> Result<OsmesaLibrary, String> {
        // SAFETY: dlopen with a valid C string; the handle is never closed, as unloading LLVM
        // is not safe.
        let handle = unsafe { libc::dlopen(OSMESA_SONAME.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            return Err(format!("cannot load {}: {}", OSMESA_SONAME.to_string_lossy(), last_dl_error()));
        }
        Ok(OsmesaLibrary { handle })
    }

    /// The address of `name` in this library (null when missing). Also serves GL entry points,
    /// e.g. for `GlApi::resolve`.
    pub fn symbol(&self, name: &CStr) -> *mut c_void {
        // SAFETY: dlsym with a handle from dlopen (or RTLD_DEFAULT) and a valid C string.
        unsafe { libc::dlsym(self.handle, name.as_ptr()) }
    }

    fn function<T: Copy>(&self, name: &CStr) -> Result<T, String> {
        let address = self.symbol(name);
        if address.is_null() {
            return Err(format!("libOSMesa has no {}", name.to_string_lossy()));
        }
        debug_assert_eq!(std::mem::size_of::<T>(), std::mem::size_of::<*mut c_void>());
        // SAFETY: T is the function pointer type of `name` as declared in GL/osmesa.h.
        Ok(unsafe { std::mem::transmute_copy::<*mut c_void, T>(&address) })
    }
}

fn last_dl_error() -> String {
    // SAFETY: dlerror returns null or a valid C string owned by libc.
    let message = unsafe { libc::dlerror() };
    if message.is_null() {
        "unknown error".to_string()
    } else {
        unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned()
    }
}

/// An OSMesa RGBA8 context rendering into a heap buffer the size of the GLUT window.
pub struct OsmesaBackend {
    library: OsmesaLibrary,
    context: OsmesaContext,
    /// The colour buffer OSMesa draws into; it must outlive every use of the context with it.
    buffer: Vec<u8>,
}

// SAFETY: the OSMesa context and library handle are plain handles; GLUT keeps the backend in a
// mutex and uses it only from the thread running the program's GLUT calls.
unsafe impl Send for OsmesaBackend {}

impl OsmesaBackend {
    /// A backend that creates its context on the first `create_context`.
    pub fn new(library: OsmesaLibrary) -> OsmesaBackend {
        OsmesaBackend { library, context: std::ptr::null_mut(), buffer: Vec::new() }
    }

    /// The library the context comes from (to look GL entry points up in it).
    pub fn library(&self) -> &OsmesaLibrary {
        &self.library
    }

    /// Binds the context to a new buffer of `width` x `height`, then frees the old one.
    fn bind_new_buffer(&mut self, width: u32, height: u32) -> Result<(), String> {
        if width == 0 || height == 0 {
            return Err(format!("OSMesa cannot render into a {width}x{height} window"));
        }
        let (w, h) = (to_glsizei(width)?, to_glsizei(height)?);
        let mut buffer = vec![0u8; width as usize * height as usize * 4];
        let make_current: MakeCurrent = self.library.function(c"OSMesaMakeCurrent")?;
        // SAFETY: the buffer holds width*height RGBA8 pixels and is kept in `self` while bound.
        let ok = unsafe {
            make_current(self.context, buffer.as_mut_ptr().cast(), crate::gl::enums::GL_UNSIGNED_BYTE, w, h)
        };
        if ok == 0 {
            return Err(format!("OSMesaMakeCurrent failed for {width}x{height}"));
        }
        self.buffer = buffer;
        Ok(())
    }
}

fn to_glsizei(size: u32) -> Result<GLsizei, String> {
    GLsizei::try_from(size).map_err(|_| format!("window size {size} is too large"))
}

impl Backend for OsmesaBackend {
    fn create_context(&mut self, width: u32, height: u32) -> Result<(), String> {
        if self.context.is_null() {
            let create: CreateContextExt = self.library.function(c"OSMesaCreateContextExt")?;
            // SAFETY: plain C call; a null share list means no sharing.
            self.context =
                unsafe { create(OSMESA_RGBA, DEPTH_BITS, STENCIL_BITS, ACCUM_BITS, std::ptr::null_mut()) };
            if self.context.is_null() {
                return Err("OSMesaCreateContextExt failed (RGBA8, depth 24, stencil 8, accum 16)".to_string());
            }
        }
        self.bind_new_buffer(width, height)
    }

    fn resize(&mut self, width: u32, height: u32) -> Result<(), String> {
        if self.context.is_null() {
            return self.create_context(width, height);
        }
        self.bind_new_buffer(width, height)
    }

    fn name(&self) -> String {
        format!("osmesa {}", super::osmesa_driver_name())
    }
}

impl Drop for OsmesaBackend {
    fn drop(&mut self) {
        if self.context.is_null() {
            return;
        }
        let release: Result<MakeCurrent, _> = self.library.function(c"OSMesaMakeCurrent");
        let destroy: Result<DestroyContext, _> = self.library.function(c"OSMesaDestroyContext");
        if let (Ok(release), Ok(destroy)) = (release, destroy) {
            // SAFETY: unbinding (all nulls) before destroying, so OSMesa never sees the freed buffer.
            unsafe {
                release(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
                destroy(self.context);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::enums::*;
    use crate::glut::gl_api::GlApi;
    use crate::image::RgbaImage;

    type ClearColor = unsafe extern "C" fn(GLfloat, GLfloat, GLfloat, GLfloat);
    type Clear = unsafe extern "C" fn(GLbitfield);
    type GetString = unsafe extern "C" fn(GLenum) -> *const GLubyte;
    type Color3f = unsafe extern "C" fn(GLfloat, GLfloat, GLfloat);

    fn read_frame(gl: &GlApi, width: u32, height: u32) -> RgbaImage {
        let mut pixels = vec![0u8; width as usize * height as usize * 4];
        unsafe {
            (gl.pixel_storei)(GL_PACK_ALIGNMENT, 1);
            (gl.read_pixels)(0, 0, width as i32, height as i32, GL_RGBA, GL_UNSIGNED_BYTE, pixels.as_mut_ptr().cast());
        }
        RgbaImage::from_bottom_up_rgba(width, height, &pixels).unwrap()
    }

    /// Renders with OSMesa softpipe the way GLUT will: create the context through the Backend
    /// trait, resolve the GLUT GL table from the OSMesa library, draw, read back, resize.
    /// One test, because OSMesa's gallium screen is process-wide.
    #[test]
    fn osmesa_backend_renders_and_resizes() {
        std::env::set_var(super::super::DRIVER_VAR, "softpipe");
        let mut backend = OsmesaBackend::new(OsmesaLibrary::open_private().unwrap());
        assert_eq!(backend.name(), "osmesa softpipe");
        backend.create_context(64, 48).unwrap();

        let library = backend.library();
        let gl = GlApi::resolve(&|name| library.symbol(name)).unwrap();
        let clear_color: ClearColor = library.function(c"glClearColor").unwrap();
        let clear: Clear = library.function(c"glClear").unwrap();
        let get_string: GetString = library.function(c"glGetString").unwrap();
        let color3f: Color3f = library.function(c"glColor3f").unwrap();
        let renderer = unsafe { CStr::from_ptr(get_string(GL_RENDERER).cast()) }.to_string_lossy().into_owned();
        assert!(renderer.contains("softpipe"), "GL_RENDERER is {renderer:?}");

        let mut bits = [0 as GLint; 3];
        unsafe {
            (gl.get_integerv)(GL_DEPTH_BITS, &mut bits[0]);
            (gl.get_integerv)(GL_STENCIL_BITS, &mut bits[1]);
            (gl.get_integerv)(GL_ACCUM_RED_BITS, &mut bits[2]);
        }
        assert_eq!(bits, [24, 8, 16], "depth, stencil, accum red bits");

        // A clear, then a red triangle over the lower-left half of the window.
        unsafe {
            clear_color(0.0, 0.0, 1.0, 1.0);
            clear(GL_COLOR_BUFFER_BIT);
            color3f(1.0, 0.0, 0.0);
            (gl.begin)(GL_TRIANGLES);
            (gl.vertex3f)(-1.0, -1.0, 0.0);
            (gl.vertex3f)(1.0, -1.0, 0.0);
            (gl.vertex3f)(-1.0, 1.0, 0.0);
            (gl.end)();
            (gl.finish)();
        }
        let frame = read_frame(&gl, 64, 48);
        assert_eq!(frame.pixel(2, 45), [255, 0, 0, 255], "bottom-left is inside the triangle");
        assert_eq!(frame.pixel(61, 2), [0, 0, 255, 255], "top-right is the clear colour");

        let mut viewport = [0 as GLint; 4];
        backend.resize(20, 10).unwrap();
        unsafe {
            (gl.viewport)(0, 0, 20, 10);
            (gl.get_integerv)(GL_VIEWPORT, viewport.as_mut_ptr());
            clear_color(0.0, 1.0, 0.0, 1.0);
            clear(GL_COLOR_BUFFER_BIT);
        }
        assert_eq!(viewport, [0, 0, 20, 10]);
        let frame = read_frame(&gl, 20, 10);
        assert!(frame.pixels().all(|p| p == [0, 255, 0, 255]), "the resized buffer is cleared green");
        assert!(backend.resize(0, 10).is_err());
    }
}
