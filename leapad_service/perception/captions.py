"""Natural-language scene text (one bullet per object, as in the paper) and the compressed caption F_c."""

from __future__ import annotations

from leapad_service.schemas import CriticalObject, EgoState, ObjectCategory

#: distance bins of the compressed caption [m]
DISTANCE_BINS = (5.0, 10.0, 20.0, 40.0, 60.0)


def distance_bin(distance: float) -> str:
    """The caption's coarse distance, e.g. ``10-20m``."""
    low = 0.0
    for high in DISTANCE_BINS:
        if distance < high:
            return f"{low:.0f}-{high:.0f}m"
        low = high
    return f">{low:.0f}m"


def _label(obj: CriticalObject) -> str:
    if obj.category is ObjectCategory.TRAFFIC_LIGHT:
        return f"{obj.state} traffic light"
    return obj.category.value.replace("_", " ")


def caption(objects: list[CriticalObject]) -> str:
    """F_c: only category, lane and distance bin per object, in a deterministic order.

    Used as the retrieval key of the memory bank, so two scenes with the same key elements get the same
    caption whatever order the sensors reported them in.
    """
    if not objects:
        return "no critical objects"
    keys = sorted(
        {(_BIN_ORDER[distance_bin(o.distance)], _label(o), o.lane.value) for o in objects},
    )
    return "; ".join(f"{label}, {lane}, {_BIN_NAMES[b]}" for b, label, lane in keys)


_BIN_NAMES = [distance_bin(d) for d in (0.0, *DISTANCE_BINS)]
_BIN_ORDER = {name: i for i, name in enumerate(_BIN_NAMES)}


def object_line(obj: CriticalObject) -> str:
    """One bullet: semantic, spatial, motion attributes, then the behavioural reasoning."""
    if obj.category in (ObjectCategory.TRAFFIC_LIGHT, ObjectCategory.STOP_SIGN):
        where = f"{obj.distance:.0f} m ahead"
        return f"- {_label(obj)} ({obj.id}), {where}. {obj.reasoning}"
    ahead = obj.box is not None and obj.box.x >= 0
    where = f"{obj.lane.value}, {obj.distance:.0f} m {'ahead' if ahead else 'beside'}"
    motion = obj.motion.value if obj.speed < 0.3 else f"{obj.motion.value} at {obj.speed:.1f} m/s"
    return f"- {_label(obj)} ({obj.id}): {where}, {motion}. {obj.reasoning}"


def scene_text(ego: EgoState, objects: list[CriticalObject], notices: list[str]) -> str:
    """The scene description D fed to the decision makers."""
    lines = ["Critical objects:"]
    lines += [object_line(o) for o in objects] or ["- none"]
    lines.append(
        f"Ego: speed {ego.speed:.1f} m/s, target {ego.target_speed:.1f} m/s, speed limit {ego.speed_limit:.1f} m/s."
    )
    if notices:
        lines.append("Notices: " + " ".join(notices))
    return "\n".join(lines)
