//! The GLUT constants of freeglut's headers (freeglut_std.h and freeglut_ext.h): facts of the
//! GLUT ABI, written by cbindgen into `include/GL/glut.h` as #defines. Each group has the C type
//! of the parameter it is passed as, so Rust code can use them without casts.
//!
//! The font handles (GLUT_BITMAP_9_BY_15 ...) are addresses of data symbols, not constants; see
//! [`super::font_handles`].

use crate::gl::types::GLenum;
use std::os::raw::{c_int, c_uint};

/// What glutGetProcAddress returns: any function, to be cast by the caller.
pub type GLUTproc = Option<unsafe extern "C" fn()>;

// Header identity: freeglut 3.x, GLUT API version 4.
pub const FREEGLUT: c_int = 1;
pub const GLUT_API_VERSION: c_int = 4;
pub const GLUT_XLIB_IMPLEMENTATION: c_int = 13;
pub const FREEGLUT_VERSION_2_0: c_int = 1;

// Special keys, as passed to glutSpecialFunc callbacks.
pub const GLUT_KEY_F1: c_int = 0x0001;
pub const GLUT_KEY_F2: c_int = 0x0002;
pub const GLUT_KEY_F3: c_int = 0x0003;
pub const GLUT_KEY_F4: c_int = 0x0004;
pub const GLUT_KEY_F5: c_int = 0x0005;
pub const GLUT_KEY_F6: c_int = 0x0006;
pub const GLUT_KEY_F7: c_int = 0x0007;
pub const GLUT_KEY_F8: c_int = 0x0008;
pub const GLUT_KEY_F9: c_int = 0x0009;
pub const GLUT_KEY_F10: c_int = 0x000A;
pub const GLUT_KEY_F11: c_int = 0x000B;
pub const GLUT_KEY_F12: c_int = 0x000C;
pub const GLUT_KEY_LEFT: c_int = 0x0064;
pub const GLUT_KEY_UP: c_int = 0x0065;
pub const GLUT_KEY_RIGHT: c_int = 0x0066;
pub const GLUT_KEY_DOWN: c_int = 0x0067;
pub const GLUT_KEY_PAGE_UP: c_int = 0x0068;
pub const GLUT_KEY_PAGE_DOWN: c_int = 0x0069;
pub const GLUT_KEY_HOME: c_int = 0x006A;
pub const GLUT_KEY_END: c_int = 0x006B;
pub const GLUT_KEY_INSERT: c_int = 0x006C;
pub const GLUT_KEY_NUM_LOCK: c_int = 0x006D;
pub const GLUT_KEY_BEGIN: c_int = 0x006E;
pub const GLUT_KEY_DELETE: c_int = 0x006F;
pub const GLUT_KEY_SHIFT_L: c_int = 0x0070;
pub const GLUT_KEY_SHIFT_R: c_int = 0x0071;
pub const GLUT_KEY_CTRL_L: c_int = 0x0072;
pub const GLUT_KEY_CTRL_R: c_int = 0x0073;
pub const GLUT_KEY_ALT_L: c_int = 0x0074;
pub const GLUT_KEY_ALT_R: c_int = 0x0075;
pub const GLUT_KEY_SUPER_L: c_int = 0x0076;
pub const GLUT_KEY_SUPER_R: c_int = 0x0077;

// Mouse buttons and button states (glutMouseFunc), entry states (glutEntryFunc).
pub const GLUT_LEFT_BUTTON: c_int = 0x0000;
pub const GLUT_MIDDLE_BUTTON: c_int = 0x0001;
pub const GLUT_RIGHT_BUTTON: c_int = 0x0002;
pub const GLUT_DOWN: c_int = 0x0000;
pub const GLUT_UP: c_int = 0x0001;
pub const GLUT_LEFT: c_int = 0x0000;
pub const GLUT_ENTERED: c_int = 0x0001;

