"""Speed bounds and the kinematics every rule of the rules reasoner shares (pure functions of the scene).

A rule turns one critical object, light or sign into bounds: a speed the ego should not exceed and why. *Hard*
bounds come from what the ego must be able to stop for, *soft* ones from good practice.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from leapad_service.config import RulesSettings
from leapad_service.schemas import Conflict, CriticalObject, SceneDescription

STANDING = 0.1  # [m/s] a full stop, as the scoring counts it
MOVING = 0.3  # [m/s] slower than this a road user counts as standing
PLANNING_ACCEL = 2.0  #: acceleration the ego is assumed to use when estimating its arrival [m/s^2]
FOE_DECEL = 4.0  #: deceleration a vehicle that must give way is expected to manage [m/s^2]
FOE_REACTION_S = 0.5  #: and the time it takes to start braking [s]
CLEAR_OF_PATH_M = 0.3  #: a standing road user this far outside the ego's footprint can be crept past [m]


@dataclass(frozen=True)
class Bound:
    """A speed the ego should not exceed, and why."""

    speed: float
    hard: bool
    reason: str
    object_id: str | None = None
    waitable: bool = False  #: from a road user standing clear of the ego's footprint: may be crept past
    #: why the road user this bound waits for waits for the ego in turn (it must give way to it, or cannot move
    #: while the ego stands where it is): once both stand, only the ego moving ends the wait
    waits_for_me: str = ""
    #: how far the ego may creep before it would reach that road user, when the wait is ended [m]
    creep_room: float = math.inf


def time_to_reach(distance: float, speed: float, v_max: float, accel: float = PLANNING_ACCEL) -> float:
    """Time to cover ``distance`` from ``speed``, accelerating at ``accel`` up to ``v_max`` [s]."""
    speed = min(max(speed, 0.0), v_max)
    distance = max(distance, 0.0)
    t_acc = (v_max - speed) / accel
    d_acc = speed * t_acc + 0.5 * accel * t_acc**2
    if distance <= d_acc:
        return (-speed + math.sqrt(speed * speed + 2.0 * accel * distance)) / accel
    return t_acc + (distance - d_acc) / v_max


def who(obj: CriticalObject) -> str:
    """``car 12`` for an object, as the reasoning names it."""
    return f"{obj.category.value.replace('_', ' ')} {obj.id}"


def cannot_stop(speed: float, distance: float) -> bool:
    """Whether a vehicle that must give way can no longer stop within ``distance`` (it is committed)."""
    return distance < speed**2 / (2.0 * FOE_DECEL) + speed * FOE_REACTION_S


def comfortable_stop(distance: float, speed: float, comfort_decel: float) -> bool:
    """Whether the ego can still stop comfortably before a light's line ``distance`` ahead from ``speed`` (with a
    fifth of a second of slack): where it can, a yellow light means stop."""
    return distance > 0.0 and speed * speed / (2.0 * comfort_decel) <= distance + speed * 0.2


@dataclass(frozen=True)
class Kinematics:
    """Stopping and arrival estimates for the ego, from the reasoner's traffic-rule parameters."""

    cfg: RulesSettings
    v_max: float

    def stop_speed(self, distance: float) -> float:
        """Highest speed from which the ego still stops within ``distance`` (reaction time included)."""
        b, tau = self.cfg.comfort_decel, self.cfg.reaction_s
        d = max(distance, 0.0)
        return -b * tau + math.sqrt((b * tau) ** 2 + 2.0 * b * d)

    def cap(self, scene: SceneDescription) -> float:
        """The highest speed the ego plans with here."""
        return max(min(self.v_max, scene.ego.speed_limit), 1.0)

    def occupancy(self, scene: SceneDescription, c: Conflict) -> tuple[float, float]:
        """When the ego would enter and have left a conflict area, driving on at its planning acceleration."""
        v, cap = scene.ego.speed, self.cap(scene)
        return time_to_reach(c.ego_distance, v, cap), time_to_reach(c.ego_exit + scene.ego_length, v, cap)

    def hold(self, scene: SceneDescription, c: Conflict) -> float:
        """Where the ego waits for a conflict: at the stop line if it has not entered the junction yet."""
        route = scene.route
        if not route.in_junction and route.junction_distance is not None and route.junction_distance <= c.ego_distance:
            return route.junction_distance - self.cfg.stop_line_margin_m
        return c.ego_distance - self.cfg.standstill_gap_m

    def stop_before(self, scene: SceneDescription, c: Conflict) -> float:
        """The speed that still stops the ego at its hold point for a conflict."""
        room = self.hold(scene, c)
        # already at the hold point: stay rather than creep towards the conflict
        return self.stop_speed(room) if room > self.cfg.collision_gap_m else 0.0
