"""Static checks run in the suite: ruff over the code, the scenario builder, tests and benchmarks, mypy over the
whole package and the scenario builder, and mypy --strict over the lower layers (all configured in pyproject.toml)."""

from __future__ import annotations

import subprocess
import sys

from repo_paths import ROOT


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True, text=True, timeout=300)


def test_ruff_finds_nothing():
    out = _run("ruff", "check", "--no-cache", "leapad_service", "sumo_scenarios", "tests", "benchmarks")
    assert out.returncode == 0, out.stdout + out.stderr


#: the modules held to ``mypy --strict`` (issues 13 and 30). Each imports only from the layers below it
#: (import-linter's contracts); mypy follows those imports and reports their errors under --strict too (so
#: perception_models and resources are held as well), with no per-module setting to silence another package.
#: The untyped libraries (SUMO's, wordllama, diskcache) are Any to it, and a Hugging Face model or tokenizer is Any
#: where learning/ passes one: see [tool.mypy] in pyproject.toml.
STRICT = ["leapad_service/__init__.py", "leapad_service/schemas.py", "leapad_service/config.py",
          "leapad_service/errors.py", "leapad_service/logs.py", "leapad_service/metrics_models.py",
          "leapad_service/sim", "leapad_service/memory", "leapad_service/chat_format", "leapad_service/agents",
          "leapad_service/perception", "leapad_service/decision", "leapad_service/learning", "leapad_service/jobs",
          "leapad_service/evaluation", "leapad_service/services", "leapad_service/pipelines", "leapad_service/dashboard"]


def test_mypy_strict_passes_on_the_lower_layers():
    # a cache of its own beside the plain run's (the options differ): cold, the strict list takes a minute or two
    out = _run("mypy", "--strict", "--cache-dir", str(ROOT / ".mypy_cache" / "strict"), *STRICT)
    assert out.returncode == 0, out.stdout + out.stderr


def test_mypy_passes_on_the_whole_package():
    """Plain mypy (pyproject's [tool.mypy]) over every module of the package and over the scenario builder the
    wheel ships, sumo_scenarios/ (its scripts import builder/ and realworld_inputs as top-level modules, as mypy
    reads a folder without __init__.py) (issue 30). Its cache is mypy's own default, .mypy_cache at the root,
    which `mypy leapad_service` at the command line shares: a cold run takes a minute or two, a warm one seconds."""
    out = _run("mypy", "--cache-dir", str(ROOT / ".mypy_cache"), "leapad_service", "sumo_scenarios")
    assert out.returncode == 0, out.stdout + out.stderr
