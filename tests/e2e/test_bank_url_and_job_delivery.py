"""One bank integrity check whatever the URL's driver spelling, a `db check` that never writes (point 7), and
reflection jobs delivered at most once per attempt, recovered only when not queued (point 8)."""

import os
import subprocess
import sys
import threading

import pytest
from events import event, hist
from sqlalchemy import update

from leapad_service.config import Settings
from leapad_service.jobs import queue
from leapad_service.jobs.queue import EmbeddedWorker, enqueue, get_queue, public_settings, recover
from leapad_service.jobs.store import JobStatus, JobStore
from leapad_service.memory.bank import MemoryBank
from leapad_service.memory.db import BankDatabase, BankFileError
from leapad_service.memory.models import ReflectionJobRow


def _damaged(tmp_path):
    zero = tmp_path / "zero.db"
    zero.write_bytes(b"")
    good = tmp_path / "good.db"
    BankDatabase(f"sqlite:///{good}").dispose()
    truncated = tmp_path / "truncated.db"
    truncated.write_bytes(good.read_bytes()[: good.stat().st_size // 3])
    return [zero, truncated]


@pytest.mark.parametrize("spelling", ["sqlite:///", "sqlite+pysqlite:///"])
def test_every_spelling_of_a_sqlite_url_gets_the_integrity_check(tmp_path, spelling):
    for path in _damaged(tmp_path):
        size = path.stat().st_size
        with pytest.raises(BankFileError):
            BankDatabase(f"{spelling}{path}")
        assert path.stat().st_size == size, f"{path.name} was written to"


@pytest.mark.slow
def test_db_check_never_writes(tmp_path):
    env = {k: v for k, v in os.environ.items() if not k.startswith("LEAPAD_")}
    for path in [*_damaged(tmp_path), tmp_path / "missing.db"]:
        before = path.read_bytes() if path.exists() else None
        out = subprocess.run([sys.executable, "-m", "leapad_service.cli", "db", "check", "--memory",
                              f"sqlite+pysqlite:///{path}"], capture_output=True, text=True, env=env, cwd=tmp_path)
        assert out.returncode == 1 and "BAD" in out.stderr, (path.name, out.stdout, out.stderr)
        assert (path.read_bytes() if path.exists() else None) == before, f"db check wrote {path.name}"


def _settings(tmp_path, retries=2):
    return Settings(memory={"url": f"sqlite:///{tmp_path / 'bank.db'}"},
                    reflection={"queue_path": str(tmp_path / "queue.db"), "retry_delay_s": 0.05, "retries": retries})


def _events(n):
    history = hist([(8.0, 100.0 - 8.0 * (9 - i)) for i in range(10)])
    return [event(history).model_copy(update={"case": f"c{k}"}) for k in range(n)]  # another case, another job


def test_recovery_queues_only_what_is_not_on_the_queue(tmp_path):
    s = _settings(tmp_path)
    bank = MemoryBank(s.memory)
    huey, _ = get_queue(s)
    ids = enqueue(_events(2), s, bank)
    assert huey.pending_count() == 2
    assert recover(s, bank) == 0 and huey.pending_count() == 2  # both already queued
    huey.flush()  # their messages are lost; one job was running when its worker died
    with bank.db.session() as session:
        session.execute(update(ReflectionJobRow).where(ReflectionJobRow.id == ids[0])
                        .values(status=JobStatus.RUNNING.value, attempts=1))
    assert recover(s, bank) == 2 and huey.pending_count() == 2
    assert recover(s, bank) == 0 and huey.pending_count() == 2
    assert JobStore(bank).get(ids[0]).status == JobStatus.QUEUED.value


def test_a_failing_job_runs_retries_plus_one_times_even_when_delivered_twice(tmp_path, monkeypatch):
    s = _settings(tmp_path, retries=2)
    bank = MemoryBank(s.memory)
    store = JobStore(bank)
    calls = []
    lock = threading.Lock()

    def failing(ev, settings):
        with lock:
            calls.append(ev.key)
        raise RuntimeError("the LLM is down")

    monkeypatch.setattr(queue, "reflect", failing)
    _, task = get_queue(s)
    ids = enqueue(_events(2), s, bank)
    for job_id in ids:
        task(job_id, public_settings(s))  # a second delivery of each, as a duplicated message would be
    with EmbeddedWorker(s) as consumer:
        counts = consumer.drain(store, timeout_s=60)
    assert counts[JobStatus.FAILED.value] == 2 and len(calls) == 2 * 3, calls
    assert [store.get(j).attempts for j in ids] == [3, 3]
    assert all("the LLM is down" in store.get(j).error for j in ids)
