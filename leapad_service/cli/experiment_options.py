"""What the ``leapad experiment`` commands share: their options, the checks of their values, how their inputs'
errors reach the user, and how they show a finished experiment."""

from __future__ import annotations

import logging
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from leapad_service.config import Settings, get_settings, with_overrides

if TYPE_CHECKING:  # the commands import the rest lazily, so --help stays fast
    from leapad_service.evaluation.cases import CaseSelection

#: the pipelines' stage lines, shown with --log-level INFO (the commands print only their results)
stage = logging.getLogger("leapad_service.cli.experiments").info

Model = Annotated[str | None, typer.Option(
    help="one heuristic checkpoint for every run (default: one model per training seed, trained from --memory)")]
Memory = Annotated[str | None, typer.Option(help="memory bank URL (default: settings)")]
Out = Annotated[Path | None, typer.Option(help="output folder (default: runs/experiments/NAME)")]
Seeds = Annotated[int, typer.Option(min=1, help="SUMO seeds per condition and model (1..N)")]
TrainSeeds = Annotated[int, typer.Option(min=1, help="System I: models trained with seeds 0..N-1 (without --model)")]
Workers = Annotated[int, typer.Option(min=1, help="parallel SUMO worker processes")]
Cases = Annotated[list[str] | None, typer.Option("--cases", help="cases (default: the test town's short routes)")]
Agent = Annotated[str, typer.Option(help="System I: heuristic (attention model) or heuristic-lm (language model)")]
GivenCases = Annotated[list[str], typer.Argument(help="case files, globs or directories")]
SystemOneModel = Annotated[str, typer.Option(
    help="System I's checkpoint (heuristic) or model folder (heuristic-lm)")]


def system_one(agent: str) -> str:
    """``--agent`` if it names a System I."""
    if agent not in ("heuristic", "heuristic-lm"):
        raise typer.BadParameter("--agent is heuristic or heuristic-lm")
    return agent


def base_settings(model: str | None, memory: str | None) -> Settings:
    """The settings with ``--model`` and ``--memory`` applied."""
    return with_overrides(get_settings(), model=model, memory=memory)


def sumo_seeds(seeds: int) -> list[int]:
    """``--seeds N`` as the SUMO seeds 1..N."""
    return list(range(1, seeds + 1))


def given_cases(cases: list[str]) -> CaseSelection:
    """The cases a command was given, or a usage error saying why they select nothing."""
    from leapad_service.evaluation.cases import CaseSelectionError, select_cases

    try:
        return select_cases(cases)
    except CaseSelectionError as exc:
        raise typer.BadParameter(str(exc)) from exc


@contextmanager
def usage_errors() -> Iterator[None]:
    """An experiment's inputs that cannot run (no model, a bank that trains nothing or cannot be opened, a
    case both evaluated and driven for memory) as a usage error naming the option to fix."""
    from leapad_service.memory.bank import EncoderMismatchError
    from leapad_service.memory.db import BankFileError
    from leapad_service.pipelines.experiment_setup import MissingModelError, TrainingSetError
    from leapad_service.pipelines.unseen_place import OverlappingCasesError

    try:
        yield
    except MissingModelError as exc:
        raise typer.BadParameter("give the heuristic checkpoint with --model (see `leapad train`)") from exc
    except OverlappingCasesError as exc:
        raise typer.BadParameter(str(exc), param_hint="--memory-cases") from exc
    except (TrainingSetError, EncoderMismatchError, BankFileError) as exc:
        raise typer.BadParameter(str(exc)) from exc


@contextmanager
def one_line_errors() -> Iterator[None]:
    """A project error (an agent that cannot be built, a damaged bank) as one line and exit code 2."""
    from leapad_service.errors import LeapadError

    try:
        yield
    except LeapadError as exc:
        typer.echo(f"error: {exc}", err=True)
        raise typer.Exit(code=2) from exc


def show(out: Path, plot: bool = True) -> None:
    """The experiment's table, then where its table, plot (if it draws one) and data are."""
    typer.echo((out / "table.md").read_text())
    typer.echo(f"table {out / 'table.md'}" + (f", plot {out / 'plot.png'}" if plot else "")
               + f", data {out / 'summary.json'}")
