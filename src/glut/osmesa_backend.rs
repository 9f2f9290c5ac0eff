//! GLUT windows on Mesa's OSMesa (the reference backend): one OSMesa context per window,
//! drawing into a heap buffer of the window's size.

use super::backend::{Backend, WindowContext};
use crate::gl::types::*;
use crate::reference::osmesa::{MesaContext, MesaOsmesa, OSMESA_RGBA};

/// Buffer depths of every OSMesa context glint creates: the GLUT defaults (24-bit depth, 8-bit
/// stencil) plus a 16-bit accumulation buffer, so programs asking for GLUT_ACCUM work.
const DEPTH_BITS: GLint = 24;
const STENCIL_BITS: GLint = 8;
const ACCUM_BITS: GLint = 16;

pub struct OsmesaBackend {
    mesa: &'static MesaOsmesa,
}

impl OsmesaBackend {
    pub fn new(mesa: &'static MesaOsmesa) -> OsmesaBackend {
        OsmesaBackend { mesa }
    }
}

impl Backend for OsmesaBackend {
    fn create_context(&mut self, width: u32, height: u32) -> Result<Box<dyn WindowContext>, String> {
        let context = self.mesa.create_context(OSMESA_RGBA, DEPTH_BITS, STENCIL_BITS, ACCUM_BITS)?;
        // Mesa registers exit handlers of its own when its first context is made, and they tear
        // down its screen. Exit handlers run last-registered first, so the frame is captured at
        // exit only if glint's handler is registered again after Mesa's (it writes once).
        // SAFETY: atexit with a plain extern "C" function.
        unsafe { libc::atexit(super::mainloop::write_output_at_exit) };
        let mut window = OsmesaWindow { mesa: self.mesa, context, buffer: Vec::new(), size: (0, 0) };
        window.resize(width, height)?;
        Ok(Box::new(window))
    }

    fn name(&self) -> String {
        format!("osmesa {}", crate::reference::osmesa_driver_name())
    }

    fn release_current(&mut self) {
        self.mesa.release();
    }
}

/// A window's OSMesa context and the RGBA8 buffer it draws into.
struct OsmesaWindow {
    mesa: &'static MesaOsmesa,
    context: MesaContext,
    /// The colour buffer OSMesa draws into; it must outlive every use of the context with it.
    buffer: Vec<u8>,
    size: (GLsizei, GLsizei),
}

// SAFETY: the OSMesa context is a plain handle; GLUT keeps its windows in a mutex and uses them
// only from the thread running the program's GLUT calls.
unsafe impl Send for OsmesaWindow {}

impl WindowContext for OsmesaWindow {
    fn make_current(&mut self) -> Result<(), String> {
        // SAFETY: the buffer holds size.0 * size.1 RGBA8 pixels and lives in `self`.
        unsafe { self.mesa.make_current(self.context, self.buffer.as_mut_ptr(), self.size.0, self.size.1) }
    }

    /// Binds the context to a new buffer of `width` x `height`, then frees the old one.
    fn resize(&mut self, width: u32, height: u32) -> Result<(), String> {
        if width == 0 || height == 0 {
            return Err(format!("OSMesa cannot render into a {width}x{height} window"));
        }
        let size = (to_glsizei(width)?, to_glsizei(height)?);
        let mut buffer = vec![0u8; width as usize * height as usize * 4];
        // SAFETY: the buffer holds width * height RGBA8 pixels and is kept in `self` while bound.
        unsafe { self.mesa.make_current(self.context, buffer.as_mut_ptr(), size.0, size.1)? };
        self.buffer = buffer;
        self.size = size;
        Ok(())
    }
}

fn to_glsizei(size: u32) -> Result<GLsizei, String> {
    GLsizei::try_from(size).map_err(|_| format!("window size {size} is too large"))
}

impl Drop for OsmesaWindow {
    fn drop(&mut self) {
        // SAFETY: the context is ours and not used after this.
        unsafe { self.mesa.destroy(self.context) };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl::enums::*;
    use crate::glut::gl_api::GlApi;
    use crate::image::RgbaImage;
    use std::ffi::CStr;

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

    fn clear(mesa: &MesaOsmesa, rgba: [f32; 4]) {
        let library = mesa.library();
        unsafe {
            let clear_color: ClearColor = library.function(c"glClearColor").unwrap();
            let clear: Clear = library.function(c"glClear").unwrap();
            clear_color(rgba[0], rgba[1], rgba[2], rgba[3]);
            clear(GL_COLOR_BUFFER_BIT);
        }
    }

    /// Renders with OSMesa softpipe the way GLUT will: a context per window through the
    /// Backend trait, the GLUT GL table resolved in Mesa's library, draw, read back, resize,
    /// and a second window with a state of its own. One test, because OSMesa's gallium screen
    /// is process-wide.
    #[test]
    fn osmesa_windows_render_resize_and_keep_their_own_state() {
        std::env::set_var(crate::reference::DRIVER_VAR, "softpipe");
        let mesa = crate::reference::osmesa::private().unwrap();
        let mut backend = OsmesaBackend::new(mesa);
        assert_eq!(backend.name(), "osmesa softpipe");
        let mut first = backend.create_context(64, 48).unwrap();

        let library = mesa.library();
        let gl = GlApi::resolve(&|name| library.symbol(name)).unwrap();
        let get_string: GetString = unsafe { library.function(c"glGetString").unwrap() };
        let color3f: Color3f = unsafe { library.function(c"glColor3f").unwrap() };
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
        clear(mesa, [0.0, 0.0, 1.0, 1.0]);
        unsafe {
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

        // A second window: its own context, with its own clear colour.
        let mut second = backend.create_context(8, 8).unwrap();
        clear(mesa, [1.0, 1.0, 0.0, 1.0]);
        assert!(read_frame(&gl, 8, 8).pixels().all(|p| p == [255, 255, 0, 255]));
        first.make_current().unwrap();
        assert_eq!(read_frame(&gl, 64, 48).pixel(61, 2), [0, 0, 255, 255], "the first window kept its pixels");
        second.make_current().unwrap();
        drop(second);
        assert!(mesa.current_context().is_null(), "destroying the current window's context releases it");

        let mut viewport = [0 as GLint; 4];
        first.resize(20, 10).unwrap();
        unsafe {
            (gl.viewport)(0, 0, 20, 10);
            (gl.get_integerv)(GL_VIEWPORT, viewport.as_mut_ptr());
        }
        clear(mesa, [0.0, 1.0, 0.0, 1.0]);
        assert_eq!(viewport, [0, 0, 20, 10]);
        let frame = read_frame(&gl, 20, 10);
        assert!(frame.pixels().all(|p| p == [0, 255, 0, 255]), "the resized buffer is cleared green");
        assert!(first.resize(0, 10).is_err());
    }
}
