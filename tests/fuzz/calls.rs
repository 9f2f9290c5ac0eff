// The fuzzer's calls, shared by the seeded test (tests/fuzz_abi.rs) and the coverage-guided
// target (fuzz/fuzz_targets/calls.rs), each of which include!s this file: random sequences of
// exported gl* calls (and GLUT's: with windows, see windows.rs) with random
// arguments, and the checks a burst of them is followed by. See tests/fuzz_abi.rs for what is
// checked and why.

use glint::abi::dispatch::{caught_panics, make_current, with_context};
use glint::abi::gl::*;
use glint::context::Context;
use glint::gl::enums::*;
use glint::gl::types::*;
use glint::glut::api::*;
use std::ffi::c_void;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

const WIDTH: i32 = 32;
const HEIGHT: i32 = 24;

/// Where the fuzzer's choices come from: xorshift64* (Vigna), tiny, fast and good enough to
/// pick calls and arguments, for the seeded test; or the bytes of a coverage-guided fuzzer's
/// input, read as they are, so that its mutations steer the choices (zeros once they run out).
enum Source {
    Xorshift(u64),
    Bytes { data: Vec<u8>, at: usize },
}

struct Rng(Source);

impl Rng {
    /// Every seed its own sequence: the state is the seed's splitmix64 mix, which is never 0
    /// for the seeds one types (xorshift must not start at 0).
    fn new(seed: u64) -> Rng {
        let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        Rng(Source::Xorshift((z ^ (z >> 31)).max(1)))
    }

    #[allow(dead_code)]
    fn from_bytes(data: &[u8]) -> Rng {
        Rng(Source::Bytes { data: data.to_vec(), at: 0 })
    }

    /// Whether an input's bytes are all used (never, for the seeded source).
    #[allow(dead_code)]
    fn exhausted(&self) -> bool {
        matches!(&self.0, Source::Bytes { data, at } if *at >= data.len())
    }

    fn next(&mut self) -> u64 {
        self.take_bytes(8)
    }

    /// The next `count` bytes (1..=8) as an integer; all 64 bits for the seeded source.
    fn take_bytes(&mut self, count: usize) -> u64 {
        match &mut self.0 {
            Source::Xorshift(x) => {
                *x ^= *x >> 12;
                *x ^= *x << 25;
                *x ^= *x >> 27;
                x.wrapping_mul(0x2545_F491_4F6C_DD1D)
            }
            Source::Bytes { data, at } => {
                let taken = &data[(*at).min(data.len())..][..count.min(data.len().saturating_sub(*at))];
                *at += count;
                taken.iter().fold(0, |v, &b| v << 8 | b as u64)
            }
        }
    }

    /// Below `n`: from as few input bytes as hold `n - 1`, so one mutated byte moves one choice.
    fn below(&mut self, n: u64) -> u64 {
        let bytes = (64 - (n.max(2) - 1).leading_zeros()).div_ceil(8) as usize;
        self.take_bytes(bytes) % n
    }

    fn one_in(&mut self, n: u64) -> bool {
        self.below(n) == 0
    }

    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len() as u64) as usize]
    }

    /// Uniform in [lo, hi).
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

const SPECIAL_DOUBLES: &[f64] = &[
    0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 128.0, 180.0, 90.0, 1e-30, -1e-30, 1e30, -1e30, 1e38, -1e38,
    3.5e38, 1e300, -1e300, 1e-300, 5e-324, 1e-45, f32::MAX as f64, f32::MIN_POSITIVE as f64,
    f64::NAN, -f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e6, -1e6, 16384.0, 1e-6,
];

const SPECIAL_INTS: &[i32] =
    &[0, 1, -1, 2, 3, 4, 8, 16, 255, 256, 16384, 16385, 65535, i32::MAX, i32::MIN, i32::MAX - 1, 1 << 30, -(1 << 30)];

/// Enums near which bad values are most telling; the fuzzer also adds +-1 to them.
const ENUMS: &[GLenum] = &[
    GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
    GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_DEPTH_TEST, GL_CULL_FACE, GL_LIGHTING, GL_LIGHT0, GL_LIGHT1,
    GL_LIGHT7, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_COLOR_MATERIAL, GL_SCISSOR_TEST, GL_DITHER, GL_BLEND,
    GL_TEXTURE_2D, GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS, GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_CW, GL_CCW,
    GL_FLAT, GL_SMOOTH, GL_PHONG_WIN, GL_FASTEST, GL_NICEST, GL_DONT_CARE, GL_PERSPECTIVE_CORRECTION_HINT,
    GL_FOG_HINT, GL_PHONG_HINT_WIN, GL_VIEWPORT, GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX,
    GL_CURRENT_COLOR, GL_CURRENT_NORMAL, GL_DEPTH_RANGE, GL_MAX_VIEWPORT_DIMS, GL_MODELVIEW_STACK_DEPTH,
    GL_LINE_WIDTH, GL_POINT_SIZE, GL_COLOR_CLEAR_VALUE, GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH,
    GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT, GL_RGBA, GL_RGB, GL_RED, GL_ALPHA,
    GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, GL_BYTE,
    GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_VENDOR, GL_RENDERER, GL_VERSION,
    GL_EXTENSIONS, GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
    GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
    GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION, GL_EMISSION, GL_SHININESS, GL_AMBIENT_AND_DIFFUSE,
    GL_COLOR_INDEXES, GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE,
    GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR, GL_SINGLE_COLOR,
];

/// GL's error codes: all glGetError may return.
const GL_ERRORS: &[GLenum] =
    &[GL_NO_ERROR, GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, GL_OUT_OF_MEMORY];

/// Bytes after every output buffer that no call may touch.
const GUARD: usize = 64;
const GUARD_BYTE: u8 = 0xA5;

