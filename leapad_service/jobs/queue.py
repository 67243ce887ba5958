"""Reflection jobs on huey: SQLite storage by default (durable on one machine), Redis by configuration.

The queue carries only job ids; the jobs table (``jobs.store``) is the record of truth, attempts included.
A delivery runs only after it claims an attempt there (:meth:`JobStore.start`), so a job delivered twice runs
once per attempt and never more than ``retries + 1`` times; :func:`recover` queues only the jobs that have no
message on the queue. A job is idempotent besides: its corrected samples carry dedup keys, so a job run again
after its worker was killed adds its samples once.
"""

from __future__ import annotations

import json
import logging
import time
import traceback
from collections.abc import Iterable
from concurrent.futures import ThreadPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from pathlib import Path
from typing import Any

from huey import RedisHuey, SqliteHuey
from pydantic import BaseModel, SecretStr

from leapad_service.config import Settings
from leapad_service.jobs.store import JobStatus, JobStore
from leapad_service.learning.reflection import Correction, correction_samples, hindsight, llm_reflect
from leapad_service.memory.bank import MemoryBank, default_index_path
from leapad_service.sim.history import ReflectionEvent

_queues: dict[str, tuple[object, object]] = {}
logging.getLogger("huey").setLevel(logging.WARNING)  # one INFO line per job and per retry drowns the output


def queue_location(settings: Settings) -> str:
    """Where the queue lives: a SQLite file (next to a SQLite bank by default) or a Redis URL."""
    r = settings.reflection
    if r.queue == "redis":
        return r.redis_url
    if r.queue_path:
        return r.queue_path
    index = default_index_path(settings.memory.url)
    return str(index.with_suffix(".queue")) if index else "leapad-reflection.queue"


def get_queue(settings: Settings) -> tuple[Any, Any]:
    """(huey, reflect task) for these settings, created once per process."""
    where = queue_location(settings)
    if where not in _queues:
        r = settings.reflection
        if r.queue == "redis":
            huey = RedisHuey("leapad-reflection", url=where)
        else:
            Path(where).parent.mkdir(parents=True, exist_ok=True)
            huey = SqliteHuey("leapad-reflection", filename=where)
        task = huey.task(retries=r.retries, retry_delay=r.retry_delay_s, retry_backoff=2.0, context=True,
                         name="reflect")(_reflect_task)
        _queues[where] = (huey, task)
    return _queues[where]


def public_settings(settings: Settings) -> str:
    """The settings a job needs, as JSON, without a single secret.

    Secrets (API keys) never travel in a queue payload: the worker reads them from its own environment, which
    the constructor merges under these values (a masked ``**********`` here would override the real key).
    """
    return json.dumps(_without_secrets(settings, settings.model_dump(mode="json")))


def _without_secrets(model: BaseModel, dumped: dict[str, Any]) -> dict[str, Any]:
    for name in type(model).model_fields:
        value = getattr(model, name)
        if isinstance(value, SecretStr):
            del dumped[name]
        elif isinstance(value, BaseModel):
            _without_secrets(value, dumped[name])
    return dumped


def _reflect_task(job_id: str, settings_json: str, task: object = None) -> dict[str, Any]:
    # huey's own retry count is per message; the jobs table counts the attempts of the job
    return run_job(job_id, Settings(**json.loads(settings_json)))


def reflect(event: ReflectionEvent, settings: Settings) -> list[Correction]:
    """The corrections for an event from the configured backend."""
    if settings.reflection.backend == "llm":
        from leapad_service.decision.analytic.llm import LLMBackend

        llm = LLMBackend(settings.analytic.llm)
        try:
            return llm_reflect(event, llm)
        finally:
            llm.close()
    return hindsight(event, settings.analytic.rules, 1.0 / settings.decision_hz, settings.v_max)


