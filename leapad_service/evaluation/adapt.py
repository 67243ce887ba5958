"""Experiments where experience can matter: banks for continual learning on an unseen town, and the rows of
the paper's Table 5 (memory source x fine-tuning source x few-shot).

Continual learning without retraining: a System I fine-tuned on the training towns drives a town it never
saw with (a) the training towns' memory only, (b) plus the memory the Analytic Process gathered on that
town's *other* routes, (c) plus the reflection corrections of System I's own accidents on those routes. The
model is never fine-tuned again; only what it can retrieve grows. The evaluated routes are never driven to
gather memory.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from leapad_service.config import Settings
from leapad_service.evaluation.experiments import Condition, heuristic_settings
from leapad_service.memory.bank import MemoryBank, SampleFilter
from leapad_service.schemas import MemorySampleIn


def copy_samples(source: MemoryBank, target: MemoryBank, filt: SampleFilter = SampleFilter(), batch: int = 2000) -> int:
    """Copy ``source``'s samples matching ``filt`` into ``target`` (re-embedded by its encoder; samples with a
    dedup key are not copied twice). Returns how many were offered."""
    fields = set(MemorySampleIn.model_fields)
    chunk, n = [], 0
    for s in source.iter_samples(filt):
        chunk.append(MemorySampleIn(**s.model_dump(include=fields)))
        if len(chunk) >= batch:
            target.add(chunk)
            n, chunk = n + len(chunk), []
    if chunk:
        target.add(chunk)
        n += len(chunk)
    target.flush()
    return n


def with_memory(settings: Settings, url: str, **heuristic: Any) -> Settings:
    """``settings`` retrieving from the bank at ``url`` with some heuristic settings changed."""
    s = heuristic_settings(settings, **heuristic)
    return s.model_copy(update={"memory": s.memory.model_copy(update={"url": url})})


def adapt_conditions(base: Settings, agent: str, town: str | None, url_b: str, url_c: str | None,
                     shots: int) -> list[Condition]:
    """The rows: the model alone, then (a), (b) and, with a bank of corrections at ``url_c``, (c)."""
    train_url = base.memory.url
    rows = [
        Condition("model alone (0 shots)", agent, with_memory(base, train_url, shots=0, exclude_town=town)),
        Condition("(a) training-town memory", agent, with_memory(base, train_url, shots=shots, exclude_town=town)),
        Condition("(b) + this town's other routes", agent, with_memory(base, url_b, shots=shots, exclude_town=None)),
    ]
    if url_c is not None:
        rows.append(Condition("(c) + reflection corrections", agent,
                              with_memory(base, url_c, shots=shots, exclude_town=None)))
    return rows


def table5_conditions(base: Settings, agent: str, town: str | None, models: dict[str, str | None], banks: dict[str, str],
                      shots: int) -> list[Condition]:
    """Table 5: every fine-tuning source with few-shot off, and with memory from every source.

    ``models`` maps a fine-tuning source (``training towns``, ``test town``, ``both``) to a model; ``banks``
    maps a memory source to a bank URL. The training towns' memory never holds the test town's samples.
    """
    rows = []
    for sft, model in models.items():
        rows.append(Condition(f"SFT {sft}, few-shot off", agent, with_memory(base, banks["training towns"],
                                                                              model=model, shots=0)))
        for mem, url in banks.items():
            exclude = town if mem == "training towns" else None
            rows.append(Condition(f"SFT {sft}, memory {mem}, {shots} shots", agent,
                                  with_memory(base, url, model=model, shots=shots, exclude_town=exclude)))
    return rows


def bank_url(path: Path) -> str:
    """A SQLite URL for a bank file."""
    return f"sqlite:///{path.resolve()}"
