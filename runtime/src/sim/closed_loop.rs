//! The sampled closed loop: the composite controller drives the full plant at the control
//! rate (zero-order hold) from what the sensors read, and the trajectory gains the
//! controller's columns, including the true lumped uncertainty f of eq. 30 that the network
//! approximates and the true tracking error (computed from the truth, for the record only).

use super::engine::{
    check_config, run_with, Control, Driver, Failure, Outcome, Progress, RunConfig, SimError,
};
use super::open_loop::OpenLoop;
use super::sensors::{SensorSettings, Sensors};
use super::vibration::{Vibration, VibrationMonitor};
use crate::control::composite::{CompositeController, Diagnostics, Measurement};
use crate::dynamics::joint_space::{JointSpaceModel, JointSpaceWorkspace};
use crate::dynamics::plant::{Disturbance, Plant};
use crate::model::deflection::{LinkDeflection, LinkPeak};
use crate::model::GeneratedModel;
use crate::numerics::integrator::State;
use nalgebra::SVector;

/// The controller as a simulation driver.
pub struct ClosedLoop<
    M,
    const N: usize,
    const NV: usize,
    const NR: usize,
    const NF: usize,
    const NX: usize,
> {
    controller: CompositeController<M, N, NV, NR, NF, NX>,
    sensors: Sensors<N>,
    true_payload: f64,
    disturbance: Disturbance,
    /// k_model / k_true of each mode: the truth's q̄ is the model's times it.
    compliance: [f64; NF],
    ws: JointSpaceWorkspace<N>,
    last: Diagnostics<NR>,
    deflection: LinkDeflection,
    peaks: Vec<LinkPeak>,
    monitor: VibrationMonitor,
}

impl<
        M: GeneratedModel<N>,
        const N: usize,
        const NV: usize,
        const NR: usize,
        const NF: usize,
        const NX: usize,
    > ClosedLoop<M, N, NV, NR, NF, NX>
{
    /// A closed loop around `controller` reading `plant` through `sensors`; the plant's
    /// payload, disturbance and stiffness are the truth of the record columns.
    pub fn new(
        controller: CompositeController<M, N, NV, NR, NF, NX>,
        plant: &Plant<M, N>,
        sensors: &SensorSettings,
        period: f64,
    ) -> Self {
        let deflection = LinkDeflection::new::<M, N>();
        let lengths = deflection
            .links()
            .iter()
            .map(|&l| M::LINK_LENGTHS[l])
            .collect();
        let first_mode = M::BASE + NR;
        let path_end = controller.settings().path.end();
        ClosedLoop {
            controller,
            sensors: Sensors::new::<M>(sensors),
            true_payload: plant.payload,
            disturbance: plant.disturbance,
            compliance: std::array::from_fn(|i| {
                M::STIFFNESS[first_mode + i] / plant.stiffness[first_mode + i]
            }),
            ws: JointSpaceWorkspace::default(),
            last: Diagnostics::default(),
            peaks: vec![LinkPeak::default(); deflection.flexible_links()],
            deflection,
            monitor: VibrationMonitor::new(lengths, NR, period, path_end),
        }
    }

    /// The controller's diagnostics of the last sample.
    pub fn last(&self) -> &Diagnostics<NR> {
        &self.last
    }

    /// f = ΔM̄rr θ̈r + ΔH̄rr θ̇r + ξ (eq. 30) at the true state, Δ = truth − estimate, and the
    /// true quasi-static modes q̄ = μ²z̄ (eq. 8) under the applied torque and disturbance; z̄ is
    /// K̃⁻¹ times terms free of K, so the true stiffness scales it by the compliance.
    fn lumped_uncertainty(
        &mut self,
        t: f64,
        y: &State<N>,
    ) -> Result<([f64; NR], [f64; NF]), Failure> {
        let theta: [f64; NR] = std::array::from_fn(|i| y.zeta[M::BASE + i]);
        let theta_dot: [f64; NR] = std::array::from_fn(|i| y.zeta_dot[M::BASE + i]);
        let truth = JointSpaceModel::<M, N, NV, NR, NF>::new(self.true_payload)
            .singular_perturbation(&mut self.ws, &theta, &theta_dot)
            .map_err(|_| Failure::SingularTruth)?;
        let estimate = JointSpaceModel::<M, N, NV, NR, NF>::new(self.last.m_hat)
            .singular_perturbation(&mut self.ws, &theta, &theta_dot)
            .map_err(|_| Failure::SingularTruth)?;
        let tddr = SVector::<f64, NR>::from(self.last.theta_ddot_r);
        let tdr = SVector::<f64, NR>::from(self.last.theta_dot_r);
        let f = (truth.m_rr - estimate.m_rr) * tddr + (truth.h_rr - estimate.h_rr) * tdr;
        let xi: [f64; NR] =
            std::array::from_fn(|i| self.disturbance.value(t, theta[i], theta_dot[i]));
        let tau_minus_xi = SVector::<f64, NR>::from_fn(|i, _| {
            self.last.tau_slow[i] + self.last.tau_fast[i] - xi[i]
        });
        let z_bar = truth
            .z_bar(&SVector::from(theta_dot), &tau_minus_xi)
            .ok_or(Failure::SingularTruth)?;
        let mu2 = truth.mu * truth.mu;
        Ok((
            std::array::from_fn(|i| f[i] + xi[i]),
            std::array::from_fn(|i| mu2 * z_bar[i] * self.compliance[i]),
        ))
    }

    /// |r_p(ζ) − r_p(ζ on the reference (the path once the start-up blend is over), undeflected)| (m).
    fn payload_error(&self, zeta: &[f64; N]) -> f64 {
        let mut rigid = *zeta;
        rigid[M::BASE..M::BASE + NR].copy_from_slice(&self.last.theta_r);
        rigid[M::BASE + NR..].fill(0.0);
        let p = M::payload_position(zeta, &M::trig(zeta));
        let d = M::payload_position(&rigid, &M::trig(&rigid));
        (p[0] - d[0]).hypot(p[1] - d[1])
    }
}