/// The fuzzer: the generator, scratch buffers, and what the watchdog needs to see.
struct Fuzzer {
    rng: Rng,
    trace: bool,
    /// Names of the most recent calls, newest last, for failure messages.
    recent: Vec<&'static str>,
    inputs: [f64; 16],
    input_f32: [f32; 16],
    input_i32: [i32; 16],
    input_i16: [i16; 16],
    input_u8: [u8; 16],
    output: Vec<u8>,
    progress: Arc<AtomicU64>,
    calls: u64,
    /// The selection or feedback buffer glint may write until glRenderMode(GL_RENDER), with a
    /// guard zone after the size it was given.
    render_buffer: Vec<u32>,
    render_buffer_size: usize,
    /// Whether the list being compiled (if any) already calls another: playing lists back then
    /// nests as a chain, never as a tree that doubles at each of the 64 levels GL allows.
    list_calls_another: bool,
    /// The vertices, colours and indices client arrays point at.
    arrays: ClientArrays,
    /// The slowest call so far: how long it took, its name and its number.
    slowest: (Duration, &'static str, u64),
    /// What the calls may reach (GLUT's windows, or only a context).
    reach: Reach,
    /// The harness's own context, made current for the checks.
    home: Option<ContextHandle>,
    /// The menus this run created and has not destroyed.
    menus: Vec<c_int>,
    /// Calls GLUT's callbacks made in this run (by their own fuzzer), once it has finished.
    callback_calls: u64,
}

/// `call!(fz, glName(a = expr, b = expr))`: evaluates the arguments, notes the call (printing it
/// when tracing), then makes it.
macro_rules! call {
    ($fz:ident, $f:ident($($arg:ident = $val:expr),*)) => {{
        $(let $arg = $val;)*
        if $fz.trace {
            eprintln!(concat!(stringify!($f), "(", $(stringify!($arg), "={:?} ",)* ")") $(, $arg)*);
        }
        $fz.note(stringify!($f));
        #[allow(unused_unsafe)]
        let result = unsafe { $f($($arg),*) };
        result
    }};
}

impl Fuzzer {
    fn new(rng: Rng, progress: Arc<AtomicU64>) -> Fuzzer {
        Fuzzer {
            rng,
            trace: std::env::var_os("GLINT_FUZZ_TRACE").is_some(),
            recent: Vec::new(),
            inputs: [0.0; 16],
            input_f32: [0.0; 16],
            input_i32: [0; 16],
            input_i16: [0; 16],
            input_u8: [0; 16],
            output: Vec::new(),
            progress,
            calls: 0,
            render_buffer: vec![GUARD_WORD; RENDER_BUFFER + GUARD / 4],
            render_buffer_size: 0,
            list_calls_another: false,
            arrays: ClientArrays::new(),
            slowest: (Duration::ZERO, "", 0),
            reach: Reach::Context,
            home: None,
            menus: Vec::new(),
            callback_calls: 0,
        }
    }

    fn note(&mut self, name: &'static str) {
        if self.recent.len() == 32 {
            self.recent.remove(0);
        }
        self.recent.push(name);
        self.calls += 1;
        self.progress.store(self.calls, Ordering::Relaxed);
    }

    fn context(&self) -> String {
        format!("after {} calls; the last ones: {}", self.calls, self.recent.join(", "))
    }

    // --- argument generators ---

    /// Mostly coordinates in view, sometimes the special values, sometimes any bit pattern.
    fn double(&mut self) -> f64 {
        match self.rng.below(10) {
            0..=5 => self.rng.uniform(-1.5, 1.5),
            6 => self.rng.pick(SPECIAL_DOUBLES),
            7 => self.rng.uniform(-100.0, 100.0),
            8 => f64::from_bits(self.rng.next()),
            _ => f32::from_bits(self.rng.next() as u32) as f64,
        }
    }

    fn float(&mut self) -> f32 {
        self.double() as f32
    }

    fn int(&mut self) -> i32 {
        match self.rng.below(6) {
            0..=2 => self.rng.below(70) as i32 - 4,
            3 => self.rng.pick(SPECIAL_INTS),
            4 => self.rng.below(100_000) as i32 - 50_000,
            _ => self.rng.next() as i32,
        }
    }

    /// A size or count: mostly small, sometimes negative or huge.
    fn size(&mut self) -> i32 {
        match self.rng.below(8) {
            0..=5 => self.rng.below(48) as i32,
            6 => -(self.rng.below(3) as i32) - 1,
            _ => self.rng.pick(SPECIAL_INTS),
        }
    }

    /// Slices, stacks and levels for GLUT shapes: small (freeglut's meshes grow as their product).
    fn detail(&mut self) -> i32 {
        self.rng.below(40) as i32 - 3
    }

    /// One of `known`, or now and then any enum (as often as each known one).
    fn pick_enum(&mut self, known: &[GLenum]) -> GLenum {
        let any = self.gl_enum();
        let choice = self.rng.below(known.len() as u64 + 1) as usize;
        known.get(choice).copied().unwrap_or(any)
    }

    fn gl_enum(&mut self) -> GLenum {
        match self.rng.below(10) {
            0..=6 => self.rng.pick(ENUMS),
            7 => self.rng.pick(ENUMS).wrapping_add(self.rng.below(3) as u32).wrapping_sub(1),
            8 => self.rng.below(0x10) as GLenum,
            _ => self.rng.next() as GLenum,
        }
    }

    fn boolean(&mut self) -> GLboolean {
        match self.rng.below(8) {
            0..=3 => 0,
            4..=6 => 1,
            _ => self.rng.next() as GLboolean,
        }
    }

    fn bitfield(&mut self) -> GLbitfield {
        let bits = [GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT, GL_ACCUM_BUFFER_BIT];
        match self.rng.below(6) {
            0..=4 => bits.iter().filter(|_| self.rng.one_in(2)).fold(0, |m, b| m | b),
            _ => self.rng.next() as GLbitfield,
        }
    }

    /// Refills the input arrays; null one time in 40 (every vector call treats null as no call).
    fn refill(&mut self) -> bool {
        for i in 0..16 {
            self.inputs[i] = self.double();
            self.input_f32[i] = self.inputs[i] as f32;
            self.input_i32[i] = self.int();
            self.input_i16[i] = self.int() as i16;
            self.input_u8[i] = self.rng.next() as u8;
        }
        !self.rng.one_in(40)
    }

    fn doubles(&mut self) -> *const f64 {
        if self.refill() { self.inputs.as_ptr() } else { std::ptr::null() }
    }
    /// A NUL-terminated string of random bytes (newlines and all), or NULL now and then.
    fn text(&mut self) -> *const u8 {
        if !self.refill() {
            return std::ptr::null();
        }
        let end = self.rng.below(self.input_u8.len() as u64) as usize;
        self.input_u8[end] = 0;
        self.input_u8.as_ptr()
    }
    /// One of GLUT's fonts, or an address that is none (NULL, or an array's).
    fn font(&mut self) -> *mut std::ffi::c_void {
        use glint::glut::font_handles::*;
        let fonts: [&FontHandle; 9] = [
            &glutStrokeRoman, &glutStrokeMonoRoman, &glutBitmap9By15, &glutBitmap8By13, &glutBitmapTimesRoman10,
            &glutBitmapTimesRoman24, &glutBitmapHelvetica10, &glutBitmapHelvetica12, &glutBitmapHelvetica18,
        ];
        match self.rng.below(11) as usize {
            9 => std::ptr::null_mut(),
            10 => self.inputs.as_mut_ptr().cast(),
            k => (fonts[k] as *const FontHandle).cast_mut().cast(),
        }
    }
    fn floats(&mut self) -> *const f32 {
        if self.refill() { self.input_f32.as_ptr() } else { std::ptr::null() }
    }
    fn ints(&mut self) -> *const i32 {
        if self.refill() { self.input_i32.as_ptr() } else { std::ptr::null() }
    }
    fn shorts(&mut self) -> *const i16 {
        if self.refill() { self.input_i16.as_ptr() } else { std::ptr::null() }
    }
    fn ubytes(&mut self) -> *const u8 {
        if self.refill() { self.input_u8.as_ptr() } else { std::ptr::null() }
    }

    /// An output buffer of `bytes` followed by the guard zone (null one time in 40).
    fn out<T>(&mut self, bytes: usize) -> *mut T {
        self.output.clear();
        self.output.resize(bytes + GUARD, GUARD_BYTE);
        if self.rng.one_in(40) { std::ptr::null_mut() } else { self.output.as_mut_ptr() as *mut T }
    }

