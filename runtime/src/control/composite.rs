//! The composite controller τ = τ̄ + τ_f of the paper's eq. 7: the slow law of eq. 35 on the
//! joint-space model at the estimated payload, an RBF network with a robust term, and an LQR
//! on the fast subsystem (eqs. 43–45, errata applied), re-solved as the configuration moves.
//!
//! It sees only what a real controller has: measured ζ (and measured ζ̇ when the scenario
//! models rate sensors) and the time; rates and accelerations otherwise come from cascaded
//! tracking differentiators.

use super::payload_estimator::{
    regression_rows, EstimatorSettings, PayloadEstimator, Regression, RegressionBuffers,
};
use super::rbf_network::{RbfLayout, RbfNetwork};
use super::reference::{paper_path, SinusoidalPath, PAPER_OMEGA};
use super::startup::{PlanError, Startup, Transition};
use crate::joint_space::{JointSpaceModel, JointSpaceWorkspace, SingularPerturbation};
use crate::model::GeneratedModel;
use crate::riccati::{solve_care, solve_care_warm, CareSolution, RiccatiError};
use crate::tracking_differentiator::{CascadeParams, CascadedTd};
use nalgebra::{SMatrix, SVector};

/// Network settings (eqs. 32–37).
#[derive(Clone, Debug, PartialEq)]
pub struct NetworkSettings {
    /// Gaussian units.
    pub units: usize,
    /// Learning rate γ0.
    pub gamma: f64,
    /// Interval of the centres' coordinates.
    pub centre_range: (f64, f64),
    /// Interval of the widths.
    pub width_range: (f64, f64),
    /// Seed of the centres and widths.
    pub seed: u64,
}

/// Where the fast controller takes the slow manifold from.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Manifold {
    /// z̄ of eq. 8 (with ξ unknown to the controller, taken as 0).
    Equation8,
    /// z̄ = 0.
    Zero,
}

/// What the LQR acts on.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum LqrKind {
    /// The paper's eqs. 43–45: τ_f = −K L on the fast subsystem (A_f, B_f), Q of 2·NF entries.
    Torque,
    /// The held-joint modes driven by the joint accelerations (`modal_reference_system`):
    /// u = −K[q; q̇; ρ; ρ̇] is added to the reference acceleration, ρ to the reference, Q of
    /// 2·NF + 2·NR entries. For plants whose lowest mode lies inside the slow loop's bandwidth,
    /// where eq. 45's time-scale split does not hold.
    Reference,
}

/// The model the tracking law of eq. 35 inverts.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum InverseDynamics {
    /// The paper's slow subsystem M̄rr, H̄rr at q = 0 (rigid, quasi-static modes); Kv a torque
    /// gain.
    Slow,
    /// The full joint-space model at the measured modes (`joint_inverse_dynamics`): the joint
    /// accelerations are set exactly, Kv is an acceleration gain θ̈ = θ̈r − Kv s. For plants
    /// whose lowest mode is slower than the joint loop, where the slow model misses the
    /// vibrating links' reaction.
    Full,
}

/// LQR settings (eqs. 43–45).
#[derive(Clone, Debug, PartialEq)]
pub struct LqrSettings {
    /// What the LQR acts on.
    pub kind: LqrKind,
    /// Diagonal of Q (2·NF entries for `Torque`, 2·NF + 2·NR for `Reference`).
    pub q: Vec<f64>,
    /// Diagonal of R (NR entries).
    pub r: Vec<f64>,
    /// Controller samples between re-solves of the Riccati equation (gain scheduling).
    pub update_every: usize,
    /// Slow manifold used in L = [z − z̄; μż].
    pub manifold: Manifold,
}

/// Immutable settings of the composite controller.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerSettings<const NR: usize> {
    /// Λ of s = ė + Λe (eq. 20).
    pub lambda: [f64; NR],
    /// Kv (eq. 35).
    pub kv: [f64; NR],
    /// εM of the robust term (eq. 36).
    pub epsilon_m: f64,
    /// Boundary layer Φ: τv = εM sat(s/Φ); 0 gives the paper's sgn(s).
    pub boundary_layer: f64,
    /// Payload mass the model starts from (and stays at without an estimator).
    pub nominal_payload: f64,
    /// The payload estimator (None: the estimate stays at the nominal mass, the paper's ANN).
    pub estimator: Option<(Regression, EstimatorSettings)>,
    /// Controller samples between estimator updates.
    pub estimator_every: usize,
    /// The RBF network (None: f̂ = 0).
    pub network: Option<NetworkSettings>,
    /// The fast controller (None: τ_f = 0).
    pub lqr: Option<LqrSettings>,
    /// Rates from sensors instead of the tracking differentiators.
    pub measured_rates: bool,
    /// Tracking-differentiator stages for the joint angles, per joint; the other coordinates
    /// (base pose, modal coordinates) use joint 1's.
    pub td: [CascadeParams; NR],
    /// Control period (s).
    pub period: f64,
    /// How the reference joins the path from the initial angles.
    pub startup: Startup,
    /// The model the tracking law inverts.
    pub inverse_dynamics: InverseDynamics,
}

