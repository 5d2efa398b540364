//! The figures of a sweep campaign (`flexarm sweep`), drawn like the reproduction's (same
//! font, ticks, legend above the panels, SVG and PNG written atomically): a metric against
//! one grid axis, per variant the median over the runs and its p5–p95 band; and a metric's
//! distribution over a Monte-Carlo dispersion, a histogram and an empirical CDF side by side.

use super::{
    create_dir, frame, frame_height, legend_rows, padded, panel_chart, save, stroke_widths,
    tick_label, ticks, Drawing, LegendEntry, PlotError, Swatch, Ticks, BAND_ALPHA, MARKER,
    ROW_HEIGHT, STROKE, WIDTH,
};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// A metric's value at one point of a grid axis for one variant, over the runs there (None:
/// beyond the run, e.g. "never settled").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    pub x: f64,
    pub p5: Option<f64>,
    pub p50: Option<f64>,
    pub p95: Option<f64>,
}

/// One metric against one grid axis: per variant the median line and the p5–p95 band.
pub struct AxisFigure<'a> {
    /// Caption, e.g. "settling time (slowest joint) against plant.payload".
    pub title: &'a str,
    /// x-axis label, e.g. "plant.payload".
    pub axis: &'a str,
    /// y-axis label with unit, e.g. "track_settle_s (s)".
    pub metric: &'a str,
    /// A logspace axis: x on a log scale with decade ticks (every x must be positive).
    pub log_x: bool,
    /// Per variant (its legend entry) its grid points, sorted by x.
    pub variants: Vec<(&'a str, Vec<Band>)>,
    /// Where None values are drawn (e.g. the run duration), labelled "never" on the y axis;
    /// without a ceiling they are gaps.
    pub ceiling: Option<f64>,
}

/// One metric's distribution over a Monte-Carlo dispersion, per variant: a histogram panel
/// and an empirical-CDF panel side by side.
pub struct DistributionFigure<'a> {
    pub title: &'a str,
    /// x label with unit.
    pub metric: &'a str,
    /// Per variant its runs' values (finite; others are left out).
    pub variants: Vec<(&'a str, Vec<f64>)>,
    /// Per variant, how many runs had no value (never settled): the ECDF ends below 1 by
    /// that share, and the legend says it, e.g. "ANN (3 never)".
    pub beyond: Vec<usize>,
}

/// Variant colours (matplotlib's tab10; further variants repeat them).
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];
/// Height of the panels of an axis figure and of a distribution figure (px).
const AXIS_BODY: u32 = 2 * ROW_HEIGHT;
const DISTRIBUTION_BODY: u32 = 3 * ROW_HEIGHT / 2;
/// Most bins of a histogram.
const MAX_BINS: usize = 50;
/// Grey of the ceiling line.
const CEILING: RGBColor = RGBColor(110, 110, 110);

fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Writes the figure as `<stem>.svg` and `<stem>.png` into `dir` (created if missing) and
/// returns the file names written.
pub fn axis_figure(dir: &Path, stem: &str, fig: &AxisFigure) -> Result<Vec<String>, PlotError> {
    let drawing = AxisDrawing::new(stem, fig).map_err(|message| failed(dir, stem, message))?;
    write(dir, &drawing)
}

/// Writes the figure as `<stem>.svg` and `<stem>.png` into `dir` (created if missing) and
/// returns the file names written.
pub fn distribution_figure(
    dir: &Path,
    stem: &str,
    fig: &DistributionFigure,
) -> Result<Vec<String>, PlotError> {
    let drawing =
        DistributionDrawing::new(stem, fig).map_err(|message| failed(dir, stem, message))?;
    write(dir, &drawing)
}

fn failed(dir: &Path, stem: &str, message: String) -> PlotError {
    PlotError {
        path: dir.join(stem).display().to_string(),
        message,
    }
}

fn write(dir: &Path, drawing: &impl Drawing) -> Result<Vec<String>, PlotError> {
    create_dir(dir)?;
    save(dir, drawing)?;
    let stem = drawing.stem();
    Ok(vec![format!("{stem}.svg"), format!("{stem}.png")])
}

fn check_stem(stem: &str) -> Result<(), String> {
    if stem.is_empty() || stem.contains(['/', '\\']) {
        return Err(format!("{stem:?} is not a file stem"));
    }
    Ok(())
}

/// One grid point as drawn: x on the axis (log₁₀ x on a log axis), the band's bounds and the
/// median with None values at the ceiling (None: a gap), and whether the median is "never".
#[derive(Debug, Clone, Copy)]
struct Point {
    x: f64,
    p5: Option<f64>,
    p50: Option<f64>,
    p95: Option<f64>,
    never: bool,
}

