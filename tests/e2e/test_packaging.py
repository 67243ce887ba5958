"""The built wheel on its own: installed into a fresh venv outside the repository, it opens a bank, scores a
bundled case and reads the bank, with the migrations and scenarios it carries itself."""

import json
import subprocess
import sys
import sysconfig
import tarfile
import zipfile
from pathlib import Path

import pytest
from repo_paths import ROOT

pytestmark = [pytest.mark.sumo, pytest.mark.slow]


def _run(cmd: list[str], cwd: Path, timeout: int = 300) -> str:
    proc = subprocess.run([str(c) for c in cmd], cwd=cwd, capture_output=True, text=True, timeout=timeout,
                          env={"PATH": "/usr/bin:/bin", "HOME": str(cwd)})
    assert proc.returncode == 0, f"{cmd}\n{proc.stdout[-2000:]}\n{proc.stderr[-3000:]}"
    return proc.stdout


def _source_copy(dest: Path) -> Path:
    """The repository's files as a fresh clone has them (tracked and new, not ignored), so nothing built or
    run in the working tree reaches the wheel."""
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT, capture_output=True,
                           check=True).stdout.split(b"\0")
    archive = dest.with_suffix(".tar")
    with tarfile.open(archive, "w") as tar:
        for name in filter(None, files):
            if (ROOT / name.decode()).is_file():
                tar.add(ROOT / name.decode(), arcname=name.decode())
    with tarfile.open(archive) as tar:
        tar.extractall(dest, filter="data")
    return dest


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    tmp = tmp_path_factory.mktemp("wheel")
    src = _source_copy(tmp / "src")
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q", "-w", tmp / "dist", src],
         cwd=tmp)
    (built,) = (tmp / "dist").glob("leapad_service-*.whl")
    return built


def test_the_wheel_carries_the_migrations_and_the_scenarios(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for path in ("migrations/env.py", "migrations/script.py.mako", "migrations/versions/0001_memory_bank.py",
                 "sumo_scenarios/towns/grid_signals/short/00.sumocfg", "sumo_scenarios/realworld/LICENSE",
                 "sumo_scenarios/realworld/TAVF-Hamburg/network.net.xml.gz"):
        assert f"leapad_service/_bundled/{path}" in names, path
    assert not [n for n in names if "__pycache__" in n]


def test_installed_wheel_runs_db_upgrade_eval_and_memory_stats(wheel, tmp_path):
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", venv], cwd=tmp_path)
    site = Path(_run([venv / "bin/python", "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                     cwd=tmp_path).strip())
    # The heavy dependencies come from the project's venv (a path appended after the new venv's own
    # site-packages; its .pth files, such as the editable install's, are not run), the package from the wheel.
    (site / "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    _run([sys.executable, "-m", "pip", "--python", venv / "bin/python", "install", "--no-deps", "-q", wheel],
         cwd=tmp_path)
    work = tmp_path / "work"
    work.mkdir()
    where = _run([venv / "bin/python", "-c", "import leapad_service.resources as r; print(r.__file__); "
                  "print(r.migrations_dir()); print(r.scenarios_dir())"], cwd=work).split()
    assert all(Path(p).is_relative_to(site) for p in where), where
    leapad = venv / "bin/leapad"
    assert "at revision" in _run([leapad, "db", "upgrade", "--memory", "sqlite:///bank.db"], cwd=work)
    scenarios = Path(_run([leapad, "scenarios", "path"], cwd=work).strip())
    assert scenarios == Path(where[2])
    assert "hazards/leader_brake/leader_brake.sumocfg" in _run([leapad, "scenarios", "list"], cwd=work).split()
    case = scenarios / "hazards/leader_brake/leader_brake.sumocfg"
    _run([leapad, "eval", case, "--agent", "analytic", "--out", "runs/one"], cwd=work)
    result = json.loads((work / "runs/one/results.json").read_text())
    assert result["summary"]["scored"] == 1 and result["cases"][0]["decisions"] > 0
    stats = json.loads(_run([leapad, "memory", "stats", "--memory", "sqlite:///bank.db"], cwd=work))
    assert stats["samples"] == 0
    _run([leapad, "scenarios", "copy", "mine"], cwd=work)
    assert (work / "mine/realworld/SOURCE.md").is_file()
    # how the API starts the runs it is asked for: the command line package as a module
    assert "analytic" in _run([venv / "bin/python", "-m", "leapad_service.cli", "agents"], cwd=work).split()
