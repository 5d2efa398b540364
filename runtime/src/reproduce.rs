//! `flexarm reproduce`: every run of every profile under `scenarios/` (paper, improved), in
//! parallel, with per-run outputs, the metrics of the paper's claims and a report.

use crate::plots::{profile_figures, Trajectory};
use crate::scenario::Scenario;
use crate::simulate::{check_closed_loop, run_scenario, write_outputs, SimError};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Tolerance of "settled": |e| ≤ 0.01 rad (tracking), |m̂ − m| ≤ 2 % of m (estimate).
pub const TRACK_TOLERANCE: f64 = 0.01;
/// Relative tolerance of a settled payload estimate.
pub const MASS_TOLERANCE: f64 = 0.02;

/// The figures of one run (keys are a stable interface of summary.json).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunMetrics {
    /// First time from which |m̂ − m| ≤ 2 % of m to the end (None: never).
    pub mass_settle_s: Option<f64>,
    /// (max m̂ − m)/m, 0 if m̂ never exceeds m.
    pub mass_overshoot: f64,
    /// Per joint, first time from which |e| ≤ 0.01 rad to the end.
    pub track_settle_s: [Option<f64>; 2],
    /// Per joint, RMS of e over the run (rad).
    pub rms_error: [f64; 2],
    /// Per joint, max |e| over the last 2 s (rad).
    pub max_abs_error_last_2s: [f64; 2],
    /// Per link, max |first modal coordinate| after 2 s (m): q11, q21.
    pub max_abs_mode1_after_2s: [f64; 2],
    /// Per link, RMS of the first modal coordinate after 2 s (m).
    pub rms_mode1_after_2s: [f64; 2],
    /// Per joint, RMS of the applied torque (N·m).
    pub rms_tau: [f64; 2],
    /// Wall-clock time of the run (s).
    pub wall_s: f64,
    /// RMS of the network's error f − f̂ (both joints) before and after 2.5 s (N·m), for the
    /// report's claim 4; not part of summary.json.
    #[serde(skip)]
    pub network_error_rms: [f64; 2],
}

