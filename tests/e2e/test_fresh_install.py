"""README command 1 as a new user runs it: a fresh venv on a clean copy of the repository, installed from the
committed run lock with no test extras, then the demo's first steps on one case each (the Analytic Process
fills a bank, System I is distilled from it and drives), so the two README commands cannot diverge again."""

from __future__ import annotations

import json
import os
import re
import subprocess
from pathlib import Path

import pytest
from repo_paths import ROOT
from test_packaging import _source_copy

pytestmark = [pytest.mark.sumo, pytest.mark.slow]

DEMO = " && .venv/bin/leapad demo"


def readme_commands() -> tuple[str, str]:
    """README command 1 and command 2: the first two ```bash blocks of the quick start, one line each."""
    blocks = ROOT.joinpath("README.md").read_text().split("```bash\n")[1:3]
    first, second = (block.split("\n```", 1)[0].strip() for block in blocks)
    return first, second


def test_readme_command_2_is_what_ci_runs():
    _, second = readme_commands()
    assert second in ROOT.joinpath(".ci/run").read_text().splitlines()


def _run(cmd: str | list[str], cwd: Path, timeout: int = 900) -> str:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("VIRTUAL_ENV", "PYTHON", "LEAPAD_"))}
    env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "").split(os.pathsep) if ".venv" not in p)
    proc = subprocess.run(cmd, shell=isinstance(cmd, str), cwd=cwd, capture_output=True, text=True, timeout=timeout,
                          env=env, executable="/bin/bash" if isinstance(cmd, str) else None)
    assert proc.returncode == 0, f"{cmd}\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc.stdout


def test_readme_command_1_installs_from_the_lock_and_the_demo_steps_run(tmp_path):
    first, _ = readme_commands()
    assert first.endswith(DEMO), first
    src = _source_copy(tmp_path / "clone")
    _run(first.removesuffix(DEMO), cwd=src)  # the install, verbatim
    venv = src / ".venv/bin"
    _run([str(venv / "pip"), "check"], cwd=src)
    def canonical(name: str) -> str:  # as pip compares names (PEP 503): freeze writes typing_extensions
        return re.sub(r"[-_.]+", "-", name).lower()

    installed = {canonical(d.split("==")[0]) for d in _run([str(venv / "pip"), "freeze"], cwd=src).split()
                 if "==" in d}
    locked = {canonical(line.split("==")[0]) for line in (src / "lock/run.txt").read_text().splitlines()
              if "==" in line and not line.startswith((" ", "#"))}
    assert locked <= installed | {"pip", "setuptools", "wheel"}
    assert not installed & {"pytest", "transformers", "playwright"}, "test extras leaked into command 1"

    leapad, bank = str(venv / "leapad"), "sqlite:///work/bank.db"
    towns = src / "sumo_scenarios/towns"
    _run([leapad, "accumulate", str(towns / "arterial_stop/short/00.sumocfg"), "--memory", bank,
          "--out", "work/accumulate"], cwd=src)
    stats = json.loads(_run([leapad, "memory", "stats", "--memory", bank], cwd=src))
    assert stats["samples"] > 10, stats
    _run([leapad, "train", "--memory", bank, "--out", "work/model", "--epochs", "1"], cwd=src)
    _run([leapad, "eval", str(towns / "grid_signals/short/00.sumocfg"), "--agent", "heuristic", "--model",
          "work/model", "--memory", bank, "--out", "work/heuristic"], cwd=src)
    (case,) = json.loads((src / "work/heuristic/results.json").read_text())["cases"]
    assert case["status"] == "scored" and case["decisions"] > 0, case
