//! What a run produces: the typed [`Trajectory`] (written as trajectory.csv) and the
//! [`Summary`] (summary.json), and the one atomic writer every output file goes through.

use super::engine::{seconds, Control, Outcome, RunConfig, SimError};
use super::events::EventRecord;
use super::vibration::Vibration;
use crate::control::design::Design;
use crate::model::GeneratedModel;
use crate::numerics::integrator::{Method, Stats};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// What a run reports besides its trajectory.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Summary {
    /// Scenario file.
    pub scenario: String,
    /// Model name.
    pub model: String,
    /// Simulated time (s).
    pub duration: f64,
    /// Control samples.
    pub samples: usize,
    /// Rows in trajectory.csv.
    pub rows: usize,
    /// Integrator description.
    pub integrator: String,
    /// Right-hand-side evaluations.
    pub evaluations: u64,
    /// Accepted integration steps.
    pub accepted_steps: u64,
    /// Rejected integration steps.
    pub rejected_steps: u64,
    /// Largest |px| over the output rows (N·s); free-floating models only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_abs_px: Option<f64>,
    /// Largest |py| (N·s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_abs_py: Option<f64>,
    /// Largest |l0| about the inertial origin (N·m·s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_abs_l0: Option<f64>,
    /// Largest |P(t) − P(0) − P_exchanged(t)| of the momentum's components over the rows, with
    /// P_exchanged the momentum payload events brought in (targets) or took away (released
    /// masses): the conservation error of arm, targets and released masses together.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_momentum_drift: Option<f64>,
    /// The payload events, in order, with the momentum and energy across each.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub events: Vec<EventRecord>,
    /// T + V at t = 0 (J).
    pub energy_initial: f64,
    /// T + V at the end (J).
    pub energy_final: f64,
    /// Largest |E − E(0)| over the rows (J): a conservation check when τ = 0, ξ = 0, D = 0.
    pub max_abs_energy_change: f64,
    /// Largest |τᵢ| applied (N·m).
    pub max_abs_tau: Vec<f64>,
    /// With `plant.torque_limit`: per joint, the time its torque was saturated (s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub saturated_s: Option<Vec<f64>>,
    /// Final ζ.
    pub final_zeta: Vec<f64>,
    /// What the driver counted (a closed loop: the estimator's skipped and clamped updates).
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub controller_counters: BTreeMap<String, u64>,
    /// When the driver noticed things (a closed loop: the estimator's change detections, s).
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub controller_marks: BTreeMap<String, Vec<f64>>,
    /// Deflection, payload error, residual vibration, torque rate and the validity flag
    /// (closed-loop runs; docs/model.md §10).
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub vibration: Option<Vibration>,
    /// The from-model controller design and the figures behind it (docs/model.md §9).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub design: Option<Design>,
    /// Momentum of the first row and the momentum exchanged since, for the drift.
    #[serde(skip)]
    momentum_reference: Option<[f64; 3]>,
    #[serde(skip)]
    exchanged: [f64; 3],
    /// Per component, the largest size of the momentum's terms over the rows, or of what
    /// the events exchanged: the scale the drift is judged against.
    #[serde(skip)]
    momentum_scale: [f64; 3],
    /// Per component, the largest drift and when it occurred (s).
    #[serde(skip)]
    component_drift: [(f64, f64); 3],
    /// The control period (s), the time one saturated sample counts.
    #[serde(skip)]
    sample_period: f64,
    /// The energy against the work done, for the energy-gain check.
    #[serde(skip)]
    pub energy_balance: super::conservation::EnergyBalance,
    /// Wall-clock time of the run (s); the only field that differs between identical runs.
    pub wall_s: f64,
}

/// A momentum component's largest drift against its scale over the run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MomentumDrift {
    /// `px`, `py` or `l0`.
    pub component: &'static str,
    /// |P − P(0) − P_exchanged| (N·s, or N·m·s for l0).
    pub drift: f64,
    /// The component's scale: the largest size of its terms over the run (same unit).
    pub scale: f64,
    /// drift / scale.
    pub ratio: f64,
}

