//! The reproduction's figures, as SVG and PNG, drawn with plotters and an embedded DejaVu Sans
//! (no system font or package needed): payload estimate (paper Fig. 3), network estimate vs
//! true uncertainty (Fig. 5), joint tracking (Figs. 4, 6, 8, …) and first-mode coordinates
//! (Figs. 7, 9, 10, …), W-ANN and ANN overlaid where the paper compares them. The PNG goes
//! through [`raster::Raster`], which draws text and wide lines properly where plotters'
//! bitmap backend does not.

mod raster;

use flexarm::sim::output::{write_atomic, Trajectory};
use image::ImageEncoder as _;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::collections::BTreeMap;
use std::path::Path;

const FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
const SIZE: (u32, u32) = (900, 620);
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

/// One line of a panel: legend label and values against t.
struct Line<'a> {
    label: String,
    t: &'a [f64],
    y: &'a [f64],
    colour: RGBColor,
    dashed: bool,
}

/// A panel: title, y-axis label, lines, and the time window shown (None: the whole run).
struct Panel<'a> {
    title: String,
    y_label: &'static str,
    lines: Vec<Line<'a>>,
    window: Option<(f64, f64)>,
}

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The embedded font always parses; plotters reports failure as `()` only.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    caption: &str,
    panels: &[Panel],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(caption, ("sans-serif", 22)).map_err(err)?;
    // One column, or two from four panels on (rows of a figure around events: one per event).
    let columns = if panels.len() >= 4 { 2 } else { 1 };
    let areas = root.split_evenly((panels.len().div_ceil(columns), columns));
    for (area, panel) in areas.iter().zip(panels) {
        let t_end = panel
            .lines
            .iter()
            .map(|l| l.t.last().copied().unwrap_or(0.0))
            .fold(0.0, f64::max);
        let (t0, t1) = panel.window.unwrap_or((0.0, t_end));
        let shown = |l: &Line| -> Vec<(f64, f64)> {
            l.t.iter()
                .copied()
                .zip(l.y.iter().copied())
                .filter(|&(t, y)| y.is_finite() && t >= t0 && t <= t1)
                .collect()
        };
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for l in &panel.lines {
            for (_, y) in shown(l) {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
        if !lo.is_finite() {
            (lo, hi) = (-1.0, 1.0);
        }
        let pad = ((hi - lo) * 0.08).max(1e-9);
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.title, ("sans-serif", 17))
            .margin(8)
            .x_label_area_size(38)
            .y_label_area_size(70)
            .build_cartesian_2d(t0..t1.max(t0 + 1e-9), (lo - pad)..(hi + pad))
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("t (s)")
            .y_desc(panel.y_label)
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(err)?;
        for l in &panel.lines {
            let colour = l.colour;
            let points = shown(l);
            let style = ShapeStyle::from(&colour).stroke_width(2);
            let series = if l.dashed {
                chart
                    .draw_series(DashedLineSeries::new(points, 6, 4, style))
                    .map_err(err)?
            } else {
                chart
                    .draw_series(LineSeries::new(points, style))
                    .map_err(err)?
            };
            series.label(l.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(2))
            });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(err)?;
    }
    root.present().map_err(err)
}

