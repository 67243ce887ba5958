"""The language-model Heuristic Process end to end: a model built here from a config (random weights, a
tokenizer trained on the accumulated bank: nothing downloaded), fine-tuned with `leapad train-lm`, drives a
SUMO case with `--agent heuristic-lm`; every frame is its parsed answer or a counted fallback."""

import json
import re
import subprocess
import sys

import pytest
from test_heuristic import small_bank  # noqa: F401  (the shared accumulated bank fixture)

pytestmark = [pytest.mark.sumo, pytest.mark.slow]


def cli(*args, timeout=900):
    proc = subprocess.run([sys.executable, "-m", "leapad_service.cli", *map(str, args)], capture_output=True,
                          text=True, timeout=timeout)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc


def test_built_then_fine_tuned_then_driving(small_bank, constructed_cases, tmp_path):  # noqa: F811
    bank, _ = small_bank
    cli("lm-init", "--memory", bank.cfg.url, "--out", tmp_path / "base", "--hidden", 64, "--layers", 2,
        "--heads", 2, "--vocab-size", 512, "--context", 1536)
    cli("train-lm", "--base", tmp_path / "base", "--memory", bank.cfg.url, "--out", tmp_path / "sft",
        "--epochs", 2, "--lr", 3e-3, "--max-samples", 120)
    meta = json.loads((tmp_path / "sft" / "leapad_lm.json").read_text())
    assert meta["kind"] == "leapad-heuristic-lm" and meta["max_new_tokens"] > meta["training"]["reply_tokens_max"]
    out = tmp_path / "eval"
    cli("eval", constructed_cases["clean"], "--agent", "heuristic-lm", "--model", tmp_path / "sft", "--memory",
        bank.cfg.url, "--shots", 2, "--out", out, "--no-gate")
    run = json.loads((out / "results.json").read_text())
    case = run["cases"][0]
    assert case["status"] == "scored" and case["decisions"] > 0
    frames = [json.loads(line) for f in (out / "frames").iterdir() for line in f.read_text().splitlines()]
    assert all(f["backend"] == "heuristic-lm" or f["fallback"] for f in frames)
    assert case["fallbacks"] == sum(1 for f in frames if f["fallback"])
    assert case["parse_failures"] == sum(1 for f in frames if (f["fallback"] or "").startswith("unparsable"))
    summary = run["summary"]
    assert summary["decisions"] == case["decisions"]
    assert summary["fallback_rate"] == pytest.approx(case["fallbacks"] / case["decisions"], abs=1e-4)
    parsed = [f for f in frames if f["backend"] == "heuristic-lm"]
    assert all("Memories: #" in f["reasoning"] for f in parsed)
    # the ids of the shots in the prompt, as the reasoning names them; a fallback's rules decision used none
    assert all(f["memories"] == [int(m) for m in re.findall(r"#(\d+) \(", f["reasoning"].rsplit("Memories: ", 1)[1])]
               for f in parsed)
    assert all(f["memories"] == [] for f in frames if f["fallback"])
    # the model's own distribution at the decision slot: its confidence in what it chose
    assert all(0.0 < f["confidence"] <= 1.0 for f in parsed) and not any(f["escalated"] for f in frames)

    # the same model behind the gate: what it is unsure of, or what breaks a hard constraint, System II decides
    gated = tmp_path / "gated"
    cli("eval", constructed_cases["clean"], "--agent", "heuristic-lm", "--model", tmp_path / "sft", "--memory",
        bank.cfg.url, "--shots", 2, "--out", gated, "--no-learn")
    frames = [json.loads(line) for f in (gated / "frames").iterdir() for line in f.read_text().splitlines()]
    escalated = [f for f in frames if f["escalated"]]
    assert all(f["escalation"] and f["proposal"] and f["backend"] != "heuristic-lm" for f in escalated)
    assert all(f["backend"] == "heuristic-lm" or f["fallback"] or f["escalated"] for f in frames)
    summary = json.loads((gated / "results.json").read_text())["summary"]
    assert summary["escalations"] == len(escalated)
    assert summary["escalation_rate"] == pytest.approx(len(escalated) / len(frames), abs=1e-4)
