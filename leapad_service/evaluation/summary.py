"""Run-level statistics over case results (the CARLA leaderboard's global metrics)."""

from __future__ import annotations

from collections import Counter

import numpy as np

from leapad_service.evaluation.metrics import success
from leapad_service.schemas import CaseResult, CaseStatus, InfractionType, RunSummary

#: a run whose fallbacks answer more than this share of its decisions is not measuring its agent
FALLBACK_WARN_RATE = 0.05
#: how a fallback's reason starts when a model's reply did not parse
PARSE_FAILURE_PREFIX = "unparsable"


def summarize(results: list[CaseResult]) -> RunSummary:
    """Mean and std of DS, RC, IS over the scored cases, and infractions per km driven.

    Kilometres driven follow the leaderboard: the sum of route length x RC / 100.
    """
    scored = [r for r in results if r.status is CaseStatus.SCORED]
    counts = Counter(inf.type.value for r in scored for inf in r.infractions)
    all_types = {t.value: counts.get(t.value, 0) for t in InfractionType}
    lookups, hits = sum(r.cache_lookups for r in results), sum(r.cache_hits for r in results)
    cache = {"cache_lookups": lookups, "cache_hits": hits,
             "cache_hit_rate": round(hits / lookups, 4) if lookups else None}
    if not scored:
        return RunSummary(cases=len(results), scored=0, failed=len(results), infractions=all_types, **cache)
    ds = np.array([r.ds for r in scored])
    rc = np.array([r.rc for r in scored])
    is_ = np.array([r.is_ for r in scored])
    km = float(sum(r.route_length_m / 1000.0 * r.rc / 100.0 for r in scored))
    per_km = {k: (v / km if km > 0 else 0.0) for k, v in all_types.items()}
    decisions = sum(r.decisions for r in scored)
    fallbacks = sum(r.fallbacks for r in scored)
    parse_failures = sum(r.parse_failures for r in scored)
    escalations = sum(r.escalations for r in scored)
    with_ssm = [r.ssm for r in scored if r.ssm is not None]
    ssm_conflicts = sum(s.conflicts for s in with_ssm)
    ratios = [r.motion.speed_limit_ratio for r in scored if r.motion and r.motion.speed_limit_ratio is not None]
    hard_brakes = [r.motion.hard_brakes for r in scored if r.motion]
    return RunSummary(
        cases=len(results), scored=len(scored), failed=len(results) - len(scored),
        ds_mean=round(float(ds.mean()), 3), ds_std=round(float(ds.std()), 3),
        rc_mean=round(float(rc.mean()), 3), rc_std=round(float(rc.std()), 3),
        is_mean=round(float(is_.mean()), 3), is_std=round(float(is_.std()), 3),
        km_driven=round(km, 4), infractions=all_types,
        infractions_per_km={k: round(v, 4) for k, v in per_km.items()}, **cache,
        decisions=decisions, fallbacks=fallbacks, parse_failures=parse_failures,
        fallback_rate=round(fallbacks / decisions, 4) if decisions else 0.0,
        parse_failure_rate=round(parse_failures / decisions, 4) if decisions else 0.0,
        escalations=escalations, escalation_rate=round(escalations / decisions, 4) if decisions else 0.0,
        decision_latency_ms_p50=round(float(np.median([r.decision_latency_ms_p50 for r in scored])), 4),
        success_rate=round(sum(success(r) for r in scored) / len(scored), 4),
        ssm_conflicts=ssm_conflicts,
        ssm_conflicts_per_km=round(ssm_conflicts / km, 4) if with_ssm and km > 0 else None,
        speed_limit_ratio_mean=round(float(np.mean(ratios)), 4) if ratios else None,
        hard_brakes_per_km=round(sum(hard_brakes) / km, 4) if hard_brakes and km > 0 else None,
    )


def over_seeds(summaries: list[RunSummary]) -> dict[str, float | int]:
    """Mean and (population) std over runs of their mean DS, RC and IS: the spread between training or SUMO
    seeds, as opposed to the spread between routes within one run; plus the failed cases of all runs."""
    out: dict[str, float | int] = {"runs": len(summaries), "failed": sum(s.failed for s in summaries)}
    for key in ("ds", "rc", "is"):
        values = np.array([getattr(s, f"{key}_mean") for s in summaries], dtype=float)
        out[f"{key}_mean"] = round(float(values.mean()), 3) if values.size else 0.0
        out[f"{key}_std"] = round(float(values.std()), 3) if values.size else 0.0
    return out


def fallback_warning(s: RunSummary) -> str | None:
    """A warning when fallbacks answered more than 5% of a run's decisions, else None."""
    if s.decisions and s.fallback_rate > FALLBACK_WARN_RATE:
        return (f"WARNING: fallbacks answered {100 * s.fallback_rate:.1f}% of {s.decisions} decisions "
                f"({100 * s.parse_failure_rate:.1f}% unparsable replies): the scores measure the fallback as much "
                "as the agent")
    return None