impl<
        M: GeneratedModel<N>,
        const N: usize,
        const NV: usize,
        const NR: usize,
        const NF: usize,
        const NX: usize,
    > Driver<N> for ClosedLoop<M, N, NV, NR, NF, NX>
{
    fn torques(&mut self, _k: usize, t: f64, y: &State<N>, tau: &mut [f64]) -> Result<(), Failure> {
        let read = self.sensors.measure(y);
        let meas = Measurement {
            zeta: &read.zeta,
            zeta_dot: &read.zeta_dot,
            zeta_ddot: None,
        };
        let mut out = [0.0; NR];
        self.last = self.controller.step(t, &meas, &mut out)?;
        tau.copy_from_slice(&out);
        self.deflection
            .peaks(&y.zeta[M::BASE + NR..], &mut self.peaks);
        self.monitor
            .sample(t, self.peaks.iter().map(|p| p.deflection), &out);
        Ok(())
    }

    fn counters(&self) -> Vec<(&'static str, u64)> {
        match self.controller.estimator() {
            Some(e) => vec![
                ("estimator_updates", e.updates),
                ("estimator_skipped_low_excitation", e.low_excitation),
                ("estimator_skipped_non_finite", e.non_finite),
                ("estimator_saturated", e.saturated),
                ("estimator_covariance_capped", e.covariance_capped),
                ("estimator_change_detections", e.detections),
            ],
            None => Vec::new(),
        }
    }

    fn marks(&self) -> Vec<(&'static str, Vec<f64>)> {
        match self.controller.estimator() {
            Some(e) if e.detects_changes() => {
                vec![("change_detections", self.controller.detections().to_vec())]
            }
            _ => Vec::new(),
        }
    }

    fn payload_changed(&mut self, payload: f64) {
        self.true_payload = payload;
    }

    fn vibration(&self) -> Option<Vibration> {
        Some(self.monitor.figures())
    }

    fn columns(&self) -> Vec<String> {
        let per_joint = |groups: &[&str]| -> Vec<String> {
            groups
                .iter()
                .flat_map(|g| (1..=NR).map(move |i| g.replace("{}", &i.to_string())))
                .collect()
        };
        let mut c = per_joint(&["theta{}_d", "theta{}_r", "e{}", "s{}"]);
        c.push("m_hat".into());
        c.extend(per_joint(&["f_hat{}", "f{}", "tau_slow{}", "tau_fast{}"]));
        c.extend(
            self.deflection
                .links()
                .iter()
                .map(|l| format!("w{}", l + 1)),
        );
        c.extend(
            M::COORDINATES[M::BASE + NR..]
                .iter()
                .map(|q| format!("{q}_residual")),
        );
        c.push("ep".into());
        c
    }

    fn values(&mut self, t: f64, y: &State<N>, out: &mut Vec<f64>) -> Result<(), Failure> {
        let (f, q_bar) = self.lumped_uncertainty(t, y)?;
        let d = self.last;
        // e is the truth's θ − θd; the controller's own e is of the measured θ.
        let e: [f64; NR] = std::array::from_fn(|i| y.zeta[M::BASE + i] - d.theta_d[i]);
        for group in [&d.theta_d, &d.theta_r, &e, &d.s] {
            out.extend_from_slice(group);
        }
        out.push(d.m_hat);
        for group in [&d.f_hat, &f, &d.tau_slow, &d.tau_fast] {
            out.extend_from_slice(group);
        }
        self.deflection
            .peaks(&y.zeta[M::BASE + NR..], &mut self.peaks);
        out.extend(self.peaks.iter().map(|p| p.deflection));
        let residual: [f64; NF] = std::array::from_fn(|i| y.zeta[M::BASE + NR + i] - q_bar[i]);
        out.extend_from_slice(&residual);
        let ep = self.payload_error(&y.zeta);
        out.push(ep);
        self.deflection.peaks(&residual, &mut self.peaks);
        self.monitor
            .row(ep, self.peaks.iter().map(|p| p.deflection));
        Ok(())
    }
}

