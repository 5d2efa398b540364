//! The reproduction's figures, as SVG and PNG, drawn with plotters and an embedded DejaVu Sans
//! (no system font or package needed): payload estimate (paper Fig. 3), network estimate vs
//! true uncertainty (Fig. 5), joint tracking (Figs. 4, 6, 8, …) and link deflection or
//! first-mode coordinates (Figs. 7, 9, 10, …), the runs the paper compares overlaid.
//!
//! Runs that coincide at a figure's scale are told apart two ways: a row of panels below
//! shows what separates them (the tracking error, f − f̂, each run minus a reference run),
//! and a run hidden under a later-drawn one is drawn wider, so it shows as a border. One
//! legend per figure, above the panels, never over a curve. Tick labels are ours (steps of
//! 1, 2 or 5 × 10ᵏ, no "-0", a common power of ten on the axis label), with room for the
//! last one. The PNG goes through [`raster::Raster`], which draws text and wide lines
//! properly where plotters' bitmap backend does not.

pub mod campaign;
mod raster;

use flexarm::sim::output::{write_atomic, Trajectory};
use image::ImageEncoder as _;
use plotters::coord::cartesian::Cartesian2d;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::borrow::Cow;
use std::collections::BTreeMap;
use std::path::Path;

const FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
/// Figure width (px).
const WIDTH: u32 = 900;
/// Height of one row of panels (px); a figure has at least two rows' height.
const ROW_HEIGHT: u32 = 280;
/// Caption height (px) above the legend.
const CAPTION_HEIGHT: u32 = 40;
/// Font sizes (plotters' size; the em is size/1.24 px).
const CAPTION_SIZE: f64 = 22.0;
const TITLE_SIZE: f64 = 17.0;
const LABEL_SIZE: f64 = 14.0;
const LEGEND_SIZE: f64 = 14.0;
/// Legend row height (px).
const LEGEND_ROW: u32 = 20;
/// Stroke width of a curve (px).
const STROKE: u32 = 2;
/// Marker radius at a campaign's grid points (px).
const MARKER: u32 = 3;
/// Opacity of a campaign's p5–p95 band.
const BAND_ALPHA: f64 = 0.18;
/// A curve within this many pixels of a later-drawn one everywhere is hidden by it.
const COVERED_PX: f64 = 1.5;
/// Seconds after which the tracking error's panels fit their y range (the start-up
/// transient leaves the panel): the claims' "after 2 s".
const ERROR_FIT_FROM: f64 = 2.0;
/// Likewise for the network's error f − f̂: claim 4's "small after about 2.5 s".
const NETWORK_FIT_FROM: f64 = 2.5;
const COLOURS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(80, 80, 80),
];
/// Run colours of a profile with payload events (up to five runs; further runs repeat them).
const RUN_COLOURS: [RGBColor; 5] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
];
/// Seconds shown before and after an event in the figures around it.
const EVENT_WINDOW: (f64, f64) = (0.5, 2.5);

/// Columns of one trajectory, by name, as the figures read them.
pub struct Columns {
    columns: BTreeMap<String, Vec<f64>>,
}

impl From<&Trajectory> for Columns {
    fn from(tr: &Trajectory) -> Self {
        let columns = tr
            .columns()
            .iter()
            .map(|name| {
                let values = tr.column(name).map(Iterator::collect).unwrap_or_default();
                (name.clone(), values)
            })
            .collect();
        Columns { columns }
    }
}

impl Columns {
    fn get(&self, name: &str) -> &[f64] {
        self.columns.get(name).map_or(&[], |v| v.as_slice())
    }

    fn has(&self, name: &str) -> bool {
        self.columns.contains_key(name)
    }

    /// Joints: how many `theta{j}_d` (closed loop) or `tau{j}` columns there are.
    fn joints(&self) -> usize {
        let count = |p: &str, s: &str| {
            (1..)
                .take_while(|j| self.has(&format!("{p}{j}{s}")))
                .count()
        };
        count("theta", "_d").max(count("tau", ""))
    }
}

/// What the modes figure plots per flexible link.
#[derive(Debug, PartialEq)]
enum Bending {
    /// `w{l}`: the link's signed transverse deflection of largest magnitude (m).
    Deflection(Vec<(usize, String)>),
    /// `q{l}1`: the first modal coordinate, where the trajectory has no deflection columns.
    Modal(Vec<(usize, String)>),
}

/// The deflection columns `w{l}` of every flexible link when the trajectory has them, else
/// the first modal coordinates `q{l}1`.
fn bending(c: &Columns) -> Bending {
    let links = c.joints().max(1);
    let per_link = |name: &dyn Fn(usize) -> String| -> Vec<(usize, String)> {
        (1..=links)
            .map(|l| (l, name(l)))
            .filter(|(_, n)| c.has(n))
            .collect()
    };
    let w = per_link(&|l| format!("w{l}"));
    if w.is_empty() {
        Bending::Modal(per_link(&|l| format!("q{l}1")))
    } else {
        Bending::Deflection(w)
    }
}

/// A figure that could not be drawn or written.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {message}")]
pub struct PlotError {
    /// The figure's file.
    pub path: String,
    /// What failed.
    pub message: String,
}

/// One curve of a panel: its legend entry (shared by every panel of the figure that has it)
/// and values against t.
struct Line<'a> {
    label: String,
    t: Cow<'a, [f64]>,
    y: Cow<'a, [f64]>,
    colour: RGBColor,
    dashed: bool,
}

impl<'a> Line<'a> {
    fn new(label: impl Into<String>, t: &'a [f64], y: &'a [f64], colour: RGBColor) -> Self {
        Line {
            label: label.into(),
            t: Cow::Borrowed(t),
            y: Cow::Borrowed(y),
            colour,
            dashed: false,
        }
    }

    fn dashed(mut self) -> Self {
        self.dashed = true;
        self
    }
}

/// A panel: title, y-axis label, curves, the time window shown (None: the whole run) and the
/// time from which the y range is fitted (None: all shown points; curves leaving the range
/// are clipped at the panel's edge).
struct Panel<'a> {
    title: String,
    y_label: String,
    x_label: &'static str,
    lines: Vec<Line<'a>>,
    window: Option<(f64, f64)>,
    fit_from: Option<f64>,
}

impl<'a> Panel<'a> {
    fn new(title: impl Into<String>, y_label: impl Into<String>, lines: Vec<Line<'a>>) -> Self {
        Panel {
            title: title.into(),
            y_label: y_label.into(),
            x_label: "t (s)",
            lines,
            window: None,
            fit_from: None,
        }
    }
}

/// A figure: file name, caption, panels row by row in `columns` columns.
struct Figure<'a> {
    name: String,
    caption: String,
    columns: usize,
    panels: Vec<Panel<'a>>,
}

/// Tick positions and their labels on one axis.
#[derive(Debug)]
struct Ticks {
    values: Vec<f64>,
    labels: Vec<String>,
    /// Labels are the values / 10^exponent (0: plain).
    exponent: i32,
}

