//! Campaign files (`campaigns/*.toml`): the scenarios of the variants to compare, field
//! overrides, and the axes: grids (`values`, `linspace`, `logspace`) crossed with each other and
//! random dispersions (`uniform`, `normal`, `log_normal`, within bounds) drawn `samples` times
//! per grid point. Checked like every other input file: each axis is tried at its bounds on
//! every variant before anything runs, so a field the scenario lacks or a value it refuses is
//! an error naming the campaign's field.

use super::axes::{self, Axis, AxisKind, AxisValue};
use super::field_path;
use flexarm::input::{InputError, Source};
use flexarm::scenario::Scenario;
use serde::Deserialize;
use std::path::{Path, PathBuf};
use toml_edit::DocumentMut;

/// Most runs in one campaign.
pub const MAX_RUNS: usize = 10_000_000;
/// Most values of one grid axis.
pub const MAX_AXIS_VALUES: usize = 100_000;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCampaign {
    description: Option<String>,
    seed: Option<u64>,
    samples: Option<i64>,
    scenario: Option<String>,
    plots: Option<Vec<String>>,
    set: Option<toml::Table>,
    variants: Vec<RawVariant>,
    axes: Option<Vec<axes::RawAxis>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawVariant {
    name: String,
    scenario: Option<String>,
    set: Option<toml::Table>,
}

/// One controller (or setting) being compared: a scenario with the campaign's and its own
/// overrides applied.
#[derive(Clone, Debug)]
pub struct Variant {
    /// Name in runs.csv, summary.json and the legends.
    pub name: String,
    /// The scenario file, as the campaign names it relative to the working directory.
    pub file: String,
    /// The scenario with the overrides applied, before any axis.
    doc: DocumentMut,
}

/// A checked campaign: every run is `(point, variant)`, run index = point · variants + variant.
#[derive(Clone, Debug)]
pub struct Campaign {
    /// The campaign file.
    pub file: String,
    /// One-line description.
    pub description: String,
    /// The campaign seed every run's seed derives from.
    pub seed: u64,
    /// Random draws per grid point (1 without random axes).
    pub samples: usize,
    /// The variants, in file order.
    pub variants: Vec<Variant>,
    /// The axes, in file order.
    pub axes: Vec<Axis>,
    /// Metrics drawn against the axes.
    pub plots: Vec<String>,
    /// FNV-1a of the flexarm version, the campaign file and every variant's scenario file.
    pub hash: String,
    /// The longest scenario duration (s): where "never settled" is drawn.
    pub duration: f64,
}

/// One run of a campaign: which variant, which point, its seed and its axis values.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSpec {
    /// Run index.
    pub index: usize,
    /// Variant index.
    pub variant: usize,
    /// Point index (grid point · samples + draw).
    pub point: usize,
    /// The point's seed: the dispersion draws and the sensor noise (the same for every
    /// variant at a point, so variants are compared on the same draws).
    pub seed: u64,
    /// The value of each axis.
    pub values: Vec<AxisValue>,
}

/// Metrics a campaign can plot (runs.csv's per-joint and per-link columns have a `_1`, `_2`
/// … suffix; these are the worst over joints or links).
pub const PLOTTABLE: &[&str] = &[
    "track_settle_s",
    "max_abs_error_last_2s",
    "rms_error",
    "mass_settle_s",
    "mass_overshoot",
    "peak_deflection",
    "peak_deflection_ratio",
    "payload_error_rms",
    "residual_vibration_rms",
    "torque_rate_rms",
    "rms_tau",
    "max_abs_mode1_after_2s",
    "rms_mode1_after_2s",
];

/// What is plotted when the campaign does not say.
const DEFAULT_PLOTS: &[&str] = &[
    "track_settle_s",
    "max_abs_error_last_2s",
    "mass_settle_s",
    "peak_deflection_ratio",
    "residual_vibration_rms",
    "torque_rate_rms",
];

