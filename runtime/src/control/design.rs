//! Controller settings designed from the model (`[controller] design = "from-model"`,
//! docs/model.md §9): the path, the held-joint and free modes along it and the joint inertias
//! turn into the slow loop's bandwidth, the law, the gains, the sample-rate bound, the TD, the
//! LQR weights and the estimator's excitation threshold. Explicit scenario values override.

use super::path::Path;
use super::settings::InverseDynamics;
use super::tracking_differentiator::{CascadeParams, TdParams};
use crate::dynamics::joint_space::{JointSpaceModel, JointSpaceWorkspace};
use crate::dynamics::plant::PlantError;
use crate::model::mode_convergence::{Converged, Joints, ModeConvergence};
use crate::model::GeneratedModel;
use crate::numerics::riccati::solve_care;
use nalgebra::{DMatrix, SMatrix};
use serde::Serialize;

/// Configurations along the path the design samples.
pub const PATH_SAMPLES: usize = 64;
/// Time-scale separation ω₁/ω_c the singular-perturbation split needs to be trusted (below
/// it the slow model's quasi-static modes do not hold and the law inverts the full model).
pub const SEPARATION: f64 = 3.0;
/// Sampled velocity loop: G·T/J_hf ≤ this (discrete pole 1 − GT/J ≥ 0.5, the zero-order-hold
/// limit is 2; docs/model.md §6).
pub const HOLD_MARGIN: f64 = 0.5;
/// Fastest retained mode per sample under the full law: ω_max·T ≤ this (it cancels the modes'
/// reaction from sampled measurements; 0.35–0.4 went unstable on the EI × 100 arm, 0.08 did not).
pub const MODE_PER_SAMPLE: f64 = 0.1;
/// The same under the slow law, which feeds no modal measurement back except through the LQR
/// (the fast poles the LQR places count here too).
pub const SLOW_MODE_PER_SAMPLE: f64 = 0.2;
/// The full law's acceleration gain per sample: Kv·T (the improved profile's 0.4).
pub const FULL_GAIN_PER_SAMPLE: f64 = 0.4;
/// Damping ratio the LQR gives the least damped fast mode at the start configuration.
pub const LQR_DAMPING: f64 = 0.03;
/// The excitation threshold as a fraction of the regressor's scale on the path.
pub const EXCITATION_FRACTION: f64 = 1e-6;

/// What the design needs besides the model.
#[derive(Clone, Debug)]
pub struct DesignRequest<'a> {
    /// The payload mass the controller starts from (kg).
    pub nominal_payload: f64,
    /// The desired path.
    pub path: &'a Path,
    /// Joints of the path.
    pub joints: usize,
    /// The scenario file's duration (s), before any shortening: the path is sampled over it.
    pub duration: f64,
    /// Control period of the scenario (s).
    pub period: f64,
}

/// The designed settings and the figures they came from (written to summary.json).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Design {
    /// μ = (min kᵢⱼ)^(−1/2) of the singular-perturbation split (eqs. 5–11).
    pub mu: f64,
    /// The path's frequency: max over joints of RMS(θ̈d)/RMS(θ̇d) (rad/s).
    pub omega_path: f64,
    /// Lowest held-joint mode along the path at the nominal payload (rad/s).
    pub omega_first_mode: f64,
    /// Highest held-joint or free (joints unactuated) mode along the path (rad/s), from
    /// `dynamics::modal_analysis` (faer).
    pub omega_max_mode: f64,
    /// Slow-loop bandwidth ω_c = √(ω_path ω₁) (rad/s).
    pub omega_slow: f64,
    /// ω₁/ω_c, the time-scale separation singular perturbation assumes.
    pub separation: f64,
    /// The law: `slow` (paper eq. 35 on the slow subsystem) or `full`.
    pub inverse_dynamics: &'static str,
    /// Λ per joint (rad/s).
    pub lambda: Vec<f64>,
    /// Kv per joint (torque gain N·m·s/rad for `slow`, acceleration gain 1/s for `full`).
    pub kv: Vec<f64>,
    /// Lowest control rate these gains allow (Hz).
    pub min_control_rate: f64,
    /// TD h0 of both stages (s) and r of stage 1 and 2.
    pub td_h0: f64,
    /// TD r of the stage giving θ̇ and of the stage giving θ̈.
    pub td_r: [f64; 2],
    /// Diagonal of the LQR's Q (L = [z − z̄; μż]): K̃ and N̄ff⁻¹, the fast energy.
    pub lqr_q: Vec<f64>,
    /// Diagonal of R: ρ·N̄rr, ρ set for the damping target.
    pub lqr_r: Vec<f64>,
    /// The estimator's excitation threshold (regressor units squared).
    pub min_excitation: f64,
    /// Whether the frequencies behind ω₁ and ω_max are converged in the mode count.
    pub mode_convergence: DesignConvergence,
}

