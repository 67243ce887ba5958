"""The REST API: every endpoint, bad inputs and API keys, against a real bank and a real run subprocess."""

import json
import time

import pytest
from events import an_event_for_api
from fastapi.testclient import TestClient

from leapad_service.api.app import create_app
from leapad_service.config import Settings
from leapad_service.jobs.queue import enqueue
from leapad_service.memory.bank import MemoryBank

KEY = {"X-API-Key": "secret-key"}
READ = {"X-API-Key": "read-key"}
SAMPLE = {"scene_text": "Critical objects:\n- car ahead", "caption": "car, ego lane, 5-10m", "reasoning": "brake",
          "decision": "STOP", "town": "t1"}


def make_api(tmp_path, roots=None, **api):
    settings = Settings(memory={"url": f"sqlite:///{tmp_path / 'bank.db'}"},
                        reflection={"queue_path": str(tmp_path / "q.db")},
                        api={"api_key": "secret-key", "read_key": "read-key", "runs_dir": str(tmp_path / "runs"),
                             "max_body_bytes": 200_000, "case_roots": [str(r) for r in roots or [tmp_path]],
                             "uploads_dir": str(tmp_path / "uploads"), **api})
    client = TestClient(create_app(settings), headers=READ)  # reads need a key; writes pass KEY themselves
    client.settings = settings
    return client


@pytest.fixture
def api(tmp_path):
    return make_api(tmp_path)


def test_health_ready_metrics_and_openapi(api):
    assert api.get("/health").json()["status"] == "ok"
    assert api.get("/ready").json() == {"status": "ready"}
    assert "leapad_memory_samples 0" in api.get("/metrics").text
    paths = api.get("/openapi.json").json()["paths"]
    assert {"/v1/runs", "/v1/memory", "/v1/memory/search", "/v1/jobs"} <= set(paths)


def test_mutations_need_the_right_key(api, tmp_path):
    assert api.post("/v1/memory", json=SAMPLE).status_code == 401
    assert api.post("/v1/memory", json=SAMPLE, headers={"X-API-Key": "wrong"}).status_code == 401
    assert api.post("/v1/memory/withdraw", json={"ids": [1]}).status_code == 401
    assert api.post("/v1/runs", json={"cases": ["x.sumocfg"]}).status_code == 401
    no_key = TestClient(create_app(Settings(memory={"url": f"sqlite:///{tmp_path / 'other.db'}"},
                                         api={"runs_dir": str(tmp_path / "r2"), "uploads_dir": str(tmp_path / "u2")})))
    refused = no_key.post("/v1/memory", json=SAMPLE, headers=KEY)
    assert refused.status_code == 403 and "LEAPAD_API__API_KEY" in refused.json()["detail"]
    assert no_key.get("/v1/memory").status_code == 403  # reading needs a key too, unless reads are public


def test_memory_crud_search_withdraw_restore_export_import(api):
    created = api.post("/v1/memory", json=SAMPLE, headers=KEY)
    assert created.status_code == 201
    sid = created.json()["id"]
    api.post("/v1/memory", json={**SAMPLE, "caption": "red traffic light, ego lane, 20-40m", "town": "t2"}, headers=KEY)
    page = api.get("/v1/memory", params={"limit": 1})
    assert page.json()["total"] == 2 and len(page.json()["items"]) == 1
    assert api.get("/v1/memory", params={"town": "t2"}).json()["total"] == 1
    assert api.get(f"/v1/memory/{sid}").json()["caption"] == SAMPLE["caption"]
    hits = api.post("/v1/memory/search", json={"query": "car, ego lane, 5-10m", "k": 1}).json()
    assert hits[0]["sample"]["id"] == sid and hits[0]["score"] > 0.99
    assert api.post("/v1/memory/withdraw", json={"ids": [sid]}, headers=KEY).json() == {"changed": 1}
    assert all(h["sample"]["id"] != sid for h in api.post("/v1/memory/search", json={"query": "car", "k": 5}).json())
    assert api.post("/v1/memory/restore", json={"ids": [sid]}, headers=KEY).json() == {"changed": 1}
    edited = api.patch(f"/v1/memory/{sid}", json={"decision": "DC", "caption": "car, ego lane, 10-20m"}, headers=KEY)
    assert edited.json()["decision"] == "DC"
    assert api.post("/v1/memory/search", json={"query": "car, ego lane, 10-20m", "k": 1}).json()[0]["sample"]["id"] == sid
    assert api.get("/v1/memory/stats").json()["samples"] == 2
    exported = api.get("/v1/memory-export", headers=KEY).text
    assert exported.count("\n") == 2 and json.loads(exported.splitlines()[0])["messages"][0]["role"] == "system"
    assert api.delete(f"/v1/memory/{sid}", headers=KEY).status_code == 204
    assert api.get(f"/v1/memory/{sid}").status_code == 404
    imported = api.post("/v1/memory-import", content=exported, headers=KEY).json()
    assert imported == {"read": 2, "added": 2}
    assert api.post("/v1/memory-import", content=exported, headers=KEY).json()["added"] == 0


