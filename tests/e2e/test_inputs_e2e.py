"""Users' own inputs driven for real: gzipped and included files, a flow member as the ego, late departures,
an ego added on a route with gaps, another step length, and the two public real-network scenarios."""

import gzip
import json
import logging
import shutil
import subprocess
import sys
from pathlib import Path

import constructed
import pytest
from repo_paths import ROOT

from leapad_service.agents.registry import make_agent
from leapad_service.config import Settings
from leapad_service.evaluation.runner import EpisodeTask, run_task
from leapad_service.schemas import CaseStatus, EndReason, FailureKind
from leapad_service.sim.case import load_case_for
from leapad_service.sim.episode import run_episode
from leapad_service.sim.launch import sumo_binary

pytestmark = pytest.mark.sumo

REALWORLD = ROOT / "sumo_scenarios" / "realworld"


def _gzip(path: Path) -> Path:
    out = path.with_name(path.name + ".gz")
    out.write_bytes(gzip.compress(path.read_bytes()))
    path.unlink()
    return out


def _drive(cfg: Path, agent: str = "always-ac", **settings):
    s = Settings(**settings)
    return run_episode(load_case_for(cfg, s), make_agent(agent, s), s, seed=1)


def test_flow_member_ego_in_gzipped_included_files_at_another_step_length(tmp_path, caplog):
    case = tmp_path / "flow"
    constructed.netconvert(case, "priority", main_priority=3)
    _gzip(case / "net.net.xml")
    (case / "demand").mkdir()
    (case / "demand" / "flow.rou.xml").write_text(
        '<routes><flow id="f_0" begin="0" period="20" number="4" departSpeed="0"><route edges="AB BC"/></flow>'
        "</routes>")
    _gzip(case / "demand" / "flow.rou.xml")
    (case / "all.rou.xml").write_text('<routes><include href="demand/flow.rou.xml.gz"/></routes>')
    cfg = case / "case.sumocfg"
    cfg.write_text('<configuration><input><net-file value="net.net.xml.gz"/><route-files value=" all.rou.xml "/>'
                   '</input><time><step-length value="1"/></time></configuration>')
    with caplog.at_level(logging.INFO, logger="leapad_service"):
        out = _drive(cfg, ego_id="f_0.2")
    assert out.result.status is CaseStatus.SCORED and out.result.end_reason is EndReason.COMPLETED
    times = [f.time for f in out.frames]
    assert 40.0 <= times[0] < 41.0  # the episode starts when f_0.2 departs (begin + 2 periods)
    assert {round(b - a, 6) for a, b in zip(times, times[1:])} == {0.5}  # 2 Hz on 0.1 s steps, not 1 s
    assert "asks for 1 s steps; the loop runs SUMO at 0.1 s" in caplog.text


def test_ego_departing_after_the_grace_period_is_waited_for(tmp_path):
    case = tmp_path / "late"
    constructed.netconvert(case, "priority", main_priority=3)
    cfg = constructed.write_case(case, depart=700.0)
    out = _drive(cfg, "sumo", scoring={"insertion_timeout_s": 60})
    assert out.result.status is CaseStatus.SCORED and out.result.ds == 100.0
    assert out.frames[0].time >= 700.0


def _grid(tmp_path: Path) -> Path:
    net = tmp_path / "grid.net.xml"
    subprocess.run([str(Path(sumo_binary()).with_name("netgenerate")), "--grid", "--grid.number", "3",
                    "--grid.length", "100", "-o", str(net)], check=True, capture_output=True)
    cfg = tmp_path / "grid.sumocfg"
    cfg.write_text('<configuration><input><net-file value="grid.net.xml"/></input>'
                   '<time><begin value="50300"/></time></configuration>')
    return cfg


def test_ego_added_on_a_route_with_gaps_far_from_time_zero(tmp_path):
    cfg = _grid(tmp_path)
    out = _drive(cfg, "always-ac", ego_route=["A0A1", "B2B1"], ego_depart=50310)
    # A0A1 -> A1A2 -> A2B2 -> B2B1: the gaps were routed, so the route is four edges (~350 m), not two
    assert out.result.status is CaseStatus.SCORED and out.result.rc == 100.0
    assert out.result.route_length_m > 300
    assert out.frames[0].time >= 50310.0


def test_a_bad_ego_route_fails_the_case_with_a_message(tmp_path):
    cfg = _grid(tmp_path)
    settings = Settings(ego_route=["A0A1", "nope"])
    out = run_task(EpisodeTask(case=str(cfg), agent="idle", seed=1, settings=settings.model_dump()))
    assert out.result.status is CaseStatus.FAILED
    assert out.result.error == "--ego-route A0A1 nope: Unknown to edge 'nope'."
    assert out.result.failure_kind is FailureKind.CASE_ERROR


def _copy(name: str, tmp_path: Path) -> Path:
    # A copy: the scenarios' own configs write logs and edge data next to themselves.
    return Path(shutil.copytree(REALWORLD / name, tmp_path / name))


def _eval(tmp_path: Path, *args: str) -> dict:
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "leapad_service.cli", "eval", *args, "--agent", "analytic",
                           "--out", str(out)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads((out / "results.json").read_text())["cases"][0]


@pytest.mark.slow
def test_real_network_with_gz_files_and_spaced_lists_ego_added_on_a_route(tmp_path):
    folder = _copy("TAVF-Hamburg", tmp_path)
    # two edges 90 m apart with a gap between them that SUMO's router fills
    case = _eval(tmp_path, str(folder / "run_simulation.sumocfg"), "--ego-route", "596230215#0 20439102#0",
                 "--ego-depart", "20")
    assert case["status"] == "scored" and case["end_reason"] == "completed", case
    assert 80 < case["route_length_m"] < 100 and case["decisions"] > 0


@pytest.mark.slow
def test_real_network_beginning_at_50300_s_with_an_existing_vehicle_as_ego(tmp_path):
    folder = _copy("Doerpfeldstr", tmp_path)
    case = _eval(tmp_path, str(folder / "all_modes.sumocfg"), "--ego-id", "1")
    assert case["status"] == "scored" and case["end_reason"] == "completed", case
    assert case["route_length_m"] > 400 and case["sim_time_s"] > 40
