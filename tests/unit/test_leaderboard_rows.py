"""Leaderboard rows on built runs: rates per km are ratios of sums over routes, the expert is SUMO's run on the same
cases and seeds, and rows sort by any column with missing values last."""

import pytest

from leapad_service.evaluation.leaderboard import COLUMNS, expert_for, leaderboard_row, render_row, sort_rows
from leapad_service.evaluation.run_sets import RunSet
from leapad_service.schemas import (
    CaseResult,
    CaseStatus,
    EndReason,
    Infraction,
    InfractionType,
    MotionMetrics,
    SSMResult,
)

HIT = Infraction(type=InfractionType.COLLISION_VEHICLE, time=5.0, penalty=0.6)


def _r(case, ds, infractions=0, conflicts=None, speed=4.0, length=1000.0, rc=100.0, seed=1, agent="a"):
    return CaseResult(case=case, case_id=case, agent=agent, seed=seed, status=CaseStatus.SCORED,
                      end_reason=EndReason.COMPLETED if rc == 100.0 else EndReason.BLOCKED, ds=ds, rc=rc,
                      is_=100.0, infractions=[HIT] * infractions, route_length_m=length,
                      ssm=None if conflicts is None else SSMResult(conflicts=conflicts),
                      motion=MotionMetrics(mean_speed=speed, speed_limit=10.0, speed_limit_ratio=speed / 10.0))


RUN = RunSet("runs/a", "analytic", [_r("r1", 100.0, conflicts=1), _r("r2", 60.0, infractions=1, conflicts=3),
                                    _r("r3", 50.0, rc=50.0, length=2000.0, conflicts=0)])


def test_a_row_carries_means_with_intervals_and_rates_per_km_driven():
    row = leaderboard_row(RUN, resamples=999)
    assert row.ds.mean == pytest.approx(70.0) and row.ds.low is not None and row.ds.n == 3
    assert row.km == pytest.approx(3.0)  # 1 + 1 + 2 km x 50 %
    assert row.infractions_per_km.mean == pytest.approx(1 / 3)
    assert row.ssm_per_km.mean == pytest.approx(4 / 3)
    assert row.success.mean == pytest.approx(100 / 3)
    assert row.speed_limit_ratio.mean == pytest.approx(0.4)
    assert row.speed_vs_expert is None
    text = render_row(row)
    assert "DS 70.0 [" in text and "SSM conflicts/km 1.33 [" in text


def test_the_expert_is_sumos_run_sharing_the_most_cases_and_seeds():
    sumo = RunSet("runs/sumo", "sumo", [_r(c, 100.0, speed=8.0, agent="sumo") for c in ("r1", "r2", "r3")])
    other_seed = RunSet("runs/sumo-s2", "sumo", [_r("r1", 100.0, seed=2, agent="sumo")])
    assert expert_for(RUN, [other_seed, sumo, RUN]) is sumo
    assert expert_for(RUN, [other_seed]) is None
    row = leaderboard_row(RUN, sumo, resamples=999)
    assert row.speed_vs_expert.mean == pytest.approx(0.5) and row.expert == "runs/sumo"


def test_rows_sort_by_any_column_with_missing_values_last():
    rows = [leaderboard_row(RunSet(name, "x", records), resamples=999) for name, records in [
        ("low", [_r("r1", 20.0)]), ("none", []), ("high", [_r("r1", 90.0, conflicts=2)])]]
    assert [r.id for r in sort_rows(rows, "ds", descending=True)] == ["high", "low", "none"]
    assert [r.id for r in sort_rows(rows, "ds", descending=False)] == ["low", "high", "none"]  # no case: no DS
    assert [r.id for r in sort_rows(rows, "ssm_per_km", descending=False)] == ["high", "low", "none"]
    assert [r.id for r in sort_rows(rows, "run", descending=False)] == ["high", "low", "none"]
    assert set(COLUMNS) >= {"ds", "rc", "is", "success", "infractions_per_km", "ssm_per_km", "speed_limit_ratio",
                            "speed_vs_expert", "latency"}