@pytest.mark.parametrize("method, path, body, code", [
    ("post", "/v1/memory", {**SAMPLE, "decision": "FLY"}, 422),
    ("post", "/v1/memory", {**SAMPLE, "caption": ""}, 422),
    ("post", "/v1/memory/search", {"query": ""}, 422),
    ("post", "/v1/memory/search", {"query": "x", "k": 0}, 422),
    ("post", "/v1/memory/withdraw", {"ids": []}, 422),
    ("patch", "/v1/memory/999", {"reasoning": "x"}, 404),
    ("delete", "/v1/memory/999", None, 404),
    ("get", "/v1/memory/abc", None, 422),
    ("get", "/v1/memory?limit=100000", None, 422),
    ("get", "/v1/runs/nope", None, 404),
    ("get", "/v1/runs/../../etc", None, 404),
    ("get", "/v1/jobs/nope", None, 404),
    ("post", "/v1/runs", {"cases": [], "agent": "sumo"}, 422),
    ("post", "/v1/runs", {"cases": ["a.sumocfg"], "agent": "nobody"}, 422),
    ("post", "/v1/memory-import", "not json at all\n", 422),
])
def test_bad_inputs_are_clear_4xx(api, method, path, body, code):
    kwargs = {"headers": KEY}
    if isinstance(body, str):
        kwargs["content"] = body
    elif body is not None:
        kwargs["json"] = body
    r = getattr(api, method)(path, **kwargs)
    assert r.status_code == code, r.text
    assert "detail" in r.json()


def test_oversized_requests_are_refused(api):
    r = api.post("/v1/memory-import", content="x" * 300_000, headers=KEY)
    assert r.status_code == 413


def test_jobs_are_listed_with_their_state(api):
    bank = MemoryBank(api.settings.memory)
    [job_id] = enqueue([an_event_for_api()], api.settings, bank)
    page = api.get("/v1/jobs").json()
    assert page["total"] == 1 and page["items"][0]["status"] == "queued"
    job = api.get(f"/v1/jobs/{job_id}").json()
    assert job["event"]["type"] == "collision_vehicle" and len(job["history"]) == 10
    assert api.get("/v1/jobs", params={"status": "done"}).json()["items"] == []


@pytest.mark.slow
@pytest.mark.sumo
def test_a_run_starts_reports_progress_and_results(tmp_path, constructed_cases):
    api = make_api(tmp_path, roots=[constructed_cases["clean"].parent.parent])
    r = api.post("/v1/runs", json={"cases": [str(constructed_cases["clean"])], "agent": "analytic"}, headers=KEY)
    assert r.status_code == 201
    run_id = r.json()["id"]
    deadline = time.time() + 120
    while time.time() < deadline and api.get(f"/v1/runs/{run_id}").json()["status"] == "running":
        time.sleep(0.5)
    info = api.get(f"/v1/runs/{run_id}").json()
    assert info["status"] == "finished" and info["done"] == 1 and info["summary"]["ds_mean"] == 100.0
    results = api.get(f"/v1/runs/{run_id}/results").json()
    assert results["total"] == 1 and results["items"][0]["ds"] == 100.0
    frames = api.get(f"/v1/runs/{run_id}/frames", params={"case": str(constructed_cases["clean"]), "limit": 5}).json()
    assert frames["total"] > 5 and len(frames["items"]) == 5 and frames["items"][0]["backend"] == "rules"
    assert api.get("/v1/runs").json()["total"] == 1
    long = api.post("/v1/runs", json={"cases": [str(constructed_cases["signalized"])] * 1, "agent": "idle"},
                    headers=KEY).json()["id"]
    assert api.post(f"/v1/runs/{long}/stop", headers=KEY).json()["status"] in ("stopped", "finished")
