//! The OSMesa API: off-screen contexts that draw into the caller's memory. glint answers to
//! libOSMesa.so.8 too, so programs written for Mesa's OSMesa (removed from Mesa in 25.1) run on
//! it unchanged.
//!
//! What the caller's buffer holds follows Mesa's gallium OSMesa (the one Mesa shipped last,
//! and the one glint is compared with): the context draws into its own framebuffer, and the
//! whole framebuffer is copied into the caller's buffer, converted to its format and type, when
//! the program flushes (glFlush, glFinish) or the context stops being current (another context
//! made current, or OSMesaMakeCurrent(NULL, NULL, ...)), if anything was drawn since the last
//! copy. So before the first flush the buffer keeps what it held, and after it the pixels
//! nothing was drawn on are the framebuffer's initial black, as on Mesa. Rebinding a context to
//! another buffer copies nothing; a new size or pixel format starts a new, cleared framebuffer.
//!
//! The formats and types are those of OSMesa 11.2's header, as Mesa accepts them: RGBA, BGRA,
//! ARGB, RGB with GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_FLOAT (16-bit and float buffers
//! hold RGBA in that order for BGRA and ARGB, as both Mesa drivers wrote them), BGR with
//! GL_UNSIGNED_BYTE (which classic Mesa drew and gallium refuses), RGB_565 with
//! GL_UNSIGNED_SHORT_5_6_5. glint's colour buffer has 8 bits a channel: 16-bit and float buffers
//! receive those values converted (c * 257, c / 255), so colours stay within [0, 1] whatever
//! OSMesaColorClamp says.
//!
//! Contexts are checked against the live ones, so a stale or foreign pointer is refused rather
//! than followed (Mesa crashes on one).

use super::dispatch::{self, ContextHandle, ContextId, Surface};
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::*;
use crate::gl::report_once;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::{Arc, Mutex, MutexGuard};

// The values of GL/osmesa.h (OSMesa 11.2).
pub const OSMESA_COLOR_INDEX: GLenum = GL_COLOR_INDEX;
pub const OSMESA_RGBA: GLenum = GL_RGBA;
pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_RGB: GLenum = GL_RGB;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;
pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;
pub const OSMESA_WIDTH: GLint = 0x20;
pub const OSMESA_HEIGHT: GLint = 0x21;
pub const OSMESA_FORMAT: GLint = 0x22;
pub const OSMESA_TYPE: GLint = 0x23;
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;
pub const OSMESA_DEPTH_BITS: c_int = 0x30;
pub const OSMESA_STENCIL_BITS: c_int = 0x31;
pub const OSMESA_ACCUM_BITS: c_int = 0x32;
pub const OSMESA_PROFILE: c_int = 0x33;
pub const OSMESA_CORE_PROFILE: c_int = 0x34;
pub const OSMESA_COMPAT_PROFILE: c_int = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: c_int = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: c_int = 0x37;

const TRUE: GLboolean = 1;
const FALSE: GLboolean = 0;

/// The largest buffer, each way (OSMESA_MAX_WIDTH, OSMESA_MAX_HEIGHT): glint's largest
/// viewport, which is also what Mesa's gallium drivers report.
const MAX_SIZE: GLint = crate::context::state::MAX_VIEWPORT_DIM;

/// One component of a pixel in the caller's buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Component {
    U8,
    U16,
    F32,
}

/// How pixels are laid out in the caller's buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum PixelLayout {
    /// Components in memory order, each the RGBA channel of that index.
    Channels { order: &'static [usize], component: Component },
    /// GL_UNSIGNED_SHORT_5_6_5: red in the top 5 bits, blue in the bottom 5.
    Rgb565,
}

impl PixelLayout {
    /// The layout Mesa draws `format` and `type` in, if it accepts the pair.
    fn of(format: GLenum, ty: GLenum) -> Option<PixelLayout> {
        const RGBA: &[usize] = &[0, 1, 2, 3];
        const RGB: &[usize] = &[0, 1, 2];
        let wide = |order| match ty {
            GL_UNSIGNED_SHORT => Some(PixelLayout::Channels { order, component: Component::U16 }),
            GL_FLOAT => Some(PixelLayout::Channels { order, component: Component::F32 }),
            _ => None,
        };
        let bytes = |order| Some(PixelLayout::Channels { order, component: Component::U8 });
        match (format, ty) {
            (OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5) => Some(PixelLayout::Rgb565),
            (OSMESA_RGBA, GL_UNSIGNED_BYTE) => bytes(RGBA),
            (OSMESA_BGRA, GL_UNSIGNED_BYTE) => bytes(&[2, 1, 0, 3]),
            (OSMESA_ARGB, GL_UNSIGNED_BYTE) => bytes(&[3, 0, 1, 2]),
            (OSMESA_RGB, GL_UNSIGNED_BYTE) => bytes(RGB),
            (OSMESA_BGR, GL_UNSIGNED_BYTE) => bytes(&[2, 1, 0]),
            (OSMESA_RGBA | OSMESA_BGRA | OSMESA_ARGB, _) => wide(RGBA),
            (OSMESA_RGB, _) => wide(RGB),
            _ => None,
        }
    }

