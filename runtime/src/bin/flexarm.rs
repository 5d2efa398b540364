//! The `flexarm` command line.
//!
//! Exit codes: 0 success, 1 a run that failed (divergence, singular matrix, output error),
//! 2 bad input (clap's usage errors included).

use clap::{Parser, Subcommand};
use flexarm::scenario::Scenario;
use flexarm::simulate::{self, SimError};
use flexarm::{eval, models, with_model};
use std::io::IsTerminal;
use std::path::PathBuf;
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
    /// Simulate a scenario file; writes DIR/trajectory.csv and DIR/summary.json.
    Simulate {
        /// Scenario file (TOML), e.g. scenarios/open-loop/sinusoid.toml.
        scenario: PathBuf,
        /// Output directory (created if missing).
        #[arg(long)]
        out: PathBuf,
    },
}

fn simulate(path: &std::path::Path, out: &std::path::Path) -> ExitCode {
    let scenario = match Scenario::from_file(path) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(scenario.samples as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut progress = |done: usize, _total: usize| bar.set_position(done as u64);
    let result = simulate::run_scenario(&scenario, &mut progress);
    bar.finish_and_clear();
    let outcome = match result {
        Err(SimError::Input(e)) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
        Err(e) => {
            eprintln!("error: {}: {e}", path.display());
            return ExitCode::from(1);
        }
        Ok(o) => o,
    };
    if let Err(e) = simulate::write_outputs(out, &outcome) {
        eprintln!("error: {e}");
        return ExitCode::from(1);
    }
    let s = &outcome.summary;
    eprintln!(
        "{}: {} s simulated in {:.2} s ({} right-hand sides); max |px| {:.1e}, |py| {:.1e}, |l0| {:.1e}",
        path.display(),
        s.duration,
        s.wall_s,
        s.evaluations,
        s.max_abs_px,
        s.max_abs_py,
        s.max_abs_l0
    );
    ExitCode::SUCCESS
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Simulate { scenario, out } => simulate(&scenario, &out),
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
