"""Efficiency and comfort of one episode, from the ego's speed and heading at every simulation step.

The loop records the ego's state each step (:class:`MotionRecorder`, a few list appends); :func:`motion_metrics`
turns the series into the figures of :class:`~leapad_service.schemas.MotionMetrics` once the episode is over.
Definitions, units and references: docs/metrics.md.
"""

from __future__ import annotations

import numpy as np

from leapad_service.schemas import MotionMetrics

#: a deceleration above this is hard braking [m/s^2] (Bench2Drive-style comfort; docs/metrics.md)
HARD_BRAKE = 4.0
#: the heading change behind the lateral acceleration is taken over this window [s]: SUMO's lane shapes are
#: polylines whose heading jumps at every shape point, which a per-step difference would read as a spike
LATERAL_WINDOW_S = 1.0
#: route completion is timed at every multiple of this [%] (for time lost against the expert)
MILESTONE_PCT = 5.0


class MotionRecorder:
    """The ego's time, speed and heading at every step, and when route completion passed each milestone."""

    __slots__ = ("start_time", "times", "speeds", "angles", "milestones", "next_pct")

    def __init__(self, start_time: float) -> None:
        self.start_time = start_time
        self.times: list[float] = []
        self.speeds: list[float] = []
        self.angles: list[float] = []  #: SUMO heading [deg]: 0 = north, clockwise
        self.milestones: list[float] = []
        self.next_pct = MILESTONE_PCT

    def add(self, time: float, speed: float, angle: float) -> None:
        """Record one step."""
        self.times.append(time)
        self.speeds.append(speed)
        self.angles.append(angle)

    def reached(self, time: float, rc: float) -> None:
        """Note the time at which route completion ``rc`` [%] first passed each milestone."""
        while rc >= self.next_pct - 1e-9 and self.next_pct <= 100.0 + 1e-9:
            self.milestones.append(round(time - self.start_time, 2))
            self.next_pct += MILESTONE_PCT


def _braking_events(accel: np.ndarray) -> int:
    """Maximal runs of consecutive steps decelerating harder than :data:`HARD_BRAKE`."""
    hard = accel < -HARD_BRAKE - 1e-9  # braking at the threshold itself is not over it, float noise aside
    if not hard.size:
        return 0
    return int(hard[0]) + int(np.count_nonzero(hard[1:] & ~hard[:-1]))


def _lateral_acceleration(t: np.ndarray, v: np.ndarray, heading_deg: np.ndarray) -> np.ndarray:
    """v x yaw rate, the yaw rate being the heading change over :data:`LATERAL_WINDOW_S` [m/s^2]."""
    if t.size < 2:
        return np.zeros(0)
    step = float(np.median(np.diff(t)))
    k = max(1, round(LATERAL_WINDOW_S / step)) if step > 0 else 1
    if t.size <= k:
        return np.zeros(0)
    psi = np.unwrap(np.radians(heading_deg))
    span = t[k:] - t[:-k]
    yaw_rate: np.ndarray = np.divide(psi[k:] - psi[:-k], span, out=np.zeros_like(span), where=span > 0)
    lateral: np.ndarray = yaw_rate * (v[k:] + v[:-k]) / 2.0
    return lateral


def motion_metrics(recorder: MotionRecorder, *, distance_m: float, duration_s: float,
                   speed_limit: float) -> MotionMetrics:
    """The episode's efficiency and comfort figures from its recorded steps.

    ``distance_m`` is the route distance driven (RC x route length), ``duration_s`` the simulated time under the
    agent's control, ``speed_limit`` the route's length-weighted mean limit [m/s].
    """
    t = np.asarray(recorder.times, dtype=float)
    v = np.asarray(recorder.speeds, dtype=float)
    dt = np.diff(t)
    accel = np.divide(np.diff(v), dt, out=np.zeros_like(dt), where=dt > 0)
    jerk = np.divide(np.diff(accel), dt[1:], out=np.zeros(max(dt.size - 1, 0)), where=dt[1:] > 0)
    lateral = _lateral_acceleration(t, v, np.asarray(recorder.angles, dtype=float))
    mean_speed = distance_m / duration_s if duration_s > 0 else 0.0
    return MotionMetrics(
        mean_speed=round(mean_speed, 4), speed_limit=round(speed_limit, 4),
        speed_limit_ratio=round(mean_speed / speed_limit, 4) if speed_limit > 0 else None,
        jerk_rms=round(float(np.sqrt(np.mean(jerk**2))) if jerk.size else 0.0, 4),
        jerk_max=round(float(np.abs(jerk).max()) if jerk.size else 0.0, 4),
        decel_max=round(max(float(-accel.min()), 0.0) if accel.size else 0.0, 4),
        hard_brakes=_braking_events(accel),
        lat_acc_max=round(float(np.abs(lateral).max()) if lateral.size else 0.0, 4),
        milestones_s=list(recorder.milestones),
    )