/// What one control step reports (for trajectory.csv).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Diagnostics<const NR: usize> {
    /// θd, the path.
    pub theta_d: [f64; NR],
    /// θr, the reference the law tracks (the path, or the start-up transition onto it).
    pub theta_r: [f64; NR],
    /// e = θ − θd.
    pub e: [f64; NR],
    /// s = ė + Λe.
    pub s: [f64; NR],
    /// m̂.
    pub m_hat: f64,
    /// f̂ of the network.
    pub f_hat: [f64; NR],
    /// θ̇r = θ̇d − Λe.
    pub theta_dot_r: [f64; NR],
    /// θ̈r = θ̈d − Λė.
    pub theta_ddot_r: [f64; NR],
    /// τ̄.
    pub tau_slow: [f64; NR],
    /// τ_f.
    pub tau_fast: [f64; NR],
}

/// Why a control step failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ControlError {
    /// The joint-space model could not be formed (singular inertia).
    #[error("the joint-space model is singular at the measured state")]
    Model,
    /// The fast subsystem's Riccati equation failed.
    #[error("LQR gain: {0}")]
    Riccati(#[from] RiccatiError),
    /// The start-up transition could not be planned.
    #[error("start-up transition: {0}")]
    Startup(#[from] PlanError),
}

/// Measurements available to the controller at a sample instant.
pub struct Measurement<'a, const N: usize> {
    /// ζ from encoders, base navigation and strain gauges.
    pub zeta: &'a [f64; N],
    /// ζ̇ from rate sensors (used when the settings say so).
    pub zeta_dot: &'a [f64; N],
    /// ζ̈ when a test supplies exact accelerations; None in every scenario.
    pub zeta_ddot: Option<&'a [f64; N]>,
}

/// The composite controller for a free-floating model with N = 3 + NR + NF coordinates, a
/// fast state of NX = 2·NF and a modal-reference state of NA = 2·NF + 2·NR.
pub struct CompositeController<
    M,
    const N: usize,
    const NV: usize,
    const NR: usize,
    const NF: usize,
    const NX: usize,
    const NA: usize,
> {
    settings: ControllerSettings<NR>,
    tds: Vec<CascadedTd>,
    estimator: Option<(Regression, PayloadEstimator)>,
    network: Option<RbfNetwork<3, NR>>,
    gain: Option<CareSolution<NX, NR>>,
    reference_gain: Option<(CareSolution<NA, NR>, SMatrix<f64, NF, NR>)>,
    /// ρ, ρ̇ of the modal-reference LQR.
    offset: [[f64; NR]; 2],
    ws: JointSpaceWorkspace<N>,
    buffers: RegressionBuffers<N>,
    tick: usize,
    last_tau: [f64; NR],
    theta0: [f64; NR],
    transition: Option<Transition>,
    _model: std::marker::PhantomData<M>,
}

