"""The CARLA leaderboard 2.0 checkpoint layout: per-route records and the global record carry what the leaderboard's
statistics manager writes, in its units, and a reader written the way the leaderboard's own code reads a
checkpoint (route ids parsed, scores and meta summed, infractions counted) reads ours."""

import json
import math

import pytest

from leapad_service.evaluation.carla_export import INFRACTION_KEYS, LABELS, carla_checkpoint
from leapad_service.schemas import CaseResult, CaseStatus, EndReason, FailureKind, Infraction, InfractionType, SSMResult

PED = Infraction(type=InfractionType.COLLISION_PEDESTRIAN, time=3.0, penalty=0.5, other_id="p0", other_type="ped",
                 x=10.0, y=2.0)
RED = Infraction(type=InfractionType.RED_LIGHT, time=9.0, penalty=0.7, x=50.0, y=0.0)


def _r(case, seed, rc, infractions=(), end=EndReason.COMPLETED, status=CaseStatus.SCORED, kind=None):
    is_ = 100.0 * math.prod(i.penalty for i in infractions)
    return CaseResult(case=f"/abs/{case}.sumocfg", case_id=case, agent="analytic", seed=seed, status=status,
                      end_reason=end, failure_kind=kind, rc=rc, is_=is_, ds=rc * is_ / 100.0,
                      infractions=list(infractions), route_length_m=1000.0, sim_time_s=80.0, wall_time_s=4.0,
                      ssm=SSMResult(conflicts=1, min_ttc_s=1.5))


RESULTS = [
    _r("town/b", 7, 100.0, [PED, RED]),            # completed with infractions
    _r("town/a", 7, 100.0),                         # perfect
    _r("town/a", 8, 40.0, end=EndReason.BLOCKED),  # blocked at 40 %
    _r("town/c", 7, 0.0, status=CaseStatus.FAILED, end=EndReason.ERROR, kind=FailureKind.CRASHED),
]


def test_route_records_have_the_leaderboards_fields_and_units():
    doc = carla_checkpoint(RESULTS)
    records = doc["_checkpoint"]["records"]
    assert [r["route_id"] for r in records] == ["RouteScenario_0_rep0", "RouteScenario_0_rep1",
                                                "RouteScenario_1_rep0", "RouteScenario_2_rep0"]
    b = records[2]
    assert b["status"] == "Completed" and b["scenario_name"] == "town/b" and b["index"] == 2
    assert set(b["infractions"]) == set(INFRACTION_KEYS)
    assert b["infractions"]["collisions_pedestrian"] == [
        "Agent collided against object with type=ped and id=p0 at (x=10.000, y=2.000, z=0.000)"]
    assert len(b["infractions"]["red_light"]) == 1 and b["num_infractions"] == 2
    assert b["scores"] == {"score_route": 100.0, "score_penalty": 0.35, "score_composed": 35.0}  # penalty: fraction
    assert b["meta"]["route_length"] == 1000.0 and b["meta"]["duration_game"] == 80.0
    assert b["meta"]["case_id"] == "town/b" and b["meta"]["ssm"]["min_ttc_s"] == 1.5
    assert records[0]["status"] == "Perfect"
    assert records[1]["status"] == "Failed - Agent got blocked"
    assert records[1]["infractions"]["vehicle_blocked"] == ["Agent got blocked"]
    assert records[3]["status"] == "Failed - Simulation crashed"


def test_the_global_record_is_the_leaderboards_aggregate():
    doc = carla_checkpoint(RESULTS)
    glob = doc["_checkpoint"]["global_record"]
    ds = [100.0, 40.0, 35.0, 0.0]
    assert glob["scores_mean"]["score_composed"] == pytest.approx(sum(ds) / 4)
    std = math.sqrt(sum((d - sum(ds) / 4) ** 2 for d in ds) / 3)
    assert glob["scores_std_dev"]["score_composed"] == pytest.approx(std, abs=1e-3)
    km = 1.0 + 0.4 + 1.0
    assert glob["infractions"]["collisions_pedestrian"] == pytest.approx(1 / km, abs=1e-3)
    assert glob["status"] == "Failed" and len(glob["meta"]["exceptions"]) == 2
    assert doc["_checkpoint"]["progress"] == [4, 4]
    assert len(doc["values"]) == len(doc["labels"]) == len(LABELS)
    assert doc["values"][0] == str(glob["scores_mean"]["score_composed"])
    assert doc["entry_status"] == "Crashed" and doc["eligible"] is False
    assert carla_checkpoint(RESULTS[:2])["entry_status"] == "Finished"


def test_a_reader_written_like_the_leaderboards_reads_it():
    doc = json.loads(json.dumps(carla_checkpoint(RESULTS)))  # as written to disk
    records = doc["_checkpoint"]["records"]
    # statistics_manager.sort_records: route ids "RouteScenario_<n>_rep<r>" sort by both numbers
    records.sort(key=lambda x: (int(x["route_id"].split("_")[1]), int(x["route_id"].split("_rep")[-1])))
    total = len(records)
    composed = sum(r["scores"]["score_composed"] for r in records) / total
    km = max(sum(r["meta"]["route_length"] / 1000 * r["scores"]["score_route"] / 100 for r in records), 0.001)
    per_km = {k: sum(len(r["infractions"][k]) for r in records) / km for k in records[0]["infractions"]}
    length = sum(r["meta"]["route_length"] for r in records)
    glob = doc["_checkpoint"]["global_record"]
    assert composed == pytest.approx(glob["scores_mean"]["score_composed"])
    assert per_km == pytest.approx(glob["infractions"], abs=1e-3)
    assert length == glob["meta"]["total_length"]
    assert all(r["num_infractions"] == sum(len(v) for v in r["infractions"].values()) for r in records)
