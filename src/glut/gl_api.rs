//! The GL entry points glint's GLUT calls, looked up by name in the process's global symbol scope.
//!
//! GLUT never calls glint's GL functions directly: it calls whatever GL the program is linked to.
//! Under glint that resolves to glint's own exports; under the OSMesa reference backend
//! (`GLINT_BACKEND=osmesa`, where libOSMesa is preloaded) the same lookup finds OSMesa's, so
//! GLUT shapes, frame capture and viewport setup go through the GL being compared.

use crate::gl::types::*;
use std::ffi::{c_void, CStr};
use std::sync::OnceLock;

macro_rules! gl_api_table {
    ($($field:ident = $name:ident : fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// Function pointers into the current GL.
        #[derive(Clone, Copy)]
        pub struct GlApi {
            $(pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        impl GlApi {
            /// Resolves every entry point with `lookup`, naming the first one that is missing.
            pub fn resolve(lookup: &dyn Fn(&CStr) -> *mut c_void) -> Result<GlApi, String> {
                Ok(GlApi {
                    $($field: {
                        let name = CStr::from_bytes_with_nul(concat!(stringify!($name), "\0").as_bytes())
                            .map_err(|e| e.to_string())?;
                        let ptr = lookup(name);
                        if ptr.is_null() {
                            return Err(format!("the GL in use has no {}", stringify!($name)));
                        }
                        // SAFETY: the symbol has this C signature in every GL 1.x implementation.
                        unsafe { std::mem::transmute::<*mut c_void, unsafe extern "C" fn($($arg),*) $(-> $ret)?>(ptr) }
                    },)*
                })
            }

            /// glint's own entry points, for code running inside a Rust process (the `glint`
            /// command, Rust tests), where the C symbols are not in the dynamic symbol table.
            pub fn builtin() -> GlApi {
                GlApi { $($field: crate::abi::gl::$name,)* }
            }
        }
    };
}

gl_api_table! {
    begin = glBegin: fn(GLenum);
    end = glEnd: fn();
    vertex3f = glVertex3f: fn(GLfloat, GLfloat, GLfloat);
    vertex3d = glVertex3d: fn(GLdouble, GLdouble, GLdouble);
    vertex3fv = glVertex3fv: fn(*const GLfloat);
    vertex3dv = glVertex3dv: fn(*const GLdouble);
    normal3f = glNormal3f: fn(GLfloat, GLfloat, GLfloat);
    normal3d = glNormal3d: fn(GLdouble, GLdouble, GLdouble);
    normal3fv = glNormal3fv: fn(*const GLfloat);
    normal3dv = glNormal3dv: fn(*const GLdouble);
    tex_coord2f = glTexCoord2f: fn(GLfloat, GLfloat);
    push_matrix = glPushMatrix: fn();
    pop_matrix = glPopMatrix: fn();
    translatef = glTranslatef: fn(GLfloat, GLfloat, GLfloat);
    translated = glTranslated: fn(GLdouble, GLdouble, GLdouble);
    rotatef = glRotatef: fn(GLfloat, GLfloat, GLfloat, GLfloat);
    scalef = glScalef: fn(GLfloat, GLfloat, GLfloat);
    scaled = glScaled: fn(GLdouble, GLdouble, GLdouble);
    front_face = glFrontFace: fn(GLenum);
    get_integerv = glGetIntegerv: fn(GLenum, *mut GLint);
    viewport = glViewport: fn(GLint, GLint, GLsizei, GLsizei);
    read_pixels = glReadPixels: fn(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, *mut c_void);
    pixel_storei = glPixelStorei: fn(GLenum, GLint);
    finish = glFinish: fn();
    flush = glFlush: fn();
    get_floatv = glGetFloatv: fn(GLenum, *mut GLfloat);
    tex_coord2fv = glTexCoord2fv: fn(*const GLfloat);
    tex_coord4fv = glTexCoord4fv: fn(*const GLfloat);
    disable_client_state = glDisableClientState: fn(GLenum);
    bitmap = glBitmap: fn(GLsizei, GLsizei, GLfloat, GLfloat, GLfloat, GLfloat, *const GLubyte);
    vertex2f = glVertex2f: fn(GLfloat, GLfloat);
}

static GL: OnceLock<GlApi> = OnceLock::new();

/// Resolves the table from the process's global scope (RTLD_DEFAULT) once; where glint's C
/// symbols are not exported (a Rust executable), glint's own functions are used directly.
pub fn gl() -> Result<&'static GlApi, String> {
    if let Some(api) = GL.get() {
        return Ok(api);
    }
    let api = GlApi::resolve(&|name| unsafe { libc::dlsym(libc::RTLD_DEFAULT, name.as_ptr()) })
        .unwrap_or_else(|_| GlApi::builtin());
    Ok(GL.get_or_init(|| api))
}
