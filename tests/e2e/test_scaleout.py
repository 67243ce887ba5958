"""Scale-out: the Ray executor against a local Ray, the memory bank on a real PostgreSQL server and the
reflection queue on a real Redis server (both started here from Debian's packages; skipped without them)."""

import glob
import os
import shutil
import socket
import subprocess
import tempfile
import time
from pathlib import Path

import pytest
from events import an_event_for_api

from leapad_service.config import MemorySettings, Settings
from leapad_service.evaluation.accumulate import accumulate
from leapad_service.evaluation.evaluate import evaluate
from leapad_service.jobs.queue import EmbeddedWorker, enqueue
from leapad_service.jobs.store import JobStore
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.schemas import MemorySampleIn

pytestmark = pytest.mark.slow

PG_BIN = sorted(glob.glob("/usr/lib/postgresql/*/bin"))
REDIS = shutil.which("redis-server")


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


@pytest.mark.sumo
def test_ray_executor_gives_the_local_results(constructed_cases, tmp_path):
    cases = [str(constructed_cases[c]) for c in ("signalized", "stop_sign", "pedestrian", "red_light")]
    settings = Settings(scoring={"blocked_time_s": 30.0})
    local, _ = evaluate(cases, "analytic", tmp_path / "local", settings, workers=2, seed=5, progress=False)
    ray, summary = evaluate(cases, "analytic", tmp_path / "ray", settings, workers=2, seed=5, progress=False,
                            executor="ray")
    assert summary.scored == len(cases)
    for a, b in zip(local.ordered(), ray.ordered()):
        assert (a.case, a.ds, a.rc, a.decisions, a.sim_time_s) == (b.case, b.ds, b.rc, b.decisions, b.sim_time_s)
        assert a.infractions == b.infractions
    assert (tmp_path / "ray" / "results.json").exists() and any((tmp_path / "ray" / "frames").iterdir())


@pytest.fixture(scope="module")
def postgres():
    if not PG_BIN or os.geteuid() != 0 or not shutil.which("runuser"):
        pytest.skip("PostgreSQL server binaries (Debian's postgresql) are not installed")
    bindir = PG_BIN[-1]
    root = Path(tempfile.mkdtemp(prefix="leapad-pg-", dir="/tmp"))
    os.chmod(root, 0o777)
    data = root / "data"
    as_pg = ["runuser", "-u", "postgres", "--"]
    subprocess.run([*as_pg, f"{bindir}/initdb", "-D", str(data), "-A", "trust", "-U", "postgres"], check=True,
                   capture_output=True)
    port = free_port()
    subprocess.run([*as_pg, f"{bindir}/pg_ctl", "-D", str(data), "-w", "-l", str(root / "log"), "-o",
                    f"-p {port} -k {root} -c listen_addresses=127.0.0.1", "start"], check=True, capture_output=True)
    yield f"postgresql+psycopg://postgres@127.0.0.1:{port}/postgres"
    subprocess.run([*as_pg, f"{bindir}/pg_ctl", "-D", str(data), "-m", "fast", "stop"], capture_output=True)
    shutil.rmtree(root, ignore_errors=True)


def test_memory_bank_and_jobs_on_postgresql(postgres, tmp_path):
    cfg = MemorySettings(url=postgres, index_path=str(tmp_path / "pg.faiss"))
    bank = MemoryBank(cfg)
    ids = bank.add([MemorySampleIn(scene_text=f"s{i}", caption=c, reasoning="r", decision=d, town="t",
                                   dedup_key=f"pg{i}")
                    for i, (c, d) in enumerate([("car, ego lane, 5-10m", "STOP"), ("no critical objects", "AC"),
                                                ("red traffic light, ego lane, 20-40m", "STOP")])])
    assert bank.add([MemorySampleIn(scene_text="s0", caption="x", reasoning="r", decision="AC", dedup_key="pg0")]) \
        == [ids[0]]
    assert bank.search("car, ego lane, 5-10m", k=1)[0].sample.id == ids[0]
    assert bank.withdraw([ids[0]]) == 1 and bank.count() == 2
    other = MemoryBank(MemorySettings(url=postgres, index_path=str(tmp_path / "other.faiss")))  # a second node
    assert other.count(SampleFilter(include_withdrawn=True)) == 3
    assert ids[0] not in [h.sample.id for h in other.search("car, ego lane, 5-10m", k=3)]
    job_id, new = JobStore(bank).submit(an_event_for_api())
    assert new and JobStore(other).get(job_id).status == "queued"


@pytest.mark.sumo
def test_parallel_accumulation_into_postgresql_loses_and_duplicates_nothing(postgres, constructed_cases, tmp_path):
    bank = MemoryBank(MemorySettings(url=postgres, index_path=str(tmp_path / "acc.faiss")))
    cases = [str(constructed_cases[c]) for c in ("signalized", "stop_sign", "pedestrian")]
    before = bank.count(SampleFilter(include_withdrawn=True))
    _, added = accumulate(cases, bank, Settings(), tmp_path / "a", run_id="pg-run", workers=2, progress=False)
    _, again = accumulate(cases, bank, Settings(), tmp_path / "b", run_id="pg-run", workers=2, progress=False)
    assert added > 20 and again == 0
    assert bank.count(SampleFilter(include_withdrawn=True, run_id="pg-run")) == added
    assert bank.count(SampleFilter(include_withdrawn=True)) == before + added


@pytest.fixture(scope="module")
def redis_url():
    if not REDIS:
        pytest.skip("redis-server (Debian's redis-server) is not installed")
    port = free_port()
    proc = subprocess.Popen([REDIS, "--port", str(port), "--bind", "127.0.0.1", "--save", "", "--appendonly", "no"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(0.5)
    yield f"redis://127.0.0.1:{port}/0"
    proc.terminate()
    proc.wait(timeout=10)


def test_reflection_queue_on_redis(redis_url, tmp_path):
    settings = Settings(memory={"url": f"sqlite:///{tmp_path / 'bank.db'}"},
                        reflection={"queue": "redis", "redis_url": redis_url})
    bank = MemoryBank(settings.memory)
    store = JobStore(bank)
    with EmbeddedWorker(settings) as consumer:
        [job_id] = enqueue([an_event_for_api()], settings, bank)
        counts = consumer.drain(store, timeout_s=60)
    assert counts["done"] == 1 and store.get(job_id).result["corrections"] > 0
