//! The figures of one closed-loop run that the paper's claims are judged by, read from the
//! typed trajectory (any joint count; the paper's model has two), and the figures of each
//! payload event of a run (the capture profile).

use flexarm::control::design::Design;
use flexarm::sim::engine::Outcome;
use flexarm::sim::output::{Summary, Trajectory};
use flexarm::sim::vibration::Vibration;
use serde::Serialize;

/// Tolerance of "settled": |e| ≤ 0.01 rad (tracking).
pub const TRACK_TOLERANCE: f64 = 0.01;
/// Relative tolerance of a settled payload estimate: |m̂ − m| ≤ 2 % of m.
pub const MASS_TOLERANCE: f64 = 0.02;

/// The figures of one run (keys are a stable interface of summary.json).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunMetrics {
    /// First time from which |m̂ − m| ≤ 2 % of m to the end (None: never).
    pub mass_settle_s: Option<f64>,
    /// (max m̂ − m)/m, 0 if m̂ never exceeds m.
    pub mass_overshoot: f64,
    /// Per joint, first time from which |e| ≤ 0.01 rad to the end.
    pub track_settle_s: Vec<Option<f64>>,
    /// Per joint, RMS of e over the run (rad).
    pub rms_error: Vec<f64>,
    /// Per joint, max |e| over the last 2 s (rad).
    pub max_abs_error_last_2s: Vec<f64>,
    /// Per flexible link, max |first modal coordinate| after 2 s (m): q11, q21, …
    pub max_abs_mode1_after_2s: Vec<f64>,
    /// Per flexible link, RMS of the first modal coordinate after 2 s (m).
    pub rms_mode1_after_2s: Vec<f64>,
    /// Per joint, RMS of the applied torque (N·m).
    pub rms_tau: Vec<f64>,
    /// Wall-clock time of the run (s).
    pub wall_s: f64,
    /// Per payload event, what followed it (runs with `[[events]]` only).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub events: Vec<EventMetrics>,
    /// Deflection, payload error, residual vibration, torque rate, validity (from summary.json).
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub vibration: Option<Vibration>,
    /// False when the run has no estimator (its mass settling is not applicable).
    #[serde(skip)]
    pub estimated: bool,
    /// The from-model design, when the run has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub design: Option<Design>,
    /// With `plant.torque_limit`: per joint, the time its torque was at the limit (s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub saturated_s: Option<Vec<f64>>,
    /// RMS of the network's error f − f̂ (all joints) before and after 2.5 s (N·m), for the
    /// report's claim 4; not part of summary.json.
    #[serde(skip)]
    pub network_error_rms: [f64; 2],
}

impl RunMetrics {
    /// The slowest joint's settling time (∞ if one never settles).
    pub fn worst_track_settle(&self) -> f64 {
        self.track_settle_s
            .iter()
            .map(|t| t.unwrap_or(f64::INFINITY))
            .fold(0.0, f64::max)
    }
}

/// What followed one payload event, up to the next event or the end of the run ("the window").
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EventMetrics {
    /// Event time (s).
    pub t: f64,
    /// `capture`, `release` or `set-payload`.
    pub kind: String,
    /// True payload after the event (kg).
    pub payload: f64,
    /// First change detection in the window minus the event time (None: none, or no test).
    pub detect_delay_s: Option<f64>,
    /// Time after the event from which |m̂ − m| ≤ 2 % of m to the window's end (None: never;
    /// for m = 0, 2 % of the mass before).
    pub reidentify_s: Option<f64>,
    /// Time after the event from which every |eᵢ| ≤ 0.01 rad to the window's end (None: never).
    pub recover_s: Option<f64>,
    /// Largest |eᵢ| in the window (rad).
    pub peak_error_after_event: f64,
    /// Largest |τᵢ| in the window (N·m).
    pub peak_tau_after_event: f64,
    /// Largest change of the system momentum's components across the event (None on a fixed
    /// base or for a set-payload).
    pub momentum_error: Option<f64>,
    /// Kinetic energy the event dissipated (J).
    pub energy_loss: f64,
}

