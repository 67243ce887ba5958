"""The training loop the project's torch trainers share: seeding, the epoch and step loop, gradient accumulation
and clipping, the learning-rate schedule's steps, the time limit and progress reports.

A trainer keeps what is its own (the model, the batches, the loss) and hands the loop two functions: one that
lays out an epoch's batches, one that computes a batch's loss. Their random draws happen where the loop calls
them (the epoch's layout at its start, each batch's draws when its loss is computed), so a trainer's stream of
draws, and with it its results, depends only on its seed. torch is imported only when the loop runs: modules
that train with it (the scene encoder) are imported by code that never trains.
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Generic, TypeVar

import numpy as np

if TYPE_CHECKING:
    import torch
    from torch.optim.lr_scheduler import LRScheduler

Batch = TypeVar("Batch")


def seed_everything(seed: int, threads: int | None = None) -> None:
    """Seed Python's, NumPy's global and torch's generators, and with ``threads`` fix torch's CPU threads (1 is
    bit-reproducible: threaded CPU reductions are not)."""
    import torch

    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)
    if threads is not None:
        torch.set_num_threads(threads)


@dataclass(frozen=True)
class Epoch(Generic[Batch]):
    """One epoch's batches in training order, and the number of samples its mean loss is taken over."""

    batches: Sequence[Batch]
    samples: int


@dataclass(frozen=True)
class Progress:
    """Where a run stands after an optimizer step or an epoch."""

    epoch: int  #: counted from 1
    epochs: int
    step: int  #: optimizer steps so far
    loss: float  #: the step's mean batch loss, or the epoch's mean loss per sample


@dataclass(frozen=True)
class FitPlan:
    """How the loop runs."""

    epochs: int
    grad_accum: int = 1  #: batches per optimizer step (an epoch's last step takes what is left)
    clip_norm: float | None = None  #: clip the gradients' total norm to this before each step
    deadline: float | None = None  #: stop after the batch that passes this ``time.perf_counter()`` value


@dataclass
class FitResult:
    """What a run did."""

    epoch_losses: list[float] = field(default_factory=list)  #: each completed epoch's mean loss, to 4 places
    batch_losses: list[float] = field(default_factory=list)
    steps: int = 0
    stopped_early: bool = False  #: the deadline passed before the last epoch ended


def fit(optimizer: torch.optim.Optimizer, epoch: Callable[[int], Epoch[Batch]],
        loss: Callable[[Batch], tuple[torch.Tensor, int]], plan: FitPlan, scheduler: LRScheduler | None = None,
        on_step: Callable[[Progress], object] | None = None, on_epoch: Callable[[Progress], object] | None = None,
        ) -> FitResult:
    """Train: for each epoch ``epoch(index)`` lays out the batches, ``loss(batch)`` gives a batch's loss and
    its number of samples; the loop backpropagates, steps ``optimizer`` (and ``scheduler``) every
    ``plan.grad_accum`` batches, and reports each step to ``on_step`` and each epoch to ``on_epoch``."""
    import torch

    params = [p for group in optimizer.param_groups for p in group["params"]]
    result = FitResult()
    for e in range(plan.epochs):
        layout = epoch(e)
        total = 0.0
        for b, batch in enumerate(layout.batches):
            value, size = loss(batch)
            (value / plan.grad_accum if plan.grad_accum > 1 else value).backward()
            result.batch_losses.append(float(value.detach()))
            total += result.batch_losses[-1] * size
            if (b + 1) % plan.grad_accum == 0 or b + 1 == len(layout.batches):
                if plan.clip_norm is not None:
                    torch.nn.utils.clip_grad_norm_(params, plan.clip_norm)
                optimizer.step()
                if scheduler is not None:
                    scheduler.step()
                optimizer.zero_grad(set_to_none=True)
                result.steps += 1
                if on_step:
                    # the last grad_accum batches: at an epoch's short last step, some belong to the step before
                    on_step(Progress(e + 1, plan.epochs, result.steps,
                                     float(np.mean(result.batch_losses[-plan.grad_accum:]))))
            if plan.deadline is not None and time.perf_counter() > plan.deadline:
                result.stopped_early = True
                return result
        result.epoch_losses.append(round(total / layout.samples, 4))
        if on_epoch:
            on_epoch(Progress(e + 1, plan.epochs, result.steps, result.epoch_losses[-1]))
    return result
