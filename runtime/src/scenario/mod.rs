//! Scenario files (`scenarios/**/*.toml`): which model, the true plant, timing, integrator,
//! initial state, and either an open-loop torque input or a controller with its desired path
//! and its sensors.
//! Unknown keys and out-of-range values are errors naming the file, line and field; a
//! scenario becomes a plain [`RunConfig`] once checked against the model it names.

mod controller;
mod schema;

use crate::control::design::Designer;
use crate::dynamics::plant::Disturbance;
use crate::input::{number, InputError, Source};
use crate::model::Shape;
use crate::numerics::integrator::Method;
use crate::sim::engine::{Control, RunConfig, MAX_ABS_COORDINATE};
use crate::sim::events::{Event, EventKind};
use crate::sim::open_loop::Input;
use crate::sim::sensors::{Channel, SensorSettings};
use schema::{
    OneOrMany, RawController, RawDisturbance, RawEvent, RawInitial, RawInput, RawIntegrator,
    RawScenario, RawSensors,
};
use std::path::{Path, PathBuf};

pub use crate::control::path::RawPath;

/// Longest simulated duration accepted (s).
pub const MAX_DURATION: f64 = 1.0e5;
/// Highest control rate accepted (Hz).
pub const MAX_RATE: f64 = 1.0e6;
/// Most control samples in one run (about 10 h of simulation on this machine at 10 kHz).
pub const MAX_SAMPLES: usize = 1_000_000_000;
/// Most trajectory rows in one run (the trajectory is held in memory).
pub const MAX_ROWS: usize = 2_000_000;
/// Largest target speed a capture accepts (m/s).
pub const MAX_TARGET_SPEED: f64 = 1.0e3;
/// Largest sensor delay accepted (control samples).
pub const MAX_SENSOR_DELAY: i64 = 10_000;
/// Largest factor `plant.stiffness_scale` accepts.
pub const MAX_STIFFNESS_SCALE: f64 = 100.0;

/// A validated scenario; its sizes are checked against the model by [`Scenario::run_config`].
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
    /// The run the file describes, open loop ([`Scenario::run_config`] adds the controller
    /// once the model's shape is known).
    pub run: RunConfig,
    /// The file's duration (s), kept when the run is shortened: the from-model design samples
    /// the path over it, so a shortened run has the same controller.
    horizon: f64,
    /// A single `plant.damping` for every modal coordinate, expanded once the model is known.
    uniform_damping: Option<f64>,
    /// A single `plant.stiffness_scale` for every flexible link, expanded likewise.
    uniform_stiffness_scale: Option<f64>,
    /// A single `plant.torque_limit` for every joint, expanded likewise.
    uniform_torque_limit: Option<f64>,
    controller: Option<RawController>,
    path: Option<RawPath>,
}

/// The true plant as the file gives it.
struct PlantFields {
    payload: f64,
    damping: OneOrMany,
    stiffness_scale: OneOrMany,
    disturbance: Disturbance,
    torque_limit: OneOrMany,
    joint_range: Vec<[f64; 2]>,
}

/// The sample counts of a run: duration, rates and how many samples and rows they give.
struct Timing {
    duration: f64,
    control_rate: f64,
    output_every: usize,
    samples: usize,
}

impl Scenario {
    /// Reads and validates a scenario file.
    pub fn from_file(path: &Path) -> Result<Scenario, InputError> {
        let file = path.display().to_string();
        let text = crate::input::read(path, &file)?;
        Scenario::from_str(&text, &file)
    }

