"""Benchmarks of the Python bindings against their targets (figures in the README):

- `Model.mass_matrix` over 100,000 states of the paper model: < 50 ms, and at most 2× the
  Rust loop (`cargo bench -p flexarm --bench batch`, the same states);
- one state: < 2 µs of overhead over the Rust evaluation (per state of a batch that stays in
  cache);
- `flexarm.simulate` of the paper W-ANN run writing its files: within 10 % of
  `flexarm simulate`'s wall time for the same run.

Build both in release first (the README's Python command builds the package so):

    pip install ./runtime/python && cargo build --release -p flexarm-cli
    python runtime/python/benches/bindings.py [--cli target/release/flexarm]
"""

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import flexarm

STATES = 100_000


def states(dof: int) -> np.ndarray:
    """The Rust bench's states: fract(i·0.618…) − 0.5, i over K·N values."""
    i = np.arange(STATES * dof, dtype=np.float64)
    return (np.modf(i * 0.618_033_988_749_895)[0] - 0.5).reshape(STATES, dof)


def timed(call, repeat: int, number: int = 1):
    """Seconds per call: (best, median) over `repeat` timings of `number` calls."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(number):
            call()
        times.append((time.perf_counter() - start) / number)
    return min(times), statistics.median(times)


def machine() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            model = next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
    except (OSError, StopIteration):
        model = platform.processor() or "unknown CPU"
    return f"{model}, {os.cpu_count()} cores, Python {platform.python_version()}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cli", help="the flexarm command (default: FLEXARM_CLI, else target/release/flexarm)")
    parser.add_argument("--repeat", type=int, default=20, help="timings per figure (default 20)")
    args = parser.parse_args()
    cli = args.cli or os.environ.get("FLEXARM_CLI") or os.path.join(flexarm.SOURCE_TREE, "target", "release", "flexarm")
    if not os.path.exists(cli):
        parser.error(f"--cli: {cli} does not exist; build it with cargo build --release -p flexarm-cli")

    print(f"machine: {machine()}")
    model = flexarm.Model("shen2023")
    zeta = states(model.dof)
    model.mass_matrix(zeta, payload=6.0)
    best, median = timed(lambda: model.mass_matrix(zeta, payload=6.0), args.repeat)
    print(f"mass_matrix, {STATES} states at 6 kg: best {best * 1e3:.1f} ms, median {median * 1e3:.1f} ms (target < 50 ms)")

    # The evaluation's own cost per state, from a batch small enough to stay in cache.
    small = zeta[:1000].copy()
    per_state = timed(lambda: model.mass_matrix(small, payload=6.0), args.repeat, 20)[0] / len(small)
    one = zeta[0].copy()
    calls = 100_000
    single, single_median = timed(lambda: model.mass_matrix(one, payload=6.0), 5, calls)
    print(
        f"mass_matrix, one state: {single * 1e6:.2f} µs per call (median {single_median * 1e6:.2f}); "
        f"overhead over the {per_state * 1e6:.3f} µs per state of a 1,000-state batch: {(single - per_state) * 1e6:.2f} µs (target < 2 µs)"
    )
    as_list = list(one)
    listed, _ = timed(lambda: model.mass_matrix(as_list, payload=6.0), 5, calls // 10)
    print(f"mass_matrix, one state as a list: {listed * 1e6:.2f} µs per call")

    scenario = os.path.join(flexarm.SOURCE_TREE, "scenarios", "paper", "w-ann-dm5.toml")
    runs = max(3, args.repeat // 4)
    with tempfile.TemporaryDirectory() as tmp:
        command = [cli, "simulate", scenario, "--out", os.path.join(tmp, "cli")]
        subprocess.run(command, check=True, capture_output=True)
        cli_best, cli_median = timed(lambda: subprocess.run(command, check=True, capture_output=True), runs)
        out = os.path.join(tmp, "py")
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore", flexarm.ValidityWarning)
            py_best, py_median = timed(lambda: flexarm.simulate(scenario, out=out), runs)
    print(
        f"simulate paper W-ANN (10 s at 2.5 kHz, files written): flexarm simulate best {cli_best:.3f} s "
        f"(median {cli_median:.3f}), flexarm.simulate best {py_best:.3f} s (median {py_median:.3f}): "
        f"{100 * (py_best / cli_best - 1):+.1f} % (target within 10 %)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