/// A tick value printed with `decimals` decimals; never "-0".
fn tick_label(value: f64, decimals: usize) -> String {
    let s = format!("{value:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

/// Ticks from `lo` to `hi` (both inside the axis): the smallest step of 1, 2 or 5 × 10ᵏ that
/// gives at most `max_count` of them, at its multiples (0 exactly where the range holds it).
/// Labels carry the step's decimals; below 10⁻³ or from 10⁵ on they are scaled by a common
/// power of ten, named on the axis label.
fn ticks(lo: f64, hi: f64, max_count: usize) -> Ticks {
    let (lo, hi) = if hi > lo {
        (lo, hi)
    } else {
        (lo - 0.5, lo + 0.5)
    };
    let max_count = max_count.max(2);
    let raw = (hi - lo) / (max_count - 1) as f64;
    if !(raw.is_finite() && raw > 0.0) {
        return Ticks {
            values: vec![],
            labels: vec![],
            exponent: 0,
        };
    }
    let mut e = raw.log10().floor() as i32 - 1;
    // Multiples i·m·10^e, exact where the decimal is: divide by a power of ten, not multiply.
    let at = |i: i64, m: i64, e: i32| {
        let n = i as f64 * m as f64;
        if e >= 0 {
            n * 10f64.powi(e)
        } else {
            n / 10f64.powi(-e)
        }
    };
    let (first, last, m) = loop {
        let found = [1i64, 2, 5].into_iter().find_map(|m| {
            let step = at(1, m, e);
            let first = (lo / step - 1e-9).ceil() as i64;
            let last = (hi / step + 1e-9).floor() as i64;
            (last - first < max_count as i64).then_some((first, last, m))
        });
        if let Some(f) = found {
            break f;
        }
        e += 1;
    };
    let values: Vec<f64> = (first..=last).map(|i| at(i, m, e)).collect();
    let magnitude = values.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let exponent = if magnitude >= 1e5 || (magnitude > 0.0 && magnitude < 1e-3) {
        magnitude.log10().floor() as i32
    } else {
        0
    };
    let decimals = (exponent - e).max(0) as usize;
    let scale = 10f64.powi(exponent);
    let labels = values
        .iter()
        .map(|v| tick_label(v / scale, decimals))
        .collect();
    Ticks {
        values,
        labels,
        exponent,
    }
}

impl Ticks {
    /// The label of the tick at `value`.
    fn label(&self, value: f64) -> String {
        let i = self
            .values
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - value).abs().total_cmp(&(b.1 - value).abs()))
            .map_or(0, |(i, _)| i);
        self.labels.get(i).cloned().unwrap_or_default()
    }

    /// The axis label with the labels' power of ten.
    fn axis_label(&self, label: &str) -> String {
        if self.exponent == 0 {
            label.to_string()
        } else {
            format!("{label}, ×1e{}", self.exponent)
        }
    }
}

/// A linear axis whose mesh lines and labels are exactly its [`Ticks`].
struct Axis {
    linear: RangedCoordf64,
    ticks: Vec<f64>,
}

impl Axis {
    fn new(range: std::ops::Range<f64>, ticks: &Ticks) -> Self {
        Axis {
            linear: range.into(),
            ticks: ticks.values.clone(),
        }
    }
}

impl Ranged for Axis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }

    /// The ticks as bold lines with labels; no light lines.
    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.linear.range()
    }
}

/// Width of `text` at font size `size` as drawn (px).
fn text_width(text: &str, size: f64) -> f64 {
    static FONT_REF: std::sync::OnceLock<ab_glyph::FontRef<'static>> = std::sync::OnceLock::new();
    raster::text_width(FONT_REF.get_or_init(raster::font), size, text)
}

/// Right margin of a panel (px): the last x tick label is centred on the axis' end, so half
/// of it lies right of the plotting area. SVG viewers may substitute a wider sans-serif:
/// a fifth more room.
fn right_margin(ticks: &Ticks) -> u32 {
    let last = ticks
        .labels
        .last()
        .map_or(0.0, |l| text_width(l, LABEL_SIZE));
    (0.6 * last).ceil() as u32 + 6
}

/// Width of the y-label area (px): the widest y tick label, the tick, the rotated axis label.
fn y_label_area(ticks: &Ticks) -> u32 {
    let widest = ticks
        .labels
        .iter()
        .map(|l| text_width(l, LABEL_SIZE))
        .fold(0.0, f64::max);
    (1.2 * widest).ceil() as u32 + 34
}

/// The pieces of a curve inside `[x0, x1] × [y0, y1]`, cut where it crosses the edge
/// (Liang–Barsky per segment): nothing is drawn outside its panel.
fn clip(points: &[(f64, f64)], (x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: (f64, f64)| p.0 >= x0 && p.0 <= x1 && p.1 >= y0 && p.1 <= y1;
    let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    if let Some(&p) = points.first() {
        if inside(p) {
            current.push(p);
        }
    }
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut s0, mut s1) = (0.0f64, 1.0f64);
        let mut visible = true;
        for (p, q) in [
            (-dx, a.0 - x0),
            (dx, x1 - a.0),
            (-dy, a.1 - y0),
            (dy, y1 - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    visible = false;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    s0 = s0.max(r);
                } else {
                    s1 = s1.min(r);
                }
            }
        }
        if !visible || s0 > s1 {
            if !current.is_empty() {
                pieces.push(std::mem::take(&mut current));
            }
            continue;
        }
        let at = |s: f64| (a.0 + s * dx, a.1 + s * dy);
        if s0 > 0.0 || current.is_empty() {
            if !current.is_empty() {
                pieces.push(std::mem::take(&mut current));
            }
            current.push(at(s0));
        }
        current.push(if s1 < 1.0 { at(s1) } else { b });
        if s1 < 1.0 {
            pieces.push(std::mem::take(&mut current));
        }
    }
    if current.len() > 1 {
        pieces.push(current);
    }
    pieces.retain(|p| p.len() > 1);
    pieces
}

/// Stroke widths of a panel's curves (points as shown, y in px per unit): a solid curve that
/// a later solid one covers (within [`COVERED_PX`] at nine in ten of their instants) is drawn
/// 2 px wider per curve covering it, so every run shows where they coincide; a dashed
/// reference (drawn on top) that covers a solid curve is drawn 1 px wide so the curve shows
/// through.
fn stroke_widths(curves: &[(&[(f64, f64)], bool)], px_per_unit: f64) -> Vec<u32> {
    let covers = |a: &[(f64, f64)], b: &[(f64, f64)]| {
        if a.len() != b.len() || a.is_empty() || a.iter().zip(b).any(|(p, q)| p.0 != q.0) {
            return false;
        }
        let close = a
            .iter()
            .zip(b)
            .filter(|(p, q)| ((p.1 - q.1) * px_per_unit).abs() <= COVERED_PX)
            .count();
        10 * close >= 9 * a.len()
    };
    (0..curves.len())
        .map(|i| {
            let (a, dashed) = curves[i];
            if dashed {
                let over_a_curve = curves.iter().any(|(b, d)| !d && covers(a, b));
                return if over_a_curve { 1 } else { STROKE };
            }
            let hidden = curves[i + 1..]
                .iter()
                .filter(|(b, d)| !d && covers(a, b))
                .count() as u32;
            STROKE + 2 * hidden
        })
        .collect()
}

