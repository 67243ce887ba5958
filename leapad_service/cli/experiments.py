"""``leapad experiment ...``: the paper's experiments on the bundled benchmark, one command each."""

from __future__ import annotations

import json
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated

import typer

from leapad_service.config import get_settings
from leapad_service.resources import scenarios_dir

experiment_app = typer.Typer(help="The paper's experiments (Tables 3-5, speed) on the test town.",
                             no_args_is_help=True)

TEST_TOWN = "grid_signals"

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


def _system_one(agent: str) -> str:
    if agent not in ("heuristic", "heuristic-lm"):
        raise typer.BadParameter("--agent is heuristic or heuristic-lm")
    return agent


def _base(model, memory):
    from leapad_service.config import with_overrides

    return with_overrides(get_settings(), model=model, memory=memory)


def _require_model(settings) -> None:
    if not settings.heuristic.model:
        raise typer.BadParameter("give the heuristic checkpoint with --model (see `leapad train`)")


def _cases(cases) -> tuple[list[str], dict[str, str]]:
    from leapad_service.evaluation.cases import select_cases

    selected = select_cases(cases or [str(scenarios_dir() / "towns" / TEST_TOWN / "short")])
    return selected.cases, selected.roots


def _seed_models(base, train_seeds: int, out: Path) -> list[str]:
    """The given --model, or one model per training seed trained from the bank (kept in OUT/models)."""
    if base.heuristic.model:
        return [base.heuristic.model]
    from leapad_service.cli.memory import open_bank
    from leapad_service.evaluation.experiments import train_models

    bank = open_bank(base.memory.url)
    try:
        return train_models(bank, out / "models", list(range(train_seeds)))
    except ValueError as exc:
        raise typer.BadParameter(str(exc)) from exc
    finally:
        bank.close()


def _models_for(agent: str, base, train_seeds: int, out: Path) -> list[str]:
    """System I's models: per training seed for the attention model; the given --model for a language model
    (training one per seed is `leapad train-lm`'s job, not an experiment's)."""
    if agent == "heuristic":
        return _seed_models(base, train_seeds, out)
    _require_model(base)
    return [base.heuristic.model]


def _show(out: Path) -> None:
    typer.echo((out / "table.md").read_text())
    typer.echo(f"table {out / 'table.md'}, plot {out / 'plot.png'}, data {out / 'summary.json'}")


@experiment_app.command("shots")
def shots_cmd(model: Model = None, memory: Memory = None, out: Out = None, seeds: Seeds = 1,
              train_seeds: TrainSeeds = 3, workers: Workers = 2, cases: Cases = None,
              agent: Agent = "heuristic") -> None:
    """Table 3: the heuristic with 0, 1, 2, 3 shots and the full bank."""
    from leapad_service.evaluation.experiments import run_conditions, shots_conditions, with_models, write_report

    base, out = _base(model, memory), out or Path("runs/experiments/shots")
    selected, roots = _cases(cases)
    conditions = with_models(shots_conditions(base, [0, 1, 2, 3], _system_one(agent)),
                             _models_for(agent, base, train_seeds, out))
    rows = run_conditions("shots", conditions, selected, list(range(1, seeds + 1)), out, workers, roots=roots)
    write_report("shots", rows, out, {"0": 51.8, "1": 65.0, "2": 71.2, "3": 72.3})
    _show(out)


@experiment_app.command("memory-size")
def memory_size_cmd(model: Model = None, memory: Memory = None, out: Out = None, seeds: Seeds = 1,
                    train_seeds: TrainSeeds = 3, workers: Workers = 2, cases: Cases = None,
                    sizes: Annotated[list[int] | None, typer.Option("--size", help="bank sizes")] = None,
                    shots: Annotated[int, typer.Option(min=0)] = 3, agent: Agent = "heuristic") -> None:
    """Table 4: banks of 0, 90, 900, 9000 samples evenly sampled from the full bank, 3 shots."""
    from leapad_service.evaluation.experiments import memory_size_conditions, run_conditions, with_models, write_report

    base, out = _base(model, memory), out or Path("runs/experiments/memory-size")
    selected, roots = _cases(cases)
    conditions = with_models(memory_size_conditions(base, sizes or [0, 90, 900, 9000], shots, _system_one(agent)),
                             _models_for(agent, base, train_seeds, out))
    rows = run_conditions("memory-size", conditions, selected, list(range(1, seeds + 1)), out, workers, roots=roots)
    write_report("memory-size", rows, out, {"0": 51.8, "90": 60.7, "900": 66.7, "9000": 72.3})
    _show(out)


