"""The memory-bank models: a sample to store, a stored sample and a retrieval hit."""

from __future__ import annotations

import math
from collections.abc import Iterable
from datetime import datetime
from enum import StrEnum
from typing import Any, Self

from pydantic import BaseModel, Field, FiniteFloat, field_validator, model_validator

from leapad_service.schemas.driving import EgoState, MetaAction, SceneDescription


class SampleSource(StrEnum):
    """Where a memory sample came from."""

    ANALYTIC = "analytic"
    REFLECTION = "reflection"
    IMPORT = "import"
    RELABEL = "relabel"  #: the Analytic Process's decision on a scene that System I met (DAgger)


def non_finite_at(value: object, path: str = "") -> str | None:
    """Where a NaN or infinity hides inside nested JSON-like data (None when there is none)."""
    if isinstance(value, float) and not math.isfinite(value):
        return path or "value"
    items: Iterable[tuple[object, object]]
    if isinstance(value, dict):
        items = value.items()
    elif isinstance(value, list | tuple):
        items = enumerate(value)
    else:
        return None
    for key, item in items:
        found = non_finite_at(item, f"{path}.{key}" if path else str(key))
        if found:
            return found
    return None


class MemorySampleIn(BaseModel):
    """A memory sample to store: scene D, reasoning R, decision S and where it came from.

    Every number is finite (NaN and infinity are not JSON and break the database and exports) and every text
    is capped at its column's size.
    """

    source: SampleSource = SampleSource.ANALYTIC
    town: str = Field("", max_length=128)
    case: str = Field("", max_length=512, description="the case file's path where it was recorded (provenance only)")
    case_id: str = Field("", max_length=512, description="portable case id: the path below its scenario root")
    case_hash: str = Field("", max_length=64, description="SHA-256 of the case's contents (sim.case_identity)")
    run_id: str = Field("", max_length=64)
    sim_time: FiniteFloat = 0.0
    scene_text: str = Field(min_length=1, max_length=100_000)
    scene: SceneDescription | None = None
    caption: str = Field(min_length=1, max_length=10_000)
    reasoning: str = Field(min_length=1, max_length=100_000)
    decision: MetaAction
    prompt_id: str | None = Field(None, max_length=64)
    model: str | None = Field(None, max_length=128)
    route_ds: FiniteFloat | None = None
    corrects_id: int | None = Field(None, ge=1, le=2**63 - 1)
    corrects_time: FiniteFloat | None = None
    job_id: str | None = Field(None, max_length=64)
    event: dict[str, Any] | None = None
    dedup_key: str | None = Field(None, max_length=256, description="idempotency key: a second add with it is a no-op")

    @field_validator("dedup_key", mode="before")
    @classmethod
    def _empty_key_is_no_key(cls, value: object) -> object:
        # an empty key would make every key-less sample collide on the unique index
        return value or None

    @model_validator(mode="after")
    def _only_finite_numbers(self) -> Self:
        where = non_finite_at(self.event, "event") or (
            non_finite_at(self.scene.model_dump(), "scene") if self.scene is not None else None)
        if where:
            raise ValueError(f"{where} must be a finite number (NaN and infinity are not allowed)")
        return self


class MemorySample(MemorySampleIn):
    """A stored memory sample."""

    id: int
    created_at: datetime
    withdrawn: bool = False
    ego: EgoState | None = None
    encoder: str = ""
    dim: int = 0


class SearchHit(BaseModel):
    """A retrieved memory sample and its cosine similarity to the query."""

    sample: MemorySample
    score: float