/// `a − b` at the instants both have (runs of a profile share their output instants).
fn difference(a: (&[f64], &[f64]), b: (&[f64], &[f64])) -> (Vec<f64>, Vec<f64>) {
    let (mut i, mut j) = (0, 0);
    let (mut t, mut d) = (Vec::new(), Vec::new());
    while i < a.0.len().min(a.1.len()) && j < b.0.len().min(b.1.len()) {
        match a.0[i].total_cmp(&b.0[j]) {
            std::cmp::Ordering::Less => i += 1,
            std::cmp::Ordering::Greater => j += 1,
            std::cmp::Ordering::Equal => {
                t.push(a.0[i]);
                d.push(a.1[i] - b.1[j]);
                i += 1;
                j += 1;
            }
        }
    }
    (t, d)
}

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The embedded font always parses; plotters reports failure as `()` only.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// How a legend entry's 24 px swatch shows its curve.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Swatch {
    Line,
    Dashed,
    /// A line with a marker over a translucent band (a campaign's median and p5–p95).
    Band,
}

/// A legend entry: label, colour, swatch.
type LegendEntry = (String, RGBColor, Swatch);

/// The legend: each distinct entry of the figure once.
fn legend_entries(figure: &Figure) -> Vec<LegendEntry> {
    let mut entries: Vec<LegendEntry> = Vec::new();
    for line in figure.panels.iter().flat_map(|p| &p.lines) {
        if !entries.iter().any(|e| e.0 == line.label) {
            let swatch = if line.dashed {
                Swatch::Dashed
            } else {
                Swatch::Line
            };
            entries.push((line.label.clone(), line.colour, swatch));
        }
    }
    entries
}

/// Legend rows within `width` px: each entry a 24 px swatch, a gap and its label.
fn legend_rows(entries: &[LegendEntry], width: u32) -> Vec<Vec<usize>> {
    let mut rows: Vec<Vec<usize>> = vec![Vec::new()];
    let mut used = 0.0;
    for (i, (label, _, _)) in entries.iter().enumerate() {
        let w = legend_entry_width(label);
        if used + w > f64::from(width) - 24.0 && !rows[rows.len() - 1].is_empty() {
            rows.push(Vec::new());
            used = 0.0;
        }
        used += w;
        if let Some(row) = rows.last_mut() {
            row.push(i);
        }
    }
    rows
}

fn legend_entry_width(label: &str) -> f64 {
    24.0 + 6.0 + 1.2 * text_width(label, LEGEND_SIZE) + 22.0
}

/// Height of a figure (px): caption, `legend_rows` rows of legend, `body` px of panels.
fn frame_height(legend_rows: usize, body: u32) -> u32 {
    CAPTION_HEIGHT + LEGEND_ROW * legend_rows as u32 + 8 + body
}

/// Figure height (px): caption, legend, and at least two rows of panels.
fn height(figure: &Figure, legend_rows: usize) -> u32 {
    let rows = figure.panels.len().div_ceil(figure.columns.max(1)) as u32;
    frame_height(legend_rows, ROW_HEIGHT * rows.max(2))
}

/// Fills the figure white, draws the caption and below it the legend, and returns the area
/// left for the panels.
fn frame<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    caption: &str,
    entries: &[LegendEntry],
) -> Result<DrawingArea<DB, Shift>, DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let root = root.titled(caption, ("sans-serif", CAPTION_SIZE))?;
    let rows = legend_rows(entries, WIDTH);
    let (legend, body) = root.split_vertically(LEGEND_ROW * rows.len() as u32 + 8);
    let font = TextStyle::from(("sans-serif", LEGEND_SIZE).into_font())
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (r, row) in rows.iter().enumerate() {
        let row_width: f64 = row.iter().map(|&i| legend_entry_width(&entries[i].0)).sum();
        let mut x = ((f64::from(WIDTH) - row_width) / 2.0).max(8.0) as i32;
        let y = (LEGEND_ROW * r as u32 + LEGEND_ROW / 2) as i32;
        for &i in row {
            let (label, colour, swatch) = &entries[i];
            let style = colour.stroke_width(STROKE);
            match swatch {
                Swatch::Dashed => {
                    for (a, b) in [(0, 9), (15, 24)] {
                        legend.draw(&PathElement::new(vec![(x + a, y), (x + b, y)], style))?;
                    }
                }
                Swatch::Line => {
                    legend.draw(&PathElement::new(vec![(x, y), (x + 24, y)], style))?;
                }
                Swatch::Band => {
                    let band = colour.mix(BAND_ALPHA).filled();
                    legend.draw(&Rectangle::new([(x, y - 6), (x + 24, y + 6)], band))?;
                    legend.draw(&PathElement::new(vec![(x, y), (x + 24, y)], style))?;
                    legend.draw(&Circle::new((x + 12, y), MARKER, colour.filled()))?;
                }
            }
            legend.draw(&Text::new(label.clone(), (x + 30, y), font.clone()))?;
            x += legend_entry_width(label) as i32;
        }
    }
    Ok(body)
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, figure: &Figure) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let body = frame(root, &figure.caption, &legend_entries(figure)).map_err(err)?;
    let columns = figure.columns.max(1);
    let areas = body.split_evenly((figure.panels.len().div_ceil(columns), columns));
    let panel_width = WIDTH / columns as u32;
    for (area, panel) in areas.iter().zip(&figure.panels) {
        draw_panel(area, panel, panel_width).map_err(err)?;
    }
    root.present().map_err(err)
}

/// `lo..hi` with room around the curves: 8 % of the span each side; a flat range (a frozen
/// estimate, identical runs' difference) 5 % of its magnitude, or 1 around 0.
fn padded(lo: f64, hi: f64) -> (f64, f64) {
    let scale = hi.abs().max(lo.abs());
    let pad = if hi - lo > 1e-9 * scale {
        0.08 * (hi - lo)
    } else if scale > 0.0 {
        0.05 * scale
    } else {
        1.0
    };
    (lo - pad, hi + pad)
}

/// A panel's chart: both axes [`Axis`].
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<Axis, Axis>>;

