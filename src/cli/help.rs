//! `glint --help`, `glint help CMD` and `glint CMD --help`: what each subcommand does, its
//! options with their defaults, and one example. One table, so that the overview and each
//! command's page cannot disagree.

/// One option of a subcommand.
pub struct OptionHelp {
    /// The flag as typed, with its value's placeholder: "--out FILE".
    pub flag: &'static str,
    /// What it does, ending with its default where it has one.
    pub text: &'static str,
}

/// The help page of one subcommand.
pub struct Help {
    pub name: &'static str,
    /// One line for the overview.
    pub summary: &'static str,
    pub usage: &'static [&'static str],
    pub options: &'static [OptionHelp],
    /// Paragraphs after the options: exit status, environment.
    pub notes: &'static [&'static str],
    pub example: &'static [&'static str],
    /// Whether the first argument that is not an option starts the program's own arguments,
    /// so that a `--help` after it belongs to the program.
    pub program_follows_options: bool,
}

macro_rules! options {
    ($($flag:literal => $text:literal),* $(,)?) => { &[$(OptionHelp { flag: $flag, text: $text }),*] };
}

pub const COMMANDS: &[Help] = &[
    Help {
        name: "demo",
        summary: "render the shading lecture's scene to an image, in-process",
        usage: &["glint demo [--out FILE]"],
        options: options!["--out FILE" => "the image to write, .png or .ppm (default: demo.png)"],
        notes: &[],
        example: &["glint demo --out lecture.png"],
        program_follows_options: false,
    },
    Help {
        name: "cc",
        summary: "compile and link a C program against glint (every cc flag passes through)",
        usage: &["glint cc SOURCE... [-o PROGRAM] [CC FLAGS...]", "glint cc --print-flags"],
        options: options![
            "-lGL -lglut -lGLU -lOSMesa" => "link glint's GL, GLUT and OSMesa (-lGLU stays the system's, calling GL through glint)",
            "--print-flags" => "print the compiler and linker flags glint adds, for a Makefile of your own",
        ],
        notes: &[
            "The compiler is $CC (default: cc). The program finds glint at run time through an rpath: an installed glint's \
             directory, or a clone's relative to the program ($ORIGIN) and then absolute, so it survives the clone moving.",
        ],
        example: &["glint cc examples_c/lecture_shading.c -o lecture && ./lecture"],
        program_follows_options: false,
    },
    Help {
        name: "run",
        summary: "run a GL program (built with glint cc or against the system GL) on glint, headless",
        usage: &["glint run [OPTIONS] [--] PROGRAM [ARGS...]"],
        options: options![
            "--out FILE" => "the frame to write, .png or .ppm (default: PROGRAM.png in the working directory)",
            "--frames N" => "write the Nth presented frame and end the program (default: 1)",
            "--backend glint|osmesa" => "draw with glint or with Mesa's OSMesa, through glint's GLUT (default: glint)",
            "--driver softpipe|llvmpipe" => "the OSMesa driver for --backend osmesa (default: $GALLIUM_DRIVER, else softpipe)",
            "--input FILE" => "input for the program: a script of one event a line (below); the run goes up to its last frame unless --frames says otherwise",
            "--keys STRING" => "shorthand input: one key of STRING typed before each frame from the 2nd on",
            "--every K" => "write every Kth frame too; --out then names them with a frame number (shot-%03d.png)",
            "--window" => "show the program's windows on the display (DISPLAY or WAYLAND_DISPLAY) and give it the window system's input, as when it is run directly; it runs until its window closes",
        ],
        notes: &[
            "Exit status: the program's own; 74 when the frame could not be written; 128+N when signal N ended it (glint names the signal).",
            "Environment instead of options: GLINT_OUT, GLINT_FRAMES, GLINT_BACKEND, GLINT_INPUT, GLINT_KEYS, GLINT_EVERY; GLINT_HEADLESS=1 keeps a program started directly headless.",
            "A program started directly (./prog) where a display exists opens real windows; without --window, glint run is headless.",
            "Frames: every glutSwapBuffers is a frame (a single-buffered window's display, too); windows redrawn together make one. A second top-level window is written to NAME-ID.png (ID: its glutCreateWindow number; %w in --out places it); subwindows are drawn over their parent.",
            "Input script: `FRAME EVENT ARGS`, the event delivered before frame FRAME (a line without FRAME goes with the line before; # starts a comment). Events: key C, key-up C (C one character, or space, escape, enter, tab, backspace, delete; `repeat` after it marks a held key), special NAME, special-up NAME (GLUT_KEY_ names: LEFT, F1, PAGE_UP...), mouse down|up BUTTON X Y, click BUTTON X Y (BUTTON left, middle, right or 0-4), wheel up|down X Y, motion X Y, enter X Y, leave, menu BUTTON VALUE [X Y] (the entry with VALUE in the menu on BUTTON), reshape W H, close, window ID (later lines go to that top-level window). Keys and buttons take shift+, ctrl+ and alt+ (ctrl+c). Coordinates are the window's pixels, from its top-left corner.",
        ],
        example: &["glint run --out shot.png -- ./lecture", "glint cc c_tests/glut_input_robot.c -o robot && glint run --input c_tests/glut_input_robot.input -- ./robot"],
        program_follows_options: true,
    },
    Help {
        name: "diff",
        summary: "render a program with glint and with OSMesa and compare the frames (or compare two images)",
        usage: &[
            "glint diff [OPTIONS] [--input FILE] -- PROGRAM [ARGS...]",
            "glint diff [OPTIONS] A.png B.png",
            "glint diff --batch LIST [-j N] [--shard K/N] [OPTIONS]",
            "glint diff --merge DIR... [--out-dir DIR]",
        ],
        options: options![
            "--driver softpipe|llvmpipe" => "the OSMesa driver to compare with (default: softpipe)",
            "--out-dir DIR" => "where glint.png, osmesa.png and heat.png go, or a batch's report (default: glint-diff)",
            "--max-off1 P" => "the most percent of pixels that may differ by more than 1 (default: 0.1)",
            "--max-off8 P" => "the most percent of pixels that may differ by more than 8 (default: 0.1)",
            "--timeout SECS" => "the longest each side may run (default: 300)",
            "--json" => "print the figures as JSON",
            "--input FILE" => "the input script both runs get (glint run --input)",
            "--batch LIST" => "every program of LIST, one a line: `./prog ARGS... [< SCRIPT]`, # comments; writes report.json and report.html",
            "-j N" => "how many programs of a batch render at once (also --jobs; default: the number of cores)",
            "--shard K/N" => "run only the Kth of N parts of the list (every Nth program), for a job runner",
            "--merge DIR..." => "join the reports of a batch's shards into one report in --out-dir",
        ],
        notes: &[
            "Exit status: 0 within the tolerance, 1 beyond it, 2 when a side could not render or the arguments are wrong; for a batch, the worst program's.",
            "A batch's programs run in the list's directory; its progress is a bar on a terminal, a line a program otherwise.",
        ],
        example: &["glint diff -- ./lecture", "glint diff --batch course.txt -j 4 --out-dir report && xdg-open report/report.html"],
        program_follows_options: false,
    },
    Help {
        name: "install",
        summary: "install the glint command, libraries, headers and pkg-config files under a prefix",
        usage: &["glint install [--prefix DIR]"],
        options: options!["--prefix DIR" => "where to install (default: ~/.local; /usr/local with sudo)"],
        notes: &[
            "Writes bin/glint, lib/glint/ (the library under the names libGL.so.1, libglut.so.3, libOSMesa.so.8 ..., off \
             the linker's search path), include/glint/GL/, lib/pkgconfig/glint.pc, and gl.pc, glut.pc and osmesa.pc in \
             lib/glint/pkgconfig/ (put it on PKG_CONFIG_PATH to make those names mean glint). Overwrites only what an \
             earlier glint install wrote.",
        ],
        example: &["glint install && gcc spin.c $(pkg-config --cflags --libs glint) -o spin"],
        program_follows_options: false,
    },
    Help {
        name: "uninstall",
        summary: "remove exactly what glint install wrote under a prefix",
        usage: &["glint uninstall [--prefix DIR]"],
        options: options!["--prefix DIR" => "the prefix given to glint install (default: ~/.local)"],
        notes: &["Reads lib/glint/install-manifest; a directory is removed only when nothing else is left in it."],
        example: &["glint uninstall --prefix /tmp/glint"],
        program_follows_options: false,
    },
    Help {
        name: "bench",
        summary: "time lecture-style scenes on glint, OSMesa llvmpipe and softpipe, side by side",
        usage: &["glint bench [--scene NAME]... [--reps N] [--frames N] [--json] [--quick] [--against LIB]"],
        options: options![
            "--scene NAME" => "one scene, repeatable: spheres fine flat lights8 fill phong texfill texmip (default: all)",
            "--reps N" => "repetitions of each run, interleaved across targets (default: 5)",
            "--frames N" => "frames per run; the first is dropped (default: 10)",
            "--json" => "print the results as JSON",
            "--quick" => "the small scenes, 1 repetition of 4 frames (a smoke run)",
            "--against LIB" => "also time another build's libglint.so (an earlier commit's), taking turns with the rest",
        ],
        notes: &["Times are medians, in ms per frame; the ratios compare glint with each peer in the same run."],
        example: &["glint bench --scene spheres --reps 3"],
        program_follows_options: false,
    },
    Help {
        name: "tradeoff",
        summary: "measure speed against accuracy for flat, Gouraud and per-pixel Phong shading, or for texture filters",
        usage: &["glint tradeoff [--textures] [--quick] [--out-dir DIR]"],
        options: options![
            "--textures" => "the texture filters on a floor receding to the horizon instead (tradeoff_textures.png and .md)",
            "--quick" => "fewer tessellations, a smaller picture and fewer frames (a smoke run)",
            "--out-dir DIR" => "where tradeoff.png and tradeoff.md go (default: .)",
        ],
        notes: &[],
        example: &["glint tradeoff --out-dir docs"],
        program_follows_options: false,
    },
];

