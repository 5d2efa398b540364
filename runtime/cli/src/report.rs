//! report.md of `flexarm reproduce`: each of the paper's claims (docs/model.md §4) with every
//! profile's figures and whether they meet it, the runs' table, what limits the improved
//! profile, and the figures.

use crate::metrics::RunMetrics;
use crate::reproduce::Profile;
use std::collections::BTreeMap;
use std::fmt::Write as _;

impl RunMetrics {
    /// RMS after 2 s of the last flexible link's first mode (the paper's link 2), 0 for an
    /// all-rigid arm.
    fn tip_mode(&self) -> f64 {
        self.rms_mode1_after_2s.last().copied().unwrap_or(0.0)
    }
}

fn fmt_opt(v: Option<f64>) -> String {
    v.map_or("never".into(), |x| format!("{x:.2} s"))
}

/// A claim's figures in one profile and whether they meet it.
type Verdict<'a> = dyn Fn(&str) -> (String, bool) + 'a;

/// The claims of docs/model.md §4, each with the runs' figures side by side.
pub fn report(
    all: &BTreeMap<String, Profile>,
    figures: &BTreeMap<String, Vec<String>>,
    event_profiles: &BTreeMap<String, Vec<f64>>,
) -> String {
    let mut r = String::from("# flexarm reproduction of Shen et al.\n\n");
    r.push_str("Each claim of docs/model.md §4 with the figures of each profile. Settled: |e| ≤ 0.01 rad, |m̂ − m| ≤ 2 % of m, from then to the end.\n\n");
    let get = |p: &str, run: &str| all.get(p).and_then(|x| x.get(run));
    // Profiles with payload events are judged in their own section, not by the paper's claims.
    let profiles: Vec<&String> = all
        .keys()
        .filter(|p| !event_profiles.contains_key(*p))
        .collect();
    let claims: [(&str, &Verdict); 5] = [
        ("1. The mass estimate reaches 6 kg (from 1 kg) in under 0.5 s with small overshoot (W-ANN, ΔM = 5).", &|p| match get(p, "w-ann-dm5") {
            Some(m) => (format!("settles {}, overshoot {:.1} %", fmt_opt(m.mass_settle_s), 100.0 * m.mass_overshoot), m.mass_settle_s.is_some_and(|t| t < 0.5)),
            None => ("not run".into(), false),
        }),
        ("2. With ΔM = 0.5 both W-ANN and ANN track within about 1 s.", &|p| match (get(p, "w-ann-dm0.5"), get(p, "ann-dm0.5")) {
            (Some(w), Some(a)) => {
                                (format!("W-ANN {} / ANN {}", fmt_t(w.worst_track_settle()), fmt_t(a.worst_track_settle())), w.worst_track_settle() <= 1.5 && a.worst_track_settle() <= 1.5)
            }
            _ => ("not run".into(), false),
        }),
        ("3. With ΔM = 5, W-ANN tracks in about 2 s and ANN in about 5 s, and W-ANN's first-mode vibration is smaller.", &|p| match (get(p, "w-ann-dm5"), get(p, "ann-dm5")) {
            (Some(w), Some(a)) => {
                                (
                    format!("W-ANN {} / ANN {}; link-2 first-mode RMS {:.3} / {:.3} m", fmt_t(w.worst_track_settle()), fmt_t(a.worst_track_settle()), w.tip_mode(), a.tip_mode()),
                    w.worst_track_settle() <= 3.0 && w.worst_track_settle() <= a.worst_track_settle() && w.tip_mode() < a.tip_mode(),
                )
            }
            _ => ("not run".into(), false),
        }),
        ("4. The network's estimation error is large at first and small after about 2.5 s.", &|p| match get(p, "w-ann-dm5") {
            Some(m) => (
                format!("RMS of f − f̂ before / after 2.5 s: {:.2} / {:.2} N·m (W-ANN, ΔM = 5)", m.network_error_rms[0], m.network_error_rms[1]),
                m.network_error_rms[1] < 0.2 * m.network_error_rms[0],
            ),
            None => ("not run".into(), false),
        }),
        ("5. With the LQR off the arm oscillates badly and does not track, worse for larger ΔM.", &|p| match (get(p, "lqr-off-dm5"), get(p, "w-ann-dm5"), get(p, "lqr-off-dm0.5")) {
            (Some(off), Some(on), Some(off_small)) => (
                format!(
                    "link-2 first-mode RMS, LQR off / on at ΔM = 5: {:.3} / {:.3} m; LQR off at ΔM = 0.5: {:.3} m",
                    off.tip_mode(), on.tip_mode(), off_small.tip_mode()
                ),
                off.tip_mode() >= 2.0 * on.tip_mode() && off.tip_mode() > off_small.tip_mode(),
            ),
            _ => ("not run".into(), false),
        }),
    ];
    let _ = write!(r, "| claim |");
    for p in &profiles {
        let _ = write!(r, " {p} |");
    }
    r.push_str("\n|---|");
    for _ in &profiles {
        r.push_str("---|");
    }
    r.push('\n');
    for (claim, f) in claims {
        let _ = write!(r, "| {claim} |");
        for p in &profiles {
            let (text, ok) = f(p);
            let _ = write!(
                r,
                " {text} — **{}** |",
                if ok { "reproduced" } else { "not reproduced" }
            );
        }
        r.push('\n');
    }
    r.push_str("\n## Runs\n\n| profile | run | mass settle | track settle j1, j2 | RMS e j1, j2 (rad) | max abs e, last 2 s | link-2 mode-1 RMS after 2 s (m) | RMS τ (N·m) |\n|---|---|---|---|---|---|---|---|\n");
    for (p, runs) in all {
        for (name, m) in runs {
            let _ = writeln!(
                r,
                "| {p} | {name} | {} | {}, {} | {:.4}, {:.4} | {:.4}, {:.4} | {:.4} | {:.1}, {:.1} |",
                fmt_opt(m.mass_settle_s),
                fmt_opt(m.track_settle_s[0]),
                fmt_opt(m.track_settle_s[1]),
                m.rms_error[0],
                m.rms_error[1],
                m.max_abs_error_last_2s[0],
                m.max_abs_error_last_2s[1],
                m.tip_mode(),
                m.rms_tau[0],
                m.rms_tau[1]
            );
        }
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
        let _ = writeln!(
            r,
            "\n- W-ANN with change detection re-identifies the payload within {REIDENTIFY_TARGET_S} s of each event: **{}** (slowest {}), {}.",
            if reid { "met" } else { "not met" },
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
            if rec { "met" } else { "not met" },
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
                if slowest > REIDENTIFY_TARGET_S {
                    "the change test is what meets the target"
                } else {
                    "the target is met without the change test too, so it is not what meets it"
                }
            );
        }
    }
    r
}
