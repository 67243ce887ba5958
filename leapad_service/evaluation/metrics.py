"""The per-case measures a comparison, a leaderboard and the results files share, each with its unit and
direction: the CARLA scores, Bench2Drive-style success, efficiency and comfort, SUMO's surrogate safety, and the
measures against the expert (SUMO's own driver on the same case and seed). Definitions: docs/metrics.md.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from leapad_service.schemas import CaseResult, CaseStatus, EndReason, InfractionType
from leapad_service.sim.motion import MILESTONE_PCT

COLLISIONS = frozenset({InfractionType.COLLISION_PEDESTRIAN, InfractionType.COLLISION_VEHICLE,
                        InfractionType.COLLISION_STATIC})
#: the agent whose runs are the expert baseline
EXPERT_AGENT = "sumo"

Key = tuple[str, int]  #: (case id, seed): what pairs two runs' records


def key_of(r: CaseResult) -> Key:
    """The pairing key of a case record."""
    return r.case_id, r.seed


def success(r: CaseResult) -> bool:
    """Bench2Drive's success: the route completed with no infraction."""
    return r.status is CaseStatus.SCORED and r.end_reason is EndReason.COMPLETED and not r.infractions


def collided(r: CaseResult) -> bool:
    """Whether the episode had a collision of any kind."""
    return any(i.type in COLLISIONS for i in r.infractions)


def blocked(r: CaseResult) -> bool:
    """Whether the episode ended with the ego blocked (standing for the blocked time)."""
    return r.end_reason is EndReason.BLOCKED


def km_driven(r: CaseResult) -> float:
    """The leaderboard's distance: route length x RC [km]."""
    return r.route_length_m / 1000.0 * r.rc / 100.0


def time_lost(ego: CaseResult, expert: CaseResult) -> tuple[float, float] | None:
    """(seconds, at percent): how much later than the expert the ego reached the furthest route-completion
    milestone both reached; None where either reached none or recorded no motion."""
    if ego.motion is None or expert.motion is None:
        return None
    common = min(len(ego.motion.milestones_s), len(expert.motion.milestones_s))
    if common == 0:
        return None
    return ego.motion.milestones_s[common - 1] - expert.motion.milestones_s[common - 1], common * MILESTONE_PCT


def speed_vs_expert(ego: CaseResult, expert: CaseResult) -> float | None:
    """The ego's mean speed over the expert's on the same case and seed; None where the expert stood."""
    if ego.motion is None or expert.motion is None or expert.motion.mean_speed <= 0:
        return None
    return ego.motion.mean_speed / expert.motion.mean_speed


@dataclass(frozen=True)
class Metric:
    """One per-case measure: its key, label, unit, how to read it off a record (None: not measured there) and
    whether more is better."""

    key: str
    label: str
    unit: str
    value: Callable[[CaseResult], float | None]
    higher_is_better: bool
    digits: int = 1


def _ssm(field: str) -> Callable[[CaseResult], float | None]:
    def read(r: CaseResult) -> float | None:
        value = getattr(r.ssm, field) if r.ssm is not None else None
        return None if value is None else float(value)
    return read


def _motion(field: str) -> Callable[[CaseResult], float | None]:
    def read(r: CaseResult) -> float | None:
        value = getattr(r.motion, field) if r.motion is not None else None
        return None if value is None else float(value)
    return read


#: the measures compared per case, in the order they are shown
METRICS: tuple[Metric, ...] = (
    Metric("ds", "DS", "%", lambda r: r.ds, True),
    Metric("rc", "RC", "%", lambda r: r.rc, True),
    Metric("is", "IS", "%", lambda r: r.is_, True),
    Metric("success", "success", "%", lambda r: 100.0 * success(r), True, 0),
    Metric("collision", "collided", "%", lambda r: 100.0 * collided(r), False, 0),
    Metric("infractions", "infractions", "count", lambda r: float(len(r.infractions)), False, 2),
    Metric("ssm_conflicts", "SSM conflicts", "count", _ssm("conflicts"), False, 2),
    Metric("min_ttc_s", "min TTC", "s", _ssm("min_ttc_s"), True, 2),
    Metric("max_drac", "max DRAC", "m/s2", _ssm("max_drac"), False, 2),
    Metric("mean_speed", "mean speed", "m/s", _motion("mean_speed"), True, 2),
    Metric("speed_limit_ratio", "speed / limit", "ratio", _motion("speed_limit_ratio"), True, 3),
    Metric("jerk_rms", "jerk RMS", "m/s3", _motion("jerk_rms"), False, 2),
    Metric("hard_brakes", "hard brakes", "count", _motion("hard_brakes"), False, 2),
    Metric("lat_acc_max", "max lat. acc.", "m/s2", _motion("lat_acc_max"), False, 2),
    Metric("latency_p50", "decision p50", "ms", lambda r: r.decision_latency_ms_p50, False, 1),
)
BY_KEY = {m.key: m for m in METRICS}


