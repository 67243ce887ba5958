"""The FAISS vector index of the memory bank: a cache keyed by the database's primary keys.

Inner product over L2-normalised vectors is cosine similarity. Up to ``exact_limit`` vectors the index is
exact (``IndexIDMap2`` over ``IndexFlatIP``: a 10K bank answers in ~0.4 ms); above it an ``IndexIVFFlat``
(which stores the keys itself and supports removal) keeps a query sub-millisecond where flat search grows
linearly (~5 ms at 100K, ~100 ms at 1M on this machine; benchmarks/retrieval.py). The file is written atomically with a manifest
(bank id, change-log position, count, checksum) so a stale or corrupted file is detected and rebuilt from the database.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any, cast

import faiss
import numpy as np
import numpy.typing as npt

from leapad_service.errors import BankError


class IndexFileError(BankError, RuntimeError):
    """The index file is missing, unreadable, or does not match its manifest."""


def _ids(ids: npt.ArrayLike) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(ids, dtype=np.int64).reshape(-1))


def _vecs(vectors: np.ndarray, dim: int) -> np.ndarray:
    v = np.ascontiguousarray(np.asarray(vectors, dtype=np.float32).reshape(-1, dim))
    return v


class VectorIndex:
    """Cosine top-k over vectors keyed by int64 ids."""

    def __init__(self, index: faiss.Index, dim: int, kind: str, nprobe: int = 16) -> None:
        self.index = index
        self.dim = dim
        self.kind = kind
        if kind == "ivf":
            faiss.extract_index_ivf(index).nprobe = nprobe

    @classmethod
    def build(cls, ids: npt.ArrayLike, vectors: np.ndarray, dim: int, exact_limit: int,
              nprobe: int = 16) -> VectorIndex:
        """A fresh index over ``vectors``: exact when small, IVF (trained on the data) when large."""
        ids, vectors = _ids(ids), _vecs(vectors, dim)
        n = len(ids)
        if n <= exact_limit:
            out = cls(faiss.IndexIDMap2(faiss.IndexFlatIP(dim)), dim, "flat")
        else:
            nlist = max(16, min(int(4 * math.sqrt(n)), n // 39))
            quantizer = faiss.IndexFlatIP(dim)
            ivf = faiss.IndexIVFFlat(quantizer, dim, nlist, faiss.METRIC_INNER_PRODUCT)
            rng = np.random.default_rng(0)
            sample = vectors[rng.choice(n, size=min(n, nlist * 64), replace=False)]
            faiss.omp_set_num_threads(os.cpu_count() or 1)
            ivf.train(sample)
            out = cls(ivf, dim, "ivf", nprobe)
        if n:
            out.index.add_with_ids(vectors, ids)
        return out

    @property
    def count(self) -> int:
        """Vectors in the index."""
        return int(self.index.ntotal)

    def add(self, ids: npt.ArrayLike, vectors: np.ndarray) -> None:
        """Insert vectors under their ids."""
        ids = _ids(ids)
        if len(ids):
            self.index.add_with_ids(_vecs(vectors, self.dim), ids)

    def remove(self, ids: npt.ArrayLike) -> int:
        """Drop ids; returns how many were present."""
        ids = _ids(ids)
        if not len(ids):
            return 0
        return int(self.index.remove_ids(faiss.IDSelectorBatch(len(ids), faiss.swig_ptr(ids))))

    def ids(self) -> set[int]:
        """Every id the index holds."""
        if self.kind == "flat":
            # faiss's stubs give downcast_index the base class; it returns the IndexIDMap2 that build() made
            id_map = cast(faiss.IndexIDMap2, faiss.downcast_index(self.index)).id_map
            return set(faiss.vector_to_array(id_map).tolist())
        ivf = faiss.extract_index_ivf(self.index)
        # the stubs allow an IVF index without inverted lists; an IndexIVFFlat always has them
        invlists = cast(faiss.InvertedLists, ivf.invlists)
        out: set[int] = set()
        for lst in range(ivf.nlist):
            n = invlists.list_size(lst)
            if n:
                out.update(faiss.rev_swig_ptr(invlists.get_ids(lst), n).tolist())
        return out

    def search(self, vector: np.ndarray, k: int) -> list[tuple[int, float]]:
        """(id, cosine) of the ``k`` nearest vectors, best first."""
        if self.count == 0 or k <= 0:
            return []
        # One query is too small to share between threads: OpenMP's start-up costs more than it saves.
        faiss.omp_set_num_threads(1)
        scores, ids = self.index.search(_vecs(vector, self.dim), min(k, self.count))
        return [(int(i), float(s)) for i, s in zip(ids[0], scores[0]) if i != -1]

    def save(self, path: Path, manifest: Mapping[str, Any]) -> None:
        """Write the index and its manifest atomically (a crash leaves the old pair or a detectable mismatch)."""
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
        os.close(fd)
        faiss.write_index(self.index, tmp)
        digest = hashlib.sha256(Path(tmp).read_bytes()).hexdigest()
        meta = {**manifest, "kind": self.kind, "dim": self.dim, "count": self.count, "sha256": digest}
        fd, tmp_meta = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.meta.")
        with os.fdopen(fd, "w") as fh:
            json.dump(meta, fh)
        os.replace(tmp, path)
        os.replace(tmp_meta, manifest_path(path))

    @classmethod
    def load(cls, path: Path, nprobe: int = 16) -> tuple[VectorIndex, dict[str, Any]]:
        """Read an index file and its manifest; :class:`IndexFileError` if either is missing or they disagree."""
        meta_path = manifest_path(path)
        if not path.is_file() or not meta_path.is_file():
            raise IndexFileError(f"no index at {path}")
        try:
            meta = json.loads(meta_path.read_text())
        except ValueError as exc:
            raise IndexFileError(f"unreadable manifest {meta_path}: {exc}") from exc
        data = path.read_bytes()
        if hashlib.sha256(data).hexdigest() != meta.get("sha256"):
            raise IndexFileError(f"{path} does not match its manifest checksum")
        try:
            index = faiss.read_index(str(path))
        except RuntimeError as exc:
            raise IndexFileError(f"unreadable index {path}: {exc}") from exc
        out = cls(index, int(meta["dim"]), meta["kind"], nprobe)
        if out.count != meta.get("count"):
            raise IndexFileError(f"{path} holds {out.count} vectors, its manifest says {meta.get('count')}")
        return out, meta


def manifest_path(path: Path) -> Path:
    """The manifest file next to an index file."""
    return path.with_name(path.name + ".json")