/// An [`AxisFigure`] laid out: its points, axes and legend.
struct AxisDrawing<'f> {
    stem: String,
    fig: &'f AxisFigure<'f>,
    variants: Vec<Vec<Point>>,
    x: (f64, f64),
    x_ticks: Ticks,
    y: (f64, f64),
    y_ticks: Ticks,
    /// The ceiling when some value is drawn there.
    ceiling: Option<f64>,
    legend: Vec<LegendEntry>,
}

impl<'f> AxisDrawing<'f> {
    fn new(stem: &str, fig: &'f AxisFigure<'f>) -> Result<Self, String> {
        check_stem(stem)?;
        let finite = |v: Option<f64>| v.filter(|v| v.is_finite());
        let mut raw: Vec<Vec<Band>> = Vec::new();
        for (name, bands) in &fig.variants {
            let mut kept: Vec<Band> = bands.iter().copied().filter(|b| b.x.is_finite()).collect();
            if fig.log_x {
                if let Some(b) = kept.iter().find(|b| b.x <= 0.0) {
                    return Err(format!("{name}: x = {} on the log axis {}", b.x, fig.axis));
                }
            }
            kept.sort_by(|a, b| a.x.total_cmp(&b.x));
            for b in &mut kept {
                (b.p5, b.p50, b.p95) = (finite(b.p5), finite(b.p50), finite(b.p95));
            }
            raw.push(kept);
        }
        let ceiling = fig.ceiling.filter(|c| c.is_finite()).filter(|_| {
            raw.iter()
                .flatten()
                .any(|b| b.p5.is_none() || b.p50.is_none() || b.p95.is_none())
        });
        let at_ceiling = |v: Option<f64>| v.or(ceiling);
        let variants: Vec<Vec<Point>> = raw
            .iter()
            .map(|bands| {
                bands
                    .iter()
                    .map(|b| Point {
                        x: if fig.log_x { b.x.log10() } else { b.x },
                        p5: at_ceiling(b.p5),
                        p50: at_ceiling(b.p50),
                        p95: at_ceiling(b.p95),
                        never: b.p50.is_none(),
                    })
                    .collect()
            })
            .collect();
        let points = || variants.iter().flatten();
        let (x_lo, x_hi) = points().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.x), hi.max(p.x))
        });
        let x = if !x_lo.is_finite() {
            (0.0, 1.0)
        } else if x_hi > x_lo {
            let pad = 0.04 * (x_hi - x_lo);
            (x_lo - pad, x_hi + pad)
        } else if fig.log_x {
            (x_lo - 0.5, x_lo + 0.5)
        } else {
            padded(x_lo, x_hi)
        };
        let max_x_ticks = (WIDTH / 64) as usize;
        let x_ticks = if fig.log_x {
            log_ticks(x.0, x.1, max_x_ticks)
        } else {
            ticks(x.0, x.1, max_x_ticks)
        };
        // The values and the ceiling; where every value is beyond the run, 0 to the ceiling.
        let values = || {
            raw.iter()
                .flatten()
                .flat_map(|b| [b.p5, b.p50, b.p95])
                .flatten()
        };
        let zero = ceiling.filter(|_| values().next().is_none()).map(|_| 0.0);
        let (y_lo, y_hi) = values()
            .chain(ceiling)
            .chain(zero)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        let y = if y_lo.is_finite() {
            padded(y_lo, y_hi)
        } else {
            (0.0, 1.0)
        };
        finite_range("x", x)?;
        finite_range("y", y)?;
        let mut y_ticks = ticks(y.0, y.1, 7);
        if let Some(c) = ceiling {
            let above = values().any(|v| v > c);
            with_ceiling(&mut y_ticks, c, 0.07 * (y.1 - y.0), above);
        }
        let legend = fig
            .variants
            .iter()
            .enumerate()
            .map(|(i, (name, _))| (name.to_string(), colour(i), Swatch::Band))
            .collect();
        Ok(AxisDrawing {
            stem: stem.to_string(),
            fig,
            variants,
            x,
            x_ticks,
            y,
            y_ticks,
            ceiling,
            legend,
        })
    }
}

/// The ticks with the ceiling `c` labelled "never", none within `gap` of it and none above it
/// unless a value lies `above`.
fn with_ceiling(t: &mut Ticks, c: f64, gap: f64, above: bool) {
    let mut kept: Vec<(f64, String)> = t
        .values
        .iter()
        .zip(&t.labels)
        .filter(|(v, _)| **v < c - gap || (above && **v > c + gap))
        .map(|(v, l)| (*v, l.clone()))
        .chain([(c, "never".to_string())])
        .collect();
    kept.sort_by(|a, b| a.0.total_cmp(&b.0));
    (t.values, t.labels) = kept.into_iter().unzip();
}

