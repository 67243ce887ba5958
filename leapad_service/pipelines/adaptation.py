"""Experiments where System I's experience of an unseen place can matter, its model never changing (adapt) or
fine-tuned on each memory source (Table 5 in full)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from leapad_service.config import Settings
from leapad_service.evaluation.adapt import adapt_conditions, table5_conditions, with_memory
from leapad_service.evaluation.evaluate import evaluate
from leapad_service.evaluation.experiments import Condition, run_conditions
from leapad_service.evaluation.runner import TaskOutput
from leapad_service.jobs.queue import EmbeddedWorker, enqueue
from leapad_service.jobs.store import JobStore
from leapad_service.learning.train import TrainConfig, train
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.pipelines.experiment_setup import Progress, no_progress
from leapad_service.pipelines.reflection_jobs import tag_events
from leapad_service.pipelines.unseen_place import PlaceInputs, merged_bank, open_place


@dataclass
class AdaptResult:
    """One row per condition, and the size of each memory (``banks.json``)."""

    rows: list[dict[str, Any]]
    banks: dict[str, Any]


def _reflect_while_driving(bank: MemoryBank, agent: str, settings: Settings, cases: list[str], out: Path,
                           workers: int) -> None:
    """System I drives ``cases`` retrieving from ``bank``; every accident is reflected on into ``bank`` as it
    happens (the corrections are the experience under test, so later episodes may retrieve them)."""
    s = settings.model_copy(update={"reflection": settings.reflection.model_copy(
        update={"queue_path": str(out / "queue.db")})})

    def on_output(o: TaskOutput) -> None:
        enqueue(tag_events(o.events, "adapt-reflection"), s, bank)

    with EmbeddedWorker(s) as consumer:
        evaluate(cases, agent, out / "reflection_drive", s, workers=workers, resume=True, on_output=on_output)
        consumer.drain(JobStore(bank))


def adapt_experiment(inputs: PlaceInputs, reference: bool = False, reflection: bool = True,
                     progress: Progress = no_progress) -> AdaptResult:
    """Continual learning without retraining on an unseen place: (a) training-town memory, (b) + the Analytic
    Process's memory of the place's other routes, (c) + reflection corrections there (``reflection``); the
    Analytic Process as a reference row if asked. Writes the report and banks.json into ``inputs.out``."""
    base, out, place, shots = inputs.settings, inputs.out, inputs.place, inputs.shots
    banks = open_place(inputs, "bank_b.db", progress)
    bank_b = banks.merged
    bank_c = merged_bank(base, out / "bank_c.db", [(bank_b, SampleFilter())]) if reflection else None
    try:
        if bank_c is not None and not (out / "reflection_drive" / "results.json").exists():
            progress(f"System I drives the place's {len(place.memory_cases)} other routes; its accidents are "
                     "reflected on")
            _reflect_while_driving(bank_c, inputs.agent, with_memory(base, bank_c.cfg.url, shots=shots),
                                   place.memory_cases, out, inputs.workers)
        stats = {"a": banks.train.count(SampleFilter(exclude_town=place.town)), "b": bank_b.count(),
                 "c": bank_c.count() if bank_c else None,
                 "reflection": bank_c.stats()["by_source"].get("reflection", 0) if bank_c else None,
                 "excluded_town": place.town, "memory_cases": len(place.memory_cases),
                 "evaluated_cases": len(place.cases)}
        conditions = adapt_conditions(base, inputs.agent, place.town, bank_b.cfg.url,
                                      bank_c.cfg.url if bank_c else None, shots)
        if reference:
            conditions.append(Condition("Analytic Process (reference)", "analytic", base))
        rows = run_conditions("adapt", conditions, place.cases, inputs.seeds, out, inputs.workers, roots=place.roots)
    finally:
        banks.close()
        if bank_c is not None:
            bank_c.close()
    (out / "banks.json").write_text(json.dumps(stats, indent=2) + "\n")
    return AdaptResult(rows, stats)


def table5_experiment(inputs: PlaceInputs, test_town_model: str | None = None, both_model: str | None = None,
                      progress: Progress = no_progress) -> list[dict[str, Any]]:
    """Table 5 in full: fine-tuning source (training towns, test town, both) x memory source (the same three)
    x few-shot on/off; a heuristic fine-tuned on the test town's or both memories is trained where not given."""
    base, out, place = inputs.settings, inputs.out, inputs.place
    banks = open_place(inputs, "bank_both.db", progress)
    try:
        models = {"training towns": base.heuristic.model}
        for label, given, bank in (("test town", test_town_model, banks.town), ("both", both_model, banks.merged)):
            if given:
                models[label] = given
            elif inputs.agent == "heuristic":
                path = out / f"model_{label.replace(' ', '_')}"
                if not (path / "model.pt").exists():
                    progress(f"training System I on the {label} memory")
                    train(bank, path, TrainConfig(seed=0))
                models[label] = str(path)
        urls = {"training towns": base.memory.url, "test town": banks.town.cfg.url, "both": banks.merged.cfg.url}
        return run_conditions("table5", table5_conditions(base, inputs.agent, place.town, models, urls,
                                                          inputs.shots), place.cases, inputs.seeds, out,
                              inputs.workers, roots=place.roots)
    finally:
        banks.close()
