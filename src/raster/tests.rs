//! Behaviour pinned against Mesa OSMesa 22.3.6 with GALLIUM_DRIVER=softpipe.
//!
//! Every expected image below was measured with a throwaway C program against libOSMesa
//! (`OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL)`, a `GL_UNSIGNED_BYTE` buffer of the
//! size given, `glOrtho(0, W, 0, H, -1, 1)` so that window coordinates equal object
//! coordinates, vertices sent as `glVertex4f(x*w, y*w, (1-2z)*w, w)` with `glColor4f`, read
//! back with `glReadPixels`). Coordinates are multiples of 1/256 and w a power of two so that
//! GL's vertex transform is exact and softpipe's rasterizer saw exactly these numbers.
//! Images are written top row first; `.` is a black pixel, `#` any other.

use super::*;
use super::deferred::RasterState;

const WHITE: [f32; 4] = [1.0; 4];

fn vertex(x: f32, y: f32, z: f32, w: f32, rgba: [f32; 4]) -> RasterVertex {
    let mut v = RasterVertex { x, y, z, inv_w: 1.0 / w, ..Default::default() };
    v.varyings[..4].copy_from_slice(&rgba);
    v
}

fn white(x: f32, y: f32) -> RasterVertex {
    vertex(x, y, 0.0, 1.0, WHITE)
}

fn coverage(fb: &Framebuffer) -> Vec<String> {
    (0..fb.height())
        .rev()
        .map(|y| (0..fb.width()).map(|x| if fb.color[y * fb.width() + x] == [0; 4] { '.' } else { '#' }).collect())
        .collect()
}

