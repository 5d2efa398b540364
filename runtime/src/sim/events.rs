//! Payload events during a run (`[[events]]` of a scenario, docs/model.md §8): a capture, a
//! release or a plain mass change at a control sample, applied to the plant between two
//! integration intervals, and what each did to the momentum and energy.

use super::engine::Failure;
use crate::dynamics::impact::{capture, payload_point, point_momentum};
use crate::dynamics::plant::{Plant, PlantWorkspace};
use crate::model::GeneratedModel;
use crate::numerics::integrator::State;
use serde::Serialize;

/// What changes at the payload point.
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum EventKind {
    /// A point-mass target of `mass` (kg) moving at `velocity` (m/s, inertial) sticks to the
    /// payload point: a perfectly inelastic impact.
    Capture {
        /// Target mass m_t (kg).
        mass: f64,
        /// Target velocity v_t (m/s).
        velocity: [f64; 2],
    },
    /// All but `remaining` kg leaves the payload point with the point's velocity; the arm's
    /// velocities are continuous.
    Release {
        /// Mass left at the payload point (kg).
        remaining: f64,
    },
    /// The payload becomes `mass` kg with the velocities unchanged (no momentum exchange; for
    /// estimator tests).
    SetPayload {
        /// New payload mass (kg).
        mass: f64,
    },
}

impl EventKind {
    /// The kind's name in a scenario file.
    pub fn name(&self) -> &'static str {
        match self {
            EventKind::Capture { .. } => "capture",
            EventKind::Release { .. } => "release",
            EventKind::SetPayload { .. } => "set-payload",
        }
    }

    /// The payload mass after the event, from the mass before.
    pub fn payload_after(&self, before: f64) -> f64 {
        match *self {
            EventKind::Capture { mass, .. } => before + mass,
            EventKind::Release { remaining } => remaining,
            EventKind::SetPayload { mass } => mass,
        }
    }
}

/// A payload event at control sample `sample` (t = sample / control_rate).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct Event {
    /// Control sample it happens at, before that sample's measurement.
    pub sample: usize,
    /// What happens.
    pub kind: EventKind,
}

/// What an event did, for summary.json. Momenta are (px, py, l0 about the inertial origin) of
/// the system: the arm with its payload, plus the target before a capture or the released mass
/// after a release; kinetic energies likewise.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EventRecord {
    /// Time (s).
    pub t: f64,
    /// `capture`, `release` or `set-payload`.
    pub kind: &'static str,
    /// Payload mass before and after (kg).
    pub payload_before: f64,
    /// Payload mass after (kg).
    pub payload_after: f64,
    /// Payload point velocity J_p ζ̇ just before (m/s).
    pub payload_velocity_before: [f64; 2],
    /// Payload point velocity just after (m/s).
    pub payload_velocity_after: [f64; 2],
    /// System momentum just before (free-floating models only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub momentum_before: Option<[f64; 3]>,
    /// System momentum just after.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub momentum_after: Option<[f64; 3]>,
    /// Largest |after − before| of the system momentum's components (none for a set-payload,
    /// which changes the momentum by definition).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub momentum_error: Option<f64>,
    /// System kinetic energy just before (J).
    pub kinetic_energy_before: f64,
    /// System kinetic energy just after (J); a capture dissipates, the others conserve.
    pub kinetic_energy_after: f64,
    /// Momentum the arm received from outside (the target's, or minus the released mass's; a
    /// set-payload's jump).
    #[serde(skip)]
    pub exchanged: [f64; 3],
}

/// Applies `kind` at time `t` to the plant and its state `y`: the payload mass changes and, for
/// a capture, the velocities jump (one LDLᵀ solve).
pub fn apply<M: GeneratedModel<N>, const N: usize>(
    kind: EventKind,
    t: f64,
    plant: &mut Plant<M, N>,
    ws: &mut PlantWorkspace<N>,
    y: &mut State<N>,
) -> Result<EventRecord, Failure> {
    let before = plant.payload;
    let after = kind.payload_after(before);
    let mut jp = [[0.0; N]; 2];
    let point = payload_point::<M, N>(&y.zeta, &y.zeta_dot, &mut jp);
    let arm_before = plant.momentum(ws, &y.zeta, &y.zeta_dot);
    let kinetic_before = plant.kinetic_energy(ws, &y.zeta, &y.zeta_dot);
    let (mut outside_before, mut outside_after) = ([0.0; 3], [0.0; 3]);
    let (mut outside_energy_before, mut outside_energy_after) = (0.0, 0.0);
    let speed2 = |v: [f64; 2]| v[0] * v[0] + v[1] * v[1];
    match kind {
        EventKind::Capture { mass, velocity } => {
            outside_before = point_momentum(mass, point.position, velocity);
            outside_energy_before = 0.5 * mass * speed2(velocity);
            capture::<M, N>(ws, &y.zeta, &mut y.zeta_dot, before, mass, velocity)
                .map_err(|source| Failure::Event { source })?;
        }
        EventKind::Release { remaining } => {
            outside_after = point_momentum(before - remaining, point.position, point.velocity);
            outside_energy_after = 0.5 * (before - remaining) * speed2(point.velocity);
        }
        EventKind::SetPayload { .. } => {}
    }
    plant.payload = after;
    let velocity_after = payload_point::<M, N>(&y.zeta, &y.zeta_dot, &mut jp).velocity;
    let arm_after = plant.momentum(ws, &y.zeta, &y.zeta_dot);
    let kinetic_after = plant.kinetic_energy(ws, &y.zeta, &y.zeta_dot);
    let add = |a: [f64; 3], b: [f64; 3]| [0, 1, 2].map(|i| a[i] + b[i]);
    let momentum_before = arm_before.map(|p| add(p, outside_before));
    let momentum_after = arm_after.map(|p| add(p, outside_after));
    let set_payload = matches!(kind, EventKind::SetPayload { .. });
    let momentum_error = momentum_before
        .zip(momentum_after)
        .filter(|_| !set_payload)
        .map(|(b, a)| (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max));
    // A set-payload's momentum jump is by definition, not an error of the run.
    let exchanged = match (set_payload, arm_before, arm_after) {
        (true, Some(b), Some(a)) => [0, 1, 2].map(|i| a[i] - b[i]),
        _ => [0, 1, 2].map(|i| outside_before[i] - outside_after[i]),
    };
    Ok(EventRecord {
        t,
        kind: kind.name(),
        payload_before: before,
        payload_after: after,
        payload_velocity_before: point.velocity,
        payload_velocity_after: velocity_after,
        momentum_before,
        momentum_after,
        momentum_error,
        kinetic_energy_before: kinetic_before + outside_energy_before,
        kinetic_energy_after: kinetic_after + outside_energy_after,
        exchanged,
    })
}