/// The metrics of a closed-loop trajectory (trajectory.csv text), true payload `m`.
pub fn metrics(csv: &str, m: f64, wall_s: f64) -> Result<RunMetrics, String> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().ok_or("empty trajectory")?.split(',').collect();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .ok_or(format!("trajectory has no column {name}"))
    };
    let names = [
        "t", "e1", "e2", "m_hat", "q11", "q21", "tau1", "tau2", "f1", "f2", "f_hat1", "f_hat2",
    ];
    let idx: Vec<usize> = names.iter().map(|n| col(n)).collect::<Result<_, _>>()?;
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect();
            idx.iter()
                .map(|&i| v.get(i).copied().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    if rows.is_empty() {
        return Err("trajectory has no rows".into());
    }
    let t_end = rows[rows.len() - 1][0];
    let settle = |ok: &dyn Fn(&[f64]) -> bool| -> Option<f64> {
        let mut since = None;
        for r in &rows {
            if ok(r) {
                since.get_or_insert(r[0]);
            } else {
                since = None;
            }
        }
        since
    };
    let rms = |c: usize, from: f64| {
        let v: Vec<f64> = rows.iter().filter(|r| r[0] >= from).map(|r| r[c]).collect();
        (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
    };
    let max_abs = |c: usize, from: f64| {
        rows.iter()
            .filter(|r| r[0] >= from)
            .fold(0.0f64, |a, r| a.max(r[c].abs()))
    };
    let max_m = rows.iter().fold(f64::NEG_INFINITY, |a, r| a.max(r[3]));
    let net = |before: bool| {
        let v: Vec<f64> = rows
            .iter()
            .filter(|r| (r[0] < 2.5) == before)
            .map(|r| (r[8] - r[10]).powi(2) + (r[9] - r[11]).powi(2))
            .collect();
        (v.iter().sum::<f64>() / v.len().max(1) as f64).sqrt()
    };
    Ok(RunMetrics {
        mass_settle_s: settle(&|r| (r[3] - m).abs() <= MASS_TOLERANCE * m),
        mass_overshoot: ((max_m - m) / m).max(0.0),
        track_settle_s: [
            settle(&|r| r[1].abs() <= TRACK_TOLERANCE),
            settle(&|r| r[2].abs() <= TRACK_TOLERANCE),
        ],
        rms_error: [rms(1, 0.0), rms(2, 0.0)],
        max_abs_error_last_2s: [max_abs(1, t_end - 2.0), max_abs(2, t_end - 2.0)],
        max_abs_mode1_after_2s: [max_abs(4, 2.0), max_abs(5, 2.0)],
        rms_mode1_after_2s: [rms(4, 2.0), rms(5, 2.0)],
        rms_tau: [rms(6, 0.0), rms(7, 0.0)],
        wall_s,
        network_error_rms: [net(true), net(false)],
    })
}

/// One profile's runs: name → metrics.
pub type Profile = BTreeMap<String, RunMetrics>;

/// Scenario files of a profile directory, by run name.
pub fn profile_runs(dir: &Path) -> Result<Vec<(String, PathBuf)>, SimError> {
    let mut runs: Vec<(String, PathBuf)> = std::fs::read_dir(dir)
        .map_err(|e| SimError::Output {
            path: dir.display().to_string(),
            message: e.to_string(),
        })?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .filter_map(|p| Some((p.file_stem()?.to_str()?.to_string(), p)))
        .collect();
    runs.sort();
    Ok(runs)
}

/// Runs every profile under `scenarios` (each a subdirectory with closed-loop scenarios) into
/// `out`, on up to `threads` threads; `shorten` caps the simulated duration (tests).
pub fn reproduce(
    scenarios: &Path,
    profiles: &[&str],
    out: &Path,
    threads: usize,
    shorten: Option<f64>,
) -> Result<BTreeMap<String, Profile>, SimError> {
    let mut jobs: Vec<(String, String, Scenario)> = Vec::new();
    for profile in profiles {
        let dir = scenarios.join(profile);
        if !dir.is_dir() {
            continue;
        }
        for (run, path) in profile_runs(&dir)? {
            let mut sc = Scenario::from_file(&path)?;
            // Every run is checked before any is started, so bad input writes nothing.
            if !sc.is_closed_loop() {
                return Err(sc
                    .error(
                        "controller",
                        "a reproduction profile holds closed-loop runs; this scenario has no [controller]",
                    )
                    .into());
            }
            check_closed_loop(&sc)?;
            if let Some(d) = shorten {
                let samples = ((d.min(sc.duration)) * sc.control_rate).round() as usize;
                if samples == 0 {
                    return Err(sc
                        .error(
                            "duration",
                            format!(
                                "--duration {} s is shorter than one control period (1/{} s)",
                                crate::input_file::number(d),
                                sc.control_rate
                            ),
                        )
                        .into());
                }
                sc.duration = samples as f64 / sc.control_rate;
                sc.samples = samples;
            }
            jobs.push((profile.to_string(), run, sc));
        }
    }
    if jobs.is_empty() {
        return Err(SimError::Input(crate::input_file::InputError {
            file: scenarios.display().to_string(),
            line: None,
            field: "<directory>".into(),
            message: format!(
                "no scenario files in any profile directory ({})",
                profiles.join(", ")
            ),
        }));
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    type Done = (usize, Result<(RunMetrics, String), SimError>);
    let results: std::sync::Mutex<Vec<Done>> = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..threads.max(1).min(jobs.len().max(1)) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some((profile, run, sc)) = jobs.get(i) else {
                    break;
                };
                let r = run_scenario(sc, &mut |_, _| {}).and_then(|o| {
                    write_outputs(&out.join(profile).join(run), &o)?;
                    let m = metrics(&o.csv, sc.payload, o.summary.wall_s).map_err(|message| {
                        SimError::Failed {
                            time: sc.duration,
                            message,
                        }
                    })?;
                    Ok((m, o.csv))
                });
                results
                    .lock()
                    .expect("no panics while holding the lock")
                    .push((i, r));
            });
        }
    });
    let mut results = results.into_inner().expect("threads joined");
    results.sort_by_key(|(i, _)| *i);
    let mut all: BTreeMap<String, Profile> = BTreeMap::new();
    let mut trajectories: BTreeMap<String, BTreeMap<String, (Trajectory, f64)>> = BTreeMap::new();
    for (i, r) in results {
        let (profile, run, sc) = &jobs[i];
        let (m, csv) = r.map_err(|e| match e {
            SimError::Failed { time, message } => SimError::Failed {
                time,
                message: format!("{}: {message}", sc.file),
            },
            other => other,
        })?;
        all.entry(profile.clone())
            .or_default()
            .insert(run.clone(), m);
        trajectories
            .entry(profile.clone())
            .or_default()
            .insert(run.clone(), (Trajectory::parse(&csv), sc.payload));
    }
    let mut figures: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for (profile, runs) in &trajectories {
        let dir = out.join(profile).join("plots");
        let written = profile_figures(&dir, profile, runs).map_err(|message| SimError::Output {
            path: dir.display().to_string(),
            message,
        })?;
        figures.insert(profile.clone(), written);
    }
    let json = serde_json::to_string_pretty(&all).map_err(|e| SimError::Output {
        path: "summary.json".into(),
        message: e.to_string(),
    })?;
    write_atomic(&out.join("summary.json"), &json)?;
    write_atomic(&out.join("report.md"), &report(&all, &figures))?;
    Ok(all)
}

