//! Project tasks: `cargo xtask regenerate [--check] [--model PATH --out DIR]` and
//! `cargo xtask bench-compile`.
//!
//! Exit codes: 0 success, 1 stale generated files (with `--check`), 2 bad input.

mod bench_compile;
mod regenerate;

use std::process::ExitCode;

const USAGE: &str = "usage: cargo xtask regenerate [--check] [--model PATH --out DIR]\n       cargo xtask bench-compile";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("regenerate") => match regenerate::Options::parse(&args[1..]) {
            Ok(opts) => regenerate::run(&opts),
            Err(message) => {
                eprintln!("error: {message}\n{USAGE}");
                ExitCode::from(2)
            }
        },
        Some("bench-compile") if args.len() == 1 => {
            bench_compile::run(&regenerate::workspace_root())
        }
        Some(other) => {
            eprintln!("error: unknown task {other:?}\n{USAGE}");
            ExitCode::from(2)
        }
        None => {
            eprintln!("{USAGE}");
            ExitCode::from(2)
        }
    }
}
