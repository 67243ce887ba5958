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
taken from a content-addressed cache (``demo_cache``) when it holds them; everything learned is recomputed.
"""

from __future__ import annotations

import json
import shutil
import time
from multiprocessing import get_context
from pathlib import Path

from leapad_service.cli.demo_cache import StageCache, copy_sqlite, stage_key
from leapad_service.cli.demo_report import Row, lift, lift_table, plot, route_row, seed_row, table
from leapad_service.config import MemorySettings, Settings
from leapad_service.errors import ModelError
from leapad_service.evaluation.accumulate import Accumulator, town_of
from leapad_service.evaluation.cases import expand_cases
from leapad_service.evaluation.evaluate import EvalJob, evaluate_many
from leapad_service.evaluation.results import ResultsStore
from leapad_service.evaluation.summary import summarize
from leapad_service.evaluation.worker_pool import run_supervised
from leapad_service.jobs.queue import EmbeddedWorker, enqueue
from leapad_service.jobs.store import JobStore
from leapad_service.learning.train import TrainConfig
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.resources import scenarios_dir
from leapad_service.schemas import RunSummary, SampleSource
from leapad_service.sim.case import load_case
from leapad_service.sim.history import ReflectionEvent

TEST_TOWN = "grid_signals"
REFERENCE_AGENTS = ("sumo", "always-ac", "analytic")


def training_cases() -> list[str]:
    """Short routes of every town whose town.json says it is for training."""
    dirs = [p.parent / "short" for p in sorted((scenarios_dir() / "towns").glob("*/town.json"))
            if json.loads(p.read_text()).get("role") == "train"]
    return expand_cases([str(d) for d in dirs if d.is_dir()])


def split_test_routes(cases: list[str], ids: dict[str, tuple[str, str]]) -> tuple[list[str], list[str]]:
    """(reflection routes, held-out routes): alternating in case-id order, so both halves span the town."""
    ordered = sorted(cases, key=lambda c: ids[c])
    return ordered[0::2], ordered[1::2]


def train_seed(job: tuple[int, dict, str, dict]) -> tuple[int, dict]:
    """Train one checkpoint in this (worker) process: ``(seed, memory settings, out, config)`` -> its metrics."""
    from leapad_service.learning.train import train

    seed, memory, out, cfg = job
    bank = MemoryBank(MemorySettings(**memory))
    try:
        return seed, train(bank, Path(out), TrainConfig(**cfg))
    finally:
        bank.close()


class TrainingDiedError(ModelError, RuntimeError):
    """A training worker process died (killed, out of memory) before it returned its checkpoint."""


def _train_all(memory: MemorySettings, jobs: dict[int, tuple[Path, TrainConfig]], workers: int) -> dict[int, dict]:
    payload = memory.model_dump()
    metrics: dict[int, dict] = {}

    def died(job: tuple[int, dict, str, dict], _final: bool) -> None:
        raise TrainingDiedError(f"the worker training seed {job[0]} died (killed, or out of memory?)")

    run_supervised([(seed, payload, str(path), cfg.model_dump()) for seed, (path, cfg) in jobs.items()],
                   train_seed, workers, lambda _job, out: metrics.__setitem__(*out), died,
                   context=get_context("spawn"), retries=0)
    return metrics


def _subset(store: ResultsStore, cases: list[str]) -> RunSummary:
    return summarize([store.results[c] for c in cases if c in store.results])


def _fresh(*paths: Path) -> None:
    for p in paths:
        if p.is_dir():
            shutil.rmtree(p)
        elif p.exists():
            p.unlink()


class Demo:
    """One run of the main job into ``out`` (see the module docstring)."""

    def __init__(self, out: Path, settings: Settings, workers: int, echo, *, seeds: int = 3,
                 cache_dir: Path | None = None, progress: bool = False) -> None:
        self.out, self.workers, self.echo, self.progress = out, workers, echo, progress
        self.seeds = list(range(seeds))
        self.cache = StageCache(cache_dir)
        out.mkdir(parents=True, exist_ok=True)
        self.accumulated = (out / "memory" / "accumulated.db").resolve()
        self.bank_path = (out / "memory" / "bank.db").resolve()
        data = settings.model_dump()
        data["memory"]["url"] = f"sqlite:///{self.accumulated}"
        data["reflection"]["queue_path"] = str((out / "memory" / "queue.db").resolve())
        self.settings = Settings(**data)
        data["memory"]["url"] = f"sqlite:///{self.bank_path}"
        self.data = data
        self.timings: dict[str, float] = {}

    def heuristic_settings(self, model: Path, gate: bool = False) -> Settings:
        """The working bank and ``model`` for the heuristic, behind the gate to System II or alone."""
        data = {**self.data, "heuristic": {**self.data["heuristic"], "model": str(model)},
                "gate": {**self.data["gate"], "enabled": gate}}
        return Settings(**data)

    def _timed(self, name: str, t0: float) -> None:
        self.timings[name] = round(time.perf_counter() - t0, 1)

    # --- 1. drive: accumulation and the reference agents -------------------------------------------------------
    def drive(self, train_cases: list[str], test_cases: list[str], ids: dict) -> dict[str, RunSummary]:
        t0 = time.perf_counter()
        s = self.settings
        bank_key = stage_key("bank", [ids[c] for c in train_cases], s, seed=s.seed, agent="analytic")
        jobs: list[EvalJob] = []
        pending: list[tuple[str, str, dict]] = []  # (stage, key, sources) to cache once scored
        summaries: dict[str, RunSummary] = {}
        _fresh(*(self.accumulated.with_name(self.accumulated.name + x) for x in ("-wal", "-shm", ".faiss",
                                                                                 ".faiss.json")))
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
        done = evaluate_many(jobs, workers=self.workers, progress=self.progress, desc="drive")
        for job, (stage, key, sources), (_store, summary) in zip(jobs, pending, done):
            if stage == "bank":
                assert isinstance(job.on_output, Accumulator)  # the bank stage's job, made above
                job.on_output.bank.close()
            if summary.failed == 0:
                self.cache.store(stage, key, sources, {"cases": len(job.cases), "summary": summary.model_dump()})
        for name in ("accumulate", *REFERENCE_AGENTS):
            doc = json.loads((self.out / name / "results.json").read_text())
            summaries[name] = RunSummary.model_validate(doc["summary"])
        self._timed("drive", t0)
        return summaries

    # --- 2./5. training -------------------------------------------------------------------------------------
    def train(self, label: str, jobs: dict[int, tuple[Path, TrainConfig]]) -> dict[int, dict]:
        t0 = time.perf_counter()
        for path, _ in jobs.values():
            _fresh(path)
        metrics = _train_all(MemorySettings(**self.data["memory"]), jobs, self.workers)
        self._timed(label, t0)
        return metrics

    # --- 3./6. the heuristic per seed ---------------------------------------------------------------------------
    def drive_heuristic(self, label: str, models: dict[int, Path], cases: list[str], name: str,
                        events: dict[int, list[ReflectionEvent]] | None = None,
                        gate: bool = False) -> dict[int, ResultsStore]:
        t0 = time.perf_counter()
        jobs = []
        for seed, model in models.items():
            _fresh(self.out / f"{name}-seed{seed}")

            def collect(o, seed=seed) -> None:
                if events is not None:
                    events[seed].extend(o.events)

            jobs.append(EvalJob(cases, "heuristic", self.out / f"{name}-seed{seed}",
                                self.heuristic_settings(model, gate), on_output=collect))
        done = evaluate_many(jobs, workers=self.workers, progress=self.progress, desc=label)
        self._timed(label, t0)
        return {seed: store for seed, (store, _) in zip(models, done)}

    # --- 4. reflection --------------------------------------------------------------------------------------
    def reflect(self, events: dict[int, list[ReflectionEvent]], routes: list[str]) -> tuple[dict, set[str]]:
        """Queue a job per failure on ``routes`` (in a fixed order) and run them all; returns the job counts
        and the case hashes that received corrections."""
        t0 = time.perf_counter()
        selected = set(routes)
        todo = []
        for seed in sorted(events):
            for ev in sorted(events[seed], key=lambda e: e.sort_key):
                if ev.case in selected:
                    ev.run_id, ev.town = f"demo-heuristic-seed{seed}", town_of(ev.case)
                    todo.append(ev)
        _fresh(Path(self.data["reflection"]["queue_path"]))
        settings = Settings(**self.data)
        bank = MemoryBank(settings.memory)
        # Jobs run after the drive, not during it: a worker that builds its agent late would otherwise
        # retrieve from a bank that corrections already changed, and the numbers would depend on timing.
        with EmbeddedWorker(settings) as consumer:
            enqueue(todo, settings, bank)
            counts = consumer.drain(JobStore(bank))
        corrected = {smp.case_hash for smp in bank.iter_samples(SampleFilter(source=SampleSource.REFLECTION))}
        bank.close()
        self._timed("reflect", t0)
        return counts, corrected

    # --- the whole job ----------------------------------------------------------------------------------------
    def run(self) -> list[str]:
        """Run every stage; returns the summary's lines (also written to ``out/summary.md``)."""
        t_all = time.perf_counter()
        echo, out, seeds = self.echo, self.out, self.seeds
        train_cases = training_cases()
        test_cases = expand_cases([str(scenarios_dir() / "towns" / TEST_TOWN / "short")])
        ids = {}
        for case in train_cases + test_cases:
            spec = load_case(case, ego_id=self.settings.ego_id)
            ids[case] = (spec.case_id, spec.case_hash)
        reflect_routes, held_out = split_test_routes(test_cases, ids)

        echo("1/6 the Analytic Process drives the training towns into the memory bank; sumo, always-ac and the "
             "Analytic Process are scored on the test town")
        base = self.drive(train_cases, test_cases, ids)
        _fresh(*(self.bank_path.with_name(self.bank_path.name + x) for x in ("", "-wal", "-shm", ".faiss",
                                                                               ".faiss.json")))
        copy_sqlite(self.accumulated, self.bank_path)  # the working bank: reflection adds to this copy only
        bank = MemoryBank(Settings(**self.data).memory)
        echo(f"    {bank.count()} samples, analytic DS on the training towns {base['accumulate'].ds_mean:.1f}")
        bank.close()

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
        bank = MemoryBank(Settings(**self.data).memory)
        reflected, total = bank.count(SampleFilter(source=SampleSource.REFLECTION)), bank.count()
        bank.close()
        echo(f"    reflection jobs {counts}; {reflected} corrected samples on {len(corrected)} routes")

        echo(f"5/6 scoring the same models, not retrained, with the grown memory on the {len(corrected)} corrected "
             f"routes (in-sample) and the {len(held_out)} routes no reflection touched (held-out)")
        after = self.drive_heuristic("heuristic after reflection", models, corrected + held_out, "heuristic-after")

        echo("6/6 scoring each seed's Heuristic Process behind the gate to System II on the test town")
        gated = self.drive_heuristic("heuristic with the gate", models, test_cases, "heuristic-gated", gate=True)

        lines = self.report(base, before, after, gated, corrected, held_out, reflect_routes, acc,
                            (reflected, total, counts))
        self.timings["total"] = round(time.perf_counter() - t_all, 1)
        (out / "timings.json").write_text(json.dumps(self.timings, indent=2) + "\n")
        echo("    stage wall times [s]: " + ", ".join(f"{k} {v}" for k, v in self.timings.items()))
        return lines

    def report(self, base, before, after, gated, corrected, held_out, reflect_routes, acc,
               bank_counts) -> list[str]:
        """Write ``summary.md`` and ``summary.png``; returns the summary's lines."""
        seeds, n = self.seeds, len(self.seeds)
        tag = "{" + ",".join(str(s) for s in seeds) + "}"
        rows: list[Row] = [route_row(a, base[a], f"{a}/results.md") for a in REFERENCE_AGENTS]
        rows.append(seed_row(f"heuristic (System I, {n} training seeds)",
                             [before[s].summary() for s in seeds], f"heuristic-before-seed{tag}/results.md",
                             "System I"))
        lifts = []
        if corrected:
            rows.append(seed_row(f"heuristic after reflection (in-sample: the {len(corrected)} routes whose "
                                 "failures were corrected)", [_subset(after[s], corrected) for s in seeds],
                                 f"heuristic-after-seed{tag}/results.md", "after reflection, in-sample"))
            lifts.append(lift("in-sample: the corrected routes", [_subset(before[s], corrected) for s in seeds],
                              [_subset(after[s], corrected) for s in seeds]))
        rows.append(seed_row(f"heuristic after reflection (held-out: {len(held_out)} test-town routes no "
                             "reflection touched)", [_subset(after[s], held_out) for s in seeds],
                             f"heuristic-after-seed{tag}/results.md", "after reflection, held-out"))
        gate_runs = [gated[s].summary() for s in seeds]
        escalated = sum(r.escalations for r in gate_runs) / max(sum(r.decisions for r in gate_runs), 1)
        rows.append(seed_row(f"heuristic with the gate (System II decided {100 * escalated:.1f}% of the decisions)",
                             gate_runs, f"heuristic-gated-seed{tag}/results.md", "with the gate"))
        lifts.append(lift("held-out: routes no reflection touched", [_subset(before[s], held_out) for s in seeds],
                          [_subset(after[s], held_out) for s in seeds]))
        reflected, total, counts = bank_counts
        lines = [*table(rows), "",
                 f"System I rows: mean ± std over {n} training seeds ({', '.join(map(str, seeds))}) of each seed's "
                 f"mean over its routes; the other rows: mean ± std over routes. SUMO seed {self.settings.seed}. "
                 "Validation accuracy (3 shots) per training seed: " + ", ".join(f"{a:.3f}" for a in acc) + ".",
                 "", "Reflection lift (System I, DS mean ± std over the training seeds):", "", *lift_table(lifts), "",
                 f"Reflection routes: every other test-town route ({len(reflect_routes)}); failures on "
                 f"{len(corrected)} of them were corrected ({reflected} corrected samples, jobs "
                 f"{counts.get('done', 0)} done, {counts.get('failed', 0)} failed). Held-out: the other "
                 f"{len(held_out)} routes, never reflected on.",
                 "The models were not retrained after reflection: the corrections reach them through memory.",
                 "", f"memory bank: memory/bank.db ({total} samples, {reflected} from reflection); models: "
                     f"heuristic/seed{tag}; plot: summary.png"]
        (self.out / "summary.md").write_text("\n".join(lines) + "\n")
        plot(rows, lifts, self.out / "summary.png")
        return lines


def default_cache_dir() -> Path:
    """``$XDG_CACHE_HOME/leapad-service/demo`` (``~/.cache/...`` when unset)."""
    import os

    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "leapad-service" / "demo"


def run_demo(out: Path, settings: Settings, workers: int, echo=print, *, seeds: int = 3,
             cache_dir: Path | None = None, progress: bool = False) -> list[str]:
    """Run the pipeline into ``out`` (stage cache in ``cache_dir``, None: no cache); returns the Markdown
    summary (also written to ``out/summary.md``, with ``out/summary.png``)."""
    return Demo(out, settings, workers, echo, seeds=seeds, cache_dir=cache_dir, progress=progress).run()