impl<
        M: GeneratedModel<N>,
        const N: usize,
        const NV: usize,
        const NR: usize,
        const NF: usize,
        const NX: usize,
        const NA: usize,
    > CompositeController<M, N, NV, NR, NF, NX, NA>
{
    /// A controller at rest at ζ(0) (the differentiators start at the first measurement); a
    /// shaped start-up is planned here, on the model at the nominal payload.
    pub fn new(settings: ControllerSettings<NR>, zeta0: &[f64; N]) -> Result<Self, ControlError> {
        assert!(
            NX == 2 * NF && NA == 2 * (NF + NR) && N == 3 + NV && NV == NR + NF,
            "controller dimensions"
        );
        let joint = |i: usize| 3 + i;
        let tds = (0..N)
            .map(|i| {
                let k = if (joint(0)..joint(NR)).contains(&i) {
                    i - 3
                } else {
                    0
                };
                let mut td = CascadedTd::new(settings.td[k], settings.period)
                    .expect("TD parameters validated by the scenario");
                td.reset(zeta0[i], 0.0, 0.0);
                td
            })
            .collect();
        let estimator = settings
            .estimator
            .clone()
            .map(|(kind, s)| (kind, PayloadEstimator::new(s)));
        let network = settings.network.as_ref().map(|n| {
            RbfNetwork::new(
                RbfLayout::seeded(n.units, n.centre_range, n.width_range, n.seed),
                n.gamma,
            )
        });
        let theta0: [f64; NR] = std::array::from_fn(|i| zeta0[3 + i]);
        let transition = match settings.startup {
            Startup::Shaped {
                duration,
                modes,
                robust,
            } => Some(plan_transition::<M, N, NV, NR, NF>(
                &settings, &theta0, duration, modes, robust,
            )?),
            _ => None,
        };
        Ok(CompositeController {
            settings,
            tds,
            estimator,
            network,
            gain: None,
            reference_gain: None,
            offset: [[0.0; NR]; 2],
            ws: JointSpaceWorkspace::default(),
            buffers: RegressionBuffers::default(),
            tick: 0,
            last_tau: [0.0; NR],
            theta0,
            transition,
            _model: std::marker::PhantomData,
        })
    }

    /// The payload estimator with its counters (None for a frozen estimate).
    pub fn estimator(&self) -> Option<&PayloadEstimator> {
        self.estimator.as_ref().map(|(_, e)| e)
    }

    /// Current payload estimate.
    pub fn payload_estimate(&self) -> f64 {
        match &self.estimator {
            Some((_, e)) => e.estimate,
            None => self.settings.nominal_payload,
        }
    }

    /// One sample: measurements at time `t` in, joint torques for the next period out.
    pub fn step(
        &mut self,
        t: f64,
        meas: &Measurement<N>,
        tau: &mut [f64; NR],
    ) -> Result<Diagnostics<NR>, ControlError> {
        let s = &self.settings;
        // Rates and accelerations.
        let mut rate = [0.0; N];
        let mut acc = [0.0; N];
        for i in 0..N {
            let (_, r, a) = self.tds[i].update(meas.zeta[i]);
            rate[i] = if s.measured_rates {
                meas.zeta_dot[i]
            } else {
                r
            };
            acc[i] = a;
        }
        if let Some(exact) = meas.zeta_ddot {
            acc = *exact;
        }
        // Payload estimate from the torque applied over the last period.
        if self.tick.is_multiple_of(s.estimator_every) {
            if let Some((kind, est)) = &mut self.estimator {
                regress::<M, N, NR>(
                    *kind,
                    est,
                    &mut self.buffers,
                    meas.zeta,
                    &rate,
                    &acc,
                    &self.last_tau,
                );
            }
        }
        let m_hat = match &self.estimator {
            Some((_, e)) => e.estimate,
            None => s.nominal_payload,
        };
        // Slow law, eq. 35.
        let (path, _, _) = desired::<NR>(t);
        let (mut theta_d, mut theta_dot_d, mut theta_ddot_d) = match (&s.startup, &self.transition)
        {
            (Startup::Blend { duration }, _) => blended::<NR>(t, *duration, &self.theta0),
            (Startup::Shaped { .. }, Some(plan)) => shaped::<NR>(t, plan),
            _ => desired::<NR>(t),
        };
        // Modal-reference LQR: the reference moves by ρ so the joints damp the modes.
        let mut u = [0.0; NR];
        if let Some(lqr) = s.lqr.as_ref().filter(|l| l.kind == LqrKind::Reference) {
            if self.reference_gain.is_none() || self.tick.is_multiple_of(lqr.update_every) {
                let theta: [f64; NR] = std::array::from_fn(|i| meas.zeta[3 + i]);
                let (a, b, forced) = JointSpaceModel::<M, N, NV, NR, NF>::new(m_hat)
                    .modal_reference_system::<NA>(&mut self.ws, &theta, PAPER_OMEGA)
                    .map_err(|_| ControlError::Model)?;
                let previous = self.reference_gain.as_ref().map(|(g, _)| g);
                self.reference_gain = Some((care(&a, &b, lqr, previous)?, forced));
            }
            let (gain, forced) = self.reference_gain.as_ref().expect("gain computed above");
            // Deviation from the modes' forced response to the reference (q = −F θ̈r, and
            // q̇ = −F θr⃛ = F Ω² θ̇r for the sinusoidal path), like z − z̄ in eq. 45.
            let qf = -(forced * SVector::<f64, NR>::from(theta_ddot_d));
            let qf_dot =
                forced * SVector::<f64, NR>::from(theta_dot_d) * (PAPER_OMEGA * PAPER_OMEGA);
            let mut x = SVector::<f64, NA>::zeros();
            for j in 0..NF {
                x[j] = meas.zeta[3 + NR + j] - qf[j];
                x[NF + j] = rate[3 + NR + j] - qf_dot[j];
            }
            for i in 0..NR {
                x[2 * NF + i] = self.offset[0][i];
                x[2 * NF + NR + i] = self.offset[1][i];
            }
            let k = -(gain.k * x);
            for i in 0..NR {
                u[i] = k[i];
                theta_d[i] += self.offset[0][i];
                theta_dot_d[i] += self.offset[1][i];
                theta_ddot_d[i] += u[i];
            }
        }
        let mut d = Diagnostics::<NR> {
            theta_d: path,
            theta_r: theta_d,
            m_hat,
            ..Default::default()
        };
        let theta: [f64; NR] = std::array::from_fn(|i| meas.zeta[3 + i]);
        let theta_dot: [f64; NR] = std::array::from_fn(|i| rate[3 + i]);
        let model = JointSpaceModel::<M, N, NV, NR, NF>::new(m_hat);
        // The slow and fast subsystems, formed only when the slow law or eq. 45 needs them.
        let torque_lqr = s.lqr.as_ref().filter(|l| l.kind == LqrKind::Torque);
        let sp = if s.inverse_dynamics == InverseDynamics::Slow || torque_lqr.is_some() {
            Some(
                model
                    .singular_perturbation(&mut self.ws, &theta, &theta_dot)
                    .map_err(|_| ControlError::Model)?,
            )
        } else {
            None
        };
        for i in 0..NR {
            // Logged against the paper's path; the law tracks the (blended) reference.
            d.e[i] = theta[i] - path[i];
            let e = theta[i] - theta_d[i];
            let e_dot = theta_dot[i] - theta_dot_d[i];
            d.s[i] = e_dot + s.lambda[i] * e;
            d.theta_dot_r[i] = theta_dot_d[i] - s.lambda[i] * e;
            d.theta_ddot_r[i] = theta_ddot_d[i] - s.lambda[i] * e_dot;
        }
        if let Some(net) = &mut self.network {
            // Network input x = (θ0, θ1, θ2), measured (eq. 32).
            let x = [meas.zeta[2], meas.zeta[3], meas.zeta[4]];
            let f = net.output(&x);
            d.f_hat.copy_from_slice(&f);
            net.adapt(&d.s, s.period);
        }
        let tdr = SVector::<f64, NR>::from(d.theta_dot_r);
        let tddr = SVector::<f64, NR>::from(d.theta_ddot_r);
        let sv = SVector::<f64, NR>::from(d.s);
        let kvs = SVector::<f64, NR>::from_fn(|i, _| s.kv[i] * sv[i]);
        // Eq. 35 on the slow model, or on the full joint-space model at the measured modes
        // with Kv acting in acceleration space (θ̈ = θ̈r − Kv s).
        let model_torque = match (s.inverse_dynamics, &sp) {
            (InverseDynamics::Slow, Some(sp)) => sp.m_rr * tddr + sp.h_rr * tdr - kvs,
            (InverseDynamics::Slow, None) => unreachable!("the slow law forms the slow model"),
            (InverseDynamics::Full, _) => {
                let mut nu = [0.0; NV];
                let mut nu_dot = [0.0; NV];
                nu.copy_from_slice(&meas.zeta[3..]);
                nu_dot.copy_from_slice(&rate[3..]);
                let (inertia, bias) = model
                    .joint_inverse_dynamics(&mut self.ws, &nu, &nu_dot)
                    .map_err(|_| ControlError::Model)?;
                inertia * (tddr - kvs) + bias
            }
        };
        for i in 0..NR {
            let robust = if s.boundary_layer > 0.0 {
                s.epsilon_m * (d.s[i] / s.boundary_layer).clamp(-1.0, 1.0)
            } else {
                s.epsilon_m * sgn(d.s[i])
            };
            d.tau_slow[i] = model_torque[i] + d.f_hat[i] - robust;
        }
        // Fast law, eq. 45 (errata): τ_f = −K L, L = [z − z̄; μ ż], z = q/μ².
        if let (Some(lqr), Some(sp)) = (torque_lqr, &sp) {
            if self.gain.is_none() || self.tick.is_multiple_of(lqr.update_every) {
                self.gain = Some(lqr_gain(sp, lqr, self.gain.as_ref())?);
            }
            let gain = self.gain.as_ref().expect("gain computed above");
            let mu2 = sp.mu * sp.mu;
            let z_bar = match lqr.manifold {
                Manifold::Equation8 => sp
                    .z_bar(&SVector::from(theta_dot), &SVector::from(d.tau_slow))
                    .ok_or(ControlError::Model)?,
                Manifold::Zero => SVector::<f64, NF>::zeros(),
            };
            let mut l = SVector::<f64, NX>::zeros();
            for j in 0..NF {
                l[j] = meas.zeta[3 + NR + j] / mu2 - z_bar[j];
                l[NF + j] = sp.mu * rate[3 + NR + j] / mu2;
            }
            let tf = -(gain.k * l);
            d.tau_fast.copy_from_slice(tf.as_slice());
        }
        for (t, (slow, fast)) in tau.iter_mut().zip(d.tau_slow.iter().zip(&d.tau_fast)) {
            *t = slow + fast;
        }
        self.last_tau = *tau;
        // ρ over the coming period under the held ρ̈ = u.
        for (i, &ui) in u.iter().enumerate() {
            self.offset[0][i] += s.period * (self.offset[1][i] + 0.5 * s.period * ui);
            self.offset[1][i] += s.period * ui;
        }
        self.tick += 1;
        Ok(d)
    }
}

