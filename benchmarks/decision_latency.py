"""Benchmark: decision latency (wall time of each decide call) from the frame logs of `leapad eval` runs.

    python benchmarks/decision_latency.py RUN_DIR [RUN_DIR ...]

Prints, per run directory and decision backend, the number of decisions and the mean, p50, p99 and max
latency in milliseconds.
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

import numpy as np


def latencies(run_dir: Path) -> dict[str, list[float]]:
    """backend -> latencies [ms] of every recorded decision in ``run_dir/frames``."""
    out: dict[str, list[float]] = defaultdict(list)
    for path in sorted((run_dir / "frames").glob("*.jsonl")):
        for line in path.read_text(encoding="utf-8").splitlines():
            frame = json.loads(line)
            out[frame.get("backend") or "reference"].append(frame["latency_ms"])
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path)
    args = parser.parse_args()
    print(f"{'run':40s} {'backend':10s} {'decisions':>9s} {'mean':>8s} {'p50':>8s} {'p99':>8s} {'max':>8s}  [ms]")
    for run in args.runs:
        for backend, values in sorted(latencies(run).items()):
            a = np.asarray(values)
            print(f"{str(run):40s} {backend:10s} {a.size:9d} {a.mean():8.3f} {np.percentile(a, 50):8.3f} "
                  f"{np.percentile(a, 99):8.3f} {a.max():8.3f}")


if __name__ == "__main__":
    main()
