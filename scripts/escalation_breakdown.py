"""Why a gated System I run escalated, from its frames: each escalated frame's checks grouped by kind, and
System II's answer against System I's proposal (more cautious, the same, less cautious).

    python scripts/escalation_breakdown.py RUN_DIR... [--out table.md]

RUN_DIR is a results folder of `leapad eval` (its `frames/*.jsonl`). The table goes to stdout or ``--out``.
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

from leapad_service.decision.gate import CAUTION
from leapad_service.schemas import MetaAction

#: the gate's sentences (decision/gate.py), by how each starts or what it says
KINDS = (("unexplained wait", "I have waited"), ("confidence", "System I's confidence"), ("red light", "red light "),
         ("yellow light", "yellow light "), ("pedestrian", "pedestrian "), ("time to collision", "time to collision"),
         ("leader", "ahead in my path"), ("junction right of way", "has the right of way where our paths meet"))


def kind_of(reason: str) -> str:
    """The check a reason sentence of the gate comes from."""
    for kind, marker in KINDS:
        if reason.startswith(marker) or marker in reason:
            return kind
    return "other"


def breakdown(runs: list[Path]) -> list[str]:
    """The table's lines for the frames of ``runs``."""
    decisions, checks, answers = 0, Counter[str](), Counter[str]()
    for run in runs:
        for path in sorted((run / "frames").glob("*.jsonl")):
            for line in path.read_text().splitlines():
                frame = json.loads(line)
                decisions += 1
                if not frame.get("escalated"):
                    continue
                checks[" + ".join(sorted({kind_of(r) for r in frame["escalation"].split("; ")}))] += 1
                proposed, decided = CAUTION.get(MetaAction(frame["proposal"]), 1), CAUTION.get(
                    MetaAction(frame["action"]), 1)
                answers["more cautious" if decided > proposed else "the same" if decided == proposed
                        else "less cautious"] += 1
    escalated = sum(checks.values())
    share = (lambda n: f"{100 * n / decisions:.1f}%") if decisions else (lambda n: "-")
    lines = [f"{len(runs)} runs, {decisions} decisions, {escalated} escalated ({share(escalated)}).", "",
             "| failed checks | frames | of all decisions |", "|---|---:|---:|"]
    lines += [f"| {k} | {n} | {share(n)} |" for k, n in checks.most_common()]
    lines += ["", "| System II's answer, against System I's proposal | frames | of all decisions |", "|---|---:|---:|"]
    lines += [f"| {k} | {answers[k]} | {share(answers[k])} |" for k in ("more cautious", "the same", "less cautious")]
    return lines


def main() -> None:
    """Print or write the table."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    text = "\n".join(breakdown(args.runs)) + "\n"
    if args.out:
        args.out.write_text(text)
    else:
        print(text, end="")


if __name__ == "__main__":
    main()