@experiment_app.command("generalization")
def generalization_cmd(model: Model = None, memory: Memory = None, out: Out = None, seeds: Seeds = 1,
                       train_seeds: TrainSeeds = 3, workers: Workers = 2, cases: Cases = None) -> None:
    """Table 5: memory from the other towns vs the test town itself, few-shot on/off, SFT on/off.

    The test town's own memory is accumulated by the Analytic Process on its long routes (never the evaluated
    short ones); the no-SFT models have the same architecture and vocabulary with random weights (one per
    training seed).
    """
    from leapad_service.cli.memory import open_bank
    from leapad_service.evaluation.accumulate import accumulate
    from leapad_service.evaluation.cases import expand_cases
    from leapad_service.evaluation.experiments import Condition, heuristic_settings, run_conditions
    from leapad_service.learning.train import TrainConfig, untrained_checkpoint

    base = _base(model, memory)
    out = out or Path("runs/experiments/generalization")
    out.mkdir(parents=True, exist_ok=True)
    test_url = f"sqlite:///{(out / 'test_town_bank.db').resolve()}"
    test_bank = open_bank(test_url)
    if test_bank.count() == 0:
        accumulate(expand_cases([str(scenarios_dir() / "towns" / TEST_TOWN / "long")]), test_bank, base,
                   out / "test_town_accumulation", run_id="generalization", workers=workers)
    test_bank.close()
    sft = _seed_models(base, train_seeds, out)
    untrained_paths = [out / "untrained_model" / f"seed{k}" for k in range(len(sft))]
    bank = open_bank(base.memory.url)
    for k, path in enumerate(untrained_paths):
        if not (path / "model.pt").exists():
            untrained_checkpoint(path, bank, TrainConfig(seed=k))
    bank.close()
    untrained = [str(p) for p in untrained_paths]
    conditions = []
    for mem_label, mem_url, exclude in (("other towns", base.memory.url, TEST_TOWN), ("test town", test_url, None)):
        for sft_label, models in (("SFT", sft), ("no SFT", untrained)):
            for shots in (3, 0):
                s = heuristic_settings(base, shots=shots, exclude_town=exclude)
                s = s.model_copy(update={"memory": s.memory.model_copy(update={"url": mem_url})})
                conditions.append(Condition(f"{mem_label}, {sft_label}, {shots} shots", "heuristic", s, models))
    selected, roots = _cases(cases)
    run_conditions("generalization", conditions, selected, list(range(1, seeds + 1)), out, workers, roots=roots)
    _show(out)