/// The usage lines of `name`, for its error messages, with where to find more.
pub fn usage(name: &str) -> String {
    match command(name) {
        Some(help) => format!("usage: {}\n(`glint help {name}` lists the options)", help.usage.join("\n       ")),
        None => String::new(),
    }
}

/// The page of `name`, if it is a subcommand.
pub fn command(name: &str) -> Option<&'static Help> {
    COMMANDS.iter().find(|help| help.name == name)
}

/// The overview: every subcommand with its line, then how to get more.
pub fn overview() -> String {
    let width = COMMANDS.iter().map(|c| c.name.len()).max().unwrap_or(0);
    let mut text = String::from("glint: OpenGL 1.x on the CPU, with its own GLUT, checked against Mesa\n\nusage: glint COMMAND [ARGS...]\n\n");
    for help in COMMANDS {
        text += &format!("  {:<width$}  {}\n", help.name, help.summary);
    }
    text += "\n`glint help COMMAND` or `glint COMMAND --help` shows a command's options; `glint --version` the version.\n";
    text
}

impl Help {
    /// The whole page.
    pub fn page(&self) -> String {
        let mut text = format!("glint {}: {}\n\nusage: {}\n", self.name, self.summary, self.usage.join("\n       "));
        if !self.options.is_empty() {
            let width = self.options.iter().map(|o| o.flag.len()).max().unwrap_or(0);
            text += "\noptions:\n";
            for option in self.options {
                text += &format!("  {:<width$}  {}\n", option.flag, option.text);
            }
        }
        for note in self.notes {
            text += &format!("\n{note}\n");
        }
        text += &format!("\nexample:\n  {}\n", self.example.join("\n  "));
        text
    }

