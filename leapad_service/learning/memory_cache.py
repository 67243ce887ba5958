"""A file cache of featurised memory sets, next to a SQLite bank (``<db>.memsets/``).

Reading and featurising every sample costs seconds per thousand, and every worker process that builds a
heuristic agent, and every training run, would pay it again for the same bank. The cache key is a digest of
what the arrays are computed from: the selected rows' identity and the fields the features read (id, dedup
key, withdrawn flag, decision, caption, case, time, source), the vocabulary, the filter and the subset
size, plus a format version. Any write that changes those rows changes the key; a stale entry is never
read, only pruned. Entries are written atomically, so concurrent workers at worst compute one twice.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import tempfile
from pathlib import Path

import numpy as np
from sqlalchemy import select

from leapad_service.memory.bank import MemoryBank, SampleFilter, default_index_path
from leapad_service.memory.models import SampleRow

FORMAT = 3  #: 3: the object features of CHECKPOINT_VERSION 2
KEEP = 4  #: newest entries kept per bank


def cache_dir(bank: MemoryBank) -> Path | None:
    """Where a bank's memory sets are cached (SQLite banks only)."""
    index = default_index_path(bank.cfg.url)
    return index.with_suffix(".memsets") if index is not None else None


def cache_key(bank: MemoryBank, filt: SampleFilter, vocab: list[str] | None, size: int | None,
              variant: str = "") -> str:
    """Digest of everything a memory set of ``bank`` under ``filt`` is computed from (``variant``: how it is
    featurised and retrieved, e.g. the input mode and the retrieval key)."""
    cols = (SampleRow.id, SampleRow.dedup_key, SampleRow.withdrawn, SampleRow.decision, SampleRow.caption,
            SampleRow.case_hash, SampleRow.case_id, SampleRow.case, SampleRow.sim_time, SampleRow.source)
    digest = hashlib.sha256(json.dumps({"format": FORMAT, "filter": repr(filt), "size": size,
                                        "vocab": vocab, "encoder": bank.bank_encoder(), "variant": variant}).encode())
    with bank.engine.connect() as conn:
        for row in conn.execute(filt.apply(select(*cols)).order_by(SampleRow.id)):
            digest.update(repr(tuple(row)).encode())
    return digest.hexdigest()[:32]


def load(bank: MemoryBank, key: str) -> dict[str, np.ndarray] | None:
    """The cached arrays under ``key``, or None."""
    folder = cache_dir(bank)
    path = folder / f"{key}.npz" if folder else None
    if path is None or not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as data:
            return {k: data[k] for k in data.files}
    except (OSError, ValueError):  # a damaged entry is recomputed
        return None


def save(bank: MemoryBank, key: str, arrays: dict[str, np.ndarray]) -> None:
    """Store ``arrays`` under ``key`` atomically and prune old entries."""
    folder = cache_dir(bank)
    if folder is None:
        return
    folder.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()
    np.savez(buf, **arrays)  # type: ignore[arg-type]  # numpy's stub matches **kwds against allow_pickle: bool too
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-")
    with os.fdopen(fd, "wb") as fh:
        fh.write(buf.getvalue())
    os.replace(tmp, folder / f"{key}.npz")
    entries = sorted(folder.glob("*.npz"), key=lambda p: p.stat().st_mtime, reverse=True)
    for old in entries[KEEP:]:
        old.unlink(missing_ok=True)