/// An error where a range overflows (values near f64::MAX).
fn finite_range(what: &str, (lo, hi): (f64, f64)) -> Result<(), String> {
    if lo.is_finite() && hi.is_finite() && hi > lo {
        Ok(())
    } else {
        Err(format!("{what} range {lo}..{hi} cannot be drawn"))
    }
}

/// `m × 10^k` written out where every tick of the axis lies in 10⁻³ … 10⁴, else as 10ᵏ or
/// m×10ᵏ.
fn log_label(m: i64, k: i32, plain: bool) -> String {
    if plain {
        let value = if k >= 0 {
            m as f64 * 10f64.powi(k)
        } else {
            m as f64 / 10f64.powi(-k)
        };
        return tick_label(value, (-k).max(0) as usize);
    }
    let digits: String = k
        .to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            d => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'][d as usize - '0' as usize],
        })
        .collect();
    if m == 1 {
        format!("10{digits}")
    } else {
        format!("{m}×10{digits}")
    }
}

/// Ticks of a log axis over log₁₀ x from `lo` to `hi`: the decades (every second, third, …
/// where more than `max_count` show); with 2 and 5 × 10ᵏ while fewer than three decades
/// show; on an axis within a factor of about 2.5, ticks of x itself.
fn log_ticks(lo: f64, hi: f64, max_count: usize) -> Ticks {
    let inside = |p: f64| p >= lo - 1e-9 && p <= hi + 1e-9;
    let first = (lo - 1e-9).ceil() as i32;
    let last = (hi + 1e-9).floor() as i32;
    let decades = (last - first + 1).max(0) as usize;
    let mut at: Vec<(i64, i32)> = if decades >= 3 {
        let step = decades.div_ceil(max_count.max(2)) as i32;
        (first..=last)
            .filter(|k| k.rem_euclid(step) == 0)
            .map(|k| (1, k))
            .collect()
    } else {
        (first - 1..=last)
            .flat_map(|k| [(1, k), (2, k), (5, k)])
            .filter(|&(m, k)| inside(f64::from(k) + (m as f64).log10()))
            .collect()
    };
    if at.len() < 2 {
        let linear = ticks(10f64.powf(lo), 10f64.powf(hi), 5);
        return Ticks {
            values: linear.values.iter().map(|v| v.log10()).collect(),
            labels: linear.labels,
            exponent: linear.exponent,
        };
    }
    at.sort_by_key(|&(m, k)| (k, m));
    let plain = at.iter().all(|&(_, k)| (-3..=4).contains(&k));
    Ticks {
        values: at
            .iter()
            .map(|&(m, k)| f64::from(k) + (m as f64).log10())
            .collect(),
        labels: at.iter().map(|&(m, k)| log_label(m, k, plain)).collect(),
        exponent: 0,
    }
}

/// The runs of consecutive points where `f` has a value, each as its values.
fn pieces<T>(points: &[Point], f: impl Fn(&Point) -> Option<T>) -> Vec<Vec<T>> {
    let mut out: Vec<Vec<T>> = vec![Vec::new()];
    for p in points {
        match (f(p), out.last_mut()) {
            (Some(v), Some(piece)) => piece.push(v),
            _ => out.push(Vec::new()),
        }
    }
    out.retain(|p| !p.is_empty());
    out
}

