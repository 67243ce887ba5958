"""A run's results in the CARLA leaderboard 2.0 checkpoint layout (``leaderboard/utils/statistics_manager.py``):
per-route records with status, infractions, scores and meta, a global record, progress, entry status, values and
labels, so that tools that read a leaderboard's ``--checkpoint`` JSON read ours.

The mapping: a record per (case, seed), ``route_id`` ``RouteScenario_<case index>_rep<seed index>`` (the
leaderboard sorts by those numbers), ``score_route`` = RC, ``score_penalty`` = IS as a fraction (CARLA's
unit), ``score_composed`` = DS; infractions as messages in CARLA's wording; what CARLA has no field for
(case id, seed, SSM, efficiency, comfort) under ``meta``, which the leaderboard's own code reads only for
``route_length``, ``duration_game`` and ``duration_system``.
"""

from __future__ import annotations

import math
from typing import Any

from leapad_service.evaluation.metrics import key_of, km_driven
from leapad_service.schemas import CaseResult, CaseStatus, EndReason, FailureKind, Infraction, InfractionType

#: the leaderboard 2.0 infraction keys, in its order
INFRACTION_KEYS = ("collisions_layout", "collisions_pedestrian", "collisions_vehicle", "red_light",
                   "stop_infraction", "outside_route_lanes", "min_speed_infractions",
                   "yield_emergency_vehicle_infractions", "scenario_timeouts", "route_dev", "vehicle_blocked",
                   "route_timeout")
_KEY = {InfractionType.COLLISION_STATIC: "collisions_layout",
        InfractionType.COLLISION_PEDESTRIAN: "collisions_pedestrian",
        InfractionType.COLLISION_VEHICLE: "collisions_vehicle", InfractionType.RED_LIGHT: "red_light",
        InfractionType.STOP_SIGN: "stop_infraction"}
#: the global record's values, in the order of its labels (statistics_manager.compute_global_statistics)
LABELS = ("Avg. driving score", "Avg. route completion", "Avg. infraction penalty", "Collisions with pedestrians",
          "Collisions with vehicles", "Collisions with layout", "Red lights infractions", "Stop sign infractions",
          "Off-road infractions", "Route deviations", "Route timeouts", "Agent blocked",
          "Yield emergency vehicles infractions", "Scenario timeouts", "Min speed infractions")
_VALUE_KEYS = ("collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light", "stop_infraction",
               "outside_route_lanes", "route_dev", "route_timeout", "vehicle_blocked",
               "yield_emergency_vehicle_infractions", "scenario_timeouts", "min_speed_infractions")
ROUND, ROUND_SCORE = 3, 6  #: the leaderboard's ROUND_DIGITS and ROUND_DIGITS_SCORE


def _message(i: Infraction) -> str:
    """An infraction in the leaderboard's wording (its criteria's event messages)."""
    where = f"(x={i.x:.3f}, y={i.y:.3f}, z=0.000)"
    if i.type in (InfractionType.COLLISION_PEDESTRIAN, InfractionType.COLLISION_VEHICLE,
                  InfractionType.COLLISION_STATIC):
        return f"Agent collided against object with type={i.other_type or 'unknown'} and id={i.other_id} at {where}"
    if i.type is InfractionType.RED_LIGHT:
        return f"Agent ran a red light {i.other_id} at {where}" if i.other_id else f"Agent ran a red light at {where}"
    return f"Agent ran a stop with id={i.other_id or ''} at {where}"


def _status(r: CaseResult) -> str:
    if r.status is not CaseStatus.SCORED:
        return ("Failed - Agent couldn't be set up" if r.failure_kind is FailureKind.AGENT
                else "Failed - Simulation crashed")
    if r.end_reason is EndReason.COMPLETED:
        return "Completed" if r.infractions else "Perfect"
    return {EndReason.BLOCKED: "Failed - Agent got blocked", EndReason.TIMEOUT: "Failed - Agent timed out",
            EndReason.EGO_LOST: "Failed - Agent deviated from the route"}.get(r.end_reason or EndReason.ERROR,
                                                                              "Failed - Simulation crashed")


