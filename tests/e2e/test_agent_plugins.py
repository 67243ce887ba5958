"""Agents as plugins, as a user gets them: the example plugin of docs/plugins.md, installed by pip, is listed by
`leapad agents` and driven by `leapad eval --agent cruise`, next to a broken plugin that breaks only itself.

pip installs both into a folder of this test (``--target``) that only the commands here see (``PYTHONPATH``):
the venv stays as it was, for the other tests that may be using it meanwhile, even if this one is killed."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys

import pytest
from repo_paths import ROOT

pytestmark = [pytest.mark.sumo, pytest.mark.slow]  # the evaluation starts SUMO

EXAMPLE = re.compile(r'^```\w+ title="leapad-cruise/(?P<path>[^"]+)"\n(?P<body>.*?)^```$', re.M | re.S)

#: a plugin whose entry points fail each in its own way: a module that is not there, a constant, a built-in's name
BROKEN = {
    "pyproject.toml": """[build-system]
requires = ["setuptools>=68"]
build-backend = "setuptools.build_meta"

[project]
name = "leapad-broken"
version = "0.1"

[project.entry-points."leapad.agents"]
broken = "leapad_broken_missing:Agent"
constant = "leapad_broken:NOT_A_FACTORY"
sumo = "leapad_broken:NOT_A_FACTORY"

[tool.setuptools]
py-modules = ["leapad_broken"]
""",
    "leapad_broken.py": '"""A plugin that names things that build no agent."""\n\nNOT_A_FACTORY = 42\n',
}


@pytest.fixture(scope="module")
def plugin_env(tmp_path_factory) -> dict[str, str]:
    """The environment in which the example plugin and the broken one are installed."""
    root = tmp_path_factory.mktemp("plugins")
    files = {m["path"]: m["body"] for m in EXAMPLE.finditer((ROOT / "docs" / "plugins.md").read_text())}
    assert sorted(files) == ["leapad_cruise.py", "pyproject.toml"]
    for name, content in (("leapad-cruise", files), ("leapad-broken", BROKEN)):
        (root / name).mkdir()
        for path, body in content.items():
            (root / name / path).write_text(body)
    site = root / "site"
    pip = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-build-isolation", "--no-index",
                          "--target", str(site), str(root / "leapad-cruise"), str(root / "leapad-broken")],
                         capture_output=True, text=True, timeout=300)
    assert pip.returncode == 0, pip.stdout + pip.stderr
    env = {k: v for k, v in os.environ.items() if not k.startswith("LEAPAD_")}
    return {**env, "PYTHONPATH": str(site)}


def leapad(*args, env):
    return subprocess.run([sys.executable, "-m", "leapad_service.cli", *args], capture_output=True, text=True,
                          env=env, timeout=300)


def test_leapad_agents_lists_the_plugins_and_what_is_wrong_with_them(plugin_env):
    proc = leapad("agents", env=plugin_env)
    assert proc.returncode == 0, proc.stderr
    rows = {}
    for line in proc.stdout.splitlines():
        name, rest = line.split(maxsplit=1)
        rows.setdefault(name, []).append(" ".join(rest.split()))
    assert rows["cruise"] == ["leapad-cruise 0.1.0 Cruises at half of v_max: accelerates below that speed, brakes "
                              "above it, and ignores the traffic."]
    assert rows["idle"] == ["built-in Holds the speed the ego starts with."]
    (broken,) = rows["broken"]
    assert broken.startswith("leapad-broken 0.1 BROKEN: entry point 'broken = leapad_broken_missing:Agent' of "
                             "leapad-broken 0.1 cannot be loaded: ModuleNotFoundError")
    assert "names a value of type int, not a factory" in rows["constant"][0]
    assert rows["sumo"][0].startswith("built-in SUMO's own driver")
    assert rows["sumo"][1] == "leapad-broken 0.1 IGNORED: the built-in agent 'sumo' has this name"
    warning = "entry point 'sumo = leapad_broken:NOT_A_FACTORY' of leapad-broken 0.1 is ignored: the built-in agent"
    assert warning in proc.stderr


def test_leapad_eval_drives_the_plugin_agent(plugin_env, constructed_cases, tmp_path):
    out = tmp_path / "out"
    proc = leapad("eval", str(constructed_cases["clean"]), "--agent", "cruise", "--out", str(out), "--workers", "1",
                  env=plugin_env)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    doc = json.loads((out / "results.json").read_text())
    (case,) = doc["cases"]
    assert (doc["run"]["agent"], case["agent"], case["status"]) == ("cruise", "cruise", "scored")
    assert case["rc"] == 100.0 and case["decisions"] > 10
    frames = [json.loads(line) for line in next((out / "frames").iterdir()).read_text().splitlines()]
    assert {f["reasoning"] for f in frames} >= {"Below the cruising speed of 4.2 m/s.", "At the cruising speed."}


def test_a_broken_plugin_fails_its_run_up_front_in_one_line(plugin_env, constructed_cases, tmp_path):
    proc = leapad("eval", str(constructed_cases["clean"]), "--agent", "broken", "--out", str(tmp_path / "out"),
                  env=plugin_env)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    (line,) = [line for line in proc.stderr.splitlines() if "cannot be built" in line]
    assert "entry point 'broken = leapad_broken_missing:Agent' of leapad-broken 0.1 cannot be loaded" in line
    assert not (tmp_path / "out").exists()
