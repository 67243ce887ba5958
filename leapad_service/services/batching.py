"""Dynamic batching of a System I service: the scenes of all requests in flight decided in one model pass.

Many episodes against one model server each send a decision now and then; deciding them one by one pays
the model's fixed cost (array set-up, retrieval calls, small matrix products) once per request. The batcher
queues the requests that arrive while the model is busy and decides them together when it is free: at one
client a request never waits for others (no added latency), under load a request waits at most for the batch
before it, plus ``wait_s`` when set. Runs on the service's event loop: the model's work is CPU-bound and
short, and a thread hand-off per batch would cost more than it saves.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Callable

from pydantic import BaseModel, Field

from leapad_service.schemas import Decision, SceneDescription

log = logging.getLogger(__name__)

#: turns of the event loop before a batch is taken: a request already received needs a few (its body read,
#: parsed, validated) to reach the queue; each turn costs microseconds when nothing is waiting
GATHER_TURNS = 4
#: decides a batch of scenes, one decision per scene in the same order
DecideMany = Callable[[list[SceneDescription]], list[Decision]]


class BatchStats(BaseModel):
    """How the batches came out: the service's answer to "is batching doing anything"."""

    batches: int = 0
    decisions: int = 0
    largest: int = 0
    sizes: dict[int, int] = Field(default_factory=dict, description="batch size -> how many batches had it")

    def add(self, size: int) -> None:
        """Count one batch of ``size`` decisions."""
        self.batches += 1
        self.decisions += size
        self.largest = max(self.largest, size)
        self.sizes[size] = self.sizes.get(size, 0) + 1


class DecisionBatcher:
    """Queues scenes from concurrent requests and decides them ``max_batch`` at a time."""

    def __init__(self, decide_many: DecideMany, max_batch: int, wait_s: float = 0.0) -> None:
        if max_batch < 1 or wait_s < 0:
            raise ValueError(f"max_batch must be >= 1 and wait_s >= 0, not {max_batch} and {wait_s}")
        self.decide_many = decide_many
        self.max_batch = max_batch
        self.wait_s = wait_s
        self.stats = BatchStats()
        self._pending: list[tuple[SceneDescription, asyncio.Future[Decision]]] = []
        self._draining = False

    async def decide(self, scene: SceneDescription) -> Decision:
        """The decision on ``scene``, made in a batch with the other requests in flight."""
        future: asyncio.Future[Decision] = asyncio.get_running_loop().create_future()
        self._pending.append((scene, future))
        if not self._draining:
            self._draining = True
            # a task, not a call: the requests already read get to queue before the first batch is taken
            asyncio.get_running_loop().create_task(self._drain())
        return await future

    async def _drain(self) -> None:
        try:
            while self._pending:
                for _ in range(GATHER_TURNS):
                    await asyncio.sleep(0)
                if self.wait_s > 0 and len(self._pending) < self.max_batch:
                    await asyncio.sleep(self.wait_s)
                batch = self._pending[:self.max_batch]
                del self._pending[:self.max_batch]
                self._run(batch)
        finally:
            self._draining = False

    def _run(self, batch: list[tuple[SceneDescription, asyncio.Future[Decision]]]) -> None:
        try:
            decisions = self.decide_many([scene for scene, _ in batch])
            if len(decisions) != len(batch):
                raise RuntimeError(f"{len(decisions)} decisions for a batch of {len(batch)} scenes")
        except Exception as exc:  # every request of a failed batch gets the error, the service goes on
            log.exception("a batch of %d decisions failed", len(batch))
            for _, future in batch:
                if not future.done():
                    future.set_exception(exc)
            return
        self.stats.add(len(batch))
        for (_, future), decision in zip(batch, decisions, strict=True):
            if not future.done():  # the client may have gone
                future.set_result(decision)
