"""The Analytic Process in the closed loop on real SUMO, with the rules backend and an LLM endpoint."""

import json
import os
import subprocess
import sys

import pytest
from openai_stub import OpenAIStub

pytestmark = [pytest.mark.sumo, pytest.mark.slow]

GO = "## Reasoning\nThe road ahead is clear.\n## Decision\nAC"


def leapad(*args, env=None):
    return subprocess.run([sys.executable, "-m", "leapad_service.cli", *args], capture_output=True, text=True,
                          timeout=300, env={**os.environ, **(env or {})})


def frames(out):
    return [json.loads(line) for f in sorted((out / "frames").iterdir()) for line in f.read_text().splitlines()]


def test_rules_backend_drives_the_constructed_hazards_cleanly(constructed_cases, tmp_path):
    cases = [str(constructed_cases[c]) for c in ("pedestrian", "stop_sign", "signalized", "clean")]
    out = tmp_path / "out"
    proc = leapad("eval", *cases, "--agent", "analytic", "--out", str(out), "--workers", "2")
    assert proc.returncode == 0, proc.stderr
    doc = json.loads((out / "results.json").read_text())
    assert [c["infractions"] for c in doc["cases"]] == [[], [], [], []]
    assert all(c["ds"] == 100.0 and c["decision_latency_ms_p99"] > 0 for c in doc["cases"])
    recorded = frames(out)
    assert all(f["backend"] == "rules" and f["scene"].startswith("Critical objects:") for f in recorded)
    assert any("stop sign" in f["caption"] for f in recorded)
    assert any("red traffic light" in f["caption"] for f in recorded)
    assert any(f["action"] == "STOP" for f in recorded)


def test_llm_backend_in_the_loop_records_model_and_prompt(constructed_cases, tmp_path):
    with OpenAIStub([("reply", GO)]) as stub:
        out = tmp_path / "llm"
        proc = leapad("eval", str(constructed_cases["clean"]), "--agent", "analytic", "--backend", "llm",
                      "--out", str(out), env={"LEAPAD_ANALYTIC__LLM__BASE_URL": stub.base_url,
                                              "LEAPAD_ANALYTIC__LLM__MODEL": "stub-gpt"})
    assert proc.returncode == 0, proc.stderr
    case = json.loads((out / "results.json").read_text())["cases"][0]
    assert case["ds"] == 100.0 and case["fallbacks"] == 0
    recorded = frames(out)
    # identical scenes are answered from the run's response cache (temperature 0)
    assert len(stub.requests) == case["decisions"] - case["cache_hits"] == len(recorded) - case["cache_hits"]
    assert case["cache_lookups"] == case["decisions"] and 0 < case["cache_hits"] < case["decisions"]
    assert sum(f["cache_hit"] for f in recorded) == case["cache_hits"]
    assert {(f["backend"], f["model"]) for f in recorded} == {("llm", "stub-gpt")}
    assert len({f["prompt_id"] for f in recorded}) == 1


def test_unusable_llm_falls_back_to_rules_and_is_counted(constructed_cases, tmp_path):
    with OpenAIStub([("reply", "no idea")]) as stub:
        out = tmp_path / "fallback"
        proc = leapad("eval", str(constructed_cases["signalized"]), "--agent", "analytic", "--backend", "llm",
                      "--out", str(out), env={"LEAPAD_ANALYTIC__LLM__BASE_URL": stub.base_url})
    assert proc.returncode == 0, proc.stderr
    case = json.loads((out / "results.json").read_text())["cases"][0]
    assert case["infractions"] == [] and case["fallbacks"] == case["decisions"] > 0
    assert all(f["backend"] == "rules" and "unparsable" in f["fallback"] for f in frames(out))
