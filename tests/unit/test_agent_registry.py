"""The agent registry over entry points: built-ins win their names, a broken plugin breaks only itself, and each
problem is one line that names the distribution and the entry point. The plugins are dist-info folders written
here (importlib.metadata reads them as it reads an installed one), never installed."""

from __future__ import annotations

import logging
from importlib.metadata import EntryPoint, PathDistribution, entry_points
from pathlib import Path

import pytest

from leapad_service.agents.registry import GROUP, AgentPluginError, UnknownAgentError, catalog, installed
from leapad_service.config import Settings
from leapad_service.decision.reference import IdleAgent
from leapad_service.errors import LeapadError

BUILTINS = ["always-ac", "analytic", "heuristic", "heuristic-lm", "idle", "service", "sumo"]


def _plugin(root: Path, name: str, version: str, **agents: str) -> list[EntryPoint]:
    """The entry points of a distribution ``name`` that declares ``agents`` (agent name -> 'module:attr')."""
    info = root / f"{name.replace('-', '_')}-{version}.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n")
    lines = "".join(f"{agent.replace('_', '-')} = {target}\n" for agent, target in agents.items())
    (info / "entry_points.txt").write_text(f"[{GROUP}]\n{lines}")
    return list(PathDistribution(info).entry_points.select(group=GROUP))


def _builtins() -> list[EntryPoint]:
    return list(entry_points(group=GROUP))


def test_the_installed_catalog_holds_the_builtin_agents():
    assert installed().names() == BUILTINS
    assert {row.origin for row in installed().rows()} == {"built-in"}
    assert all(row.about and not row.about.startswith("BROKEN") for row in installed().rows())


def test_a_plugin_adds_an_agent_built_with_the_settings(tmp_path):
    found = catalog([*_builtins(), *_plugin(tmp_path, "leapad-calm", "1.2", calm="leapad_service.decision.reference:IdleAgent")])
    assert found.names() == sorted([*BUILTINS, "calm"])
    assert isinstance(found.build("calm", Settings()), IdleAgent)
    (row,) = [r for r in found.rows() if r.name == "calm"]
    assert (row.origin, row.about) == ("leapad-calm 1.2", "Holds the speed the ego starts with.")


def test_a_builtin_name_wins_over_a_plugin_with_a_warning(tmp_path, caplog):
    plugin = _plugin(tmp_path, "leapad-rogue", "0.3", sumo="leapad_service.decision.reference:IdleAgent")
    with caplog.at_level(logging.WARNING, logger="leapad_service.agents.registry"):
        found = catalog([*plugin, *_builtins()])  # whichever comes first
    assert type(found.build("sumo", Settings())).__name__ == "SumoExpertAgent"
    (warning,) = caplog.messages
    assert "leapad-rogue 0.3" in warning and "'sumo = leapad_service.decision.reference:IdleAgent'" in warning
    assert [(r.origin, r.about.split(":")[0]) for r in found.rows() if r.name == "sumo"] == [
        ("built-in", "SUMO's own driver with its safety checks on, capped at v_max"), ("leapad-rogue 0.3", "IGNORED")]


@pytest.mark.parametrize("target, problem", [
    ("leapad_no_such_module:Agent", "cannot be loaded: ModuleNotFoundError: No module named 'leapad_no_such_module'"),
    ("leapad_service.decision.reference:NoSuchAgent", "cannot be loaded: AttributeError"),
    ("math:pi", "names a value of type float, not a factory"),
    ("builtins:repr", "built an object of type str, which lacks part of the Agent protocol"),
])
def test_a_broken_plugin_fails_alone_in_one_line_naming_it(tmp_path, target, problem):
    found = catalog([*_builtins(), *_plugin(tmp_path, "leapad-broken", "0.1", broken=target)])
    assert "broken" in found.names()  # so that --agent broken says what is wrong, not that it is unknown
    with pytest.raises(AgentPluginError) as caught:
        found.build("broken", Settings())
    message = str(caught.value)
    assert "\n" not in message and isinstance(caught.value, LeapadError)
    assert message.startswith(f"entry point 'broken = {target}' of leapad-broken 0.1 ") and problem in message
    assert type(found.build("idle", Settings())).__name__ == "IdleAgent"  # the others still build
    (row,) = [r for r in found.rows() if r.name == "broken"]
    if "protocol" not in problem:  # listing reads the docstring: it loads, it does not build
        assert row.about == f"BROKEN: {message}"


def test_two_plugins_with_one_name_fail_that_name_only(tmp_path):
    first = _plugin(tmp_path / "a", "leapad-a", "1.0", twin="leapad_service.decision.reference:IdleAgent")
    second = _plugin(tmp_path / "b", "leapad-b", "2.0", twin="leapad_service.decision.reference:AlwaysAccelerateAgent")
    found = catalog([*_builtins(), *first, *second])
    with pytest.raises(AgentPluginError, match=r"agent 'twin' is declared by several plugins \(entry point 'twin = "
                                               r".*' of leapad-a 1.0; entry point .* of leapad-b 2.0\)"):
        found.build("twin", Settings())
    assert [r.origin for r in found.rows() if r.name == "twin"] == ["leapad-a 1.0", "leapad-b 2.0"]
    assert type(found.build("sumo", Settings())).__name__ == "SumoExpertAgent"


def test_an_unknown_name_lists_the_available_ones():
    with pytest.raises(UnknownAgentError, match=r"^unknown agent 'nope'; choose one of: always-ac, analytic, .*sumo$"):
        catalog(_builtins()).build("nope", Settings())
    with pytest.raises(ValueError, match="no built-in agents are declared: reinstall leapad-service"):
        catalog([]).build("sumo", Settings())
