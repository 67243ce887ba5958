"""``leapad experiment adapt | table5 | inputs``: experiments where System I's experience can matter."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from leapad_service.cli.experiments import (
    TEST_TOWN,
    Agent,
    Cases,
    Memory,
    Model,
    Out,
    Seeds,
    Workers,
    _base,
    _cases,
    _show,
    _system_one,
)
from leapad_service.resources import scenarios_dir

if TYPE_CHECKING:  # the CLI imports these lazily, so --help stays fast
    from leapad_service.config import Settings
    from leapad_service.memory.bank import MemoryBank, SampleFilter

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


def _places(cases: list[str] | None, memory_cases: list[str] | None, town: str | None
            ) -> tuple[list[str], dict[str, str], list[str], str | None]:
    """The evaluated cases (with their roots), the memory cases and the town to keep out of the training-town
    memory; :class:`typer.BadParameter` where a case would be both evaluated and driven for memory."""
    from leapad_service.evaluation.accumulate import town_of
    from leapad_service.evaluation.cases import expand_cases

    defaults = not cases and not memory_cases
    selected, roots = _cases(cases)
    memory = expand_cases(memory_cases or [str(scenarios_dir() / "towns" / TEST_TOWN / "long")])
    both = sorted({str(Path(c).resolve()) for c in selected} & {str(Path(c).resolve()) for c in memory})
    if both:
        raise typer.BadParameter(f"{len(both)} case(s) are both evaluated and driven for memory, e.g. {both[0]}: "
                                 "the evaluated routes must be new to System I", param_hint="--memory-cases")
    if town is None:
        towns = {town_of(c) for c in selected}
        town = TEST_TOWN if defaults else (towns.pop() if len(towns) == 1 else None)
    return selected, roots, memory, town


def _town_bank(base, memory_cases: list[str], town: str | None, out: Path, workers: int):
    """The Analytic Process's memory of ``memory_cases`` (gathered once, reused)."""
    from leapad_service.cli.memory import open_bank
    from leapad_service.evaluation.accumulate import accumulate
    from leapad_service.evaluation.adapt import bank_url

    url = bank_url(out / "town_bank.db")
    bank = open_bank(url)
    if bank.count() == 0:
        accumulate(memory_cases, bank, base, out / "town_accumulation", run_id=f"adapt-{town or 'place'}",
                   workers=workers)
    return bank


def _merged(path: Path, parts: list[tuple[MemoryBank, SampleFilter]]) -> MemoryBank:
    """A bank at ``path`` holding ``parts`` ((bank, filter) pairs), made once."""
    from leapad_service.cli.memory import open_bank
    from leapad_service.evaluation.adapt import bank_url, copy_samples

    bank = open_bank(bank_url(path))
    if bank.count() == 0:
        for source, filt in parts:
            copy_samples(source, bank, filt)
    return bank


@dataclass
class _Place:
    """What both experiments on an unseen place start from."""

    agent: str  #: System I's agent name
    cases: list[str]  #: the evaluated cases
    roots: dict[str, str]  #: their scenario roots
    memory_cases: list[str]  #: the place's other cases
    town: str | None  #: the town the training-town memory must not hold
    base: Settings
    out: Path
    train_bank: MemoryBank  #: the training towns' memory
    town_bank: MemoryBank  #: the Analytic Process's memory of the place
    merged: MemoryBank  #: the training towns' memory without the place, plus the place's


def _unseen_place(name: str, merged_file: str, agent: str, model, memory, out: Path | None, cases, memory_cases,
                  town: str | None, workers: int) -> _Place:
    """Resolve the cases, open the banks and gather (once) the Analytic Process's memory of the place."""
    from leapad_service.cli.memory import open_bank
    from leapad_service.memory.bank import SampleFilter

    agent = _system_one(agent)
    selected, roots, memory_routes, town = _places(cases, memory_cases, town)
    base = _base(model, memory)
    out = out or Path(f"runs/experiments/{name}-{agent}")
    out.mkdir(parents=True, exist_ok=True)
    train_bank = open_bank(base.memory.url)
    town_bank = _town_bank(base, memory_routes, town, out, workers)
    merged = _merged(out / merged_file, [(train_bank, SampleFilter(exclude_town=town)), (town_bank, SampleFilter())])
    return _Place(agent, selected, roots, memory_routes, town, base, out, train_bank, town_bank, merged)


