"""``leapad compare`` (two runs paired by case and seed, with intervals), ``leapad export-carla`` (a run in the
CARLA leaderboard's checkpoint layout) and ``leapad eval --seeds N`` (one results folder per SUMO seed, then the
run over all of them with intervals)."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Annotated

import typer

from leapad_service.config import Settings
from leapad_service.evaluation.bootstrap import RESAMPLES
from leapad_service.evaluation.carla_export import carla_checkpoint
from leapad_service.evaluation.cases import CaseSelectionError, select_cases
from leapad_service.evaluation.compare import compare, render_comparison
from leapad_service.evaluation.evaluate import EvalJob, evaluate_many
from leapad_service.evaluation.leaderboard import leaderboard_row, render_row
from leapad_service.evaluation.results import ResultsFileError, ResumeMismatchError
from leapad_service.evaluation.run_sets import RunSet, RunSetError, load_run_set
from leapad_service.evaluation.runner import AgentBuildError, TaskOutput


def _load(path: Path) -> RunSet:
    try:
        return load_run_set(path)
    except (RunSetError, ResultsFileError) as exc:
        raise typer.BadParameter(str(exc)) from exc


def compare_cmd(
    run_a: Annotated[Path, typer.Argument(help="run A: a results folder, or a `leapad eval --seeds` OUT folder")],
    run_b: Annotated[Path, typer.Argument(help="run B, compared against A (differences are B - A)")],
    expert: Annotated[Path | None, typer.Option(
        help="a run of the `sumo` agent on the same cases and seeds: adds speed and time lost against it")] = None,
    all_cases: Annotated[bool, typer.Option("--all", help="list every route, not only those that changed")] = False,
    resamples: Annotated[int, typer.Option(min=100, help="bootstrap resamples per interval")] = RESAMPLES,
    json_out: Annotated[Path | None, typer.Option("--json", help="also write every paired difference here")] = None,
) -> None:
    """Pair two runs' cases by case id and seed: each measure's mean for A and B and the paired difference B - A,
    with 95% bootstrap intervals over routes, and the routes whose outcome changed."""
    result = compare(_load(run_a), _load(run_b), _load(expert) if expert else None, resamples=resamples)
    if not result.cases:
        raise typer.BadParameter(f"{run_a} and {run_b} share no scored case with the same seed")
    typer.echo(render_comparison(result, all_cases=all_cases))
    if json_out is not None:
        doc = {"a": str(run_a), "b": str(run_b), "expert": str(expert) if expert else None,
               "measures": [{"key": r.metric.key, "unit": r.metric.unit, "a": vars(r.a), "b": vars(r.b),
                             "diff": vars(r.diff)} for r in result.rows],
               "cases": [{"case_id": c.a.case_id, "seed": c.a.seed, "ds_a": c.a.ds, "ds_b": c.b.ds,
                          "changes": [ch.value for ch in c.changes]} for c in result.cases]}
        json_out.write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
        typer.echo(f"paired differences: {json_out}")


def export_carla_cmd(
    run: Annotated[Path, typer.Argument(help="a results folder, or a `leapad eval --seeds` OUT folder")],
    out: Annotated[Path | None, typer.Option(help="file to write (default: RUN/carla_checkpoint.json)")] = None,
) -> None:
    """Write RUN's results in the CARLA leaderboard 2.0 checkpoint JSON layout (per-route records, a global
    record), which tools that read CARLA results read."""
    runs = _load(run)
    target = out or run / "carla_checkpoint.json"
    doc = carla_checkpoint(runs.records)
    target.write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
    scores = doc["_checkpoint"]["global_record"]["scores_mean"]
    typer.echo(f"{target}: {len(doc['_checkpoint']['records'])} route records, driving score "
               f"{scores['score_composed']:.1f}")


def eval_seeds(cases: list[str], agent: str, out: Path, settings: Settings, seeds: int, *, first: int | None,
               workers: int, resume: bool, net: str | None, executor: str, address: str | None,
               on_output: Callable[[TaskOutput], None] | None) -> bool:
    """``leapad eval --seeds N``: every case with N SUMO seeds from ``first`` on (one results folder
    OUT/seed-S each, all on one pool of workers), then the intervals over all of them; returns whether a case
    failed."""
    start = settings.seed if first is None else first
    try:
        selected = select_cases(cases)
        jobs = [EvalJob(cases=selected.cases, agent=agent, out_dir=out / f"seed-{s}", settings=settings, seed=s,
                        resume=resume, net=net, roots=selected.roots, on_output=on_output)
                for s in range(start, start + seeds)]
        done = evaluate_many(jobs, workers=workers, executor=executor, address=address,
                             desc=f"eval {agent} x {seeds} seeds")
    except (CaseSelectionError, ResumeMismatchError) as exc:
        raise typer.BadParameter(str(exc)) from exc
    except AgentBuildError as exc:
        typer.echo(f"error: {exc}", err=True)
        raise typer.Exit(code=2) from exc
    records = [r for store, _ in done for r in store.ordered()]
    for job, (_, summary) in zip(jobs, done):
        typer.echo(f"seed {job.seed}: DS {summary.ds_mean:.1f} · RC {summary.rc_mean:.1f} · IS {summary.is_mean:.1f}"
                   f" · {summary.failed} failed  ({Path(job.out_dir) / 'results.md'})")
    typer.echo(render_row(leaderboard_row(RunSet(label=str(out), agent=agent, records=records))))
    typer.echo(f"compare with another run: leapad compare {out} OTHER_RUN")
    return any(summary.failed for _, summary in done)
