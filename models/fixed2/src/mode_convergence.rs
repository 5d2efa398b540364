//! How many modes are enough (docs/model.md §1.8): frequencies at θ = 0, q = 0, no payload. Generated from models/fixed2.toml; do not edit.
use crate::MODES;
/// Modes per flexible link of the reference the frequencies below are compared with.
pub const REFERENCE_MODES_PER_LINK: usize = 6;
/// Relative difference from the reference above which a frequency counts as unconverged (`cargo xtask regenerate` warns at it).
pub const CONVERGENCE_TOLERANCE: f64 = 0.05;
/// Joints-held flexible frequencies (rad/s), ascending, with this model's modes.
pub const HELD_FREQUENCIES: [f64; MODES] = [3.38924673229, 25.318785, 110.439421735];
/// The lowest [`MODES`] joints-held frequencies (rad/s) with [`REFERENCE_MODES_PER_LINK`] modes per flexible link.
pub const HELD_FREQUENCIES_REFERENCE: [f64; MODES] = [
    3.38922469561,
    17.5125350026,
    55.6151826074,
];
/// Joints-free flexible frequencies (rad/s), ascending, with this model's modes.
pub const FREE_FREQUENCIES: [f64; MODES] = [40.6736577199, 73.9526569422, 342.764012833];
/// The lowest [`MODES`] joints-free frequencies (rad/s) with [`REFERENCE_MODES_PER_LINK`] modes per flexible link.
pub const FREE_FREQUENCIES_REFERENCE: [f64; MODES] = [
    34.6049607778,
    73.6419751501,
    128.223341714,
];
