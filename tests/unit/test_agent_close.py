"""Agents release what they hold: the worker closes an agent it evicts, the driver's check closes its agent."""

from __future__ import annotations

import pytest

from leapad_service.agents.registry import agent_names, make_agent
from leapad_service.config import Settings
from leapad_service.decision.analytic.agent import AnalyticAgent
from leapad_service.evaluation import runner


def _llm_settings(i: int) -> Settings:
    # the LLM backend opens no connection when built: its client is there to be closed
    return Settings(analytic={"backend": "llm", "llm": {"model": f"model-{i}", "cache": False}})


def test_the_worker_closes_the_agent_it_evicts(monkeypatch):
    monkeypatch.setattr(runner, "_agents", {})
    agents = [runner._agent("analytic", _llm_settings(i)) for i in range(runner._AGENT_CACHE)]
    assert not any(a.llm.client.is_closed for a in agents)
    assert runner._agent("analytic", _llm_settings(0)) is agents[0]  # cached: no eviction yet
    runner._agent("analytic", _llm_settings(runner._AGENT_CACHE))  # one too many: the oldest goes
    assert agents[0].llm.client.is_closed
    assert not any(a.llm.client.is_closed for a in agents[1:])
    assert len(runner._agents) == runner._AGENT_CACHE


def test_check_agent_closes_the_agent_it_built(monkeypatch):
    built = []

    def recording(name, settings):
        built.append(make_agent(name, settings))
        return built[-1]

    monkeypatch.setattr(runner, "make_agent", recording)
    runner.check_agent("analytic", _llm_settings(1))
    assert built and built[0].llm.client.is_closed


@pytest.mark.parametrize("name", ["sumo", "always-ac", "idle", "analytic"])
def test_agents_that_hold_nothing_close_quietly(name):
    agent = make_agent(name, Settings())
    agent.close()
    agent.close()  # twice is harmless


def test_every_registered_agent_class_has_close():
    assert {"heuristic", "heuristic-lm", "service"} <= set(agent_names())
    from leapad_service.learning.heuristic import HeuristicAgent
    from leapad_service.learning.heuristic_llm import LanguageModelHeuristicAgent
    from leapad_service.services.client import ServiceAgent

    for cls in (HeuristicAgent, LanguageModelHeuristicAgent, ServiceAgent, AnalyticAgent):
        assert callable(getattr(cls, "close", None)), cls
