"""Runs episodes in worker processes: one libsumo per process, results streamed back as they finish."""

from __future__ import annotations

import ctypes
import logging
import multiprocessing
import os
import signal
import sys
import threading
import time
import traceback
from collections.abc import Callable, Iterable
from typing import Any

from pydantic import BaseModel, Field

from leapad_service.agents.registry import make_agent
from leapad_service.config import Settings
from leapad_service.errors import AgentError
from leapad_service.evaluation.worker_pool import run_supervised
from leapad_service.logs import log_context, setup_logging
from leapad_service.schemas import CaseResult, CaseStatus, EndReason, FailureKind, Frame
from leapad_service.sim.agent import Agent
from leapad_service.sim.case import CaseError, load_case_for
from leapad_service.sim.case_identity import case_id_for
from leapad_service.sim.episode import run_episode
from leapad_service.sim.history import ReflectionEvent


class EpisodeTask(BaseModel):
    """Everything a worker process needs to run one episode."""

    case: str
    agent: str
    seed: int
    net: str | None = None
    root: str | None = Field(None, description="the directory named in CASES: the fallback scenario root")
    settings: dict[Any, Any] = Field(default_factory=dict)
    run_id: str = ""  #: stamped on the worker's log records
    job: int = Field(0, description="which of several evaluations sharing one pool the episode belongs to")


class TaskOutput(BaseModel):
    """What a worker sends back: the scored result, the per-decision frames and the reflection events."""

    result: CaseResult
    frames: list[Frame] = Field(default_factory=list)
    events: list[ReflectionEvent] = Field(default_factory=list)
    job: int = 0


log = logging.getLogger(__name__)

_agents: dict[tuple[str, str], Agent] = {}
_AGENT_CACHE = 6
_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


class AgentBuildError(AgentError, RuntimeError):
    """The agent cannot be built, so no case of the run can be driven."""


def _build(name: str, settings: Settings) -> Agent:
    try:
        return make_agent(name, settings)
    except Exception as exc:  # whatever stops the agent from being built stops every case alike
        raise AgentBuildError(f"agent '{name}' cannot be built: {exc}") from exc


def check_agent(name: str, settings: Settings) -> None:
    """Build agent ``name`` once here, so a missing or wrong model fails the whole run up front with one
    message instead of every case in its worker."""
    _build(name, settings).close()


def _agent(name: str, settings: Settings) -> Agent:
    # Agents may be expensive to build (models, memory banks): one per worker process and configuration,
    # reused; one pool may serve several evaluations (e.g. one heuristic model per training seed).
    key = (name, settings.model_dump_json())
    if key not in _agents:
        if len(_agents) >= _AGENT_CACHE:
            _close(_agents.pop(next(iter(_agents))))
        _agents[key] = _build(name, settings)
    return _agents[key]


def _close(agent: Agent) -> None:
    try:
        agent.close()
    except Exception:  # a failed clean-up of an agent no longer used must not fail the case about to run
        log.exception("closing the evicted agent '%s' failed", agent.name)


def failed_result(task: EpisodeTask, error: str, kind: FailureKind, wall_s: float = 0.0) -> CaseResult:
    """The result record of a case that could not be scored: ``kind`` says why, ``error`` the details."""
    return CaseResult(
        case=task.case, case_id=case_id_for(task.case, task.root), agent=task.agent, seed=task.seed,
        status=CaseStatus.FAILED, end_reason=EndReason.ERROR, error=error, failure_kind=kind,
        wall_time_s=round(wall_s, 3),
    )


def run_task(task: EpisodeTask) -> TaskOutput:
    """Run one episode in this process; any failure becomes a failed result, never an exception."""
    t0 = time.perf_counter()
    with log_context(run_id=task.run_id or None, case_id=case_id_for(task.case, task.root)):
        try:
            settings = Settings(**task.settings)
            spec = load_case_for(task.case, settings, net=task.net, root=task.root)
            out = run_episode(spec, _agent(task.agent, settings), settings, task.seed)
            return TaskOutput(result=out.result, frames=out.frames, events=out.events, job=task.job)
        except (CaseError, AgentBuildError) as exc:  # the driver logs it with the result
            kind = FailureKind.CASE_ERROR if isinstance(exc, CaseError) else FailureKind.AGENT
            return TaskOutput(result=failed_result(task, str(exc), kind, time.perf_counter() - t0), job=task.job)
        except Exception as exc:  # an agent or SUMO bug must not take the other cases down
            log.exception("case crashed")  # the traceback exists only here
            detail = "".join(traceback.format_exception_only(type(exc), exc)).strip()
            failed = failed_result(task, f"crashed: {detail}", FailureKind.CRASHED, time.perf_counter() - t0)
            return TaskOutput(result=failed, job=task.job)


def _init_worker(settings: dict[str, Any], owner_pid: int) -> None:
    exit_with_owner(owner_pid)
    # a new worker starts with logging unconfigured
    s = Settings(**settings)
    setup_logging(s.log_level, s.log_format, s.access_log)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # exists, owned by someone else
        return True
    return True


def exit_with_owner(owner_pid: int, poll_s: float = 1.0) -> None:
    """Pool initializer: this worker ends when the process that owns the pool dies (even by SIGKILL).

    Workers are forked by the fork server, a child of the owner that exits when the owner does. On Linux the
    kernel sends the worker SIGKILL when its parent dies (``prctl(PR_SET_PDEATHSIG)``); a watchdog thread that
    notices the worker being re-parented, or the owner gone, covers other systems and the moment before
    ``prctl`` took effect.
    """
    parent = os.getppid()
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
        except (OSError, AttributeError):  # no libc prctl: the watchdog alone
            pass
    if not _alive(owner_pid) or os.getppid() != parent:  # gone before we could watch
        os._exit(1)

    def watch() -> None:
        while os.getppid() == parent and _alive(owner_pid):
            time.sleep(poll_s)
        os._exit(1)

    threading.Thread(target=watch, name="owner-watch", daemon=True).start()


def run_tasks(
    tasks: Iterable[EpisodeTask], workers: int, on_done: Callable[[TaskOutput], None]
) -> None:
    """Run ``tasks`` on ``workers`` worker processes, calling ``on_done`` in this process as each finishes.

    A worker that dies (e.g. SUMO aborts, or it is killed) is replaced; the case it was running is retried
    once in a fresh worker and recorded as failed if it kills that one too. The other cases are not touched.
    """
    tasks = list(tasks)
    if not tasks:
        return
    # Workers fork from a server process that has imported the loop once (libsumo, pydantic, numpy) and
    # started no simulation: a worker starts in milliseconds and shares those pages instead of holding its
    # own copy (benchmarks/llm_throughput.py: about 7 MiB private before SUMO loads, against 49 with spawn).
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload([__name__])

    def died(task: EpisodeTask, final: bool) -> None:
        with log_context(run_id=task.run_id or None, case_id=case_id_for(task.case, task.root)):
            if final:
                log.error("worker process died again while running the case: recorded as failed")
                failed = failed_result(task, "worker process died while running it", FailureKind.WORKER_DIED)
                on_done(TaskOutput(result=failed, job=task.job))
            else:
                log.warning("worker process died while running the case: retrying it in a new worker")

    run_supervised(tasks, run_task, workers, lambda _task, out: on_done(out), died, context=ctx,
                   initializer=_init_worker, initargs=(tasks[0].settings, os.getpid()))
