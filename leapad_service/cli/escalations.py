"""What a gated System I run keeps: System II's answers to the frames the gate escalated, stored in the memory
bank as experience after the run (``leapad eval --agent heuristic``, unless --no-gate or --no-learn)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from leapad_service.agents.registry import GATED_AGENTS
from leapad_service.config import Settings, mask_url

if TYPE_CHECKING:  # imported where it is used, so --help stays fast
    from leapad_service.evaluation.escalations import EscalationCollector


def escalation_collector(agent: str, settings: Settings, out: Path) -> EscalationCollector | None:
    """The hook that keeps a gated System I run's escalations as experience, or None where there are none to
    keep (another agent, --no-gate, --no-learn)."""
    if agent not in GATED_AGENTS or not (settings.gate.enabled and settings.gate.learn):
        return None
    from leapad_service.evaluation.escalations import EscalationCollector

    return EscalationCollector(run_id=f"gate:{out.name}")


def store_escalations(collector: EscalationCollector, settings: Settings) -> str:
    """Store a run's collected System II answers in the bank; the line that says how many were kept."""
    from leapad_service.memory.bank import MemoryBank

    offered = len(collector.samples)
    bank = MemoryBank(settings.memory)
    try:
        added = collector.store(bank)
    finally:
        bank.close()
    return f"escalations: {added} of {offered} System II answers stored as experience in {mask_url(settings.memory.url)}"