fn colors(fb: &Framebuffer) -> Vec<String> {
    (0..fb.height())
        .rev()
        .map(|y| {
            (0..fb.width())
                .map(|x| fb.color[y * fb.width() + x].iter().map(|c| format!("{c:02x}")).collect::<String>())
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect()
}

fn depths(fb: &Framebuffer) -> Vec<String> {
    (0..fb.height())
        .rev()
        .map(|y| (0..fb.width()).map(|x| format!("{:06x}", fb.depth[y * fb.width() + x])).collect::<Vec<_>>().join(" "))
        .collect()
}

fn draw_triangles(fb: &mut Framebuffer, tris: &[[RasterVertex; 3]], shading: Shading, ops: &FragmentOps) {
    let prim = Primitive { varying_count: 4, shading, ops };
    let mut r = Rasterizer::new();
    for t in tris {
        r.triangle(fb, t, &prim, &ColorShader);
    }
}

fn smooth(fb: &mut Framebuffer, tris: &[[RasterVertex; 3]]) {
    draw_triangles(fb, tris, Shading::Smooth, &FragmentOps::default());
}

/// A 12x12 buffer, quad (2.5,2.5)-(6.5,6.5) as two triangles: columns 3-6 and rows 3-6, so
/// centres on the right and top edges are in, on the left and bottom edges out.
#[test]
fn fill_rule_takes_top_and_right_edges() {
    let mut fb = Framebuffer::new(12, 12);
    let (a, b, c, d) = (white(2.5, 2.5), white(6.5, 2.5), white(6.5, 6.5), white(2.5, 6.5));
    smooth(&mut fb, &[[a, b, c], [a, c, d]]);
    let expected = [
        "............", "............", "............", "............", "............", "...####.....",
        "...####.....", "...####.....", "...####.....", "............", "............", "............",
    ];
    assert_eq!(coverage(&fb), expected);
}

/// 10x10: vertices 1/256 either side of pixel centres (2.49609375 = 2.5 - 1/256 etc.).
#[test]
fn vertices_near_pixel_centres() {
    let mut fb = Framebuffer::new(10, 10);
    let (e, f) = (1.0 / 256.0, 1.0 / 256.0);
    smooth(
        &mut fb,
        &[
            [white(2.5 - e, 1.5), white(6.5 + e, 1.5), white(4.5, 6.5 - e)],
            [white(2.5 + f, 7.5 + f), white(6.5 - f, 7.5 - f), white(4.5, 9.0)],
        ],
    );
    let expected =
        ["..........", "....#.....", ".....#....", "..........", "....#.....", "....#.....", "...###....", "...###....", "..........", ".........."];
    assert_eq!(coverage(&fb), expected);
}

/// 10x10: triangles thinner than a pixel light only the centres they contain.
#[test]
fn slivers_thinner_than_a_pixel() {
    let mut fb = Framebuffer::new(10, 10);
    smooth(
        &mut fb,
        &[
            [white(0.5, 1.0), white(9.5, 1.875), white(9.5, 1.25)],
            [white(1.0, 3.0), white(9.0, 3.375), white(1.0, 3.3125)],
            [white(2.0, 5.0), white(2.3125, 9.0), white(2.125, 9.0)],
            [white(5.1875, 5.0), white(5.625, 9.0), white(5.3125, 9.0)],
        ],
    );
    let expected =
        ["..........", ".....#....", "..........", "..........", "..........", "..........", "..........", "..........", "......####", ".........."];
    assert_eq!(coverage(&fb), expected);
}

/// 32x32: a fan of 64 triangles around (16.25, 15.75), radius 13, rim vertices rounded to
/// 1/256, plus a strip of 80 triangles between y = 29 and 31.5 with vertical edges at
/// x = 1 + 0.7i (rounded to 1/256). Drawn in softpipe with additive blending of 1/255:
/// 616 pixels were hit exactly once, none twice.
#[test]
fn shared_edges_are_watertight() {
    let g = |v: f32| (v * 256.0).round() / 256.0;
    let (cx, cy, r, n) = (16.25f32, 15.75f32, 13.0f32, 64);
    let rim: Vec<(f32, f32)> = (0..n)
        .map(|i| {
            let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            (g(cx + r * a.cos() as f32), g(cy + r * a.sin() as f32))
        })
        .collect();
    let mut tris = Vec::new();
    for i in 0..n {
        let (a, b) = (rim[i], rim[(i + 1) % n]);
        tris.push([white(cx, cy), white(a.0, a.1), white(b.0, b.1)]);
    }
    for i in 0..40 {
        let (x0, x1) = (g(1.0 + i as f32 * 0.7), g(1.0 + (i + 1) as f32 * 0.7));
        tris.push([white(x0, 29.0), white(x1, 29.0), white(x1, 31.5)]);
        tris.push([white(x0, 29.0), white(x1, 31.5), white(x0, 31.5)]);
    }
    let mut hits = vec![0u32; 32 * 32];
    for t in &tris {
        let mut fb = Framebuffer::new(32, 32);
        smooth(&mut fb, std::slice::from_ref(t));
        for (h, px) in hits.iter_mut().zip(fb.color.iter()) {
            *h += (*px != [0; 4]) as u32;
        }
    }
    assert_eq!(hits.iter().filter(|&&h| h == 1).count(), 616);
    assert_eq!(hits.iter().max(), Some(&1));
}

/// 8x8, one perspective-correct triangle: (0.5,0.25,z=.25,w=1) red, (7.75,1,z=.5,w=2) green,
/// (2,7.5,z=1,w=4) blue with alpha 0.5. Every channel of every pixel matches softpipe.
#[test]
fn smooth_colours_are_perspective_correct_to_the_bit() {
    let mut fb = Framebuffer::new(8, 8);
    smooth(&mut fb, &[perspective_triangle([[0.0, 0.0, 1.0, 0.5]; 1][0])]);
    let expected = [
        "00000000 00000000 00000000 00000000 00000000 00000000 00000000 00000000",
        "00000000 00000000 2829aea8 00000000 00000000 00000000 00000000 00000000",
        "00000000 00000000 662971c7 196481be 00000000 00000000 00000000 00000000",
        "00000000 b80443dd 8d294ada 565852d6 0d965cd1 00000000 00000000 00000000",
        "00000000 ca092ce9 a7292fe8 7d5032e6 488037e4 03bf3ce1 00000000 00000000",
        "00000000 d80d1af2 bb291bf1 994a1cf1 6f721ef0 3ca41fef 00000000 00000000",
        "00000000 e2100cf9 ca290cf9 ad460cf9 8c680cf9 63910bf9 31c30bfa 00000000",
        "00000000 eb1301fe d62900ff 00000000 00000000 00000000 00000000 00000000",
    ];
    assert_eq!(colors(&fb), expected);
}

fn perspective_triangle(third: [f32; 4]) -> [RasterVertex; 3] {
    [
        vertex(0.5, 0.25, 0.25, 1.0, [1.0, 0.0, 0.0, 1.0]),
        vertex(7.75, 1.0, 0.5, 2.0, [0.0, 1.0, 0.0, 1.0]),
        vertex(2.0, 7.5, 1.0, 4.0, third),
    ]
}

/// 8x8, glShadeModel(GL_FLAT): the same triangle with its last (provoking) vertex coloured
/// (0.2, 0.4, 0.6, 0.8), then a smooth 3-pixel point at (5,5) w=2 coloured (0.1, 0.2, 0.3, 0.4).
#[test]
fn flat_triangle_and_point_colours() {
    let mut fb = Framebuffer::new(8, 8);
    let mut t = perspective_triangle([0.2, 0.4, 0.6, 0.8]);
    t[0].varyings = t[2].varyings;
    draw_triangles(&mut fb, &[t], Shading::Flat, &FragmentOps::default());
    let ops = FragmentOps::default();
    let prim = Primitive { varying_count: 4, shading: Shading::Smooth, ops: &ops };
    Rasterizer::new().point(&mut fb, &vertex(5.0, 5.0, 0.0, 2.0, [0.1, 0.2, 0.3, 0.4]), 3.0, &prim, &ColorShader);
    let (f, p, o) = ("336699cc", "1a334c66", "00000000");
    let row = |cells: [&str; 8]| cells.join(" ");
    let expected = [
        row([o; 8]),
        row([o, o, f, o, p, p, p, o]),
        row([o, o, f, f, p, p, p, o]),
        row([o, f, f, f, p, p, p, o]),
        row([o, f, f, f, f, f, o, o]),
        row([o, f, f, f, f, f, o, o]),
        row([o, f, f, f, f, f, f, o]),
        row([o, f, f, o, o, o, o, o]),
    ];
    assert_eq!(colors(&fb), expected);
}

/// 8x8, GL_LESS: the perspective triangle's depths (interpolated linearly in screen space,
/// stored as trunc(z * (2^24-1)) in f32), then a second pass over it with GL_EQUAL and another
/// colour passes at every covered pixel.
#[test]
fn depth_values_and_equal_second_pass() {
    let mut fb = Framebuffer::new(8, 8);
    let less = FragmentOps { depth_test: Some(DepthFunc::Less), ..Default::default() };
    draw_triangles(&mut fb, &[perspective_triangle([0.0, 0.0, 1.0, 0.5])], Shading::Smooth, &less);
    let expected_depth = [
        "ffffff ffffff ffffff ffffff ffffff ffffff ffffff ffffff",
        "ffffff ffffff e9ea38 ffffff ffffff ffffff ffffff ffffff",
        "ffffff ffffff d0b824 d6f0c1 ffffff ffffff ffffff ffffff",
        "ffffff b14d73 b7860f bdbeac c3f749 ffffff ffffff ffffff",
        "ffffff 981b5e 9e53fb a48c98 aac535 b0fdd2 ffffff ffffff",
        "ffffff 7ee94a 8521e6 8b5a83 919320 97cbbd ffffff ffffff",
        "ffffff 65b735 6befd1 72286e 78610b 7e99a8 84d245 ffffff",
        "ffffff 4c8521 52bdbd ffffff ffffff ffffff ffffff ffffff",
    ];
    assert_eq!(depths(&fb), expected_depth);
    let equal = FragmentOps { depth_test: Some(DepthFunc::Equal), ..Default::default() };
    let mut cyan = perspective_triangle([0.0, 1.0, 1.0, 1.0]);
    for v in &mut cyan {
        v.varyings[..4].copy_from_slice(&[0.0, 1.0, 1.0, 1.0]);
    }
    draw_triangles(&mut fb, &[cyan], Shading::Smooth, &equal);
    let covered: Vec<String> = expected_depth.iter().map(|r| r.split(' ').map(|d| if d == "ffffff" { '.' } else { '#' }).collect()).collect();
    assert_eq!(coverage(&fb), covered);
    assert!(fb.color.iter().all(|px| *px == [0, 0, 0, 0] || *px == [0, 255, 255, 255]));
}

/// Fragment depth z = 0.5 is stored as 0x7FFFFF, 0.3 as 0x4CCCCC, 1.0 as 0xFFFFFF (measured with
/// 1-pixel points and with triangles of constant z); glClearDepth(0.5) stores 0x800000 and
/// glClearDepth(0.3) 5033164 (3000 clear values matched round-half-even of z * (2^24-1) in
/// double precision).
#[test]
fn depth_conversions() {
    assert_eq!(fragment_depth_to_u24(0.5), 0x7F_FFFF);
    assert_eq!(fragment_depth_to_u24(0.3), 0x4C_CCCC);
    assert_eq!(fragment_depth_to_u24(1.0), 0xFF_FFFF);
    assert_eq!(fragment_depth_to_u24(0.0), 0);
    let mut fb = Framebuffer::new(8, 8);
    let less = FragmentOps { depth_test: Some(DepthFunc::Less), ..Default::default() };
    let flat_z = |z| [vertex(1.0, 1.0, z, 1.0, WHITE), vertex(7.0, 1.0, z, 1.0, WHITE), vertex(1.0, 7.0, z, 1.0, WHITE)];
    draw_triangles(&mut fb, &[flat_z(0.5)], Shading::Smooth, &less);
    assert_eq!(fb.depth[2 * 8 + 2], 0x7F_FFFF);
    draw_triangles(&mut fb, &[flat_z(0.3)], Shading::Smooth, &less);
    assert_eq!(fb.depth[2 * 8 + 2], 0x4C_CCCC);
    // Clears are queued too: the pixels are read once the queue is drawn.
    fb.clear_depth(0.5, None);
    fb.finish();
    assert_eq!(fb.depth[0], 0x80_0000);
    fb.clear_depth(0.3, None);
    fb.finish();
    assert_eq!(fb.depth[0], 5_033_164);
}

/// Colours: clamp, x*255 in f32, round half to even; 65536 flat-coloured points (random floats
/// and values near k/255) agreed with this formula exactly.
#[test]
fn channel_conversion() {
    assert_eq!(channel_to_u8(0.5), 128);
    assert_eq!(channel_to_u8(0.3), 76);
    assert_eq!(channel_to_u8(1.5), 255);
    assert_eq!(channel_to_u8(-0.1), 0);
    assert_eq!(channel_to_u8(f32::NAN), 0);
    // The 2^23 trick equals round-half-even of the f32 product for every input bit pattern in
    // [0, 1] on a fine sampling.
    for bits in (0..=1.0f32.to_bits()).step_by(97) {
        let c = f32::from_bits(bits);
        assert_eq!(channel_to_u8(c), (c * 255.0).round_ties_even() as u8, "{c}");
    }
}

/// 10x10, white lines of the given width between the given end points.
#[test]
fn lines() {
    #[rustfmt::skip]
    let cases: &[(f32, [f32; 2], [f32; 2], &[&str])] = &[
        (1.0, [2.0, 2.0], [7.0, 2.0], &["..........","..........","..........","..........","..........","..........","..........","..........","..#####...",".........."]),
        (1.0, [2.0, 2.5], [7.0, 2.5], &["..........","..........","..........","..........","..........","..........","..........","..#####...","..........",".........."]),
        (1.0, [7.0, 2.0], [2.0, 2.0], &["..........","..........","..........","..........","..........","..........","..........","..........","...#####..",".........."]),
        (1.0, [2.0, 2.0], [2.0, 7.0], &["..........","..........","..........","..........","..#.......","..#.......","..#.......","..#.......","..#.......",".........."]),
        (1.0, [2.0, 7.0], [2.0, 2.0], &["..........","..........","..........","..#.......","..#.......","..#.......","..#.......","..#.......","..........",".........."]),
        (1.0, [2.0, 2.0], [7.0, 7.0], &["..........","..........","..........","..........","......#...",".....#....","....#.....","...#......","..#.......",".........."]),
        (1.0, [7.5, 2.5], [2.5, 7.5], &["..........","..........","..........","...#......","....#.....",".....#....","......#...",".......#..","..........",".........."]),
        (2.0, [2.0, 2.0], [7.0, 2.0], &["..........","..........","..........","..........","..........","..........","..........","..#####...","..#####...",".........."]),
        (2.0, [2.0, 2.0], [2.0, 7.0], &["..........","..........","..........",".##.......",".##.......",".##.......",".##.......",".##.......","..........",".........."]),
        (3.0, [2.0, 2.0], [7.0, 2.0], &["..........","..........","..........","..........","..........","..........","..#####...","..#####...","..#####...",".........."]),
        (5.0, [2.5, 4.5], [7.5, 4.5], &["..........","..........","..........","..#####...","..#####...","..#####...","..#####...","..#####...","..........",".........."]),
        (2.0, [2.0, 2.0], [7.0, 7.0], &["..........","..........","..........","......##..",".....##...","....##....","...##.....","..##......","..........",".........."]),
        (3.0, [2.0, 2.0], [7.0, 4.0], &["..........","..........","..........","..........","......#...","....###...","..#####...","..####....","..##......",".........."]),
        (1.5, [1.0, 4.0], [8.0, 4.0], &["..........","..........","..........","..........","..........",".#######..",".#######..","..........","..........",".........."]),
        (1.49, [1.0, 4.0], [8.0, 4.0], &["..........","..........","..........","..........","..........","..........",".#######..","..........","..........",".........."]),
        (2.5, [1.0, 4.0], [8.0, 4.0], &["..........","..........","..........","..........","..........",".#######..",".#######..","..........","..........",".........."]),
    ];
    let ops = FragmentOps::default();
    let prim = Primitive { varying_count: 4, shading: Shading::Smooth, ops: &ops };
    for (width, a, b, expected) in cases {
        let mut fb = Framebuffer::new(10, 10);
        Rasterizer::new().line(&mut fb, &[white(a[0], a[1]), white(b[0], b[1])], *width, &prim, &ColorShader);
        assert_eq!(coverage(&fb), *expected, "width {width} from {a:?} to {b:?}");
    }
}

/// 8x8: a 1-pixel line (1,2,z=.25,w=1) red to (8,5,z=.75,w=2) blue, then a 3-pixel line
/// (1,6.5) red to (7.5,6.5) green with alpha 0.5, same z and w.
#[test]
fn line_colours() {
    let mut fb = Framebuffer::new(8, 8);
    let ops = FragmentOps::default();
    let prim = Primitive { varying_count: 4, shading: Shading::Smooth, ops: &ops };
    let mut r = Rasterizer::new();
    let red = [1.0, 0.0, 0.0, 1.0];
    r.line(&mut fb, &[vertex(1.0, 2.0, 0.25, 1.0, red), vertex(8.0, 5.0, 0.75, 2.0, [0.0, 0.0, 1.0, 1.0])], 1.0, &prim, &ColorShader);
    r.line(&mut fb, &[vertex(1.0, 6.5, 0.25, 1.0, red), vertex(7.5, 6.5, 0.75, 2.0, [0.0, 1.0, 0.0, 0.5])], 3.0, &prim, &ColorShader);
    let expected = [
        "00000000 ea1500f4 d12e00e8 b34c00d9 8e7100c6 609f00af 24db0092 00000000",
        "00000000 ea1500f4 d12e00e8 b34c00d9 8e7100c6 609f00af 24db0092 00000000",
        "00000000 ea1500f4 d12e00e8 b34c00d9 8e7100c6 609f00af 24db0092 00000000",
        "00000000 00000000 00000000 00000000 00000000 00000000 00000000 2800d7ff",
        "00000000 00000000 00000000 00000000 00000000 8c0073ff 690096ff 00000000",
        "00000000 00000000 00000000 cd0032ff b5004aff 00000000 00000000 00000000",
        "00000000 fb0004ff ea0015ff 00000000 00000000 00000000 00000000 00000000",
        "00000000 00000000 00000000 00000000 00000000 00000000 00000000 00000000",
    ];
    assert_eq!(colors(&fb), expected);
}

/// 10x10, white square points of the given size at the given position.
#[test]
fn points() {
    #[rustfmt::skip]
    let cases: &[(f32, [f32; 2], &[&str])] = &[
        (1.0, [5.0, 5.0], &["..........","..........","..........","..........","..........",".....#....","..........","..........","..........",".........."]),
        (1.0, [5.5, 5.5], &["..........","..........","..........","..........",".....#....","..........","..........","..........","..........",".........."]),
        (2.0, [5.0, 5.0], &["..........","..........","..........","..........","....##....","....##....","..........","..........","..........",".........."]),
        (2.0, [5.5, 5.5], &["..........","..........","..........",".....##...",".....##...","..........","..........","..........","..........",".........."]),
        (3.0, [5.0, 5.0], &["..........","..........","..........","....###...","....###...","....###...","..........","..........","..........",".........."]),
        (3.0, [5.5, 5.5], &["..........","..........","..........","....###...","....###...","....###...","..........","..........","..........",".........."]),
        (4.0, [5.0, 5.0], &["..........","..........","..........","...####...","...####...","...####...","...####...","..........","..........",".........."]),
        (4.0, [5.5, 5.5], &["..........","..........","....####..","....####..","....####..","....####..","..........","..........","..........",".........."]),
        (5.0, [5.0, 5.0], &["..........","..........","...#####..","...#####..","...#####..","...#####..","...#####..","..........","..........",".........."]),
        (5.0, [5.5, 5.5], &["..........","..........","...#####..","...#####..","...#####..","...#####..","...#####..","..........","..........",".........."]),
        (1.5, [5.0, 5.0], &["..........","..........","..........","..........",".....#....","..........","..........","..........","..........",".........."]),
    ];
    let ops = FragmentOps::default();
    let prim = Primitive { varying_count: 4, shading: Shading::Smooth, ops: &ops };
    for (size, p, expected) in cases {
        let mut fb = Framebuffer::new(10, 10);
        Rasterizer::new().point(&mut fb, &white(p[0], p[1]), *size, &prim, &ColorShader);
        assert_eq!(coverage(&fb), *expected, "size {size} at {p:?}");
    }
}

/// Not a softpipe measurement but the tiling contract: drawing a scene tile by tile (odd tile
/// sizes, so tiles cut quads) gives the same colours and depths as drawing it whole.
#[test]
fn tiles_give_the_same_pixels() {
    let (w, h) = (37usize, 29usize);
    let mut tris = Vec::new();
    let mut seed = 12345u32;
    let mut rnd = || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (seed >> 8) as f32 / (1u32 << 24) as f32
    };
    for _ in 0..40 {
        let mut v = || vertex(rnd() * 40.0 - 2.0, rnd() * 32.0 - 2.0, rnd(), 1.0 + 3.0 * rnd(), [rnd(), rnd(), rnd(), rnd()]);
        tris.push([v(), v(), v()]);
    }
    let ops = FragmentOps { depth_test: Some(DepthFunc::Less), ..Default::default() };
    let prim = Primitive { varying_count: 4, shading: Shading::Smooth, ops: &ops };
    let mut r = Rasterizer::new();
    let mut whole = Framebuffer::new(w, h);
    for t in &tris {
        r.triangle(&mut whole, t, &prim, &ColorShader);
    }
    let mut tiled = Framebuffer::new(w, h);
    for ty in (0..h as i32).step_by(7) {
        for tx in (0..w as i32).step_by(5) {
            let rect = PixelRect { x0: tx, y0: ty, x1: tx + 5, y1: ty + 7 };
            for t in &tris {
                r.triangle_in_rect(&mut tiled, t, &prim, &ColorShader, Some(rect));
            }
        }
    }
    assert!(whole.color.iter().any(|px| *px != [0; 4]));
    assert_eq!(whole.color, tiled.color);
    assert_eq!(whole.depth, tiled.depth);
}

/// Not a softpipe measurement: garbage input (huge, infinite, NaN coordinates) draws nothing
/// outside the buffer and does not panic.
#[test]
fn absurd_coordinates_do_not_panic() {
    let mut fb = Framebuffer::new(8, 8);
    let ops = FragmentOps { depth_test: Some(DepthFunc::Less), ..Default::default() };
    let prim = Primitive { varying_count: 4, shading: Shading::Smooth, ops: &ops };
    let mut r = Rasterizer::new();
    let bad = [f32::NAN, f32::INFINITY, -f32::INFINITY, 3e9, -3e9, 1e30];
    for &a in &bad {
        r.triangle(&mut fb, &[white(a, 1.0), white(4.0, -a), white(7.0, 7.0)], &prim, &ColorShader);
        r.triangle(&mut fb, &[white(-3e9, -3e9), white(3e9, -3e9), white(0.0, a)], &prim, &ColorShader);
        r.line(&mut fb, &[white(a, 2.0), white(3.0, 4.0)], 3.0, &prim, &ColorShader);
        r.line(&mut fb, &[white(3.0, 4.0), white(a, 2.0)], 1.0, &prim, &ColorShader);
        r.point(&mut fb, &white(a, a), 5.0, &prim, &ColorShader);
        r.point(&mut fb, &white(2.0, 2.0), a, &prim, &ColorShader);
    }
}

#[test]
fn inline_ceil_matches_the_library_bit_for_bit() {
    let mut bits = 0x1234_5678u32;
    let check = |x: f32| assert_eq!(super::triangle::ceil(x).to_bits(), x.ceil().to_bits(), "ceil({x:e})");
    for special in [0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 8_388_607.5, -8_388_607.5, 8_388_608.0, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, f32::MIN_POSITIVE, -f32::MIN_POSITIVE] {
        check(special);
    }
    for _ in 0..2_000_000 {
        bits = bits.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        check(f32::from_bits(bits));
        // Coordinates the rasterizer meets: small values with fractions.
        check((bits >> 8) as f32 / 4096.0 - 2048.0);
    }
}

/// A fixed pseudo-random scene of triangles of all sizes (some off screen, some huge), lines and
/// points, queued on `fb` drawn with `threads` threads; also drawn at once with
/// [`Rasterizer`] into `immediate`.
fn queued_scene(fb: &mut Framebuffer, immediate: &mut Framebuffer, threads: usize) {
    queued_scene_of(fb, immediate, threads, &[2.0, 10.0, 60.0, 400.0, 0.7, 3.0], 10_000);
}

/// [`queued_scene`] with triangles of the given sizes.
fn queued_scene_of(fb: &mut Framebuffer, immediate: &mut Framebuffer, threads: usize, sizes: &[f32], count: usize) {
    queue_scene_of(fb, immediate, threads, sizes, count);
    fb.finish();
}

/// [`queued_scene_of`], left queued (drawn in `immediate` at once).
fn queue_scene_of(fb: &mut Framebuffer, immediate: &mut Framebuffer, threads: usize, sizes: &[f32], count: usize) {
    let ops = FragmentOps { depth_test: Some(DepthFunc::LessEqual), ..Default::default() };
    queue_scene_with::<ColorShader>(fb, immediate, threads, sizes, count, ops);
}

/// [`queue_scene_of`] with the shader `S` and the fragment operations `ops` (and a scissored
/// copy of them).
fn queue_scene_with<S: FragmentShader + Default + Send + Sync + 'static>(fb: &mut Framebuffer, immediate: &mut Framebuffer, threads: usize, sizes: &[f32], count: usize, ops: FragmentOps) {
    use std::sync::Arc;
    fb.set_threads(threads);
    let mut seed = 99u32;
    let mut rnd = move || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (seed >> 8) as f32 / (1u32 << 24) as f32
    };
    let (w, h) = (fb.width() as f32, fb.height() as f32);
    let scissored = FragmentOps { scissor: Some(PixelRect { x0: 7, y0: 5, x1: 90, y1: 61 }), ..ops };
    let mut r = Rasterizer::new();
    let shader = S::default();
    let states = [ops, scissored].map(|ops| (ops, fb.register_state(RasterState { ops, varying_count: 4, program: Arc::new(S::default()), samples: None })));
    // More than the queue holds, so that it is also drawn while full.
    for i in 0..count {
        let size = sizes[i % sizes.len()];
        let (cx, cy) = (rnd() * (w + 40.0) - 20.0, rnd() * (h + 40.0) - 20.0);
        let mut v = || vertex(cx + (rnd() - 0.5) * size, cy + (rnd() - 0.5) * size, rnd(), 1.0 + rnd(), [rnd(), rnd(), rnd(), 1.0]);
        let tri = [v(), v(), v()];
        let (ops, id) = &states[i % 7 / 6];
        let shading = if i % 5 == 0 { Shading::Flat } else { Shading::Smooth };
        let prim = Primitive { varying_count: 4, shading, ops };
        if i % 997 == 500 {
            // Clears in between, queued like the primitives (a box, or all but a margin).
            let (x0, y0) = ((i % 13) as i32, (i % 17) as i32 * 3);
            let rect = PixelRect { x0, y0, x1: x0 + 40, y1: y0 + 50 };
            let red = rnd();
            for fb in [&mut *fb, &mut *immediate] {
                fb.clear_depth(0.25 + (i % 3) as f64 * 0.25, Some(rect));
                fb.clear_color([red, 0.5, 0.25, 1.0], [true, i % 2 == 0, true, false], (i % 3 != 0).then_some(rect));
            }
        }
        match i % 11 {
            0 => {
                fb.queue_line(&[tri[0], tri[1]], 1.0 + (i % 3) as f32, shading, *id);
                r.line(immediate, &[tri[0], tri[1]], 1.0 + (i % 3) as f32, &prim, &shader);
            }
            1 => {
                fb.queue_point(&tri[2], (i % 4) as f32 + 1.0, shading, *id);
                r.point(immediate, &tri[2], (i % 4) as f32 + 1.0, &prim, &shader);
            }
            _ => {
                fb.queue_triangle(tri.each_ref(), shading, *id);
                r.triangle(immediate, &tri, &prim, &shader);
            }
        }
    }
}

