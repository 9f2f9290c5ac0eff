//! A log-log scatter plot drawn into an [`RgbaImage`]: points coloured by series, shaped by
//! group, each group's Pareto frontier joined by a line, decade grid lines with labels, and a
//! legend, in a small built-in 5x7 pixel font. Enough for `glint tradeoff`'s figures.

use crate::image::RgbaImage;

pub struct Point {
    pub x: f64,
    pub y: f64,
    /// Colour index (shading model, texture filter).
    pub series: usize,
    /// Marker index (object): 0 disc, 1 triangle.
    pub group: usize,
    pub frontier: bool,
    pub label: String,
}

const WIDTH: u32 = 900;
const HEIGHT: u32 = 620;
const LEFT: i32 = 90;
const RIGHT: i32 = 200;
const TOP: i32 = 40;
const BOTTOM: i32 = 70;

const WHITE: [u8; 4] = [255, 255, 255, 255];
const BLACK: [u8; 4] = [0, 0, 0, 255];
const GRID: [u8; 4] = [225, 225, 225, 255];
const FRONTIER: [u8; 4] = [70, 70, 70, 255];
const LABEL: [u8; 4] = [110, 110, 110, 255];
pub const SERIES_COLOURS: [[u8; 4]; 10] = [
    [230, 120, 20, 255],
    [40, 100, 220, 255],
    [30, 160, 60, 255],
    [200, 40, 160, 255],
    [120, 80, 40, 255],
    [20, 170, 190, 255],
    [240, 190, 0, 255],
    [140, 140, 250, 255],
    [0, 100, 100, 255],
    [250, 80, 80, 255],
];

/// What a figure's title, colours, markers and frontier lines stand for.
pub struct Legend {
    pub title: &'static str,
    /// A name per colour (series).
    pub series: &'static [&'static str],
    /// A name per marker (group), when there is more than one.
    pub groups: &'static [&'static str],
    /// A name per group's frontier line.
    pub frontiers: &'static [&'static str],
}

/// `glint tradeoff`'s shading figure.
pub const SHADING: Legend = Legend {
    title: "GLINT TRADEOFF: ERROR AGAINST TIME (LOG-LOG)",
    series: &["FLAT", "SMOOTH", "PHONG"],
    groups: &["SPHERE", "TEAPOT"],
    frontiers: &["SPHERE PARETO", "TEAPOT PARETO"],
};

/// Mean channel error (y) against milliseconds per frame (x), both on log scales.
pub fn error_against_time(points: &[Point], legend: &Legend) -> RgbaImage {
    let mut canvas = Canvas::new(WIDTH, HEIGHT);
    let finite: Vec<&Point> = points.iter().filter(|p| p.x > 0.0 && p.y > 0.0 && p.x.is_finite() && p.y.is_finite()).collect();
    let x_axis = LogAxis::spanning(finite.iter().map(|p| p.x));
    let y_axis = LogAxis::spanning(finite.iter().map(|p| p.y));
    let (plot_w, plot_h) = (WIDTH as i32 - LEFT - RIGHT, HEIGHT as i32 - TOP - BOTTOM);
    let to_screen = |x: f64, y: f64| (LEFT + (x_axis.fraction(x) * plot_w as f64).round() as i32, TOP + plot_h - (y_axis.fraction(y) * plot_h as f64).round() as i32);
    draw_grid(&mut canvas, &x_axis, &y_axis, plot_w, plot_h);
    for group in 0..legend.frontiers.len() {
        let mut frontier: Vec<&&Point> = finite.iter().filter(|p| p.group == group && p.frontier).collect();
        frontier.sort_by(|a, b| a.x.total_cmp(&b.x));
        for pair in frontier.windows(2) {
            let (a, b) = (to_screen(pair[0].x, pair[0].y), to_screen(pair[1].x, pair[1].y));
            canvas.line(a, b, FRONTIER, if group == 0 { 0 } else { 6 });
        }
    }
    for p in &finite {
        let (x, y) = to_screen(p.x, p.y);
        let colour = SERIES_COLOURS[p.series % SERIES_COLOURS.len()];
        canvas.marker(x, y, p.group, colour, p.frontier);
        canvas.text(x + 7, y - 3, &p.label, LABEL);
    }
    draw_legend(&mut canvas, legend);
    canvas.text(LEFT + plot_w / 2 - 60, HEIGHT as i32 - 25, "MS PER FRAME", BLACK);
    canvas.text_vertical(18, TOP + plot_h / 2 + 70, "MEAN CHANNEL ERROR");
    canvas.text(LEFT, 15, legend.title, BLACK);
    canvas.image
}

