//! report.md of `flexarm reproduce`: each of the paper's claims (docs/model.md §4) with every
//! profile's figures and whether they meet it, the runs' table, what limits the improved
//! profile, and the figures.

use crate::metrics::RunMetrics;
use crate::reproduce::Profile;
use flexarm::control::design::DesignConvergence;
use std::collections::BTreeMap;
use std::fmt::Write as _;

impl RunMetrics {
    /// RMS after 2 s of the outermost flexible link's first mode (the paper's link 2), 0 for
    /// an all-rigid arm.
    fn tip_mode(&self) -> f64 {
        self.rms_mode1_after_2s.last().copied().unwrap_or(0.0)
    }
}

fn fmt_opt(v: Option<f64>) -> String {
    v.map_or("never".into(), |x| format!("{x:.2} s"))
}

/// The mass settling of a run, "n/a" without an estimator.
fn fmt_mass(m: &RunMetrics) -> String {
    if m.estimated {
        fmt_opt(m.mass_settle_s)
    } else {
        "n/a".into()
    }
}

/// How a claim stands in one profile (docs/model.md §10: a claim is reproduced only when the
/// mechanism the paper names produced it, inside the model's validity).
#[derive(Copy, Clone, Debug, PartialEq)]
pub enum Status {
    Reproduced,
    NotReproduced,
    /// The figures meet the claim but a run it rests on left the small-deflection model.
    OutsideValidity,
    /// Claim 4's figures are met with the network off too: the estimator did it.
    ByEstimator,
    NotRun,
}

impl Status {
    fn label(self) -> &'static str {
        match self {
            Status::Reproduced => "reproduced",
            Status::NotReproduced => "not reproduced",
            Status::OutsideValidity => "outside the model's validity",
            Status::ByEstimator => "met by the estimator, not the network",
            Status::NotRun => "not run",
        }
    }
}

/// A run's validity: every link within the deflection limit (runs without figures count as
/// valid: open-loop, or written before the figures existed).
fn valid(m: &RunMetrics) -> bool {
    m.vibration.as_ref().is_none_or(|v| v.valid)
}

/// Met by the figures, judged by validity of the runs it rests on.
fn judged(met: bool, runs: &[&RunMetrics]) -> Status {
    match (met, runs.iter().all(|m| valid(m))) {
        (false, _) => Status::NotReproduced,
        (true, true) => Status::Reproduced,
        (true, false) => Status::OutsideValidity,
    }
}

/// The largest peak |w|/l of a run's links, 0 without figures.
fn worst_ratio(m: &RunMetrics) -> f64 {
    m.vibration.as_ref().map_or(0.0, |v| {
        v.peak_deflection_ratio.iter().copied().fold(0.0, f64::max)
    })
}

/// Runs of one profile (or one stiffness of the study) by run name.
type Runs<'a> = dyn Fn(&str) -> Option<&'a RunMetrics> + 'a;

/// The five claims of docs/model.md §4.
const CLAIMS: [&str; 5] = [
    "1. The mass estimate reaches 6 kg (from 1 kg) in under 0.5 s with small overshoot (W-ANN, ΔM = 5).",
    "2. With ΔM = 0.5 both W-ANN and ANN track within about 1 s.",
    "3. With ΔM = 5, W-ANN tracks in about 2 s and ANN in about 5 s, and W-ANN's first-mode vibration is smaller.",
    "4. The network's estimation error is large at first and small after about 2.5 s.",
    "5. With the LQR off the arm oscillates badly and does not track, worse for larger ΔM.",
];