/// Draws the figure as SVG and PNG into `dir`, each file written atomically.
fn save(dir: &Path, name: &str, caption: &str, panels: &[Panel]) -> Result<(), PlotError> {
    register_font();
    let svg_path = dir.join(format!("{name}.svg"));
    let png_path = dir.join(format!("{name}.png"));
    let failed = |path: &Path| {
        let path = path.display().to_string();
        move |message: String| PlotError { path, message }
    };
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        draw(&area, caption, panels).map_err(failed(&svg_path))?;
    }
    let mut pixels = vec![0u8; (SIZE.0 * SIZE.1 * 3) as usize];
    {
        let area = raster::Raster::with_buffer(&mut pixels, SIZE).into_drawing_area();
        draw(&area, caption, panels).map_err(failed(&png_path))?;
    }
    let mut png = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(&pixels, SIZE.0, SIZE.1, image::ColorType::Rgb8)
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
    std::fs::create_dir_all(dir).map_err(|e| PlotError {
        path: dir.display().to_string(),
        message: e.to_string(),
    })?;
    if let Some(events) = events {
        return event_figures(dir, profile, runs, events);
    }
    let mut written = Vec::new();
    let run = |name: &str| runs.get(name);
    // Fig. 3: payload estimate.
    let mut lines = Vec::new();
    let mut truths = Vec::new();
    for (i, name) in ["w-ann-dm5", "w-ann-dm0.5"].iter().enumerate() {
        if let Some((tr, m)) = run(name) {
            lines.push(Line {
                label: format!("estimate, {name}"),
                t: tr.get("t"),
                y: tr.get("m_hat"),
                colour: COLOURS[i],
                dashed: false,
            });
            truths.push((tr.get("t"), *m, i));
        }
    }
    let truth_values: Vec<(Vec<f64>, String, usize)> = truths
        .iter()
        .map(|(t, m, i)| (vec![*m; t.len()], format!("true m = {m} kg"), *i))
        .collect();
    for ((t, _, _), (v, label, i)) in truths.iter().zip(&truth_values) {
        lines.push(Line {
            label: label.clone(),
            t,
            y: v,
            colour: COLOURS[*i],
            dashed: true,
        });
    }
    if !lines.is_empty() {
        save(
            dir,
            "payload-estimate",
            &format!("{profile}: payload estimate (paper Fig. 3)"),
            &[Panel {
                title: "W-ANN".into(),
                y_label: "mass (kg)",
                lines,
                window: None,
            }],
        )?;
        written.push("payload-estimate".into());
    }
    // Fig. 5: network estimate against the true lumped uncertainty.
    if let Some((tr, _)) = run("w-ann-dm5") {
        let panels: Vec<Panel> = (1..=2)
            .map(|j| Panel {
                title: format!("joint {j}, W-ANN, ΔM = 5"),
                y_label: "N·m",
                lines: vec![
                    Line {
                        label: format!("f{j} (true, eq. 30)"),
                        t: tr.get("t"),
                        y: tr.get(&format!("f{j}")),
                        colour: COLOURS[3],
                        dashed: false,
                    },
                    Line {
                        label: format!("f_hat{j} (network)"),
                        t: tr.get("t"),
                        y: tr.get(&format!("f_hat{j}")),
                        colour: COLOURS[1],
                        dashed: false,
                    },
                ],
                window: None,
            })
            .collect();
        save(
            dir,
            "network-estimate",
            &format!("{profile}: network estimate vs true uncertainty (paper Fig. 5)"),
            &panels,
        )?;
        written.push("network-estimate".into());
    }
    // Joint tracking and first-mode coordinates, runs overlaid as the paper compares them.
    let groups: [(&str, &str, &[&str]); 4] = [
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
    for (tag, caption, names) in groups {
        let present: Vec<(&str, &Columns)> = names
            .iter()
            .filter_map(|n| run(n).map(|(t, _)| (*n, t)))
            .collect();
        if present.is_empty() {
            continue;
        }
        let mut panels = Vec::new();
        for j in 1..=2 {
            let mut lines = vec![Line {
                label: format!("θ{j}d"),
                t: present[0].1.get("t"),
                y: present[0].1.get(&format!("theta{j}_d")),
                colour: COLOURS[3],
                dashed: true,
            }];
            for (i, (n, tr)) in present.iter().enumerate() {
                lines.push(Line {
                    label: format!("θ{j}, {n}"),
                    t: tr.get("t"),
                    y: tr.get(&format!("theta{j}")),
                    colour: COLOURS[i],
                    dashed: false,
                });
            }
            panels.push(Panel {
                title: format!("joint {j}"),
                y_label: "angle (rad)",
                lines,
                window: None,
            });
        }
        save(
            dir,
            &format!("tracking-{tag}"),
            &format!("{profile}: joint tracking, {caption}"),
            &panels,
        )?;
        written.push(format!("tracking-{tag}"));
        let mut panels = Vec::new();
        for (link, q) in [(1, "q11"), (2, "q21")] {
            let lines = present
                .iter()
                .enumerate()
                .map(|(i, (n, tr))| Line {
                    label: format!("{q}, {n}"),
                    t: tr.get("t"),
                    y: tr.get(q),
                    colour: COLOURS[i],
                    dashed: false,
                })
                .collect();
            panels.push(Panel {
                title: format!("link {link}, first mode"),
                y_label: "modal coordinate (m)",
                lines,
                window: None,
            });
        }
        save(
            dir,
            &format!("modes-{tag}"),
            &format!("{profile}: first-mode coordinates, {caption}"),
            &panels,
        )?;
        written.push(format!("modes-{tag}"));
    }
    Ok(written)
}

