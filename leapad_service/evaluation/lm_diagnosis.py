"""What a language-model System I gets wrong, read from the frames of its drives.

Every frame of a ``heuristic-lm`` run holds the scene it decided on and the compact reply it wrote (key object,
binding rule, the ego's speed and target). The Analytic Process decides again on that scene (its per-episode
state replayed in the frames' order, as when it drives), and its reasoning is distilled into the same compact
reply the LM was trained to write. Where the two decisions differ, the first line of the LM's reply that
differs from the teacher's names the cause: the reply is written in that order and each line conditions the
next, so a wrong key object usually drags a wrong rule behind it, and a reply whose every line is the
teacher's but whose decision is not is a decision inconsistent with its own reasoning. A line whose words
match and whose numbers do not is a number copied (or computed) wrongly.

Two questions the frames alone cannot answer are answered beside the table: how the model's tokenizer splits
the numbers the decision compares, and whether the training bank holds the situations (caption and teacher
decision) the drives reached.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.errors import RunError
from leapad_service.evaluation.results import read_frames, read_run
from leapad_service.learning.lm.reply import compact_reasoning
from leapad_service.schemas import CaseStatus, Frame, MetaAction, SceneDescription
from leapad_service.schemas.memory import non_finite_at

#: the causes, in the order the table lists them
FALLBACK = "fallback (no decision written)"
KEY_OBJECT = "key object wrong"
RULE = "rule wrong"
NUMBERS = "numbers copied wrong"
INCONSISTENT = "decision inconsistent with its own reasoning"
CAUSES = (FALLBACK, KEY_OBJECT, RULE, NUMBERS, INCONSISTENT)
#: the reply's lines, in the order it writes them
LINES = (("key", "Key object:"), ("rule", "Rule:"), ("ego", "Ego:"))
_NUMBER = re.compile(r"[-+]?\d+(?:\.\d+)?")
#: how far an action goes towards moving on; a proposal above the teacher's is the unsafe direction
_BOLDNESS = {MetaAction.STOP: 0, MetaAction.DC: 1, MetaAction.IDLE: 2, MetaAction.LCL: 2, MetaAction.LCR: 2,
             MetaAction.AC: 3}


class DiagnosisError(RunError, ValueError):
    """A folder that holds no language-model System I run to diagnose."""


def reply_lines(text: str) -> dict[str, str]:
    """The compact reply's lines by name (``key``, ``rule``, ``ego``); a line the text lacks is absent."""
    out: dict[str, str] = {}
    for line in (text or "").splitlines():
        line = line.strip()
        for name, prefix in LINES:
            if line.startswith(prefix) and name not in out:
                out[name] = line[len(prefix):].strip()
    return out


def _words(line: str) -> str:
    return _NUMBER.sub("#", line)


def _decimals(number: str) -> int:
    return len(number.split(".")[1]) if "." in number else 0


def same_line(a: str | None, b: str | None) -> bool:
    """Whether two reply lines say the same: the same words, and each number equal to the other's rounded to
    the coarser of the two (a model trained on a format that rounds a gap to the metre wrote it right)."""
    if a is None or b is None:
        return a is b
    if _words(a) != _words(b):
        return False
    for x, y in zip(_NUMBER.findall(a), _NUMBER.findall(b)):
        places = min(_decimals(x), _decimals(y))
        if round(float(x), places) != round(float(y), places):
            return False
    return True


@dataclass(frozen=True)
class Verdict:
    """One frame's diagnosis: the cause of a disagreement (None where the LM decided as the teacher), which
    reply line diverged first, and whether the LM's decision went further than the teacher's."""

    cause: str | None
    line: str | None = None
    bolder: bool = False


def classify(reply: str, action: MetaAction, fallback: bool, reference: str, teacher: MetaAction) -> Verdict:
    """The cause of one decision's disagreement with the teacher, from the LM's reply and the teacher's compact
    reply on the same scene (see the module's docstring for the order of the checks)."""
    if fallback:
        return Verdict(FALLBACK)
    if action is teacher:
        return Verdict(None)
    bolder = _BOLDNESS[action] > _BOLDNESS[teacher]
    mine, ref = reply_lines(reply), reply_lines(reference)
    for name, _ in LINES:
        a, b = mine.get(name), ref.get(name)
        if same_line(a, b):
            continue
        if name == "ego" or (a is not None and b is not None and _words(a) == _words(b)):
            return Verdict(NUMBERS, name, bolder)
        return Verdict(KEY_OBJECT if name == "key" else RULE, name, bolder)
    return Verdict(INCONSISTENT, None, bolder)


