"""The gate between the two processes: System I's proposal is checked against the hard constraints of the scene
and its calibrated confidence; a proposal that fails either is decided by System II for that frame.

The check is deliberately cheap and one-sided: it never asks whether slowing down is wise, only whether an
action that keeps or gains speed (AC, IDLE) leaves the ego unable to respect a constraint it can see (a red
light, a yellow one it can still stop at, a pedestrian on a crossing or at the edge of one that is theirs, a
leader, a road user with the right of way at a junction conflict, a short time to collision), and whether
System I is sure that nothing more cautious is called for. While the ego moves, a STOP always passes and a DC
fails only where System I itself doubts it should not stop; once it has waited ``patience_s`` (the rules'
bounded waiting), System I's doubt that waiting on is right is escalated too, since that doubt is what leaves
an ego blocked, and so is any wait the scene does not explain (no red light, stop sign or queue ahead). The
gate escalates doubt, it does not drive.
"""

from __future__ import annotations

from dataclasses import dataclass

from leapad_service.config import GateSettings, RulesSettings
from leapad_service.decision.analytic.bounds import comfortable_stop
from leapad_service.schemas import (
    Conflict,
    ConflictKind,
    CriticalObject,
    MetaAction,
    ObjectCategory,
    PathRelation,
    RightOfWay,
    SceneDescription,
)

#: conflicts at a junction, where SUMO's junction model says who goes first
_JUNCTION = (ConflictKind.CROSS, ConflictKind.MERGE)
_MOVING = 0.1  #: [m/s] below this a road user is taken as standing
#: a standing leader this much beyond the standstill gap still holds the ego in a queue [m]
QUEUE_SLACK_M = 3.0

#: what a standing ego's waiting is made of: either keeps it where it is
WAITING = (MetaAction.DC, MetaAction.STOP)

#: actions that keep or gain speed: the only ones a hard constraint can veto
_PRESSING = (MetaAction.AC, MetaAction.IDLE, MetaAction.LCL, MetaAction.LCR)


@dataclass(frozen=True)
class GateVerdict:
    """Whether System II must decide this frame, and every reason it must (empty when the proposal passes)."""

    reasons: tuple[str, ...] = ()

    @property
    def escalate(self) -> bool:
        """True when any check failed."""
        return bool(self.reasons)


def speed_after(action: MetaAction, scene: SceneDescription, v_max: float) -> float:
    """The speed the ego would hold after ``action``: its new target, or its current speed where it is still
    faster than that target (the executor's PID takes time to shed it) [m/s]."""
    ego = scene.ego
    target = {MetaAction.AC: min(ego.target_speed + 1.0, v_max), MetaAction.DC: max(ego.target_speed - 1.0, 0.0),
              MetaAction.STOP: 0.0}.get(action, ego.target_speed)
    return max(target, ego.speed) if action in _PRESSING else target


def stopping_distance(speed: float, rules: RulesSettings) -> float:
    """Distance to come to a stop from ``speed`` with a planned stop: one reaction period at that speed, then the
    comfortable deceleration [m]."""
    return speed * rules.reaction_s + speed * speed / (2.0 * rules.comfort_decel)


def _distance_to(obj: CriticalObject) -> float:
    if obj.conflict is not None:
        return obj.conflict.ego_distance
    return obj.gap if obj.gap is not None else obj.distance


def _overlap_s(c: Conflict, other_speed: float, v: float, ego_length: float, margin: float) -> float | None:
    """How close in time the ego, holding ``v``, and a road user coming to the same conflict area would use it
    (0 where their times in it overlap); None when they miss each other by more than ``margin`` [s]."""
    if v < _MOVING or c.ego_distance <= 0.0 or c.other_time is None or other_speed < _MOVING:
        return None  # standing, already in it, or the other is not coming
    ego_in, ego_out = c.ego_distance / v, (c.ego_exit + ego_length) / v
    other_in, other_out = c.other_time, max(c.other_exit, 0.0) / other_speed
    gap = max(other_in - ego_out, ego_in - other_out, 0.0)
    return gap if gap < margin else None