    fn bytes_per_pixel(self) -> usize {
        match self {
            PixelLayout::Rgb565 => 2,
            PixelLayout::Channels { order, component: Component::U8 } => order.len(),
            PixelLayout::Channels { order, component: Component::U16 } => 2 * order.len(),
            PixelLayout::Channels { order, component: Component::F32 } => 4 * order.len(),
        }
    }

    /// Writes `rgba` as one pixel at `out` (unaligned is fine).
    ///
    /// # Safety
    /// `out` points to [`Self::bytes_per_pixel`] writable bytes.
    unsafe fn write(self, rgba: [u8; 4], out: *mut u8) {
        match self {
            PixelLayout::Rgb565 => {
                let to = |c: u8, max: u32| (c as u32 * max + 127) / 255;
                let packed = (to(rgba[0], 31) << 11) | (to(rgba[1], 63) << 5) | to(rgba[2], 31);
                unsafe { out.cast::<u16>().write_unaligned(packed as u16) };
            }
            PixelLayout::Channels { order, component } => {
                for (i, &channel) in order.iter().enumerate() {
                    let c = rgba[channel];
                    unsafe {
                        match component {
                            Component::U8 => out.add(i).write(c),
                            Component::U16 => out.cast::<u16>().add(i).write_unaligned(c as u16 * 257),
                            Component::F32 => out.cast::<f32>().add(i).write_unaligned(c as f32 / 255.0),
                        }
                    }
                }
            }
        }
    }
}

/// The caller's colour buffer a context is bound to (OSMesaMakeCurrent's arguments).
#[derive(Clone, Copy, Debug)]
struct ClientBuffer {
    pixels: *mut c_void,
    ty: GLenum,
    width: usize,
    height: usize,
    layout: PixelLayout,
}

// SAFETY: the pointer is the caller's memory, written only while copying out, by the thread the
// context is current on (or releasing it).
unsafe impl Send for ClientBuffer {}

/// The depth and stencil values OSMesaGetDepthBuffer gives, in the layout Mesa's gallium
/// drivers choose for the bits asked for at creation. A context with stencil but no depth bits
/// gives none, as on Mesa.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum DepthLayout {
    /// 24-bit depth in the low bits, stencil in the top byte.
    Z24S8,
    /// 24-bit depth, the top byte zero.
    Z24,
    Z16,
}

impl DepthLayout {
    fn for_bits(depth: GLint, stencil: GLint) -> Option<DepthLayout> {
        match (depth, stencil) {
            (d, s) if d > 0 && s > 0 => Some(DepthLayout::Z24S8),
            (_, s) if s > 0 => None,
            (d, _) if d >= 24 => Some(DepthLayout::Z24),
            (d, _) if d >= 16 => Some(DepthLayout::Z16),
            _ => None,
        }
    }

    fn bytes_per_value(self) -> usize {
        match self {
            DepthLayout::Z24S8 | DepthLayout::Z24 => 4,
            DepthLayout::Z16 => 2,
        }
    }

    /// Writes the framebuffer's depth and stencil (rows bottom first) into `out`.
    fn fill(self, depth: &[u32], stencil: &[u8], out: &mut Vec<u8>) {
        out.clear();
        for (&z, &s) in depth.iter().zip(stencil) {
            match self {
                DepthLayout::Z24S8 => out.extend_from_slice(&((z & 0xFF_FFFF) | (s as u32) << 24).to_ne_bytes()),
                DepthLayout::Z24 => out.extend_from_slice(&(z & 0xFF_FFFF).to_ne_bytes()),
                DepthLayout::Z16 => out.extend_from_slice(&((z >> 8) as u16).to_ne_bytes()),
            }
        }
    }
}

