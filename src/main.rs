//! The `glint` command.

use glint::cli::help;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    std::process::exit(dispatch(&args));
}

/// Runs the subcommand `args` name; returns the exit status.
fn dispatch(args: &[String]) -> i32 {
    let rest = args.get(1..).unwrap_or(&[]);
    let Some(name) = args.first().map(String::as_str) else {
        eprint!("{}", help::overview());
        return 2;
    };
    if let Some(page) = help::command(name).filter(|page| page.is_requested(rest)) {
        print!("{}", page.page());
        return 0;
    }
    match name {
        "cc" => glint::cli::cc::main(rest),
        "run" => glint::cli::run::main(rest),
        "diff" => glint::cli::diff::main_diff(rest),
        "install" => glint::cli::install::main_install(rest),
        "uninstall" => glint::cli::install::main_uninstall(rest),
        "demo" => glint::demo::main(rest),
        "bench" => glint::cli::bench::main(rest),
        "tradeoff" => glint::cli::tradeoff::main(rest),
        "help" | "--help" | "-h" => show_help(rest),
        "--version" | "-V" | "version" => {
            println!("glint {}", env!("CARGO_PKG_VERSION"));
            0
        }
        other => {
            eprint!("glint: no command called {other}\n\n{}", help::overview());
            2
        }
    }
}

/// `glint help [COMMAND]`.
fn show_help(rest: &[String]) -> i32 {
    match rest.first() {
        None => {
            print!("{}", help::overview());
            0
        }
        Some(name) => match help::command(name) {
            Some(page) => {
                print!("{}", page.page());
                0
            }
            None => {
                eprint!("glint help: no command called {name}\n\n{}", help::overview());
                2
            }
        },
    }
}
