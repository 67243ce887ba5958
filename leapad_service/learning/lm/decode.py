"""Greedy decoding for System I: a KV cache, the prompt prefix shared with the previous decision reused (the
system prompt always, the shots too when the same memories come back), and a stop as soon as the decision
is written or the reply's token budget is spent.

The decoding is speculative: tokens drafted from what the model has seen (the prompt, its recent
replies, the reply so far; :mod:`.lookup`) are checked in one forward pass, and the prefix the model agrees
with is kept. A small model's step costs the framework's per-operation overhead more than arithmetic, so
checking eight tokens costs about two steps, and the reply is still the greedy one.

Once the reply reaches its ``## Decision`` line, the next word is chosen among the four meta-actions only (the
one whose first token the model scores highest, then its remaining tokens): the model still decides, but a
small model that has learned the format cannot spend the slot on a stray heading. Before that line the
end-of-turn token is never chosen (the reply would end without a decision). A reply that never reaches the
heading within its token budget is still unparsable and counted as a fallback."""

from __future__ import annotations

import math
import re
import time
from dataclasses import dataclass
from typing import Any

from leapad_service.learning.lm import fastllama
from leapad_service.learning.lm.lookup import NgramLookup

_DECISION = re.compile(r"##\s*Decision\s*\n\s*(?P<word>[A-Za-z]+)(?P<end>\s)?")
_SLOT = re.compile(r"##\s*Decision\s*\n\s*$")
_ACTIONS = {"AC", "DC", "IDLE", "STOP"}
#: how many tokens a draft may propose, and how many recent replies it may copy from
DRAFT_TOKENS = 8
RECENT_REPLIES = 2


def action_tokens(tokenizer: Any) -> dict[int, list[int]] | None:
    """The meta-actions' token sequences keyed by their first token; None where two share a first token (the
    slot is then decoded unconstrained)."""
    seqs = [tokenizer(a, add_special_tokens=False)["input_ids"] for a in sorted(_ACTIONS)]
    firsts = {seq[0]: seq for seq in seqs if seq}
    return firsts if len(firsts) == len(_ACTIONS) else None


def action_names(tokenizer: Any, actions: dict[int, list[int]]) -> dict[int, str]:
    """Each meta-action's first token -> the action's name."""
    by_seq = {tuple(tokenizer(a, add_special_tokens=False)["input_ids"]): a for a in _ACTIONS}
    return {first: by_seq[tuple(seq)] for first, seq in actions.items()}


def decision_complete(text: str) -> bool:
    """True once the reply holds ``## Decision`` and a whole word after it (a meta-action, or any word that
    whitespace ends: more tokens cannot make it parse)."""
    m = _DECISION.search(text)
    return m is not None and (m.group("word") in _ACTIONS or m.group("end") is not None)


@dataclass
class Generation:
    """A reply and what producing it took."""

    text: str
    prompt_tokens: int
    reused_tokens: int  #: prompt tokens whose keys and values came from the previous decision
    new_tokens: int
    stopped: str  #: "decision" or "budget" (an end of turn before the decision is never chosen)
    forward_passes: int = 0  #: model calls after the prompt's (fewer than new tokens where drafts were kept)
    #: the model's distribution over the meta-actions at the decision slot (None where it was decoded freely)
    action_probs: dict[str, float] | None = None
    prefill_ms: float = 0.0  #: wall time of feeding the prompt's new tokens (the rest of the time is the reply's)


class _LeanModel:
    """The lean Llama-family forward (:mod:`.fastllama`) with its cache."""

    croppable = True

    def __init__(self, fast: fastllama.FastLlama) -> None:
        self.fast = fast
        self.cache: fastllama.KVCache | None = None

    @property
    def length(self) -> int:
        return self.cache.length if self.cache is not None else 0

    def crop(self, n: int) -> None:
        if self.cache is not None:
            self.cache.crop(n)

    def feed(self, ids: list[int], last_only: bool = False) -> Any:
        rows, self.cache = self.fast.forward(ids, self.cache, every=not last_only)
        return rows.unsqueeze(0) if last_only else rows


class _HFModel:
    """The model's own forward with its ``DynamicCache`` (accelerators, architectures the lean forward does not
    reproduce). A cache it cannot cut back (sliding windows, recurrent layers) is dropped instead: the prompt is
    then fed whole and no draft is checked."""

    def __init__(self, model: Any) -> None:
        import inspect

        self.model = model
        self.past: Any = None  # a transformers Cache once fed
        self.device = next(model.parameters()).device
        self.croppable = True
        params = inspect.signature(model.forward).parameters
        # transformers 5 renamed the cache argument and output; 4.x knows only the old name
        self._kw = "cache" if "cache" in params else "past_key_values"
        self._keep = next((k for k in ("logits_to_keep", "num_logits_to_keep") if k in params), None)

    @property
    def length(self) -> int:
        return self.past.get_seq_length() if self.past is not None else 0

    def crop(self, n: int) -> None:
        if self.past is None or n >= self.length:
            return
        if n == 0 or not self.croppable:
            self.past = None
            return
        self.past.crop(n - self.length)  # a negative count removes that many (transformers 4 and 5 alike)

    def feed(self, ids: list[int], last_only: bool = False) -> Any:
        import torch
        from transformers import DynamicCache

        kwargs: dict[str, Any] = {self._kw: self.past}
        if last_only and self._keep:
            kwargs[self._keep] = 1
        out = self.model(input_ids=torch.tensor([ids], device=self.device), use_cache=True, **kwargs)
        if self.past is None:  # a new cache: whether it can be cut back is decided once
            self.past = getattr(out, self._kw)
            layers = getattr(self.past, "layers", None)
            self.croppable = type(self.past) is DynamicCache and (
                layers is None or all(type(layer).__name__ == "DynamicLayer" for layer in layers))
        else:
            self.past = getattr(out, self._kw)
        return out.logits[0]


