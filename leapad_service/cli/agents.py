"""``leapad agents``: the agents ``--agent`` accepts, built-in and from plugins; and the check of ``--agent``."""

from __future__ import annotations

import typer

from leapad_service.agents.registry import BUILTIN_DISTRIBUTION, agent_names, installed


def known_agent(name: str) -> str:
    """``--agent``'s check: a registered name (a broken plugin's too: building it then says what is wrong)."""
    if name not in agent_names():
        raise typer.BadParameter(f"unknown agent '{name}'; choose one of: {', '.join(agent_names())}")
    return name


def agents_cmd() -> None:
    """List the agents `leapad eval --agent` accepts: the name, where it comes from (built-in, or the plugin's
    distribution and version) and what it does, or what is wrong with a plugin's."""
    rows = installed().rows()
    if not rows:
        typer.echo(f"no agents are declared: reinstall {BUILTIN_DISTRIBUTION} (pip install -e .)", err=True)
        raise typer.Exit(code=1)
    name_width, origin_width = max(len(r.name) for r in rows), max(len(r.origin) for r in rows)
    for row in rows:
        typer.echo(f"{row.name:<{name_width}}  {row.origin:<{origin_width}}  {row.about}")
