"""``leapad eval`` end to end: worker processes, result files, bad cases, resume, determinism."""

import json
import shutil
import subprocess
import sys

import pytest

pytestmark = pytest.mark.sumo


def leapad(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "leapad_service.cli", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


def test_eval_writes_results_and_isolates_bad_cases(constructed_cases, tmp_path):
    bad_xml = tmp_path / "broken.sumocfg"
    bad_xml.write_text("<configuration><input>")
    unconnected = tmp_path / "unconnected"
    shutil.copytree(constructed_cases["clean"].parent, unconnected)
    (unconnected / "ego.rou.xml").write_text(
        (unconnected / "ego.rou.xml").read_text().replace('edges="AB BC"', 'edges="AB NB"'))
    cases = [str(constructed_cases[c]) for c in ("clean", "red_light", "stop_sign")]
    cases += [str(bad_xml), str(tmp_path / "missing.sumocfg"), str(unconnected / "case.sumocfg")]
    out = tmp_path / "out"
    proc = leapad("eval", *cases, "--agent", "always-ac", "--out", str(out), "--workers", "2", "--seed", "7")
    assert proc.returncode == 1, proc.stderr
    doc = json.loads((out / "results.json").read_text())
    by_case = {c["case"]: c for c in doc["cases"]}
    assert len(by_case) == 6
    assert by_case[cases[0]]["ds"] == 100.0
    assert by_case[cases[1]]["ds"] == pytest.approx(70.0)
    assert by_case[cases[2]]["ds"] == pytest.approx(80.0)
    assert "not valid XML" in by_case[cases[3]]["error"]
    # each failure once on stderr (its log line), then one count
    assert proc.stderr.count("not valid XML") == 1 and proc.stderr.count("case file not found") == 1, proc.stderr
    assert f"3 of 6 cases failed (errors in {out / 'results.json'})" in proc.stderr
    assert "case file not found" in by_case[cases[4]]["error"]
    assert "No connection between edge 'AB' and edge 'NB'" in by_case[cases[5]]["error"]
    assert doc["summary"]["scored"] == 3 and doc["summary"]["failed"] == 3
    assert doc["summary"]["ds_mean"] == pytest.approx((100 + 70 + 80) / 3, abs=0.01)
    assert doc["summary"]["infractions"]["red_light"] == 1
    assert (out / "results.csv").read_text().count("\n") == 7
    assert "| agent" not in (out / "results.md").read_text() and "DS" in (out / "results.md").read_text()
    assert any((out / "frames").iterdir())
    first = by_case[cases[1]]["infractions"][0]
    assert {"type", "time", "x", "y", "lane", "penalty"} <= set(first)


@pytest.mark.slow
def test_resume_skips_scored_cases_and_same_seed_same_results(constructed_cases, tmp_path):
    cases = [str(constructed_cases["signalized"]), str(constructed_cases["pedestrian"])]
    out = tmp_path / "out"
    assert leapad("eval", cases[0], "--agent", "sumo", "--out", str(out), "--seed", "3").returncode == 0
    first = json.loads((out / "results.json").read_text())["cases"][0]
    proc = leapad("eval", *cases, "--agent", "sumo", "--out", str(out), "--seed", "3", "--resume")
    assert proc.returncode == 0, proc.stderr
    doc = json.loads((out / "results.json").read_text())
    assert len(doc["cases"]) == 2
    kept = next(c for c in doc["cases"] if c["case"] == cases[0])
    assert kept["wall_time_s"] == first["wall_time_s"]  # not re-run
    again = tmp_path / "again"
    assert leapad("eval", cases[0], "--agent", "sumo", "--out", str(again), "--seed", "3").returncode == 0
    rerun = json.loads((again / "results.json").read_text())["cases"][0]
    for key in ("ds", "rc", "is", "sim_time_s", "decisions", "infractions"):
        assert rerun[key] == first[key]
    mismatch = leapad("eval", cases[0], "--agent", "always-ac", "--out", str(out), "--resume")
    assert mismatch.returncode != 0 and "holds agent 'sumo'" in mismatch.stderr


@pytest.mark.slow
def test_unknown_agent_and_empty_selection_are_usage_errors(tmp_path):
    proc = leapad("eval", str(tmp_path), "--agent", "nobody")
    assert proc.returncode == 2 and "unknown agent 'nobody'" in proc.stderr
    proc = leapad("eval", str(tmp_path), "--agent", "sumo")
    assert proc.returncode == 2 and "no .sumocfg files under directory" in proc.stderr


@pytest.mark.slow
def test_noise_flag_switches_the_perception_noise_model_on(constructed_cases, tmp_path):
    case = str(constructed_cases["rear_end"])
    scenes = {}
    for flag in ("--noise", "--no-noise"):
        out = tmp_path / flag
        proc = leapad("eval", case, "--agent", "analytic", "--out", str(out), "--workers", "1", "--seed", "3", flag)
        assert proc.returncode == 0, proc.stderr
        doc = json.loads((out / "results.json").read_text())
        assert doc["run"]["settings"]["perception"]["noise"]["enabled"] is (flag == "--noise")
        frames = next((out / "frames").iterdir()).read_text().splitlines()
        scenes[flag] = [json.loads(line).get("scene") for line in frames]
    assert scenes["--noise"] != scenes["--no-noise"]  # the sensor reports were corrupted before the scene
