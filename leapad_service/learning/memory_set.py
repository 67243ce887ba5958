"""A memory bank held in arrays for the Heuristic Process: features, decisions and a retrieval index.

Training and the 2 Hz decision path both need, for a scene, its top-k most similar memories (cosine over the
caption embeddings, the paper's eqs. 1-2) with their features; loading them once from the bank keeps a
decision free of database round trips.

The bank's row order is the order episodes happened to finish in (parallel workers, Ray), so samples are
put in a canonical content order here before anything depends on their position: evenly spaced subsets,
the retrieval index (which of two equally similar memories wins follows their position) and the training
batches.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from leapad_service.learning import memory_cache
from leapad_service.learning.features import (
    ACTION_INDEX,
    EGO_DIM,
    MAX_OBJECTS,
    OBJECT_DIM,
    Vocabulary,
    input_text,
    scene_tensors,
    token_width,
)
from leapad_service.learning.retrieval import RetrievalKey, memory_vectors, nearest, resolve_key
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.memory.index import VectorIndex
from leapad_service.schemas import MemorySample, SceneDescription
from leapad_service.sim.case_identity import case_key


def canonical_order(samples: list[MemorySample]) -> list[MemorySample]:
    """``samples`` sorted by what they are (case, sim time, source, key, content), not by when they were stored."""
    return sorted(samples, key=lambda s: (
        s.case_hash, s.case_id, s.case if not (s.case_hash or s.case_id) else "", s.sim_time, s.source.value,
        s.dedup_key or "", s.caption, s.decision.value, s.reasoning, s.scene_text))


def evenly_spaced(n_total: int, n: int) -> np.ndarray:
    """``n`` indices spread evenly over ``range(n_total)`` (the paper's evenly sampled bank sizes)."""
    if n >= n_total:
        return np.arange(n_total)
    return np.unique(np.linspace(0, n_total - 1, n).round().astype(np.int64))


@dataclass
class MemorySet:
    """Memories as arrays: ids, caption vectors, decisions, cases and stacked scene features."""

    ids: np.ndarray
    vectors: np.ndarray
    decisions: np.ndarray
    cases: np.ndarray  #: each sample's case key (its content hash where known, see ``sim.case_identity``)
    captions: list[str]
    objects: np.ndarray
    mask: np.ndarray
    ego: np.ndarray
    tokens: np.ndarray
    reflected: np.ndarray | None = None  #: True where a sample came from reflection
    exact_limit: int = 20_000

    def __post_init__(self) -> None:
        dim = self.vectors.shape[1] if self.vectors.size else 1
        self.index = VectorIndex.build(np.arange(len(self.ids)), self.vectors.reshape(-1, dim), dim, self.exact_limit)

    def __len__(self) -> int:
        return len(self.ids)

    @classmethod
    def from_samples(cls, samples: list[MemorySample], vectors: np.ndarray, vocab: Vocabulary,
                     exact_limit: int = 20_000, mode: str = "full") -> MemorySet:
        """Featurise ``samples`` (with their retrieval ``vectors``, same order) for input ``mode``."""
        n = len(samples)
        objects = np.zeros((n, MAX_OBJECTS, OBJECT_DIM), dtype=np.float32)
        mask = np.zeros((n, MAX_OBJECTS), dtype=np.float32)
        ego = np.zeros((n, EGO_DIM), dtype=np.float32)
        tokens = np.zeros((n, token_width(mode)), dtype=np.int64)
        for i, s in enumerate(samples):
            if s.scene is not None:
                t = scene_tensors(s.scene, vocab, mode)
                objects[i], mask[i], ego[i], tokens[i] = t.objects, t.mask, t.ego, t.tokens
            else:
                tokens[i] = vocab.encode(input_text(s.scene_text, s.caption, mode), token_width(mode))
        return cls(
            ids=np.asarray([s.id for s in samples], dtype=np.int64), vectors=np.asarray(vectors, dtype=np.float32),
            decisions=np.asarray([ACTION_INDEX.get(s.decision, 2) for s in samples], dtype=np.int64),
            cases=np.asarray([case_key(s.case_hash, s.case_id, s.case) for s in samples]),
            captions=[s.caption for s in samples],
            objects=objects, mask=mask, ego=ego, tokens=tokens, exact_limit=exact_limit,
            reflected=np.asarray([s.source.value == "reflection" for s in samples], dtype=bool),
        )

    @classmethod
    def from_bank(cls, bank: MemoryBank, vocab: Vocabulary | None = None, filt: SampleFilter = SampleFilter(),
                  size: int | None = None, exact_limit: int | None = None, mode: str = "full",
                  key: RetrievalKey = "auto") -> tuple[MemorySet, Vocabulary]:
        """The bank's samples in canonical order (``size`` of them evenly spaced, if given), retrievable by
        ``key``; builds the vocabulary (of the words input ``mode`` reads) if none is given. Featurised sets
        are cached next to a SQLite bank (``learning.memory_cache``)."""
        limit = bank.cfg.exact_limit if exact_limit is None else exact_limit
        resolved = resolve_key(key, bank.bank_encoder()[0])
        cache = memory_cache.cache_key(bank, filt, vocab.tokens if vocab else None, size,
                                       variant=f"{mode}/{resolved}")
        cached = memory_cache.load(bank, cache)
        if cached is not None:
            tokens = [str(t) for t in cached.pop("vocabulary")]
            captions = [str(c) for c in cached.pop("captions")]
            return cls(**cached, captions=captions, exact_limit=limit), vocab or Vocabulary(tokens)
        samples = canonical_order(list(bank.iter_samples(filt)))
        if size is not None:
            samples = [samples[i] for i in evenly_spaced(len(samples), size)]
        vectors = memory_vectors(bank, samples, resolved)
        vocab = vocab or Vocabulary.build([input_text(s.scene_text, s.caption, mode) for s in samples])
        out = cls.from_samples(samples, vectors, vocab, limit, mode)
        if len(out) and out.reflected is not None:  # from_samples always sets reflected
            memory_cache.save(bank, cache, {
                "ids": out.ids, "vectors": out.vectors, "decisions": out.decisions, "cases": out.cases,
                "captions": np.asarray(out.captions), "objects": out.objects, "mask": out.mask, "ego": out.ego,
                "tokens": out.tokens, "reflected": out.reflected, "vocabulary": np.asarray(vocab.tokens)})
        return out, vocab

    def subset(self, rows: np.ndarray) -> MemorySet:
        """The memories at ``rows`` (with their own index)."""
        return MemorySet(
            ids=self.ids[rows], vectors=self.vectors[rows], decisions=self.decisions[rows], cases=self.cases[rows],
            captions=[self.captions[i] for i in rows], objects=self.objects[rows], mask=self.mask[rows],
            ego=self.ego[rows], tokens=self.tokens[rows], exact_limit=self.exact_limit,
            reflected=None if self.reflected is None else self.reflected[rows],
        )

    def neighbours(self, vector: np.ndarray, k: int, exclude_case: str | None = None) -> list[tuple[int, float]]:
        """(row, cosine) of the ``k`` most similar memories, optionally ignoring one case's own frames
        (``exclude_case`` is a case key, as in :attr:`cases`)."""
        return nearest(self.index, self.cases, vector, k, exclude_case)

    def memory_arrays(self, rows: list[list[tuple[int, float]]], k: int) -> dict[str, np.ndarray]:
        """Batch arrays (B x k x ...) for the given neighbour lists; absent memories are masked."""
        b = len(rows)
        idx = np.zeros((b, k), dtype=np.int64)
        score = np.zeros((b, k), dtype=np.float32)
        present = np.zeros((b, k), dtype=np.float32)
        for i, hits in enumerate(rows):
            for j, (row, s) in enumerate(hits[:k]):
                idx[i, j], score[i, j], present[i, j] = row, s, 1.0
        return {
            "objects": self.objects[idx], "mask": self.mask[idx] * present[..., None], "ego": self.ego[idx],
            "tokens": self.tokens[idx], "decision": self.decisions[idx], "score": score, "present": present,
        }


def scene_arrays(scenes: list[SceneDescription], vocab: Vocabulary, mode: str = "full") -> dict[str, np.ndarray]:
    """Batch arrays (B x ...) for scenes."""
    ts = [scene_tensors(s, vocab, mode) for s in scenes]
    return {"objects": np.stack([t.objects for t in ts]), "mask": np.stack([t.mask for t in ts]),
            "ego": np.stack([t.ego for t in ts]), "tokens": np.stack([t.tokens for t in ts])}
