"""``leapad experiment adapt | table5 | inputs``: experiments where System I's experience can matter; the
experiments themselves are the pipelines' (pipelines/adaptation.py, pipelines/input_ablation.py)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from leapad_service.cli.experiment_options import (
    Agent,
    Cases,
    Memory,
    Model,
    Out,
    Seeds,
    Workers,
    base_settings,
    show,
    stage,
    sumo_seeds,
    system_one,
    usage_errors,
)

if TYPE_CHECKING:  # the commands import the pipelines lazily, so --help stays fast
    from leapad_service.pipelines.unseen_place import PlaceInputs

Town = Annotated[str | None, typer.Option(
    help="the unseen town, whose samples the training-town memory must not hold (default: the town of the "
         "evaluated cases; with neither --cases nor --memory-cases, the test town: its short routes are evaluated, "
         "its long routes give the Analytic Process's memory)")]
MemoryCases = Annotated[list[str] | None, typer.Option(
    "--memory-cases", help="the unseen place's other cases, driven by the Analytic Process for memory (b) and by "
                           "System I for the corrections (c); none may be an evaluated case (default: the test "
                           "town's long routes)")]
Reference = Annotated[bool, typer.Option(help="also drive the evaluated cases with the Analytic Process, the "
                                              "teacher System I is compared with")]
Reflection = Annotated[bool, typer.Option(help="row (c): System I drives the memory cases and its accidents are "
                                               "reflected on (the costliest step; --no-reflection leaves it out)")]
Shots = Annotated[int, typer.Option(min=1)]


def _place_inputs(name: str, agent: str, model: str | None, memory: str | None, out: Path | None,
                  cases: list[str] | None, memory_cases: list[str] | None, town: str | None, seeds: int, workers: int,
                  shots: int) -> PlaceInputs:
    """The inputs of an experiment on an unseen place; a usage error where a case is both evaluated and driven
    for memory (before anything is driven)."""
    from leapad_service.pipelines.unseen_place import PlaceInputs, place_cases

    agent = system_one(agent)
    with usage_errors():
        place = place_cases(cases, memory_cases, town)
    return PlaceInputs(settings=base_settings(model, memory), out=out or Path(f"runs/experiments/{name}-{agent}"),
                       place=place, agent=agent, seeds=sumo_seeds(seeds), workers=workers, shots=shots)


def adapt_cmd(model: Model = None, memory: Memory = None, out: Out = None, seeds: Seeds = 2, workers: Workers = 2,
              cases: Cases = None, agent: Agent = "heuristic", town: Town = None, shots: Shots = 3,
              memory_cases: MemoryCases = None, reference: Reference = False, reflection: Reflection = True
              ) -> list[dict[str, Any]]:
    """Continual learning without retraining on an unseen town: (a) training-town memory, (b) + the Analytic
    Process's memory of the town's other routes, (c) + reflection corrections there; the model never changes.
    Any place works: ``--cases`` are evaluated, ``--memory-cases`` are its other routes."""
    from leapad_service.pipelines.adaptation import adapt_experiment

    inputs = _place_inputs("adapt", agent, model, memory, out, cases, memory_cases, town, seeds, workers, shots)
    with usage_errors():
        result = adapt_experiment(inputs, reference=reference, reflection=reflection, progress=stage)
    show(inputs.out)
    banks = result.banks
    typer.echo(f"memories: (a) {banks['a']}, (b) {banks['b']}"
               + (f", (c) {banks['c']} ({banks['reflection']} reflection corrections)" if reflection else ""))
    return result.rows


def table5_cmd(model: Model = None, memory: Memory = None, out: Out = None, seeds: Seeds = 2, workers: Workers = 2,
               cases: Cases = None, agent: Agent = "heuristic", town: Town = None, shots: Shots = 3,
               memory_cases: MemoryCases = None,
               test_town_model: Annotated[str | None, typer.Option(help="a System I fine-tuned on the test town's "
                                                                         "memory (heuristic: trained if missing)")] = None,
               both_model: Annotated[str | None, typer.Option(help="one fine-tuned on both (heuristic: trained "
                                                                    "if missing)")] = None) -> None:
    """Table 5 in full: fine-tuning source (training towns, test town, both) x memory source (same three)
    x few-shot on/off, on the test town's short routes."""
    from leapad_service.pipelines.adaptation import table5_experiment

    inputs = _place_inputs("table5", agent, model, memory, out, cases, memory_cases, town, seeds, workers, shots)
    with usage_errors():
        table5_experiment(inputs, test_town_model=test_town_model, both_model=both_model, progress=stage)
    show(inputs.out)


def inputs_cmd(memory: Memory = None, out: Out = None, seeds: Seeds = 2, workers: Workers = 2, cases: Cases = None,
               inputs: Annotated[list[str] | None, typer.Option("--input", help="inputs to compare")] = None,
               epochs: Annotated[int, typer.Option(min=1)] = 12,
               retrieval_key: Annotated[str, typer.Option(help="retrieve by: auto | caption | scene")] = "auto",
               closed_loop: Annotated[bool, typer.Option(help="also drive the test town at 0 and 3 shots")] = True
               ) -> None:
    """Which input makes memories matter: the attention model trained on the caption alone, the scene text
    alone, or the full structured scene; held-out decision accuracy at 0..3 shots (by whole cases) and DS."""
    from leapad_service.pipelines.experiment_setup import benchmark_cases
    from leapad_service.pipelines.input_ablation import InputAblationInputs, input_ablation

    selected = benchmark_cases(cases) if closed_loop else None
    ablation = InputAblationInputs(settings=base_settings(None, memory), out=out or Path("runs/experiments/inputs"),
                                   inputs=inputs or ["caption", "text", "full"], seeds=seeds, epochs=epochs,
                                   retrieval_key=retrieval_key, cases=selected.cases if selected else [],
                                   roots=selected.roots if selected else {}, workers=workers)
    with usage_errors():
        input_ablation(ablation, progress=stage)
    show(ablation.out)