    /// Fails when a call wrote past the `bytes` GL allowed it.
    fn check_guard(&self, bytes: usize, what: &str) {
        if self.output.len() >= bytes + GUARD {
            let guard = &self.output[bytes..bytes + GUARD];
            assert!(guard.iter().all(|&b| b == GUARD_BYTE), "{what} wrote past its buffer, {}", self.context());
        }
    }

    fn check_error_code(&self, e: GLenum) {
        assert!(GL_ERRORS.contains(&e), "glGetError returned 0x{e:X}, {}", self.context());
    }

    // --- the calls ---

    /// One random call. Weighted towards immediate mode so that the poisoned values get drawn.
    fn one_call(&mut self) {
        let started = Instant::now();
        self.any_call();
        let took = started.elapsed();
        if took > self.slowest.0 {
            self.slowest = (took, self.recent.last().copied().unwrap_or(""), self.calls);
        }
    }

    fn any_call(&mut self) {
        match self.rng.below(100) {
            0..=29 => self.vertex_call(),
            30..=39 => self.attribute_call(),
            40..=45 => self.begin_end_call(),
            46..=59 => self.matrix_call(),
            60..=75 => self.state_call(),
            76..=83 => self.lighting_call(),
            84..=91 => self.query_call(),
            92..=93 if self.reach == Reach::Windows && self.rng.one_in(2) => self.window_call(),
            92..=93 => self.glut_call(),
            // A callback's list could call one being compiled around it.
            94 if self.reach == Reach::Callback => self.vertex_call(),
            94 => self.list_call(),
            95 => self.pixel_call(),
            96 => self.render_mode_call(),
            97 => self.evaluator_call(),
            98 => self.array_call(),
            _ => match self.rng.below(3) {
                0 => self.accum_call(),
                _ => self.later_features_call(),
            },
        }
    }

    /// A list name: mostly one of a few, so that lists call lists that exist.
    fn list_name(&mut self) -> GLuint {
        match self.rng.below(8) {
            0..=5 => 1 + self.rng.below(8) as GLuint,
            6 => self.rng.pick(&[0, u32::MAX, i32::MAX as u32, 1 << 31]),
            _ => self.rng.next() as GLuint,
        }
    }

    fn list_call(&mut self) {
        let fz = self;
        // Between glBegin and glEnd glGet answers nothing: then count the list as compiling,
        // so that it never gains a second call.
        let mut index = -1;
        unsafe { glGetIntegerv(GL_LIST_INDEX, &mut index) };
        let compiling = index != 0;
        match fz.rng.below(8) {
            0 | 1 => {
                // glNewList while compiling is refused and the list goes on.
                fz.list_calls_another &= compiling;
                let mode = if fz.rng.one_in(6) { fz.gl_enum() } else { fz.rng.pick(&[GL_COMPILE, GL_COMPILE_AND_EXECUTE]) };
                call!(fz, glNewList(name = fz.list_name(), mode = mode))
            }
            2 | 3 => call!(fz, glEndList()),
            4 if compiling && fz.list_calls_another => call!(fz, glEndList()),
            4 => {
                fz.list_calls_another |= compiling;
                call!(fz, glCallList(name = fz.list_name()))
            }
            5 if compiling => call!(fz, glListBase(base = fz.list_name())),
            5 => {
                let names: [u32; 4] = std::array::from_fn(|_| fz.list_name());
                let n = fz.rng.below(5) as i32 - if fz.rng.one_in(8) { 5 } else { 0 };
                let ty = if fz.rng.one_in(6) { fz.gl_enum() } else { fz.rng.pick(&[GL_UNSIGNED_INT, GL_INT, GL_UNSIGNED_BYTE, GL_2_BYTES, GL_4_BYTES]) };
                // Four u32 hold four names of any of these types.
                call!(fz, glCallLists(n = n, ty = ty, lists = names.as_ptr() as *const c_void))
            }
            6 => {
                let range = if fz.rng.one_in(3) { fz.rng.pick(&[i32::MAX, i32::MAX - 1, 1 << 30, -1, 0]) } else { fz.size() };
                call!(fz, glGenLists(range = range));
            }
            _ => {
                let range = if fz.rng.one_in(3) { i32::MAX } else { fz.size() };
                call!(fz, glDeleteLists(first = fz.list_name(), range = range))
            }
        }
    }

    /// A width or height for a pixel rectangle: mostly small, sometimes reaching far outside.
    fn extent(&mut self) -> i32 {
        match self.rng.below(8) {
            0..=5 => self.rng.below(40) as i32,
            6 => self.rng.pick(&[100_000, i32::MAX, i32::MAX - 1, 1 << 20, -1]),
            _ => self.int(),
        }
    }

    fn pixel_call(&mut self) {
        let fz = self;
        match fz.rng.below(7) {
            0 => call!(fz, glPixelZoom(x = fz.float() * 3.0, y = fz.float() * 3.0)),
            1 => call!(fz, glRasterPos2f(x = fz.float(), y = fz.float())),
            2 => {
                let ty = fz.pick_enum(&[GL_COLOR, GL_DEPTH, GL_STENCIL, GL_COLOR]);
                call!(fz, glCopyPixels(x = fz.int(), y = fz.int(), w = fz.extent(), h = fz.extent(), ty = ty))
            }
            3 => {
                // Nothing inside the window (the current one's, a GLUT window's too): nothing
                // written, whatever the size asked for.
                let width = with_context(|c| c.framebuffer.width() as i32);
                let (x, w) = fz.rng.pick(&[(i32::MAX, i32::MAX), (i32::MIN, i32::MAX), (width, 100_000), (-100_000, 100_000)]);
                let out: *mut c_void = fz.out(0);
                call!(fz, glReadPixels(x = x, y = fz.int(), w = w, h = fz.rng.below(3) as i32, f = GL_RGBA, t = GL_FLOAT, out = out));
                fz.check_guard(0, "glReadPixels outside the window");
            }
            4 => {
                let (w, h) = (fz.rng.below(40) as i32, fz.rng.below(40) as i32);
                let Some(image) = unpack_size(w, h, GL_STENCIL_INDEX, GL_BITMAP).and_then(|bytes| GuardPaged::new(bytes, &mut fz.rng)) else { return };
                call!(fz, glBitmap(w = w, h = h, x = fz.float() * 8.0, y = fz.float() * 8.0, mx = fz.float() * 8.0, my = fz.float() * 8.0, bits = image.as_ptr()))
            }
            _ => {
                let (w, h) = (fz.rng.below(40) as i32, fz.rng.below(40) as i32);
                let format = fz.rng.pick(&[GL_RGBA, GL_RGB, GL_LUMINANCE, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_COLOR_INDEX, GL_BGRA, GL_ALPHA]);
                let ty = fz.rng.pick(&[GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT, GL_UNSIGNED_INT, GL_BITMAP, GL_UNSIGNED_SHORT_5_6_5]);
                let Some(image) = unpack_size(w, h, format, ty).and_then(|bytes| GuardPaged::new(bytes, &mut fz.rng)) else { return };
                call!(fz, glDrawPixels(w = w, h = h, f = format, t = ty, pixels = image.as_ptr() as *const c_void))
            }
        }
    }

