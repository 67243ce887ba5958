"""The deployment files: docker-compose.yml is well-formed and every service runs a real `leapad` command."""

import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from repo_paths import ROOT


@pytest.mark.slow
def test_compose_services_run_leapad_commands():
    doc = yaml.safe_load((ROOT / "docker-compose.yml").read_text())
    services = doc["services"]
    assert {"api", "scene", "heuristic", "analytic", "worker", "redis"} <= set(services)
    assert (ROOT / "Dockerfile").is_file() and "data" in doc["volumes"]
    for name in ("api", "scene", "heuristic", "analytic"):
        assert "healthcheck" in services[name]
    for name in ("api", "scene", "heuristic", "analytic", "worker"):
        command = services[name]["command"]
        args = [a for a in command if not a.startswith("--") and a != "0.0.0.0"]
        out = subprocess.run([sys.executable, "-m", "leapad_service.cli", *args, "--help"], capture_output=True,
                             text=True, timeout=60)
        assert out.returncode == 0, (name, out.stderr)


def _compose_schema_check(path: Path) -> subprocess.CompletedProcess:
    # the Compose Specification's JSON schema as vendored (with its licence) by check-jsonschema: no network
    return subprocess.run([sys.executable, "-m", "check_jsonschema", "--builtin-schema", "vendor.compose-spec",
                           str(path)], capture_output=True, text=True, timeout=120)


def test_compose_file_is_valid_for_the_compose_specification(tmp_path):
    ok = _compose_schema_check(ROOT / "docker-compose.yml")
    assert ok.returncode == 0, ok.stdout + ok.stderr
    broken = tmp_path / "docker-compose.yml"
    broken.write_text((ROOT / "docker-compose.yml").read_text().replace("    healthcheck:\n", "    health_check:\n", 1))
    bad = _compose_schema_check(broken)
    assert bad.returncode == 1 and "health_check" in bad.stdout + bad.stderr
