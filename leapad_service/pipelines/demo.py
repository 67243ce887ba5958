"""The main job (`leapad demo`): the whole LeapAD pipeline at small scale, embedded, on the bundled benchmark.

1. the Analytic Process drives the training towns' short routes and fills a memory bank, while the SUMO
   expert, always-ac and the Analytic Process are scored on the test town (one pool of workers for all);
2. the Heuristic Process is distilled from the bank, once per training seed (in parallel);
3. each seed's heuristic is scored alone (no gate) on the test town;
4. its failures on the *reflection routes* (every other test route: infractions, blocked endings, timeouts) are
   reflected on, a queue job each, and the corrections go into the bank;
5. the same models, not retrained, are scored again with the grown memory on the routes whose failures were
   corrected (in-sample) and on the other test routes, which no reflection touched (held-out);
6. each seed's heuristic is scored behind the gate to System II on the test town (the share of decisions the
   Analytic Process took over is reported); the table, the lift and a PNG say what came of it.

Stages whose inputs cannot change between runs (the accumulated bank, the reference agents' results) are
taken from a content-addressed cache (``stage_cache``) when it holds them; everything learned is recomputed.
"""

from __future__ import annotations

import json
import shutil
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from leapad_service.config import MemorySettings, Settings
from leapad_service.evaluation.accumulate import Accumulator
from leapad_service.evaluation.cases import expand_cases
from leapad_service.evaluation.evaluate import EvalJob, evaluate_many
from leapad_service.evaluation.results import ResultsStore
from leapad_service.evaluation.runner import TaskOutput
from leapad_service.learning.train import TrainConfig
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.pipelines.benchmark import TEST_TOWN, routes_folder, split_test_routes, training_cases
from leapad_service.pipelines.demo_report import REFERENCE_AGENTS, DemoOutcome, write_summary
from leapad_service.pipelines.parallel_training import train_in_workers
from leapad_service.pipelines.reflection_jobs import reflect_after_drive, tag_events
from leapad_service.pipelines.stage_cache import StageCache, copy_sqlite, stage_key
from leapad_service.schemas import RunSummary, SampleSource
from leapad_service.sim.case import load_case
from leapad_service.sim.history import ReflectionEvent


@dataclass
class DemoInputs:
    """What the main job runs with."""

    out: Path  #: where everything is written
    settings: Settings
    workers: int = 2  #: parallel processes (SUMO workers, training seeds)
    seeds: int = 3  #: training seeds of the Heuristic Process
    cache_dir: Path | None = None  #: the stage cache (None: drive everything)
    progress_bars: bool = False  #: the drives' progress bars on stderr


def _fresh(*paths: Path) -> None:
    for p in paths:
        if p.is_dir():
            shutil.rmtree(p)
        elif p.exists():
            p.unlink()


def _sqlite_files(path: Path, *suffixes: str) -> list[Path]:
    return [path.with_name(path.name + x) for x in suffixes]