/// A decade-aligned logarithmic axis.
struct LogAxis {
    low: f64,
    high: f64,
}

impl LogAxis {
    fn spanning(values: impl Iterator<Item = f64>) -> LogAxis {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for v in values {
            lo = lo.min(v.log10());
            hi = hi.max(v.log10());
        }
        if !lo.is_finite() {
            (lo, hi) = (0.0, 1.0);
        }
        let (low, high) = (lo.floor(), hi.ceil().max(lo.floor() + 1.0));
        LogAxis { low, high }
    }

    fn fraction(&self, v: f64) -> f64 {
        (v.log10() - self.low) / (self.high - self.low)
    }

    /// Tick values: each decade, and 2 and 5 times it.
    fn ticks(&self) -> Vec<(f64, bool)> {
        let mut ticks = Vec::new();
        for decade in self.low as i32..=self.high as i32 {
            let base = 10f64.powi(decade);
            for (m, major) in [(1.0, true), (2.0, false), (5.0, false)] {
                let v = base * m;
                if v.log10() <= self.high + 1e-9 {
                    ticks.push((v, major));
                }
            }
        }
        ticks
    }
}

fn tick_label(v: f64) -> String {
    if v >= 1.0 {
        format!("{v:.0}")
    } else {
        let digits = (-v.log10()).ceil() as usize;
        format!("{v:.digits$}")
    }
}

fn draw_grid(canvas: &mut Canvas, x_axis: &LogAxis, y_axis: &LogAxis, plot_w: i32, plot_h: i32) {
    for (v, major) in x_axis.ticks() {
        let x = LEFT + (x_axis.fraction(v) * plot_w as f64).round() as i32;
        canvas.line((x, TOP), (x, TOP + plot_h), if major { [200, 200, 200, 255] } else { GRID }, 0);
        let label = tick_label(v);
        canvas.text(x - 3 * label.len() as i32, TOP + plot_h + 8, &label, BLACK);
    }
    for (v, major) in y_axis.ticks() {
        let y = TOP + plot_h - (y_axis.fraction(v) * plot_h as f64).round() as i32;
        canvas.line((LEFT, y), (LEFT + plot_w, y), if major { [200, 200, 200, 255] } else { GRID }, 0);
        let label = tick_label(v);
        canvas.text(LEFT - 8 - 6 * label.len() as i32, y - 3, &label, BLACK);
    }
    let corners = [(LEFT, TOP), (LEFT + plot_w, TOP), (LEFT + plot_w, TOP + plot_h), (LEFT, TOP + plot_h)];
    for i in 0..4 {
        canvas.line(corners[i], corners[(i + 1) % 4], BLACK, 0);
    }
}

fn draw_legend(canvas: &mut Canvas, legend: &Legend) {
    let x = WIDTH as i32 - RIGHT + 20;
    let mut y = TOP + 10;
    for (colour, name) in SERIES_COLOURS.iter().zip(legend.series) {
        canvas.marker(x, y + 3, 0, *colour, true);
        canvas.text(x + 12, y, name, BLACK);
        y += 18;
    }
    y += 8;
    for (group, name) in legend.groups.iter().enumerate() {
        canvas.marker(x, y + 3, group, LABEL, true);
        canvas.text(x + 12, y, name, BLACK);
        y += 18;
    }
    y += 8;
    for (group, name) in legend.frontiers.iter().enumerate() {
        canvas.line((x - 6, y + 3), (x + 6, y + 3), FRONTIER, if group == 0 { 0 } else { 6 });
        canvas.text(x + 12, y, name, BLACK);
        y += 18;
    }
    canvas.text(x - 6, y + 4, "FILLED = ON", BLACK);
    canvas.text(x - 6, y + 14, "THE FRONTIER", BLACK);
}

struct Canvas {
    image: RgbaImage,
}

impl Canvas {
    fn new(w: u32, h: u32) -> Canvas {
        let mut image = RgbaImage::new(w, h);
        for y in 0..h {
            for x in 0..w {
                image.set_pixel(x, y, WHITE);
            }
        }
        Canvas { image }
    }

    fn put(&mut self, x: i32, y: i32, colour: [u8; 4]) {
        if x >= 0 && y >= 0 && (x as u32) < self.image.width() && (y as u32) < self.image.height() {
            self.image.set_pixel(x as u32, y as u32, colour);
        }
    }

