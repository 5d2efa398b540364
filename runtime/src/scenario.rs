//! Scenario files (`scenarios/**/*.toml`): which model, the true plant, timing, integrator,
//! initial state and the open-loop torque input. Unknown keys and out-of-range values are
//! errors naming the file, line and field.

use crate::control::composite::{InverseDynamics, LqrKind, LqrSettings, Manifold, NetworkSettings};
use crate::control::payload_estimator::{EstimatorSettings, Regression};
use crate::control::startup::Startup;
use crate::control::ControllerSettings;
use crate::input_file::{number, InputError, Source};
use crate::integrator::Method;
use crate::plant::Disturbance;
use serde::Deserialize;
use std::path::Path;

/// Longest simulated duration accepted (s).
pub const MAX_DURATION: f64 = 1.0e5;
/// Highest control rate accepted (Hz).
pub const MAX_RATE: f64 = 1.0e6;
/// Most control samples in one run (about 10 h of simulation on this machine at 10 kHz).
pub const MAX_SAMPLES: usize = 1_000_000_000;
/// Most trajectory rows in one run (the CSV is held in memory: about 1 kB a row).
pub const MAX_ROWS: usize = 2_000_000;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScenario {
    description: Option<String>,
    model: String,
    duration: f64,
    control_rate: f64,
    output_rate: Option<f64>,
    plant: RawPlant,
    integrator: RawIntegrator,
    initial: Option<RawInitial>,
    input: Option<RawInput>,
    controller: Option<RawController>,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
struct RawController {
    kind: RawControllerKind,
    nominal_payload: f64,
    lambda: Vec<f64>,
    kv: Vec<f64>,
    epsilon_m: Option<f64>,
    boundary_layer: Option<f64>,
    rates: Option<RawRates>,
    startup: Option<RawStartup>,
    inverse_dynamics: Option<RawInverseDynamics>,
    td: Option<RawTd>,
    estimator: Option<RawEstimator>,
    network: Option<RawNetwork>,
    lqr: Option<RawLqr>,
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
enum RawControllerKind {
    Composite,
    ComputedTorque,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "kebab-case")]
enum RawStartup {
    None,
    Blend {
        duration: f64,
    },
    Shaped {
        duration: f64,
        modes: Option<i64>,
        robust: Option<bool>,
    },
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
enum RawInverseDynamics {
    Slow,
    Full,
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
enum RawRates {
    Td,
    Measured,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
struct RawTd {
    stage1_r: Vec<f64>,
    stage1_h0: Vec<f64>,
    stage2_r: Vec<f64>,
    stage2_h0: Vec<f64>,
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
enum RawEstimatorKind {
    Wrlsm,
    Momentum,
    Frozen,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
struct RawEstimator {
    kind: RawEstimatorKind,
    covariance: Option<f64>,
    forgetting: Option<f64>,
    every: Option<i64>,
    range: Option<[f64; 2]>,
    row_weights: Option<Vec<f64>>,
    min_excitation: Option<f64>,
    max_covariance: Option<f64>,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
struct RawNetwork {
    enabled: bool,
    units: Option<i64>,
    gamma: Option<f64>,
    centre_range: Option<[f64; 2]>,
    width_range: Option<[f64; 2]>,
    seed: Option<u64>,
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
enum RawLqrKind {
    Torque,
    Reference,
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
enum RawManifold {
    Eq8,
    Zero,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
struct RawLqr {
    enabled: bool,
    kind: Option<RawLqrKind>,
    q: Option<Vec<f64>>,
    r: Option<Vec<f64>>,
    update_period: Option<f64>,
    manifold: Option<RawManifold>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPlant {
    payload: f64,
    damping: Option<Vec<f64>>,
    disturbance: Option<RawDisturbance>,
}

#[derive(Deserialize, Copy, Clone)]
#[serde(rename_all = "kebab-case")]
enum RawDisturbance {
    None,
    Paper,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "kebab-case")]
enum RawIntegrator {
    Rk4 { substeps: Option<i64> },
    DormandPrince { rtol: f64, atol: f64 },
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInitial {
    zeta: Option<Vec<f64>>,
    zeta_dot: Option<Vec<f64>>,
    zero_momentum: Option<bool>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "kebab-case")]
enum RawInput {
    Zero,
    Constant {
        torque: Vec<f64>,
    },
    Sinusoid {
        amplitude: Vec<f64>,
        frequency: Vec<f64>,
        phase: Option<Vec<f64>>,
    },
}

/// Open-loop joint torques, held over each control period.
#[derive(Clone, Debug, PartialEq)]
pub enum Input {
    /// τ = 0.
    Zero,
    /// τ constant (N·m per joint).
    Constant(Vec<f64>),
    /// τᵢ = aᵢ sin(2π fᵢ t + φᵢ).
    Sinusoid {
        /// Amplitudes (N·m).
        amplitude: Vec<f64>,
        /// Frequencies (Hz).
        frequency: Vec<f64>,
        /// Phases (rad).
        phase: Vec<f64>,
    },
}

impl Input {
    /// Torques at time `t` into `tau` (one per joint).
    pub fn torque(&self, t: f64, tau: &mut [f64]) {
        match self {
            Input::Zero => tau.fill(0.0),
            Input::Constant(c) => tau.copy_from_slice(c),
            Input::Sinusoid {
                amplitude,
                frequency,
                phase,
            } => {
                for (i, x) in tau.iter_mut().enumerate() {
                    *x = amplitude[i] * (std::f64::consts::TAU * frequency[i] * t + phase[i]).sin();
                }
            }
        }
    }

    fn joints(&self) -> Option<(usize, &'static str)> {
        match self {
            Input::Zero => None,
            Input::Constant(c) => Some((c.len(), "input.torque")),
            Input::Sinusoid { amplitude, .. } => Some((amplitude.len(), "input.amplitude")),
        }
    }
}

/// A validated scenario (dimensions are checked against the model by [`Scenario::check_model`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// File it was read from.
    pub file: String,
    /// File text, for locating fields in later errors.
    pub text: String,
    /// One-line description.
    pub description: String,
    /// Model name (`shen2023`, …).
    pub model: String,
    /// Simulated time (s).
    pub duration: f64,
    /// Control (sample) rate (Hz): inputs are held between samples.
    pub control_rate: f64,
    /// Samples between output rows.
    pub output_every: usize,
    /// Number of control samples in the run.
    pub samples: usize,
    /// True payload mass (kg).
    pub payload: f64,
    /// Modal damping ratios, one per modal coordinate (empty: undamped).
    pub damping: Vec<f64>,
    /// Joint disturbance ξ.
    pub disturbance: Disturbance,
    /// Integrator.
    pub method: Method,
    /// Initial ζ (empty: zero).
    pub zeta: Vec<f64>,
    /// Initial ζ̇ (empty: zero).
    pub zeta_dot: Vec<f64>,
    /// Replace the base velocities so that the initial momentum is zero.
    pub zero_momentum: bool,
    /// Torque input (open loop; ignored when a controller is present).
    pub input: Input,
    controller: Option<RawController>,
}

impl Scenario {
    /// Reads and validates a scenario file.
    pub fn from_file(path: &Path) -> Result<Scenario, InputError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| InputError {
            file: file.clone(),
            line: None,
            field: "<file>".into(),
            message: format!("cannot read: {e}"),
        })?;
        Scenario::from_str(&text, &file)
    }

    /// Parses and validates scenario text; `file` names it in errors.
    pub fn from_str(text: &str, file: &str) -> Result<Scenario, InputError> {
        let src = Source { file, text };
        let raw: RawScenario = src.parse()?;
        let finite = |field: &str, v: f64| -> Result<f64, InputError> {
            if v.is_finite() {
                Ok(v)
            } else {
                Err(src.error(field, format!("must be a finite number, got {}", number(v))))
            }
        };
        let in_range =
            |field: &str, v: f64, lo: f64, hi: f64, what: &str| -> Result<f64, InputError> {
                if v.is_finite() && v > lo && v <= hi {
                    Ok(v)
                } else {
                    Err(src.error(
                        field,
                        format!("must be {what} in ({lo}, {hi}], got {}", number(v)),
                    ))
                }
            };
        let duration = in_range(
            "duration",
            raw.duration,
            0.0,
            MAX_DURATION,
            "a duration in s",
        )?;
        let control_rate = in_range(
            "control_rate",
            raw.control_rate,
            0.0,
            MAX_RATE,
            "a rate in Hz",
        )?;
        let output_rate = match raw.output_rate {
            None => 100.0f64.min(control_rate),
            Some(r) => in_range(
                "output_rate",
                r,
                0.0,
                control_rate,
                "a rate in Hz not above control_rate,",
            )?,
        };
        let ratio = control_rate / output_rate;
        let output_every = ratio.round() as usize;
        if output_every == 0 || (ratio - output_every as f64).abs() > 1e-9 * ratio {
            return Err(src.error(
                "output_rate",
                format!("must divide control_rate = {control_rate} Hz, got {output_rate}"),
            ));
        }
        let samples_f = duration * control_rate;
        let samples = samples_f.round() as usize;
        if samples == 0 || (samples_f - samples as f64).abs() > 1e-6 {
            return Err(src.error(
                "duration",
                format!("must be a whole number of control periods (1/{control_rate} s), got {duration}"),
            ));
        }
        if samples_f > MAX_SAMPLES as f64 || duration * output_rate > MAX_ROWS as f64 {
            return Err(src.error(
                "duration",
                format!(
                    "gives {samples} samples and {} output rows; at most {MAX_SAMPLES} samples and {MAX_ROWS} rows (shorten the run or lower the rates)",
                    (duration * output_rate).round()
                ),
            ));
        }
        let payload = raw.plant.payload;
        if !(payload.is_finite() && payload >= 0.0) {
            return Err(src.error(
                "plant.payload",
                format!("must be a finite mass >= 0 kg, got {payload}"),
            ));
        }
        let damping = raw.plant.damping.unwrap_or_default();
        for (i, &r) in damping.iter().enumerate() {
            if !(r.is_finite() && (0.0..10.0).contains(&r)) {
                return Err(src.error(
                    &format!("plant.damping[{i}]"),
                    format!("must be a damping ratio in [0, 10), got {r}"),
                ));
            }
        }
        let disturbance = match raw.plant.disturbance.unwrap_or(RawDisturbance::None) {
            RawDisturbance::None => Disturbance::None,
            RawDisturbance::Paper => Disturbance::Paper,
        };
        let method = match raw.integrator {
            RawIntegrator::Rk4 { substeps } => {
                let s = substeps.unwrap_or(1);
                if !(1..=10_000).contains(&s) {
                    return Err(src.error(
                        "integrator.substeps",
                        format!("must be an integer from 1 to 10000, got {s}"),
                    ));
                }
                Method::Rk4 {
                    substeps: s as usize,
                }
            }
            RawIntegrator::DormandPrince { rtol, atol } => {
                if !(1e-14..=0.1).contains(&rtol) {
                    return Err(src.error(
                        "integrator.rtol",
                        format!("must be in [1e-14, 0.1], got {rtol}"),
                    ));
                }
                if !(atol.is_finite() && atol > 0.0 && atol <= 1.0) {
                    return Err(
                        src.error("integrator.atol", format!("must be in (0, 1], got {atol}"))
                    );
                }
                Method::DormandPrince { rtol, atol }
            }
        };
        let initial = raw.initial.unwrap_or(RawInitial {
            zeta: None,
            zeta_dot: None,
            zero_momentum: None,
        });
        let zeta = initial.zeta.unwrap_or_default();
        let zeta_dot = initial.zeta_dot.unwrap_or_default();
        for (name, v) in [("initial.zeta", &zeta), ("initial.zeta_dot", &zeta_dot)] {
            for (i, &x) in v.iter().enumerate() {
                let field = format!("{name}[{i}]");
                if finite(&field, x)?.abs() > crate::simulate::MAX_ABS_COORDINATE {
                    return Err(src.error(
                        &field,
                        format!(
                            "must be within ±{:e} (the range of the generated sin/cos), got {x:e}",
                            crate::simulate::MAX_ABS_COORDINATE
                        ),
                    ));
                }
            }
        }
        if raw.controller.is_some() && raw.input.is_some() {
            return Err(src.error(
                "input",
                "a scenario has either an open-loop [input] or a [controller], not both",
            ));
        }
        let input = match raw.input.unwrap_or(RawInput::Zero) {
            RawInput::Zero => Input::Zero,
            RawInput::Constant { torque } => {
                for (i, &x) in torque.iter().enumerate() {
                    finite(&format!("input.torque[{i}]"), x)?;
                }
                Input::Constant(torque)
            }
            RawInput::Sinusoid {
                amplitude,
                frequency,
                phase,
            } => {
                let phase = phase.unwrap_or_else(|| vec![0.0; amplitude.len()]);
                for (name, v) in [("input.frequency", &frequency), ("input.phase", &phase)] {
                    if v.len() != amplitude.len() {
                        return Err(src.error(
                            name,
                            format!(
                                "needs {} values (one per joint, as input.amplitude), got {}",
                                amplitude.len(),
                                v.len()
                            ),
                        ));
                    }
                }
                for (i, &x) in amplitude.iter().enumerate() {
                    finite(&format!("input.amplitude[{i}]"), x)?;
                }
                for (i, &x) in phase.iter().enumerate() {
                    finite(&format!("input.phase[{i}]"), x)?;
                }
                for (i, &f) in frequency.iter().enumerate() {
                    if !(f.is_finite() && f >= 0.0 && f <= control_rate / 2.0) {
                        return Err(src.error(
                            &format!("input.frequency[{i}]"),
                            format!(
                                "must be in [0, control_rate/2 = {}] Hz, got {f}",
                                control_rate / 2.0
                            ),
                        ));
                    }
                }
                Input::Sinusoid {
                    amplitude,
                    frequency,
                    phase,
                }
            }
        };
        Ok(Scenario {
            file: file.to_string(),
            text: text.to_string(),
            description: raw.description.unwrap_or_default(),
            model: raw.model,
            duration,
            control_rate,
            output_every,
            samples,
            payload,
            damping,
            disturbance,
            method,
            zeta,
            zeta_dot,
            zero_momentum: initial.zero_momentum.unwrap_or(false),
            input,
            controller: raw.controller,
        })
    }

    /// An error about `field` of this scenario.
    pub fn error(&self, field: &str, message: impl Into<String>) -> InputError {
        Source {
            file: &self.file,
            text: &self.text,
        }
        .error(field, message)
    }

    /// True when the scenario closes the loop with a controller.
    pub fn is_closed_loop(&self) -> bool {
        self.controller.is_some()
    }

    /// The controller settings for NR joints and `modes` modal coordinates, or None for an
    /// open-loop scenario. Unset fields take the paper's values (MODEL.md §4).
    pub fn controller_settings<const NR: usize>(
        &self,
        modes: usize,
    ) -> Result<Option<ControllerSettings<NR>>, InputError> {
        let Some(c) = &self.controller else {
            return Ok(None);
        };
        let e = |field: &str, msg: String| self.error(field, msg);
        let per_joint = |field: &str, v: &[f64], positive: bool| -> Result<[f64; NR], InputError> {
            if v.len() != NR {
                return Err(e(
                    field,
                    format!("needs {NR} values (one per joint), got {}", v.len()),
                ));
            }
            for (i, &x) in v.iter().enumerate() {
                if !x.is_finite() || (positive && x <= 0.0) || x < 0.0 {
                    return Err(e(
                        &format!("{field}[{i}]"),
                        format!(
                            "must be a finite number {} 0, got {x}",
                            if positive { ">" } else { ">=" }
                        ),
                    ));
                }
            }
            Ok(std::array::from_fn(|i| v[i]))
        };
        let scalar = |field: &str, v: f64, lo: f64, hi: f64| -> Result<f64, InputError> {
            if v.is_finite() && v >= lo && v <= hi {
                Ok(v)
            } else {
                Err(e(
                    field,
                    format!("must be in [{lo}, {hi}], got {}", number(v)),
                ))
            }
        };
        let computed_torque = c.kind == RawControllerKind::ComputedTorque;
        if computed_torque {
            for (field, present) in [
                ("controller.estimator", c.estimator.is_some()),
                ("controller.network", c.network.is_some()),
                ("controller.lqr", c.lqr.is_some()),
                ("controller.epsilon_m", c.epsilon_m.is_some()),
            ] {
                if present {
                    return Err(e(field, "not used by kind = \"computed-torque\" (nominal mass, no network, no LQR, no robust term); remove it".into()));
                }
            }
        }
        let nominal = scalar("controller.nominal_payload", c.nominal_payload, 0.0, 1e4)?;
        let lambda = per_joint("controller.lambda", &c.lambda, true)?;
        let kv = per_joint("controller.kv", &c.kv, true)?;
        let epsilon_m = scalar(
            "controller.epsilon_m",
            c.epsilon_m
                .unwrap_or(if computed_torque { 0.0 } else { 0.05 }),
            0.0,
            1e6,
        )?;
        let boundary_layer = scalar(
            "controller.boundary_layer",
            c.boundary_layer.unwrap_or(0.0),
            0.0,
            1e3,
        )?;
        let period = 1.0 / self.control_rate;
        let td = match &c.td {
            None => {
                let paper = crate::tracking_differentiator::TdParamSet::<2>::paper();
                if NR != 2 {
                    return Err(e(
                        "controller.td",
                        format!("the paper's TD values are for 2 joints; give them for {NR}"),
                    ));
                }
                std::array::from_fn(|i| paper.signals()[i])
            }
            Some(t) => {
                let r1 = per_joint("controller.td.stage1_r", &t.stage1_r, true)?;
                let h1 = per_joint("controller.td.stage1_h0", &t.stage1_h0, true)?;
                let r2 = per_joint("controller.td.stage2_r", &t.stage2_r, true)?;
                let h2 = per_joint("controller.td.stage2_h0", &t.stage2_h0, true)?;
                let mut out = Vec::with_capacity(NR);
                for i in 0..NR {
                    let p = |r: f64, h: f64, field: &str| {
                        crate::tracking_differentiator::TdParams::new(r, h)
                            .map_err(|err| e(field, err.to_string()))
                    };
                    out.push(crate::tracking_differentiator::CascadeParams {
                        stage1: p(r1[i], h1[i], "controller.td.stage1_r")?,
                        stage2: p(r2[i], h2[i], "controller.td.stage2_r")?,
                    });
                }
                std::array::from_fn(|i| out[i])
            }
        };
        for (i, p) in td.iter().enumerate() {
            // The discrete TD needs h0 ≥ the sample period (it is unstable below h/2).
            crate::tracking_differentiator::CascadedTd::new(*p, period).map_err(|err| {
                e(
                    "controller.td",
                    format!(
                        "joint {}: {err} (control_rate = {} Hz)",
                        i + 1,
                        self.control_rate
                    ),
                )
            })?;
        }
        let estimator = match (&c.estimator, computed_torque) {
            (None, _) | (_, true) => None,
            (Some(est), false) => {
                // A frozen estimator's other settings are still checked (they are in the file
                // for a reason); only the regression-specific row weights are refused.
                let frozen = est.kind == RawEstimatorKind::Frozen;
                if frozen && est.row_weights.is_some() {
                    return Err(e(
                        "controller.estimator.row_weights",
                        "not used by kind = \"frozen\" (the estimate stays at the nominal mass); remove it".into(),
                    ));
                }
                let kind = match est.kind {
                    RawEstimatorKind::Wrlsm => Regression::EquationsOfMotion,
                    RawEstimatorKind::Momentum | RawEstimatorKind::Frozen => Regression::Momentum,
                };
                let rows = if kind == Regression::Momentum {
                    3
                } else {
                    3 + NR + modes
                };
                let row_weights = est.row_weights.clone().unwrap_or_else(|| vec![1.0; rows]);
                if row_weights.len() != rows {
                    return Err(e(
                        "controller.estimator.row_weights",
                        format!(
                            "needs {rows} weights (one per regression row), got {}",
                            row_weights.len()
                        ),
                    ));
                }
                if row_weights.iter().any(|w| !(w.is_finite() && *w >= 0.0)) {
                    return Err(e(
                        "controller.estimator.row_weights",
                        "weights must be finite and >= 0".into(),
                    ));
                }
                let range = est.range.unwrap_or([0.0, 100.0]);
                if !(range[0].is_finite()
                    && range[1].is_finite()
                    && 0.0 <= range[0]
                    && range[0] < range[1])
                {
                    return Err(e(
                        "controller.estimator.range",
                        format!("must be [min, max] with 0 <= min < max, got {range:?}"),
                    ));
                }
                let every = est.every.unwrap_or(1);
                if !(1..=1_000_000).contains(&every) {
                    return Err(e(
                        "controller.estimator.every",
                        format!("must be an integer >= 1, got {every}"),
                    ));
                }
                let settings = (
                    kind,
                    EstimatorSettings {
                        initial: nominal,
                        covariance: scalar(
                            "controller.estimator.covariance",
                            est.covariance.unwrap_or(2000.0),
                            1e-12,
                            1e12,
                        )?,
                        forgetting: scalar(
                            "controller.estimator.forgetting",
                            est.forgetting.unwrap_or(1.0),
                            0.5,
                            1.0,
                        )?,
                        row_weights,
                        min_excitation: scalar(
                            "controller.estimator.min_excitation",
                            est.min_excitation.unwrap_or(1e-12),
                            0.0,
                            1e6,
                        )?,
                        max_covariance: scalar(
                            "controller.estimator.max_covariance",
                            est.max_covariance.unwrap_or(1e8),
                            1e-12,
                            1e15,
                        )?,
                        range: (range[0], range[1]),
                    },
                    every as usize,
                );
                (!frozen).then_some(settings)
            }
        };
        let (estimator, estimator_every) = match estimator {
            Some((k, s, every)) => (Some((k, s)), every),
            None => (None, 1),
        };
        let network = match (&c.network, computed_torque) {
            (Some(n), false) => {
                let units = n.units.unwrap_or(25);
                if !(1..=10_000).contains(&units) {
                    return Err(e(
                        "controller.network.units",
                        format!("must be an integer from 1 to 10000, got {units}"),
                    ));
                }
                let range = |field: &str,
                             r: Option<[f64; 2]>,
                             positive: bool|
                 -> Result<(f64, f64), InputError> {
                    let r = r.unwrap_or([0.0, 0.1]);
                    if r[0].is_finite()
                        && r[1].is_finite()
                        && r[0] < r[1]
                        && (!positive || r[0] >= 0.0)
                    {
                        Ok((r[0], r[1]))
                    } else {
                        Err(e(
                            field,
                            format!(
                                "must be [low, high] with low < high{}, got {r:?}",
                                if positive { " and low >= 0" } else { "" }
                            ),
                        ))
                    }
                };
                let settings = NetworkSettings {
                    units: units as usize,
                    gamma: scalar(
                        "controller.network.gamma",
                        n.gamma.unwrap_or(10.0),
                        0.0,
                        1e9,
                    )?,
                    centre_range: range("controller.network.centre_range", n.centre_range, false)?,
                    width_range: range("controller.network.width_range", n.width_range, true)?,
                    seed: n.seed.unwrap_or(1),
                };
                n.enabled.then_some(settings)
            }
            _ => None,
        };
        let lqr = match (&c.lqr, computed_torque) {
            (Some(l), false) => {
                let kind = match l.kind.unwrap_or(RawLqrKind::Torque) {
                    RawLqrKind::Torque => LqrKind::Torque,
                    RawLqrKind::Reference => LqrKind::Reference,
                };
                let (nx, state) = match kind {
                    LqrKind::Torque => (2 * modes, "L = [z − z̄; μż]"),
                    LqrKind::Reference => (2 * (modes + NR), "x = [q; q̇; ρ; ρ̇]"),
                };
                let q = l.q.clone().unwrap_or_else(|| {
                    std::iter::once(100.0)
                        .chain(std::iter::repeat(10.0))
                        .take(nx)
                        .collect()
                });
                let r = l.r.clone().unwrap_or_else(|| {
                    std::iter::once(100.0)
                        .chain(std::iter::repeat(10.0))
                        .take(NR)
                        .collect()
                });
                if q.len() != nx || q.iter().any(|x| !(x.is_finite() && *x >= 0.0)) {
                    return Err(e("controller.lqr.q", format!("needs {nx} finite values >= 0 (the diagonal of Q for {state}), got {q:?}")));
                }
                if r.len() != NR || r.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
                    return Err(e(
                        "controller.lqr.r",
                        format!("needs {NR} finite values > 0 (the diagonal of R), got {r:?}"),
                    ));
                }
                let update_period = scalar(
                    "controller.lqr.update_period",
                    l.update_period.unwrap_or(period),
                    period * 0.999,
                    1e6,
                )?;
                let settings = LqrSettings {
                    kind,
                    q,
                    r,
                    update_every: ((update_period / period).round() as usize).max(1),
                    manifold: match l.manifold.unwrap_or(RawManifold::Eq8) {
                        RawManifold::Eq8 => Manifold::Equation8,
                        RawManifold::Zero => Manifold::Zero,
                    },
                };
                l.enabled.then_some(settings)
            }
            _ => None,
        };
        Ok(Some(ControllerSettings {
            lambda,
            kv,
            epsilon_m,
            boundary_layer,
            nominal_payload: nominal,
            estimator,
            estimator_every,
            network,
            lqr,
            measured_rates: c.rates.unwrap_or(RawRates::Td) == RawRates::Measured,
            td,
            period,
            inverse_dynamics: match c.inverse_dynamics.unwrap_or(RawInverseDynamics::Slow) {
                RawInverseDynamics::Slow => InverseDynamics::Slow,
                RawInverseDynamics::Full => InverseDynamics::Full,
            },
            startup: match &c.startup {
                None | Some(RawStartup::None) => Startup::None,
                Some(RawStartup::Blend { duration }) => Startup::Blend {
                    duration: scalar("controller.startup.duration", *duration, period, 1e3)?,
                },
                Some(RawStartup::Shaped {
                    duration,
                    modes: shaped,
                    robust,
                }) => {
                    let m = shaped.unwrap_or(1);
                    if !(1..=modes as i64).contains(&m) {
                        return Err(e(
                            "controller.startup.modes",
                            format!("must be an integer from 1 to {modes} (the model's modal coordinates), got {m}"),
                        ));
                    }
                    Startup::Shaped {
                        duration: scalar("controller.startup.duration", *duration, period, 1e3)?,
                        modes: m as usize,
                        robust: robust.unwrap_or(false),
                    }
                }
            },
        }))
    }

    /// Checks the vector lengths against a model with `dof` coordinates, `joints` joints and
    /// `modes` modal coordinates.
    pub fn check_model(
        &self,
        dof: usize,
        joints: usize,
        modes: usize,
        names: &[&str],
    ) -> Result<(), InputError> {
        for (field, v) in [
            ("initial.zeta", &self.zeta),
            ("initial.zeta_dot", &self.zeta_dot),
        ] {
            if !v.is_empty() && v.len() != dof {
                return Err(self.error(
                    field,
                    format!("needs {dof} values ({}), got {}", names.join(", "), v.len()),
                ));
            }
        }
        if !self.damping.is_empty() && self.damping.len() != modes {
            return Err(self.error(
                "plant.damping",
                format!(
                    "needs {modes} damping ratios (one per modal coordinate), got {}",
                    self.damping.len()
                ),
            ));
        }
        if let Some((n, field)) = self.input.joints() {
            if n != joints {
                return Err(self.error(
                    field,
                    format!("needs {joints} values (one per joint), got {n}"),
                ));
            }
        }
        Ok(())
    }
}