impl Drawing for AxisDrawing<'_> {
    fn stem(&self) -> &str {
        &self.stem
    }

    fn size(&self) -> (u32, u32) {
        (
            WIDTH,
            frame_height(legend_rows(&self.legend, WIDTH).len(), AXIS_BODY),
        )
    }

    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let body = frame(root, self.fig.title, &self.legend).map_err(err)?;
        let title = if self.ceiling.is_some() {
            "median over the runs (markers at the grid points; hollow: never), p5–p95 band"
        } else {
            "median over the runs (markers at the grid points), p5–p95 band"
        };
        let mut chart = panel_chart(
            &body,
            title,
            (&self.x_ticks, self.x.0..self.x.1, self.fig.axis),
            (&self.y_ticks, self.y.0..self.y.1, self.fig.metric),
        )
        .map_err(err)?;
        if let Some(c) = self.ceiling {
            let style = CEILING.stroke_width(1);
            chart
                .draw_series(DashedLineSeries::new(
                    [(self.x.0, c), (self.x.1, c)],
                    6,
                    4,
                    style,
                ))
                .map_err(err)?;
        }
        // Bands first, every median over them.
        for (i, points) in self.variants.iter().enumerate() {
            let fill = colour(i).mix(BAND_ALPHA);
            for piece in pieces(points, |p| Some((p.x, p.p5?, p.p95?))) {
                if let [(x, lo, hi)] = piece[..] {
                    let style = fill.stroke_width(3 * MARKER);
                    chart
                        .draw_series([PathElement::new(vec![(x, lo), (x, hi)], style)])
                        .map_err(err)?;
                } else {
                    let upper = piece.iter().map(|&(x, _, hi)| (x, hi));
                    let lower = piece.iter().rev().map(|&(x, lo, _)| (x, lo));
                    chart
                        .draw_series([Polygon::new(upper.chain(lower).collect::<Vec<_>>(), fill)])
                        .map_err(err)?;
                }
            }
        }
        let medians: Vec<Vec<(f64, f64)>> = self
            .variants
            .iter()
            .map(|points| points.iter().filter_map(|p| Some((p.x, p.p50?))).collect())
            .collect();
        let shown: Vec<(&[(f64, f64)], bool)> =
            medians.iter().map(|m| (m.as_slice(), false)).collect();
        let (_, plot_height) = chart.plotting_area().dim_in_pixel();
        let widths = stroke_widths(&shown, f64::from(plot_height) / (self.y.1 - self.y.0));
        for (i, points) in self.variants.iter().enumerate() {
            let style = colour(i).stroke_width(widths[i]);
            for piece in pieces(points, |p| Some((p.x, p.p50.filter(|_| !p.never)?))) {
                chart
                    .draw_series(LineSeries::new(piece, style))
                    .map_err(err)?;
            }
            // Dashed to and from a median drawn at the ceiling: no value lies on the way.
            for w in points.windows(2) {
                if let ([a, b], (Some(ya), Some(yb))) = (w, (w[0].p50, w[1].p50)) {
                    if a.never || b.never {
                        let segment = [(a.x, ya), (b.x, yb)];
                        chart
                            .draw_series(DashedLineSeries::new(segment, 8, 6, style))
                            .map_err(err)?;
                    }
                }
            }
            // A marker as wide as the line under a later variant's, hollow where "never".
            let radius = MARKER + (widths[i] - STROKE) / 2;
            for p in points {
                let Some(y) = p.p50 else { continue };
                if p.never {
                    let radius = radius + 1;
                    chart
                        .draw_series([
                            Circle::new((p.x, y), radius, WHITE.filled()),
                            Circle::new((p.x, y), radius, colour(i).stroke_width(STROKE)),
                        ])
                        .map_err(err)?;
                } else {
                    chart
                        .draw_series([Circle::new((p.x, y), radius, colour(i).filled())])
                        .map_err(err)?;
                }
            }
        }
        root.present().map_err(err)
    }
}

/// Histogram bins shared by every variant, over the pooled values: (first edge, width,
/// count). The Freedman–Diaconis rule (width 2·IQR·n^(−1/3), robust to the long tails of
/// settling times), the √n rule where the IQR is zero, at most [`MAX_BINS`]; all values equal:
/// one bin around them.
fn bins(pooled: &[f64]) -> (f64, f64, usize) {
    let (Some(&lo), Some(&hi)) = (pooled.first(), pooled.last()) else {
        return (0.0, 1.0, 1);
    };
    if hi <= lo {
        let width = if lo != 0.0 { 0.1 * lo.abs() } else { 1.0 };
        return (lo - width / 2.0, width, 1);
    }
    let n = pooled.len() as f64;
    let iqr = quantile(pooled, 0.75) - quantile(pooled, 0.25);
    let count = if iqr > 0.0 {
        ((hi - lo) / (2.0 * iqr * n.powf(-1.0 / 3.0))).ceil()
    } else {
        n.sqrt().ceil()
    };
    let count = (count as usize).clamp(1, MAX_BINS);
    (lo, (hi - lo) / count as f64, count)
}

/// Whether [`bins`] used the Freedman–Diaconis rule on these values.
fn freedman_diaconis(pooled: &[f64]) -> bool {
    quantile(pooled, 0.75) > quantile(pooled, 0.25)
}

/// The `q` quantile of sorted values, interpolated linearly (0 for none).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let at = q * (sorted.len() - 1) as f64;
    let (i, f) = (at.floor() as usize, at.fract());
    let next = sorted.get(i + 1).copied().unwrap_or(sorted[i]);
    sorted[i] + f * (next - sorted[i])
}

/// A [`DistributionFigure`] laid out: per variant the histogram's and the ECDF's outline.
struct DistributionDrawing<'f> {
    stem: String,
    fig: &'f DistributionFigure<'f>,
    histograms: Vec<Vec<(f64, f64)>>,
    ecdfs: Vec<Vec<(f64, f64)>>,
    hist_title: String,
    ecdf_title: &'static str,
    x: (f64, f64),
    x_ticks: Ticks,
    hist_y: (f64, f64),
    hist_ticks: Ticks,
    ecdf_y: (f64, f64),
    ecdf_ticks: Ticks,
    legend: Vec<LegendEntry>,
}

