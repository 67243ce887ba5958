"""DS against escalation rate: System I gated at a sweep of confidence thresholds (0 leaves only the hard
constraints; the same model, bank and SUMO seeds for every threshold), plus System I alone."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from leapad_service.config import Settings, with_overrides
from leapad_service.evaluation.evaluate import EvalJob, evaluate_many


def sweep(cases: list[str], agent: str, settings: Settings, out: Path, thresholds: list[float], seeds: list[int],
          workers: int = 2, roots: dict[str, str] | None = None) -> list[dict[str, Any]]:
    """One row per condition (``no gate``, then each threshold): DS mean ± std over the seeds, escalation rate,
    infractions; writes ``table.md`` and ``summary.json`` into ``out``."""
    conditions: list[tuple[str, Settings]] = [("no gate", with_overrides(settings, gate=False))]
    for t in thresholds:
        gated = with_overrides(settings, gate=True, learn=False)
        conditions.append((f"{t:g}", gated.model_copy(update={"gate": gated.gate.model_copy(
            update={"min_confidence": t})})))
    jobs = [EvalJob(cases, agent, out / label.replace(" ", "-") / f"seed{s}", cfg, seed=s, resume=True,
                    roots=roots or {}) for label, cfg in conditions for s in seeds]
    done = iter(evaluate_many(jobs, workers=workers, progress=False, desc="gate sweep"))
    rows: list[dict[str, Any]] = []
    for label, _ in conditions:
        summaries = [next(done)[1] for _ in seeds]
        ds = np.array([s.ds_mean for s in summaries])
        decisions = sum(s.decisions for s in summaries)
        rows.append({"threshold": label, "ds_mean": round(float(ds.mean()), 2), "ds_std": round(float(ds.std()), 2),
                     "escalation_rate": round(sum(s.escalations for s in summaries) / decisions, 4) if decisions
                     else 0.0, "infractions": sum(sum(s.infractions.values()) for s in summaries)})
    lines = ["# Experiment: the gate's confidence threshold", "",
             f"`{agent}` ({settings.heuristic.model}), {len(cases)} routes, SUMO seeds {', '.join(map(str, seeds))}; "
             "DS mean ± std over the seeds.", "", "| min confidence | DS | escalated | infractions |",
             "|---|---:|---:|---:|"]
    lines += [f"| {r['threshold']} | {r['ds_mean']:.1f} ± {r['ds_std']:.1f} | {100 * r['escalation_rate']:.1f}% | "
              f"{r['infractions']} |" for r in rows]
    out.mkdir(parents=True, exist_ok=True)
    (out / "table.md").write_text("\n".join(lines) + "\n")
    (out / "summary.json").write_text(json.dumps({"agent": agent, "model": settings.heuristic.model,
                                                  "seeds": seeds, "rows": rows}, indent=2) + "\n")
    return rows
