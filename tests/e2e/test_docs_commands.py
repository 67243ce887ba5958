"""The manual's short commands run as pasted: every ```bash block that follows a `<!-- runs-as-pasted -->` line
in docs/ is run line by line (one command a line), each page's blocks in order in a fresh scratch folder where
the repository's sumo_scenarios is reachable, with the venv first on PATH; every command must exit 0."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from repo_paths import ROOT

pytestmark = pytest.mark.sumo  # the evaluations start SUMO

DOCS = ROOT / "docs"
MARK = "<!-- runs-as-pasted -->"
BLOCK = re.compile(rf"^{re.escape(MARK)}\n```bash\n(?P<body>.*?)^```$", re.M | re.S)


def marked_commands(page: Path) -> list[str]:
    """The commands of a page's marked blocks, in order (blank lines and whole-line comments left out)."""
    text = page.read_text(encoding="utf-8")
    marks = text.splitlines().count(MARK)
    assert marks == len(BLOCK.findall(text)), f"{page.name}: a {MARK} line not followed by a bash block"
    lines = [line for m in BLOCK.finditer(text) for line in m["body"].splitlines()]
    return [line for line in lines if line.strip() and not line.lstrip().startswith("#")]


def pages() -> list[Path]:
    return sorted(p for p in DOCS.rglob("*.md")
                  if "data" not in p.relative_to(DOCS).parts and MARK in p.read_text().splitlines())


def test_the_docs_mark_commands_to_run():
    found = {p.relative_to(DOCS).as_posix(): marked_commands(p) for p in pages()}
    assert {"getting-started.md", "agents.md", "memory.md", "inputs.md"} <= set(found)
    for page, commands in found.items():
        assert commands, page
        for command in commands:
            assert not command.endswith("\\"), f"{page}: one command per line, no continuation: {command}"


@pytest.mark.slow
@pytest.mark.parametrize("page", pages(), ids=lambda p: p.relative_to(DOCS).as_posix())
def test_marked_commands_run_as_pasted(page, tmp_path):
    work = tmp_path / "repo"
    work.mkdir()
    (work / "sumo_scenarios").symlink_to(ROOT / "sumo_scenarios", target_is_directory=True)
    env = {k: v for k, v in os.environ.items() if not k.startswith("LEAPAD_")}
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    env["XDG_CACHE_HOME"] = str(tmp_path / "cache")
    env["COLUMNS"] = "120"
    for command in marked_commands(page):
        proc = subprocess.run(["bash", "-c", command], cwd=work, env=env, capture_output=True, text=True,
                              timeout=300, stdin=subprocess.DEVNULL)
        assert proc.returncode == 0, f"{page.name}: `{command}` exited {proc.returncode}\n{proc.stdout}\n{proc.stderr}"
