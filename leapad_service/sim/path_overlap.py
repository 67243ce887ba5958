"""Road users in the ego's path while on none of its lanes (pure geometry).

The leader rule sees what SUMO puts on the path's lanes, and the junction rules see where other links meet the
path. A vehicle or cyclist that stopped after its link crossed the path, on a lane drawn beside or over the
ego's internal lane, is on neither, yet the ego would drive into it. Nor is a long vehicle finishing a turn
towards the ego: once its front is past the conflict of the two links, no junction rule sees the body it still
swings through the ego's lane. Its footprint is measured against the path's centre line itself, bends and
junctions included.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

from leapad_service.sim.geometry import ONCOMING_HEADING, heading_of, heading_vector, relative_angle

#: a road user slower than this stands in the path; a faster one crosses it, which the junction rules judge [m/s]
STANDING_SPEED = 1.0
#: unless it faces against the path (more than this off its heading where it overlaps) and comes towards the
#: ego this close ahead: braking is all that helps, whatever its link [deg], [m]
AGAINST_HEADING = 90.0
ONCOMING_RANGE_M = 20.0

Point = tuple[float, float]


class PathLine:
    """The ego's path ahead as one polyline, with the distance from the ego's front at each vertex."""

    def __init__(self, parts: Iterable[tuple[Sequence[Point], float]], reach: float) -> None:
        """``parts``: each lane's centre line and where it starts, in metres from the ego's front, in path order;
        only what lies between the ego's front and ``reach`` ahead is kept."""
        self.points: list[Point] = []
        self.along: list[float] = []
        for shape, start in parts:
            at = start
            for i, p in enumerate(shape):
                if i:
                    at += math.dist(shape[i - 1], p)
                if self.along and at <= self.along[-1]:
                    continue  # the next lane starts where this one ends
                self.points.append(p)
                self.along.append(at)
        keep = [i for i in range(len(self.points)) if self.along[i] <= reach
                or (i and self.along[i - 1] <= reach)]
        self.points = [self.points[i] for i in keep]
        self.along = [self.along[i] for i in keep]

    def locate(self, p: Point) -> tuple[float, float, float] | None:
        """The nearest point of the path to ``p``: its distance from the ego's front, the lateral distance and
        the path's heading there [deg]; None where the path has no segment."""
        best: tuple[float, float, float] | None = None
        for (x0, y0), (x1, y1), a0, a1 in zip(self.points, self.points[1:], self.along, self.along[1:]):
            dx, dy = x1 - x0, y1 - y0
            seg = dx * dx + dy * dy
            if seg <= 0.0:
                continue
            t = min(max(((p[0] - x0) * dx + (p[1] - y0) * dy) / seg, 0.0), 1.0)
            lateral = math.hypot(p[0] - (x0 + t * dx), p[1] - (y0 + t * dy))
            if best is None or lateral < best[1]:
                best = (a0 + t * (a1 - a0), lateral, heading_of((x0, y0), (x1, y1)))
        return best


def footprint(front: Point, angle: float, length: float) -> list[Point]:
    """Front, centre and rear of a vehicle whose SUMO position (front bumper) is ``front``."""
    hx, hy = heading_vector(angle)
    return [(front[0] - hx * length * f, front[1] - hy * length * f) for f in (0.0, 0.5, 1.0)]


def in_path(path: PathLine, front: Point, angle: float, length: float, width: float, speed: float,
            ego_half_width: float) -> tuple[float, bool] | None:
    """Where a road user's footprint overlaps the ego's path: the distance along the path from the ego's front
    to its nearest part, and whether it faces against the path; None where it is clear of the path, or moving
    and not coming towards the ego close ahead (a crossing road user is the junction rules')."""
    reach = ego_half_width + width / 2.0
    hits = [hit for q in footprint(front, angle, length) if (hit := path.locate(q)) is not None and hit[1] <= reach]
    ahead = [hit for hit in hits if hit[0] > 0.0]
    if not ahead:
        return None
    nearest = min(ahead, key=lambda h: h[0])
    off = abs(relative_angle(angle, nearest[2]))
    if speed >= STANDING_SPEED and (off <= AGAINST_HEADING or nearest[0] > ONCOMING_RANGE_M):
        return None
    return nearest[0], off > (AGAINST_HEADING if speed >= STANDING_SPEED else ONCOMING_HEADING)
