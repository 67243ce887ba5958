"""The gate between the two processes: System I's proposal is checked against the hard constraints of the scene
and its calibrated confidence; a proposal that fails either is decided by System II for that frame.

The check is deliberately cheap and one-sided: it never asks whether slowing down is wise, only whether an
action that keeps or gains speed (AC, IDLE) leaves the ego unable to respect a constraint it can see. Slowing
down (DC, STOP) always passes: the gate escalates doubt, it does not drive.
"""

from __future__ import annotations

from dataclasses import dataclass

from leapad_service.config import GateSettings, RulesSettings
from leapad_service.schemas import CriticalObject, MetaAction, ObjectCategory, PathRelation, SceneDescription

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
        elif obj.category is ObjectCategory.PEDESTRIAN and obj.path is PathRelation.ON_CROSSING and (
                obj.conflict is None or obj.conflict.other_exit > 0):
            room = _distance_to(obj) - rules.pedestrian_gap_m
            if room <= need:
                failures.append(f"pedestrian {obj.id} on a crossing of my path {_distance_to(obj):.1f} m ahead, "
                                f"inside the {need:.1f} m needed to stop from {v:.1f} m/s")
        elif obj.path is PathRelation.LEADER and obj.gap is not None:
            # the leader brakes too: what matters is the difference of the two stopping distances
            lead = obj.speed * obj.speed / (2.0 * rules.comfort_decel)
            room = obj.gap + lead - rules.standstill_gap_m
            if room <= need:
                failures.append(f"{obj.category.value} {obj.id} ahead in my path, gap {obj.gap:.1f} m at "
                                f"{obj.speed:.1f} m/s: inside my stopping distance from {v:.1f} m/s")
        if obj.ttc is not None and obj.ttc < gate.ttc_s and obj.category not in (ObjectCategory.TRAFFIC_LIGHT,
                                                                                  ObjectCategory.STOP_SIGN):
            failures.append(f"time to collision with {obj.category.value} {obj.id} {obj.ttc:.1f} s, under "
                            f"{gate.ttc_s:g} s")
    return list(dict.fromkeys(failures))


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
          gate: GateSettings, v_max: float, probs: dict[MetaAction, float] | None = None) -> GateVerdict:
    """The gate's verdict on System I proposing ``action`` with ``confidence``, its calibrated probability, and
    ``probs``, its distribution over the actions (None for either: the model gave none, and only the hard
    constraints are checked). ``gate.doubt`` says which confidence is held against ``gate.min_confidence``."""
    reasons = hard_constraint_failures(action, scene, rules, gate, v_max)
    if gate.doubt == "caution" and probs is not None:
        sure = cautious_enough(action, probs)
        if sure < gate.min_confidence:
            reasons.append(f"System I's confidence that nothing more cautious than {action.value} is called for, "
                           f"{sure:.2f}, is under {gate.min_confidence:g}")
    elif confidence is not None and confidence < gate.min_confidence:
        reasons.append(f"System I's confidence {confidence:.2f} is under {gate.min_confidence:g}")
    return GateVerdict(tuple(reasons))
