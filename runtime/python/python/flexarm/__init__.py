"""flexarm from Python: the generated dynamics of the registered models, the simulator and
the experiments (the paper's reproduction, campaigns), as NumPy arrays.

>>> import flexarm
>>> m = flexarm.Model("shen2023")
>>> m.mass_matrix([0.0] * m.dof, payload=6.0).shape
(9, 9)

The numbers are the Rust library's, bit for bit: the same generated functions, the same
simulator, the same validation and error texts as the ``flexarm`` command.
"""

from __future__ import annotations

import csv
import json
import os
import tempfile
import warnings
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _native
from ._native import Model, SimulationError, __version__, models

#: The source tree the package was built from (its scenarios/, campaigns/, models/).
SOURCE_TREE = os.path.normpath(_native.SOURCE_TREE)

__all__ = [
    "Model",
    "Run",
    "SimulationError",
    "Sweep",
    "ConvergenceWarning",
    "ValidityWarning",
    "models",
    "reproduce",
    "simulate",
    "sweep",
    "__version__",
]

PathLike = Union[str, "os.PathLike[str]"]


class ValidityWarning(UserWarning):
    """A run left the small-deflection model's range of validity (docs/model.md §10)."""


class ConvergenceWarning(UserWarning):
    """A from-model design used frequencies that are not converged in the model's mode count
    (docs/model.md §1.8): its rates and gains fit the truncated model, not the arm."""


class Run(dict):
    """A simulated run: column name → 1-D array (trajectory.csv's columns, full precision),
    with ``summary`` (summary.json as a dict) and ``columns`` (the names in file order)."""

    def __init__(self, columns: List[str], values: np.ndarray, summary: Dict[str, Any]):
        # One copy, so that every column is contiguous.
        by_column = np.ascontiguousarray(values.T)
        super().__init__(zip(columns, by_column))
        self.columns = list(columns)
        self.summary = summary

    def __repr__(self) -> str:
        rows = len(self[self.columns[0]]) if self.columns else 0
        return f"Run({self.summary.get('scenario')!r}: {rows} rows × {len(self.columns)} columns)"


def simulate(scenario: Union[PathLike, Mapping[str, Any]], out: Optional[PathLike] = None) -> Run:
    """Runs a scenario: the path of a scenario file, or a dict with the file's tables
    (``{"model": "shen2023", "run": {"duration": 2.0}, ...}``; relative paths in it are taken
    from the working directory). With ``out``, writes trajectory.csv and summary.json there
    as ``flexarm simulate`` does.

    Raises ValueError for bad input (naming the file or dict, the field and what is allowed)
    and SimulationError for a run that fails; warns (ValidityWarning) when a link bends
    beyond the small-deflection model's validity, and (ConvergenceWarning) when a from-model
    design used frequencies its mode count has not converged."""
    if isinstance(scenario, Mapping) and not isinstance(scenario, dict):
        scenario = dict(scenario)
    columns, values, summary_text = _native.simulate(scenario, None if out is None else os.fspath(out))
    summary = json.loads(summary_text)
    convergence = (summary.get("design") or {}).get("mode_convergence") or {}
    if convergence.get("warning"):
        warnings.warn(f"{summary['scenario']}: {convergence['warning']}", ConvergenceWarning, stacklevel=2)
    if summary.get("valid") is False:
        worst = max(summary["peak_deflection_ratio"])
        warnings.warn(
            f"{summary['scenario']}: a link deflected by {100 * worst:.1f} % of its length "
            f"(peak |w|/l {worst:.3f} > {summary['validity_limit']}): outside the "
            "small-deflection model's validity (docs/model.md §10)",
            ValidityWarning,
            stacklevel=2,
        )
    return Run(columns, values, summary)


def _source_directory(name: str) -> str:
    path = os.path.join(SOURCE_TREE, name)
    if not os.path.isdir(path):
        raise ValueError(
            f"{name}: no {name}/ directory in the source tree this package was built from "
            f"({SOURCE_TREE}); pass {name}=DIR"
        )
    return path


