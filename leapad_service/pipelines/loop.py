"""The dual-process loop closed, as one experiment: System I drives, every failure is reflected on, System I
drives again with the grown memory and no retraining, then with the gate to System II.

Rounds, each over every SUMO seed, on a copy of the bank (the user's bank is never written):

0. ``alone``: System I without the gate;
1. ``memory``: the same model, no retraining, after reflection on every failure of round 0 (infractions,
   blocked endings, timeouts) put its corrections into the bank;
2. ``gate``: the same again with the gate on (System II decides the frames System I is unsure of or that break a
   hard constraint).

Per round: DS/RC/IS as mean ± std over the seeds (of each seed's mean over the routes), infractions, blocked
endings, escalation rate, and which failed routes of round 0 the round fixed.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from leapad_service.config import Settings, with_overrides
from leapad_service.evaluation.evaluate import EvalJob, evaluate_many
from leapad_service.evaluation.experiments import copy_sample_subset
from leapad_service.evaluation.results import ResultsStore
from leapad_service.evaluation.runner import TaskOutput
from leapad_service.memory.bank import MemoryBank
from leapad_service.pipelines.reflection_jobs import reflect_after_drive, tag_events
from leapad_service.schemas import CaseResult, EndReason
from leapad_service.sim.history import ReflectionEvent

ROUNDS = ("alone", "memory", "gate")


@dataclass
class LoopInputs:
    """What the loop experiment runs on."""

    cases: list[str]
    agent: str  #: heuristic or heuristic-lm
    settings: Settings  #: with the System I model and the source bank (memory.url)
    out: Path
    seeds: list[int] = field(default_factory=lambda: [1, 2, 3])
    workers: int = 2
    roots: dict[str, str] = field(default_factory=dict)


def failed(result: CaseResult) -> bool:
    """A route that did not end well: an infraction, or an ending other than arriving."""
    return bool(result.infractions) or result.end_reason is not EndReason.COMPLETED


def round_row(name: str, stores: list[ResultsStore], first: list[ResultsStore] | None) -> dict[str, Any]:
    """One round's figures over its seeds (``first``: round 0's stores, seed for seed, to count fixed routes)."""
    summaries = [s.summary() for s in stores]
    means = {k: np.array([getattr(s, f"{k}_mean") for s in summaries]) for k in ("ds", "rc", "is")}
    results = [r for s in stores for r in s.ordered()]
    decisions = sum(s.decisions for s in summaries)
    row = {"round": name, **{f"{k}_mean": round(float(v.mean()), 2) for k, v in means.items()},
           **{f"{k}_std": round(float(v.std()), 2) for k, v in means.items()},
           "runs": len(stores), "routes": len(results),
           "infractions": sum(len(r.infractions) for r in results),
           "blocked": sum(r.end_reason is EndReason.BLOCKED for r in results),
           "timeouts": sum(r.end_reason is EndReason.TIMEOUT for r in results),
           "escalation_rate": round(sum(s.escalations for s in summaries) / decisions, 4) if decisions else 0.0}
    if first is not None:
        before = {(r.case, r.seed): failed(r) for s in first for r in s.ordered()}
        now = {(r.case, r.seed): failed(r) for r in results}
        broken = [k for k, bad in before.items() if bad]
        row["failed_before"] = len(broken)
        row["fixed"] = sum(1 for k in broken if k in now and not now[k])
        row["newly_failed"] = sum(1 for k, bad in now.items() if bad and not before.get(k, False))
    return row


def table(rows: list[dict[str, Any]]) -> list[str]:
    """The rounds as a Markdown table."""
    lines = ["| round | DS | RC | IS | infractions | blocked | timeouts | escalated | fixed of failed | newly failed |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        fixed = f"{r['fixed']} of {r['failed_before']}" if "fixed" in r else "-"
        lines.append(f"| {r['round']} | {r['ds_mean']:.1f} ± {r['ds_std']:.1f} | {r['rc_mean']:.1f} ± {r['rc_std']:.1f} "
                     f"| {r['is_mean']:.1f} ± {r['is_std']:.1f} | {r['infractions']} | {r['blocked']} | {r['timeouts']} "
                     f"| {100 * r['escalation_rate']:.1f}% | {fixed} | {r.get('newly_failed', '-')} |")
    return lines


def closed_loop(inputs: LoopInputs, progress: Callable[[str], None] = lambda _: None) -> dict[str, Any]:
    """Run the three rounds (see the module docstring); writes ``table.md`` and ``summary.json`` into
    ``inputs.out`` and returns the summary."""
    out = inputs.out
    out.mkdir(parents=True, exist_ok=True)
    bank_url = f"sqlite:///{(out / 'bank.db').resolve()}"
    source = MemoryBank(inputs.settings.memory)
    bank = MemoryBank(with_overrides(inputs.settings, memory=bank_url).memory)
    try:
        if bank.count() == 0:
            copy_sample_subset(source, bank, source.count())
        progress(f"working bank {bank_url}: {bank.count()} samples")
        base = with_overrides(inputs.settings, memory=bank_url, learn=False)
        base = base.model_copy(update={"reflection": base.reflection.model_copy(
            update={"queue_path": str((out / "queue.db").resolve())})})
        stores: dict[str, list[ResultsStore]] = {}
        failures: list[ReflectionEvent] = []
        for name in ROUNDS:
            if name == "memory":
                corrected = reflect(failures, base, bank)
                progress(f"reflection: {corrected} corrections from {len(failures)} failures")
            settings = with_overrides(base, gate=name == "gate")
            sink = failures if name == "alone" else []
            jobs = [EvalJob(inputs.cases, inputs.agent, out / name / f"seed{s}", settings, seed=s, resume=True,
                            roots=inputs.roots, on_output=_collector(sink, f"loop:{name}:seed{s}"))
                    for s in inputs.seeds]
            progress(f"round {name}: {len(inputs.cases)} routes x {len(inputs.seeds)} SUMO seeds")
            stores[name] = [store for store, _ in evaluate_many(jobs, workers=inputs.workers, progress=False,
                                                                desc=name)]
        rows = [round_row(n, stores[n], None if n == "alone" else stores["alone"]) for n in ROUNDS]
    finally:
        source.close()
        bank.close()
    summary = {"agent": inputs.agent, "model": inputs.settings.heuristic.model, "seeds": inputs.seeds,
               "cases": len(inputs.cases), "rounds": rows}
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    lines = ["# Experiment: the closed loop", "",
             f"System I `{inputs.agent}` ({inputs.settings.heuristic.model}), {len(inputs.cases)} routes, SUMO seeds "
             f"{', '.join(map(str, inputs.seeds))}; DS/RC/IS: mean ± std over the seeds.", "", *table(rows)]
    (out / "table.md").write_text("\n".join(lines) + "\n")
    return summary


def _collector(sink: list[ReflectionEvent], run_id: str) -> Callable[[TaskOutput], None]:
    def collect(output: TaskOutput) -> None:
        sink.extend(tag_events(output.events, run_id))
    return collect


def reflect(events: list[ReflectionEvent], settings: Settings, bank: MemoryBank) -> int:
    """Reflect on every failure event through the job queue, after the drive; returns the corrections stored."""
    before = bank.count()
    reflect_after_drive(sorted(events, key=lambda e: e.sort_key), settings, bank)
    return bank.count() - before
