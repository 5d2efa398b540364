"""The example script a notebook user would write runs headless and draws its figures."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "tour.py"


def test_the_tour_runs_and_draws(tmp_path):
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        pytest.skip("matplotlib is not installed: the example's figures are not tested")
    env = {**os.environ, "MPLBACKEND": "Agg"}
    done = subprocess.run(
        [sys.executable, str(EXAMPLE), str(tmp_path / "tour")],
        capture_output=True,
        text=True,
        env=env,
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr
    assert "cond(M) at 6 kg over 14641 joint configurations" in done.stdout
    assert "improved: payload estimate" in done.stdout
    for name in ["condition_number.png", "payload_estimate.png"]:
        png = (tmp_path / "tour" / name).read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000, name
