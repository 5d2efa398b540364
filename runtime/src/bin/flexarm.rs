//! The `flexarm` command line.
//!
//! Exit codes: 0 success, 2 bad input (clap's usage errors included).

use clap::{Parser, Subcommand};
use flexarm::{eval, models, with_model};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "flexarm",
    version,
    about = "Flexible space manipulator dynamics and control"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print M0, Cm, H0, CH and K of a model at one state as JSON.
    Eval {
        /// Model name: shen2023, chain3, chain4 or rigid2.
        #[arg(long)]
        model: String,
        /// Generalized coordinates ζ, comma-separated, in the model's order.
        #[arg(
            long,
            value_delimiter = ',',
            allow_hyphen_values = true,
            required = true
        )]
        zeta: Vec<f64>,
        /// Generalized velocities ζ̇, comma-separated.
        #[arg(
            long = "zeta-dot",
            value_delimiter = ',',
            allow_hyphen_values = true,
            required = true
        )]
        zeta_dot: Vec<f64>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Eval {
            model,
            zeta,
            zeta_dot,
        } => {
            let result = with_model!(model.as_str(), |M, N| eval::evaluate::<M, N>(
                &zeta, &zeta_dot
            ));
            match result {
                None => {
                    eprintln!(
                        "error: --model: unknown model {model:?}; allowed: {}",
                        models::NAMES.join(", ")
                    );
                    ExitCode::from(2)
                }
                Some(Err(e)) => {
                    eprintln!("error: {e}");
                    ExitCode::from(2)
                }
                Some(Ok(ev)) => match serde_json::to_string(&ev) {
                    Ok(json) => {
                        println!("{json}");
                        ExitCode::SUCCESS
                    }
                    Err(e) => {
                        eprintln!("error: cannot serialise the result: {e}");
                        ExitCode::from(1)
                    }
                },
            }
        }
    }
}