/// What an OSMesa context knows of its client buffer. Shared between the context (for the
/// OSMesa calls) and the surface its GL context holds (for the flushes), behind a mutex, as
/// OSMesaGetColorBuffer may ask from any thread.
#[derive(Debug)]
struct Binding {
    buffer: Option<ClientBuffer>,
    /// OSMESA_ROW_LENGTH: pixels from one row to the next (0: the width).
    row_length: usize,
    /// OSMESA_Y_UP: the first row of the buffer is the bottom one.
    y_up: bool,
    depth_layout: Option<DepthLayout>,
    /// OSMesaGetDepthBuffer's copy, once asked for; refreshed at each flush that copies.
    depth_copy: Option<Vec<u8>>,
}

impl Binding {
    /// Copies `context`'s colour buffer (drawn to the end) into the client buffer, and the
    /// depth buffer into its copy if one was asked for.
    fn copy_out(&mut self, context: &mut Context) {
        let Some(buffer) = self.buffer else { return };
        // The framebuffer's, not the context's finish: a context released inside glBegin/glEnd
        // records no error for it.
        context.framebuffer.finish();
        let framebuffer = &context.framebuffer;
        let (width, height) = (framebuffer.width(), framebuffer.height());
        if (width, height) != (buffer.width, buffer.height) {
            return;
        }
        let bytes_per_pixel = buffer.layout.bytes_per_pixel();
        let stride = bytes_per_pixel * if self.row_length > 0 { self.row_length } else { width };
        for (y, row) in framebuffer.color.chunks_exact(width).enumerate().take(height) {
            let target_row = if self.y_up { y } else { height - 1 - y };
            // SAFETY: the caller promised a buffer of `height` rows of `stride` bytes
            // (OSMesaMakeCurrent's contract, the same as Mesa's).
            let start = unsafe { buffer.pixels.cast::<u8>().add(target_row * stride) };
            for (x, &rgba) in row.iter().enumerate() {
                unsafe { buffer.layout.write(rgba, start.add(x * bytes_per_pixel)) };
            }
        }
        if let (Some(copy), Some(layout)) = (self.depth_copy.as_mut(), self.depth_layout) {
            layout.fill(&framebuffer.depth, &framebuffer.stencil, copy);
        }
    }
}

/// The surface an OSMesa context's GL context holds: the copy to the client buffer at flushes.
struct ClientSurface(Arc<Mutex<Binding>>);

impl Surface for ClientSurface {
    fn flush(&mut self, context: &mut Context) {
        // Mesa copies only when something was drawn (or read) since the last copy.
        if context.framebuffer.take_drawn() {
            lock(&self.0).copy_out(context);
            // The copy's own drawing to the end is not drawing.
            context.framebuffer.take_drawn();
        }
    }
}

fn lock(binding: &Mutex<Binding>) -> MutexGuard<'_, Binding> {
    binding.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// What an `OSMesaContext` points to.
pub struct OsmesaContext {
    format: GLenum,
    /// The GL context, made at the first OSMesaMakeCurrent: its framebuffer, viewport and
    /// scissor box start at the first buffer's size, as Mesa's do.
    gl: Mutex<Option<ContextHandle>>,
    binding: Arc<Mutex<Binding>>,
}

/// The live contexts, so that OSMesa calls refuse a pointer that is not one. A call holds its
/// own reference while it runs, so a context destroyed meanwhile on another thread is freed
/// only once the call is done.
static LIVE: Mutex<Vec<Arc<OsmesaContext>>> = Mutex::new(Vec::new());

fn live() -> MutexGuard<'static, Vec<Arc<OsmesaContext>>> {
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// The context `pointer` stands for, if it is a live one.
fn context_at(pointer: *mut OsmesaContext) -> Option<Arc<OsmesaContext>> {
    live().iter().find(|c| Arc::as_ptr(c) == pointer.cast_const()).cloned()
}

/// The OSMesa context whose GL context is current on the calling thread.
fn current_context() -> Option<Arc<OsmesaContext>> {
    let id = dispatch::current_id()?;
    let contexts = live().clone();
    contexts.into_iter().find(|c| c.gl_id() == Some(id))
}

impl OsmesaContext {
    fn gl_id(&self) -> Option<ContextId> {
        self.gl.lock().unwrap_or_else(|p| p.into_inner()).as_ref().map(ContextHandle::id)
    }
}

