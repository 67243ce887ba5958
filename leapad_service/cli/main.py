"""The ``leapad`` command: its options, the top-level commands, and the groups of the other modules."""

from __future__ import annotations

import os
from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from leapad_service.cli.adapt import adapt_cmd, inputs_cmd, table5_cmd
from leapad_service.cli.agents import agents_cmd, known_agent
from leapad_service.cli.compare import compare_cmd, eval_seeds, export_carla_cmd
from leapad_service.cli.escalations import escalation_collector, store_escalations
from leapad_service.cli.experiments import experiment_app
from leapad_service.cli.lm import lm_diagnose_cmd, lm_init_cmd, train_encoder_cmd, train_lm_cmd
from leapad_service.cli.memory import MEMORY_HELP, accumulate_cmd, db_app, memory_app, relabel_cmd
from leapad_service.cli.scenarios import scenarios_app
from leapad_service.config import Settings, get_settings, with_overrides
from leapad_service.evaluation.cases import CaseSelectionError, select_cases
from leapad_service.evaluation.evaluate import evaluate
from leapad_service.evaluation.results import ResumeMismatchError, summary_markdown
from leapad_service.evaluation.runner import AgentBuildError, TaskOutput
from leapad_service.evaluation.summary import fallback_warning
from leapad_service.logs import setup_logging
from leapad_service.sim.display import NO_DISPLAY_HINT, display_problem


class Executor(StrEnum):
    """Where episodes run."""

    local = "local"
    ray = "ray"


class Backend(StrEnum):
    """Analytic Process backends."""

    rules = "rules"
    llm = "llm"


app = typer.Typer(help="leapad-service: closed-loop SUMO co-simulation for knowledge-driven driving agents.",
                  no_args_is_help=True, add_completion=False)


class LogLevel(StrEnum):
    """Log levels `--log-level` accepts."""

    DEBUG = "DEBUG"
    INFO = "INFO"
    WARNING = "WARNING"
    ERROR = "ERROR"


@app.callback()
def main(
    log_level: Annotated[LogLevel | None, typer.Option(
        help="the package's log level on stderr (default: settings, LEAPAD_LOG_LEVEL, WARNING); INFO logs every "
             "episode's start, end and infractions with its run and case")] = None,
) -> None:
    """Set up logging for every command (LEAPAD_LOG_FORMAT=json: one JSON object per line)."""
    if log_level is not None:
        # through the environment, so worker processes and the runs the API starts log the same way
        os.environ["LEAPAD_LOG_LEVEL"] = log_level.value
        get_settings.cache_clear()
    settings = get_settings()
    setup_logging(settings.log_level, settings.log_format, settings.access_log)


