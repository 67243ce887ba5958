"""Agents by name, so the CLI and worker processes can build them from plain strings."""

from __future__ import annotations

from collections.abc import Callable
from typing import cast

from leapad_service.config import Settings
from leapad_service.decision.analytic.agent import AnalyticAgent
from leapad_service.decision.reference import AlwaysAccelerateAgent, IdleAgent, SumoExpertAgent
from leapad_service.errors import LeapadError
from leapad_service.sim.agent import Agent

AgentFactory = Callable[[Settings], Agent]

_FACTORIES: dict[str, AgentFactory] = {
    SumoExpertAgent.name: lambda settings: SumoExpertAgent(),
    AlwaysAccelerateAgent.name: lambda settings: AlwaysAccelerateAgent(),
    IdleAgent.name: lambda settings: IdleAgent(),
    AnalyticAgent.name: AnalyticAgent,
    "heuristic": lambda settings: _heuristic(settings),
    "heuristic-lm": lambda settings: _heuristic_lm(settings),
    "service": lambda settings: _service(settings),
}


#: the System I agents the gate stands in front of
GATED_AGENTS = ("heuristic", "heuristic-lm")


def _gated(system1: Agent, settings: Settings) -> Agent:
    """System I behind the gate to System II, unless the settings switch it off (``--no-gate``)."""
    if not settings.gate.enabled:
        return system1
    from leapad_service.learning.gated import GatedAgent

    return cast(Agent, GatedAgent(system1, settings))


def _heuristic(settings: Settings) -> Agent:
    # imported on demand: torch takes seconds to load and most commands never need it
    from leapad_service.learning.heuristic import HeuristicAgent

    return _gated(HeuristicAgent(settings), settings)


def _service(settings: Settings) -> Agent:
    from leapad_service.services.client import ServiceAgent

    return ServiceAgent(settings)


def _heuristic_lm(settings: Settings) -> Agent:
    from leapad_service.learning.heuristic_llm import LanguageModelHeuristicAgent

    return _gated(LanguageModelHeuristicAgent(settings), settings)


class UnknownAgentError(LeapadError, ValueError):
    """The agent name is not registered."""


def agent_names() -> list[str]:
    """Names accepted by :func:`make_agent`."""
    return sorted(_FACTORIES)


def make_agent(name: str, settings: Settings) -> Agent:
    """Build the agent called ``name``."""
    try:
        factory = _FACTORIES[name]
    except KeyError:
        raise UnknownAgentError(f"unknown agent '{name}'; choose one of: {', '.join(agent_names())}") from None
    return factory(settings)
