"""Hardening of the REST API (issue 12): argument injection, case roots and uploads, streamed body limits,
read keys, non-finite numbers, capped and escaped filters, JSONL line breaks, run state across restarts."""

import io
import json
import os
import re
import time
import zipfile
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from test_api import KEY, READ, SAMPLE, make_api

from leapad_service.api.app import create_app
from leapad_service.api.models import RunRequest
from leapad_service.config import Settings


def post_run(api, cases, **extra):
    return api.post("/v1/runs", json={"cases": cases, "agent": "sumo", **extra}, headers=KEY)


# --- 1. argument injection and case roots ------------------------------------------------------------------------
def test_cases_that_look_like_options_never_reach_the_command_line(tmp_path):
    api = make_api(tmp_path)
    target = tmp_path / "elsewhere" / "x.db"
    r = post_run(api, ["--reflect", "--memory", f"sqlite:///{target}", "--ego-id", "nobody", "case.sumocfg"])
    assert r.status_code == 422
    r = post_run(api, ["--net", "/etc/passwd", "x.rou.xml"])
    assert r.status_code == 422
    time.sleep(0.5)
    assert not target.exists() and not target.parent.exists()
    assert api.get("/v1/runs").json()["total"] == 0


def test_a_run_command_ends_the_options_before_the_cases(tmp_path):
    runs = make_api(tmp_path).app.state.leapad.runs
    case = tmp_path / "--reflect.sumocfg"
    cmd = runs.command("abc", RunRequest(cases=["x"], agent="sumo"), [case])
    assert cmd[cmd.index("--") + 1:] == [str(case)] and cmd.index("--") == len(cmd) - 2


def test_cases_outside_the_roots_are_refused_without_saying_whether_they_exist(tmp_path):
    api = make_api(tmp_path)
    (tmp_path / "real.sumocfg").write_text("<configuration/>")
    messages = set()
    for ref in ["/etc/passwd", "/etc/no-such-file.sumocfg", "../../../etc/passwd", "../nothing/x.sumocfg"]:
        r = post_run(api, [ref])
        assert r.status_code == 422
        messages.add(r.json()["detail"].replace(repr(ref), "REF"))
    assert len(messages) == 1
    assert post_run(api, ["real.sumocfg", "--", "-x"]).status_code == 422  # every case must resolve


def _zip(files: dict[str, bytes], links: dict[str, str] | None = None) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, data in files.items():
            zf.writestr(name, data)
        for name, target in (links or {}).items():
            info = zipfile.ZipInfo(name)
            info.external_attr = 0o120777 << 16
            zf.writestr(info, target)
    return buf.getvalue()


def _bundle(case: Path) -> dict[str, bytes]:
    return {f"city/{p.name}": p.read_bytes() for p in case.parent.iterdir() if p.is_file()}


@pytest.mark.sumo
def test_an_uploaded_bundle_is_validated_and_can_be_run(tmp_path, constructed_cases):
    api = make_api(tmp_path, case_roots=None)  # the default roots: the bundled scenarios and the uploads
    files = _bundle(constructed_cases["clean"])
    r = api.post("/v1/cases", params={"name": "mycity"}, content=_zip(files), headers=KEY)
    assert r.status_code == 201, r.text
    [case] = r.json()["cases"]
    assert Path(case).is_file() and Path(case).is_relative_to(tmp_path / "uploads")
    assert api.post("/v1/cases", params={"name": "mycity"}, content=_zip(files), headers=KEY).status_code == 409
    run = post_run(api, [case])
    assert run.status_code == 201
    api.post(f"/v1/runs/{run.json()['id']}/stop", headers=KEY)


