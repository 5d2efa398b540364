//! How many modes are enough (docs/model.md §1.8): a generated crate's flexible frequencies
//! at θ = 0, q = 0, no payload, with its own mode counts and with a reference of more modes
//! per flexible link from the same beam data, both computed at generation time.

use serde::Serialize;

/// The two boundary conditions at the joints a frequency is computed in.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Joints {
    /// Joints clamped.
    Held,
    /// Zero joint torque.
    Free,
}

impl Joints {
    /// `"held"` or `"free"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Joints::Held => "held",
            Joints::Free => "free",
        }
    }
}

/// A generated crate's convergence constants (`HELD_FREQUENCIES`, `…_REFERENCE`, …).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct ModeConvergence {
    /// Modes per flexible link of the reference.
    pub reference_modes_per_link: usize,
    /// Relative difference above which a frequency is unconverged.
    pub tolerance: f64,
    /// Joints-held frequencies (rad/s), ascending, with the model's modes.
    pub held: &'static [f64],
    /// The reference's lowest as many joints-held frequencies (rad/s).
    pub held_reference: &'static [f64],
    /// Joints-free frequencies (rad/s), ascending, with the model's modes.
    pub free: &'static [f64],
    /// The reference's lowest as many joints-free frequencies (rad/s).
    pub free_reference: &'static [f64],
}

/// One retained frequency against its reference.
#[derive(Copy, Clone, Debug, PartialEq, Serialize)]
pub struct Converged {
    /// The boundary condition at the joints.
    pub joints: Joints,
    /// Mode number, counted from 1 in ascending frequency.
    pub mode: usize,
    /// With the model's modes (rad/s).
    pub frequency: f64,
    /// With the reference's (rad/s).
    pub reference: f64,
    /// (frequency − reference) / reference.
    pub error: f64,
}

impl Converged {
    /// Whether the error is within `tolerance`.
    pub fn within(&self, tolerance: f64) -> bool {
        self.error.abs() <= tolerance
    }
}

impl ModeConvergence {
    /// Mode `mode` (from 1) of `joints` against its reference; `None` past the model's modes.
    pub fn get(&self, joints: Joints, mode: usize) -> Option<Converged> {
        let (model, reference) = match joints {
            Joints::Held => (self.held, self.held_reference),
            Joints::Free => (self.free, self.free_reference),
        };
        let k = mode.checked_sub(1)?;
        let (&frequency, &reference) = (model.get(k)?, reference.get(k)?);
        Some(Converged {
            joints,
            mode,
            frequency,
            reference,
            error: (frequency - reference) / reference,
        })
    }

    /// Every retained frequency, held first.
    pub fn rows(&self) -> impl Iterator<Item = Converged> + '_ {
        let held = (1..=self.held.len()).filter_map(|k| self.get(Joints::Held, k));
        let free = (1..=self.free.len()).filter_map(|k| self.get(Joints::Free, k));
        held.chain(free)
    }

    /// The retained frequencies off their reference by more than the tolerance.
    pub fn unconverged(&self) -> impl Iterator<Item = Converged> + '_ {
        self.rows().filter(|c| !c.within(self.tolerance))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const C: ModeConvergence = ModeConvergence {
        reference_modes_per_link: 6,
        tolerance: 0.05,
        held: &[10.0, 40.0],
        held_reference: &[10.0, 30.0],
        free: &[20.0, 50.0],
        free_reference: &[19.5, 49.0],
    };

    #[test]
    fn modes_count_from_one_and_errors_are_relative_to_the_reference() {
        assert_eq!(C.get(Joints::Held, 0), None);
        assert_eq!(C.get(Joints::Held, 3), None);
        let h2 = C.get(Joints::Held, 2).expect("held 2");
        assert_eq!((h2.frequency, h2.reference), (40.0, 30.0));
        assert!((h2.error - 1.0 / 3.0).abs() < 1e-15);
        let f1 = C.get(Joints::Free, 1).expect("free 1");
        assert!(f1.within(0.05) && !f1.within(0.02));
    }

    #[test]
    fn only_the_frequencies_beyond_the_tolerance_are_unconverged() {
        let rows: Vec<(Joints, usize)> = C.rows().map(|r| (r.joints, r.mode)).collect();
        assert_eq!(
            rows,
            [
                (Joints::Held, 1),
                (Joints::Held, 2),
                (Joints::Free, 1),
                (Joints::Free, 2)
            ]
        );
        let off: Vec<(Joints, usize)> = C.unconverged().map(|r| (r.joints, r.mode)).collect();
        assert_eq!(off, [(Joints::Held, 2)]);
    }
}
