//! A whole campaign's figures: each plotted metric against each numeric grid axis per variant
//! (median, p5–p95 band, over the runs at each value), and for campaigns with random axes its
//! distribution per variant (histogram and empirical CDF).

use super::manifest::Manifest;
use super::rows::Row;
use super::statistics::CampaignSummary;
use super::SweepError;
use crate::plots::campaign::{
    axis_figure, distribution_figure, AxisFigure, Band, DistributionFigure,
};
use std::path::Path;

/// Metrics that are times until something happens: "never" is drawn at the run's end.
fn is_time_to(metric: &str) -> bool {
    metric.ends_with("settle_s")
}

/// A metric's axis label with its unit (README, "Output files: columns and units").
fn label(metric: &str) -> String {
    let unit = if metric.ends_with("_s") {
        "s"
    } else if metric.ends_with("ratio") {
        "|w|/l"
    } else if metric.contains("deflection")
        || metric.contains("vibration")
        || metric.contains("mode1")
        || metric.starts_with("payload_error")
    {
        "m"
    } else if metric.starts_with("torque_rate") {
        "N·m/s"
    } else if metric.starts_with("rms_tau") {
        "N·m"
    } else if metric.contains("error") {
        "rad"
    } else {
        "fraction of the payload"
    };
    format!("{metric} ({unit})")
}

/// A metric in words, for the figure titles.
fn words(metric: &str) -> &str {
    match metric {
        "track_settle_s" => "settling time of the slowest joint (|e| ≤ 0.01 rad to the end)",
        "max_abs_error_last_2s" => "largest |e| over the last 2 s (worst joint)",
        "rms_error" => "RMS tracking error (worst joint)",
        "mass_settle_s" => "payload estimate's settling time (within 2 %)",
        "mass_overshoot" => "payload estimate's overshoot",
        "peak_deflection" => "peak link deflection (worst link)",
        "peak_deflection_ratio" => "peak deflection over link length (the model holds to 0.1)",
        "payload_error_rms" => "RMS payload position error",
        "residual_vibration_rms" => "RMS residual vibration (worst link)",
        "torque_rate_rms" => "RMS torque rate (worst joint)",
        "rms_tau" => "RMS torque (worst joint)",
        other => other,
    }
}

/// Draws every figure into `dir`; returns the file names.
pub fn draw(
    dir: &Path,
    manifest: &Manifest,
    summary: &CampaignSummary,
    rows: &[Row],
) -> Result<Vec<String>, SweepError> {
    let mut written = Vec::new();
    for metric in &manifest.plots {
        let metric_label = label(metric);
        for (k, axis) in manifest.axes.iter().enumerate() {
            if axis.bounds.is_some() || axis.values.len() < 2 {
                continue;
            }
            let xs: Option<Vec<f64>> = axis.values.iter().map(|v| v.parse().ok()).collect();
            let Some(xs) = xs else {
                continue;
            };
            let variants: Vec<(&str, Vec<Band>)> = summary
                .variants
                .iter()
                .map(|v| {
                    let bands = v.axes[k]
                        .bins
                        .iter()
                        .zip(&xs)
                        .filter_map(|(bin, &x)| {
                            let (_, s) = bin.metrics.0.iter().find(|(m, _)| m == metric)?;
                            Some(Band {
                                x,
                                p5: s.p5,
                                p50: s.p50,
                                p95: s.p95,
                            })
                        })
                        .collect();
                    (v.variant.as_str(), bands)
                })
                .filter(|(_, b): &(&str, Vec<Band>)| !b.is_empty())
                .collect();
            if variants.is_empty() {
                continue;
            }
            let title = format!("{} against {}", words(metric), axis.field);
            let fig = AxisFigure {
                title: &title,
                axis: &axis.field,
                metric: &metric_label,
                log_x: axis.kind == "logspace",
                variants,
                ceiling: is_time_to(metric).then_some(manifest.duration),
            };
            let stem = format!("{metric}-vs-{}", axis.field.replace(['.', '[', ']'], "_"));
            written.extend(axis_figure(dir, &stem, &fig)?);
        }
        if manifest.axes.iter().any(|a| a.bounds.is_some()) {
            let mut beyond = Vec::new();
            let variants: Vec<(&str, Vec<f64>)> = manifest
                .variants
                .iter()
                .map(|name| {
                    let values: Vec<f64> = rows
                        .iter()
                        .filter(|r| r.ok() && r.get("variant") == Some(name.as_str()))
                        .filter_map(|r| r.get(metric)?.parse::<f64>().ok())
                        .collect();
                    beyond.push(values.iter().filter(|x| x.is_infinite()).count());
                    (
                        name.as_str(),
                        values.into_iter().filter(|x| x.is_finite()).collect(),
                    )
                })
                .collect();
            if variants.iter().all(|(_, v)| v.is_empty()) {
                continue;
            }
            let title = format!("{} over the dispersion", words(metric));
            let fig = DistributionFigure {
                title: &title,
                metric: &metric_label,
                variants,
                beyond,
            };
            written.extend(distribution_figure(
                dir,
                &format!("{metric}-distribution"),
                &fig,
            )?);
        }
    }
    Ok(written)
}
