//! The sampled closed loop: the composite controller drives the full plant at the control
//! rate (zero-order hold), and the trajectory gains the controller's columns, including the
//! true lumped uncertainty f of eq. 30 that the network approximates (computed from the
//! truth, for the record only).

use super::engine::{run_with, Control, Driver, Failure, Outcome, Progress, RunConfig, SimError};
use super::open_loop::OpenLoop;
use crate::control::composite::{CompositeController, Diagnostics, Measurement};
use crate::dynamics::joint_space::{JointSpaceModel, JointSpaceWorkspace};
use crate::dynamics::plant::{Disturbance, Plant};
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
    true_payload: f64,
    disturbance: Disturbance,
    ws: JointSpaceWorkspace<N>,
    last: Diagnostics<NR>,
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
    /// A closed loop around `controller` on a plant with the given truth.
    pub fn new(
        controller: CompositeController<M, N, NV, NR, NF, NX>,
        true_payload: f64,
        disturbance: Disturbance,
    ) -> Self {
        ClosedLoop {
            controller,
            true_payload,
            disturbance,
            ws: JointSpaceWorkspace::default(),
            last: Diagnostics::default(),
        }
    }

    /// The controller's diagnostics of the last sample.
    pub fn last(&self) -> &Diagnostics<NR> {
        &self.last
    }

    /// f = ΔM̄rr θ̈r + ΔH̄rr θ̇r + ξ (eq. 30) at the true state, Δ = truth − estimate.
    fn lumped_uncertainty(&mut self, t: f64, y: &State<N>) -> Result<[f64; NR], Failure> {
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
        Ok(std::array::from_fn(|i| {
            f[i] + self.disturbance.value(t, theta[i], theta_dot[i])
        }))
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
        let meas = Measurement {
            zeta: &y.zeta,
            zeta_dot: &y.zeta_dot,
            zeta_ddot: None,
        };
        let mut out = [0.0; NR];
        self.last = self.controller.step(t, &meas, &mut out)?;
        tau.copy_from_slice(&out);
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
        c
    }

    fn values(&mut self, t: f64, y: &State<N>, out: &mut Vec<f64>) -> Result<(), Failure> {
        let f = self.lumped_uncertainty(t, y)?;
        let d = self.last;
        for group in [&d.theta_d, &d.theta_r, &d.e, &d.s] {
            out.extend_from_slice(group);
        }
        out.push(d.m_hat);
        for group in [&d.f_hat, &f, &d.tau_slow, &d.tau_fast] {
            out.extend_from_slice(group);
        }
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
    let plant = Plant::<M, N>::new(config.payload, &config.damping, config.disturbance);
    match &config.control {
        Control::OpenLoop(input) => run_with(config, &plant, &mut OpenLoop(input), progress),
        Control::Composite(settings) => {
            // A ζ(0) of the wrong length is refused by `run_with` before the first step.
            let mut zeta0 = [0.0; N];
            if config.zeta.len() == N {
                zeta0.copy_from_slice(&config.zeta);
            }
            let controller =
                CompositeController::<M, N, NV, NR, NF, NX>::new((**settings).clone(), &zeta0)
                    .map_err(|e| SimError::at(0.0, e))?;
            let mut driver = ClosedLoop::new(controller, config.payload, config.disturbance);
            run_with(config, &plant, &mut driver, progress)
        }
    }
}
