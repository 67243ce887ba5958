"""What the paper's experiments on the benchmark start from: their inputs, their cases and System I's models."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from leapad_service.config import Settings
from leapad_service.errors import ModelError
from leapad_service.evaluation.cases import CaseSelection, select_cases
from leapad_service.evaluation.experiments import train_models
from leapad_service.memory.bank import MemoryBank
from leapad_service.pipelines.benchmark import TEST_TOWN, routes_folder

#: a callable told each stage of a pipeline as one line
Progress = Callable[[str], None]


def no_progress(_line: str) -> None:
    """The progress callback of a caller that shows none."""


class MissingModelError(ModelError, ValueError):
    """System I's model is needed (a language model, or a timing run) and none was given."""


class TrainingSetError(ModelError, ValueError):
    """System I's models cannot be trained from the bank (too few samples, every case held out)."""


@dataclass
class ExperimentInputs:
    """What an experiment over conditions runs on."""

    settings: Settings  #: the base settings: System I's model (if given) and the bank in memory.url
    out: Path
    cases: list[str]
    roots: dict[str, str] = field(default_factory=dict)  #: the cases' scenario roots (select_cases)
    seeds: list[int] = field(default_factory=lambda: [1])  #: SUMO seeds per condition and model
    workers: int = 2
    train_seeds: int = 3  #: without a given model: System I trained with seeds 0..N-1
    agent: str = "heuristic"  #: System I: heuristic or heuristic-lm


def benchmark_cases(cases: list[str] | None) -> CaseSelection:
    """The given cases, or the test town's short routes (the ones every experiment evaluates by default)."""
    return select_cases(cases or [routes_folder(TEST_TOWN, "short")])


def require_model(settings: Settings) -> str:
    """System I's model in ``settings``; :class:`MissingModelError` without one."""
    if not settings.heuristic.model:
        raise MissingModelError("System I's model is missing")
    return settings.heuristic.model


def seed_models(settings: Settings, train_seeds: int, out: Path) -> list[str]:
    """The given model, or one model per training seed trained from the bank (kept in ``out/models``)."""
    if settings.heuristic.model:
        return [settings.heuristic.model]
    bank = MemoryBank(settings.memory)
    try:
        return train_models(bank, out / "models", list(range(train_seeds)))
    except ValueError as exc:
        raise TrainingSetError(str(exc)) from exc
    finally:
        bank.close()


def system_one_models(inputs: ExperimentInputs) -> list[str]:
    """System I's models: per training seed for the attention model; the given model for a language model
    (training one per seed is `leapad train-lm`'s job, not an experiment's)."""
    if inputs.agent == "heuristic":
        return seed_models(inputs.settings, inputs.train_seeds, inputs.out)
    return [require_model(inputs.settings)]
