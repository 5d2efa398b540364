//! Controllers designed from the model (`design = "from-model"`, docs/model.md §9) on the
//! paper's arm at EI × 1, 10, 100 and on chain3 and chain4: every W-ANN run stays bounded,
//! does not chatter and settles to 0.01 rad, with no per-run setting; and the vibration
//! figures of summary.json (docs/model.md §10) agree with the trajectory they summarise.

use flexarm::catalog::AnyModel;
use flexarm::control::design::{Design, DesignRequest, Designer};
use flexarm::control::path::Path;
use flexarm::model::GeneratedModel;
use flexarm::scenario::Scenario;
use flexarm::sim::engine::Outcome;
use flexarm::sim::vibration::VALIDITY_LIMIT;
use flexarm_cli::metrics::{metrics, RunMetrics};
use flexarm_registry::{run_scenario, Rigid2, Shen2023, Shen2023Ei100};
use flexarm_tests::workspace_root;

fn run(file: &str) -> (Outcome, RunMetrics, Design) {
    let path = workspace_root().join(file);
    let sc = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
    let o = run_scenario(&sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{file}: {e}"));
    let m = metrics(&o.trajectory, sc.run.payload, 0.0).unwrap_or_else(|e| panic!("{file}: {e}"));
    let d = o
        .summary
        .design
        .clone()
        .expect("a from-model run records its design");
    (o, m, d)
}

/// The torque of a loop that does not chatter varies at the rates of the dynamics it controls,
/// not at the sample rate: RMS(τ̇) ≤ 0.2·ω_max·RMS(τ) per joint, ω_max the fastest retained
/// mode. Chatter at the hold's rate varies at ~1/T ≥ 5·ω_max (the design keeps ω_max·T ≤ 0.2).
/// A loop that chatters also blows its torque up, which the 1 kN·m cap on |τ| catches (the
/// unstable EI × 100 loop at twice the design's gain and 5 kHz: RMS τ 1967 N·m).
fn torque_rate_bound(d: &Design, m: &RunMetrics) -> Vec<f64> {
    m.rms_tau
        .iter()
        .map(|t| 0.2 * d.omega_max_mode * t)
        .collect()
}

/// Runs the W-ANN files, two at a time, and checks each against the acceptance; returns the
/// settling times for the message.
fn check_w_ann(files: &[(&str, f64)]) {
    let results: Vec<_> = std::thread::scope(|s| {
        files
            .chunks(2)
            .flat_map(|pair| {
                let handles: Vec<_> = pair
                    .iter()
                    .map(|(f, limit)| s.spawn(move || (f, *limit, run(f))))
                    .collect();
                handles
                    .into_iter()
                    .map(|h| h.join().expect("run"))
                    .collect::<Vec<_>>()
            })
            .collect()
    });
    for (file, limit, (o, m, d)) in results {
        let v = o.summary.vibration.as_ref().expect("closed-loop figures");
        let settle = m.worst_track_settle();
        assert!(
            settle <= limit,
            "{file}: settles at {settle} s, the acceptance holds {limit} s"
        );
        assert!(
            m.max_abs_error_last_2s.iter().all(|e| *e <= 0.01),
            "{file}: {:?}",
            m.max_abs_error_last_2s
        );
        for (j, (rate, bound)) in v
            .torque_rate_rms
            .iter()
            .zip(torque_rate_bound(&d, &m))
            .enumerate()
        {
            assert!(
                *rate <= bound,
                "{file}: joint {} torque rate RMS {rate} N·m/s above {bound}",
                j + 1
            );
        }
        assert!(
            o.summary.max_abs_tau.iter().all(|t| *t < 1e3),
            "{file}: {:?}",
            o.summary.max_abs_tau
        );
    }
}

#[test]
fn w_ann_designed_from_the_model_tracks_at_three_stiffnesses() {
    // Settling times measured (s): EI × 1 1.37, × 10 4.31, × 100 1.68; held with 0.3 s margin.
    check_w_ann(&[
        ("scenarios/stiffness/ei1-w-ann-dm5.toml", 1.7),
        ("scenarios/stiffness/ei10-w-ann-dm5.toml", 4.6),
        ("scenarios/stiffness/ei100-w-ann-dm5.toml", 2.0),
    ]);
}

#[test]
fn w_ann_designed_from_the_model_tracks_on_chain3_and_chain4() {
    // Neither leaves the 0.01 rad band after t = 0 (the via-point path starts at rest).
    check_w_ann(&[
        ("scenarios/examples/chain3-from-model.toml", 0.3),
        ("scenarios/examples/chain4-from-model.toml", 0.3),
    ]);
}

/// The rules of docs/model.md §9 on the paper's arm and its stiff twin, checked from their
/// definitions (not from recorded numbers): EI × 100 scales every mode by 10, so ω₁ does, ω_c
/// by √10, and the law switches to the slow subsystem where ω₁/ω_c ≥ 3.
#[test]
fn the_design_follows_its_rules() {
    let request = |period| DesignRequest {
        nominal_payload: 1.0,
        path: &Path::Paper,
        joints: 2,
        duration: 10.0,
        period,
    };
    let soft = Shen2023.design(&request(1e-3)).expect("design");
    let stiff = Shen2023Ei100.design(&request(1e-3)).expect("design");
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs();
    assert!(close(soft.omega_path, 0.2 * std::f64::consts::PI));
    assert!(close(stiff.omega_first_mode, 10.0 * soft.omega_first_mode));
    assert!(close(stiff.omega_max_mode, 10.0 * soft.omega_max_mode));
    assert!(close(stiff.omega_slow, 10f64.sqrt() * soft.omega_slow));
    for d in [&soft, &stiff] {
        assert!(d.omega_path < d.omega_slow && d.omega_slow < d.omega_first_mode);
        assert!(close(d.separation, d.omega_first_mode / d.omega_slow));
        assert_eq!(d.inverse_dynamics == "slow", d.separation >= 3.0);
        assert!(d.lqr_r.iter().all(|r| *r > 0.0) && d.lqr_q.iter().all(|q| *q > 0.0));
        assert!(d.min_excitation > 0.0 && d.td_h0 >= 1e-3);
    }
    assert_eq!(soft.inverse_dynamics, "full");
    assert_eq!(stiff.inverse_dynamics, "slow");
    // The full law's gains follow the period; the slow law's rate bound does not.
    let soft_fast = Shen2023.design(&request(2e-4)).expect("design");
    assert!(close(soft_fast.kv[0], 5.0 * soft.kv[0]));
    let stiff_fast = Shen2023Ei100.design(&request(2e-4)).expect("design");
    assert!(close(stiff_fast.min_control_rate, stiff.min_control_rate));
    assert!(
        Rigid2.design(&request(1e-3)).is_err(),
        "an all-rigid arm has no mode to design against"
    );
}

/// The design records how converged the frequencies it used are, from the generated crate's
/// constants: on the stiff arm the highest free mode (which bounds the control rate) is the
/// 4th, unconverged with 2 modes per link.
#[test]
fn the_design_records_whether_its_frequencies_are_converged() {
    use flexarm_registry::flexarm_model_shen2023_ei100 as stiff;
    let request = DesignRequest {
        nominal_payload: 1.0,
        path: &Path::Paper,
        joints: 2,
        duration: 10.0,
        period: 1e-3,
    };
    let c = Shen2023Ei100
        .design(&request)
        .expect("design")
        .mode_convergence;
    assert_eq!(c.first_held.frequency, stiff::HELD_FREQUENCIES[0]);
    assert_eq!(c.first_held.reference, stiff::HELD_FREQUENCIES_REFERENCE[0]);
    let (held, free) = (c.highest_held, c.highest_free);
    assert_eq!((held.mode, free.mode), (stiff::MODES, stiff::MODES));
    assert_eq!(free.frequency, stiff::FREE_FREQUENCIES[stiff::MODES - 1]);
    assert_eq!(
        free.reference,
        stiff::FREE_FREQUENCIES_REFERENCE[stiff::MODES - 1]
    );
    assert!(c.first_held.within(c.tolerance) && held.within(c.tolerance));
    assert!(!free.within(c.tolerance) && !c.converged);
    let w = c.warning.clone().expect("a warning");
    assert!(w.contains("joints-free mode 4"), "{w}");
}

/// summary.json's vibration figures against the trajectory's columns: the peak deflection is
/// at least every output row's |w|, the ratio is that over the link length, and the validity
/// flag follows the limit; the improved profile's arm bends past it, the EI × 100 arm does not.
#[test]
fn vibration_figures_summarise_the_trajectory() {
    for (file, expect_valid) in [
        ("scenarios/improved/w-ann-dm5.toml", false),
        ("scenarios/stiffness/ei100-w-ann-dm5.toml", true),
    ] {
        let path = workspace_root().join(file);
        let mut sc = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
        sc.run.shorten((4.0 * sc.run.control_rate) as usize);
        let o = run_scenario(&sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{file}: {e}"));
        let v = o.summary.vibration.as_ref().expect("figures");
        let lengths = <Shen2023 as GeneratedModel<
            { flexarm_registry::flexarm_model_shen2023::DOF },
        >>::LINK_LENGTHS;
        for (l, length) in lengths.iter().enumerate() {
            let w: Vec<f64> = o
                .trajectory
                .column(&format!("w{}", l + 1))
                .expect("w column")
                .collect();
            let row_peak = w.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            assert!(v.peak_deflection[l] >= row_peak, "{file}: link {}", l + 1);
            // Control samples see at most a little more than the 100 Hz rows.
            assert!(
                v.peak_deflection[l] <= 1.2 * row_peak + 1e-9,
                "{file}: link {}",
                l + 1
            );
            assert!((v.peak_deflection_ratio[l] - v.peak_deflection[l] / length).abs() < 1e-15);
        }
        assert_eq!(
            v.valid,
            v.peak_deflection_ratio.iter().all(|r| *r <= VALIDITY_LIMIT)
        );
        assert_eq!(v.valid, expect_valid, "{file}: {v:?}");
        assert!(v.payload_error_rms.is_finite() && v.payload_error_rms >= 0.0);
    }
}

/// After a via-point path ends, `residual_vibration_rms_after_path` is the RMS of each link's
/// peak deflection from then on: at 2 kHz against the 100 Hz rows' `w` columns it agrees to a
/// few per cent; a path that never ends (the paper's), or a run stopped before the path's end,
/// has no such figure.
#[test]
fn the_vibration_after_the_path_is_measured_from_its_end() {
    let path = workspace_root().join("scenarios/examples/chain3-w-ann.toml");
    let sc = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
    let end = match &sc.run_config(
        &flexarm_registry::Chain3.shape(),
        flexarm_registry::Chain3.coordinates(),
        &flexarm_registry::Chain3,
    ) {
        Ok(c) => match &c.control {
            flexarm::sim::engine::Control::Composite(s) => s.path.end().expect("via-points end"),
            _ => panic!("closed loop"),
        },
        Err(e) => panic!("{e}"),
    };
    assert!(
        end + 3.0 <= sc.run.duration,
        "the path ends {end} s into a {} s run",
        sc.run.duration
    );
    let o = run_scenario(&sc, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    let v = o.summary.vibration.as_ref().expect("figures");
    let after = v
        .residual_vibration_rms_after_path
        .as_ref()
        .expect("a path that ends");
    let t: Vec<f64> = o.trajectory.column("t").expect("t").collect();
    let flexible: Vec<usize> = (0..3)
        .filter(|l| o.trajectory.column(&format!("w{}", l + 1)).is_some())
        .collect();
    assert_eq!(after.len(), flexible.len());
    for (k, &l) in flexible.iter().enumerate() {
        let w: Vec<f64> = o
            .trajectory
            .column(&format!("w{}", l + 1))
            .expect("w")
            .collect();
        let rows: Vec<f64> = t
            .iter()
            .zip(&w)
            .filter(|(t, _)| **t >= end)
            .map(|(_, w)| w * w)
            .collect();
        let rms = (rows.iter().sum::<f64>() / rows.len() as f64).sqrt();
        assert!(
            (after[k] - rms).abs() <= 0.05 * rms + 1e-12,
            "link {}: {} vs rows {rms}",
            l + 1,
            after[k]
        );
    }
    // A run that stops before the path's end measured nothing after it.
    let mut short = sc.clone();
    short.run.shorten((2.0 * sc.run.control_rate) as usize);
    let o = run_scenario(&short, &mut |_, _| {}).unwrap_or_else(|e| panic!("{e}"));
    let v = o.summary.vibration.as_ref().expect("figures");
    assert!(v.residual_vibration_rms_after_path.is_none());
    let (paper, _, _) = run("scenarios/stiffness/ei100-w-dm5.toml");
    assert!(paper
        .summary
        .vibration
        .as_ref()
        .expect("figures")
        .residual_vibration_rms_after_path
        .is_none());
}
