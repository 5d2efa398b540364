//! `flexarm reproduce` on shortened runs: every file, the summary's keys, and byte-identical
//! results on a second run apart from `wall_s`.

use std::path::Path;
use std::process::Command;

const RUNS: [&str; 8] = [
    "ann-dm0.5",
    "ann-dm5",
    "ct-baseline-dm5",
    "lqr-off-dm0.5",
    "lqr-off-dm5",
    "w-ann-dm0.5",
    "w-ann-dm5",
    "w-dm5",
];
const CAPTURE_RUNS: [&str; 4] = ["ann", "computed-torque", "w-ann", "w-ann-no-detection"];
const KEYS: [&str; 14] = [
    "peak_deflection_ratio",
    "payload_error_rms",
    "residual_vibration_rms",
    "torque_rate_rms",
    "valid",
    "mass_settle_s",
    "mass_overshoot",
    "track_settle_s",
    "rms_error",
    "max_abs_error_last_2s",
    "max_abs_mode1_after_2s",
    "rms_mode1_after_2s",
    "rms_tau",
    "wall_s",
];

fn reproduce(out: &Path) {
    let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let o = Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .args(["reproduce", "--duration", "0.4", "--scenarios"])
        .arg(&scenarios)
        .arg("--out")
        .arg(out)
        .output()
        .expect("run flexarm");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// Significant digits of the longest float literal in `text` (JSON or CSV), and it.
fn most_digits(text: &str) -> (usize, String) {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '.' || c == '-' || c == '+'))
        .filter(|t| t.contains(['.', 'e']) && t.parse::<f64>().is_ok())
        .map(|t| {
            let mantissa = t.split(['e', 'E']).next().unwrap_or_default();
            let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
            let n = digits.trim_start_matches('0').trim_end_matches('0').len();
            (n, t.to_string())
        })
        .max()
        .unwrap_or_default()
}

/// The text of an SVG's text elements.
fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| t.split_once('>').map(|(_, r)| r))
        .filter_map(|r| r.split_once("</text>").map(|(x, _)| x.trim().to_string()))
        .collect()
}

fn without_wall(json: &str) -> serde_json::Value {
    let mut v: serde_json::Value = serde_json::from_str(json).expect("JSON");
    fn strip(v: &mut serde_json::Value) {
        match v {
            serde_json::Value::Object(m) => {
                m.remove("wall_s");
                m.values_mut().for_each(strip);
            }
            serde_json::Value::Array(a) => a.iter_mut().for_each(strip),
            _ => {}
        }
    }
    strip(&mut v);
    v
}