@app.command("eval")
def eval_cmd(
    cases: Annotated[list[str], typer.Argument(help="case files (.sumocfg, or .rou.xml with --net), globs or directories")],
    agent: Annotated[str, typer.Option(help="agent name (see `leapad agents`)", callback=known_agent)] = "sumo",
    out: Annotated[Path, typer.Option(help="results directory")] = Path("runs/eval"),
    workers: Annotated[int | None, typer.Option(min=1, help="parallel SUMO worker processes (default: settings)")] = None,
    seed: Annotated[int | None, typer.Option(help="SUMO seed (default: settings)")] = None,
    seeds: Annotated[int | None, typer.Option(min=1, help="run N SUMO seeds from --seed on (OUT/seed-S each) and "
                                                          "summarise them with bootstrap intervals")] = None,
    resume: Annotated[bool, typer.Option(help="skip cases already scored in OUT")] = False,
    net: Annotated[str | None, typer.Option(help="network for .rou.xml cases")] = None,
    ego_id: Annotated[str | None, typer.Option(
        help="the ego: a vehicle, trip or flow member ('FLOW.N') of the case (default: settings, 'ego')")] = None,
    ego_route: Annotated[str | None, typer.Option(
        help="add the ego as a new vehicle on these edges ('E1 E2 ...'; gaps filled by the shortest path)")] = None,
    ego_depart: Annotated[float | None, typer.Option(
        help="with --ego-route: when it departs (default: the case's begin) [s]")] = None,
    backend: Annotated[
        Backend | None, typer.Option(help="Analytic Process backend (default: settings, LEAPAD_ANALYTIC__BACKEND)")
    ] = None,
    model: Annotated[str | None, typer.Option(help="heuristic: checkpoint folder from `leapad train`")] = None,
    memory: Annotated[str | None, typer.Option(help=f"heuristic, --reflect: {MEMORY_HELP}")] = None,
    shots: Annotated[int | None, typer.Option(min=0, help="heuristic: memories retrieved per decision")] = None,
    executor: Annotated[Executor, typer.Option(help="local worker processes, or tasks on a Ray cluster")] = Executor.local,
    address: Annotated[str | None, typer.Option(help="ray: the cluster address (default: a local Ray)")] = None,
    reflect: Annotated[bool, typer.Option(help="queue a reflection job for every failure: infractions, blocked "
                                               "endings, timeouts (memory bank: --memory)")] = False,
    worker: Annotated[bool, typer.Option(help="with --reflect: run the job consumer in this process")] = True,
    gui: Annotated[bool, typer.Option(help="watch the ego drive: the same loop over TraCI in sumo-gui (one "
                                           "worker, needs a display; LEAPAD_GUI_DELAY_MS per step)")] = False,
    noise: Annotated[bool | None, typer.Option(
        help="perception noise model on/off (default: settings, LEAPAD_PERCEPTION__NOISE__ENABLED)")] = None,
    gate: Annotated[bool | None, typer.Option(
        help="heuristic, heuristic-lm: System II decides the frames System I is unsure of or that break a hard "
             "constraint (default: on, LEAPAD_GATE__ENABLED); --no-gate measures System I alone")] = None,
    learn: Annotated[bool | None, typer.Option(
        help="with the gate: store System II's answers to escalated frames in the bank after the run "
             "(default: on, LEAPAD_GATE__LEARN)")] = None,
) -> None:
    """Score an agent over SUMO cases; writes OUT/results.json, results.csv and results.md."""
    if gui:
        if executor == Executor.ray:
            raise typer.BadParameter("--gui drives one local sumo-gui: it does not combine with --executor ray")
        if problem := display_problem(os.environ):
            raise typer.BadParameter(f"{problem}: {NO_DISPLAY_HINT}", param_hint="--gui")
        # the worker processes inherit it and pick TraCI when they import the loop (sim/sumo_api.py)
        os.environ["LEAPAD_GUI"] = "true"
        get_settings.cache_clear()
        workers = 1
    settings = with_overrides(get_settings(), ego_id=ego_id, backend=backend.value if backend else None,
                              model=model, memory=memory, shots=shots, ego_route=ego_route, ego_depart=ego_depart,
                              noise=noise, gate=gate, learn=learn)
    if settings.heuristic.model and (note := ensemble_note(Path(settings.heuristic.model))):
        typer.echo(note, err=True)
    if reflect and seeds is not None:
        raise typer.BadParameter("--seeds does not combine with --reflect", param_hint="--seeds")
    if reflect:
        return _eval_with_reflection(cases, agent, out, settings, workers, seed, resume, net, worker)
    collector = escalation_collector(agent, settings, out)
    if seeds is not None:
        failed = eval_seeds(cases, agent, out, settings, seeds, first=seed, workers=workers or settings.workers,
                            resume=resume, net=net, executor=Executor(executor).value, address=address,
                            on_output=collector)
        if collector is not None:
            typer.echo(store_escalations(collector, settings))
        raise typer.Exit(code=1 if failed else 0)
    try:
        selected = select_cases(cases)
        _, summary = evaluate(
            selected.cases, agent, out, settings, workers=workers or settings.workers, seed=seed, resume=resume,
            net=net, executor=Executor(executor).value, address=address, roots=selected.roots, on_output=collector,
        )
    except (CaseSelectionError, ResumeMismatchError) as exc:
        raise typer.BadParameter(str(exc)) from exc
    except AgentBuildError as exc:
        _fail(exc)
    typer.echo(summary_markdown(summary))
    if collector is not None:
        typer.echo(store_escalations(collector, settings))
    if summary.failed:  # each failure was logged once as it happened
        typer.echo(f"{summary.failed} of {summary.cases} cases failed (errors in {out / 'results.json'})", err=True)
    if warning := fallback_warning(summary):
        typer.echo(warning, err=True)
    typer.echo(f"results: {out / 'results.json'}  table: {out / 'results.md'}")
    if summary.failed:
        raise typer.Exit(code=1)


