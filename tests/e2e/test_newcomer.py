"""A newcomer's first hour: an agent that cannot be built fails the run once, the default bank says where it
is, and the manual's reference table and usage line (docs/agents.md) match the command."""

import re
import subprocess
import sys

import pytest
from repo_paths import ROOT

from leapad_service.agents.registry import agent_names


def leapad(*args, cwd):
    return subprocess.run([sys.executable, "-m", "leapad_service.cli", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


@pytest.mark.slow
@pytest.mark.parametrize("model, message", [
    (None, "the heuristic agent needs a model"),
    ("runs/heuristic", "runs/heuristic is not a heuristic checkpoint"),
])
def test_an_agent_that_cannot_be_built_fails_the_run_once_up_front(tmp_path, model, message):
    cases = [str(ROOT / "sumo_scenarios/hazards/cut_in/cut_in.sumocfg"), str(ROOT / "sumo_scenarios/hazards")]
    args = ["eval", *cases, "--agent", "heuristic", "--out", "out", "--memory", "sqlite:///bank.db"]
    proc = leapad(*args, *(["--model", model] if model else []), cwd=tmp_path)
    assert proc.returncode == 2
    lines = [line for line in proc.stderr.splitlines() if "cannot be built" in line]
    assert len(lines) == 1 and message in lines[0], proc.stderr
    assert not (tmp_path / "out").exists()  # nothing ran, nothing was written


@pytest.mark.slow
def test_the_default_bank_is_announced_when_created_and_ignored_by_git(tmp_path):
    first = leapad("memory", "stats", cwd=tmp_path)
    assert first.returncode == 0
    assert f"created a new, empty memory bank at {tmp_path / 'memory' / 'leapad.db'}" in first.stderr
    again = leapad("memory", "stats", cwd=tmp_path)
    assert again.returncode == 0 and "created a new" not in again.stderr
    help_text = leapad("memory", "stats", "--help", cwd=tmp_path).stdout
    assert "memory/leapad.db" in help_text
    assert "/memory/" in (ROOT / ".gitignore").read_text().splitlines()


def test_docs_reference_agents_table_and_usage_line():
    page = (ROOT / "docs" / "agents.md").read_text()
    section = page.split("## Reference agents", 1)[1].split("\n\n", 2)[1]  # the table: no blank line inside
    rows = re.findall(r"^\| `([\w-]+)` \|", section, flags=re.M)
    assert rows == ["sumo", "always-ac", "idle", "analytic", "heuristic", "heuristic-lm", "service"]
    assert sorted(rows) == agent_names()
    usage = next(line for line in page.splitlines() if line.startswith("leapad eval CASES..."))
    assert "[--out DIR]" in usage and "[--agent NAME]" in usage
    for text in ((ROOT / "docs" / "getting-started.md").read_text(), (ROOT / "README.md").read_text()):
        assert ".venv/bin/leapad" in text and "source .venv/bin/activate" in text
