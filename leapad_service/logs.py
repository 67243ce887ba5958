"""Logging for the whole package with the standard library: one set-up for every process (the CLI, worker
processes, the services), text or JSON lines, and the run and case of the episode being driven stamped on
every record, so one failed case among a thousand can be followed from the logs alone."""

from __future__ import annotations

import json
import logging
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from datetime import UTC, datetime
from typing import Literal

LogFormat = Literal["text", "json"]

_run_id: ContextVar[str] = ContextVar("leapad_run_id", default="")
_case_id: ContextVar[str] = ContextVar("leapad_case_id", default="")
_HANDLER_NAME = "leapad"
_TEXT = "%(asctime)s %(levelname)s %(name)s%(where)s: %(message)s"
#: the fields of a record that are not "extra" data passed by the caller (uvicorn adds an ANSI-coloured copy
#: of its message, which has no place in a JSON line)
_STANDARD = set(logging.makeLogRecord({}).__dict__) | {"message", "asctime", "run_id", "case_id", "where",
                                                        "color_message"}


@contextmanager
def log_context(run_id: str | None = None, case_id: str | None = None) -> Iterator[None]:
    """Stamp ``run_id`` and/or ``case_id`` on every record logged inside the block (this thread or task)."""
    tokens = [(var, var.set(value)) for var, value in ((_run_id, run_id), (_case_id, case_id)) if value is not None]
    try:
        yield
    finally:
        for var, token in reversed(tokens):
            var.reset(token)


class _ContextFilter(logging.Filter):
    def filter(self, record: logging.LogRecord) -> bool:
        run_id, case_id = _run_id.get(), _case_id.get()
        record.run_id, record.case_id = run_id, case_id
        parts = [f"run={run_id}" if run_id else "", f"case={case_id}" if case_id else ""]
        record.where = f" [{' '.join(p for p in parts if p)}]" if any(parts) else ""
        return True


class JsonFormatter(logging.Formatter):
    """One JSON object per line: time, level, logger, message, run and case ids, extra fields, exception."""

    def format(self, record: logging.LogRecord) -> str:
        doc = {
            "time": datetime.fromtimestamp(record.created, UTC).isoformat(timespec="milliseconds"),
            "level": record.levelname, "logger": record.name, "message": record.getMessage(),
            "run_id": getattr(record, "run_id", ""), "case_id": getattr(record, "case_id", ""),
        }
        doc.update({k: v for k, v in record.__dict__.items() if k not in _STANDARD and not k.startswith("_")})
        if record.exc_info:
            doc["exception"] = self.formatException(record.exc_info)
        return json.dumps(doc, default=str)


def setup_logging(level: str = "WARNING", fmt: LogFormat = "text", access_log: bool = True) -> None:
    """Send this package's records at ``level`` and up, and every library's warnings, to stderr.

    Idempotent: a later call (each episode of a worker process) only adjusts the format and levels. Libraries
    stay at WARNING so that INFO tells this package's story; uvicorn's server log is at INFO, and its access
    log too when ``access_log`` is set.
    """
    root = logging.getLogger()
    handler = next((h for h in root.handlers if h.get_name() == _HANDLER_NAME), None)
    if handler is None:
        handler = logging.StreamHandler(sys.stderr)
        handler.set_name(_HANDLER_NAME)
        handler.addFilter(_ContextFilter())
        root.addHandler(handler)
    handler.setFormatter(JsonFormatter() if fmt == "json" else logging.Formatter(_TEXT))
    root.setLevel(logging.WARNING)
    # a logger's own level decides for its records; the root handler then prints whatever reaches it
    logging.getLogger("leapad_service").setLevel(level.upper())
    logging.getLogger("uvicorn.error").setLevel(logging.INFO)
    logging.getLogger("uvicorn.access").setLevel(logging.INFO if access_log else logging.WARNING)