    /// Selection and feedback into the harness's buffer, at any size up to its capacity.
    fn render_mode_call(&mut self) {
        let fz = self;
        match fz.rng.below(9) {
            0 => {
                let size = fz.rng.below(RENDER_BUFFER as u64 + 1) as usize;
                fz.render_buffer_size = fz.render_buffer_size.max(size);
                let buffer = fz.render_buffer.as_mut_ptr();
                call!(fz, glSelectBuffer(size = size as i32, buffer = buffer))
            }
            1 => {
                let size = fz.rng.below(RENDER_BUFFER as u64 + 1) as usize;
                fz.render_buffer_size = fz.render_buffer_size.max(size);
                let ty = fz.pick_enum(&[GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE]);
                let buffer = fz.render_buffer.as_mut_ptr() as *mut f32;
                call!(fz, glFeedbackBuffer(size = size as i32, ty = ty, buffer = buffer))
            }
            2 | 3 => {
                let mode = fz.pick_enum(&[GL_RENDER, GL_SELECT, GL_FEEDBACK]);
                call!(fz, glRenderMode(mode = mode));
                fz.check_render_buffer();
            }
            4 => call!(fz, glInitNames()),
            5 => call!(fz, glPushName(n = fz.list_name())),
            6 => call!(fz, glPopName()),
            7 => call!(fz, glLoadName(n = fz.list_name())),
            _ => call!(fz, glPassThrough(t = fz.float())),
        }
    }

    /// Fails when selection or feedback wrote past the largest size the buffer was given.
    fn check_render_buffer(&self) {
        let guard = &self.render_buffer[self.render_buffer_size..self.render_buffer_size + GUARD / 4];
        assert!(guard.iter().all(|&w| w == GUARD_WORD), "selection or feedback wrote past its buffer, {}", self.context());
    }

    fn evaluator_call(&mut self) {
        let fz = self;
        let target1 = |fz: &mut Fuzzer| fz.pick_enum(&[GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP1_COLOR_4, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_2, GL_MAP2_VERTEX_3]);
        let target2 = |fz: &mut Fuzzer| fz.pick_enum(&[GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_MAP2_COLOR_4, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_2, GL_MAP1_VERTEX_3]);
        // 16 floats: orders and strides kept within them.
        let order = |fz: &mut Fuzzer| fz.rng.below(5) as i32;
        match fz.rng.below(8) {
            0 => {
                let (o, points) = (order(fz), fz.floats());
                call!(fz, glMap1f(t = target1(fz), u1 = fz.float(), u2 = fz.float(), stride = 4 - o % 2, order = o, p = points))
            }
            1 => {
                let (uo, vo, points) = (order(fz).min(2), order(fz).min(2), fz.floats());
                call!(fz, glMap2f(t = target2(fz), u1 = fz.float(), u2 = fz.float(), us = 4, uo = uo, v1 = fz.float(), v2 = fz.float(), vs = 8, vo = vo, p = points))
            }
            2 => call!(fz, glMapGrid1f(n = fz.rng.below(60) as i32 - 2, u1 = fz.float(), u2 = fz.float())),
            3 => call!(fz, glMapGrid2f(un = fz.rng.below(30) as i32 - 2, u1 = fz.float(), u2 = fz.float(), vn = fz.rng.below(30) as i32 - 2, v1 = fz.float(), v2 = fz.float())),
            4 => {
                let mode = fz.pick_enum(&[GL_POINT, GL_LINE, GL_FILL]);
                call!(fz, glEvalMesh1(m = mode, i1 = fz.rng.below(70) as i32 - 5, i2 = fz.rng.below(70) as i32 - 5))
            }
            5 => {
                let mode = fz.pick_enum(&[GL_POINT, GL_LINE, GL_FILL]);
                call!(fz, glEvalMesh2(m = mode, i1 = fz.rng.below(40) as i32 - 5, i2 = fz.rng.below(40) as i32 - 5, j1 = fz.rng.below(40) as i32 - 5, j2 = fz.rng.below(40) as i32 - 5))
            }
            6 => call!(fz, glEvalCoord2f(u = fz.float(), v = fz.float())),
            _ => {
                let cap = fz.rng.pick(&[GL_MAP1_VERTEX_3, GL_MAP2_VERTEX_3, GL_MAP2_COLOR_4, GL_AUTO_NORMAL, GL_MAP2_NORMAL]);
                call!(fz, glEnable(cap = cap))
            }
        }
    }

    fn accum_call(&mut self) {
        let fz = self;
        match fz.rng.below(3) {
            0 => call!(fz, glClearAccum(r = fz.float(), g = fz.float(), b = fz.float(), a = fz.float())),
            _ => {
                let op = fz.pick_enum(&[GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD]);
                call!(fz, glAccum(op = op, value = fz.float()))
            }
        }
    }

    /// Client arrays over the harness's own vertices: draws name only elements that exist.
    fn array_call(&mut self) {
        let fz = self;
        let call = fz.rng.below(7);
        if call < 2 {
            ARRAYS_POINTED.set(true);
        }
        match call {
            0 => {
                let (size, pointer) = (fz.rng.pick(&[2, 3, 4, 1, 5]), fz.arrays.vertices.as_ptr() as *const c_void);
                call!(fz, glVertexPointer(size = size, ty = GL_FLOAT, stride = 0, pointer = pointer))
            }
            1 => {
                let pointer = fz.arrays.colors.as_ptr() as *const c_void;
                call!(fz, glColorPointer(size = fz.rng.pick(&[3, 4]), ty = GL_UNSIGNED_BYTE, stride = 0, pointer = pointer))
            }
            2 => {
                let array = fz.rng.pick(&[GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_TEXTURE_COORD_ARRAY]);
                if fz.rng.one_in(3) { call!(fz, glDisableClientState(a = array)) } else { call!(fz, glEnableClientState(a = array)) }
            }
            3 | 4 => {
                let first = fz.rng.below(ARRAY_ELEMENTS as u64) as i32;
                let count = fz.rng.below(ARRAY_ELEMENTS as u64 - first as u64 + 1) as i32;
                call!(fz, glDrawArrays(m = fz.rng.below(10) as GLenum, first = first, count = count))
            }
            5 => {
                let count = fz.rng.below(ARRAY_ELEMENTS as u64 + 1) as i32;
                let indices = fz.arrays.indices.as_ptr() as *const c_void;
                call!(fz, glDrawElements(m = fz.rng.below(10) as GLenum, count = count, ty = GL_UNSIGNED_SHORT, indices = indices))
            }
            _ => call!(fz, glArrayElement(i = fz.rng.below(ARRAY_ELEMENTS as u64) as i32)),
        }
    }