/// A shader whose colour mixes its varyings nonlinearly (so that a fragment shaded with
/// another's varyings, or written out of turn, shows), queued or shaded in place.
#[derive(Default)]
struct Mixing<const QUEUED: bool>;

impl<const Q: bool> FragmentShader for Mixing<Q> {
    const READS: usize = 4;
    const QUEUED: bool = Q;

    fn shade<const L: usize>(&self, v: &[Lanes<L>; MAX_VARYINGS], _: &Fragments<L>, rgba: &mut [Lanes<L>; 4]) {
        for k in 0..L {
            let mixed = [v[0][k] * v[1][k] + v[2][k], (v[1][k] - v[3][k]).abs().sqrt(), 1.0 / (1.0 + v[2][k] * v[0][k]), v[3][k]];
            (0..4).for_each(|c| rgba[c][k] = mixed[c]);
        }
    }
}

/// The fragments of a queued shader, shaded a block at a time across primitives, give the
/// bytes of the same shader shaded where its fragments are: under a colour mask, with each
/// depth test, for triangles of all sizes, flat ones (whose colour is written at once) among
/// them, lines, points and clears; on one thread and two, in groups of 8 lanes and of 4.
#[test]
fn queued_fragments_give_the_bytes_of_fragments_shaded_in_place() {
    use std::sync::atomic::Ordering;
    let (w, h) = (101, 70);
    let sizes = [0.7, 2.0, 5.0, 12.0, 40.0, 300.0];
    let tested = |f| FragmentOps { depth_test: Some(f), ..Default::default() };
    let masked = FragmentOps { color_mask: [true, false, true, true], ..tested(DepthFunc::Less) };
    let all_ops = [tested(DepthFunc::LessEqual), tested(DepthFunc::Less), tested(DepthFunc::Greater), FragmentOps::default(), masked];
    for (n, ops) in all_ops.into_iter().enumerate() {
        for (threads, narrow) in [(1, false), (2, false), (1, true)] {
            super::fragment_loop::NARROW_ONLY.store(narrow, Ordering::Relaxed);
            let [mut queued, mut in_place, mut queued_now, mut in_place_now] = [(); 4].map(|_| Framebuffer::new(w, h));
            queue_scene_with::<Mixing<true>>(&mut queued, &mut queued_now, threads, &sizes, 3_000, ops);
            queue_scene_with::<Mixing<false>>(&mut in_place, &mut in_place_now, threads, &sizes, 3_000, ops);
            queued.finish();
            in_place.finish();
            super::fragment_loop::NARROW_ONLY.store(false, Ordering::Relaxed);
            let what = format!("ops {n}, {threads} threads, narrow lanes {narrow}");
            assert!(in_place.color.iter().filter(|&&c| c != [0; 4]).count() > w * h / 2, "{what}: the scene covers the frame");
            assert!(queued.color == in_place.color && queued.depth == in_place.depth, "{what}: queued differs");
            assert!(queued_now.color == in_place_now.color, "{what}: queued differs drawn at once");
            assert!(queued.color == queued_now.color, "{what}: queued differs from drawn at once");
        }
    }
}