/// What OSMesaCreateContextAttribs was asked for.
#[derive(Debug, PartialEq)]
struct Request {
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
}

/// Reads an attribute list (pairs, ending at 0), as Mesa does: an unknown attribute, a format
/// OSMesa does not know or a negative size refuses the context. glint draws OpenGL 1.x in the
/// compatibility profile only, so it refuses the core profile and later versions too.
fn read_attributes(list: &[c_int]) -> Result<Request, String> {
    let mut request = Request { format: OSMESA_RGBA, depth_bits: 0, stencil_bits: 0 };
    for pair in list.chunks(2) {
        let (name, value) = (pair[0], pair.get(1).copied().unwrap_or(0));
        match name {
            OSMESA_FORMAT => {
                let format = value as GLenum;
                let known = [OSMESA_COLOR_INDEX, OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB, OSMESA_BGR, OSMESA_RGB_565];
                if !known.contains(&format) {
                    return Err(format!("OSMESA_FORMAT {value:#x} is not an OSMesa format"));
                }
                request.format = format;
            }
            OSMESA_DEPTH_BITS | OSMESA_STENCIL_BITS | OSMESA_ACCUM_BITS if value < 0 => {
                return Err(format!("a negative buffer size ({value})"));
            }
            OSMESA_DEPTH_BITS => request.depth_bits = value,
            OSMESA_STENCIL_BITS => request.stencil_bits = value,
            OSMESA_ACCUM_BITS => {}
            OSMESA_PROFILE if value == OSMESA_COMPAT_PROFILE => {}
            OSMESA_PROFILE if value == OSMESA_CORE_PROFILE => {
                return Err("glint has no core profile (it draws OpenGL 1.x)".to_string());
            }
            OSMESA_PROFILE => return Err(format!("OSMESA_PROFILE {value:#x} is not a profile")),
            OSMESA_CONTEXT_MAJOR_VERSION if value == 1 => {}
            OSMESA_CONTEXT_MAJOR_VERSION => {
                return Err(format!("glint draws OpenGL 1.x, not {value}.x"));
            }
            OSMESA_CONTEXT_MINOR_VERSION if value < 0 => return Err(format!("minor version {value}")),
            OSMESA_CONTEXT_MINOR_VERSION => {}
            _ => return Err("Bad attribute in OSMesaCreateContextAttribs()".to_string()),
        }
    }
    Ok(request)
}

/// The pairs of a C attribute list, up to its terminating 0 (a null list is empty). Bounded,
/// so that a list missing its 0 cannot run away.
unsafe fn attribute_pairs(list: *const c_int) -> Vec<c_int> {
    let mut pairs = Vec::new();
    if list.is_null() {
        return pairs;
    }
    for i in (0..2 * 1024).step_by(2) {
        // SAFETY: the caller's list goes on in pairs until a 0 name.
        let name = unsafe { list.add(i).read() };
        if name == 0 {
            break;
        }
        pairs.extend([name, unsafe { list.add(i + 1).read() }]);
    }
    pairs
}

fn create(request: Request, share: *mut OsmesaContext) -> *mut OsmesaContext {
    if !share.is_null() {
        report_once("OSMesa contexts share no display lists on glint yet: the new context has its own");
    }
    let binding = Binding {
        buffer: None,
        row_length: 0,
        y_up: true,
        depth_layout: DepthLayout::for_bits(request.depth_bits, request.stencil_bits),
        depth_copy: None,
    };
    let context = Arc::new(OsmesaContext { format: request.format, gl: Mutex::new(None), binding: Arc::new(Mutex::new(binding)) });
    let pointer = Arc::as_ptr(&context).cast_mut();
    live().push(context);
    pointer
}

/// Runs `f` unless it panics; OSMesa entry points never unwind into C.
fn guarded<R>(otherwise: R, f: impl FnOnce() -> R) -> R {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or_else(|_| {
        dispatch::report_caught_panic("internal error in an OSMesa call (caught)");
        otherwise
    })
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: *mut OsmesaContext) -> *mut OsmesaContext {
    OSMesaCreateContextExt(format, 24, 8, 0, sharelist)
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    sharelist: *mut OsmesaContext,
) -> *mut OsmesaContext {
    let list = [
        OSMESA_FORMAT,
        format as c_int,
        OSMESA_DEPTH_BITS,
        depth_bits,
        OSMESA_STENCIL_BITS,
        stencil_bits,
        OSMESA_ACCUM_BITS,
        accum_bits,
        0,
    ];
    // SAFETY: a list of pairs ending in 0.
    unsafe { OSMesaCreateContextAttribs(list.as_ptr(), sharelist) }
}