    fn vertex_call(&mut self) {
        let fz = self;
        match fz.rng.below(24) {
            0 => call!(fz, glVertex2f(x = fz.float(), y = fz.float())),
            1 => call!(fz, glVertex3f(x = fz.float(), y = fz.float(), z = fz.float())),
            2 => call!(fz, glVertex4f(x = fz.float(), y = fz.float(), z = fz.float(), w = fz.float())),
            3 => call!(fz, glVertex2d(x = fz.double(), y = fz.double())),
            4 => call!(fz, glVertex3d(x = fz.double(), y = fz.double(), z = fz.double())),
            5 => call!(fz, glVertex4d(x = fz.double(), y = fz.double(), z = fz.double(), w = fz.double())),
            6 => call!(fz, glVertex2i(x = fz.int(), y = fz.int())),
            7 => call!(fz, glVertex3i(x = fz.int(), y = fz.int(), z = fz.int())),
            8 => call!(fz, glVertex4i(x = fz.int(), y = fz.int(), z = fz.int(), w = fz.int())),
            9 => call!(fz, glVertex2s(x = fz.int() as i16, y = fz.int() as i16)),
            10 => call!(fz, glVertex3s(x = fz.int() as i16, y = fz.int() as i16, z = fz.int() as i16)),
            11 => call!(fz, glVertex4s(x = fz.int() as i16, y = fz.int() as i16, z = fz.int() as i16, w = fz.int() as i16)),
            12 => call!(fz, glVertex2fv(v = fz.floats())),
            13 => call!(fz, glVertex3fv(v = fz.floats())),
            14 => call!(fz, glVertex4fv(v = fz.floats())),
            15 => call!(fz, glVertex2dv(v = fz.doubles())),
            16 => call!(fz, glVertex3dv(v = fz.doubles())),
            17 => call!(fz, glVertex4dv(v = fz.doubles())),
            18 => call!(fz, glVertex3iv(v = fz.ints())),
            19 => call!(fz, glVertex4sv(v = fz.shorts())),
            20 => call!(fz, glRectf(a = fz.float(), b = fz.float(), c = fz.float(), d = fz.float())),
            21 => call!(fz, glRectd(a = fz.double(), b = fz.double(), c = fz.double(), d = fz.double())),
            22 => call!(fz, glRecti(a = fz.int(), b = fz.int(), c = fz.int(), d = fz.int())),
            _ => call!(fz, glRectfv(a = fz.floats(), b = fz.floats())),
        }
    }

    fn attribute_call(&mut self) {
        let fz = self;
        match fz.rng.below(20) {
            0 => call!(fz, glColor3f(r = fz.float(), g = fz.float(), b = fz.float())),
            1 => call!(fz, glColor4f(r = fz.float(), g = fz.float(), b = fz.float(), a = fz.float())),
            2 => call!(fz, glColor3d(r = fz.double(), g = fz.double(), b = fz.double())),
            3 => call!(fz, glColor4d(r = fz.double(), g = fz.double(), b = fz.double(), a = fz.double())),
            4 => call!(fz, glColor3ub(r = fz.rng.next() as u8, g = fz.rng.next() as u8, b = fz.rng.next() as u8)),
            5 => call!(fz, glColor4i(r = fz.int(), g = fz.int(), b = fz.int(), a = fz.int())),
            6 => call!(fz, glColor3fv(v = fz.floats())),
            7 => call!(fz, glColor4dv(v = fz.doubles())),
            8 => call!(fz, glColor4ubv(v = fz.ubytes())),
            9 => call!(fz, glColor3sv(v = fz.shorts())),
            10 => call!(fz, glNormal3f(x = fz.float(), y = fz.float(), z = fz.float())),
            11 => call!(fz, glNormal3d(x = fz.double(), y = fz.double(), z = fz.double())),
            12 => call!(fz, glNormal3i(x = fz.int(), y = fz.int(), z = fz.int())),
            13 => call!(fz, glNormal3b(x = fz.rng.next() as i8, y = fz.rng.next() as i8, z = fz.rng.next() as i8)),
            14 => call!(fz, glNormal3fv(v = fz.floats())),
            15 => call!(fz, glNormal3dv(v = fz.doubles())),
            16 => call!(fz, glTexCoord2f(s = fz.float(), t = fz.float())),
            17 => call!(fz, glTexCoord4d(s = fz.double(), t = fz.double(), r = fz.double(), q = fz.double())),
            18 => call!(fz, glTexCoord3fv(v = fz.floats())),
            _ => call!(fz, glTexCoord1i(s = fz.int())),
        }
    }

    fn begin_end_call(&mut self) {
        let fz = self;
        match fz.rng.below(3) {
            0 => call!(fz, glEnd()),
            _ => {
                let mode = if fz.rng.one_in(8) { fz.gl_enum() } else { fz.rng.below(10) as GLenum };
                call!(fz, glBegin(mode = mode))
            }
        }
    }

    fn matrix_call(&mut self) {
        let fz = self;
        match fz.rng.below(20) {
            0 => {
                let mode = fz.rng.pick(&[GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_MODELVIEW - 1, 0]);
                call!(fz, glMatrixMode(mode = mode))
            }
            1 | 2 => call!(fz, glLoadIdentity()),
            3 => call!(fz, glPushMatrix()),
            4 => call!(fz, glPopMatrix()),
            5 => call!(fz, glLoadMatrixf(m = fz.floats())),
            6 => call!(fz, glLoadMatrixd(m = fz.doubles())),
            7 => call!(fz, glMultMatrixf(m = fz.floats())),
            8 => call!(fz, glMultMatrixd(m = fz.doubles())),
            9 => call!(fz, glTranslatef(x = fz.float(), y = fz.float(), z = fz.float())),
            10 => call!(fz, glTranslated(x = fz.double(), y = fz.double(), z = fz.double())),
            11 => call!(fz, glScalef(x = fz.float(), y = fz.float(), z = fz.float())),
            12 => call!(fz, glScaled(x = fz.double(), y = fz.double(), z = fz.double())),
            13 => call!(fz, glRotatef(a = fz.float() * 180.0, x = fz.float(), y = fz.float(), z = fz.float())),
            14 => call!(fz, glRotated(a = fz.double() * 180.0, x = fz.double(), y = fz.double(), z = fz.double())),
            15 | 16 => call!(fz, glFrustum(l = fz.double(), r = fz.double(), b = fz.double(), t = fz.double(), n = fz.double(), f = fz.double() * 50.0)),
            _ => call!(fz, glOrtho(l = fz.double(), r = fz.double(), b = fz.double(), t = fz.double(), n = fz.double(), f = fz.double())),
        }
    }

