"""The ``rules`` backend of the Analytic Process: a deliberate traffic-rule reasoner.

It decides from the :class:`~leapad_service.schemas.SceneDescription` alone (the same information the scene
text D gives an LLM) and keeps no state between decisions. Each critical object, light and sign is analysed on
its own and yields speed bounds with the reason for each (:mod:`.vehicle_rules`, :mod:`.road_user_rules`):
*hard* bounds come from what the ego must be able to stop for (leaders, pedestrians on or walking into its
path, red lights, stop signs, the conflict points of vehicles with the right of way), *soft* ones from good
practice (the two-second rule, passing slowly beside pedestrians, cruising at the limit). A wait that only the
ego's moving can end (a road user standing clear of its path, or one that waits for the ego in turn) ends
after a bounded time with a checked creep (:mod:`.deadlock`), a vehicle standing in the ego's lane is passed
by a free lane beside (:mod:`.passing`). The tightest bound, compared with the ego's speed and target, gives
the meta-action, and the analysis is written out in the paper's ``## Reasoning`` / ``## Decision`` format.
"""

from __future__ import annotations

import math

from leapad_service.config import RulesSettings
from leapad_service.decision.analytic.bounds import MOVING, Bound, Kinematics
from leapad_service.decision.analytic.deadlock import release
from leapad_service.decision.analytic.passing import pass_standing
from leapad_service.decision.analytic.road_user_rules import light_bounds, pedestrian_bounds, stop_sign_bounds
from leapad_service.decision.analytic.vehicle_rules import conflict_bounds, leader_bounds, oncoming_bounds
from leapad_service.perception.text import object_line
from leapad_service.schemas import CriticalObject, Decision, MetaAction, ObjectCategory, PathRelation, SceneDescription

#: Below this speed a hard bound is honoured to within HARD_SLACK. A hard bound this low comes from a stop point
#: a few metres ahead (stop_speed(4.8 m) = 3 m/s), so an excess of half a metre per second over one decision
#: period eats most of the margin left; at higher speeds the bound has seconds of room and the wider tolerance
#: avoids DC/AC chatter.
LOW_SPEED = 3.0  # [m/s]
HARD_SLACK = 0.2  # [m/s]
STOP_BELOW = 0.5  #: a hard bound under this stops the ego [m/s]


class RuleReasoner:
    """Offline Analytic Process: a pure function of the scene and its own traffic-rule parameters."""

    backend = "rules"

    def __init__(self, cfg: RulesSettings, v_max: float, stop_zone_m: float = 4.0) -> None:
        self.cfg = cfg
        self.v_max = v_max
        self.stop_zone_m = stop_zone_m
        self.kinematics = Kinematics(cfg, v_max)

    def reset(self) -> None:
        """Nothing to forget: every decision depends on its scene alone (kept so all deciders reset alike)."""

    def _object_bounds(self, obj: CriticalObject, scene: SceneDescription) -> list[Bound]:
        k = self.kinematics
        if obj.category is ObjectCategory.TRAFFIC_LIGHT:
            return light_bounds(k, obj, scene)
        if obj.category is ObjectCategory.STOP_SIGN:
            return stop_sign_bounds(k, obj, scene, self.stop_zone_m)
        if obj.category is ObjectCategory.PEDESTRIAN:
            return pedestrian_bounds(k, obj, scene)
        if obj.path is PathRelation.LEADER and obj.gap is not None:
            # closing_speed is measured along the ego's path, so it also holds for a leader in a bend.
            lead = scene.ego.speed - obj.closing_speed
            if lead < -MOVING:
                return oncoming_bounds(k, obj, obj.gap, scene)
            return leader_bounds(k, obj, obj.gap, max(lead, 0.0))
        if obj.conflict is not None:
            return conflict_bounds(k, obj, scene)
        return []

    def bounds(self, scene: SceneDescription) -> list[Bound]:
        """Every speed bound of the scene, cruise first."""
        cruise = min(self.v_max, scene.ego.speed_limit)
        out = [Bound(cruise, False, f"cruise at the speed limit {cruise:.1f} m/s")]
        route = scene.route
        # (read in the order the scene text renders them: the limit is shown only before a junction)
        if (not route.in_junction and route.junction_distance is not None and route.turn_speed is not None
                and route.turn_speed < cruise):
            # slow down before the junction, not in it: its internal lanes' limit follows their curve
            room = max(route.junction_distance, 0.0)
            turn = math.sqrt(route.turn_speed**2 + 2.0 * self.cfg.comfort_decel * room)
            if turn < cruise:
                out.append(Bound(turn, False, f"the {route.manoeuvre.value} {room:.1f} m ahead is driven at "
                                              f"{route.turn_speed:.1f} m/s at most: slow to {turn:.1f} m/s"))
        for obj in scene.objects:
            out += [release(b, scene, self.kinematics) for b in self._object_bounds(obj, scene)]
        return out

    def choose(self, bounds: list[Bound], speed: float, target: float) -> tuple[MetaAction, Bound]:
        """The meta-action for the tightest bound."""
        binding = min(bounds, key=lambda b: (b.speed, not b.hard))
        hard = min((b.speed for b in bounds if b.hard), default=math.inf)
        if hard < STOP_BELOW or speed - hard > 2.0:
            return MetaAction.STOP, binding
        desired = binding.speed
        if binding.hard and speed < LOW_SPEED and target > desired + HARD_SLACK:
            return MetaAction.DC, binding  # a hard bound at low speed: never aim above it (see LOW_SPEED)
        if desired < target - 0.5 or (speed - desired > 0.7 and target >= speed):
            return MetaAction.DC, binding
        if target + 1.0 <= desired + 0.3:
            return MetaAction.AC, binding
        return MetaAction.IDLE, binding

    def decide(self, scene: SceneDescription) -> Decision:
        """Analyse the scene and decide, with the reasoning written out."""
        ego = scene.ego
        bounds = self.bounds(scene)
        action, binding = self.choose(bounds, ego.speed, ego.target_speed)
        # A lane change passes the one road user that holds the ego: where another hard bound (a red light, a
        # second leader) would stop it as well, it stops for that first, as the lane change keeps its speed.
        others = min((b.speed for b in bounds if b.hard and b.object_id != binding.object_id), default=math.inf)
        if action is MetaAction.STOP and others >= STOP_BELOW:
            passing = pass_standing(self.kinematics, scene, binding)
            if passing is not None:
                action, binding = passing
                bounds.append(binding)
        lines = ["Scene analysis:"]
        lines += [object_line(o) for o in scene.objects] or ["- no critical objects"]
        lines.append("Constraints on my speed:")
        lines += [f"- {'must' if b.hard else 'should'}: {b.reason}" for b in bounds]
        lines.append(
            f"Ego speed {ego.speed:.1f} m/s, target {ego.target_speed:.1f} m/s. The binding constraint is: "
            f"{binding.reason}. So I choose {action.value}."
        )
        ids = [b.object_id for b in bounds if b.object_id and b.speed <= binding.speed + 0.5]
        return Decision(action=action, reasoning="\n".join(lines), objects=list(dict.fromkeys(ids)),
                        backend=self.backend)