impl<'f> DistributionDrawing<'f> {
    fn new(stem: &str, fig: &'f DistributionFigure<'f>) -> Result<Self, String> {
        check_stem(stem)?;
        if fig.beyond.len() != fig.variants.len() {
            return Err(format!(
                "{} variants but {} counts of runs without a value",
                fig.variants.len(),
                fig.beyond.len()
            ));
        }
        let values: Vec<Vec<f64>> = fig
            .variants
            .iter()
            .map(|(_, v)| {
                let mut v: Vec<f64> = v.iter().copied().filter(|v| v.is_finite()).collect();
                v.sort_by(f64::total_cmp);
                v
            })
            .collect();
        let mut pooled: Vec<f64> = values.iter().flatten().copied().collect();
        pooled.sort_by(f64::total_cmp);
        let (start, width, count) = bins(&pooled);
        let end = start + width * count as f64;
        let x = (start - 0.04 * (end - start), end + 0.04 * (end - start));
        finite_range("x", x)?;
        let edge = |i: usize| start + width * i as f64;
        let mut histograms = Vec::new();
        let mut ecdfs = Vec::new();
        for (v, &beyond) in values.iter().zip(&fig.beyond) {
            let runs = (v.len() + beyond) as f64;
            if runs == 0.0 {
                histograms.push(Vec::new());
                ecdfs.push(Vec::new());
                continue;
            }
            let mut counts = vec![0usize; count];
            for &value in v {
                let i = (((value - start) / width).floor().max(0.0) as usize).min(count - 1);
                counts[i] += 1;
            }
            let mut outline = vec![(edge(0), 0.0)];
            for (i, &c) in counts.iter().enumerate() {
                let share = c as f64 / runs;
                outline.extend([(edge(i), share), (edge(i + 1), share)]);
            }
            outline.push((edge(count), 0.0));
            histograms.push(outline);
            let mut steps = vec![(x.0, 0.0)];
            for (k, &value) in v.iter().enumerate() {
                let before = k as f64 / runs;
                steps.extend([(value, before), (value, (k + 1) as f64 / runs)]);
            }
            steps.push((x.1, v.len() as f64 / runs));
            ecdfs.push(steps);
        }
        let tallest = histograms.iter().flatten().map(|p| p.1).fold(0.0, f64::max);
        let hist_y = (0.0, if tallest > 0.0 { 1.08 * tallest } else { 1.0 });
        let ecdf_y = (-0.03, 1.05);
        let rule = if freedman_diaconis(&pooled) {
            "Freedman–Diaconis"
        } else {
            "√n rule"
        };
        let legend = fig
            .variants
            .iter()
            .zip(&values)
            .zip(&fig.beyond)
            .enumerate()
            .map(|(i, (((name, _), v), &beyond))| {
                let label = match (v.len(), beyond) {
                    (0, 0) => format!("{name} (no runs)"),
                    (_, 0) => name.to_string(),
                    (_, b) => format!("{name} ({b} never)"),
                };
                (label, colour(i), Swatch::Line)
            })
            .collect();
        let max_x_ticks = (WIDTH / 2 / 64) as usize;
        Ok(DistributionDrawing {
            stem: stem.to_string(),
            fig,
            histograms,
            ecdfs,
            hist_title: format!("histogram, {count} bins ({rule})"),
            ecdf_title: if fig.beyond.iter().any(|&b| b > 0) {
                "empirical CDF (gap below 1: the runs with no value)"
            } else {
                "empirical CDF"
            },
            x,
            x_ticks: ticks(x.0, x.1, max_x_ticks),
            hist_y,
            hist_ticks: ticks(hist_y.0, hist_y.1, 7),
            ecdf_y,
            ecdf_ticks: ticks(0.0, 1.0, 6),
            legend,
        })
    }
}

