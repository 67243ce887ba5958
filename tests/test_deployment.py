"""The deployment files: docker-compose.yml is well-formed and every service runs a real `leapad` command."""

import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent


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
