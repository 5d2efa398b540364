//! The sampled closed loop: the composite controller drives the full plant at the control
//! rate (zero-order hold), and the trajectory gains the controller's columns, including the
//! true lumped uncertainty f of eq. 30 that the network approximates (computed from the
//! truth, for the record only).

use crate::control::composite::{CompositeController, Diagnostics, Measurement};
use crate::integrator::State;
use crate::joint_space::{JointSpaceModel, JointSpaceWorkspace};
use crate::model::GeneratedModel;
use crate::plant::{Disturbance, Plant};
use crate::scenario::Scenario;
use crate::simulate::{run_with, Driver, Outcome, Progress, SimError};
use nalgebra::SVector;
use std::fmt::Write as _;

/// The controller as a simulation driver.
pub struct ClosedLoop<
    M,
    const N: usize,
    const NV: usize,
    const NR: usize,
    const NF: usize,
    const NX: usize,
    const NA: usize,
> {
    controller: CompositeController<M, N, NV, NR, NF, NX, NA>,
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
        const NA: usize,
    > ClosedLoop<M, N, NV, NR, NF, NX, NA>
{
    /// A closed loop around `controller` on a plant with the given truth.
    pub fn new(
        controller: CompositeController<M, N, NV, NR, NF, NX, NA>,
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
    fn lumped_uncertainty(&mut self, t: f64, y: &State<N>) -> Result<[f64; NR], SimError> {
        let theta: [f64; NR] = std::array::from_fn(|i| y.zeta[3 + i]);
        let theta_dot: [f64; NR] = std::array::from_fn(|i| y.zeta_dot[3 + i]);
        let truth = JointSpaceModel::<M, N, NV, NR, NF>::new(self.true_payload)
            .singular_perturbation(&mut self.ws, &theta, &theta_dot);
        let estimate = JointSpaceModel::<M, N, NV, NR, NF>::new(self.last.m_hat)
            .singular_perturbation(&mut self.ws, &theta, &theta_dot);
        let singular = |_| SimError::Failed {
            time: t,
            message: "the joint-space model is singular at the true state".into(),
        };
        let (truth, estimate) = (truth.map_err(singular)?, estimate.map_err(singular)?);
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
        const NA: usize,
    > Driver<N> for ClosedLoop<M, N, NV, NR, NF, NX, NA>
{
    fn torques(
        &mut self,
        _k: usize,
        t: f64,
        y: &State<N>,
        tau: &mut [f64],
    ) -> Result<(), SimError> {
        let meas = Measurement {
            zeta: &y.zeta,
            zeta_dot: &y.zeta_dot,
            zeta_ddot: None,
        };
        let mut out = [0.0; NR];
        self.last = self
            .controller
            .step(t, &meas, &mut out)
            .map_err(|e| SimError::Failed {
                time: t,
                message: e.to_string(),
            })?;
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
            ],
            None => Vec::new(),
        }
    }

    fn columns(&self) -> String {
        let mut c = String::new();
        for group in ["theta{}_d", "theta{}_r", "e{}", "s{}"] {
            for i in 1..=NR {
                let _ = write!(c, ",{}", group.replace("{}", &i.to_string()));
            }
        }
        c.push_str(",m_hat");
        for group in ["f_hat{}", "f{}", "tau_slow{}", "tau_fast{}"] {
            for i in 1..=NR {
                let _ = write!(c, ",{}", group.replace("{}", &i.to_string()));
            }
        }
        c
    }

    fn values(&mut self, t: f64, y: &State<N>, out: &mut String) -> Result<(), SimError> {
        let f = self.lumped_uncertainty(t, y)?;
        let d = self.last;
        for v in d
            .theta_d
            .iter()
            .chain(&d.theta_r)
            .chain(&d.e)
            .chain(&d.s)
            .chain(std::iter::once(&d.m_hat))
        {
            let _ = write!(out, ",{v:?}");
        }
        for v in d
            .f_hat
            .iter()
            .chain(&f)
            .chain(&d.tau_slow)
            .chain(&d.tau_fast)
        {
            let _ = write!(out, ",{v:?}");
        }
        Ok(())
    }
}

/// Runs a closed-loop scenario on model `M` (free-floating, NR joints, NF modes, NX = 2·NF).
pub fn run_closed<
    M: GeneratedModel<N>,
    const N: usize,
    const NV: usize,
    const NR: usize,
    const NF: usize,
    const NX: usize,
    const NA: usize,
>(
    sc: &Scenario,
    progress: Progress,
) -> Result<Outcome, SimError> {
    let settings = sc
        .controller_settings::<NR>(NF)?
        .ok_or_else(|| sc.error("controller", "missing [controller]"))?;
    let plant = Plant::<M, N>::new(sc.payload, &sc.damping, sc.disturbance);
    let mut zeta0 = [0.0; N];
    if !sc.zeta.is_empty() {
        sc.check_model(N, NR, NF, &M::COORDINATES)?;
        zeta0.copy_from_slice(&sc.zeta);
    }
    let controller = CompositeController::<M, N, NV, NR, NF, NX, NA>::new(settings, &zeta0)
        .map_err(|e| SimError::Failed {
            time: 0.0,
            message: e.to_string(),
        })?;
    let mut driver = ClosedLoop::new(controller, sc.payload, sc.disturbance);
    run_with(sc, &plant, &mut driver, progress)
}
