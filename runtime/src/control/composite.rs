//! The composite controller τ = τ̄ + τ_f of the paper's eq. 7: the slow law of eq. 35 on the
//! joint-space model at the estimated payload, an RBF network with a robust term, and an LQR
//! on the fast subsystem (eqs. 43–45, errata of docs/model.md §5 applied), re-solved as the
//! configuration moves.
//!
//! It sees only what a real controller has: measured ζ (and measured ζ̇ when the scenario
//! models rate sensors) and the time; rates and accelerations otherwise come from cascaded
//! tracking differentiators. Any model: the base coordinates, joints and modes are the
//! generated crate's; an all-rigid arm has no fast subsystem and refuses the LQR.

use super::payload_estimator::{
    regression_rows, PayloadEstimator, Regression, RegressionBuffers, UpdateStatus,
};
use super::rbf_network::{RbfLayout, RbfNetwork};
use super::settings::{
    saturate, ControllerSettings, InverseDynamics, LqrSettings, Manifold, Startup,
};
use super::tracking_differentiator::{CascadedTd, TdError};
use crate::dynamics::joint_space::{JointSpaceModel, JointSpaceWorkspace, SingularPerturbation};
use crate::model::GeneratedModel;
use crate::numerics::riccati::{solve_care, solve_care_warm, CareSolution, RiccatiError};
use nalgebra::{SMatrix, SVector};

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
    /// Settings sized for another model.
    #[error("{field}: needs {expected} values for this model, got {got}")]
    Dimensions {
        /// The setting.
        field: &'static str,
        /// Values the model needs.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// A tracking differentiator that cannot run at the control period.
    #[error("tracking differentiator: {0}")]
    Td(#[from] TdError),
    /// A setting the model cannot support.
    #[error("{0}")]
    Unsupported(&'static str),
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

/// θ, θ̇, θ̈ of a path or reference at one instant, one entry per joint.
type Triple<const NR: usize> = ([f64; NR], [f64; NR], [f64; NR]);

/// The composite controller for model `M` with N = BASE + NV coordinates, NV = NR + NF (NR
/// joints, NF modal coordinates) and a fast state of NX = 2·NF; the dimensions come from the
/// generated crate through `catalog::ControllerOf<M>`.
pub struct CompositeController<
    M,
    const N: usize,
    const NV: usize,
    const NR: usize,
    const NF: usize,
    const NX: usize,
> {
    settings: ControllerSettings,
    lambda: [f64; NR],
    kv: [f64; NR],
    tds: Vec<CascadedTd>,
    estimator: Option<(Regression, PayloadEstimator)>,
    network: Option<RbfNetwork<NR>>,
    network_input: Vec<f64>,
    gain: Option<CareSolution<NX, NR>>,
    ws: JointSpaceWorkspace<N>,
    buffers: RegressionBuffers<N>,
    detections: Vec<f64>,
    tick: usize,
    last_tau: [f64; NR],
    /// The actuators' torque limits (N·m per joint, `plant.torque_limit`; infinite: none): the
    /// command is clamped to them, the estimator regresses on the clamped torque and the
    /// network does not adapt further into a saturated joint's limit.
    torque_limit: [f64; NR],
    theta0: [f64; NR],
    _model: std::marker::PhantomData<M>,
}

/// One entry per joint, or the dimension error naming `field`.
fn per_joint<const NR: usize>(field: &'static str, v: &[f64]) -> Result<[f64; NR], ControlError> {
    v.try_into().map_err(|_| ControlError::Dimensions {
        field,
        expected: NR,
        got: v.len(),
    })
}

/// Checks the settings' sizes and options against the model.
fn check_settings<M: GeneratedModel<N>, const N: usize, const NR: usize, const NF: usize>(
    settings: &ControllerSettings,
) -> Result<(), ControlError> {
    let sized = |field, expected, got| {
        if expected == got {
            Ok(())
        } else {
            Err(ControlError::Dimensions {
                field,
                expected,
                got,
            })
        }
    };
    sized("td", NR, settings.td.len())?;
    if let Some(n) = settings.path.joints() {
        sized("path", NR, n)?;
    }
    if let Some(lqr) = &settings.lqr {
        if NF == 0 {
            return Err(ControlError::Unsupported(
                "the LQR acts on the modal coordinates and this model has none (all-rigid); disable it",
            ));
        }
        sized("lqr.q", 2 * NF, lqr.q.len())?;
        sized("lqr.r", NR, lqr.r.len())?;
    }
    if let Some((kind, _)) = &settings.estimator {
        if kind.uses_momentum() && !M::FREE_FLOATING {
            return Err(ControlError::Unsupported(
                "the momentum regression needs a free-floating base; use the equations of motion (wrlsm)",
            ));
        }
    }
    Ok(())
}

impl<
        M: GeneratedModel<N>,
        const N: usize,
        const NV: usize,
        const NR: usize,
        const NF: usize,
        const NX: usize,
    > CompositeController<M, N, NV, NR, NF, NX>
{
    /// A controller at rest at ζ(0) (the differentiators start at the first measurement) whose
    /// actuators saturate at `torque_limit` (one per joint, or empty for none).
    pub fn new(
        settings: ControllerSettings,
        zeta0: &[f64; N],
        torque_limit: &[f64],
    ) -> Result<Self, ControlError> {
        assert!(
            N == M::BASE + NV && NV == NR + NF && NR == M::JOINTS && NF == M::MODES && NX == 2 * NF,
            "controller dimensions (derived by generated_model!)"
        );
        let lambda = per_joint("lambda", &settings.lambda)?;
        let kv = per_joint("kv", &settings.kv)?;
        let torque_limit = if torque_limit.is_empty() {
            [f64::INFINITY; NR]
        } else {
            per_joint("torque_limit", torque_limit)?
        };
        check_settings::<M, N, NR, NF>(&settings)?;
        let base = M::BASE;
        let mut tds = Vec::with_capacity(N);
        for (i, &z) in zeta0.iter().enumerate() {
            let k = if (base..base + NR).contains(&i) {
                i - base
            } else {
                0
            };
            let mut td = CascadedTd::new(settings.td[k], settings.period)?;
            td.reset(z, 0.0, 0.0);
            tds.push(td);
        }
        let estimator = settings
            .estimator
            .clone()
            .map(|(kind, s)| (kind, PayloadEstimator::new(s)));
        let buffers = RegressionBuffers::new(
            estimator
                .as_ref()
                .map_or(Regression::Momentum, |(kind, _)| *kind),
        );
        // Network input x = (θ0, θ1, …, θn) on a free-floating base (eq. 32), the joint angles
        // alone on a fixed one.
        let inputs = usize::from(M::FREE_FLOATING) + NR;
        let network = settings.network.as_ref().map(|n| {
            RbfNetwork::new(
                RbfLayout::seeded(n.units, inputs, n.centre_range, n.width_range, n.seed),
                n.gamma,
            )
        });
        let theta0: [f64; NR] = std::array::from_fn(|i| zeta0[base + i]);
        Ok(CompositeController {
            settings,
            lambda,
            kv,
            tds,
            estimator,
            network,
            network_input: vec![0.0; inputs],
            gain: None,
            ws: JointSpaceWorkspace::default(),
            buffers,
            // Room for many detections, so that a detection does not allocate in a step.
            detections: Vec::with_capacity(64),
            tick: 0,
            last_tau: [0.0; NR],
            torque_limit,
            theta0,
            _model: std::marker::PhantomData,
        })
    }

    /// The payload estimator with its counters (None for a frozen estimate).
    pub fn estimator(&self) -> Option<&PayloadEstimator> {
        self.estimator.as_ref().map(|(_, e)| e)
    }

    /// The settings it runs with.
    pub fn settings(&self) -> &ControllerSettings {
        &self.settings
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
        let (rate, acc) = self.rates(meas);
        if self.tick.is_multiple_of(self.settings.estimator_every) {
            self.estimate(t, meas.zeta, &rate, &acc);
        }
        let m_hat = self.payload_estimate();
        let path = self.path(t);
        let reference = match self.settings.startup {
            Startup::Blend { duration } => blended(&path, t, duration, &self.theta0),
            Startup::None => path,
        };
        let base = M::BASE;
        let theta: [f64; NR] = std::array::from_fn(|i| meas.zeta[base + i]);
        let theta_dot: [f64; NR] = std::array::from_fn(|i| rate[base + i]);
        let mut d = self.sliding(&path, &reference, &theta, &theta_dot, m_hat);
        let model = JointSpaceModel::<M, N, NV, NR, NF>::new(m_hat);
        // The slow and fast subsystems, formed only when the slow law or eq. 45 needs them.
        let sp = if self.settings.inverse_dynamics == InverseDynamics::Slow
            || self.settings.lqr.is_some()
        {
            Some(
                model
                    .singular_perturbation(&mut self.ws, &theta, &theta_dot)
                    .map_err(|_| ControlError::Model)?,
            )
        } else {
            None
        };
        self.compensate(meas.zeta, &mut d);
        let model_torque = self.model_torque(&model, sp.as_ref(), meas.zeta, &rate, &d)?;
        let s = &self.settings;
        for i in 0..NR {
            let robust = if s.boundary_layer > 0.0 {
                s.epsilon_m * (d.s[i] / s.boundary_layer).clamp(-1.0, 1.0)
            } else {
                s.epsilon_m * sgn(d.s[i])
            };
            d.tau_slow[i] = model_torque[i] + d.f_hat[i] - robust;
        }
        if let Some(sp) = &sp {
            self.fast_torque(sp, meas.zeta, &rate, &theta_dot, &mut d)?;
        }
        for (t, (slow, fast)) in tau.iter_mut().zip(d.tau_slow.iter().zip(&d.tau_fast)) {
            *t = slow + fast;
        }
        saturate(tau, &self.torque_limit, |_| {});
        self.last_tau = *tau;
        self.tick += 1;
        Ok(d)
    }

    /// Rates (measured or from the TDs) and TD accelerations of every coordinate.
    fn rates(&mut self, meas: &Measurement<N>) -> ([f64; N], [f64; N]) {
        let mut rate = [0.0; N];
        let mut acc = [0.0; N];
        for i in 0..N {
            let (_, r, a) = self.tds[i].update(meas.zeta[i]);
            rate[i] = if self.settings.measured_rates {
                meas.zeta_dot[i]
            } else {
                r
            };
            acc[i] = a;
        }
        if let Some(exact) = meas.zeta_ddot {
            acc = *exact;
        }
        (rate, acc)
    }

    /// One estimator update from the torque applied over the last period.
    fn estimate(&mut self, t: f64, zeta: &[f64; N], rate: &[f64; N], acc: &[f64; N]) {
        let Some((kind, est)) = &mut self.estimator else {
            return;
        };
        let mut q = [0.0; N];
        q[M::BASE..M::BASE + NR].copy_from_slice(&self.last_tau);
        let (mut phi, mut eta) = ([0.0; N], [0.0; N]);
        let rows = regression_rows::<M, N>(
            *kind,
            &mut self.buffers,
            zeta,
            rate,
            acc,
            &q,
            &mut phi,
            &mut eta,
        );
        if rows > 0
            && est.update_checked(&phi[..rows], &eta[..rows]) == UpdateStatus::ChangeDetected
        {
            self.buffers.forget();
            self.detections.push(t);
        }
    }

    /// Times (s) at which the estimator detected a payload change.
    pub fn detections(&self) -> &[f64] {
        &self.detections
    }

    /// θd, θ̇d, θ̈d of the path at `t`.
    fn path(&self, t: f64) -> Triple<NR> {
        let mut p = ([0.0; NR], [0.0; NR], [0.0; NR]);
        self.settings.path.evaluate(t, &mut p.0, &mut p.1, &mut p.2);
        p
    }

    /// e, s = ė + Λe, θ̇r and θ̈r against the reference (eq. 20); e is logged against the path.
    fn sliding(
        &self,
        path: &Triple<NR>,
        reference: &Triple<NR>,
        theta: &[f64; NR],
        theta_dot: &[f64; NR],
        m_hat: f64,
    ) -> Diagnostics<NR> {
        let mut d = Diagnostics::<NR> {
            theta_d: path.0,
            theta_r: reference.0,
            m_hat,
            ..Default::default()
        };
        for i in 0..NR {
            d.e[i] = theta[i] - path.0[i];
            let e = theta[i] - reference.0[i];
            let e_dot = theta_dot[i] - reference.1[i];
            d.s[i] = e_dot + self.lambda[i] * e;
            d.theta_dot_r[i] = reference.1[i] - self.lambda[i] * e;
            d.theta_ddot_r[i] = reference.2[i] - self.lambda[i] * e_dot;
        }
        d
    }

    /// The network's f̂ at the measured angles, then one adaptation step on s (eqs. 32–37).
    fn compensate(&mut self, zeta: &[f64; N], d: &mut Diagnostics<NR>) {
        let Some(net) = &mut self.network else {
            return;
        };
        let first = M::BASE - usize::from(M::FREE_FLOATING);
        let inputs = self.network_input.len();
        self.network_input
            .copy_from_slice(&zeta[first..first + inputs]);
        let f = net.output(&self.network_input);
        d.f_hat.copy_from_slice(&f);
        net.adapt(
            &unwound(&d.s, &self.last_tau, &self.torque_limit),
            self.settings.period,
        );
    }

    /// Eq. 35 on the slow model, or on the full joint-space model at the measured modes with
    /// Kv acting in acceleration space (θ̈ = θ̈r − Kv s).
    fn model_torque(
        &mut self,
        model: &JointSpaceModel<M, N, NV, NR, NF>,
        sp: Option<&SingularPerturbation<NR, NF>>,
        zeta: &[f64; N],
        rate: &[f64; N],
        d: &Diagnostics<NR>,
    ) -> Result<SVector<f64, NR>, ControlError> {
        let tdr = SVector::<f64, NR>::from(d.theta_dot_r);
        let tddr = SVector::<f64, NR>::from(d.theta_ddot_r);
        let kvs = SVector::<f64, NR>::from_fn(|i, _| self.kv[i] * d.s[i]);
        match (self.settings.inverse_dynamics, sp) {
            (InverseDynamics::Slow, Some(sp)) => Ok(sp.m_rr * tddr + sp.h_rr * tdr - kvs),
            (InverseDynamics::Slow, None) => unreachable!("the slow law forms the slow model"),
            (InverseDynamics::Full, _) => {
                let mut nu = [0.0; NV];
                let mut nu_dot = [0.0; NV];
                nu.copy_from_slice(&zeta[M::BASE..]);
                nu_dot.copy_from_slice(&rate[M::BASE..]);
                let (inertia, bias) = model
                    .joint_inverse_dynamics(&mut self.ws, &nu, &nu_dot)
                    .map_err(|_| ControlError::Model)?;
                Ok(inertia * (tddr - kvs) + bias)
            }
        }
    }

    /// Fast law, eq. 45 (errata): τ_f = −K L, L = [z − z̄; μ ż], z = q/μ².
    fn fast_torque(
        &mut self,
        sp: &SingularPerturbation<NR, NF>,
        zeta: &[f64; N],
        rate: &[f64; N],
        theta_dot: &[f64; NR],
        d: &mut Diagnostics<NR>,
    ) -> Result<(), ControlError> {
        let Some(lqr) = &self.settings.lqr else {
            return Ok(());
        };
        if self.gain.is_none() || self.tick.is_multiple_of(lqr.update_every) {
            self.gain = Some(lqr_gain(sp, lqr, self.gain.as_ref())?);
        }
        let gain = self.gain.as_ref().expect("gain computed above");
        let mu2 = sp.mu * sp.mu;
        let z_bar = match lqr.manifold {
            Manifold::Equation8 => sp
                .z_bar(&SVector::from(*theta_dot), &SVector::from(d.tau_slow))
                .ok_or(ControlError::Model)?,
            Manifold::Zero => SVector::<f64, NF>::zeros(),
        };
        let first_mode = M::BASE + NR;
        let mut l = SVector::<f64, NX>::zeros();
        for j in 0..NF {
            l[j] = zeta[first_mode + j] / mu2 - z_bar[j];
            l[NF + j] = sp.mu * rate[first_mode + j] / mu2;
        }
        let tf = -(gain.k * l);
        d.tau_fast.copy_from_slice(tf.as_slice());
        Ok(())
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

/// The path blended over `blend` seconds from rest at the initial joint angles θ(0) onto it:
/// θr = p θd + (1 − p) θ(0), p(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (zero rate and acceleration at both
/// ends), so the law does not start from the path's initial error.
fn blended<const NR: usize>(
    path: &Triple<NR>,
    t: f64,
    blend: f64,
    theta0: &[f64; NR],
) -> Triple<NR> {
    let (p, v, a) = path;
    if blend <= 0.0 || t >= blend {
        return *path;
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

fn lqr_gain<const NR: usize, const NF: usize, const NX: usize>(
    sp: &SingularPerturbation<NR, NF>,
    lqr: &LqrSettings,
    previous: Option<&CareSolution<NX, NR>>,
) -> Result<CareSolution<NX, NR>, RiccatiError> {
    let (a, b) = sp.fast_system::<NX>();
    let q = SMatrix::<f64, NX, NX>::from_fn(|i, j| if i == j { lqr.q[i] } else { 0.0 });
    let r = SMatrix::<f64, NR, NR>::from_fn(|i, j| if i == j { lqr.r[i] } else { 0.0 });
    match previous {
        Some(p) => solve_care_warm(&a, &b, &q, &r, p).or_else(|_| solve_care(&a, &b, &q, &r)),
        None => solve_care(&a, &b, &q, &r),
    }
}

/// The sliding errors the network adapts on, by conditional integration: a joint whose last
/// command `tau` was held at its limit does not adapt further into it (Ŵ̇ = −γφs raises f̂ᵢ,
/// and with it τᵢ, when sᵢ < 0).
fn unwound<const NR: usize>(s: &[f64; NR], tau: &[f64; NR], limit: &[f64; NR]) -> [f64; NR] {
    std::array::from_fn(|i| {
        let at_upper = tau[i] >= limit[i] && s[i] < 0.0;
        let at_lower = tau[i] <= -limit[i] && s[i] > 0.0;
        if at_upper || at_lower {
            0.0
        } else {
            s[i]
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine(t: f64) -> Triple<2> {
        let w = 0.7;
        (
            [(w * t).sin(), 0.5],
            [w * (w * t).cos(), 0.0],
            [-w * w * (w * t).sin(), 0.0],
        )
    }

    #[test]
    fn blend_starts_at_rest_and_joins_the_path() {
        let theta0 = [0.2, -0.1];
        let at = |t: f64| blended::<2>(&sine(t), t, 1.0, &theta0);
        let (p, v, _) = at(0.0);
        assert_eq!((p, v), (theta0, [0.0, 0.0]));
        let h = 1e-6;
        for t in [0.2, 0.5, 0.9] {
            let (_, v0, a0) = at(t);
            let (pp, vp, _) = at(t + h);
            let (pm, vm, _) = at(t - h);
            for i in 0..2 {
                assert!(((pp[i] - pm[i]) / (2.0 * h) - v0[i]).abs() < 1e-6);
                assert!(((vp[i] - vm[i]) / (2.0 * h) - a0[i]).abs() < 1e-5);
            }
        }
        assert_eq!(at(1.5), sine(1.5));
    }

    #[test]
    fn a_saturated_joint_adapts_only_out_of_its_limit() {
        let s = [-1.0, 1.0, -1.0, 1.0, 0.5];
        // Upper limit: s < 0 would raise τ, s > 0 lowers it; lower limit the reverse.
        let limit = [2.0; 5];
        let tau = [2.0, 2.0, -2.0, -2.0, 1.9];
        assert_eq!(unwound(&s, &tau, &limit), [0.0, 1.0, -1.0, 0.0, 0.5]);
    }
}
