"""A leaderboard row per run: the CARLA scores, success rate, infractions and SSM conflicts per km, efficiency and
decision latency, each with its bootstrap interval over routes; rows sort by any column.

Rates per km are ratios of sums over routes (the leaderboard's km: route length x RC), resampled route by route.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from leapad_service.evaluation.bootstrap import RESAMPLES, Interval, bootstrap_mean, bootstrap_ratio
from leapad_service.evaluation.metrics import (
    BY_KEY,
    EXPERT_AGENT,
    Metric,
    expert_metrics,
    key_of,
    km_driven,
    per_case,
    per_case_sums,
    scored,
)
from leapad_service.evaluation.run_sets import RunSet
from leapad_service.schemas import CaseResult


@dataclass(frozen=True)
class RunRow:
    """One run on the leaderboard."""

    id: str
    agent: str
    cases: int
    failed: int
    seeds: list[int]
    km: float
    ds: Interval
    rc: Interval
    is_: Interval
    success: Interval
    infractions_per_km: Interval | None
    ssm_per_km: Interval | None
    speed_limit_ratio: Interval
    speed_vs_expert: Interval | None
    latency_p50: Interval
    expert: str | None = None


def _mean(records: list[CaseResult], read: Callable[[CaseResult], float | None], resamples: int) -> Interval:
    values = {key_of(r): v for r in records if (v := read(r)) is not None}
    return bootstrap_mean(list(per_case(values).values()), resamples=resamples)


def _metric(key: str) -> Metric:
    return BY_KEY[key]


def expert_for(run: RunSet, candidates: Sequence[RunSet]) -> RunSet | None:
    """The expert run (SUMO's own driver) sharing the most (case, seed) pairs with ``run``; None if none shares one."""
    keys = {key_of(r) for r in run.records}
    best = max((c for c in candidates if c.agent == EXPERT_AGENT),
               key=lambda c: len(keys & {key_of(r) for r in c.records}), default=None)
    if best is None or not keys & {key_of(r) for r in best.records}:
        return None
    return best


def leaderboard_row(run: RunSet, expert: RunSet | None = None, *, resamples: int = RESAMPLES) -> RunRow:
    """The leaderboard row of ``run``; with ``expert``, its mean speed against the expert's on the same routes."""
    ok = scored(run.records)
    ssm = [r for r in ok if r.ssm is not None]
    num, den = per_case_sums(ok, lambda r: float(len(r.infractions)), km_driven)
    ssm_num, ssm_den = per_case_sums(ssm, lambda r: float(r.ssm.conflicts) if r.ssm else None, km_driven)
    vs_expert = None
    if expert is not None:
        vs_expert = _mean(ok, expert_metrics(expert.records)[0].value, resamples)
    return RunRow(
        id=run.label, agent=run.agent, cases=len(run.records), failed=len(run.records) - len(ok), seeds=run.seeds,
        km=round(sum(km_driven(r) for r in ok), 4),
        ds=_mean(ok, _metric("ds").value, resamples), rc=_mean(ok, _metric("rc").value, resamples),
        is_=_mean(ok, _metric("is").value, resamples), success=_mean(ok, _metric("success").value, resamples),
        infractions_per_km=bootstrap_ratio(num, den, resamples=resamples),
        ssm_per_km=bootstrap_ratio(ssm_num, ssm_den, resamples=resamples) if ssm else None,
        speed_limit_ratio=_mean(ok, _metric("speed_limit_ratio").value, resamples),
        speed_vs_expert=vs_expert if vs_expert is not None and vs_expert.n else None,
        latency_p50=_mean(ok, _metric("latency_p50").value, resamples),
        expert=expert.label if expert is not None else None,
    )


def _value(i: Interval | None) -> float | None:
    return None if i is None or i.n == 0 else i.mean


#: what each sortable column sorts by; a row without the value sorts last
COLUMNS: dict[str, Callable[[RunRow], float | str | None]] = {
    "run": lambda r: r.id, "agent": lambda r: r.agent, "cases": lambda r: r.cases,
    "ds": lambda r: _value(r.ds), "rc": lambda r: _value(r.rc), "is": lambda r: _value(r.is_),
    "success": lambda r: _value(r.success), "infractions_per_km": lambda r: _value(r.infractions_per_km),
    "ssm_per_km": lambda r: _value(r.ssm_per_km), "speed_limit_ratio": lambda r: _value(r.speed_limit_ratio),
    "speed_vs_expert": lambda r: _value(r.speed_vs_expert), "latency": lambda r: _value(r.latency_p50),
}


def sort_rows(rows: list[RunRow], column: str, descending: bool) -> list[RunRow]:
    """``rows`` ordered by ``column`` (one of :data:`COLUMNS`); rows without a value for it come last."""
    read = COLUMNS[column]
    present = [r for r in rows if read(r) is not None]
    missing = [r for r in rows if read(r) is None]

    def key(row: RunRow) -> float | str:
        value = read(row)
        assert value is not None  # only the rows with a value are sorted
        return value

    return sorted(present, key=key, reverse=descending) + missing


def render_row(row: RunRow) -> str:
    """The row as one block of text (what `leapad eval --seeds` prints)."""
    def per_km(i: Interval | None) -> str:
        return "-" if i is None else i.text(2)

    lines = [f"{row.id} ({row.agent}): {row.cases} records over seeds {', '.join(map(str, row.seeds))}, "
             f"{row.failed} failed, {row.km:.2f} km; mean [95% BCa bootstrap interval over routes]",
             f"  DS {row.ds.text()} · RC {row.rc.text()} · IS {row.is_.text()} · success {row.success.text(0)} %",
             f"  infractions/km {per_km(row.infractions_per_km)} · SSM conflicts/km {per_km(row.ssm_per_km)} · "
             f"speed/limit {row.speed_limit_ratio.text(3)} · decision p50 {row.latency_p50.text()} ms"]
    return "\n".join(lines)
