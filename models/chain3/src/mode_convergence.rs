//! How many modes are enough (docs/model.md §1.8): frequencies at θ = 0, q = 0, no payload. Generated from models/chain3.toml; do not edit.
use crate::MODES;
/// Modes per flexible link of the reference the frequencies below are compared with.
pub const REFERENCE_MODES_PER_LINK: usize = 6;
/// Relative difference from the reference above which a frequency counts as unconverged (`cargo xtask regenerate` warns at it).
pub const CONVERGENCE_TOLERANCE: f64 = 0.05;
/// Joints-held flexible frequencies (rad/s), ascending, with this model's modes.
pub const HELD_FREQUENCIES: [f64; MODES] = [
    3.47557856451,
    15.1426645742,
    25.4496799704,
    39.4396053435,
    112.143024666,
    289.29771806,
];
/// The lowest [`MODES`] joints-held frequencies (rad/s) with [`REFERENCE_MODES_PER_LINK`] modes per flexible link.
pub const HELD_FREQUENCIES_REFERENCE: [f64; MODES] = [
    3.47542542315,
    15.1124024632,
    25.2569826509,
    38.8659784356,
    73.3258785337,
    109.40503787,
];
/// Joints-free flexible frequencies (rad/s), ascending, with this model's modes.
pub const FREE_FREQUENCIES: [f64; MODES] = [
    30.0645862337,
    47.0728131189,
    75.3846401886,
    135.394403489,
    230.01264078,
    749.654074982,
];
/// The lowest [`MODES`] joints-free frequencies (rad/s) with [`REFERENCE_MODES_PER_LINK`] modes per flexible link.
pub const FREE_FREQUENCIES_REFERENCE: [f64; MODES] = [
    28.0306613014,
    44.9065989701,
    75.0106662221,
    103.549590723,
    144.076925514,
    224.470059517,
];
