"""Which samples a listing, a search or an export covers: one filter, built from query parameters in one place
for the CLI, the REST API and the dashboard."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace
from datetime import UTC, date, datetime
from typing import Any, TypeVarTuple

from sqlalchemy import Select

from leapad_service.errors import BankError
from leapad_service.memory.models import SampleRow
from leapad_service.schemas import MetaAction, SampleSource

#: longest full-text query (SQLite refuses LIKE patterns over 50,000 bytes; nobody types more than this)
MAX_TEXT = 1000
#: longest town name (the column's size)
MAX_TOWN = 128
WITHDRAWN_CHOICES = ("exclude", "include", "only")

#: the columns a SELECT returns, which adding conditions keeps
_Columns = TypeVarTuple("_Columns")


class FilterError(BankError, ValueError):
    """A query parameter that does not make a filter; the message names it."""


def escape_like(text: str) -> str:
    """``text`` as a literal inside a LIKE pattern (escape character ``\\``)."""
    return text.replace("\\", "\\\\").replace("%", "\\%").replace("_", "\\_")


def parse_since(value: str) -> datetime:
    """A date or date-time; naive ones are UTC, aware ones are converted to UTC."""
    try:
        parsed = datetime.fromisoformat(value) if "T" in value or " " in value else None
        if parsed is None:
            parsed = datetime.combine(date.fromisoformat(value), datetime.min.time())
    except ValueError:
        raise FilterError(f"since must be a date (YYYY-MM-DD) or an ISO date-time, not {value[:40]!r}") from None
    return parsed.replace(tzinfo=UTC) if parsed.tzinfo is None else parsed.astimezone(UTC)


def _number(q: Mapping[str, str | None], name: str) -> float | None:
    raw = q.get(name)
    if raw in (None, ""):
        return None
    try:
        value = float(raw)
    except (TypeError, ValueError):
        raise FilterError(f"{name} must be a number") from None
    if not math.isfinite(value):
        raise FilterError(f"{name} must be a finite number")
    return value


def _choice(q: Mapping[str, str | None], name: str, allowed: list[str]) -> str | None:
    value = q.get(name) or None
    if value is not None and value not in allowed:
        raise FilterError(f"{name} must be one of {', '.join(allowed)}")
    return value


@dataclass(frozen=True)
class SampleFilter:
    """Which samples a listing, a search or an export covers."""

    include_withdrawn: bool = False
    withdrawn_only: bool = False
    town: str | None = None
    exclude_town: str | None = None
    source: SampleSource | None = None
    decision: str | None = None
    run_id: str | None = None
    text: str | None = None  #: substring of the scene, caption or reasoning
    min_route_ds: float | None = None
    max_route_ds: float | None = None
    created_after: datetime | None = None

    @classmethod
    def from_query(cls, q: Mapping[str, str | None]) -> SampleFilter:
        """The filter named by query parameters (``town``, ``source``, ``decision``, ``withdrawn``, ``text``,
        ``min_ds``, ``max_ds``, ``since``); :class:`FilterError` for a bad one. Empty values mean no filter."""
        source = _choice(q, "source", [s.value for s in SampleSource])
        decision = _choice(q, "decision", [a.value for a in MetaAction])
        withdrawn = _choice(q, "withdrawn", list(WITHDRAWN_CHOICES)) or "exclude"
        town, text = q.get("town") or None, q.get("text") or None
        if town is not None and len(town) > MAX_TOWN:
            raise FilterError(f"town must be at most {MAX_TOWN} characters")
        if text is not None and len(text) > MAX_TEXT:
            raise FilterError(f"text must be at most {MAX_TEXT} characters")
        since = q.get("since") or None
        return cls(town=town, source=SampleSource(source) if source else None, decision=decision, text=text,
                   include_withdrawn=withdrawn == "include", withdrawn_only=withdrawn == "only",
                   min_route_ds=_number(q, "min_ds"), max_route_ds=_number(q, "max_ds"),
                   created_after=parse_since(since) if since else None)

    def but(self, **changes: Any) -> SampleFilter:  # Any: the fields differ in type
        """A copy with some fields changed."""
        return replace(self, **changes)

    def is_plain(self) -> bool:
        """Whether the filter only excludes withdrawn samples (what the index holds)."""
        return self == SampleFilter()

    def apply(self, stmt: Select[*_Columns]) -> Select[*_Columns]:
        """Add this filter's conditions to a SELECT over :class:`SampleRow`."""
        if self.withdrawn_only:
            stmt = stmt.where(SampleRow.withdrawn.is_(True))
        elif not self.include_withdrawn:
            stmt = stmt.where(SampleRow.withdrawn.is_(False))
        for column, value in ((SampleRow.town, self.town), (SampleRow.decision, self.decision),
                              (SampleRow.run_id, self.run_id)):
            if value is not None:
                stmt = stmt.where(column == value)
        if self.exclude_town is not None:
            stmt = stmt.where(SampleRow.town != self.exclude_town)
        if self.source is not None:
            stmt = stmt.where(SampleRow.source == SampleSource(self.source).value)
        if self.text:
            like = f"%{escape_like(self.text)}%"
            stmt = stmt.where(SampleRow.scene_text.ilike(like, escape="\\") | SampleRow.caption.ilike(like, escape="\\")
                              | SampleRow.reasoning.ilike(like, escape="\\"))
        if self.min_route_ds is not None:
            stmt = stmt.where(SampleRow.route_ds >= self.min_route_ds)
        if self.max_route_ds is not None:
            stmt = stmt.where(SampleRow.route_ds <= self.max_route_ds)
        if self.created_after is not None:
            stmt = stmt.where(SampleRow.created_at >= self.created_after)
        return stmt