fn write_atomic(path: &Path, contents: &str) -> Result<(), SimError> {
    let io = |e: std::io::Error| SimError::Output {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).map_err(io)?;
    }
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, contents).map_err(io)?;
    std::fs::rename(&tmp, path).map_err(io)
}

fn fmt_opt(v: Option<f64>) -> String {
    v.map_or("never".into(), |x| format!("{x:.2} s"))
}

/// A claim's figures in one profile and whether they meet it.
type Verdict<'a> = dyn Fn(&str) -> (String, bool) + 'a;

/// The claims of MODEL.md §4, each with the runs' figures side by side.
pub fn report(all: &BTreeMap<String, Profile>, figures: &BTreeMap<String, Vec<String>>) -> String {
    let mut r = String::from("# flexarm reproduction of Shen et al.\n\n");
    r.push_str("Each claim of MODEL.md §4 with the figures of each profile. Settled: |e| ≤ 0.01 rad, |m̂ − m| ≤ 2 % of m, from then to the end.\n\n");
    let get = |p: &str, run: &str| all.get(p).and_then(|x| x.get(run));
    let profiles: Vec<&String> = all.keys().collect();
    let claims: [(&str, &Verdict); 5] = [
        ("1. The mass estimate reaches 6 kg (from 1 kg) in under 0.5 s with small overshoot (W-ANN, ΔM = 5).", &|p| match get(p, "w-ann-dm5") {
            Some(m) => (format!("settles {}, overshoot {:.1} %", fmt_opt(m.mass_settle_s), 100.0 * m.mass_overshoot), m.mass_settle_s.is_some_and(|t| t < 0.5)),
            None => ("not run".into(), false),
        }),
        ("2. With ΔM = 0.5 both W-ANN and ANN track within about 1 s.", &|p| match (get(p, "w-ann-dm0.5"), get(p, "ann-dm0.5")) {
            (Some(w), Some(a)) => {
                let worst = |m: &RunMetrics| m.track_settle_s.iter().map(|t| t.unwrap_or(f64::INFINITY)).fold(0.0, f64::max);
                (format!("W-ANN {} / ANN {}", fmt_t(worst(w)), fmt_t(worst(a))), worst(w) <= 1.5 && worst(a) <= 1.5)
            }
            _ => ("not run".into(), false),
        }),
        ("3. With ΔM = 5, W-ANN tracks in about 2 s and ANN in about 5 s, and W-ANN's first-mode vibration is smaller.", &|p| match (get(p, "w-ann-dm5"), get(p, "ann-dm5")) {
            (Some(w), Some(a)) => {
                let worst = |m: &RunMetrics| m.track_settle_s.iter().map(|t| t.unwrap_or(f64::INFINITY)).fold(0.0, f64::max);
                (
                    format!("W-ANN {} / ANN {}; link-2 first-mode RMS {:.3} / {:.3} m", fmt_t(worst(w)), fmt_t(worst(a)), w.rms_mode1_after_2s[1], a.rms_mode1_after_2s[1]),
                    worst(w) <= 3.0 && worst(w) <= worst(a) && w.rms_mode1_after_2s[1] < a.rms_mode1_after_2s[1],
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
                    off.rms_mode1_after_2s[1], on.rms_mode1_after_2s[1], off_small.rms_mode1_after_2s[1]
                ),
                off.rms_mode1_after_2s[1] >= 2.0 * on.rms_mode1_after_2s[1] && off.rms_mode1_after_2s[1] > off_small.rms_mode1_after_2s[1],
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
                m.rms_mode1_after_2s[1],
                m.rms_tau[0],
                m.rms_tau[1]
            );
        }
    }
    if let Some(improved) = all.get("improved") {
        r.push_str(&limits(improved));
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
    let mode = |run: &str| p.get(run).map(|m| m.rms_mode1_after_2s[1]);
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
         small-deflection model. A polynomial start-up shaped on the linear model to cancel the \
         residual vibration left more of it (1.2 m), slower blends track only after the 2 s \
         window.\n\
         - Damping the mode takes joint motion, which tracking to 0.01 rad forbids: with the \
         LQR acting through the joint reference, a ρ weight of 1e4 halves the link-2 mode \
         (0.81 against 1.77 m at ΔM = 0.5) but moves the joints 0.046 rad off the path; 1e6 \
         still costs 0.021 rad for a 9 % reduction; only 1e8, the setting used, keeps the runs \
         in the band. This is MODEL.md §6's finding: once the joints track tightly their motion \
         fixes the modal accelerations, so no joint-torque law reaches claims 3 (vibration) and \
         5 on this plant. The sweeps and their figures are in the comments of \
         scenarios/improved/*.toml.\n",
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settling_is_from_the_last_entry_into_the_band() {
        let csv = "t,e1,e2,m_hat,q11,q21,tau1,tau2,f1,f2,f_hat1,f_hat2\n\
                   0,-1,0.5,1,0,0,1,1,3,0,0,0\n\
                   1,0.005,0.02,5.95,0,0,1,1,3,0,0,0\n\
                   2,0.02,0.001,6.3,0,0,1,1,3,0,0,0\n\
                   3,0.001,0.001,6.05,0,0,1,1,1,0,1,0\n\
                   4,0.001,0.001,6.0,0,0,1,1,1,0,1,0\n";
        let m = metrics(csv, 6.0, 0.0).expect("metrics");
        assert_eq!(m.track_settle_s, [Some(3.0), Some(2.0)]);
        assert_eq!(m.mass_settle_s, Some(3.0));
        assert!((m.mass_overshoot - 0.05).abs() < 1e-12);
        assert_eq!(m.max_abs_error_last_2s, [0.02, 0.001]);
        assert_eq!(m.network_error_rms, [3.0, 0.0]);
        let never = metrics(
            "t,e1,e2,m_hat,q11,q21,tau1,tau2,f1,f2,f_hat1,f_hat2\n0,1,1,1,0,0,0,0,0,0,0,0\n",
            6.0,
            0.0,
        )
        .expect("metrics");
        assert_eq!(never.mass_settle_s, None);
        assert_eq!(never.track_settle_s, [None, None]);
    }

    #[test]
    fn missing_columns_are_an_error() {
        assert!(metrics("t,e1\n0,1\n", 6.0, 0.0).is_err());
    }
}
