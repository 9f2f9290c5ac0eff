//! Where a GLUT window's pixels live: glint's own context, or a reference GL (OSMesa).

use super::capture::Frame;

/// A GL that GLUT can create a window-sized context for. After `create_context` the GL is
/// current on the calling thread and every gl* symbol in the process's global scope draws into
/// it; GLUT reads frames back with glReadPixels through [`super::gl_api`], unless the backend
/// presents them itself ([`Backend::present`]).
pub trait Backend: Send {
    /// Creates an RGBA8 context with a 24-bit depth and 8-bit stencil buffer, and makes it current.
    fn create_context(&mut self, width: u32, height: u32) -> Result<(), String>;
    /// Gives the current context a new surface size (the contents become undefined).
    fn resize(&mut self, width: u32, height: u32) -> Result<(), String>;
    /// A short name for messages ("glint", "osmesa softpipe").
    fn name(&self) -> String;
    /// Presents the `width` x `height` frame without reading it back (glint queues a copy,
    /// see `raster/presented.rs`); false when it cannot, and GLUT reads the frame back then.
    fn present(&mut self, _width: usize, _height: usize) -> bool {
        false
    }
    /// The frame last presented by [`Backend::present`], once drawn.
    fn presented_frame(&mut self) -> Option<Frame> {
        None
    }
}

/// glint's own rasterizer.
pub struct GlintBackend;

impl Backend for GlintBackend {
    fn create_context(&mut self, width: u32, height: u32) -> Result<(), String> {
        crate::abi::dispatch::make_current(Some(crate::context::Context::new(width as usize, height as usize)));
        Ok(())
    }

    fn resize(&mut self, width: u32, height: u32) -> Result<(), String> {
        crate::abi::dispatch::with_context(|c| c.resize(width as usize, height as usize));
        Ok(())
    }

    fn name(&self) -> String {
        "glint".into()
    }

    fn present(&mut self, width: usize, height: usize) -> bool {
        crate::abi::dispatch::with_context(|c| c.framebuffer_size() == (width, height) && c.present())
    }

    fn presented_frame(&mut self) -> Option<Frame> {
        let (width, height, rgba) = crate::abi::dispatch::with_context(|c| c.presented_frame())?;
        Frame::from_rgba(width, height, rgba).ok()
    }
}
