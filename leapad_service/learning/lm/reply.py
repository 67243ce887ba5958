"""The compact reasoning format System I is fine-tuned to write: the key object, the rule that binds, the
ego's speed and target, the decision.

The Analytic Process's reasoning R is a full analysis (every object, every speed bound); a small model that
has to reproduce all of it at 2 Hz would be slow and often cut off before ``## Decision``. The compact reply
keeps what the decision rests on, in the paper's ``## Reasoning`` / ``## Decision`` format, so the same strict
parser reads it. The ego's speed and target come last because the meta-action is the comparison of the
binding rule's speed with them (AC below it, DC above it): written next to the rule, a small model compares
two numbers of its own reply instead of finding them again in a long scene.
"""

from __future__ import annotations

import re

from leapad_service.schemas import CriticalObject, MetaAction, SceneDescription

#: the rules reasoner names its binding constraint in one sentence; an LLM teacher may not
_BINDING = re.compile(r"binding constraint is:\s*(?P<rule>.+?)\.\s+So I choose", re.DOTALL)
_MAX_RULE_WORDS = 28


def _label(obj: CriticalObject) -> str:
    name = obj.category.value.replace("_", " ")
    return f"{obj.state} {name}" if obj.state else name


def describe_object(obj: CriticalObject) -> str:
    """A short description of one object: what, where, how far (the gap along the path if known, to the
    scene's precision), motion (the rule line carries the speeds that matter)."""
    parts = [_label(obj), obj.lane.value.replace("_", " ")]
    # the gap as the scene writes it: the rule line after it repeats it, and a rounded gap written first was
    # copied into the rule instead of the scene's
    parts.append(f"gap {obj.gap:.1f} m" if obj.gap is not None else f"{obj.distance:.0f} m")
    parts.append(obj.motion.value)
    return ", ".join(parts)


def _strip_ids(text: str, scene: SceneDescription | None) -> str:
    """Object ids are arbitrary strings: the compact reply names objects by what they are."""
    if scene is None:
        return text
    for obj in sorted(scene.objects, key=lambda o: -len(o.id)):
        text = re.sub(rf"\b{re.escape(obj.category.value)} {re.escape(obj.id)}", obj.category.value, text)
        text = text.replace(obj.id, "it")
    return text


def _key_object(reasoning_rule: str | None, scene: SceneDescription | None) -> CriticalObject | None:
    if scene is None or not scene.objects:
        return None
    if reasoning_rule:
        named = [o for o in scene.objects if o.id and o.id in reasoning_rule]
        if named:
            return max(named, key=lambda o: len(o.id))
    in_path = [o for o in scene.objects if o.gap is not None]
    pool = in_path or scene.objects
    return min(pool, key=lambda o: o.gap if o.gap is not None else o.distance)


def compact_reasoning(reasoning: str, scene: SceneDescription | None) -> str:
    """Key object and binding rule distilled from a teacher's reasoning R about ``scene``."""
    match = _BINDING.search(reasoning or "")
    rule = match.group("rule").strip() if match else None
    obj = _key_object(rule, scene)
    if rule is None:
        # a free-form analysis: its last sentence usually states the conclusion
        sentences = [s.strip() for s in re.split(r"(?<=[.!?])\s+", (reasoning or "").strip()) if s.strip()]
        rule = sentences[-1] if sentences else "no rule stated"
    words = _strip_ids(rule, scene).split()
    rule = " ".join(words[:_MAX_RULE_WORDS])
    key = describe_object(obj) if obj is not None else "none"
    text = f"Key object: {key}.\nRule: {rule.rstrip('.')}."
    if scene is not None:
        text += f"\nEgo: speed {scene.ego.speed:.1f} m/s, target {scene.ego.target_speed:.1f} m/s."
    return text


def compact_reply(reasoning: str, decision: MetaAction, scene: SceneDescription | None) -> str:
    """The SFT target and the shots' answers: compact reasoning, then the decision, in the paper's format."""
    return f"## Reasoning\n{compact_reasoning(reasoning, scene)}\n## Decision\n{MetaAction(decision).value}"
