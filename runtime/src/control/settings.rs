//! Immutable settings of the composite controller, sized by the model at run time and checked
//! against it when the controller is built.

use super::design::Design;
use super::path::Path;
use super::payload_estimator::{EstimatorSettings, Regression};
use super::tracking_differentiator::CascadeParams;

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

/// LQR settings of eq. 45 on the fast subsystem (eqs. 43–44).
#[derive(Clone, Debug, PartialEq)]
pub struct LqrSettings {
    /// Diagonal of Q (2·NF entries, for L = [z − z̄; μż]).
    pub q: Vec<f64>,
    /// Diagonal of R (one entry per joint).
    pub r: Vec<f64>,
    /// Controller samples between re-solves of the Riccati equation (gain scheduling).
    pub update_every: usize,
    /// Slow manifold used in L = [z − z̄; μż].
    pub manifold: Manifold,
}

/// How the reference joins the path from the initial joint angles.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Startup {
    /// The paper's: the reference is the path from t = 0.
    None,
    /// θr = θ(0) + p(t/T)(θd − θ(0)) with the quintic p(x) = 10x³ − 15x⁴ + 6x⁵ (zero rate and
    /// acceleration at both ends), so the law does not start from the path's initial error.
    Blend {
        /// T (s).
        duration: f64,
    },
}

/// Immutable settings of the composite controller; vectors hold one entry per joint.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerSettings {
    /// Λ of s = ė + Λe (eq. 20).
    pub lambda: Vec<f64>,
    /// Kv (eq. 35).
    pub kv: Vec<f64>,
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
    /// Tracking-differentiator cascades for the joint angles, per joint; the other
    /// coordinates (base pose, modal coordinates) use joint 1's.
    pub td: Vec<CascadeParams>,
    /// Control period (s).
    pub period: f64,
    /// The desired joint path θd(t).
    pub path: Path,
    /// How the reference joins the path from the initial angles.
    pub startup: Startup,
    /// The model the tracking law inverts.
    pub inverse_dynamics: InverseDynamics,
    /// The from-model design the unset settings came from (docs/model.md §9), for the record.
    pub design: Option<Design>,
}

/// Clamps each torque to its limit (`limits` empty: none); `saturated(i)` for each joint at or
/// past it. The one rule of the plant's actuators and of a controller that knows them.
pub fn saturate(tau: &mut [f64], limits: &[f64], mut saturated: impl FnMut(usize)) {
    for (i, (x, &limit)) in tau.iter_mut().zip(limits).enumerate() {
        if x.abs() >= limit {
            *x = x.clamp(-limit, limit);
            saturated(i);
        }
    }
}
