"""Export and import of memory samples as chat-format JSONL, directly usable for supervised fine-tuning.

Each line is ``{"messages": [system, user = scene D, assistant = "## Reasoning R ## Decision S"], "metadata":
{...}}``; the metadata carries the rest of the sample (caption, town, provenance) so a round trip loses nothing.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any, NoReturn

from pydantic import ValidationError

from leapad_service.chat_format.prompt import SYSTEM_PROMPT, ReplyFormatError, format_reply, parse_reply
from leapad_service.errors import BankError
from leapad_service.schemas import MemorySample, MemorySampleIn, SampleSource

_META_FIELDS = ("source", "town", "case", "run_id", "sim_time", "caption", "prompt_id", "model", "route_ds",
                "corrects_id", "corrects_time", "job_id", "event", "dedup_key", "scene", "withdrawn", "id",
                "case_id", "case_hash")


class ImportFormatError(BankError, ValueError):
    """A JSONL line that is not a usable chat-format sample; the message names the line."""


def to_chat_record(sample: MemorySample, system_prompt: str = SYSTEM_PROMPT) -> dict[str, Any]:
    """One sample as a chat-format training record."""
    meta = sample.model_dump(mode="json", include=set(_META_FIELDS))
    return {
        "messages": [
            {"role": "system", "content": system_prompt},
            {"role": "user", "content": sample.scene_text},
            {"role": "assistant", "content": format_reply(sample.reasoning, sample.decision)},
        ],
        "metadata": meta,
    }


def dump_record(sample: MemorySample) -> str:
    """One JSONL line (strict JSON: a NaN or infinity raises instead of writing bare ``NaN``)."""
    return json.dumps(to_chat_record(sample), ensure_ascii=False, allow_nan=False) + "\n"


def write_jsonl(samples: Iterable[MemorySample], path: Path) -> int:
    """Write samples as chat JSONL; returns how many."""
    n = 0
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", encoding="utf-8") as fh:
        for sample in samples:
            fh.write(dump_record(sample))
            n += 1
    return n


def from_chat_record(record: object, where: str = "") -> MemorySampleIn:
    """A sample to store from one chat record; :class:`ImportFormatError` when it is not one."""
    if not isinstance(record, dict):
        raise ImportFormatError(f"{where}: a record must be a JSON object")
    if not isinstance(record.get("metadata") or {}, dict):
        raise ImportFormatError(f"{where}: 'metadata' must be a JSON object")
    try:
        messages = {m["role"]: m["content"] for m in record["messages"]}
        user, assistant = messages["user"], messages["assistant"]
    except (KeyError, TypeError) as exc:
        raise ImportFormatError(f"{where}: needs 'messages' with a user and an assistant turn") from exc
    if not isinstance(user, str) or not isinstance(assistant, str):
        raise ImportFormatError(f"{where}: the user and assistant turns must be text")
    try:
        reasoning, action = parse_reply(assistant)
    except ReplyFormatError as exc:
        raise ImportFormatError(f"{where}: assistant turn: {exc}") from exc
    meta = dict(record.get("metadata") or {})
    key = meta.get("dedup_key") or "import:" + hashlib.sha256((user + "\x00" + assistant).encode()).hexdigest()[:32]
    fields = {k: meta[k] for k in _META_FIELDS if k in meta and k not in ("id", "withdrawn", "source", "dedup_key")}
    # A caption is the retrieval key; without one the scene text stands in for it.
    fields.setdefault("caption", user)
    try:
        return MemorySampleIn(**fields, scene_text=user, reasoning=reasoning, decision=action,
                              source=SampleSource.IMPORT, dedup_key=key)
    except ValidationError as exc:
        err = exc.errors()[0]
        raise ImportFormatError(f"{where}: {'.'.join(map(str, err['loc'])) or 'record'}: {err['msg']}") from exc


def _reject_constant(name: str) -> NoReturn:
    raise ValueError(f"{name} is not JSON")


def parse_jsonl(text: str, where: str = "line ") -> Iterator[MemorySampleIn]:
    """Samples from chat JSONL text; the first bad line stops with its number.

    Lines end at ``\n`` only: ``str.splitlines`` would also split inside a record at U+2028, U+0085 and the
    other Unicode line breaks, which JSON keeps raw inside strings.
    """
    for n, line in enumerate(text.split("\n"), start=1):
        if not line.strip():
            continue
        try:
            record = json.loads(line, parse_constant=_reject_constant)
        except ValueError as exc:
            raise ImportFormatError(f"{where}{n}: not JSON: {exc}") from exc
        yield from_chat_record(record, f"{where}{n}")


def read_jsonl(path: Path) -> Iterator[MemorySampleIn]:
    """Samples from a chat JSONL file; the first bad line stops the import with its line number."""
    yield from parse_jsonl(path.read_text(encoding="utf-8"), f"{path}:")