/// # Safety
/// `attrib_list` is null or a list of attribute pairs ending at a 0 name.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(attrib_list: *const c_int, sharelist: *mut OsmesaContext) -> *mut OsmesaContext {
    guarded(std::ptr::null_mut(), || {
        // SAFETY: the caller's contract.
        match read_attributes(&unsafe { attribute_pairs(attrib_list) }) {
            Ok(request) => create(request, sharelist),
            Err(why) => {
                report_once(&format!("OSMesaCreateContextAttribs: {why}; no context"));
                std::ptr::null_mut()
            }
        }
    })
}

/// Destroys the context; if it is current on the calling thread, no context is current any
/// more (and nothing is copied to its buffer, as with Mesa). If it is current on another
/// thread, it goes away once that thread releases it.
#[no_mangle]
pub extern "C" fn OSMesaDestroyContext(ctx: *mut OsmesaContext) {
    guarded((), || {
        let mut live = live();
        let Some(at) = live.iter().position(|c| Arc::as_ptr(c) == ctx.cast_const()) else { return };
        let context = live.swap_remove(at);
        drop(live);
        // Dropped outside the lock: dropping the GL context may release it from this thread.
        drop(context);
    })
}

/// Binds `ctx` to the caller's buffer and makes it current on the calling thread;
/// (NULL, NULL) releases the current context. GL_FALSE for a bad context, buffer, size, or
/// format and type, or a context current on another thread.
///
/// # Safety
/// `buffer` holds `height` rows of `width` pixels (or OSMESA_ROW_LENGTH) of the context's
/// format and `ty`, and stays valid while the context draws into it.
#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(ctx: *mut OsmesaContext, buffer: *mut c_void, ty: GLenum, width: GLsizei, height: GLsizei) -> GLboolean {
    guarded(FALSE, || {
        if ctx.is_null() && buffer.is_null() {
            return match dispatch::bind(None) {
                Ok(()) => TRUE,
                Err(e) => refuse(&format!("OSMesaMakeCurrent cannot release the context: {e}")),
            };
        }
        let Some(context) = context_at(ctx) else { return FALSE };
        if buffer.is_null() || !(1..=MAX_SIZE).contains(&width) || !(1..=MAX_SIZE).contains(&height) {
            return FALSE;
        }
        let Some(layout) = PixelLayout::of(context.format, ty) else {
            return refuse("OSMesaMakeCurrent(unsupported format/type)");
        };
        let client = ClientBuffer { pixels: buffer, ty, width: width as usize, height: height as usize, layout };
        match context.bind(client) {
            Ok(()) => TRUE,
            Err(e) => refuse(&format!("OSMesaMakeCurrent: {e}")),
        }
    })
}

fn refuse(message: &str) -> GLboolean {
    report_once(message);
    FALSE
}

impl OsmesaContext {
    /// Makes the GL context current on this thread, bound to `client`.
    fn bind(&self, client: ClientBuffer) -> Result<(), String> {
        let mut gl = self.gl.lock().unwrap_or_else(|p| p.into_inner());
        let no_memory = |e| format!("a {} x {} framebuffer: {e}", client.width, client.height);
        let handle = match gl.take() {
            Some(handle) => gl.insert(handle),
            None => gl.insert(ContextHandle::new(Context::try_new(client.width, client.height).map_err(no_memory)?)),
        };
        dispatch::bind(Some(handle)).map_err(|e| e.to_string())?;
        let binding = self.binding.clone();
        let bound = dispatch::with_current_surface(|context, surface| {
            let mut state = lock(&binding);
            let pixels = |b: &ClientBuffer| (b.width, b.height, b.layout);
            if state.buffer.is_some_and(|b| pixels(&b) != pixels(&client)) {
                // A new size or pixel format is a new colour buffer, black, as Mesa's new one
                // is. (The first binding finds the context made at its size.)
                context.resize(client.width, client.height).map_err(no_memory)?;
            }
            state.buffer = Some(client);
            if surface.is_none() {
                *surface = Some(Box::new(ClientSurface(binding.clone())));
            }
            Ok(())
        });
        bound.unwrap_or_else(|| Err("the context is busy".to_string()))
    }
}