@pytest.mark.sumo
def test_unsafe_or_invalid_bundles_are_refused(tmp_path, constructed_cases):
    api = make_api(tmp_path, max_unpacked_bytes=1_000_000,
                   max_upload_bytes=300_000)
    files = _bundle(constructed_cases["clean"])

    def upload(name, data):
        return api.post("/v1/cases", params={"name": name}, content=data, headers=KEY)

    assert upload("slip", _zip({**files, "../../evil.txt": b"x"})).status_code == 422
    assert not (tmp_path / "evil.txt").exists() and not (tmp_path.parent / "evil.txt").exists()
    assert "links" in upload("link", _zip(files, links={"city/net.xml": "/etc/passwd"})).json()["detail"]
    bomb = upload("bomb", _zip({**files, "city/zeros.xml": b"\0" * 5_000_000}))
    assert bomb.status_code == 422 and "more than" in bomb.json()["detail"]
    cfg = next(n for n in files if n.endswith(".sumocfg"))
    outside = files[cfg].replace(b'value="', b'value="../../../etc/', 1)
    r = upload("outside", _zip({**files, cfg: outside}))
    assert r.status_code == 422 and "/etc" not in r.json()["detail"].replace("../../../etc/", "")
    broken = upload("broken", _zip({**files, cfg: b"<configuration><input>"}))
    assert broken.status_code == 422 and "not valid XML" in broken.json()["detail"]
    assert str(tmp_path) not in broken.json()["detail"]
    assert upload("nothing", _zip({"readme.txt": b"hi"})).status_code == 422
    assert upload("notzip", b"PK\x03\x04 garbage").status_code == 422
    big = api.post("/v1/cases", params={"name": "big"}, content=iter([b"x" * 100_000] * 4), headers=KEY)
    assert big.status_code == 413
    assert sorted(p.name for p in (tmp_path / "uploads").iterdir() if not p.name.startswith(".")) == []


# --- 2. body limits --------------------------------------------------------------------------------------------
def test_chunked_bodies_are_limited_while_streaming(tmp_path):
    api = make_api(tmp_path)
    chunks = iter([b'{"query": "' + b"x" * 100_000] + [b"x" * 100_000] * 3 + [b'"}'])
    r = api.post("/v1/memory/search", content=chunks, headers={**READ, "content-type": "application/json"})
    assert r.status_code == 413


def test_a_422_does_not_echo_a_huge_input(tmp_path):
    api = make_api(tmp_path)
    r = api.post("/v1/memory/search", json={"query": "x" * 150_000}, headers=READ)
    assert r.status_code == 422 and len(r.content) < 2_000


# --- 5. reads need a key ----------------------------------------------------------------------------------------
def test_reads_need_a_read_key_or_the_api_key_unless_public(tmp_path):
    api = make_api(tmp_path)
    bare = TestClient(api.app)
    for path in ("/v1/memory", "/v1/memory/stats", "/v1/runs", "/v1/jobs", "/metrics", "/v1/memory/1"):
        assert bare.get(path).status_code == 401, path
        assert bare.get(path, headers={"X-API-Key": "wrong"}).status_code == 401, path
    assert bare.post("/v1/memory/search", json={"query": "car"}).status_code == 401
    assert bare.get("/v1/memory", headers=READ).status_code == 200
    assert bare.get("/v1/memory", headers=KEY).status_code == 200
    assert bare.post("/v1/memory", json=SAMPLE, headers=READ).status_code == 401  # the read key cannot write
    assert bare.get("/health").status_code == 200 and bare.get("/ready").status_code == 200
    public = TestClient(create_app(Settings(memory={"url": f"sqlite:///{tmp_path / 'p.db'}"},
                                            api={"public_read": True, "runs_dir": str(tmp_path / "pr"),
                                                 "uploads_dir": str(tmp_path / "pu")})))
    assert public.get("/v1/memory").status_code == 200


# --- 9. bad values ---------------------------------------------------------------------------------------------
def test_non_finite_numbers_and_non_object_metadata_are_refused(tmp_path):
    api = make_api(tmp_path)
    for bad in ("NaN", "Infinity", "-Infinity"):
        body = json.dumps(SAMPLE)[:-1] + f', "sim_time": {bad}}}'
        r = api.post("/v1/memory", content=body, headers={**KEY, "content-type": "application/json"})
        assert r.status_code == 422, r.text
    record = {"messages": [{"role": "user", "content": "s"}, {"role": "assistant",
                                                              "content": "## Reasoning\nr\n## Decision\nSTOP"}]}
    for meta in ("a string", [1, 2], 5):
        r = api.post("/v1/memory-import", content=json.dumps({**record, "metadata": meta}) + "\n", headers=KEY)
        assert r.status_code == 422 and "metadata" in r.json()["detail"]
    r = api.post("/v1/memory-import", content='{"messages": [], "metadata": {"x": NaN}}\n', headers=KEY)
    assert r.status_code == 422
    assert api.get("/v1/memory").json()["total"] == 0


