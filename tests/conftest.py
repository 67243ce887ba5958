"""Shared fixtures: the hand-built SUMO cases, made once per test session."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

import constructed  # noqa: E402  (the test helper module next to this file)

CASES = ["clean", "rear_end", "pedestrian", "red_light", "stop_sign", "signalized"]


@pytest.fixture(scope="session")
def constructed_cases(tmp_path_factory) -> dict[str, Path]:
    """name -> .sumocfg of each constructed case."""
    root = tmp_path_factory.mktemp("constructed")
    return {name: getattr(constructed, name)(root / name) for name in CASES}