def _reflect_on(bank, agent: str, settings, cases: list[str], out: Path, workers: int) -> None:
    """System I drives ``cases`` retrieving from ``bank``; every accident is reflected on into ``bank``."""
    from leapad_service.evaluation.accumulate import town_of
    from leapad_service.evaluation.evaluate import evaluate
    from leapad_service.jobs.queue import EmbeddedWorker, enqueue
    from leapad_service.jobs.store import JobStore

    s = settings.model_copy(update={"reflection": settings.reflection.model_copy(
        update={"queue_path": str(out / "queue.db")})})

    def on_output(o) -> None:
        for ev in o.events:
            ev.run_id, ev.town = "adapt-reflection", town_of(ev.case)
        enqueue(o.events, s, bank)

    with EmbeddedWorker(s) as consumer:
        evaluate(cases, agent, out / "reflection_drive", s, workers=workers, resume=True, on_output=on_output)
        consumer.drain(JobStore(bank))


def adapt_cmd(model: Model = None, memory: Memory = None, out: Out = None, seeds: Seeds = 2, workers: Workers = 2,
              cases: Cases = None, agent: Agent = "heuristic", town: Town = None, shots: Shots = 3,
              memory_cases: MemoryCases = None, reference: Reference = False, reflection: Reflection = True
              ) -> list[dict]:
    """Continual learning without retraining on an unseen town: (a) training-town memory, (b) + the Analytic
    Process's memory of the town's other routes, (c) + reflection corrections there; the model never changes.
    Any place works: ``--cases`` are evaluated, ``--memory-cases`` are its other routes."""
    from leapad_service.evaluation.adapt import adapt_conditions, with_memory
    from leapad_service.evaluation.experiments import Condition, run_conditions
    from leapad_service.memory.bank import SampleFilter

    place = _unseen_place("adapt", "bank_b.db", agent, model, memory, out, cases, memory_cases, town, workers)
    agent, selected, roots, town, base, out = place.agent, place.cases, place.roots, place.town, place.base, place.out
    train_bank, bank_b, memory_routes = place.train_bank, place.merged, place.memory_cases
    bank_c = _merged(out / "bank_c.db", [(bank_b, SampleFilter())]) if reflection else None
    if bank_c is not None and not (out / "reflection_drive" / "results.json").exists():
        _reflect_on(bank_c, agent, with_memory(base, bank_c.cfg.url, shots=shots), memory_routes, out, workers)
    stats = {"a": train_bank.count(SampleFilter(exclude_town=town)), "b": bank_b.count(),
             "c": bank_c.count() if bank_c else None,
             "reflection": bank_c.stats()["by_source"].get("reflection", 0) if bank_c else None,
             "excluded_town": town, "memory_cases": len(memory_routes), "evaluated_cases": len(selected)}
    conditions = adapt_conditions(base, agent, town, bank_b.cfg.url, bank_c.cfg.url if bank_c else None, shots)
    if reference:
        conditions.append(Condition("Analytic Process (reference)", "analytic", base))
    rows = run_conditions("adapt", conditions, selected, list(range(1, seeds + 1)), out, workers, roots=roots)
    (out / "banks.json").write_text(json.dumps(stats, indent=2) + "\n")
    _show(out)
    typer.echo(f"memories: (a) {stats['a']}, (b) {stats['b']}"
               + (f", (c) {stats['c']} ({stats['reflection']} reflection corrections)" if bank_c else ""))
    return rows


def table5_cmd(model: Model = None, memory: Memory = None, out: Out = None, seeds: Seeds = 2, workers: Workers = 2,
               cases: Cases = None, agent: Agent = "heuristic", town: Town = None, shots: Shots = 3,
               memory_cases: MemoryCases = None,
               test_town_model: Annotated[str | None, typer.Option(help="a System I fine-tuned on the test town's "
                                                                         "memory (heuristic: trained if missing)")] = None,
               both_model: Annotated[str | None, typer.Option(help="one fine-tuned on both (heuristic: trained "
                                                                    "if missing)")] = None) -> None:
    """Table 5 in full: fine-tuning source (training towns, test town, both) x memory source (same three)
    x few-shot on/off, on the test town's short routes."""
    from leapad_service.evaluation.adapt import table5_conditions
    from leapad_service.evaluation.experiments import run_conditions
    from leapad_service.learning.train import TrainConfig, train

    place = _unseen_place("table5", "bank_both.db", agent, model, memory, out, cases, memory_cases, town, workers)
    agent, selected, roots, town, base, out = place.agent, place.cases, place.roots, place.town, place.base, place.out
    town_bank, both = place.town_bank, place.merged
    models = {"training towns": base.heuristic.model}
    for label, given, bank in (("test town", test_town_model, town_bank), ("both", both_model, both)):
        if given:
            models[label] = given
        elif agent == "heuristic":
            path = out / f"model_{label.replace(' ', '_')}"
            if not (path / "model.pt").exists():
                train(bank, path, TrainConfig(seed=0))
            models[label] = str(path)
    banks = {"training towns": base.memory.url, "test town": town_bank.cfg.url, "both": both.cfg.url}
    run_conditions("table5", table5_conditions(base, agent, town, models, banks, shots), selected,
                   list(range(1, seeds + 1)), out, workers, roots=roots)
    _show(out)