impl Summary {
    /// An empty summary of a run of `config` on model `M` starting at energy `energy`.
    pub fn new<M: GeneratedModel<N>, const N: usize>(config: &RunConfig, energy: f64) -> Self {
        let momentum = M::FREE_FLOATING.then_some(0.0);
        Summary {
            scenario: config.label.clone(),
            model: M::NAME.to_string(),
            duration: config.duration,
            samples: config.samples,
            rows: 0,
            integrator: describe(config.method),
            evaluations: 0,
            accepted_steps: 0,
            rejected_steps: 0,
            max_abs_px: momentum,
            max_abs_py: momentum,
            max_abs_l0: momentum,
            max_momentum_drift: momentum,
            events: Vec::with_capacity(config.events.len()),
            energy_initial: energy,
            energy_final: 0.0,
            max_abs_energy_change: 0.0,
            max_abs_tau: vec![0.0; M::JOINTS],
            saturated_s: (!config.torque_limit.is_empty()).then(|| vec![0.0; M::JOINTS]),
            sample_period: 1.0 / config.control_rate,
            final_zeta: vec![],
            controller_counters: BTreeMap::new(),
            controller_marks: BTreeMap::new(),
            vibration: None,
            design: match &config.control {
                Control::Composite(settings) => settings.design.clone(),
                Control::OpenLoop(_) => None,
            },
            momentum_reference: None,
            exchanged: [0.0; 3],
            momentum_scale: [0.0; 3],
            component_drift: [(0.0, 0.0); 3],
            energy_balance: super::conservation::EnergyBalance::starting_at(energy),
            wall_s: 0.0,
        }
    }

    /// The largest of |px|, |py|, |l0| over the rows (None on a fixed base).
    pub fn max_abs_momentum(&self) -> Option<f64> {
        Some(self.max_abs_px?.max(self.max_abs_py?).max(self.max_abs_l0?))
    }

    /// Keeps the largest |τᵢ|.
    pub fn record_torques(&mut self, tau: &[f64]) {
        for (m, x) in self.max_abs_tau.iter_mut().zip(tau) {
            *m = m.max(x.abs());
        }
    }

    /// Counts one control sample with joint `i`'s (0-based) torque at its limit.
    pub fn record_saturation(&mut self, i: usize) {
        if let Some(s) = self.saturated_s.as_mut() {
            s[i] += self.sample_period;
        }
    }

    /// Keeps a payload event and the momentum it exchanged.
    pub fn record_event(&mut self, record: EventRecord) {
        for (x, e) in self.exchanged.iter_mut().zip(record.exchanged) {
            *x += e;
        }
        self.events.push(record);
    }

    /// Keeps the largest momenta, momentum drift and energy change over the output rows at
    /// time `t`; `momentum` is the momenta and their terms' size
    /// ([`Plant::momentum_and_scale`]).
    ///
    /// [`Plant::momentum_and_scale`]: crate::dynamics::plant::Plant::momentum_and_scale
    pub fn record_row(&mut self, t: f64, energy: f64, momentum: Option<([f64; 3], [f64; 3])>) {
        if let Some((p @ [px, py, l0], scale)) = momentum {
            let p0 = *self.momentum_reference.get_or_insert(p);
            for i in 0..3 {
                let d = (p[i] - p0[i] - self.exchanged[i]).abs();
                let s = &mut self.momentum_scale[i];
                *s = s.max(scale[i]).max(self.exchanged[i].abs());
                if d > self.component_drift[i].0 {
                    self.component_drift[i] = (d, t);
                }
            }
            let drift = self.component_drift.iter().map(|c| c.0).fold(0.0, f64::max);
            self.max_momentum_drift = Some(drift);
            for (m, v) in [
                (&mut self.max_abs_px, px),
                (&mut self.max_abs_py, py),
                (&mut self.max_abs_l0, l0),
            ] {
                *m = m.map(|m| m.max(v.abs()));
            }
        }
        let change = (energy - self.energy_initial).abs();
        self.max_abs_energy_change = self.max_abs_energy_change.max(change);
        self.energy_balance.row(t, self.energy_initial, energy);
        self.rows += 1;
    }