def hard_constraint_failures(action: MetaAction, scene: SceneDescription, rules: RulesSettings,
                             gate: GateSettings, v_max: float) -> list[str]:
    """The hard constraints of ``scene`` that ``action`` would break, each as a sentence for the frame."""
    if action not in _PRESSING:
        return []
    v = speed_after(action, scene, v_max)
    need = stopping_distance(v, rules)
    failures = []
    for obj in scene.objects:
        if obj.category is ObjectCategory.TRAFFIC_LIGHT and obj.state == "red":
            room = obj.distance - rules.stop_line_margin_m
            if room <= need:
                failures.append(f"red light {obj.id} {obj.distance:.1f} m ahead, inside the {need:.1f} m needed "
                                f"to stop from {v:.1f} m/s")
        elif obj.category is ObjectCategory.TRAFFIC_LIGHT and obj.state == "yellow" and comfortable_stop(
                obj.distance, scene.ego.speed, rules.comfort_decel):
            failures.append(f"yellow light {obj.id} {obj.distance:.1f} m ahead, where a comfortable stop is still "
                            f"possible from {scene.ego.speed:.1f} m/s: {action.value} would not stop")
        elif obj.category is ObjectCategory.PEDESTRIAN and obj.path is PathRelation.ON_CROSSING and (
                obj.conflict is None or obj.conflict.other_exit > 0):
            room = _distance_to(obj) - rules.pedestrian_gap_m
            if room <= need:
                failures.append(f"pedestrian {obj.id} on a crossing of my path {_distance_to(obj):.1f} m ahead, "
                                f"inside the {need:.1f} m needed to stop from {v:.1f} m/s")
        elif (obj.category is ObjectCategory.PEDESTRIAN and obj.path is PathRelation.TO_CROSSING
              and (c := obj.conflict) is not None and c.right_of_way is RightOfWay.OTHER and c.ego_distance > 0.0):
            # at the edge of a crossing that SUMO's junction model gives them (a zebra, their green), walking or
            # standing with their walk leading over it: they may step on at any moment, as the rules assume
            room = c.ego_distance - rules.pedestrian_gap_m
            if room <= need:
                failures.append(f"pedestrian {obj.id} about to cross my path where they have the right of way, "
                                f"{c.ego_distance:.1f} m ahead, inside the {need:.1f} m needed to stop from "
                                f"{v:.1f} m/s")
        elif obj.path is PathRelation.LEADER and obj.gap is not None:
            # the leader brakes too: what matters is the difference of the two stopping distances
            lead = obj.speed * obj.speed / (2.0 * rules.comfort_decel)
            room = obj.gap + lead - rules.standstill_gap_m
            if room <= need:
                failures.append(f"{obj.category.value} {obj.id} ahead in my path, gap {obj.gap:.1f} m at "
                                f"{obj.speed:.1f} m/s: inside my stopping distance from {v:.1f} m/s")
        elif (c := obj.conflict) is not None and c.kind in _JUNCTION and c.right_of_way is RightOfWay.OTHER:
            overlap = _overlap_s(c, obj.speed, v, scene.ego_length, rules.yield_margin_s)
            if overlap is not None:
                failures.append(f"{obj.category.value} {obj.id} has the right of way where our paths meet "
                                f"{c.ego_distance:.1f} m ahead and gets there {overlap:.1f} s from me at "
                                f"{v:.1f} m/s, inside the {rules.yield_margin_s:g} s margin")
        if obj.ttc is not None and obj.ttc < gate.ttc_s and obj.category not in (ObjectCategory.TRAFFIC_LIGHT,
                                                                                  ObjectCategory.STOP_SIGN):
            failures.append(f"time to collision with {obj.category.value} {obj.id} {obj.ttc:.1f} s, under "
                            f"{gate.ttc_s:g} s")
    return list(dict.fromkeys(failures))