def _own_reply(frame: Frame) -> str:
    """The LM's reply lines as the frame recorded them (what the agent appended after them is not the LM's)."""
    return "\n".join(line for line in frame.reasoning.splitlines()
                     if not line.startswith(("Memories:", "A close correction decided")))


@dataclass
class Diagnosis:
    """The counts behind the diagnosis table."""

    frames: int = 0  #: frames with a described scene
    escalated: int = 0  #: decided by System II behind the gate: not the LM's reply, not diagnosed
    agreed: int = 0
    causes: Counter[str] = field(default_factory=Counter)
    lines: Counter[tuple[str, str]] = field(default_factory=Counter)  #: (cause, reply line) of the disagreements
    bolder: Counter[str] = field(default_factory=Counter)
    #: teacher action -> LM action, over the disagreements the LM decided itself
    confusion: Counter[tuple[str, str]] = field(default_factory=Counter)
    #: the reply's lines that differ from the teacher's, over every diagnosed frame (agreeing ones too)
    line_errors: Counter[str] = field(default_factory=Counter)
    #: (caption, teacher decision) of each diagnosed frame, for the coverage question
    situations: list[tuple[str, str, bool]] = field(default_factory=list)
    #: the teacher's compact reply of each diagnosed frame: the numbers the LM had to write
    references: list[str] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        """Everything counted, as JSON-ready values."""
        return {"frames": self.frames, "escalated": self.escalated, "diagnosed": self.diagnosed,
                "agreed": self.agreed, "causes": {c: self.causes.get(c, 0) for c in CAUSES},
                "bolder": {c: self.bolder.get(c, 0) for c in CAUSES},
                "first_wrong_line": {f"{c}: {line}": n for (c, line), n in sorted(self.lines.items())},
                "line_wrong_rate": {name: round(self.line_errors.get(name, 0) / max(self.diagnosed, 1), 4)
                                    for name, _ in LINES},
                "confusion": {f"{t}->{a}": n for (t, a), n in sorted(self.confusion.items())}}

    @property
    def diagnosed(self) -> int:
        """Frames the LM itself decided (or fell back on)."""
        return self.frames - self.escalated

    def add(self, verdict: Verdict, line_errors: Iterable[str], caption: str, teacher: MetaAction,
            action: MetaAction, reference: str) -> None:
        """Count one diagnosed frame."""
        self.line_errors.update(line_errors)
        self.references.append(reference)
        self.situations.append((caption, teacher.value, verdict.cause is None))
        if verdict.cause is None:
            self.agreed += 1
            return
        self.causes[verdict.cause] += 1
        if verdict.line:
            self.lines[(verdict.cause, verdict.line)] += 1
        if verdict.bolder:
            self.bolder[verdict.cause] += 1
        if verdict.cause != FALLBACK:
            self.confusion[(teacher.value, action.value)] += 1


def diagnose_episode(frames: list[dict[str, Any]], teacher: RuleReasoner, diagnosis: Diagnosis, where: str) -> None:
    """Add one episode's frames to ``diagnosis``; the teacher's per-episode state is reset first and replayed
    in the frames' order. A frame that is not a frame raises :class:`DiagnosisError` naming it."""
    teacher.reset()
    for number, raw in enumerate(frames, 1):
        try:
            frame = Frame.model_validate(raw)
        except ValidationError as exc:
            err = exc.errors()[0]
            raise DiagnosisError(f"{where}, frame {number}: not a recorded frame "
                                 f"({'.'.join(map(str, err['loc'])) or 'frame'}: {err['msg']})") from exc
        scene: SceneDescription | None = frame.scene_data
        if scene is None:
            continue
        bad = non_finite_at(scene.model_dump(), "scene_data")
        if bad:  # the frame schema takes NaN, which the teacher's arithmetic would carry silently
            raise DiagnosisError(f"{where}, frame {number}: {bad} is not a finite number")
        decided = teacher.decide(scene)
        diagnosis.frames += 1
        if frame.escalated:
            diagnosis.escalated += 1
            continue
        reference = compact_reasoning(decided.reasoning, scene)
        reply = _own_reply(frame)
        action = frame.model_action or frame.action
        verdict = classify(reply, action, frame.fallback is not None, reference, decided.action)
        mine, ref = reply_lines(reply), reply_lines(reference)
        wrong = [] if frame.fallback else [name for name, _ in LINES if not same_line(mine.get(name), ref.get(name))]
        diagnosis.add(verdict, wrong, scene.caption, decided.action, action, reference)


