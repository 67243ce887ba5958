"""The ``llm`` backend: any OpenAI-compatible chat-completions endpoint, with retries and one repair turn."""

from __future__ import annotations

import httpx
from tenacity import Retrying, retry_if_exception, stop_after_attempt, wait_exponential

from leapad_service.chat_format.prompt import (
    REPAIR_PROMPT,
    SYSTEM_PROMPT,
    ReplyFormatError,
    parse_reply,
    prompt_id,
    user_message,
)
from leapad_service.config import LLMSettings
from leapad_service.decision.analytic.response_cache import ResponseCache, cache_key
from leapad_service.errors import ServiceError
from leapad_service.schemas import Decision, MetaAction, SceneDescription


class LLMError(ServiceError, RuntimeError):
    """The endpoint failed, answered in the wrong shape, or the reply stayed unparsable after a repair."""


def _retryable(exc: BaseException) -> bool:
    if isinstance(exc, httpx.TransportError):  # timeouts, refused connections, resets
        return True
    if isinstance(exc, httpx.HTTPStatusError):
        return exc.response.status_code == 429 or exc.response.status_code >= 500
    return False


class LLMBackend:
    """Asks the configured model for a decision in the paper's prompt structure.

    ``transport`` replaces httpx's network transport (e.g. ``httpx.MockTransport`` in tests); None: the network.
    """

    backend = "llm"

    def __init__(self, cfg: LLMSettings, system_prompt: str = SYSTEM_PROMPT,
                 transport: httpx.BaseTransport | None = None) -> None:
        self.cfg = cfg
        self.system_prompt = system_prompt
        self.prompt_id = prompt_id(system_prompt)
        headers = {"Authorization": f"Bearer {cfg.api_key.get_secret_value()}"} if cfg.api_key.get_secret_value() else {}
        self.client = httpx.Client(base_url=cfg.base_url.rstrip("/"), timeout=cfg.timeout_s, headers=headers,
                                   transport=transport)
        # Only a deterministic decider gives the same answer to the same prompt.
        self.cache = (ResponseCache(cfg.cache_dir, cfg.cache_size_mb)
                      if cfg.cache and cfg.cache_dir and cfg.temperature == 0 else None)
        self._model_key = f"{cfg.base_url.rstrip('/')} {cfg.model}"

    def close(self) -> None:
        """Close the pooled HTTP connections and the response cache."""
        self.client.close()
        if self.cache is not None:
            self.cache.close()

    def complete(self, messages: list[dict[str, str]]) -> str:
        """One chat completion; transport errors, 429 and 5xx are retried with exponential backoff."""
        body = {"model": self.cfg.model, "messages": messages, "temperature": self.cfg.temperature,
                "max_tokens": self.cfg.max_tokens}
        retrying = Retrying(
            stop=stop_after_attempt(self.cfg.retries + 1),
            wait=wait_exponential(multiplier=self.cfg.backoff_s, max=30.0),
            retry=retry_if_exception(_retryable),
            reraise=True,
        )
        try:
            for attempt in retrying:
                with attempt:
                    response = self.client.post("/chat/completions", json=body)
                    response.raise_for_status()
        except httpx.HTTPError as exc:
            raise LLMError(f"chat completion failed at {self.cfg.base_url}: {exc}") from exc
        try:
            content = response.json()["choices"][0]["message"]["content"]
        except (ValueError, KeyError, IndexError, TypeError) as exc:
            raise LLMError(f"the endpoint's answer is not a chat completion: {response.text[:200]!r}") from exc
        if not isinstance(content, str):
            raise LLMError(f"the completion's content is {type(content).__name__}, not text")
        return content

    def decide(self, scene: SceneDescription) -> Decision:
        """Ask for a decision; an unparsable reply gets one repair request, then :class:`LLMError`."""
        text = user_message(scene)
        key: str | None = None
        cached: tuple[str, MetaAction] | None = None
        if self.cache is not None:
            key = cache_key(self._model_key, self.prompt_id, text)
            cached = self.cache.get(key)
        if cached is not None:
            reasoning, action = cached
            return self._decision(reasoning, action, cache_hit=True)
        messages = [{"role": "system", "content": self.system_prompt}, {"role": "user", "content": text}]
        reply = self.complete(messages)
        try:
            reasoning, action = parse_reply(reply)
        except ReplyFormatError as first:
            messages += [{"role": "assistant", "content": reply},
                         {"role": "user", "content": REPAIR_PROMPT.format(error=first)}]
            reply = self.complete(messages)
            try:
                reasoning, action = parse_reply(reply)
            except ReplyFormatError as second:
                raise LLMError(f"unparsable reply after one repair request: {second}") from second
        if self.cache is not None and key is not None:
            self.cache.put(key, reasoning, action)
        return self._decision(reasoning, action, cache_hit=None if key is None else False)

    def _decision(self, reasoning: str, action: MetaAction, cache_hit: bool | None) -> Decision:
        return Decision(action=action, reasoning=reasoning, backend=self.backend, model=self.cfg.model,
                        prompt_id=self.prompt_id, cache_hit=cache_hit)
