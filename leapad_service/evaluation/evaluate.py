"""``leapad eval``: score one agent over many cases in parallel, writing a resumable results directory.

Several evaluations can share one pool of workers (:func:`evaluate_many`), so independent runs (agents,
models, accumulation) keep every core busy without paying for a new pool each.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from tqdm import tqdm

from leapad_service.config import Settings, recorded_settings
from leapad_service.evaluation.cases import check_unique_ids
from leapad_service.evaluation.results import ResultsStore, RunHeader
from leapad_service.evaluation.runner import EpisodeTask, TaskOutput, check_agent, run_tasks
from leapad_service.evaluation.summary import PARSE_FAILURE_PREFIX, fallback_warning
from leapad_service.logs import log_context
from leapad_service.schemas import RunSummary

log = logging.getLogger(__name__)


@dataclass
class EvalJob:
    """One evaluation: an agent with its settings over cases, into a results directory.

    ``on_output`` sees every finished episode (result and frames) before it is recorded, in this process.
    ``roots`` maps a case to the directory the user named it through (the fallback scenario root of its
    portable id, see :func:`~leapad_service.evaluation.cases.select_cases`).
    """

    cases: list[str]
    agent: str
    out_dir: str | Path
    settings: Settings
    seed: int | None = None
    resume: bool = False
    net: str | None = None
    roots: dict[str, str] = field(default_factory=dict)
    on_output: Callable[[TaskOutput], None] | None = None


def evaluate_many(
    jobs: list[EvalJob], *, workers: int = 1, progress: bool = True, executor: str = "local",
    address: str | None = None, desc: str | None = None,
) -> list[tuple[ResultsStore, RunSummary]]:
    """Run every job's episodes on one pool of ``workers`` (``executor`` ``local``: spawned processes;
    ``ray``: tasks on the Ray cluster at ``address``, or on a local Ray); returns (store, summary) per job.

    Raises :class:`~leapad_service.evaluation.runner.AgentBuildError` before anything runs or is written if an
    agent cannot be built.
    """
    for job in jobs:
        check_agent(job.agent, job.settings)
    stores: list[ResultsStore] = []
    todo: list[EpisodeTask] = []
    for n, job in enumerate(jobs):
        seed = job.settings.seed if job.seed is None else job.seed
        check_unique_ids(job.cases, job.roots)
        # the header records what ran: the worker count given here, not the configured default
        settings = job.settings.model_copy(update={"workers": workers})
        store = ResultsStore(job.out_dir, RunHeader(agent=job.agent, seed=seed,
                                                    settings=recorded_settings(settings)), resume=job.resume)
        stores.append(store)
        dump = settings.model_dump()
        if dump["analytic"]["llm"]["cache_dir"] is None:  # the run's workers share one LLM response cache
            dump["analytic"]["llm"]["cache_dir"] = str(Path(job.out_dir) / "llm-cache")
        if dump["ssm"]["dir"] is None:  # SUMO's SSM output stays with the run it measured
            dump["ssm"]["dir"] = str(Path(job.out_dir).resolve() / "ssm")
        run_todo = [EpisodeTask(case=c, agent=job.agent, seed=seed, net=job.net, root=job.roots.get(c),
                                settings=dump, job=n, run_id=str(job.out_dir))
                    for c in job.cases if not (job.resume and store.is_scored(c))]
        with log_context(run_id=str(job.out_dir)):
            log.info("run start: agent %s, seed %d, %d cases (%d to run), %d workers (%s), results in %s",
                     job.agent, seed, len(job.cases), len(run_todo), workers, executor, job.out_dir)
        todo += run_todo
    label = desc or ("eval " + ", ".join(dict.fromkeys(j.agent for j in jobs)))
    # disable=None: no bar when stderr is not a terminal (a log file, a service's subprocess), only log lines
    bar = tqdm(total=len(todo), desc=label, unit="case", disable=(None if todo else True) if progress else True)

    def on_done(out: TaskOutput) -> None:
        job = jobs[out.job]
        out.result.parse_failures = sum(1 for f in out.frames
                                        if f.fallback and f.fallback.startswith(PARSE_FAILURE_PREFIX))
        if out.result.error:
            with log_context(run_id=str(job.out_dir), case_id=out.result.case_id):
                log.error("case failed: %s", out.result.error)
        if job.on_output is not None:
            job.on_output(out)
        stores[out.job].add(out.result, out.frames)
        bar.set_postfix_str(f"{out.result.case_id}: DS {out.result.ds:.0f}", refresh=False)
        bar.update()

    try:
        if todo and executor == "ray":
            from leapad_service.evaluation.ray_runner import run_tasks_ray

            run_tasks_ray(todo, on_done, address, workers)
        elif todo:
            run_tasks(todo, workers, on_done)
    finally:
        bar.close()
    results = []
    for job, store in zip(jobs, stores, strict=True):
        store.write()
        summary = store.summary()
        with log_context(run_id=str(job.out_dir)):
            log.info("run end: %d scored, %d failed, DS %.1f", summary.scored, summary.failed, summary.ds_mean)
            warning = fallback_warning(summary)
            if warning:
                log.warning("%s: %s", job.agent, warning)
        results.append((store, summary))
    return results


def evaluate(
    cases: list[str],
    agent: str,
    out_dir: str | Path,
    settings: Settings,
    *,
    workers: int = 1,
    seed: int | None = None,
    resume: bool = False,
    net: str | None = None,
    progress: bool = True,
    on_output: Callable[[TaskOutput], None] | None = None,
    executor: str = "local",
    address: str | None = None,
    roots: dict[str, str] | None = None,
) -> tuple[ResultsStore, RunSummary]:
    """Evaluate ``agent`` on ``cases`` and write ``out_dir``; returns the store and the run summary
    (one :class:`EvalJob` through :func:`evaluate_many`)."""
    job = EvalJob(cases=cases, agent=agent, out_dir=out_dir, settings=settings, seed=seed, resume=resume, net=net,
                  roots=roots or {}, on_output=on_output)
    return evaluate_many([job], workers=workers, progress=progress, executor=executor, address=address)[0]