impl<const NR: usize> Default for Diagnostics<NR> {
    fn default() -> Self {
        let z = [0.0; NR];
        Diagnostics {
            theta_d: z,
            theta_r: z,
            e: z,
            s: z,
            m_hat: 0.0,
            f_hat: z,
            theta_dot_r: z,
            theta_ddot_r: z,
            tau_slow: z,
            tau_fast: z,
        }
    }
}

fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The desired path, blended over `blend` seconds from rest at the initial joint angles
/// θ(0) onto it: θr = p θd + (1 − p) θ(0), p(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (zero rate and
/// acceleration at both ends), so the law does not start from a 1 rad error.
fn blended<const NR: usize>(
    t: f64,
    blend: f64,
    theta0: &[f64; NR],
) -> ([f64; NR], [f64; NR], [f64; NR]) {
    let (p, v, a) = desired::<NR>(t);
    if blend <= 0.0 || t >= blend {
        return (p, v, a);
    }
    let x = t / blend;
    let w = x * x * x * (10.0 - 15.0 * x + 6.0 * x * x);
    let w1 = 30.0 * x * x * (1.0 - x) * (1.0 - x) / blend;
    let w2 = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (blend * blend);
    let mut out = ([0.0; NR], [0.0; NR], [0.0; NR]);
    for i in 0..NR {
        let gap = p[i] - theta0[i];
        out.0[i] = theta0[i] + w * gap;
        out.1[i] = w * v[i] + w1 * gap;
        out.2[i] = w * a[i] + 2.0 * w1 * v[i] + w2 * gap;
    }
    out
}

