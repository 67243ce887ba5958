"""The bundled benchmark's towns: the training towns' routes, the test town's route folders, and the demo's
split of the test town into reflection and held-out routes."""

from __future__ import annotations

import json
from typing import Literal

from leapad_service.evaluation.cases import expand_cases
from leapad_service.resources import scenarios_dir

#: the town every experiment evaluates on; no training town shares its routes
TEST_TOWN = "grid_signals"


def routes_folder(town: str, length: Literal["short", "long"]) -> str:
    """The folder of a bundled town's short or long routes, as a case argument."""
    return str(scenarios_dir() / "towns" / town / length)


def training_cases() -> list[str]:
    """Short routes of every town whose town.json says it is for training."""
    dirs = [p.parent / "short" for p in sorted((scenarios_dir() / "towns").glob("*/town.json"))
            if json.loads(p.read_text()).get("role") == "train"]
    return expand_cases([str(d) for d in dirs if d.is_dir()])


def split_test_routes(cases: list[str], ids: dict[str, tuple[str, str]]) -> tuple[list[str], list[str]]:
    """(reflection routes, held-out routes): alternating in case-id order, so both halves span the town."""
    ordered = sorted(cases, key=lambda c: ids[c])
    return ordered[0::2], ordered[1::2]