// Display mode bits for glutInitDisplayMode.
pub const GLUT_RGB: c_uint = 0x0000;
pub const GLUT_RGBA: c_uint = 0x0000;
pub const GLUT_INDEX: c_uint = 0x0001;
pub const GLUT_SINGLE: c_uint = 0x0000;
pub const GLUT_DOUBLE: c_uint = 0x0002;
pub const GLUT_ACCUM: c_uint = 0x0004;
pub const GLUT_ALPHA: c_uint = 0x0008;
pub const GLUT_DEPTH: c_uint = 0x0010;
pub const GLUT_STENCIL: c_uint = 0x0020;
pub const GLUT_MULTISAMPLE: c_uint = 0x0080;
pub const GLUT_STEREO: c_uint = 0x0100;
pub const GLUT_LUMINANCE: c_uint = 0x0200;
pub const GLUT_AUX: c_uint = 0x1000;
pub const GLUT_AUX1: c_uint = 0x1000;
pub const GLUT_AUX2: c_uint = 0x2000;
pub const GLUT_AUX3: c_uint = 0x4000;
pub const GLUT_AUX4: c_uint = 0x8000;
pub const GLUT_CAPTIONLESS: c_uint = 0x0400;
pub const GLUT_BORDERLESS: c_uint = 0x0800;
pub const GLUT_SRGB: c_uint = 0x1000;

// Menu usage, visibility and window status callback values.
pub const GLUT_MENU_NOT_IN_USE: c_int = 0x0000;
pub const GLUT_MENU_IN_USE: c_int = 0x0001;
pub const GLUT_NOT_VISIBLE: c_int = 0x0000;
pub const GLUT_VISIBLE: c_int = 0x0001;
pub const GLUT_HIDDEN: c_int = 0x0000;
pub const GLUT_FULLY_RETAINED: c_int = 0x0001;
pub const GLUT_PARTIALLY_RETAINED: c_int = 0x0002;
pub const GLUT_FULLY_COVERED: c_int = 0x0003;

