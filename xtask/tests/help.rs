//! `cargo xtask --help` and each task's `--help` print their usage and exit 0.

use std::process::Command;

fn help(args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_xtask"))
        .args(args)
        .output()
        .expect("run xtask");
    assert_eq!(o.status.code(), Some(0), "{args:?}: {o:?}");
    assert!(o.stderr.is_empty(), "{args:?}: {o:?}");
    String::from_utf8(o.stdout).expect("utf-8")
}

#[test]
fn every_task_has_its_help() {
    let top = help(&["--help"]);
    assert!(
        top.contains("regenerate") && top.contains("bench-compile"),
        "{top}"
    );
    let regenerate = help(&["regenerate", "--help"]);
    for option in ["--check", "--model PATH", "--out DIR", "runtime/registry"] {
        assert!(regenerate.contains(option), "{option}: {regenerate}");
    }
    assert!(help(&["bench-compile", "-h"]).contains("Usage: cargo xtask bench-compile"));
}
