"""The memory bank: rows in SQLite/PostgreSQL (the truth) and a FAISS index over caption embeddings (a cache).

Writes are serialised in this process (one lock, one transaction each) and log the ids they touch in the
database's change log; the index (``memory.search``) follows that log, so it equals the active rows whoever
wrote them. Searches run concurrently under a shared lock.
"""

from __future__ import annotations

import builtins
import threading
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
from sqlalchemy import delete, func, select, update
from sqlalchemy.orm import Session

from leapad_service.config import MemorySettings
from leapad_service.errors import BankError, NotFoundError
from leapad_service.memory.db import BankDatabase, sqlite_path
from leapad_service.memory.encoders import TextEncoder, make_encoder
from leapad_service.memory.filters import SampleFilter
from leapad_service.memory.models import SampleRow
from leapad_service.memory.search import IndexCache
from leapad_service.schemas import MemorySample, MemorySampleIn, SearchHit

__all__ = ["EncoderMismatchError", "MemoryBank", "SampleFilter", "SampleNotFoundError", "default_index_path",
           "to_sample"]


class EncoderMismatchError(BankError, RuntimeError):
    """The bank's vectors were made by another encoder or dimension."""


class SampleNotFoundError(BankError, NotFoundError, RuntimeError, KeyError):
    """No sample with that id (a ``RuntimeError`` and a ``KeyError`` as before the families)."""


def default_index_path(url: str) -> Path | None:
    """A SQLite bank's index lives next to its database file."""
    path = sqlite_path(url)
    return None if path is None else path.with_name(path.name + ".faiss")


def to_sample(row: SampleRow) -> MemorySample:
    """The typed view of a row."""
    return MemorySample.model_validate(row, from_attributes=True)