class Stream:
    """What decoding keeps from one decision to the next of one episode: the KV cache of its last prompt (whose
    prefix the next prompt may share), that prompt's ids and its recent replies (the drafts copy from them).
    A decoder serving several episodes keeps one stream per episode, so they do not evict each other's
    prefix; the model's weights are shared."""

    def __init__(self, lm: _LeanModel | _HFModel) -> None:
        self.lm = lm
        self.ids: list[int] = []
        self.recent: list[list[int]] = []


class GreedyDecoder:
    """Greedy decoding over a causal LM: the lean Llama-family forward on the CPU, the model's own elsewhere."""

    def __init__(self, model: Any, tokenizer: Any, max_new_tokens: int, draft_tokens: int = DRAFT_TOKENS,
                 lean: bool = True) -> None:
        self.tokenizer = tokenizer
        self.max_new_tokens = max_new_tokens
        self.draft_tokens = draft_tokens
        self._model = model
        device = next(model.parameters()).device
        self.fast = fastllama.FastLlama(model) if lean and device.type == "cpu" and fastllama.supports(model) else None
        self.stream = self.new_stream()  #: the stream of a decoder used by one episode at a time
        self._actions = action_tokens(tokenizer)
        self._names = action_names(tokenizer, self._actions) if self._actions is not None else {}
        self._probs: dict[str, float] | None = None
        self._prefill_s = 0.0
        self._raw = getattr(tokenizer, "backend_tokenizer", None)
        self._decoded: tuple[int, str] = (0, "")

    def new_stream(self) -> Stream:
        """An empty stream (its cache is allocated on its first prompt)."""
        return Stream(_LeanModel(self.fast) if self.fast is not None else _HFModel(self._model))

    def generate(self, ids: list[int], stream: Stream | None = None) -> Generation:
        """Greedy reply to a prompt's token ids (chat template applied), reusing what ``stream`` (default: the
        decoder's own) holds of the previous prompt."""
        import torch

        self._decoded, self._probs, self._prefill_s = (0, ""), None, 0.0
        with torch.inference_mode():
            new, reused, stopped, passes = self._run(ids, stream or self.stream)
        return Generation(self.tokenizer.decode(new, skip_special_tokens=True).strip(), len(ids), reused, len(new),
                          stopped, passes, self._probs, round(self._prefill_s * 1000.0, 3))

    def _text(self, new: list[int]) -> str:
        """The reply so far, for the stop checks: the tokenizer's own decoder where it has one (the
        wrapper's per-call conversions cost more than the model's step), each length decoded once."""
        if len(new) != self._decoded[0]:
            text = self._raw.decode(new, skip_special_tokens=True) if self._raw is not None \
                else self.tokenizer.decode(new, skip_special_tokens=True)
            self._decoded = (len(new), text)
        return self._decoded[1]

    def _step_done(self, new: list[int], logits: Any) -> str | None:
        """Append the next token(s) chosen from ``logits``; the reason to stop, if any."""
        if self._actions is not None and _SLOT.search(self._text(new)):
            scores = {t: float(logits[t]) for t in self._actions}
            first = max(scores, key=lambda t: scores[t])
            top = scores[first]
            weights = {t: math.exp(v - top) for t, v in scores.items()}
            total = sum(weights.values())
            self._probs = {self._names[t]: w / total for t, w in weights.items()}
            new.extend(self._actions[first])
            return "decision"
        token = int(logits.argmax())
        if token == self.tokenizer.eos_token_id:
            # a reply ends at its decision (decoding stops there), so an end of turn before it can only leave the
            # frame to the fallback: the model's next choice is taken instead
            masked = logits.clone()
            masked[token] = -math.inf
            token = int(masked.argmax())
        new.append(token)
        return "decision" if decision_complete(self._text(new)) else None

    def _run(self, ids: list[int], stream: Stream) -> tuple[list[int], int, str, int]:
        lm = stream.lm
        # keep the previous prompt's longest common prefix (at least one prompt token must be fed)
        n = 0
        for a, b in zip(stream.ids, ids[:-1]):
            if a != b:
                break
            n += 1
        lm.crop(n)
        n = lm.length
        # a prompt's logits are needed at its last position only (the vocabulary projection of every
        # position would cost a few milliseconds)
        t0 = time.perf_counter()
        logits = lm.feed(ids[n:], last_only=True)[-1]
        self._prefill_s = time.perf_counter() - t0
        stream.ids = ids
        new: list[int] = []
        stopped, passes = self._step_done(new, logits), 0
        if stopped:
            return new, n, stopped, passes
        lookup = NgramLookup()
        for tokens in (ids, *stream.recent, new):
            lookup.extend(tokens)
        try:
            while len(new) < self.max_new_tokens:
                # the last chosen token is not in the cache yet: feed it with a draft of what may follow it
                room = min(self.draft_tokens, self.max_new_tokens - len(new) - 1)
                draft = lookup.draft(room) if lm.croppable else []
                rows = lm.feed([new[-1], *draft])
                passes += 1
                for i, row in enumerate(rows):
                    before = len(new)
                    stopped = self._step_done(new, row)
                    lookup.extend(new[before:])
                    if stopped:
                        return new, n, stopped, passes
                    if len(new) >= self.max_new_tokens:
                        break
                    if i < len(draft) and new[before:] != [draft[i]]:
                        # the model chose otherwise: what the draft put in the cache after this point goes
                        lm.crop(lm.length - (len(draft) - i))
                        break
            return new, n, "budget", passes
        finally:
            stream.recent = [new, *stream.recent][:RECENT_REPLIES]