class Demo:
    """One run of the main job into ``inputs.out`` (see the module docstring)."""

    def __init__(self, inputs: DemoInputs, progress: Callable[[str], None]) -> None:
        self.out, self.workers, self.echo, self.bars = inputs.out, inputs.workers, progress, inputs.progress_bars
        self.seeds = list(range(inputs.seeds))
        self.cache = StageCache(inputs.cache_dir)
        self.out.mkdir(parents=True, exist_ok=True)
        self.accumulated = (self.out / "memory" / "accumulated.db").resolve()
        self.bank_path = (self.out / "memory" / "bank.db").resolve()
        data = inputs.settings.model_dump()
        data["memory"]["url"] = f"sqlite:///{self.accumulated}"
        data["reflection"]["queue_path"] = str((self.out / "memory" / "queue.db").resolve())
        self.settings = Settings(**data)
        data["memory"]["url"] = f"sqlite:///{self.bank_path}"
        self.data: dict[str, Any] = data  #: the settings with the working bank
        self.timings: dict[str, float] = {}

    def heuristic_settings(self, model: Path, gate: bool = False) -> Settings:
        """The working bank and ``model`` for the heuristic, behind the gate to System II or alone."""
        data = {**self.data, "heuristic": {**self.data["heuristic"], "model": str(model)},
                "gate": {**self.data["gate"], "enabled": gate}}
        return Settings(**data)

    def _timed(self, name: str, t0: float) -> None:
        self.timings[name] = round(time.perf_counter() - t0, 1)

    def drive(self, train_cases: list[str], test_cases: list[str],
              ids: dict[str, tuple[str, str]]) -> dict[str, RunSummary]:
        """Stage 1: accumulation on the training towns and the reference agents on the test town, one pool."""
        t0 = time.perf_counter()
        s = self.settings
        bank_key = stage_key("bank", [ids[c] for c in train_cases], s, seed=s.seed, agent="analytic")
        jobs: list[EvalJob] = []
        pending: list[tuple[str, str, dict[str, Path]]] = []  # (stage, key, sources) to cache once scored
        _fresh(*_sqlite_files(self.accumulated, "-wal", "-shm", ".faiss", ".faiss.json"))
        if not self.cache.restore("bank", bank_key, {"accumulated.db": self.accumulated,
                                                    "accumulate": self.out / "accumulate"}):
            bank = MemoryBank(s.memory)
            jobs.append(EvalJob(train_cases, "analytic", self.out / "accumulate", s, resume=True,
                                on_output=Accumulator(bank, "demo")))
            pending.append(("bank", bank_key, {"accumulated.db": self.accumulated,
                                               "accumulate": self.out / "accumulate"}))
        for agent in REFERENCE_AGENTS:
            key = stage_key(agent, [ids[c] for c in test_cases], s, seed=s.seed, agent=agent)
            if not self.cache.restore(agent, key, {"results": self.out / agent}):
                jobs.append(EvalJob(test_cases, agent, self.out / agent, s, resume=True))
                pending.append((agent, key, {"results": self.out / agent}))
        cached = 1 + len(REFERENCE_AGENTS) - len(jobs)
        self.echo(f"    {sum(len(j.cases) for j in jobs)} episodes to drive ({cached} of 4 stages from the cache)")
        done = evaluate_many(jobs, workers=self.workers, progress=self.bars, desc="drive")
        for job, (stage, key, sources), (_store, summary) in zip(jobs, pending, done):
            if isinstance(job.on_output, Accumulator):  # the bank stage's job: its bank is done with
                job.on_output.bank.close()
            if summary.failed == 0:
                self.cache.store(stage, key, sources, {"cases": len(job.cases), "summary": summary.model_dump()})
        summaries: dict[str, RunSummary] = {}
        for name in ("accumulate", *REFERENCE_AGENTS):
            doc = json.loads((self.out / name / "results.json").read_text())
            summaries[name] = RunSummary.model_validate(doc["summary"])
        self._timed("drive", t0)
        return summaries

    def train(self, label: str, jobs: dict[int, tuple[Path, TrainConfig]]) -> dict[int, dict[str, Any]]:
        """Stage 2: one checkpoint per training seed, trained in parallel from the working bank."""
        t0 = time.perf_counter()
        for path, _ in jobs.values():
            _fresh(path)
        metrics = train_in_workers(MemorySettings(**self.data["memory"]), jobs, self.workers)
        self._timed(label, t0)
        return metrics

    def drive_heuristic(self, label: str, models: dict[int, Path], cases: list[str], name: str,
                        events: dict[int, list[ReflectionEvent]] | None = None,
                        gate: bool = False) -> dict[int, ResultsStore]:
        """Stages 3, 5 and 6: each seed's heuristic over ``cases``, keeping its failure events if asked."""
        t0 = time.perf_counter()
        jobs = []
        for seed, model in models.items():
            _fresh(self.out / f"{name}-seed{seed}")

            def collect(o: TaskOutput, seed: int = seed) -> None:
                if events is not None:
                    events[seed].extend(o.events)

            jobs.append(EvalJob(cases, "heuristic", self.out / f"{name}-seed{seed}",
                                self.heuristic_settings(model, gate), on_output=collect))
        done = evaluate_many(jobs, workers=self.workers, progress=self.bars, desc=label)
        self._timed(label, t0)
        return {seed: store for seed, (store, _) in zip(models, done)}

    def reflect(self, events: dict[int, list[ReflectionEvent]], routes: list[str]) -> tuple[dict[str, int], set[str]]:
        """Stage 4: a job per failure on ``routes`` (in a fixed order), all run; returns the job counts and the
        case hashes that received corrections."""
        t0 = time.perf_counter()
        selected = set(routes)
        todo = []
        for seed in sorted(events):
            mine = [ev for ev in sorted(events[seed], key=lambda e: e.sort_key) if ev.case in selected]
            todo += tag_events(mine, f"demo-heuristic-seed{seed}")
        _fresh(Path(self.data["reflection"]["queue_path"]))
        settings = Settings(**self.data)
        bank = MemoryBank(settings.memory)
        counts = reflect_after_drive(todo, settings, bank)
        corrected = {smp.case_hash for smp in bank.iter_samples(SampleFilter(source=SampleSource.REFLECTION))}
        bank.close()
        self._timed("reflect", t0)
        return counts, corrected

    def _working_bank_counts(self) -> tuple[int, int]:
        bank = MemoryBank(Settings(**self.data).memory)
        try:
            return bank.count(SampleFilter(source=SampleSource.REFLECTION)), bank.count()
        finally:
            bank.close()

    def run(self) -> list[str]:
        """Run every stage; returns the summary's lines (also written to ``out/summary.md``)."""
        t_all = time.perf_counter()
        echo, out, seeds = self.echo, self.out, self.seeds
        train_cases = training_cases()
        test_cases = expand_cases([routes_folder(TEST_TOWN, "short")])
        ids = {}
        for case in train_cases + test_cases:
            spec = load_case(case, ego_id=self.settings.ego_id)
            ids[case] = (spec.case_id, spec.case_hash)
        reflect_routes, held_out = split_test_routes(test_cases, ids)

        echo("1/6 the Analytic Process drives the training towns into the memory bank; sumo, always-ac and the "
             "Analytic Process are scored on the test town")
        base = self.drive(train_cases, test_cases, ids)
        _fresh(*_sqlite_files(self.bank_path, "", "-wal", "-shm", ".faiss", ".faiss.json"))
        copy_sqlite(self.accumulated, self.bank_path)  # the working bank: reflection adds to this copy only
        _, samples = self._working_bank_counts()
        echo(f"    {samples} samples, analytic DS on the training towns {base['accumulate'].ds_mean:.1f}")

        echo(f"2/6 distilling the Heuristic Process from the bank, one model per training seed ({len(seeds)})")
        models = {s: out / "heuristic" / f"seed{s}" for s in seeds}
        metrics = self.train("train", {s: (models[s], TrainConfig(seed=s)) for s in seeds})
        acc = [metrics[s]["val_accuracy"]["3_shots"] for s in seeds]
        echo(f"    {metrics[seeds[0]]['parameters']} parameters; validation accuracy (3 shots) per seed: "
             + ", ".join(f"{a:.3f}" for a in acc))

        echo("3/6 scoring each seed's Heuristic Process alone (no gate) on the test town")
        events: dict[int, list[ReflectionEvent]] = {s: [] for s in seeds}
        before = self.drive_heuristic("heuristic", models, test_cases, "heuristic-before", events)

        echo(f"4/6 reflecting on the heuristic's failures on the {len(reflect_routes)} reflection routes "
             "(a queue job each)")
        counts, corrected_hashes = self.reflect(events, reflect_routes)
        corrected = [c for c in reflect_routes if ids[c][1] in corrected_hashes]
        reflected, total = self._working_bank_counts()
        echo(f"    reflection jobs {counts}; {reflected} corrected samples on {len(corrected)} routes")

        echo(f"5/6 scoring the same models, not retrained, with the grown memory on the {len(corrected)} corrected "
             f"routes (in-sample) and the {len(held_out)} routes no reflection touched (held-out)")
        after = self.drive_heuristic("heuristic after reflection", models, corrected + held_out, "heuristic-after")

        echo("6/6 scoring each seed's Heuristic Process behind the gate to System II on the test town")
        gated = self.drive_heuristic("heuristic with the gate", models, test_cases, "heuristic-gated", gate=True)

        lines = write_summary(DemoOutcome(
            seeds=seeds, sumo_seed=self.settings.seed, reference=base, before=before, after=after, gated=gated,
            corrected=corrected, held_out=held_out, reflect_routes=reflect_routes, val_accuracy=acc,
            reflected=reflected, samples=total, jobs=counts), out)
        self.timings["total"] = round(time.perf_counter() - t_all, 1)
        (out / "timings.json").write_text(json.dumps(self.timings, indent=2) + "\n")
        echo("    stage wall times [s]: " + ", ".join(f"{k} {v}" for k, v in self.timings.items()))
        return lines


def run_demo(inputs: DemoInputs, progress: Callable[[str], None] = lambda _: None) -> list[str]:
    """Run the main job into ``inputs.out``, each stage announced to ``progress``; returns the Markdown summary
    (also written to ``out/summary.md``, with ``out/summary.png``)."""
    return Demo(inputs, progress).run()