#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> *mut OsmesaContext {
    guarded(std::ptr::null_mut(), || {
        current_context().map_or(std::ptr::null_mut(), |c| Arc::as_ptr(&c).cast_mut())
    })
}

/// OSMESA_ROW_LENGTH and OSMESA_Y_UP of the current context. A negative row length records
/// GL_INVALID_VALUE, as OSMesa 11.2 did (gallium took it and wrote before the buffer); another
/// name only says so on stderr, as Mesa does.
#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    guarded((), || {
        let Some(context) = current_context() else { return };
        let mut binding = lock(&context.binding);
        match pname {
            OSMESA_ROW_LENGTH if value < 0 => {
                drop(binding);
                dispatch::with_context(|c| c.record_error(GL_INVALID_VALUE));
            }
            OSMESA_ROW_LENGTH => binding.row_length = value as usize,
            OSMESA_Y_UP => binding.y_up = value != 0,
            _ => report_once("Invalid pname in OSMesaPixelStore()"),
        }
    })
}

/// # Safety
/// `value` is null or points to a writable GLint.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    guarded((), || {
        let Some(answer) = integer(pname) else { return };
        if !value.is_null() {
            // SAFETY: the caller's contract.
            unsafe { value.write(answer) };
        }
    })
}

/// What OSMesaGetIntegerv answers; `None` leaves the output alone (an unknown name, or a name
/// about the current context when there is none, where Mesa would crash).
fn integer(pname: GLint) -> Option<GLint> {
    let context = current_context();
    let binding = context.as_ref().map(|c| lock(&c.binding));
    let buffer = binding.as_ref().and_then(|b| b.buffer);
    match pname {
        OSMESA_WIDTH => Some(buffer.map_or(0, |b| b.width as GLint)),
        OSMESA_HEIGHT => Some(buffer.map_or(0, |b| b.height as GLint)),
        OSMESA_FORMAT => context.as_ref().map(|c| c.format as GLint),
        OSMESA_TYPE => Some(buffer.map_or(0, |b| b.ty as GLint)).filter(|_| context.is_some()),
        OSMESA_ROW_LENGTH => binding.as_ref().map(|b| b.row_length as GLint),
        OSMESA_Y_UP => binding.as_ref().map(|b| b.y_up as GLint),
        OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT => Some(MAX_SIZE),
        _ => {
            report_once("Invalid pname in OSMesaGetIntegerv()");
            None
        }
    }
}

/// Writes `value` through `out` unless it is null.
unsafe fn put<T>(out: *mut T, value: T) {
    if !out.is_null() {
        // SAFETY: the caller's pointer, writable when not null.
        unsafe { out.write(value) };
    }
}

/// What OSMesaGetDepthBuffer and OSMesaGetColorBuffer answer: three numbers (width, height,
/// and bytes per value or format) and a buffer, GL_TRUE; or zeros and GL_FALSE, as Mesa gives.
///
/// # Safety
/// The output pointers are null or writable.
unsafe fn give_buffer(answer: Option<(GLint, GLint, GLint, *mut c_void)>, numbers: [*mut GLint; 3], buffer: *mut *mut c_void) -> GLboolean {
    let (a, b, c, pointer) = answer.unwrap_or((0, 0, 0, std::ptr::null_mut()));
    // SAFETY: the caller's contract.
    unsafe {
        for (out, value) in numbers.into_iter().zip([a, b, c]) {
            put(out, value);
        }
        put(buffer, pointer);
    }
    answer.map_or(FALSE, |_| TRUE)
}

/// The depth (and stencil) values of `c`, copied out as Mesa does: at the first call, and at
/// every flush that copies the colour buffer after it. GL_FALSE (and zeros) when the context
/// has no depth or stencil buffer, or was never current; the first call must come from the
/// thread the context is current on, which can read its framebuffer.
///
/// # Safety
/// The output pointers are null or writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: *mut OsmesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytes_per_value: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let answer = guarded(None, || context_at(c).and_then(|c| c.depth_copy()));
    // SAFETY: the caller's contract.
    unsafe { give_buffer(answer, [width, height, bytes_per_value], buffer) }
}

