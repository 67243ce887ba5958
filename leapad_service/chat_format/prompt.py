"""The LLM prompt of the Analytic Process (paper, appendix D): system prompt, user message, the reply format and
its strict parsing."""

from __future__ import annotations

import hashlib
import re

from leapad_service.errors import ModelError
from leapad_service.schemas import MetaAction, SceneDescription

SYSTEM_PROMPT = """\
# Task
You are the rational driver of an autonomous car (the ego) in a closed-loop simulation. Every half second you
receive a description of the critical objects around the ego: category, lane, distance and position, motion,
heading and lateral motion, how the object's own path meets yours (a leader on your path with gap, closing
speed and time to collision; or a conflict area with the distance and time each of you needs to reach it, who
has the right of way and both link states), and why it matters; then the ego's state (speed, target, limit,
how long it has been waiting) and the route ahead (next intersection, what your link there means, lanes
beside yours). Analyse the scene step by step and choose one meta-action for the next half second. Safety
comes first, then traffic rules, then progress.

# Meta-actions
- AC: accelerate, raise the target speed by 1 m/s.
- DC: decelerate, lower the target speed by 1 m/s.
- IDLE: keep the current target speed.
- STOP: brake to a standstill (target speed 0).
- LCL / LCR: change one lane to the left / right, only to pass a vehicle standing in your lane with room
  ahead of it when that lane is free.

# Traffic rules
1. Never collide: keep a safe distance to the leader on your path (at least two seconds at your speed) and
   stop for any vehicle, cyclist or pedestrian standing in your path.
2. Red light: stop before the stop line. Yellow light: stop if you can still stop comfortably, otherwise
   continue. Green light: proceed, but still yield to anyone already in the intersection.
3. Stop sign: come to a complete stop (below 0.1 m/s) within 4 m of the stop line, then proceed only when no
   cross traffic is close.
4. Pedestrians on or stepping onto a crossing your path uses: give way when they are in your path or will
   be when you get there; pass pedestrians standing beside your path slowly.
5. At a conflict area give way when the right of way is theirs and your times to the area overlap; when it
   is yours, go on but check that they slow down; first come, first served where it is equal.
6. A vehicle merging into your path ahead of you becomes your leader: let it in.
7. Do not wait forever for a road user that stands still clear of your path: after a while creep past
   slowly, ready to stop.
8. Do not exceed the speed limit; drive at it when the road is clear.

# Output format
Answer in exactly this format and nothing else:
## Reasoning
<your step-by-step analysis of the critical objects, lights and signs, and what they require>
## Decision
<one of: AC, DC, IDLE, STOP, LCL, LCR>
"""

REPAIR_PROMPT = """\
Your previous answer could not be used: {error}
Answer again in exactly this format, with the decision being one of AC, DC, IDLE, STOP, LCL, LCR and nothing
after it:
## Reasoning
<analysis>
## Decision
<meta-action>"""

_REPLY = re.compile(r"^\s*##\s*Reasoning\s*\n(?P<reasoning>.*?)\n\s*##\s*Decision\s*\n\s*(?P<action>\S+)\s*$",
                    re.DOTALL)
ACTIONS = tuple(MetaAction)


class ReplyFormatError(ModelError, ValueError):
    """A model reply that does not follow the required output format."""


def prompt_id(system_prompt: str = SYSTEM_PROMPT) -> str:
    """Short stable hash of a system prompt, recorded with every decision it produced."""
    return hashlib.sha256(system_prompt.encode()).hexdigest()[:12]


def user_message(scene: SceneDescription) -> str:
    """The user turn: the scene description with the ego state and notices."""
    return scene.text


def parse_reply(text: str) -> tuple[str, MetaAction]:
    """(reasoning, meta-action) of a reply in the required format; :class:`ReplyFormatError` otherwise."""
    match = _REPLY.match(text or "")
    if match is None:
        raise ReplyFormatError("expected '## Reasoning', the analysis, '## Decision' and one meta-action")
    word = match.group("action").strip().strip(".").upper()
    try:
        action = MetaAction(word)
    except ValueError:
        raise ReplyFormatError(f"'{match.group('action')}' is not one of {', '.join(ACTIONS)}") from None
    reasoning = match.group("reasoning").strip()
    if not reasoning:
        raise ReplyFormatError("the reasoning is empty")
    return reasoning, action


def format_reply(reasoning: str, action: MetaAction) -> str:
    """The paper's output format."""
    return f"## Reasoning\n{reasoning.strip()}\n## Decision\n{action.value}"
