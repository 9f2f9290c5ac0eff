//! Smoke runs of `glint bench --quick` and `glint tradeoff --quick`, as CI runs them: they must
//! finish, exit 0 and print their tables. No timing is asserted (benchmarks are not timed tests).

use std::process::Command;

fn glint() -> Command {
    Command::new(env!("CARGO_BIN_EXE_glint"))
}

#[test]
fn bench_quick_prints_a_row_per_small_scene_on_every_target() {
    let output = glint().args(["bench", "--quick"]).output().expect("run glint bench");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "glint bench --quick failed:\n{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    let header = stdout.lines().find(|l| l.starts_with("scene")).expect("a table header");
    for column in ["glint", "llvmpipe", "softpipe", "null-gl", "glint/llvm", "glint/soft", "floor%"] {
        assert!(header.contains(column), "no {column} column in {header}");
    }
    for scene in ["spheres", "flat", "lights8", "phong", "texmip"] {
        let row = stdout.lines().find(|l| l.split_whitespace().next() == Some(scene)).unwrap_or_else(|| panic!("no {scene} row in\n{stdout}"));
        // Every figure is a number (a failed run would have ended the command, NaN shows a gap).
        assert!(!row.contains("NaN"), "{row}");
    }
}

#[test]
fn bench_json_is_one_object_with_every_target() {
    let output = glint().args(["bench", "--quick", "--scene", "spheres", "--json"]).output().expect("run glint bench");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(stdout.trim_start().starts_with('{') && stdout.trim_end().ends_with('}'), "{stdout}");
    for key in ["\"spheres\"", "\"glint\"", "\"llvmpipe\"", "\"softpipe\"", "\"null-gl\"", "\"glint_over_llvmpipe\""] {
        assert!(stdout.contains(key), "no {key} in {stdout}");
    }
}

#[test]
fn tradeoff_quick_prints_its_table_and_writes_the_plot_and_readme_text() {
    let dir = std::env::temp_dir().join(format!("glint-tradeoff-smoke-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let output = glint().args(["tradeoff", "--quick", "--out-dir"]).arg(&dir).output().expect("run glint tradeoff");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "glint tradeoff --quick failed:\n{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    assert!(stdout.lines().any(|l| l.starts_with("object") && l.contains("PSNR")), "{stdout}");
    for object in ["sphere", "teapot"] {
        for shading in ["flat", "smooth", "phong"] {
            let rows = stdout.lines().filter(|l| l.starts_with(object) && l.split_whitespace().nth(3) == Some(shading)).count();
            assert_eq!(rows, 3, "{object} {shading} rows in\n{stdout}");
        }
    }
    let plot = glint::image::RgbaImage::load(&dir.join("tradeoff.png")).expect("the plot");
    assert!(plot.width() > 0 && plot.height() > 0);
    let md = std::fs::read_to_string(dir.join("tradeoff.md")).expect("the README text");
    assert!(md.contains("| object |") && md.contains("tradeoff.png"), "{md}");
    std::fs::remove_dir_all(&dir).unwrap();
}
