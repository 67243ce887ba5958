"""What System I retrieves by: the caption F_c (the paper's key) or the full scene description D.

The caption's distance bins cannot tell a 3 m gap from a 9 m one, so two scenes that need different decisions
can share a caption and a similarity of 1.00. The scene text D carries the exact distances, gaps, speeds
and notices; an encoder trained on it (the learned scene encoder) can weigh what matters. ``auto`` keeps the
caption for a general text encoder (WordLlama, an embeddings endpoint) and uses D for the learned encoder.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Literal

import numpy as np

from leapad_service.memory.index import VectorIndex
from leapad_service.schemas import MemorySample, SceneDescription

if TYPE_CHECKING:  # a bank is passed in; this module never opens one
    from leapad_service.memory.bank import MemoryBank
    from leapad_service.memory.encoders import TextEncoder

#: distinct texts whose embeddings an agent keeps (a long run repeats few captions; a bound keeps memory flat)
EMBEDDING_CACHE_LIMIT = 50_000

RetrievalKey = Literal["auto", "caption", "scene"]


def resolve_key(key: RetrievalKey, encoder_name: str | None) -> Literal["caption", "scene"]:
    """The concrete key: ``auto`` is ``scene`` for a learned scene encoder, ``caption`` otherwise."""
    if key == "auto":
        return "scene" if (encoder_name or "").startswith("learned-scene") else "caption"
    return key


def sample_key(sample: MemorySample, key: Literal["caption", "scene"]) -> str:
    """The text a stored sample is retrieved by."""
    return sample.scene_text if key == "scene" else sample.caption


def scene_key(scene: SceneDescription, key: Literal["caption", "scene"]) -> str:
    """The text the current scene queries with."""
    return scene.text if key == "scene" else scene.caption


def memory_vectors(bank: MemoryBank, samples: list[MemorySample], key: Literal["caption", "scene"]) -> np.ndarray:
    """Embeddings of ``samples`` under ``key``: the stored caption vectors, or D embedded by the bank's encoder."""
    if key == "caption":
        vectors: np.ndarray = bank.vectors([s.id for s in samples])
        return vectors
    texts = [s.scene_text for s in samples]
    parts = [bank.encoder.encode(texts[i:i + 4096]) for i in range(0, len(texts), 4096)]
    return np.concatenate(parts) if parts else np.zeros((0, bank.encoder.dim), dtype=np.float32)


def nearest(index: VectorIndex, cases: np.ndarray, vector: np.ndarray, k: int,
            exclude_case: str | None = None) -> list[tuple[int, float]]:
    """(row, cosine) of the ``k`` rows of ``index`` most similar to ``vector``, never a row whose entry in
    ``cases`` is ``exclude_case`` (a case's own frames would be its answer key)."""
    size = len(cases)
    if k <= 0 or not size:
        return []
    fetch = k if exclude_case is None else k + 32
    while True:
        hits = index.search(vector, fetch)
        if exclude_case is not None:
            hits = [(i, s) for i, s in hits if cases[i] != exclude_case]
        if len(hits) >= k or fetch >= size:
            return hits[:k]
        fetch *= 4


class EmbeddingCache:
    """The encoder's vector of a text, computed once per distinct text (cleared when it grows past
    :data:`EMBEDDING_CACHE_LIMIT`)."""

    def __init__(self, encoder: TextEncoder) -> None:
        self.encoder = encoder
        self._vectors: dict[str, np.ndarray] = {}

    def __call__(self, text: str) -> np.ndarray:
        """The vector of ``text``."""
        return self.many([text])[0]

    def many(self, texts: list[str]) -> list[np.ndarray]:
        """The vectors of ``texts``, the ones not cached yet embedded in one call of the encoder."""
        missing = list(dict.fromkeys(t for t in texts if t not in self._vectors))
        if missing:
            if len(self._vectors) + len(missing) > EMBEDDING_CACHE_LIMIT:
                self._vectors.clear()
            self._vectors.update(zip(missing, self.encoder.encode(missing), strict=True))
        return [self._vectors[t] for t in texts]

    def clear(self) -> None:
        """Forget every cached vector."""
        self._vectors.clear()