def ensemble_note(model: Path) -> str | None:
    """The line that says a ``--model`` folder holds several checkpoints and is driven as their ensemble."""
    from leapad_service.learning.heuristic import checkpoint_paths

    members = checkpoint_paths(model)
    if len(members) < 2:
        return None
    return (f"{model} holds {len(members)} checkpoints ({', '.join(p.name for p in members)}): driving their "
            f"ensemble, which averages their action probabilities; pass one of them (e.g. {members[0]}) for a "
            "single model")


def _fail(exc: Exception) -> None:
    typer.echo(f"error: {exc}", err=True)
    raise typer.Exit(code=2)


def _eval_with_reflection(cases: list[str], agent: str, out: Path, settings: Settings, workers: int | None,
                          seed: int | None, resume: bool, net: str | None, embedded: bool) -> None:
    from contextlib import nullcontext

    from leapad_service.evaluation.accumulate import town_of
    from leapad_service.jobs.queue import EmbeddedWorker, enqueue
    from leapad_service.jobs.store import JobStore
    from leapad_service.memory.bank import MemoryBank

    bank = MemoryBank(settings.memory)
    run_id = f"{agent}:{out.name}"

    def on_output(o: TaskOutput) -> None:
        for ev in o.events:
            ev.run_id, ev.town = run_id, town_of(ev.case)
        enqueue(o.events, settings, bank)

    with EmbeddedWorker(settings) if embedded else nullcontext() as consumer:
        try:
            selected = select_cases(cases)
            store, summary = evaluate(selected.cases, agent, out, settings, workers=workers or settings.workers,
                                      seed=seed, resume=resume, net=net, on_output=on_output, roots=selected.roots)
        except (CaseSelectionError, ResumeMismatchError) as exc:
            raise typer.BadParameter(str(exc)) from exc
        except AgentBuildError as exc:
            _fail(exc)
        counts = consumer.drain(JobStore(bank)) if consumer else JobStore(bank).counts()
    typer.echo(summary_markdown(summary))
    typer.echo(f"reflection jobs: {counts} (memory {settings.memory.url})")
    if summary.failed:
        raise typer.Exit(code=1)


@app.command("worker")
def worker_cmd(
    memory: Annotated[str | None, typer.Option(help=MEMORY_HELP)] = None,
) -> None:
    """Consume reflection jobs (queue from LEAPAD_REFLECTION__*); interrupted jobs are queued again first."""
    from leapad_service.jobs.queue import run_worker

    run_worker(with_overrides(get_settings(), memory=memory))


class Service(StrEnum):
    """Services `leapad serve` runs."""

    api = "api"
    scene = "scene"
    heuristic = "heuristic"
    analytic = "analytic"
    worker = "worker"


def api_banner(settings: Settings, base: str) -> list[str]:
    """What ``leapad serve api`` prints first: where it listens, how to log in, and a loud warning when no
    key is configured (every write is then refused and reads answer 403)."""
    lines = [f"leapad API on {base}  (docs {base}/docs, dashboard {base}/admin)"]
    if settings.api.api_key.get_secret_value():
        lines.append(f"log in to the dashboard at {base}/admin/login with the key in LEAPAD_API__API_KEY; "
                     "API clients send it as the X-API-Key header")
        return lines
    reads = ("reads are public (LEAPAD_API__PUBLIC_READ)" if settings.api.public_read else
             "reads answer 403" + (" except with LEAPAD_API__READ_KEY" if settings.api.read_key.get_secret_value()
                                   else ""))
    lines.append(f"WARNING: no API key is configured: every write is refused and {reads}, and nobody can log in "
                 "to the dashboard. Start it with a key: LEAPAD_API__API_KEY=$(python3 -c 'import secrets; "
                 "print(secrets.token_urlsafe(32))') leapad serve api")
    return lines