def route_record(r: CaseResult, index: int, route: int, rep: int) -> dict[str, Any]:
    """One route's record: ``index`` its place in the list, ``route``/``rep`` its case's and seed's numbers."""
    infractions: dict[str, list[str]] = {k: [] for k in INFRACTION_KEYS}
    for i in r.infractions:
        infractions[_KEY[i.type]].append(_message(i))
    if r.end_reason is EndReason.BLOCKED:
        infractions["vehicle_blocked"].append("Agent got blocked")
    elif r.end_reason is EndReason.TIMEOUT:
        infractions["route_timeout"].append("Route timeout.")
    elif r.end_reason is EndReason.EGO_LOST:
        infractions["route_dev"].append("Agent deviated from the route (SUMO removed the ego before its end)")
    return {
        "index": index, "route_id": f"RouteScenario_{route}_rep{rep}", "scenario_name": r.case_id,
        "weather_id": None, "save_name": r.case, "town_name": r.case_id.split("/")[0], "status": _status(r),
        "num_infractions": sum(len(v) for v in infractions.values()), "infractions": infractions,
        "scores": {"score_route": round(r.rc, ROUND_SCORE), "score_penalty": round(r.is_ / 100.0, ROUND_SCORE),
                   "score_composed": round(r.ds, ROUND_SCORE)},
        "meta": {"route_length": round(r.route_length_m, ROUND), "duration_game": round(r.sim_time_s, ROUND),
                 "duration_system": round(r.wall_time_s, ROUND), "case_id": r.case_id, "seed": r.seed,
                 "agent": r.agent, "ssm": r.ssm.model_dump(mode="json") if r.ssm else None,
                 "motion": r.motion.model_dump(mode="json") if r.motion else None},
    }


def global_record(records: list[dict[str, Any]], results: list[CaseResult]) -> dict[str, Any]:
    """The leaderboard's global record over the route records (means, sample std, infractions per km)."""
    n = len(records)
    keys = ("score_composed", "score_route", "score_penalty")
    means = {k: round(sum(r["scores"][k] for r in records) / n, ROUND_SCORE) if n else 0 for k in keys}
    stds = {k: 0.0 for k in keys}
    if n > 1:
        stds = {k: round(math.sqrt(sum((r["scores"][k] - means[k]) ** 2 for r in records) / (n - 1)), ROUND)
                for k in keys}
    km = max(sum(km_driven(r) for r in results), 0.001)  # the leaderboard's floor
    infractions = {k: round(sum(len(r["infractions"][k]) for r in records) / km, ROUND) for k in INFRACTION_KEYS}
    failed = [r for r in records if "Failed" in r["status"]]
    status = "Failed" if failed else ("Perfect" if all(r["status"] == "Perfect" for r in records) else "Completed")
    return {
        "index": -1, "route_id": -1, "status": status, "infractions": infractions, "scores_mean": means,
        "scores_std_dev": stds,
        "meta": {"total_length": round(sum(r["meta"]["route_length"] for r in records), ROUND),
                 "duration_game": round(sum(r["meta"]["duration_game"] for r in records), ROUND),
                 "duration_system": round(sum(r["meta"]["duration_system"] for r in records), ROUND),
                 "exceptions": [[r["route_id"], r["index"], r["status"]] for r in failed]},
    }


def carla_checkpoint(results: list[CaseResult]) -> dict[str, Any]:
    """The whole checkpoint document of a run's case records (every seed of every case)."""
    ordered = sorted(results, key=key_of)
    cases = {c: i for i, c in enumerate(sorted({r.case_id for r in ordered}))}
    seeds = {s: i for i, s in enumerate(sorted({r.seed for r in ordered}))}
    records = [route_record(r, i, cases[r.case_id], seeds[r.seed]) for i, r in enumerate(ordered)]
    glob = global_record(records, [r for r in ordered if r.status is CaseStatus.SCORED])
    crashed = any("Simulation crashed" in r["status"] for r in records)
    values = [str(glob["scores_mean"][k]) for k in ("score_composed", "score_route", "score_penalty")]
    values += [str(glob["infractions"][k]) for k in _VALUE_KEYS]
    return {
        "_checkpoint": {"global_record": glob, "progress": [len(records), len(records)], "records": records},
        "entry_status": "Crashed" if crashed else "Finished", "eligible": not crashed, "sensors": [],
        "values": values, "labels": list(LABELS),
    }