// Queries for glutGet, glutDeviceGet, glutLayerGet, glutVideoResizeGet, and options for glutSetOption.
pub const GLUT_WINDOW_X: GLenum = 0x0064;
pub const GLUT_WINDOW_Y: GLenum = 0x0065;
pub const GLUT_WINDOW_WIDTH: GLenum = 0x0066;
pub const GLUT_WINDOW_HEIGHT: GLenum = 0x0067;
pub const GLUT_WINDOW_BUFFER_SIZE: GLenum = 0x0068;
pub const GLUT_WINDOW_STENCIL_SIZE: GLenum = 0x0069;
pub const GLUT_WINDOW_DEPTH_SIZE: GLenum = 0x006A;
pub const GLUT_WINDOW_RED_SIZE: GLenum = 0x006B;
pub const GLUT_WINDOW_GREEN_SIZE: GLenum = 0x006C;
pub const GLUT_WINDOW_BLUE_SIZE: GLenum = 0x006D;
pub const GLUT_WINDOW_ALPHA_SIZE: GLenum = 0x006E;
pub const GLUT_WINDOW_ACCUM_RED_SIZE: GLenum = 0x006F;
pub const GLUT_WINDOW_ACCUM_GREEN_SIZE: GLenum = 0x0070;
pub const GLUT_WINDOW_ACCUM_BLUE_SIZE: GLenum = 0x0071;
pub const GLUT_WINDOW_ACCUM_ALPHA_SIZE: GLenum = 0x0072;
pub const GLUT_WINDOW_DOUBLEBUFFER: GLenum = 0x0073;
pub const GLUT_WINDOW_RGBA: GLenum = 0x0074;
pub const GLUT_WINDOW_PARENT: GLenum = 0x0075;
pub const GLUT_WINDOW_NUM_CHILDREN: GLenum = 0x0076;
pub const GLUT_WINDOW_COLORMAP_SIZE: GLenum = 0x0077;
pub const GLUT_WINDOW_NUM_SAMPLES: GLenum = 0x0078;
pub const GLUT_WINDOW_STEREO: GLenum = 0x0079;
pub const GLUT_WINDOW_CURSOR: GLenum = 0x007A;
pub const GLUT_SCREEN_WIDTH: GLenum = 0x00C8;
pub const GLUT_SCREEN_HEIGHT: GLenum = 0x00C9;
pub const GLUT_SCREEN_WIDTH_MM: GLenum = 0x00CA;
pub const GLUT_SCREEN_HEIGHT_MM: GLenum = 0x00CB;
pub const GLUT_MENU_NUM_ITEMS: GLenum = 0x012C;
pub const GLUT_DISPLAY_MODE_POSSIBLE: GLenum = 0x0190;
pub const GLUT_INIT_WINDOW_X: GLenum = 0x01F4;
pub const GLUT_INIT_WINDOW_Y: GLenum = 0x01F5;
pub const GLUT_INIT_WINDOW_WIDTH: GLenum = 0x01F6;
pub const GLUT_INIT_WINDOW_HEIGHT: GLenum = 0x01F7;
pub const GLUT_INIT_DISPLAY_MODE: GLenum = 0x01F8;
pub const GLUT_ELAPSED_TIME: GLenum = 0x02BC;
pub const GLUT_WINDOW_FORMAT_ID: GLenum = 0x007B;
pub const GLUT_HAS_KEYBOARD: GLenum = 0x0258;
pub const GLUT_HAS_MOUSE: GLenum = 0x0259;
pub const GLUT_HAS_SPACEBALL: GLenum = 0x025A;
pub const GLUT_HAS_DIAL_AND_BUTTON_BOX: GLenum = 0x025B;
pub const GLUT_HAS_TABLET: GLenum = 0x025C;
pub const GLUT_NUM_MOUSE_BUTTONS: GLenum = 0x025D;
pub const GLUT_NUM_SPACEBALL_BUTTONS: GLenum = 0x025E;
pub const GLUT_NUM_BUTTON_BOX_BUTTONS: GLenum = 0x025F;
pub const GLUT_NUM_DIALS: GLenum = 0x0260;
pub const GLUT_NUM_TABLET_BUTTONS: GLenum = 0x0261;
pub const GLUT_DEVICE_IGNORE_KEY_REPEAT: GLenum = 0x0262;
pub const GLUT_DEVICE_KEY_REPEAT: GLenum = 0x0263;
pub const GLUT_HAS_JOYSTICK: GLenum = 0x0264;
pub const GLUT_OWNS_JOYSTICK: GLenum = 0x0265;
pub const GLUT_JOYSTICK_BUTTONS: GLenum = 0x0266;
pub const GLUT_JOYSTICK_AXES: GLenum = 0x0267;
pub const GLUT_JOYSTICK_POLL_RATE: GLenum = 0x0268;
pub const GLUT_OVERLAY_POSSIBLE: GLenum = 0x0320;
pub const GLUT_LAYER_IN_USE: GLenum = 0x0321;
pub const GLUT_HAS_OVERLAY: GLenum = 0x0322;
pub const GLUT_TRANSPARENT_INDEX: GLenum = 0x0323;
pub const GLUT_NORMAL_DAMAGED: GLenum = 0x0324;
pub const GLUT_OVERLAY_DAMAGED: GLenum = 0x0325;
pub const GLUT_VIDEO_RESIZE_POSSIBLE: GLenum = 0x0384;
pub const GLUT_VIDEO_RESIZE_IN_USE: GLenum = 0x0385;
pub const GLUT_VIDEO_RESIZE_X_DELTA: GLenum = 0x0386;
pub const GLUT_VIDEO_RESIZE_Y_DELTA: GLenum = 0x0387;
pub const GLUT_VIDEO_RESIZE_WIDTH_DELTA: GLenum = 0x0388;
pub const GLUT_VIDEO_RESIZE_HEIGHT_DELTA: GLenum = 0x0389;
pub const GLUT_VIDEO_RESIZE_X: GLenum = 0x038A;
pub const GLUT_VIDEO_RESIZE_Y: GLenum = 0x038B;
pub const GLUT_VIDEO_RESIZE_WIDTH: GLenum = 0x038C;
pub const GLUT_VIDEO_RESIZE_HEIGHT: GLenum = 0x038D;
pub const GLUT_INIT_STATE: GLenum = 0x007C;
pub const GLUT_ACTION_ON_WINDOW_CLOSE: GLenum = 0x01F9;
pub const GLUT_WINDOW_BORDER_WIDTH: GLenum = 0x01FA;
pub const GLUT_WINDOW_BORDER_HEIGHT: GLenum = 0x01FB;
pub const GLUT_WINDOW_HEADER_HEIGHT: GLenum = 0x01FB;
pub const GLUT_VERSION: GLenum = 0x01FC;
pub const GLUT_RENDERING_CONTEXT: GLenum = 0x01FD;
pub const GLUT_DIRECT_RENDERING: GLenum = 0x01FE;
pub const GLUT_FULL_SCREEN: GLenum = 0x01FF;
pub const GLUT_SKIP_STALE_MOTION_EVENTS: GLenum = 0x0204;
pub const GLUT_GEOMETRY_VISUALIZE_NORMALS: GLenum = 0x0205;
pub const GLUT_STROKE_FONT_DRAW_JOIN_DOTS: GLenum = 0x0206;
pub const GLUT_ALLOW_NEGATIVE_WINDOW_POSITION: GLenum = 0x0207;
pub const GLUT_WINDOW_SRGB: GLenum = 0x007D;
pub const GLUT_INIT_MAJOR_VERSION: GLenum = 0x0200;
pub const GLUT_INIT_MINOR_VERSION: GLenum = 0x0201;
pub const GLUT_INIT_FLAGS: GLenum = 0x0202;
pub const GLUT_INIT_PROFILE: GLenum = 0x0203;

