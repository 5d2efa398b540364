//! `flexarm simulate`: a scenario run on the full plant, sampled at the control rate with a
//! zero-order hold, written as `trajectory.csv` and `summary.json`.

use crate::input_file::InputError;
use crate::integrator::{IntegrationError, Integrator, Method, State};
use crate::model::GeneratedModel;
use crate::plant::{mass_matrix, Plant, PlantError, PlantWorkspace};
use crate::scenario::Scenario;
use nalgebra::{Cholesky, SMatrix, SVector};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;

/// Why a run did not produce results.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// The scenario does not fit the model (exit code 2).
    #[error(transparent)]
    Input(#[from] InputError),
    /// The run failed: divergence, singular mass matrix (exit code 1).
    #[error("t = {} s: {message}", seconds(*.time))]
    Failed {
        /// Simulated time where it happened (s).
        time: f64,
        /// What happened.
        message: String,
    },
    /// Output could not be written (exit code 1).
    #[error("{path}: {message}")]
    Output {
        /// The file.
        path: String,
        /// The I/O error.
        message: String,
    },
}

/// A time for messages: rounded to the nanosecond, so k·dt prints as 0.15, not
/// 0.15000000000000002.
pub fn seconds(t: f64) -> f64 {
    (t * 1e9).round() / 1e9
}

/// Largest |ζᵢ| a run accepts: the generated sin/cos are specified to ±1e6 rad
/// (`SIN_COS_MAX_ABS` of every generated crate); beyond it the state has diverged.
pub const MAX_ABS_COORDINATE: f64 = 1.0e6;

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
    /// Largest |px| over the output rows (N·s).
    pub max_abs_px: f64,
    /// Largest |py| (N·s).
    pub max_abs_py: f64,
    /// Largest |l0| about the inertial origin (N·m·s).
    pub max_abs_l0: f64,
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
    #[serde(skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub controller_counters: std::collections::BTreeMap<String, u64>,
    /// Wall-clock time of the run (s); the only field that differs between identical runs.
    pub wall_s: f64,
}

/// A finished run.
pub struct Outcome {
    /// trajectory.csv contents.
    pub csv: String,
    /// summary.json contents (as a value).
    pub summary: Summary,
}

/// Progress callback: called with (samples done, samples total).
pub type Progress<'a> = &'a mut dyn FnMut(usize, usize);

/// Base velocities that make the momentum zero for the given ν̇ (MODEL.md §3).
pub fn zero_momentum<M: GeneratedModel<N>, const N: usize>(
    zeta: &[f64; N],
    zeta_dot: &mut [f64; N],
    payload: f64,
) -> Option<()> {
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
    fn torques(&mut self, k: usize, t: f64, y: &State<N>, tau: &mut [f64]) -> Result<(), SimError>;
    /// Extra CSV column names, each with a leading comma.
    fn columns(&self) -> String {
        String::new()
    }
    /// Extra CSV values of the last sample, each with a leading comma.
    fn values(&mut self, _t: f64, _y: &State<N>, _out: &mut String) -> Result<(), SimError> {
        Ok(())
    }
    /// Counters for summary.json at the end of the run.
    fn counters(&self) -> Vec<(&'static str, u64)> {
        Vec::new()
    }
}

/// The scenario's open-loop input.
struct OpenLoop<'a>(&'a crate::scenario::Input);

impl<const N: usize> Driver<N> for OpenLoop<'_> {
    fn torques(
        &mut self,
        _k: usize,
        t: f64,
        _y: &State<N>,
        tau: &mut [f64],
    ) -> Result<(), SimError> {
        self.0.torque(t, tau);
        Ok(())
    }
}

/// Runs an open-loop scenario on model `M`.
pub fn run<M: GeneratedModel<N>, const N: usize>(
    sc: &Scenario,
    progress: Progress,
) -> Result<Outcome, SimError> {
    if sc.is_closed_loop() {
        return Err(sc
            .error(
                "controller",
                format!(
                    "a [controller] needs the closed-loop runner (run_scenario or closed_loop::run_closed); \
                     closed-loop control is available for the 2-joint shen2023 model, not {}",
                    M::NAME
                ),
            )
            .into());
    }
    let plant = Plant::<M, N>::new(sc.payload, &sc.damping, sc.disturbance);
    run_with(sc, &plant, &mut OpenLoop(&sc.input), progress)
}