class MemoryBank:
    """Stores, retrieves and curates memory samples."""

    def __init__(self, cfg: MemorySettings, encoder: TextEncoder | None = None, *, upgrade: bool = True) -> None:
        self.cfg = cfg
        self.db = BankDatabase(cfg.url, upgrade=upgrade)
        self.engine = self.db.engine
        self._encoder = encoder
        self._write_lock = threading.Lock()
        self.index_path = Path(cfg.index_path) if cfg.index_path else default_index_path(cfg.url)
        self.cache = IndexCache(self.db, cfg, self.index_path)

    # --- encoder ---------------------------------------------------------------------------------------------
    @property
    def encoder(self) -> TextEncoder:
        """The text encoder, built on first use (loading a model takes a moment)."""
        if self._encoder is None:
            self._encoder = make_encoder(self.cfg.embeddings)
        return self._encoder

    def _check_encoder(self, session: Session) -> None:
        name = self.db.meta(session, "encoder")
        if name is None:
            self.db.set_meta(session, "encoder", self.encoder.name)
            self.db.set_meta(session, "dim", str(self.encoder.dim))
        elif name != self.encoder.name or int(self.db.meta(session, "dim") or 0) != self.encoder.dim:
            raise EncoderMismatchError(
                f"this bank's vectors come from encoder '{name}' (dim {self.db.meta(session, 'dim')}), not "
                f"'{self.encoder.name}' (dim {self.encoder.dim}): re-embed it with `leapad memory reembed` "
                "or configure that encoder"
            )

    def bank_encoder(self) -> tuple[str | None, int | None]:
        """(name, dim) of the encoder the stored vectors come from, if any."""
        with self.db.session() as s:
            dim = self.db.meta(s, "dim")
            return self.db.meta(s, "encoder"), int(dim) if dim else None

    # --- the index cache -------------------------------------------------------------------------------------
    @property
    def index_status(self) -> str:
        """How the index was obtained on open (loaded, caught up, rebuilt and why)."""
        return self.cache.status

    def revision(self) -> int:
        """The database's write counter."""
        return self.db.revision()

    def refresh(self, force: bool = False) -> None:
        """Pick up other processes' writes (at most every ``refresh_s`` unless forced)."""
        self.cache.maybe_sync(force)

    def flush(self) -> None:
        """Save the index file if writes changed it."""
        self.cache.save()

    def close(self) -> None:
        """Save the index and release the database connections."""
        self.flush()
        self.db.dispose()

    # --- writes ----------------------------------------------------------------------------------------------
    def add(self, samples: Iterable[MemorySampleIn]) -> list[int]:
        """Store samples in one transaction; a sample whose ``dedup_key`` exists already is not stored twice.

        Returns the id of each sample (the existing id for duplicates).
        """
        return self.add_counted(samples)[0]

    def add_counted(self, samples: Iterable[MemorySampleIn]) -> tuple[list[int], int]:
        """Like :meth:`add`, and how many were new (counted in the transaction, so others' writes never count)."""
        samples = list(samples)
        if not samples:
            return [], 0
        with self._write_lock:
            vectors = self.encoder.encode([smp.caption for smp in samples])
            with self.db.session() as s:
                self._check_encoder(s)
                keys = [smp.dedup_key for smp in samples if smp.dedup_key]
                # the IN clause matches no NULL key, but the column's type allows one
                known: dict[str | None, int | SampleRow] = dict(
                    s.execute(select(SampleRow.dedup_key, SampleRow.id).where(SampleRow.dedup_key.in_(keys))).all()
                ) if keys else {}
                rows: list[int | SampleRow] = []
                new: list[SampleRow] = []
                for smp, vec in zip(samples, vectors):
                    if smp.dedup_key and smp.dedup_key in known:  # stored before, or earlier in this batch
                        rows.append(known[smp.dedup_key])
                        continue
                    row = SampleRow(
                        **smp.model_dump(mode="json", exclude={"scene", "decision", "source"}),
                        source=smp.source.value, decision=smp.decision.value,
                        scene=smp.scene.model_dump(mode="json") if smp.scene else None,
                        ego=smp.scene.ego.model_dump(mode="json") if smp.scene else None,
                        embedding=vec.astype(np.float32).tobytes(), encoder=self.encoder.name,
                        dim=self.encoder.dim,
                    )
                    if smp.dedup_key:
                        known[smp.dedup_key] = row
                    s.add(row)
                    new.append(row)
                    rows.append(row)
                s.flush()
                if new:
                    self.db.log(s, [r.id for r in new], "add")
                ids = [r if isinstance(r, int) else r.id for r in rows]
            self.cache.sync()
        return ids, len(new)

    def _set_withdrawn(self, ids: list[int], withdrawn: bool) -> int:
        with self._write_lock:
            with self.db.session() as s:
                changed = list(s.scalars(select(SampleRow.id).where(SampleRow.id.in_(ids),
                                                                    SampleRow.withdrawn.is_(not withdrawn))))
                if changed:
                    s.execute(update(SampleRow).where(SampleRow.id.in_(changed)).values(withdrawn=withdrawn))
                    self.db.log(s, changed, "withdraw" if withdrawn else "restore")
            self.cache.sync()
            return len(changed)

    def withdraw(self, ids: Iterable[int]) -> int:
        """Mark samples withdrawn (kept, but never retrieved); returns how many changed."""
        return self._set_withdrawn(list(ids), True)

    def restore(self, ids: Iterable[int]) -> int:
        """Undo a withdrawal; returns how many changed."""
        return self._set_withdrawn(list(ids), False)

    def delete(self, ids: Iterable[int]) -> int:
        """Remove samples for good; returns how many existed."""
        ids = list(ids)
        with self._write_lock:
            with self.db.session() as s:
                found = list(s.scalars(select(SampleRow.id).where(SampleRow.id.in_(ids))))
                if found:
                    s.execute(delete(SampleRow).where(SampleRow.id.in_(found)))
                    self.db.log(s, found, "delete")
            self.cache.sync()
            return len(found)

    def edit(self, sample_id: int, *, reasoning: str | None = None, decision: str | None = None,
             caption: str | None = None) -> MemorySample:
        """Change a sample's reasoning, decision or caption; a new caption is re-embedded and re-indexed."""
        with self._write_lock:
            vec = self.encoder.encode([caption])[0] if caption is not None else None
            with self.db.session() as s:
                row = s.get(SampleRow, sample_id)
                if row is None:
                    raise SampleNotFoundError(f"no memory sample {sample_id}")
                if reasoning is not None:
                    row.reasoning = reasoning
                if decision is not None:
                    row.decision = decision
                if caption is not None and vec is not None:  # vec is set only with a caption
                    self._check_encoder(s)
                    row.caption, row.embedding = caption, vec.astype(np.float32).tobytes()
                self.db.log(s, [sample_id], "edit")
                s.flush()
                out = to_sample(row)
            self.cache.sync()
        return out

    def reembed(self, encoder: TextEncoder, batch: int = 2048) -> int:
        """Recompute every stored vector with ``encoder`` and make it the bank's encoder."""
        with self._write_lock:
            with self.db.session() as s:
                ids = list(s.scalars(select(SampleRow.id).order_by(SampleRow.id)))
                for start in range(0, len(ids), batch):
                    chunk = ids[start:start + batch]
                    rows = list(s.scalars(select(SampleRow).where(SampleRow.id.in_(chunk))))
                    vecs = encoder.encode([r.caption for r in rows])
                    for r, v in zip(rows, vecs):
                        r.embedding, r.encoder, r.dim = v.astype(np.float32).tobytes(), encoder.name, encoder.dim
                self.db.set_meta(s, "encoder", encoder.name)
                self.db.set_meta(s, "dim", str(encoder.dim))
                self.db.log(s, [None], "reembed")
            self._encoder = encoder
            self.cache.sync()
        return len(ids)

    # --- reads -----------------------------------------------------------------------------------------------
    def get(self, sample_id: int) -> MemorySample:
        """One sample by id."""
        with self.db.session() as s:
            row = s.get(SampleRow, sample_id)
            if row is None:
                raise SampleNotFoundError(f"no memory sample {sample_id}")
            return to_sample(row)

    def get_many(self, ids: list[int]) -> dict[int, MemorySample]:
        """Samples by id (missing ids are absent)."""
        with self.db.session() as s:
            return {r.id: to_sample(r) for r in s.scalars(select(SampleRow).where(SampleRow.id.in_(ids)))}

    def list(self, filt: SampleFilter = SampleFilter(), offset: int = 0, limit: int = 50,
             newest_first: bool = True) -> tuple[list[MemorySample], int]:
        """A page of samples and the total the filter matches."""
        with self.db.session() as s:
            total = s.scalar(filt.apply(select(func.count()).select_from(SampleRow)))
            order = SampleRow.id.desc() if newest_first else SampleRow.id.asc()
            rows = s.scalars(filt.apply(select(SampleRow)).order_by(order).offset(offset).limit(limit))
            return [to_sample(r) for r in rows], int(total or 0)

    def iter_samples(self, filt: SampleFilter = SampleFilter(), batch: int = 1000) -> Iterator[MemorySample]:
        """Every sample the filter matches, oldest first, in batches (for export and training)."""
        last = 0
        while True:
            with self.db.session() as s:
                rows = list(s.scalars(filt.apply(select(SampleRow)).where(SampleRow.id > last)
                                      .order_by(SampleRow.id).limit(batch)))
            if not rows:
                return
            for r in rows:
                yield to_sample(r)
            last = rows[-1].id

    def active_ids(self) -> set[int]:
        """Ids of every sample that is not withdrawn (what the index must hold)."""
        with self.db.session() as s:
            return set(s.scalars(select(SampleRow.id).where(SampleRow.withdrawn.is_(False))))

    # In the class body below the method list(), annotations reach the built-in list as builtins.list.
    def vectors(self, ids: builtins.list[int], chunk: int = 5000) -> np.ndarray:
        """The stored caption embeddings of ``ids``, in that order (``len(ids) x dim``)."""
        found: dict[int, np.ndarray] = {}
        with self.db.session() as s:
            for start in range(0, len(ids), chunk):
                part = ids[start:start + chunk]
                for r in s.execute(select(SampleRow.id, SampleRow.embedding).where(SampleRow.id.in_(part))):
                    found[r.id] = np.frombuffer(r.embedding, dtype=np.float32)
        missing = [i for i in ids if i not in found]
        if missing:
            raise SampleNotFoundError(f"no memory samples {missing[:5]}")
        dim = self.bank_encoder()[1] or 0
        return np.stack([found[i] for i in ids]) if ids else np.zeros((0, dim), dtype=np.float32)

    def count(self, filt: SampleFilter = SampleFilter()) -> int:
        """How many samples the filter matches."""
        with self.db.session() as s:
            return int(s.scalar(filt.apply(select(func.count()).select_from(SampleRow))) or 0)

    def search(self, query: str, k: int = 3, filt: SampleFilter = SampleFilter()) -> builtins.list[SearchHit]:
        """Top-k samples by cosine similarity of the query's embedding to the captions' (paper, eqs. 1-2)."""
        return self.search_vector(self.encoder.encode([query])[0], k, filt)

    def search_vector(self, vector: np.ndarray, k: int = 3,
                      filt: SampleFilter = SampleFilter()) -> builtins.list[SearchHit]:
        """Top-k for a ready-made query embedding, honouring the filter."""
        self.refresh()
        plain = filt.is_plain()
        hits: list[tuple[int, float]] = []
        if not filt.withdrawn_only:
            fetch = k if plain else k * self.cfg.search_overfetch
            while True:
                raw = self.cache.search(vector, fetch)
                hits = raw if plain else self._filter_hits(raw, filt)
                if len(hits) >= k or len(raw) < fetch:
                    break
                fetch *= 4
        if filt.include_withdrawn or filt.withdrawn_only:
            hits = hits + self._score_withdrawn(vector, filt)
        hits = sorted(hits, key=lambda h: -h[1])[:k]
        samples = self.get_many([i for i, _ in hits])
        return [SearchHit(sample=samples[i], score=score) for i, score in hits if i in samples]

    def _filter_hits(self, raw: builtins.list[tuple[int, float]],
                     filt: SampleFilter) -> builtins.list[tuple[int, float]]:
        if not raw:
            return []
        with self.db.session() as s:
            allowed = set(s.scalars(filt.apply(select(SampleRow.id)).where(SampleRow.id.in_([i for i, _ in raw]))))
        return [(i, score) for i, score in raw if i in allowed]

    def _score_withdrawn(self, vector: np.ndarray, filt: SampleFilter) -> builtins.list[tuple[int, float]]:
        # Withdrawn samples are not in the index; there are few, so score them directly.
        only = filt.but(include_withdrawn=False, withdrawn_only=True)
        with self.db.session() as s:
            rows = s.execute(only.apply(select(SampleRow.id, SampleRow.embedding))).all()
        return [(r.id, float(np.frombuffer(r.embedding, dtype=np.float32) @ vector)) for r in rows]

    def growth(self) -> builtins.list[tuple[str, str, int]]:
        """(day, source, samples created that day) for every day and source, oldest first."""
        day = func.date(SampleRow.created_at)
        with self.db.session() as s:
            rows = s.execute(select(day, SampleRow.source, func.count()).group_by(day, SampleRow.source)
                             .order_by(day, SampleRow.source)).all()
        return [(str(d), src, int(n)) for d, src, n in rows]

    def stats(self) -> dict[str, Any]:
        """Counts per town, decision and source; active and withdrawn; the encoder and the index state."""
        self.refresh()
        with self.db.session() as s:
            by: dict[str, dict[str, int]] = {}
            for name, column in (("by_town", SampleRow.town), ("by_decision", SampleRow.decision),
                                 ("by_source", SampleRow.source)):
                by[name] = dict(sorted(s.execute(select(column, func.count()).where(SampleRow.withdrawn.is_(False))
                                                 .group_by(column)).all()))
            counts = dict(s.execute(select(SampleRow.withdrawn, func.count()).group_by(SampleRow.withdrawn)).all())
        encoder_name, dim = self.bank_encoder()
        active, withdrawn = counts.get(False, 0), counts.get(True, 0)
        return {
            "samples": active + withdrawn, "active": active, "withdrawn": withdrawn, **by,
            "encoder": encoder_name, "dim": dim,
            "index": {"kind": self.cache.kind, "vectors": self.cache.count, "status": self.index_status},
        }
