"""`leapad experiment gate` and `loop` refuse bad input with one line: thresholds out of range, and an agent that
cannot be built, before anything drives."""

from repo_paths import ROOT
from typer.testing import CliRunner

from leapad_service.cli import app

CASE = str(ROOT / "sumo_scenarios/hazards/cut_in/cut_in.sumocfg")


def test_thresholds_must_be_probabilities(tmp_path):
    result = CliRunner().invoke(app, ["experiment", "gate", CASE, "--model", "m", "--thresholds", "0.5,1.5",
                                      "--out", str(tmp_path / "g")])
    assert result.exit_code == 2 and "between 0 and 1" in result.output


def test_a_model_that_cannot_be_built_is_one_line_and_nothing_drives(tmp_path):
    result = CliRunner().invoke(app, ["experiment", "gate", CASE, "--model", str(tmp_path / "none"),
                                      "--memory", f"sqlite:///{tmp_path / 'bank.db'}", "--out", str(tmp_path / "g")])
    assert result.exit_code == 2
    (line,) = [line for line in result.output.splitlines() if line.startswith("error:")]
    assert "is not a heuristic checkpoint" in line and "Traceback" not in result.output
    assert not list((tmp_path / "g").rglob("results.json"))