/// The model's lowest held and highest held and free frequencies at θ = 0, where the
/// generator computes its reference with more modes (docs/model.md §1.8), against it: the
/// design fits the model as truncated, and says when that differs from the arm.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DesignConvergence {
    /// Modes per flexible link of the reference.
    pub reference_modes_per_link: usize,
    /// Relative difference above which a frequency is unconverged.
    pub tolerance: f64,
    /// Joints-held mode 1, which places the slow loop's bandwidth.
    pub first_held: Converged,
    /// The highest held mode, which with the highest free one bounds the control rate.
    pub highest_held: Converged,
    /// The highest free mode.
    pub highest_free: Converged,
    /// All three within the tolerance.
    pub converged: bool,
    /// What `flexarm simulate` (and Python's `ConvergenceWarning`) says when not converged.
    pub warning: Option<String>,
}

impl DesignConvergence {
    /// The record from a model's constants with `modes` ≥ 1 modes; `None` when they hold fewer.
    pub fn of(c: &ModeConvergence, modes: usize) -> Option<Self> {
        let first_held = c.get(Joints::Held, 1)?;
        let highest_held = c.get(Joints::Held, modes)?;
        let highest_free = c.get(Joints::Free, modes)?;
        let converged = [first_held, highest_held, highest_free]
            .iter()
            .all(|f| f.within(c.tolerance));
        let mut record = DesignConvergence {
            reference_modes_per_link: c.reference_modes_per_link,
            tolerance: c.tolerance,
            first_held,
            highest_held,
            highest_free,
            converged,
            warning: None,
        };
        record.warning = record.message();
        Some(record)
    }

    /// The three frequencies the design used: held 1, the highest held, the highest free.
    pub fn used(&self) -> [Converged; 3] {
        [self.first_held, self.highest_held, self.highest_free]
    }

    /// One line for a user: which of the design's frequencies are unconverged, and by how much.
    fn message(&self) -> Option<String> {
        if self.converged {
            return None;
        }
        let off: Vec<String> = self
            .used()
            .into_iter()
            .filter(|c| !c.within(self.tolerance))
            .map(|c| {
                format!(
                    "joints-{} mode {} {:.4} rad/s is {:+.1} % off {:.4}",
                    c.joints.as_str(),
                    c.mode,
                    c.frequency,
                    100.0 * c.error,
                    c.reference
                )
            })
            .collect();
        Some(format!(
            "the from-model design used unconverged frequencies ({} at θ = 0, against {} modes per flexible link): its rates and gains fit the truncated model, not the arm; raise `modes` on its links (docs/model.md §1.8)",
            off.join("; "),
            self.reference_modes_per_link
        ))
    }
}

