"""Shared fixtures: the hand-built SUMO cases, made once per test session."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

import constructed  # noqa: E402  (the test helper module next to this file)
from slow_lane import SLOW_SECONDS, slow_offenders  # noqa: E402

CASES = ["clean", "rear_end", "pedestrian", "red_light", "stop_sign", "signalized"]


@pytest.fixture(scope="session")
def constructed_cases(tmp_path_factory) -> dict[str, Path]:
    """name -> .sumocfg of each constructed case."""
    root = tmp_path_factory.mktemp("constructed")
    return {name: getattr(constructed, name)(root / name) for name in CASES}


def pytest_terminal_summary(terminalreporter) -> None:
    """Name the tests that took over SLOW_SECONDS unmarked, so the fast lane stays fast as tests are added."""
    runs = [(rep.nodeid, rep.duration, "slow" in rep.keywords)
            for reports in terminalreporter.stats.values() for rep in reports if hasattr(rep, "duration")]
    offenders = slow_offenders(runs)
    if not offenders:
        return
    terminalreporter.write_sep("=", f"{len(offenders)} tests over {SLOW_SECONDS:g}s not marked slow", yellow=True)
    for nodeid, seconds in offenders:
        terminalreporter.write_line(f"{seconds:7.1f}s {nodeid}")
    terminalreporter.write_line("mark them @pytest.mark.slow: the fast lane (pytest -m \"not slow\") skips those")
