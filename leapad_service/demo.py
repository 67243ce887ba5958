"""The main job (`leapad demo`): the whole LeapAD pipeline at small scale, embedded, on the bundled benchmark.

1. the Analytic Process drives the training towns' short routes and fills a memory bank;
2. the Heuristic Process is distilled from it;
3. the SUMO expert, always-ac, the Analytic and the Heuristic Process are scored on the test town;
4. every accident of the heuristic is reflected on (a queue job each) and the heuristic is fine-tuned again;
5. the heuristic is scored again, and the table says where everything is.
"""

from __future__ import annotations

from pathlib import Path

from leapad_service.config import Settings
from leapad_service.evaluation.cases import expand_cases
from leapad_service.evaluation.evaluate import evaluate
from leapad_service.jobs.queue import EmbeddedWorker, enqueue
from leapad_service.jobs.store import JobStore
from leapad_service.learning.accumulate import accumulate, town_of
from leapad_service.learning.train import TrainConfig, train
from leapad_service.memory.bank import MemoryBank
from leapad_service.schemas import RunSummary

SCENARIOS = Path(__file__).resolve().parent.parent / "sumo_scenarios"
TEST_TOWN = "grid_signals"


def training_cases() -> list[str]:
    """Short routes of every town whose town.json says it is for training."""
    import json

    dirs = [p.parent / "short" for p in sorted((SCENARIOS / "towns").glob("*/town.json"))
            if json.loads(p.read_text()).get("role") == "train"]
    return expand_cases([str(d) for d in dirs if d.is_dir()])


def _row(label: str, s: RunSummary, where: Path) -> str:
    return (f"| {label} | {s.ds_mean:.1f} ± {s.ds_std:.1f} | {s.rc_mean:.1f} ± {s.rc_std:.1f} | "
            f"{s.is_mean:.1f} ± {s.is_std:.1f} | {s.failed} | {where} |")


def run_demo(out: Path, settings: Settings, workers: int, echo=print) -> list[str]:
    """Run the pipeline into ``out``; returns the Markdown table (also written to ``out/summary.md``)."""
    out.mkdir(parents=True, exist_ok=True)
    url = f"sqlite:///{(out / 'memory' / 'bank.db').resolve()}"
    data = settings.model_dump()
    data["memory"]["url"] = url
    data["reflection"]["queue_path"] = str((out / "memory" / "queue.db").resolve())
    settings = Settings(**data)
    bank = MemoryBank(settings.memory)
    test_cases = expand_cases([str(SCENARIOS / "towns" / TEST_TOWN / "short")])

    echo("1/5 the Analytic Process drives the training towns and fills the memory bank")
    summary, added = accumulate(training_cases(), bank, settings, out / "accumulate", run_id="demo",
                                workers=workers, resume=True)
    echo(f"    {bank.count()} samples ({added} new), analytic DS on the training towns {summary.ds_mean:.1f}")

    echo("2/5 distilling the Heuristic Process from the bank")
    model = out / "heuristic"
    if not (model / "model.pt").exists():
        metrics = train(bank, model, TrainConfig())
        echo(f"    {metrics['parameters']} parameters, {metrics['seconds']} s, validation accuracy "
             f"{metrics['val_accuracy']}")

    rows = ["| agent | DS | RC | IS | failed | results |", "|---|---:|---:|---:|---:|---|"]
    echo("3/5 scoring every agent on the test town's short routes")
    for agent in ("sumo", "always-ac", "analytic"):
        _, s = evaluate(test_cases, agent, out / agent, settings, workers=workers, resume=True)
        rows.append(_row(agent, s, out / agent / "results.md"))

    echo("4/5 the heuristic drives; each of its accidents becomes a reflection job")
    data["heuristic"]["model"] = str(model)
    h_settings = Settings(**data)

    def on_output(o) -> None:
        for ev in o.events:
            ev.run_id, ev.town = "demo-heuristic", town_of(ev.case)
        enqueue(o.events, h_settings, bank)

    with EmbeddedWorker(h_settings) as consumer:
        _, before = evaluate(test_cases, "heuristic", out / "heuristic-before", h_settings, workers=workers,
                             resume=True, on_output=on_output)
        counts = consumer.drain(JobStore(bank))
    rows.append(_row("heuristic", before, out / "heuristic-before" / "results.md"))
    reflected = bank.stats()["by_source"].get("reflection", 0)
    echo(f"    reflection jobs {counts}; {reflected} corrected samples in the bank")

    echo("5/5 fine-tuning on the grown bank and scoring the heuristic again")
    model_after = out / "heuristic-reflected"
    if not (model_after / "model.pt").exists():
        # fine-tune the distilled model on the grown bank rather than start over
        train(bank, model_after, TrainConfig(init_from=str(model), epochs=4))
    data["heuristic"]["model"] = str(model_after)
    _, after = evaluate(test_cases, "heuristic", out / "heuristic-after", Settings(**data), workers=workers,
                        resume=True)
    rows.append(_row("heuristic after reflection", after, out / "heuristic-after" / "results.md"))
    rows += ["", f"memory bank: {url} ({bank.count()} samples, {reflected} from reflection); "
                 f"models: {model}, {model_after}"]
    bank.close()
    (out / "summary.md").write_text("\n".join(rows) + "\n")
    return rows