def run_job(job_id: str, settings: Settings) -> dict[str, Any]:
    """One attempt of a job, within the configured time limit; records success or failure in the jobs table.

    A failed attempt with attempts left raises, so the queue retries it after ``retry_delay_s``; the last one
    records the job as failed and returns.
    """
    bank = MemoryBank(settings.memory)
    store = JobStore(bank)
    attempts = settings.reflection.retries + 1
    claimed = store.start(job_id, attempts)
    if claimed is None:
        bank.close()
        return {"skipped": "unknown, done, running elsewhere or out of attempts"}
    event, attempt = claimed
    final = attempt >= attempts
    pool = ThreadPoolExecutor(max_workers=1)
    try:
        corrections = pool.submit(reflect, event, settings).result(timeout=settings.reflection.time_limit_s)
        ids = bank.add(correction_samples(event, corrections, job_id))
        bank.flush()
        result = {"samples": ids, "key_frame": corrections[0].frame.time if corrections else None,
                  "corrections": len(corrections)}
        store.finish(job_id, result)
        return result
    except Exception as exc:
        error = (f"time limit of {settings.reflection.time_limit_s} s exceeded" if isinstance(exc, FutureTimeout)
                 else "".join(traceback.format_exception_only(type(exc), exc)).strip())
        store.fail(job_id, error, final)
        if not final:
            raise
        return {"failed": error, "attempts": attempt}
    finally:
        pool.shutdown(wait=False)
        bank.close()


def enqueue(events: Iterable[ReflectionEvent], settings: Settings, bank: MemoryBank) -> list[str]:
    """Record a job per event (idempotent) and put the new ones on the queue; returns the job ids."""
    _, task = get_queue(settings)
    store = JobStore(bank)
    payload = public_settings(settings)
    ids = []
    for event in events:
        job_id, new = store.submit(event)
        if new:
            task(job_id, payload)
        ids.append(job_id)
    return ids


def queued_job_ids(settings: Settings) -> set[str]:
    """The jobs that have a message on the queue, waiting or scheduled for a retry."""
    huey, _ = get_queue(settings)
    return {str(t.args[0]) for t in [*huey.pending(), *huey.scheduled()] if t.name == "reflect" and t.args}


def recover(settings: Settings, bank: MemoryBank) -> int:
    """Queue every job that is unfinished in the table but has no message on the queue (its worker was killed
    while running it, or its message was lost); returns how many. Jobs already on the queue are left alone."""
    _, task = get_queue(settings)
    payload = public_settings(settings)
    store = JobStore(bank)
    on_queue = queued_job_ids(settings)
    ids = [j for j in store.unfinished()
           if j not in on_queue and store.requeue(j, settings.reflection.retries + 1)]
    for job_id in ids:
        task(job_id, payload)
    return len(ids)


class EmbeddedWorker:
    """The consumer run in this process's threads (the embedded default): jobs run while driving goes on."""

    def __init__(self, settings: Settings) -> None:
        huey, _ = get_queue(settings)
        self.consumer = huey.create_consumer(workers=settings.reflection.workers, worker_type="thread",
                                             periodic=False, check_worker_health=False)

    def __enter__(self) -> EmbeddedWorker:
        self.consumer.start()
        return self

    def drain(self, store: JobStore, timeout_s: float = 600.0) -> dict[str, int]:
        """Wait until no job is queued or running (or the timeout passes); returns the counts per status."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            counts = store.counts()
            if not counts[JobStatus.QUEUED] and not counts[JobStatus.RUNNING]:
                return counts
            time.sleep(0.2)
        return store.counts()

    def __exit__(self, *exc: object) -> None:
        self.consumer.stop(graceful=True)


def run_worker(settings: Settings) -> None:
    """``leapad worker``: recover interrupted jobs, then consume until interrupted."""
    bank = MemoryBank(settings.memory)
    recover(settings, bank)
    bank.close()
    huey, _ = get_queue(settings)
    huey.create_consumer(workers=settings.reflection.workers, worker_type="thread", periodic=False).run()
