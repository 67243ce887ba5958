"""The bank's integrity (issue 12): the search index follows the database across processes and restarts, and a
truncated, empty or corrupt bank file is refused with a clear message."""

import multiprocessing
import subprocess
import sys

import pytest

from leapad_service.config import MemorySettings
from leapad_service.memory.bank import MemoryBank
from leapad_service.memory.db import BankFileError
from leapad_service.memory.encoders import WordLlamaEncoder
from leapad_service.schemas import MemorySampleIn

ROUNDS = 6


def smp(tag, i):
    return MemorySampleIn(scene_text=f"scene {tag} {i}", caption=f"car, ego lane, {tag} {i}m", reasoning="r",
                          decision="DC", town=tag)


def _writer(url, tag, barrier, rounds):
    # its own index file, like a CLI process next to the API
    bank = MemoryBank(MemorySettings(url=url, index_path=url.removeprefix("sqlite:///") + f".{tag}.faiss"))
    mine = []
    for r in range(rounds):
        mine += bank.add([smp(tag, 10 * r + j) for j in range(5)])
        bank.withdraw(mine[-5:-3])
        if r % 2:
            bank.restore(mine[-10:-8])
            bank.delete(mine[-1:])
        barrier.wait(timeout=120)  # round done
        barrier.wait(timeout=120)  # the searcher has checked
    bank.close()


@pytest.fixture(scope="module")
def encoder():
    return WordLlamaEncoder()


@pytest.mark.slow
def test_index_ids_equal_active_rows_with_two_writer_processes(tmp_path, encoder):
    url = f"sqlite:///{tmp_path / 'shared.db'}"
    searcher = MemoryBank(MemorySettings(url=url, refresh_s=3600), encoder)  # it never polls: only writes sync
    ctx = multiprocessing.get_context("spawn")
    barrier = ctx.Barrier(3)
    writers = [ctx.Process(target=_writer, args=(url, tag, barrier, ROUNDS)) for tag in ("a", "b")]
    for w in writers:
        w.start()
    try:
        for r in range(ROUNDS):
            barrier.wait(timeout=180)
            searcher.add([smp("s", r)])  # its own write must not hide the others' (the stale-index bug)
            assert searcher.cache.ids() == searcher.active_ids(), f"round {r}"
            if r % 2:
                searcher.refresh(force=True)
                assert searcher.cache.ids() == searcher.active_ids(), f"round {r} after a refresh"
            barrier.wait(timeout=180)
    finally:
        for w in writers:
            w.join(timeout=120)
    assert all(w.exitcode == 0 for w in writers)
    searcher.refresh(force=True)
    active = searcher.active_ids()
    assert searcher.cache.ids() == active and searcher.stats()["index"]["vectors"] == len(active)
    searcher.close()
    reopened = MemoryBank(MemorySettings(url=url), encoder)  # after a restart, from the saved file
    assert reopened.cache.ids() == reopened.active_ids()


def test_withdrawn_by_another_process_is_not_found_after_an_own_write(tmp_path, encoder):
    url = f"sqlite:///{tmp_path / 'bank.db'}"
    api = MemoryBank(MemorySettings(url=url, refresh_s=3600), encoder)
    [first] = api.add([smp("x", 1)])
    cli = MemoryBank(MemorySettings(url=url, index_path=str(tmp_path / "cli.faiss")), encoder)
    cli.withdraw([first])
    [imported] = cli.add([MemorySampleIn(scene_text="s", caption="pedestrian, crossing, 5-10m", reasoning="r",
                                         decision="STOP")])
    cli.close()
    api.add([smp("y", 2)])
    hits = [h.sample.id for h in api.search("car, ego lane, x 1m", k=5)]
    assert first not in hits
    assert api.search("pedestrian, crossing, 5-10m", k=1)[0].sample.id == imported
    api.close()
    again = MemoryBank(MemorySettings(url=url), encoder)
    assert again.cache.ids() == again.active_ids() and first not in again.cache.ids()


