"""Long-lived worker processes, each on its own pipe: a worker that dies takes only its own item with it.

``concurrent.futures.ProcessPoolExecutor`` shares one call queue and one result queue, each guarded by a lock
that lives in shared memory. A worker killed while it holds one of them (SIGKILL, the OOM killer, a SUMO
abort mid-send) can leave the whole pool hung instead of broken (CPython gh-94777, gh-125451; 3.11 gets no
more fixes): a CI run hung for 10 minutes after one worker was killed. Here nothing is shared between
workers, so a death is always seen (the worker's pipe reads EOF, its sentinel fires), only the item it was
running is lost, and that item alone is run again in a fresh worker.
"""

from __future__ import annotations

import logging
import traceback
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from multiprocessing.context import BaseContext
from multiprocessing.process import BaseProcess
from typing import Any, Generic, TypeVar

from leapad_service.errors import RunError

T = TypeVar("T")
R = TypeVar("R")

log = logging.getLogger(__name__)

_JOIN_S = 10.0


def _serve(conn: Connection, fn: Callable[[Any], Any], initializer: Callable[..., None] | None,
           initargs: tuple[Any, ...]) -> None:
    if initializer is not None:
        initializer(*initargs)
    while True:
        try:
            item = conn.recv()
        except EOFError:  # the owner closed the pipe (or died)
            return
        if item is None:
            return
        try:
            result = fn(item)
        except Exception:  # reported to the owner, which raises it there; the worker stays usable
            conn.send(_Raised("".join(traceback.format_exc())))
        else:
            conn.send(result)


@dataclass(frozen=True)
class _Raised:
    traceback: str


class WorkerError(RunError, RuntimeError):
    """``fn`` raised in a worker process; the message carries the worker's traceback."""


@dataclass
class _Worker(Generic[T]):
    proc: BaseProcess
    conn: Connection
    item: T | None = None
    index: int = -1


@dataclass
class _Pool(Generic[T, R]):
    fn: Callable[[T], R]
    context: BaseContext
    initializer: Callable[..., None] | None
    initargs: tuple[Any, ...]
    workers: list[_Worker[T]] = field(default_factory=list)

    def start(self) -> _Worker[T]:
        ours, theirs = self.context.Pipe(duplex=True)
        proc = self.context.Process(target=_serve, args=(theirs, self.fn, self.initializer, self.initargs),  # type: ignore[attr-defined]
                                    daemon=True)
        proc.start()
        theirs.close()  # only the worker holds its end now, so its death reads as EOF here
        worker: _Worker[T] = _Worker(proc=proc, conn=ours)
        self.workers.append(worker)
        return worker

    def retire(self, worker: _Worker[T]) -> None:
        self.workers.remove(worker)
        worker.conn.close()
        worker.proc.kill()  # its pipe broke but it may not have exited yet
        worker.proc.join()

    def close(self, clean: bool) -> None:
        """Stop every worker: politely when all are idle, at once when the run is being abandoned."""
        for w in self.workers:
            if clean and w.item is None:
                try:
                    w.conn.send(None)
                except OSError:  # already gone
                    pass
            else:
                w.proc.kill()
        for w in self.workers:
            w.proc.join(_JOIN_S)
            if w.proc.is_alive():
                w.proc.kill()
                w.proc.join()
            w.conn.close()
        self.workers.clear()


def run_supervised(
    items: Iterable[T],
    fn: Callable[[T], R],
    workers: int,
    on_result: Callable[[T, R], None],
    on_death: Callable[[T, bool], None],
    *,
    context: BaseContext,
    initializer: Callable[..., None] | None = None,
    initargs: tuple[Any, ...] = (),
    retries: int = 1,
) -> None:
    """Run ``fn(item)`` for every item on up to ``workers`` processes of ``context``.

    ``on_result(item, result)`` is called here as each item finishes; an exception ``fn`` raises in a worker is
    raised here as :class:`WorkerError` (the other workers are stopped). A worker that dies while running an item
    is replaced; ``on_death(item, final)`` is called, and the item is run again in a fresh worker unless it
    has already killed ``retries`` workers (``final`` is then true and the item is given up). ``fn`` and
    ``initializer`` must be picklable (module-level functions).
    """
    pending: deque[tuple[int, T]] = deque(enumerate(items))
    if not pending:
        return
    deaths: dict[int, int] = {}
    pool: _Pool[T, R] = _Pool(fn, context, initializer, initargs)
    size = max(1, min(workers, len(pending)))
    clean = False
    try:
        for _ in range(size):
            pool.start()
        while pending or any(w.item is not None for w in pool.workers):
            for w in [w for w in pool.workers if w.item is None]:
                if not pending:
                    break
                w.index, w.item = pending.popleft()
                try:
                    w.conn.send(w.item)
                except OSError:  # died idle: the item never reached it, so it is not the item's fault
                    pending.appendleft((w.index, w.item))
                    w.item = None
            busy = [w for w in pool.workers if w.item is not None]
            ready = set(wait([w.conn for w in busy] + [w.proc.sentinel for w in pool.workers]))
            for w in list(pool.workers):
                exited = w.proc.sentinel in ready
                if w.conn not in ready and not exited:
                    continue
                if w.item is not None and w.conn.poll():
                    try:
                        result = w.conn.recv()
                    except (EOFError, OSError):  # died before or while sending its result
                        exited = True
                    else:
                        item, w.item = w.item, None
                        if isinstance(result, _Raised):
                            raise WorkerError(f"a worker failed on {item!r}:\n{result.traceback}")
                        on_result(item, result)
                        if not exited:
                            continue
                if w.item is not None:
                    deaths[w.index] = deaths.get(w.index, 0) + 1
                    final = deaths[w.index] > retries
                    log.debug("worker %s died (exit code %s) running item %d", w.proc.pid, w.proc.exitcode, w.index)
                    on_death(w.item, final)
                    if not final:
                        pending.appendleft((w.index, w.item))
                    w.item = None
                pool.retire(w)
                if pending and len(pool.workers) < size:
                    pool.start()
        clean = True
    finally:
        pool.close(clean)
