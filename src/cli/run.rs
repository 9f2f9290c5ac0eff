//! `glint run`: runs a GL program with glint as its GL and GLUT.
//!
//! The program can be any binary built for the system's GL (`gcc prog.c -lglut -lGLU -lGL`), for
//! Mesa's OSMesa (`-lOSMesa`), or with `glint cc`: glint-lib/ goes first on LD_LIBRARY_PATH, so
//! each of libGL.so.1, libglut.so.3.12, libOpenGL.so.0 (which libGLU needs) and libOSMesa.so.8
//! loads libglint.so. Options reach
//! glint's GLUT through the environment; the program's exit status is passed through.

use super::libdir;
use std::ffi::OsString;
use std::process::Command;

/// What `glint run` was asked to do.
#[derive(Debug, Default, PartialEq)]
pub struct RunOptions {
    pub out: Option<String>,
    pub frames: Option<String>,
    pub backend: Option<String>,
    pub driver: Option<String>,
    /// The input script (`--input FILE`).
    pub input: Option<String>,
    /// Keys typed one a frame (`--keys STRING`).
    pub keys: Option<String>,
    /// Write every Kth frame (`--every K`).
    pub every: Option<String>,
    /// `--window`: a real window where a display exists, instead of a headless run.
    pub window: bool,
    /// The program and its arguments.
    pub program: Vec<String>,
}

/// The OSMesa driver when none is named.
const DEFAULT_DRIVER: &str = "softpipe";

/// Entry point of `glint run ARGS...`; returns the program's exit code.
pub fn main(args: &[String]) -> i32 {
    let options = match parse(args) {
        Ok(options) => options,
        Err(e) => {
            eprintln!("glint run: {e}\n{}", super::help::usage("run"));
            return 2;
        }
    };
    let lib_dir = match libdir::lib_dir() {
        Ok(dir) => dir,
        Err(e) => {
            eprintln!("glint run: {e}");
            return 2;
        }
    };
    let mut command = Command::new(&options.program[0]);
    command.args(&options.program[1..]);
    for (name, value) in environment(&options, &lib_dir.display().to_string()) {
        command.env(name, value);
    }
    super::run_to_exit_code(&mut command, &options.program[0])
}

/// Reads the options up to `--` or the first argument that is not an option.
pub fn parse(args: &[String]) -> Result<RunOptions, String> {
    let mut options = RunOptions::default();
    let mut i = 0;
    while i < args.len() {
        let arg = args[i].as_str();
        if arg == "--" {
            i += 1;
            break;
        }
        if arg == "--window" {
            options.window = true;
            i += 1;
            continue;
        }
        let slot = match arg {
            "--out" => &mut options.out,
            "--frames" => &mut options.frames,
            "--backend" => &mut options.backend,
            "--driver" => &mut options.driver,
            "--input" => &mut options.input,
            "--keys" => &mut options.keys,
            "--every" => &mut options.every,
            _ if arg.starts_with("--") => return Err(format!("unknown option {arg}")),
            _ => break,
        };
        let value = args.get(i + 1).ok_or_else(|| format!("{arg} needs a value"))?;
        *slot = Some(value.clone());
        i += 2;
    }
    options.program = args[i..].to_vec();
    check(&options)?;
    Ok(options)
}

fn check(options: &RunOptions) -> Result<(), String> {
    if options.program.is_empty() {
        return Err("no program to run".to_string());
    }
    if let Some(frames) = &options.frames {
        frames.parse::<u32>().map_err(|_| format!("--frames wants a whole number, not {frames}"))?;
    }
    if let Some(out) = &options.out {
        check_output_file(out)?;
    }
    if let Some(every) = &options.every {
        every.parse::<u32>().ok().filter(|&k| k > 0).ok_or_else(|| format!("--every wants a whole number from 1, not {every}"))?;
        let numbered = options.out.as_deref().and_then(crate::glut::capture::frame_placeholder).is_some();
        if !numbered {
            return Err("--every needs --out with a frame number in the name, such as shot-%03d.png".to_string());
        }
    }
    if options.input.is_some() && options.keys.is_some() {
        return Err("--input and --keys cannot be given together".to_string());
    }
    // A bad script line is said before the program starts.
    if let Some(input) = &options.input {
        crate::glut::script::read_file(std::path::Path::new(input))?;
    }
    one_of("--backend", &options.backend, &["glint", "osmesa"])?;
    one_of("--driver", &options.driver, &["softpipe", "llvmpipe"])
}