    /// Parses and validates scenario text; `file` names it in errors.
    pub fn from_str(text: &str, file: &str) -> Result<Scenario, InputError> {
        let src = Source { file, text };
        let raw: RawScenario = src.parse()?;
        let timing = timing(&src, &raw)?;
        let plant = plant(&src, &raw)?;
        let payload = plant.payload;
        let method = integrator(&src, &raw.integrator)?;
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
                if finite(&src, &field, x)?.abs() > MAX_ABS_COORDINATE {
                    return Err(src.error(
                        &field,
                        format!(
                            "must be within ±{MAX_ABS_COORDINATE:e} (the range of the generated sin/cos), got {x:e}"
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
        if raw.controller.is_none() && raw.sensors.is_some() {
            return Err(src.error(
                "sensors",
                "sensors feed a controller; this scenario is open-loop (remove [sensors], or replace [input] with a [controller])",
            ));
        }
        if raw.controller.is_none() && raw.path.is_some() {
            return Err(src.error(
                "path",
                "a [path] is what a [controller] follows and this scenario is open-loop; remove [path], or replace [input] with a [controller]",
            ));
        }
        let input = input(
            &src,
            raw.input.unwrap_or(RawInput::Zero),
            timing.control_rate,
        )?;
        let events = events(
            &src,
            raw.events.as_deref().unwrap_or_default(),
            &timing,
            payload,
        )?;
        let sensors = match &raw.sensors {
            Some(s) => sensors(&src, s, &timing)?,
            None => SensorSettings::default(),
        };
        let (uniform_damping, damping) = plant.damping.split();
        let (uniform_stiffness_scale, stiffness_scale) = plant.stiffness_scale.split();
        let (uniform_torque_limit, torque_limit) = plant.torque_limit.split();
        Ok(Scenario {
            file: file.to_string(),
            text: text.to_string(),
            description: raw.description.unwrap_or_default(),
            model: raw.model,
            run: RunConfig {
                label: file.to_string(),
                duration: timing.duration,
                control_rate: timing.control_rate,
                output_every: timing.output_every,
                samples: timing.samples,
                payload,
                damping,
                stiffness_scale,
                disturbance: plant.disturbance,
                torque_limit,
                joint_range: plant.joint_range,
                method,
                zeta,
                zeta_dot,
                zero_momentum: initial.zero_momentum.unwrap_or(false),
                events,
                control: Control::OpenLoop(input),
                sensors,
            },
            horizon: timing.duration,
            uniform_damping,
            uniform_stiffness_scale,
            uniform_torque_limit,
            controller: raw.controller,
            path: raw.path,
        })
    }

    /// An error about `field` of this scenario.
    pub fn error(&self, field: &str, message: impl Into<String>) -> InputError {
        self.source().error(field, message)
    }

    fn source(&self) -> Source<'_> {
        Source {
            file: &self.file,
            text: &self.text,
        }
    }

    /// Directory relative paths in the scenario are taken from (a path file).
    fn directory(&self) -> PathBuf {
        Path::new(&self.file)
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default()
    }

    /// True when the scenario closes the loop with a controller.
    pub fn is_closed_loop(&self) -> bool {
        self.controller.is_some()
    }

    /// The run this scenario describes on a model of the given shape: every size checked,
    /// the controller's unset fields at their documented defaults.
    pub fn run_config(
        &self,
        shape: &Shape,
        names: &[&str],
        designer: &dyn Designer,
    ) -> Result<RunConfig, InputError> {
        let mut config = self.run.clone();
        if let Some(r) = self.uniform_damping {
            config.damping = vec![r; shape.modes];
        }
        if let Some(s) = self.uniform_stiffness_scale {
            config.stiffness_scale = vec![s; shape.flexible_links()];
        }
        if let Some(l) = self.uniform_torque_limit {
            config.torque_limit = vec![l; shape.joints];
        }
        self.check_model(&config, shape, names)?;
        if let Some(c) = &self.controller {
            let settings = controller::settings(self, c, shape, designer)?;
            self.check_path_range(&config, &settings.path, shape.joints)?;
            config.control = Control::Composite(Box::new(settings));
        }
        Ok(config)
    }

    /// Refuses a desired path that leaves `plant.joint_range` at a control sample of the run,
    /// naming the first joint and time it does.
    fn check_path_range(
        &self,
        run: &RunConfig,
        path: &crate::control::path::Path,
        joints: usize,
    ) -> Result<(), InputError> {
        if run.joint_range.is_empty() {
            return Ok(());
        }
        let (mut theta, mut rate, mut acc) =
            (vec![0.0; joints], vec![0.0; joints], vec![0.0; joints]);
        for k in 0..=run.samples {
            let t = k as f64 / run.control_rate;
            path.evaluate(t, &mut theta, &mut rate, &mut acc);
            for (i, (&angle, &[min, max])) in theta.iter().zip(&run.joint_range).enumerate() {
                if !(min..=max).contains(&angle) {
                    return Err(self.error(
                        "path",
                        format!(
                            "joint {} reaches {angle:.6} rad at t = {} s, outside plant.joint_range [{min}, {max}] rad; keep the path inside the range",
                            i + 1,
                            crate::sim::engine::seconds(t)
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Checks `run`'s vector lengths against the model's shape (`names`: its coordinates).
    fn check_model(
        &self,
        run: &RunConfig,
        shape: &Shape,
        names: &[&str],
    ) -> Result<(), InputError> {
        let dof = shape.dof;
        for (field, v) in [
            ("initial.zeta", &run.zeta),
            ("initial.zeta_dot", &run.zeta_dot),
        ] {
            if !v.is_empty() && v.len() != dof {
                return Err(self.error(
                    field,
                    format!("needs {dof} values ({}), got {}", names.join(", "), v.len()),
                ));
            }
        }
        if !run.damping.is_empty() && run.damping.len() != shape.modes {
            return Err(self.error(
                "plant.damping",
                format!(
                    "needs {} damping ratios (one per modal coordinate), got {}",
                    shape.modes,
                    run.damping.len()
                ),
            ));
        }
        for (field, n, what) in [
            ("plant.torque_limit", run.torque_limit.len(), "limits"),
            (
                "plant.joint_range",
                run.joint_range.len(),
                "[min, max] ranges",
            ),
        ] {
            if n != 0 && n != shape.joints {
                return Err(self.error(
                    field,
                    format!(
                        "needs {} {what} (one per joint of model {}), got {n}",
                        shape.joints, self.model
                    ),
                ));
            }
        }
        let flexible = shape.flexible_links();
        if !run.stiffness_scale.is_empty() && run.stiffness_scale.len() != flexible {
            return Err(self.error(
                "plant.stiffness_scale",
                format!(
                    "needs {flexible} factors (one per flexible link of model {}), or one number for all, got {}",
                    self.model,
                    run.stiffness_scale.len()
                ),
            ));
        }
        if shape.base == 0 {
            if let Some((field, _)) = run.sensors.base_fields().into_iter().find(|f| f.1 > 0.0) {
                return Err(self.error(
                    &format!("sensors.{field}"),
                    format!(
                        "model {} has a fixed base, so there is no base to measure; remove it or set 0",
                        self.model
                    ),
                ));
            }
        }
        if let Some((n, field)) = match &run.control {
            Control::OpenLoop(input) => input.joints(),
            Control::Composite(_) => None,
        } {
            if n != shape.joints {
                return Err(self.error(
                    field,
                    format!("needs {} values (one per joint), got {n}", shape.joints),
                ));
            }
        }
        let mut carried = run.payload;
        if carried > shape.max_payload {
            return Err(self.error(
                "plant.payload",
                format!(
                    "must not exceed model {}'s max_mass = {} kg, got {carried}",
                    self.model, shape.max_payload
                ),
            ));
        }
        for (i, event) in run.events.iter().enumerate() {
            carried = event.kind.payload_after(carried);
            if carried > shape.max_payload {
                let field = match event.kind {
                    EventKind::SetPayload { .. } | EventKind::Capture { .. } => "mass",
                    EventKind::Release { .. } => "remaining",
                };
                return Err(self.error(
                    &format!("events[{i}].{field}"),
                    format!(
                        "gives a payload of {carried} kg, above model {}'s max_mass = {} kg",
                        self.model, shape.max_payload
                    ),
                ));
            }
        }
        if run.zero_momentum && !shape.free_floating {
            return Err(self.error(
                "initial.zero_momentum",
                format!(
                    "needs a free-floating base; model {} has a fixed one",
                    self.model
                ),
            ));
        }
        Ok(())
    }
}

fn finite(src: &Source, field: &str, v: f64) -> Result<f64, InputError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(src.error(field, format!("must be a finite number, got {}", number(v))))
    }
}

fn in_range(
    src: &Source,
    field: &str,
    v: f64,
    (lo, hi): (f64, f64),
    what: &str,
) -> Result<f64, InputError> {
    if v.is_finite() && v > lo && v <= hi {
        Ok(v)
    } else {
        Err(src.error(
            field,
            format!("must be {what} in ({lo}, {hi}], got {}", number(v)),
        ))
    }
}

/// Duration, rates and the sample and row counts they give.
fn timing(src: &Source, raw: &RawScenario) -> Result<Timing, InputError> {
    let duration = in_range(
        src,
        "duration",
        raw.duration,
        (0.0, MAX_DURATION),
        "a duration in s",
    )?;
    let control_rate = in_range(
        src,
        "control_rate",
        raw.control_rate,
        (0.0, MAX_RATE),
        "a rate in Hz",
    )?;
    let output_rate = match raw.output_rate {
        None => 100.0f64.min(control_rate),
        Some(r) => in_range(
            src,
            "output_rate",
            r,
            (0.0, control_rate),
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
            format!(
                "must be a whole number of control periods (1/{control_rate} s), got {duration}"
            ),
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
    Ok(Timing {
        duration,
        control_rate,
        output_every,
        samples,
    })
}

/// The `[[events]]`: each on a control sample strictly inside the run, in increasing time,
/// with masses and velocities in range (the model's payload bound is checked with the model).
fn events(
    src: &Source,
    raw: &[RawEvent],
    timing: &Timing,
    payload: f64,
) -> Result<Vec<Event>, InputError> {
    let mut out: Vec<Event> = Vec::with_capacity(raw.len());
    let mut carried = payload;
    for (i, e) in raw.iter().enumerate() {
        let field = |name: &str| format!("events[{i}].{name}");
        let t = match e {
            RawEvent::Capture { t, .. }
            | RawEvent::Release { t, .. }
            | RawEvent::SetPayload { t, .. } => *t,
        };
        let f = timing.control_rate;
        if !(t.is_finite() && t > 0.0 && t < timing.duration) {
            return Err(src.error(
                &field("t"),
                format!(
                    "must be a time inside the run, 0 < t < duration = {} s, got {}",
                    timing.duration,
                    number(t)
                ),
            ));
        }
        let exact = t * f;
        let sample = exact.round() as usize;
        if sample == 0 || sample >= timing.samples {
            return Err(src.error(
                &field("t"),
                format!(
                    "must be on a control sample inside the run, 1/{f} s <= t < duration = {} s, got {t}",
                    timing.duration
                ),
            ));
        }
        if (exact - sample as f64).abs() > 1e-9 * exact.max(1.0) {
            return Err(src.error(
                &field("t"),
                format!(
                    "must be on a control sample (a multiple of 1/{f} s; events happen between two integration intervals), got {t}; the nearest are {} and {} s",
                    exact.floor() / f,
                    exact.ceil() / f
                ),
            ));
        }
        if let Some(last) = out.last() {
            if sample <= last.sample {
                return Err(src.error(
                    &field("t"),
                    format!(
                        "must be later than the event before it (t = {} s), got {t}",
                        last.sample as f64 / f
                    ),
                ));
            }
        }
        let mass = |name: &str, m: f64| {
            if m.is_finite() && m >= 0.0 {
                Ok(m)
            } else {
                Err(src.error(
                    &field(name),
                    format!("must be a finite mass >= 0 kg, got {}", number(m)),
                ))
            }
        };
        let kind = match e {
            RawEvent::Capture {
                mass: m, velocity, ..
            } => {
                let m = mass("mass", *m)?;
                if m == 0.0 {
                    return Err(src.error(&field("mass"), "a captured target needs a mass > 0 kg"));
                }
                let v: [f64; 2] = velocity.as_slice().try_into().map_err(|_| {
                    src.error(
                        &field("velocity"),
                        format!(
                            "needs 2 values (the target's inertial vx, vy in m/s), got {}",
                            velocity.len()
                        ),
                    )
                })?;
                for (j, x) in v.iter().enumerate() {
                    if !(x.is_finite() && x.abs() <= MAX_TARGET_SPEED) {
                        return Err(src.error(
                            &format!("events[{i}].velocity[{j}]"),
                            format!(
                                "must be a finite speed within ±{MAX_TARGET_SPEED} m/s, got {}",
                                number(*x)
                            ),
                        ));
                    }
                }
                EventKind::Capture {
                    mass: m,
                    velocity: v,
                }
            }
            RawEvent::Release { remaining, .. } => {
                let r = mass("remaining", remaining.unwrap_or(0.0))?;
                if r >= carried {
                    return Err(src.error(
                        &field("remaining"),
                        format!(
                            "must be below the {carried} kg carried at t = {t} s (a release lets some mass go), got {r}"
                        ),
                    ));
                }
                EventKind::Release { remaining: r }
            }
            RawEvent::SetPayload { mass: m, .. } => EventKind::SetPayload {
                mass: mass("mass", *m)?,
            },
        };
        carried = kind.payload_after(carried);
        out.push(Event { sample, kind });
    }
    Ok(out)
}

/// Payload, modal damping ratios, stiffness scale and disturbance of the true plant.
fn plant(src: &Source, raw: &RawScenario) -> Result<PlantFields, InputError> {
    let payload = raw.plant.payload;
    if !(payload.is_finite() && payload >= 0.0) {
        return Err(src.error(
            "plant.payload",
            format!("must be a finite mass >= 0 kg, got {payload}"),
        ));
    }
    let damping = raw
        .plant
        .damping
        .clone()
        .unwrap_or(OneOrMany::Many(Vec::new()));
    damping.check(src, "plant.damping", |r| {
        if r.is_finite() && (0.0..10.0).contains(&r) {
            Ok(())
        } else {
            Err(format!("must be a damping ratio in [0, 10), got {r}"))
        }
    })?;
    let stiffness_scale = raw
        .plant
        .stiffness_scale
        .clone()
        .unwrap_or(OneOrMany::Many(Vec::new()));
    stiffness_scale.check(src, "plant.stiffness_scale", |s| {
        if s.is_finite() && s > 0.0 && s <= MAX_STIFFNESS_SCALE {
            Ok(())
        } else {
            Err(format!(
                "must be a factor on the true modal stiffness in (0, {MAX_STIFFNESS_SCALE}], got {}",
                number(s)
            ))
        }
    })?;
    let torque_limit = raw
        .plant
        .torque_limit
        .clone()
        .unwrap_or(OneOrMany::Many(Vec::new()));
    torque_limit.check(src, "plant.torque_limit", |l| {
        if l.is_finite() && l > 0.0 {
            Ok(())
        } else {
            Err(format!(
                "must be the largest torque the joint's actuator applies, in N·m > 0, got {}",
                number(l)
            ))
        }
    })?;
    let joint_range = raw.plant.joint_range.clone().unwrap_or_default();
    for (i, &[min, max]) in joint_range.iter().enumerate() {
        if !(min.is_finite() && max.is_finite() && min < max) {
            return Err(src.error(
                &format!("plant.joint_range[{i}]"),
                format!(
                    "joint {}: must be [min, max] in rad, finite, with min < max, got [{}, {}]",
                    i + 1,
                    number(min),
                    number(max)
                ),
            ));
        }
    }
    let disturbance = match raw.plant.disturbance.unwrap_or(RawDisturbance::None) {
        RawDisturbance::None => Disturbance::None,
        RawDisturbance::Paper => Disturbance::Paper,
    };
    Ok(PlantFields {
        payload,
        damping,
        stiffness_scale,
        disturbance,
        torque_limit,
        joint_range,
    })
}

impl OneOrMany {
    /// Checks every value with `ok`, naming `field` (or `field[i]` in an array).
    fn check(
        &self,
        src: &Source,
        field: &str,
        ok: impl Fn(f64) -> Result<(), String>,
    ) -> Result<(), InputError> {
        match self {
            OneOrMany::One(v) => ok(*v).map_err(|m| src.error(field, m)),
            OneOrMany::Many(v) => v
                .iter()
                .enumerate()
                .try_for_each(|(i, &x)| ok(x).map_err(|m| src.error(&format!("{field}[{i}]"), m))),
        }
    }

    /// The single value, or the array.
    fn split(self) -> (Option<f64>, Vec<f64>) {
        match self {
            OneOrMany::One(v) => (Some(v), Vec::new()),
            OneOrMany::Many(v) => (None, v),
        }
    }
}

/// The `[sensors]` table: every σ and quantum finite, >= 0 and within its bound, the delay
/// an integer sample count inside the run (base fields are checked against the model later).
fn sensors(src: &Source, raw: &RawSensors, timing: &Timing) -> Result<SensorSettings, InputError> {
    let delay = raw.delay.unwrap_or(0);
    if !(0..=MAX_SENSOR_DELAY).contains(&delay) {
        return Err(src.error(
            "sensors.delay",
            format!("must be an integer from 0 to {MAX_SENSOR_DELAY} control samples, got {delay}"),
        ));
    }
    if delay as usize >= timing.samples {
        return Err(src.error(
            "sensors.delay",
            format!(
                "must be below the run's {} control samples (duration × control_rate), got {delay}",
                timing.samples
            ),
        ));
    }
    let channel = |name: &str,
                   unit: &str,
                   max: f64,
                   noise: Option<f64>,
                   resolution: Option<f64>|
     -> Result<Channel, InputError> {
        let value = |suffix: &str, what: &str, v: Option<f64>| {
            let v = v.unwrap_or(0.0);
            if v.is_finite() && (0.0..=max).contains(&v) {
                Ok(v)
            } else {
                Err(src.error(
                    &format!("sensors.{name}_{suffix}"),
                    format!(
                        "must be {what} in [0, {max}] {unit} (0: none), got {}",
                        number(v)
                    ),
                ))
            }
        };
        Ok(Channel {
            noise: value("noise", "a noise σ", noise)?,
            resolution: value("resolution", "a quantum", resolution)?,
        })
    };
    Ok(SensorSettings {
        seed: raw.seed.unwrap_or(0),
        delay: delay as usize,
        joint: channel("joint", "rad", 1.0, raw.joint_noise, raw.joint_resolution)?,
        joint_rate: channel(
            "joint_rate",
            "rad/s",
            100.0,
            raw.joint_rate_noise,
            raw.joint_rate_resolution,
        )?,
        base_position: channel(
            "base_position",
            "m",
            10.0,
            raw.base_position_noise,
            raw.base_position_resolution,
        )?,
        base_angle: channel(
            "base_angle",
            "rad",
            1.0,
            raw.base_angle_noise,
            raw.base_angle_resolution,
        )?,
        base_rate: channel(
            "base_rate",
            "m/s or rad/s",
            100.0,
            raw.base_rate_noise,
            raw.base_rate_resolution,
        )?,
        mode: channel("mode", "m", 1.0, raw.mode_noise, raw.mode_resolution)?,
        mode_rate: channel(
            "mode_rate",
            "m/s",
            100.0,
            raw.mode_rate_noise,
            raw.mode_rate_resolution,
        )?,
    })
}

fn integrator(src: &Source, raw: &RawIntegrator) -> Result<Method, InputError> {
    match *raw {
        RawIntegrator::Rk4 { substeps } => {
            let s = substeps.unwrap_or(1);
            if !(1..=10_000).contains(&s) {
                return Err(src.error(
                    "integrator.substeps",
                    format!("must be an integer from 1 to 10000, got {s}"),
                ));
            }
            Ok(Method::Rk4 {
                substeps: s as usize,
            })
        }
        RawIntegrator::DormandPrince { rtol, atol } => {
            if !(1e-14..=0.1).contains(&rtol) {
                return Err(src.error(
                    "integrator.rtol",
                    format!("must be in [1e-14, 0.1], got {rtol}"),
                ));
            }
            if !(atol.is_finite() && atol > 0.0 && atol <= 1.0) {
                return Err(src.error("integrator.atol", format!("must be in (0, 1], got {atol}")));
            }
            Ok(Method::DormandPrince { rtol, atol })
        }
    }
}

fn input(src: &Source, raw: RawInput, control_rate: f64) -> Result<Input, InputError> {
    Ok(match raw {
        RawInput::Zero => Input::Zero,
        RawInput::Constant { torque } => {
            for (i, &x) in torque.iter().enumerate() {
                finite(src, &format!("input.torque[{i}]"), x)?;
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
                finite(src, &format!("input.amplitude[{i}]"), x)?;
            }
            for (i, &x) in phase.iter().enumerate() {
                finite(src, &format!("input.phase[{i}]"), x)?;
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
    })
}
