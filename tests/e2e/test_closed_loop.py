"""`leapad experiment loop`: System I alone, after reflection on its failures (memory only), then gated; the
rounds' figures come from their own runs, the user's bank is left as it was."""

import json
import os
import subprocess
import sys

import pytest
from repo_paths import ROOT
from synthetic import synthetic_bank

from leapad_service.learning.train import TrainConfig, train

pytestmark = [pytest.mark.sumo, pytest.mark.slow]


def test_the_loop_reflects_on_failures_and_the_gate_escalates(tmp_path):
    bank = synthetic_bank(tmp_path / "bank.db")
    # a System I that has only seen standing cars ahead: it fails on real hazards and is unsure of them
    train(bank, tmp_path / "model", TrainConfig(seed=0, epochs=3, val_fraction=0.2, batch_size=32))
    samples = bank.count()
    bank.close()
    hazards = ROOT / "sumo_scenarios/hazards"
    cases = [str(hazards / "leader_brake/leader_brake.sumocfg"), str(hazards / "ped_crossing/ped_crossing.sumocfg")]
    proc = subprocess.run([sys.executable, "-m", "leapad_service.cli", "experiment", "loop", *cases, "--model",
                           str(tmp_path / "model"), "--memory", f"sqlite:///{tmp_path / 'bank.db'}", "--seeds", "1",
                           "--workers", "1", "--out", str(tmp_path / "loop")], capture_output=True, text=True,
                          timeout=900, env={**os.environ, "LEAPAD_GATE__MIN_CONFIDENCE": "0.7"})
    # (this small model stands where it should drive, at about 0.62 for STOP: above the default threshold)
    assert proc.returncode == 0, proc.stderr[-3000:]
    summary = json.loads((tmp_path / "loop/summary.json").read_text())
    alone, memory, gated = summary["rounds"]
    assert [r["round"] for r in summary["rounds"]] == ["alone", "memory", "gate"]
    assert alone["routes"] == memory["routes"] == gated["routes"] == 2
    assert alone["escalation_rate"] == memory["escalation_rate"] == 0.0 < gated["escalation_rate"]
    assert memory["failed_before"] == gated["failed_before"] == sum(
        1 for r in json.loads((tmp_path / "loop/alone/seed1/results.json").read_text())["cases"]
        if r["infractions"] or r["end_reason"] != "completed")
    assert "| gate |" in proc.stdout and "fixed of failed" in proc.stdout
    from leapad_service.config import MemorySettings
    from leapad_service.memory.bank import MemoryBank

    mine = MemoryBank(MemorySettings(url=f"sqlite:///{tmp_path / 'bank.db'}"))
    assert mine.count() == samples  # the loop worked on its own copy
    mine.close()