    /// The component whose largest drift is the largest share of its scale over the run,
    /// with when it peaked; None on a fixed base.
    pub fn momentum_drift(&self) -> Option<(f64, MomentumDrift)> {
        self.max_momentum_drift?;
        (0..3)
            .map(|i| {
                let (drift, t) = self.component_drift[i];
                let scale = self.momentum_scale[i];
                let ratio = if drift == 0.0 {
                    0.0
                } else {
                    drift / scale.max(f64::MIN_POSITIVE)
                };
                let component = ["px", "py", "l0"][i];
                (
                    t,
                    MomentumDrift {
                        component,
                        drift,
                        scale,
                        ratio,
                    },
                )
            })
            .max_by(|a, b| a.1.ratio.total_cmp(&b.1.ratio))
    }

    /// The end of the run.
    pub fn finish(
        &mut self,
        energy: f64,
        zeta: &[f64],
        stats: &Stats,
        counters: Vec<(&'static str, u64)>,
        marks: Vec<(&'static str, Vec<f64>)>,
        wall_s: f64,
    ) {
        self.energy_final = energy;
        self.final_zeta = zeta.to_vec();
        self.evaluations = stats.evaluations;
        self.accepted_steps = stats.accepted;
        self.rejected_steps = stats.rejected;
        self.controller_counters = counters
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect();
        self.controller_marks = marks.into_iter().map(|(k, v)| (k.to_string(), v)).collect();
        self.wall_s = wall_s;
    }
}

fn describe(m: Method) -> String {
    match m {
        Method::Rk4 { substeps } => format!("rk4, {substeps} step(s) per sample"),
        Method::DormandPrince { rtol, atol } => {
            format!("dormand-prince 5(4), rtol {rtol:e}, atol {atol:e}")
        }
    }
}

/// The sampled trajectory: named columns, rows of f64 (row-major).
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    columns: Vec<String>,
    data: Vec<f64>,
}

impl Trajectory {
    /// Columns t, coordinates, rates, torques, energy, the momenta (free-floating), the true
    /// payload, then the driver's; room for `rows` rows.
    pub fn new(
        coordinates: &[&str],
        joints: usize,
        free_floating: bool,
        extra: Vec<String>,
        rows: usize,
    ) -> Self {
        let mut columns = vec!["t".to_string()];
        columns.extend(coordinates.iter().map(|n| n.to_string()));
        columns.extend(coordinates.iter().map(|n| format!("{n}_dot")));
        columns.extend((1..=joints).map(|j| format!("tau{j}")));
        columns.push("energy".into());
        if free_floating {
            columns.extend(["px", "py", "l0"].map(String::from));
        }
        columns.push("payload".into());
        columns.extend(extra);
        let data = Vec::with_capacity(rows * columns.len());
        Trajectory { columns, data }
    }

    /// An empty trajectory with the given columns.
    pub fn with_columns(columns: Vec<String>) -> Self {
        Trajectory {
            columns,
            data: Vec::new(),
        }
    }

    /// Column names.
    pub fn columns(&self) -> &[String] {
        &self.columns
    }

    /// Values per row.
    pub fn width(&self) -> usize {
        self.columns.len()
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.data.len() / self.width()
    }

    /// Appends a row (`width` values).
    pub fn push(&mut self, row: &[f64]) {
        assert_eq!(row.len(), self.width(), "trajectory row width");
        self.data.extend_from_slice(row);
    }

    /// The column names and the values, row-major (rows × width).
    pub fn into_parts(self) -> (Vec<String>, Vec<f64>) {
        (self.columns, self.data)
    }

    /// Row `i`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.width()..(i + 1) * self.width()]
    }

