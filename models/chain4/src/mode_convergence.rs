//! How many modes are enough (docs/model.md §1.8): frequencies at θ = 0, q = 0, no payload. Generated from models/chain4.toml; do not edit.
use crate::MODES;
/// Modes per flexible link of the reference the frequencies below are compared with.
pub const REFERENCE_MODES_PER_LINK: usize = 6;
/// Relative difference from the reference above which a frequency counts as unconverged (`cargo xtask regenerate` warns at it).
pub const CONVERGENCE_TOLERANCE: f64 = 0.05;
/// Joints-held flexible frequencies (rad/s), ascending, with this model's modes.
pub const HELD_FREQUENCIES: [f64; MODES] = [
    3.24655703869,
    26.1677380679,
    56.2828446125,
    148.410650581,
    169.561694728,
];
/// The lowest [`MODES`] joints-held frequencies (rad/s) with [`REFERENCE_MODES_PER_LINK`] modes per flexible link.
pub const HELD_FREQUENCIES_REFERENCE: [f64; MODES] = [
    3.23669084833,
    15.9300070876,
    31.7151305569,
    56.6313955676,
    72.2277344238,
];
/// Joints-free flexible frequencies (rad/s), ascending, with this model's modes.
pub const FREE_FREQUENCIES: [f64; MODES] = [
    35.9479386257,
    57.4304468182,
    108.923202504,
    193.507868801,
    521.4066005,
];
/// The lowest [`MODES`] joints-free frequencies (rad/s) with [`REFERENCE_MODES_PER_LINK`] modes per flexible link.
pub const FREE_FREQUENCIES_REFERENCE: [f64; MODES] = [
    31.2678905735,
    56.8492191698,
    105.850747769,
    111.105553106,
    190.721975214,
];
