"""Hostile input to the REST API answers 4xx with a message, never a 500 (issue: hardening, second round, points
5, 6 and 9): lone surrogates, over-long names, damaged results and frame logs, filters it does not apply, and
X-Forwarded-For from a client that is not a configured proxy."""

import json
import re
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from leapad_service.api.app import create_app
from leapad_service.config import Settings
from leapad_service.memory.models import RunRow

KEY = {"X-API-Key": "secret-key"}
SAMPLE = {"scene_text": "s", "caption": "car, ego lane, 5-10m", "reasoning": "brake", "decision": "STOP", "town": "t1"}


def make_api(tmp_path, **api):
    tmp_path.mkdir(parents=True, exist_ok=True)
    settings = Settings(memory={"url": f"sqlite:///{tmp_path / 'bank.db'}"},
                        reflection={"queue_path": str(tmp_path / "q.db")},
                        api={"api_key": "secret-key", "runs_dir": str(tmp_path / "runs"), "case_roots": [str(tmp_path)],
                             "uploads_dir": str(tmp_path / "uploads"), **api})
    return TestClient(create_app(settings), headers=KEY)

SURROGATE = '"\\ud800"'  # JSON's spelling of a lone surrogate: json.loads turns it into one


def _json(body: str) -> dict:
    return {"content": body, "headers": {**KEY, "content-type": "application/json"}}


def test_a_lone_surrogate_is_refused_on_every_body(tmp_path):
    api = make_api(tmp_path)
    sid = api.post("/v1/memory", json=SAMPLE, headers=KEY).json()["id"]
    sample = json.dumps({**SAMPLE, "caption": "X"}).replace('"X"', SURROGATE)
    for method, path, body in [
        ("post", "/v1/memory", sample),
        ("post", "/v1/memory/search", f'{{"query": {SURROGATE}}}'),
        ("post", "/v1/runs", f'{{"cases": [{SURROGATE}]}}'),
        ("patch", f"/v1/memory/{sid}", f'{{"reasoning": {SURROGATE}}}'),
        ("post", "/v1/memory", json.dumps({**SAMPLE, "event": {"k": "X"}}).replace('"X"', SURROGATE)),
    ]:
        r = getattr(api, method)(path, **_json(body))
        assert r.status_code == 422 and "surrogate" in r.json()["detail"], f"{path}: {r.status_code} {r.text}"
    record = {"messages": [{"role": "user", "content": "X"},
                           {"role": "assistant", "content": "## Reasoning\nr\n## Decision\nSTOP"}]}
    r = api.post("/v1/memory-import", content=json.dumps(record).replace('"X"', SURROGATE) + "\n", headers=KEY)
    assert r.status_code == 422 and "surrogate" in r.json()["detail"] and "nothing imported" in r.json()["detail"]
    assert api.get("/v1/memory").json()["total"] == 1
    r = api.post("/v1/memory", **_json(json.dumps({**SAMPLE, "caption": "\U0001f600 emoji"})))  # a real pair passes
    assert r.status_code == 201 and r.json()["caption"] == "\U0001f600 emoji"


def test_names_no_file_can_have_are_4xx(tmp_path):
    api = make_api(tmp_path)
    r = api.post("/v1/runs", json={"cases": ["c" * 300], "agent": "sumo"}, headers=KEY)
    assert r.status_code == 422 and "is not a case" in r.json()["detail"]
    runs = api.app.state.leapad.runs
    _record_run(runs, "abc123")
    r = api.get("/v1/runs/abc123/frames", params={"case": "x" * 1000})
    assert r.status_code == 404 and "no frames" in r.json()["detail"]


def _record_run(runs, run_id: str) -> Path:
    with runs.db.session() as s:
        s.add(RunRow(id=run_id, kind="eval", agent="sumo", status="finished", total=1, cases=["a.sumocfg"],
                     pid=None, host=runs.host))
    out = runs.dir / run_id
    (out / "frames").mkdir(parents=True)
    return out


def test_damaged_results_and_frame_logs_are_reported_as_damaged(tmp_path):
    api = make_api(tmp_path)
    out = _record_run(api.app.state.leapad.runs, "abc123")
    (out / "frames" / "a.jsonl").write_text('{"time": 0.5, "decision": "AC"}\n{"time": 1.0, "deci')
    r = api.get("/v1/runs/abc123/frames", params={"case": "a.sumocfg"})
    assert r.status_code == 409 and "damaged at line 2" in r.json()["detail"] and str(tmp_path) not in r.text
    (out / "frames" / "a.jsonl").write_bytes(b'{"time": 0.5}\n\xff\xfe\n')
    r = api.get("/v1/runs/abc123/frames", params={"case": "a.sumocfg"})
    assert r.status_code == 409 and "not UTF-8" in r.json()["detail"]
    (out / "results.json").write_text('{"run": {"agent": "sumo", "seed": 1}, "cases": [')
    r = api.get("/v1/runs/abc123/results")
    assert r.status_code == 409 and "results are damaged" in r.json()["detail"] and str(tmp_path) not in r.text
    info = api.get("/v1/runs/abc123").json()
    assert info["damaged"].startswith("results.json is damaged") and info["done"] == 0
    assert api.get("/v1/runs").json()["items"][0]["damaged"] == info["damaged"]


@pytest.mark.parametrize("path, params", [
    ("/v1/memory", {"since": "2024-01-01"}),
    ("/v1/memory", {"limit": 5, "sort": "id"}),
    ("/v1/jobs", {"since": "yesterday"}),
    ("/v1/runs", {"status": "running"}),
    ("/v1/memory-export", {"min_ds": 3}),
])
def test_a_filter_the_endpoint_does_not_apply_is_an_error(tmp_path, path, params):
    r = make_api(tmp_path).get(path, params=params, headers=KEY)
    assert r.status_code == 422 and "unknown query parameter" in r.json()["detail"], r.text
    assert "takes" in r.json()["detail"]


def _wrong_logins(client, forwarded: list[str]) -> list[int]:
    codes = []
    for address in forwarded:
        token = re.search(r'name="csrf" value="([^"]+)"', client.get("/admin/login").text).group(1)
        codes.append(client.post("/admin/login", data={"api_key": "wrong", "csrf": token},
                                 headers={"X-Forwarded-For": address}, follow_redirects=False).status_code)
    return codes


def test_x_forwarded_for_is_believed_only_from_a_configured_proxy(tmp_path):
    addresses = [f"10.0.0.{n}" for n in range(8)]
    plain = TestClient(make_api(tmp_path / "a", login_free_attempts=3).app)
    codes = _wrong_logins(plain, addresses)
    assert codes[:3] == [401] * 3 and set(codes[3:]) == {429}, codes
    # the TestClient connects from "testclient": as a configured proxy, each forwarded client is its own
    proxied = TestClient(make_api(tmp_path / "b", login_free_attempts=3, trusted_proxies=["testclient"]).app)
    assert _wrong_logins(proxied, addresses) == [401] * 8