@experiment_app.command("speed")
def speed_cmd(model: Model = None, memory: Memory = None, out: Out = None, cases: Cases = None,
              episodes: Annotated[int, typer.Option(min=1, help="test-town episodes whose scenes are replayed")] = 3,
              llm: Annotated[bool, typer.Option(help="also time the llm backend (LEAPAD_ANALYTIC__LLM__*)")] = False
              ) -> None:
    """Decision latency (p50/p99, retrieval included) of the heuristic vs the analytic backends on the same
    scenes, recorded from closed-loop episodes and replayed to each decision maker in this process."""
    from leapad_service.decision.analytic.agent import AnalyticAgent
    from leapad_service.evaluation.experiments import ObservationRecorder, time_decisions
    from leapad_service.learning.heuristic import HeuristicAgent
    from leapad_service.sim.agent import Agent as SimAgent  # Agent here is the --agent option's type
    from leapad_service.sim.case import load_case
    from leapad_service.sim.episode import run_episode

    base = _base(model, memory)
    _require_model(base)
    out = out or Path("runs/experiments/speed")
    out.mkdir(parents=True, exist_ok=True)
    recorder = ObservationRecorder(AnalyticAgent(base))
    for case in _cases(cases)[0][:episodes]:
        run_episode(load_case(case, ego_id=base.ego_id), recorder, base, base.seed)
    agents: dict[str, SimAgent] = {"heuristic": HeuristicAgent(base), "analytic (rules)": AnalyticAgent(base)}
    if llm:
        agents["analytic (llm)"] = AnalyticAgent(base.model_copy(update={
            "analytic": base.analytic.model_copy(update={"backend": "llm"})}))
    timing = time_decisions(agents, recorder.observations)
    lines = ["# Experiment: speed", "", f"{len(recorder.observations)} scenes from {episodes} test-town episodes, "
             "replayed to each decision maker", "", "| decision maker | decisions | mean ms | p50 ms | p99 ms |",
             "|---|---:|---:|---:|---:|"]
    lines += [f"| {k} | {v['decisions']} | {v['mean_ms']:.3f} | {v['p50_ms']:.3f} | {v['p99_ms']:.3f} |"
              for k, v in timing.items()]
    ratio = timing["analytic (rules)"]["p50_ms"] / timing["heuristic"]["p50_ms"]
    lines += ["", f"p50 ratio analytic (rules) / heuristic: {ratio:.2f}"]
    if llm:
        lines.append(f"p50 ratio analytic (llm) / heuristic: "
                     f"{timing['analytic (llm)']['p50_ms'] / timing['heuristic']['p50_ms']:.1f}")
    (out / "table.md").write_text("\n".join(lines) + "\n")
    (out / "summary.json").write_text(json.dumps(timing, indent=2))
    _plot_speed(timing, out / "plot.png")
    typer.echo("\n".join(lines))