    /// The values of column `name`, or None if there is no such column.
    pub fn column(&self, name: &str) -> Option<impl Iterator<Item = f64> + '_> {
        let j = self.columns.iter().position(|c| c == name)?;
        Some(self.data.iter().skip(j).step_by(self.width()).copied())
    }

    /// The CSV text: a header line, then one line per row, each value rounded to
    /// [`SIGNIFICANT_DIGITS`] significant digits ([`round_significant`]) and printed in Rust's
    /// shortest round-trip form of that (`0.3`, not `0.30000000000000004`; `1e-13` stays).
    pub fn to_csv(&self) -> String {
        let mut csv = self.columns.join(",");
        csv.push('\n');
        for i in 0..self.rows() {
            for (j, v) in self.row(i).iter().enumerate() {
                if j > 0 {
                    csv.push(',');
                }
                let _ = write!(csv, "{:?}", round_significant(*v));
            }
            csv.push('\n');
        }
        csv
    }
}

/// Significant digits of every f64 in summary.json and trajectory.csv: more than any figure of
/// a run means (its integration tolerances are 1e-9 at best), fewer than f64's 15.9, so the
/// residue of decimal arithmetic (`1.3800000000000001`, `0.1 + 0.2`) is not printed.
pub const SIGNIFICANT_DIGITS: usize = 12;

/// `x` rounded to [`SIGNIFICANT_DIGITS`] significant digits: the double nearest the decimal
/// `x` rounds to (correctly rounded both ways, so deterministic); −0 becomes 0, ±∞ and NaN
/// are unchanged. Its shortest round-trip form has at most that many digits.
pub fn round_significant(x: f64) -> f64 {
    if x == 0.0 {
        return 0.0;
    }
    if !x.is_finite() {
        return x;
    }
    // `{:.11e}` is the exact decimal rounding of x's binary value; parsing it back is exact
    // too. The result is finite: rounding f64::MAX to 12 digits rounds down.
    format!("{x:.prec$e}", prec = SIGNIFICANT_DIGITS - 1)
        .parse()
        .unwrap_or(x)
}

/// serde_json's pretty formatter with every f64 rounded by [`round_significant`]; integers
/// (counters, sample counts) pass unchanged. serde_json never hands a non-finite number to a
/// formatter (it would write `null`); the engine refuses non-finite states and torques before
/// a summary holds any.
struct Rounded(serde_json::ser::PrettyFormatter<'static>);

impl serde_json::ser::Formatter for Rounded {
    fn write_f64<W: ?Sized + std::io::Write>(
        &mut self,
        w: &mut W,
        value: f64,
    ) -> std::io::Result<()> {
        serde_json::ser::CompactFormatter.write_f64(w, round_significant(value))
    }
    fn write_f32<W: ?Sized + std::io::Write>(
        &mut self,
        w: &mut W,
        value: f32,
    ) -> std::io::Result<()> {
        self.write_f64(w, f64::from(value))
    }
    fn begin_array<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        self.0.begin_array(w)
    }
    fn end_array<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        self.0.end_array(w)
    }
    fn begin_array_value<W: ?Sized + std::io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> std::io::Result<()> {
        self.0.begin_array_value(w, first)
    }
    fn end_array_value<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        self.0.end_array_value(w)
    }
    fn begin_object<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        self.0.begin_object(w)
    }
    fn end_object<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        self.0.end_object(w)
    }
    fn begin_object_key<W: ?Sized + std::io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> std::io::Result<()> {
        self.0.begin_object_key(w, first)
    }
    fn begin_object_value<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        self.0.begin_object_value(w)
    }
    fn end_object_value<W: ?Sized + std::io::Write>(&mut self, w: &mut W) -> std::io::Result<()> {
        self.0.end_object_value(w)
    }
}

/// Pretty JSON of `value` with every f64 rounded to [`SIGNIFICANT_DIGITS`] significant digits
/// (summary.json of a run and of `flexarm reproduce`); fields in declaration order.
pub fn to_json<T: Serialize + ?Sized>(value: &T) -> Result<String, serde_json::Error> {
    let mut out = Vec::new();
    let formatter = Rounded(serde_json::ser::PrettyFormatter::new());
    value.serialize(&mut serde_json::Serializer::with_formatter(
        &mut out, formatter,
    ))?;
    // serde_json writes only UTF-8; the error cannot happen.
    String::from_utf8(out).map_err(serde::ser::Error::custom)
}

/// Writes `contents` to `path` through a temporary file in the same directory and a rename,
/// so an interrupted write leaves no half-written file.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), SimError> {
    let io = |p: &Path, source| SimError::Output {
        path: p.display().to_string(),
        source,
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp"));
    std::fs::write(&tmp, contents).map_err(|e| io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| io(path, e))
}