/// A flat triangle (whose one colour is written at once, not queued) drawn over the smooth
/// one before it, nearer: the smooth one's queued fragments must be written first.
#[test]
fn a_flat_colour_is_written_after_the_fragments_queued_before_it() {
    use std::sync::Arc;
    let (w, h) = (40, 30);
    let ops = FragmentOps { depth_test: Some(DepthFunc::Less), ..Default::default() };
    let draw = |fb: &mut Framebuffer, program: Arc<dyn super::ShaderProgram>| {
        let id = fb.register_state(RasterState { ops, varying_count: 4, program, samples: None });
        for i in 0..60 {
            let (x, y) = ((i * 7 % 34) as f32, (i * 5 % 24) as f32);
            let at = |dx: f32, dy: f32, z: f32, rgba| vertex(x + dx, y + dy, z, 1.0, rgba);
            let smooth = [at(0.0, 0.0, 0.5, [1.0, 0.0, 0.0, 1.0]), at(6.0, 0.5, 0.5, [0.0, 1.0, 0.0, 1.0]), at(1.0, 6.0, 0.5, [0.0, 0.0, 1.0, 1.0])];
            let flat = smooth.map(|v| RasterVertex { z: 0.25, varyings: smooth[0].varyings, ..v });
            fb.queue_triangle(smooth.each_ref(), Shading::Smooth, id);
            fb.queue_triangle(flat.each_ref(), Shading::Flat, id);
        }
        fb.finish();
    };
    let (mut queued, mut in_place) = (Framebuffer::new(w, h), Framebuffer::new(w, h));
    draw(&mut queued, Arc::new(Mixing::<true>));
    draw(&mut in_place, Arc::new(Mixing::<false>));
    // Red through the shader: (0, 1, 1, 1).
    let flat_colour = [0, 255, 255, 255];
    let flat = in_place.color.iter().filter(|&&c| c == flat_colour).count();
    assert!(flat > w * h / 4, "the flat triangles cover the frame ({flat} pixels)");
    assert!(queued.color == in_place.color);
}