@app.command("serve")
def serve_cmd(
    service: Annotated[Service, typer.Argument(help="which service")],
    host: Annotated[str | None, typer.Option(help="bind address (default: settings)")] = None,
    port: Annotated[int | None, typer.Option(help="port (default: settings)")] = None,
    model: Annotated[str | None, typer.Option(help="heuristic: checkpoint folder")] = None,
    memory: Annotated[str | None, typer.Option(help=f"heuristic/worker: {MEMORY_HELP}")] = None,
    workers: Annotated[int | None, typer.Option(min=1, help="scene/analytic/heuristic: worker processes "
                                                            "(default: LEAPAD_SERVICES__WORKERS)")] = None,
) -> None:
    """Run one HTTP microservice (FastAPI + uvicorn), or the reflection worker."""
    import uvicorn

    from leapad_service.services.serve import export_overrides, serve

    settings = with_overrides(get_settings(), model=model, memory=memory)
    if service is Service.worker:
        from leapad_service.jobs.queue import run_worker

        return run_worker(settings)
    s = settings.services
    if service is Service.api:
        from leapad_service.api.app import SERVER_OPTIONS, create_app
        from leapad_service.memory.db import BankFileError

        bind, bound_port = host or s.host, port or settings.api.port
        try:
            asgi = create_app(settings)
        except BankFileError as exc:
            raise typer.BadParameter(str(exc)) from exc
        for line in api_banner(settings, f"http://{bind}:{bound_port}"):
            typer.echo(line, err=line.startswith("WARNING"))
        # log_config=None: uvicorn's records go through the package's logging set-up (text or JSON lines)
        return uvicorn.run(asgi, host=bind, port=bound_port, log_config=None, access_log=settings.access_log,
                           **SERVER_OPTIONS)
    export_overrides(model=model, memory=memory)
    default_port = {Service.scene: s.scene_port, Service.heuristic: s.heuristic_port,
                    Service.analytic: s.analytic_port}[service]
    serve(service.value, settings, host or s.host, port or default_port, workers or s.workers)


@app.command("replay")
def replay_cmd(
    run: Annotated[Path, typer.Argument(help="a results directory of `leapad eval`")],
    case: Annotated[str, typer.Argument(help="the case as in its results (path or case id)")],
    out: Annotated[Path | None, typer.Option(help="GIF to write (default: RUN/replay/<case>.gif)")] = None,
    fps: Annotated[float, typer.Option(min=0.1, help="frames per second (decisions are 2 per simulated second)")] = 4.0,
    every: Annotated[int, typer.Option(min=1, help="draw every N-th recorded frame")] = 1,
) -> None:
    """Write an animated GIF of CASE's bird's-eye replay (lanes, the ego, its critical objects) from RUN's frames."""
    from leapad_service.cli.replay import ReplayError, write_replay

    try:
        info = write_replay(run, case, out, fps=fps, every=every)
    except ReplayError as exc:
        raise typer.BadParameter(str(exc)) from exc
    typer.echo(f"{info.path}: {info.frames} frames, {info.seconds:g} s of simulated time")


