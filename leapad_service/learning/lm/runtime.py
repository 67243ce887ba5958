"""One System I decision with a causal LM: fit the few-shot prompt to the context, decode, parse strictly."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from leapad_service.chat_format.prompt import ReplyFormatError, parse_reply, prompt_id
from leapad_service.chat_format.shots import HEURISTIC_SYSTEM_PROMPT, Shot, messages
from leapad_service.learning.hf import load, pick_device
from leapad_service.learning.lm.decode import Generation, GreedyDecoder, Stream
from leapad_service.learning.lm.prompt import PromptBudgetError, fit_shots, prompt_ids
from leapad_service.schemas import MetaAction

META_FILE = "leapad_lm.json"
DEFAULT_NEW_TOKENS = 96


def context_length(model: Any, tokenizer: Any) -> int:
    """The model's context in tokens (its position limit, else the tokenizer's)."""
    cfg = model.config
    for name in ("max_position_embeddings", "n_positions", "max_sequence_length", "seq_length"):
        value = getattr(cfg, name, None)
        if isinstance(value, int) and value > 0:
            return value
    limit = getattr(tokenizer, "model_max_length", 0)
    return limit if 0 < limit < 10**6 else 2048


@dataclass
class LMAnswer:
    """What the model answered, parsed (``action`` None when the reply did not parse, ``error`` says why)."""

    action: MetaAction | None
    reasoning: str
    reply: str
    error: str | None
    shots_used: list[Shot]
    generation: Generation | None
    over_budget: bool = False  #: the system prompt and the scene alone did not fit the context


class LMRunner:
    """A fine-tuned causal LM folder ready to answer few-shot prompts."""

    def __init__(self, path: str | Path, device: str = "auto", max_new_tokens: int | None = None,
                 context: int | None = None, threads: int = 0) -> None:
        self.path = Path(path)
        meta_path = self.path / META_FILE
        self.meta = json.loads(meta_path.read_text()) if meta_path.is_file() else {}
        self.device = pick_device(device)
        if threads and self.device == "cpu":
            import torch

            # process-wide: a decision is a chain of small ops, and intra-op threads of parallel worker
            # processes would spin against each other on the same cores
            torch.set_num_threads(threads)
        self.tokenizer, self.model = load(self.path, self.device, bf16=self.device == "cuda")
        self.context = context or context_length(self.model, self.tokenizer)
        #: the reply budget: derived from the training replies by `train-lm`, else a generous default
        self.max_new_tokens = max_new_tokens or int(self.meta.get("max_new_tokens", DEFAULT_NEW_TOKENS))
        self.decoder = GreedyDecoder(self.model, self.tokenizer, self.max_new_tokens)
        self.name = self.path.name
        #: the system prompt the model was fine-tuned with
        self.system_prompt = self.meta.get("system_prompt", HEURISTIC_SYSTEM_PROMPT)
        self.prompt_id = prompt_id(self.system_prompt)

    def close(self) -> None:
        """Let go of the model's weights (on CUDA, hand their memory back); the runner cannot answer afterwards."""
        del self.decoder, self.model
        if self.device == "cuda":
            import torch

            torch.cuda.empty_cache()

    @property
    def prompt_budget(self) -> int:
        """Prompt tokens the context leaves beside the reply's budget."""
        return self.context - self.max_new_tokens

    def scene_tokens(self, scene_text: str) -> int:
        """Tokens of the prompt that holds this scene and no shots."""
        return len(prompt_ids(self.tokenizer, messages(scene_text, [], self.system_prompt)))

    def answer(self, scene_text: str, shots: list[Shot], stream: Stream | None = None) -> LMAnswer:
        """Fit, decode and parse one decision; ``stream``: the episode's decoding state (default: the
        runner's own, for one episode at a time)."""
        system_prompt = self.system_prompt
        counted: list[list[int]] = []

        def count(msgs: list[dict[str, str]]) -> int:
            # fit_shots counts the prompt it returns last: its ids are the decoder's input (a 3-shot prompt
            # takes milliseconds to render and tokenize)
            counted[:] = [prompt_ids(self.tokenizer, msgs)]
            return len(counted[0])

        try:
            used, _ = fit_shots(scene_text, shots, count, self.prompt_budget, system_prompt)
        except PromptBudgetError as exc:
            return LMAnswer(None, "", "", f"prompt over budget: {exc}", [], None, over_budget=True)
        gen = self.decoder.generate(counted[0], stream)
        try:
            reasoning, action = parse_reply(gen.text)
        except ReplyFormatError as exc:
            return LMAnswer(None, "", gen.text, f"unparsable reply ({exc}, stopped by {gen.stopped})", used, gen)
        return LMAnswer(action, reasoning, gen.text, None, used, gen)