/// A panel's chart on `area` with its title and mesh: each axis given as (ticks, range,
/// label), its mesh lines and labels exactly the ticks, its label with their power of ten.
fn panel_chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    title: &str,
    (x_ticks, x_range, x_label): (&Ticks, std::ops::Range<f64>, &str),
    (y_ticks, y_range, y_label): (&Ticks, std::ops::Range<f64>, &str),
) -> Result<Chart<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let x_format = |v: &f64| x_ticks.label(*v);
    let y_format = |v: &f64| y_ticks.label(*v);
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", TITLE_SIZE))
        .margin_top(4)
        .margin_bottom(6)
        .margin_left(8)
        .margin_right(right_margin(x_ticks))
        .x_label_area_size(40)
        .y_label_area_size(y_label_area(y_ticks))
        .build_cartesian_2d(Axis::new(x_range, x_ticks), Axis::new(y_range, y_ticks))?;
    chart
        .configure_mesh()
        .x_desc(x_ticks.axis_label(x_label))
        .y_desc(y_ticks.axis_label(y_label))
        .x_label_formatter(&x_format)
        .y_label_formatter(&y_format)
        .label_style(("sans-serif", LABEL_SIZE))
        .axis_desc_style(("sans-serif", LABEL_SIZE))
        .bold_line_style(RGBColor(200, 200, 200).stroke_width(1))
        .draw()?;
    Ok(chart)
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    width: u32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let t_end = panel
        .lines
        .iter()
        .map(|l| l.t.last().copied().unwrap_or(0.0))
        .fold(0.0, f64::max);
    let (t0, t1) = panel.window.unwrap_or((0.0, t_end));
    let t1 = t1.max(t0 + 1e-9);
    let shown: Vec<Vec<(f64, f64)>> = panel
        .lines
        .iter()
        .map(|l| {
            l.t.iter()
                .copied()
                .zip(l.y.iter().copied())
                .filter(|&(t, y)| y.is_finite() && t >= t0 && t <= t1)
                .collect()
        })
        .collect();
    let range = |from: f64| {
        shown
            .iter()
            .flatten()
            .filter(|p| p.0 >= from)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.1), hi.max(p.1))
            })
    };
    let (mut lo, mut hi) = range(panel.fit_from.unwrap_or(t0));
    if !lo.is_finite() {
        (lo, hi) = range(t0);
    }
    if !lo.is_finite() {
        (lo, hi) = (-1.0, 1.0);
    }
    let (y0, y1) = padded(lo, hi);
    let x_ticks = ticks(t0, t1, (width / 64) as usize);
    let y_ticks = ticks(y0, y1, 7);
    let mut chart = panel_chart(
        area,
        &panel.title,
        (&x_ticks, t0..t1, panel.x_label),
        (&y_ticks, y0..y1, &panel.y_label),
    )?;
    // Pixels per unit of y, for which curves hide which.
    let (_, plot_height) = chart.plotting_area().dim_in_pixel();
    let px_per_unit = f64::from(plot_height) / (y1 - y0);
    let clamped: Vec<Vec<(f64, f64)>> = shown
        .iter()
        .map(|s| s.iter().map(|&(t, y)| (t, y.clamp(y0, y1))).collect())
        .collect();
    let curves: Vec<(&[(f64, f64)], bool)> = clamped
        .iter()
        .zip(&panel.lines)
        .map(|(c, l)| (c.as_slice(), l.dashed))
        .collect();
    let widths = stroke_widths(&curves, px_per_unit);
    // Solid curves first, dashed references on top (the desired path, the truth).
    let order = (0..panel.lines.len())
        .filter(|&i| !panel.lines[i].dashed)
        .chain((0..panel.lines.len()).filter(|&i| panel.lines[i].dashed));
    for i in order {
        let line = &panel.lines[i];
        let style = ShapeStyle::from(&line.colour).stroke_width(widths[i]);
        for piece in clip(&shown[i], (t0, t1), (y0, y1)) {
            if line.dashed {
                chart.draw_series(DashedLineSeries::new(piece, 6, 4, style))?;
            } else {
                chart.draw_series(LineSeries::new(piece, style))?;
            }
        }
    }
    Ok(())
}

/// What [`save`] writes: a figure's file stem, its size, and its drawing on either backend.
trait Drawing {
    fn stem(&self) -> &str;
    fn size(&self) -> (u32, u32);
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static;
}

impl Drawing for Figure<'_> {
    fn stem(&self) -> &str {
        &self.name
    }

    fn size(&self) -> (u32, u32) {
        let rows = legend_rows(&legend_entries(self), WIDTH).len();
        (WIDTH, height(self, rows))
    }

    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>
    where
        DB::ErrorType: 'static,
    {
        draw(root, self)
    }
}

/// `dir` and its parents, created if missing.
fn create_dir(dir: &Path) -> Result<(), PlotError> {
    std::fs::create_dir_all(dir).map_err(|e| PlotError {
        path: dir.display().to_string(),
        message: e.to_string(),
    })
}

/// Draws the figure as SVG and PNG into `dir`, each file written atomically.
fn save(dir: &Path, figure: &impl Drawing) -> Result<(), PlotError> {
    register_font();
    let svg_path = dir.join(format!("{}.svg", figure.stem()));
    let png_path = dir.join(format!("{}.png", figure.stem()));
    let failed = |path: &Path| {
        let path = path.display().to_string();
        move |message: String| PlotError { path, message }
    };
    let size = figure.size();
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        figure.draw_on(&area).map_err(failed(&svg_path))?;
    }
    let mut pixels = vec![0u8; (size.0 * size.1 * 3) as usize];
    {
        let area = raster::Raster::with_buffer(&mut pixels, size).into_drawing_area();
        figure.draw_on(&area).map_err(failed(&png_path))?;
    }
    let mut png = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(&pixels, size.0, size.1, image::ColorType::Rgb8)
        .map_err(|e| failed(&png_path)(e.to_string()))?;
    let written = |path: &Path, r: Result<(), flexarm::sim::engine::SimError>| {
        r.map_err(|e| failed(path)(e.to_string()))
    };
    written(&svg_path, write_atomic(&svg_path, svg.as_bytes()))?;
    written(&png_path, write_atomic(&png_path, &png))
}

/// Draws every figure of one profile into `dir` from its runs' trajectories (run name →
/// trajectory) and true payloads; a profile with payload events (`events`: their times) gets
/// the figures around them instead of the paper's.
pub fn profile_figures(
    dir: &Path,
    profile: &str,
    runs: &BTreeMap<String, (Columns, f64)>,
    events: Option<&[f64]>,
) -> Result<Vec<String>, PlotError> {
    create_dir(dir)?;
    let figures = match events {
        Some(events) => event_figures(profile, runs, events),
        None => paper_figures(profile, runs),
    };
    let mut written = Vec::new();
    for figure in &figures {
        save(dir, figure)?;
        written.push(figure.name.clone());
    }
    Ok(written)
}

/// Runs overlaid as the paper compares them: (file tag, caption, runs, the first the
/// reference of the difference panels).
const GROUPS: [(&str, &str, &[&str]); 4] = [
    (
        "dm0.5",
        "ΔM = 0.5: W-ANN vs ANN",
        &["w-ann-dm0.5", "ann-dm0.5"],
    ),
    (
        "dm5",
        "ΔM = 5: W-ANN vs ANN vs computed torque",
        &["w-ann-dm5", "ann-dm5", "ct-baseline-dm5"],
    ),
    (
        "lqr-off-dm0.5",
        "ΔM = 0.5: LQR on vs off",
        &["w-ann-dm0.5", "lqr-off-dm0.5"],
    ),
    (
        "lqr-off-dm5",
        "ΔM = 5: LQR on vs off",
        &["w-ann-dm5", "lqr-off-dm5"],
    ),
];