def inputs_cmd(memory: Memory = None, out: Out = None, seeds: Seeds = 2, workers: Workers = 2, cases: Cases = None,
               inputs: Annotated[list[str] | None, typer.Option("--input", help="inputs to compare")] = None,
               epochs: Annotated[int, typer.Option(min=1)] = 12,
               retrieval_key: Annotated[str, typer.Option(help="retrieve by: auto | caption | scene")] = "auto",
               closed_loop: Annotated[bool, typer.Option(help="also drive the test town at 0 and 3 shots")] = True
               ) -> None:
    """Which input makes memories matter: the attention model trained on the caption alone, the scene text
    alone, or the full structured scene; held-out decision accuracy at 0..3 shots (by whole cases) and DS."""
    from leapad_service.cli.memory import open_bank
    from leapad_service.config import get_settings, with_overrides
    from leapad_service.evaluation.experiments import Condition, heuristic_settings, run_conditions
    from leapad_service.learning.train import TrainConfig, train

    inputs = inputs or ["caption", "text", "full"]
    base = with_overrides(get_settings(), memory=memory)
    out = out or Path("runs/experiments/inputs")
    out.mkdir(parents=True, exist_ok=True)
    bank = open_bank(base.memory.url)
    offline, conditions = {}, []
    for mode in inputs:
        accs = []
        for seed in range(1, seeds + 1):
            path = out / f"model_{mode}_seed{seed}"
            meta_path = path / "checkpoint.json"
            if meta_path.exists():
                metrics = json.loads(meta_path.read_text())["metrics"]
            else:
                metrics = train(bank, path, TrainConfig(seed=seed, epochs=epochs, input=mode, val_fraction=0.3,
                                                          retrieval_key=retrieval_key))
            accs.append(metrics["val_accuracy"])
        offline[mode] = {k: round(sum(a[k] for a in accs) / len(accs), 4) for k in accs[0]}
        model = str(out / f"model_{mode}_seed1")
        conditions += [Condition(f"{mode}, {k} shots", "heuristic", heuristic_settings(base, model=model, shots=k,
                                                                                     retrieval_key=retrieval_key))
                       for k in (0, 3)]
    lines = ["", "Held-out decision accuracy (30% of cases held back, mean over seeds):", "",
             "| input | " + " | ".join(offline[inputs[0]]) + " |", "|---|" + "---:|" * len(offline[inputs[0]])]
    lines += [f"| {m} | " + " | ".join(f"{v:.3f}" for v in offline[m].values()) + " |" for m in inputs]
    if closed_loop:
        selected, roots = _cases(cases)
        run_conditions("inputs", conditions, selected, list(range(1, seeds + 1)), out, workers, roots=roots)
    else:
        (out / "table.md").write_text("# Experiment: inputs\n")
        _plot_offline(offline, out / "plot.png")
    with (out / "table.md").open("a") as f:
        f.write("\n".join(lines) + "\n")
    summary = json.loads((out / "summary.json").read_text()) if closed_loop else {"experiment": "inputs"}
    summary["offline_val_accuracy"] = offline
    (out / "summary.json").write_text(json.dumps(summary, indent=2))
    _show(out)


def _plot_offline(offline: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 3.4), dpi=120)
    for mode, accs in offline.items():
        ax.plot(range(len(accs)), list(accs.values()), marker="o", label=mode)
    ax.set_xlabel("shots")
    ax.set_ylabel("held-out decision accuracy")
    ax.legend()
    ax.set_title("which input makes memories matter")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