/// Runs a configuration on model `M` (N coordinates, NR joints, NF modes, NV = NR + NF,
/// NX = 2·NF): open loop, or closed by the composite controller. The dimensions are derived
/// from the generated crate by `generated_model!`; call this
/// through `catalog::AnyModel::run`.
pub fn run<
    M: GeneratedModel<N>,
    const N: usize,
    const NV: usize,
    const NR: usize,
    const NF: usize,
    const NX: usize,
>(
    config: &RunConfig,
    progress: Progress,
) -> Result<Outcome, SimError> {
    check_config::<M, N>(config)?;
    let plant = Plant::<M, N>::with_stiffness_scale(
        config.payload,
        &config.damping,
        &config.stiffness_scale,
        config.disturbance,
    );
    match &config.control {
        Control::OpenLoop(input) => run_with(config, &plant, &mut OpenLoop(input), progress),
        Control::Composite(settings) => {
            // A ζ(0) of the wrong length is refused by `run_with` before the first step.
            let mut zeta0 = [0.0; N];
            if config.zeta.len() == N {
                zeta0.copy_from_slice(&config.zeta);
            }
            let controller = CompositeController::<M, N, NV, NR, NF, NX>::new(
                (**settings).clone(),
                &zeta0,
                &config.torque_limit,
            )
            .map_err(|e| SimError::at(0.0, e))?;
            let mut driver = ClosedLoop::new(
                controller,
                &plant,
                &config.sensors,
                1.0 / config.control_rate,
            );
            run_with(config, &plant, &mut driver, progress)
        }
    }
}
