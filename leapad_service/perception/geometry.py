"""Planar geometry between the ego and other objects, in SUMO's conventions (pure functions)."""

from __future__ import annotations

import math
from dataclasses import dataclass


def heading_vector(angle_deg: float) -> tuple[float, float]:
    """Unit vector (east, north) of a SUMO heading (0 = north, clockwise)."""
    rad = math.radians(angle_deg)
    return math.sin(rad), math.cos(rad)


def relative_angle(angle_deg: float, reference_deg: float) -> float:
    """``angle_deg - reference_deg`` wrapped into [-180, 180), clockwise positive."""
    return (angle_deg - reference_deg + 180.0) % 360.0 - 180.0


@dataclass(frozen=True)
class EgoFrame:
    """The ego's frame: origin at its centre, x forward, y to the left."""

    x: float
    y: float
    angle: float

    @classmethod
    def from_front(cls, x: float, y: float, angle: float, length: float) -> EgoFrame:
        """Frame of a vehicle whose SUMO position (front bumper) is ``(x, y)``."""
        hx, hy = heading_vector(angle)
        return cls(x - hx * length / 2.0, y - hy * length / 2.0, angle)

    def to_local(self, x: float, y: float) -> tuple[float, float]:
        """World point -> (forward, left) in this frame."""
        hx, hy = heading_vector(self.angle)
        dx, dy = x - self.x, y - self.y
        return dx * hx + dy * hy, -dx * hy + dy * hx


def bearing_deg(forward: float, left: float) -> float:
    """Direction of a local point seen from the origin: 0 ahead, positive to the left [deg]."""
    return math.degrees(math.atan2(left, forward))


def velocity_local(speed: float, rel_heading_deg: float) -> tuple[float, float]:
    """An object's velocity (forward, left) in the ego frame from its speed and relative heading."""
    rad = math.radians(rel_heading_deg)
    return speed * math.cos(rad), -speed * math.sin(rad)
