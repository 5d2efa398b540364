//! How many modes are enough (docs/model.md §1.8): frequencies at θ = 0, q = 0, no payload. Generated from models/chain4.toml; do not edit.
use crate::MODES;
/// Modes per flexible link of the reference the frequencies below are compared with.
pub const REFERENCE_MODES_PER_LINK: usize = 6;
/// Relative difference from the reference above which a frequency counts as unconverged (`cargo xtask regenerate` warns at it).
pub const CONVERGENCE_TOLERANCE: f64 = 0.05;
/// Joints-held flexible frequencies (rad/s), ascending, with this model's modes.
pub const HELD_FREQUENCIES: [f64; MODES] = [
    6.33466105088,
    23.0209942076,
    51.4796366931,
    141.509176445,
    155.02999449,
];
/// The lowest [`MODES`] joints-held frequencies (rad/s) with [`REFERENCE_MODES_PER_LINK`] modes per flexible link.
pub const HELD_FREQUENCIES_REFERENCE: [f64; MODES] = [
    6.24161454532,
    22.9493362132,
    39.9368414661,
    57.3489649241,
    130.870110645,
];
/// Joints-free flexible frequencies (rad/s), ascending, with this model's modes.
pub const FREE_FREQUENCIES: [f64; MODES] = [
    44.7741525109,
    58.0996497839,
    108.868565528,
    193.188152934,
    521.383634591,
];
/// The lowest [`MODES`] joints-free frequencies (rad/s) with [`REFERENCE_MODES_PER_LINK`] modes per flexible link.
pub const FREE_FREQUENCIES_REFERENCE: [f64; MODES] = [
    31.2801242634,
    56.8515623195,
    105.960539028,
    111.167493624,
    190.752872352,
];
