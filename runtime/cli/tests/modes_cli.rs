//! `flexarm modes`: the runtime's modal analysis of the generated M agrees with the
//! generator's own frequencies (computed by quadrature without the symbolic derivation), the
//! strain-energy shares are a partition, a payload lowers the frequencies, and the
//! convergence column flags exactly the frequencies beyond the tolerance.

use flexarm_cli::modes::report;
use std::process::{Command, Output};

fn flexarm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .args(args)
        .output()
        .expect("run flexarm")
}

/// Every registered model with modes: at θ = 0 without payload the held and free
/// frequencies from the generated mass matrix equal the generated crate's constants.
#[test]
fn frequencies_at_zero_match_the_generators() {
    let mut checked = 0;
    for model in flexarm_registry::MODELS {
        if model.shape().modes == 0 {
            continue;
        }
        let r = report(*model, None, 0.0).unwrap_or_else(|e| panic!("{}: {e}", model.name()));
        let c = model.mode_convergence();
        for (kind, modes, generated) in [("held", &r.held, c.held), ("free", &r.free, c.free)] {
            assert_eq!(modes.len(), generated.len(), "{}", model.name());
            for (m, &g) in modes.iter().zip(generated) {
                let rel = (m.frequency - g).abs() / g;
                assert!(
                    rel < 1e-9,
                    "{} {kind} mode {}: runtime {} vs generated {g} ({rel:e})",
                    model.name(),
                    m.mode,
                    m.frequency
                );
            }
        }
        checked += 1;
    }
    assert!(checked >= 5, "{checked} models with modes");
}

/// The links' strain-energy shares of every mode sum to 1, a rigid link's is 0, and modes
/// count from 1.
#[test]
fn strain_energy_shares_partition_each_mode() {
    let chain4 = flexarm_registry::find("chain4").expect("chain4");
    let r = report(chain4, Some(&[0.3, -0.4, 0.2, 0.5]), 0.7).expect("modes");
    let rigid: Vec<usize> = (0..chain4.shape().modes_per_link.len())
        .filter(|&l| chain4.shape().modes_per_link[l] == 0)
        .collect();
    assert!(!rigid.is_empty(), "chain4 has a rigid link");
    for (k, m) in r.held.iter().chain(&r.free).enumerate() {
        assert_eq!(m.mode, k % r.held.len() + 1);
        let total: f64 = m.link_strain_energy.iter().sum();
        assert!((total - 1.0).abs() < 1e-12, "mode {}: {total}", m.mode);
        assert!(m.link_strain_energy.iter().all(|&s| s >= 0.0));
        for &l in &rigid {
            assert_eq!(m.link_strain_energy[l], 0.0);
        }
    }
}

/// A payload at the tip adds inertia: every held frequency falls, none rises.
#[test]
fn a_payload_lowers_the_held_frequencies() {
    let model = flexarm_registry::find("shen2023").expect("shen2023");
    let theta = [0.5, -0.3];
    let empty = report(model, Some(&theta), 0.0).expect("modes");
    let loaded = report(model, Some(&theta), 2.0).expect("modes");
    for (e, l) in empty.held.iter().zip(&loaded.held) {
        assert!(
            l.frequency <= e.frequency,
            "mode {}: {l:?} vs {e:?}",
            e.mode
        );
    }
    assert!(loaded.held[0].frequency < 0.9 * empty.held[0].frequency);
}

/// The JSON form carries the convergence rows; the text form marks exactly the rows beyond
/// the tolerance, and the command warns on stderr with their count.
#[test]
fn json_and_table_flag_the_unconverged_frequencies() {
    let out = flexarm(&["modes", "--model", "tip_mount", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    let rows = json["convergence"]["rows"].as_array().expect("rows");
    let tolerance = json["convergence"]["tolerance"]
        .as_f64()
        .expect("tolerance");
    let off = rows
        .iter()
        .filter(|r| r["error"].as_f64().expect("error").abs() > tolerance)
        .count();
    assert!(
        off > 0,
        "tip_mount with 3 modes per link has unconverged upper modes"
    );
    assert_eq!(json["theta"], serde_json::json!([0.0, 0.0]));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(&format!(
            "warning: tip_mount: {off} of its {} retained",
            rows.len()
        )),
        "{stderr}"
    );
    let text = flexarm(&["modes", "--model", "tip_mount"]);
    assert!(text.status.success());
    let table = String::from_utf8_lossy(&text.stdout);
    assert_eq!(table.matches("unconverged").count(), off, "{table}");
    assert!(
        table.contains("joints held") && table.contains("joints free"),
        "{table}"
    );
}