/// Runs a scenario with any driver on an existing plant.
pub fn run_with<M: GeneratedModel<N>, const N: usize>(
    sc: &Scenario,
    plant: &Plant<M, N>,
    driver: &mut dyn Driver<N>,
    progress: Progress,
) -> Result<Outcome, SimError> {
    let start = std::time::Instant::now();
    if !M::FREE_FLOATING {
        return Err(sc
            .error(
                "model",
                format!(
                    "model {} has a fixed base; simulate needs a free-floating one",
                    M::NAME
                ),
            )
            .into());
    }
    let modes = M::STIFFNESS.iter().filter(|&&k| k > 0.0).count();
    let joints = plant.joint_count();
    sc.check_model(N, joints, modes, &M::COORDINATES)?;
    let mut y = initial_state::<M, N>(sc)?;
    let mut ws = PlantWorkspace::<N>::default();
    let mut integrator = Integrator::<N>::new(sc.method);
    let mut tau = vec![0.0; joints];
    let mut csv = header(&M::COORDINATES, joints);
    csv.pop();
    csv.push_str(&driver.columns());
    csv.push('\n');
    let mut summary = Summary {
        scenario: sc.file.clone(),
        model: M::NAME.to_string(),
        duration: sc.duration,
        samples: sc.samples,
        rows: 0,
        integrator: describe(sc.method),
        evaluations: 0,
        accepted_steps: 0,
        rejected_steps: 0,
        max_abs_px: 0.0,
        max_abs_py: 0.0,
        max_abs_l0: 0.0,
        energy_initial: plant.energy(&mut ws, &y.zeta, &y.zeta_dot),
        energy_final: 0.0,
        max_abs_energy_change: 0.0,
        max_abs_tau: vec![0.0; joints],
        final_zeta: vec![],
        controller_counters: Default::default(),
        wall_s: 0.0,
    };
    let dt = 1.0 / sc.control_rate;
    for k in 0..=sc.samples {
        let t = k as f64 * dt;
        if let Some(i) = y.first_non_finite() {
            return Err(SimError::Failed {
                time: t,
                message: format!(
                    "{} is not finite (the state diverged)",
                    state_name::<M, N>(i)
                ),
            });
        }
        if let Some(i) = y.zeta.iter().position(|x| x.abs() > MAX_ABS_COORDINATE) {
            return Err(SimError::Failed {
                time: t,
                message: format!(
                    "|{}| = {:e} exceeds {MAX_ABS_COORDINATE:e}, the range of the generated sin/cos (the state diverged)",
                    M::COORDINATES[i],
                    y.zeta[i].abs()
                ),
            });
        }
        driver.torques(k, t, &y, &mut tau)?;
        if let Some(j) = tau.iter().position(|x| !x.is_finite()) {
            return Err(SimError::Failed {
                time: t,
                message: format!("the controller's torque tau{} is not finite", j + 1),
            });
        }
        for (m, x) in summary.max_abs_tau.iter_mut().zip(&tau) {
            *m = m.max(x.abs());
        }
        if k % sc.output_every == 0 || k == sc.samples {
            record::<M, N>(plant, &mut ws, t, &y, &tau, &mut csv, &mut summary);
            csv.pop();
            driver.values(t, &y, &mut csv)?;
            csv.push('\n');
        }
        if k == sc.samples {
            break;
        }
        let t1 = (k + 1) as f64 * dt;
        let mut f = |t: f64, s: &State<N>| {
            let acc = plant.accelerations(&mut ws, t, &s.zeta, &s.zeta_dot, &tau)?;
            let mut d = State {
                zeta: s.zeta_dot,
                zeta_dot: [0.0; N],
            };
            d.zeta_dot.copy_from_slice(acc.as_slice());
            Ok(d)
        };
        integrator
            .advance(&mut f, t, t1, &mut y)
            .map_err(|e| SimError::Failed {
                time: t,
                message: match e {
                    IntegrationError::Plant(PlantError::NonFiniteState { index }) => format!(
                        "{} is not finite (the state diverged) during the step to t = {} s",
                        state_name::<M, N>(index),
                        seconds(t1)
                    ),
                    IntegrationError::Plant(p) => {
                        format!("{p} during the step to t = {} s", seconds(t1))
                    }
                    other => other.to_string(),
                },
            })?;
        if k % 64 == 0 {
            progress(k, sc.samples);
        }
    }
    progress(sc.samples, sc.samples);
    summary.energy_final = plant.energy(&mut ws, &y.zeta, &y.zeta_dot);
    summary.final_zeta = y.zeta.to_vec();
    summary.evaluations = integrator.stats.evaluations;
    summary.accepted_steps = integrator.stats.accepted;
    summary.rejected_steps = integrator.stats.rejected;
    summary.controller_counters = driver
        .counters()
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect();
    summary.wall_s = start.elapsed().as_secs_f64();
    Ok(Outcome { csv, summary })
}

/// The name of entry `i` of (ζ, ζ̇): a coordinate, or a coordinate with `_dot`.
fn state_name<M: GeneratedModel<N>, const N: usize>(i: usize) -> String {
    if i < N {
        M::COORDINATES[i].to_string()
    } else {
        format!("{}_dot", M::COORDINATES[i - N])
    }
}