/// Why a design failed.
#[derive(Debug, thiserror::Error)]
pub enum DesignError {
    /// The model could not be evaluated along the path.
    #[error("the model is singular along the path: {0}")]
    Plant(#[from] PlantError),
    /// The modal analysis failed along the path.
    #[error("the modal analysis failed along the path: {0}")]
    Modes(String),
    /// The path does not move (no frequency to design against).
    #[error("the desired path does not move over the run, so it sets no bandwidth")]
    StillPath,
    /// The model has no modes to place the bandwidth below.
    #[error("the model has no modes (all-rigid links): the design places the bandwidth below the lowest mode")]
    NoModes,
    /// No R gives the LQR its damping target.
    #[error("no LQR weight reaches a damping ratio of {LQR_DAMPING} on the fast modes")]
    Lqr,
}

/// Something that designs controller settings for its model (a registered model).
pub trait Designer {
    /// The design for `request`.
    fn design(&self, request: &DesignRequest) -> Result<Design, DesignError>;
}

/// The design for model `M` (N coordinates, NR joints, NF modes, NX = 2·NF).
pub fn design<
    M: GeneratedModel<N>,
    const N: usize,
    const NV: usize,
    const NR: usize,
    const NF: usize,
    const NX: usize,
>(
    request: &DesignRequest,
) -> Result<Design, DesignError> {
    if NF == 0 {
        return Err(DesignError::NoModes);
    }
    let model = JointSpaceModel::<M, N, NV, NR, NF>::new(request.nominal_payload);
    let mut ws = JointSpaceWorkspace::<N>::default();
    let (mut theta, mut rate, mut acc) = ([0.0; NR], [0.0; NR], [0.0; NR]);
    let (mut rate_sq, mut acc_sq, mut jerk_max, mut acc_max) =
        ([0.0; NR], [0.0; NR], 0.0f64, 0.0f64);
    let (mut omega_1, mut omega_max) = (f64::INFINITY, 0.0f64);
    let (mut m_max, mut j_min) = ([0.0f64; NR], [f64::INFINITY; NR]);
    let mut speed_sq = Vec::with_capacity(PATH_SAMPLES);
    let dt = request.duration / PATH_SAMPLES as f64;
    let mut previous_acc: Option<[f64; NR]> = None;
    for k in 0..PATH_SAMPLES {
        request
            .path
            .evaluate(k as f64 * dt, &mut theta, &mut rate, &mut acc);
        for i in 0..NR {
            rate_sq[i] += rate[i] * rate[i];
            acc_sq[i] += acc[i] * acc[i];
            acc_max = acc_max.max(acc[i].abs());
        }
        if let Some(prev) = previous_acc {
            for i in 0..NR {
                jerk_max = jerk_max.max((acc[i] - prev[i]).abs() / dt);
            }
        }
        previous_acc = Some(acc);
        let modal = model
            .modal_analysis(&mut ws, &theta)
            .map_err(|e| DesignError::Modes(e.to_string()))?;
        omega_1 = omega_1.min(modal.held.frequencies[0]);
        omega_max = omega_max.max(modal.held.highest().max(modal.free.highest()));
        let sp = model.singular_perturbation(&mut ws, &theta, &[0.0; NR])?;
        for i in 0..NR {
            m_max[i] = m_max[i].max(sp.m_rr[(i, i)]);
            j_min[i] = j_min[i].min(1.0 / sp.n_rr[(i, i)]);
        }
        // The payload point's speed on the rigid arm at the path's rates (base at rest).
        let mut zeta = [0.0; N];
        zeta[M::BASE..M::BASE + NR].copy_from_slice(&theta);
        let mut jp = [[0.0; N]; 2];
        M::payload_jacobian(&zeta, &M::trig(&zeta), &mut jp);
        let v: f64 = jp
            .iter()
            .map(|row| {
                let s: f64 = (0..NR).map(|i| row[M::BASE + i] * rate[i]).sum();
                s * s
            })
            .sum();
        speed_sq.push(v);
    }
    let omega_path = (0..NR)
        .filter(|&i| rate_sq[i] > 0.0)
        .map(|i| (acc_sq[i] / rate_sq[i]).sqrt())
        .fold(0.0, f64::max);
    if omega_path <= 0.0 || !omega_path.is_finite() {
        return Err(DesignError::StillPath);
    }
    let omega_slow = (omega_path * omega_1).sqrt();
    let separation = omega_1 / omega_slow;
    let period = request.period;
    let (law, lambda, kv, min_rate, bandwidth) = if separation >= SEPARATION {
        // Slow law: s-pole Kv/M̄rr ≥ ω_c everywhere on the path; the velocity gain
        // G = ΛM̄rr + Kv acts on the joint's high-frequency inertia J_hf = 1/N̄ii.
        let kv: Vec<f64> = m_max.iter().map(|m| omega_slow * m).collect();
        let hold = (0..NR)
            .map(|i| (omega_slow * m_max[i] + kv[i]) / (HOLD_MARGIN * j_min[i]))
            .fold(0.0, f64::max);
        (
            InverseDynamics::Slow,
            vec![omega_slow; NR],
            kv,
            hold.max(omega_max / SLOW_MODE_PER_SAMPLE),
            2.0 * omega_slow,
        )
    } else {
        // Full law: acceleration gains at the sampled loop's limit with a margin, and a rate
        // that resolves the fastest mode whose reaction it cancels.
        let kv = FULL_GAIN_PER_SAMPLE / period;
        (
            InverseDynamics::Full,
            vec![kv / 10.0; NR],
            vec![kv; NR],
            omega_max / MODE_PER_SAMPLE,
            kv,
        )
    };
    // TD: h0 a tenth of the loop's time constant (at least one period); r so the TD's
    // acceleration bound is 10× the path's and the linear region covers 1/h0².
    let td_h0 = (0.1 / bandwidth).clamp(period, 100.0 * period);
    let td_r = [
        (10.0 / (td_h0 * td_h0)).max(10.0 * acc_max),
        (10.0 / (td_h0 * td_h0)).max(10.0 * jerk_max),
    ];
    let mut theta0 = [0.0; NR];
    request.path.evaluate(0.0, &mut theta0, &mut rate, &mut acc);
    let (mu, lqr_q, lqr_r, lqr_fastest) =
        lqr_weights::<M, N, NV, NR, NF, NX>(&model, &mut ws, &theta0)?;
    speed_sq.sort_by(f64::total_cmp);
    let scale = speed_sq[speed_sq.len() / 2].max(f64::MIN_POSITIVE);
    Ok(Design {
        mu,
        omega_path,
        omega_first_mode: omega_1,
        omega_max_mode: omega_max,
        omega_slow,
        separation,
        inverse_dynamics: match law {
            InverseDynamics::Slow => "slow",
            InverseDynamics::Full => "full",
        },
        lambda,
        kv,
        min_control_rate: min_rate.max(lqr_fastest / SLOW_MODE_PER_SAMPLE),
        td_h0,
        td_r,
        lqr_q,
        lqr_r,
        min_excitation: EXCITATION_FRACTION * scale,
        mode_convergence: DesignConvergence::of(&M::MODE_CONVERGENCE, NF).ok_or_else(|| {
            DesignError::Modes("the generated crate has no convergence constants".into())
        })?,
    })
}

impl Design {
    /// The law as the settings' type.
    pub fn law(&self) -> InverseDynamics {
        if self.inverse_dynamics == "slow" {
            InverseDynamics::Slow
        } else {
            InverseDynamics::Full
        }
    }

