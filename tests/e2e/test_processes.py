"""Processes (issue 12): pool workers die with their parent, and stopping an API run ends its whole group."""

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from test_api import KEY, make_api

from leapad_service.api.runs import _group_members

pytestmark = pytest.mark.sumo


def children_of(pid: int) -> list[int]:
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid and fields[0] != "Z":
                out.append(int(entry.name))
    return out


def descendants_of(pid: int) -> list[int]:
    """Children, grandchildren, ...: pool workers are forked by the fork server, a child of the pool's owner."""
    found, todo = [], [pid]
    while todo:
        kids = children_of(todo.pop())
        found += kids
        todo += kids
    return found


def alive(pids) -> list[int]:
    left = []
    for pid in pids:
        try:
            state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except OSError:
            continue
        if state != "Z":
            left.append(pid)
    return left


def wait_until(check, timeout=60.0):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if check():
            return True
        time.sleep(0.2)
    return False


@pytest.fixture
def long_episodes(constructed_cases, tmp_path, monkeypatch) -> list[str]:
    """Two cases whose episodes run until the test ends them: the rules stop at a light that stays red, with no
    blocked limit, no route timeout and no SUMO teleport to end the wait. (An idle ego completes its route in
    about a second of wall time on an idle machine, often before the pool can be seen.)"""
    monkeypatch.setenv("LEAPAD_SCORING__BLOCKED_TIME_S", "100000")
    monkeypatch.setenv("LEAPAD_SCORING__TIMEOUT_BASE_S", "100000")
    monkeypatch.setenv("LEAPAD_TIME_TO_TELEPORT_S", "-1")
    cases = []
    for name in ("a", "b"):
        shutil.copytree(constructed_cases["red_light"].parent, tmp_path / "cases" / name)
        cases.append(str(tmp_path / "cases" / name / "case.sumocfg"))
    return cases


@pytest.mark.slow
def test_killing_eval_with_sigkill_leaves_no_worker(tmp_path, long_episodes):
    cases = long_episodes
    log = tmp_path / "eval.log"
    with log.open("wb") as sink:
        proc = subprocess.Popen([sys.executable, "-m", "leapad_service.cli", "eval", *cases, "--agent", "analytic",
                                 "--workers", "2", "--out", str(tmp_path / "out")],
                                stdout=sink, stderr=subprocess.STDOUT)
    # the resource tracker, the fork server and its 2 workers
    started = wait_until(lambda: len(descendants_of(proc.pid)) >= 4 or proc.poll() is not None, timeout=120)
    assert started and proc.poll() is None, (
        f"the pool never started (exit code {proc.poll()}, processes below it {descendants_of(proc.pid)}):\n"
        + log.read_text(errors="replace")[-3000:])
    kids = descendants_of(proc.pid)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert wait_until(lambda: not alive(kids), timeout=20), f"left behind: {alive(kids)}"


def test_stopping_an_api_run_ends_every_process_even_after_a_restart(tmp_path, long_episodes):
    api = make_api(tmp_path, roots=[tmp_path / "cases"])
    run = api.post("/v1/runs", json={"cases": long_episodes, "agent": "analytic", "workers": 2}, headers=KEY).json()
    pid = api.app.state.leapad.runs._row(run["id"]).pid
    assert wait_until(lambda: len(children_of(pid)) >= 2), "the run's pool never started"
    restarted = make_api(tmp_path, roots=[tmp_path / "cases"])
    assert restarted.get(f"/v1/runs/{run['id']}").json()["status"] == "running"
    stopped = restarted.post(f"/v1/runs/{run['id']}/stop", headers=KEY).json()
    assert stopped["status"] == "stopped"
    api.app.state.leapad.runs._procs[run["id"]].wait(timeout=10)  # the old app's child: reap it
    assert wait_until(lambda: not _group_members(pid), timeout=20), f"left behind: {_group_members(pid)}"