def test_long_text_filters_are_refused_and_like_wildcards_are_literal(tmp_path):
    api = make_api(tmp_path)
    for text in ("100% sure", "1000 sure", "a_b", "axb"):
        api.post("/v1/memory", json={**SAMPLE, "reasoning": text}, headers=KEY)
    assert api.get("/v1/memory", params={"text": "x" * 60_000}).status_code in (414, 422)
    assert api.get("/v1/memory", params={"text": "y" * 2_000}).status_code == 422
    assert api.get("/v1/memory", params={"text": "100%"}).json()["total"] == 1
    assert api.get("/v1/memory", params={"text": "a_b"}).json()["total"] == 1
    assert api.get("/v1/memory", params={"min_ds": "nan"}).status_code == 422


def test_export_with_unicode_line_breaks_imports_again(tmp_path):
    api = make_api(tmp_path)
    api.post("/v1/memory", json={**SAMPLE, "reasoning": "one\u2028two\u0085three\rfour"}, headers=KEY)
    exported = api.get("/v1/memory-export", headers=KEY).text
    assert exported.count("\n") == 1 and "NaN" not in exported
    other = make_api(tmp_path / "other")
    assert other.post("/v1/memory-import", content=exported, headers=KEY).json() == {"read": 1, "added": 1}
    assert other.get("/v1/memory").json()["items"][0]["reasoning"] == "one\u2028two\u0085three\rfour"


# --- 11. run state after a restart -------------------------------------------------------------------------------
@pytest.mark.slow
def test_run_state_survives_an_api_restart_and_the_log_is_closed(tmp_path):
    cases = tmp_path / "cases"
    cases.mkdir()
    (cases / "broken.sumocfg").write_text("<configuration><input>")  # fails fast: the run ends by itself
    api = make_api(tmp_path, roots=[cases])
    run_id = post_run(api, ["broken.sumocfg"]).json()["id"]
    log = (tmp_path / "runs" / run_id / "run.log").resolve()
    open_logs = [p for p in Path("/proc/self/fd").iterdir() if os.path.realpath(p) == str(log)]
    assert open_logs == []
    restarted = make_api(tmp_path, roots=[cases])  # a new app: nothing in memory about the run
    deadline = time.time() + 120
    while restarted.get(f"/v1/runs/{run_id}").json()["status"] == "running" and time.time() < deadline:
        time.sleep(0.5)
    info = restarted.get(f"/v1/runs/{run_id}").json()
    assert info["status"] in ("finished", "failed") and info["total"] == 1
    assert restarted.get("/v1/runs").json()["total"] == 1
    assert re.fullmatch(r"[0-9a-f]{12}", run_id)


def test_serve_api_prints_where_the_api_docs_and_dashboard_are(tmp_path):
    import socket
    import subprocess
    import sys

    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    sock.close()
    env = {**os.environ, "LEAPAD_MEMORY__URL": f"sqlite:///{tmp_path / 'b.db'}", "LEAPAD_API__RUNS_DIR": str(tmp_path / "r"),
           "LEAPAD_API__UPLOADS_DIR": str(tmp_path / "u"), "LEAPAD_REFLECTION__QUEUE_PATH": str(tmp_path / "q.db")}
    proc = subprocess.Popen([sys.executable, "-m", "leapad_service.cli", "serve", "api", "--port", str(port)],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, env=env)
    try:
        line = proc.stdout.readline()
    finally:
        proc.terminate()
        proc.wait(timeout=30)
    base = f"http://127.0.0.1:{port}"
    assert base in line and f"{base}/docs" in line and f"{base}/admin" in line
