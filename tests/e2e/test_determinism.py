"""The determinism contract end to end: the repository copied to two different directories runs
accumulate -> train -> eval, once with one worker and once with two (cases given in the opposite order, so the
bank's rows land in another order); the model bytes and the case records must be identical."""

import importlib.util
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from repo_paths import ROOT
from sqlalchemy import create_engine, text

pytestmark = [pytest.mark.sumo, pytest.mark.slow]

REPO = ROOT
DRIVE = ["sumo_scenarios/towns/random_urban/short/14.sumocfg", "sumo_scenarios/towns/random_urban/short/08.sumocfg",
         "sumo_scenarios/towns/arterial_stop/short/03.sumocfg"]
TEST = ["sumo_scenarios/towns/grid_signals/short/06.sumocfg", "sumo_scenarios/towns/grid_signals/short/07.sumocfg"]
# times and paths
WALL = {"wall_time_s", "decision_latency_ms_mean", "decision_latency_ms_p50", "decision_latency_ms_p99", "case"}


def copy_repo(dst: Path) -> Path:
    skip = shutil.ignore_patterns(".git", ".venv", "runs", "__pycache__", "*.egg-info", ".pytest_cache", "realworld")
    for name in ("leapad_service", "migrations", "sumo_scenarios"):
        shutil.copytree(REPO / name, dst / name, ignore=skip)
    return dst


def cli(repo: Path, *args: str) -> str:
    # -m with the copy as working directory: the copy's package is imported, not the installed one
    out = subprocess.run([sys.executable, "-m", "leapad_service.cli", *args], cwd=repo, capture_output=True,
                         text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-3000:]
    return out.stdout


def records(results: Path) -> list[dict]:
    doc = json.loads(results.read_text())
    return [{k: v for k, v in c.items() if k not in WALL} for c in doc["cases"]]


def pipeline(repo: Path, workers: int, drive: list[str]) -> dict:
    bank = f"sqlite:///{repo / 'runs' / 'bank.db'}"
    w = str(workers)
    cli(repo, "accumulate", *drive, "--memory", bank, "--out", "runs/acc", "--workers", w)
    cli(repo, "train", "--memory", bank, "--out", "runs/model", "--epochs", "2", "--seed", "3")
    # the gated eval stores System II's answers in the bank after it; a later eval must see the bank it saw
    (repo / "runs" / "before-eval").mkdir()
    shutil.copy(repo / "runs" / "bank.db", repo / "runs" / "before-eval" / "bank.db")
    cli(repo, "eval", *TEST, "--agent", "heuristic", "--model", "runs/model", "--memory", bank, "--out", "runs/eval",
        "--workers", w)
    with create_engine(bank).connect() as c:
        rows = sorted(c.execute(text("SELECT dedup_key, case_id, case_hash, sim_time, decision, caption "
                                     "FROM memory_samples")).all())
    header = json.loads((repo / "runs" / "eval" / "results.json").read_text())["run"]
    return {"model": (repo / "runs" / "model" / "model.pt").read_bytes(), "bank": rows,
            "acc": records(repo / "runs" / "acc" / "results.json"), "eval": records(repo / "runs" / "eval" / "results.json"),
            "workers": header["settings"]["workers"]}


def test_two_directories_and_worker_counts_give_the_same_model_and_records(tmp_path):
    one = copy_repo(tmp_path / "one" / "repo")
    two = copy_repo(tmp_path / "two" / "deeper" / "clone")
    where = subprocess.run([sys.executable, "-c", "import leapad_service; print(leapad_service.__file__)"], cwd=two,
                           capture_output=True, text=True).stdout
    assert where.startswith(str(two))
    a = pipeline(one, 1, DRIVE)
    b = pipeline(two, 2, DRIVE[::-1])
    assert (a["workers"], b["workers"]) == (1, 2)  # results.json records what ran
    assert len(a["bank"]) > 50 and a["bank"] == b["bank"]
    assert a["acc"] == b["acc"]
    assert a["model"] == b["model"]
    assert a["eval"] == b["eval"]
    assert {r["case_id"] for r in a["eval"]} == {"towns/grid_signals/short/06", "towns/grid_signals/short/07"}
    if importlib.util.find_spec("ray") is not None:  # the Ray executor gives the local records too
        bank = f"sqlite:///{two / 'runs' / 'before-eval' / 'bank.db'}"
        cli(two, "eval", *TEST, "--agent", "heuristic", "--model", "runs/model", "--memory", bank, "--out",
            "runs/eval-ray", "--workers", "2", "--executor", "ray", "--no-learn")
        assert records(two / "runs" / "eval-ray" / "results.json") == a["eval"]
