"""A scene too long for the language model's context, shortened by what the scene itself marks as irrelevant.

A busy real-world crossing can list twenty road users; its description D then takes more tokens than a small
model's context leaves for the prompt, and the frame would go to the fallback. A vehicle that is neither a
leader on the ego's path nor headed for a conflict area with it (the scene says its path does not meet
the ego's) bounds no speed in the traffic rules, so it is the one left out: farthest first, until the scene
fits. Pedestrians, lights and signs always stay.
"""

from __future__ import annotations

from collections.abc import Callable

from leapad_service.perception.text import scene_text
from leapad_service.schemas import CriticalObject, ObjectCategory, PathRelation, SceneDescription

_KEPT = (ObjectCategory.PEDESTRIAN, ObjectCategory.TRAFFIC_LIGHT, ObjectCategory.STOP_SIGN)


def off_path(obj: CriticalObject) -> bool:
    """A road user the scene gives no relation to the ego's path: no leader gap, no conflict area."""
    leader = obj.path is PathRelation.LEADER and obj.gap is not None
    return obj.category not in _KEPT and not leader and obj.conflict is None


def fit_scene(scene: SceneDescription, tokens: Callable[[str], int], budget: int) -> tuple[str, int]:
    """The scene text that fits ``budget`` prompt tokens (as ``tokens`` counts a prompt holding that scene), and
    how many off-path objects were left out for it; when leaving them all out is not enough, the text without
    them (the caller's budget check then refuses it)."""
    text = scene.text
    if tokens(text) <= budget:
        return text, 0
    kept = list(scene.objects)
    spare = sorted((o for o in scene.objects if off_path(o)), key=lambda o: -o.distance)
    for n, obj in enumerate(spare, 1):
        kept.remove(obj)
        text = scene_text(scene.model_copy(update={"objects": kept}))
        if tokens(text) <= budget:
            return text, n
    return text, len(spare)
