//! glRasterPos in every form, glBitmap, glDrawPixels, glCopyPixels, glPixelZoom and
//! glPixelTransfer, all recorded in display lists (glBitmap's and glDrawPixels' images are read
//! when the call is made). Coordinates convert by value, missing ones default to z = 0, w = 1.

use super::super::dispatch::with_context;
use crate::gl::types::*;
use super::submit;
use crate::context::command::Command;
use glam::Vec4;

fn raster_pos(v: [f32; 4]) {
    submit!(Command::RasterPos { position: Vec4::from_array(v) })
}

/// Reads `N` coordinates of a vector form; a null pointer makes the call do nothing.
unsafe fn raster_pos_v<T: Copy + Into<f64>, const N: usize>(v: *const T) {
    if v.is_null() {
        return;
    }
    let a = std::ptr::read_unaligned(v as *const [T; N]);
    let mut p = [0.0, 0.0, 0.0, 1.0];
    for (slot, x) in p.iter_mut().zip(a) {
        *slot = x.into() as f32;
    }
    raster_pos(p)
}

#[no_mangle] pub extern "C" fn glRasterPos2s(x: GLshort, y: GLshort) { raster_pos([x as f32, y as f32, 0.0, 1.0]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos2sv(v: *const GLshort) { raster_pos_v::<GLshort, 2>(v) }
#[no_mangle] pub extern "C" fn glRasterPos2i(x: GLint, y: GLint) { raster_pos([x as f32, y as f32, 0.0, 1.0]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos2iv(v: *const GLint) { raster_pos_v::<GLint, 2>(v) }
#[no_mangle] pub extern "C" fn glRasterPos2f(x: GLfloat, y: GLfloat) { raster_pos([x as f32, y as f32, 0.0, 1.0]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos2fv(v: *const GLfloat) { raster_pos_v::<GLfloat, 2>(v) }
#[no_mangle] pub extern "C" fn glRasterPos2d(x: GLdouble, y: GLdouble) { raster_pos([x as f32, y as f32, 0.0, 1.0]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos2dv(v: *const GLdouble) { raster_pos_v::<GLdouble, 2>(v) }
#[no_mangle] pub extern "C" fn glRasterPos3s(x: GLshort, y: GLshort, z: GLshort) { raster_pos([x as f32, y as f32, z as f32, 1.0]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos3sv(v: *const GLshort) { raster_pos_v::<GLshort, 3>(v) }
#[no_mangle] pub extern "C" fn glRasterPos3i(x: GLint, y: GLint, z: GLint) { raster_pos([x as f32, y as f32, z as f32, 1.0]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos3iv(v: *const GLint) { raster_pos_v::<GLint, 3>(v) }
#[no_mangle] pub extern "C" fn glRasterPos3f(x: GLfloat, y: GLfloat, z: GLfloat) { raster_pos([x as f32, y as f32, z as f32, 1.0]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos3fv(v: *const GLfloat) { raster_pos_v::<GLfloat, 3>(v) }
#[no_mangle] pub extern "C" fn glRasterPos3d(x: GLdouble, y: GLdouble, z: GLdouble) { raster_pos([x as f32, y as f32, z as f32, 1.0]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos3dv(v: *const GLdouble) { raster_pos_v::<GLdouble, 3>(v) }
#[no_mangle] pub extern "C" fn glRasterPos4s(x: GLshort, y: GLshort, z: GLshort, w: GLshort) { raster_pos([x as f32, y as f32, z as f32, w as f32]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos4sv(v: *const GLshort) { raster_pos_v::<GLshort, 4>(v) }
#[no_mangle] pub extern "C" fn glRasterPos4i(x: GLint, y: GLint, z: GLint, w: GLint) { raster_pos([x as f32, y as f32, z as f32, w as f32]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos4iv(v: *const GLint) { raster_pos_v::<GLint, 4>(v) }
#[no_mangle] pub extern "C" fn glRasterPos4f(x: GLfloat, y: GLfloat, z: GLfloat, w: GLfloat) { raster_pos([x as f32, y as f32, z as f32, w as f32]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos4fv(v: *const GLfloat) { raster_pos_v::<GLfloat, 4>(v) }
#[no_mangle] pub extern "C" fn glRasterPos4d(x: GLdouble, y: GLdouble, z: GLdouble, w: GLdouble) { raster_pos([x as f32, y as f32, z as f32, w as f32]) }
#[no_mangle] pub unsafe extern "C" fn glRasterPos4dv(v: *const GLdouble) { raster_pos_v::<GLdouble, 4>(v) }

#[no_mangle]
pub unsafe extern "C" fn glBitmap(width: GLsizei, height: GLsizei, xorig: GLfloat, yorig: GLfloat, xmove: GLfloat, ymove: GLfloat, bitmap: *const GLubyte) {
    with_context(|c| {
        let image = c.read_bitmap(width, height, [xorig, yorig], [xmove, ymove], bitmap);
        c.submit(Command::Bitmap { image })
    })
}

#[no_mangle]
pub unsafe extern "C" fn glDrawPixels(width: GLsizei, height: GLsizei, format: GLenum, type_: GLenum, pixels: *const GLvoid) {
    with_context(|c| {
        let image = c.read_pixel_image(width, height, format, type_, pixels);
        c.submit(Command::DrawPixels { image })
    })
}

#[no_mangle]
pub extern "C" fn glCopyPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, type_: GLenum) {
    submit!(Command::CopyPixels { x, y, width, height, ty: type_ })
}

#[no_mangle]
pub extern "C" fn glPixelZoom(xfactor: GLfloat, yfactor: GLfloat) {
    submit!(Command::PixelZoom { x: xfactor, y: yfactor })
}

#[no_mangle]
pub extern "C" fn glPixelTransferf(pname: GLenum, param: GLfloat) {
    submit!(Command::PixelTransfer { pname, value: param })
}

#[no_mangle]
pub extern "C" fn glPixelTransferi(pname: GLenum, param: GLint) {
    submit!(Command::PixelTransfer { pname, value: param as GLfloat })
}