/// The paper's figures of one profile.
fn paper_figures<'a>(profile: &str, runs: &'a BTreeMap<String, (Columns, f64)>) -> Vec<Figure<'a>> {
    let mut figures = Vec::new();
    let run = |name: &str| runs.get(name);
    // Fig. 3: payload estimate, each run against its own truth.
    let mut lines = Vec::new();
    for (i, name) in ["w-ann-dm5", "w-ann-dm0.5"].iter().enumerate() {
        if let Some((tr, m)) = run(name) {
            lines.push(Line::new(
                format!("m̂, {name}"),
                tr.get("t"),
                tr.get("m_hat"),
                COLOURS[i],
            ));
            let t = tr.get("t");
            lines.push(Line {
                label: format!("true m = {m} kg ({name})"),
                t: Cow::Borrowed(t),
                y: Cow::Owned(vec![*m; t.len()]),
                colour: COLOURS[i],
                dashed: true,
            });
        }
    }
    if !lines.is_empty() {
        figures.push(Figure {
            name: "payload-estimate".into(),
            caption: format!("{profile}: payload estimate (paper Fig. 3)"),
            columns: 1,
            panels: vec![Panel::new("W-ANN", "mass (kg)", lines)],
        });
    }
    // Fig. 5: network estimate against the true lumped uncertainty, and their difference.
    if let Some((tr, _)) = run("w-ann-dm5") {
        let joints = tr.joints();
        let mut panels: Vec<Panel> = (1..=joints)
            .map(|j| {
                Panel::new(
                    format!("joint {j}: f{j} and f̂{j}"),
                    "N·m",
                    vec![
                        Line::new(
                            "f (true, eq. 30)",
                            tr.get("t"),
                            tr.get(&format!("f{j}")),
                            COLOURS[3],
                        ),
                        Line::new(
                            "f̂ (network)",
                            tr.get("t"),
                            tr.get(&format!("f_hat{j}")),
                            COLOURS[1],
                        ),
                    ],
                )
            })
            .collect();
        let fits = tr.get("t").last().is_some_and(|&t| t > NETWORK_FIT_FROM);
        for j in 1..=joints {
            let (t, d) = difference(
                (tr.get("t"), tr.get(&format!("f{j}"))),
                (tr.get("t"), tr.get(&format!("f_hat{j}"))),
            );
            let mut panel = Panel::new(
                if fits {
                    format!("joint {j}: error f{j} − f̂{j}, y range of t ≥ {NETWORK_FIT_FROM} s")
                } else {
                    format!("joint {j}: error f{j} − f̂{j}")
                },
                "N·m",
                vec![Line {
                    label: "f − f̂".into(),
                    t: Cow::Owned(t),
                    y: Cow::Owned(d),
                    colour: COLOURS[0],
                    dashed: false,
                }],
            );
            panel.fit_from = fits.then_some(NETWORK_FIT_FROM);
            panels.push(panel);
        }
        figures.push(Figure {
            name: "network-estimate".into(),
            caption: format!(
                "{profile}: network estimate vs true uncertainty, W-ANN, ΔM = 5 (paper Fig. 5)"
            ),
            columns: joints.max(1),
            panels,
        });
    }
    for (tag, caption, names) in GROUPS {
        let present: Vec<(&str, &Columns)> = names
            .iter()
            .filter_map(|n| run(n).map(|(t, _)| (*n, t)))
            .collect();
        if present.is_empty() {
            continue;
        }
        figures.push(tracking_figure(profile, tag, caption, &present));
        figures.push(modes_figure(profile, tag, caption, &present));
    }
    figures
}

/// Joint angles against the desired path (the runs coincide at that scale) and, below, each
/// run's tracking error with its y range fitted after the start-up.
fn tracking_figure<'a>(
    profile: &str,
    tag: &str,
    caption: &str,
    present: &[(&str, &'a Columns)],
) -> Figure<'a> {
    let first = present[0].1;
    let joints = first.joints();
    let mut panels = Vec::new();
    for j in 1..=joints {
        let mut lines: Vec<Line> = present
            .iter()
            .enumerate()
            .map(|(i, (n, tr))| {
                Line::new(*n, tr.get("t"), tr.get(&format!("theta{j}")), COLOURS[i])
            })
            .collect();
        lines.push(
            Line::new(
                "θd (desired path)",
                first.get("t"),
                first.get(&format!("theta{j}_d")),
                COLOURS[3],
            )
            .dashed(),
        );
        panels.push(Panel::new(
            format!("joint {j}: θ{j} against θ{j}d"),
            "angle (rad)",
            lines,
        ));
    }
    let fits = first.get("t").last().is_some_and(|&t| t > ERROR_FIT_FROM);
    for j in 1..=joints {
        let lines = present
            .iter()
            .enumerate()
            .map(|(i, (n, tr))| Line::new(*n, tr.get("t"), tr.get(&format!("e{j}")), COLOURS[i]))
            .collect();
        let mut panel = Panel::new(
            if fits {
                format!("joint {j}: error e{j} = θ{j} − θ{j}d, y range of t ≥ {ERROR_FIT_FROM} s")
            } else {
                format!("joint {j}: error e{j} = θ{j} − θ{j}d")
            },
            "error (rad)",
            lines,
        );
        panel.fit_from = fits.then_some(ERROR_FIT_FROM);
        panels.push(panel);
    }
    Figure {
        name: format!("tracking-{tag}"),
        caption: format!("{profile}: joint tracking, {caption}"),
        columns: joints.max(1),
        panels,
    }
}

/// Each flexible link's deflection `w{l}` in metres (or, without those columns, its first
/// modal coordinate) and, below, each run minus the first (the reference).
fn modes_figure<'a>(
    profile: &str,
    tag: &str,
    caption: &str,
    present: &[(&str, &'a Columns)],
) -> Figure<'a> {
    let (links, deflection) = match bending(present[0].1) {
        Bending::Deflection(l) => (l, true),
        Bending::Modal(l) => (l, false),
    };
    let mut panels = Vec::new();
    for (l, column) in &links {
        let lines = present
            .iter()
            .enumerate()
            .map(|(i, (n, tr))| Line::new(*n, tr.get("t"), tr.get(column), COLOURS[i]))
            .collect();
        panels.push(if deflection {
            Panel::new(
                format!("link {l}: deflection {column}"),
                format!("{column} (m)"),
                lines,
            )
        } else {
            Panel::new(
                format!("link {l}: first modal coordinate {column}"),
                format!("{column} (m, modal)"),
                lines,
            )
        });
    }
    let (reference, base) = present[0];
    if present.len() > 1 {
        for (l, column) in &links {
            let lines = present
                .iter()
                .enumerate()
                .skip(1)
                .map(|(i, (n, tr))| {
                    let (t, d) = difference(
                        (tr.get("t"), tr.get(column)),
                        (base.get("t"), base.get(column)),
                    );
                    Line {
                        label: (*n).to_string(),
                        t: Cow::Owned(t),
                        y: Cow::Owned(d),
                        colour: COLOURS[i],
                        dashed: false,
                    }
                })
                .collect();
            let unit = if deflection { " (m)" } else { " (m, modal)" };
            panels.push(Panel::new(
                format!("link {l}: {column} − {column} of {reference}"),
                format!("Δ{column}{unit}"),
                lines,
            ));
        }
    }
    Figure {
        name: format!("modes-{tag}"),
        caption: if deflection {
            format!("{profile}: link deflection, {caption}")
        } else {
            format!("{profile}: first-mode coordinates (not deflections), {caption}")
        },
        columns: links.len().max(1),
        panels,
    }
}