#[test]
fn writes_every_file_and_repeats_exactly() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    reproduce(&a);
    reproduce(&b);
    let summary = std::fs::read_to_string(a.join("summary.json")).expect("summary.json");
    let json: serde_json::Value = serde_json::from_str(&summary).expect("JSON");
    for (profile, run) in ["paper", "improved"]
        .into_iter()
        .flat_map(|p| RUNS.map(|r| (p, r)))
        .chain(CAPTURE_RUNS.map(|r| ("capture", r)))
    {
        let m = &json[profile][run];
        for key in KEYS {
            assert!(m.get(key).is_some(), "{profile}.{run} lacks {key}");
        }
        for f in ["trajectory.csv", "summary.json"] {
            let (x, y) = (
                a.join(profile).join(run).join(f),
                b.join(profile).join(run).join(f),
            );
            let (x, y) = (
                std::fs::read_to_string(x).expect("file"),
                std::fs::read_to_string(y).expect("file"),
            );
            if f.ends_with(".csv") {
                assert_eq!(x, y, "{run}/{f} differs between runs");
            } else {
                assert_eq!(
                    without_wall(&x),
                    without_wall(&y),
                    "{run}/{f} differs between runs"
                );
            }
        }
    }
    assert_eq!(
        without_wall(&summary),
        without_wall(&std::fs::read_to_string(b.join("summary.json")).expect("b"))
    );
    for (profile, fig) in [
        "payload-estimate",
        "network-estimate",
        "tracking-dm0.5",
        "tracking-dm5",
        "modes-dm5",
        "modes-lqr-off-dm5",
    ]
    .map(|f| ("paper", f))
    .into_iter()
    .chain(["payload-estimate", "tracking-error", "torques"].map(|f| ("capture", f)))
    {
        for ext in ["svg", "png"] {
            let (x, y) = (
                a.join(format!("{profile}/plots/{fig}.{ext}")),
                b.join(format!("{profile}/plots/{fig}.{ext}")),
            );
            let (x, y) = (
                std::fs::read(&x).expect("figure"),
                std::fs::read(&y).expect("figure"),
            );
            assert!(x.len() > 1000, "{fig}.{ext} is empty");
            assert_eq!(x, y, "{fig}.{ext} differs between runs");
        }
    }
    // Numbers rounded to what they mean: no float residue in any summary or trajectory.
    let (digits, longest) = most_digits(&summary);
    assert!(digits <= 12, "summary.json prints {longest}");
    for (profile, run) in [
        ("paper", "w-ann-dm5"),
        ("improved", "ct-baseline-dm5"),
        ("capture", "w-ann"),
    ] {
        for f in ["summary.json", "trajectory.csv"] {
            let text = std::fs::read_to_string(a.join(profile).join(run).join(f)).expect("file");
            let (digits, longest) = most_digits(&text);
            assert!(digits <= 12, "{profile}/{run}/{f} prints {longest}");
        }
    }
    // Tick labels never read "-0"; the modes figure plots deflections exactly when the
    // trajectory has them.
    for profile in ["paper", "improved", "capture"] {
        for entry in std::fs::read_dir(a.join(profile).join("plots")).expect("plots") {
            let path = entry.expect("entry").path();
            if path.extension().is_some_and(|x| x == "svg") {
                let svg = std::fs::read_to_string(&path).expect("svg");
                for t in svg_texts(&svg) {
                    if let Ok(v) = t.parse::<f64>() {
                        assert!(!t.starts_with('-') || v < 0.0, "{}: {t}", path.display());
                    }
                }
            }
        }
    }
    let header = std::fs::read_to_string(a.join("paper/w-ann-dm5/trajectory.csv"))
        .expect("trajectory")
        .lines()
        .next()
        .expect("header")
        .to_string();
    let modes =
        svg_texts(&std::fs::read_to_string(a.join("paper/plots/modes-dm5.svg")).expect("svg"));
    let deflection = header.split(',').any(|c| c == "w2");
    assert_eq!(
        modes.iter().any(|t| t.contains("deflection w2")),
        deflection,
        "{modes:?}"
    );
    assert_eq!(
        modes.iter().any(|t| t.contains("modal coordinate q21")),
        !deflection
    );
    let report = std::fs::read_to_string(a.join("report.md")).expect("report.md");
    assert!(
        report.contains("](paper/plots/tracking-dm5.png)"),
        "{report}"
    );
    assert!(
        report.contains("| claim |") && report.matches("reproduced").count() >= 5,
        "{report}"
    );
    // The capture profile has its own section, not a column of the paper's claims.
    assert!(report.contains("## Varying load: capture"), "{report}");
    // The stiffness study: its own section, one row per stiffness, and its figure.
    assert!(report.contains("## Stiffness study"), "{report}");
    for factor in ["| 1 |", "| 10 |", "| 100 |"] {
        assert!(report.contains(factor), "{report}");
    }
    assert!(
        report.contains("](stiffness/plots/claims-vs-stiffness.png)"),
        "{report}"
    );
    for ext in ["svg", "png"] {
        let f = a.join(format!("stiffness/plots/claims-vs-stiffness.{ext}"));
        assert!(std::fs::metadata(&f).expect("study figure").len() > 1000);
    }
    let claims = report
        .lines()
        .find(|l| l.starts_with("| claim |"))
        .expect("claims table");
    assert!(!claims.contains("capture"), "{claims}");
}

/// The capture profile at full length: both events in every run's metrics and the report's
/// verdict lines, from the real binary.
#[test]
fn the_capture_profile_reports_both_events() {
    let dir = tempfile::tempdir().expect("temp dir");
    let scenarios = dir.path().join("scenarios");
    let capture = scenarios.join("capture");
    std::fs::create_dir_all(&capture).expect("mkdir");
    let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/capture");
    for run in CAPTURE_RUNS {
        let name = format!("{run}.toml");
        std::fs::copy(shipped.join(&name), capture.join(&name)).expect("copy");
    }
    let out = dir.path().join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_flexarm"))
        .args(["reproduce", "--scenarios"])
        .arg(&scenarios)
        .arg("--out")
        .arg(&out)
        .output()
        .expect("run flexarm");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("json"))
            .expect("JSON");
    for run in CAPTURE_RUNS {
        let events = json["capture"][run]["events"].as_array().expect("events");
        assert_eq!(events.len(), 2, "{run}");
        for key in [
            "detect_delay_s",
            "reidentify_s",
            "recover_s",
            "peak_error_after_event",
            "peak_tau_after_event",
            "momentum_error",
            "energy_loss",
        ] {
            assert!(events[0].get(key).is_some(), "{run} lacks {key}");
        }
    }
    // The targets read "met" only if W-ANN's run stayed inside the model's validity.
    let report = std::fs::read_to_string(out.join("report.md")).expect("report.md");
    let verdict = match json["capture"]["w-ann"]["valid"].as_bool().expect("valid") {
        true => "**met**",
        false => "**outside the model's validity",
    };
    assert!(
        report.contains(&format!("within 0.5 s of each event: {verdict}"))
            && report.contains(&format!("within 2 s of each event: {verdict}")),
        "{report}"
    );
}
