"""The reflection jobs table: the durable record of every job (the queue only carries job ids)."""

from __future__ import annotations

import builtins
import hashlib
from datetime import UTC, datetime
from enum import StrEnum
from typing import Any

from sqlalchemy import func, select, update

from leapad_service.memory.bank import MemoryBank
from leapad_service.memory.models import ReflectionJobRow
from leapad_service.sim.history import ReflectionEvent


class JobStatus(StrEnum):
    """Where a job is in its life."""

    QUEUED = "queued"
    RUNNING = "running"
    DONE = "done"
    FAILED = "failed"


def job_id_for(event: ReflectionEvent) -> str:
    """A job's id follows from its event (run, case, infraction), so submitting it twice is one job."""
    return hashlib.sha1(event.key.encode()).hexdigest()[:16]


class JobStore:
    """Reads and writes the ``reflection_jobs`` table of a memory bank's database."""

    def __init__(self, bank: MemoryBank) -> None:
        self.db = bank.db

    def submit(self, event: ReflectionEvent) -> tuple[str, bool]:
        """Record a job for ``event``; returns (job id, whether it is new)."""
        job_id = job_id_for(event)
        with self.db.session() as s:
            if s.get(ReflectionJobRow, job_id) is not None:
                return job_id, False
            s.add(ReflectionJobRow(id=job_id, event_key=event.key, run_id=event.run_id, case=event.case,
                                   status=JobStatus.QUEUED.value, event=event.model_dump(mode="json")))
        return job_id, True

    def start(self, job_id: str, max_attempts: int) -> tuple[ReflectionEvent, int] | None:
        """Begin an attempt of a queued job with attempts left; returns its event and the attempt's number.

        None for a delivery that must not run: the job is unknown, done, failed for good, running under
        another delivery, or has used its ``max_attempts``. The check and the claim are one UPDATE, so two
        deliveries of a job never both start an attempt.
        """
        with self.db.session() as s:
            claimed = s.execute(update(ReflectionJobRow).where(
                ReflectionJobRow.id == job_id, ReflectionJobRow.status == JobStatus.QUEUED.value,
                ReflectionJobRow.attempts < max_attempts,
            ).values(status=JobStatus.RUNNING.value, attempts=ReflectionJobRow.attempts + 1,
                     updated_at=datetime.now(UTC)))
            if not claimed.rowcount:  # type: ignore[attr-defined]  # a CursorResult for an UPDATE
                return None
            row = s.get(ReflectionJobRow, job_id)
            assert row is not None  # just claimed in this transaction
            return ReflectionEvent.model_validate(row.event), row.attempts

    def finish(self, job_id: str, result: dict[str, Any]) -> None:
        """The job succeeded."""
        self._set(job_id, status=JobStatus.DONE.value, result=result, error=None)

    def fail(self, job_id: str, error: str, final: bool) -> None:
        """An attempt failed; ``final`` when no retry is left."""
        self._set(job_id, status=(JobStatus.FAILED if final else JobStatus.QUEUED).value, error=error)

    def _set(self, job_id: str, **values: Any) -> None:
        with self.db.session() as s:
            s.execute(update(ReflectionJobRow).where(ReflectionJobRow.id == job_id)
                      .values(updated_at=datetime.now(UTC), **values))

    def get(self, job_id: str) -> ReflectionJobRow | None:
        """One job."""
        with self.db.session() as s:
            return s.get(ReflectionJobRow, job_id)

    def list(self, status: JobStatus | None = None, run_id: str | None = None, offset: int = 0,
             limit: int = 100) -> list[ReflectionJobRow]:
        """Jobs, newest first."""
        stmt = select(ReflectionJobRow)
        if status is not None:
            stmt = stmt.where(ReflectionJobRow.status == status.value)
        if run_id is not None:
            stmt = stmt.where(ReflectionJobRow.run_id == run_id)
        with self.db.session() as s:
            return list(s.scalars(stmt.order_by(ReflectionJobRow.created_at.desc()).offset(offset).limit(limit)))

    def unfinished(self) -> builtins.list[str]:  # builtins: the method list above shadows the type here
        """Ids of jobs queued or interrupted while running."""
        with self.db.session() as s:
            return list(s.scalars(select(ReflectionJobRow.id).where(
                ReflectionJobRow.status.in_([JobStatus.QUEUED.value, JobStatus.RUNNING.value]))))

    def requeue(self, job_id: str, max_attempts: int) -> bool:
        """Make an interrupted job queued again; one that used its last attempt fails instead. Whether it may run."""
        with self.db.session() as s:
            row = s.get(ReflectionJobRow, job_id)
            if row is None or row.status not in (JobStatus.QUEUED.value, JobStatus.RUNNING.value):
                return False
            if row.attempts >= max_attempts:
                row.status = JobStatus.FAILED.value
                row.error = row.error or f"interrupted on its last attempt ({row.attempts} of {max_attempts})"
                return False
            row.status = JobStatus.QUEUED.value
            return True

    def counts(self) -> dict[str, int]:
        """Jobs per status."""
        out = {s.value: 0 for s in JobStatus}
        with self.db.session() as s:
            out.update(s.execute(select(ReflectionJobRow.status, func.count()).group_by(ReflectionJobRow.status)).all())
        return out