def reproduce(
    out: Optional[PathLike] = None,
    *,
    scenarios: Optional[PathLike] = None,
    profiles: Optional[Sequence[str]] = None,
    duration: Optional[float] = None,
    jobs: Optional[int] = None,
) -> Dict[str, Dict[str, Any]]:
    """Runs the paper's reproduction as ``flexarm reproduce`` does and returns its
    summary.json: profile → run → metrics. ``out`` receives report.md, the figures and every
    run's files (a temporary directory, removed afterwards, when None); ``scenarios`` defaults
    to the source tree's scenarios/; ``profiles`` to every profile; ``duration`` caps each run's
    simulated time; ``jobs`` threads (every core by default)."""
    scenarios = _source_directory("scenarios") if scenarios is None else os.fspath(scenarios)
    if isinstance(profiles, str):
        raise ValueError(f"profiles: a list of profile names, e.g. [{profiles!r}], got the str {profiles!r}")
    names = None if profiles is None else [str(p) for p in profiles]
    if out is None:
        with tempfile.TemporaryDirectory(prefix="flexarm-reproduce-") as tmp:
            text = _native.reproduce(scenarios, tmp, names, duration, jobs)
    else:
        text = _native.reproduce(scenarios, os.fspath(out), names, duration, jobs)
    return json.loads(text)


class Sweep:
    """A campaign's results: ``runs`` (runs.csv by column: ``index`` int64, ``seed`` uint64,
    numbers float64 with NaN where a cell is empty and inf where a metric never settled, text
    as string arrays), ``summary``
    (summary.json), ``figures``, ``failures`` and ``resumed`` (runs taken from the journal)."""

    def __init__(self, out: str, runs: int, resumed: int, failures: int, figures: List[str]):
        self.out = out
        self.resumed = resumed
        self.failures = failures
        self.figures = figures
        self.runs = _read_runs(os.path.join(out, "runs.csv"))
        summary = os.path.join(out, "summary.json")
        with open(summary, encoding="utf-8") as f:
            self.summary = json.load(f)
        self.count = runs

    def __repr__(self) -> str:
        return f"Sweep({self.out!r}: {self.count} runs, {self.failures} failed)"


#: runs.csv's whole-number columns; every other column is float64 when all its cells are
#: numbers (or empty: NaN), else text.
_INTEGER_COLUMNS = {"index": np.int64, "seed": np.uint64}


def _column(name: str, cells: List[str]) -> np.ndarray:
    if name in _INTEGER_COLUMNS:
        return np.array([int(c) for c in cells], dtype=_INTEGER_COLUMNS[name])
    try:
        return np.array([float(c) if c != "" else np.nan for c in cells], dtype=np.float64)
    except ValueError:
        return np.array(cells, dtype=str)


def _read_runs(path: str) -> Dict[str, np.ndarray]:
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: _column(name, [r[j] for r in body]) for j, name in enumerate(header)}


def sweep(
    campaign: Union[PathLike, Mapping[str, Any]],
    out: PathLike,
    *,
    shard: str = "0/1",
    jobs: Optional[int] = None,
    keep_trajectories: bool = False,
) -> Sweep:
    """Runs a campaign (the path of a campaign file, or a dict with its tables) into ``out``
    as ``flexarm sweep`` does: resumable from its journal, ``shard`` "I/N" for a part of it
    (join the parts with ``flexarm sweep merge``), ``jobs`` threads. Ctrl-C stops it once the
    running runs have finished (KeyboardInterrupt); the same call then resumes."""
    if isinstance(campaign, Mapping) and not isinstance(campaign, dict):
        campaign = dict(campaign)
    out = os.fspath(out)
    runs, resumed, failures, figures = _native.sweep(campaign, out, shard, jobs, keep_trajectories)
    return Sweep(out, runs, resumed, failures, figures)
