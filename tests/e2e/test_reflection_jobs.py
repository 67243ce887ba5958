"""Reflection jobs on the durable queue: one job per accident, idempotent, survives a killed worker, fails cleanly."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from events import event, hist
from openai_stub import OpenAIStub
from pydantic import SecretStr

from leapad_service.config import Settings
from leapad_service.jobs.queue import EmbeddedWorker, enqueue
from leapad_service.jobs.store import JobStatus, JobStore
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.schemas import SampleSource

REPLY = "## Key frame\n5.0\n## Reasoning\nThe car ahead had stopped; I should have braked.\n## Decision\nSTOP"


def settings_for(tmp_path, **reflection):
    return Settings(memory={"url": f"sqlite:///{tmp_path / 'bank.db'}"},
                    reflection={"queue_path": str(tmp_path / "queue.db"), "retry_delay_s": 0.1, **reflection})


def an_event():
    return event(hist([(8.0, 100.0 - 8.0 * (9 - i)) for i in range(10)]))


def wait_for(store, job_id, status, timeout=60):
    deadline = time.time() + timeout
    while time.time() < deadline:
        row = store.get(job_id)
        if row is not None and row.status == status:
            return row
        time.sleep(0.1)
    raise AssertionError(f"job {job_id} never reached {status}: {store.get(job_id).status}")


@pytest.mark.slow
@pytest.mark.sumo
def test_eval_reflects_on_each_accident_once(constructed_cases, tmp_path):
    env = {**os.environ, "LEAPAD_PERCEPTION__RANGE_M": "6", "LEAPAD_REFLECTION__QUEUE_PATH": str(tmp_path / "q.db")}
    url = f"sqlite:///{tmp_path / 'bank.db'}"
    cmd = [sys.executable, "-m", "leapad_service.cli", "eval", str(constructed_cases["rear_end"]), "--agent",
           "analytic", "--out", str(tmp_path / "out"), "--memory", url, "--reflect"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300, env=env)
    assert proc.returncode == 0, proc.stderr
    assert "'done': 1" in proc.stdout and "'failed': 0" in proc.stdout
    bank = MemoryBank(Settings(memory={"url": url}).memory)
    jobs = JobStore(bank).list()
    assert len(jobs) == 1 and jobs[0].status == "done" and jobs[0].attempts == 1
    history = jobs[0].event["history"]
    assert len(history) == 10 and jobs[0].event["infraction"]["other_id"] == "lead"
    samples = list(bank.iter_samples(SampleFilter(source=SampleSource.REFLECTION)))
    assert samples and len(samples) == jobs[0].result["corrections"]
    assert all(s.job_id == jobs[0].id and s.decision.value == "STOP" for s in samples)
    # the same run again (same run id, same seed): the same event, the same job, nothing new
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300, env=env)
    assert proc.returncode == 0, proc.stderr
    assert len(JobStore(bank).list()) == 1
    assert bank.count(SampleFilter(source=SampleSource.REFLECTION)) == len(samples)


def test_submitting_an_event_twice_is_one_job(tmp_path):
    s = settings_for(tmp_path)
    bank = MemoryBank(s.memory)
    ev = an_event()
    assert enqueue([ev], s, bank) == enqueue([ev], s, bank)
    assert JobStore(bank).counts()["queued"] == 1


@pytest.mark.slow
def test_killing_the_worker_mid_job_loses_nothing_and_duplicates_nothing(tmp_path):
    with OpenAIStub([("sleep", 4.0, REPLY), ("reply", REPLY)]) as stub:
        s = settings_for(tmp_path, backend="llm")
        s = s.model_copy(update={"analytic": s.analytic.model_copy(update={
            "llm": s.analytic.llm.model_copy(update={"base_url": stub.base_url, "timeout_s": 30.0})})})
        bank = MemoryBank(s.memory)
        store = JobStore(bank)
        [job_id] = enqueue([an_event()], s, bank)
        env = {**os.environ, "LEAPAD_MEMORY__URL": s.memory.url, "LEAPAD_REFLECTION__QUEUE_PATH": s.reflection.queue_path,
               "LEAPAD_REFLECTION__BACKEND": "llm", "LEAPAD_ANALYTIC__LLM__BASE_URL": stub.base_url}
        worker = [sys.executable, "-m", "leapad_service.cli", "worker"]
        first = subprocess.Popen(worker, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wait_for(store, job_id, "running")
        os.kill(first.pid, signal.SIGKILL)
        first.wait()
        assert store.get(job_id).status == "running"
        second = subprocess.Popen(worker, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            row = wait_for(store, job_id, "done")
        finally:
            second.send_signal(signal.SIGINT)
            second.wait(timeout=30)
    assert row.attempts == 2 and row.result["key_frame"] == 5.0
    samples = list(bank.iter_samples(SampleFilter(source=SampleSource.REFLECTION)))
    assert len(samples) == 1 and samples[0].corrects_time == 5.0 and "braked" in samples[0].reasoning


def test_a_job_that_keeps_failing_ends_failed_with_its_error(tmp_path):
    s = settings_for(tmp_path, backend="llm", retries=1)
    s = s.model_copy(update={"analytic": s.analytic.model_copy(update={
        "llm": s.analytic.llm.model_copy(update={"base_url": "http://127.0.0.1:9/v1", "retries": 0,
                                                 "timeout_s": 1.0})})})
    bank = MemoryBank(s.memory)
    store = JobStore(bank)
    with EmbeddedWorker(s) as consumer:
        [job_id] = enqueue([an_event()], s, bank)
        counts = consumer.drain(store, timeout_s=60)
    row = store.get(job_id)
    assert counts["failed"] == 1 and row.status == JobStatus.FAILED.value and row.attempts == 2
    assert "chat completion failed" in row.error
    assert bank.count(SampleFilter(source=SampleSource.REFLECTION)) == 0
    assert json.loads(json.dumps(row.event))["infraction"]["type"] == "collision_vehicle"


def test_the_worker_sends_its_own_api_key_and_payloads_carry_no_secret(tmp_path, monkeypatch):
    with OpenAIStub([("reply", REPLY)]) as stub:
        monkeypatch.setenv("LEAPAD_ANALYTIC__LLM__API_KEY", "the-real-key")
        s = settings_for(tmp_path, backend="llm")
        s = s.model_copy(update={"analytic": s.analytic.model_copy(update={"llm": s.analytic.llm.model_copy(
            update={"base_url": stub.base_url, "api_key": SecretStr("the-real-key")})})})
        from leapad_service.jobs.queue import get_queue, public_settings

        payload = public_settings(s)
        assert "the-real-key" not in payload and "*****" not in payload
        bank = MemoryBank(s.memory)
        store = JobStore(bank)
        with EmbeddedWorker(s) as consumer:
            [job_id] = enqueue([an_event()], s, bank)
            consumer.drain(store, timeout_s=60)
        huey, _ = get_queue(s)
        assert "the-real-key" not in str(huey.storage.enqueued_items())
    assert store.get(job_id).status == "done", store.get(job_id).error
    assert stub.headers and {h["Authorization"] for h in stub.headers} == {"Bearer the-real-key"}
