//! The runs: `simulate` (a scenario file or dict), `reproduce` (the paper's profiles) and
//! `sweep` (a campaign file or dict), each as the command line runs it, with the interpreter
//! released while they compute. The package wraps what they return in Python types.

use crate::errors::{self, Origin, SimulationError};
use crate::scenario_dict::toml_text;
use flexarm::input::unusable_out_dir;
use flexarm::scenario::Scenario;
use flexarm::sim::output::{to_json, write_failure, write_outputs, FailedSummary};
use flexarm_cli::reproduce::{reproduce as run_profiles, ReproduceError, PROFILES};
use flexarm_cli::sweep::campaign::Campaign;
use flexarm_cli::sweep::manifest::Shard;
use flexarm_cli::sweep::{runner, SweepError};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

/// How often a sweep's caller looks for Ctrl-C.
const SIGNAL_POLL: Duration = Duration::from_millis(50);

/// The name a scenario given as a dict has in errors.
const SCENARIO_DICT: &str = "<scenario dict>";
/// The name a campaign given as a dict has in errors.
const CAMPAIGN_DICT: &str = "<campaign dict>";

/// A path argument (str or os.PathLike).
fn path_arg(arg: &str, obj: &Bound<'_, PyAny>, allowed: &str) -> PyResult<PathBuf> {
    obj.extract::<PathBuf>().map_err(|_| {
        let kind = obj
            .get_type()
            .name()
            .map_or_else(|_| "?".to_string(), |n| n.to_string());
        PyValueError::new_err(format!("{arg}: {allowed}, got a {kind}"))
    })
}

/// Threads for a run of many (None: every core).
fn threads(jobs: Option<&Bound<'_, PyAny>>) -> PyResult<usize> {
    let Some(jobs) = jobs.filter(|j| !j.is_none()) else {
        return Ok(std::thread::available_parallelism().map_or(1, |n| n.get()));
    };
    match jobs.extract::<i64>() {
        Ok(j) if (1..=i64::from(u16::MAX)).contains(&j) => Ok(j as usize),
        _ => Err(PyValueError::new_err(format!(
            "jobs: must be a whole number of threads from 1 to {}, got {}",
            u16::MAX,
            jobs.repr().map_or_else(|_| "?".into(), |r| r.to_string())
        ))),
    }
}

/// Refuses an output directory that cannot be one, before anything runs (as the CLI does).
fn usable_out(dir: &Path, allowed: &str) -> PyResult<()> {
    match unusable_out_dir(dir) {
        Some(why) => Err(PyValueError::new_err(format!(
            "out {}: {why}; {allowed}",
            dir.display()
        ))),
        None => Ok(()),
    }
}

/// Runs a scenario (a path to its file, or a dict with the file's tables); writes
/// trajectory.csv and summary.json into `out` when given. Returns the trajectory's column
/// names, its values (rows × columns, full precision) and summary.json's text.
#[pyfunction]
#[pyo3(signature = (scenario, out=None))]
pub fn simulate<'py>(
    scenario: &Bound<'py, PyAny>,
    out: Option<PathBuf>,
) -> PyResult<(Vec<String>, Bound<'py, PyAny>, String)> {
    let py = scenario.py();
    if let Some(dir) = &out {
        usable_out(
            dir,
            "give a directory for trajectory.csv and summary.json (created if missing)",
        )?;
    }
    let (sc, origin) = match scenario.cast::<PyDict>() {
        Ok(dict) => {
            let text = toml_text(dict, "scenario")?;
            let sc = Scenario::from_str(&text, SCENARIO_DICT)
                .map_err(|e| errors::input(e, Origin::Dict))?;
            (sc, Origin::Dict)
        }
        Err(_) => {
            let path = path_arg(
                "scenario",
                scenario,
                "give a scenario file's path or a dict of its tables",
            )?;
            let sc = Scenario::from_file(&path).map_err(|e| errors::input(e, Origin::File))?;
            (sc, Origin::File)
        }
    };
    let outcome = match py.detach(|| flexarm_registry::run_scenario(&sc, &mut |_, _| {})) {
        Ok(o) => o,
        Err(e) => {
            // As `flexarm simulate` does: the directory says a failed run failed, and why.
            if let (Some(dir), Some(failed)) =
                (&out, FailedSummary::of(&sc.run.label, &sc.model, &e))
            {
                py.detach(|| write_failure(dir, &failed))
                    .map_err(|e| SimulationError::new_err(e.to_string()))?;
            }
            return Err(errors::run(e, origin, &sc.file));
        }
    };
    if let Some(dir) = &out {
        py.detach(|| write_outputs(dir, &outcome))
            .map_err(|e| SimulationError::new_err(e.to_string()))?;
    }
    let summary = to_json(&outcome.summary).map_err(|e| SimulationError::new_err(e.to_string()))?;
    let width = outcome.trajectory.width();
    let rows = outcome.trajectory.rows();
    let (columns, values) = outcome.trajectory.into_parts();
    Ok((
        columns,
        crate::arrays::array(py, None, &[rows, width], values),
        summary,
    ))
}

