"""The reflection experiment (Fig. 6): routes where System I scores low are driven, every accident is
reflected on (corrected samples go into the bank), System I is fine-tuned on the grown bank and the routes are
driven again, for several rounds; the whole chain once per training seed, each with its own copy of the
starting bank, reported as mean ± std over the seeds."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from leapad_service.config import Settings, with_overrides
from leapad_service.evaluation.evaluate import evaluate
from leapad_service.evaluation.experiments import copy_sample_subset, plot_rounds
from leapad_service.evaluation.runner import TaskOutput
from leapad_service.learning.train import TrainConfig, train
from leapad_service.memory.bank import MemoryBank
from leapad_service.pipelines.experiment_setup import Progress, no_progress
from leapad_service.pipelines.reflection_jobs import reflect_after_drive, tag_events
from leapad_service.sim.history import ReflectionEvent


@dataclass
class ReflectionInputs:
    """What the reflection experiment runs on."""

    settings: Settings  #: the bank the starting banks are sampled from in memory.url
    out: Path
    cases: list[str]  #: the candidate routes (those scoring below ``threshold`` take part)
    roots: dict[str, str] = field(default_factory=dict)
    workers: int = 2
    train_seeds: int = 3  #: one chain per training seed
    rounds: int = 3  #: reflect-and-re-run rounds
    bank_size: int = 900  #: samples of the starting bank, evenly from the source bank
    threshold: float = 50.0
    shots: int = 3
    epochs: int = 12  #: training epochs of round 0; each later round fine-tunes a third as long


@dataclass
class ReflectionResult:
    """Each chain (its routes' DS per round, the mean per round, which routes and why, the corrections), the
    mean ± std per round over the chains, and the table's lines."""

    chains: list[dict[str, Any]]
    means: list[tuple[float, float]]
    lines: list[str]


def reflection_experiment(inputs: ReflectionInputs, progress: Progress = no_progress) -> ReflectionResult:
    """Run one chain per training seed; writes table.md, summary.json and plot.png into ``inputs.out``."""
    out, rounds = inputs.out, inputs.rounds
    chains = []
    for k in range(inputs.train_seeds):
        where = out / f"train{k}"
        where.mkdir(parents=True, exist_ok=True)
        bank = MemoryBank(with_overrides(inputs.settings, memory=f"sqlite:///{(where / 'bank.db').resolve()}").memory)
        if bank.count() == 0:
            source = MemoryBank(inputs.settings.memory)
            copy_sample_subset(source, bank, inputs.bank_size)
            source.close()
        progress(f"reflection: chain {k + 1} of {inputs.train_seeds} ({bank.count()} samples)")
        chains.append(_Chain(inputs, k, where, bank).run())
        bank.close()
    means = [[c["means"][i] for c in chains if c["means"]] for i in range(rounds + 1)]
    agg = [(float(np.mean(m)), float(np.std(m))) if m else (float("nan"), 0.0) for m in means]
    lines = ["# Experiment: reflection", "", f"bank of {inputs.bank_size} samples, {inputs.shots} shots; one chain "
             f"per training seed ({inputs.train_seeds}), each on its own copy of the bank", "",
             "| training seed | routes | " + " | ".join(f"round {i}" for i in range(rounds + 1)) + " |",
             "|---|---|" + "---:|" * (rounds + 1)]
    for k, c in enumerate(chains):
        lines.append(f"| {k} | {len(c['routes'])} ({c['note']}; {c['reflected']} corrections) | "
                     + " | ".join(f"{m:.1f}" for m in c["means"]) + " |")
    lines.append("| **mean ± std** | | " + " | ".join(f"**{m:.1f} ± {sd:.1f}**" for m, sd in agg) + " |")
    (out / "table.md").write_text("\n".join(lines) + "\n")
    (out / "summary.json").write_text(json.dumps({"chains": chains, "means": agg}, indent=2))
    plot_rounds({f"seed {k}": c["means"] for k, c in enumerate(chains) if c["means"]}, [m for m, _ in agg],
                out / "plot.png")
    return ReflectionResult(chains, agg, lines)


class _Chain:
    """One chain with training seed ``k`` on ``bank``, written into ``out``."""

    def __init__(self, inputs: ReflectionInputs, k: int, out: Path, bank: MemoryBank) -> None:
        self.inputs, self.k, self.out, self.bank = inputs, k, out, bank
        settings = with_overrides(inputs.settings, memory=bank.cfg.url, shots=inputs.shots)
        self.settings = settings.model_copy(update={"reflection": settings.reflection.model_copy(
            update={"queue_path": str(out / "queue.db")})})

    def model_for(self, round_no: int) -> Path:
        """Round 0 distils from the bank; each later round fine-tunes the previous model on the grown bank."""
        path = self.out / f"model_round{round_no}"
        if not (path / "model.pt").exists():
            prev = str(self.model_for(round_no - 1)) if round_no else None
            epochs = self.inputs.epochs
            train(self.bank, path, TrainConfig(epochs=epochs if prev is None else max(epochs // 3, 1), seed=self.k,
                                               init_from=prev))
        return path

    def drive(self, selected: list[str], round_no: int, reflect: bool, tag: str = "") -> dict[str, float]:
        """DS per route of round ``round_no``'s model over ``selected``; reflects on its accidents if asked."""
        s = with_overrides(self.settings, model=str(self.model_for(round_no)))
        events: list[ReflectionEvent] = []

        def keep(o: TaskOutput) -> None:
            events.extend(o.events)

        store, _ = evaluate(selected, "heuristic", self.out / f"round{round_no}{tag}", s,
                            workers=self.inputs.workers, resume=True, on_output=keep, roots=self.inputs.roots)
        if reflect:
            run_id = f"reflection-train{self.k}-round{round_no}"
            reflect_after_drive(tag_events(sorted(events, key=lambda e: e.sort_key), run_id), s, self.bank)
        return {r.case: r.ds for r in store.ordered()}

    def run(self) -> dict[str, Any]:
        """Round 0 over every route, then the low-scoring ones reflected on and driven again each round."""
        threshold, rounds, all_cases = self.inputs.threshold, self.inputs.rounds, self.inputs.cases
        first = self.drive(all_cases, 0, reflect=False)
        selected = [c for c in all_cases if first.get(c, 100.0) < threshold]
        note = f"DS < {threshold:g} before reflection"
        if not selected:
            selected = [c for c in all_cases if first.get(c, 100.0) < 100.0]
            note = f"none below {threshold:g}: every route with an infraction"
        per_route = {c: [first[c]] for c in selected}
        if selected:
            # the selected routes again, same model and seed: their accidents are the first to reflect on
            self.drive(selected, 0, reflect=True, tag="-reflect")
        for r in range(1, rounds + 1 if selected else 1):
            scores = self.drive(selected, r, reflect=True)
            for c in selected:
                per_route[c].append(scores[c])
        means = [round(sum(v[i] for v in per_route.values()) / len(per_route), 2) for i in range(rounds + 1)] \
            if per_route else []
        return {"routes": {Path(c).stem: v for c, v in per_route.items()}, "means": means, "note": note,
                "reflected": self.bank.stats()["by_source"].get("reflection", 0)}