/// The scenario's initial state, with zero momentum imposed if asked.
fn initial_state<M: GeneratedModel<N>, const N: usize>(
    sc: &Scenario,
) -> Result<State<N>, SimError> {
    let mut y = State::<N>::zero();
    if !sc.zeta.is_empty() {
        y.zeta.copy_from_slice(&sc.zeta);
    }
    if !sc.zeta_dot.is_empty() {
        y.zeta_dot.copy_from_slice(&sc.zeta_dot);
    }
    if sc.zero_momentum && zero_momentum::<M, N>(&y.zeta, &mut y.zeta_dot, sc.payload).is_none() {
        return Err(SimError::Failed {
            time: 0.0,
            message: "the base block of the mass matrix is singular".into(),
        });
    }
    Ok(y)
}

fn describe(m: Method) -> String {
    match m {
        Method::Rk4 { substeps } => format!("rk4, {substeps} step(s) per sample"),
        Method::DormandPrince { rtol, atol } => {
            format!("dormand-prince 5(4), rtol {rtol:e}, atol {atol:e}")
        }
    }
}

/// The CSV header: t, coordinates, rates, torques, energy and momenta.
pub fn header(names: &[&str], joints: usize) -> String {
    let mut h = String::from("t");
    for n in names {
        let _ = write!(h, ",{n}");
    }
    for n in names {
        let _ = write!(h, ",{n}_dot");
    }
    for j in 1..=joints {
        let _ = write!(h, ",tau{j}");
    }
    h.push_str(",energy,px,py,l0\n");
    h
}

fn record<M: GeneratedModel<N>, const N: usize>(
    plant: &Plant<M, N>,
    ws: &mut PlantWorkspace<N>,
    t: f64,
    y: &State<N>,
    tau: &[f64],
    csv: &mut String,
    summary: &mut Summary,
) {
    let energy = plant.energy(ws, &y.zeta, &y.zeta_dot);
    let [px, py, l0] = plant.momentum(ws, &y.zeta, &y.zeta_dot);
    summary.max_abs_px = summary.max_abs_px.max(px.abs());
    summary.max_abs_py = summary.max_abs_py.max(py.abs());
    summary.max_abs_l0 = summary.max_abs_l0.max(l0.abs());
    let change = (energy - summary.energy_initial).abs();
    summary.max_abs_energy_change = summary.max_abs_energy_change.max(change);
    summary.rows += 1;
    let _ = write!(csv, "{t:?}");
    for v in y
        .zeta
        .iter()
        .chain(&y.zeta_dot)
        .chain(tau)
        .chain(&[energy, px, py, l0])
    {
        let _ = write!(csv, ",{v:?}");
    }
    csv.push('\n');
}

/// Writes `trajectory.csv` and `summary.json` into `dir`, each through a temporary file and
/// a rename, so an interrupted run leaves no half-written file.
pub fn write_outputs(dir: &Path, outcome: &Outcome) -> Result<(), SimError> {
    let io = |path: &Path, e: std::io::Error| SimError::Output {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    let json = serde_json::to_string_pretty(&outcome.summary).map_err(|e| SimError::Output {
        path: dir.join("summary.json").display().to_string(),
        message: e.to_string(),
    })?;
    for (name, contents) in [
        ("trajectory.csv", outcome.csv.as_str()),
        ("summary.json", json.as_str()),
    ] {
        let path = dir.join(name);
        let tmp = dir.join(format!(".{name}.tmp"));
        std::fs::write(&tmp, contents).map_err(|e| io(&tmp, e))?;
        std::fs::rename(&tmp, &path).map_err(|e| io(&path, e))?;
    }
    Ok(())
}

/// Checks a closed-loop scenario against the paper model without running it (the controller
/// settings and the initial state's dimensions); open-loop scenarios are checked when run.
pub fn check_closed_loop(sc: &Scenario) -> Result<(), SimError> {
    use crate::models::Shen2023;
    if sc.model != "shen2023" {
        return Err(sc
            .error(
                "model",
                format!(
                    "closed-loop scenarios run on shen2023 (2 joints, 4 modes), got {:?}",
                    sc.model
                ),
            )
            .into());
    }
    sc.controller_settings::<2>(4)?
        .ok_or_else(|| sc.error("controller", "missing [controller]"))?;
    if !sc.zeta.is_empty() {
        sc.check_model(9, 2, 4, &Shen2023::COORDINATES)?;
    }
    Ok(())
}

/// Runs any scenario on the built-in model it names: open loop on every model, closed loop
/// on the paper model (2 joints, 4 modes).
pub fn run_scenario(sc: &Scenario, progress: Progress) -> Result<Outcome, SimError> {
    use crate::models::{self, Shen2023};
    if sc.is_closed_loop() && sc.model == "shen2023" {
        return crate::closed_loop::run_closed::<Shen2023, 9, 6, 2, 4, 8, 12>(sc, progress);
    }
    crate::with_model!(sc.model.as_str(), |M, N| run::<M, N>(sc, progress)).unwrap_or_else(|| {
        Err(sc
            .error(
                "model",
                format!(
                    "unknown model {:?}; allowed: {}",
                    sc.model,
                    models::NAMES.join(", ")
                ),
            )
            .into())
    })
}
