//! Phong shading's accuracy, shown rather than claimed: one coarsely tessellated lit sphere drawn
//! with GL_FLAT, GL_SMOOTH (Gouraud) and GL_PHONG_WIN, each compared with an exact per-pixel
//! evaluation of the analytic sphere (f64 ray-sphere intersection through each pixel centre, the
//! exact normal, the GL lighting equation in f64). Per-pixel lighting must be far closer to the
//! exact image than Gouraud, and Gouraud closer than flat.
//!
//! Runs in-process through the exported gl* functions, as a C program would call them. One test
//! function, because the current context is process-wide.

use glint::abi::dispatch::make_current;
use glint::gl::enums::*;
use glint::abi::gl::{glBegin, glEnd, glNormal3d, glReadPixels, glVertex3d};
use glint::abi::gl::{glClear, glClearColor, glEnable, glGetError, glShadeModel};
use glint::abi::gl::{glFrustum, glLoadIdentity, glMatrixMode, glTranslated};
use glint::abi::gl::{glLightModelfv, glLightfv, glMaterialf, glMaterialfv};
use glint::gl::types::GLenum;
use glint::context::Context;
use std::f64::consts::PI;

const SIZE: usize = 200;
/// glFrustum(-F, F, -F, F, NEAR, FAR).
const F: f64 = 0.5;
const NEAR: f64 = 1.0;
const FAR: f64 = 10.0;
const CENTRE: [f64; 3] = [0.0, 0.0, -4.0];
const RADIUS: f64 = 1.0;
/// Coarse on purpose: the shading models differ most where facets are large.
const SLICES: usize = 12;
const STACKS: usize = 8;

type V3 = [f64; 3];

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn unit(a: V3) -> V3 {
    scale(a, 1.0 / dot(a, a).sqrt())
}

/// One light as the scene sets it: eye-space position (w = 0 directional) and colours.
struct SceneLight {
    position: [f64; 4],
    ambient: V3,
    diffuse: V3,
    specular: V3,
}

struct Scene {
    lights: [SceneLight; 2],
    global_ambient: V3,
    ambient: V3,
    diffuse: V3,
    specular: V3,
    shininess: f64,
}

fn scene() -> Scene {
    Scene {
        lights: [
            SceneLight { position: [2.0, 2.5, 0.0, 1.0], ambient: [0.05; 3], diffuse: [1.0, 1.0, 1.0], specular: [1.0, 1.0, 1.0] },
            SceneLight { position: [-1.0, -0.3, 0.6, 0.0], ambient: [0.0; 3], diffuse: [0.2, 0.3, 0.6], specular: [0.3, 0.3, 0.5] },
        ],
        global_ambient: [0.2; 3],
        ambient: [0.3, 0.15, 0.1],
        diffuse: [0.8, 0.35, 0.2],
        specular: [0.9, 0.9, 0.9],
        shininess: 40.0,
    }
}

/// The GL 1.5 lighting equation (section 2.14.1) in f64 for an infinite viewer, one-sided,
/// without spot or attenuation (the scene has none), clamped to [0, 1].
fn exact_colour(s: &Scene, p: V3, n: V3) -> V3 {
    let mut c: V3 = std::array::from_fn(|i| s.ambient[i] * s.global_ambient[i]);
    for l in &s.lights {
        let to_light = if l.position[3] == 0.0 {
            unit([l.position[0], l.position[1], l.position[2]])
        } else {
            unit(sub(scale([l.position[0], l.position[1], l.position[2]], 1.0 / l.position[3]), p))
        };
        let n_dot_l = dot(n, to_light);
        let half = unit(add(to_light, [0.0, 0.0, 1.0]));
        let spec = if n_dot_l > 0.0 { dot(n, half).max(0.0).powf(s.shininess) } else { 0.0 };
        for i in 0..3 {
            c[i] += s.ambient[i] * l.ambient[i] + n_dot_l.max(0.0) * s.diffuse[i] * l.diffuse[i] + spec * s.specular[i] * l.specular[i];
        }
    }
    c.map(|x| x.clamp(0.0, 1.0))
}

/// Where the ray through pixel (x, y)'s centre meets the sphere first, if it does.
fn ray_hit(x: usize, y: usize) -> Option<V3> {
    let ndc = |p: usize| 2.0 * (p as f64 + 0.5) / SIZE as f64 - 1.0;
    let dir = [ndc(x) * F, ndc(y) * F, -NEAR];
    let b = dot(dir, CENTRE);
    let disc = b * b - dot(dir, dir) * (dot(CENTRE, CENTRE) - RADIUS * RADIUS);
    (disc >= 0.0).then(|| scale(dir, (b - disc.sqrt()) / dot(dir, dir)))
}

fn f32s(v: &[f64]) -> Vec<f32> {
    v.iter().map(|&x| x as f32).collect()
}

