"""``leapad eval --seeds``, ``leapad compare`` and ``leapad export-carla`` end to end on the built cases: one results
folder per seed, intervals over the routes, a comparison that pairs by case and seed and names what changed, and
a CARLA checkpoint of every record."""

import json
import re
import subprocess
import sys

import pytest

pytestmark = [pytest.mark.sumo, pytest.mark.slow]
CASES = ("clean", "rear_end", "red_light", "signalized")
INTERVAL = r"-?\d+\.\d \[-?\d+\.\d, -?\d+\.\d\]"


def leapad(*args):
    return subprocess.run([sys.executable, "-m", "leapad_service.cli", *args], capture_output=True, text=True,
                          timeout=600)


@pytest.fixture(scope="module")
def runs(constructed_cases, tmp_path_factory):
    root = tmp_path_factory.mktemp("compare")
    cases = [str(constructed_cases[c]) for c in CASES]
    outputs = {}
    for agent in ("sumo", "always-ac"):
        proc = leapad("eval", *cases, "--agent", agent, "--out", str(root / agent), "--workers", "1", "--seed", "3",
                      "--seeds", "2")
        assert proc.returncode == 0, proc.stderr
        outputs[agent] = proc.stdout
    return root, outputs


def test_eval_with_seeds_writes_a_folder_per_seed_and_intervals_over_routes(runs):
    root, outputs = runs
    for seed in (3, 4):
        doc = json.loads((root / "sumo" / f"seed-{seed}" / "results.json").read_text())
        assert doc["run"]["seed"] == seed and len(doc["cases"]) == len(CASES)
        assert all(c["ssm"] is not None and c["motion"] is not None for c in doc["cases"])
    text = outputs["always-ac"]
    assert "seed 3: DS" in text and "seed 4: DS" in text
    assert re.search(rf"DS {INTERVAL} · RC {INTERVAL} · IS {INTERVAL}", text), text
    assert "records over seeds 3, 4" in text and "SSM conflicts/km" in text


def test_compare_pairs_by_case_and_seed_and_names_the_changes(runs, tmp_path):
    root, _ = runs
    proc = leapad("compare", str(root / "always-ac"), str(root / "sumo"), "--expert", str(root / "sumo"),
                  "--json", str(tmp_path / "cmp.json"))
    assert proc.returncode == 0, proc.stderr
    text = proc.stdout
    assert f"{len(CASES) * 2} paired records: {len(CASES)} routes x seeds 3, 4" in text
    ds = next(line for line in text.splitlines() if line.startswith("DS [%]"))
    assert len(re.findall(r"\[[-+]?\d", ds)) == 3, ds  # A, B and B - A each with an interval
    assert "collision gone" in text and "rear_end/case" in text  # always-ac drives into the standing car
    assert any(line.startswith("speed / expert") for line in text.splitlines())
    assert len(text.splitlines()) <= 45  # one screen
    doc = json.loads((tmp_path / "cmp.json").read_text())
    assert {m["key"] for m in doc["measures"]} >= {"ds", "ssm_conflicts", "speed_vs_expert", "time_lost_s"}
    assert len(doc["cases"]) == len(CASES) * 2
    unrelated = leapad("compare", str(root / "sumo"), str(tmp_path))
    assert unrelated.returncode == 2 and "results.json" in unrelated.stderr  # a usage error, not a traceback


def test_export_carla_writes_the_leaderboard_checkpoint(runs):
    root, _ = runs
    proc = leapad("export-carla", str(root / "sumo"))
    assert proc.returncode == 0, proc.stderr
    doc = json.loads((root / "sumo" / "carla_checkpoint.json").read_text())
    records = doc["_checkpoint"]["records"]
    assert len(records) == len(CASES) * 2 and doc["_checkpoint"]["progress"] == [8, 8]
    assert {r["route_id"] for r in records} == {f"RouteScenario_{i}_rep{j}" for i in range(4) for j in range(2)}
    assert doc["entry_status"] == "Finished" and len(doc["values"]) == len(doc["labels"])
