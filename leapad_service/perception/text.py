"""The scene description D: one bullet per critical object (as in the paper), the ego and its route.

D is what every decision maker reads (the rules reasoner's inputs, an LLM teacher, a language-model System I),
so it renders every scene field a decision is made from: lane and position, motion, heading and lateral motion,
the path relation with the conflict point (both parties' distances and times, who has the right of way and
both link states), gap, closing speed and TTC, light states and stop signs served, the ego's speed, target,
limit and waiting time, and the route's next junction with the meaning of the ego's link state.

Format (stable; System I reads it)::

    Critical objects:
    - <label> (<id>, <length> x <width> m): <lane>, <d> m <ahead|behind> (<x> m ahead, <y> m <left|right>, heading <h>),
      <motion>[, moving <v> m/s towards|away from your path]; <path clause>. <reasoning>
    - <colour> traffic light (<id>), <d> m ahead. <reasoning>
    - stop sign (<id>), <d> m ahead, <not yet stopped|you have stopped here>. <reasoning>
    Ego (<length> x <width> m): speed <v> m/s, target <v> m/s, speed limit <v> m/s[, waiting <t> s].
    Route: <inside the intersection[ (its exit <d> m ahead)]|next intersection in <d> m>, you go <manoeuvre>[ at most <v> m/s];
      your link: <meaning> (<state>);
      lanes beside yours: <n> left, <n> right[; the route needs <n> lane(s) to the <left|right>].
    Notices: <sentences>
"""

from __future__ import annotations

from leapad_service.perception.captions import label
from leapad_service.perception.relations import CORRIDOR_MARGIN_M
from leapad_service.schemas import (
    Conflict,
    ConflictKind,
    CriticalObject,
    EgoState,
    ObjectCategory,
    PathRelation,
    RightOfWay,
    RouteContext,
    SceneDescription,
)
from leapad_service.sim.geometry import velocity_local

#: what a SUMO link state means for the vehicle on it
LINK_MEANING = {
    "G": "green with priority", "g": "green, give way to priority traffic", "y": "yellow", "Y": "yellow",
    "r": "red", "R": "red", "u": "red-yellow", "o": "signal off, blinking: give way", "O": "signal off",
    "M": "major road, priority", "m": "minor road, give way", "=": "equal rank, right before left",
    "s": "stop sign, stop then give way", "w": "all-way stop, first come first served", "Z": "zipper merge",
    "": "none",
}
_ROW = {
    RightOfWay.EGO: "yours, it must give way", RightOfWay.OTHER: "theirs, you must give way",
    RightOfWay.EQUAL: "equal, first come first served", RightOfWay.NONE: "not regulated",
}
_VERB = {
    ConflictKind.MERGE: "merges into your path", ConflictKind.CROSS: "crosses your path",
    ConflictKind.CROSSING: "its walk meets your path on the crossing", ConflictKind.CUT_IN: "changing into your lane",
    ConflictKind.PREDICTED: "on its present course it enters your path",
}


def link_phrase(state: str) -> str:
    """``green with priority (G)`` for a link state."""
    return f"{LINK_MEANING.get(state, 'unknown')} ({state or '-'})"


def _when(t: float | None) -> str:
    return "not moving towards it" if t is None else f"{t:.1f} s"


def conflict_clause(c: Conflict) -> str:
    """Where and when the two paths meet, both link states and the right of way."""
    if c.kind is ConflictKind.CROSSING:
        # a pedestrian's distance is to the ego's path widened by the corridor margin; < 0 is inside it
        links = f"your link {c.ego_link or '-'}; the area is your path plus {CORRIDOR_MARGIN_M:.1f} m each side"
    else:
        links = f"your link {c.ego_link or '-'}, its link {c.other_link or 'inside the junction'}"
    return (
        f"{_VERB[c.kind]}: the conflict area is {c.ego_distance:.1f}-{c.ego_exit:.1f} m ahead of you "
        f"(you reach it in {_when(c.ego_time)}); it is {c.other_distance:.1f} m from the area and clear of it after "
        f"{c.other_exit:.1f} m (it reaches it in {_when(c.other_time)}); right of way: {_ROW[c.right_of_way]} ({links})"
    )


