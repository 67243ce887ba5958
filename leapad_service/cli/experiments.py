"""``leapad experiment ...``: the paper's experiments on the bundled benchmark, one command each; the
experiments themselves are the pipelines' (leapad_service/pipelines/)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from leapad_service.cli.experiment_options import (
    Agent,
    Cases,
    GivenCases,
    Memory,
    Model,
    Out,
    Seeds,
    SystemOneModel,
    TrainSeeds,
    Workers,
    base_settings,
    given_cases,
    one_line_errors,
    show,
    stage,
    sumo_seeds,
    system_one,
    usage_errors,
)
from leapad_service.config import get_settings, with_overrides

if TYPE_CHECKING:  # the commands import the pipelines lazily, so --help stays fast
    from leapad_service.pipelines.experiment_setup import ExperimentInputs

experiment_app = typer.Typer(help="The paper's experiments (Tables 3-5, speed) on the test town.",
                             no_args_is_help=True)


def _inputs(name: str, model: str | None, memory: str | None, out: Path | None, seeds: int, train_seeds: int,
            workers: int, cases: list[str] | None, agent: str) -> ExperimentInputs:
    from leapad_service.pipelines.experiment_setup import ExperimentInputs, benchmark_cases

    selected = benchmark_cases(cases)
    return ExperimentInputs(settings=base_settings(model, memory), out=out or Path(f"runs/experiments/{name}"),
                            cases=selected.cases, roots=selected.roots, seeds=sumo_seeds(seeds), workers=workers,
                            train_seeds=train_seeds, agent=system_one(agent))


@experiment_app.command("shots")
def shots_cmd(model: Model = None, memory: Memory = None, out: Out = None, seeds: Seeds = 1,
              train_seeds: TrainSeeds = 3, workers: Workers = 2, cases: Cases = None,
              agent: Agent = "heuristic") -> None:
    """Table 3: the heuristic with 0, 1, 2, 3 shots and the full bank."""
    from leapad_service.pipelines.paper_tables import shots_experiment

    inputs = _inputs("shots", model, memory, out, seeds, train_seeds, workers, cases, agent)
    with usage_errors():
        shots_experiment(inputs, progress=stage)
    show(inputs.out)


@experiment_app.command("memory-size")
def memory_size_cmd(model: Model = None, memory: Memory = None, out: Out = None, seeds: Seeds = 1,
                    train_seeds: TrainSeeds = 3, workers: Workers = 2, cases: Cases = None,
                    sizes: Annotated[list[int] | None, typer.Option("--size", help="bank sizes")] = None,
                    shots: Annotated[int, typer.Option(min=0)] = 3, agent: Agent = "heuristic") -> None:
    """Table 4: banks of 0, 90, 900, 9000 samples evenly sampled from the full bank, 3 shots."""
    from leapad_service.pipelines.paper_tables import memory_size_experiment

    inputs = _inputs("memory-size", model, memory, out, seeds, train_seeds, workers, cases, agent)
    with usage_errors():
        memory_size_experiment(inputs, sizes or [0, 90, 900, 9000], shots, progress=stage)
    show(inputs.out)


@experiment_app.command("generalization")
def generalization_cmd(model: Model = None, memory: Memory = None, out: Out = None, seeds: Seeds = 1,
                       train_seeds: TrainSeeds = 3, workers: Workers = 2, cases: Cases = None) -> None:
    """Table 5: memory from the other towns vs the test town itself, few-shot on/off, SFT on/off.

    The test town's own memory is accumulated by the Analytic Process on its long routes (never the evaluated
    short ones); the no-SFT models have the same architecture and vocabulary with random weights (one per
    training seed).
    """
    from leapad_service.pipelines.paper_tables import generalization_experiment

    inputs = _inputs("generalization", model, memory, out, seeds, train_seeds, workers, cases, "heuristic")
    with usage_errors():
        generalization_experiment(inputs, progress=stage)
    show(inputs.out)


@experiment_app.command("speed")
def speed_cmd(model: Model = None, memory: Memory = None, out: Out = None, cases: Cases = None,
              episodes: Annotated[int, typer.Option(min=1, help="test-town episodes whose scenes are replayed")] = 3,
              llm: Annotated[bool, typer.Option(help="also time the llm backend (LEAPAD_ANALYTIC__LLM__*)")] = False
              ) -> None:
    """Decision latency (p50/p99, retrieval included) of the heuristic vs the analytic backends on the same
    scenes, recorded from closed-loop episodes and replayed to each decision maker in this process."""
    from leapad_service.pipelines.experiment_setup import benchmark_cases
    from leapad_service.pipelines.speed import SpeedInputs, speed_experiment

    inputs = SpeedInputs(settings=base_settings(model, memory), out=out or Path("runs/experiments/speed"),
                         cases=benchmark_cases(cases).cases, episodes=episodes, llm=llm)
    with usage_errors():
        result = speed_experiment(inputs, progress=stage)
    typer.echo("\n".join(result.lines))


@experiment_app.command("reflection")
def reflection_cmd(
    memory: Memory = None, out: Out = None, workers: Workers = 2, cases: Cases = None, train_seeds: TrainSeeds = 3,
    rounds: Annotated[int, typer.Option(min=1, help="reflect-and-re-run rounds")] = 3,
    bank_size: Annotated[int, typer.Option(min=10, help="samples of the starting bank (evenly from --memory)")] = 900,
    threshold: Annotated[float, typer.Option(help="routes scoring below this DS take part")] = 50.0,
    shots: Annotated[int, typer.Option(min=0)] = 3,
    epochs: Annotated[int, typer.Option(min=1, help="fine-tuning epochs on the grown bank each round")] = 12,
) -> None:
    """Fig. 6: routes where the heuristic (900-sample bank, 3 shots) scores below 50 are driven, every accident
    is reflected on (corrected samples go into the bank), the heuristic is fine-tuned on the grown bank, and
    the routes are driven again, for N rounds; the whole chain once per training seed, each with its own copy
    of the starting bank, reported as mean ± std over the seeds."""
    from leapad_service.pipelines.experiment_setup import benchmark_cases
    from leapad_service.pipelines.reflection_rounds import ReflectionInputs, reflection_experiment

    selected = benchmark_cases(cases)
    inputs = ReflectionInputs(settings=with_overrides(get_settings(), memory=memory),
                              out=out or Path("runs/experiments/reflection"), cases=selected.cases,
                              roots=selected.roots, workers=workers, train_seeds=train_seeds, rounds=rounds,
                              bank_size=bank_size, threshold=threshold, shots=shots, epochs=epochs)
    with usage_errors():
        result = reflection_experiment(inputs, progress=stage)
    typer.echo("\n".join(result.lines))


@experiment_app.command("loop")
def loop_cmd(
    cases: GivenCases, model: SystemOneModel,
    memory: Memory = None, out: Out = None, agent: Agent = "heuristic", workers: Workers = 2,
    seeds: Annotated[int, typer.Option(min=1, help="SUMO seeds 1..N per round")] = 3,
) -> None:
    """The loop closed: System I alone, again after reflecting on every failure (memory only, no retraining),
    then with the gate to System II; on a copy of the bank, per round DS/RC/IS over the SUMO seeds, infractions,
    blocked endings, escalation rate and the failed routes each round fixed."""
    from leapad_service.pipelines.loop import LoopInputs, closed_loop

    selected = given_cases(cases)
    out = out or Path("runs/experiments/loop")
    inputs = LoopInputs(cases=selected.cases, agent=system_one(agent), settings=base_settings(model, memory),
                        out=out, seeds=sumo_seeds(seeds), workers=workers, roots=selected.roots)
    with one_line_errors():
        closed_loop(inputs, progress=lambda line: typer.echo(line, err=True))
    show(out, plot=False)


@experiment_app.command("gate")
def gate_cmd(
    cases: GivenCases, model: SystemOneModel,
    memory: Memory = None, out: Out = None, agent: Agent = "heuristic", workers: Workers = 2,
    seeds: Annotated[int, typer.Option(min=1, help="SUMO seeds 1..N per threshold")] = 3,
    thresholds: Annotated[str, typer.Option(help="confidence thresholds, comma-separated")] = "0,0.4,0.5,0.6,0.7,0.8",
) -> None:
    """DS against escalation rate: System I alone, and gated at each confidence threshold (0: the hard
    constraints only)."""
    from leapad_service.evaluation.gate_sweep import sweep

    try:
        values = [float(t) for t in thresholds.split(",") if t.strip()]
    except ValueError as exc:
        raise typer.BadParameter(f"--thresholds takes numbers between 0 and 1: {exc}") from exc
    if not values or any(not 0 <= t <= 1 for t in values):
        raise typer.BadParameter("--thresholds takes numbers between 0 and 1, e.g. 0,0.5,0.6")
    selected = given_cases(cases)
    out = out or Path("runs/experiments/gate")
    with one_line_errors():
        sweep(selected.cases, system_one(agent), base_settings(model, memory), out, values, sumo_seeds(seeds),
              workers, selected.roots)
    show(out, plot=False)
