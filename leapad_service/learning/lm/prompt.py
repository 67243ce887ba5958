"""The token budget of the language-model System I's few-shot chat prompt (``chat_format.shots``).

The prompt must fit the model's context together with the reply: the system prompt and the current scene
are never cut; whole shots are dropped, least similar first, until it fits.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from leapad_service.chat_format.shots import HEURISTIC_SYSTEM_PROMPT, Shot, messages
from leapad_service.errors import ModelError


class PromptBudgetError(ModelError, ValueError):
    """The system prompt and the current scene alone do not fit the model's context."""


def fit_shots(scene_text: str, shots: list[Shot], count: Callable[[list[dict[str, str]]], int], budget: int,
              system_prompt: str = HEURISTIC_SYSTEM_PROMPT) -> tuple[list[Shot], int]:
    """The shots that fit ``budget`` prompt tokens (as ``count`` measures a message list) and the prompt's
    length. Whole shots are dropped, least similar first; the system prompt and the scene are never cut."""
    kept = list(shots)
    while True:
        n = count(messages(scene_text, kept, system_prompt))
        if n <= budget:
            return kept, n
        if not kept:
            raise PromptBudgetError(f"the system prompt and the current scene take {n} tokens, more than the "
                                    f"{budget} the context leaves for the prompt: use a model with a longer context")
        kept.remove(min(kept, key=lambda s: s.similarity))


def chat_counter(tokenizer: Any) -> Callable[[list[dict[str, str]]], int]:
    """Token count of a message list under ``tokenizer``'s chat template, with the generation prompt."""

    def count(msgs: list[dict[str, str]]) -> int:
        return len(prompt_ids(tokenizer, msgs))

    return count


def prompt_ids(tokenizer: Any, msgs: list[dict[str, str]]) -> list[int]:
    """Token ids of the prompt (chat template applied, ready for the assistant's answer)."""
    text = tokenizer.apply_chat_template(msgs, add_generation_prompt=True, tokenize=False)
    ids: list[int] = tokenizer(text, add_special_tokens=False)["input_ids"]
    return ids
