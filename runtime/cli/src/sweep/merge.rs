//! `flexarm sweep merge DIR…`: the shards of one campaign joined into its whole result,
//! refused unless every shard is finished, all share the campaign's hash and every run index
//! is present exactly once.

use super::manifest::Manifest;
use super::rows::{from_csv, Row};
use super::{read_manifest, write_results, SweepError};
use flexarm::sim::output::{to_json, write_atomic};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Joins the shard directories `dirs` into `out`; returns the runs and the figures written.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<(usize, Vec<String>), SweepError> {
    let mut first: Option<(Manifest, &PathBuf)> = None;
    let mut rows: BTreeMap<usize, (Row, &PathBuf)> = BTreeMap::new();
    for dir in dirs {
        let m = read_manifest(dir)?;
        match &first {
            None => first = Some((m.clone(), dir)),
            Some((f, fdir)) if f.hash != m.hash || f.runs != m.runs => {
                return Err(SweepError::Refused(format!(
                    "{} holds campaign {} (hash {}) and {} holds {} (hash {}): shards of different campaigns do not merge",
                    fdir.display(),
                    f.campaign,
                    f.hash,
                    dir.display(),
                    m.campaign,
                    m.hash
                )))
            }
            Some(_) => {}
        }
        let csv_path = dir.join("runs.csv");
        let text = std::fs::read(&csv_path).map_err(|e| {
            SweepError::Refused(format!(
                "{}: cannot read ({e}); the shard is not finished: run its `flexarm sweep … --shard {} --out {}` again, it resumes",
                csv_path.display(),
                m.shard,
                dir.display()
            ))
        })?;
        let shard_rows = from_csv(&text)
            .map_err(|e| SweepError::Refused(format!("{}: {e}", csv_path.display())))?;
        for row in shard_rows {
            if row.index >= m.runs {
                return Err(SweepError::Refused(format!(
                    "{}: run index {} is outside the campaign's {} runs",
                    csv_path.display(),
                    row.index,
                    m.runs
                )));
            }
            if let Some((_, other)) = rows.get(&row.index) {
                return Err(SweepError::Refused(format!(
                    "run index {} is in both {} and {}: each run must come from exactly one shard",
                    row.index,
                    other.display(),
                    dir.display()
                )));
            }
            rows.insert(row.index, (row, dir));
        }
    }
    let Some((manifest, _)) = first else {
        return Err(SweepError::Refused("no shard directories given".into()));
    };
    let missing: Vec<usize> = (0..manifest.runs)
        .filter(|i| !rows.contains_key(i))
        .collect();
    if !missing.is_empty() {
        let shown: Vec<String> = missing.iter().take(10).map(ToString::to_string).collect();
        return Err(SweepError::Refused(format!(
            "{} of the campaign's {} runs are in none of the shards (indices {}{}); merge every shard of the campaign",
            missing.len(),
            manifest.runs,
            shown.join(", "),
            if missing.len() > 10 { ", …" } else { "" }
        )));
    }
    std::fs::create_dir_all(out).map_err(|e| SweepError::io(out, e))?;
    let whole = manifest.whole();
    let json = to_json(&whole).map_err(|e| SweepError::io(&out.join("campaign.json"), e.into()))?;
    write_atomic(&out.join("campaign.json"), json.as_bytes()).map_err(SweepError::Output)?;
    let rows: Vec<Row> = rows.into_values().map(|(r, _)| r).collect();
    let figures = write_results(out, &whole, &rows)?;
    Ok((rows.len(), figures))
}
