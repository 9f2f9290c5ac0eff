//! The `glint` command.

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let rest = args.get(1..).unwrap_or(&[]);
    let code = match args.first().map(String::as_str) {
        Some("cc") => glint::cli::cc::main(rest),
        Some("run") => glint::cli::run::main(rest),
        Some("diff") => glint::cli::diff::main_diff(rest),
        Some("demo") => glint::demo::main(rest),
        Some("bench") => glint::cli::bench::main(rest),
        Some("tradeoff") => glint::cli::tradeoff::main(rest),
        _ => {
            eprintln!("usage: glint demo [--out FILE] | glint cc ARGS... | glint run [OPTIONS] -- PROGRAM [ARGS...] | glint diff [OPTIONS] -- PROGRAM [ARGS...]\n       glint bench [--scene NAME] [--reps N] [--frames N] [--json] [--quick]\n       glint tradeoff [--quick] [--out-dir DIR]");
            2
        }
    };
    std::process::exit(code);
}