/// Without a depth test the last primitive drawn over a pixel colours it, so lines and points
/// queued among small triangles (which a band job sets up and walks in batches) must still be
/// drawn in their place: the queued frame equals the one drawn primitive by primitive.
#[test]
fn lines_and_points_keep_their_place_among_batched_triangles() {
    use std::sync::Arc;
    let (w, h) = (48, 40);
    let ops = FragmentOps::default();
    let prim = |shading| Primitive { varying_count: 4, shading, ops: &ops };
    for threads in [1, 2] {
        let (mut fb, mut immediate) = (Framebuffer::new(w, h), Framebuffer::new(w, h));
        fb.set_threads(threads);
        let id = fb.register_state(RasterState { ops, varying_count: 4, program: Arc::new(ColorShader), samples: None });
        let mut r = Rasterizer::new();
        for i in 0..400 {
            // Four primitives at a place (two triangles, then a line and a point over them).
            let (x, y) = ((i / 4 * 7 % 40) as f32 + 2.0, (i / 4 * 11 % 32) as f32 + 2.0);
            let rgba = [(i % 3) as f32 / 2.0, (i % 5) as f32 / 4.0, (i % 7) as f32 / 6.0, 1.0];
            let tri = [vertex(x + (i % 2) as f32, y, 0.5, 1.0, rgba), vertex(x + 3.0, y + 0.5, 0.5, 1.0, rgba), vertex(x + 1.0, y + 3.0, 0.5, 1.0, rgba)];
            match i % 4 {
                2 => {
                    fb.queue_line(&[tri[0], tri[2]], 1.0, Shading::Smooth, id);
                    r.line(&mut immediate, &[tri[0], tri[2]], 1.0, &prim(Shading::Smooth), &ColorShader);
                }
                3 => {
                    fb.queue_point(&tri[1], 2.0, Shading::Flat, id);
                    r.point(&mut immediate, &tri[1], 2.0, &prim(Shading::Flat), &ColorShader);
                }
                _ => {
                    fb.queue_triangle(tri.each_ref(), Shading::Smooth, id);
                    r.triangle(&mut immediate, &tri, &prim(Shading::Smooth), &ColorShader);
                }
            }
        }
        fb.finish();
        assert!(fb.color == immediate.color, "{threads} threads: the queued frame differs");
    }
}

