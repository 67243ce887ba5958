"""Fuzzing of the REST API: no input may cause a 5xx.

Schemathesis generates requests from the API's own OpenAPI schema; on top of that every body endpoint gets
non-finite numbers, hostile strings and chunked (streamed, no Content-Length) bodies, and the case upload gets
bundles made of the hostile-case corpus (``tests/hostile.py``) with generated members added.
"""

import itertools
import json
import tempfile
from pathlib import Path

import hostile
import pytest
import schemathesis
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from leapad_service.api.app import create_app
from leapad_service.config import Settings

_TMP = Path(tempfile.mkdtemp(prefix="leapad-fuzz-"))
KEY = {"X-API-Key": "fuzz-key"}
APP = create_app(Settings(memory={"url": f"sqlite:///{_TMP / 'bank.db'}"},
                          reflection={"queue_path": str(_TMP / "q.db")},
                          api={"api_key": "fuzz-key", "runs_dir": str(_TMP / "runs"), "case_roots": [str(_TMP / "none")],
                               "uploads_dir": str(_TMP / "uploads"), "max_body_bytes": 2_000_000}))
schema = schemathesis.openapi.from_asgi("/openapi.json", APP)
HOSTILE = ["<img src=x onerror=alert(7)>", "%_%\\", "\u2028\u0085\r\n", "x" * 60_000, "--reflect", "../../etc/passwd",
           "\x00", "'; DROP TABLE memory_samples; --"]
SAMPLE = {"scene_text": "s", "caption": "c", "reasoning": "r", "decision": "STOP"}


@pytest.mark.slow
@schema.exclude(path="/v1/runs", method="POST").parametrize()
@settings(max_examples=25, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck))
def test_no_input_causes_a_server_error(case):
    # runs would start real simulations: their validation is covered in test_api.py
    response = case.call(headers=KEY)
    assert response.status_code < 500, f"{case.method} {case.formatted_path}: {response.status_code} {response.text[:300]}"


def _bodies():
    for value in ("NaN", "Infinity", "-Infinity", "1e999"):
        yield ("/v1/memory",
               f'{{"scene_text": "s", "caption": "c", "reasoning": "r", "decision": "AC", "sim_time": {value}}}', True)
        yield "/v1/memory", json.dumps({**SAMPLE, "event": {"x": 1}}).replace('"x": 1', f'"x": [{value}]'), True
        yield "/v1/memory/search", f'{{"query": "car", "k": {value}}}', True
        yield "/v1/runs", f'{{"cases": ["a"], "seed": {value}}}', True
    for text in HOSTILE:  # stored as data where valid (and escaped where shown), never a 5xx
        yield "/v1/memory", json.dumps({**SAMPLE, "town": text[:128], "caption": text, "case": text}), False
        yield "/v1/memory/search", json.dumps({"query": text, "town": text}), False
        yield "/v1/runs", json.dumps({"cases": [text], "agent": "sumo"}), True
        yield "/v1/runs", json.dumps({"cases": ["x"], "agent": text}), True
        yield "/v1/memory-import", json.dumps({"messages": [{"role": "user", "content": text}], "metadata": text}) + "\n", True
        yield "/v1/cases?name=fuzz", text, True


@pytest.mark.parametrize("chunked", [False, True])
def test_non_finite_hostile_and_chunked_bodies_get_4xx(chunked):
    client = TestClient(APP)
    for path, body, refused in _bodies():
        data = body.encode()
        content = iter([data[:7], data[7:]]) if chunked else data
        r = client.post(path, content=content, headers={**KEY, "content-type": "application/json"})
        assert r.status_code < 500 and (not refused or r.status_code >= 400), \
            f"{path} {body[:80]!r}: {r.status_code} {r.text[:300]}"
        assert len(r.content) < 20_000, f"{path}: a {len(r.content)}-byte reply echoes the input"
    for text in [*HOSTILE[:3], "y" * 5000]:
        for path in ("/v1/memory", "/v1/jobs"):
            r = client.get(path, params={"text": text, "town": text, "run_id": text}, headers=KEY)
            assert r.status_code < 500, f"{path} {text[:40]!r}: {r.status_code} {r.text[:200]}"


OUTSIDE = str(_TMP / "outside")
PROBES = [hostile.valid, lambda: hostile.config_outputs(OUTSIDE), lambda: hostile.additional_output(OUTSIDE),
          lambda: hostile.device_output(OUTSIDE), lambda: hostile.include_outside("/etc/passwd"),
          lambda: hostile.additional_outside("../../x.add.xml"), hostile.expanded_name, hostile.include_fanout,
          hostile.external_dtd, hostile.entity_bomb, lambda: hostile.gzip_bomb_config(200_000)]
MEMBERS = st.sampled_from(["city/case.sumocfg", "city/routes.rou.xml", "city/net.net.xml", "city/x.add.xml",
                           "city/inc0.xml", "city/routes.dtd", "city/" + "n" * 300, "city", "city/case.sumocfg/x",
                           "other/b.sumocfg", "city/\u2028.xml"])
XML = st.sampled_from([b"", b"<", b"<routes>", b"<routes/>", b"\x1f\x8b\x08\x00garbage", b"<?xml version='2.0'?><a/>",
                       b'<routes><include href="/dev/zero"/></routes>', b'<additional><e1Detector file="/tmp/e1"/></additional>',
                       b'<configuration><net-file value="/etc/hostname"/></configuration>',
                       b"<configuration><route-files value=\"" + b"a," * 300 + b"\"/></configuration>",
                       b'<a b="\xff\xfe"/>', "<a>\ud7ff\u2028</a>".encode()])
_names = itertools.count()


@given(probe=st.sampled_from(PROBES), extra=st.dictionaries(MEMBERS, st.one_of(XML, st.binary(max_size=64)), max_size=3))
@settings(max_examples=40, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck))
def test_no_case_bundle_causes_a_server_error(probe, extra):
    files = {**probe(), **extra}
    r = TestClient(APP).post("/v1/cases", params={"name": f"fuzz{next(_names)}"}, content=hostile.zipped(files),
                             headers=KEY)
    assert r.status_code < 500, f"{sorted(files)}: {r.status_code} {r.text[:300]}"
    assert not Path(OUTSIDE).exists()