/// Each claim's figures and status on a set of runs.
fn verdicts(get: &Runs) -> [(String, Status); 5] {
    let not_run = || ("not run".to_string(), Status::NotRun);
    let one = match get("w-ann-dm5") {
        Some(m) => (
            format!(
                "settles {}, overshoot {:.1} %",
                fmt_opt(m.mass_settle_s),
                100.0 * m.mass_overshoot
            ),
            judged(m.mass_settle_s.is_some_and(|t| t < 0.5), &[m]),
        ),
        None => not_run(),
    };
    let two = match (get("w-ann-dm0.5"), get("ann-dm0.5")) {
        (Some(w), Some(a)) => (
            format!(
                "W-ANN {} / ANN {}",
                fmt_t(w.worst_track_settle()),
                fmt_t(a.worst_track_settle())
            ),
            judged(
                w.worst_track_settle() <= 1.5 && a.worst_track_settle() <= 1.5,
                &[w, a],
            ),
        ),
        _ => not_run(),
    };
    let three = match (get("w-ann-dm5"), get("ann-dm5")) {
        (Some(w), Some(a)) => (
            format!(
                "W-ANN {} / ANN {}; link-2 first-mode RMS {:.3} / {:.3} m",
                fmt_t(w.worst_track_settle()),
                fmt_t(a.worst_track_settle()),
                w.tip_mode(),
                a.tip_mode()
            ),
            judged(
                w.worst_track_settle() <= 3.0
                    && w.worst_track_settle() <= a.worst_track_settle()
                    && w.tip_mode() < a.tip_mode(),
                &[w, a],
            ),
        ),
        _ => not_run(),
    };
    // The network on (W-ANN) against off (the same estimator, `w-dm5`): met "by the network"
    // only when its error after 2.5 s is well below what the estimator alone leaves.
    let four = match (get("w-ann-dm5"), get("w-dm5")) {
        (Some(on), off) => {
            let met = on.network_error_rms[1] < 0.2 * on.network_error_rms[0];
            let without = off.map(|o| o.network_error_rms[1]);
            let text = format!(
                "RMS of f − f̂ before / after 2.5 s: {:.2} / {:.2} N·m (W-ANN, ΔM = 5); after 2.5 s with the network off: {}",
                on.network_error_rms[0],
                on.network_error_rms[1],
                without.map_or("not run".into(), |x| format!("{x:.2} N·m"))
            );
            let status = match without {
                None if met => Status::NotRun,
                Some(w) if met && w <= 2.0 * on.network_error_rms[1] => Status::ByEstimator,
                _ => judged(met, &[on]),
            };
            (text, status)
        }
        _ => not_run(),
    };
    let five = match (get("lqr-off-dm5"), get("w-ann-dm5"), get("lqr-off-dm0.5")) {
        (Some(off), Some(on), Some(off_small)) => (
            format!(
                "link-2 first-mode RMS, LQR off / on at ΔM = 5: {:.3} / {:.3} m; LQR off at ΔM = 0.5: {:.3} m",
                off.tip_mode(),
                on.tip_mode(),
                off_small.tip_mode()
            ),
            judged(
                off.tip_mode() >= 2.0 * on.tip_mode() && off.tip_mode() > off_small.tip_mode(),
                &[off, on, off_small],
            ),
        ),
        _ => not_run(),
    };
    [one, two, three, four, five]
}

/// Profiles judged against the paper's claims (not the event profiles or the study).
fn claim_profiles<'a>(
    all: &'a BTreeMap<String, Profile>,
    event_profiles: &BTreeMap<String, Vec<f64>>,
) -> Vec<&'a String> {
    all.keys()
        .filter(|p| !event_profiles.contains_key(*p) && p.as_str() != STUDY)
        .collect()
}

/// The stiffness study's profile (scenarios/stiffness/: runs `ei{factor}-{run}`).
pub const STUDY: &str = "stiffness";

