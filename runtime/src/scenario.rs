//! Scenario files (`scenarios/**/*.toml`): which model, the true plant, timing, integrator,
//! initial state and the open-loop torque input. Unknown keys and out-of-range values are
//! errors naming the file, line and field.

use crate::input_file::{InputError, Source};
use crate::integrator::Method;
use crate::plant::Disturbance;
use serde::Deserialize;
use std::path::Path;

/// Longest simulated duration accepted (s).
pub const MAX_DURATION: f64 = 1.0e5;
/// Highest control rate accepted (Hz).
pub const MAX_RATE: f64 = 1.0e6;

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
    /// Torque input.
    pub input: Input,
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
                Err(src.error(field, format!("must be a finite number, got {v}")))
            }
        };
        let in_range =
            |field: &str, v: f64, lo: f64, hi: f64, what: &str| -> Result<f64, InputError> {
                if v.is_finite() && v > lo && v <= hi {
                    Ok(v)
                } else {
                    Err(src.error(field, format!("must be {what} in ({lo}, {hi}], got {v}")))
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
        let output_rate = in_range(
            "output_rate",
            raw.output_rate.unwrap_or(100.0).min(control_rate),
            0.0,
            MAX_RATE,
            "a rate in Hz",
        )?;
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
                finite(&format!("{name}[{i}]"), x)?;
            }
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
