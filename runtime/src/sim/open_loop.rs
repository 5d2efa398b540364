//! Open-loop joint torques, held over each control period.

use super::engine::{Driver, Failure};
use crate::numerics::integrator::State;

/// Open-loop joint torques, one entry per joint.
#[derive(Clone, Debug, PartialEq)]
pub enum Input {
    /// τ = 0.
    Zero,
    /// τ constant (N·m per joint).
    Constant(Vec<f64>),
    /// τᵢ = aᵢ sin(2π fᵢ t + φᵢ).
    Sinusoid {
        /// Amplitudes (N·m).
        amplitude: Vec<f64>,
        /// Frequencies (Hz).
        frequency: Vec<f64>,
        /// Phases (rad).
        phase: Vec<f64>,
    },
}

impl Input {
    /// Torques at time `t` into `tau` (one per joint).
    pub fn torque(&self, t: f64, tau: &mut [f64]) {
        match self {
            Input::Zero => tau.fill(0.0),
            Input::Constant(c) => tau.copy_from_slice(c),
            Input::Sinusoid {
                amplitude,
                frequency,
                phase,
            } => {
                for (i, x) in tau.iter_mut().enumerate() {
                    *x = amplitude[i] * (std::f64::consts::TAU * frequency[i] * t + phase[i]).sin();
                }
            }
        }
    }

    /// Joints the input is sized for and the field that sizes it (None: any count).
    pub fn joints(&self) -> Option<(usize, &'static str)> {
        match self {
            Input::Zero => None,
            Input::Constant(c) => Some((c.len(), "input.torque")),
            Input::Sinusoid { amplitude, .. } => Some((amplitude.len(), "input.amplitude")),
        }
    }
}

/// The input as a simulation driver.
pub struct OpenLoop<'a>(pub &'a Input);

impl<const N: usize> Driver<N> for OpenLoop<'_> {
    fn torques(
        &mut self,
        _k: usize,
        t: f64,
        _y: &State<N>,
        tau: &mut [f64],
    ) -> Result<(), Failure> {
        self.0.torque(t, tau);
        Ok(())
    }
}
