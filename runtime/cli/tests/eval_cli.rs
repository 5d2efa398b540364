//! `flexarm eval`: stable JSON keys and shapes, values equal to the library's, and clear
//! errors with exit code 2 for bad arguments.

use flexarm::model::deflection::{LinkDeflection, LinkPeak};
use flexarm::GeneratedModel;
use flexarm_registry::{flexarm_model_shen2023 as paper, Shen2023};
use std::process::{Command, Output};

const ZETA: &str = "0.3,-0.2,0.4,0.7,-0.5,0.01,-0.004,0.2,-0.03";
const ZETA_DOT: &str = "0.1,0.05,-0.2,0.3,0.6,0.02,-0.01,0.4,0.1";

fn flexarm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .args(args)
        .output()
        .expect("run flexarm")
}

fn parse(s: &str) -> [f64; paper::DOF] {
    let v: Vec<f64> = s.split(',').map(|x| x.parse().expect("number")).collect();
    v.try_into().expect("nine values")
}

#[test]
fn paper_model_json() {
    let out = flexarm(&[
        "eval",
        "--model",
        "shen2023",
        "--zeta",
        ZETA,
        "--zeta-dot",
        ZETA_DOT,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    let names: Vec<&str> = json["coordinates"]
        .as_array()
        .expect("coordinates")
        .iter()
        .map(|v| v.as_str().expect("name"))
        .collect();
    assert_eq!(
        names,
        ["x0", "y0", "theta0", "theta1", "theta2", "q11", "q12", "q21", "q22"]
    );
    let (zeta, zeta_dot) = (parse(ZETA), parse(ZETA_DOT));
    let trig = Shen2023::trig(&zeta);
    let (mut m0, mut cm, mut h0, mut ch) =
        ([[0.0; 9]; 9], [[0.0; 9]; 9], [[0.0; 9]; 9], [[0.0; 9]; 9]);
    Shen2023::mass_matrix(&zeta, &trig, &mut m0, &mut cm);
    Shen2023::coriolis_matrix(&zeta, &zeta_dot, &trig, &mut h0, &mut ch);
    let mut k = [[0.0; 9]; 9];
    for (i, row) in k.iter_mut().enumerate() {
        row[i] = Shen2023::STIFFNESS[i];
    }
    for (key, want) in [("M0", m0), ("Cm", cm), ("H0", h0), ("CH", ch), ("K", k)] {
        let rows = json[key].as_array().unwrap_or_else(|| panic!("key {key}"));
        assert_eq!(rows.len(), 9, "{key}");
        for (i, row) in rows.iter().enumerate() {
            let row = row.as_array().expect("row");
            assert_eq!(row.len(), 9, "{key} row {i}");
            for (j, v) in row.iter().enumerate() {
                // serde_json prints the shortest round-trip form, so values are exact.
                assert_eq!(v.as_f64().expect("number"), want[i][j], "{key}[{i}][{j}]");
            }
        }
    }
    assert!(k[7][7] > 0.0 && m0[0][0] > 0.0);
    // The payload point and its Jacobian (2 × 9), exact as well.
    let rp = Shen2023::payload_position(&zeta, &trig);
    let mut jp = [[0.0; 9]; 2];
    Shen2023::payload_jacobian(&zeta, &trig, &mut jp);
    let got: Vec<f64> =
        serde_json::from_value(json["payload_position"].clone()).expect("payload_position");
    assert_eq!(got, rp, "payload_position");
    let got: Vec<Vec<f64>> =
        serde_json::from_value(json["payload_jacobian"].clone()).expect("payload_jacobian");
    assert_eq!(got.len(), 2, "payload_jacobian: rows x, y");
    for (axis, row) in got.iter().enumerate() {
        assert_eq!(row, &jp[axis], "payload_jacobian[{axis}]");
    }
    // The base position moves the payload point one for one.
    assert_eq!(
        (jp[0][0], jp[0][1], jp[1][0], jp[1][1]),
        (1.0, 0.0, 0.0, 1.0)
    );
    // The link lengths and each flexible link's peak deflection, exact as well.
    let got: Vec<f64> = serde_json::from_value(json["link_lengths"].clone()).expect("link_lengths");
    assert_eq!(got, [2.0, 2.5], "link_lengths");
    let table = LinkDeflection::new::<Shen2023, { paper::DOF }>();
    let mut want = vec![LinkPeak::default(); table.flexible_links()];
    table.peaks(&zeta[paper::MODE_START..], &mut want);
    let got = json["link_deflection"].as_array().expect("link_deflection");
    assert_eq!(got.len(), 2, "both links are flexible");
    for (g, w) in got.iter().zip(&want) {
        let field = |k: &str| g[k].as_f64().unwrap_or_else(|| panic!("{k} in {g}"));
        assert_eq!(g["link"].as_u64(), Some(w.link as u64), "{g}");
        assert_eq!(
            (field("deflection"), field("x"), field("ratio")),
            (w.deflection, w.x, w.ratio),
            "{g}"
        );
    }
    assert!(want.iter().all(|p| p.deflection != 0.0), "{want:?}");
}

#[test]
fn negative_values_are_accepted() {
    let out = flexarm(&[
        "eval",
        "--model",
        "rigid2",
        "--zeta",
        "-1,-2,-0.5,0.2,-3",
        "--zeta-dot",
        "0,0,0,0,-1",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A fixed base has no base coordinates: J_p has one column per joint and mode, and at
/// ζ = 0 the payload point is at the straight arm's tip, (l0 + Σ li, 0).
#[test]
fn fixed_base_payload_point() {
    use flexarm_registry::flexarm_model_fixed2 as fixed2;
    let out = flexarm(&[
        "eval",
        "--model",
        "fixed2",
        "--zeta",
        "0,0,0,0,0",
        "--zeta-dot",
        "0,0,0,0,0",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    let rp: Vec<f64> = serde_json::from_value(json["payload_position"].clone()).expect("rp");
    let jp: Vec<Vec<f64>> = serde_json::from_value(json["payload_jacobian"].clone()).expect("jp");
    let reach = fixed2::parameters::JOINT_OFFSET + fixed2::parameters::LENGTH.iter().sum::<f64>();
    assert!((rp[0] - reach).abs() < 1e-12 && rp[1] == 0.0, "{rp:?}");
    assert_eq!(jp.len(), 2);
    assert!(jp.iter().all(|row| row.len() == fixed2::DOF), "{jp:?}");
}

fn fails(args: &[&str], needle: &str) {
    let out = flexarm(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains(needle), "expected {needle:?} in: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(out.stdout.is_empty(), "no JSON on error");
}

#[test]
fn wrong_length_names_the_argument_and_coordinates() {
    fails(
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            "1,2,3",
            "--zeta-dot",
            ZETA_DOT,
        ],
        "--zeta: model shen2023 needs 9",
    );
    fails(
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            ZETA,
            "--zeta-dot",
            "1",
        ],
        "--zeta-dot",
    );
}

#[test]
fn unknown_model_lists_the_allowed_ones() {
    fails(
        &[
            "eval",
            "--model",
            "shen2024",
            "--zeta",
            ZETA,
            "--zeta-dot",
            ZETA_DOT,
        ],
        "registered by cargo xtask regenerate): chain3, chain4,",
    );
}

#[test]
fn non_numbers_and_non_finite_values_are_rejected() {
    fails(
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            "a,b",
            "--zeta-dot",
            ZETA_DOT,
        ],
        "--zeta",
    );
    fails(
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            "0,0,0,0,0,0,0,0,NaN",
            "--zeta-dot",
            ZETA_DOT,
        ],
        "must be finite",
    );
    fails(
        &[
            "eval",
            "--model",
            "shen2023",
            "--zeta",
            ZETA,
            "--zeta-dot",
            "0,0,0,0,0,0,0,0,inf",
        ],
        "q22",
    );
}

#[test]
fn payload_adds_m_and_h_at_that_mass() {
    let rows = |v: &serde_json::Value, key: &str| -> Vec<Vec<f64>> {
        serde_json::from_value(v[key].clone()).unwrap_or_else(|e| panic!("{key}: {e}"))
    };
    let args = [
        "eval",
        "--model",
        "shen2023",
        "--zeta",
        ZETA,
        "--zeta-dot",
        ZETA_DOT,
    ];
    let without: serde_json::Value =
        serde_json::from_slice(&flexarm(&args).stdout).expect("one JSON object");
    assert!(without.get("M").is_none() && without.get("payload").is_none());
    let out = flexarm(&[&args[..], &["--payload", "6"]].concat());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(json["payload"], 6.0);
    for (full, base, regressor) in [("M", "M0", "Cm"), ("H", "H0", "CH")] {
        let (f, a, b) = (rows(&json, full), rows(&json, base), rows(&json, regressor));
        for i in 0..paper::DOF {
            for j in 0..paper::DOF {
                assert_eq!(f[i][j], a[i][j] + 6.0 * b[i][j], "{full}[{i}][{j}]");
            }
        }
    }
}