    fn state_call(&mut self) {
        let fz = self;
        match fz.rng.below(26) {
            0..=2 => call!(fz, glEnable(cap = fz.gl_enum())),
            3 | 4 => call!(fz, glDisable(cap = fz.gl_enum())),
            5 => call!(fz, glViewport(x = fz.int(), y = fz.int(), w = fz.size(), h = fz.size())),
            6 => call!(fz, glDepthRange(n = fz.double(), f = fz.double())),
            7 => call!(fz, glClearColor(r = fz.float(), g = fz.float(), b = fz.float(), a = fz.float())),
            8 => call!(fz, glClearDepth(d = fz.double())),
            9 => call!(fz, glClearStencil(s = fz.int())),
            10 => call!(fz, glClear(mask = fz.bitfield())),
            11 => call!(fz, glDepthFunc(f = fz.gl_enum())),
            12 => call!(fz, glDepthMask(b = fz.boolean())),
            13 => call!(fz, glColorMask(r = fz.boolean(), g = fz.boolean(), b = fz.boolean(), a = fz.boolean())),
            14 => call!(fz, glCullFace(m = fz.gl_enum())),
            15 => call!(fz, glFrontFace(m = fz.gl_enum())),
            16 => call!(fz, glShadeModel(m = fz.gl_enum())),
            17 => call!(fz, glLineWidth(w = fz.float().abs() * 3.0)),
            18 => call!(fz, glPointSize(s = fz.float().abs() * 3.0)),
            19 => call!(fz, glScissor(x = fz.int(), y = fz.int(), w = fz.size(), h = fz.size())),
            20 => call!(fz, glHint(t = fz.gl_enum(), m = fz.gl_enum())),
            21 => call!(fz, glFlush()),
            22 => call!(fz, glFinish()),
            23 => call!(fz, glEnableClientState(a = fz.gl_enum())),
            24 => call!(fz, glDisableClientState(a = fz.gl_enum())),
            _ => call!(fz, glPixelStorei(p = fz.gl_enum(), v = fz.size())),
        }
    }

    fn lighting_call(&mut self) {
        let fz = self;
        let light = |fz: &mut Fuzzer| if fz.rng.one_in(6) { fz.gl_enum() } else { GL_LIGHT0 + fz.rng.below(8) as GLenum };
        let face = |fz: &mut Fuzzer| if fz.rng.one_in(6) { fz.gl_enum() } else { fz.rng.pick(&[GL_FRONT, GL_BACK, GL_FRONT_AND_BACK]) };
        match fz.rng.below(14) {
            0 => call!(fz, glLightf(l = light(fz), p = fz.gl_enum(), v = fz.float())),
            1 => call!(fz, glLighti(l = light(fz), p = fz.gl_enum(), v = fz.int())),
            2 | 3 => call!(fz, glLightfv(l = light(fz), p = fz.gl_enum(), v = fz.floats())),
            4 => call!(fz, glLightiv(l = light(fz), p = fz.gl_enum(), v = fz.ints())),
            5 => call!(fz, glLightModelf(p = fz.gl_enum(), v = fz.float())),
            6 => call!(fz, glLightModeli(p = fz.gl_enum(), v = fz.int())),
            7 => call!(fz, glLightModelfv(p = fz.gl_enum(), v = fz.floats())),
            8 => call!(fz, glLightModeliv(p = fz.gl_enum(), v = fz.ints())),
            9 => call!(fz, glMaterialf(f = face(fz), p = fz.gl_enum(), v = fz.float())),
            10 => call!(fz, glMateriali(f = face(fz), p = fz.gl_enum(), v = fz.int())),
            11 => call!(fz, glMaterialfv(f = face(fz), p = fz.gl_enum(), v = fz.floats())),
            12 => call!(fz, glMaterialiv(f = face(fz), p = fz.gl_enum(), v = fz.ints())),
            _ => call!(fz, glColorMaterial(f = face(fz), m = fz.gl_enum())),
        }
    }

    fn query_call(&mut self) {
        let fz = self;
        match fz.rng.below(14) {
            0 | 1 => {
                let e = call!(fz, glGetError());
                fz.check_error_code(e);
            }
            2 => self_checked(fz, 16 * 4, |fz, out| call!(fz, glGetIntegerv(p = fz.gl_enum(), out = out as *mut GLint))),
            3 => self_checked(fz, 16 * 4, |fz, out| call!(fz, glGetFloatv(p = fz.gl_enum(), out = out as *mut GLfloat))),
            4 => self_checked(fz, 16 * 8, |fz, out| call!(fz, glGetDoublev(p = fz.gl_enum(), out = out as *mut GLdouble))),
            5 => self_checked(fz, 16, |fz, out| call!(fz, glGetBooleanv(p = fz.gl_enum(), out = out as *mut GLboolean))),
            6 => self_checked(fz, 4 * 4, |fz, out| call!(fz, glGetLightfv(l = GL_LIGHT0 + fz.rng.below(9) as GLenum, p = fz.gl_enum(), out = out as *mut GLfloat))),
            7 => self_checked(fz, 4 * 4, |fz, out| call!(fz, glGetMaterialiv(f = fz.gl_enum(), p = fz.gl_enum(), out = out as *mut GLint))),
            8 => {
                let s = call!(fz, glGetString(name = fz.gl_enum()));
                if !s.is_null() {
                    // SAFETY: glGetString returns a NUL-terminated static string or null.
                    let text = unsafe { std::ffi::CStr::from_ptr(s as *const std::ffi::c_char) };
                    assert!(!text.to_bytes().is_empty(), "glGetString returned an empty string, {}", fz.context());
                }
            }
            9 => {
                call!(fz, glIsEnabled(cap = fz.gl_enum()));
            }
            _ => fz.read_pixels(),
        }
    }

    /// glReadPixels into a buffer of exactly the size the pack state and the arguments call for.
    fn read_pixels(&mut self) {
        let (x, y) = (self.rng.below(60) as i32 - 20, self.rng.below(60) as i32 - 20);
        let (w, h) = (self.size().min(64), self.size().min(64));
        let format = if self.rng.one_in(8) {
            self.gl_enum()
        } else {
            self.rng.pick(&[GL_RGBA, GL_RGB, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX])
        };
        let ty = if self.rng.one_in(8) {
            self.gl_enum()
        } else {
            self.rng.pick(&[GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT])
        };
        let Some(bytes) = pack_size(w, h, format, ty) else { return };
        let out: *mut c_void = self.out(bytes);
        let fz = self;
        call!(fz, glReadPixels(x = x, y = y, w = w, h = h, format = format, ty = ty, out = out));
        fz.check_guard(bytes, "glReadPixels");
    }

