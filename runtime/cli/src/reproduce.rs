//! `flexarm reproduce`: every run of every profile under `scenarios/` (paper, improved), in
//! parallel, with per-run outputs, the metrics of the paper's claims and a report.

use crate::metrics::{run_metrics, RunMetrics};
use crate::plots::{profile_figures, study_figure, Columns};
use crate::report::{report, STUDY};
use flexarm::input::{number, InputError};
use flexarm::scenario::Scenario;
use flexarm::sim::engine::{RunConfig, SimError};
use flexarm::sim::output::{to_json, write_atomic, write_outputs};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The profiles `flexarm reproduce` runs: the directories under the scenarios directory.
pub const PROFILES: [&str; 4] = ["paper", "improved", "capture", "stiffness"];

/// One profile's runs: name → metrics.
pub type Profile = BTreeMap<String, RunMetrics>;

/// Why a reproduction stopped.
#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    /// A scenario file or argument is bad (exit code 2); nothing was run.
    #[error(transparent)]
    Input(#[from] InputError),
    /// A run failed (exit code 1).
    #[error("{file}: {source}")]
    Run {
        /// The run's scenario file.
        file: String,
        /// What failed.
        source: SimError,
    },
    /// A run's trajectory lacks what the claims are judged by.
    #[error("{file}: {source}")]
    Metrics {
        /// The run's scenario file.
        file: String,
        /// What is missing.
        source: crate::metrics::MetricsError,
    },
    /// A figure could not be drawn or written.
    #[error(transparent)]
    Plot(#[from] crate::plots::PlotError),
    /// An output file could not be written.
    #[error(transparent)]
    Output(SimError),
}

/// Scenario files of a profile directory, by run name.
pub fn profile_runs(dir: &Path) -> Result<Vec<(String, PathBuf)>, ReproduceError> {
    let mut runs: Vec<(String, PathBuf)> = std::fs::read_dir(dir)
        .map_err(|source| {
            ReproduceError::Output(SimError::Output {
                path: dir.display().to_string(),
                source,
            })
        })?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .filter_map(|p| Some((p.file_stem()?.to_str()?.to_string(), p)))
        .collect();
    runs.sort();
    Ok(runs)
}

/// One run of a profile, checked and ready.
struct Job {
    profile: String,
    run: String,
    file: String,
    payload: f64,
    model: &'static dyn flexarm::catalog::AnyModel,
    config: RunConfig,
    /// Times of the payload events inside the run; None when the scenario has none.
    events: Option<Vec<f64>>,
}

/// Reads, checks and (with `shorten`) caps one profile run.
fn job(profile: &str, run: String, path: &Path, shorten: Option<f64>) -> Result<Job, InputError> {
    let mut sc = Scenario::from_file(path)?;
    if !sc.is_closed_loop() {
        return Err(sc.error(
            "controller",
            "a reproduction profile holds closed-loop runs; this scenario has no [controller]",
        ));
    }
    let model = flexarm_registry::find(&sc.model)
        .ok_or_else(|| sc.error("model", flexarm_registry::unknown(&sc.model)))?;
    let has_events = !sc.run.events.is_empty();
    if let Some(d) = shorten {
        let samples = ((d.min(sc.run.duration)) * sc.run.control_rate).round() as usize;
        if samples == 0 {
            return Err(sc.error(
                "duration",
                format!(
                    "--duration {} s is shorter than one control period (1/{} s)",
                    number(d),
                    sc.run.control_rate
                ),
            ));
        }
        sc.run.shorten(samples);
    }
    let config = sc.run_config(&model.shape(), model.coordinates(), model)?;
    let events = has_events.then(|| {
        config
            .events
            .iter()
            .map(|e| e.sample as f64 / config.control_rate)
            .collect()
    });
    Ok(Job {
        profile: profile.to_string(),
        run,
        file: sc.file.clone(),
        payload: sc.run.payload,
        model,
        config,
        events,
    })
}

/// A finished run: its metrics and its trajectory's columns for the figures.
type Done = Result<(RunMetrics, Columns), ReproduceError>;

/// Runs one job and writes its outputs.
fn execute(job: &Job, out: &Path) -> Done {
    let failed = |source| ReproduceError::Run {
        file: job.file.clone(),
        source,
    };
    let o = job.model.run(&job.config, &mut |_, _| {}).map_err(failed)?;
    write_outputs(&out.join(&job.profile).join(&job.run), &o).map_err(ReproduceError::Output)?;
    let metrics_failed = |source| ReproduceError::Metrics {
        file: job.file.clone(),
        source,
    };
    let m = run_metrics(&o, job.payload).map_err(metrics_failed)?;
    Ok((m, Columns::from(&o.trajectory)))
}

/// Runs every profile under `scenarios` (each a subdirectory with closed-loop scenarios) into
/// `out`, on up to `threads` threads; `shorten` caps the simulated duration (tests). Every
/// run is checked before any starts, so bad input writes nothing.
pub fn reproduce(
    scenarios: &Path,
    profiles: &[&str],
    out: &Path,
    threads: usize,
    shorten: Option<f64>,
) -> Result<BTreeMap<String, Profile>, ReproduceError> {
    let mut jobs = Vec::new();
    for profile in profiles {
        let dir = scenarios.join(profile);
        if !dir.is_dir() {
            continue;
        }
        for (run, path) in profile_runs(&dir)? {
            jobs.push(job(profile, run, &path, shorten)?);
        }
    }
    if jobs.is_empty() {
        return Err(ReproduceError::Input(InputError {
            file: scenarios.display().to_string(),
            line: None,
            field: "<directory>".into(),
            message: format!(
                "no scenario files in any profile directory ({})",
                profiles.join(", ")
            ),
        }));
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: std::sync::Mutex<Vec<(usize, Done)>> = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..threads.max(1).min(jobs.len()) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some(job) = jobs.get(i) else {
                    break;
                };
                let r = execute(job, out);
                results
                    .lock()
                    .expect("no panics while holding the lock")
                    .push((i, r));
            });
        }
    });
    let mut results = results.into_inner().expect("threads joined");
    results.sort_by_key(|(i, _)| *i);
    let mut all: BTreeMap<String, Profile> = BTreeMap::new();
    let mut trajectories: BTreeMap<String, BTreeMap<String, (Columns, f64)>> = BTreeMap::new();
    for (i, r) in results {
        let job = &jobs[i];
        let (m, columns) = r?;
        all.entry(job.profile.clone())
            .or_default()
            .insert(job.run.clone(), m);
        trajectories
            .entry(job.profile.clone())
            .or_default()
            .insert(job.run.clone(), (columns, job.payload));
    }
    // Profiles with payload events (the capture profile): their own figures and report section.
    let mut event_times: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    for job in &jobs {
        if let Some(times) = &job.events {
            event_times
                .entry(job.profile.clone())
                .or_insert_with(|| times.clone());
        }
    }
    // Each profile's figures on a worker of their own (they share nothing), `threads` at a time.
    let draw = |(profile, runs): (&String, &BTreeMap<String, (Columns, f64)>)| {
        let dir = out.join(profile).join("plots");
        let events = event_times.get(profile).map(Vec::as_slice);
        let drawn = if profile == STUDY {
            study_figure(&dir, &all[profile])
        } else {
            profile_figures(&dir, profile, runs, events)
        };
        (profile.clone(), drawn)
    };
    let profiles: Vec<_> = trajectories.iter().collect();
    let mut figures: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for batch in profiles.chunks(threads.max(1)) {
        let drawn: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = batch.iter().map(|&p| s.spawn(move || draw(p))).collect();
            handles
                .into_iter()
                .map(|h| h.join().expect("figure workers do not panic"))
                .collect()
        });
        for (profile, names) in drawn {
            figures.insert(profile, names?);
        }
    }
    let json = to_json(&all).map_err(|e| {
        ReproduceError::Output(SimError::Output {
            path: "summary.json".into(),
            source: e.into(),
        })
    })?;
    write_atomic(&out.join("summary.json"), json.as_bytes()).map_err(ReproduceError::Output)?;
    write_atomic(
        &out.join("report.md"),
        report(&all, &figures, &event_times).as_bytes(),
    )
    .map_err(ReproduceError::Output)?;
    Ok(all)
}
