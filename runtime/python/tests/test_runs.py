"""simulate, reproduce and sweep from Python against the `flexarm` command: the same files
byte for byte, the arrays equal to trajectory.csv's numbers, the same error texts; and one
physics check done here in NumPy, the momenta of a free-floating run."""

import csv
import json
import sys
from pathlib import Path

import numpy as np
import pytest

import flexarm

SINUSOID = "scenarios/open-loop/sinusoid.toml"


def shortened(root: Path, rel: str, tmp: Path, duration: float) -> Path:
    """A copy of a shipped scenario with a shorter run (same directory, so paths resolve)."""
    lines = (root / rel).read_text().splitlines()
    first_table = next(i for i, l in enumerate(lines) if l.startswith("["))
    top = [l for l in lines[:first_table] if not l.startswith("duration")]
    copy = tmp / Path(rel).name
    copy.write_text("\n".join([f"duration = {duration}", *top, *lines[first_table:]]) + "\n")
    return copy


def csv_columns(path: Path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(c) for c in r] for r in rows[1:]])


def round12(values: np.ndarray) -> np.ndarray:
    """trajectory.csv's rounding: 12 significant digits, correctly rounded, −0 → 0."""
    rounded = np.array([float(f"{x:.11e}") for x in values.ravel()]).reshape(values.shape)
    return rounded + 0.0


def without_wall_time(summary):
    if isinstance(summary, dict):
        return {k: without_wall_time(v) for k, v in summary.items() if k != "wall_s"}
    return summary


def test_simulate_writes_what_the_command_writes(cli, root, tmp_path):
    scenario = shortened(root, SINUSOID, tmp_path, 0.5)
    cli("simulate", scenario, "--out", tmp_path / "cli")
    run = flexarm.simulate(scenario, out=tmp_path / "py")
    cli_csv = (tmp_path / "cli" / "trajectory.csv").read_bytes()
    assert (tmp_path / "py" / "trajectory.csv").read_bytes() == cli_csv
    cli_summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert without_wall_time(run.summary) == without_wall_time(cli_summary)
    header, values = csv_columns(tmp_path / "cli" / "trajectory.csv")
    assert run.columns == header
    for j, name in enumerate(header):
        assert run[name].flags["C_CONTIGUOUS"] and run[name].dtype == np.float64
        assert np.array_equal(round12(run[name]), values[:, j]), name
    assert len(run["t"]) == 51 and run["t"][-1] == 0.5


def test_a_dict_is_a_scenario_file(root, tmp_path):
    tomllib = pytest.importorskip("tomllib", reason="tomllib needs Python 3.11")
    path = shortened(root, SINUSOID, tmp_path, 0.3)
    from_file = flexarm.simulate(path)
    as_dict = tomllib.loads(path.read_text())
    as_dict["plant"]["payload"] = np.float64(6.0)
    as_dict["input"]["amplitude"] = np.array([4.0, 1.0])
    from_dict = flexarm.simulate(as_dict)
    for name in from_file.columns:
        assert np.array_equal(from_file[name], from_dict[name]), name
    assert from_dict.summary["scenario"] == "<scenario dict>"