#[test]
fn queued_primitives_give_the_same_bytes_on_any_number_of_threads() {
    // Odd sizes, so that the last band is partial and groups of lanes meet the right edge.
    let (w, h) = (131, 77);
    let mut reference = Framebuffer::new(w, h);
    let mut immediate = Framebuffer::new(w, h);
    queued_scene(&mut reference, &mut immediate, 1);
    assert!(reference.color == immediate.color && reference.depth == immediate.depth, "queued differs from immediate");
    assert!(reference.depth.iter().filter(|&&d| d != DEPTH_MAX).count() > w * h / 2, "the scene covers the frame");
    for threads in [2, 3, 8] {
        let mut fb = Framebuffer::new(w, h);
        queued_scene(&mut fb, &mut Framebuffer::new(w, h), threads);
        assert!(fb.color == reference.color, "colour differs with {threads} threads");
        assert!(fb.depth == reference.depth, "depth differs with {threads} threads");
    }
}

#[test]
fn queues_drawn_while_earlier_ones_still_draw_keep_every_band_in_order() {
    // Tall and narrow: many bands. Enough primitives for several full queues, so that up to
    // three are in flight at once and a band of one is drawn while another band of the one
    // before still is; large triangles overlap small ones, so an out-of-order band shows.
    let (w, h) = (53, 611);
    let sizes = [1.5, 4.0, 30.0, 700.0];
    let mut reference = Framebuffer::new(w, h);
    let mut immediate = Framebuffer::new(w, h);
    queued_scene_of(&mut reference, &mut immediate, 1, &sizes, 60_000);
    assert!(reference.color == immediate.color && reference.depth == immediate.depth, "queued differs from immediate");
    for threads in [2, 3] {
        let mut fb = Framebuffer::new(w, h);
        queued_scene_of(&mut fb, &mut Framebuffer::new(w, h), threads, &sizes, 60_000);
        assert!(fb.color == reference.color && fb.depth == reference.depth, "{threads} threads");
    }
}