fn set_up_lighting(s: &Scene) {
    glEnable(GL_LIGHTING);
    for (i, l) in s.lights.iter().enumerate() {
        let light = GL_LIGHT0 + i as GLenum;
        let rgba = |c: V3| f32s(&[c[0], c[1], c[2], 1.0]);
        glEnable(light);
        unsafe {
            glLightfv(light, GL_POSITION, f32s(&l.position).as_ptr());
            glLightfv(light, GL_AMBIENT, rgba(l.ambient).as_ptr());
            glLightfv(light, GL_DIFFUSE, rgba(l.diffuse).as_ptr());
            glLightfv(light, GL_SPECULAR, rgba(l.specular).as_ptr());
        }
    }
    let rgba = |c: V3| f32s(&[c[0], c[1], c[2], 1.0]);
    unsafe {
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, rgba(s.global_ambient).as_ptr());
        glMaterialfv(GL_FRONT, GL_AMBIENT, rgba(s.ambient).as_ptr());
        glMaterialfv(GL_FRONT, GL_DIFFUSE, rgba(s.diffuse).as_ptr());
        glMaterialfv(GL_FRONT, GL_SPECULAR, rgba(s.specular).as_ptr());
    }
    glMaterialf(GL_FRONT, GL_SHININESS, s.shininess as f32);
}

/// A latitude-longitude sphere of unit normals, counter-clockwise from outside.
fn sphere_point(stack: usize, slice: usize) -> V3 {
    let theta = PI * stack as f64 / STACKS as f64;
    let phi = 2.0 * PI * slice as f64 / SLICES as f64;
    [theta.sin() * phi.cos(), theta.cos(), -theta.sin() * phi.sin()]
}

fn draw_sphere() {
    glBegin(GL_TRIANGLES);
    for stack in 0..STACKS {
        for slice in 0..SLICES {
            let corners = [(stack, slice), (stack + 1, slice), (stack + 1, slice + 1), (stack, slice + 1)];
            for k in [0, 1, 2, 0, 2, 3] {
                let n = sphere_point(corners[k].0, corners[k].1);
                glNormal3d(n[0], n[1], n[2]);
                glVertex3d(n[0] * RADIUS, n[1] * RADIUS, n[2] * RADIUS);
            }
        }
    }
    glEnd();
}

fn render(shade_model: GLenum) -> Vec<u8> {
    make_current(Some(Context::new(SIZE, SIZE)));
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-F, F, -F, F, NEAR, FAR);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    set_up_lighting(&scene()); // lights in eye space: identity modelview
    glShadeModel(shade_model);
    glTranslated(CENTRE[0], CENTRE[1], CENTRE[2]);
    draw_sphere();
    let mut rgba = vec![0u8; SIZE * SIZE * 4];
    unsafe { glReadPixels(0, 0, SIZE as i32, SIZE as i32, GL_RGBA, GL_UNSIGNED_BYTE, rgba.as_mut_ptr().cast()) };
    assert_eq!(glGetError(), GL_NO_ERROR, "no GL error while drawing");
    rgba
}

struct Accuracy {
    pixels: usize,
    mean: f64,
    max: f64,
    psnr: f64,
}

/// Compares an image with the exact evaluation over the pixels the mesh covers (alpha 1; the
/// facets lie inside the sphere, so every one of them is on the analytic sphere too).
fn accuracy(rgba: &[u8]) -> Accuracy {
    let s = scene();
    let (mut pixels, mut sum, mut sum_sq, mut max) = (0usize, 0.0, 0.0, 0.0f64);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let px = &rgba[(y * SIZE + x) * 4..][..4];
            let Some(hit) = ray_hit(x, y).filter(|_| px[3] == 255) else { continue };
            let exact = exact_colour(&s, hit, unit(sub(hit, CENTRE)));
            pixels += 1;
            for c in 0..3 {
                let e = (px[c] as f64 - exact[c] * 255.0).abs();
                sum += e;
                sum_sq += e * e;
                max = max.max(e);
            }
        }
    }
    let samples = (pixels * 3) as f64;
    let mse = sum_sq / samples;
    Accuracy { pixels, mean: sum / samples, max, psnr: 10.0 * (255.0 * 255.0 / mse).log10() }
}

#[test]
fn phong_is_far_more_accurate_than_gouraud_and_gouraud_than_flat() {
    let [flat, gouraud, phong] = [GL_FLAT, GL_SMOOTH, GL_PHONG_WIN].map(|m| accuracy(&render(m)));
    println!("lit sphere, {SLICES} slices x {STACKS} stacks, {SIZE}x{SIZE}, error vs exact f64 evaluation (8-bit units):");
    for (name, a) in [("flat", &flat), ("Gouraud", &gouraud), ("Phong", &phong)] {
        println!("  {name:8} pixels {:6}  mean {:7.3}  max {:6.1}  PSNR {:5.1} dB", a.pixels, a.mean, a.max, a.psnr);
    }
    assert!(flat.pixels > SIZE * SIZE / 8, "the sphere covers a good part of the image");
    assert!(gouraud.mean < flat.mean, "Gouraud ({:.3}) beats flat ({:.3})", gouraud.mean, flat.mean);
    assert!(phong.mean < gouraud.mean / 3.0, "Phong ({:.3}) is far below Gouraud ({:.3})", phong.mean, gouraud.mean);
}
