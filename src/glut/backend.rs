//! Where a GLUT window's pixels live: glint's own context, or a reference GL (OSMesa).

/// A GL that GLUT can create a window-sized context for. After `create_context` the GL is
/// current on the calling thread and every gl* symbol in the process's global scope draws into
/// it; GLUT reads frames back with glReadPixels through [`super::gl_api`].
pub trait Backend: Send {
    /// Creates an RGBA8 context with a 24-bit depth and 8-bit stencil buffer, and makes it current.
    fn create_context(&mut self, width: u32, height: u32) -> Result<(), String>;
    /// Gives the current context a new surface size (the contents become undefined).
    fn resize(&mut self, width: u32, height: u32) -> Result<(), String>;
    /// A short name for messages ("glint", "osmesa softpipe").
    fn name(&self) -> String;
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
}
