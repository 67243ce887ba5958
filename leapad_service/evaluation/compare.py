"""Two runs side by side: their records paired by case id and seed, each measure's mean with a bootstrap
interval for both runs and for the paired difference B - A, and the routes whose outcome changed.

The intervals resample routes (a case's seeds averaged first), so they say how much the means would move on
other routes like these; a difference whose interval excludes 0 is one those routes support.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

from leapad_service.evaluation.bootstrap import RESAMPLES, Interval, bootstrap_mean
from leapad_service.evaluation.metrics import (
    METRICS,
    Key,
    Metric,
    blocked,
    collided,
    expert_metrics,
    key_of,
    per_case,
    scored,
    success,
)
from leapad_service.evaluation.run_sets import RunSet
from leapad_service.schemas import CaseResult


class Change(StrEnum):
    """How a route's outcome changed from run A to run B."""

    NEW_COLLISION = "new collision"
    COLLISION_GONE = "collision gone"
    NEWLY_BLOCKED = "newly blocked"
    UNBLOCKED = "no longer blocked"
    FIXED = "fixed"  #: A did not succeed, B did (completed with no infraction)
    BROKEN = "broken"  #: A succeeded, B did not


def changes_of(a: CaseResult, b: CaseResult) -> list[Change]:
    """Every way the outcome of one route changed from ``a`` to ``b``."""
    out = []
    for before, after, gained, lost in ((collided(a), collided(b), Change.NEW_COLLISION, Change.COLLISION_GONE),
                                        (blocked(a), blocked(b), Change.NEWLY_BLOCKED, Change.UNBLOCKED),
                                        (success(a), success(b), Change.FIXED, Change.BROKEN)):
        if after and not before:
            out.append(gained)
        elif before and not after:
            out.append(lost)
    return out


@dataclass(frozen=True)
class MetricRow:
    """One measure over the paired routes: A's and B's means and B - A, each with its interval."""

    metric: Metric
    a: Interval
    b: Interval
    diff: Interval


@dataclass(frozen=True)
class CaseDiff:
    """One paired route: both records and how its outcome changed."""

    a: CaseResult
    b: CaseResult
    changes: list[Change]

    @property
    def ds_diff(self) -> float:
        """B's DS minus A's."""
        return self.b.ds - self.a.ds


@dataclass
class Comparison:
    """The paired comparison of run B against run A (optionally with the expert's records)."""

    a: RunSet
    b: RunSet
    rows: list[MetricRow]
    cases: list[CaseDiff]
    only_a: list[Key] = field(default_factory=list)
    only_b: list[Key] = field(default_factory=list)
    expert: str | None = None

    def changed(self, change: Change) -> list[CaseDiff]:
        """The routes with that change."""
        return [c for c in self.cases if change in c.changes]


def _row(metric: Metric, pairs: list[tuple[CaseResult, CaseResult]], resamples: int) -> MetricRow:
    a_values: dict[Key, float] = {}
    b_values: dict[Key, float] = {}
    for a, b in pairs:
        va, vb = metric.value(a), metric.value(b)
        if va is not None and vb is not None:  # a measure missing on one side pairs nothing
            a_values[key_of(a)], b_values[key_of(b)] = va, vb
    diffs = {k: b_values[k] - a_values[k] for k in a_values}
    return MetricRow(metric, *(bootstrap_mean(list(per_case(v).values()), resamples=resamples)
                               for v in (a_values, b_values, diffs)))


def compare(a: RunSet, b: RunSet, expert: RunSet | None = None, *, resamples: int = RESAMPLES) -> Comparison:
    """Pair the scored records of ``a`` and ``b`` by (case id, seed) and compare them measure by measure."""
    a_by, b_by = {key_of(r): r for r in scored(a.records)}, {key_of(r): r for r in scored(b.records)}
    keys = sorted(a_by.keys() & b_by.keys())
    pairs = [(a_by[k], b_by[k]) for k in keys]
    metrics = [*METRICS, *(expert_metrics(expert.records) if expert else [])]
    return Comparison(
        a=a, b=b, rows=[_row(m, pairs, resamples) for m in metrics],
        cases=[CaseDiff(x, y, changes_of(x, y)) for x, y in pairs],
        only_a=sorted(a_by.keys() - b_by.keys()), only_b=sorted(b_by.keys() - a_by.keys()),
        expert=expert.label if expert else None,
    )


def _names(cases: list[CaseDiff], most: int = 3) -> str:
    shown = ", ".join(c.a.case_id + (f"@{c.a.seed}" if len({d.a.seed for d in cases}) > 1 else "")
                      for c in cases[:most])
    return shown + (f" +{len(cases) - most}" if len(cases) > most else "")


def render_comparison(cmp: Comparison, *, all_cases: bool = False) -> str:
    """The comparison as a text screen: the measures with intervals, the outcome changes, then the routes whose
    DS or outcome changed (``all_cases``: every route)."""
    routes = len({c.a.case_id for c in cmp.cases})
    seeds = sorted({c.a.seed for c in cmp.cases})
    lines = [f"A: {cmp.a.label} ({cmp.a.agent})   B: {cmp.b.label} ({cmp.b.agent})"
             + (f"   expert: {cmp.expert}" if cmp.expert else ""),
             f"{len(cmp.cases)} paired records: {routes} routes x seeds {', '.join(map(str, seeds)) or '-'}; "
             "mean [95% BCa bootstrap interval over routes]", ""]
    width = max(len(r.metric.label) + len(r.metric.unit) + 3 for r in cmp.rows)
    lines.append(f"{'measure':<{width}}  {'A':<22}  {'B':<22}  B - A")
    for r in cmp.rows:
        m = r.metric
        better = "higher" if m.higher_is_better else "lower"
        lines.append(f"{f'{m.label} [{m.unit}]':<{width}}  {r.a.text(m.digits):<22}  "
                     f"{r.b.text(m.digits):<22}  {r.diff.text(m.digits, signed=True)}"
                     f"  ({better} is better, n={r.diff.n})")
    changes = [f"  {c.value} ({len(cmp.changed(c))}): {_names(cmp.changed(c))}" for c in Change if cmp.changed(c)]
    lines += ["", "outcome changes:" + ("" if changes else " none"), *changes]
    if cmp.only_a or cmp.only_b:
        lines.append(f"unpaired: {len(cmp.only_a)} records only in A, {len(cmp.only_b)} only in B")
    listed = [c for c in cmp.cases if all_cases or c.changes or abs(c.ds_diff) > 0.05]
    lines += ["", f"per route ({len(cmp.cases) - len(listed)} with the same DS and outcome not listed; --all lists "
                  "them):" if not all_cases else "per route:"]
    if listed:
        name = max(len("case"), *(len(c.a.case_id) for c in listed))
        lines.append(f"{'case':<{name}}  seed  {'DS A':>6}  {'DS B':>6}  {'B - A':>7}  A end -> B end, changes")
        for c in listed:
            ends = f"{c.a.end_reason.value if c.a.end_reason else '-'} -> {c.b.end_reason.value if c.b.end_reason else '-'}"
            lines.append(f"{c.a.case_id:<{name}}  {c.a.seed:>4}  {c.a.ds:>6.1f}  {c.b.ds:>6.1f}  {c.ds_diff:>+7.1f}  "
                         f"{ends}{'; ' + ', '.join(ch.value for ch in c.changes) if c.changes else ''}")
    return "\n".join(lines)
