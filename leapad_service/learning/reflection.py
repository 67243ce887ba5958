"""Reflection (paper, section 3.3 and appendix C), the part that needs no queue: the rules backend's hindsight
analysis that finds the frame where the decision went wrong and writes corrected samples, and the LLM's
reflection. The loop's 10-frame history and the reflection event it produces live in ``sim.history``.
"""

from __future__ import annotations

import re
from typing import Any

from pydantic import BaseModel

from leapad_service.chat_format.prompt import SYSTEM_PROMPT, ReplyFormatError, parse_reply
from leapad_service.config import RulesSettings, Settings
from leapad_service.decision.analytic.llm import LLMError
from leapad_service.learning.ending_hindsight import ending_hindsight
from leapad_service.learning.ending_hindsight import future_lines as ending_future_lines
from leapad_service.learning.hindsight import (
    describe_other,
    find_object,
    find_signal,
    gentle_enough,
    hesitation_verdicts,
    was_ahead,
)
from leapad_service.schemas import (
    InfractionType,
    MemorySampleIn,
    MetaAction,
    SampleSource,
)
from leapad_service.sim.history import HistoryFrame, ReflectionEvent


class Correction(BaseModel):
    """A history frame whose decision should have been different, with the corrected reasoning and decision."""

    frame: HistoryFrame
    decision: MetaAction
    reasoning: str
    key_frame: bool = False


_COLLISIONS = (InfractionType.COLLISION_VEHICLE, InfractionType.COLLISION_PEDESTRIAN, InfractionType.COLLISION_STATIC)
_WHAT = {
    InfractionType.COLLISION_VEHICLE: "the collision with {other}",
    InfractionType.COLLISION_PEDESTRIAN: "hitting pedestrian {other}",
    InfractionType.COLLISION_STATIC: "the collision with {other}",
    InfractionType.RED_LIGHT: "running the red light",
    InfractionType.STOP_SIGN: "running the stop sign",
}


def _key_index(frames: list[HistoryFrame], event: ReflectionEvent, cfg: RulesSettings, period: float) -> int | None:
    """The latest frame from which braking would still have stopped the ego before the event's place."""
    for i in range(len(frames) - 1, -1, -1):
        f = frames[i]
        needed = f.speed * (period + cfg.reaction_s) + f.speed**2 / (2.0 * cfg.max_decel)
        if needed < event.progress_m - f.progress_m:
            return i
    return None


def hindsight(event: ReflectionEvent, cfg: RulesSettings, decision_period_s: float = 0.5,
              v_max: float | None = None) -> list[Correction]:
    """The rules backend's reflection (see :mod:`leapad_service.learning.hindsight`): the key frame and the
    frames after it that needed a different decision, each with the reasoning; empty if none could have helped.

    For a hazard ahead, the latest frame from which braking would still have avoided the event is the key frame
    and gets DC where a gentle slow-down was enough, STOP where it was needed; later frames that did not brake
    enough get the same. For an accident from behind or the side, the frames that braked or stood without
    need get the AC or IDLE the scene allowed.
    """
    inf = event.infraction
    if inf is None:  # blocked or timed out: the simulation's future says where waiting was needless
        cap = v_max if v_max is not None else Settings.model_fields["v_max"].default
        return [Correction(frame=f, decision=d, reasoning=r, key_frame=k)
                for f, d, r, k in ending_hindsight(event, cfg, cap)]
    what = _WHAT[inf.type].format(other=inf.other_id or "it")
    head = f"Reflection on {what} at t={inf.time:.1f} s"
    frames = [f for f in event.history if f.progress_m <= event.progress_m]
    collision = inf.type in _COLLISIONS
    ego_length = next((f.scene.ego_length for f in frames if f.scene is not None), 4.5)
    seen = [o for o in (find_object(f, inf.other_id) for f in frames) if o is not None]
    # from behind or the side: seen but never ahead, or never seen and SUMO has it as the one that ran into the ego
    if collision and (seen or inf.struck) and not any(was_ahead(o, ego_length) for o in seen):
        cap = v_max if v_max is not None else Settings.model_fields["v_max"].default
        verdicts = hesitation_verdicts(frames, inf.other_id or "the other", cfg, cap)
        if not verdicts:
            return []
        key_time = max(verdicts)
        return [Correction(frame=f, decision=verdicts[f.time].decision, key_frame=f.time == key_time,
                           reasoning=f"{head}, which came from behind or the side. At {f.speed:.1f} m/s I chose "
                                     f"{verdicts[f.time].reason} Scene then: {f.caption}.")
                for f in frames if f.time in verdicts]
    key = _key_index(frames, event, cfg, decision_period_s)
    if key is None:
        return []
    out = []
    for j, f in enumerate(frames[key:]):
        other = find_object(f, inf.other_id) if collision else find_signal(f, inf.type)
        decision = MetaAction.DC if collision and other is not None and gentle_enough(other, f.speed, cfg) \
            else MetaAction.STOP
        if j and (f.action is MetaAction.STOP or (decision is MetaAction.DC and f.action is MetaAction.DC)):
            continue  # it already braked as much as needed
        room = event.progress_m - f.progress_m
        needed = f.speed * (decision_period_s + cfg.reaction_s) + f.speed**2 / (2.0 * cfg.max_decel)
        then = f" Then {describe_other(other)}." if other is not None else ""
        why = ("a gentle slow-down would have kept clear of it" if decision is MetaAction.DC
               else f"braking from here needs about {needed:.1f} m, so stopping was still possible")
        reason = (f"{head}, {room:.1f} m ahead of this frame. I drove {f.speed:.1f} m/s and chose "
                  f"{f.action.value}.{then} In hindsight {why}"
                  + (": this is where the decision went wrong." if j == 0 else ": braking was overdue.")
                  + f" Scene then: {f.caption}. Correct decision: {decision.value}.")
        out.append(Correction(frame=f, decision=decision, reasoning=reason, key_frame=j == 0))
    return out