/// The figures of a profile with payload events: the estimate against the truth through the
/// events, the joint errors and torques around each event, every run overlaid.
fn event_figures(
    dir: &Path,
    profile: &str,
    runs: &BTreeMap<String, (Columns, f64)>,
    events: &[f64],
) -> Result<Vec<String>, PlotError> {
    let colour = |i: usize| RUN_COLOURS[i % RUN_COLOURS.len()];
    let (first, _) = runs.values().next().expect("a profile has runs");
    let mut lines: Vec<Line> = runs
        .iter()
        .enumerate()
        .map(|(i, (name, (tr, _)))| Line {
            label: format!("m̂, {name}"),
            t: tr.get("t"),
            y: tr.get("m_hat"),
            colour: colour(i),
            dashed: false,
        })
        .collect();
    lines.push(Line {
        label: "true payload".into(),
        t: first.get("t"),
        y: first.get("payload"),
        colour: BLACK,
        dashed: true,
    });
    save(
        dir,
        "payload-estimate",
        &format!("{profile}: payload estimate through the events"),
        &[Panel {
            title: "estimate and truth".into(),
            y_label: "mass (kg)",
            lines,
            window: None,
        }],
    )?;
    let mut written = vec!["payload-estimate".to_string()];
    let joints = (1..)
        .take_while(|j| !first.get(&format!("e{j}")).is_empty())
        .count();
    for (name, prefix, y_label, what) in [
        ("tracking-error", "e", "error (rad)", "joint tracking error"),
        ("torques", "tau", "torque (N·m)", "joint torques"),
    ] {
        let mut panels = Vec::new();
        // Around each event; the whole run when a shortened run holds none.
        let windows: Vec<Option<(f64, f64)>> = if events.is_empty() {
            vec![None]
        } else {
            events
                .iter()
                .map(|&te| Some(((te - EVENT_WINDOW.0).max(0.0), te + EVENT_WINDOW.1)))
                .collect()
        };
        for window in windows {
            for j in 1..=joints {
                let lines = runs
                    .iter()
                    .enumerate()
                    .map(|(i, (run, (tr, _)))| Line {
                        label: format!("{prefix}{j}, {run}"),
                        t: tr.get("t"),
                        y: tr.get(&format!("{prefix}{j}")),
                        colour: colour(i),
                        dashed: false,
                    })
                    .collect();
                panels.push(Panel {
                    title: match window {
                        Some((t0, _)) => format!("joint {j}, event at {} s", t0 + EVENT_WINDOW.0),
                        None => format!("joint {j}"),
                    },
                    y_label,
                    lines,
                    window,
                });
            }
        }
        save(
            dir,
            name,
            &format!("{profile}: {what} around the payload events"),
            &panels,
        )?;
        written.push(name.to_string());
    }
    Ok(written)
}