def test_bad_scenarios_raise_the_commands_error_text(cli, root, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text((root / SINUSOID).read_text().replace("payload = 6.0", "payload = -6.0"))
    done = cli("simulate", bad, "--out", tmp_path / "out", check=False)
    assert done.returncode == 2
    with pytest.raises(ValueError) as e:
        flexarm.simulate(bad)
    assert f"error: {e.value}" == done.stderr.strip()
    assert "plant.payload" in str(e.value)
    base = {
        "model": "shen2023",
        "duration": 0.1,
        "control_rate": 100.0,
        "output_rate": 100.0,
        "plant": {"payload": 1.0},
        "integrator": {"kind": "rk4"},
        "input": {"kind": "zero"},
    }
    cases = [
        ({**base, "plant": {"paylod": 1.0}}, "<scenario dict>: plant.paylod: unknown field"),
        ({**base, "model": "nope"}, "<scenario dict>: model: unknown model \"nope\""),
        ({**base, "duration": None}, "scenario.duration: a NoneType has no TOML form; leave the key out"),
        ({**base, "plant": {"payload": object()}}, "scenario.plant.payload: an object has no TOML form"),
        ({**base, 3: 1}, "scenario: the key 3 is not a str"),
        ({**base, "": 1}, "scenario: an empty key"),
        ({**base, "plant": {"payload": "\ud800"}}, "scenario.plant.payload: a str that is not valid Unicode"),
    ]
    for scenario, start in cases:
        with pytest.raises(ValueError) as e:
            flexarm.simulate(scenario)
        assert str(e.value).startswith(start), str(e.value)
    looped = dict(base)
    looped["plant"] = looped
    with pytest.raises(ValueError, match=r"scenario(\.plant)+\.\w+: nested more than 32 deep"):
        flexarm.simulate(looped)
    deep = dict(base, events=[])
    for _ in range(10_000):
        deep["events"] = [deep["events"]]
    with pytest.raises(ValueError, match="nested more than 32 deep"):
        flexarm.simulate(deep)
    with pytest.raises(ValueError, match="scenario: give a scenario file's path or a dict"):
        flexarm.simulate(42)
    a_file = tmp_path / "a-file"
    a_file.write_text("")
    with pytest.raises(ValueError, match=f"out {a_file}: exists and is not a directory; give a directory for trajectory.csv"):
        flexarm.simulate(base, out=a_file)
    with pytest.raises(ValueError, match="cannot read"):
        flexarm.simulate(tmp_path / "missing.toml")


def test_a_drifting_momentum_is_a_simulation_error(root, tmp_path):
    """The paper's W-ANN ΔM = 5 run at 1 kHz: its sampled law diverges, the momentum drifts."""
    text = (root / "scenarios/paper/w-ann-dm5.toml").read_text()
    path = tmp_path / "w-ann-dm5-1khz.toml"
    path.write_text(text.replace("control_rate = 2500.0", "control_rate = 1000.0"))
    with pytest.raises(flexarm.SimulationError, match="the momentum .* drifted by .* over the run") as caught:
        flexarm.simulate(path, out=tmp_path / "out")
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["failed"] is True and summary["reason"] in str(caught.value)
    assert not (tmp_path / "out" / "trajectory.csv").exists()


def test_a_failed_run_is_a_simulation_error(root, tmp_path):
    tomllib = pytest.importorskip("tomllib", reason="tomllib needs Python 3.11")
    path = shortened(root, "scenarios/improved/w-ann-dm5.toml", tmp_path, 1.0)
    scenario = tomllib.loads(path.read_text())
    scenario["controller"]["kv"] = [4.0e5, 4.0e5]
    with pytest.raises(flexarm.SimulationError, match="<scenario dict>: "):
        flexarm.simulate(scenario)


def test_a_run_outside_the_models_validity_warns(cli, root, tmp_path):
    scenario = shortened(root, "scenarios/improved/w-ann-dm5.toml", tmp_path, 1.0)
    done = cli("simulate", scenario, "--out", tmp_path / "cli")
    with pytest.warns(flexarm.ValidityWarning) as caught:
        run = flexarm.simulate(scenario)
    assert run.summary["valid"] is False
    assert f"warning: {caught[0].message}" in done.stderr
    paper = flexarm.simulate(shortened(root, SINUSOID, tmp_path, 0.2))
    assert "valid" not in paper.summary, "an open-loop run is not judged"


def test_momentum_is_conserved_along_a_free_floating_run(root, tmp_path):
    """Joint torques are internal: from rest, p = M(ζ)ζ̇ stays zero in x and y and the angular
    momentum about the origin, (Mζ̇)θ0 + x0·py − y0·px, too (docs/model.md §2). Computed here
    from the bindings' M along the simulated states, not from the run's own momentum columns."""
    run = flexarm.simulate(shortened(root, SINUSOID, tmp_path, 3.0))
    model = flexarm.Model(run.summary["model"])
    names = model.coordinates
    zeta = np.stack([run[n] for n in names], axis=1)
    zeta_dot = np.stack([run[f"{n}_dot"] for n in names], axis=1)
    m = model.mass_matrix(zeta, payload=run["payload"][0])
    p = np.einsum("kij,kj->ki", m, zeta_dot)
    l0 = p[:, 2] + zeta[:, 0] * p[:, 1] - zeta[:, 1] * p[:, 0]
    # The scale the momenta are small against: the joints' own momentum.
    scale = np.abs(p[:, model.base :]).max()
    assert scale > 1.0, "the arm moves"
    assert np.abs(p[:, 0]).max() < 1e-9 * scale
    assert np.abs(p[:, 1]).max() < 1e-9 * scale
    assert np.abs(l0).max() < 1e-9 * scale
    # The energy column is ½ζ̇ᵀMζ̇ + ½ζᵀKζ (to the file's 12 digits).
    energy = 0.5 * np.einsum("ki,ki->k", zeta_dot, p) + 0.5 * (model.stiffness * zeta**2).sum(axis=1)
    assert np.allclose(energy, run["energy"], rtol=1e-9, atol=1e-9 * np.abs(energy).max())


def test_reproduce_writes_what_the_command_writes(cli, root, tmp_path):
    cli("reproduce", "--duration", "0.3", "--scenarios", root / "scenarios", "--out", tmp_path / "cli")
    summary = flexarm.reproduce(tmp_path / "py", duration=0.3, jobs=2)
    cli_summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert without_wall_time(summary) == without_wall_time(cli_summary)
    assert set(summary) == {"paper", "improved", "capture", "stiffness"}
    for profile in summary:
        for run in summary[profile]:
            a = tmp_path / "cli" / profile / run / "trajectory.csv"
            b = tmp_path / "py" / profile / run / "trajectory.csv"
            assert a.read_bytes() == b.read_bytes(), f"{profile}/{run}"
    only = flexarm.reproduce(profiles=["paper"], duration=0.2)
    assert set(only) == {"paper"}
    with pytest.raises(ValueError, match='profiles: unknown profile "nope"; allowed: paper'):
        flexarm.reproduce(profiles=["nope"])
    with pytest.raises(ValueError, match="duration: must be a time in s > 0, got -1"):
        flexarm.reproduce(duration=-1.0)
    with pytest.raises(ValueError, match=r"profiles: a list of profile names, e.g. \['paper'\]"):
        flexarm.reproduce(profiles="paper")
    with pytest.raises(ValueError, match='profiles: "paper" is given twice'):
        flexarm.reproduce(profiles=["paper", "paper"])
    with pytest.raises(ValueError, match="profiles: give at least one of paper"):
        flexarm.reproduce(profiles=[])
    a_file = tmp_path / "a-file"
    a_file.write_text("")
    with pytest.raises(ValueError, match=f"out {a_file}/x: {a_file} is not a directory"):
        flexarm.reproduce(a_file / "x", profiles=["paper"])


def campaign_text(root: Path, duration: float = 0.3) -> str:
    w = root / "scenarios/improved/w-ann-dm5.toml"
    return f"""description = "python test campaign"
seed = 3
samples = 2

[set]
duration = {duration}

[[variants]]
name = "W-ANN"
scenario = "{w}"

[[axes]]
field = "plant.payload"
values = [0.5, 3.0]

[[axes]]
field = "sensors.joint_noise"
uniform = {{ min = 0.0, max = 1e-4 }}
"""


def test_sweep_writes_what_the_command_writes(cli, root, tmp_path):
    path = tmp_path / "campaign.toml"
    path.write_text(campaign_text(root))
    cli("sweep", path, "--out", tmp_path / "cli", "--jobs", "1")
    result = flexarm.sweep(path, tmp_path / "py", jobs=2)
    for name in ["campaign.json", "runs.csv", "summary.json"]:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert result.count == 4 and result.failures == 0 and result.resumed == 0
    assert list(result.runs["index"]) == [0, 1, 2, 3]
    assert result.runs["index"].dtype == np.int64
    assert list(result.runs["variant"]) == ["W-ANN"] * 4
    assert result.runs["plant.payload"].dtype == np.float64, "whole numbers stay floats"
    assert result.runs["seed"].dtype == np.uint64
    assert result.summary == json.loads((tmp_path / "cli" / "summary.json").read_text())
    again = flexarm.sweep(path, tmp_path / "py")
    assert again.resumed == 4
    tomllib = pytest.importorskip("tomllib", reason="tomllib needs Python 3.11")
    as_dict = flexarm.sweep(tomllib.loads(campaign_text(root)), tmp_path / "dict", shard="1/2")
    assert as_dict.count == 2 and list(as_dict.runs["index"]) == [1, 3]


def test_an_interrupted_sweep_resumes_to_the_same_files(cli, root, tmp_path):
    import _thread
    import threading

    path = tmp_path / "campaign.toml"
    # 120 runs of 1 s on one thread: the interrupt, seen within 50 ms of the second journal line,
    # lands while most are still to start on any machine (a run would have to take under 0.5 ms).
    runs = 120
    path.write_text(campaign_text(root, duration=1.0).replace("samples = 2", f"samples = {runs // 2}"))
    cli("sweep", path, "--out", tmp_path / "cli")
    journal = tmp_path / "py" / "journal.jsonl"
    finished = threading.Event()

    def interrupt_after_two_runs():
        while not finished.is_set():
            # Bytes: a line being written may end inside a UTF-8 character.
            if journal.exists() and journal.read_bytes().count(b"\n") >= 2:
                _thread.interrupt_main()
                return
            finished.wait(0.005)

    watcher = threading.Thread(target=interrupt_after_two_runs, daemon=True)
    watcher.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            flexarm.sweep(path, tmp_path / "py", jobs=1)
    finally:
        finished.set()
        watcher.join()
    done = journal.read_text().count("\n")
    assert 2 <= done < runs, f"stopped between runs: {done} of {runs} in the journal"
    resumed = flexarm.sweep(path, tmp_path / "py")
    assert resumed.resumed == done and resumed.count == runs
    for name in ["campaign.json", "runs.csv", "summary.json"]:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_bad_campaigns_and_arguments_are_value_errors(root, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(campaign_text(root).replace("plant.payload", "plant.paylod"))
    with pytest.raises(ValueError, match=r"bad.toml:\d+: axes\[0\].field: .*unknown field `paylod`"):
        flexarm.sweep(bad, tmp_path / "out")
    path = tmp_path / "campaign.toml"
    path.write_text(campaign_text(root))
    with pytest.raises(ValueError, match=r'shard: "3/2": the shard index counts from 0'):
        flexarm.sweep(path, tmp_path / "out", shard="3/2")
    for jobs in [0, -1, 2.5, 70_000]:
        with pytest.raises(ValueError, match=f"jobs: must be a whole number of threads from 1 to 65535, got {jobs}"):
            flexarm.sweep(path, tmp_path / "out", jobs=jobs)
    with pytest.raises(ValueError, match=f"out {path}: exists and is not a directory"):
        flexarm.sweep(path, path)


def test_an_unconverged_design_warns(cli, root, tmp_path):
    """The stiff arm's design bounds its rate by free mode 4, unconverged with 2 modes per link."""
    scenario = root / "scenarios/stiffness/ei100-w-dm5.toml"  # 10 s: a shorter path designs faster
    done = cli("simulate", scenario, "--out", tmp_path / "cli")
    with pytest.warns(flexarm.ConvergenceWarning) as caught:
        run = flexarm.simulate(scenario)
    record = run.summary["design"]["mode_convergence"]
    assert record["converged"] is False
    assert record["highest_free"]["mode"] == 4
    assert f"warning: {caught[0].message}" in done.stderr