impl OsmesaContext {
    fn depth_copy(&self) -> Option<(GLint, GLint, GLint, *mut c_void)> {
        let gl_id = self.gl_id()?;
        let mut binding = lock(&self.binding);
        let layout = binding.depth_layout?;
        let client = binding.buffer?;
        if binding.depth_copy.is_none() {
            if dispatch::current_id() != Some(gl_id) {
                report_once("OSMesaGetDepthBuffer: make the context current first");
                return None;
            }
            drop(binding);
            let copied = dispatch::with_context(|context| {
                context.finish();
                let mut copy = Vec::new();
                layout.fill(&context.framebuffer.depth, &context.framebuffer.stencil, &mut copy);
                Some(copy)
            })?;
            binding = lock(&self.binding);
            binding.depth_copy = Some(copied);
        }
        let copy = binding.depth_copy.as_mut()?;
        let pointer = copy.as_mut_ptr().cast::<c_void>();
        Some((client.width as GLint, client.height as GLint, layout.bytes_per_value() as GLint, pointer))
    }
}

/// The caller's buffer `c` draws into, with its size and format; GL_FALSE (and zeros) when it
/// was never bound to one.
///
/// # Safety
/// The output pointers are null or writable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: *mut OsmesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let answer = guarded(None, || {
        let context = context_at(c)?;
        let client = lock(&context.binding).buffer?;
        Some((client.width as GLint, client.height as GLint, context.format as GLint, client.pixels))
    });
    // SAFETY: the caller's contract.
    unsafe { give_buffer(answer, [width, height, format], buffer) }
}

/// glint's colour buffer has 8 bits a channel, so colours are always clamped to [0, 1]: asking
/// for unclamped colours (which Mesa gives float buffers) is said once.
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(enable: GLboolean) {
    if enable == FALSE {
        report_once("OSMesaColorClamp(GL_FALSE): glint keeps 8 bits a channel, so colours stay clamped to [0, 1]");
    }
}

/// OSMesaPostprocess: Mesa's post-processing filters (anti-aliasing, colour inversion...) are
/// not in glint; said once.
///
/// # Safety
/// `filter` is null or a C string.
#[no_mangle]
pub unsafe extern "C" fn OSMesaPostprocess(_osmesa: *mut OsmesaContext, filter: *const c_char, _enable_value: u32) {
    let name = if filter.is_null() { String::new() } else { unsafe { CStr::from_ptr(filter) }.to_string_lossy().into_owned() };
    report_once(&format!("OSMesaPostprocess({name:?}): glint has no post-processing filters; ignored"));
}

/// The OSMesa entry points by name.
fn osmesa_function(name: &[u8]) -> Option<*const c_void> {
    let address: *const c_void = match name {
        b"OSMesaCreateContext" => OSMesaCreateContext as *const c_void,
        b"OSMesaCreateContextExt" => OSMesaCreateContextExt as *const c_void,
        b"OSMesaCreateContextAttribs" => OSMesaCreateContextAttribs as *const c_void,
        b"OSMesaDestroyContext" => OSMesaDestroyContext as *const c_void,
        b"OSMesaMakeCurrent" => OSMesaMakeCurrent as *const c_void,
        b"OSMesaGetCurrentContext" => OSMesaGetCurrentContext as *const c_void,
        b"OSMesaPixelStore" => OSMesaPixelStore as *const c_void,
        b"OSMesaGetIntegerv" => OSMesaGetIntegerv as *const c_void,
        b"OSMesaGetDepthBuffer" => OSMesaGetDepthBuffer as *const c_void,
        b"OSMesaGetColorBuffer" => OSMesaGetColorBuffer as *const c_void,
        b"OSMesaGetProcAddress" => OSMesaGetProcAddress as *const c_void,
        b"OSMesaColorClamp" => OSMesaColorClamp as *const c_void,
        b"OSMesaPostprocess" => OSMesaPostprocess as *const c_void,
        _ => return None,
    };
    Some(address)
}

