//! `glint run`: runs a GL program with glint as its GL and GLUT.
//!
//! The program can be any binary built for the system's GL (`gcc prog.c -lglut -lGLU -lGL`) or
//! with `glint cc`: glint-lib/ goes first on LD_LIBRARY_PATH, so each of libGL.so.1,
//! libglut.so.3.12 and libOpenGL.so.0 (which libGLU needs) loads libglint.so. Options reach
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
    /// The program and its arguments.
    pub program: Vec<String>,
}

const USAGE: &str = "usage: glint run [--out FILE.png|FILE.ppm] [--frames N] [--backend glint|osmesa] \
                     [--driver softpipe|llvmpipe] [--] PROGRAM [ARGS...]";

/// The reference backend's library: preloaded, its gl* symbols come before glint's.
const OSMESA_LIBRARY: &str = "libOSMesa.so.8";

/// Entry point of `glint run ARGS...`; returns the program's exit code.
pub fn main(args: &[String]) -> i32 {
    let options = match parse(args) {
        Ok(options) => options,
        Err(e) => {
            eprintln!("glint run: {e}\n{USAGE}");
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
        let slot = match arg {
            "--out" => &mut options.out,
            "--frames" => &mut options.frames,
            "--backend" => &mut options.backend,
            "--driver" => &mut options.driver,
            "-h" | "--help" => return Err("help".to_string()),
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
    one_of("--backend", &options.backend, &["glint", "osmesa"])?;
    one_of("--driver", &options.driver, &["softpipe", "llvmpipe"])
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
        ("LD_LIBRARY_PATH", prepend(lib_dir, std::env::var_os("LD_LIBRARY_PATH"))),
        ("GLINT_BACKEND", backend.into()),
    ];
    if backend == "osmesa" {
        env.push(("LD_PRELOAD", prepend(OSMESA_LIBRARY, std::env::var_os("LD_PRELOAD"))));
    }
    let passed = [("GLINT_OUT", &options.out), ("GLINT_FRAMES", &options.frames), ("GALLIUM_DRIVER", &options.driver)];
    env.extend(passed.into_iter().filter_map(|(name, value)| value.as_ref().map(|v| (name, v.into()))));
    env
}

/// `first:rest`, or `first` alone when `rest` is unset or empty.
fn prepend(first: &str, rest: Option<OsString>) -> OsString {
    let mut value = OsString::from(first);
    if let Some(rest) = rest.filter(|r| !r.is_empty()) {
        value.push(":");
        value.push(rest);
    }
    value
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
    }

    #[test]
    fn gallium_driver_is_set_only_when_asked() {
        let names = |options: &RunOptions| -> Vec<&str> { environment(options, "/l").iter().map(|(n, _)| *n).collect() };
        let plain = parse(&args(&["./p"])).unwrap();
        assert!(!names(&plain).contains(&"GALLIUM_DRIVER"));
        let driven = parse(&args(&["--driver", "softpipe", "./p"])).unwrap();
        assert!(names(&driven).contains(&"GALLIUM_DRIVER"));
    }

    #[test]
    fn prepend_keeps_what_was_there() {
        assert_eq!(prepend("/a", Some("/b:/c".into())), OsString::from("/a:/b:/c"));
        assert_eq!(prepend("/a", Some("".into())), OsString::from("/a"));
        assert_eq!(prepend("/a", None), OsString::from("/a"));
    }
}
