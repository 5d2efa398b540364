//! The scenario file's schema as serde reads it: unknown keys are errors; values are checked
//! in [`super`] and [`super::controller`].

use crate::control::path::RawPath;
use serde::de::{Deserializer, SeqAccess, Visitor};
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawScenario {
    pub(super) description: Option<String>,
    pub(super) model: String,
    pub(super) duration: f64,
    pub(super) control_rate: f64,
    pub(super) output_rate: Option<f64>,
    pub(super) plant: RawPlant,
    pub(super) integrator: RawIntegrator,
    pub(super) initial: Option<RawInitial>,
    pub(super) input: Option<RawInput>,
    pub(super) controller: Option<RawController>,
    pub(super) path: Option<RawPath>,
    pub(super) events: Option<Vec<RawEvent>>,
    pub(super) sensors: Option<RawSensors>,
}

/// `[sensors]`: flat names, so that a campaign addresses each by path (`sensors.joint_noise`).
#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub(super) struct RawSensors {
    pub(super) seed: Option<u64>,
    pub(super) delay: Option<i64>,
    pub(super) joint_noise: Option<f64>,
    pub(super) joint_resolution: Option<f64>,
    pub(super) joint_rate_noise: Option<f64>,
    pub(super) joint_rate_resolution: Option<f64>,
    pub(super) base_position_noise: Option<f64>,
    pub(super) base_position_resolution: Option<f64>,
    pub(super) base_angle_noise: Option<f64>,
    pub(super) base_angle_resolution: Option<f64>,
    pub(super) base_rate_noise: Option<f64>,
    pub(super) base_rate_resolution: Option<f64>,
    pub(super) mode_noise: Option<f64>,
    pub(super) mode_resolution: Option<f64>,
    pub(super) mode_rate_noise: Option<f64>,
    pub(super) mode_rate_resolution: Option<f64>,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "kebab-case")]
pub(super) enum RawEvent {
    Capture {
        t: f64,
        mass: f64,
        velocity: Vec<f64>,
    },
    Release {
        t: f64,
        remaining: Option<f64>,
    },
    SetPayload {
        t: f64,
        mass: f64,
    },
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub(super) struct RawController {
    pub(super) kind: RawControllerKind,
    pub(super) nominal_payload: f64,
    pub(super) design: Option<RawDesign>,
    pub(super) lambda: Option<Vec<f64>>,
    pub(super) kv: Option<Vec<f64>>,
    pub(super) epsilon_m: Option<f64>,
    pub(super) boundary_layer: Option<f64>,
    pub(super) rates: Option<RawRates>,
    pub(super) startup: Option<RawStartup>,
    pub(super) inverse_dynamics: Option<RawInverseDynamics>,
    pub(super) td: Option<RawTd>,
    pub(super) estimator: Option<RawEstimator>,
    pub(super) network: Option<RawNetwork>,
    pub(super) lqr: Option<RawLqr>,
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
pub(super) enum RawControllerKind {
    Composite,
    ComputedTorque,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "kebab-case")]
pub(super) enum RawStartup {
    None,
    Blend { duration: f64 },
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
pub(super) enum RawDesign {
    /// Every setting from the file (or its documented default).
    Manual,
    /// Unset settings from the model (docs/model.md §9).
    FromModel,
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
pub(super) enum RawInverseDynamics {
    Slow,
    Full,
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
pub(super) enum RawRates {
    Td,
    Measured,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub(super) struct RawTd {
    pub(super) stage1_r: Vec<f64>,
    pub(super) stage1_h0: Vec<f64>,
    pub(super) stage2_r: Vec<f64>,
    pub(super) stage2_h0: Vec<f64>,
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
pub(super) enum RawEstimatorKind {
    Wrlsm,
    Momentum,
    MomentumChange,
    Frozen,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub(super) struct RawEstimator {
    pub(super) kind: RawEstimatorKind,
    pub(super) covariance: Option<f64>,
    pub(super) forgetting: Option<f64>,
    pub(super) every: Option<i64>,
    pub(super) range: Option<[f64; 2]>,
    pub(super) row_weights: Option<Vec<f64>>,
    pub(super) min_excitation: Option<f64>,
    pub(super) max_covariance: Option<f64>,
    pub(super) window: Option<f64>,
    pub(super) detection: Option<RawDetection>,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub(super) struct RawDetection {
    pub(super) drift: f64,
    pub(super) threshold: f64,
    pub(super) covariance: Option<f64>,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub(super) struct RawNetwork {
    pub(super) enabled: bool,
    pub(super) units: Option<i64>,
    pub(super) gamma: Option<f64>,
    pub(super) centre_range: Option<[f64; 2]>,
    pub(super) width_range: Option<[f64; 2]>,
    pub(super) seed: Option<u64>,
}

#[derive(Deserialize, Copy, Clone, Debug, PartialEq)]
#[serde(rename_all = "kebab-case")]
pub(super) enum RawManifold {
    Eq8,
    Zero,
}

#[derive(Deserialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub(super) struct RawLqr {
    pub(super) enabled: bool,
    pub(super) q: Option<Vec<f64>>,
    pub(super) r: Option<Vec<f64>>,
    pub(super) update_period: Option<f64>,
    pub(super) manifold: Option<RawManifold>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawPlant {
    pub(super) payload: f64,
    pub(super) damping: Option<OneOrMany>,
    pub(super) stiffness_scale: Option<OneOrMany>,
    pub(super) disturbance: Option<RawDisturbance>,
    pub(super) torque_limit: Option<OneOrMany>,
    pub(super) joint_range: Option<Vec<[f64; 2]>>,
}

/// A number for every entry, or an array with one number per entry.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum OneOrMany {
    One(f64),
    Many(Vec<f64>),
}

impl<'de> Deserialize<'de> for OneOrMany {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = OneOrMany;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number or an array of numbers")
            }
            fn visit_f64<E>(self, v: f64) -> Result<OneOrMany, E> {
                Ok(OneOrMany::One(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<OneOrMany, E> {
                Ok(OneOrMany::One(v as f64))
            }
            fn visit_u64<E>(self, v: u64) -> Result<OneOrMany, E> {
                Ok(OneOrMany::One(v as f64))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<OneOrMany, A::Error> {
                let mut v = Vec::with_capacity(seq.size_hint().unwrap_or(0));
                while let Some(x) = seq.next_element()? {
                    v.push(x);
                }
                Ok(OneOrMany::Many(v))
            }
        }
        d.deserialize_any(V)
    }
}

#[derive(Deserialize, Copy, Clone)]
#[serde(rename_all = "kebab-case")]
pub(super) enum RawDisturbance {
    None,
    Paper,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "kebab-case")]
pub(super) enum RawIntegrator {
    Rk4 { substeps: Option<i64> },
    DormandPrince { rtol: f64, atol: f64 },
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawInitial {
    pub(super) zeta: Option<Vec<f64>>,
    pub(super) zeta_dot: Option<Vec<f64>>,
    pub(super) zero_momentum: Option<bool>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, tag = "kind", rename_all = "kebab-case")]
pub(super) enum RawInput {
    Zero,
    Constant {
        torque: Vec<f64>,
    },
    Sinusoid {
        amplitude: Vec<f64>,
        frequency: Vec<f64>,
        phase: Option<Vec<f64>>,
    },
}
