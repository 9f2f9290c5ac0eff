//! A throughput measurement, not a timed assertion: run it with
//! `cargo test --release --lib raster::bench -- --ignored --nocapture`.

use super::*;
use std::time::Instant;

/// Small pseudo-random numbers in [0, 1), fixed sequence.
struct Lcg(u32);

impl Lcg {
    fn next(&mut self) -> f32 {
        self.0 = self.0.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (self.0 >> 8) as f32 / (1u32 << 24) as f32
    }
}

/// `count` triangles of about `size` pixels across, scattered over a 640x480 frame.
fn scene(count: usize, size: f32) -> Vec<[RasterVertex; 3]> {
    let mut rnd = Lcg(7);
    (0..count)
        .map(|_| {
            let (cx, cy) = (rnd.next() * 640.0, rnd.next() * 480.0);
            let mut v = || {
                let mut v = RasterVertex { x: cx + (rnd.next() - 0.5) * size, y: cy + (rnd.next() - 0.5) * size, z: rnd.next(), inv_w: 1.0 / (1.0 + rnd.next()), ..Default::default() };
                v.varyings[..4].copy_from_slice(&[rnd.next(), rnd.next(), rnd.next(), 1.0]);
                v
            };
            [v(), v(), v()]
        })
        .collect()
}

fn measure(name: &str, tris: &[[RasterVertex; 3]]) {
    let mut fb = Framebuffer::new(640, 480);
    let ops = FragmentOps { depth_test: Some(DepthFunc::Less), ..Default::default() };
    let prim = Primitive { varying_count: 4, shading: Shading::Smooth, ops: &ops };
    let mut r = Rasterizer::new();
    let start = Instant::now();
    for t in tris {
        r.triangle(&mut fb, t, &prim, &ColorShader);
    }
    let secs = start.elapsed().as_secs_f64();
    let drawn = fb.depth.iter().filter(|&&d| d != DEPTH_MAX).count();
    println!("{name}: {} triangles in {:.1} ms = {:.2} Mtri/s ({drawn} pixels covered)", tris.len(), secs * 1e3, tris.len() as f64 / secs / 1e6);
    assert!(drawn > 0);
}

#[test]
#[ignore]
fn throughput() {
    measure("tiny (2 px)", &scene(400_000, 2.0));
    measure("small (8 px)", &scene(200_000, 8.0));
    measure("medium (40 px)", &scene(25_000, 40.0));
    measure("large (300 px)", &scene(500, 300.0));
}
