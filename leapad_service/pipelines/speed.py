"""The speed experiment: decision latency (p50/p99, retrieval included) of System I against the Analytic
Process's backends on the same scenes, recorded from closed-loop episodes and replayed to each decision maker
in this process."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from leapad_service.config import Settings
from leapad_service.decision.analytic.agent import AnalyticAgent
from leapad_service.evaluation.experiments import ObservationRecorder, time_decisions
from leapad_service.learning.heuristic import HeuristicAgent
from leapad_service.pipelines.experiment_setup import Progress, no_progress, require_model
from leapad_service.sim.agent import Agent
from leapad_service.sim.case import load_case
from leapad_service.sim.episode import run_episode


@dataclass
class SpeedInputs:
    """What the speed experiment times."""

    settings: Settings  #: with System I's model
    out: Path
    cases: list[str]  #: the first ``episodes`` of them are driven for scenes
    episodes: int = 3
    llm: bool = False  #: also time the Analytic Process's llm backend


@dataclass
class SpeedResult:
    """Latency per decision maker (decisions, mean, p50, p99 in ms) and the table's lines."""

    timing: dict[str, dict[str, float]]
    lines: list[str]


def speed_experiment(inputs: SpeedInputs, progress: Progress = no_progress) -> SpeedResult:
    """Record the scenes, time every decision maker on them; writes table.md, summary.json and plot.png."""
    base, out = inputs.settings, inputs.out
    require_model(base)
    out.mkdir(parents=True, exist_ok=True)
    recorder = ObservationRecorder(AnalyticAgent(base))
    for case in inputs.cases[:inputs.episodes]:
        progress(f"speed: recording the scenes of {case}")
        run_episode(load_case(case, ego_id=base.ego_id), recorder, base, base.seed)
    agents: dict[str, Agent] = {"heuristic": HeuristicAgent(base), "analytic (rules)": AnalyticAgent(base)}
    if inputs.llm:
        agents["analytic (llm)"] = AnalyticAgent(base.model_copy(update={
            "analytic": base.analytic.model_copy(update={"backend": "llm"})}))
    progress(f"speed: {len(recorder.observations)} scenes replayed to {len(agents)} decision makers")
    timing = time_decisions(agents, recorder.observations)
    lines = ["# Experiment: speed", "", f"{len(recorder.observations)} scenes from {inputs.episodes} test-town "
             "episodes, replayed to each decision maker", "",
             "| decision maker | decisions | mean ms | p50 ms | p99 ms |", "|---|---:|---:|---:|---:|"]
    lines += [f"| {k} | {v['decisions']} | {v['mean_ms']:.3f} | {v['p50_ms']:.3f} | {v['p99_ms']:.3f} |"
              for k, v in timing.items()]
    ratio = timing["analytic (rules)"]["p50_ms"] / timing["heuristic"]["p50_ms"]
    lines += ["", f"p50 ratio analytic (rules) / heuristic: {ratio:.2f}"]
    if inputs.llm:
        lines.append(f"p50 ratio analytic (llm) / heuristic: "
                     f"{timing['analytic (llm)']['p50_ms'] / timing['heuristic']['p50_ms']:.1f}")
    (out / "table.md").write_text("\n".join(lines) + "\n")
    (out / "summary.json").write_text(json.dumps(timing, indent=2))
    plot_speed(timing, out / "plot.png")
    return SpeedResult(timing, lines)


def plot_speed(timing: dict[str, dict[str, float]], path: Path) -> None:
    """p50 bars and p99 points per decision maker, on a log scale."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 3.2), dpi=120)
    labels = list(timing)
    ax.bar(labels, [timing[k]["p50_ms"] for k in labels], color="#55A868", label="p50")
    ax.scatter(labels, [timing[k]["p99_ms"] for k in labels], color="#C44E52", zorder=3, label="p99")
    ax.set_ylabel("decision latency [ms]")
    ax.set_yscale("log")
    ax.legend()
    ax.set_title("decision latency, same scenes")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