@app.command("demo")
def demo_cmd(
    out: Annotated[Path, typer.Option(help="where everything is written")] = Path("runs/demo"),
    workers: Annotated[int, typer.Option(min=1, help="parallel processes (SUMO workers, training seeds)")] = 2,
    seeds: Annotated[int, typer.Option(min=1, help="training seeds of the Heuristic Process")] = 3,
    cache_dir: Annotated[Path | None, typer.Option(
        help="cache of the stages that cannot change between runs (default: $XDG_CACHE_HOME/leapad-service/demo)"
    )] = None,
    cache: Annotated[bool, typer.Option(help="use the stage cache (--no-cache: drive everything)")] = True,
) -> None:
    """The main job: accumulate experience with the Analytic Process, distil the Heuristic Process (one model
    per training seed), score all agents on the test town, reflect on the heuristic's failures and score the
    same models again, not retrained, with the corrections in memory (on the corrected routes and on routes no
    reflection touched), then behind the gate to the Analytic Process."""
    import sys

    from leapad_service.memory.encoders import EncoderError, check_local_encoder
    from leapad_service.pipelines.demo import DemoInputs, run_demo
    from leapad_service.pipelines.stage_cache import default_cache_dir

    try:
        check_local_encoder(get_settings().memory.embeddings)
    except EncoderError as exc:
        _fail(exc)
    inputs = DemoInputs(out, get_settings(), workers, seeds=seeds,
                        cache_dir=(cache_dir or default_cache_dir()) if cache else None,
                        progress_bars=sys.stderr.isatty())
    rows = run_demo(inputs, progress=typer.echo)
    typer.echo("\n".join(rows))
    typer.echo(f"summary: {out / 'summary.md'}  plot: {out / 'summary.png'}")


@app.command("train")
def train_cmd(
    memory: Annotated[str | None, typer.Option(help=MEMORY_HELP)] = None,
    out: Annotated[Path, typer.Option(help="checkpoint folder to write")] = Path("runs/heuristic"),
    epochs: Annotated[int, typer.Option(min=1)] = 12,
    seed: Annotated[int, typer.Option()] = 0,
    shots: Annotated[int, typer.Option(min=0, help="most memories per training example")] = 3,
    max_samples: Annotated[int | None, typer.Option(min=10, help="train on this many samples, evenly spaced")] = None,
    hidden: Annotated[int, typer.Option(min=8)] = 64,
    untrained: Annotated[bool, typer.Option(help="write a random-weight checkpoint (the no-SFT baseline)")] = False,
    input: Annotated[str, typer.Option("--input", help="what the model reads: full | caption | text")] = "full",
    retrieval_key: Annotated[str, typer.Option(help="retrieve by: auto | caption | scene")] = "auto",
    exclude_town: Annotated[str | None, typer.Option(help="train without this town's samples")] = None,
) -> None:
    """Distil the Heuristic Process from the memory bank (supervised fine-tuning, seeded)."""
    from pydantic import ValidationError

    from leapad_service.cli.memory import open_bank
    from leapad_service.learning.train import TrainConfig, train, untrained_checkpoint

    try:
        cfg = TrainConfig(epochs=epochs, seed=seed, shots=shots, max_samples=max_samples, hidden=hidden, input=input,
                          retrieval_key=retrieval_key, exclude_town=exclude_town)
    except ValidationError as exc:
        raise typer.BadParameter(str(exc)) from exc
    bank = open_bank(memory)
    if untrained:
        untrained_checkpoint(out, bank, cfg)
        typer.echo(f"untrained checkpoint written to {out}")
        return
    try:
        metrics = train(bank, out, cfg, progress=lambda e, n, loss: typer.echo(f"epoch {e}/{n} loss {loss:.4f}"))
    except ValueError as exc:
        raise typer.BadParameter(str(exc)) from exc
    typer.echo(f"checkpoint {out}: {metrics['samples']} samples, {metrics['parameters']} parameters, "
               f"{metrics['seconds']} s; validation accuracy {metrics['val_accuracy']}")


app.add_typer(memory_app, name="memory")
app.add_typer(experiment_app, name="experiment")
app.add_typer(db_app, name="db")
app.add_typer(scenarios_app, name="scenarios")
app.command("agents")(agents_cmd)
app.command("accumulate")(accumulate_cmd)
app.command("compare")(compare_cmd)
app.command("export-carla")(export_carla_cmd)
app.command("relabel")(relabel_cmd)
app.command("lm-init")(lm_init_cmd)
app.command("train-lm")(train_lm_cmd)
app.command("lm-diagnose")(lm_diagnose_cmd)
app.command("train-encoder")(train_encoder_cmd)
experiment_app.command("adapt")(adapt_cmd)
experiment_app.command("table5")(table5_cmd)
experiment_app.command("inputs")(inputs_cmd)
