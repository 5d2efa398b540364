//! Campaigns: parameter grids and Monte-Carlo dispersions over scenario fields, per variant,
//! on all cores, shardable over a cluster's array jobs and merged back (`flexarm sweep`).

pub mod axes;
pub mod campaign;
pub mod field_path;
pub mod figures;
pub mod manifest;
pub mod merge;
pub mod rows;
pub mod runner;
pub mod statistics;

use flexarm::input::InputError;
use flexarm::sim::engine::SimError;
use flexarm::sim::output::{to_json, write_atomic};
use manifest::Manifest;
use rows::Row;
use std::path::Path;

/// Why a sweep or a merge stopped.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The campaign file or a scenario it names is bad (exit code 2); nothing ran.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The directories given cannot be used as asked (exit code 2).
    #[error("{0}")]
    Refused(String),
    /// An output file could not be written (exit code 1).
    #[error(transparent)]
    Output(SimError),
    /// A figure could not be drawn (exit code 1).
    #[error(transparent)]
    Plot(#[from] crate::plots::PlotError),
    /// Stopped on request ([`runner::Options::stop`]); the finished runs are in the journal.
    #[error("{0}: interrupted; the finished runs are in its journal, and the same sweep into it resumes")]
    Interrupted(String),
}

impl SweepError {
    fn io(path: &Path, source: std::io::Error) -> SweepError {
        SweepError::Output(SimError::Output {
            path: path.display().to_string(),
            source,
        })
    }
}

/// DIR/campaign.json.
pub fn read_manifest(dir: &Path) -> Result<Manifest, SweepError> {
    let path = dir.join("campaign.json");
    let text = std::fs::read_to_string(&path).map_err(|e| {
        SweepError::Refused(format!(
            "{}: cannot read ({e}); a sweep directory has the campaign.json that `flexarm sweep` writes",
            path.display()
        ))
    })?;
    serde_json::from_str(&text).map_err(|e| {
        SweepError::Refused(format!(
            "{}: not a sweep's campaign.json ({e})",
            path.display()
        ))
    })
}

/// runs.csv and summary.json of `rows` (in index order), and the figures when they are the
/// whole campaign; returns the figures' names.
pub fn write_results(
    out: &Path,
    manifest: &Manifest,
    rows: &[Row],
) -> Result<Vec<String>, SweepError> {
    let leading = manifest.leading_columns();
    let csv = rows::to_csv(&leading, rows)
        .map_err(|e| SweepError::io(&out.join("runs.csv"), std::io::Error::other(e)))?;
    // The summary is taken from the text runs.csv holds, so a merge computes the same one.
    let rows = rows::from_csv(&csv).map_err(|e| SweepError::Refused(format!("runs.csv: {e}")))?;
    let columns = rows::header(&leading, &rows);
    let summary = statistics::summarise(manifest, &rows, &columns);
    let json =
        to_json(&summary).map_err(|e| SweepError::io(&out.join("summary.json"), e.into()))?;
    let figures = if manifest.shard.count == 1 {
        figures::draw(&out.join("plots"), manifest, &summary, &rows)?
    } else {
        Vec::new()
    };
    write_atomic(&out.join("summary.json"), json.as_bytes()).map_err(SweepError::Output)?;
    write_atomic(&out.join("runs.csv"), &csv).map_err(SweepError::Output)?;
    Ok(figures)
}