/// Writes `trajectory.csv` and `summary.json` into `dir` (created if missing), atomically.
pub fn write_outputs(dir: &Path, outcome: &Outcome) -> Result<(), SimError> {
    std::fs::create_dir_all(dir).map_err(|source| SimError::Output {
        path: dir.display().to_string(),
        source,
    })?;
    let json = to_json(&outcome.summary).map_err(|e| SimError::Output {
        path: dir.join("summary.json").display().to_string(),
        source: e.into(),
    })?;
    write_atomic(
        &dir.join("trajectory.csv"),
        outcome.trajectory.to_csv().as_bytes(),
    )?;
    write_atomic(&dir.join("summary.json"), json.as_bytes())
}

/// summary.json of a run that failed: what ran, when and why it stopped, and no other figure
/// (the state may no longer be finite). Written by `flexarm simulate` and Python's `simulate`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FailedSummary {
    /// The scenario file.
    pub scenario: String,
    /// Model name.
    pub model: String,
    /// Always true: tells this file from a finished run's.
    pub failed: bool,
    /// Simulated time where the run failed (s).
    pub time: f64,
    /// Why, as the error message gives it.
    pub reason: String,
}

impl FailedSummary {
    /// The record of `scenario` (its label) on `model` when `error` is a failed run
    /// ([`SimError::Failed`]); None for any other error (bad input, output).
    pub fn of(scenario: &str, model: &str, error: &SimError) -> Option<Self> {
        let SimError::Failed { time, failure } = error else {
            return None;
        };
        Some(FailedSummary {
            scenario: scenario.to_string(),
            model: model.to_string(),
            failed: true,
            time: seconds(*time),
            reason: failure.to_string(),
        })
    }
}