/// An OSMesa or GL entry point by name; NULL for a name glint does not export. GL names come
/// from the table behind glXGetProcAddress, so that the two lookups always agree; glut* names
/// are not in it, as Mesa's libOSMesa has no GLUT.
///
/// # Safety
/// `name` is null or a C string.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(name: *const c_char) -> *const c_void {
    guarded(std::ptr::null(), || {
        if name.is_null() {
            return std::ptr::null();
        }
        // SAFETY: the caller's contract.
        let name = unsafe { CStr::from_ptr(name) };
        osmesa_function(name.to_bytes())
            .or_else(|| super::proc_address::lookup(name).map(|f| f as *const c_void))
            .unwrap_or(std::ptr::null())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_and_types_mesa_accepts() {
        let accepted = |format, ty| PixelLayout::of(format, ty).map(PixelLayout::bytes_per_pixel);
        assert_eq!(accepted(OSMESA_RGBA, GL_UNSIGNED_BYTE), Some(4));
        assert_eq!(accepted(OSMESA_BGRA, GL_UNSIGNED_SHORT), Some(8));
        assert_eq!(accepted(OSMESA_ARGB, GL_FLOAT), Some(16));
        assert_eq!(accepted(OSMESA_RGB, GL_UNSIGNED_SHORT), Some(6));
        assert_eq!(accepted(OSMESA_RGB, GL_FLOAT), Some(12));
        assert_eq!(accepted(OSMESA_BGR, GL_UNSIGNED_BYTE), Some(3));
        assert_eq!(accepted(OSMESA_BGR, GL_FLOAT), None);
        assert_eq!(accepted(OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5), Some(2));
        assert_eq!(accepted(OSMESA_RGB_565, GL_UNSIGNED_BYTE), None);
        assert_eq!(accepted(OSMESA_RGBA, GL_UNSIGNED_SHORT_5_6_5), None);
        assert_eq!(accepted(OSMESA_COLOR_INDEX, GL_UNSIGNED_BYTE), None);
    }

    #[test]
    fn pixels_are_written_in_the_order_of_the_format() {
        let pixel = |format, ty| {
            let layout = PixelLayout::of(format, ty).unwrap();
            let mut out = vec![0u8; layout.bytes_per_pixel()];
            unsafe { layout.write([255, 128, 0, 64], out.as_mut_ptr()) };
            out
        };
        assert_eq!(pixel(OSMESA_RGBA, GL_UNSIGNED_BYTE), [255, 128, 0, 64]);
        assert_eq!(pixel(OSMESA_BGRA, GL_UNSIGNED_BYTE), [0, 128, 255, 64]);
        assert_eq!(pixel(OSMESA_ARGB, GL_UNSIGNED_BYTE), [64, 255, 128, 0]);
        assert_eq!(pixel(OSMESA_BGR, GL_UNSIGNED_BYTE), [0, 128, 255]);
        let wide = pixel(OSMESA_BGRA, GL_UNSIGNED_SHORT);
        let wide: Vec<u16> = wide.chunks(2).map(|c| u16::from_ne_bytes([c[0], c[1]])).collect();
        assert_eq!(wide, [65535, 128 * 257, 0, 64 * 257], "RGBA order, as Mesa writes it");
        let float = pixel(OSMESA_RGB, GL_FLOAT);
        let float: Vec<f32> = float.chunks(4).map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect();
        assert_eq!(float, [1.0, 128.0 / 255.0, 0.0]);
        let packed = pixel(OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5);
        assert_eq!(u16::from_ne_bytes([packed[0], packed[1]]), (31 << 11) | (32 << 5));
    }

    #[test]
    fn attribute_lists_are_read_as_mesa_reads_them() {
        let request = read_attributes(&[OSMESA_FORMAT, OSMESA_BGRA as c_int, OSMESA_DEPTH_BITS, 16]).unwrap();
        assert_eq!(request, Request { format: OSMESA_BGRA, depth_bits: 16, stencil_bits: 0 });
        assert!(read_attributes(&[OSMESA_FORMAT, 0x1234]).is_err());
        assert!(read_attributes(&[OSMESA_STENCIL_BITS, -1]).is_err());
        assert!(read_attributes(&[0x999, 1]).is_err());
        assert!(read_attributes(&[OSMESA_PROFILE, OSMESA_CORE_PROFILE]).is_err());
        assert!(read_attributes(&[OSMESA_CONTEXT_MAJOR_VERSION, 3]).is_err());
        assert!(read_attributes(&[OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 5]).is_ok());
    }

    #[test]
    fn depth_layouts_follow_the_bits_asked_for() {
        assert_eq!(DepthLayout::for_bits(24, 8), Some(DepthLayout::Z24S8));
        assert_eq!(DepthLayout::for_bits(16, 0), Some(DepthLayout::Z16));
        assert_eq!(DepthLayout::for_bits(32, 0), Some(DepthLayout::Z24));
        assert_eq!(DepthLayout::for_bits(0, 8), None);
        assert_eq!(DepthLayout::for_bits(8, 0), None);
        let mut out = Vec::new();
        DepthLayout::Z24S8.fill(&[0x12_3456], &[0x78], &mut out);
        assert_eq!(out, 0x7812_3456u32.to_ne_bytes());
    }
}
