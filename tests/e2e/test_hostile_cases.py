"""The hostile-case corpus (issue: hardening, second round): every probe is a bundle or request built here, and
each answers 4xx (or runs with nothing written outside its run), reads nothing outside, and never a 5xx."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import hostile
import pytest
from test_api import KEY, make_api

from leapad_service.config import Settings
from leapad_service.sim.case import load_case
from leapad_service.sim.launch import sumo_args, sumo_binary


def upload(api, name, files):
    return api.post("/v1/cases", params={"name": name}, content=hostile.zipped(files), headers=KEY)


@pytest.fixture
def outside(tmp_path):
    """A folder outside the bundle and the case roots, which must stay empty."""
    path = tmp_path / "outside"
    path.mkdir()
    return path


# --- 1. outputs ----------------------------------------------------------------------------------------------------
def test_outputs_in_the_config_are_dropped_from_the_command_line(tmp_path, outside):
    api = make_api(tmp_path / "api")
    r = upload(api, "outs", hostile.config_outputs(str(outside)))
    assert r.status_code == 201, r.text
    spec = load_case(r.json()["cases"][0])
    args = sumo_args(spec, Settings(), 1)
    assert "-c" not in args and "--end=3" in args
    assert not any(str(outside) in a or "summary" in a or "log.txt" in a or "saved" in a for a in args), args


@pytest.mark.parametrize("probe", [hostile.additional_output, hostile.device_output])
def test_outputs_in_additional_and_route_files_are_refused(tmp_path, outside, probe):
    api = make_api(tmp_path / "api")
    r = upload(api, "outs", probe(str(outside)))
    assert r.status_code == 422 and "may not name outputs" in r.json()["detail"], r.text
    assert str(outside) in r.json()["detail"] or "<a path outside" in r.json()["detail"]


@pytest.mark.sumo
def test_a_case_whose_config_names_outputs_writes_nothing_outside_its_run(tmp_path, outside, constructed_cases):
    clean = constructed_cases["clean"]
    case_dir = tmp_path / "case"
    shutil.copytree(clean.parent, case_dir)
    cfg = case_dir / clean.name
    extra = hostile.config_outputs(str(outside))["city/case.sumocfg"].decode().split("</input>", 1)[1]
    cfg.write_text(cfg.read_text().replace("</configuration>", extra))
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    # our own output, the SSM device's, goes into the run too (start_case makes its folder; sumo_args does not)
    (run_dir / "ssm").mkdir()
    args = sumo_args(load_case(cfg), Settings(ssm={"dir": str(run_dir / "ssm")}), 1)
    done = subprocess.run([sumo_binary(), *args], cwd=run_dir, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert list(outside.iterdir()) == [] and not (tmp_path.parent / "summary.xml").exists()
    assert sorted(p.name for p in case_dir.iterdir()) == sorted(p.name for p in clean.parent.iterdir())


# --- 2. files outside the bundle --------------------------------------------------------------------------------------
@pytest.mark.parametrize("probe", [hostile.include_outside, hostile.additional_outside])
def test_files_outside_are_refused_before_they_are_read_and_existence_is_not_told(tmp_path, outside, probe):
    api = make_api(tmp_path / "api")
    (outside / "real.xml").write_text("<not valid")  # parsing it would say "not valid XML"
    messages = set()
    for n, target in enumerate([str(outside / "real.xml"), str(outside / "missing.xml"), "../../../../etc/passwd",
                                "../../elsewhere/real.xml"]):
        r = upload(api, f"out{n}", probe(target))
        assert r.status_code == 422, r.text
        detail = r.json()["detail"]
        assert "outside the case's folder" in detail and "not valid XML" not in detail and "not found" not in detail
        messages.add(detail.replace(target, "T").replace("<a path outside the bundle>", "T").replace(f"out{n}/", ""))
    assert len(messages) == 1, messages


def test_a_file_name_sumo_would_expand_is_refused(tmp_path):
    r = upload(make_api(tmp_path), "dollar", hostile.expanded_name())
    assert r.status_code == 422 and "outside the case's folder" in r.json()["detail"]


# --- 3. bombs ----------------------------------------------------------------------------------------------------------
def _peak_rss_mib() -> float:
    return int(re.search(r"VmHWM:\s+(\d+)", Path("/proc/self/status").read_text()).group(1)) / 1024


def _reset_peak_rss() -> None:
    Path("/proc/self/clear_refs").write_text("5")  # the kernel's high-water mark starts again from here


@pytest.mark.parametrize("probe, expected", [
    (hostile.gzip_bomb_config, "than"),  # past the config's byte cap or its element cap, whichever comes first
    pytest.param(lambda: hostile.gzip_bomb_routes(600), "unpacks to more than", marks=pytest.mark.slow),
    (hostile.huge_element, "larger than"),
    (hostile.huge_attribute, "token"),
    (hostile.include_fanout, "includes"),
])
def test_bombs_are_refused_within_50_mib(tmp_path, probe, expected):
    api = make_api(tmp_path, max_body_bytes=50_000_000)
    data = hostile.zipped(probe())
    assert len(data) < 50_000_000  # admitted by the default upload cap
    _reset_peak_rss()
    before = _peak_rss_mib()
    r = api.post("/v1/cases", params={"name": "bomb"}, content=data, headers=KEY)
    grew = _peak_rss_mib() - before
    assert r.status_code == 422 and expected in r.json()["detail"], r.text
    assert grew < 50, f"the API's memory grew {grew:.0f} MiB"


# --- 4. DTDs and entities ----------------------------------------------------------------------------------------------
@pytest.mark.parametrize("probe", [hostile.external_dtd, hostile.entity_bomb])
def test_dtds_and_entities_are_refused(tmp_path, probe):
    r = upload(make_api(tmp_path), "dtd", probe())
    assert r.status_code == 422 and "DTD" in r.json()["detail"], r.text


def test_the_valid_case_of_the_corpus_is_accepted(tmp_path):
    api = make_api(tmp_path)
    r = upload(api, "fine", hostile.valid())
    assert r.status_code == 201, r.text
    assert [Path(c).name for c in r.json()["cases"]] == ["case.sumocfg"]


# --- case paths as the CLI takes them --------------------------------------------------------------------------------
def test_a_run_takes_the_case_paths_the_cli_takes_and_works_in_its_own_folder(tmp_path, monkeypatch):
    repo = Path(__file__).resolve().parents[2]
    hazard = next(iter(sorted((repo / "sumo_scenarios" / "hazards").rglob("*.sumocfg"))))
    monkeypatch.chdir(repo)
    api = make_api(tmp_path, case_roots=None)  # the bundled scenarios and the uploads
    rel = hazard.relative_to(repo).as_posix()
    for ref in (rel, str(hazard), hazard.relative_to(repo / "sumo_scenarios").as_posix()):
        r = api.post("/v1/runs", json={"cases": [ref], "agent": "sumo"}, headers=KEY)
        assert r.status_code == 201, r.text
        run_id = r.json()["id"]
        pid = api.app.state.leapad.runs._procs[run_id].pid
        try:
            cwd = os.readlink(f"/proc/{pid}/cwd")
            environ = Path(f"/proc/{pid}/environ").read_bytes().split(b"\0")
        except FileNotFoundError:  # it ended already: its run log shows where it ran
            cwd, environ = None, []
        api.post(f"/v1/runs/{run_id}/stop", headers=KEY)
        assert cwd in (None, str(tmp_path / "runs" / run_id))
        urls = [e for e in environ if e.startswith(b"LEAPAD_MEMORY__URL=")]
        assert all(u == f"LEAPAD_MEMORY__URL=sqlite:///{tmp_path / 'bank.db'}".encode() for u in urls)
    r = api.post("/v1/runs", json={"cases": ["tests/e2e/test_api.py"], "agent": "sumo"}, headers=KEY)
    assert r.status_code == 422 and "sumo_scenarios" in r.json()["detail"]
    assert str(tmp_path / "uploads") in r.json()["detail"]  # the allowed roots are named


def test_a_case_root_config_naming_a_file_outside_the_roots_is_refused(tmp_path):
    root = tmp_path / "root"
    root.mkdir()
    (root / "case.sumocfg").write_bytes(hostile.sumocfg(net="../../../etc/passwd"))
    r = make_api(tmp_path, roots=[root]).post("/v1/runs", json={"cases": ["case.sumocfg"], "agent": "sumo"},
                                              headers=KEY)
    assert r.status_code == 422 and "outside the case's folder" in r.json()["detail"], r.text


@pytest.mark.slow
def test_serving_the_api_believes_no_forwarded_header_by_default(tmp_path):
    """Point 5 through the real server: uvicorn on its own trusts X-Forwarded-For from 127.0.0.1."""
    import socket

    import httpx

    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    sock.close()
    env = {**os.environ, "LEAPAD_MEMORY__URL": f"sqlite:///{tmp_path / 'b.db'}", "LEAPAD_API__RUNS_DIR": str(tmp_path / "r"),
           "LEAPAD_API__UPLOADS_DIR": str(tmp_path / "u"), "LEAPAD_REFLECTION__QUEUE_PATH": str(tmp_path / "q.db"),
           "LEAPAD_API__API_KEY": "right-key", "LEAPAD_API__LOGIN_FREE_ATTEMPTS": "3"}
    proc = subprocess.Popen([sys.executable, "-m", "leapad_service.cli", "serve", "api", "--port", str(port)],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, env=env)
    try:
        proc.stdout.readline()
        base = f"http://127.0.0.1:{port}"
        codes = []
        for n in range(8):
            with httpx.Client(base_url=base, timeout=30) as http:
                for _ in range(100):
                    try:
                        form = http.get("/admin/login").text
                        break
                    except httpx.TransportError:
                        import time

                        time.sleep(0.1)
                token = re.search(r'name="csrf" value="([^"]+)"', form).group(1)
                codes.append(http.post("/admin/login", data={"api_key": "wrong", "csrf": token},
                                       headers={"X-Forwarded-For": f"10.0.0.{n}"}).status_code)
    finally:
        proc.terminate()
        proc.wait(timeout=30)
    assert codes[:3] == [401] * 3 and 429 in codes[3:], codes