/// 64-bit FNV-1a, for the campaign's identity (not for security).
pub fn fnv1a(parts: &[&[u8]]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for part in parts {
        for &b in part.iter().chain(&[0xff]) {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    h
}

/// A TOML value of the `toml` crate as a `toml_edit` value.
fn edit_value(v: &toml::Value) -> toml_edit::Value {
    v.to_string()
        .parse()
        .expect("a toml value's text parses as a value")
}

/// Nested tables of a `set` flattened to dotted paths (`[set.plant] payload = 2` and
/// `"plant.payload" = 2` mean the same).
fn flatten(prefix: &str, table: &toml::Table, out: &mut Vec<(String, toml::Value)>) {
    for (k, v) in table {
        let path = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match v {
            toml::Value::Table(t) => flatten(&path, t, out),
            _ => out.push((path, v.clone())),
        }
    }
}

impl Campaign {
    /// Reads and checks a campaign file; scenario paths are relative to its directory.
    pub fn from_file(path: &Path) -> Result<Campaign, InputError> {
        let file = path.display().to_string();
        let text = flexarm::input::read(path, &file)?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Campaign::from_str(&text, &file, &dir)
    }

    /// Parses and checks campaign text; `file` names it in errors, `dir` is where its
    /// scenario paths start.
    pub fn from_str(text: &str, file: &str, dir: &Path) -> Result<Campaign, InputError> {
        let src = Source { file, text };
        let raw: RawCampaign = src.parse()?;
        if raw.variants.is_empty() {
            return Err(src.error(
                "variants",
                "needs at least one [[variants]] (name, and a scenario unless the campaign's scenario is used)",
            ));
        }
        let mut shared = Vec::new();
        flatten(
            "",
            raw.set.as_ref().unwrap_or(&toml::Table::new()),
            &mut shared,
        );
        let mut variants: Vec<Variant> = Vec::new();
        let mut hashed: Vec<Vec<u8>> = vec![
            env!("CARGO_PKG_VERSION").as_bytes().to_vec(),
            text.as_bytes().to_vec(),
        ];
        for (i, v) in raw.variants.iter().enumerate() {
            let field = |f: &str| format!("variants[{i}].{f}");
            let name = v.name.trim();
            if name.is_empty() || name.len() > 40 || name.contains(|c: char| c.is_control()) {
                return Err(src.error(
                    &field("name"),
                    format!("must be 1 to 40 printable characters, got {:?}", v.name),
                ));
            }
            if variants.iter().any(|w| w.name == name) {
                return Err(src.error(
                    &field("name"),
                    format!("{name:?} names an earlier variant too; variant names must differ"),
                ));
            }
            let (scenario, scenario_field) = match (&v.scenario, &raw.scenario) {
                (Some(s), _) => (s, field("scenario")),
                (None, Some(s)) => (s, "scenario".to_string()),
                (None, None) => {
                    return Err(src.error(
                        &field("scenario"),
                        "is needed: the campaign has no scenario = \"…\" for its variants",
                    ))
                }
            };
            let scenario_path: PathBuf = dir.join(scenario);
            let scenario_file = scenario_path.display().to_string();
            let scenario_text = std::fs::read_to_string(&scenario_path).map_err(|e| {
                src.error(
                    &scenario_field,
                    format!("cannot read scenario {scenario_file}: {e}"),
                )
            })?;
            let mut doc: DocumentMut =
                scenario_text.parse().map_err(|e: toml_edit::TomlError| {
                    src.error(
                        &scenario_field,
                        format!("{scenario_file} is not TOML: {}", e.message()),
                    )
                })?;
            // The scenario itself must be valid before anything is set on it.
            Scenario::from_str(&scenario_text, &scenario_file)
                .map_err(|e| src.error(&scenario_field, format!("the scenario is invalid: {e}")))?;
            let mut own = Vec::new();
            flatten("", v.set.as_ref().unwrap_or(&toml::Table::new()), &mut own);
            for (sets, (path, value)) in shared
                .iter()
                .map(|s| ("set".to_string(), s))
                .chain(own.iter().map(|s| (field("set"), s)))
            {
                field_path::set(&mut doc, path, &edit_value(value)).map_err(|why| {
                    let why = why.strip_prefix(&format!("{path}: ")).unwrap_or(&why);
                    src.error(&sets, format!("{path}: {why} (scenario {scenario_file})"))
                })?;
            }
            hashed.push(scenario_file.as_bytes().to_vec());
            hashed.push(scenario_text.into_bytes());
            variants.push(Variant {
                name: name.to_string(),
                file: scenario_file,
                doc,
            });
        }
        let raw_axes = raw.axes.unwrap_or_default();
        let mut axes_out: Vec<Axis> = Vec::new();
        for (k, a) in raw_axes.into_iter().enumerate() {
            let axis = axes::check(&src, k, a)?;
            if axes_out.iter().any(|b| b.field == axis.field) {
                return Err(src.error(
                    &format!("axes[{k}].field"),
                    format!("{} is the field of an earlier axis too", axis.field),
                ));
            }
            axes_out.push(axis);
        }
        let random = axes_out
            .iter()
            .any(|a| matches!(a.kind, AxisKind::Random(_)));
        let samples = match (raw.samples, random) {
            (None, false) => 1,
            (Some(n), true) if (1..=MAX_RUNS as i64).contains(&n) => n as usize,
            (Some(n), true) => {
                return Err(src.error(
                    "samples",
                    format!("must be a whole number of draws from 1 to {MAX_RUNS}, got {n}"),
                ))
            }
            (None, true) => {
                return Err(src.error(
                    "samples",
                    "is needed: the campaign has random axes (uniform, normal, log_normal); give how many draws per grid point",
                ))
            }
            (Some(_), false) => {
                return Err(src.error(
                    "samples",
                    "counts the draws of random axes, and this campaign has none (its grid axes give every point once)",
                ))
            }
        };
        let grid: usize = axes_out
            .iter()
            .filter_map(|a| a.grid_values().map(<[AxisValue]>::len))
            .try_fold(1usize, |acc, n| acc.checked_mul(n))
            .unwrap_or(usize::MAX);
        let runs = grid
            .checked_mul(samples)
            .and_then(|p| p.checked_mul(variants.len()));
        if runs.is_none_or(|r| r > MAX_RUNS) {
            return Err(src.error(
                "axes",
                format!(
                    "give more than {MAX_RUNS} runs ({grid} grid points × {samples} samples × {} variants); shrink the grid or the samples",
                    variants.len()
                ),
            ));
        }
        let plots = match raw.plots {
            None => DEFAULT_PLOTS.iter().map(|s| s.to_string()).collect(),
            Some(p) => {
                for (i, m) in p.iter().enumerate() {
                    if !PLOTTABLE.contains(&m.as_str()) {
                        return Err(src.error(
                            &format!("plots[{i}]"),
                            format!("unknown metric {m:?}; allowed: {}", PLOTTABLE.join(", ")),
                        ));
                    }
                }
                p
            }
        };
        let parts: Vec<&[u8]> = hashed.iter().map(Vec::as_slice).collect();
        let mut campaign = Campaign {
            file: file.to_string(),
            description: raw.description.unwrap_or_default(),
            seed: raw.seed.unwrap_or(0),
            samples,
            variants,
            axes: axes_out,
            plots,
            hash: format!("{:016x}", fnv1a(&parts)),
            duration: 0.0,
        };
        campaign.duration = campaign.check_bounds(&src)?;
        Ok(campaign)
    }

    /// Total runs.
    pub fn runs(&self) -> usize {
        self.points() * self.variants.len()
    }

    /// Points: grid points × samples.
    pub fn points(&self) -> usize {
        self.grid_points() * self.samples
    }

    fn grid_points(&self) -> usize {
        self.axes
            .iter()
            .filter_map(|a| a.grid_values().map(<[AxisValue]>::len))
            .product()
    }

    /// Run `index`: its variant, point, seed and axis values (independent of any other run).
    pub fn run(&self, index: usize) -> RunSpec {
        let variants = self.variants.len();
        let (point, variant) = (index / variants, index % variants);
        let seed = axes::point_seed(self.seed, point as u64);
        let mut rng = axes::point_rng(seed);
        let mut grid = point / self.samples;
        // The last grid axis varies fastest.
        let mut grid_index = vec![0; self.axes.len()];
        for (k, a) in self.axes.iter().enumerate().rev() {
            if let Some(v) = a.grid_values() {
                grid_index[k] = grid % v.len();
                grid /= v.len();
            }
        }
        let values = self
            .axes
            .iter()
            .zip(grid_index)
            .map(|(a, g)| match &a.kind {
                AxisKind::Grid { values, .. } => values[g].clone(),
                AxisKind::Random(d) => AxisValue::Number(d.draw(&mut rng)),
            })
            .collect();
        RunSpec {
            index,
            variant,
            point,
            seed,
            values,
        }
    }

    /// The scenario of a run: its variant's, with the axis values and the seed set.
    pub fn scenario(&self, spec: &RunSpec) -> Result<Scenario, InputError> {
        let variant = &self.variants[spec.variant];
        let mut doc = variant.doc.clone();
        for (axis, value) in self.axes.iter().zip(&spec.values) {
            let v = value.toml_for(field_path::get(&doc, &axis.field).as_ref());
            field_path::set(&mut doc, &axis.field, &v).map_err(|why| InputError {
                file: variant.file.clone(),
                line: None,
                field: axis.field.clone(),
                message: why,
            })?;
        }
        if doc.contains_key("sensors") {
            // toml has no u64 beyond i64::MAX: the seed's low 63 bits.
            let seed = (spec.seed >> 1) as i64;
            field_path::set(&mut doc, "sensors.seed", &toml_edit::Value::from(seed)).map_err(
                |why| InputError {
                    file: variant.file.clone(),
                    line: None,
                    field: "sensors.seed".into(),
                    message: why,
                },
            )?;
        }
        Scenario::from_str(&doc.to_string(), &variant.file)
    }

    /// Tries every axis at its bounds (every value of a short grid) on every variant, the
    /// other axes at their first value or centre, and returns the longest duration.
    fn check_bounds(&self, src: &Source) -> Result<f64, InputError> {
        let base: Vec<AxisValue> = self.axes.iter().map(Axis::probe_centre).collect();
        let mut duration: f64 = 0.0;
        for (vi, variant) in self.variants.iter().enumerate() {
            let mut probes: Vec<(Option<usize>, Vec<AxisValue>)> = vec![(None, base.clone())];
            for (k, axis) in self.axes.iter().enumerate() {
                for p in axis.probes() {
                    let mut values = base.clone();
                    values[k] = p;
                    probes.push((Some(k), values));
                }
            }
            for (k, values) in probes {
                let spec = RunSpec {
                    index: 0,
                    variant: vi,
                    point: 0,
                    seed: 0,
                    values: values.clone(),
                };
                let at = |e: &InputError| -> InputError {
                    let names = |f: &str| {
                        e.field == f
                            || e.field.starts_with(&format!("{f}."))
                            || e.field.starts_with(&format!("{f}["))
                    };
                    // The axis the refused field belongs to, else the axis being probed.
                    let (field, axis) = match self.axes.iter().position(|a| names(&a.field)) {
                        Some(j) => (format!("axes[{j}].field"), Some(j)),
                        None => match k {
                            Some(k) => (format!("axes[{k}]"), Some(k)),
                            None => (format!("variants[{vi}]"), None),
                        },
                    };
                    let what = match axis {
                        Some(j) => format!("{} = {}", self.axes[j].field, values[j]),
                        None => "its settings".to_string(),
                    };
                    src.error(
                        &field,
                        format!("variant {:?} with {what} is refused: {e}", variant.name),
                    )
                };
                let sc = self.scenario(&spec).map_err(|e| at(&e))?;
                if !sc.is_closed_loop() {
                    return Err(src.error(
                        &format!("variants[{vi}]"),
                        format!(
                            "scenario {} is open-loop; a campaign compares closed-loop runs (its metrics are the controller's)",
                            variant.file
                        ),
                    ));
                }
                let model = flexarm_registry::find(&sc.model)
                    .ok_or_else(|| at(&sc.error("model", flexarm_registry::unknown(&sc.model))))?;
                sc.run_config(&model.shape(), model.coordinates(), model)
                    .map_err(|e| at(&e))?;
                duration = duration.max(sc.run.duration);
            }
        }
        Ok(duration)
    }
}
