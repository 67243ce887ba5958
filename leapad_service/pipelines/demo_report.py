"""The demo's report: the DS/RC/IS table, the reflection lift and the PNG, from the runs' summaries.

Formatting and plotting only; paths are shown relative to the demo's output folder, so two runs of the same
code in different places write the same ``summary.md``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from leapad_service.evaluation.results import ResultsStore
from leapad_service.evaluation.summary import over_seeds, summarize
from leapad_service.schemas import RunSummary

if TYPE_CHECKING:  # matplotlib is imported on first use
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

#: the agents the demo scores on the test town beside System I
REFERENCE_AGENTS = ("sumo", "always-ac", "analytic")


@dataclass
class Row:
    """One line of the table: a label, mean ± std of DS/RC/IS, what the ± is over, and where the results are."""

    label: str
    ds: tuple[float, float]
    rc: tuple[float, float]
    is_: tuple[float, float]
    failed: int
    over: str
    where: str
    short: str = ""  #: the label under its bar in the plot


def route_row(label: str, s: RunSummary, where: str, short: str = "") -> Row:
    """A single run: mean ± std over its routes."""
    return Row(label, (s.ds_mean, s.ds_std), (s.rc_mean, s.rc_std), (s.is_mean, s.is_std), s.failed,
               f"{s.scored} routes", where, short)


def seed_row(label: str, runs: list[RunSummary], where: str, short: str = "") -> Row:
    """One run per training seed: mean ± std over the seeds of each run's mean."""
    o = over_seeds(runs)
    routes = runs[0].scored if runs else 0
    return Row(label, (o["ds_mean"], o["ds_std"]), (o["rc_mean"], o["rc_std"]), (o["is_mean"], o["is_std"]),
               int(o["failed"]), f"{len(runs)} training seeds x {routes} routes", where, short)


def _pm(v: tuple[float, float]) -> str:
    return f"{v[0]:.1f} ± {v[1]:.1f}"


def table(rows: list[Row]) -> list[str]:
    """The Markdown table of every agent."""
    out = ["| agent | DS | RC | IS | failed | ± over | results |", "|---|---:|---:|---:|---:|---|---|"]
    out += [f"| {r.label} | {_pm(r.ds)} | {_pm(r.rc)} | {_pm(r.is_)} | {r.failed} | {r.over} | {r.where} |"
            for r in rows]
    return out


@dataclass
class Lift:
    """Mean DS over training seeds before and after reflection on one set of routes."""

    label: str
    routes: int
    before: tuple[float, float]
    after: tuple[float, float]

    @property
    def delta(self) -> float:
        """After minus before."""
        return self.after[0] - self.before[0]


def lift(label: str, before: list[RunSummary], after: list[RunSummary]) -> Lift:
    """The reflection lift on routes whose per-seed summaries are ``before`` and ``after``."""
    b, a = over_seeds(before), over_seeds(after)
    routes = after[0].scored if after else 0
    return Lift(label, routes, (b["ds_mean"], b["ds_std"]), (a["ds_mean"], a["ds_std"]))


def lift_table(lifts: list[Lift]) -> list[str]:
    """Markdown: DS before and after reflection, and the difference, per set of routes."""
    out = ["| routes | n | DS before | DS after reflection | lift |", "|---|---:|---:|---:|---:|"]
    out += [f"| {x.label} | {x.routes} | {_pm(x.before)} | {_pm(x.after)} | {x.delta:+.1f} |" for x in lifts]
    return out


def figure(rows: list[Row], lifts: list[Lift]) -> Figure:
    """Two panels: DS per agent (± as in the table) and DS before/after reflection per set of routes, every bar
    valued above its error bar, the legend beside the right panel so it covers no bar."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(10.5, 3.9), dpi=120,
                                      gridspec_kw={"width_ratios": [max(len(rows), 1), max(2 * len(lifts), 1)]})
    x = np.arange(len(rows))
    left.bar(x, [r.ds[0] for r in rows], yerr=[r.ds[1] for r in rows], capsize=3, color="#4C72B0")
    left.set_xticks(x, [r.short or r.label for r in rows], rotation=25, ha="right", fontsize=7)
    left.set_ylabel("Driving Score")
    left.set_ylim(0, 110)
    left.set_title("DS per agent, test town", fontsize=9)
    _value_labels(left, list(x), [r.ds for r in rows])
    x = np.arange(len(lifts))
    right.bar(x - 0.2, [v.before[0] for v in lifts], 0.4, yerr=[v.before[1] for v in lifts], capsize=3,
              color="#999999", label="before")
    right.bar(x + 0.2, [v.after[0] for v in lifts], 0.4, yerr=[v.after[1] for v in lifts], capsize=3,
              color="#C44E52", label="after reflection")
    _value_labels(right, list(x - 0.2), [v.before for v in lifts])
    _value_labels(right, list(x + 0.2), [v.after for v in lifts])
    right.set_xticks(x, [f"{v.label.split(':')[0]} ({v.routes})\nlift {v.delta:+.1f}" for v in lifts], fontsize=8)
    right.set_ylabel("Driving Score")
    right.set_ylim(0, 110)
    right.set_title("reflection lift (System I, mean ± std over training seeds)", fontsize=9)
    right.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    fig.tight_layout()
    return fig


def _value_labels(ax: Axes, xs: Sequence[float], values: list[tuple[float, float]]) -> None:
    # above the error bar, kept inside the axes when mean + std passes 100
    for xi, (mean, std) in zip(xs, values):
        ax.text(xi, min(mean + std, 100) + 2, f"{mean:.1f}", ha="center", fontsize=7)


def plot(rows: list[Row], lifts: list[Lift], path: Path) -> None:
    """The report's figure (:func:`figure`) as a PNG at ``path``."""
    import matplotlib.pyplot as plt

    fig = figure(rows, lifts)
    fig.savefig(path)
    plt.close(fig)


