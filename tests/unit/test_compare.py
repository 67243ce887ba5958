"""`leapad compare`'s logic on built runs: records pair by case id and seed, the paired difference's interval is the
bootstrap interval of the per-route differences, outcome changes are named, and the screen shows all of it."""

import pytest

from leapad_service.evaluation.bootstrap import bootstrap_mean
from leapad_service.evaluation.compare import Change, changes_of, compare, render_comparison
from leapad_service.evaluation.results import ResultsStore, RunHeader
from leapad_service.evaluation.run_sets import RunSet, RunSetError, load_run_set
from leapad_service.schemas import (
    CaseResult,
    EndReason,
    Infraction,
    InfractionType,
    MotionMetrics,
    SSMResult,
)

HIT = Infraction(type=InfractionType.COLLISION_VEHICLE, time=5.0, penalty=0.6)


def _r(case, seed, ds, agent="a", end=EndReason.COMPLETED, hit=False, conflicts=0, speed=5.0, status="scored"):
    return CaseResult(case=f"{case}.sumocfg", case_id=case, agent=agent, seed=seed, status=status, end_reason=end,
                      ds=ds, rc=100.0 if end is EndReason.COMPLETED else ds, is_=60.0 if hit else 100.0,
                      infractions=[HIT] if hit else [], route_length_m=500.0, ssm=SSMResult(conflicts=conflicts),
                      motion=MotionMetrics(mean_speed=speed, milestones_s=[1.0 * k for k in range(1, 21)]))


A = RunSet("runs/a", "analytic", [
    _r("r1", 1, 100.0), _r("r2", 1, 100.0), _r("r3", 1, 40.0, end=EndReason.BLOCKED),
    _r("r4", 1, 60.0, hit=True, conflicts=2), _r("r5", 1, 100.0), _r("only_a", 1, 100.0),
])
B = RunSet("runs/b", "heuristic", [
    _r("r1", 1, 100.0, agent="b"), _r("r2", 1, 60.0, agent="b", hit=True, conflicts=1),
    _r("r3", 1, 100.0, agent="b"), _r("r4", 1, 30.0, agent="b", end=EndReason.BLOCKED, conflicts=1),
    _r("r5", 1, 0.0, agent="b", status="failed", end=EndReason.ERROR), _r("r1", 2, 100.0, agent="b"),
])


def test_records_pair_by_case_and_seed_only():
    cmp = compare(A, B, resamples=999)
    assert [(c.a.case_id, c.a.seed) for c in cmp.cases] == [("r1", 1), ("r2", 1), ("r3", 1), ("r4", 1)]
    assert cmp.only_a == [("only_a", 1), ("r5", 1)]  # r5 failed in B: it has no score to pair
    assert cmp.only_b == [("r1", 2)]


def test_the_paired_difference_is_the_interval_of_the_per_route_differences():
    cmp = compare(A, B, resamples=999)
    ds = next(r for r in cmp.rows if r.metric.key == "ds")
    assert ds.a.mean == pytest.approx((100 + 100 + 40 + 60) / 4)
    assert ds.diff == bootstrap_mean([0.0, -40.0, 60.0, -30.0], resamples=999)
    conflicts = next(r for r in cmp.rows if r.metric.key == "ssm_conflicts")
    assert conflicts.diff.mean == pytest.approx((0 + 1 + 0 - 1) / 4)


def test_outcome_changes_name_new_collisions_blocks_and_fixes():
    cmp = compare(A, B, resamples=999)
    assert [c.a.case_id for c in cmp.changed(Change.NEW_COLLISION)] == ["r2"]
    assert [c.a.case_id for c in cmp.changed(Change.COLLISION_GONE)] == ["r4"]
    assert [c.a.case_id for c in cmp.changed(Change.NEWLY_BLOCKED)] == ["r4"]
    assert [c.a.case_id for c in cmp.changed(Change.FIXED)] == ["r3"]
    assert [c.a.case_id for c in cmp.changed(Change.BROKEN)] == ["r2"]
    assert changes_of(A.records[0], B.records[0]) == []


def test_the_screen_shows_intervals_changes_and_only_the_routes_that_moved():
    text = render_comparison(compare(A, B, resamples=999))
    assert "A: runs/a (analytic)   B: runs/b (heuristic)" in text
    ds_line = next(line for line in text.splitlines() if line.startswith("DS [%]"))
    assert "75.0 [" in ds_line and "-2.5 [" in ds_line and "(higher is better, n=4)" in ds_line
    assert "\n  new collision (1): r2\n" in text and "\n  fixed (1): r3\n" in text
    routes = text.split("per route")[1]
    assert "r2" in routes and "r1 " not in routes  # r1 did not change
    assert "1 with the same DS and outcome not listed" in routes
    assert "r1 " in render_comparison(compare(A, B, resamples=999), all_cases=True).split("per route")[1]
    assert len(text.splitlines()) < 50  # one screen


def test_an_expert_run_adds_speed_and_time_lost_against_it():
    expert = RunSet("runs/sumo", "sumo", [_r(c, 1, 100.0, agent="sumo", speed=10.0) for c in ("r1", "r2", "r3", "r4")])
    cmp = compare(A, B, expert, resamples=999)
    ratio = next(r for r in cmp.rows if r.metric.key == "speed_vs_expert")
    assert ratio.a.mean == pytest.approx(0.5) and ratio.diff.mean == pytest.approx(0.0)
    lost = next(r for r in cmp.rows if r.metric.key == "time_lost_s")
    assert lost.a.mean == 0.0 and lost.a.n == 4
    assert "expert: runs/sumo" in render_comparison(cmp)


def test_a_run_is_a_results_folder_or_a_folder_of_seed_folders(tmp_path):
    for seed in (1, 2):
        store = ResultsStore(tmp_path / "multi" / f"seed-{seed}", RunHeader(agent="sumo", seed=seed), resume=False)
        store.add(_r("r1", seed, 100.0, agent="sumo"), [])
    runs = load_run_set(tmp_path / "multi")
    assert (runs.agent, runs.seeds, len(runs.folders)) == ("sumo", [1, 2], 2)
    assert load_run_set(tmp_path / "multi" / "seed-1").seeds == [1]
    with pytest.raises(RunSetError, match="no results.json"):
        load_run_set(tmp_path)
    other = ResultsStore(tmp_path / "multi" / "other", RunHeader(agent="analytic", seed=1), resume=False)
    other.add(_r("r1", 3, 100.0), [])
    with pytest.raises(RunSetError, match="mixes the runs of several agents"):
        load_run_set(tmp_path / "multi")


def test_the_seeds_of_a_route_are_averaged_before_resampling():
    a = RunSet("a", "x", [_r("r1", 1, 100.0), _r("r1", 2, 50.0), _r("r2", 1, 80.0), _r("r2", 2, 80.0)])
    b = RunSet("b", "y", [_r("r1", 1, 90.0), _r("r1", 2, 50.0), _r("r2", 1, 80.0), _r("r2", 2, 60.0)])
    ds = next(r for r in compare(a, b, resamples=999).rows if r.metric.key == "ds")
    assert ds.diff == bootstrap_mean([-5.0, -10.0], resamples=999)  # two routes, not four records
    assert ds.a.n == 2
