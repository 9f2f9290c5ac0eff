//! docs/api-surface.md's status column agrees with the API descriptions: a gl* or glut*
//! function it lists as "missing" is a `stub` line of src/abi/gl.api or src/glut/glut.api, and
//! one it lists as working ("works", "untested") is implemented there. The table itself is
//! written by tools/api_surface.py; this keeps it from going stale when a stub is implemented.

mod common;
#[path = "../build/api.rs"]
mod api;

use common::repo;

fn described(file: &str) -> api::Api {
    let text = std::fs::read_to_string(repo().join(file)).expect("description");
    api::parse(file, &text).unwrap_or_else(|e| panic!("{e}"))
}

/// The (function, status) rows of the table.
fn documented() -> Vec<(String, String)> {
    let text = std::fs::read_to_string(repo().join("docs/api-surface.md")).expect("docs/api-surface.md");
    text.lines()
        .filter_map(|line| {
            let cells: Vec<&str> = line.split('|').map(str::trim).collect();
            match cells.as_slice() {
                ["", function, _, status, _, ""] if function.starts_with("gl") => Some((function.to_string(), status.to_string())),
                _ => None,
            }
        })
        .collect()
}

#[test]
fn the_status_column_matches_the_descriptions() {
    let (gl, glut) = (described("src/abi/gl.api"), described("src/glut/glut.api"));
    let rows = documented();
    assert!(rows.len() > 100, "only {} rows read from docs/api-surface.md", rows.len());
    let mut wrong = Vec::new();
    for (function, status) in rows {
        // GLU is the system's library, not glint's.
        if function.starts_with("glu") && !function.starts_with("glut") {
            continue;
        }
        let (api, file) = if function.starts_with("glut") { (&glut, "glut.api") } else { (&gl, "gl.api") };
        let Some(entry) = api.entry(&function) else {
            wrong.push(format!("{function}: listed, but {file} does not declare it"));
            continue;
        };
        let stub = api.is_stub(entry);
        match status.as_str() {
            "missing" if !stub => wrong.push(format!("{function}: listed as missing, but {file} implements it")),
            "works" | "untested" if stub => wrong.push(format!("{function}: listed as {status}, but {file} has it as a stub")),
            "missing" | "works" | "untested" => {}
            other => wrong.push(format!("{function}: unknown status {other:?}")),
        }
    }
    assert!(wrong.is_empty(), "run `python3 tools/api_surface.py` (docs/api-surface.md is stale):\n{}", wrong.join("\n"));
}
