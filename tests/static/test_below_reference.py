"""scripts/below_reference.py: the routes-below table of a results page is what the script computes from the
committed runs, and a condition that is not there is named."""

import importlib.util
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "docs" / "results" / "data" / "adapt-berlin-acc0da3"


def _script():
    spec = importlib.util.spec_from_file_location("below_reference", ROOT / "scripts" / "below_reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_committed_table_is_what_the_script_computes_from_the_runs():
    records, below = _script().below_reference(DATA, "analytic-process-reference", "a-training-town-memory")
    assert records == json.loads((DATA / "below_reference.json").read_text())
    assert len(below) == 7 and all(r["routes_below"] == 7 for r in records)
    reference = next(r for r in records if r["condition"] == "analytic-process-reference")
    assert reference["ds_below"] == 100.0  # the teacher completes every route the base fell short on


def test_a_condition_that_is_not_there_is_named():
    with pytest.raises(SystemExit, match="no condition 'nobody'"):
        _script().below_reference(DATA, "nobody", "a-training-town-memory")
