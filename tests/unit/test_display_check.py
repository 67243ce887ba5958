"""`leapad eval --gui` says at once that there is no display and what to do, instead of a minute of sumo-gui
retries."""

from typer.testing import CliRunner

from leapad_service.cli import app
from leapad_service.sim.display import display_problem


def test_no_display_variable(tmp_path):
    assert "DISPLAY is not set" in display_problem({}, tmp_path)


def test_a_local_display_needs_its_socket(tmp_path):
    assert "not running" in display_problem({"DISPLAY": ":7"}, tmp_path)
    (tmp_path / "X7").touch()
    assert display_problem({"DISPLAY": ":7"}, tmp_path) is None
    assert display_problem({"DISPLAY": ":7.0"}, tmp_path) is None


def test_remote_and_wayland_displays_are_trusted(tmp_path):
    assert display_problem({"DISPLAY": "remote-host:10.0"}, tmp_path) is None
    assert display_problem({"WAYLAND_DISPLAY": "wayland-0"}, tmp_path) is None


def test_eval_gui_without_a_display_fails_at_once_with_what_to_do(monkeypatch, tmp_path):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    result = CliRunner().invoke(app, ["eval", "sumo_scenarios/hazards", "--gui", "--out", str(tmp_path / "o")])
    assert result.exit_code == 2
    assert "DISPLAY is not set" in result.output and "a virtual display" in result.output
    assert "leapad replay" in result.output
    assert not (tmp_path / "o").exists()
