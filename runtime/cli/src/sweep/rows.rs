//! One row of runs.csv per run: the run's index, variant, axis values, seed and status, then
//! every metric of `flexarm reproduce` flattened to scalar columns (`_1`, `_2` … per joint or
//! link, `event1_…` per payload event, `design_…`), each cell as the text the CSV holds, so
//! a row read back from runs.csv or the journal is the row that was written.

use crate::metrics::RunMetrics;
use flexarm::sim::output::round_significant;
use serde_json::Value;
use std::cmp::Ordering;

/// Metrics whose missing value means "never within the run" (written `inf`): times to settle,
/// to re-identify, to recover, to detect.
const TIME_TO: &[&str] = &[
    "mass_settle_s",
    "track_settle_s",
    "detect_delay_s",
    "reidentify_s",
    "recover_s",
];

/// Per-joint or per-link metrics that also get a column of their worst (largest) element.
const WORST_OF: &[&str] = &[
    "track_settle_s",
    "max_abs_error_last_2s",
    "rms_error",
    "rms_tau",
    "max_abs_mode1_after_2s",
    "rms_mode1_after_2s",
    "peak_deflection",
    "peak_deflection_ratio",
    "residual_vibration_rms",
    "torque_rate_rms",
];

/// A run's cells: (column, text), no empty cells.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Row {
    /// Run index.
    pub index: usize,
    /// Cells in column order of their kind (leading columns, then metrics).
    pub cells: Vec<(String, String)>,
}

impl Row {
    /// The cell of `column`.
    pub fn get(&self, column: &str) -> Option<&str> {
        self.cells
            .iter()
            .find(|(c, _)| c == column)
            .map(|(_, v)| v.as_str())
    }

    /// True for a run that produced metrics.
    pub fn ok(&self) -> bool {
        self.get("status") == Some("ok")
    }
}

/// A number as runs.csv writes it: 12 significant digits, `inf` for never, plain decimals
/// between 1e-4 and 1e15, exponent form outside.
pub fn format_number(x: f64) -> String {
    let x = round_significant(x);
    if x.is_infinite() {
        return if x > 0.0 { "inf" } else { "-inf" }.into();
    }
    let a = x.abs();
    if a == 0.0 || (1e-4..1e15).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The metric cells of a run.
pub fn metric_cells(m: &RunMetrics) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let value = serde_json::to_value(m).expect("metrics serialise");
    if let Value::Object(map) = value {
        for (k, v) in map {
            if k == "wall_s" || (!m.estimated && k.starts_with("mass_")) {
                continue;
            }
            flatten(&k, &k, &v, &mut out);
        }
    }
    out.push((
        "network_error_rms_before_2_5s".into(),
        format_number(m.network_error_rms[0]),
    ));
    out.push((
        "network_error_rms_after_2_5s".into(),
        format_number(m.network_error_rms[1]),
    ));
    out
}

/// Cells of one JSON value at `key`; `base` is the metric's own name (for `TIME_TO`).
fn flatten(key: &str, base: &str, v: &Value, out: &mut Vec<(String, String)>) {
    match v {
        Value::Null if TIME_TO.contains(&base) => out.push((key.into(), "inf".into())),
        Value::Null => {}
        Value::Bool(b) => out.push((key.into(), b.to_string())),
        Value::Number(n) => out.push((key.into(), format_number(n.as_f64().unwrap_or(f64::NAN)))),
        Value::String(s) => out.push((key.into(), s.clone())),
        Value::Array(items) => {
            let objects = items.iter().all(Value::is_object) && !items.is_empty();
            for (i, item) in items.iter().enumerate() {
                if objects {
                    // Payload events: event1_recover_s, …
                    if let Value::Object(fields) = item {
                        for (fk, fv) in fields {
                            flatten(&format!("event{}_{fk}", i + 1), fk, fv, out);
                        }
                    }
                } else {
                    flatten(&format!("{key}_{}", i + 1), base, item, out);
                }
            }
            if WORST_OF.contains(&base) && !items.is_empty() {
                let worst = items
                    .iter()
                    .map(|x| x.as_f64().unwrap_or(f64::INFINITY))
                    .fold(f64::NEG_INFINITY, f64::max);
                out.push((key.into(), format_number(worst)));
            }
        }
        Value::Object(fields) => {
            for (fk, fv) in fields {
                flatten(&format!("{key}_{fk}"), fk, fv, out);
            }
        }
    }
}

