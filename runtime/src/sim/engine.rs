//! The sampled run on the full plant: a [`RunConfig`] (plain data, however it was made), a
//! [`Driver`] choosing the torques at each sample (zero-order hold), the integrator between
//! samples, and the typed trajectory and summary that come out.

use super::events::{self, Event};
use super::open_loop::Input;
use super::output::{Summary, Trajectory};
use super::sensors::SensorSettings;
use super::vibration::Vibration;
use crate::control::composite::ControlError;
use crate::control::settings::{saturate, ControllerSettings};
use crate::dynamics::plant::{mass_matrix, Disturbance, Plant, PlantError, PlantWorkspace};
use crate::input::InputError;
use crate::model::{GeneratedModel, Shape};
use crate::numerics::integrator::{IntegrationError, Integrator, Method, State};
use nalgebra::{Cholesky, SMatrix, SVector};

/// Largest momentum drift a free-floating run accepts, per component, relative to the
/// largest size of the momentum's terms over the run ([`Plant::momentum_and_scale`]): the
/// dynamics conserve momentum exactly, so the drift is the integrator's relative error.
/// Every shipped scenario stays ten times below it (`tests/tests/plant.rs`); past it the run
/// fails at its end, at the time of the largest drift.
pub const MOMENTUM_DRIFT_TOLERANCE: f64 = 1.0e-5;

/// Largest energy a run may gain beyond the work done on it, relative to the run's energy
/// scale ([`EnergyBalance`](super::conservation::EnergyBalance)): with the torques held over each sample their work is exact, and
/// damping only takes energy out, so a larger gain is the integration going wrong. Every
/// shipped scenario stays ten times below it (`tests/tests/plant.rs`); past it the run fails
/// at its end, at the time of the largest gain.
pub const ENERGY_GAIN_TOLERANCE: f64 = 1.0e-4;

/// Largest |ζᵢ| a run accepts: the generated sin/cos are specified to ±1e6 rad
/// (`SIN_COS_MAX_ABS` of every generated crate); beyond it the state has diverged.
pub const MAX_ABS_COORDINATE: f64 = 1.0e6;

/// A time for messages: rounded to the nanosecond, so a step end prints as 0.15, not
/// 0.15000000000000002.
pub fn seconds(t: f64) -> f64 {
    (t * 1e9).round() / 1e9
}

/// Who chooses the joint torques.
#[derive(Clone, Debug, PartialEq)]
pub enum Control {
    /// A fixed open-loop input.
    OpenLoop(Input),
    /// The paper's composite controller.
    Composite(Box<ControllerSettings>),
}

/// Everything a run needs, checked against the model before it starts.
#[derive(Clone, Debug, PartialEq)]
pub struct RunConfig {
    /// What the run is called in summary.json (the scenario file).
    pub label: String,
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
    /// Factor on the true plant's modal stiffness, one per flexible link (empty: 1); the
    /// controller keeps the model's.
    pub stiffness_scale: Vec<f64>,
    /// Joint disturbance ξ.
    pub disturbance: Disturbance,
    /// Largest |τᵢ| the actuators apply (N·m), one per joint (empty: unlimited): the
    /// driver's torque saturates there.
    pub torque_limit: Vec<f64>,
    /// Each joint's range [min, max] (rad), one per joint (empty: unlimited): a run whose
    /// joint reaches its end fails.
    pub joint_range: Vec<[f64; 2]>,
    /// Integrator.
    pub method: Method,
    /// Initial ζ (empty: zero).
    pub zeta: Vec<f64>,
    /// Initial ζ̇ (empty: zero).
    pub zeta_dot: Vec<f64>,
    /// Replace the base velocities so that the initial momentum is zero.
    pub zero_momentum: bool,
    /// Payload events, in increasing sample order, each at a sample in 1..samples.
    pub events: Vec<Event>,
    /// Who chooses the torques.
    pub control: Control,
    /// What a closed loop's controller measures (exact by default; an open loop has none).
    pub sensors: SensorSettings,
}

impl RunConfig {
    /// Caps the run at `samples` control samples (at least one): the duration follows, and
    /// the payload events from the new end on are dropped.
    pub fn shorten(&mut self, samples: usize) {
        self.samples = samples.clamp(1, self.samples);
        self.duration = self.samples as f64 / self.control_rate;
        let end = self.samples;
        self.events.retain(|e| e.sample < end);
    }
}

