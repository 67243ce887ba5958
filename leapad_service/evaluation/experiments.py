"""The paper's experiments on our benchmark (Tables 3-5 and the speed comparison), each one command.

Every condition is evaluated on the test town's short routes, System I once per training seed (one model
each) and for every SUMO seed, all runs of a condition on one pool of workers; each run writes a normal
results directory (so ``--resume`` continues an interrupted experiment), and the experiment writes
``table.md``, ``summary.json`` and ``plot.png`` with mean ± std over the runs.
"""

from __future__ import annotations

import json
import re
import statistics
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from leapad_service.config import Settings
from leapad_service.evaluation.evaluate import EvalJob, evaluate_many
from leapad_service.evaluation.summary import over_seeds
from leapad_service.schemas import CaseSpec, Decision, Observation
from leapad_service.sim.agent import Agent

if TYPE_CHECKING:  # imported where they are used, so that importing this module stays light
    from leapad_service.learning.train import TrainConfig
    from leapad_service.memory.bank import MemoryBank


@dataclass
class Condition:
    """One column of an experiment: an agent with its settings; for System I, one checkpoint per training seed
    (``models``; empty: the model in ``settings``)."""

    label: str
    agent: str
    settings: Settings
    models: list[str] = field(default_factory=list)


def _slug(label: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", label.lower()).strip("-")


def train_models(bank: MemoryBank, out: Path, seeds: list[int], cfg: TrainConfig | None = None) -> list[str]:
    """One checkpoint per training seed under ``out/seed<k>``, trained on ``bank`` unless a checkpoint for this
    seed and this bank (same URL, revision and sample count) is there already."""
    from leapad_service.learning.train import TrainConfig, train

    paths = []
    for seed in seeds:
        path = out / f"seed{seed}"
        if not _trained_on(path, bank):
            train(bank, path, (cfg or TrainConfig()).model_copy(update={"seed": seed}))
        paths.append(str(path))
    return paths


def _trained_on(path: Path, bank: MemoryBank) -> bool:
    try:
        meta = json.loads((path / "checkpoint.json").read_text())
    except (OSError, ValueError):
        return False
    source = meta.get("bank", {})
    return ((path / "model.pt").is_file() and source.get("url") == bank.cfg.url
            and source.get("revision") == bank.revision() and meta.get("metrics", {}).get("samples") == bank.count())


def with_models(conditions: list[Condition], models: list[str]) -> list[Condition]:
    """Heuristic conditions that use the base model run once per training-seed model instead."""
    return [c if c.agent != "heuristic" or c.models else Condition(c.label, c.agent, c.settings, list(models))
            for c in conditions]


def run_conditions(
    name: str, conditions: list[Condition], cases: list[str], seeds: list[int], out: Path, workers: int,
    progress: bool = True, roots: dict[str, str] | None = None,
) -> list[dict[str, Any]]:
    """Evaluate every condition for every (training-seed model, SUMO seed) pair, all runs of a condition on one
    pool; returns one row per condition: mean and std over those runs of each run's mean."""
    rows = []
    for cond in conditions:
        models: Sequence[str | None] = cond.models or [cond.settings.heuristic.model]
        runs: list[dict[str, Any]] = []
        jobs: list[EvalJob] = []
        for k, model in enumerate(models):
            settings = heuristic_settings(cond.settings, model=model) if cond.models else cond.settings
            for seed in seeds:
                where = f"train{k}-seed{seed}" if cond.models else f"seed{seed}"
                jobs.append(EvalJob(cases, cond.agent, out / _slug(cond.label) / where, settings, seed=seed,
                                    resume=True, roots=roots or {}))
                runs.append({"model": model if cond.models else None, "train_seed": k if cond.models else None,
                             "seed": seed})
        for run, (_, s) in zip(runs, evaluate_many(jobs, workers=workers, progress=progress, desc=cond.label)):
            run.update({"ds": s.ds_mean, "rc": s.rc_mean, "is": s.is_mean, "failed": s.failed,
                        "infractions": s.infractions, "decisions": s.decisions, "fallback_rate": s.fallback_rate,
                        "parse_failure_rate": s.parse_failure_rate, "summary": s})
        spread = over_seeds([r.pop("summary") for r in runs])
        row: dict[str, Any] = {"condition": cond.label, "seeds": runs, "training_seeds": len(cond.models),
               "sumo_seeds": len(seeds)}
        for key in ("ds", "rc", "is"):
            row[f"{key}_mean"] = round(spread[f"{key}_mean"], 2)
            row[f"{key}_std"] = round(spread[f"{key}_std"], 2)
        row["fallback_rate"] = round(statistics.fmean(r["fallback_rate"] for r in runs), 4) if runs else 0.0
        rows.append(row)
    write_report(name, rows, out)
    return rows


def _n(count: int, noun: str) -> str:
    return f"{count} {noun}{'' if count == 1 else 's'}"


def write_report(name: str, rows: list[dict[str, Any]], out: Path, reference: dict[str, float] | None = None) -> None:
    """table.md, summary.json and a bar plot of DS with its std over the runs."""
    out.mkdir(parents=True, exist_ok=True)
    lines = [f"# Experiment: {name}", "", "| condition | DS | RC | IS | runs | fallbacks |",
             "|---|---:|---:|---:|---|---:|"]
    for r in rows:
        trained, sumo = r.get("training_seeds", 0), r.get("sumo_seeds", len(r["seeds"]))
        runs = (f"{_n(trained, 'training seed')} x {_n(sumo, 'SUMO seed')}" if trained else _n(sumo, "SUMO seed"))
        lines.append(f"| {r['condition']} | {r['ds_mean']:.1f} ± {r['ds_std']:.1f} | {r['rc_mean']:.1f} ± "
                     f"{r['rc_std']:.1f} | {r['is_mean']:.1f} ± {r['is_std']:.1f} | {runs} | "
                     f"{100 * r.get('fallback_rate', 0.0):.1f}% |")
    lines += ["", "± is the std over the runs (each run's mean over its routes); System I rows run one model per "
                  "training seed; fallbacks: decisions a fallback answered."]
    if reference:
        lines += ["", "Paper (DS): " + ", ".join(f"{k} {v}" for k, v in reference.items())]
    (out / "table.md").write_text("\n".join(lines) + "\n")
    (out / "summary.json").write_text(json.dumps({"experiment": name, "rows": rows, "paper": reference}, indent=2))
    plot_rows(name, rows, out / "plot.png")


def plot_rows(title: str, rows: list[dict[str, Any]], path: Path) -> None:
    """Bar chart of mean DS per condition with the std over seeds."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(max(4.0, 1.2 * len(rows) + 1.5), 3.6), dpi=120)
    x = np.arange(len(rows))
    ax.bar(x, [r["ds_mean"] for r in rows], yerr=[r["ds_std"] for r in rows], capsize=4, color="#4C72B0")
    ax.set_xticks(x, [r["condition"] for r in rows], rotation=20, ha="right", fontsize=8)
    ax.set_ylabel("Driving Score")
    ax.set_ylim(0, 105)
    ax.set_title(title)
    for xi, r in enumerate(rows):  # the bars' positions, x
        ax.text(xi, r["ds_mean"] + 2, f"{r['ds_mean']:.1f}", ha="center", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def heuristic_settings(base: Settings, **heuristic: Any) -> Settings:
    """``base`` with some heuristic settings changed."""
    data = base.model_dump()
    data["heuristic"].update(heuristic)
    return Settings(**data)


def shots_conditions(base: Settings, shots: list[int], agent: str = "heuristic") -> list[Condition]:
    """Table 3: 0..3 shots with the full bank (``agent``: heuristic or heuristic-lm)."""
    return [Condition(f"{k} shots", agent, heuristic_settings(base, shots=k)) for k in shots]


def memory_size_conditions(base: Settings, sizes: list[int], shots: int, agent: str = "heuristic") -> list[Condition]:
    """Table 4: banks of several sizes, evenly sampled from the full one."""
    return [Condition(f"memory {n}", agent,
                      heuristic_settings(base, memory_size=n, shots=shots if n else 0)) for n in sizes]


def time_decisions(agents: Mapping[str, Agent], observations: list[Observation]) -> dict[str, dict[str, float]]:
    """Wall time of each agent's decide() over the same observations, sequentially in this process."""
    out = {}
    for label, agent in agents.items():
        lat = []
        for obs in observations:
            t0 = time.perf_counter()
            agent.decide(obs)
            lat.append((time.perf_counter() - t0) * 1000.0)
        a = np.asarray(lat)
        out[label] = {"decisions": int(a.size), "mean_ms": round(float(a.mean()), 4),
                      "p50_ms": round(float(np.percentile(a, 50)), 4), "p99_ms": round(float(np.percentile(a, 99)), 4)}
    return out


class ObservationRecorder:
    """Drives like the Analytic Process and keeps every observation, to replay the same scenes to others."""

    name: ClassVar[str] = "analytic"
    native_driver: ClassVar[bool] = False
    perceives: ClassVar[bool] = True

    def __init__(self, inner: Agent) -> None:
        self.inner = inner
        self.observations: list[Observation] = []

    def reset(self, case: CaseSpec) -> None:
        self.inner.reset(case)

    def decide(self, observation: Observation) -> Decision:
        self.observations.append(observation)
        return self.inner.decide(observation)

    def close(self) -> None:
        self.inner.close()


def copy_sample_subset(source: MemoryBank, target: MemoryBank, size: int) -> int:
    """Put ``size`` evenly spaced samples of ``source`` (a MemoryBank) into ``target``; returns how many."""
    from leapad_service.learning.memory_set import canonical_order, evenly_spaced
    from leapad_service.schemas import MemorySampleIn

    samples = canonical_order(list(source.iter_samples()))  # by content: the same subset whatever the row order
    chosen = [samples[i] for i in evenly_spaced(len(samples), size)]
    fields = set(MemorySampleIn.model_fields)
    target.add([MemorySampleIn(**s.model_dump(include=fields)) for s in chosen])
    target.flush()
    return len(chosen)


def plot_rounds(per_route: dict[str, list[float]], means: list[float], path: Path) -> None:
    """DS per route (thin lines) and their mean (thick) over the reflection rounds."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.5, 3.6), dpi=120)
    rounds = list(range(len(means)))
    for values in per_route.values():
        ax.plot(rounds, values, color="#999999", linewidth=0.8, marker=".")
    ax.plot(rounds, means, color="#C44E52", linewidth=2.5, marker="o", label="mean")
    ax.set_xticks(rounds)
    ax.set_xlabel("reflection round (0 = before reflecting)")
    ax.set_ylabel("Driving Score")
    ax.set_ylim(0, 105)
    ax.legend()
    ax.set_title("reflection: DS of the low-scoring routes")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