/// The figures of every payload event of a run, from its trajectory (rows at the output rate)
/// and summary (events and detection times, exact).
pub fn event_metrics(
    tr: &Trajectory,
    summary: &Summary,
) -> Result<Vec<EventMetrics>, MetricsError> {
    if summary.events.is_empty() {
        return Ok(Vec::new());
    }
    let t = column(tr, "t")?;
    let m_hat = column(tr, "m_hat")?;
    let joints = joint_count(tr);
    let e = per_joint(tr, "e", joints)?;
    let tau = per_joint(tr, "tau", joints)?;
    let detections = summary
        .controller_marks
        .get("change_detections")
        .map_or(&[][..], Vec::as_slice);
    let mut out = Vec::new();
    for (i, ev) in summary.events.iter().enumerate() {
        let end = summary.events.get(i + 1).map_or(f64::INFINITY, |n| n.t);
        let window: Vec<usize> = (0..t.len())
            .filter(|&k| t[k] >= ev.t && t[k] < end)
            .collect();
        let since = |ok: &dyn Fn(usize) -> bool| -> Option<f64> {
            let mut from = None;
            for &k in &window {
                if ok(k) {
                    from.get_or_insert(t[k] - ev.t);
                } else {
                    from = None;
                }
            }
            from
        };
        let m = ev.payload_after;
        let tolerance = MASS_TOLERANCE * if m > 0.0 { m } else { ev.payload_before };
        let peak = |c: &[Vec<f64>]| {
            window
                .iter()
                .flat_map(|&k| c.iter().map(move |cj| cj[k].abs()))
                .fold(0.0, f64::max)
        };
        out.push(EventMetrics {
            t: ev.t,
            kind: ev.kind.to_string(),
            payload: m,
            detect_delay_s: detections
                .iter()
                .find(|&&d| d >= ev.t && d < end)
                .map(|d| d - ev.t),
            reidentify_s: since(&|k| (m_hat[k] - m).abs() <= tolerance),
            recover_s: since(&|k| e.iter().all(|ej| ej[k].abs() <= TRACK_TOLERANCE)),
            peak_error_after_event: peak(&e),
            peak_tau_after_event: peak(&tau),
            momentum_error: ev.momentum_error,
            energy_loss: ev.kinetic_energy_before - ev.kinetic_energy_after,
        });
    }
    Ok(out)
}

/// Every metric of a finished closed-loop run with true initial payload `payload`: the
/// claims', the payload events', the vibration figures and the design (what `reproduce` and
/// `sweep` report).
pub fn run_metrics(o: &Outcome, payload: f64) -> Result<RunMetrics, MetricsError> {
    let mut m = metrics(&o.trajectory, payload, o.summary.wall_s)?;
    m.events = event_metrics(&o.trajectory, &o.summary)?;
    m.vibration = o.summary.vibration.clone();
    m.design = o.summary.design.clone();
    m.saturated_s.clone_from(&o.summary.saturated_s);
    m.estimated = o
        .summary
        .controller_counters
        .contains_key("estimator_updates");
    Ok(m)
}

/// Why a trajectory has no metrics.
#[derive(Debug, PartialEq, thiserror::Error)]
pub enum MetricsError {
    /// A column the metrics need is missing (an open-loop trajectory).
    #[error("trajectory has no column {0}")]
    MissingColumn(String),
    /// No rows.
    #[error("trajectory has no rows")]
    Empty,
}

fn column(tr: &Trajectory, name: &str) -> Result<Vec<f64>, MetricsError> {
    tr.column(name)
        .map(Iterator::collect)
        .ok_or_else(|| MetricsError::MissingColumn(name.into()))
}

/// Joints of a closed-loop trajectory: how many `e{j}` columns it has (at least one).
fn joint_count(tr: &Trajectory) -> usize {
    (1..)
        .take_while(|j| tr.columns().iter().any(|c| *c == format!("e{j}")))
        .count()
        .max(1)
}

/// Columns `{prefix}1 … {prefix}{joints}`.
fn per_joint(tr: &Trajectory, prefix: &str, joints: usize) -> Result<Vec<Vec<f64>>, MetricsError> {
    (1..=joints)
        .map(|j| column(tr, &format!("{prefix}{j}")))
        .collect()
}