// Layers for glutUseLayer.
pub const GLUT_NORMAL: GLenum = 0x0000;
pub const GLUT_OVERLAY: GLenum = 0x0001;

// Modifier bits returned by glutGetModifiers.
pub const GLUT_ACTIVE_SHIFT: c_int = 0x0001;
pub const GLUT_ACTIVE_CTRL: c_int = 0x0002;
pub const GLUT_ACTIVE_ALT: c_int = 0x0004;
pub const GLUT_ACTIVE_SUPER: c_int = 0x0008;

// Cursor shapes for glutSetCursor.
pub const GLUT_CURSOR_RIGHT_ARROW: c_int = 0x0000;
pub const GLUT_CURSOR_LEFT_ARROW: c_int = 0x0001;
pub const GLUT_CURSOR_INFO: c_int = 0x0002;
pub const GLUT_CURSOR_DESTROY: c_int = 0x0003;
pub const GLUT_CURSOR_HELP: c_int = 0x0004;
pub const GLUT_CURSOR_CYCLE: c_int = 0x0005;
pub const GLUT_CURSOR_SPRAY: c_int = 0x0006;
pub const GLUT_CURSOR_WAIT: c_int = 0x0007;
pub const GLUT_CURSOR_TEXT: c_int = 0x0008;
pub const GLUT_CURSOR_CROSSHAIR: c_int = 0x0009;
pub const GLUT_CURSOR_UP_DOWN: c_int = 0x000A;
pub const GLUT_CURSOR_LEFT_RIGHT: c_int = 0x000B;
pub const GLUT_CURSOR_TOP_SIDE: c_int = 0x000C;
pub const GLUT_CURSOR_BOTTOM_SIDE: c_int = 0x000D;
pub const GLUT_CURSOR_LEFT_SIDE: c_int = 0x000E;
pub const GLUT_CURSOR_RIGHT_SIDE: c_int = 0x000F;
pub const GLUT_CURSOR_TOP_LEFT_CORNER: c_int = 0x0010;
pub const GLUT_CURSOR_TOP_RIGHT_CORNER: c_int = 0x0011;
pub const GLUT_CURSOR_BOTTOM_RIGHT_CORNER: c_int = 0x0012;
pub const GLUT_CURSOR_BOTTOM_LEFT_CORNER: c_int = 0x0013;
pub const GLUT_CURSOR_INHERIT: c_int = 0x0064;
pub const GLUT_CURSOR_NONE: c_int = 0x0065;
pub const GLUT_CURSOR_FULL_CROSSHAIR: c_int = 0x0066;

