//! How many modes are enough (docs/model.md §1.8): frequencies at θ = 0, q = 0, no payload. Generated from models/chain3.toml; do not edit.
use crate::MODES;
/// Modes per flexible link of the reference the frequencies below are compared with.
pub const REFERENCE_MODES_PER_LINK: usize = 6;
/// Relative difference from the reference above which a frequency counts as unconverged (`cargo xtask regenerate` warns at it).
pub const CONVERGENCE_TOLERANCE: f64 = 0.05;
/// Joints-held flexible frequencies (rad/s), ascending, with this model's modes.
pub const HELD_FREQUENCIES: [f64; MODES] = [
    7.62840214565,
    17.4764396134,
    35.4025270217,
    47.1393565939,
    106.674006036,
    283.549431673,
];
/// The lowest [`MODES`] joints-held frequencies (rad/s) with [`REFERENCE_MODES_PER_LINK`] modes per flexible link.
pub const HELD_FREQUENCIES_REFERENCE: [f64; MODES] = [
    7.61997923272,
    17.471579139,
    34.792715555,
    47.0236117274,
    105.221866225,
    122.839730478,
];
/// Joints-free flexible frequencies (rad/s), ascending, with this model's modes.
pub const FREE_FREQUENCIES: [f64; MODES] = [
    28.185114334,
    45.2626320975,
    75.3874426274,
    164.444016033,
    229.99654716,
    749.606178562,
];
/// The lowest [`MODES`] joints-free frequencies (rad/s) with [`REFERENCE_MODES_PER_LINK`] modes per flexible link.
pub const FREE_FREQUENCIES_REFERENCE: [f64; MODES] = [
    28.0371714605,
    44.9094915261,
    75.0129748911,
    103.62055421,
    144.092827149,
    224.499690009,
];
