//! summary.json of a campaign: per variant, over all its runs and per bin of each axis (a
//! grid axis's values; ten equal-width bins of a random axis's bounds), how many ran, how
//! many failed, and each metric's count, mean and p5/p50/p95 — computed from the rows' text,
//! so the summary of merged shards is the summary of the whole.

use super::manifest::{AxisRecord, Manifest};
use super::rows::Row;
use serde::ser::{Serialize, SerializeMap, Serializer};

/// Bins of a random axis.
pub const RANDOM_BINS: usize = 10;

/// The leading columns that are not metrics.
fn is_metric(column: &str, manifest: &Manifest) -> bool {
    !["index", "variant", "seed", "status", "error"].contains(&column)
        && !manifest.axes.iter().any(|a| a.field == column)
}

/// One metric over a set of runs.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Stats {
    /// Runs with a value.
    pub count: usize,
    /// Of those, runs whose value is `inf` (never settled within the run).
    pub never: usize,
    /// Mean; null when some run never settled.
    pub mean: Option<f64>,
    /// Percentiles by linear interpolation between order statistics (numpy's default); null
    /// when it falls among the runs that never settled.
    pub p5: Option<f64>,
    /// Median.
    pub p50: Option<f64>,
    /// 95th percentile.
    pub p95: Option<f64>,
}

/// The `q`-quantile of sorted values (`inf` allowed at the end).
pub fn percentile(sorted: &[f64], q: f64) -> Option<f64> {
    if sorted.is_empty() {
        return None;
    }
    let h = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    let (a, b) = (sorted[lo], sorted[hi]);
    if !(a.is_finite() && b.is_finite()) {
        return None;
    }
    Some(a + (h - lo as f64) * (b - a))
}

impl Stats {
    fn of(mut values: Vec<f64>) -> Stats {
        values.sort_by(f64::total_cmp);
        let never = values.iter().filter(|v| v.is_infinite()).count();
        let mean = (never == 0 && !values.is_empty())
            .then(|| values.iter().sum::<f64>() / values.len() as f64);
        Stats {
            count: values.len(),
            never,
            mean,
            p5: percentile(&values, 0.05),
            p50: percentile(&values, 0.5),
            p95: percentile(&values, 0.95),
        }
    }
}

/// Metrics in column order, as a JSON object keeping that order.
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics(pub Vec<(String, Stats)>);

impl Serialize for Metrics {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

/// The runs of one bin.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Bin {
    /// A grid axis's value (as runs.csv writes it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub value: Option<String>,
    /// A random axis's bin [from, to) (the last bin includes its end).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub range: Option<[f64; 2]>,
    /// Runs in the bin.
    pub runs: usize,
    /// Runs that failed (diverged, or an input their point made invalid).
    pub failures: usize,
    /// Each metric over the runs that did not fail.
    pub metrics: Metrics,
}

/// One axis's bins.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct AxisBins {
    /// The scenario field.
    pub field: String,
    /// Its bins, in axis order.
    pub bins: Vec<Bin>,
}

/// One variant's statistics.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct VariantSummary {
    /// Variant name.
    pub variant: String,
    /// Over all its runs.
    pub all: Bin,
    /// Per axis.
    pub axes: Vec<AxisBins>,
}

/// summary.json.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CampaignSummary {
    /// The campaign file.
    pub campaign: String,
    /// Its hash.
    pub hash: String,
    /// Runs summarised.
    pub runs: usize,
    /// Of which failed.
    pub failures: usize,
    /// Per variant.
    pub variants: Vec<VariantSummary>,
}

/// The statistics of `rows` (every run of the campaign, or of one shard).
pub fn summarise(manifest: &Manifest, rows: &[Row], columns: &[String]) -> CampaignSummary {
    let metric_columns: Vec<&String> = columns.iter().filter(|c| is_metric(c, manifest)).collect();
    let bin = |runs: &[&Row], value: Option<String>, range: Option<[f64; 2]>| -> Bin {
        let ok: Vec<&&Row> = runs.iter().filter(|r| r.ok()).collect();
        let metrics = metric_columns
            .iter()
            .filter_map(|c| {
                let values: Vec<f64> = ok
                    .iter()
                    .filter_map(|r| r.get(c))
                    .filter_map(|v| match v {
                        "true" => Some(1.0),
                        "false" => Some(0.0),
                        _ => v.parse().ok(),
                    })
                    .collect();
                (!values.is_empty()).then(|| ((*c).clone(), Stats::of(values)))
            })
            .collect();
        Bin {
            value,
            range,
            runs: runs.len(),
            failures: runs.len() - ok.len(),
            metrics: Metrics(metrics),
        }
    };
    let variants = manifest
        .variants
        .iter()
        .map(|name| {
            let mine: Vec<&Row> = rows
                .iter()
                .filter(|r| r.get("variant") == Some(name.as_str()))
                .collect();
            let axes = manifest
                .axes
                .iter()
                .map(|a| AxisBins {
                    field: a.field.clone(),
                    bins: axis_bins(a, &mine)
                        .into_iter()
                        .map(|(value, range, runs)| bin(&runs, value, range))
                        .collect(),
                })
                .collect();
            VariantSummary {
                variant: name.clone(),
                all: bin(&mine, None, None),
                axes,
            }
        })
        .collect();
    CampaignSummary {
        campaign: manifest.campaign.clone(),
        hash: manifest.hash.clone(),
        runs: rows.len(),
        failures: rows.iter().filter(|r| !r.ok()).count(),
        variants,
    }
}

/// A bin: its grid value or random range, and its runs.
type Binned<'a> = (Option<String>, Option<[f64; 2]>, Vec<&'a Row>);

/// The runs of each bin of an axis.
fn axis_bins<'a>(axis: &AxisRecord, rows: &[&'a Row]) -> Vec<Binned<'a>> {
    let value = |r: &Row| r.get(&axis.field).map(str::to_string);
    match axis.bounds {
        None => axis
            .values
            .iter()
            .map(|v| {
                let runs = rows
                    .iter()
                    .copied()
                    .filter(|r| value(r).as_deref() == Some(v.as_str()))
                    .collect();
                (Some(v.clone()), None, runs)
            })
            .collect(),
        Some([lo, hi]) => (0..RANDOM_BINS)
            .map(|b| {
                let edge = |i: usize| {
                    if i == RANDOM_BINS {
                        hi
                    } else {
                        lo + (hi - lo) * i as f64 / RANDOM_BINS as f64
                    }
                };
                let (a, z) = (edge(b), edge(b + 1));
                let runs = rows
                    .iter()
                    .copied()
                    .filter(|r| {
                        let x: f64 = value(r).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN);
                        x >= a && (x < z || (b + 1 == RANDOM_BINS && x <= z))
                    })
                    .collect();
                (None, Some([a, z]), runs)
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentiles_interpolate_like_numpy_and_stop_at_never() {
        let v = [1.0, 2.0, 3.0, 4.0, 5.0];
        assert_eq!(percentile(&v, 0.5), Some(3.0));
        // numpy.percentile([1,2,3,4,5], 5) = 1.2, 95 → 4.8.
        assert!((percentile(&v, 0.05).unwrap() - 1.2).abs() < 1e-15);
        assert!((percentile(&v, 0.95).unwrap() - 4.8).abs() < 1e-15);
        let s = Stats::of(vec![1.0, f64::INFINITY, 2.0]);
        assert_eq!((s.count, s.never, s.mean), (3, 1, None));
        assert_eq!(s.p50, Some(2.0));
        assert_eq!(s.p95, None);
    }
}
