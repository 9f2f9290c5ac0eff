//! `glint diff --batch`, end to end: a list of C-suite programs (most within tolerance, one
//! beyond it on purpose, one that cannot render) rendered two at a time, report.json checked
//! against `glint diff` of each program alone, and report.html opened in headless Chromium.

mod common;

use common::{glint, output, repo, scratch, succeed};
use glint::cli::batch::report::Report;
use glint::cli::diff::{Figures, Verdict};
use glint::image::RgbaImage;
use std::path::Path;
use std::process::Command;

/// The list, with its line numbers and what each line must come to.
const LIST: &str = "\
# glint diff --batch test list: two programs of the C suite, one drawn differently on glint
# on purpose, and one that was never built.
./core_clear
./marks --mark glint

./core_triangles_smooth
./never-built -x          # no such program: neither side can render it
./marks
";
const EXPECTED: [(usize, Verdict); 5] =
    [(3, Verdict::Within), (4, Verdict::Beyond), (6, Verdict::Within), (7, Verdict::Error), (8, Verdict::Within)];
/// Failures first (could not render, beyond), then the rest in the list's order.
const FAILURES_FIRST: [usize; 5] = [7, 4, 3, 6, 8];

#[test]
fn a_batch_matches_single_diffs_and_its_page_shows_every_row() {
    common::library();
    let dir = scratch("batch-diff");
    build(&repo().join("c_tests/core_clear.c"), &dir);
    build(&repo().join("c_tests/core_triangles_smooth.c"), &dir);
    build(&repo().join("tests/batch/marks.c"), &dir);
    std::fs::write(dir.join("list.txt"), LIST).unwrap();

    let out_dir = dir.join("out");
    let batch = output(
        Command::new(glint())
            .args(["diff", "--batch"])
            .arg(dir.join("list.txt"))
            .args(["-j", "2", "--out-dir"])
            .arg(&out_dir),
    );
    let stdout = String::from_utf8_lossy(&batch.stdout);
    let stderr = String::from_utf8_lossy(&batch.stderr);
    assert_eq!(batch.status.code(), Some(2), "a program could not render\n{stdout}{stderr}");
    assert!(
        stdout.starts_with("5 programs: 3 within tolerance, 1 beyond, 1 could not render; report: "),
        "{stdout}"
    );
    assert_eq!(stderr.lines().filter(|l| l.starts_with('[')).count(), 5, "a plain line a program off a terminal:\n{stderr}");

    let report = Report::load(&out_dir).unwrap();
    let found: Vec<(usize, Verdict)> = report.rows.iter().map(|r| (r.line, r.status)).collect();
    assert_eq!(found, EXPECTED);
    for row in &report.rows {
        match row.status {
            Verdict::Error => {
                let error = row.error.as_deref().unwrap_or("");
                assert!(error.contains("glint could not render") && error.contains("never-built"), "{error}");
                assert!(row.figures.is_none() && row.heat_map.is_none());
            }
            _ => {
                let (figures, status) = diff_alone(&dir, &row.command);
                assert_eq!(row.figures.as_ref(), Some(&figures), "line {}: the batch's figures are glint diff's", row.line);
                assert_eq!(row.status, status, "line {}", row.line);
                for image in [&row.glint_image, &row.reference_image, &row.heat_map] {
                    assert!(out_dir.join(image.as_deref().unwrap_or("missing")).is_file(), "line {}: {image:?}", row.line);
                }
            }
        }
    }

    if !chromium_installed() {
        eprintln!("SKIPPED the browser half of this test: no `chromium` on PATH (./run-tests installs Debian's chromium package)");
        return;
    }
    let page = format!("file://{}", out_dir.join("report.html").display());
    let screenshot = dir.join("report.png");
    let dom = chromium(&page, Some(&screenshot), &dir.join("chromium-1"));
    assert_eq!(row_lines(&dom), FAILURES_FIRST, "the page lists failures first");
    check_screenshot(&screenshot);
    // The sorting script runs in the browser: the address asks for the list's order, reversed.
    let sorted = chromium(&format!("{page}#sort=-line"), None, &dir.join("chromium-2"));
    assert_eq!(row_lines(&sorted), [8, 7, 6, 4, 3], "sorted by line, descending");
    assert!(sorted.contains("data-key=\"line\" data-first=\"ascending\" data-type=\"number\" aria-sort=\"descending\""));
}