/// The claims of docs/model.md §4, each with the runs' figures side by side.
pub fn report(
    all: &BTreeMap<String, Profile>,
    figures: &BTreeMap<String, Vec<String>>,
    event_profiles: &BTreeMap<String, Vec<f64>>,
) -> String {
    let mut r = String::from("# flexarm reproduction of Shen et al.\n\n");
    r.push_str("Each claim of docs/model.md §4 with the figures of each profile. Settled: |e| ≤ 0.01 rad, |m̂ − m| ≤ 2 % of m, from then to the end. A claim is reproduced only when the mechanism the paper names produced it and every run it rests on stayed inside the small-deflection model (peak |w|/l ≤ 0.1 on every link, docs/model.md §10).\n\n");
    let profiles = claim_profiles(all, event_profiles);
    let table: Vec<[(String, Status); 5]> = profiles
        .iter()
        .map(|p| {
            let runs = &all[*p];
            verdicts(&|run: &str| runs.get(run))
        })
        .collect();
    let _ = write!(r, "| claim |");
    for p in &profiles {
        let _ = write!(r, " {p} |");
    }
    r.push_str("\n|---|");
    for _ in &profiles {
        r.push_str("---|");
    }
    r.push('\n');
    for (c, claim) in CLAIMS.iter().enumerate() {
        let _ = write!(r, "| {claim} |");
        for v in &table {
            let (text, status) = &v[c];
            let _ = write!(r, " {text} — **{}** |", status.label());
        }
        r.push('\n');
    }
    r.push_str("\n## Runs\n\nLists run over the model's joints (1, 2, …) or its flexible links (1, 2, … counting only those), in order. Peak |w|/l: the largest transverse deflection along each flexible link over the run against its length (valid: ≤ 0.1 on every link); outer mode 1: the outermost flexible link's first mode; payload error: RMS distance of the payload from where the undeflected arm on the reference would hold it; residual: RMS of the outermost flexible link's peak deflection of the modes minus their quasi-static part (eq. 8); torque rate: RMS of Δτ/Δt over the control samples.\n\n| profile | run | mass settle | track settle, joints | RMS e, joints (rad) | max abs e, last 2 s, joints (rad) | outer mode 1 RMS after 2 s (m) | RMS τ, joints (N·m) | peak abs w / l, flexible links | valid | payload error RMS (m) | residual RMS, outer flexible link (m) | torque rate RMS, joints (N·m/s) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (p, runs) in all {
        for (name, m) in runs {
            let list = |v: &[f64], digits: usize| -> String {
                v.iter()
                    .map(|x| format!("{x:.digits$}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let (ratio, ok, ep, resid, rate) = match &m.vibration {
                Some(v) => (
                    list(&v.peak_deflection_ratio, 3),
                    if v.valid { "yes" } else { "**no**" },
                    format!("{:.3}", v.payload_error_rms),
                    v.residual_vibration_rms
                        .last()
                        .map_or("—".into(), |x| format!("{x:.4}")),
                    list(&v.torque_rate_rms, 0),
                ),
                None => ("—".into(), "—", "—".into(), "—".into(), "—".into()),
            };
            let _ = writeln!(
                r,
                "| {p} | {name} | {} | {} | {} | {} | {:.4} | {} | {ratio} | {ok} | {ep} | {resid} | {rate} |",
                fmt_mass(m),
                m.track_settle_s.iter().map(|t| fmt_opt(*t)).collect::<Vec<_>>().join(", "),
                list(&m.rms_error, 4),
                list(&m.max_abs_error_last_2s, 4),
                m.tip_mode(),
                list(&m.rms_tau, 1),
            );
        }
    }
    if let Some(study) = all.get(STUDY) {
        r.push_str(&stiffness_study(study));
    }
    if let Some(improved) = all.get("improved") {
        r.push_str(&limits(improved));
    }
    for (name, p) in all.iter().filter(|(p, _)| event_profiles.contains_key(*p)) {
        r.push_str(&varying_load(name, p));
    }
    for (profile, names) in figures {
        let _ = writeln!(r, "\n## Figures: {profile}\n");
        for n in names {
            let _ = writeln!(r, "![{profile} {n}]({profile}/plots/{n}.png)\n");
        }
    }
    r
}

/// The stiffness factors of the study's runs (`ei{factor}-…`), ascending.
pub fn study_factors(p: &Profile) -> Vec<u32> {
    let mut f: Vec<u32> = p
        .keys()
        .filter_map(|run| run.strip_prefix("ei")?.split('-').next()?.parse().ok())
        .collect();
    f.sort_unstable();
    f.dedup();
    f
}

/// The stiffness study: the claims at each EI factor, with validity, μ and the time-scale
/// separation the singular-perturbation split assumes (docs/model.md §9).
fn stiffness_study(p: &Profile) -> String {
    let mut r = String::from("\n## Stiffness study\n\nThe paper's arm at EI × 1, 10 and 100 (models/shen2023*.toml), every setting designed from the model (`design = \"from-model\"`, docs/model.md §9), judged by the same rules. μ = (min kᵢⱼ)^(−1/2); ω₁: the lowest held-joint mode along the path at the nominal 1 kg; ω_c: the slow loop's bandwidth; the law is the paper's slow subsystem when ω₁/ω_c ≥ 3, else the full model; modes converged: whether ω₁ and the highest held and free modes at θ = 0 are within the tolerance of their value with more modes per link (docs/model.md §1.8), else the worst.\n\n| EI × | μ | ω₁ (rad/s) | ω_c (rad/s) | ω₁/ω_c | law | control rate (Hz) | modes converged | worst peak abs w/l | all runs valid |");
    for claim in CLAIMS {
        let _ = write!(r, " {} |", &claim[..claim.find(' ').unwrap_or(0)]);
    }
    r.push_str("\n|---|---|---|---|---|---|---|---|---|---|");
    for _ in CLAIMS {
        r.push_str("---|");
    }
    r.push('\n');
    for factor in study_factors(p) {
        let prefix = format!("ei{factor}-");
        let get = |run: &str| p.get(&format!("{prefix}{run}"));
        let runs: Vec<&RunMetrics> = p
            .iter()
            .filter(|(k, _)| k.starts_with(&prefix))
            .map(|(_, m)| m)
            .collect();
        let Some(d) = runs.iter().find_map(|m| m.design.as_ref()) else {
            continue;
        };
        let worst = runs.iter().map(|m| worst_ratio(m)).fold(0.0, f64::max);
        let _ = write!(
            r,
            "| {factor} | {:.4} | {:.2} | {:.2} | {:.2} | {} | {:.0} | {} | {worst:.3} | {} |",
            d.mu,
            d.omega_first_mode,
            d.omega_slow,
            d.separation,
            d.inverse_dynamics,
            d.min_control_rate,
            converged(&d.mode_convergence),
            if runs.iter().all(|m| valid(m)) {
                "yes"
            } else {
                "no"
            },
        );
        for (text, status) in verdicts(&get) {
            let _ = write!(r, " {text} — **{}** |", status.label());
        }
        r.push('\n');
    }
    r.push_str("\nThe control rate column is the design's lowest; the study's files run at the next multiple of 500 Hz above it, or 1 kHz.\n");
    r
}

/// "yes", or the least converged of the design's frequencies, e.g. "no (free 4: +50.0 %)".
fn converged(c: &DesignConvergence) -> String {
    if c.converged {
        return "yes".into();
    }
    let worst = c
        .used()
        .into_iter()
        .max_by(|a, b| a.error.abs().total_cmp(&b.error.abs()))
        .expect("three frequencies");
    format!(
        "no ({} {}: {:+.1} %)",
        worst.joints.as_str(),
        worst.mode,
        100.0 * worst.error
    )
}

/// What limits the improved profile on the vibration claims, from its own figures; the
/// experiments behind each of its settings are cited in scenarios/improved/*.toml.
fn limits(p: &Profile) -> String {
    let mut r = String::from("\n## What limits the improved profile\n\n");
    let worst = |run: &str| {
        p.get(run)
            .map(|m| m.max_abs_error_last_2s.iter().copied().fold(0.0, f64::max))
    };
    let mode = |run: &str| p.get(run).map(|m| m.tip_mode());
    if let (Some(w), Some(on), Some(off), Some(ann)) = (
        worst("w-ann-dm5"),
        mode("w-ann-dm5"),
        mode("lqr-off-dm5"),
        mode("ann-dm5"),
    ) {
        let _ = writeln!(
            r,
            "- The joints track: the law inverts the full joint-space model at the measured \
             modes, so W-ANN at ΔM = 5 stays within {w:.4} rad of the path over the last 2 s. \
             The links do not settle: link 2's first mode (2.1–2.6 rad/s at 1.5 kg, \
             1.3–1.9 rad/s at 6 kg with the joints held) keeps the vibration the start-up gave \
             it, with an RMS after 2 s of {on:.3} m (W-ANN), {ann:.3} m (ANN) and {off:.3} m \
             with the LQR off at ΔM = 5: the estimator and the LQR change it by {:.1} % at most.",
            100.0 * (on - off).abs().max((ann - on).abs()) / off
        );
    }
    r.push_str(
        "- The start-up excites it: moving the joints 1 rad onto the path within the 2 s window \
         is shorter than one period of the mode and bends link 2 by metres, far outside the \
         small-deflection model; slower blends track only after the 2 s window.\n\
         - Damping the mode takes joint motion, which tracking to 0.01 rad forbids: the \
         paper's eq.-45 LQR with its printed weights moves the joints 0.035–0.062 rad off the \
         path and adds 1–2 % to the link-2 mode; R must be raised 100-fold to keep the band, \
         where the LQR no longer changes the mode. This is docs/model.md §6's finding: once \
         the joints track tightly their motion fixes the modal accelerations, so no \
         joint-torque law reaches claims 3 (vibration) and 5 on this plant. The sweeps and \
         their figures are in the comments of scenarios/improved/*.toml.\n",
    );
    r
}

fn fmt_t(t: f64) -> String {
    if t.is_finite() {
        format!("{t:.2} s")
    } else {
        "never".into()
    }
}

fn fmt_s(v: Option<f64>, never: &str) -> String {
    v.map_or(never.into(), |x| format!("{x:.3} s"))
}

/// Re-identification within this long after each event is the capture profile's target.
const REIDENTIFY_TARGET_S: f64 = 0.5;
/// Tracking recovered within this long after each event is the capture profile's target.
const RECOVER_TARGET_S: f64 = 2.0;

/// The section of a profile with payload events: what followed each event in each run, and
/// whether W-ANN with change detection (`w-ann`) meets the targets, by its own figures.
fn varying_load(name: &str, p: &Profile) -> String {
    let mut r = format!(
        "\n## Varying load: {name}\n\nEach payload event and what followed it, up to the next event or the end (rows at the output rate; detection times exact). Re-identified: |m̂ − m| ≤ 2 % of m from then to the window's end; recovered: every |eᵢ| ≤ 0.01 rad likewise. A recovery of 0 s means the error never left the band. The controller is not told of the events.\n\n| run | event | detection delay | re-identified | recovered | peak abs e (rad) | peak abs τ (N·m) | momentum error | energy dissipated (J) |\n|---|---|---|---|---|---|---|---|---|\n"
    );
    for (run, m) in p {
        for e in &m.events {
            let _ = writeln!(
                r,
                "| {run} | {} at {} s → {} kg | {} | {} | {} | {:.4} | {:.1} | {} | {:.3e} |",
                e.kind,
                e.t,
                e.payload,
                fmt_s(e.detect_delay_s, "none"),
                fmt_s(e.reidentify_s, "never"),
                fmt_s(e.recover_s, "never"),
                e.peak_error_after_event,
                e.peak_tau_after_event,
                e.momentum_error.map_or("—".into(), |x| format!("{x:.1e}")),
                e.energy_loss
            );
        }
    }
    if let Some(w) = p.get("w-ann") {
        let reid = w
            .events
            .iter()
            .all(|e| e.reidentify_s.is_some_and(|t| t <= REIDENTIFY_TARGET_S));
        let rec = w
            .events
            .iter()
            .all(|e| e.recover_s.is_some_and(|t| t <= RECOVER_TARGET_S));
        let detected = w.events.iter().all(|e| e.detect_delay_s.is_some());
        let worst = |f: &dyn Fn(&crate::metrics::EventMetrics) -> Option<f64>| {
            w.events
                .iter()
                .map(|e| f(e).unwrap_or(f64::INFINITY))
                .fold(0.0, f64::max)
        };
        // A target met on a run that left the small-deflection model does not count.
        let verdict = |met: bool| match judged(met, &[w]) {
            Status::Reproduced => "met".to_string(),
            Status::OutsideValidity => format!(
                "{} (peak abs w/l {:.2})",
                Status::OutsideValidity.label(),
                worst_ratio(w)
            ),
            _ => "not met".to_string(),
        };
        let _ = writeln!(
            r,
            "\n- W-ANN with change detection re-identifies the payload within {REIDENTIFY_TARGET_S} s of each event: **{}** (slowest {}), {}.",
            verdict(reid),
            fmt_t(worst(&|e| e.reidentify_s)),
            if detected {
                format!("by the change test, which fired {} after the events at the latest", fmt_t(worst(&|e| e.detect_delay_s)))
            } else {
                "but the change test missed an event".into()
            }
        );
        let _ = writeln!(
            r,
            "- It recovers tracking (|e| ≤ 0.01 rad) within {RECOVER_TARGET_S} s of each event: **{}** (slowest {}).",
            verdict(rec),
            fmt_t(worst(&|e| e.recover_s)),
        );
        if let Some(plain) = p.get("w-ann-no-detection") {
            let slowest = plain
                .events
                .iter()
                .map(|e| e.reidentify_s.unwrap_or(f64::INFINITY))
                .fold(0.0, f64::max);
            let slowest_text = if slowest.is_finite() {
                format!("re-identifies within {slowest:.2} s at the slowest")
            } else {
                "does not re-identify after every event".into()
            };
            let _ = writeln!(
                r,
                "- The same estimator without the change test (plain WRLSM) {slowest_text}: {}.",
                match (valid(w) && valid(plain), slowest > REIDENTIFY_TARGET_S) {
                    (false, _) =>
                        "the runs left the model's validity, so the comparison does not count",
                    (true, true) => "the change test is what meets the target",
                    (true, false) => {
                        "the target is met without the change test too, so it is not what meets it"
                    }
                }
            );
        }
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexarm::sim::vibration::{Vibration, VALIDITY_LIMIT};

    /// A run that settles at `settle` s with the network error `net` (before, after 2.5 s) and
    /// link 2 bent to `ratio` of its length.
    fn run(settle: f64, net: [f64; 2], ratio: f64) -> RunMetrics {
        RunMetrics {
            mass_settle_s: Some(0.1),
            mass_overshoot: 0.0,
            track_settle_s: vec![Some(settle); 2],
            rms_error: vec![0.1; 2],
            max_abs_error_last_2s: vec![0.001; 2],
            max_abs_mode1_after_2s: vec![0.01; 2],
            rms_mode1_after_2s: vec![0.01; 2],
            rms_tau: vec![10.0; 2],
            wall_s: 0.0,
            events: Vec::new(),
            vibration: Some(Vibration {
                peak_deflection: vec![0.0, 2.5 * ratio],
                peak_deflection_ratio: vec![0.0, ratio],
                payload_error_rms: 0.0,
                residual_vibration_rms: vec![0.0; 2],
                torque_rate_rms: vec![0.0; 2],
                residual_vibration_rms_after_path: None,
                valid: ratio <= VALIDITY_LIMIT,
                validity_limit: VALIDITY_LIMIT,
            }),
            design: None,
            saturated_s: None,
            estimated: true,
            network_error_rms: net,
        }
    }

    /// The runs table's rows have the header's columns on an arm of any size, and the header
    /// counts no joints or links of its own (a three-joint arm's lists are three long).
    #[test]
    fn the_runs_table_fits_any_arm() {
        let mut three = run(1.0, [0.1, 0.1], 0.05);
        three.track_settle_s = vec![Some(1.0); 3];
        three.rms_error = vec![0.1; 3];
        three.rms_tau = vec![10.0; 3];
        let profile: Profile = [("w-ann".to_string(), three)].into_iter().collect();
        let all: BTreeMap<String, Profile> = [("mine".to_string(), profile)].into_iter().collect();
        let text = report(&all, &BTreeMap::new(), &BTreeMap::new());
        let table: Vec<&str> = text
            .lines()
            .skip_while(|l| !l.starts_with("| profile | run |"))
            .take_while(|l| l.starts_with('|'))
            .collect();
        let cells = |l: &str| l.matches(" | ").count();
        assert_eq!(table.len(), 3, "header, rule and one run: {table:?}");
        assert_eq!(cells(table[0]), cells(table[2]), "{table:?}");
        for fixed in ["j1", "link 2", "link-2"] {
            assert!(!table[0].contains(fixed), "{fixed} in {}", table[0]);
        }
        assert!(table[2].contains("1.00 s, 1.00 s, 1.00 s"), "{}", table[2]);
    }

    fn statuses(runs: &[(&str, RunMetrics)]) -> Vec<Status> {
        let map: BTreeMap<String, RunMetrics> = runs
            .iter()
            .map(|(n, m)| (n.to_string(), m.clone()))
            .collect();
        verdicts(&|name: &str| map.get(name))
            .into_iter()
            .map(|(_, s)| s)
            .collect()
    }

    #[test]
    fn a_claim_met_on_a_run_outside_the_model_is_not_reproduced() {
        let inside = statuses(&[("w-ann-dm5", run(1.0, [1.0, 0.1], 0.05))]);
        let outside = statuses(&[("w-ann-dm5", run(1.0, [1.0, 0.1], 0.5))]);
        assert_eq!(inside[0], Status::Reproduced);
        assert_eq!(outside[0], Status::OutsideValidity);
        assert_eq!(outside[1], Status::NotRun);
    }

    /// The capture targets, met by the figures, read "met" only on a run inside the model.
    #[test]
    fn a_capture_target_met_outside_the_model_is_not_met() {
        let with_events = |ratio: f64| {
            let mut m = run(1.0, [1.0, 0.1], ratio);
            m.events = vec![crate::metrics::EventMetrics {
                t: 4.0,
                kind: "capture".into(),
                payload: 2.0,
                detect_delay_s: Some(0.01),
                reidentify_s: Some(0.2),
                recover_s: Some(0.5),
                peak_error_after_event: 0.001,
                peak_tau_after_event: 10.0,
                momentum_error: Some(1e-12),
                energy_loss: 0.1,
            }];
            let p: Profile = [("w-ann".to_string(), m)].into_iter().collect();
            varying_load("capture", &p)
        };
        let inside = with_events(0.05);
        assert_eq!(inside.matches("**met**").count(), 2, "{inside}");
        let outside = with_events(1.86);
        assert!(!outside.contains("**met**"), "{outside}");
        assert_eq!(
            outside
                .matches("**outside the model's validity (peak abs w/l 1.86)**")
                .count(),
            2,
            "{outside}"
        );
    }

    #[test]
    fn claim_4_is_the_networks_only_when_the_network_off_run_does_worse() {
        let on = run(1.0, [1.0, 0.1], 0.05);
        let by_estimator = statuses(&[
            ("w-ann-dm5", on.clone()),
            ("w-dm5", run(1.0, [1.0, 0.15], 0.05)),
        ]);
        let by_network = statuses(&[
            ("w-ann-dm5", on.clone()),
            ("w-dm5", run(1.0, [1.0, 0.5], 0.05)),
        ]);
        let unjudged = statuses(&[("w-ann-dm5", on)]);
        assert_eq!(by_estimator[3], Status::ByEstimator);
        assert_eq!(by_network[3], Status::Reproduced);
        assert_eq!(unjudged[3], Status::NotRun);
    }
}
