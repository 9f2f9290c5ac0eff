//! `glint demo`: the lecture's own scene (CS 543 Lecture 9, "Shading"), rendered in-process
//! through glint's exported GL entry points: its light and material values on a smooth-shaded
//! sphere, with no C compiler, display or GPU needed.

use crate::gl::enums::*;
use crate::abi::gl::*;
use crate::gl::types::GLfloat;
use crate::context::Context;
use crate::image::RgbaImage;

pub const WIDTH: usize = 640;
pub const HEIGHT: usize = 480;

/// The lecture's slide "Setting Light Property" and "Setting Material Example", verbatim.
unsafe fn lecture_light_and_material() {
    let light_ambient: [GLfloat; 4] = [0.0, 0.0, 0.0, 1.0];
    let light_diffuse: [GLfloat; 4] = [1.0, 1.0, 1.0, 1.0];
    let light_specular: [GLfloat; 4] = [1.0, 1.0, 1.0, 1.0];
    let light_position: [GLfloat; 4] = [0.0, 0.0, 1.0, 1.0];
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient.as_ptr());
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse.as_ptr());
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular.as_ptr());
    glLightfv(GL_LIGHT0, GL_POSITION, light_position.as_ptr());

    let mat_amb_diff: [GLfloat; 4] = [1.0, 0.5, 0.8, 1.0];
    let mat_specular: [GLfloat; 4] = [1.0, 1.0, 1.0, 1.0];
    let shininess: [GLfloat; 1] = [5.0];
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, mat_amb_diff.as_ptr());
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular.as_ptr());
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess.as_ptr());
}

/// Renders the scene and returns the frame.
pub fn render() -> RgbaImage {
    crate::abi::dispatch::make_current(Some(Context::new(WIDTH, HEIGHT)));
    unsafe {
        glViewport(0, 0, WIDTH as i32, HEIGHT as i32);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        // gluPerspective(40, 4/3, 1, 20)
        let top = (20.0f64.to_radians()).tan();
        glFrustum(-top * 4.0 / 3.0, top * 4.0 / 3.0, -top, top, 1.0, 20.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        // The light is set with the identity modelview, so it sits at the eye, 1 unit forward.
        lecture_light_and_material();
        glTranslatef(0.0, 0.0, -4.0); // gluLookAt(0, 0, 4,  0, 0, 0,  0, 1, 0)
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_DEPTH_TEST);
        glShadeModel(GL_SMOOTH);
        glClearColor(0.1, 0.1, 0.15, 1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        crate::glut::api::glutSolidSphere(1.0, 64, 32);
        let mut rgba = vec![0u8; WIDTH * HEIGHT * 4];
        glReadPixels(0, 0, WIDTH as i32, HEIGHT as i32, GL_RGBA, GL_UNSIGNED_BYTE, rgba.as_mut_ptr().cast());
        RgbaImage::from_bottom_up_rgba(WIDTH as u32, HEIGHT as u32, &rgba).unwrap_or_else(|_| RgbaImage::new(1, 1))
    }
}

/// `glint demo [--out FILE]`: renders the scene to FILE (default demo.png).
pub fn main(args: &[String]) -> i32 {
    let out = match args {
        [] => "demo.png".to_string(),
        [flag, file] if flag == "--out" => file.clone(),
        _ => {
            eprintln!("glint demo: unknown arguments\n{}", crate::cli::help::usage("demo"));
            return 2;
        }
    };
    match render().save(std::path::Path::new(&out)) {
        Ok(()) => {
            println!("glint: wrote the lecture's scene to {out}");
            0
        }
        Err(e) => {
            eprintln!("glint: {e}");
            1
        }
    }
}