/// `glint cc SOURCE -o DIR/NAME`.
fn build(source: &Path, dir: &Path) {
    let name = source.file_stem().unwrap();
    succeed(Command::new(glint()).arg("cc").arg(source).arg("-o").arg(dir.join(name)));
}

/// The figures and verdict of `glint diff --json -- COMMAND`, run in `dir` as the batch runs it.
fn diff_alone(dir: &Path, command: &[String]) -> (Figures, Verdict) {
    let out_dir = dir.join("alone").join(command.join("_").replace(['/', '.', ' '], ""));
    let run = output(Command::new(glint()).current_dir(dir).args(["diff", "--json", "--out-dir"]).arg(&out_dir).arg("--").args(command));
    let json = String::from_utf8_lossy(&run.stdout);
    let figures: Figures = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{command:?}: {e}: {json}"));
    let status: serde_json::Value = serde_json::from_str(&json).unwrap();
    let status: Verdict = serde_json::from_value(status["status"].clone()).unwrap();
    (figures, status)
}

/// Opens `url` in headless Chromium; returns the DOM after the page's script ran, and takes
/// a screenshot when asked.
fn chromium(url: &str, screenshot: Option<&Path>, profile: &Path) -> String {
    let mut command = Command::new("chromium");
    command.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--force-color-profile=srgb",
        "--hide-scrollbars",
        "--window-size=1400,1200",
        "--dump-dom",
    ]);
    command.arg(format!("--user-data-dir={}", profile.display()));
    if let Some(path) = screenshot {
        command.arg(format!("--screenshot={}", path.display()));
    }
    let run = command.arg(url).output().unwrap_or_else(|e| panic!("cannot run chromium: {e}"));
    assert!(run.status.success(), "chromium failed: {}", String::from_utf8_lossy(&run.stderr));
    String::from_utf8_lossy(&run.stdout).into_owned()
}

/// Whether a `chromium` can be started at all; any other failure of it fails the test.
fn chromium_installed() -> bool {
    match Command::new("chromium").arg("--version").output() {
        Ok(_) => true,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => false,
        Err(e) => panic!("cannot run chromium: {e}"),
    }
}

/// The list lines of the table's rows, top to bottom.
fn row_lines(dom: &str) -> Vec<usize> {
    dom.split("<tr id=\"line-").skip(1).filter_map(|rest| rest.split('"').next()?.parse().ok()).collect()
}

/// The screenshot shows the table: not blank, the images drawn (many colours), and the heat
/// map's red over the quarter that glint marked (8000 pixels, thumbnailed; the legend's red
/// swatch is a few hundred).
fn check_screenshot(path: &Path) {
    let shot = RgbaImage::load(path).unwrap();
    let near = |p: [u8; 4], q: [u8; 4]| (0..3).all(|c| p[c].abs_diff(q[c]) <= 6);
    let count = |colour: [u8; 4]| shot.pixels().filter(|&p| near(p, colour)).count();
    let white = count([255, 255, 255, 255]);
    assert!(white < shot.pixels().count() * 95 / 100, "the screenshot is nearly blank ({white} white pixels)");
    let red = count(glint::image::diff::OFF_BEYOND_8_COLOUR);
    assert!(red > 1000, "no heat map red in the screenshot ({red} pixels)");
    let colours: std::collections::HashSet<[u8; 4]> = shot.pixels().collect();
    assert!(colours.len() > 1000, "only {} colours: are the images missing?", colours.len());
}