/// Refuses, before the program runs, a frame file glint could not write: a format it does
/// not write, or a directory that is not there.
pub fn check_output_file(out: &str) -> Result<(), String> {
    let path = std::path::Path::new(out);
    let extension = path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
    if !matches!(extension.as_deref(), Some("png" | "ppm")) {
        return Err(format!("--out {out}: glint writes .png and .ppm images"));
    }
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(std::path::Path::new("."));
    if !dir.is_dir() {
        return Err(format!("--out {out}: there is no directory {}", dir.display()));
    }
    Ok(())
}

fn one_of(option: &str, value: &Option<String>, allowed: &[&str]) -> Result<(), String> {
    match value {
        Some(v) if !allowed.contains(&v.as_str()) => Err(format!("{option} is one of {}, not {v}", allowed.join(", "))),
        _ => Ok(()),
    }
}

/// The variables set for the program.
pub fn environment(options: &RunOptions, lib_dir: &str) -> Vec<(&'static str, OsString)> {
    let backend = options.backend.as_deref().unwrap_or("glint");
    let mut env = vec![
        ("LD_LIBRARY_PATH", prepend(lib_dir.as_ref(), std::env::var_os("LD_LIBRARY_PATH"))),
        ("GLINT_BACKEND", backend.into()),
    ];
    // The reference backend's library, preloaded by its path (glint-lib/ answers to its name
    // too) so that its gl* symbols come before glint's. When Mesa's is not there, libglint's
    // constructor says so.
    if backend == "osmesa" {
        if let Ok(mesa) = crate::dynlib::mesa_osmesa_path() {
            env.push(("LD_PRELOAD", prepend(mesa.as_os_str(), std::env::var_os("LD_PRELOAD"))));
        }
    }
    let driver = options.driver.clone().map(OsString::from);
    if let Some(driver) = driver.clone().or_else(|| (backend == "osmesa").then(default_driver)) {
        env.push(("GALLIUM_DRIVER", driver));
    }
    let input = options.input.as_ref().map(|path| std::path::absolute(path).map_or(path.clone(), |p| p.display().to_string()));
    let passed = [
        ("GLINT_OUT", &options.out),
        ("GLINT_FRAMES", &options.frames),
        ("GLINT_INPUT", &input),
        ("GLINT_KEYS", &options.keys),
        ("GLINT_EVERY", &options.every),
    ];
    env.extend(passed.into_iter().filter_map(|(name, value)| value.as_ref().map(|v| (name, v.into()))));
    if !options.window {
        // A run is headless, even where a display exists (a program started directly is not).
        env.push(("GLINT_HEADLESS", "1".into()));
    }
    env
}

/// The OSMesa driver when `--driver` names none: the one the environment names, else softpipe,
/// the exact reference and `glint diff`'s default (OSMesa's own default is llvmpipe).
fn default_driver() -> OsString {
    std::env::var_os("GALLIUM_DRIVER").filter(|d| !d.is_empty()).unwrap_or_else(|| DEFAULT_DRIVER.into())
}

