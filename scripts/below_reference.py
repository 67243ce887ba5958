"""DS of each condition of an experiment on the routes where a base condition started below a reference
(e.g. System I with training-town memory below its teacher): the measure of whether new memory helps where
help was needed.

    python scripts/below_reference.py EXPERIMENT_DIR --reference analytic-process-reference \
        --base a-training-town-memory [--json out.json]

EXPERIMENT_DIR holds one folder per condition with ``seedN/results.json`` runs (``leapad experiment adapt``
writes that). A route counts as below when its DS, averaged over the base condition's runs, is below its
mean DS under the reference. Prints (or writes) one record per condition: its mean DS over all routes and
over the routes below, each route first averaged over the condition's runs.
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path

from leapad_service.evaluation.results import read_run


def route_ds(condition: Path) -> dict[str, float]:
    """Each route's DS averaged over the condition's runs (its ``seed*`` folders)."""
    per: dict[str, list[float]] = {}
    for run in sorted(condition.glob("seed*")):
        for case in read_run(run).cases:
            per.setdefault(case.case_id, []).append(case.ds)
    return {route: statistics.mean(values) for route, values in per.items()}


def below_reference(experiment: Path, reference: str, base: str) -> tuple[list[dict[str, object]], list[str]]:
    """One record per condition of ``experiment`` (mean DS over all routes and over the routes where ``base``
    is below ``reference``), and those routes."""
    conditions = {p.name: route_ds(p) for p in sorted(experiment.iterdir()) if any(p.glob("seed*/results.json"))}
    for name in (reference, base):
        if name not in conditions:
            raise SystemExit(f"{experiment} has no condition {name!r} with seed*/results.json runs")
    ref, start = conditions[reference], conditions[base]
    below = sorted(r for r in start if r in ref and start[r] < ref[r])
    records: list[dict[str, object]] = [
        {"condition": name, "routes": len(ds), "ds_all": round(statistics.mean(ds.values()), 2),
         "routes_below": len(below), "ds_below": round(statistics.mean(ds[r] for r in below), 2) if below else None}
        for name, ds in conditions.items()]
    return records, below


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("experiment", type=Path)
    ap.add_argument("--reference", required=True, help="the reference condition's folder name")
    ap.add_argument("--base", required=True, help="the condition whose routes below the reference are selected")
    ap.add_argument("--json", type=Path, help="write the records here instead of printing them")
    args = ap.parse_args()
    records, below = below_reference(args.experiment, args.reference, args.base)
    text = json.dumps(records, indent=1) + "\n"
    if args.json:
        args.json.write_text(text)
    else:
        print(text, end="")
        print("routes below:", ", ".join(below) or "none")


if __name__ == "__main__":
    main()