/// What stopped a run that had started.
#[derive(Debug, thiserror::Error)]
pub enum Failure {
    /// A coordinate or rate became NaN or infinite at a sample.
    #[error("{coordinate} is not finite (the state diverged)")]
    NotFinite {
        /// Coordinate name (`_dot` for a rate).
        coordinate: String,
    },
    /// A coordinate left the range of the generated sin/cos.
    #[error("|{coordinate}| = {value:e} exceeds {MAX_ABS_COORDINATE:e}, the range of the generated sin/cos (the state diverged)")]
    OutOfRange {
        /// Coordinate name.
        coordinate: &'static str,
        /// Its magnitude.
        value: f64,
    },
    /// The momentum of a free-floating run drifted past [`MOMENTUM_DRIFT_TOLERANCE`].
    #[error("the momentum {component} drifted by {drift:.3e}, {ratio:.1e} of its scale {scale:.3e} over the run (more than {MOMENTUM_DRIFT_TOLERANCE:e}): the integration is not accurate (a loop that diverges, or steps too long for the fastest mode): raise control_rate or the integrator's substeps")]
    MomentumDrift {
        /// `px`, `py` or `l0`.
        component: &'static str,
        /// |P − P(0) − P_exchanged|.
        drift: f64,
        /// The scale it is judged against.
        scale: f64,
        /// drift / scale.
        ratio: f64,
    },
    /// The energy grew past [`ENERGY_GAIN_TOLERANCE`] beyond the work done.
    #[error("the energy grew by {gain:.3e} J beyond the work done on the arm, {ratio:.1e} of its scale {scale:.3e} J (more than {ENERGY_GAIN_TOLERANCE:e}): the integration is not accurate (a loop that diverges, or steps too long for the fastest mode): raise control_rate or the integrator's substeps")]
    EnergyGain {
        /// E − E(0) − W (J).
        gain: f64,
        /// The scale it is judged against (J).
        scale: f64,
        /// gain / scale.
        ratio: f64,
    },
    /// A joint reached the end of its range (`[plant] joint_range`).
    #[error("theta{joint} = {angle} rad left its range [{min}, {max}] rad (plant.joint_range)")]
    JointRange {
        /// Joint, 1-based.
        joint: usize,
        /// Its angle (rad).
        angle: f64,
        /// The range's lower end (rad).
        min: f64,
        /// The range's upper end (rad).
        max: f64,
    },
    /// The driver's torque is NaN or infinite.
    #[error("the controller's torque tau{joint} is not finite")]
    NonFiniteTorque {
        /// Joint, 1-based.
        joint: usize,
    },
    /// The state became non-finite inside an integration step.
    #[error("{coordinate} is not finite (the state diverged) during the step to t = {} s", seconds(*.step_end))]
    NotFiniteInStep {
        /// Coordinate name.
        coordinate: String,
        /// End of the step (s).
        step_end: f64,
    },
    /// The dynamics failed inside an integration step.
    #[error("{source} during the step to t = {} s", seconds(*.step_end))]
    Plant {
        /// What failed.
        source: PlantError,
        /// End of the step (s).
        step_end: f64,
    },
    /// The adaptive integrator gave up.
    #[error(transparent)]
    Integration(IntegrationError<PlantError>),
    /// The controller failed.
    #[error(transparent)]
    Control(#[from] ControlError),
    /// A payload event met a singular mass matrix.
    #[error("{source} at the payload event")]
    Event {
        /// What failed.
        source: PlantError,
    },
    /// Zero initial momentum could not be imposed.
    #[error("the base block of the mass matrix is singular")]
    SingularBase,
    /// The truth-side joint-space model of the record (f of eq. 30) is singular.
    #[error("the joint-space model is singular at the true state")]
    SingularTruth,
}

/// Why a run did not produce results.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// The input does not fit the model (exit code 2).
    #[error(transparent)]
    Input(#[from] InputError),
    /// A configuration sized for another model (library callers; scenarios are checked with
    /// file and line first).
    #[error("{field}: model {model} needs {expected} values, got {got}")]
    Mismatch {
        /// The configuration field.
        field: &'static str,
        /// The model.
        model: &'static str,
        /// Values needed.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// Payload events out of order or outside the run (library callers; scenarios are checked
    /// with file and line first).
    #[error("events: samples must increase strictly and lie in 1..{samples}")]
    Events {
        /// Samples in the run.
        samples: usize,
    },
    /// The run failed: divergence, singular mass matrix, controller (exit code 1).
    #[error("t = {} s: {failure}", seconds(*.time))]
    Failed {
        /// Simulated time where it happened (s).
        time: f64,
        /// What happened.
        failure: Failure,
    },
    /// Output could not be written (exit code 1).
    #[error("{path}: {source}")]
    Output {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl SimError {
    /// A failure at simulated time `time`.
    pub fn at(time: f64, failure: impl Into<Failure>) -> SimError {
        SimError::Failed {
            time,
            failure: failure.into(),
        }
    }
}

/// A finished run.
pub struct Outcome {
    /// The sampled trajectory (trajectory.csv).
    pub trajectory: Trajectory,
    /// What the run reports besides (summary.json).
    pub summary: Summary,
}

/// Progress callback: called with (samples done, samples total).
pub type Progress<'a> = &'a mut dyn FnMut(usize, usize);

/// Base velocities that make the momentum zero for the given ν̇ (docs/model.md §3); None on a
/// fixed base or a singular base block.
pub fn zero_momentum<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64; N],
    zeta_dot: &mut [f64; N],
    payload: f64,
) -> Option<()> {
    if !M::FREE_FLOATING {
        return None;
    }
    let m = mass_matrix::<M, N>(zeta, payload, &mut PlantWorkspace::default());
    let mbb: SMatrix<f64, 3, 3> = m.fixed_view::<3, 3>(0, 0).into_owned();
    let mut rhs = SVector::<f64, 3>::zeros();
    for i in 0..3 {
        rhs[i] = -(3..N).map(|j| m[(i, j)] * zeta_dot[j]).sum::<f64>();
    }
    let vb = Cholesky::new(mbb)?.solve(&rhs);
    zeta_dot[..3].copy_from_slice(vb.as_slice());
    Some(())
}

/// Chooses the joint torques at each sample and adds columns to the trajectory.
pub trait Driver<const N: usize> {
    /// Torques for the period starting at sample `k` (time `t`), from the state `y`.
    fn torques(&mut self, k: usize, t: f64, y: &State<N>, tau: &mut [f64]) -> Result<(), Failure>;
    /// Extra trajectory column names.
    fn columns(&self) -> Vec<String> {
        Vec::new()
    }
    /// Extra values of the last sample, in `columns` order, appended to `out`.
    fn values(&mut self, _t: f64, _y: &State<N>, _out: &mut Vec<f64>) -> Result<(), Failure> {
        Ok(())
    }
    /// Counters for summary.json at the end of the run.
    fn counters(&self) -> Vec<(&'static str, u64)> {
        Vec::new()
    }
    /// Times (s) of what the driver noticed, by name, for summary.json (a closed loop: the
    /// estimator's payload-change detections).
    fn marks(&self) -> Vec<(&'static str, Vec<f64>)> {
        Vec::new()
    }
    /// The true payload after a payload event. For the driver's record columns only: a
    /// controller must not read it.
    fn payload_changed(&mut self, _payload: f64) {}
    /// The run's vibration figures for summary.json (a closed loop), None when not measured.
    fn vibration(&self) -> Option<Vibration> {
        None
    }
}

/// Checks the configuration's vector lengths against model `M`.
pub fn check_config<M: GeneratedModel<N>, const N: usize>(
    config: &RunConfig,
) -> Result<(), SimError> {
    let sized = |field, expected, got: usize| {
        if got == expected {
            Ok(())
        } else {
            Err(SimError::Mismatch {
                field,
                model: M::NAME,
                expected,
                got,
            })
        }
    };
    if !config.zeta.is_empty() {
        sized("initial.zeta", N, config.zeta.len())?;
    }
    if !config.zeta_dot.is_empty() {
        sized("initial.zeta_dot", N, config.zeta_dot.len())?;
    }
    if !config.damping.is_empty() {
        sized("plant.damping", M::MODES, config.damping.len())?;
    }
    if !config.torque_limit.is_empty() {
        sized("plant.torque_limit", M::JOINTS, config.torque_limit.len())?;
    }
    if !config.joint_range.is_empty() {
        sized("plant.joint_range", M::JOINTS, config.joint_range.len())?;
    }
    if !config.stiffness_scale.is_empty() {
        sized(
            "plant.stiffness_scale",
            Shape::of::<M, N>().flexible_links(),
            config.stiffness_scale.len(),
        )?;
    }
    let ordered = config.events.windows(2).all(|w| w[0].sample < w[1].sample);
    let inside = config
        .events
        .iter()
        .all(|e| (1..config.samples).contains(&e.sample));
    if !(ordered && inside) {
        return Err(SimError::Events {
            samples: config.samples,
        });
    }
    if let Control::OpenLoop(input) = &config.control {
        if let Some((n, field)) = input.joints() {
            sized(field, M::JOINTS, n)?;
        }
    }
    Ok(())
}

/// Runs a configuration with any driver on an existing plant.
pub fn run_with<M: GeneratedModel<N>, const N: usize>(
    config: &RunConfig,
    plant: &Plant<M, N>,
    driver: &mut dyn Driver<N>,
    progress: Progress,
) -> Result<Outcome, SimError> {
    let start = std::time::Instant::now();
    check_config::<M, N>(config)?;
    let mut plant = plant.clone();
    let mut y = initial_state::<M, N>(config)?;
    let mut ws = PlantWorkspace::<N>::default();
    let mut integrator = Integrator::<N>::new(config.method);
    let joints = plant.joint_count();
    let mut tau = vec![0.0; joints];
    let mut trajectory = Trajectory::new(
        &M::COORDINATES,
        joints,
        M::FREE_FLOATING,
        driver.columns(),
        config.samples / config.output_every + 2,
    );
    let initial_energy = plant.energy(&mut ws, &y.zeta, &y.zeta_dot);
    let mut summary = Summary::new::<M, N>(config, initial_energy);
    let joints_at = M::BASE..M::BASE + M::JOINTS;
    // Sample instants k/f, correctly rounded (k·(1/f) would print 0.030000000000000002).
    let instant = |k: usize| k as f64 / config.control_rate;
    let mut row = Vec::with_capacity(trajectory.width());
    let mut pending = config.events.iter().peekable();
    for k in 0..=config.samples {
        let t = instant(k);
        check_state::<M, N>(&y).map_err(|f| SimError::at(t, f))?;
        for (i, &[min, max]) in config.joint_range.iter().enumerate() {
            let angle = y.zeta[M::BASE + i];
            if !(min..=max).contains(&angle) {
                let failure = Failure::JointRange {
                    joint: i + 1,
                    angle,
                    min,
                    max,
                };
                return Err(SimError::at(t, failure));
            }
        }
        if let Some(event) = pending.next_if(|e| e.sample == k) {
            let before = plant.energy(&mut ws, &y.zeta, &y.zeta_dot);
            let record = events::apply(event.kind, t, &mut plant, &mut ws, &mut y)
                .map_err(|f| SimError::at(t, f))?;
            summary
                .energy_balance
                .jump(plant.energy(&mut ws, &y.zeta, &y.zeta_dot) - before);
            // No step straddles the jump: the adaptive integrator starts afresh from here.
            integrator.restart();
            driver.payload_changed(plant.payload);
            summary.record_event(record);
        }
        driver
            .torques(k, t, &y, &mut tau)
            .map_err(|f| SimError::at(t, f))?;
        if let Some(j) = tau.iter().position(|x| !x.is_finite()) {
            return Err(SimError::at(t, Failure::NonFiniteTorque { joint: j + 1 }));
        }
        saturate(&mut tau, &config.torque_limit, |i| {
            // The last sample's torque is recorded, never applied.
            if k < config.samples {
                summary.record_saturation(i);
            }
        });
        summary.record_torques(&tau);
        if k % config.output_every == 0 || k == config.samples {
            row.clear();
            row.push(t);
            row.extend_from_slice(&y.zeta);
            row.extend_from_slice(&y.zeta_dot);
            row.extend_from_slice(&tau);
            let energy = plant.energy(&mut ws, &y.zeta, &y.zeta_dot);
            let momentum = plant.momentum_and_scale(&mut ws, &y.zeta, &y.zeta_dot);
            row.push(energy);
            if let Some((p, _)) = momentum {
                row.extend_from_slice(&p);
            }
            row.push(plant.payload);
            summary.record_row(t, energy, momentum);
            driver
                .values(t, &y, &mut row)
                .map_err(|f| SimError::at(t, f))?;
            trajectory.push(&row);
        }
        if k == config.samples {
            break;
        }
        let t1 = instant(k + 1);
        let y0 = y;
        step(&plant, &mut ws, &mut integrator, t, t1, &tau, &mut y)
            .map_err(|f| SimError::at(t, f))?;
        summary.energy_balance.interval(
            plant.disturbance,
            joints_at.clone(),
            &tau,
            (t, &y0),
            (t1, &y),
        );
        if k % 64 == 0 {
            progress(k, config.samples);
        }
    }
    progress(config.samples, config.samples);
    if let Some((t, d)) = summary
        .momentum_drift()
        .filter(|(_, d)| d.ratio > MOMENTUM_DRIFT_TOLERANCE)
    {
        return Err(SimError::at(
            t,
            Failure::MomentumDrift {
                component: d.component,
                drift: d.drift,
                scale: d.scale,
                ratio: d.ratio,
            },
        ));
    }
    let (ratio, gain, scale, t) = summary.energy_balance.worst();
    if ratio > ENERGY_GAIN_TOLERANCE {
        return Err(SimError::at(t, Failure::EnergyGain { gain, scale, ratio }));
    }
    summary.finish(
        plant.energy(&mut ws, &y.zeta, &y.zeta_dot),
        &y.zeta,
        &integrator.stats,
        driver.counters(),
        driver.marks(),
        start.elapsed().as_secs_f64(),
    );
    summary.vibration = driver.vibration();
    Ok(Outcome {
        trajectory,
        summary,
    })
}

/// Advances the plant from `t` to `t1` under the held torques.
fn step<M: GeneratedModel<N>, const N: usize>(
    plant: &Plant<M, N>,
    ws: &mut PlantWorkspace<N>,
    integrator: &mut Integrator<N>,
    t: f64,
    t1: f64,
    tau: &[f64],
    y: &mut State<N>,
) -> Result<(), Failure> {
    let mut f = |t: f64, s: &State<N>| {
        let acc = plant.accelerations(ws, t, &s.zeta, &s.zeta_dot, tau)?;
        let mut d = State {
            zeta: s.zeta_dot,
            zeta_dot: [0.0; N],
        };
        d.zeta_dot.copy_from_slice(acc.as_slice());
        Ok(d)
    };
    integrator.advance(&mut f, t, t1, y).map_err(|e| match e {
        IntegrationError::Dynamics(PlantError::NonFiniteState { index }) => {
            Failure::NotFiniteInStep {
                coordinate: state_name::<M, N>(index),
                step_end: t1,
            }
        }
        IntegrationError::Dynamics(source) => Failure::Plant {
            source,
            step_end: t1,
        },
        other => Failure::Integration(other),
    })
}

/// A state that is finite and inside the generated sin/cos range.
fn check_state<M: GeneratedModel<N>, const N: usize>(y: &State<N>) -> Result<(), Failure> {
    if let Some(i) = y.first_non_finite() {
        return Err(Failure::NotFinite {
            coordinate: state_name::<M, N>(i),
        });
    }
    if let Some(i) = y.zeta.iter().position(|x| x.abs() > MAX_ABS_COORDINATE) {
        return Err(Failure::OutOfRange {
            coordinate: M::COORDINATES[i],
            value: y.zeta[i].abs(),
        });
    }
    Ok(())
}

/// The name of entry `i` of (ζ, ζ̇): a coordinate, or a coordinate with `_dot`.
fn state_name<M: GeneratedModel<N>, const N: usize>(i: usize) -> String {
    if i < N {
        M::COORDINATES[i].to_string()
    } else {
        format!("{}_dot", M::COORDINATES[i - N])
    }
}

/// The configuration's initial state, with zero momentum imposed if asked.
fn initial_state<M: GeneratedModel<N>, const N: usize>(
    config: &RunConfig,
) -> Result<State<N>, SimError> {
    let mut y = State::<N>::zero();
    if !config.zeta.is_empty() {
        y.zeta.copy_from_slice(&config.zeta);
    }
    if !config.zeta_dot.is_empty() {
        y.zeta_dot.copy_from_slice(&config.zeta_dot);
    }
    if config.zero_momentum
        && zero_momentum::<M, N>(&y.zeta, &mut y.zeta_dot, config.payload).is_none()
    {
        return Err(SimError::at(0.0, Failure::SingularBase));
    }
    Ok(y)
}