#[test]
fn a_presented_frame_is_the_colour_buffer_where_it_was_presented() {
    // Many bands, several full queues before and after the frame is presented, drawn while
    // the next ones are queued: the presented frame must hold the first scene only, the
    // framebuffer both, and a second present the second.
    let (w, h) = (53, 611);
    let (first, second) = ([1.5, 4.0, 30.0, 700.0], [3.0, 200.0, 12.0]);
    let scene = |fb: &mut Framebuffer, sizes: &[f32], threads| queue_scene_of(fb, &mut Framebuffer::new(w, h), threads, sizes, 30_000);
    let mut after_first = Framebuffer::new(w, h);
    scene(&mut after_first, &first, 1);
    after_first.finish();
    let mut after_both = Framebuffer::new(w, h);
    scene(&mut after_both, &first, 1);
    scene(&mut after_both, &second, 1);
    after_both.finish();
    assert!(after_first.color != after_both.color, "the second scene changes the frame");
    for threads in [1, 2, 3] {
        let mut fb = Framebuffer::new(w, h);
        assert!(fb.presented().is_none(), "nothing presented yet");
        scene(&mut fb, &first, threads);
        fb.present();
        scene(&mut fb, &second, threads);
        assert!(fb.presented() == Some((w, h, &after_first.color[..])), "presented frame, {threads} threads");
        assert!(fb.color == after_both.color, "framebuffer, {threads} threads");
        fb.present();
        assert!(fb.presented() == Some((w, h, &after_both.color[..])), "second presented frame, {threads} threads");
        // A resized window keeps showing the frame presented last until it presents another.
        fb.try_resize(20, 30).unwrap();
        assert!(fb.presented() == Some((w, h, &after_both.color[..])), "after a resize, {threads} threads");
        fb.present();
        assert!(fb.presented().is_some_and(|(pw, ph, _)| (pw, ph) == (20, 30)), "presented at the new size");
    }
}