/// The figures of a profile with payload events: the estimate against the truth through the
/// events; the joint errors around each event; the torques around each event and, below,
/// each run's torque minus the reference run's (`w-ann` where there is one), every run
/// overlaid.
fn event_figures<'a>(
    profile: &str,
    runs: &'a BTreeMap<String, (Columns, f64)>,
    events: &[f64],
) -> Vec<Figure<'a>> {
    let colour = |i: usize| RUN_COLOURS[i % RUN_COLOURS.len()];
    let Some((first, _)) = runs.values().next() else {
        return Vec::new();
    };
    let mut lines: Vec<Line> = runs
        .iter()
        .enumerate()
        .map(|(i, (name, (tr, _)))| {
            Line::new(name.as_str(), tr.get("t"), tr.get("m_hat"), colour(i))
        })
        .collect();
    lines.push(Line::new("true payload", first.get("t"), first.get("payload"), BLACK).dashed());
    let mut figures = vec![Figure {
        name: "payload-estimate".into(),
        caption: format!("{profile}: payload estimate m̂ through the events"),
        columns: 1,
        panels: vec![Panel::new("estimate and truth", "mass (kg)", lines)],
    }];
    let joints = first.joints();
    // Around each event; the whole run when a shortened run holds none.
    let windows: Vec<Option<(f64, f64)>> = if events.is_empty() {
        vec![None]
    } else {
        events
            .iter()
            .map(|&te| Some(((te - EVENT_WINDOW.0).max(0.0), te + EVENT_WINDOW.1)))
            .collect()
    };
    let at = |window: Option<(f64, f64)>, j: usize| match window {
        Some((t0, _)) => format!("joint {j}, event at {} s", t0 + EVENT_WINDOW.0),
        None => format!("joint {j}"),
    };
    let overlaid = |prefix: &str, j: usize| -> Vec<Line<'a>> {
        runs.iter()
            .enumerate()
            .map(|(i, (run, (tr, _)))| {
                Line::new(
                    run.as_str(),
                    tr.get("t"),
                    tr.get(&format!("{prefix}{j}")),
                    colour(i),
                )
            })
            .collect()
    };
    let mut panels = Vec::new();
    for &window in &windows {
        for j in 1..=joints {
            let mut panel = Panel::new(
                format!("{}: e{j}", at(window, j)),
                "error (rad)",
                overlaid("e", j),
            );
            panel.window = window;
            panels.push(panel);
        }
    }
    figures.push(Figure {
        name: "tracking-error".into(),
        caption: format!("{profile}: joint tracking error around the payload events"),
        columns: joints.max(1),
        panels,
    });
    let reference = runs.keys().position(|r| r == "w-ann").unwrap_or(0);
    let Some((reference_name, (base, _))) = runs.iter().nth(reference) else {
        return figures;
    };
    let mut panels = Vec::new();
    for &window in &windows {
        for j in 1..=joints {
            let mut panel = Panel::new(
                format!("{}: τ{j}", at(window, j)),
                "torque (N·m)",
                overlaid("tau", j),
            );
            panel.window = window;
            panels.push(panel);
        }
        if runs.len() > 1 {
            for j in 1..=joints {
                let column = format!("tau{j}");
                let lines = runs
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| *i != reference)
                    .map(|(i, (run, (tr, _)))| {
                        let (t, d) = difference(
                            (tr.get("t"), tr.get(&column)),
                            (base.get("t"), base.get(&column)),
                        );
                        Line {
                            label: run.clone(),
                            t: Cow::Owned(t),
                            y: Cow::Owned(d),
                            colour: colour(i),
                            dashed: false,
                        }
                    })
                    .collect();
                let mut panel = Panel::new(
                    format!("{}: τ{j} − τ{j} of {reference_name}", at(window, j)),
                    "Δτ (N·m)",
                    lines,
                );
                panel.window = window;
                panels.push(panel);
            }
        }
    }
    figures.push(Figure {
        name: "torques".into(),
        caption: format!("{profile}: joint torques around the payload events"),
        columns: joints.max(1),
        panels,
    });
    figures
}