    /// A one-pixel line (Bresenham); with `dash` > 0, drawn `dash` pixels on, `dash` off.
    fn line(&mut self, (x0, y0): (i32, i32), (x1, y1): (i32, i32), colour: [u8; 4], dash: i32) {
        let (dx, dy) = ((x1 - x0).abs(), -(y1 - y0).abs());
        let (sx, sy) = (if x0 < x1 { 1 } else { -1 }, if y0 < y1 { 1 } else { -1 });
        let (mut x, mut y, mut err, mut step) = (x0, y0, dx + dy, 0);
        loop {
            if dash == 0 || (step / dash) % 2 == 0 {
                self.put(x, y, colour);
                self.put(x, y + 1, colour);
            }
            if x == x1 && y == y1 {
                break;
            }
            let e2 = 2 * err;
            if e2 >= dy {
                err += dy;
                x += sx;
            }
            if e2 <= dx {
                err += dx;
                y += sy;
            }
            step += 1;
        }
    }

    /// A disc (group 0) or upward triangle (group 1) of radius 5: filled, or an outline.
    fn marker(&mut self, cx: i32, cy: i32, group: usize, colour: [u8; 4], filled: bool) {
        const R: i32 = 5;
        for dy in -R..=R {
            for dx in -R..=R {
                let (inside, edge) = if group == 0 {
                    let d = dx * dx + dy * dy;
                    (d <= R * R, d > (R - 2) * (R - 2))
                } else {
                    // Apex at the top: the half-width grows from 0 at dy = -R to R at dy = R.
                    let half = (dy + R) / 2;
                    (dx.abs() <= half, dy >= R - 1 || dx.abs() >= half - 1)
                };
                if inside && (filled || edge) {
                    self.put(cx + dx, cy + dy, colour);
                }
            }
        }
    }

    fn text(&mut self, x: i32, y: i32, text: &str, colour: [u8; 4]) {
        for (i, c) in text.chars().enumerate() {
            let rows = glyph(c);
            for (r, bits) in rows.iter().enumerate() {
                for col in 0..5 {
                    if bits & (0x10 >> col) != 0 {
                        self.put(x + 6 * i as i32 + col, y + r as i32, colour);
                    }
                }
            }
        }
    }

    /// Text reading upwards, its first letter at the bottom (`y`).
    fn text_vertical(&mut self, x: i32, y: i32, text: &str) {
        for (i, c) in text.chars().enumerate() {
            for (r, bits) in glyph(c).iter().enumerate() {
                for col in 0..5 {
                    if bits & (0x10 >> col) != 0 {
                        self.put(x + r as i32, y - 6 * i as i32 - col, BLACK);
                    }
                }
            }
        }
    }
}

/// The 5x7 glyph of `c` (rows top first, bit 4 leftmost); unknown characters are blank.
fn glyph(c: char) -> [u8; 7] {
    match c.to_ascii_uppercase() {
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        '.' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C],
        '-' => [0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00],
        ':' => [0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00],
        '=' => [0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00],
        '(' => [0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02],
        ')' => [0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08],
        '/' => [0x01, 0x01, 0x02, 0x04, 0x08, 0x10, 0x10],
        'A' => [0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'B' => [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E],
        'C' => [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E],
        'D' => [0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C],
        'E' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F],
        'F' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10],
        'G' => [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F],
        'H' => [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'I' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'J' => [0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C],
        'K' => [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11],
        'L' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F],
        'M' => [0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11],
        'N' => [0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11],
        'O' => [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'P' => [0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10],
        'Q' => [0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D],
        'R' => [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11],
        'S' => [0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E],
        'T' => [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'U' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'V' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04],
        'W' => [0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A],
        'X' => [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11],
        'Y' => [0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04],
        'Z' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F],
        _ => [0; 7],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_axis_spans_whole_decades() {
        let axis = LogAxis::spanning([0.3, 42.0].into_iter());
        assert_eq!((axis.low, axis.high), (-1.0, 2.0));
        assert!((axis.fraction(1.0) - 1.0 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn points_are_drawn_in_their_series_colour() {
        let points = [
            Point { x: 1.0, y: 1.0, series: 0, group: 0, frontier: true, label: "8".into() },
            Point { x: 10.0, y: 0.1, series: 2, group: 1, frontier: true, label: "16".into() },
        ];
        // The legend shows every colour; the points add to their own colours only.
        let (image, legend_only) = (error_against_time(&points, &SHADING), error_against_time(&[], &SHADING));
        let added = |c: [u8; 4]| image.pixels().filter(|p| *p == c).count() as i64 - legend_only.pixels().filter(|p| *p == c).count() as i64;
        assert!(added(SERIES_COLOURS[0]) > 20);
        assert!(added(SERIES_COLOURS[2]) > 10);
        assert_eq!(added(SERIES_COLOURS[1]), 0);
    }
}
