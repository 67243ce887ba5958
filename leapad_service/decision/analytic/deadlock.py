"""Bounded waiting and the deadlock rule: a wait that only the ego's moving can end is ended by a checked creep.

After ``patience_s`` at walking pace, a hard bound is relaxed to the creep speed where waiting longer cannot
help:

- the road user stands still clear of the ego's footprint (``Bound.waitable``): it is crept past;
- the road user waits for the ego in turn (``Bound.waits_for_me``: it must give way to the ego, or it cannot go
  while the ego stands where it is): the ego creeps on, at most as far as ``Bound.creep_room``, which is where
  it would reach that road user.

The creep is checked: the bounds are recomputed at every decision from the new scene, so a road user that
starts to move makes its bound hard again, and every other hard bound (a leader in the ego's path, a red
light) still binds. The reason is written into the bound, so the decision's reasoning, and the frame that
records it, say why the wait ended.
"""

from __future__ import annotations

from dataclasses import replace

from leapad_service.decision.analytic.bounds import Bound, Kinematics
from leapad_service.schemas import SceneDescription

#: the phrase that marks a wait the deadlock rule ended (the frames' reasoning carries it)
RELEASED = "deadlock rule"


def release(bound: Bound, scene: SceneDescription, k: Kinematics) -> Bound:
    """The bound after bounded waiting and the deadlock rule (unchanged while the ego has not waited long)."""
    cfg, waited = k.cfg, scene.ego.waiting_s
    if not bound.hard or waited < cfg.patience_s:
        return bound
    if bound.waitable:
        return replace(bound, speed=max(bound.speed, cfg.creep_speed), waitable=False,
                       reason=f"{bound.reason}; but I have waited {waited:.0f} s and it stands still clear of my "
                              f"path: creep past at {cfg.creep_speed:.1f} m/s, ready to stop if it moves")
    if bound.waits_for_me:
        # (a room of inf is inf after the subtraction: nothing of that road user is in the ego's way)
        creep = min(cfg.creep_speed, k.stop_speed(bound.creep_room - cfg.collision_gap_m))
        if creep <= bound.speed:
            return bound  # no room to creep into: waiting is all that is left
        return replace(bound, speed=creep, waits_for_me="",
                       reason=f"{bound.reason}; but {RELEASED}: {bound.waits_for_me}, so it waits for me as I "
                              f"wait for it; I have waited {waited:.0f} s: creep on at {creep:.1f} m/s, "
                              "ready to stop if it moves")
    return bound