/// The stiffness study's figure (`claims-vs-stiffness`): each claim's metric at EI × 1, 10,
/// 100 against log₁₀ of the factor, from the runs' metrics (`study`: run name → metrics).
pub fn study_figure(
    dir: &Path,
    study: &BTreeMap<String, crate::metrics::RunMetrics>,
) -> Result<Vec<String>, PlotError> {
    let factors = crate::report::study_factors(study);
    let x: Vec<f64> = factors.iter().map(|f| f64::from(*f).log10()).collect();
    let series = |run: &str, f: &dyn Fn(&crate::metrics::RunMetrics) -> f64| -> Vec<f64> {
        factors
            .iter()
            .map(|k| study.get(&format!("ei{k}-{run}")).map_or(f64::NAN, f))
            .collect()
    };
    let duration = 10.0;
    let settle = |m: &crate::metrics::RunMetrics| m.worst_track_settle().min(duration);
    let log_mode = |m: &crate::metrics::RunMetrics| {
        m.rms_mode1_after_2s.last().map_or(f64::NAN, |q| q.log10())
    };
    let log_ratio = |m: &crate::metrics::RunMetrics| {
        m.vibration.as_ref().map_or(f64::NAN, |v| {
            v.peak_deflection_ratio
                .iter()
                .copied()
                .fold(0.0, f64::max)
                .log10()
        })
    };
    let network = |m: &crate::metrics::RunMetrics| m.network_error_rms[1];
    let data: Vec<(String, Vec<f64>)> = vec![
        ("settle, W-ANN dm5".into(), series("w-ann-dm5", &settle)),
        ("settle, ANN dm5".into(), series("ann-dm5", &settle)),
        ("settle, W-ANN dm0.5".into(), series("w-ann-dm0.5", &settle)),
        ("settle, ANN dm0.5".into(), series("ann-dm0.5", &settle)),
        ("mode, W-ANN dm5".into(), series("w-ann-dm5", &log_mode)),
        ("mode, ANN dm5".into(), series("ann-dm5", &log_mode)),
        ("mode, LQR off dm5".into(), series("lqr-off-dm5", &log_mode)),
        ("ratio, W-ANN dm5".into(), series("w-ann-dm5", &log_ratio)),
        ("ratio, ANN dm5".into(), series("ann-dm5", &log_ratio)),
        (
            "ratio, LQR off dm5".into(),
            series("lqr-off-dm5", &log_ratio),
        ),
        ("net, W-ANN dm5".into(), series("w-ann-dm5", &network)),
        ("net, network off dm5".into(), series("w-dm5", &network)),
    ];
    let band = vec![2.0; x.len()];
    let limit = vec![flexarm::sim::vibration::VALIDITY_LIMIT.log10(); x.len()];
    let line = |i: usize, colour: RGBColor| Line {
        label: data[i]
            .0
            .split_once(", ")
            .map_or(data[i].0.clone(), |(_, r)| r.to_string()),
        t: Cow::Borrowed(&x[..]),
        y: Cow::Borrowed(&data[i].1[..]),
        colour,
        dashed: false,
    };
    let reference = |label: &str, y: &'_ [f64]| Line {
        label: label.into(),
        t: Cow::Owned(x.clone()),
        y: Cow::Owned(y.to_vec()),
        colour: RGBColor(90, 90, 90),
        dashed: true,
    };
    fn panel<'a>(title: &str, y_label: &str, lines: Vec<Line<'a>>) -> Panel<'a> {
        let mut p = Panel::new(title, y_label, lines);
        p.x_label = "log₁₀(EI / EI of the paper)";
        p
    }
    let figure = Figure {
        name: "claims-vs-stiffness".into(),
        caption: "stiffness study: the claims' metrics against EI (from-model design)".into(),
        columns: 2,
        panels: vec![
            panel(
                "claims 2, 3: tracking settles (0.01 rad; 10 = never)",
                "s",
                vec![
                    line(0, COLOURS[0]),
                    line(1, COLOURS[1]),
                    line(2, COLOURS[2]),
                    line(3, RUN_COLOURS[3]),
                    reference("claim 3's W-ANN: ~2 s", &band),
                ],
            ),
            panel(
                "claims 3, 5: link-2 first-mode RMS after 2 s",
                "log₁₀ m",
                vec![
                    line(4, COLOURS[0]),
                    line(5, COLOURS[1]),
                    line(6, RUN_COLOURS[4]),
                ],
            ),
            panel(
                "validity: worst link's peak |w|/l (limit 0.1)",
                "log₁₀ ratio",
                vec![
                    line(7, COLOURS[0]),
                    line(8, COLOURS[1]),
                    line(9, RUN_COLOURS[4]),
                    reference("validity limit", &limit),
                ],
            ),
            panel(
                "claim 4: RMS of f − f̂ after 2.5 s, ΔM = 5",
                "N·m",
                vec![line(10, COLOURS[0]), line(11, COLOURS[3])],
            ),
        ],
    };
    create_dir(dir)?;
    save(dir, &figure)?;
    Ok(vec![figure.name])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Ranges the figures meet: whole runs, event windows, errors, torques, flat curves.
    const RANGES: [(f64, f64); 12] = [
        (0.0, 10.0),
        (2.5, 5.5),
        (6.5, 9.5),
        (0.0, 0.4),
        (-1.08, 1.08),
        (-0.000_221, 0.000_061),
        (-4.2e-5, 7.1e-5),
        (-0.018, 0.016),
        (-201.3, 152.7),
        (0.95, 1.05),
        (-3.7e6, 2.2e5),
        (-1e-9, 1e-9),
    ];

    #[test]
    fn tick_labels_never_read_negative_zero() {
        assert_eq!(tick_label(-0.0, 1), "0.0");
        assert_eq!(tick_label(-1e-17, 2), "0.00");
        assert_eq!(tick_label(-0.04, 1), "0.0");
        assert_eq!(tick_label(-0.05, 1), "-0.1");
        assert_eq!(tick_label(-2.0, 0), "-2");
        for (lo, hi) in RANGES {
            for count in [3, 5, 7, 11, 14] {
                let t = ticks(lo, hi, count);
                for (label, value) in t.labels.iter().zip(&t.values) {
                    let shown: f64 = label.parse().expect("a number");
                    if label.starts_with('-') {
                        assert!(shown < 0.0, "{label} for {value} in {lo}..{hi}");
                    }
                    // The label is the value, at the axis' power of ten.
                    let scaled = value / 10f64.powi(t.exponent);
                    assert!(
                        (shown - scaled).abs() <= 1e-9 * scaled.abs().max(1.0),
                        "{label} for {value} (×1e{})",
                        t.exponent
                    );
                }
            }
        }
    }

    #[test]
    fn ticks_are_evenly_spaced_inside_the_axis() {
        for (lo, hi) in RANGES {
            for count in [3, 5, 7, 11, 14] {
                let t = ticks(lo, hi, count);
                assert!(
                    t.values.len() >= 2 && t.values.len() <= count,
                    "{lo}..{hi}, at most {count}: {:?}",
                    t.labels
                );
                assert!(t.values.iter().all(|v| *v >= lo && *v <= hi), "{t:?}");
                let steps: Vec<f64> = t.values.windows(2).map(|w| w[1] - w[0]).collect();
                assert!(
                    steps
                        .iter()
                        .all(|s| (s - steps[0]).abs() <= 1e-9 * steps[0]),
                    "{t:?}"
                );
                // Distinct labels: the decimals suffice for the step.
                let mut labels = t.labels.clone();
                labels.dedup();
                assert_eq!(labels.len(), t.labels.len(), "{:?}", t.labels);
                // A range across zero has a tick at 0, printed as such.
                if lo < 0.0 && hi > 0.0 && t.values.len() >= 3 {
                    assert!(t.values.contains(&0.0), "{lo}..{hi}: {:?}", t.labels);
                }
            }
        }
        let t = ticks(0.0, 10.0, 14);
        assert_eq!(
            t.labels,
            ["0", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10"]
        );
        let t = ticks(-0.000_221, 0.000_061, 7);
        assert_eq!(t.exponent, -4);
        assert_eq!(t.axis_label("error (rad)"), "error (rad), ×1e-4");
    }

    #[test]
    fn the_last_x_tick_label_fits_in_the_right_margin() {
        for (lo, hi) in [
            (0.0, 10.0),
            (2.5, 5.5),
            (6.5, 9.5),
            (0.0, 0.4),
            (0.0, 100.0),
        ] {
            for count in [7, 14] {
                let t = ticks(lo, hi, count);
                let last = t.labels.last().expect("a tick");
                assert_eq!(
                    t.values.last().copied(),
                    Some(hi),
                    "{lo}..{hi}: {:?}",
                    t.labels
                );
                // Half the label lies right of the axis' end; SVG viewers may draw it wider.
                let half = text_width(last, LABEL_SIZE) / 2.0;
                assert!(
                    f64::from(right_margin(&t)) >= 1.15 * half + 2.0,
                    "{last}: margin {} for half a label of {half:.1} px",
                    right_margin(&t)
                );
            }
        }
        let t = ticks(-0.000_221, 0.000_061, 7);
        let widest = t
            .labels
            .iter()
            .map(|l| text_width(l, LABEL_SIZE))
            .fold(0.0, f64::max);
        assert!(f64::from(y_label_area(&t)) >= widest + 20.0);
    }

    /// A two-run trajectory pair with the tracking and bending columns (`w` adds w1, w2).
    fn runs(w: bool) -> BTreeMap<String, (Columns, f64)> {
        let mut names: Vec<String> = [
            "t", "theta1", "theta2", "theta1_d", "theta2_d", "e1", "e2", "q11", "q21", "tau1",
            "tau2",
        ]
        .map(String::from)
        .to_vec();
        if w {
            names.extend(["w1".into(), "w2".into()]);
        }
        let run = |phase: f64| {
            let mut tr = Trajectory::with_columns(names.clone());
            for k in 0..=200 {
                let t = k as f64 * 0.05;
                let s = (t + phase).sin();
                let mut row = vec![t, s, 2.0 * s, s, 2.0 * s, 1e-3 * s, -1e-3 * s, 3.6 * s];
                row.extend([-3.6 * s, 10.0 * s, -10.0 * s]);
                if w {
                    row.extend([0.01 * s, 0.2 * s]);
                }
                tr.push(&row);
            }
            Columns::from(&tr)
        };
        BTreeMap::from([
            ("w-ann-dm5".to_string(), (run(0.0), 6.0)),
            ("ann-dm5".to_string(), (run(0.1), 6.0)),
        ])
    }

    /// The text of an SVG's text elements.
    pub(super) fn texts(svg: &str) -> Vec<String> {
        svg.split("<text")
            .skip(1)
            .filter_map(|t| t.split_once('>').map(|(_, r)| r))
            .filter_map(|r| r.split_once("</text>").map(|(x, _)| x.trim().to_string()))
            .collect()
    }

    #[test]
    fn the_modes_figure_plots_deflections_in_metres_when_the_trajectory_has_them() {
        let c = &runs(true)["w-ann-dm5"].0;
        assert_eq!(
            bending(c),
            Bending::Deflection(vec![(1, "w1".into()), (2, "w2".into())])
        );
        let c = &runs(false)["w-ann-dm5"].0;
        assert_eq!(
            bending(c),
            Bending::Modal(vec![(1, "q11".into()), (2, "q21".into())])
        );
        for w in [true, false] {
            let dir = tempfile::tempdir().expect("temp dir");
            let written = profile_figures(dir.path(), "test", &runs(w), None).expect("figures");
            assert!(written.contains(&"modes-dm5".to_string()), "{written:?}");
            let svg = std::fs::read_to_string(dir.path().join("modes-dm5.svg")).expect("svg");
            let t = texts(&svg);
            let has = |s: &str| t.iter().any(|x| x.contains(s));
            if w {
                assert!(
                    has("deflection w1") && has("w2 (m)") && has("Δw2 (m)"),
                    "{t:?}"
                );
                assert!(!has("q21") && !has("modal"), "{t:?}");
            } else {
                assert!(
                    has("modal coordinate q21") && has("not deflections"),
                    "{t:?}"
                );
                assert!(!has("deflection w"), "{t:?}");
            }
            // The difference row names its reference run.
            assert!(has("of w-ann-dm5"), "{t:?}");
            assert!(dir.path().join("modes-dm5.png").exists());
        }
    }

    #[test]
    fn figures_have_no_negative_zero_tick_and_one_legend_above_the_panels() {
        let dir = tempfile::tempdir().expect("temp dir");
        profile_figures(dir.path(), "test", &runs(true), None).expect("figures");
        for name in ["tracking-dm5", "modes-dm5"] {
            let svg = std::fs::read_to_string(dir.path().join(format!("{name}.svg"))).expect("svg");
            let t = texts(&svg);
            assert!(
                t.iter()
                    .all(|x| x.trim_start_matches('-').parse::<f64>().is_err()
                        || !x.starts_with('-')
                        || x.parse::<f64>().is_ok_and(|v| v < 0.0)),
                "{name}: {t:?}"
            );
            // Each run's name once, in the legend: panels carry no legend of their own.
            for run in ["w-ann-dm5", "ann-dm5"] {
                assert_eq!(t.iter().filter(|x| *x == run).count(), 1, "{name}: {t:?}");
            }
        }
    }

    #[test]
    fn nothing_is_drawn_at_the_right_edge() {
        let runs = runs(false);
        let tr = &runs["w-ann-dm5"].0;
        for columns in [1, 2] {
            let figure = Figure {
                name: "edge".into(),
                caption: "edge".into(),
                columns,
                panels: (0..columns)
                    .map(|_| {
                        Panel::new(
                            "p",
                            "y",
                            vec![Line::new("a", tr.get("t"), tr.get("q11"), COLOURS[0])],
                        )
                    })
                    .collect(),
            };
            let size = (WIDTH, height(&figure, 1));
            let mut pixels = vec![0u8; (size.0 * size.1 * 3) as usize];
            {
                register_font();
                let area = raster::Raster::with_buffer(&mut pixels, size).into_drawing_area();
                draw(&area, &figure).expect("draw");
            }
            // The last tick label "10" ends inside the figure, with white to its right.
            for y in 0..size.1 as usize {
                for x in size.0 as usize - 3..size.0 as usize {
                    let i = 3 * (y * size.0 as usize + x);
                    assert_eq!(&pixels[i..i + 3], &[255, 255, 255], "ink at ({x}, {y})");
                }
            }
        }
    }

    #[test]
    fn clipping_cuts_curves_at_the_panel_edge() {
        let x = (0.0, 10.0);
        let y = (-1.0, 1.0);
        // Up through the top edge and back down: two pieces, cut at y = 1.
        let pieces = clip(&[(0.0, 0.0), (1.0, 3.0), (2.0, 0.0), (3.0, 0.5)], x, y);
        assert_eq!(pieces.len(), 2, "{pieces:?}");
        let near = |p: (f64, f64), q: (f64, f64)| (p.0 - q.0).abs() + (p.1 - q.1).abs() < 1e-12;
        assert_eq!(pieces[0].len(), 2);
        assert!(near(pieces[0][1], (1.0 / 3.0, 1.0)), "{pieces:?}");
        assert!(near(pieces[1][0], (5.0 / 3.0, 1.0)), "{pieces:?}");
        assert_eq!(pieces[1].last(), Some(&(3.0, 0.5)));
        for p in pieces.iter().flatten() {
            assert!(
                p.0 >= x.0 && p.0 <= x.1 && p.1 >= y.0 && p.1 <= y.1,
                "{p:?}"
            );
        }
        // Entirely outside: nothing; entirely inside: unchanged.
        assert!(clip(&[(0.0, 2.0), (5.0, 3.0)], x, y).is_empty());
        let inside = vec![(0.0, 0.0), (1.0, 0.5), (2.0, -0.5)];
        assert_eq!(clip(&inside, x, y), vec![inside.clone()]);
        // Across the whole panel: one piece from edge to edge.
        assert_eq!(
            clip(&[(1.0, -5.0), (1.0, 5.0)], x, y),
            vec![vec![(1.0, -1.0), (1.0, 1.0)]]
        );
    }

    #[test]
    fn a_run_hidden_under_a_later_one_is_drawn_wider() {
        let a: Vec<(f64, f64)> = (0..100).map(|k| (k as f64, (k as f64).sin())).collect();
        let b: Vec<(f64, f64)> = a.iter().map(|&(t, y)| (t, y + 0.001)).collect();
        let c: Vec<(f64, f64)> = a.iter().map(|&(t, y)| (t, y + 0.5)).collect();
        // 100 px per unit: a and b are 0.1 px apart, c is 50 px away.
        let widths = stroke_widths(&[(&a, false), (&b, false), (&c, false)], 100.0);
        assert_eq!(widths, [STROKE + 2, STROKE, STROKE]);
        let widths = stroke_widths(&[(&a, false), (&b, false), (&b, false)], 100.0);
        assert_eq!(widths, [STROKE + 4, STROKE + 2, STROKE]);
        // A dashed reference over a curve is thin, so the curve shows through its gaps.
        let widths = stroke_widths(&[(&a, false), (&b, true), (&c, true)], 100.0);
        assert_eq!(widths, [STROKE, 1, STROKE]);
    }

    #[test]
    fn differences_are_taken_at_shared_instants() {
        let (t, d) = difference(
            (&[0.0, 1.0, 2.0, 3.0], &[1.0, 2.0, 3.0, 4.0]),
            (&[1.0, 2.0, 4.0], &[0.5, 0.5, 0.5]),
        );
        assert_eq!(t, [1.0, 2.0]);
        assert_eq!(d, [1.5, 2.5]);
    }
}
