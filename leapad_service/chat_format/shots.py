"""The few-shot chat prompt of the language-model System I.

The prompt is the paper's: a system prompt (task, meta-actions, traffic rules, output format), the k
retrieved memories as solved turns (scene D_i as the user, R_i and S_i as the assistant), then the current
scene D.
"""

from __future__ import annotations

from dataclasses import dataclass

from leapad_service.chat_format.prompt import SYSTEM_PROMPT, prompt_id

_FORMAT = """\
# Output format
Answer in exactly this format and nothing else:
## Reasoning
Key object: <the object the decision rests on: what, lane, gap or distance, motion>.
Rule: <the traffic rule or speed bound that binds>.
Ego: speed <v> m/s, target <v> m/s.
## Decision
<one of: AC, DC, IDLE, STOP>
"""

#: the Analytic Process's system prompt with the compact output format System I is fine-tuned on
HEURISTIC_SYSTEM_PROMPT = SYSTEM_PROMPT.split("# Output format")[0] + _FORMAT
HEURISTIC_PROMPT_ID = prompt_id(HEURISTIC_SYSTEM_PROMPT)

#: for a model trained from scratch, which cannot read the rules text anyway: the task and the format only
#: (every training token of a long constant prefix is paid for on 2 CPU cores)
COMPACT_SYSTEM_PROMPT = """\
You drive the ego car. Read the scene, learn from the solved examples, and answer in exactly this format:
## Reasoning
Key object: <what, lane, gap or distance, motion>.
Rule: <the rule or speed bound that binds>.
Ego: speed <v> m/s, target <v> m/s.
## Decision
<one of: AC, DC, IDLE, STOP>
"""


@dataclass(frozen=True)
class Shot:
    """One retrieved memory as a solved example: its scene D_i, reply (R_i, S_i) and similarity."""

    scene_text: str
    reply: str
    similarity: float
    memory_id: int | None = None


def messages(scene_text: str, shots: list[Shot], system_prompt: str = HEURISTIC_SYSTEM_PROMPT) -> list[dict[str, str]]:
    """System, then each shot as a user/assistant pair (in the given order), then the current scene."""
    out = [{"role": "system", "content": system_prompt}]
    for shot in shots:
        out += [{"role": "user", "content": shot.scene_text}, {"role": "assistant", "content": shot.reply}]
    out.append({"role": "user", "content": scene_text})
    return out
