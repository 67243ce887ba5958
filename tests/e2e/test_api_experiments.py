"""Experiments started through the REST API as runs (POST /v1/experiments): a typed request whose fields reach
only options the server chose, the server's own model and bank, and the runs' status and stop machinery."""

import time

import pytest
from fastapi.testclient import TestClient
from repo_paths import ROOT
from synthetic import synthetic_bank
from test_api import KEY, READ

from leapad_service.api.app import create_app
from leapad_service.api.experiment_runs import experiment_command
from leapad_service.api.models import ExperimentRequest
from leapad_service.config import Settings

HAZARDS = ROOT / "sumo_scenarios" / "hazards"
CUT_IN = str(HAZARDS / "cut_in" / "cut_in.sumocfg")


def make_api(tmp_path, model=None, roots=(HAZARDS,)):
    settings = Settings(memory={"url": f"sqlite:///{tmp_path / 'bank.db'}"},
                        reflection={"queue_path": str(tmp_path / "q.db")}, heuristic={"model": model},
                        api={"api_key": "secret-key", "read_key": "read-key", "runs_dir": str(tmp_path / "runs"),
                             "case_roots": [str(r) for r in roots], "uploads_dir": str(tmp_path / "uploads")})
    return TestClient(create_app(settings), headers=READ)


def wait_while_running(api, run_id, seconds=120):
    deadline = time.time() + seconds
    while time.time() < deadline and api.get(f"/v1/runs/{run_id}").json()["status"] == "running":
        time.sleep(0.5)
    return api.get(f"/v1/runs/{run_id}").json()


@pytest.mark.parametrize("body", [
    {"cases": [CUT_IN], "model": "/tmp/elsewhere"},                # the model is the server's
    {"cases": [CUT_IN], "memory": "sqlite:////tmp/x.db"},          # and so is the bank
    {"cases": [CUT_IN], "experiment": "shots"},
    {"cases": [CUT_IN], "agent": "sumo"},
    {"cases": [CUT_IN], "seeds": 0},
    {"cases": [CUT_IN], "workers": 65},
    {"cases": [CUT_IN], "thresholds": [0.5]},                      # thresholds are the gate's
    {"cases": [CUT_IN], "experiment": "gate", "thresholds": [1.5]},
    {"cases": [CUT_IN], "experiment": "gate", "thresholds": []},
    {"cases": []},
    {"cases": ["--model", "/etc/passwd", CUT_IN]},                 # every case must resolve inside the roots
    {"cases": ["/etc/passwd"]},
    {"cases": ["../../etc"]},
])
def test_an_experiment_request_that_cannot_run_is_refused_and_starts_nothing(tmp_path, body):
    api = make_api(tmp_path, model=str(tmp_path / "model"))
    r = api.post("/v1/experiments", json=body, headers=KEY)
    assert r.status_code == 422, r.text
    assert "detail" in r.json()
    assert api.get("/v1/runs").json()["total"] == 0


def test_an_experiment_needs_the_key_and_the_servers_model(tmp_path):
    api = make_api(tmp_path)
    assert api.post("/v1/experiments", json={"cases": [CUT_IN]}).status_code == 401
    r = api.post("/v1/experiments", json={"cases": [CUT_IN]}, headers=KEY)
    assert r.status_code == 422 and "LEAPAD_HEURISTIC__MODEL" in r.json()["detail"]
    assert api.get("/v1/runs").json()["total"] == 0


def test_the_command_line_takes_only_what_the_server_chose(tmp_path):
    case = tmp_path / "--thresholds.sumocfg"
    req = ExperimentRequest(experiment="gate", cases=["x"], agent="heuristic-lm", seeds=2, workers=3,
                            thresholds=[0.0, 0.55, 1.0])
    cmd = experiment_command(tmp_path / "run", req, "/srv/model", "sqlite:////srv/bank.db", [case])
    assert cmd[cmd.index("--") + 1:] == [str(case)] and cmd.index("--") == len(cmd) - 2
    options = dict(zip(cmd[5:-2:2], cmd[6:-2:2]))
    assert cmd[3:5] == ["experiment", "gate"]
    assert options == {"--out": str(tmp_path / "run"), "--workers": "3", "--seeds": "2", "--agent": "heuristic-lm",
                       "--model": "/srv/model", "--memory": "sqlite:////srv/bank.db", "--thresholds": "0,0.55,1"}
    loop = experiment_command(tmp_path / "run", ExperimentRequest(cases=["x"]), "/srv/model", "sqlite:///b", [case])
    assert loop[4] == "loop" and "--thresholds" not in loop


@pytest.mark.slow
def test_an_experiment_run_reports_its_end_and_its_damaged_files(tmp_path):
    api = make_api(tmp_path, model=str(tmp_path / "not-a-checkpoint"))
    r = api.post("/v1/experiments", json={"cases": [CUT_IN], "seeds": 2}, headers=KEY)
    assert r.status_code == 201, r.text
    run = r.json()
    assert (run["kind"], run["agent"], run["status"], run["total"]) == ("loop", "heuristic", "running", 6)
    info = wait_while_running(api, run["id"])
    # the model cannot be built: the experiment says so in one line and ends with exit code 2, nothing driven
    assert info["status"] == "failed" and info["done"] == 0
    log = (tmp_path / "runs" / run["id"] / "run.log").read_text()
    assert "error:" in log and "is not a heuristic checkpoint" in log
    assert api.get("/v1/runs").json()["items"][0]["kind"] == "loop"
    damaged = tmp_path / "runs" / run["id"] / "alone" / "seed1" / "results.json"
    damaged.parent.mkdir(parents=True, exist_ok=True)
    damaged.write_text("{not json")
    shown = api.get(f"/v1/runs/{run['id']}").json()["damaged"]
    assert shown.startswith("alone/seed1/results.json is damaged") and str(tmp_path) not in shown
    assert api.post(f"/v1/runs/{run['id']}/stop", headers=KEY).json()["status"] == "failed"


def test_a_running_experiment_is_stopped_with_its_process_group(tmp_path):
    api = make_api(tmp_path, model=str(tmp_path / "not-a-checkpoint"))
    run = api.post("/v1/experiments", json={"cases": [str(HAZARDS)], "experiment": "gate"}, headers=KEY).json()
    cases = len(list(HAZARDS.rglob("*.sumocfg")))
    assert run["kind"] == "gate" and run["total"] == cases * 3 * 7  # System I alone, six thresholds; 3 seeds
    assert api.post(f"/v1/runs/{run['id']}/stop", headers=KEY).json()["status"] in ("stopped", "failed")


@pytest.mark.slow
@pytest.mark.sumo
def test_a_gate_experiment_runs_to_its_summary(tmp_path, constructed_cases):
    from leapad_service.learning.train import TrainConfig, train

    bank = synthetic_bank(tmp_path / "bank.db")
    train(bank, tmp_path / "model", TrainConfig(seed=0, epochs=1, batch_size=32))
    bank.close()
    clean = constructed_cases["clean"]
    api = make_api(tmp_path, model=str(tmp_path / "model"), roots=(clean.parent.parent,))
    r = api.post("/v1/experiments", json={"cases": [str(clean)], "experiment": "gate", "seeds": 1,
                                          "thresholds": [0.5]}, headers=KEY)
    assert r.status_code == 201, r.text
    info = wait_while_running(api, r.json()["id"], seconds=300)
    assert info["status"] == "finished", (tmp_path / "runs" / info["id"] / "run.log").read_text()[-2000:]
    assert info["done"] == info["total"] == 2
    assert [row["threshold"] for row in info["summary"]["rows"]] == ["no gate", "0.5"]
