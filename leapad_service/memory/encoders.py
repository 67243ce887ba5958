"""Text encoders T_e for retrieval: WordLlama (ships in its wheel, offline), any OpenAI-compatible embeddings
endpoint, or the scene encoder trained on the bank (``memory/scene_encoder.py``)."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any, Protocol

import httpx
import numpy as np

from leapad_service.config import EmbeddingsSettings
from leapad_service.errors import BankError


class EncoderError(BankError, RuntimeError):
    """The encoder could not produce embeddings."""


class TextEncoder(Protocol):
    """Turns texts into L2-normalised float32 vectors (cosine = inner product)."""

    name: str
    dim: int

    def encode(self, texts: list[str]) -> np.ndarray:
        """``len(texts) x dim`` normalised float32 embeddings."""

    def close(self) -> None:
        """Release connections the encoder holds; it is not used afterwards."""


def normalise(vectors: np.ndarray) -> np.ndarray:
    """Rows scaled to unit length (zero rows stay zero)."""
    vectors = np.ascontiguousarray(vectors, dtype=np.float32)
    norms = np.linalg.norm(vectors, axis=1, keepdims=True)
    return vectors / np.where(norms == 0, 1.0, norms)


def incompatible_stack_message(exc: BaseException) -> str:
    """One line saying which installed embedding packages failed to embed, and how to get the locked ones."""
    from importlib.metadata import PackageNotFoundError, version

    def installed(name: str) -> str:
        try:
            return f"{name} {version(name)}"
        except PackageNotFoundError:
            return f"{name} (not installed)"

    reason = " ".join(f"{type(exc).__name__}: {exc}".split())[:200]
    return (f"the installed embedding stack cannot embed text ({installed('wordllama')}, {installed('tokenizers')}; "
            f"{reason}); install the locked versions: pip install -r lock/run.txt")


def _import_wordllama() -> Any:
    """The wordllama package, imported without its side effect on logging: its ``__init__`` calls
    ``logging.basicConfig(level=INFO)``, which gives the host's root logger a stderr handler and the INFO level
    (every library's INFO records would then reach stderr, and a later ``basicConfig`` of the host would do
    nothing)."""
    root = logging.getLogger()
    level, handlers = root.level, list(root.handlers)
    import wordllama

    root.setLevel(level)
    for handler in root.handlers[:]:
        if handler not in handlers:
            root.removeHandler(handler)
    return wordllama


class WordLlamaEncoder:
    """The 256-d WordLlama model that ships inside the wordllama wheel; never downloads.

    Smaller ``dim`` values truncate its matryoshka embeddings (only the 256-d weights ship).
    """

    def __init__(self, dim: int = 256) -> None:
        wordllama = _import_wordllama()
        WordLlama = wordllama.WordLlama  # noqa: N806 - the library's class

        if not 0 < dim <= 256:
            raise ValueError(f"WordLlama ships 256-d weights; dim must be 1..256, not {dim}")
        try:
            self._model = WordLlama.load(cache_dir=Path(wordllama.__file__).parent, disable_download=True,
                                         trunc_dim=dim if dim < 256 else None)
            # one embedding at start-up: an incompatible tokenizers release fails here, in one line, instead of
            # with a traceback in the first worker that embeds a scene
            self._model.embed(["start-up check"])
        except Exception as exc:
            raise EncoderError(incompatible_stack_message(exc)) from exc
        self.dim = dim
        self.name = f"wordllama-l2_supercat-{dim}"

    def encode(self, texts: list[str]) -> np.ndarray:
        """Embeddings of ``texts``."""
        if not texts:
            return np.zeros((0, self.dim), dtype=np.float32)
        return normalise(self._model.embed(list(texts)))

    def close(self) -> None:
        """Nothing to release: the weights are plain arrays."""


class OpenAIEmbeddingsEncoder:
    """Any OpenAI-compatible ``/embeddings`` endpoint; ``transport`` replaces httpx's network transport."""

    def __init__(self, cfg: EmbeddingsSettings, transport: httpx.BaseTransport | None = None) -> None:
        self.cfg = cfg
        self.name = f"openai:{cfg.model}"
        key = cfg.api_key.get_secret_value()
        self._client = httpx.Client(base_url=cfg.base_url.rstrip("/"), timeout=cfg.timeout_s,
                                    headers={"Authorization": f"Bearer {key}"} if key else {}, transport=transport)
        self.dim = cfg.dim or self.encode(["dimension probe"]).shape[1]

    def encode(self, texts: list[str]) -> np.ndarray:
        """Embeddings of ``texts`` from the endpoint, in input order."""
        if not texts:
            return np.zeros((0, self.dim), dtype=np.float32)
        try:
            response = self._client.post("/embeddings", json={"model": self.cfg.model, "input": list(texts)})
            response.raise_for_status()
            data = sorted(response.json()["data"], key=lambda d: d["index"])
            vectors = np.asarray([d["embedding"] for d in data], dtype=np.float32)
        except (httpx.HTTPError, ValueError, KeyError, TypeError) as exc:
            raise EncoderError(f"embeddings endpoint {self.cfg.base_url} failed: {exc}") from exc
        if vectors.shape[0] != len(texts):
            raise EncoderError(f"asked for {len(texts)} embeddings, got {vectors.shape[0]}")
        return normalise(vectors)

    def close(self) -> None:
        """Close the pooled HTTP connections."""
        self._client.close()


def make_encoder(cfg: EmbeddingsSettings) -> TextEncoder:
    """The encoder the settings name."""
    if cfg.backend == "wordllama":
        return WordLlamaEncoder(cfg.dim or 256)
    if cfg.backend == "learned":
        from leapad_service.memory.scene_encoder import LearnedSceneEncoder

        if not cfg.path:
            raise EncoderError("the learned encoder needs LEAPAD_MEMORY__EMBEDDINGS__PATH (a `leapad train-encoder` folder)")
        try:
            return LearnedSceneEncoder(cfg.path)
        except (FileNotFoundError, KeyError, ValueError) as exc:
            raise EncoderError(str(exc)) from exc
    return OpenAIEmbeddingsEncoder(cfg)


def check_local_encoder(cfg: EmbeddingsSettings) -> None:
    """Load the in-process encoder the settings name and embed once, so an install that cannot embed fails
    before any work starts (an endpoint or a learned encoder is checked where it is first used)."""
    if cfg.backend == "wordllama":
        make_encoder(cfg).close()