// Color components for glutGetColor / glutSetColor.
pub const GLUT_RED: c_int = 0x0000;
pub const GLUT_GREEN: c_int = 0x0001;
pub const GLUT_BLUE: c_int = 0x0002;

// Key repeat modes for glutSetKeyRepeat.
pub const GLUT_KEY_REPEAT_OFF: c_int = 0x0000;
pub const GLUT_KEY_REPEAT_ON: c_int = 0x0001;
pub const GLUT_KEY_REPEAT_DEFAULT: c_int = 0x0002;

// Joystick button bits.
pub const GLUT_JOYSTICK_BUTTON_A: c_uint = 0x0001;
pub const GLUT_JOYSTICK_BUTTON_B: c_uint = 0x0002;
pub const GLUT_JOYSTICK_BUTTON_C: c_uint = 0x0004;
pub const GLUT_JOYSTICK_BUTTON_D: c_uint = 0x0008;

// Queries for glutGameModeGet.
pub const GLUT_GAME_MODE_ACTIVE: GLenum = 0x0000;
pub const GLUT_GAME_MODE_POSSIBLE: GLenum = 0x0001;
pub const GLUT_GAME_MODE_WIDTH: GLenum = 0x0002;
pub const GLUT_GAME_MODE_HEIGHT: GLenum = 0x0003;
pub const GLUT_GAME_MODE_PIXEL_DEPTH: GLenum = 0x0004;
pub const GLUT_GAME_MODE_REFRESH_RATE: GLenum = 0x0005;
pub const GLUT_GAME_MODE_DISPLAY_CHANGED: GLenum = 0x0006;

// Values for the GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_RENDERING_CONTEXT and GLUT_DIRECT_RENDERING options.
pub const GLUT_ACTION_EXIT: c_int = 0;
pub const GLUT_ACTION_GLUTMAINLOOP_RETURNS: c_int = 1;
pub const GLUT_ACTION_CONTINUE_EXECUTION: c_int = 2;
pub const GLUT_CREATE_NEW_CONTEXT: c_int = 0;
pub const GLUT_USE_CURRENT_CONTEXT: c_int = 1;
pub const GLUT_FORCE_INDIRECT_CONTEXT: c_int = 0;
pub const GLUT_ALLOW_DIRECT_CONTEXT: c_int = 1;
pub const GLUT_TRY_DIRECT_CONTEXT: c_int = 2;
pub const GLUT_FORCE_DIRECT_CONTEXT: c_int = 3;

// Context flags and profiles for glutInitContextFlags / glutInitContextProfile.
pub const GLUT_DEBUG: c_int = 0x0001;
pub const GLUT_FORWARD_COMPATIBLE: c_int = 0x0002;
pub const GLUT_CORE_PROFILE: c_int = 0x0001;
pub const GLUT_COMPATIBILITY_PROFILE: c_int = 0x0002;

// Spaceball buttons.
pub const GLUT_SPACEBALL_BUTTON_A: c_int = 0x0001;
pub const GLUT_SPACEBALL_BUTTON_B: c_int = 0x0002;
pub const GLUT_SPACEBALL_BUTTON_C: c_int = 0x0004;
pub const GLUT_SPACEBALL_BUTTON_D: c_int = 0x0008;
pub const GLUT_SPACEBALL_BUTTON_E: c_int = 0x0010;

// Application status values for glutAppStatusFunc callbacks.
pub const GLUT_APPSTATUS_PAUSE: c_int = 0x0001;
pub const GLUT_APPSTATUS_RESUME: c_int = 0x0002;

// Multi-pointer callbacks (glutMultiButtonFunc ...) are available.
pub const GLUT_HAS_MULTI: c_int = 1;
