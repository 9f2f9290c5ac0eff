//! The GL entry points glint's GLUT calls: those of the GL the windows are drawn with.
//!
//! Under glint they are glint's own functions; under the OSMesa reference backend
//! (`GLINT_BACKEND=osmesa`) they are Mesa's, looked up in the handle of Mesa's libOSMesa, so
//! GLUT shapes, text, frame capture and viewport setup go through the GL being compared. A
//! missing entry point is an error, never a fallback to glint's own: that would make a
//! comparison with Mesa compare glint with itself.

use crate::gl::types::*;
use crate::reference::BackendKind;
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

            /// glint's own entry points.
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
    get_string = glGetString: fn(GLenum) -> *const GLubyte;
}

/// The table of the GL `GLINT_BACKEND` chooses, made once; an error says what is missing.
pub fn gl() -> Result<&'static GlApi, String> {
    static GL: OnceLock<Result<GlApi, String>> = OnceLock::new();
    GL.get_or_init(|| match BackendKind::from_env()? {
        BackendKind::Glint => Ok(GlApi::builtin()),
        BackendKind::Osmesa => {
            let library = crate::reference::osmesa::preloaded()?.library();
            GlApi::resolve(&|name| library.symbol(name)).map_err(|e| format!("{e} ({})", library.path().display()))
        }
    })
    .as_ref()
    .map_err(Clone::clone)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_missing_entry_point_is_an_error_that_names_it() {
        let builtin = GlApi::builtin();
        let lookup = |name: &CStr| -> *mut c_void {
            if name == c"glNormal3fv" {
                std::ptr::null_mut()
            } else {
                builtin.begin as *mut c_void
            }
        };
        let error = GlApi::resolve(&lookup).err().expect("refused");
        assert!(error.contains("glNormal3fv"), "{error}");
    }
}