impl Drawing for DistributionDrawing<'_> {
    fn stem(&self) -> &str {
        &self.stem
    }

    fn size(&self) -> (u32, u32) {
        (
            WIDTH,
            frame_height(legend_rows(&self.legend, WIDTH).len(), DISTRIBUTION_BODY),
        )
    }

    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let body = frame(root, self.fig.title, &self.legend).map_err(err)?;
        let areas = body.split_evenly((1, 2));
        let panels = [
            (
                &areas[0],
                self.hist_title.as_str(),
                "share of runs",
                &self.histograms,
                self.hist_y,
                &self.hist_ticks,
            ),
            (
                &areas[1],
                self.ecdf_title,
                "share of runs ≤ x",
                &self.ecdfs,
                self.ecdf_y,
                &self.ecdf_ticks,
            ),
        ];
        for (area, title, y_label, curves, y, y_ticks) in panels {
            let mut chart = panel_chart(
                area,
                title,
                (&self.x_ticks, self.x.0..self.x.1, self.fig.metric),
                (y_ticks, y.0..y.1, y_label),
            )
            .map_err(err)?;
            let (_, plot_height) = chart.plotting_area().dim_in_pixel();
            let shown: Vec<(&[(f64, f64)], bool)> =
                curves.iter().map(|c| (c.as_slice(), false)).collect();
            let widths = stroke_widths(&shown, f64::from(plot_height) / (y.1 - y.0));
            for (i, curve) in curves.iter().enumerate() {
                if curve.is_empty() {
                    continue;
                }
                let style = colour(i).stroke_width(widths[i]);
                chart
                    .draw_series(LineSeries::new(curve.iter().copied(), style))
                    .map_err(err)?;
            }
        }
        root.present().map_err(err)
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::texts;
    use super::*;

    /// A deterministic uniform sample in [0, 1) (xorshift).
    fn uniform(seed: u64, n: usize) -> Vec<f64> {
        let mut s = seed.max(1);
        (0..n)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                (s >> 11) as f64 / (1u64 << 53) as f64
            })
            .collect()
    }

    /// Settling times against a logspace payload: W-ANN settles, ANN stops settling at the
    /// heavy end (its p95, then its median, beyond the 10 s run).
    fn settling() -> AxisFigure<'static> {
        let payloads = [0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0];
        let band = |x: f64, m: f64, spread: f64| Band {
            x,
            p5: Some(m - spread),
            p50: Some(m),
            p95: Some(m + spread),
        };
        let w_ann = payloads
            .iter()
            .map(|&x| band(x, 1.2 + 0.3 * x.log10(), 0.2 + 0.1 * x.log10().abs()))
            .collect();
        let ann = payloads
            .iter()
            .map(|&x| {
                let m = 2.0 + 2.0 * (x.log10() + 1.0);
                Band {
                    x,
                    p5: Some(m - 0.6),
                    p50: (m < 8.0).then_some(m),
                    p95: (m + 1.5 < 9.0).then_some(m + 1.5),
                }
            })
            .collect();
        AxisFigure {
            title: "settling time (slowest joint) against plant.payload",
            axis: "plant.payload (kg)",
            metric: "track_settle_s (s)",
            log_x: true,
            variants: vec![("W-ANN", w_ann), ("ANN", ann)],
            ceiling: Some(10.0),
        }
    }

    fn dispersion() -> DistributionFigure<'static> {
        let skewed = |seed: u64, n: usize, base: f64| -> Vec<f64> {
            uniform(seed, n)
                .iter()
                .map(|u| base * (1.0 + 2.0 * u * u))
                .collect()
        };
        DistributionFigure {
            title: "settling time over the payload dispersion",
            metric: "track_settle_s (s)",
            variants: vec![("W-ANN", skewed(1, 200, 1.5)), ("ANN", skewed(2, 197, 2.2))],
            beyond: vec![0, 3],
        }
    }

    /// Reads `<dir>/<stem>.svg` and `.png`.
    fn files(dir: &Path, stem: &str) -> (String, Vec<u8>) {
        let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg"))).expect("svg");
        let png = std::fs::read(dir.join(format!("{stem}.png"))).expect("png");
        (svg, png)
    }

    #[test]
    fn files_are_written_and_byte_identical_on_a_second_call() {
        let dir = tempfile::tempdir().expect("temp dir");
        let out = dir.path().join("figures");
        let written = axis_figure(&out, "settle-vs-payload", &settling()).expect("axis");
        assert_eq!(written, ["settle-vs-payload.svg", "settle-vs-payload.png"]);
        let written = distribution_figure(&out, "settle-mc", &dispersion()).expect("dist");
        assert_eq!(written, ["settle-mc.svg", "settle-mc.png"]);
        let first = (files(&out, "settle-vs-payload"), files(&out, "settle-mc"));
        assert!(first.0 .1.starts_with(b"\x89PNG") && first.1 .1.starts_with(b"\x89PNG"));
        axis_figure(&out, "settle-vs-payload", &settling()).expect("axis");
        distribution_figure(&out, "settle-mc", &dispersion()).expect("dist");
        assert!(first == (files(&out, "settle-vs-payload"), files(&out, "settle-mc")));
        // Written atomically: no temporary file is left.
        let names: Vec<String> = std::fs::read_dir(&out)
            .expect("dir")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names.len(), 4, "{names:?}");
    }

    #[test]
    fn the_svg_names_the_variants_and_never_at_the_ceiling() {
        let dir = tempfile::tempdir().expect("temp dir");
        axis_figure(dir.path(), "a", &settling()).expect("axis");
        let t = texts(&files(dir.path(), "a").0);
        for s in [
            "W-ANN",
            "ANN",
            "never",
            "plant.payload (kg)",
            "track_settle_s (s)",
        ] {
            assert_eq!(t.iter().filter(|x| *x == s).count(), 1, "{s}: {t:?}");
        }
        // No value beyond the run: the ceiling is not drawn.
        let mut fig = settling();
        fig.variants.truncate(1);
        axis_figure(dir.path(), "b", &fig).expect("axis");
        let t = texts(&files(dir.path(), "b").0);
        assert!(t.contains(&"W-ANN".to_string()) && !t.contains(&"never".to_string()));
        // The legend says how many runs had no value.
        distribution_figure(dir.path(), "c", &dispersion()).expect("dist");
        let t = texts(&files(dir.path(), "c").0);
        assert!(t.contains(&"W-ANN".to_string()), "{t:?}");
        assert!(t.contains(&"ANN (3 never)".to_string()), "{t:?}");
    }

    #[test]
    fn the_ceiling_replaces_the_ticks_near_it() {
        let mut t = ticks(-0.8, 10.8, 7);
        with_ceiling(&mut t, 10.0, 0.8, false);
        assert_eq!(t.labels, ["0", "2", "4", "6", "8", "never"]);
        let mut t = ticks(-0.8, 14.0, 9);
        with_ceiling(&mut t, 10.0, 1.0, true);
        assert_eq!(t.labels, ["0", "2", "4", "6", "8", "never", "12", "14"]);
    }

    #[test]
    fn a_log_axis_has_decade_ticks() {
        let dir = tempfile::tempdir().expect("temp dir");
        axis_figure(dir.path(), "log", &settling()).expect("axis");
        let t = texts(&files(dir.path(), "log").0);
        for decade in ["0.1", "1", "10", "100"] {
            assert!(t.contains(&decade.to_string()), "{decade}: {t:?}");
        }
        assert!(!t.iter().any(|x| x == "0.3" || x == "30"), "{t:?}");
        // Far from 1 the decades read 10ᵏ; many decades, every k-th.
        let wide = log_ticks(-7.2, 2.1, 14);
        assert_eq!(wide.labels[0], "10⁻⁷");
        assert_eq!(wide.labels.last().map(String::as_str), Some("10²"));
        let many = log_ticks(-20.0, 20.0, 14);
        assert!(
            many.values.len() <= 14 && many.values.len() >= 5,
            "{many:?}"
        );
        // Under three decades, 2 and 5 between them; within a decade, ticks of x.
        assert_eq!(
            log_ticks(0.0, 2.0_f64.log10() + 1.0, 14).labels,
            ["1", "2", "5", "10", "20"]
        );
        for (lo, hi) in [
            (-7.2, 2.1),
            (0.0, 1.3),
            (0.31, 0.69),
            (1.9, 2.1),
            (-3.05, -2.95),
        ] {
            let t = log_ticks(lo, hi, 14);
            assert!(t.values.len() >= 2, "{lo}..{hi}: {t:?}");
            assert!(
                t.values.iter().all(|v| *v >= lo - 1e-9 && *v <= hi + 1e-9),
                "{lo}..{hi}: {t:?}"
            );
            let mut labels = t.labels.clone();
            labels.dedup();
            assert_eq!(labels, t.labels, "{lo}..{hi}");
        }
    }

    #[test]
    fn degenerate_inputs_draw_files_without_nan() {
        let dir = tempfile::tempdir().expect("temp dir");
        let point = |x: f64, v: Option<f64>| Band {
            x,
            p5: v,
            p50: v,
            p95: v,
        };
        let axis = |log_x, variants, ceiling| AxisFigure {
            title: "degenerate",
            axis: "x",
            metric: "y (s)",
            log_x,
            variants,
            ceiling,
        };
        let nan = vec![
            point(f64::NAN, Some(1.0)),
            point(1.0, Some(f64::NAN)),
            point(2.0, Some(1.0)),
        ];
        let gap = vec![
            point(1.0, Some(1.0)),
            point(2.0, None),
            point(3.0, Some(2.0)),
        ];
        let never = vec![point(1.0, None), point(2.0, None)];
        let axes = [
            axis(false, vec![], None),
            axis(true, vec![("empty", vec![])], Some(10.0)),
            axis(false, vec![("one", vec![point(2.0, Some(1.0))])], None),
            axis(true, vec![("one", vec![point(2.0, Some(1.0))])], Some(10.0)),
            axis(
                false,
                vec![("flat", vec![point(0.0, Some(0.0)), point(1.0, Some(0.0))])],
                None,
            ),
            axis(
                false,
                vec![("same x", vec![point(1.0, Some(1.0)), point(1.0, Some(2.0))])],
                None,
            ),
            axis(false, vec![("never", never.clone())], None),
            axis(true, vec![("never", never)], Some(10.0)),
            axis(false, vec![("nan", nan)], Some(f64::NAN)),
            axis(false, vec![("gap", gap)], None),
        ];
        for (i, fig) in axes.iter().enumerate() {
            let stem = format!("axis-{i}");
            axis_figure(dir.path(), &stem, fig).expect("axis");
            let (svg, png) = files(dir.path(), &stem);
            assert!(!svg.contains("NaN") && !svg.contains("inf"), "{stem}");
            assert!(!png.is_empty());
        }
        let distribution = |variants, beyond| DistributionFigure {
            title: "degenerate",
            metric: "y (s)",
            variants,
            beyond,
        };
        let distributions = [
            distribution(vec![], vec![]),
            distribution(vec![("empty", vec![])], vec![0]),
            distribution(vec![("all never", vec![])], vec![4]),
            distribution(vec![("one", vec![3.0])], vec![0]),
            distribution(
                vec![("equal", vec![2.0; 9]), ("zero", vec![0.0; 3])],
                vec![1, 0],
            ),
            distribution(vec![("equal", vec![0.0; 9])], vec![0]),
            distribution(
                vec![("nan", vec![f64::NAN, 1.0, f64::INFINITY, 2.0])],
                vec![0],
            ),
            distribution(vec![("tail", vec![1.0, 1.0, 1.0, 1.0, 1.0, 1e6])], vec![0]),
        ];
        for (i, fig) in distributions.iter().enumerate() {
            let stem = format!("distribution-{i}");
            distribution_figure(dir.path(), &stem, fig).expect("distribution");
            let (svg, png) = files(dir.path(), &stem);
            assert!(!svg.contains("NaN") && !svg.contains("inf"), "{stem}");
            assert!(!png.is_empty());
        }
    }

    #[test]
    fn invalid_input_is_an_error_not_a_panic() {
        let dir = tempfile::tempdir().expect("temp dir");
        let mut fig = settling();
        fig.variants[0].1[0].x = 0.0;
        let e = axis_figure(dir.path(), "log", &fig).expect_err("x = 0 on a log axis");
        assert!(e.message.contains("log axis"), "{e}");
        let mut fig = dispersion();
        fig.beyond.pop();
        assert!(distribution_figure(dir.path(), "d", &fig).is_err());
        assert!(axis_figure(dir.path(), "", &settling()).is_err());
        let huge = Band {
            x: 1.0,
            p5: Some(-f64::MAX),
            p50: Some(0.0),
            p95: Some(f64::MAX),
        };
        let fig = AxisFigure {
            variants: vec![("huge", vec![huge])],
            ..settling()
        };
        assert!(axis_figure(dir.path(), "huge", &fig).is_err());
        let fig = DistributionFigure {
            variants: vec![("huge", vec![-f64::MAX, f64::MAX])],
            beyond: vec![0],
            ..dispersion()
        };
        assert!(distribution_figure(dir.path(), "huge", &fig).is_err());
        assert!(std::fs::read_dir(dir.path()).expect("dir").next().is_none());
    }

    #[test]
    fn histogram_bins_are_shared_and_follow_freedman_diaconis() {
        // 0..99: IQR 49.5, width 2·49.5/100^(1/3) ≈ 21.3, 5 bins of 19.8.
        let values: Vec<f64> = (0..100).map(f64::from).collect();
        let (start, width, count) = bins(&values);
        assert_eq!((start, count), (0.0, 5));
        assert!((width - 99.0 / 5.0).abs() < 1e-12);
        // Zero IQR: the √n rule; a heavy tail: at most MAX_BINS.
        let mut flat = vec![1.0; 99];
        flat.push(2.0);
        assert_eq!(bins(&flat).2, 10);
        let mut tail: Vec<f64> = (0..1000).map(|k| f64::from(k) * 1e-3).collect();
        tail.push(1e6);
        assert_eq!(bins(&tail).2, MAX_BINS);
        let (start, width, count) = bins(&[3.0, 3.0]);
        assert!((start - 2.85).abs() < 1e-12 && (width - 0.3).abs() < 1e-12 && count == 1);
        // Every variant is counted in the same bins; its shares add up to its valued runs.
        let fig = dispersion();
        let d = DistributionDrawing::new("d", &fig).expect("layout");
        let edges: Vec<Vec<f64>> = d
            .histograms
            .iter()
            .map(|h| h.iter().map(|p| p.0).collect())
            .collect();
        assert_eq!(edges[0], edges[1]);
        for (h, (n, beyond)) in d.histograms.iter().zip([(200, 0), (197, 3)]) {
            let total: f64 = h.iter().skip(1).step_by(2).map(|p| p.1).sum();
            assert!(
                (total - n as f64 / (n + beyond) as f64).abs() < 1e-12,
                "{total}"
            );
        }
        // The ECDF ends below 1 by the share without a value.
        let end = |i: usize| d.ecdfs[i].last().map(|p| p.1);
        assert_eq!((end(0), end(1)), (Some(1.0), Some(197.0 / 200.0)));
    }
}