/// The path plus the planned transition's offset δ.
fn shaped<const NR: usize>(t: f64, plan: &Transition) -> ([f64; NR], [f64; NR], [f64; NR]) {
    let (mut p, mut v, mut a) = desired::<NR>(t);
    for i in 0..NR {
        let (d, d1, d2) = plan.offset(i, t);
        p[i] += d;
        v[i] += d1;
        a[i] += d2;
    }
    (p, v, a)
}

/// The paper's path on the first two joints (zero on any others), as sinusoids.
fn sinusoidal_path(nr: usize) -> SinusoidalPath {
    let mut path = SinusoidalPath::paper();
    path.offset.resize(nr, 0.0);
    path.amplitude.resize(nr, 0.0);
    path.phase.resize(nr, 0.0);
    path
}

/// Plans the shaped start-up on the lowest `modes` held-joint frequencies of the model at the
/// nominal payload, taken halfway between θ(0) and where the transition joins the path.
fn plan_transition<
    M: GeneratedModel<N>,
    const N: usize,
    const NV: usize,
    const NR: usize,
    const NF: usize,
>(
    settings: &ControllerSettings<NR>,
    theta0: &[f64; NR],
    duration: f64,
    modes: usize,
    robust: bool,
) -> Result<Transition, ControlError> {
    let (end, _, _) = desired::<NR>(duration);
    let mid: [f64; NR] = std::array::from_fn(|i| 0.5 * (theta0[i] + end[i]));
    let model = JointSpaceModel::<M, N, NV, NR, NF>::new(settings.nominal_payload);
    let w = model
        .held_joint_frequencies(&mut JointSpaceWorkspace::default(), &mid)
        .map_err(|_| ControlError::Model)?;
    let path = sinusoidal_path(NR);
    Ok(Transition::plan(
        &path,
        theta0,
        duration,
        &w[..modes.min(NF)],
        robust,
    )?)
}

