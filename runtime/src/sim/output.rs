//! What a run produces: the typed [`Trajectory`] (written as trajectory.csv) and the
//! [`Summary`] (summary.json), and the one atomic writer every output file goes through.

use super::engine::{Control, Outcome, RunConfig, SimError};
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
    /// Wall-clock time of the run (s); the only field that differs between identical runs.
    pub wall_s: f64,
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

    /// Keeps a payload event and the momentum it exchanged.
    pub fn record_event(&mut self, record: EventRecord) {
        for (x, e) in self.exchanged.iter_mut().zip(record.exchanged) {
            *x += e;
        }
        self.events.push(record);
    }

    /// Keeps the largest momenta, momentum drift and energy change over the output rows.
    pub fn record_row(&mut self, energy: f64, momentum: Option<[f64; 3]>) {
        if let Some(p @ [px, py, l0]) = momentum {
            let p0 = *self.momentum_reference.get_or_insert(p);
            let drift = (0..3)
                .map(|i| (p[i] - p0[i] - self.exchanged[i]).abs())
                .fold(0.0, f64::max);
            self.max_momentum_drift = self.max_momentum_drift.map(|d| d.max(drift));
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
        self.rows += 1;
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

    /// Row `i`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.data[i * self.width()..(i + 1) * self.width()]
    }

    /// The values of column `name`, or None if there is no such column.
    pub fn column(&self, name: &str) -> Option<impl Iterator<Item = f64> + '_> {
        let j = self.columns.iter().position(|c| c == name)?;
        Some(self.data.iter().skip(j).step_by(self.width()).copied())
    }

    /// The CSV text: a header line, then one line per row, values in Rust's shortest
    /// round-trip form.
    pub fn to_csv(&self) -> String {
        let mut csv = self.columns.join(",");
        csv.push('\n');
        for i in 0..self.rows() {
            for (j, v) in self.row(i).iter().enumerate() {
                if j > 0 {
                    csv.push(',');
                }
                let _ = write!(csv, "{v:?}");
            }
            csv.push('\n');
        }
        csv
    }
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
    let json = serde_json::to_string_pretty(&outcome.summary).map_err(|e| SimError::Output {
        path: dir.join("summary.json").display().to_string(),
        source: e.into(),
    })?;
    write_atomic(
        &dir.join("trajectory.csv"),
        outcome.trajectory.to_csv().as_bytes(),
    )?;
    write_atomic(&dir.join("summary.json"), json.as_bytes())
}
