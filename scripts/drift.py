#!/usr/bin/env python3
"""Dependency drift: what a user would get today without the lock, and whether the project still works on it.

Installs the newest versions that pyproject.toml's ranges allow (every extra) into a scratch venv, lists each
package whose version moved against ``lock/test.txt``, then runs the unit and static tests and the demo's first
steps on one case each (accumulate, train, a heuristic eval) on those versions. Exit code 0: the newest allowed
versions pass; 1: something failed on them (a breaking release: bound it in pyproject.toml, then
``scripts/lock.sh``); 2: the scratch install itself failed.

    python3 scripts/drift.py [--venv DIR] [--skip-tests]
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
_PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s;\\]+)")


def canonical(name: str) -> str:
    """A package name as pip compares them (PEP 503)."""
    return re.sub(r"[-_.]+", "-", name).lower()


def pins(text: str) -> dict[str, str]:
    """``name -> version`` of every ``name==version`` line in a lock or ``pip freeze`` output."""
    return {canonical(m.group(1)): m.group(2) for line in text.splitlines() if (m := _PIN.match(line.strip()))}


def drift(locked: dict[str, str], newest: dict[str, str]) -> list[tuple[str, str, str]]:
    """``(package, locked, newest)`` for every package whose version differs or that only one side has."""
    names = sorted(set(locked) | set(newest))
    return [(n, locked.get(n, "-"), newest.get(n, "-")) for n in names if locked.get(n) != newest.get(n)]


def _run(cmd: list[str], cwd: Path = ROOT) -> bool:
    print("$", " ".join(cmd), flush=True)
    return subprocess.run(cmd, cwd=cwd).returncode == 0


def demo_steps(venv: Path, work: Path) -> bool:
    """The demo's first steps on one case each, in ``work``: the Analytic Process fills a bank, System I is
    distilled from it and drives the test town's first route."""
    leapad, bank = str(venv / "bin/leapad"), f"sqlite:///{work / 'bank.db'}"
    towns = ROOT / "sumo_scenarios/towns"
    return (_run([leapad, "accumulate", str(towns / "arterial_stop/short/00.sumocfg"), "--memory", bank,
                  "--out", str(work / "accumulate")])
            and _run([leapad, "train", "--memory", bank, "--out", str(work / "model"), "--epochs", "1"])
            and _run([leapad, "eval", str(towns / "grid_signals/short/00.sumocfg"), "--agent", "heuristic",
                      "--model", str(work / "model"), "--memory", bank, "--out", str(work / "heuristic")]))


def main(argv: list[str] | None = None) -> int:
    """Run the drift check; see the module docstring for the exit codes."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--venv", type=Path, help="scratch venv to create or reuse (default: a temporary one)")
    parser.add_argument("--skip-tests", action="store_true", help="only list what moved")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="leapad-drift-") as tmp:
        venv = args.venv or Path(tmp) / "venv"
        if not (_run([sys.executable, "-m", "venv", str(venv)])
                and _run([str(venv / "bin/pip"), "install", "-q", "--upgrade", "--upgrade-strategy", "eager",
                          "-e", f"{ROOT}[test,lm,scale,docs]"])):
            return 2
        # --all: setuptools and wheel are locked too (they build the project); pip itself is not
        freeze = subprocess.run([str(venv / "bin/pip"), "freeze", "--all"], capture_output=True, text=True).stdout
        newest = {k: v for k, v in pins(freeze).items() if k != "pip"}
        moved = drift(pins((ROOT / "lock/test.txt").read_text()), newest)
        print(f"\n{len(moved)} packages differ from lock/test.txt" + (":" if moved else ""))
        for name, old, new in moved:
            print(f"  {name:32} locked {old:16} newest allowed {new}")
        if args.skip_tests:
            return 0
        ok = _run([str(venv / "bin/python"), "-m", "pytest", "-q", "-m", "not slow", "tests/unit", "tests/static"])
        ok = demo_steps(venv, Path(tmp) / "demo") and ok
        print("\nthe newest allowed versions " + ("pass" if ok else "FAIL: bound the release that broke it in "
                                                   "pyproject.toml, then run scripts/lock.sh"))
        return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
