"""Static checks run in the suite: ruff over the code, the scenario builder, tests and benchmarks, and mypy:
--strict over the whole package, plain over the scenario builder (pyproject.toml)."""

from __future__ import annotations

import subprocess
import sys

import pytest
from repo_paths import ROOT


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True, text=True, timeout=300)


def test_ruff_finds_nothing():
    out = _run("ruff", "check", "--no-cache", "leapad_service", "sumo_scenarios", "tests", "benchmarks")
    assert out.returncode == 0, out.stdout + out.stderr


@pytest.mark.slow
def test_mypy_passes_strict_on_the_package_and_plain_on_the_scenario_builder():
    """One mypy run (issues 13 and 30): ``--strict`` over every package, api and cli included, with pyproject's
    overrides holding the scenario builder the wheel ships, sumo_scenarios/ (its scripts import builder/ and
    realworld_inputs as top-level modules, as mypy reads a folder without __init__.py), to plain mypy. The
    untyped libraries (SUMO's, wordllama, diskcache, ...) are Any to it, and a Hugging Face model or tokenizer is
    Any where learning/ passes one: see [tool.mypy] in pyproject.toml. One run, not two, because a cold run over
    186 modules takes a minute or two on two cores; the cache is mypy's own default, .mypy_cache, which `mypy
    --strict leapad_service sumo_scenarios` at the command line shares."""
    out = _run("mypy", "--strict", "--cache-dir", str(ROOT / ".mypy_cache"), "leapad_service", "sumo_scenarios")
    assert out.returncode == 0, out.stdout + out.stderr