#[test]
fn wide_and_narrow_lane_groups_give_the_same_bytes() {
    use std::sync::atomic::Ordering;
    let (w, h) = (203, 64);
    let mut wide = Framebuffer::new(w, h);
    queued_scene(&mut wide, &mut Framebuffer::new(w, h), 1);
    super::fragment_loop::NARROW_ONLY.store(true, Ordering::Relaxed);
    let mut narrow = Framebuffer::new(w, h);
    queued_scene(&mut narrow, &mut Framebuffer::new(w, h), 1);
    super::fragment_loop::NARROW_ONLY.store(false, Ordering::Relaxed);
    assert!(wide.color == narrow.color && wide.depth == narrow.depth);
}

#[test]
fn small_queued_triangles_reach_every_band_they_touch() {
    // Without large triangles drawn over them, a row lost at a band boundary would show.
    let (w, h) = (97, 83);
    for threads in [1, 2] {
        let mut queued = Framebuffer::new(w, h);
        let mut immediate = Framebuffer::new(w, h);
        queued_scene_of(&mut queued, &mut immediate, threads, &[0.7, 1.5, 2.5, 4.0], 10_000);
        assert!(queued.color == immediate.color && queued.depth == immediate.depth, "{threads} threads");
    }
}

#[test]
fn quad_rows_and_single_rows_give_the_same_bytes() {
    use std::sync::atomic::Ordering;
    // Small triangles, whose rows are mostly shaded in pairs; odd sizes meet the right edge.
    let (w, h) = (67, 45);
    let sizes = [0.7, 1.5, 2.5, 4.0, 9.0, 30.0];
    let draw = |rows_only: bool, narrow: bool| {
        super::fragment_loop::ROWS_ONLY.store(rows_only, Ordering::Relaxed);
        super::fragment_loop::NARROW_ONLY.store(narrow, Ordering::Relaxed);
        let mut fb = Framebuffer::new(w, h);
        queued_scene_of(&mut fb, &mut Framebuffer::new(w, h), 1, &sizes, 10_000);
        super::fragment_loop::ROWS_ONLY.store(false, Ordering::Relaxed);
        super::fragment_loop::NARROW_ONLY.store(false, Ordering::Relaxed);
        fb
    };
    for narrow in [false, true] {
        let (quads, rows) = (draw(false, narrow), draw(true, narrow));
        assert!(quads.color == rows.color && quads.depth == rows.depth, "narrow lanes: {narrow}");
    }
}

#[test]
fn flat_colour_computed_once_equals_every_fragment_shaded() {
    use std::sync::atomic::Ordering;
    // Flat triangles from slivers to 30 pixels, their colours probing the conversion's edges
    // (signed zeros, NaN, infinities, out of range, rounding boundaries).
    let specials = [0.0, -0.0, 1.0, 0.5 / 255.0, 254.5 / 255.0, f32::NAN, f32::INFINITY, -1.0, 2.0, 0.3];
    let mut seed = 7u32;
    let mut rnd = move || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (seed >> 8) as f32 / (1u32 << 24) as f32
    };
    let mut tris = Vec::new();
    for i in 0..400 {
        let size = [0.8, 2.0, 5.0, 12.0, 30.0][i % 5];
        let (cx, cy) = (rnd() * 44.0 - 2.0, rnd() * 34.0 - 2.0);
        let rgba = std::array::from_fn(|c| specials[(i * 3 + c * 7) % specials.len()]);
        let mut v = || vertex(cx + (rnd() - 0.5) * size, cy + (rnd() - 0.5) * size, rnd(), 1.0 + rnd(), rgba);
        tris.push([v(), v(), v()]);
    }
    let draw = |shade_flat: bool, narrow: bool, ops: &FragmentOps| {
        super::fragment_loop::SHADE_FLAT.store(shade_flat, Ordering::Relaxed);
        super::fragment_loop::NARROW_ONLY.store(narrow, Ordering::Relaxed);
        let mut fb = Framebuffer::new(41, 31);
        draw_triangles(&mut fb, &tris, Shading::Flat, ops);
        super::fragment_loop::SHADE_FLAT.store(false, Ordering::Relaxed);
        super::fragment_loop::NARROW_ONLY.store(false, Ordering::Relaxed);
        fb
    };
    let tested = FragmentOps { depth_test: Some(DepthFunc::LessEqual), ..Default::default() };
    for ops in [FragmentOps::default(), tested] {
        for narrow in [false, true] {
            let (once, every) = (draw(false, narrow, &ops), draw(true, narrow, &ops));
            assert!(once.color.iter().filter(|&&c| c != [0; 4]).count() > 200, "the triangles cover the frame");
            assert!(once.color == every.color && once.depth == every.depth, "narrow lanes: {narrow}, {ops:?}");
        }
    }
}
