"""Reflection on a drive's failures through the job queue, run to the end in this process.

The jobs run after the drive, not during it: an agent that a worker builds late would otherwise retrieve from
a bank that corrections already changed, and the numbers would depend on timing.
"""

from __future__ import annotations

from collections.abc import Iterable

from leapad_service.config import Settings
from leapad_service.evaluation.accumulate import town_of
from leapad_service.jobs.queue import EmbeddedWorker, enqueue
from leapad_service.jobs.store import JobStore
from leapad_service.memory.bank import MemoryBank
from leapad_service.sim.history import ReflectionEvent


def tag_events(events: Iterable[ReflectionEvent], run_id: str) -> list[ReflectionEvent]:
    """The events, each marked with the run it came from and its case's town (what a job records)."""
    tagged = list(events)
    for ev in tagged:
        ev.run_id, ev.town = run_id, town_of(ev.case)
    return tagged


def reflect_after_drive(events: list[ReflectionEvent], settings: Settings, bank: MemoryBank) -> dict[str, int]:
    """Queue a job per event, in the order given, and run them all; returns the jobs per status."""
    with EmbeddedWorker(settings) as consumer:
        enqueue(events, settings, bank)
        return consumer.drain(JobStore(bank))