def explained_wait(scene: SceneDescription, rules: RulesSettings) -> bool:
    """Whether the scene itself explains a standing ego's wait: a red or yellow light, a stop sign not yet
    served, or a road user standing in its path close ahead (a queue)."""
    for obj in scene.objects:
        if obj.category is ObjectCategory.TRAFFIC_LIGHT and obj.state in ("red", "yellow"):
            return True
        if obj.category is ObjectCategory.STOP_SIGN and obj.state != "stopped":
            return True
        if (obj.path is PathRelation.LEADER and obj.gap is not None and obj.speed < _MOVING
                and obj.gap <= rules.standstill_gap_m + QUEUE_SLACK_M):
            return True
    return False


#: how cautious each speed action is: System II answering with a higher one is what the gate guards against
CAUTION = {MetaAction.AC: 0, MetaAction.IDLE: 1, MetaAction.DC: 2, MetaAction.STOP: 3}


def cautious_enough(action: MetaAction, probs: dict[MetaAction, float]) -> float:
    """System I's probability that no more cautious action than ``action`` is called for: the mass of the
    actions at most as cautious as it. Doubt between AC and IDLE leaves a DC as sure as DC alone; doubt whether
    to brake does not. A lane change has no place on that scale: its own probability."""
    level = CAUTION.get(action)
    if level is None:
        return probs.get(action, 0.0)
    return min(1.0, sum(p for a, p in probs.items() if a in CAUTION and CAUTION[a] <= level))


def check(action: MetaAction, confidence: float | None, scene: SceneDescription, rules: RulesSettings,
          gate: GateSettings, v_max: float, probs: dict[MetaAction, float] | None = None,
          wait_confirmed_s: float | None = None) -> GateVerdict:
    """The gate's verdict on System I proposing ``action`` with ``confidence``, its calibrated probability, and
    ``probs``, its distribution over the actions (None for either: the model gave none, and only the hard
    constraints are checked). ``gate.doubt`` says which confidence is held against ``gate.min_confidence``.
    ``wait_confirmed_s``: how long the ego had waited when System II last answered that this wait goes on (it
    is asked again ``gate.wait_recheck_s`` later)."""
    reasons = hard_constraint_failures(action, scene, rules, gate, v_max)
    waited = scene.ego.waiting_s
    recheck = wait_confirmed_s is None or waited - wait_confirmed_s >= gate.wait_recheck_s
    if action in WAITING and waited >= rules.patience_s and recheck and not explained_wait(scene, rules):
        # a confident System I can stand forever where the rules' bounded waiting would go on; a red light or a
        # queue explains a long wait, anything else is System II's to end (a deadlock is what it ends)
        reasons.append(f"I have waited {waited:.0f} s with no red light, stop sign or standing queue ahead to "
                       "explain it")
    if gate.doubt == "caution" and probs is not None and action in WAITING and waited >= rules.patience_s:
        # a wait long enough for the rules' own bounded waiting to reconsider it: doubt about going on waiting
        # is what can leave the ego blocked, so it is escalated too
        sure = sum(probs.get(a, 0.0) for a in WAITING)
        if sure < gate.min_confidence:
            reasons.append(f"System I's confidence that waiting longer is called for, after {waited:.0f} s, "
                           f"{sure:.2f}, is under {gate.min_confidence:g}")
    elif gate.doubt == "caution" and probs is not None:
        sure = cautious_enough(action, probs)
        if sure < gate.min_confidence:
            reasons.append(f"System I's confidence that nothing more cautious than {action.value} is called for, "
                           f"{sure:.2f}, is under {gate.min_confidence:g}")
    elif confidence is not None and confidence < gate.min_confidence:
        reasons.append(f"System I's confidence {confidence:.2f} is under {gate.min_confidence:g}")
    return GateVerdict(tuple(reasons))
