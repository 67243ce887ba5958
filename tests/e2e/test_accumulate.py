"""Experience accumulation end to end: the Analytic Process drives real SUMO, samples land in the bank once."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from repo_paths import ROOT
from sqlalchemy import create_engine, text
from sqlalchemy.exc import OperationalError

from leapad_service.evaluation.accumulate import town_of

pytestmark = pytest.mark.sumo

HAZARDS = sorted(str(p) for p in (ROOT / "sumo_scenarios" / "hazards").glob("*/*.sumocfg"))


def accumulate(bank_url, out, *extra):
    return subprocess.Popen([sys.executable, "-m", "leapad_service.cli", "accumulate", *HAZARDS, "--memory", bank_url,
                             "--out", str(out), "--workers", "2", "--run-id", "fixed", *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def keys(db):
    # read-only: a read-write connect would create an empty file, which the bank then refuses as truncated
    with create_engine(f"sqlite:///file:{db}?mode=ro&uri=true").connect() as c:
        return sorted(r[0] for r in c.execute(text("select dedup_key from memory_samples")))


def children(pid):
    out = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True).stdout.split()
    return [int(p) for p in out]


def cmdline(pid):
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


@pytest.mark.slow
def test_accumulation_is_complete_and_survives_a_killed_worker(tmp_path):
    clean_db = tmp_path / "clean.db"
    proc = accumulate(f"sqlite:///{clean_db}", tmp_path / "clean")
    out, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err
    expected = keys(clean_db)
    assert len(expected) > 100
    assert "added" in out
    # the same run again adds nothing
    again = accumulate(f"sqlite:///{clean_db}", tmp_path / "again")
    assert again.wait(timeout=600) == 0 and keys(clean_db) == expected

    killed_db = tmp_path / "killed.db"
    proc = accumulate(f"sqlite:///{killed_db}", tmp_path / "killed")
    deadline = time.time() + 120
    victims = []
    while time.time() < deadline and not victims:
        time.sleep(0.5)
        # the pool's workers are children of multiprocessing's fork server (a resource tracker may be a
        # child too): kill one running SUMO
        victims = [w for c in children(proc.pid) if b"forkserver" in cmdline(c) for w in children(c)]
    assert victims, "no worker process found"
    os.kill(victims[0], signal.SIGKILL)
    out, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err
    assert keys(killed_db) == expected  # nothing lost, nothing twice
    doc = json.loads((tmp_path / "killed" / "results.json").read_text())
    assert doc["summary"]["scored"] == len(HAZARDS)


def test_town_of_reads_town_json_or_the_folder(tmp_path):
    assert town_of(HAZARDS[0]) == Path(HAZARDS[0]).parent.name
    grid = ROOT / "sumo_scenarios/towns/grid_signals/short/00.sumocfg"
    assert town_of(str(grid)) == "grid_signals"


@pytest.mark.slow
def test_a_rerun_after_sigkill_under_a_new_run_id_stores_nothing_twice(tmp_path):
    """Issue 12, item 7: the run id was part of the dedup key, so a rerun stored every sample again."""
    cases = HAZARDS[:3]

    def start(db, out):
        # no --run-id: every run gets a new one, as a user's rerun would
        return subprocess.Popen([sys.executable, "-m", "leapad_service.cli", "accumulate", *cases, "--memory",
                                 f"sqlite:///{db}", "--out", str(out), "--workers", "1"], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, start_new_session=True)

    clean = start(tmp_path / "clean.db", tmp_path / "clean")
    assert clean.wait(timeout=600) == 0, clean.stderr.read()
    expected = keys(tmp_path / "clean.db")
    killed_db = tmp_path / "killed.db"
    proc = start(killed_db, tmp_path / "killed")
    deadline = time.time() + 300
    while time.time() < deadline and proc.poll() is None:
        time.sleep(0.3)
        try:
            if keys(killed_db):  # the first episode's samples are stored: kill everything, no clean-up
                os.killpg(proc.pid, signal.SIGKILL)
                break
        except OperationalError:  # the database or its tables are not there yet
            continue
    proc.wait(timeout=60)
    partial = keys(killed_db)
    assert partial and set(partial) <= set(expected)
    again = start(killed_db, tmp_path / "again")
    assert again.wait(timeout=600) == 0, again.stderr.read()
    assert keys(killed_db) == expected  # nothing lost, nothing twice
