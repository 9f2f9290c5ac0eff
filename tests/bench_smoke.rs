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

/// The texture filters' trade: a row per filter, and the orderings sampling theory leaves no
/// doubt about on a floor that recedes to the horizon: every mipmapped filter is closer to the
/// supersampled reference than both filters without mipmaps, blending levels and texels
/// (GL_LINEAR_MIPMAP_LINEAR) is no worse than taking the nearest of each, and anisotropic
/// filtering is closer still.
#[test]
fn tradeoff_textures_quick_ranks_the_filters() {
    let dir = std::env::temp_dir().join(format!("glint-tradeoff-textures-smoke-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let output = glint().args(["tradeoff", "--textures", "--quick", "--out-dir"]).arg(&dir).output().expect("run glint tradeoff --textures");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "glint tradeoff --textures --quick failed:\n{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    assert!(stdout.lines().any(|l| l.starts_with("filter") && l.contains("PSNR")), "{stdout}");
    let mean_error = |filter: &str| -> f64 {
        let row = stdout.lines().find(|l| l.split_whitespace().next() == Some(filter)).unwrap_or_else(|| panic!("no {filter} row in\n{stdout}"));
        let figures: Vec<f64> = row.split_whitespace().skip(1).take(4).map(|f| f.parse().unwrap_or_else(|_| panic!("{row}"))).collect();
        assert_eq!(figures.len(), 4, "{row}");
        assert!(figures.iter().all(|f| f.is_finite() && *f > 0.0), "{row}");
        figures[1]
    };
    let plain = ["NEAREST", "LINEAR"].map(mean_error);
    let mipmapped = ["NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_NEAREST", "NEAREST_MIPMAP_LINEAR", "LINEAR_MIPMAP_LINEAR"].map(mean_error);
    for (i, m) in mipmapped.iter().enumerate() {
        assert!(plain.iter().all(|p| m < p), "mipmapped filter {i} ({m}) not better than {plain:?}\n{stdout}");
    }
    assert!(mipmapped[3] <= mipmapped[0], "{stdout}");
    // Anisotropy takes the level from the footprint's minor axis and averages along the major
    // one: on a floor seen at a grazing angle it is sharper than any isotropic filter and no
    // blurrier than the supersampled reference, so each step up is closer to it.
    let anisotropic = ["ANISOTROPIC_2", "ANISOTROPIC_4", "ANISOTROPIC_8", "ANISOTROPIC_16"].map(mean_error);
    assert!(anisotropic.iter().all(|a| *a < mipmapped[3]), "{anisotropic:?} against {}\n{stdout}", mipmapped[3]);
    assert!(anisotropic.windows(2).all(|pair| pair[1] <= pair[0]), "{anisotropic:?}\n{stdout}");
    let plot = glint::image::RgbaImage::load(&dir.join("tradeoff_textures.png")).expect("the plot");
    assert!(plot.width() > 0 && plot.height() > 0);
    let md = std::fs::read_to_string(dir.join("tradeoff_textures.md")).expect("the README text");
    assert!(md.contains("| filter |") && md.contains("tradeoff_textures.png"), "{md}");
    std::fs::remove_dir_all(&dir).unwrap();
}
