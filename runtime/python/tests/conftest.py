"""Shared fixtures: the source tree, and the `flexarm` command the bindings are checked
against (FLEXARM_CLI, else the workspace's target directory)."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

import flexarm

ROOT = Path(flexarm.SOURCE_TREE).resolve()


def _cli() -> Path:
    given = os.environ.get("FLEXARM_CLI")
    if given:
        return Path(given)
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    if not target.is_absolute():
        target = ROOT / target
    built = [target / p / "flexarm" for p in ("debug", "release")]
    found = [p for p in built if p.exists()]
    if not found:
        pytest.fail(
            "no flexarm command to compare with: build it (cargo build -p flexarm-cli) "
            "or set FLEXARM_CLI to its path",
            pytrace=False,
        )
    # The newest build, so a stale one is not compared with fresh bindings.
    return max(found, key=lambda p: p.stat().st_mtime)


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def cli():
    """Runs the flexarm command; returns the CompletedProcess (text)."""
    exe = _cli()

    def run(*args, check=True):
        done = subprocess.run(
            [str(exe), *map(str, args)], capture_output=True, text=True, cwd=ROOT
        )
        if check and done.returncode != 0:
            raise AssertionError(f"flexarm {' '.join(map(str, args))}: {done.stderr}")
        return done

    return run


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """A scratch directory as the working directory."""
    monkeypatch.chdir(tmp_path)
    return tmp_path


def copy_tree(src: Path, dst: Path) -> Path:
    shutil.copytree(src, dst)
    return dst
