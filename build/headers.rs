//! include/GL/gl.h and include/GL/glut.h: cbindgen reads the generated entry points (and the
//! vocabulary's types and enums) and writes the declarations; the files are committed, so
//! `glint cc` and plain `gcc -I include` see them without a build. A header is rewritten only
//! when its text changes. A cbindgen failure keeps the previous header and warns, so one bad
//! line never blocks all work; tests/headers.rs catches a header left stale.

use std::fs;
use std::path::PathBuf;

pub struct HeaderSpec {
    pub config: PathBuf,
    pub output: PathBuf,
    /// The files handed to cbindgen.
    pub sources: Vec<PathBuf>,
    /// Type aliases to emit although no function uses them (the PFN...PROC typedefs).
    pub extra_items: Vec<String>,
    /// Replaces the line `/* @GENERATED_DEFINES@ */` of the configured header text.
    pub defines: String,
}

pub fn write_header(spec: &HeaderSpec) {
    let name = spec.output.display();
    match generate(spec) {
        Ok(text) => {
            if fs::read_to_string(&spec.output).ok().as_deref() != Some(text.as_str()) {
                let written = spec.output.parent().map_or(Ok(()), fs::create_dir_all).and_then(|_| fs::write(&spec.output, text));
                if let Err(e) = written {
                    println!("cargo:warning=could not write {name}: {e}");
                }
            }
        }
        Err(e) => println!("cargo:warning={name} not regenerated (kept the old one): {e}"),
    }
}

fn generate(spec: &HeaderSpec) -> Result<String, String> {
    let mut config = cbindgen::Config::from_file(&spec.config).map_err(|e| e.to_string())?;
    config.header = config.header.map(|h| h.replace("/* @GENERATED_DEFINES@ */", spec.defines.trim_end()));
    let mut builder = cbindgen::Builder::new().with_config(config).with_parse_deps(false);
    for source in &spec.sources {
        builder = builder.with_src(source);
    }
    // cbindgen drops type aliases that no function uses unless they are named.
    for item in &spec.extra_items {
        builder = builder.include_item(item);
    }
    let mut out = Vec::new();
    builder.generate().map_err(|e| e.to_string())?.write(&mut out);
    let text = String::from_utf8(out).map_err(|e| e.to_string())?;
    let lines: Vec<String> = text.lines().map(c89_comment).map(hex_define).collect();
    Ok(without_blank_lines_in_runs(&lines).join("\n") + "\n")
}

/// cbindgen puts a blank line after every item; 700 #defines read better as one block.
fn without_blank_lines_in_runs(lines: &[String]) -> Vec<String> {
    let is_one_liner = |line: &str| {
        (line.starts_with("#define ") && !line.ends_with('\\')) || (line.starts_with("typedef ") && line.ends_with(';'))
    };
    let same_kind = |a: &str, b: &str| a.split(' ').next() == b.split(' ').next();
    let mut kept: Vec<String> = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let previous = kept.last().map(String::as_str).unwrap_or("");
        let next = lines.get(i + 1).map(String::as_str).unwrap_or("");
        let inside_run = line.is_empty() && is_one_liner(previous) && is_one_liner(next) && same_kind(previous, next);
        if !inside_run {
            kept.push(line.clone());
        }
    }
    kept
}

/// cbindgen ends its `#endif` lines with `// ...` comments, which strict C89 (`gcc -ansi
/// -pedantic`) rejects; old course code still builds that way.
fn c89_comment(line: &str) -> String {
    match line.split_once("// ") {
        Some((code, comment)) if code.starts_with('#') || code.starts_with('}') => {
            format!("{}  /* {comment} */", code.trim_end())
        }
        _ => line.to_string(),
    }
}

/// cbindgen writes every integer constant in decimal; GL and GLUT values read best in hex, as
/// the specifications list them (`#define GL_TEXTURE_2D 0x0DE1`).
fn hex_define(line: String) -> String {
    let mut words = line.split(' ');
    let (Some("#define"), Some(name), Some(value), None) = (words.next(), words.next(), words.next(), words.next())
    else {
        return line;
    };
    match value.parse::<u64>() {
        Ok(n) if n >= 16 => format!("#define {name} 0x{n:04X}"),
        _ => line,
    }
}
