"""The fast lane's warning: which tests took too long unmarked (tests/slow_lane.py)."""

from __future__ import annotations

from slow_lane import slow_offenders


def test_a_test_over_the_threshold_and_unmarked_is_an_offender_slowest_first():
    runs = [("a", 3.0, False), ("b", 9.0, False), ("c", 1.0, False)]
    assert slow_offenders(runs, threshold=2.0) == [("b", 9.0), ("a", 3.0)]


def test_setup_call_and_teardown_are_summed():
    assert slow_offenders([("a", 1.5, False), ("a", 1.0, False), ("a", 0.1, False)], threshold=2.0) == [("a", 2.6)]


def test_a_test_marked_slow_is_no_offender_in_any_phase():
    assert slow_offenders([("a", 0.1, False), ("a", 30.0, True)], threshold=2.0) == []


def test_at_the_threshold_is_not_over_it():
    assert slow_offenders([("a", 2.0, False)], threshold=2.0) == []
