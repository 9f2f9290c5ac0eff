//! Where GLUT windows' pixels live: glint's own contexts, or a reference GL's (OSMesa). This is
//! GLUT's window-system glue, the one part of glut/ that creates contexts and makes them
//! current.

use super::capture::Frame;
use crate::abi::dispatch::{self, ContextHandle};
use crate::reference::BackendKind;
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::Arc;

/// A GL that GLUT creates window contexts with (RGBA8, 24-bit depth, 8-bit stencil, 16-bit
/// accumulation buffer). GLUT draws and reads frames back through [`super::gl_api::gl`], the
/// same GL's entry points, unless the window presents them itself
/// ([`WindowContext::present`]).
pub trait Backend: Send {
    /// A context for a new `width` x `height` window, current on the calling thread.
    fn create_context(&mut self, width: u32, height: u32) -> Result<Box<dyn WindowContext>, String>;
    /// A short name for messages ("glint", "osmesa softpipe").
    fn name(&self) -> String;
    /// Leaves no context of this GL current on the calling thread.
    fn release_current(&mut self);
}

/// One window's GL context: its own state, display lists and pixels, as freeglut gives each
/// window.
pub trait WindowContext: Send {
    /// Makes the context current on the calling thread.
    fn make_current(&mut self) -> Result<(), String>;
    /// Gives the context a new surface size (the contents become undefined), and leaves it
    /// current.
    fn resize(&mut self, width: u32, height: u32) -> Result<(), String>;
    /// Presents the `width` x `height` frame of the current context without reading it back
    /// (glint queues a copy, see `raster/presented.rs`); false when it cannot, and GLUT reads
    /// the frame back then.
    fn present(&mut self, _width: usize, _height: usize) -> bool {
        false
    }
    /// The frame last presented by [`WindowContext::present`], once drawn.
    fn presented_frame(&mut self) -> Option<Frame> {
        None
    }
    /// For a single-buffered window: from now on, the context presents its frame at each
    /// glFlush and glFinish, as a display shows a front buffer. False when the GL cannot say
    /// (a reference GL's calls never reach glint), and GLUT presents at the end of display.
    fn present_at_flush(&mut self) -> bool {
        false
    }
    /// How many times the program flushed since [`WindowContext::present_at_flush`].
    fn flushes(&self) -> u32 {
        0
    }
}

/// The backend GLINT_BACKEND asks for.
pub fn from_env() -> Result<Box<dyn Backend>, String> {
    Ok(match BackendKind::from_env()? {
        BackendKind::Glint => Box::new(GlintBackend),
        BackendKind::Osmesa => Box::new(super::osmesa_backend::OsmesaBackend::new(crate::reference::osmesa::preloaded()?)),
    })
}

/// glint's own rasterizer.
pub struct GlintBackend;

impl Backend for GlintBackend {
    fn create_context(&mut self, width: u32, height: u32) -> Result<Box<dyn WindowContext>, String> {
        let context = crate::context::Context::try_new(width as usize, height as usize);
        let context = context.map_err(|e| format!("a {width} x {height} framebuffer: {e}"))?;
        let handle = ContextHandle::new(context);
        let mut window = GlintWindow { handle, flushes: Arc::new(AtomicU32::new(0)) };
        window.make_current()?;
        Ok(Box::new(window))
    }

    fn name(&self) -> String {
        "glint".into()
    }

    fn release_current(&mut self) {
        if let Err(e) = dispatch::bind(None) {
            crate::gl::report_once(&format!("cannot release the current context: {e}"));
        }
    }
}

/// A glint context of a window.
struct GlintWindow {
    handle: ContextHandle,
    /// glFlush and glFinish calls seen by its [`FrontBuffer`], if it has one.
    flushes: Arc<AtomicU32>,
}

/// A single-buffered window's front buffer: what a display shows is what the program flushed.
struct FrontBuffer(Arc<AtomicU32>);

impl dispatch::Surface for FrontBuffer {
    fn flush(&mut self, context: &mut crate::context::Context) {
        // A flush glint cannot present (inside glBegin, with a pixel transfer set) still draws
        // everything queued, as glFlush must.
        if context.present() {
            self.0.fetch_add(1, Ordering::Relaxed);
        } else {
            context.finish();
        }
    }
}

impl WindowContext for GlintWindow {
    fn make_current(&mut self) -> Result<(), String> {
        dispatch::bind(Some(&self.handle)).map_err(|e| e.to_string())
    }

    fn resize(&mut self, width: u32, height: u32) -> Result<(), String> {
        self.make_current()?;
        // None when it was resized (with_context's default, for no context current).
        let failed = dispatch::with_context(|c| c.resize(width as usize, height as usize).err());
        failed.map_or(Ok(()), |e| Err(format!("a {width} x {height} framebuffer: {e}")))
    }

    fn present(&mut self, width: usize, height: usize) -> bool {
        self.handle.is_current() && dispatch::with_context(|c| c.framebuffer_size() == (width, height) && c.present())
    }

    fn presented_frame(&mut self) -> Option<Frame> {
        if !self.handle.is_current() {
            return None;
        }
        let (width, height, rgba) = dispatch::with_context(|c| c.presented_frame())?;
        Frame::from_rgba(width, height, rgba).ok()
    }

    fn present_at_flush(&mut self) -> bool {
        let flushes = self.flushes.clone();
        self.make_current().is_ok() && dispatch::with_current_surface(|_, surface| *surface = Some(Box::new(FrontBuffer(flushes)))).is_some()
    }

    fn flushes(&self) -> u32 {
        self.flushes.load(Ordering::Relaxed)
    }
}
