//! A readable listing of a model's symbolic matrices and constants, for snapshot review.

use crate::dynamics::Dynamics;
use crate::expr::{fmt_num, ExprId};
use std::fmt::Write as _;

/// Names of the listing's sections, in order (see [`sections`]).
pub const SECTIONS: [&str; 6] = ["constants", "M0", "Cm", "H0", "CH", "payload"];

/// The listing in sections: `constants` (coordinates, stiffness, modal constants, link lengths),
/// then every nonzero entry of `M0`, `Cm` (upper triangle; both are symmetric), `H0` and `CH`,
/// one per line, and `payload`: the payload point `rp` and every nonzero entry of its Jacobian
/// `Jp`.
pub fn sections(d: &Dynamics) -> Vec<(&'static str, String)> {
    let mut constants = String::new();
    let _ = writeln!(constants, "coordinates: {}", d.names.join(", "));
    for (name, k) in d.names.iter().zip(&d.stiffness) {
        if *k != 0.0 {
            let _ = writeln!(constants, "K[{name}] = {}", fmt_num(*k));
        }
    }
    for (i, lm) in d.link_modes.iter().enumerate() {
        for (j, m) in lm.modes.iter().enumerate() {
            let _ = writeln!(
                constants,
                "link {} mode {}: beta = {}, sigma = {}, tip = {}, integral = {}, first_moment = {}, stiffness = {}",
                i + 1,
                j + 1,
                fmt_num(m.beta),
                fmt_num(m.sigma),
                fmt_num(m.tip),
                fmt_num(m.integral),
                fmt_num(m.first_moment),
                fmt_num(m.stiffness)
            );
        }
    }
    // The mode shapes' remaining inputs (`mode_shape`): each link's length and, where σ is
    // not 0, the 1 − σ of its growing exponential.
    let lengths: Vec<String> = d.link_modes.iter().map(|lm| fmt_num(lm.length)).collect();
    let _ = writeln!(constants, "link lengths: {}", lengths.join(", "));
    for (i, lm) in d.link_modes.iter().enumerate() {
        for (j, m) in lm.modes.iter().enumerate() {
            if m.sigma != 0.0 {
                let _ = writeln!(
                    constants,
                    "link {} mode {}: one_minus_sigma = {}",
                    i + 1,
                    j + 1,
                    fmt_num(m.one_minus_sigma)
                );
            }
        }
    }
    let mut out = vec![(SECTIONS[0], constants)];
    let matrices = [(&d.m0, true), (&d.cm, true), (&d.h0, false), (&d.ch, false)];
    for (&title, (mat, symmetric)) in SECTIONS[1..5].iter().zip(matrices) {
        out.push((title, entries(d, title, mat, symmetric)));
    }
    let mut payload = String::new();
    for (axis, &e) in ["x", "y"].iter().zip(&d.payload_position) {
        let _ = writeln!(payload, "rp[{axis}] = {}", d.store.display(e));
    }
    for (axis, row) in ["x", "y"].iter().zip(&d.payload_jacobian) {
        for (name, &e) in d.names.iter().zip(row) {
            if d.store.as_num(e) != Some(0.0) {
                let _ = writeln!(payload, "Jp[{axis},{name}] = {}", d.store.display(e));
            }
        }
    }
    out.push((SECTIONS[5], payload));
    out
}

fn entries(d: &Dynamics, title: &str, mat: &[Vec<ExprId>], symmetric: bool) -> String {
    let mut out = String::new();
    for (i, row) in mat.iter().enumerate() {
        for (j, &e) in row.iter().enumerate() {
            if (symmetric && j < i) || d.store.as_num(e) == Some(0.0) {
                continue;
            }
            let _ = writeln!(
                out,
                "{title}[{},{}] = {}",
                d.names[i],
                d.names[j],
                d.store.display(e)
            );
        }
    }
    out
}
