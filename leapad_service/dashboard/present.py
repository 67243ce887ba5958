"""Stored JSON (a job's result, an event's infraction) as named, readable fields for a definition list."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Field:
    """One entry of a definition list: a name, its value as text, and links (text, href) that stand for it."""

    name: str
    text: str
    links: tuple[tuple[str, str], ...] = ()


def readable(value: object) -> str:
    """A JSON value as a person reads it: no quotes, brackets or ``None``."""
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, Mapping):
        return "; ".join(f"{str(k).replace('_', ' ')}: {readable(v)}" for k, v in value.items()) or "-"
    if isinstance(value, list | tuple):
        return ", ".join(readable(v) for v in value) or "none"
    return str(value)


def fields(data: Mapping[str, Any] | None) -> list[Field]:
    """The entries of ``data`` in order; the memory samples a reflection wrote (``samples``) link to their pages."""
    out = []
    for key, value in (data or {}).items():
        links: tuple[tuple[str, str], ...] = ()
        if key == "samples" and isinstance(value, list) and all(isinstance(v, int) for v in value):
            links = tuple((f"#{v}", f"/admin/memory/{v}") for v in value)
        out.append(Field(str(key).replace("_", " "), readable(value), links))
    return out