/// Writes a failed run's `summary.json` into `dir` (created if missing), atomically, and
/// removes a `trajectory.csv` an earlier run left there, so the directory holds no result
/// the failed run did not produce.
pub fn write_failure(dir: &Path, failed: &FailedSummary) -> Result<(), SimError> {
    let output = |path: &Path, source: std::io::Error| SimError::Output {
        path: path.display().to_string(),
        source,
    };
    std::fs::create_dir_all(dir).map_err(|e| output(dir, e))?;
    let summary = dir.join("summary.json");
    let json = to_json(failed).map_err(|e| output(&summary, e.into()))?;
    let trajectory = dir.join("trajectory.csv");
    match std::fs::remove_file(&trajectory) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(output(&trajectory, e)),
        _ => {}
    }
    write_atomic(&summary, json.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn summary() -> Summary {
        Summary {
            scenario: "s.toml".into(),
            model: "m".into(),
            duration: 10.0,
            samples: 10_000,
            rows: 2001,
            integrator: "rk4".into(),
            evaluations: 123_456_789_012_345,
            accepted_steps: 1,
            rejected_steps: 0,
            max_abs_px: Some(1e-13),
            max_abs_py: Some(0.1 + 0.2),
            max_abs_l0: Some(-2.5e-300),
            max_momentum_drift: Some(1.0 / 3.0),
            events: Vec::new(),
            energy_initial: 1.3800000000000001,
            energy_final: 0.0,
            max_abs_energy_change: 123_456_789.123_456_79,
            max_abs_tau: vec![0.1 + 0.7, 1.0],
            saturated_s: None,
            final_zeta: vec![-0.0, 1e300],
            controller_counters: BTreeMap::from([("updates".to_string(), u64::MAX)]),
            controller_marks: BTreeMap::from([("detections".to_string(), vec![3.0 + 0.009])]),
            vibration: None,
            design: None,
            momentum_reference: None,
            exchanged: [0.0; 3],
            momentum_scale: [0.0; 3],
            component_drift: [(0.0, 0.0); 3],
            energy_balance: Default::default(),
            sample_period: 1e-3,
            wall_s: 0.123_456_789_012_345,
        }
    }

    /// Significant digits of a JSON or CSV number as printed.
    fn digits(text: &str) -> usize {
        let mantissa = text.split(['e', 'E']).next().unwrap_or_default();
        let d: String = mantissa.chars().filter(char::is_ascii_digit).collect();
        d.trim_start_matches('0').trim_end_matches('0').len().max(1)
    }

    #[test]
    fn summary_numbers_are_rounded_to_twelve_significant_digits() {
        let s = summary();
        let json = to_json(&s).expect("json");
        let v: serde_json::Value = serde_json::from_str(&json).expect("valid JSON");
        assert_eq!(v["energy_initial"].as_f64(), Some(1.38), "{json}");
        assert!(json.contains("\"energy_initial\": 1.38,"), "{json}");
        assert_eq!(v["max_abs_py"].as_f64(), Some(0.3));
        assert_eq!(v["max_abs_tau"][0].as_f64(), Some(0.8));
        assert_eq!(v["controller_marks"]["detections"][0].as_f64(), Some(3.009));
        // Tiny and huge values keep their magnitude.
        assert_eq!(v["max_abs_px"].as_f64(), Some(1e-13));
        assert_eq!(v["max_abs_l0"].as_f64(), Some(-2.5e-300));
        assert_eq!(v["final_zeta"][1].as_f64(), Some(1e300));
        assert!(json.contains("\n    0.0,\n"), "−0 is written as 0: {json}");
        // Integers are not floats: every digit stays.
        assert_eq!(v["evaluations"].as_u64(), Some(123_456_789_012_345));
        assert_eq!(v["controller_counters"]["updates"].as_u64(), Some(u64::MAX));
        assert!(json.contains("\"rows\": 2001,"));
        // Every float within half a unit of the 12th digit of the value it stands for, and
        // printed with at most 12 significant digits.
        for (key, exact) in [
            ("max_momentum_drift", 1.0 / 3.0),
            ("max_abs_energy_change", 123_456_789.123_456_79),
            ("wall_s", 0.123_456_789_012_345),
        ] {
            let x = v[key].as_f64().expect(key);
            assert!((x - exact).abs() <= 5e-12 * exact.abs(), "{key}: {x}");
            assert_ne!(x, exact, "{key} was not rounded");
        }
        for token in json.split([' ', ',', '\n', '[', ']']) {
            if token.contains(['.', 'e']) && token.parse::<f64>().is_ok() {
                assert!(digits(token) <= SIGNIFICANT_DIGITS, "{token} in {json}");
            }
        }
        // Field order is the struct's, as before the rounding.
        let at = |k: &str| json.find(&format!("\"{k}\"")).expect(k);
        assert!(at("scenario") < at("model") && at("energy_initial") < at("wall_s"));
    }

    #[test]
    fn rounding_is_idempotent_and_close() {
        let mut x = 0.1_f64;
        for i in 0..2000 {
            x = (x * 1.618_033_988_749_895 + 0.377) % 1.0e3 * if i % 2 == 0 { 1.0 } else { -1e-7 };
            let r = round_significant(x);
            assert_eq!(round_significant(r), r, "{x}");
            assert!((r - x).abs() <= 5.000_001e-12 * x.abs(), "{x} -> {r}");
            assert!(
                digits(&format!("{r:?}")) <= SIGNIFICANT_DIGITS,
                "{x} -> {r:?}"
            );
        }
        assert_eq!(round_significant(f64::MAX), 1.797_693_134_86e308);
        assert!(round_significant(f64::NAN).is_nan());
        assert_eq!(round_significant(-0.0).to_bits(), 0.0f64.to_bits());
    }

    #[test]
    fn csv_values_are_rounded_and_times_stay_exact() {
        let mut tr = Trajectory::with_columns(vec!["t".into(), "x".into(), "y".into()]);
        tr.push(&[0.03, 0.1 + 0.2, 1e-13]);
        tr.push(&[0.1 + 0.7, 1.0 / 3.0, -1.3800000000000001]);
        let csv = tr.to_csv();
        assert_eq!(
            csv, "t,x,y\n0.03,0.3,1e-13\n0.8,0.333333333333,-1.38\n",
            "{csv}"
        );
    }
}