    /// The designed TD cascade, the same for every joint.
    pub fn td(&self, joints: usize) -> Result<Vec<CascadeParams>, String> {
        let stage = |r: f64| TdParams::new(r, self.td_h0).map_err(|e| e.to_string());
        let p = CascadeParams {
            stage1: stage(self.td_r[0])?,
            stage2: stage(self.td_r[1])?,
        };
        Ok(vec![p; joints])
    }
}

/// Q = diag(K̃, N̄ff⁻¹ diagonal) (the fast subsystem's potential and kinetic energy in L) and
/// R = ρ·diag(N̄rr) with ρ the largest (least authority) that gives every fast mode a damping
/// ratio of at least [`LQR_DAMPING`] at θ0 (bisection on log ρ).
fn lqr_weights<
    M: GeneratedModel<N>,
    const N: usize,
    const NV: usize,
    const NR: usize,
    const NF: usize,
    const NX: usize,
>(
    model: &JointSpaceModel<M, N, NV, NR, NF>,
    ws: &mut JointSpaceWorkspace<N>,
    theta0: &[f64; NR],
) -> Result<(f64, Vec<f64>, Vec<f64>, f64), DesignError> {
    let sp = model.singular_perturbation(ws, theta0, &[0.0; NR])?;
    let (a, b) = sp.fast_system::<NX>();
    let inverse_nff = sp
        .n_ff
        .try_inverse()
        .ok_or(PlantError::SingularMassMatrix)?;
    let q_diag: Vec<f64> = (0..NF)
        .map(|i| sp.k_tilde[(i, i)])
        .chain((0..NF).map(|i| inverse_nff[(i, i)]))
        .collect();
    let q = SMatrix::<f64, NX, NX>::from_fn(|i, j| if i == j { q_diag[i] } else { 0.0 });
    // The closed-loop fast poles in real time (fast time is t/μ): their damping and fastest.
    let poles = |rho: f64| -> Option<(f64, f64)> {
        let r = SMatrix::<f64, NR, NR>::from_fn(
            |i, j| {
                if i == j {
                    rho * sp.n_rr[(i, i)]
                } else {
                    0.0
                }
            },
        );
        let sol = solve_care(&a, &b, &q, &r).ok()?;
        let closed = a - b * sol.k;
        let eig = DMatrix::from_fn(NX, NX, |i, j| closed[(i, j)]).complex_eigenvalues();
        Some((
            eig.iter()
                .map(|l| -l.re / l.norm().max(f64::MIN_POSITIVE))
                .fold(f64::INFINITY, f64::min),
            eig.iter().map(|l| l.norm()).fold(0.0, f64::max) / sp.mu,
        ))
    };
    let damping = |rho: f64| poles(rho).map(|p| p.0);
    // Damping falls as ρ grows (less authority): step down from ρ = 1 to a ρ that meets the
    // target, then bisect on log ρ for the largest that does.
    let meets = |e: f64| damping(10f64.powf(e)).is_some_and(|z| z >= LQR_DAMPING);
    let mut lo = 0.0f64;
    while !meets(lo) {
        lo -= 1.0;
        if lo < -12.0 {
            return Err(DesignError::Lqr);
        }
    }
    let mut hi = lo + 1.0;
    while meets(hi) && hi < 12.0 {
        (lo, hi) = (hi, hi + 1.0);
    }
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if meets(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let rho = 10f64.powf(lo);
    let fastest = poles(rho).map_or(0.0, |p| p.1);
    Ok((
        sp.mu,
        q_diag,
        (0..NR).map(|i| rho * sp.n_rr[(i, i)]).collect(),
        fastest,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(held_reference: &'static [f64], free_reference: &'static [f64]) -> DesignConvergence {
        let c = ModeConvergence {
            reference_modes_per_link: 6,
            tolerance: 0.05,
            held: &[10.0, 30.0, 60.0],
            held_reference,
            free: &[20.0, 45.0, 90.0],
            free_reference,
        };
        DesignConvergence::of(&c, 3).expect("three modes")
    }

    #[test]
    fn the_record_judges_the_lowest_held_and_the_highest_modes() {
        // A middle mode off by 50 % is not one the design uses.
        let used_converged = record(&[10.1, 20.0, 59.0], &[20.0, 30.0, 88.0]);
        assert!(used_converged.converged);
        assert_eq!(used_converged.warning.clone(), None);
        assert_eq!(used_converged.used().map(|h| h.mode), [1, 3, 3]);
        let high_free_off = record(&[10.1, 30.0, 59.0], &[20.0, 45.0, 60.0]);
        assert!(!high_free_off.converged);
        let w = high_free_off.warning.clone().expect("a warning");
        assert!(
            w.contains("joints-free mode 3 90.0000 rad/s is +50.0 % off 60.0000"),
            "{w}"
        );
        assert!(!w.contains("joints-held"), "{w}");
        let first_off = record(&[9.0, 30.0, 60.0], &[20.0, 45.0, 90.0]);
        assert!(!first_off.converged);
        assert!(first_off
            .warning
            .expect("a warning")
            .contains("joints-held mode 1"));
    }

    #[test]
    fn no_record_past_the_constants() {
        let c = ModeConvergence {
            reference_modes_per_link: 6,
            tolerance: 0.05,
            held: &[10.0],
            held_reference: &[10.0],
            free: &[20.0],
            free_reference: &[20.0],
        };
        assert!(DesignConvergence::of(&c, 2).is_none());
    }
}
