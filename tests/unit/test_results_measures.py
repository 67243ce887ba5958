"""The measures in the results files: results.csv has typed columns pandas reads as numbers and booleans (empty
where a measure was not taken), results.md shows them per case, and the summary's rates are the known ones."""

import io

import pandas as pd
import pytest

from leapad_service.evaluation.metrics import CSV_MEASURES
from leapad_service.evaluation.results import ResultsStore, RunHeader, to_csv, to_markdown
from leapad_service.evaluation.summary import summarize
from leapad_service.schemas import (
    CaseResult,
    CaseStatus,
    EndReason,
    FailureKind,
    Infraction,
    InfractionType,
    MotionMetrics,
    SSMResult,
)

HIT = Infraction(type=InfractionType.COLLISION_VEHICLE, time=5.0, penalty=0.6)
CLEAN = CaseResult(case="a.sumocfg", case_id="a", agent="x", seed=1, status=CaseStatus.SCORED,
                   end_reason=EndReason.COMPLETED, ds=100.0, rc=100.0, is_=100.0, route_length_m=2000.0,
                   ssm=SSMResult(conflicts=1, ttc_conflicts=1, min_ttc_s=2.4),
                   motion=MotionMetrics(mean_speed=6.0, speed_limit=12.0, speed_limit_ratio=0.5, hard_brakes=2))
HIT_CASE = CaseResult(case="b.sumocfg", case_id="b", agent="x", seed=1, status=CaseStatus.SCORED,
                      end_reason=EndReason.COMPLETED, ds=60.0, rc=100.0, is_=60.0, route_length_m=1000.0,
                      infractions=[HIT], ssm=SSMResult(conflicts=2, drac_conflicts=1, max_drac=4.5),
                      motion=MotionMetrics(mean_speed=3.0, speed_limit=12.0, speed_limit_ratio=0.25, hard_brakes=1))
NO_SSM = CaseResult(case="c.sumocfg", case_id="c", agent="x", seed=1, status=CaseStatus.SCORED,
                    end_reason=EndReason.BLOCKED, ds=0.0, rc=0.0, is_=100.0, route_length_m=500.0)
FAILED = CaseResult(case="d.sumocfg", case_id="d", agent="x", seed=1, status=CaseStatus.FAILED,
                    end_reason=EndReason.ERROR, failure_kind=FailureKind.CRASHED, error="crashed: boom, twice")


def test_pandas_reads_the_csv_with_typed_columns():
    frame = pd.read_csv(io.StringIO(to_csv([CLEAN, HIT_CASE, NO_SSM, FAILED])))
    assert list(frame.columns[-len(CSV_MEASURES) - 2:-2]) == list(CSV_MEASURES)
    assert frame["success"].dtype == bool and frame["success"].tolist() == [True, False, False, False]
    for column in [*CSV_MEASURES[1:], "ds", "rc", "is", "seed", "route_length_m", "collision_vehicle"]:
        assert pd.api.types.is_numeric_dtype(frame[column]), column
    assert frame["min_ttc_s"].tolist()[0] == 2.4 and pd.isna(frame["min_ttc_s"][1])
    assert frame["ssm_conflicts"].tolist()[:2] == [1, 2] and frame["ssm_conflicts"][2:].isna().all()
    assert frame["error"][3] == "crashed: boom, twice"  # a comma inside a text stays in its column


def test_the_csv_of_no_case_has_every_column():
    assert to_csv([]).strip().split(",")[-len(CSV_MEASURES) - 2:-2] == list(CSV_MEASURES)


def test_markdown_shows_success_ssm_and_efficiency_per_case():
    md = to_markdown([CLEAN, HIT_CASE, NO_SSM, FAILED], summarize([CLEAN, HIT_CASE, NO_SSM, FAILED]), "x")
    row = next(line for line in md.splitlines() if line.startswith("| a |"))
    assert row.endswith("| yes | 1 | 2.40 | 0.50 | 2 |")
    assert next(line for line in md.splitlines() if line.startswith("| c |")).endswith("| no | - | - | - | - |")
    assert "success 33%" in md and "SSM conflicts/km 1.00" in md


def test_the_summary_counts_success_and_rates_per_km_driven():
    s = summarize([CLEAN, HIT_CASE, NO_SSM, FAILED])
    assert s.success_rate == pytest.approx(1 / 3, abs=1e-4)
    assert s.ssm_conflicts == 3 and s.ssm_conflicts_per_km == pytest.approx(3 / 3.0)  # 2 km + 1 km driven
    assert s.hard_brakes_per_km == pytest.approx(1.0)
    assert s.speed_limit_ratio_mean == pytest.approx(0.375)
    assert summarize([NO_SSM]).ssm_conflicts_per_km is None


def test_the_measures_survive_the_results_json_round_trip(tmp_path):
    store = ResultsStore(tmp_path, RunHeader(agent="x", seed=1), resume=False)
    store.add(CLEAN, [])
    again = ResultsStore(tmp_path, RunHeader(agent="x", seed=1), resume=True).results["a.sumocfg"]
    assert again.ssm == CLEAN.ssm and again.motion == CLEAN.motion