    /// Whether `args` (what follows the subcommand) ask for this page: `--help` or `-h` among
    /// glint's own options, not among the program's arguments.
    pub fn is_requested(&self, args: &[String]) -> bool {
        if self.name == "cc" {
            // Every other flag belongs to the compiler.
            return args.iter().any(|a| a == "--help");
        }
        let takes_value = |arg: &str| self.options.iter().any(|o| o.flag.split_once(' ').is_some_and(|(flag, _)| flag == arg));
        let mut rest = args.iter();
        while let Some(arg) = rest.next() {
            match arg.as_str() {
                "--" => return false,
                "--help" | "-h" => return true,
                a if a.starts_with('-') => {
                    if takes_value(a) {
                        rest.next();
                    }
                }
                _ if self.program_follows_options => return false,
                _ => {}
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn every_command_has_a_page_with_an_example() {
        for help in COMMANDS {
            let page = help.page();
            assert!(page.contains("usage: glint ") && page.contains("example:"), "{}", help.name);
            assert!(overview().contains(help.summary));
        }
    }

    #[test]
    fn a_programs_own_help_flag_is_not_glints() {
        let run = command("run").unwrap();
        assert!(run.is_requested(&args(&["--help"])));
        assert!(run.is_requested(&args(&["--out", "x.png", "-h"])));
        assert!(!run.is_requested(&args(&["./prog", "--help"])));
        assert!(!run.is_requested(&args(&["--", "./prog", "--help"])));
        assert!(!run.is_requested(&args(&["--out", "--help", "./prog"])), "--help as --out's value is a file name");
        let diff = command("diff").unwrap();
        assert!(diff.is_requested(&args(&["a.png", "b.png", "--help"])));
        assert!(!diff.is_requested(&args(&["--", "./prog", "-h"])));
        let cc = command("cc").unwrap();
        assert!(cc.is_requested(&args(&["a.c", "--help"])));
        assert!(!cc.is_requested(&args(&["a.c", "-h"])));
    }
}