def diagnose_run(run_dir: str | Path, teacher: RuleReasoner, diagnosis: Diagnosis | None = None) -> Diagnosis:
    """Diagnose every scored case of a ``heuristic-lm`` run (``leapad eval --out`` folder)."""
    doc = read_run(run_dir)
    if doc is None:
        raise DiagnosisError(f"{run_dir} holds no results.json: diagnose the folder of a `leapad eval` run")
    if doc.run.agent != "heuristic-lm":
        raise DiagnosisError(f"{run_dir} is a run of `{doc.run.agent}`: the diagnosis reads the replies of "
                             "`heuristic-lm`")
    out = diagnosis or Diagnosis()
    for result in doc.cases:
        if result.status is CaseStatus.SCORED:
            diagnose_episode(read_frames(run_dir, result.case), teacher, out, result.case_id)
    return out


def coverage(diagnosis: Diagnosis, bank_situations: set[tuple[str, str]]) -> dict[str, float | int]:
    """Whether the training bank holds each diagnosed frame's situation (its caption with the teacher's
    decision), for the frames the LM decided as the teacher and for those it did not."""
    counts = {True: [0, 0], False: [0, 0]}
    for caption, teacher, agreed in diagnosis.situations:
        counts[agreed][0] += (caption, teacher) in bank_situations
        counts[agreed][1] += 1
    return {"agreed_frames": counts[True][1], "agreed_covered": round(counts[True][0] / max(counts[True][1], 1), 4),
            "disagreed_frames": counts[False][1],
            "disagreed_covered": round(counts[False][0] / max(counts[False][1], 1), 4)}


def number_tokens(texts: Iterable[str], tokenize: Any) -> dict[str, float | int]:
    """How ``tokenize`` (text -> token strings) splits the numbers of ``texts``: how many there are, the share
    written as one token, and the mean tokens per number (a whitespace-only piece is not counted)."""
    total = single = 0
    lengths: list[int] = []
    for text in texts:
        for m in _NUMBER.finditer(text):
            pieces = [p for p in tokenize(" " + m.group()) if p.strip()]
            total += 1
            single += len(pieces) == 1
            lengths.append(len(pieces))
    return {"numbers": total, "one_token": round(single / max(total, 1), 4),
            "tokens_per_number": round(sum(lengths) / max(total, 1), 2)}


def table(diagnosis: Diagnosis) -> str:
    """The diagnosis as a Markdown table: per cause, the frames, their share of the LM's failures (decisions
    unlike the teacher's, and fallbacks), how many went further than the teacher, and the reply line that
    diverged first."""
    wrong = sum(diagnosis.causes.values())
    rows = ["| cause | frames | of the failures | bolder than the teacher | first wrong line |",
            "|---|---:|---:|---:|---|"]
    for cause in CAUSES:
        n = diagnosis.causes.get(cause, 0)
        where = ", ".join(f"{line} {c}" for (cz, line), c in sorted(diagnosis.lines.items()) if cz == cause) or "-"
        rows.append(f"| {cause} | {n} | {n / max(wrong, 1):.1%} | {diagnosis.bolder.get(cause, 0)} | {where} |")
    d = diagnosis.diagnosed
    rows.append(f"| **all failures** | **{wrong}** | of {d} decisions ({wrong / max(d, 1):.1%}) | "
                f"{sum(diagnosis.bolder.values())} | - |")
    return "\n".join(rows)
