//! `flexarm modes`: a model's joints-held and joints-free modes at one configuration, where
//! each mode's strain energy lies, and whether the model's mode count has converged
//! (docs/model.md §1.8, §3.6).

use flexarm::catalog::AnyModel;
use flexarm::dynamics::modal_analysis::{ModalError, ModeReport};
use flexarm::model::mode_convergence::{Converged, ModeConvergence};
use serde::Serialize;
use std::fmt::Write as _;

/// Why the modes could not be reported: the argument at fault and what is allowed.
#[derive(Debug, thiserror::Error)]
pub enum ModesError {
    /// A bad argument.
    #[error("{arg}: {why}")]
    Argument {
        /// The argument, e.g. `--theta`.
        arg: &'static str,
        /// What is wrong and what is allowed.
        why: String,
    },
    /// The modal analysis failed at this configuration.
    #[error("the modal analysis failed: {0}")]
    Modal(#[from] ModalError),
}

/// The report `flexarm modes` prints (its `--json` form).
#[derive(Clone, Debug, Serialize)]
pub struct ModesReport {
    /// Model name.
    pub model: &'static str,
    /// Joint angles θ (rad), q = 0.
    pub theta: Vec<f64>,
    /// Payload mass (kg).
    pub payload: f64,
    /// Joints clamped.
    pub held: Vec<ModeReport>,
    /// Zero joint torque.
    pub free: Vec<ModeReport>,
    /// The generated crate's frequencies at θ = 0, no payload, against its reference.
    pub convergence: ConvergenceReport,
}

/// The convergence column: at θ = 0, q = 0, no payload, whatever `--theta` and `--payload`.
#[derive(Clone, Debug, Serialize)]
pub struct ConvergenceReport {
    /// Modes per flexible link of the reference.
    pub reference_modes_per_link: usize,
    /// Relative difference above which a frequency is unconverged.
    pub tolerance: f64,
    /// Every retained frequency, held first.
    pub rows: Vec<Converged>,
}

impl ConvergenceReport {
    /// The model's constants as a report.
    pub fn of(c: &ModeConvergence) -> Self {
        ConvergenceReport {
            reference_modes_per_link: c.reference_modes_per_link,
            tolerance: c.tolerance,
            rows: c.rows().collect(),
        }
    }

    /// The rows beyond the tolerance.
    pub fn unconverged(&self) -> impl Iterator<Item = &Converged> {
        self.rows.iter().filter(|r| !r.within(self.tolerance))
    }
}

/// The modes of `model` at `theta` (every joint 0 when `None`) with `payload` kg.
pub fn report(
    model: &dyn AnyModel,
    theta: Option<&[f64]>,
    payload: f64,
) -> Result<ModesReport, ModesError> {
    let shape = model.shape();
    if shape.modes == 0 {
        return Err(ModesError::Argument {
            arg: "--model",
            why: format!(
                "{} has no modal coordinates (every link rigid): it has no modes to report",
                model.name()
            ),
        });
    }
    let theta = theta.map_or_else(|| vec![0.0; shape.joints], <[f64]>::to_vec);
    if theta.len() != shape.joints {
        return Err(ModesError::Argument {
            arg: "--theta",
            why: format!(
                "{} has {} joints, got {} angle{}; give {} comma-separated angles in rad",
                model.name(),
                shape.joints,
                theta.len(),
                if theta.len() == 1 { "" } else { "s" },
                shape.joints
            ),
        });
    }
    if let Some(i) = theta.iter().position(|t| !t.is_finite()) {
        return Err(ModesError::Argument {
            arg: "--theta",
            why: format!(
                "joint {} angle is {}; give finite angles in rad",
                i + 1,
                theta[i]
            ),
        });
    }
    if !(payload.is_finite() && payload >= 0.0 && payload <= shape.max_payload) {
        let most = if shape.max_payload.is_finite() {
            format!(
                " and at most the model's max_mass = {} kg",
                shape.max_payload
            )
        } else {
            String::new()
        };
        return Err(ModesError::Argument {
            arg: "--payload",
            why: format!("must be a finite mass >= 0 kg{most}, got {payload}"),
        });
    }
    let (held, free) = model.modes(&theta, payload)?;
    Ok(ModesReport {
        model: model.name(),
        theta,
        payload,
        held,
        free,
        convergence: ConvergenceReport::of(&model.mode_convergence()),
    })
}

impl ModesReport {
    /// The text tables `flexarm modes` prints.
    pub fn table(&self) -> String {
        let mut out = String::new();
        let angles: Vec<String> = self.theta.iter().map(|t| format!("{t}")).collect();
        let links = self.held.first().map_or(0, |m| m.link_strain_energy.len());
        let _ = writeln!(
            out,
            "{}: modes at θ = [{}] rad, q = 0, payload {} kg",
            self.model,
            angles.join(", "),
            self.payload
        );
        for (title, modes) in [("joints held", &self.held), ("joints free", &self.free)] {
            let _ = writeln!(out, "\n{title}");
            let mut header = format!("{:>5} {:>13} {:>11}", "mode", "ω (rad/s)", "f (Hz)");
            for l in 1..=links {
                header += &format!(" {:>8}", format!("link {l}"));
            }
            let _ = writeln!(out, "{header}   (strain energy per link, %)");
            for m in modes {
                let mut row = format!(
                    "{:>5} {:>13.4} {:>11.4}",
                    m.mode,
                    m.frequency,
                    m.frequency / std::f64::consts::TAU
                );
                for share in &m.link_strain_energy {
                    row += &format!(" {:>8.1}", 100.0 * share);
                }
                let _ = writeln!(out, "{row}");
            }
        }
        let c = &self.convergence;
        let _ = writeln!(
            out,
            "\nconvergence at θ = 0, q = 0, no payload: this model's modes vs {} per flexible link (docs/model.md §1.8)",
            c.reference_modes_per_link
        );
        let _ = writeln!(
            out,
            "{:>6} {:>5} {:>13} {:>13} {:>11}",
            "joints", "mode", "this model", "reference", "difference"
        );
        for r in &c.rows {
            let flag = if r.within(c.tolerance) {
                ""
            } else {
                "  unconverged"
            };
            let _ = writeln!(
                out,
                "{:>6} {:>5} {:>13.4} {:>13.4} {:>+10.1} %{flag}",
                r.joints.as_str(),
                r.mode,
                r.frequency,
                r.reference,
                100.0 * r.error
            );
        }
        out
    }
}