def _event_record(event: ReflectionEvent) -> dict[str, Any]:
    if event.infraction is not None:
        return event.infraction.model_dump(mode="json")
    return {"ending": event.ending.value if event.ending else None, "time": event.time, "waited_s": event.waited_s}


def correction_samples(event: ReflectionEvent, corrections: list[Correction], job_id: str) -> list[MemorySampleIn]:
    """The corrected samples for the memory bank, keyed so a re-run of the job adds nothing."""
    return [
        MemorySampleIn(
            source=SampleSource.REFLECTION, town=event.town, case=event.case, case_id=event.case_id,
            case_hash=event.case_hash, run_id=event.run_id,
            sim_time=c.frame.time, scene_text=c.frame.scene_text, scene=c.frame.scene, caption=c.frame.caption,
            reasoning=c.reasoning, decision=c.decision, corrects_time=c.frame.time, job_id=job_id,
            event=_event_record(event) | {"key_frame": c.key_frame},
            dedup_key=f"reflection|{event.key}|{c.frame.time:.2f}",
        )
        for c in corrections
    ]


REFLECTION_PROMPT = """

# Reflection
An accident or a traffic violation has just happened, or the drive ended without arriving (blocked, timed out).
You receive the event and frames before it (one per second): each with the scene description, the reasoning
and the decision taken then; for an ending, also what the road users did afterwards. Find the key frame: the
latest one from which a different decision would still have avoided the event (for an ending: the first frame
where waiting was not needed). Give the correct
reasoning and decision for that frame. Answer in exactly this format and nothing else:
## Key frame
<the time of the key frame in seconds, as given>
## Reasoning
<corrected step-by-step reasoning for that frame>
## Decision
<one of: AC, DC, IDLE, STOP>
"""

_KEY_FRAME = re.compile(r"^\s*##\s*Key frame\s*\n\s*t?=?\s*(?P<time>-?\d+(?:\.\d+)?)\s*s?\s*\n(?P<rest>.*)$", re.DOTALL)


def reflection_message(event: ReflectionEvent) -> str:
    """The user turn of the reflection prompt: the current event message plus the history, each frame with the
    scene text D and, as the rules reflection reads it, where the road user (or light, or sign) involved was."""
    i = event.infraction
    if i is None:
        ending = event.ending.value if event.ending else "ending"
        lines = [f"Event: the episode ended without arriving ({ending}) at t={event.time:.1f} s, after the ego had "
                 f"waited {event.waited_s:.0f} s, {event.progress_m:.1f} m along the route. No infraction happened: "
                 "find the frame where waiting was not needed, if there was one.", "", "History:"]
        for f in event.history:
            lines += [f"### t={f.time:.1f} s (speed {f.speed:.1f} m/s)", f.scene_text, f"Reasoning: {f.reasoning}",
                      f"Decision: {f.action.value}", ""]
        return "\n".join([*lines, "What the road users did afterwards (the simulation's own future):",
                          *ending_future_lines(event)])
    lines = [f"Event: {_WHAT[i.type].format(other=i.other_id or 'it')} at t={i.time:.1f} s "
             f"({i.type.value}, other actor {i.other_id or '-'} {i.other_type or ''}), "
             f"{event.progress_m:.1f} m along the route.", "", "History:"]
    for f in event.history:
        other = find_object(f, i.other_id) if i.type in _COLLISIONS else find_signal(f, i.type)
        involved = describe_other(other) if other is not None else f"{i.other_id or 'it'} not among the critical objects"
        lines += [f"### t={f.time:.1f} s (speed {f.speed:.1f} m/s, {event.progress_m - f.progress_m:.1f} m before "
                  f"the event)", f.scene_text, f"Involved then: {involved}", f"Reasoning: {f.reasoning}",
                  f"Decision: {f.action.value}", ""]
    return "\n".join(lines)


def parse_reflection(text: str, event: ReflectionEvent) -> Correction:
    """The key frame and corrected (R, S) from a reflection reply; ReplyFormatError if it is malformed."""
    match = _KEY_FRAME.match(text or "")
    if match is None:
        raise ReplyFormatError("expected '## Key frame' with a time, then '## Reasoning' and '## Decision'")
    reasoning, action = parse_reply(match.group("rest"))
    t = float(match.group("time"))
    frame = min(event.history, key=lambda f: abs(f.time - t))
    if abs(frame.time - t) > 1.0:
        raise ReplyFormatError(f"no history frame at t={t:.1f} s")
    return Correction(frame=frame, decision=action, reasoning=reasoning, key_frame=True)


def llm_reflect(event: ReflectionEvent, llm: Any) -> list[Correction]:
    """Reflection by the Analytic Process's LLM with the paper's reflection prompt (one repair request)."""
    messages = [{"role": "system", "content": SYSTEM_PROMPT + REFLECTION_PROMPT},
                {"role": "user", "content": reflection_message(event)}]
    reply = llm.complete(messages)
    try:
        return [parse_reflection(reply, event)]
    except ReplyFormatError as first:
        messages += [{"role": "assistant", "content": reply},
                     {"role": "user", "content": f"Your answer could not be used: {first}. Answer again in the format."}]
        reply = llm.complete(messages)
        try:
            return [parse_reflection(reply, event)]
        except ReplyFormatError as second:
            raise LLMError(f"unparsable reflection after one repair request: {second}") from second