def path_clause(obj: CriticalObject) -> str:
    """The path relation, with the leader's gap or the conflict point."""
    if obj.path is PathRelation.LEADER:
        parts = ["leader on your path"]
        if obj.gap is not None:
            parts.append(f"gap {obj.gap:.1f} m, closing at {obj.closing_speed:.1f} m/s")
        if obj.ttc is not None:
            parts.append(f"TTC {obj.ttc:.1f} s")
        return ", ".join(parts)
    if obj.conflict is not None:
        return f"{obj.path.value}, {conflict_clause(obj.conflict)}"
    return obj.path.value


def object_line(obj: CriticalObject) -> str:
    """One bullet: semantic, spatial, motion attributes, path relation, then the behavioural reasoning."""
    if obj.category is ObjectCategory.TRAFFIC_LIGHT:
        return f"- {label(obj)} ({obj.id}), {obj.distance:.1f} m ahead. {obj.reasoning}"
    if obj.category is ObjectCategory.STOP_SIGN:
        served = "you have stopped here" if obj.state == "stopped" else "not yet stopped"
        return f"- {label(obj)} ({obj.id}), {obj.distance:.1f} m ahead, {served}. {obj.reasoning}"
    box = obj.box
    size = f", {box.length:.1f} x {box.width:.1f} m" if box is not None else ""
    where = f"{obj.lane.value}, {obj.distance:.0f} m"
    if box is not None:
        side = "left" if box.y >= 0 else "right"
        where += (f" {'ahead' if box.x >= 0 else 'behind'} ({box.x:.1f} m ahead, {abs(box.y):.1f} m {side}, "
                  f"heading {box.heading:+.0f} deg)")
    motion = obj.motion.value if obj.speed < 0.3 else f"{obj.motion.value} at {obj.speed:.1f} m/s"
    if box is not None and obj.speed >= 0.3 and obj.path is not PathRelation.LEADER:
        _, v_left = velocity_local(obj.speed, box.heading)
        towards = -v_left if box.y > 0 else v_left
        if abs(towards) >= 0.3:
            motion += f", moving {abs(towards):.1f} m/s {'towards' if towards > 0 else 'away from'} your path"
    return f"- {label(obj)} ({obj.id}{size}): {where}, {motion}; {path_clause(obj)}. {obj.reasoning}"


def ego_line(ego: EgoState, length: float, width: float) -> str:
    """The ego's own state and size."""
    text = (f"Ego ({length:.1f} x {width:.1f} m): speed {ego.speed:.1f} m/s, target {ego.target_speed:.1f} m/s, "
            f"speed limit {ego.speed_limit:.1f} m/s")
    if ego.waiting_s > 0:
        text += f", waiting {ego.waiting_s:.1f} s"
    return text + "."


def route_line(route: RouteContext) -> str:
    """Where the route goes next and what the ego's link there means."""
    if route.in_junction:
        where = "inside the intersection"
        if route.junction_exit is not None:
            where += f" (its exit {route.junction_exit:.1f} m ahead)"
    elif route.junction_distance is None:
        where = "no intersection ahead"
    else:
        where = f"next intersection in {route.junction_distance:.1f} m"
    change = ""
    if route.lane_change:
        change = f"; the route needs {abs(route.lane_change)} lane(s) to the {'left' if route.lane_change > 0 else 'right'}"
    through = ""
    if route.turn_speed is not None and not route.in_junction and route.junction_distance is not None:
        through = f" at most {route.turn_speed:.1f} m/s"
    return (f"Route: {where}, you go {route.manoeuvre.value}{through}; your link: {link_phrase(route.link_state)}; "
            f"lanes beside yours: {route.lanes_left} left, {route.lanes_right} right{change}.")


def scene_text(scene: SceneDescription) -> str:
    """The scene description D fed to the decision makers (a pure function of the structured scene)."""
    lines = ["Critical objects:"]
    lines += [object_line(o) for o in scene.objects] or ["- none"]
    lines += [ego_line(scene.ego, scene.ego_length, scene.ego_width), route_line(scene.route)]
    if scene.notices:
        lines.append("Notices: " + " ".join(scene.notices))
    return "\n".join(lines)