@dataclass
class DemoOutcome:
    """What the demo's stages produced, for its summary."""

    seeds: list[int]  #: the training seeds
    sumo_seed: int
    reference: dict[str, RunSummary]  #: the reference agents' runs (and the accumulation's)
    before: dict[int, ResultsStore]  #: System I alone, per training seed
    after: dict[int, ResultsStore]  #: the same after reflection (corrected and held-out routes)
    gated: dict[int, ResultsStore]  #: the same behind the gate
    corrected: list[str]  #: reflection routes whose failures were corrected
    held_out: list[str]  #: routes no reflection touched
    reflect_routes: list[str]
    val_accuracy: list[float]  #: validation accuracy (3 shots) per training seed
    reflected: int  #: corrected samples in the working bank
    samples: int  #: samples in the working bank
    jobs: dict[str, int]  #: reflection jobs per status


def _subset(store: ResultsStore, cases: list[str]) -> RunSummary:
    return summarize([store.results[c] for c in cases if c in store.results])


def write_summary(o: DemoOutcome, out: Path) -> list[str]:
    """Write ``summary.md`` and ``summary.png`` into ``out``; returns the summary's lines."""
    seeds, n = o.seeds, len(o.seeds)
    tag = "{" + ",".join(str(s) for s in seeds) + "}"
    rows: list[Row] = [route_row(a, o.reference[a], f"{a}/results.md") for a in REFERENCE_AGENTS]
    rows.append(seed_row(f"heuristic (System I, {n} training seeds)",
                         [o.before[s].summary() for s in seeds], f"heuristic-before-seed{tag}/results.md",
                         "System I"))
    lifts = []
    if o.corrected:
        rows.append(seed_row(f"heuristic after reflection (in-sample: the {len(o.corrected)} routes whose "
                             "failures were corrected)", [_subset(o.after[s], o.corrected) for s in seeds],
                             f"heuristic-after-seed{tag}/results.md", "after reflection, in-sample"))
        lifts.append(lift("in-sample: the corrected routes", [_subset(o.before[s], o.corrected) for s in seeds],
                          [_subset(o.after[s], o.corrected) for s in seeds]))
    rows.append(seed_row(f"heuristic after reflection (held-out: {len(o.held_out)} test-town routes no "
                         "reflection touched)", [_subset(o.after[s], o.held_out) for s in seeds],
                         f"heuristic-after-seed{tag}/results.md", "after reflection, held-out"))
    gate_runs = [o.gated[s].summary() for s in seeds]
    escalated = sum(r.escalations for r in gate_runs) / max(sum(r.decisions for r in gate_runs), 1)
    rows.append(seed_row(f"heuristic with the gate (System II decided {100 * escalated:.1f}% of the decisions)",
                         gate_runs, f"heuristic-gated-seed{tag}/results.md", "with the gate"))
    lifts.append(lift("held-out: routes no reflection touched", [_subset(o.before[s], o.held_out) for s in seeds],
                      [_subset(o.after[s], o.held_out) for s in seeds]))
    lines = [*table(rows), "",
             f"System I rows: mean ± std over {n} training seeds ({', '.join(map(str, seeds))}) of each seed's "
             f"mean over its routes; the other rows: mean ± std over routes. SUMO seed {o.sumo_seed}. "
             "Validation accuracy (3 shots) per training seed: " + ", ".join(f"{a:.3f}" for a in o.val_accuracy)
             + ".",
             "", "Reflection lift (System I, DS mean ± std over the training seeds):", "", *lift_table(lifts), "",
             f"Reflection routes: every other test-town route ({len(o.reflect_routes)}); failures on "
             f"{len(o.corrected)} of them were corrected ({o.reflected} corrected samples, jobs "
             f"{o.jobs.get('done', 0)} done, {o.jobs.get('failed', 0)} failed). Held-out: the other "
             f"{len(o.held_out)} routes, never reflected on.",
             "The models were not retrained after reflection: the corrections reach them through memory.",
             "", f"memory bank: memory/bank.db ({o.samples} samples, {o.reflected} from reflection); models: "
                 f"heuristic/seed{tag}; plot: summary.png"]
    (out / "summary.md").write_text("\n".join(lines) + "\n")
    plot(rows, lifts, out / "summary.png")
    return lines