fn prepend(first: &std::ffi::OsStr, rest: Option<OsString>) -> OsString {
    crate::reference::preload::prepend_path(first, rest.as_deref())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn options_then_program_after_double_dash() {
        let got = parse(&args(&["--out", "a.png", "--frames", "3", "--", "./p", "--out", "x"])).unwrap();
        assert_eq!(got.out.as_deref(), Some("a.png"));
        assert_eq!(got.frames.as_deref(), Some("3"));
        assert_eq!(got.program, args(&["./p", "--out", "x"]));
    }

    #[test]
    fn the_program_may_follow_the_options_directly() {
        let got = parse(&args(&["--backend", "osmesa", "./p", "1"])).unwrap();
        assert_eq!(got.backend.as_deref(), Some("osmesa"));
        assert_eq!(got.program, args(&["./p", "1"]));
    }

    #[test]
    fn bad_options_are_refused() {
        assert!(parse(&args(&["--frames", "many", "./p"])).is_err());
        assert!(parse(&args(&["--backend", "mesa", "./p"])).is_err());
        assert!(parse(&args(&["--driver", "swrast", "./p"])).is_err());
        assert!(parse(&args(&["--colour", "red", "./p"])).is_err());
        assert!(parse(&args(&["--out"])).is_err());
        assert!(parse(&args(&["--out", "a.png"])).is_err());
        assert!(parse(&args(&["--out", "a.jpg", "./p"])).is_err());
        assert!(parse(&args(&["--out", "/nonexistent/a.png", "./p"])).is_err());
        assert!(parse(&args(&["--out", "A.PNG", "./p"])).is_ok());
    }

    #[test]
    fn input_options_are_checked_and_passed() {
        let dir = std::env::temp_dir().join(format!("glint-run-input-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let good = dir.join("good.txt");
        let bad = dir.join("bad.txt");
        std::fs::write(&good, "2 key a\n").unwrap();
        std::fs::write(&bad, "2 key a\n3 hop\n").unwrap();
        let error = parse(&args(&["--input", bad.to_str().unwrap(), "./p"])).unwrap_err();
        assert!(error.contains("line 2: unknown event \"hop\""), "{error}");
        let options = parse(&args(&["--input", good.to_str().unwrap(), "--every", "2", "--out", "s-%02d.png", "./p"])).unwrap();
        let env = environment(&options, "/l");
        let value = |name: &str| env.iter().find(|(n, _)| *n == name).map(|(_, v)| v.clone());
        assert_eq!(value("GLINT_INPUT"), Some(good.clone().into()));
        assert_eq!(value("GLINT_EVERY"), Some("2".into()));
        assert!(parse(&args(&["--every", "2", "--out", "s.png", "./p"])).is_err(), "--every without a numbered name");
        assert!(parse(&args(&["--every", "0", "--out", "s-%d.png", "./p"])).is_err());
        assert!(parse(&args(&["--keys", "ab", "--input", good.to_str().unwrap(), "./p"])).is_err());
        assert_eq!(parse(&args(&["--keys", "ab", "./p"])).unwrap().keys.as_deref(), Some("ab"));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn runs_are_headless_unless_a_window_is_asked_for() {
        let headless = |list: &[&str]| environment(&parse(&args(list)).unwrap(), "/l").iter().any(|(n, v)| *n == "GLINT_HEADLESS" && v == "1");
        assert!(headless(&["./p"]));
        assert!(!headless(&["--window", "--out", "a.png", "./p"]));
        assert_eq!(parse(&args(&["--window", "./p", "--window"])).unwrap().program, args(&["./p", "--window"]));
    }

    #[test]
    fn the_osmesa_driver_defaults_to_softpipe() {
        let driver = |list: &[&str]| -> Option<OsString> {
            let options = parse(&args(list)).unwrap();
            environment(&options, "/l").into_iter().find(|(n, _)| *n == "GALLIUM_DRIVER").map(|(_, v)| v)
        };
        assert_eq!(driver(&["./p"]), None, "glint's own backend needs no driver");
        if std::env::var_os("GALLIUM_DRIVER").is_none() {
            assert_eq!(driver(&["--backend", "osmesa", "./p"]), Some("softpipe".into()));
        }
        assert_eq!(driver(&["--backend", "osmesa", "--driver", "llvmpipe", "./p"]), Some("llvmpipe".into()));
    }

    #[test]
    fn prepend_keeps_what_was_there() {
        assert_eq!(prepend("/a".as_ref(), Some("/b:/c".into())), OsString::from("/a:/b:/c"));
        assert_eq!(prepend("/a".as_ref(), Some("".into())), OsString::from("/a"));
        assert_eq!(prepend("/a".as_ref(), None), OsString::from("/a"));
    }
}