/// Natural order of column names: digit runs compare as numbers (`rms_error_2` before
/// `rms_error_10`).
pub fn natural(a: &str, b: &str) -> Ordering {
    let chunks = |s: &str| -> Vec<(bool, String)> {
        let mut out: Vec<(bool, String)> = Vec::new();
        for c in s.chars() {
            let d = c.is_ascii_digit();
            match out.last_mut() {
                Some((kind, text)) if *kind == d => text.push(c),
                _ => out.push((d, c.to_string())),
            }
        }
        out
    };
    let (ca, cb) = (chunks(a), chunks(b));
    for (x, y) in ca.iter().zip(&cb) {
        let o = match (x.0, y.0) {
            (true, true) => {
                let (p, q) = (x.1.trim_start_matches('0'), y.1.trim_start_matches('0'));
                p.len().cmp(&q.len()).then_with(|| p.cmp(q))
            }
            _ => x.1.cmp(&y.1),
        };
        if o != Ordering::Equal {
            return o;
        }
    }
    ca.len().cmp(&cb.len()).then_with(|| a.cmp(b))
}

/// runs.csv's header: the leading columns, then every other column some row has, in
/// natural order (so it is the same whichever subset of runs a file holds).
pub fn header(leading: &[String], rows: &[Row]) -> Vec<String> {
    let mut rest: Vec<String> = Vec::new();
    for r in rows {
        for (c, _) in &r.cells {
            if !leading.contains(c) && !rest.contains(c) {
                rest.push(c.clone());
            }
        }
    }
    rest.sort_by(|a, b| natural(a, b));
    let present: Vec<String> = leading
        .iter()
        .filter(|c| rows.iter().any(|r| r.get(c).is_some()))
        .cloned()
        .collect();
    present.into_iter().chain(rest).collect()
}

/// runs.csv: the header, then one line per row in index order; empty cells are not
/// applicable (a metric a run does not have).
pub fn to_csv(leading: &[String], rows: &[Row]) -> Result<Vec<u8>, csv::Error> {
    let columns = header(leading, rows);
    let mut w = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    w.write_record(&columns)?;
    for r in rows {
        w.write_record(columns.iter().map(|c| r.get(c).unwrap_or("")))?;
    }
    w.into_inner().map_err(|e| csv::Error::from(e.into_error()))
}

/// Rows of a runs.csv.
pub fn from_csv(text: &[u8]) -> Result<Vec<Row>, String> {
    let mut r = csv::ReaderBuilder::new().from_reader(text);
    let columns: Vec<String> = r
        .headers()
        .map_err(|e| e.to_string())?
        .iter()
        .map(str::to_string)
        .collect();
    if columns.first().map(String::as_str) != Some("index") {
        return Err("its first column is not index".into());
    }
    let mut rows = Vec::new();
    for (line, record) in r.records().enumerate() {
        let record = record.map_err(|e| e.to_string())?;
        let index = record
            .get(0)
            .and_then(|s| s.parse().ok())
            .ok_or_else(|| format!("row {}: index is not a whole number", line + 1))?;
        let cells = columns
            .iter()
            .zip(record.iter())
            .filter(|(_, v)| !v.is_empty())
            .map(|(c, v)| (c.clone(), v.to_string()))
            .collect();
        rows.push(Row { index, cells });
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn natural_order_compares_numbers_as_numbers() {
        let mut v = vec!["e_10", "e_2", "e_1", "e", "event2_t", "event10_t", "a"];
        v.sort_by(|a, b| natural(a, b));
        assert_eq!(v, ["a", "e", "e_1", "e_2", "e_10", "event2_t", "event10_t"]);
    }

    #[test]
    fn numbers_round_trip_through_their_text() {
        for x in [0.0, 1.38, 1e-5, 123456.789, 6.02e23, -2.5e-7, f64::INFINITY] {
            let s = format_number(x);
            let back: f64 = s.parse().unwrap();
            assert_eq!(format_number(back), s);
            assert_eq!(back, round_significant(x));
        }
        assert_eq!(format_number(1.3800000000000001), "1.38");
    }

    #[test]
    fn csv_round_trips_rows_with_text_and_missing_cells() {
        let leading = vec![
            "index".to_string(),
            "variant".into(),
            "status".into(),
            "error".into(),
        ];
        let rows = vec![
            Row {
                index: 0,
                cells: vec![
                    ("index".into(), "0".into()),
                    ("variant".into(), "W-ANN".into()),
                    ("status".into(), "ok".into()),
                    ("rms_error_2".into(), "0.5".into()),
                    ("rms_error_10".into(), "0.1".into()),
                ],
            },
            Row {
                index: 1,
                cells: vec![
                    ("index".into(), "1".into()),
                    ("variant".into(), "ANN".into()),
                    ("status".into(), "failed".into()),
                    (
                        "error".into(),
                        "t = 1.2 s: diverged, \"state\" not finite".into(),
                    ),
                ],
            },
        ];
        let csv = to_csv(&leading, &rows).unwrap();
        let text = String::from_utf8(csv.clone()).unwrap();
        assert!(
            text.starts_with("index,variant,status,error,rms_error_2,rms_error_10\n"),
            "{text}"
        );
        assert_eq!(from_csv(&csv).unwrap().len(), 2);
        let back = from_csv(&csv).unwrap();
        assert_eq!(back[1].get("error"), rows[1].get("error"));
        assert_eq!(to_csv(&leading, &back).unwrap(), csv);
    }
}