/// Runs the profiles (`PROFILES` by default) under `scenarios` into `out` as
/// `flexarm reproduce` does (per-run outputs, figures, report.md, summary.json) and returns
/// summary.json's text. `duration` caps each run's simulated time.
#[pyfunction]
#[pyo3(signature = (scenarios, out, profiles=None, duration=None, jobs=None))]
pub fn reproduce(
    py: Python<'_>,
    scenarios: PathBuf,
    out: PathBuf,
    profiles: Option<Vec<String>>,
    duration: Option<f64>,
    jobs: Option<&Bound<'_, PyAny>>,
) -> PyResult<String> {
    if !scenarios.is_dir() {
        return Err(PyValueError::new_err(format!(
            "scenarios: {} is not a directory; give the directory holding the profile directories ({})",
            scenarios.display(),
            PROFILES.join(", ")
        )));
    }
    let profiles = profiles.unwrap_or_else(|| PROFILES.iter().map(|p| p.to_string()).collect());
    if profiles.is_empty() {
        return Err(PyValueError::new_err(format!(
            "profiles: give at least one of {}",
            PROFILES.join(", ")
        )));
    }
    for (i, p) in profiles.iter().enumerate() {
        if !PROFILES.contains(&p.as_str()) {
            return Err(PyValueError::new_err(format!(
                "profiles: unknown profile {p:?}; allowed: {}",
                PROFILES.join(", ")
            )));
        }
        if profiles[..i].contains(p) {
            return Err(PyValueError::new_err(format!(
                "profiles: {p:?} is given twice; each profile runs once"
            )));
        }
    }
    usable_out(
        &out,
        "give a directory for the results (created if missing)",
    )?;
    if let Some(d) = duration.filter(|d| !(d.is_finite() && *d > 0.0)) {
        return Err(PyValueError::new_err(format!(
            "duration: must be a time in s > 0, got {d}"
        )));
    }
    let threads = threads(jobs)?;
    let names: Vec<&str> = profiles.iter().map(String::as_str).collect();
    let all = py
        .detach(|| run_profiles(&scenarios, &names, &out, threads, duration))
        .map_err(|e| match e {
            ReproduceError::Input(i) => errors::input(i, Origin::File),
            e => SimulationError::new_err(e.to_string()),
        })?;
    to_json(&all).map_err(|e| SimulationError::new_err(e.to_string()))
}

/// Runs a campaign (a path to its file, or a dict with the file's tables, its relative paths
/// taken from the working directory) into `out` as `flexarm sweep` does, resuming from its
/// journal; returns (runs, runs from the journal, failed runs, figures written). Ctrl-C stops
/// it between runs (KeyboardInterrupt) once the running ones have finished, the finished ones
/// kept for the next call.
#[pyfunction]
#[pyo3(signature = (campaign, out, shard="0/1", jobs=None, keep_trajectories=false))]
pub fn sweep(
    campaign: &Bound<'_, PyAny>,
    out: PathBuf,
    shard: &str,
    jobs: Option<&Bound<'_, PyAny>>,
    keep_trajectories: bool,
) -> PyResult<(usize, usize, usize, Vec<String>)> {
    let py = campaign.py();
    usable_out(
        &out,
        "give a directory for runs.csv, summary.json and plots/ (created if missing)",
    )?;
    let stop = Arc::new(AtomicBool::new(false));
    let options = runner::Options {
        out,
        shard: Shard::parse(shard).map_err(|e| PyValueError::new_err(format!("shard: {e}")))?,
        jobs: threads(jobs)?,
        keep_trajectories,
        progress: false,
        stop: Some(Arc::clone(&stop)),
    };
    let campaign = match campaign.cast::<PyDict>() {
        Ok(dict) => {
            let text = toml_text(dict, "campaign")?;
            Campaign::from_str(&text, CAMPAIGN_DICT, Path::new(""))
                .map_err(|e| errors::input(e, Origin::Dict))?
        }
        Err(_) => {
            let path = path_arg(
                "campaign",
                campaign,
                "give a campaign file's path or a dict of its tables",
            )?;
            Campaign::from_file(&path).map_err(|e| errors::input(e, Origin::File))?
        }
    };
    // On a worker thread, so this one can take Ctrl-C (KeyboardInterrupt) meanwhile: the
    // sweep then stops starting runs, and its journal lets the same call resume.
    let caller = std::thread::current();
    let worker = std::thread::spawn(move || {
        let result = runner::sweep(&campaign, &options);
        caller.unpark();
        result
    });
    let result = loop {
        if worker.is_finished() {
            break worker.join().map_err(|_| {
                SimulationError::new_err("the sweep's thread panicked (a bug: please report it)")
            })?;
        }
        py.detach(|| std::thread::park_timeout(SIGNAL_POLL));
        if let Err(interrupt) = py.check_signals() {
            stop.store(true, Ordering::Relaxed);
            py.detach(|| worker.join()).ok();
            return Err(interrupt);
        }
    };
    let finished = result.map_err(|e| match e {
        SweepError::Input(i) => errors::input(i, Origin::File),
        SweepError::Refused(why) => PyValueError::new_err(why),
        e => SimulationError::new_err(e.to_string()),
    })?;
    Ok((
        finished.runs,
        finished.resumed,
        finished.failures,
        finished.figures,
    ))
}