    fn glut_call(&mut self) {
        let fz = self;
        match fz.rng.below(28) {
            0 => call!(fz, glutSolidSphere(r = fz.double(), s = fz.detail(), t = fz.detail())),
            1 => call!(fz, glutWireSphere(r = fz.double(), s = fz.detail(), t = fz.detail())),
            2 => call!(fz, glutSolidCone(b = fz.double(), h = fz.double(), s = fz.detail(), t = fz.detail())),
            3 => call!(fz, glutWireCone(b = fz.double(), h = fz.double(), s = fz.detail(), t = fz.detail())),
            4 => call!(fz, glutSolidTorus(i = fz.double(), o = fz.double(), s = fz.detail(), r = fz.detail())),
            5 => call!(fz, glutWireTorus(i = fz.double(), o = fz.double(), s = fz.detail(), r = fz.detail())),
            6 => call!(fz, glutSolidCylinder(r = fz.double(), h = fz.double(), s = fz.detail(), t = fz.detail())),
            7 => call!(fz, glutSolidCube(s = fz.double())),
            8 => call!(fz, glutWireCube(s = fz.double())),
            9 => call!(fz, glutSolidTeapot(s = fz.double())),
            10 => call!(fz, glutWireTeapot(s = fz.double())),
            11 => call!(fz, glutSolidTeacup(s = fz.double())),
            12 => call!(fz, glutSolidIcosahedron()),
            13 => call!(fz, glutWireDodecahedron()),
            14 => call!(fz, glutSolidRhombicDodecahedron()),
            15 => call!(fz, glutSolidSierpinskiSponge(l = fz.detail() / 8, o = fz.doubles() as *mut f64, s = fz.double())),
            16 => call!(fz, glutWireSierpinskiSponge(l = fz.detail() / 8, o = fz.doubles() as *mut f64, s = fz.double())),
            17 => call!(fz, glutSolidOctahedron()),
            18 => call!(fz, glutWireTetrahedron()),
            19 => {
                call!(fz, glutGet(w = fz.gl_enum()));
            }
            20 => {
                call!(fz, glutDeviceGet(w = fz.gl_enum()));
                call!(fz, glutGetModifiers());
            }
            21 => {
                let name: *const std::ffi::c_char = if fz.rng.one_in(2) { std::ptr::null() } else { c"GL_WIN_phong_shading".as_ptr() };
                call!(fz, glutExtensionSupported(name = name));
            }
            22 => call!(fz, glutPostRedisplay()),
            23 => {
                call!(fz, glutBitmapCharacter(f = fz.font(), c = fz.int()));
                call!(fz, glutStrokeCharacter(f = fz.font(), c = fz.int()));
            }
            24 => {
                call!(fz, glutBitmapString(f = fz.font(), t = fz.text()));
                call!(fz, glutStrokeString(f = fz.font(), t = fz.text()));
            }
            25 => {
                call!(fz, glutBitmapLength(f = fz.font(), t = fz.text()));
                call!(fz, glutStrokeLengthf(f = fz.font(), t = fz.text()));
                call!(fz, glutBitmapWidth(f = fz.font(), c = fz.int()));
                call!(fz, glutStrokeWidthf(f = fz.font(), c = fz.int()));
            }
            26 => {
                call!(fz, glutBitmapHeight(f = fz.font()));
                call!(fz, glutStrokeHeight(f = fz.font()));
            }
            _ => call!(fz, glutSolidTeaspoon(s = fz.double())),
        }
    }

