"""The rules backend's reflection on an episode that ended without an infraction but without arriving: blocked
(standing too long) or timed out.

The simulation's own future says where waiting was not needed. A waiting frame (the ego slow or standing and
choosing not to go) was safe to leave when every road user whose path met the ego's in that frame stood still
for the rest of the wait and never entered the shared conflict area: it was waiting for the ego, so the ego's
wait was a deadlock. Nothing is corrected where the evidence says otherwise: a red light, a road user that
moved through the area, or a leader standing right ahead that the ego could not have passed.
"""

from __future__ import annotations

from leapad_service.config import RulesSettings
from leapad_service.decision.analytic.rules import RuleReasoner
from leapad_service.schemas import CriticalObject, MetaAction, ObjectCategory, PathRelation
from leapad_service.sim.history import HistoryFrame, ObjectFuture, ReflectionEvent

#: the paths that meet the ego's at a conflict area: the road users a wait is for
_CONFLICTING = (PathRelation.CROSSING, PathRelation.MERGING, PathRelation.ON_CROSSING, PathRelation.TO_CROSSING)
#: a speed below which a road user counts as standing [m/s]
STANDING = 0.5
#: the ego was waiting in a frame at or below this speed [m/s]
WAITING = 1.0
#: at most this many frames of one wait are corrected (the first is the key frame)
MAX_CORRECTIONS = 3


def _holds_ego(obj: CriticalObject, cfg: RulesSettings) -> str | None:
    """Why ``obj`` made waiting necessary whatever the others did, or None."""
    if obj.category is ObjectCategory.TRAFFIC_LIGHT and obj.state in ("red", "yellow"):
        return f"the {obj.state} light {obj.id}"
    if obj.path is PathRelation.LEADER and obj.gap is not None and obj.gap <= cfg.standstill_gap_m + 2.0:
        return f"{obj.category.value} {obj.id} standing right ahead"
    return None


def waiting_was_needless(frame: HistoryFrame, future: list[ObjectFuture], cfg: RulesSettings,
                         v_max: float) -> str | None:
    """The evidence that leaving this waiting frame was safe, as a sentence, or None where there is none."""
    if frame.scene is None or frame.speed > WAITING or frame.action is MetaAction.AC:
        return None
    if any(_holds_ego(o, cfg) for o in frame.scene.objects):
        return None
    awaited = [o for o in frame.scene.objects if o.path in _CONFLICTING]
    if not awaited:
        # nobody to wait for: hesitation, if the rules reasoner, deciding this scene afresh, would have gone
        rules = RuleReasoner(cfg, v_max).decide(frame.scene)
        if rules.action in (MetaAction.AC, MetaAction.IDLE):
            return f"no road user's path met mine, and the traffic rules allowed {rules.action.value}"
        return None
    after = {f.id: f for f in future}
    waiting = []
    for obj in awaited:
        fut = after.get(obj.id)
        if fut is None or fut.entered or fut.max_speed > STANDING:
            return None  # it moved on or through the area: the wait may have been for it
        waiting.append(f"{obj.category.value} {obj.id} stood {fut.seen_s:.0f} s (at most {fut.max_speed:.1f} m/s) "
                       "and never entered the conflict area")
    return "the road users I waited for were waiting for me: " + "; ".join(waiting)


def ending_hindsight(event: ReflectionEvent, cfg: RulesSettings,
                     v_max: float) -> list[tuple[HistoryFrame, MetaAction, str, bool]]:
    """(frame, correct decision, reasoning, key frame?) for the waiting frames the future shows were deadlocks;
    empty when it shows none."""
    what = {"agent_blocked": "blocked", "ego_removed": "with SUMO teleporting the standing ego"}.get(
        event.ending.value if event.ending is not None else "", "timed out")
    out: list[tuple[HistoryFrame, MetaAction, str, bool]] = []
    for frame in event.history:
        evidence = waiting_was_needless(frame, event.future.get(frame.time, []), cfg, v_max)
        if evidence is None:
            continue
        reason = (f"Reflection on the episode that ended {what} after the ego had waited {event.waited_s:.0f} s "
                  f"(t={event.time:.1f} s). At t={frame.time:.1f} s I drove {frame.speed:.1f} m/s and chose "
                  f"{frame.action.value}, but waiting was not needed: {evidence}. The way stayed clear, so "
                  f"proceeding was safe"
                  + (": this is where the wait became a deadlock." if not out else ".")
                  + f" Scene then: {frame.caption}. Correct decision: AC.")
        out.append((frame, MetaAction.AC, reason, not out))
        if len(out) == MAX_CORRECTIONS:
            break
    return out


def future_lines(event: ReflectionEvent) -> list[str]:
    """The evidence for the LLM's reflection on an ending: per history frame, what its road users did next."""
    lines = []
    for frame in event.history:
        futures = event.future.get(frame.time, [])
        if futures:
            lines.append(f"After t={frame.time:.1f} s: " + "; ".join(
                f"{f.id} stayed in view {f.seen_s:.0f} s, top speed {f.max_speed:.1f} m/s, "
                f"{'entered' if f.entered else 'never entered'} the conflict area" for f in futures))
    return lines
