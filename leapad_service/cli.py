"""The ``leapad`` command."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from leapad_service.cli_memory import accumulate_cmd, db_app, memory_app
from leapad_service.config import get_settings
from leapad_service.decision.registry import agent_names
from leapad_service.evaluation.cases import CaseSelectionError, expand_cases
from leapad_service.evaluation.evaluate import evaluate
from leapad_service.evaluation.results import ResumeMismatchError, summary_markdown

class Backend(StrEnum):
    """Analytic Process backends."""

    rules = "rules"
    llm = "llm"


app = typer.Typer(help="leapad-service: closed-loop SUMO co-simulation for knowledge-driven driving agents.",
                  no_args_is_help=True, add_completion=False)

#: the bundled benchmark's test town and its short routes (the paper's Town05 Short counterpart)
SCENARIOS = Path(__file__).resolve().parent.parent / "sumo_scenarios"
TEST_TOWN_SHORT = SCENARIOS / "towns" / "grid_signals" / "short"


def _check_agent(name: str) -> str:
    if name not in agent_names():
        raise typer.BadParameter(f"unknown agent '{name}'; choose one of: {', '.join(agent_names())}")
    return name


@app.command("eval")
def eval_cmd(
    cases: Annotated[list[str], typer.Argument(help="case files (.sumocfg, or .rou.xml with --net), globs or directories")],
    agent: Annotated[str, typer.Option(help="agent name (see `leapad agents`)", callback=_check_agent)] = "sumo",
    out: Annotated[Path, typer.Option(help="results directory")] = Path("runs/eval"),
    workers: Annotated[int | None, typer.Option(min=1, help="parallel SUMO worker processes (default: settings)")] = None,
    seed: Annotated[int | None, typer.Option(help="SUMO seed (default: settings)")] = None,
    resume: Annotated[bool, typer.Option(help="skip cases already scored in OUT")] = False,
    net: Annotated[str | None, typer.Option(help="network for .rou.xml cases")] = None,
    ego_id: Annotated[str | None, typer.Option(help="id of the ego vehicle (default: settings, 'ego')")] = None,
    backend: Annotated[
        Backend | None, typer.Option(help="Analytic Process backend (default: settings, LEAPAD_ANALYTIC__BACKEND)")
    ] = None,
) -> None:
    """Score an agent over SUMO cases; writes OUT/results.json, results.csv and results.md."""
    settings = get_settings()
    if ego_id:
        settings = settings.model_copy(update={"ego_id": ego_id})
    if backend is not None:
        settings = settings.model_copy(
            update={"analytic": settings.analytic.model_copy(update={"backend": backend.value})}
        )
    try:
        selected = expand_cases(cases)
        store, summary = evaluate(
            selected, agent, out, settings, workers=workers or settings.workers, seed=seed, resume=resume, net=net
        )
    except (CaseSelectionError, ResumeMismatchError) as exc:
        raise typer.BadParameter(str(exc)) from exc
    for r in store.ordered():
        if r.error:
            typer.echo(f"FAILED {r.case}: {r.error}", err=True)
    typer.echo(summary_markdown(summary))
    typer.echo(f"results: {out / 'results.json'}  table: {out / 'results.md'}")
    if summary.failed:
        raise typer.Exit(code=1)


@app.command("agents")
def agents_cmd() -> None:
    """List the agents `leapad eval --agent` accepts."""
    for name in agent_names():
        typer.echo(name)


@app.command("demo")
def demo_cmd(
    out: Annotated[Path, typer.Option(help="where the runs are written")] = Path("runs/demo"),
    workers: Annotated[int, typer.Option(min=1, help="parallel SUMO worker processes")] = 2,
    agents: Annotated[list[str], typer.Option("--agent", help="agents to compare")] = ["sumo", "always-ac", "idle"],
) -> None:
    """The main job: closed-loop runs of the agents on the test town's short routes, and a DS/RC/IS table."""
    settings = get_settings()
    cases = expand_cases([str(TEST_TOWN_SHORT)])
    rows = ["| agent | DS | RC | IS | failed | results |", "|---|---:|---:|---:|---:|---|"]
    for name in agents:
        _check_agent(name)
        _, s = evaluate(cases, name, out / name, settings, workers=workers)
        rows.append(
            f"| {name} | {s.ds_mean:.1f} ± {s.ds_std:.1f} | {s.rc_mean:.1f} ± {s.rc_std:.1f} | "
            f"{s.is_mean:.1f} ± {s.is_std:.1f} | {s.failed} | {out / name / 'results.md'} |"
        )
    typer.echo("\n".join(rows))


app.add_typer(memory_app, name="memory")
app.add_typer(db_app, name="db")
app.command("accumulate")(accumulate_cmd)

if __name__ == "__main__":
    app()