fn desired<const NR: usize>(t: f64) -> ([f64; NR], [f64; NR], [f64; NR]) {
    let (p, v, a) = paper_path(t);
    let mut out = ([0.0; NR], [0.0; NR], [0.0; NR]);
    let n = NR.min(2);
    out.0[..n].copy_from_slice(&p[..n]);
    out.1[..n].copy_from_slice(&v[..n]);
    out.2[..n].copy_from_slice(&a[..n]);
    out
}

/// One estimator update from the regression of `kind`, with the torque held over the last period.
#[allow(clippy::too_many_arguments)]
fn regress<M: GeneratedModel<N>, const N: usize, const NR: usize>(
    kind: Regression,
    est: &mut PayloadEstimator,
    b: &mut RegressionBuffers<N>,
    zeta: &[f64; N],
    rate: &[f64; N],
    acc: &[f64; N],
    tau: &[f64; NR],
) {
    let mut q = [0.0; N];
    q[3..3 + NR].copy_from_slice(tau);
    let (mut phi, mut eta) = ([0.0; N], [0.0; N]);
    let rows = regression_rows::<M, N>(kind, b, zeta, rate, acc, &q, &mut phi, &mut eta);
    est.update(&phi[..rows], &eta[..rows]);
}

fn lqr_gain<const NR: usize, const NF: usize, const NX: usize>(
    sp: &SingularPerturbation<NR, NF>,
    lqr: &LqrSettings,
    previous: Option<&CareSolution<NX, NR>>,
) -> Result<CareSolution<NX, NR>, RiccatiError> {
    let (a, b) = sp.fast_system::<NX>();
    care(&a, &b, lqr, previous)
}

/// The LQR gain of (A, B) with the diagonal weights of `lqr`, warm-started when possible.
fn care<const NX: usize, const NR: usize>(
    a: &SMatrix<f64, NX, NX>,
    b: &SMatrix<f64, NX, NR>,
    lqr: &LqrSettings,
    previous: Option<&CareSolution<NX, NR>>,
) -> Result<CareSolution<NX, NR>, RiccatiError> {
    let q = SMatrix::<f64, NX, NX>::from_fn(|i, j| if i == j { lqr.q[i] } else { 0.0 });
    let r = SMatrix::<f64, NR, NR>::from_fn(|i, j| if i == j { lqr.r[i] } else { 0.0 });
    match previous {
        Some(p) => solve_care_warm(a, b, &q, &r, p).or_else(|_| solve_care(a, b, &q, &r)),
        None => solve_care(a, b, &q, &r),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blend_starts_at_rest_and_joins_the_path() {
        let theta0 = [0.0, 0.0];
        let (p, v, _) = blended::<2>(0.0, 1.0, &theta0);
        assert_eq!((p, v), (theta0, [0.0, 0.0]));
        let h = 1e-6;
        for t in [0.2, 0.5, 0.9] {
            let (_, v0, a0) = blended::<2>(t, 1.0, &theta0);
            let (pp, vp, _) = blended::<2>(t + h, 1.0, &theta0);
            let (pm, vm, _) = blended::<2>(t - h, 1.0, &theta0);
            for i in 0..2 {
                assert!(((pp[i] - pm[i]) / (2.0 * h) - v0[i]).abs() < 1e-6);
                assert!(((vp[i] - vm[i]) / (2.0 * h) - a0[i]).abs() < 1e-5);
            }
        }
        assert_eq!(blended::<2>(1.5, 1.0, &theta0), desired::<2>(1.5));
    }
}
