//! `flexarm sweep`: every run of a campaign's shard on a rayon pool, each finished row
//! appended to DIR/journal.jsonl at once (so an interrupted sweep resumes where it stopped),
//! then runs.csv, summary.json and, for a whole campaign, the figures, written atomically.
//! Nothing grows with the run count but the rows; a run's trajectory is dropped once its
//! metrics are taken, unless it is kept.

use super::campaign::Campaign;
use super::manifest::{cell, Manifest, Shard};
use super::rows::{metric_cells, Row};
use super::{write_results, SweepError};
use crate::metrics::run_metrics;
use flexarm::sim::output::{to_json, write_atomic, write_outputs};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// How a sweep runs.
#[derive(Clone, Debug)]
pub struct Options {
    /// Output directory.
    pub out: PathBuf,
    /// Which runs.
    pub shard: Shard,
    /// Worker threads.
    pub jobs: usize,
    /// Write every run's trajectory.csv and summary.json under DIR/runs/<index>/.
    pub keep_trajectories: bool,
    /// Show a progress bar (a terminal).
    pub progress: bool,
    /// When set (by another thread), no further run starts: the sweep ends with
    /// [`SweepError::Interrupted`] once the running ones are in the journal, to resume later.
    pub stop: Option<Arc<AtomicBool>>,
}

/// What a sweep did.
#[derive(Clone, Debug, PartialEq)]
pub struct Finished {
    /// Runs in the shard.
    pub runs: usize,
    /// Of which were already in the journal.
    pub resumed: usize,
    /// Runs that failed.
    pub failures: usize,
    /// Figures written (whole campaigns only).
    pub figures: Vec<String>,
}

/// The journal's file name.
pub const JOURNAL: &str = "journal.jsonl";

/// Runs `campaign`'s shard into `options.out`, resuming from its journal.
pub fn sweep(campaign: &Campaign, options: &Options) -> Result<Finished, SweepError> {
    let out = &options.out;
    std::fs::create_dir_all(out).map_err(|e| SweepError::io(out, e))?;
    let manifest = Manifest::new(campaign, options.shard);
    let manifest_path = out.join("campaign.json");
    if manifest_path.exists() {
        let old = super::read_manifest(out)?;
        if old.hash != manifest.hash || old.shard != manifest.shard {
            return Err(SweepError::Refused(format!(
                "--out {}: holds shard {} of campaign {} (hash {}), not shard {} of {} (hash {}); give another --out, or remove the directory to start again",
                out.display(),
                old.shard,
                old.campaign,
                old.hash,
                manifest.shard,
                manifest.campaign,
                manifest.hash
            )));
        }
    } else {
        let json = to_json(&manifest).map_err(|e| SweepError::io(&manifest_path, e.into()))?;
        write_atomic(&manifest_path, json.as_bytes()).map_err(SweepError::Output)?;
    }
    let journal_path = out.join(JOURNAL);
    let mut done = read_journal(&journal_path, &manifest)?;
    let resumed = done.len();
    let todo: Vec<usize> = (0..manifest.runs)
        .filter(|&i| manifest.shard.holds(i) && !done.contains_key(&i))
        .collect();
    let journal = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&journal_path)
        .map_err(|e| SweepError::io(&journal_path, e))?;
    let journal = Mutex::new(journal);
    let bar = if options.progress {
        let bar = indicatif::ProgressBar::new(todo.len() as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{elapsed_precise} {wide_bar} {pos}/{len} runs, ETA {eta}",
            )
            .expect("a valid template"),
        );
        bar
    } else {
        indicatif::ProgressBar::hidden()
    };
    let fresh: Mutex<Vec<Row>> = Mutex::new(Vec::with_capacity(todo.len()));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.jobs.clamp(1, todo.len().max(1)))
        .build()
        .map_err(|e| SweepError::Refused(format!("--jobs: cannot start the threads: {e}")))?;
    pool.install(|| {
        todo.par_iter()
            .try_for_each(|&i| -> Result<(), SweepError> {
                if options
                    .stop
                    .as_ref()
                    .is_some_and(|s| s.load(Ordering::Relaxed))
                {
                    return Err(SweepError::Interrupted(out.display().to_string()));
                }
                let row = execute(campaign, i, options);
                let mut line = serde_json::to_string(&row).expect("rows serialise");
                line.push('\n');
                {
                    let mut j = journal.lock().expect("no panic holds the journal");
                    j.write_all(line.as_bytes())
                        .and_then(|()| j.flush())
                        .map_err(|e| SweepError::io(&journal_path, e))?;
                }
                fresh.lock().expect("no panic holds the rows").push(row);
                bar.inc(1);
                Ok(())
            })
    })?;
    bar.finish_and_clear();
    for row in fresh.into_inner().expect("workers joined") {
        done.insert(row.index, row);
    }
    let rows: Vec<Row> = done.into_values().collect();
    let failures = rows.iter().filter(|r| !r.ok()).count();
    let figures = write_results(out, &manifest, &rows)?;
    Ok(Finished {
        runs: rows.len(),
        resumed,
        failures,
        figures,
    })
}

