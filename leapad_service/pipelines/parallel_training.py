"""System I trained once per seed, the seeds in parallel worker processes on the pool that survives worker
deaths (a seed whose worker dies is reported, not retried: training again would only die again)."""

from __future__ import annotations

from multiprocessing import get_context
from pathlib import Path
from typing import Any

from leapad_service.config import MemorySettings
from leapad_service.errors import ModelError
from leapad_service.evaluation.worker_pool import run_supervised
from leapad_service.learning.train import TrainConfig
from leapad_service.memory.bank import MemoryBank

#: what a worker is sent: (seed, memory settings, checkpoint folder, training config), all picklable
TrainJob = tuple[int, dict[str, Any], str, dict[str, Any]]


class TrainingDiedError(ModelError, RuntimeError):
    """A training worker process died (killed, out of memory) before it returned its checkpoint."""


def train_seed(job: TrainJob) -> tuple[int, dict[str, Any]]:
    """Train one checkpoint in this (worker) process; returns the seed and its metrics."""
    from leapad_service.learning.train import train

    seed, memory, out, cfg = job
    bank = MemoryBank(MemorySettings(**memory))
    try:
        return seed, train(bank, Path(out), TrainConfig(**cfg))
    finally:
        bank.close()


def train_in_workers(memory: MemorySettings, jobs: dict[int, tuple[Path, TrainConfig]],
                     workers: int) -> dict[int, dict[str, Any]]:
    """Train every seed's checkpoint (``jobs``: seed -> (folder, config)) from the bank of ``memory`` on up to
    ``workers`` processes; returns each seed's metrics, or raises :class:`TrainingDiedError`."""
    payload = memory.model_dump()
    metrics: dict[int, dict[str, Any]] = {}

    def store(_job: TrainJob, result: tuple[int, dict[str, Any]]) -> None:
        metrics[result[0]] = result[1]

    def died(job: TrainJob, _final: bool) -> None:
        raise TrainingDiedError(f"the worker training seed {job[0]} died (killed, or out of memory?)")

    run_supervised([(seed, payload, str(path), cfg.model_dump()) for seed, (path, cfg) in jobs.items()],
                   train_seed, workers, store, died, context=get_context("spawn"), retries=0)
    return metrics