/// The metrics of a closed-loop trajectory with true payload `m` (the `payload` column instead
/// where there is one; the overshoot is against `m`).
pub fn metrics(tr: &Trajectory, m: f64, wall_s: f64) -> Result<RunMetrics, MetricsError> {
    let t = column(tr, "t")?;
    if t.is_empty() {
        return Err(MetricsError::Empty);
    }
    let joints = joint_count(tr);
    let e = per_joint(tr, "e", joints)?;
    let tau = per_joint(tr, "tau", joints)?;
    let f = per_joint(tr, "f", joints)?;
    let f_hat = per_joint(tr, "f_hat", joints)?;
    let m_hat = column(tr, "m_hat")?;
    // The true payload per row where the trajectory has it (it changes at payload events).
    let truth = tr
        .column("payload")
        .map_or_else(|| vec![m; t.len()], Iterator::collect);
    let modes: Vec<Vec<f64>> = (1..=joints)
        .filter_map(|l| tr.column(&format!("q{l}1")).map(Iterator::collect))
        .collect();
    let t_end = t[t.len() - 1];
    let settle = |ok: &dyn Fn(usize) -> bool| -> Option<f64> {
        let mut since = None;
        for (i, &ti) in t.iter().enumerate() {
            if ok(i) {
                since.get_or_insert(ti);
            } else {
                since = None;
            }
        }
        since
    };
    let rms = |c: &[f64], from: f64| {
        let v: Vec<f64> = t
            .iter()
            .zip(c)
            .filter(|(ti, _)| **ti >= from)
            .map(|(_, x)| *x)
            .collect();
        (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
    };
    let max_abs = |c: &[f64], from: f64| {
        t.iter()
            .zip(c)
            .filter(|(ti, _)| **ti >= from)
            .fold(0.0f64, |a, (_, x)| a.max(x.abs()))
    };
    let max_m = m_hat.iter().fold(f64::NEG_INFINITY, |a, x| a.max(*x));
    let net = |before: bool| {
        let v: Vec<f64> = (0..t.len())
            .filter(|&i| (t[i] < 2.5) == before)
            .map(|i| (0..joints).map(|j| (f[j][i] - f_hat[j][i]).powi(2)).sum())
            .collect();
        (v.iter().sum::<f64>() / v.len().max(1) as f64).sqrt()
    };
    Ok(RunMetrics {
        mass_settle_s: settle(&|i| (m_hat[i] - truth[i]).abs() <= MASS_TOLERANCE * truth[i]),
        mass_overshoot: ((max_m - m) / m).max(0.0),
        track_settle_s: e
            .iter()
            .map(|ej| settle(&|i| ej[i].abs() <= TRACK_TOLERANCE))
            .collect(),
        rms_error: e.iter().map(|ej| rms(ej, 0.0)).collect(),
        max_abs_error_last_2s: e.iter().map(|ej| max_abs(ej, t_end - 2.0)).collect(),
        max_abs_mode1_after_2s: modes.iter().map(|q| max_abs(q, 2.0)).collect(),
        rms_mode1_after_2s: modes.iter().map(|q| rms(q, 2.0)).collect(),
        rms_tau: tau.iter().map(|tj| rms(tj, 0.0)).collect(),
        wall_s,
        events: Vec::new(),
        vibration: None,
        design: None,
        saturated_s: None,
        estimated: true,
        network_error_rms: [net(true), net(false)],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A trajectory with the metric columns only.
    fn trajectory(rows: &[[f64; 12]]) -> Trajectory {
        let names = [
            "e1", "e2", "m_hat", "q11", "q21", "tau1", "tau2", "f1", "f2", "f_hat1", "f_hat2",
        ];
        let mut tr = Trajectory::with_columns(
            std::iter::once("t")
                .chain(names)
                .map(String::from)
                .collect(),
        );
        for r in rows {
            tr.push(r);
        }
        tr
    }

    #[test]
    fn settling_is_from_the_last_entry_into_the_band() {
        let tr = trajectory(&[
            [0.0, -1.0, 0.5, 1.0, 0.0, 0.0, 1.0, 1.0, 3.0, 0.0, 0.0, 0.0],
            [
                1.0, 0.005, 0.02, 5.95, 0.0, 0.0, 1.0, 1.0, 3.0, 0.0, 0.0, 0.0,
            ],
            [
                2.0, 0.02, 0.001, 6.3, 0.0, 0.0, 1.0, 1.0, 3.0, 0.0, 0.0, 0.0,
            ],
            [
                3.0, 0.001, 0.001, 6.05, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 0.0,
            ],
            [
                4.0, 0.001, 0.001, 6.0, 0.0, 0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 0.0,
            ],
        ]);
        let m = metrics(&tr, 6.0, 0.0).expect("metrics");
        assert_eq!(m.track_settle_s, [Some(3.0), Some(2.0)]);
        assert_eq!(m.mass_settle_s, Some(3.0));
        assert!((m.mass_overshoot - 0.05).abs() < 1e-12);
        assert_eq!(m.max_abs_error_last_2s, [0.02, 0.001]);
        assert_eq!(m.network_error_rms, [3.0, 0.0]);
        let never = metrics(
            &trajectory(&[[0.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]]),
            6.0,
            0.0,
        )
        .expect("metrics");
        assert_eq!(never.mass_settle_s, None);
        assert_eq!(never.track_settle_s, [None, None]);
    }

    #[test]
    fn missing_columns_are_an_error() {
        let mut tr = Trajectory::with_columns(vec!["t".into(), "e1".into()]);
        tr.push(&[0.0, 1.0]);
        assert_eq!(
            metrics(&tr, 6.0, 0.0),
            Err(MetricsError::MissingColumn("tau1".into()))
        );
    }
}
