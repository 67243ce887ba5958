"""Watching a run: the same loop in sumo-gui over TraCI (under Xvfb), and an animated replay of the frames."""

import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from repo_paths import TESTS

pytestmark = pytest.mark.sumo

HERE = TESTS
needs_xvfb = pytest.mark.skipif(shutil.which("xvfb-run") is None, reason="xvfb-run (Debian's xvfb) is not installed")


def leapad(*args, xvfb: bool = False, **env):
    prefix = ["xvfb-run", "-a", "-s", "-screen 0 1024x768x24"] if xvfb else []
    return subprocess.run([*prefix, sys.executable, "-m", "leapad_service.cli", *args], capture_output=True,
                          text=True, timeout=300, env={**os.environ, **env})


def _frames(run: Path) -> list[dict]:
    (path,) = (run / "frames").glob("*.jsonl")
    frames = [json.loads(line) for line in path.read_text().splitlines()]
    for f in frames:
        f.pop("latency_ms")
    return frames


@needs_xvfb
@pytest.mark.slow
def test_gui_runs_the_same_loop_as_libsumo(constructed_cases, tmp_path):
    case = str(constructed_cases["pedestrian"])  # a person too: TraCI reports persons unlike libsumo
    gui = leapad("eval", case, "--agent", "analytic", "--gui", "--out", str(tmp_path / "gui"), xvfb=True,
                 LEAPAD_GUI_DELAY_MS="0")
    assert gui.returncode == 0, gui.stderr[-3000:]
    plain = leapad("eval", case, "--agent", "analytic", "--out", str(tmp_path / "libsumo"))
    assert plain.returncode == 0, plain.stderr[-3000:]
    a, b = (json.loads((tmp_path / d / "results.json").read_text())["cases"][0] for d in ("gui", "libsumo"))
    assert a["status"] == "scored" and a["decisions"] > 50
    for key in ("ds", "rc", "is", "infractions", "sim_time_s", "decisions", "route_length_m"):
        assert a[key] == b[key], key
    assert _frames(tmp_path / "gui") == _frames(tmp_path / "libsumo")


def _ego_at_centre(case: Path, shot: Path) -> bool:
    proc = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1024x768x24", sys.executable, str(HERE / "gui_probe.py"),
                           str(case), str(shot)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert json.loads(proc.stdout.strip().splitlines()[-1])["status"] == "scored"
    image = Image.open(shot).convert("RGB")
    w, h = image.size
    assert w > 100 and h > 50
    # the view follows the ego (SUMO draws a vehicle of a type without a colour yellow) at its centre
    centre = np.asarray(image.crop((w // 2 - 40, h // 2 - 20, w // 2 + 40, h // 2 + 20))).reshape(-1, 3)
    return bool(((centre[:, 0] > 200) & (centre[:, 1] > 200) & (centre[:, 2] < 80)).any())


@needs_xvfb
@pytest.mark.slow
def test_gui_screenshot_shows_the_followed_ego(constructed_cases, tmp_path):
    # sumo-gui draws in its own thread, behind the simulation: on a loaded machine one screenshot in a few showed
    # the view before it had moved to the ego, so a second probe is allowed; a view that never follows fails both
    assert any(_ego_at_centre(constructed_cases["clean"], tmp_path / f"shot{k}.png") for k in range(2))


@pytest.mark.slow
def test_replay_writes_one_gif_frame_per_recorded_scene(constructed_cases, tmp_path):
    case = str(constructed_cases["rear_end"])
    run = tmp_path / "run"
    assert leapad("eval", case, "--agent", "analytic", "--out", str(run)).returncode == 0
    scenes = [f for f in _frames(run) if f.get("scene_data")]
    proc = leapad("replay", str(run), case, "--every", "5", "--fps", "2")
    assert proc.returncode == 0, proc.stderr[-3000:]
    (gif,) = (run / "replay").glob("*.gif")
    image = Image.open(gif)
    assert image.n_frames == math.ceil(len(scenes) / 5) > 5
    assert image.info["duration"] == 500 and image.size == (480, 480)
    assert f"{image.n_frames} frames" in proc.stdout
    bad = leapad("replay", str(run), "towns/nowhere/00")
    assert bad.returncode == 2 and "no case 'towns/nowhere/00'" in bad.stderr


@pytest.mark.slow
def test_replay_of_an_agent_without_scenes_says_so(constructed_cases, tmp_path):
    case = str(constructed_cases["clean"])
    run = tmp_path / "run"
    assert leapad("eval", case, "--agent", "always-ac", "--out", str(run)).returncode == 0
    proc = leapad("replay", str(run), case)
    assert proc.returncode == 2 and "does not describe scenes" in proc.stderr
