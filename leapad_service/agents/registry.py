"""Agents by name, so the CLI, the API and worker processes can build them from plain strings.

Every agent is an entry point of the ``leapad.agents`` group, the built-in ones included (leapad-service
declares them in its pyproject.toml): the entry point's name is the agent's name, and it names a factory that
is called with the :class:`~leapad_service.config.Settings` and returns an :class:`~leapad_service.sim.agent.Agent`
(a class whose constructor takes the settings is one). Installing a distribution that declares more adds them
(docs/plugins.md). An agent's module is imported only when it is built or described, so a plugin that cannot
be imported breaks only its own agents; a built-in agent wins its name over any plugin.
"""

from __future__ import annotations

import functools
import inspect
import logging
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from importlib.metadata import EntryPoint, entry_points
from typing import cast

from leapad_service.config import Settings
from leapad_service.errors import AgentError
from leapad_service.sim.agent import Agent

AgentFactory = Callable[[Settings], Agent]

GROUP = "leapad.agents"
#: the distribution whose agents are the built-in ones
BUILTIN_DISTRIBUTION = "leapad-service"
#: the System I agents the gate stands in front of
GATED_AGENTS = ("heuristic", "heuristic-lm")

log = logging.getLogger(__name__)


class UnknownAgentError(AgentError, ValueError):
    """The agent name is not registered."""


class AgentPluginError(AgentError, RuntimeError):
    """An agent's entry point cannot be loaded, names no factory, builds no agent, or shares its name with
    another plugin's."""


def _normalized(distribution: str) -> str:
    return re.sub(r"[-_.]+", "-", distribution).lower()  # the packaging rule: leapad_service is leapad-service


@dataclass(frozen=True)
class Declaration:
    """One entry point of the group and the distribution that declares it."""

    entry_point: EntryPoint

    @property
    def name(self) -> str:
        """The agent's name."""
        return self.entry_point.name

    @property
    def distribution(self) -> str:
        """The declaring distribution's name and version."""
        dist = self.entry_point.dist
        return f"{dist.name} {dist.version}" if dist is not None else "an unknown distribution"

    @property
    def builtin(self) -> bool:
        """Whether leapad-service itself declares it."""
        dist = self.entry_point.dist
        return dist is not None and _normalized(dist.name) == BUILTIN_DISTRIBUTION

    @property
    def origin(self) -> str:
        """``built-in``, or the plugin's distribution and version."""
        return "built-in" if self.builtin else self.distribution

    def __str__(self) -> str:
        return f"entry point '{self.name} = {self.entry_point.value}' of {self.distribution}"

    def load(self) -> AgentFactory:
        """Import the factory the entry point names."""
        try:
            factory = self.entry_point.load()
        except Exception as exc:  # a plugin's import may raise anything: it breaks only this agent
            detail = " ".join(f"{type(exc).__name__}: {exc}".split())  # one line, whatever the message holds
            raise AgentPluginError(f"{self} cannot be loaded: {detail}") from exc
        if not callable(factory):
            raise AgentPluginError(f"{self} names a value of type {type(factory).__name__}, not a factory: it must "
                                   "name a callable that takes the settings and returns an agent")
        return cast(AgentFactory, factory)

    def describe(self) -> str:
        """The first paragraph of the factory's docstring on one line, or what stops it from loading."""
        try:
            doc = inspect.getdoc(self.load()) or ""
        except AgentPluginError as exc:
            return f"BROKEN: {exc}"
        return " ".join(doc.split("\n\n", 1)[0].split())


@dataclass(frozen=True)
class AgentRow:
    """One line of ``leapad agents``."""

    name: str
    origin: str
    about: str


@dataclass(frozen=True)
class Catalog:
    """The agents of a set of entry points: one declaration per name, or the plugins that share one."""

    agents: Mapping[str, tuple[Declaration, ...]]
    #: plugins that name a built-in agent: the built-in one is used
    shadowed: tuple[Declaration, ...] = ()

    def names(self) -> list[str]:
        """Names accepted by :meth:`build`."""
        return sorted(self.agents)

    def build(self, name: str, settings: Settings) -> Agent:
        """Build the agent called ``name``."""
        declared = self.agents.get(name)
        if declared is None:
            hint = "" if any(d.builtin for ds in self.agents.values() for d in ds) else (
                f" (no built-in agents are declared: reinstall {BUILTIN_DISTRIBUTION}, e.g. pip install -e .)")
            raise UnknownAgentError(f"unknown agent '{name}'; choose one of: {', '.join(self.names())}{hint}")
        if len(declared) > 1:
            raise AgentPluginError(f"agent '{name}' is declared by several plugins ({'; '.join(map(str, declared))})"
                                   ": uninstall all but one")
        agent = declared[0].load()(settings)
        if not isinstance(agent, Agent):  # caught here, not as an AttributeError in the middle of an episode
            raise AgentPluginError(f"{declared[0]} built an object of type {type(agent).__name__}, which lacks part "
                                   "of the Agent protocol (name, native_driver, perceives, reset, decide, close)")
        return agent

    def rows(self) -> list[AgentRow]:
        """Every declaration, by name: where it comes from and what it does (or what is wrong with it)."""
        rows = []
        for name, declared in sorted(self.agents.items()):
            for d in declared:
                about = d.describe() if len(declared) == 1 else (
                    f"CONFLICT: {len(declared)} plugins declare '{name}': uninstall all but one")
                rows.append(AgentRow(name, d.origin, about))
        rows += [AgentRow(d.name, d.origin, f"IGNORED: the built-in agent '{d.name}' has this name")
                 for d in self.shadowed]
        return sorted(rows, key=lambda r: r.name)


def catalog(found: Iterable[EntryPoint]) -> Catalog:
    """The catalog of these entry points; a plugin that names a built-in agent is set aside with a warning."""
    by_name: dict[str, list[Declaration]] = {}
    for ep in found:
        by_name.setdefault(ep.name, []).append(Declaration(ep))
    agents: dict[str, tuple[Declaration, ...]] = {}
    shadowed: list[Declaration] = []
    for name, declared in by_name.items():
        builtin = tuple(d for d in declared if d.builtin)
        if builtin:
            for d in declared:
                if not d.builtin:
                    log.warning("%s is ignored: the built-in agent '%s' has that name", d, name)
                    shadowed.append(d)
        agents[name] = builtin or tuple(declared)
    return Catalog(agents, tuple(shadowed))


@functools.cache
def installed() -> Catalog:
    """The catalog of the installed distributions, read once per process (its warnings logged once)."""
    return catalog(entry_points(group=GROUP))


def agent_names() -> list[str]:
    """Names accepted by :func:`make_agent`."""
    return installed().names()


def make_agent(name: str, settings: Settings) -> Agent:
    """Build the agent called ``name``."""
    return installed().build(name, settings)
