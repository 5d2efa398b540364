//! Project tasks: `cargo xtask regenerate [--check] [--model PATH --out DIR]`.
//!
//! Exit codes: 0 success, 1 stale generated files (with `--check`), 2 bad input.

mod regenerate;

use std::process::ExitCode;

const USAGE: &str = "usage: cargo xtask regenerate [--check] [--model PATH --out DIR]";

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
