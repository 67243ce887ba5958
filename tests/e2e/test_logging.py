"""Logging: records carry the run and case they belong to, JSON lines for the services, and one failed case
in a batch can be followed from the logs alone."""

import io
import json
import logging
import os
import subprocess
import sys

import pytest

from leapad_service.agents.registry import make_agent
from leapad_service.config import Settings
from leapad_service.logs import JsonFormatter, log_context, setup_logging
from leapad_service.sim.case import load_case
from leapad_service.sim.case_identity import case_id_for
from leapad_service.sim.episode import run_episode


def test_json_lines_carry_context_extra_fields_and_exceptions():
    stream = io.StringIO()
    handler = logging.StreamHandler(stream)
    handler.setFormatter(JsonFormatter())
    logger = logging.getLogger("leapad_service.test_json")
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    from leapad_service.logs import _ContextFilter

    handler.addFilter(_ContextFilter())
    try:
        with log_context(run_id="runs/x"), log_context(case_id="towns/a/short/00"):
            logger.info("hello %s", "world", extra={"speed": 3.5, "color_message": "\x1b[1mhello\x1b[0m"})
        try:
            raise ValueError("boom")
        except ValueError:
            logger.exception("failed")
    finally:
        logger.removeHandler(handler)
    first, second = (json.loads(line) for line in stream.getvalue().splitlines())
    assert first["message"] == "hello world" and first["level"] == "INFO" and first["speed"] == 3.5
    assert "color_message" not in first
    assert (first["run_id"], first["case_id"]) == ("runs/x", "towns/a/short/00")
    assert (second["run_id"], second["case_id"]) == ("", "")  # the context ended with the block
    assert "ValueError: boom" in second["exception"]


def test_setup_is_idempotent_and_keeps_libraries_quiet():
    root = logging.getLogger()
    before = list(root.handlers)
    try:
        setup_logging("INFO", "text", access_log=False)
        setup_logging("DEBUG", "json", access_log=False)
        ours = [h for h in root.handlers if h.get_name() == "leapad"]
        assert len(ours) == 1 and isinstance(ours[0].formatter, JsonFormatter)
        assert logging.getLogger("leapad_service").level == logging.DEBUG
        assert not logging.getLogger("httpx").isEnabledFor(logging.INFO)
        assert not logging.getLogger("uvicorn.access").isEnabledFor(logging.INFO)
    finally:
        for h in list(root.handlers):
            if h not in before:
                root.removeHandler(h)
        logging.getLogger("leapad_service").setLevel(logging.NOTSET)


@pytest.mark.slow
@pytest.mark.sumo
def test_a_failed_case_in_a_batch_is_traceable_from_json_logs(constructed_cases, tmp_path):
    good = str(constructed_cases["red_light"])
    bad = tmp_path / "broken.sumocfg"
    bad.write_text("<configuration><input>")
    out = tmp_path / "run"
    env = {**os.environ, "LEAPAD_LOG_FORMAT": "json"}
    proc = subprocess.run([sys.executable, "-m", "leapad_service.cli", "--log-level", "INFO", "eval", good, str(bad),
                           "--agent", "always-ac", "--out", str(out), "--workers", "2"], capture_output=True,
                          text=True, timeout=300, env=env)
    assert proc.returncode == 1
    records = [json.loads(line) for line in proc.stderr.splitlines() if line.startswith("{")]
    assert records and all(r["run_id"] == str(out) for r in records)
    by_case: dict[str, list[str]] = {}
    for r in records:
        by_case.setdefault(r["case_id"], []).append(r["message"])
    good_id, bad_id = case_id_for(good), case_id_for(bad)
    assert any(m.startswith("episode start: agent always-ac") for m in by_case[good_id])
    assert any(m.startswith("infraction at t=") and "red_light" in m for m in by_case[good_id])
    assert any(m.startswith("episode end: completed") for m in by_case[good_id])
    assert by_case[bad_id] == [f"case failed: SUMO config is not valid XML: {bad}: no element found: line 1, "
                               "column 22"]
    assert any(m.startswith("run end: 1 scored, 1 failed") for m in by_case[""])


@pytest.mark.sumo
def test_fallbacks_are_logged_once_per_episode_then_counted(constructed_cases, caplog):
    settings = Settings(decision_hz=1.0, services={"decider_url": "http://127.0.0.1:9", "analytic_url": None,
                                                   "timeout_s": 0.2})
    with caplog.at_level(logging.DEBUG, logger="leapad_service.sim.episode"):
        out = run_episode(load_case(constructed_cases["clean"]), make_agent("service", settings), settings, seed=1)
    assert out.result.fallbacks == out.result.decisions > 1
    fallback = [r for r in caplog.records if r.getMessage().startswith("fallback at t=")]
    assert [r.levelno for r in fallback] == [logging.WARNING] + [logging.DEBUG] * (len(fallback) - 1)
    assert len(fallback) == out.result.fallbacks
    end = [r.getMessage() for r in caplog.records if r.getMessage().startswith("episode end:")]
    assert end and f"{out.result.fallbacks} fallbacks" in end[0]