    /// Calls that were stubs when the fuzzer was written (blending, polygon mode, arrays, raster
    /// position, edge flags, attributes): with any arguments they must not crash or hang.
    /// glDrawArrays here may meet client arrays enabled with no pointer set (any count), or the
    /// harness's own (then only elements that exist).
    fn later_features_call(&mut self) {
        let fz = self;
        match fz.rng.below(6) {
            0 => call!(fz, glBlendFunc(s = fz.gl_enum(), d = fz.gl_enum())),
            1 => call!(fz, glPolygonMode(f = fz.gl_enum(), m = fz.gl_enum())),
            2 if ARRAYS_POINTED.get() => {
                let first = fz.rng.below(ARRAY_ELEMENTS as u64) as i32;
                let count = fz.rng.below(ARRAY_ELEMENTS as u64 - first as u64 + 1) as i32;
                call!(fz, glDrawArrays(m = fz.gl_enum(), first = first, count = count))
            }
            2 => call!(fz, glDrawArrays(m = fz.gl_enum(), first = fz.int(), count = fz.size())),
            3 => call!(fz, glRasterPos3f(x = fz.float(), y = fz.float(), z = fz.float())),
            4 => call!(fz, glEdgeFlag(f = fz.boolean())),
            _ => call!(fz, glPushAttrib(mask = fz.bitfield())),
        }
    }
}

/// Capacity of the selection and feedback buffer, in words.
const RENDER_BUFFER: usize = 512;
const GUARD_WORD: u32 = u32::from_ne_bytes([GUARD_BYTE; 4]);
/// The largest client image the harness maps (the unpack state may ask for gigabytes).
const MAX_CLIENT_IMAGE: usize = 1 << 24;
/// Elements of the harness's client arrays.
const ARRAY_ELEMENTS: usize = 96;

thread_local! {
    /// A pointer call gave some context a fuzzer's client arrays: from then on a draw may read
    /// them, so it names only elements that exist (reading past a client array is the
    /// program's fault in any GL). One flag for the fuzzer and its callbacks' one, since each
    /// may draw from arrays the other gave a window's context (all have ARRAY_ELEMENTS).
    static ARRAYS_POINTED: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// What the client arrays point at, kept for the whole run (GL reads them at draw time). The
/// vertex array has room for four floats per element, the colour array four bytes.
struct ClientArrays {
    vertices: Vec<f32>,
    colors: Vec<u8>,
    indices: Vec<u16>,
}

impl ClientArrays {
    fn new() -> ClientArrays {
        let mut rng = Rng::new(11);
        ClientArrays {
            vertices: (0..ARRAY_ELEMENTS * 4).map(|_| rng.uniform(-1.2, 1.2) as f32).collect(),
            colors: (0..ARRAY_ELEMENTS * 4).map(|_| rng.next() as u8).collect(),
            indices: (0..ARRAY_ELEMENTS).map(|_| rng.below(ARRAY_ELEMENTS as u64) as u16).collect(),
        }
    }
}

/// A client image of random bytes that ends where an unreadable page begins, so that a call
/// reading past the size GL gives it faults at once instead of reading stale memory.
struct GuardPaged {
    mapping: *mut u8,
    mapped: usize,
    data: *const u8,
}

impl GuardPaged {
    /// None when `bytes` is more than the harness maps.
    fn new(bytes: usize, rng: &mut Rng) -> Option<GuardPaged> {
        if bytes > MAX_CLIENT_IMAGE {
            return None;
        }
        let page = 4096;
        let mapped = bytes.div_ceil(page) * page + page;
        // SAFETY: a fresh private anonymous mapping, its last page made unreadable.
        unsafe {
            let mapping = libc::mmap(std::ptr::null_mut(), mapped, libc::PROT_READ | libc::PROT_WRITE, libc::MAP_PRIVATE | libc::MAP_ANONYMOUS, -1, 0);
            assert!(mapping != libc::MAP_FAILED, "mmap of {mapped} bytes");
            let mapping = mapping as *mut u8;
            assert_eq!(libc::mprotect(mapping.add(mapped - page) as *mut c_void, page, libc::PROT_NONE), 0);
            let data = mapping.add(mapped - page - bytes);
            for i in 0..bytes {
                *data.add(i) = rng.next() as u8;
            }
            Some(GuardPaged { mapping, mapped, data })
        }
    }

    fn as_ptr(&self) -> *const u8 {
        self.data
    }
}

impl Drop for GuardPaged {
    fn drop(&mut self) {
        // SAFETY: the mapping `new` made.
        unsafe { libc::munmap(self.mapping as *mut c_void, self.mapped) };
    }
}

/// The bytes glDrawPixels or glBitmap reads for the current unpack state (GL 1.5 section
/// 3.6.4); an invalid format or type gets room for the largest pixel.
fn unpack_size(w: i32, h: i32, format: GLenum, ty: GLenum) -> Option<usize> {
    if w <= 0 || h <= 0 {
        return Some(0);
    }
    // Between glBegin and glEnd glGet answers nothing (GL_INVALID_OPERATION), so the size is
    // unknown and the call is not made.
    let unpack = |pname| {
        let mut v = -1;
        unsafe { glGetIntegerv(pname, &mut v) };
        (v >= 0).then_some(v as usize)
    };
    let (alignment, row_length) = (unpack(GL_UNPACK_ALIGNMENT)?.max(1), unpack(GL_UNPACK_ROW_LENGTH)?);
    let (skip_rows, skip_pixels) = (unpack(GL_UNPACK_SKIP_ROWS)?, unpack(GL_UNPACK_SKIP_PIXELS)?);
    let row_pixels = if row_length > 0 { row_length } else { w as usize };
    if ty == GL_BITMAP {
        let row_bytes = row_pixels.div_ceil(8 * alignment) * alignment;
        return Some((skip_rows + h as usize - 1).saturating_mul(row_bytes).saturating_add((skip_pixels + w as usize).div_ceil(8)));
    }
    let components = match format {
        GL_RGBA | GL_BGRA => 4,
        GL_RGB => 3,
        _ => 1,
    };
    let pixel_bytes = match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => components,
        GL_UNSIGNED_SHORT | GL_SHORT => 2 * components,
        GL_UNSIGNED_SHORT_5_6_5 => 2,
        _ => 4 * components,
    };
    let row_bytes = row_pixels.saturating_mul(pixel_bytes).div_ceil(alignment) * alignment;
    Some((skip_rows + h as usize - 1).saturating_mul(row_bytes).saturating_add((skip_pixels + w as usize).saturating_mul(pixel_bytes)))
}

/// Runs `f` with an output buffer of `bytes` (plus the guard) and checks the guard after.
fn self_checked(fz: &mut Fuzzer, bytes: usize, f: impl FnOnce(&mut Fuzzer, *mut u8)) {
    let out = fz.out::<u8>(bytes);
    f(fz, out);
    fz.check_guard(bytes, fz.recent.last().copied().unwrap_or("a query"));
}

/// The bytes glReadPixels may write for the current pack state (GL 1.5 section 4.3.2), or None
/// when that is more than this harness wants to allocate. Invalid formats and types get room
/// for the largest pixel, so that an implementation wrongly accepting them is still caught by
/// its guard only if it writes far out of bounds.
fn pack_size(w: i32, h: i32, format: GLenum, ty: GLenum) -> Option<usize> {
    if w <= 0 || h <= 0 {
        return Some(0);
    }
    let components = match format {
        GL_RGBA => 4,
        GL_RGB => 3,
        GL_LUMINANCE_ALPHA => 2,
        GL_RED | GL_GREEN | GL_BLUE | GL_ALPHA | GL_LUMINANCE | GL_DEPTH_COMPONENT | GL_STENCIL_INDEX => 1,
        _ => 4,
    };
    let component_bytes = match ty {
        GL_UNSIGNED_BYTE | GL_BYTE => 1,
        GL_UNSIGNED_SHORT | GL_SHORT => 2,
        _ => 4,
    };
    let pack = |pname| {
        let mut v = 0;
        unsafe { glGetIntegerv(pname, &mut v) };
        v as usize
    };
    let (alignment, row_length) = (pack(GL_PACK_ALIGNMENT).max(1), pack(GL_PACK_ROW_LENGTH));
    let (skip_rows, skip_pixels) = (pack(GL_PACK_SKIP_ROWS), pack(GL_PACK_SKIP_PIXELS));
    let pixel_bytes = components * component_bytes;
    let row_pixels = if row_length > 0 { row_length } else { w as usize };
    let row_bytes = (row_pixels * pixel_bytes).div_ceil(alignment) * alignment;
    let bytes = (skip_rows + h as usize - 1) * row_bytes + (skip_pixels + w as usize) * pixel_bytes;
    (bytes <= 1 << 24).then_some(bytes)
}

/// Puts every piece of state a clean draw depends on back to GL's initial values, through the
/// C ABI; errors the resetting calls record are read and dropped.
fn reset_state() {
    {
        glEnd();
        glEndList();
        glRenderMode(GL_RENDER);
        for mode in [GL_TEXTURE, GL_PROJECTION, GL_MODELVIEW] {
            glMatrixMode(mode);
            for _ in 0..40 {
                glPopMatrix();
            }
            glLoadIdentity();
        }
        for cap in [
            GL_DEPTH_TEST, GL_CULL_FACE, GL_LIGHTING, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_COLOR_MATERIAL,
            GL_SCISSOR_TEST, GL_BLEND, GL_ALPHA_TEST, GL_TEXTURE_2D, GL_STENCIL_TEST, GL_POLYGON_OFFSET_FILL,
            GL_POLYGON_STIPPLE, GL_FOG, GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4,
            GL_CLIP_PLANE5, GL_COLOR_LOGIC_OP,
        ] {
            glDisable(cap);
        }
        glViewport(0, 0, WIDTH, HEIGHT);
        glDepthRange(0.0, 1.0);
        glDepthFunc(GL_LESS);
        glColorMask(1, 1, 1, 1);
        glDepthMask(1);
        glShadeModel(GL_SMOOTH);
        glFrontFace(GL_CCW);
        glLineWidth(1.0);
        glPointSize(1.0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glListBase(0);
        for (pname, value) in [(GL_PACK_ALIGNMENT, 4), (GL_PACK_ROW_LENGTH, 0), (GL_PACK_SKIP_ROWS, 0), (GL_PACK_SKIP_PIXELS, 0), (GL_PACK_SWAP_BYTES, 0)] {
            glPixelStorei(pname, value);
        }
        glClearColor(0.0, 0.0, 0.0, 0.0);
        glClearDepth(1.0);
        for _ in 0..8 {
            glGetError();
        }
    }
}

/// What a clean draw leaves: colour and depth of every pixel.
#[derive(PartialEq)]
struct Frame {
    color: Vec<u8>,
    depth: Vec<u32>,
}

/// Clears, then draws a smooth triangle under a perspective projection and a depth-tested flat
/// rectangle through it, and reads the result back.
fn clean_draw() -> Frame {
    unsafe {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glTranslatef(0.0, 0.0, -2.0);
        glEnable(GL_DEPTH_TEST);
        glBegin(GL_TRIANGLES);
        glColor3f(1.0, 0.0, 0.0);
        glVertex3f(-1.5, -1.5, -1.0);
        glColor3f(0.0, 1.0, 0.0);
        glVertex3f(1.5, -1.5, 1.0);
        glColor3f(0.0, 0.0, 1.0);
        glVertex3f(0.0, 1.5, 0.0);
        glEnd();
        glColor4f(0.25, 0.5, 0.75, 1.0);
        glRectf(-0.6, -0.6, 0.6, 0.6);
        let pixels = (WIDTH * HEIGHT) as usize;
        let mut frame = Frame { color: vec![0; pixels * 4], depth: vec![0; pixels] };
        glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, frame.color.as_mut_ptr() as *mut c_void);
        glReadPixels(0, 0, WIDTH, HEIGHT, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, frame.depth.as_mut_ptr() as *mut c_void);
        frame
    }
}

/// Every value in the depth buffer fits its 24 bits.
fn depth_buffer_is_sound() -> bool {
    with_context(|c| c.framebuffer.depth.iter().all(|&d| d <= 0xFF_FFFF))
}

include!("windows.rs");
