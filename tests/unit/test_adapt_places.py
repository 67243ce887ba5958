"""The continual-learning experiment on any place: which cases are evaluated, which give memory, which town
the training-town memory must not hold."""

from __future__ import annotations

import pytest

from leapad_service.pipelines.unseen_place import OverlappingCasesError, place_cases


def _case(path):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("<configuration/>\n")
    return path


def test_memory_cases_may_not_be_evaluated(tmp_path):
    a = _case(tmp_path / "city" / "r1.sumocfg")
    _case(tmp_path / "city" / "r2.sumocfg")
    with pytest.raises(OverlappingCasesError, match="both evaluated and driven for memory"):
        place_cases([str(a)], [str(tmp_path / "city")], None)


def test_the_excluded_town_is_the_evaluated_cases_town(tmp_path):
    a = _case(tmp_path / "city" / "r1.sumocfg")
    b = _case(tmp_path / "city" / "r2.sumocfg")
    place = place_cases([str(a)], [str(b)], None)
    assert (place.cases, place.memory_cases, place.town) == ([a.as_posix()], [b.as_posix()], "city")


def test_no_town_is_excluded_when_the_evaluated_cases_span_several(tmp_path):
    a = _case(tmp_path / "one" / "r1.sumocfg")
    b = _case(tmp_path / "two" / "r1.sumocfg")
    m = _case(tmp_path / "one" / "r2.sumocfg")
    assert place_cases([str(a), str(b)], [str(m)], None).town is None
    assert place_cases([str(a), str(b)], [str(m)], "one").town == "one"


def test_the_defaults_are_the_test_towns_short_and_long_routes():
    place = place_cases(None, None, None)
    assert place.town == "grid_signals"
    assert place.cases and all("/short/" in c for c in place.cases)
    assert place.memory_cases and all("/long/" in c for c in place.memory_cases)


def test_without_reflection_there_is_no_row_c():
    from leapad_service.config import Settings
    from leapad_service.evaluation.adapt import adapt_conditions

    base = Settings()
    labels = [c.label for c in adapt_conditions(base, "heuristic", "city", "sqlite:///b.db", None, 3)]
    assert labels == ["model alone (0 shots)", "(a) training-town memory", "(b) + this town's other routes"]
    rows = adapt_conditions(base, "heuristic", "city", "sqlite:///b.db", "sqlite:///c.db", 3)
    assert rows[-1].label == "(c) + reflection corrections" and rows[-1].settings.memory.url == "sqlite:///c.db"
    assert rows[1].settings.heuristic.exclude_town == "city" and rows[2].settings.heuristic.exclude_town is None