def scored(records: Iterable[CaseResult]) -> list[CaseResult]:
    """The records that produced a score (a failed case has no measures)."""
    return [r for r in records if r.status is CaseStatus.SCORED]


def per_case(values: dict[Key, float]) -> dict[str, float]:
    """Values per (case, seed) averaged over the seeds of each case: a route is the unit the intervals resample
    (the seeds of one route are not independent routes)."""
    groups: dict[str, list[float]] = defaultdict(list)
    for (case_id, _seed), value in values.items():
        groups[case_id].append(value)
    return {case_id: sum(v) / len(v) for case_id, v in sorted(groups.items())}


def per_case_sums(records: Iterable[CaseResult], numerator: Callable[[CaseResult], float | None],
                  denominator: Callable[[CaseResult], float]) -> tuple[list[float], list[float]]:
    """Per case (seeds summed), the numerators and denominators of a rate such as infractions per km; records
    where the numerator was not measured are left out."""
    num: dict[str, float] = defaultdict(float)
    den: dict[str, float] = defaultdict(float)
    for r in records:
        value = numerator(r)
        if value is None:
            continue
        num[r.case_id] += value
        den[r.case_id] += denominator(r)
    keys = sorted(num)
    return [num[k] for k in keys], [den[k] for k in keys]


def expert_metrics(expert: list[CaseResult]) -> list[Metric]:
    """The measures against the expert: mean speed over the expert's, and the time lost to it, per route."""
    by_key = {key_of(r): r for r in scored(expert)}

    def ratio(r: CaseResult) -> float | None:
        other = by_key.get(key_of(r))
        return speed_vs_expert(r, other) if other else None

    def lost(r: CaseResult) -> float | None:
        other = by_key.get(key_of(r))
        found = time_lost(r, other) if other else None
        return found[0] if found else None

    return [Metric("speed_vs_expert", "speed / expert", "ratio", ratio, True, 3),
            Metric("time_lost_s", "time lost", "s", lost, False, 1)]


def csv_measures(r: CaseResult) -> dict[str, bool | float | None]:
    """The measures a results.csv row carries beyond the scores (empty where not measured: a failed case, the
    SSM device off), named with their unit where they have one."""
    ssm, m = r.ssm, r.motion
    return {
        "success": success(r),
        "ssm_conflicts": ssm.conflicts if ssm else None,
        "ssm_ttc_conflicts": ssm.ttc_conflicts if ssm else None,
        "ssm_drac_conflicts": ssm.drac_conflicts if ssm else None,
        "ssm_pet_conflicts": ssm.pet_conflicts if ssm else None,
        "min_ttc_s": ssm.min_ttc_s if ssm else None,
        "max_drac_mps2": ssm.max_drac if ssm else None,
        "min_pet_s": ssm.min_pet_s if ssm else None,
        "mean_speed_mps": m.mean_speed if m else None,
        "speed_limit_mps": m.speed_limit if m else None,
        "speed_limit_ratio": m.speed_limit_ratio if m else None,
        "jerk_rms_mps3": m.jerk_rms if m else None,
        "jerk_max_mps3": m.jerk_max if m else None,
        "decel_max_mps2": m.decel_max if m else None,
        "hard_brakes": m.hard_brakes if m else None,
        "lat_acc_max_mps2": m.lat_acc_max if m else None,
    }


#: the column names of :func:`csv_measures`, whatever the records (a results.csv of no case has them too)
CSV_MEASURES = tuple(csv_measures(CaseResult(case="", case_id="", agent="", seed=0, status=CaseStatus.FAILED)))
