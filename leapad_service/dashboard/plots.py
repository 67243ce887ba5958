"""The evaluation plots as PNG (matplotlib): DS per route of a run, the SSM distributions of several runs, and the
speed profile of one episode against other runs' (the expert's) on the same case. Each is a plain image a reader
can save."""

from __future__ import annotations

import io
from collections import defaultdict
from typing import TYPE_CHECKING, Any

from leapad_service.evaluation.metrics import blocked, collided, success
from leapad_service.schemas import CaseResult

if TYPE_CHECKING:  # matplotlib is imported on first use
    from matplotlib.figure import Figure

#: bar colours by outcome, colour-blind safe (Okabe-Ito)
OUTCOME_COLOURS = {"success": "#009E73", "collision": "#D55E00", "blocked": "#E69F00", "other": "#56B4E9"}


def _pyplot() -> Any:  # the matplotlib.pyplot module, imported on first use
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _png(fig: Figure) -> bytes:
    plt = _pyplot()
    buf = io.BytesIO()
    try:
        fig.savefig(buf, format="png", bbox_inches="tight")
    finally:
        plt.close(fig)
    return buf.getvalue()


def outcome(r: CaseResult) -> str:
    """success, collision, blocked or other: what a route's bar is coloured by."""
    if success(r):
        return "success"
    if collided(r):
        return "collision"
    return "blocked" if blocked(r) else "other"


def ds_per_route_png(run_id: str, records: list[CaseResult]) -> bytes:
    """Horizontal bars of each route's DS (the mean over its seeds), coloured by the outcome of its first seed."""
    plt = _pyplot()
    from matplotlib.patches import Patch

    by_case: dict[str, list[CaseResult]] = defaultdict(list)
    for r in records:
        by_case[r.case_id].append(r)
    cases = sorted(by_case)
    fig, ax = plt.subplots(figsize=(7, max(2.0, 0.28 * len(cases) + 1.2)), dpi=90)
    means = [sum(r.ds for r in by_case[c]) / len(by_case[c]) for c in cases]
    colours = [OUTCOME_COLOURS[outcome(min(by_case[c], key=lambda r: r.seed))] for c in cases]
    ax.barh(range(len(cases)), means, color=colours)
    ax.set_yticks(range(len(cases)), cases, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlim(0, 100)
    ax.set_xlabel("Driving Score [%] (mean over seeds)")
    ax.set_title(f"DS per route: {run_id}", fontsize=10)
    ax.legend(handles=[Patch(color=colour, label=name) for name, colour in OUTCOME_COLOURS.items()],
              loc="lower right", fontsize=7, framealpha=0.9)
    return _png(fig)


def ssm_png(runs: list[tuple[str, list[CaseResult]]]) -> bytes:
    """Per run, the distribution over its episodes of the minimum TTC and the maximum DRAC SUMO's SSM device logged
    (box plots with every episode as a point; episodes without a conflict have neither)."""
    plt = _pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(max(7.0, 1.1 * len(runs) + 4), 4), dpi=90)
    positions = list(range(1, len(runs) + 1))
    for ax, field, label, threshold in ((axes[0], "min_ttc_s", "minimum TTC per episode [s]", 3.0),
                                        (axes[1], "max_drac", "maximum DRAC per episode [m/s²]", 3.0)):
        data = [[float(getattr(r.ssm, field)) for r in records if r.ssm and getattr(r.ssm, field) is not None]
                for _, records in runs]
        filled = [(p, d) for p, d in zip(positions, data) if d]
        if filled:
            ax.boxplot([d for _, d in filled], positions=[p for p, _ in filled], widths=0.5)
            for p, d in filled:
                ax.plot([p] * len(d), d, "o", color="#0072B2", alpha=0.5, markersize=3)
        ax.axhline(threshold, color="#D55E00", linestyle="--", linewidth=1, label=f"SUMO threshold {threshold:g}")
        ax.set_xticks(positions, [f"{name}\n(n={len(d)})" for (name, _), d in zip(runs, data)], fontsize=8,
                      rotation=20, ha="right")
        ax.set_xlim(0.4, len(runs) + 0.6)
        ax.set_ylim(bottom=0)
        ax.set_ylabel(label)
        ax.legend(fontsize=7, loc="upper right")
    fig.suptitle("Surrogate safety (SUMO SSM device, conflicts of the ego)", fontsize=10)
    return _png(fig)


def speed_profile_png(case_id: str, series: list[tuple[str, list[dict[str, Any]]]]) -> bytes:
    """Speed against distance along the route for one case, one line per run (its recorded decisions)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 3.4), dpi=90)
    for label, frames in series:
        if frames:
            start = frames[0]["progress_m"]
            ax.plot([f["progress_m"] - start for f in frames], [f["speed"] for f in frames], label=label,
                    linewidth=1.4)
    ax.set_xlabel("distance along the route [m]")
    ax.set_ylabel("speed [m/s]")
    ax.set_ylim(bottom=0)
    ax.set_title(f"Speed profile: {case_id}", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return _png(fig)