def _plot_speed(timing: dict, path: Path) -> None:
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
    import numpy as np

    from leapad_service.cli.memory import open_bank
    from leapad_service.evaluation.experiments import copy_sample_subset, plot_rounds

    out = out or Path("runs/experiments/reflection")
    selected_cases, roots = _cases(cases)
    chains = []
    for k in range(train_seeds):
        where = out / f"train{k}"
        where.mkdir(parents=True, exist_ok=True)
        bank = open_bank(f"sqlite:///{(where / 'bank.db').resolve()}")
        if bank.count() == 0:
            copy_sample_subset(open_bank(_base_memory(memory)), bank, bank_size)
        chains.append(_reflection_chain(k, where, bank, selected_cases, roots, workers, rounds, threshold, shots,
                                        epochs))
        bank.close()
    means = [[c["means"][i] for c in chains if c["means"]] for i in range(rounds + 1)]
    agg = [(float(np.mean(m)), float(np.std(m))) if m else (float("nan"), 0.0) for m in means]
    lines = ["# Experiment: reflection", "", f"bank of {bank_size} samples, {shots} shots; one chain per training "
             f"seed ({train_seeds}), each on its own copy of the bank", "",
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
    typer.echo("\n".join(lines))


def _reflection_chain(k, out, bank, all_cases, roots, workers, rounds, threshold, shots, epochs) -> dict:
    """One chain of the reflection experiment with training seed ``k`` on ``bank`` (written into ``out``)."""
    from leapad_service.config import with_overrides
    from leapad_service.evaluation.accumulate import town_of
    from leapad_service.evaluation.evaluate import evaluate
    from leapad_service.jobs.queue import EmbeddedWorker, enqueue
    from leapad_service.jobs.store import JobStore
    from leapad_service.learning.train import TrainConfig, train

    settings = with_overrides(get_settings(), memory=bank.cfg.url, shots=shots)
    settings = settings.model_copy(update={"reflection": settings.reflection.model_copy(
        update={"queue_path": str(out / "queue.db")})})

    def model_for(round_no: int) -> Path:
        path = out / f"model_round{round_no}"
        if not (path / "model.pt").exists():
            # round 0 distils from the bank; each later round fine-tunes the previous model on the grown bank
            prev = str(model_for(round_no - 1)) if round_no else None
            train(bank, path, TrainConfig(epochs=epochs if prev is None else max(epochs // 3, 1), seed=k,
                                          init_from=prev))
        return path

    def drive(selected: list[str], round_no: int, reflect: bool, tag: str = "") -> dict[str, float]:
        s = with_overrides(settings, model=str(model_for(round_no)))
        events = []
        store, _ = evaluate(selected, "heuristic", out / f"round{round_no}{tag}", s, workers=workers,
                            resume=True, on_output=lambda o: events.extend(o.events), roots=roots)
        if reflect:  # after the drive: agents built late must not retrieve corrections made meanwhile
            for ev in events:
                ev.run_id, ev.town = f"reflection-train{k}-round{round_no}", town_of(ev.case)
            with EmbeddedWorker(s) as consumer:
                enqueue(sorted(events, key=lambda e: e.sort_key), s, bank)
                consumer.drain(JobStore(bank))
        return {r.case: r.ds for r in store.ordered()}

    first = drive(all_cases, 0, reflect=False)
    selected = [c for c in all_cases if first.get(c, 100.0) < threshold]
    note = f"DS < {threshold:g} before reflection"
    if not selected:
        selected = [c for c in all_cases if first.get(c, 100.0) < 100.0]
        note = f"none below {threshold:g}: every route with an infraction"
    per_route = {c: [first[c]] for c in selected}
    if selected:
        # the selected routes again, same model and seed: their accidents are the first to reflect on
        drive(selected, 0, reflect=True, tag="-reflect")
    for r in range(1, rounds + 1 if selected else 1):
        scores = drive(selected, r, reflect=True)
        for c in selected:
            per_route[c].append(scores[c])
    means = [round(sum(v[i] for v in per_route.values()) / len(per_route), 2) for i in range(rounds + 1)] \
        if per_route else []
    return {"routes": {Path(c).stem: v for c, v in per_route.items()}, "means": means, "note": note,
            "reflected": bank.stats()["by_source"].get("reflection", 0)}


def _base_memory(memory: str | None) -> str:
    return memory or get_settings().memory.url


def _given_cases(cases: list[str]):
    """The cases a command was given, or a usage error saying why they select nothing."""
    from leapad_service.evaluation.cases import CaseSelectionError, select_cases

    try:
        return select_cases(cases)
    except CaseSelectionError as exc:
        raise typer.BadParameter(str(exc)) from exc


@contextmanager
def _one_line_errors():
    """A project error (an agent that cannot be built, a damaged bank) as one line and exit code 2."""
    from leapad_service.errors import LeapadError

    try:
        yield
    except LeapadError as exc:
        typer.echo(f"error: {exc}", err=True)
        raise typer.Exit(code=2) from exc


def _show_table(out: Path) -> None:
    typer.echo((out / "table.md").read_text())
    typer.echo(f"table {out / 'table.md'}, data {out / 'summary.json'}")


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

    selected = _given_cases(cases)
    out = out or Path("runs/experiments/loop")
    inputs = LoopInputs(cases=selected.cases, agent=_system_one(agent), settings=_base(model, memory), out=out,
                        seeds=list(range(1, seeds + 1)), workers=workers, roots=selected.roots)
    with _one_line_errors():
        closed_loop(inputs, progress=lambda line: typer.echo(line, err=True))
    _show_table(out)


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
    selected = _given_cases(cases)
    out = out or Path("runs/experiments/gate")
    with _one_line_errors():
        sweep(selected.cases, _system_one(agent), _base(model, memory), out, values, list(range(1, seeds + 1)),
              workers, selected.roots)
    _show_table(out)