@pytest.mark.slow
def test_empty_and_truncated_bank_files_are_refused(tmp_path, encoder):
    empty = tmp_path / "empty.db"
    empty.touch()
    with pytest.raises(BankFileError, match="empty file"):
        MemoryBank(MemorySettings(url=f"sqlite:///{empty}"), encoder)
    assert empty.stat().st_size == 0  # nothing written over it
    good = tmp_path / "good.db"
    bank = MemoryBank(MemorySettings(url=f"sqlite:///{good}"), encoder)
    bank.add([smp("t", i) for i in range(200)])
    bank.close()
    data = good.read_bytes()
    half = tmp_path / "half.db"
    half.write_bytes(data[: len(data) // 2])
    with pytest.raises(BankFileError, match="leapad db check"):
        MemoryBank(MemorySettings(url=f"sqlite:///{half}"), encoder)
    junk = tmp_path / "junk.db"
    junk.write_bytes(b"this is not a database" * 100)
    with pytest.raises(BankFileError, match="not a SQLite database"):
        MemoryBank(MemorySettings(url=f"sqlite:///{junk}"), encoder)

    def check(path):
        return subprocess.run([sys.executable, "-m", "leapad_service.cli", "db", "check", "--memory",
                               f"sqlite:///{path}"], capture_output=True, text=True, timeout=120)

    ok = check(good)
    assert ok.returncode == 0 and "integrity ok" in ok.stdout and "200 vectors for 200 active" in ok.stdout
    for bad in (empty, half, junk):
        out = check(bad)
        assert out.returncode == 1 and "BAD" in out.stderr and "Traceback" not in out.stderr
    stats = subprocess.run([sys.executable, "-m", "leapad_service.cli", "memory", "stats", "--memory",
                            f"sqlite:///{empty}"], capture_output=True, text=True, timeout=120)
    assert stats.returncode != 0 and "empty file" in stats.stderr and "Traceback" not in stats.stderr


def test_opening_the_bank_again_keeps_this_process_locks(tmp_path):
    """Each reflection job opens the bank that this process (and the workers) already have open. Reading the
    file's header with open()/close() dropped this process's POSIX locks on it, so a worker closing its last
    connection took itself for the last user and deleted the WAL index under the open bank."""
    from sqlalchemy import text

    from leapad_service.memory.db import BankDatabase

    path = tmp_path / "b.db"
    url = f"sqlite:///{path}"
    mine = BankDatabase(url)
    with mine.engine.begin() as c:
        c.execute(text("CREATE TABLE t (x INTEGER)"))
        c.execute(text("INSERT INTO t VALUES (1)"))
    BankDatabase(url).dispose()  # what every job does
    other = ("import sqlite3, sys; c = sqlite3.connect(sys.argv[1]); c.execute('PRAGMA journal_mode=WAL'); "
             "c.execute('INSERT INTO t VALUES (2)'); c.commit(); c.close()")
    subprocess.run([sys.executable, "-c", other, str(path)], check=True, timeout=60)
    # it saw this process's connection: the last one to close is still ours
    assert (tmp_path / "b.db-shm").exists() and (tmp_path / "b.db-wal").exists()
    with mine.engine.begin() as c:
        c.execute(text("INSERT INTO t VALUES (3)"))
    with mine.engine.connect() as c:
        assert [r[0] for r in c.execute(text("SELECT x FROM t ORDER BY x"))] == [1, 2, 3]
    mine.dispose()


@pytest.mark.parametrize("name", ["q?mode=memory.db", "hash#x.db", "pct%20.db", "dir"])
def test_the_header_check_takes_the_path_as_a_file_not_as_uri_options(tmp_path, name):
    """The header is read through a SQLite URI: '?', '#' and '%' in a file name must not become URI options."""
    from leapad_service.memory.db import check_sqlite_file

    path = tmp_path / name
    if name == "dir":
        path.mkdir()
        with pytest.raises(BankFileError, match="cannot be"):
            check_sqlite_file(path)
        return
    path.write_bytes(b"not a database at all" * 50)
    with pytest.raises(BankFileError, match="not a SQLite database"):
        check_sqlite_file(path)
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]  # nothing created beside it