/// The rows of a journal that belong to this shard; a line cut by a killed process (no
/// newline) is dropped and the file rewritten without it.
fn read_journal(path: &Path, manifest: &Manifest) -> Result<BTreeMap<usize, Row>, SweepError> {
    let text = match std::fs::read(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(BTreeMap::new()),
        Err(e) => return Err(SweepError::io(path, e)),
    };
    let complete = text.iter().rposition(|&b| b == b'\n').map_or(0, |p| p + 1);
    let mut rows = BTreeMap::new();
    for (n, line) in text[..complete].split(|&b| b == b'\n').enumerate() {
        if line.is_empty() {
            continue;
        }
        let row: Row = serde_json::from_slice(line).map_err(|e| {
            SweepError::Refused(format!(
                "{}:{}: not a journal line ({e}); remove the directory to start again",
                path.display(),
                n + 1
            ))
        })?;
        if row.index < manifest.runs && manifest.shard.holds(row.index) {
            rows.insert(row.index, row);
        }
    }
    if complete < text.len() {
        write_atomic(path, &text[..complete]).map_err(SweepError::Output)?;
    }
    Ok(rows)
}

/// One run: its row, with the error as a cell when it failed.
fn execute(campaign: &Campaign, index: usize, options: &Options) -> Row {
    let spec = campaign.run(index);
    let mut cells: Vec<(String, String)> = vec![
        ("index".into(), index.to_string()),
        (
            "variant".into(),
            campaign.variants[spec.variant].name.clone(),
        ),
    ];
    for (a, v) in campaign.axes.iter().zip(&spec.values) {
        cells.push((a.field.clone(), cell(v)));
    }
    cells.push(("seed".into(), spec.seed.to_string()));
    let result = (|| -> Result<Vec<(String, String)>, String> {
        let sc = campaign.scenario(&spec).map_err(|e| e.to_string())?;
        let model = flexarm_registry::find(&sc.model)
            .ok_or_else(|| flexarm_registry::unknown(&sc.model))?;
        let config = sc
            .run_config(&model.shape(), model.coordinates(), model)
            .map_err(|e| e.to_string())?;
        let outcome = model
            .run(&config, &mut |_, _| {})
            .map_err(|e| e.to_string())?;
        if options.keep_trajectories {
            let dir = options.out.join("runs").join(format!("{index:07}"));
            write_outputs(&dir, &outcome).map_err(|e| e.to_string())?;
        }
        let m = run_metrics(&outcome, config.payload).map_err(|e| e.to_string())?;
        Ok(metric_cells(&m))
    })();
    match result {
        Ok(metrics) => {
            cells.push(("status".into(), "ok".into()));
            cells.extend(metrics);
        }
        Err(e) => {
            cells.push(("status".into(), "failed".into()));
            cells.push(("error".into(), e));
        }
    }
    Row { index, cells }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stopped_sweep_starts_no_run_and_the_same_sweep_resumes() {
        let scenario =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/improved/w-ann-dm5.toml");
        let text = format!(
            "[set]\nduration = 0.2\n\n[[variants]]\nname = \"W-ANN\"\nscenario = \"{}\"\n\n\
             [[axes]]\nfield = \"plant.payload\"\nvalues = [1.0, 2.0]\n",
            scenario.display()
        );
        let campaign = Campaign::from_str(&text, "test.toml", Path::new("")).expect("campaign");
        let out = tempfile::tempdir().expect("temp dir");
        let stop = Arc::new(AtomicBool::new(true));
        let options = Options {
            out: out.path().to_path_buf(),
            shard: Shard::ALL,
            jobs: 2,
            keep_trajectories: false,
            progress: false,
            stop: Some(Arc::clone(&stop)),
        };
        let stopped = sweep(&campaign, &options);
        assert!(
            matches!(stopped, Err(SweepError::Interrupted(_))),
            "{stopped:?}"
        );
        let journal = std::fs::read_to_string(out.path().join(JOURNAL)).expect("journal");
        assert_eq!(journal, "", "no run started");
        assert!(!out.path().join("runs.csv").exists());
        stop.store(false, Ordering::Relaxed);
        let finished = sweep(&campaign, &options).expect("the same sweep resumes");
        assert_eq!(
            (finished.runs, finished.resumed, finished.failures),
            (2, 0, 0)
        );
    }
}
